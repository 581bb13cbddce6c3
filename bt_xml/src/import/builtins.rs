//! BehaviorTree.CPP 4.10's built-in nodes, and what each becomes.

/// What a built-in node ID maps to.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Builtin {
    /// A kind of the catalogue: its entry says its DSL keyword, its
    /// parameters and their BT.CPP ports, and its children.
    Kind(&'static bt_nodes::KindInfo),
    /// `Switch2` to `Switch6`: the number of cases.
    Switch(usize),
    /// `Script`.
    Script,
    /// `ScriptCondition`.
    ScriptCondition,
    /// A node the DSL has no equivalent for, with the reason.
    Unsupported(&'static str),
}

/// The IDs BT.CPP has besides the catalogue's element names.
const OTHERS: &[&str] = &[
    "Switch2",
    "Switch3",
    "Switch4",
    "Switch5",
    "Switch6",
    "Script",
    "ScriptCondition",
];

/// The catalogue's kinds that a BT.CPP element names directly: not the
/// user's leaves, whose elements are their own IDs, nor `Switch`, whose
/// elements say the number of cases.
fn catalogued(id: &str) -> Option<&'static bt_nodes::KindInfo> {
    use bt_nodes::NodeKind as K;
    bt_nodes::KINDS.iter().find(|k| {
        k.btcpp == id && !matches!(k.kind, K::Condition | K::Action | K::Task | K::Switch)
    })
}

/// Every name [`builtin`] knows, for "did you mean" suggestions.
pub fn names() -> Vec<&'static str> {
    bt_nodes::KINDS
        .iter()
        .filter(|k| catalogued(k.btcpp).is_some())
        .map(|k| k.btcpp)
        .chain(OTHERS.iter().copied())
        .collect()
}

/// The built-in node called `id`, if there is one.
pub fn builtin(id: &str) -> Option<Builtin> {
    match catalogued(id) {
        // A subtree is its own element, read elsewhere.
        Some(k) if k.family == bt_nodes::Family::Subtree => None,
        Some(k) => Some(Builtin::Kind(k)),
        None => uncatalogued(id),
    }
}

/// The built-in IDs outside the catalogue: the `SwitchN` and script nodes,
/// and the nodes the DSL lacks, each with why.
fn uncatalogued(id: &str) -> Option<Builtin> {
    use Builtin::*;
    Some(match id {
        "Switch2" => Switch(2),
        "Switch3" => Switch(3),
        "Switch4" => Switch(4),
        "Switch5" => Switch(5),
        "Switch6" => Switch(6),
        "Script" => Script,
        "ScriptCondition" => ScriptCondition,
        "Precondition" => Unsupported(
            "`Precondition` has no DSL equivalent; use `_skipIf`, `_successIf` or `_failureIf` on the child",
        ),
        "SetBlackboard" => Unsupported(
            "`SetBlackboard` has no DSL equivalent; use `<Script code=\"key := value\"/>`",
        ),
        "UnsetBlackboard" | "WasEntryUpdated" | "SkipUnlessUpdated" | "WaitValueUpdate"
        | "EntryUpdated" => Unsupported(
            "blackboard entry bookkeeping has no DSL equivalent: the blackboard is a Rust struct whose fields always exist",
        ),
        "LoopInt" | "LoopDouble" | "LoopString" | "LoopBool" | "PopFromQueueInt"
        | "PopFromQueueDouble" | "PopFromQueueString" | "PopFromQueueBool" | "QueueSizeInt"
        | "QueueSizeDouble" | "QueueSizeString" | "QueueSizeBool" => Unsupported(
            "queue nodes have no DSL equivalent; write the loop as an action over a Rust collection",
        ),
        "ManualSelector" | "TryCatch" => Unsupported("this control node has no DSL equivalent"),
        "SequenceStar" => {
            Unsupported("`SequenceStar` is BT.CPP 3; in version 4 it is `SequenceWithMemory`")
        }
        "RetryUntilSuccesful" => Unsupported(
            "`RetryUntilSuccesful` is BT.CPP 3's spelling; version 4 writes `RetryUntilSuccessful`",
        ),
        "SubTreePlus" => {
            Unsupported("`SubTreePlus` is BT.CPP 3; version 4 writes `<SubTree ID=\"..\"/>`")
        }
        "BlackboardCheckInt"
        | "BlackboardCheckDouble"
        | "BlackboardCheckString"
        | "BlackboardCheckBool" => Unsupported(
            "`BlackboardCheck*` is BT.CPP 3; use a `_skipIf`, `_successIf` or `_failureIf` script",
        ),
        _ => return None,
    })
}
