//! The swarm of `examples/swarm.rs`: ticking it with rayon gives exactly
//! what ticking it on one thread gives, and an agent's role really chooses
//! the subtree its tree runs, with roles changing during a run.

#[path = "../examples/swarm.rs"]
mod swarm;

use bt::{NodeKind, Stats, Status};
use swarm::{Role, Swarmer, World, frame, frame_parallel, run, spawn, tick_one};

const AGENTS: usize = 2_000;
const FRAMES: u32 = 50;

/// The id of the node of tree `tree` labelled `label` in `Swarmer::NODES`.
fn node(tree: &str, label: &str) -> usize {
    Swarmer::NODES
        .iter()
        .position(|n| n.tree == tree && n.label == label)
        .unwrap_or_else(|| panic!("no node {label} in {tree}"))
}

#[test]
fn parallel_ticks_agree_with_sequential_ticks_frame_by_frame() {
    let world = World::new();
    let (mut seq, mut par) = (spawn(AGENTS), spawn(AGENTS));
    let mut seq_statuses = vec![Status::Skipped; AGENTS];
    let mut par_statuses = seq_statuses.clone();
    let mut running = 0;
    for f in 0..FRAMES {
        frame(&mut seq, &mut seq_statuses, &world, f);
        frame_parallel(&mut par, &mut par_statuses, &world, f);
        assert_eq!(seq_statuses, par_statuses, "statuses of frame {f}");
        assert!(
            seq.iter().map(|m| &m.0).eq(par.iter().map(|m| &m.0)),
            "agents after frame {f}"
        );
        running += seq_statuses.iter().filter(|s| s.is_running()).count();
    }
    // Not an agreement of two idle swarms: agents changed role and some
    // trees were mid-delivery.
    assert!(seq.iter().any(|m| m.0.swaps >= 2));
    assert!(running > 0);
}

#[test]
fn runs_end_in_the_same_state() {
    let world = World::new();
    let (seq, seq_statuses, _) = run(AGENTS, FRAMES, &world, frame, false);
    let (par, par_statuses, _) = run(AGENTS, FRAMES, &world, frame_parallel, false);
    let agents = |swarm: &[swarm::Member]| swarm.iter().map(|m| m.0.clone()).collect::<Vec<_>>();
    assert_eq!(agents(&seq), agents(&par));
    assert_eq!(seq_statuses, par_statuses);
}

#[test]
fn the_role_chooses_the_subtree_and_roles_change() {
    let world = World::new();
    let mut swarm = spawn(AGENTS);
    let (scout, worker) = (node("Swarmer", "Scout"), node("Swarmer", "Worker"));
    assert_eq!(Swarmer::NODES[scout].kind, NodeKind::Subtree);
    let mut total = Stats::<{ Swarmer::NODE_COUNT }>::new();
    for f in 0..FRAMES {
        for member in &mut swarm {
            let role = member.0.role;
            let mut stats = Stats::<{ Swarmer::NODE_COUNT }>::new();
            tick_one(member, &world, f, &mut bt::Both(&mut stats, &mut total));
            let ticked = (stats.node(scout).ticks, stats.node(worker).ticks);
            let expected = match role {
                Role::Scout => (1, 0),
                Role::Worker => (0, 1),
            };
            assert_eq!(ticked, expected, "frame {f}, role {role:?}");
        }
    }
    // Over the run both subtrees ran, and roles swapped both ways.
    assert!(total.node(scout).ticks > 0 && total.node(worker).ticks > 0);
    let to_worker = total.node(node("Scout", "a.become_(Role::Worker)")).ticks;
    let to_scout_dry = total.node(node("Worker", "depleted")).ticks;
    let to_scout_storm = total.node(node("Worker", "a.become_(Role::Scout)")).ticks;
    assert!(to_worker > 0 && to_scout_dry > 0 && to_scout_storm > 0);
    let swaps: u32 = swarm.iter().map(|m| m.0.swaps).sum();
    assert_eq!(
        u64::from(swaps),
        u64::from(to_worker + to_scout_dry + to_scout_storm)
    );
    // A storm reaching a worker on its way to the depot halts the delivery.
    assert!(total.node(node("Worker", "fly to the depot")).halts > 0);
}
