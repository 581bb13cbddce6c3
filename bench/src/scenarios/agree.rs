//! Every implementation decides the same as the hand-written code on the
//! benchmark's own inputs, before anything is timed.

use super::{game, seed, vacuum};

#[test]
fn seed_implementations_agree() {
    let mut tree = seed::Explorer::new();
    let mut custom = seed::ExplorerCustom::new();
    let mut dynamic = seed::dynamic();
    let boxed = seed::boxed::build();
    for input in seed::inputs() {
        let (mut a, mut b, mut c, mut d, mut e) = (input, input, input, input, input);
        seed::if_then(&mut a);
        assert_eq!(tree.tick(&mut b), bt::Status::Success);
        assert!(boxed.run(&mut c));
        assert_eq!(custom.tick(&mut d), bt::Status::Success);
        assert_eq!(dynamic.tick(&mut e), bt::Status::Success);
        assert_eq!(
            (a.decision, a.decision, a.decision, a.decision),
            (b.decision, c.decision, d.decision, e.decision),
            "{input:?}"
        );
    }
}

#[test]
fn game_implementations_agree() {
    let mut tree = game::EnemyAi::new();
    let mut dynamic = game::dynamic();
    let boxed = game::boxed::build();
    for input in game::inputs() {
        let (mut a, mut b, mut c, mut d) = (input, input, input, input);
        game::if_then(&mut a);
        let status = tree.tick(&mut b);
        boxed.run(&mut c);
        assert_eq!(dynamic.tick(&mut d), status, "{input:?}");
        assert_eq!(
            (a.decision, a.decision, a.decision),
            (b.decision, c.decision, d.decision),
            "{input:?}"
        );
    }
}

/// Over the whole run, not tick by tick alone: routes, cancellations and
/// what the robot did must match the state machine's.
#[test]
fn vacuum_implementations_agree() {
    let (mut a, mut b, mut c, mut d) = (
        vacuum::Robot::default(),
        vacuum::Robot::default(),
        vacuum::Robot::default(),
        vacuum::Robot::default(),
    );
    let mut tree = vacuum::Vacuum::new();
    let mut boxed = vacuum::boxed::build();
    let mut dynamic = vacuum::dynamic();
    for r in vacuum::inputs() {
        vacuum::sense(&mut a, r);
        vacuum::sense(&mut b, r);
        vacuum::sense(&mut c, r);
        vacuum::sense(&mut d, r);
        vacuum::state_machine(&mut a);
        let status = tree.tick(&mut b);
        boxed.tick(&mut c);
        assert_eq!(dynamic.tick(&mut d), status, "{r:?}");
        assert_eq!(
            (a.doing, a.route_left, a.cancelled),
            (b.doing, b.route_left, b.cancelled)
        );
        assert_eq!(
            (a.doing, a.route_left, a.cancelled),
            (c.doing, c.route_left, c.cancelled)
        );
        assert_eq!(
            (a.doing, a.route_left, a.cancelled),
            (d.doing, d.route_left, d.cancelled)
        );
    }
    assert!(
        a.cancelled > 10_000,
        "preemption is exercised: {}",
        a.cancelled
    );
}
