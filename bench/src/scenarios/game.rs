//! An enemy's AI: retreat when health is low, attack when the player is
//! near, patrol otherwise. Every action finishes within the tick.

use crate::inputs::{Rng, STATES};
use bt_dynamic::{DynTree, Registry};

/// What the enemy does this frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Move {
    /// No decision yet.
    #[default]
    None,
    /// Run from the player.
    Retreat,
    /// Hit the player.
    Attack,
    /// Walk the patrol route.
    Patrol,
}

/// One frame of the enemy's world.
#[derive(Clone, Copy, Debug, Default)]
pub struct Enemy {
    /// Health, 0 to 100.
    pub health: u32,
    /// Distance to the player.
    pub player_distance: f32,
    /// Whether the enemy can see the player.
    pub player_visible: bool,
    /// What it decided.
    pub decision: Move,
}

impl Enemy {
    /// Records a decision.
    #[inline]
    pub fn act(&mut self, m: Move) {
        self.decision = m;
    }
}

/// [`STATES`] random frames.
pub fn inputs() -> Vec<Enemy> {
    let mut rng = Rng::new(0x9a3e);
    (0..STATES)
        .map(|_| Enemy {
            health: rng.below(101),
            player_distance: rng.unit() as f32 * 20.0,
            player_visible: rng.coin(),
            decision: Move::None,
        })
        .collect()
}

/// The hand-written version.
#[inline]
pub fn if_then(e: &mut Enemy) {
    if e.health < 30 {
        e.act(Move::Retreat)
    } else if e.player_visible && e.player_distance < 5.0 {
        e.act(Move::Attack)
    } else {
        e.act(Move::Patrol)
    }
}

bt::bt_file!("trees/game.bt");

/// The text of [`EnemyAi`], which `bt_file!` compiles above and the
/// interpreter loads ([`dynamic`]): one text for both.
pub const TREE: &str = include_str!("../../trees/game.bt");

/// The leaves of [`TREE`], by their text, for the interpreter.
pub fn registry() -> Registry<Enemy> {
    Registry::new()
        .condition("e.health < 30", |e: &Enemy| e.health < 30)
        .condition("e.player_visible", |e: &Enemy| e.player_visible)
        .condition("e.player_distance < 5.0", |e: &Enemy| {
            e.player_distance < 5.0
        })
        .action("e.act(Move::Retreat)", |e: &mut Enemy| e.act(Move::Retreat))
        .action("e.act(Move::Attack)", |e: &mut Enemy| e.act(Move::Attack))
        .action("e.act(Move::Patrol)", |e: &mut Enemy| e.act(Move::Patrol))
}

/// [`TREE`] loaded by the interpreter over [`registry`]: the same decisions as
/// [`EnemyAi`], interpreted.
pub fn dynamic() -> DynTree<Enemy> {
    DynTree::load(TREE, &registry()).expect("the tree loads")
}

/// The same tree with boxed nodes, as a hand-rolled BT does it.
pub mod boxed {
    use super::{Enemy, Move};

    /// A node that runs on the enemy.
    pub trait Node {
        /// Runs the node; true is success.
        fn run(&self, e: &mut Enemy) -> bool;
    }

    /// Children until one fails.
    pub struct Sequence(pub Vec<Box<dyn Node>>);
    /// Children until one succeeds.
    pub struct Selector(pub Vec<Box<dyn Node>>);
    /// A test.
    pub struct Condition(pub Box<dyn Fn(&Enemy) -> bool>);
    /// A move; always succeeds.
    pub struct Action(pub Move);

    impl Node for Sequence {
        fn run(&self, e: &mut Enemy) -> bool {
            self.0.iter().all(|c| c.run(e))
        }
    }
    impl Node for Selector {
        fn run(&self, e: &mut Enemy) -> bool {
            self.0.iter().any(|c| c.run(e))
        }
    }
    impl Node for Condition {
        fn run(&self, e: &mut Enemy) -> bool {
            (self.0)(e)
        }
    }
    impl Node for Action {
        fn run(&self, e: &mut Enemy) -> bool {
            e.act(self.0);
            true
        }
    }

    fn cond(f: fn(&Enemy) -> bool) -> Box<dyn Node> {
        Box::new(Condition(Box::new(f)))
    }

    /// The enemy's tree.
    pub fn build() -> Box<dyn Node> {
        Box::new(Selector(vec![
            Box::new(Sequence(vec![
                cond(|e| e.health < 30),
                Box::new(Action(Move::Retreat)),
            ])),
            Box::new(Sequence(vec![
                cond(|e| e.player_visible),
                cond(|e| e.player_distance < 5.0),
                Box::new(Action(Move::Attack)),
            ])),
            Box::new(Action(Move::Patrol)),
        ]))
    }
}
