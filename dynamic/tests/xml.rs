//! Trees loaded from BehaviorTree.CPP XML: the main tree and its subtrees
//! as `btc import` writes them, with the node table and tick-by-tick
//! behaviour of the same tree loaded from `.bt` text, and errors shown at
//! the XML's lines.

use bt::{NodeId, Observer, Status};
use bt_dynamic::{DynTree, NodeMeta, Registry};

const S: Status = Status::Success;
const F: Status = Status::Failure;
const R: Status = Status::Running;

/// The blackboard the imported trees read, and a log of the leaves' calls.
#[derive(Default)]
struct Blackboard {
    noise: bool,
    tired: bool,
    /// How many times `investigate` fails before it succeeds.
    fails: u32,
    next_point: i64,
    /// What `work` returns next.
    work: Vec<Status>,
    log: Vec<String>,
}

impl Blackboard {
    fn log(&mut self, what: impl Into<String>) {
        self.log.push(what.into());
    }
}

/// Every leaf, by the text the import writes for it.
fn registry() -> Registry<Blackboard> {
    Registry::new()
        .condition_mut("ctx.hears_noise()", |b: &mut Blackboard| {
            b.log("hears_noise");
            b.noise
        })
        .condition_mut("ctx.is_tired()", |b: &mut Blackboard| {
            b.log("is_tired");
            b.tired
        })
        .action("ctx.investigate()", |b: &mut Blackboard| {
            b.log("investigate");
            if b.fails > 0 {
                b.fails -= 1;
                return F;
            }
            b.noise = false;
            S
        })
        .action(r#"ctx.say("all quiet")"#, |b: &mut Blackboard| {
            b.log("say");
            S
        })
        .action("ctx.walk_to(ctx.next_point)", |b: &mut Blackboard| {
            b.log(format!("walk_to {}", b.next_point));
            R
        })
        .action("ctx.work()", |b: &mut Blackboard| {
            b.log("work");
            b.work.pop().unwrap_or(S)
        })
        .action("ctx.halted = true", |b: &mut Blackboard| b.log("halted"))
}

/// The main tree is the second: `main_tree_to_execute` picks it, and the
/// first is its subtree.
const GUARD_XML: &str = r#"<?xml version="1.0"?>
<root BTCPP_format="4" main_tree_to_execute="Guard">
  <BehaviorTree ID="Patrol">
    <Sequence name="patrol">
      <WalkTo target="{next_point}" _onHalted="halted := true"/>
      <Say message="all quiet"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Guard">
    <ReactiveFallback>
      <Sequence name="investigate">
        <HearsNoise/>
        <Inverter>
          <IsTired/>
        </Inverter>
        <RetryUntilSuccessful num_attempts="3">
          <Investigate/>
        </RetryUntilSuccessful>
      </Sequence>
      <Fallback>
        <ForceFailure>
          <Say message="all quiet"/>
        </ForceFailure>
        <SubTree ID="Patrol" _autoremap="true"/>
      </Fallback>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="HearsNoise"/>
    <Condition ID="IsTired"/>
    <Action ID="Investigate"/>
    <Action ID="Say"><input_port name="message" type="std::string"/></Action>
    <Action ID="WalkTo"><input_port name="target" type="int"/></Action>
  </TreeNodesModel>
</root>
"#;

/// The same trees as `.bt` text, written by hand.
const GUARD_BT: &str = r#"
tree Guard(ctx: Blackboard) {
    reactive_fallback {
        "investigate": sequence {
            condition(ctx.hears_noise())
            inverter { condition(ctx.is_tired()) }
            retry(3) { action(ctx.investigate()) }
        }
        fallback {
            force_failure { action(ctx.say("all quiet")) }
            subtree(Patrol)
        }
    }
}

tree Patrol(ctx: Blackboard) {
    "patrol": sequence {
        #[on_halted(ctx.halted = true)]
        action(ctx.walk_to(ctx.next_point))
        action(ctx.say("all quiet"))
    }
}
"#;

/// Memory, repetition and forced results, without a model: a childless
/// unknown ID is an action, as BT.CPP registers leaves.
const SHIFT_XML: &str = r#"<root BTCPP_format="4">
  <BehaviorTree ID="Shift">
    <SequenceWithMemory name="shift">
      <Repeat num_cycles="2">
        <Work/>
      </Repeat>
      <ForceSuccess>
        <IsTired/>
      </ForceSuccess>
      <KeepRunningUntilFailure>
        <Inverter>
          <IsTired/>
        </Inverter>
      </KeepRunningUntilFailure>
    </SequenceWithMemory>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="IsTired"/>
  </TreeNodesModel>
</root>
"#;

const SHIFT_BT: &str = r#"tree Shift(ctx: Blackboard) {
    "shift": sequence_with_memory {
        repeat(2) { action(ctx.work()) }
        force_success { condition(ctx.is_tired()) }
        keep_running_until_failure { inverter { condition(ctx.is_tired()) } }
    }
}"#;

/// Every observer event, in order.
#[derive(Default)]
struct Events(Vec<(char, NodeId, Option<Status>)>);

impl Observer for Events {
    fn on_enter(&mut self, node: NodeId) {
        self.0.push(('>', node, None));
    }
    fn on_result(&mut self, node: NodeId, status: Status) {
        self.0.push(('<', node, Some(status)));
    }
    fn on_halt(&mut self, node: NodeId) {
        self.0.push(('!', node, None));
    }
}

/// A node's metadata but its line, which differs between the texts.
fn shape(n: &NodeMeta) -> NodeMeta {
    NodeMeta {
        line: 0,
        ..n.clone()
    }
}

/// Ticks both trees over equal blackboards, `setup` changing both before
/// each tick, and asserts equal statuses, leaf calls and observer events.
fn step_together(
    xml: &mut DynTree<Blackboard>,
    bt: &mut DynTree<Blackboard>,
    ticks: usize,
    setup: impl Fn(usize, &mut Blackboard),
) -> Vec<Status> {
    let (mut a, mut b) = (Blackboard::default(), Blackboard::default());
    let mut statuses = Vec::new();
    for i in 0..ticks {
        setup(i, &mut a);
        setup(i, &mut b);
        let (mut ea, mut eb) = (Events::default(), Events::default());
        let sa = xml.tick_with(&mut a, &mut ea);
        let sb = bt.tick_with(&mut b, &mut eb);
        assert_eq!(sa, sb, "status at tick {i}");
        assert_eq!(a.log, b.log, "calls up to tick {i}");
        assert_eq!(ea.0, eb.0, "events at tick {i}");
        statuses.push(sa);
    }
    let (mut ea, mut eb) = (Events::default(), Events::default());
    xml.halt_with(&mut a, &mut ea);
    bt.halt_with(&mut b, &mut eb);
    assert_eq!(ea.0, eb.0, "events of the halt");
    statuses
}

#[test]
fn the_main_tree_and_its_subtree_load_as_their_bt_text() {
    let mut xml = DynTree::load_xml(GUARD_XML, &registry()).unwrap();
    let mut bt = DynTree::load(GUARD_BT, &registry()).unwrap();
    let shapes = |t: &DynTree<Blackboard>| t.nodes().iter().map(shape).collect::<Vec<_>>();
    assert_eq!(shapes(&xml), shapes(&bt));
    assert_eq!(xml.nodes()[0].tree, "Guard");
    assert_eq!(xml.node_count(), 14);

    let statuses = step_together(&mut xml, &mut bt, 6, |i, b| {
        // Quiet, then a noise investigated at the second try, then tired.
        b.noise = i == 2 || i == 4;
        b.fails = u32::from(i == 2);
        b.tired = i == 4;
        b.next_point = i as i64;
    });
    assert_eq!(statuses, [R, R, S, R, R, R]);
}

#[test]
fn memory_repetition_and_forced_results_load_as_their_bt_text() {
    let mut xml = DynTree::load_xml(SHIFT_XML, &registry()).unwrap();
    let mut bt = DynTree::load(SHIFT_BT, &registry()).unwrap();
    let shapes = |t: &DynTree<Blackboard>| t.nodes().iter().map(shape).collect::<Vec<_>>();
    assert_eq!(shapes(&xml), shapes(&bt));
    let statuses = step_together(&mut xml, &mut bt, 4, |i, b| {
        // The first `work` runs a tick; tiredness ends the shift, which
        // starts over.
        b.work = if i == 0 { vec![R] } else { vec![] };
        b.tired = i == 2;
    });
    assert_eq!(statuses, [R, R, F, R]);
}

#[test]
fn nodes_have_the_lines_of_their_elements() {
    let tree = DynTree::load_xml(GUARD_XML, &registry()).unwrap();
    let line_of = |label: &str| {
        let n = tree.nodes().iter().find(|n| n.label == label);
        let n = n.unwrap_or_else(|| panic!("{label} in {:#?}", tree.nodes()));
        n.line
    };
    assert_eq!(line_of("reactive_fallback"), 10);
    assert_eq!(line_of("ctx.investigate()"), 17);
    assert_eq!(line_of("Patrol"), 24);
    assert_eq!(line_of("ctx.walk_to(ctx.next_point)"), 5);
}

#[test]
fn a_tree_is_chosen_by_its_id() {
    let mut tree = DynTree::load_xml_tree(GUARD_XML, "Patrol", &registry()).unwrap();
    assert_eq!(tree.nodes()[0].tree, "Patrol");
    assert_eq!(tree.node_count(), 3);
    let mut b = Blackboard {
        next_point: 7,
        ..Blackboard::default()
    };
    assert_eq!(tree.tick(&mut b), R);
    assert_eq!(b.log, ["walk_to 7"]);

    let e = DynTree::load_xml_tree(GUARD_XML, "Patrl", &registry()).unwrap_err();
    assert_eq!(
        e.messages(),
        [
            "the XML has no tree named `Patrl`; did you mean `Patrol`?\n  --> 1:1\n  |\n1 | <?xml version=\"1.0\"?>\n  | ^"
        ]
    );
}

#[test]
fn an_xml_error_reads_as_the_import_reports_it() {
    let xml = "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"A\">\n    <Precondition if=\"x\">\n      <Go/>\n    </Precondition>\n  </BehaviorTree>\n</root>\n";
    let import = bt_xml::import(xml).unwrap_err();
    assert_eq!(import.len(), 1);
    let e = DynTree::load_xml(xml, &registry())
        .unwrap_err()
        .in_file("a.xml");
    // The import's message at the import's line and column, as `btc check`
    // lays an error out.
    let expected = format!(
        "error: {}\n  --> a.xml:{}:{}\n  |\n3 |     <Precondition if=\"x\">\n  |     ^^^^^^^^^^^^^\n",
        import[0].message, import[0].line, import[0].column
    );
    assert_eq!(e.to_string(), expected);
    assert_eq!((import[0].line, import[0].column), (3, 5));

    let broken = "<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"A\">\n    <Sequence>\n  </BehaviorTree>\n</root>\n";
    let import = bt_xml::import(broken).unwrap_err();
    let e = DynTree::load_xml(broken, &registry()).unwrap_err();
    assert_eq!(e.errors().len(), import.len());
    assert!(e.messages()[0].starts_with(&import[0].message));
    assert!(
        e.messages()[0].contains(&format!("--> {}:{}", import[0].line, import[0].column)),
        "{e}"
    );
}

#[test]
fn a_missing_leaf_is_shown_at_its_element() {
    let registry = Registry::new()
        .condition("ctx.hears_noise()", |b: &Blackboard| b.noise)
        .condition("ctx.is_tired()", |b: &Blackboard| b.tired)
        .action("ctx.investigat()", |_: &mut Blackboard| S)
        .action(r#"ctx.say("all quiet")"#, |_: &mut Blackboard| S)
        .action("ctx.halted = true", |_: &mut Blackboard| ());
    let e = DynTree::load_xml(GUARD_XML, &registry).unwrap_err();
    let messages = e.messages();
    assert_eq!(messages.len(), 2, "{e}");
    assert_eq!(
        messages[0],
        "the registry has no action `ctx.walk_to(ctx.next_point)`; register it with `Registry::action`\n  --> 5:7\n  |\n5 |       <WalkTo target=\"{next_point}\" _onHalted=\"halted := true\"/>\n  |       ^^^^^^^"
    );
    assert_eq!(
        messages[1],
        "the registry has no action `ctx.investigate()`; did you mean `ctx.investigat()`?\n  --> 17:11\n   |\n17 |           <Investigate/>\n   |           ^^^^^^^^^^^^"
    );
}

#[test]
fn reload_xml_keeps_the_old_tree_on_an_error_and_halts_it_on_success() {
    let mut tree = DynTree::load_xml(GUARD_XML, &registry()).unwrap();
    let mut b = Blackboard::default();
    assert_eq!(tree.tick(&mut b), R);
    assert_eq!(b.log, ["hears_noise", "say", "walk_to 0"]);

    // Broken: the old tree runs on, its walk not halted.
    let broken = GUARD_XML.replace("</Fallback>", "");
    let e = tree.reload_xml(&broken, &mut b).unwrap_err();
    assert!(e.to_string().starts_with("error: "), "{e}");
    assert_eq!(tree.tick(&mut b), R);
    // The fallback resumes at its running subtree.
    assert_eq!(
        b.log,
        [
            "hears_noise",
            "say",
            "walk_to 0",
            "hears_noise",
            "walk_to 0"
        ]
    );

    // Good: the running walk is halted (its `_onHalted` runs), and the
    // new tree runs, its nodes at its own lines.
    b.log.clear();
    tree.reload_xml(SHIFT_XML, &mut b).unwrap();
    assert_eq!(b.log, ["halted"]);
    assert_eq!(tree.nodes()[0].tree, "Shift");
    assert_eq!(tree.nodes()[0].line, 3);
    b.work = vec![R];
    assert_eq!(tree.tick(&mut b), R);
    assert_eq!(b.log, ["halted", "work"]);
}
