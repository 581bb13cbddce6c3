//! A loaded tree with the runtime's renderings and observers: the same
//! drawings, transition log and `.btlog` as the compiled tree of the same
//! text, and a reload that leaves no table behind.

use bt::btlog::BtLog;
use bt::{Both, Recorder, Stats, Status, TransitionLogger, render};
use bt_dynamic::{DynTree, NodeMeta, Registry};
use std::sync::Arc;
use std::time::Duration;

/// A courier robot: a battery, and how far the current leg has got.
#[derive(Clone)]
pub struct Courier {
    battery: u32,
    charging: bool,
    progress: u32,
    delivered: u32,
    log: Vec<&'static str>,
}

impl Courier {
    fn new() -> Self {
        Courier {
            battery: 80,
            charging: false,
            progress: 0,
            delivered: 0,
            log: Vec::new(),
        }
    }
    /// Three ticks a leg, and a little battery each.
    fn drive(&mut self) -> Status {
        self.log.push("drive");
        self.battery = self.battery.saturating_sub(15);
        self.progress += 1;
        if self.progress >= 3 {
            self.progress = 0;
            Status::Success
        } else {
            Status::Running
        }
    }
    fn brake(&mut self) {
        self.log.push("brake");
        self.progress = 0;
    }
    /// Nobody is home every other time.
    fn hand_over(&mut self) -> bool {
        self.log.push("hand_over");
        self.delivered % 2 == 1
    }
    fn drop_parcel(&mut self) {
        self.log.push("drop_parcel");
        self.delivered += 1;
    }
    /// Until the battery is full.
    fn charge(&mut self) -> Status {
        self.log.push("charge");
        self.battery = (self.battery + 40).min(100);
        self.charging = self.battery < 100;
        if self.charging {
            Status::Running
        } else {
            Status::Success
        }
    }
}

bt::bt_file!("tests/trees/courier.bt");

const TEXT: &str = include_str!("trees/courier.bt");

/// Room for the loaded tree's observers: any bound at least its size.
const ROOM: usize = 32;

fn registry() -> Registry<Courier> {
    Registry::new()
        .condition("c.battery <= 30 || c.charging", |c: &Courier| {
            c.battery <= 30 || c.charging
        })
        .action("c.charge()", Courier::charge)
        .action("c.brake()", Courier::brake)
        .action("c.drive()", Courier::drive)
        .action("c.hand_over()", Courier::hand_over)
        .action("c.drop_parcel()", Courier::drop_parcel)
}

#[test]
fn a_loaded_tree_draws_as_the_compiled_one() {
    let tree = DynTree::load(TEXT, &registry()).unwrap();
    let table = tree.table();
    let infos = NodeMeta::infos(&table);
    assert_eq!(infos, Delivery::NODES);
    assert_eq!(
        render::text(&infos).to_string(),
        render::text(Delivery::NODES).to_string()
    );
    assert_eq!(
        render::mermaid(&infos).to_string(),
        render::mermaid(Delivery::NODES).to_string()
    );
    assert_eq!(
        render::dot(&infos).to_string(),
        render::dot(Delivery::NODES).to_string()
    );
    assert!(
        render::text(&infos)
            .to_string()
            .ends_with("   └─ DropOff\n      └─ fallback\n         ├─ hand over\n         └─ inverter\n            └─ c.drop_parcel()\n"),
        "{}",
        render::text(&infos)
    );
}

#[test]
fn a_loaded_run_records_and_logs_as_the_compiled_one() {
    let mut dynamic = DynTree::load(TEXT, &registry()).unwrap();
    let table = dynamic.table();
    let infos = NodeMeta::infos(&table);
    let mut compiled = Delivery::new();
    let (mut a, mut b) = (Courier::new(), Courier::new());

    let mut dyn_obs = Both(
        Recorder::<ROOM>::new(&infos),
        Both(
            TransitionLogger::<_, ROOM>::new(&infos, String::new()),
            BtLog::new(&infos, Vec::new()).unwrap(),
        ),
    );
    let mut compiled_obs = Both(
        Delivery::recorder(),
        Both(
            TransitionLogger::<_, { Delivery::NODE_COUNT }>::new(Delivery::NODES, String::new()),
            BtLog::new(Delivery::NODES, Vec::new()).unwrap(),
        ),
    );
    let mut stats = (
        Stats::<ROOM>::new(),
        Stats::<{ Delivery::NODE_COUNT }>::new(),
    );
    let mut drawn = 0;
    for tick in 0..12 {
        let now = Duration::from_millis(500 * tick);
        dyn_obs.1.0.set_time(now);
        dyn_obs.1.1.set_time(now);
        compiled_obs.1.0.set_time(now);
        compiled_obs.1.1.set_time(now);
        let sa = dynamic.tick_with(&mut a, &mut Both(&mut dyn_obs, &mut stats.0));
        let sb = compiled.tick_with(&mut b, &mut Both(&mut compiled_obs, &mut stats.1));
        assert_eq!(sa, sb, "tick {tick}");
        assert_eq!(a.log, b.log, "tick {tick}");
        assert_eq!(dyn_obs.0.codes(), compiled_obs.0.codes(), "tick {tick}");
        let shown = render::text(&infos)
            .with_statuses(dyn_obs.0.codes())
            .to_string();
        let expected = render::text(Delivery::NODES)
            .with_statuses(compiled_obs.0.codes())
            .to_string();
        assert_eq!(shown, expected, "tick {tick}");
        drawn += usize::from(shown.contains('▶'));
    }
    // The run went through a recharge that halted a drive.
    assert!(
        a.log.contains(&"brake") && a.log.contains(&"charge"),
        "{:?}",
        a.log
    );
    assert!(drawn > 0);
    assert_eq!(&stats.0.all()[..Delivery::NODE_COUNT], stats.1.all());

    let (logger, btlog) = (dyn_obs.1.0, dyn_obs.1.1);
    let log = logger.into_output();
    assert!(log.contains("RUNNING -> IDLE"), "{log}");
    assert_eq!(log, compiled_obs.1.0.into_output());
    let (mut x, mut y) = (btlog.finish().unwrap(), compiled_obs.1.1.finish().unwrap());
    // The header's wall-clock start time differs; nothing else may.
    for bytes in [&mut x, &mut y] {
        let xml_len = i32::from_le_bytes(bytes[19..23].try_into().unwrap()) as usize;
        let start = 23 + xml_len;
        bytes[start..start + 8].fill(0);
    }
    assert_eq!(x.len(), y.len());
    assert_eq!(x, y);
    assert!(x.len() > 100);
}

#[test]
fn a_reload_leaves_no_table_behind() {
    let mut tree = DynTree::load(TEXT, &registry()).unwrap();
    let mut c = Courier::new();
    let old = tree.table();
    assert_eq!(Arc::strong_count(&old), 2);
    {
        let infos = NodeMeta::infos(&old);
        let mut recorder = Recorder::<ROOM>::new(&infos);
        assert_eq!(tree.tick_with(&mut c, &mut recorder), Status::Running);
        // The observer's table outlives the tree's own across a reload.
        let edited = TEXT.replace("\"drive\": ", "\"go\": ");
        tree.reload(&edited, &mut c).unwrap();
        assert_eq!(recorder.codes().len(), old.len());
        assert_eq!(render::text(&infos).to_string().matches("drive").count(), 1);
    }
    // Only this handle holds the old table, so it is freed with it.
    assert_eq!(Arc::strong_count(&old), 1);
    assert!(tree.nodes().iter().any(|n| n.label == "go"));
    let weak = Arc::downgrade(&old);
    drop(old);
    assert!(weak.upgrade().is_none());
}

#[test]
#[should_panic(expected = "needs N >= NODES.len()")]
fn an_observer_without_room_for_the_tree_panics() {
    let tree = DynTree::load(TEXT, &registry()).unwrap();
    let table = tree.table();
    let infos = NodeMeta::infos(&table);
    let _ = Recorder::<4>::new(&infos);
}
