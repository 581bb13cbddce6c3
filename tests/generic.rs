//! Trees over contexts that borrow and over generic contexts: the struct
//! borrows nothing and carries only the parameters its state's types name,
//! and one tree runs on every context its header allows.

use bt::{Status, Task, Tree, bt};

/// A context that borrows its data, built anew for every tick.
struct World<'a> {
    hp: &'a mut u32,
    log: &'a mut Vec<&'static str>,
}

impl World<'_> {
    fn heal(&mut self) -> Status {
        self.log.push("heal");
        *self.hp += 5;
        if *self.hp >= 10 {
            Status::Success
        } else {
            Status::Running
        }
    }
}

bt! {
    /// Heals while hit points are low; the heal runs over several ticks.
    pub tree Medic(w: World<'_>) {
        fallback {
            condition(*w.hp >= 10)
            #[on_halted(w.log.push("heal halted"))]
            action(w.heal())
        }
    }
}

#[test]
fn a_tree_over_a_borrowing_context_keeps_its_state_between_borrows() {
    let mut tree = Medic::new();
    let (mut hp, mut log) = (1, Vec::new());
    // Each tick borrows the data afresh; the tree outlives every borrow.
    let tick = |tree: &mut Medic, hp: &mut u32, log: &mut Vec<&'static str>| {
        tree.tick(&mut World { hp, log })
    };
    assert_eq!(tick(&mut tree, &mut hp, &mut log), Status::Running);
    assert_eq!(tick(&mut tree, &mut hp, &mut log), Status::Success);
    assert_eq!(hp, 11);
    assert_eq!(log, ["heal", "heal"]);
    // Running again, then halted on another borrow: the hook runs once.
    hp = 2;
    assert_eq!(tick(&mut tree, &mut hp, &mut log), Status::Running);
    tree.halt(&mut World {
        hp: &mut hp,
        log: &mut log,
    });
    assert_eq!(log, ["heal", "heal", "heal", "heal halted"]);
}

/// Ticks any tree over a borrowed `World`, through the trait.
fn tick_on_fresh_borrows<T: for<'w> Tree<World<'w>>>(tree: &mut T, hp: &mut u32) -> Status {
    let mut log = Vec::new();
    tree.tick(&mut World { hp, log: &mut log })
}

#[test]
fn the_trait_is_implemented_for_every_lifetime_of_the_context() {
    let mut tree = Medic::new();
    let mut hp = 3;
    assert_eq!(tick_on_fresh_borrows(&mut tree, &mut hp), Status::Running);
    assert_eq!(tick_on_fresh_borrows(&mut tree, &mut hp), Status::Success);
}

/// What a generic tree asks of its agent.
pub trait Brain {
    /// Whether the agent is in danger.
    fn low(&self) -> bool;
    /// Runs away.
    fn flee(&mut self) -> Status;
}

#[derive(Default)]
struct Rabbit {
    fled: u32,
    scared: bool,
}

impl Brain for Rabbit {
    fn low(&self) -> bool {
        self.scared
    }
    fn flee(&mut self) -> Status {
        self.fled += 1;
        Status::Success
    }
}

#[derive(Default, Clone)]
struct Knight {
    wounds: u32,
}

impl Brain for Knight {
    fn low(&self) -> bool {
        self.wounds > 2
    }
    fn flee(&mut self) -> Status {
        self.wounds -= 1;
        if self.wounds > 2 {
            Status::Running
        } else {
            Status::Success
        }
    }
}

bt! {
    pub tree Guard<B: Brain>(b: B) {
        fallback {
            condition(!b.low())
            action(b.flee())
        }
    }
}

#[test]
fn a_generic_tree_is_one_struct_for_every_context() {
    // `Guard` carries no parameter: its state does not depend on `B`.
    let mut tree = Guard::new();
    let mut rabbit = Rabbit {
        scared: true,
        ..Rabbit::default()
    };
    assert_eq!(tree.tick(&mut rabbit), Status::Success);
    assert_eq!(rabbit.fled, 1);
    // A running action is resumed on the next tick, as in any tree.
    let mut knight = Knight { wounds: 4 };
    assert_eq!(tree.tick(&mut knight), Status::Running);
    assert_eq!(tree.tick(&mut knight), Status::Success);
    assert_eq!(knight.wounds, 2);
    assert_eq!(Guard::NODES.len(), 3);
}

/// A context generic over its agent, with a lifetime: the header as Rust
/// writes generics.
struct Ctx<'w, B> {
    agent: &'w mut B,
    seen: &'w mut Vec<u32>,
}

bt! {
    tree Patrol<'w, B: Brain + 'w>(c: Ctx<'w, B>) where B: Clone {
        sequence {
            action(c.seen.push(1))
            subtree(Guard, *c.agent)
            action(c.seen.push(2))
        }
    }
}

#[test]
fn named_lifetimes_bounds_where_clauses_and_subtrees_on_a_place() {
    let mut tree = Patrol::new();
    let (mut knight, mut seen) = (Knight { wounds: 4 }, Vec::new());
    let mut c = Ctx {
        agent: &mut knight,
        seen: &mut seen,
    };
    assert_eq!(tree.tick(&mut c), Status::Running);
    assert_eq!(tree.tick(&mut c), Status::Success);
    // The sequence resumed at the running subtree, not at its first child.
    assert_eq!(seen, [1, 2]);
    assert_eq!(knight.wounds, 2);
    // The subtree's nodes are spliced into the parent's table.
    assert_eq!(Patrol::NODE_COUNT, 4 + 3);
}

/// A task generic over the agent: the tree's state holds it, so the tree
/// struct carries `B`.
struct Count<B> {
    left: u32,
    agent: core::marker::PhantomData<fn(&mut B)>,
}

impl<B> Count<B> {
    fn new(left: u32) -> Self {
        Count {
            left,
            agent: core::marker::PhantomData,
        }
    }
}

impl<B: Brain> Task<B> for Count<B> {
    fn on_start(&mut self, b: &mut B) -> Status {
        self.on_running(b)
    }
    fn on_running(&mut self, b: &mut B) -> Status {
        b.flee();
        self.left -= 1;
        if self.left == 0 {
            Status::Success
        } else {
            Status::Running
        }
    }
}

bt! {
    tree Counted<B: Brain>(b: B) {
        task(Count::<B>::new(2))
    }
}

#[test]
fn a_generic_task_makes_the_struct_generic() {
    let mut tree: Counted<Rabbit> = Counted::new();
    let mut rabbit = Rabbit::default();
    assert_eq!(tree.tick(&mut rabbit), Status::Running);
    assert_eq!(tree.tick(&mut rabbit), Status::Success);
    assert_eq!(rabbit.fled, 2);
    assert_eq!(Counted::<Rabbit>::NODE_COUNT, 1);
    let _ = Counted::<Knight>::recorder();
}

bt! {
    /// A generic struct (its task is generic) with a subtree whose struct is
    /// not: the node tables are held apart from the generic struct.
    tree CountedThenGuard<B: Brain>(b: B) {
        sequence {
            task(Count::<B>::new(1))
            subtree(Guard)
        }
    }
}

#[test]
fn a_generic_struct_can_have_a_subtree_whose_struct_is_not_generic() {
    let mut tree: CountedThenGuard<Rabbit> = CountedThenGuard::new();
    let mut rabbit = Rabbit {
        scared: true,
        ..Rabbit::default()
    };
    assert_eq!(tree.tick(&mut rabbit), Status::Success);
    // One flee from the task, one from the guard's fallback.
    assert_eq!(rabbit.fled, 2);
    assert_eq!(CountedThenGuard::<Rabbit>::NODE_COUNT, 3 + 3);
    let names: Vec<_> = CountedThenGuard::<Knight>::NODES
        .iter()
        .map(|n| n.kind.name())
        .collect();
    assert_eq!(names.len(), 6);
    let recorder = CountedThenGuard::<Rabbit>::recorder();
    let _ = recorder;
}

/// A custom control over any context: ticks its children in turn, one a
/// tick, as nav2's `RoundRobin` does.
#[derive(Default)]
struct Turns {
    next: usize,
}

impl<C: ?Sized> bt::Control<C> for Turns {
    fn tick<K: bt::Children<C>>(&mut self, ctx: &mut C, children: &mut K) -> Status {
        let status = children.tick(self.next, ctx);
        if status != Status::Running {
            self.next = (self.next + 1) % children.len();
        }
        status
    }
}

/// A custom decorator generic over the agent, so the struct carries `B`.
struct Flees<B> {
    agent: core::marker::PhantomData<fn(&mut B)>,
}

impl<B: Brain> bt::Decorator<B> for Flees<B> {
    fn tick<K: bt::Child<B>>(&mut self, b: &mut B, child: &mut K) -> Status {
        b.flee();
        child.tick(b)
    }
}

bt! {
    tree Shifts(w: World<'_>) {
        control(Turns::default()) {
            action(w.log.push("first"))
            action(w.heal())
        }
    }

    tree Skittish<B: Brain>(b: B) {
        decorator(Flees::<B> { agent: core::marker::PhantomData }) {
            subtree(Guard)
        }
    }
}

#[test]
fn custom_nodes_run_on_borrowed_and_generic_contexts() {
    let mut tree = Shifts::new();
    let (mut hp, mut log) = (1, Vec::new());
    for _ in 0..3 {
        tree.tick(&mut World {
            hp: &mut hp,
            log: &mut log,
        });
    }
    assert_eq!(log, ["first", "heal", "heal"]);

    let mut tree: Skittish<Rabbit> = Skittish::new();
    let mut rabbit = Rabbit::default();
    tree.tick(&mut rabbit);
    assert_eq!(rabbit.fled, 1);
    assert_eq!(Skittish::<Rabbit>::NODES[0].type_name, Some("Flees"));
}
