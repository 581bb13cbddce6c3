//! A tree's state as plain data: copied, compared, hashed, shown, and
//! restored mid-run into a fresh value that then decides exactly as the
//! original does (save games, rollback netcode). The tree below has every
//! kind of state a tree can hold at once: a running action under a
//! timeout, a `retry` and a `repeat` part-way, a `delay` counting, a
//! task's own fields and a subtree's state. With the `serde` feature
//! (`cargo test --features serde --test state`), the snapshot also goes
//! through JSON.

use bt::{Clock, Status, Task, bt};
use std::collections::hash_map::DefaultHasher;
use std::hash::{Hash, Hasher};
use std::time::Duration;

/// A deterministic simulation: everything a tick reads or writes.
#[derive(Clone, Debug, Default, PartialEq)]
struct Sim {
    frame: u32,
    now: Duration,
    enemy_near: bool,
    aimed: u32,
    shots: u32,
    steps: u32,
    log: Vec<String>,
}

impl Clock for Sim {
    fn now(&self) -> Duration {
        self.now
    }
}

impl Sim {
    /// The inputs of frame `frame`: the same for every run.
    fn advance(&mut self, frame: u32) {
        self.frame = frame;
        self.now = Duration::from_millis(u64::from(frame) * 100);
        // Five frames of enemy in every twenty.
        self.enemy_near = frame % 20 < 5;
    }

    fn aim(&mut self) -> Status {
        self.aimed += 1;
        self.log.push(format!("aim {}", self.aimed));
        if self.aimed.is_multiple_of(3) {
            Status::Success
        } else {
            Status::Running
        }
    }

    /// Every third shot misses, the next takes a frame, the next hits.
    fn shoot(&mut self) -> Status {
        self.shots += 1;
        self.log.push(format!("shot {}", self.shots));
        match self.shots % 3 {
            1 => Status::Failure,
            2 => Status::Running,
            _ => Status::Success,
        }
    }

    /// Every other patrol step takes a second frame.
    fn step(&mut self) -> Status {
        self.steps += 1;
        self.log.push(format!("step {}", self.steps));
        if self.steps.is_multiple_of(2) {
            Status::Running
        } else {
            Status::Success
        }
    }
}

/// A task with state of its own: rounds left to reload.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
struct Reload {
    left: u32,
}

impl Reload {
    fn new(rounds: u32) -> Self {
        Reload { left: rounds }
    }
}

impl Task<Sim> for Reload {
    fn on_start(&mut self, sim: &mut Sim) -> Status {
        self.left = 3;
        self.on_running(sim)
    }
    fn on_running(&mut self, sim: &mut Sim) -> Status {
        self.left -= 1;
        sim.log.push(format!("reload {}", self.left));
        if self.left == 0 {
            Status::Success
        } else {
            Status::Running
        }
    }
    fn on_halted(&mut self, sim: &mut Sim) {
        sim.log.push("reload halted".into());
    }
}

bt! {
    tree Soldier(s: Sim) {
        reactive_fallback {
            sequence {
                condition(s.enemy_near)
                timeout(400ms) {
                    #[on_halted(s.log.push("aim halted".into()))]
                    action(s.aim())
                }
                retry(3) { action(s.shoot()) }
            }
            subtree(Patrol)
        }
    }

    tree Patrol(s: Sim) {
        sequence {
            repeat(3) { action(s.step()) }
            delay(300ms) { always_success }
            task(Reload::new(3))
        }
    }
}

/// Each frame's status and the leaves' log of that frame.
type Trace = Vec<(Status, Vec<String>)>;

/// Ticks frames `from..to`, returning what each did.
fn run(tree: &mut Soldier, sim: &mut Sim, from: u32, to: u32) -> Trace {
    (from..to)
        .map(|frame| {
            sim.advance(frame);
            let start = sim.log.len();
            let status = tree.tick(sim);
            (status, sim.log[start..].to_vec())
        })
        .collect()
}

fn hash_of<T: Hash>(value: &T) -> u64 {
    let mut h = DefaultHasher::new();
    value.hash(&mut h);
    h.finish()
}

// A snapshot taken at any frame, restored into a fresh tree, makes exactly
// the decisions the original makes from there (TICK-1..4 hold for a copy:
// the state is all there is).
#[test]
fn a_snapshot_restored_into_a_fresh_tree_decides_as_the_original() {
    const FRAMES: u32 = 60;
    let mut shown = String::new();
    for at in 0..FRAMES {
        let (mut tree, mut sim) = (Soldier::new(), Sim::default());
        run(&mut tree, &mut sim, 0, at);
        let (saved_tree, saved_sim) = (tree, sim.clone());
        let original = run(&mut tree, &mut sim, at, FRAMES);

        // A new value holding only the saved state.
        let mut fresh = saved_tree;
        let mut restored_sim = saved_sim;
        let restored = run(&mut fresh, &mut restored_sim, at, FRAMES);
        assert_eq!(restored, original, "restored at frame {at}");
        assert_eq!(fresh, tree, "the states agree at the end (from frame {at})");
        shown.push_str(&format!("{saved_tree:?}\n"));
    }
    // The snapshots were taken mid-run, with every kind of state held: a
    // timeout's start, retry and repeat counts part-way, a delay counting,
    // a task's own fields while it runs.
    for part in [
        "timeout_3: Some(",
        "retry_5: 1,",
        "repeat_1: 2,",
        "delay_3: DelayState { start: Some(",
        "task_5: TaskSlot { task: Reload { left: 1 }, running: true }",
    ] {
        assert!(shown.contains(part), "no snapshot held `{part}`:\n{shown}");
    }
}

// Rollback netcode: save frame N (context and tree), run on, restore, run
// the same inputs again, and get the same trace.
#[test]
fn rollback_re_simulates_identically() {
    let (mut tree, mut sim) = (Soldier::new(), Sim::default());
    run(&mut tree, &mut sim, 0, 13);
    let saved = (tree, sim.clone());
    let first = run(&mut tree, &mut sim, 13, 30);
    let (mut tree, mut sim) = (saved.0, saved.1.clone());
    let again = run(&mut tree, &mut sim, 13, 30);
    assert_eq!(first, again);
    assert!(
        first.iter().any(|(s, _)| *s == Status::Running),
        "the rolled-back frames include running actions"
    );
}

#[test]
fn equal_states_are_equal_and_hash_equal_and_ticks_change_them() {
    let (mut a, mut b) = (Soldier::new(), Soldier::new());
    assert_eq!(a, b);
    assert_eq!(hash_of(&a), hash_of(&b));
    let (mut sa, mut sb) = (Sim::default(), Sim::default());
    let mut differed = false;
    for frame in 0..20 {
        sa.advance(frame);
        sb.advance(frame);
        let before = a;
        a.tick(&mut sa);
        b.tick(&mut sb);
        assert_eq!(a, b, "frame {frame}");
        assert_eq!(hash_of(&a), hash_of(&b), "frame {frame}");
        differed |= a != before;
    }
    assert!(differed, "ticking changed the state at least once");
}

#[test]
fn debug_shows_only_what_is_not_idle() {
    let mut tree = Soldier::new();
    assert_eq!(format!("{tree:?}"), "Soldier { .. }");
    let mut sim = Sim::default();
    // Frame 0: the enemy is near, the aim starts and keeps running.
    sim.advance(0);
    assert!(sim.enemy_near);
    assert_eq!(tree.tick(&mut sim), Status::Running);
    let shown = format!("{tree:?}");
    assert!(shown.contains("timeout_"), "{shown}");
    assert!(shown.starts_with("Soldier { "), "{shown}");
    // Halted, it is idle again, apart from the subtree's own (idle) state.
    tree.halt(&mut sim);
    assert_eq!(tree, Soldier::new());
}

bt! {
    tree Plain(s: Sim) {
        sequence { condition(s.enemy_near) action(s.aim()) }
    }
}

/// A tree whose fields are all `Copy` is `Copy`; one whose task is not
/// `Copy` still compiles, and is `Clone` where its task is.
#[test]
fn copy_where_every_field_is_copy() {
    fn copy<T: Copy>(t: T) -> (T, T) {
        (t, t)
    }
    let (a, b) = copy(Plain::new());
    assert_eq!(a, b);
    let (s1, s2) = copy(Soldier::new());
    assert_eq!(hash_of(&s1), hash_of(&s2));
}

/// A task that is neither `Clone` nor `Debug`: the tree still compiles, and
/// has only the impls its task allows (checked by using them nowhere).
struct Opaque;

impl Task<Sim> for Opaque {
    fn on_start(&mut self, _: &mut Sim) -> Status {
        Status::Success
    }
    fn on_running(&mut self, _: &mut Sim) -> Status {
        Status::Success
    }
}

bt! {
    tree WithOpaque(s: Sim) {
        task(Opaque)
    }

    tree AboveOpaque(s: Sim) {
        sequence { subtree(WithOpaque) always_success }
    }
}

#[test]
fn a_task_without_the_traits_leaves_the_tree_without_them() {
    let mut tree = WithOpaque::new();
    assert_eq!(tree.tick(&mut Sim::default()), Status::Success);
    // And a tree over it, which gets the same impls as its subtree.
    let mut above = AboveOpaque::new();
    assert_eq!(above.tick(&mut Sim::default()), Status::Success);
}

// With serde: the state saved as JSON mid-run (a save game) and loaded into
// a new value makes the same decisions as the original.
#[cfg(feature = "serde")]
#[test]
fn a_state_saved_as_json_and_loaded_decides_as_the_original() {
    const FRAMES: u32 = 60;
    let mut mid_run = 0;
    for at in 0..FRAMES {
        let (mut tree, mut sim) = (Soldier::new(), Sim::default());
        run(&mut tree, &mut sim, 0, at);
        let saved = serde_json::to_string(&tree).expect("a tree serializes");
        let saved_sim = sim.clone();
        let original = run(&mut tree, &mut sim, at, FRAMES);

        let mut loaded: Soldier = serde_json::from_str(&saved).expect("and deserializes");
        mid_run += usize::from(loaded != Soldier::new());
        let mut sim = saved_sim;
        let again = run(&mut loaded, &mut sim, at, FRAMES);
        assert_eq!(again, original, "loaded at frame {at}: {saved}");
    }
    assert!(
        mid_run > FRAMES as usize / 2,
        "only {mid_run} saves were mid-run"
    );
}
