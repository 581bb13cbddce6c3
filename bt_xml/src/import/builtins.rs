//! BehaviorTree.CPP 4.10's built-in nodes, and what each becomes.

/// What a built-in node ID maps to.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Builtin {
    /// A control node without parameters, with its DSL keyword.
    Control(&'static str),
    /// `Parallel`.
    Parallel,
    /// `ParallelAll`.
    ParallelAll,
    /// `IfThenElse` or `WhileDoElse`, with its keyword.
    Conditional(&'static str),
    /// `Switch2` to `Switch6`: the number of cases.
    Switch(usize),
    /// A decorator without parameters, with its keyword.
    Decorator(&'static str),
    /// `Repeat`.
    Repeat,
    /// `RetryUntilSuccessful`.
    Retry,
    /// `RunOnce`.
    RunOnce,
    /// `Delay`.
    Delay,
    /// `Timeout`.
    Timeout,
    /// `AlwaysSuccess` or `AlwaysFailure`, with its keyword.
    Leaf(&'static str),
    /// `Sleep`.
    Sleep,
    /// `Script`.
    Script,
    /// `ScriptCondition`.
    ScriptCondition,
    /// A node the DSL has no equivalent for, with the reason.
    Unsupported(&'static str),
}

/// Every name [`builtin`] knows, for "did you mean" suggestions.
pub const NAMES: &[&str] = &[
    "Sequence",
    "SequenceWithMemory",
    "ReactiveSequence",
    "Fallback",
    "ReactiveFallback",
    "Parallel",
    "ParallelAll",
    "IfThenElse",
    "WhileDoElse",
    "Switch2",
    "Switch3",
    "Switch4",
    "Switch5",
    "Switch6",
    "Inverter",
    "ForceSuccess",
    "ForceFailure",
    "Repeat",
    "RetryUntilSuccessful",
    "KeepRunningUntilFailure",
    "RunOnce",
    "Delay",
    "Timeout",
    "AlwaysSuccess",
    "AlwaysFailure",
    "Sleep",
    "Script",
    "ScriptCondition",
    "SubTree",
];

/// The built-in node called `id`, if there is one.
pub fn builtin(id: &str) -> Option<Builtin> {
    use Builtin::*;
    Some(match id {
        "Sequence" => Control("sequence"),
        "SequenceWithMemory" => Control("sequence_with_memory"),
        "ReactiveSequence" => Control("reactive_sequence"),
        "Fallback" => Control("fallback"),
        "ReactiveFallback" => Control("reactive_fallback"),
        "Parallel" => Parallel,
        "ParallelAll" => ParallelAll,
        "IfThenElse" => Conditional("if_then_else"),
        "WhileDoElse" => Conditional("while_do_else"),
        "Switch2" => Switch(2),
        "Switch3" => Switch(3),
        "Switch4" => Switch(4),
        "Switch5" => Switch(5),
        "Switch6" => Switch(6),
        "Inverter" => Decorator("inverter"),
        "ForceSuccess" => Decorator("force_success"),
        "ForceFailure" => Decorator("force_failure"),
        "KeepRunningUntilFailure" => Decorator("keep_running_until_failure"),
        "Repeat" => Repeat,
        "RetryUntilSuccessful" => Retry,
        "RunOnce" => RunOnce,
        "Delay" => Delay,
        "Timeout" => Timeout,
        "AlwaysSuccess" => Leaf("always_success"),
        "AlwaysFailure" => Leaf("always_failure"),
        "Sleep" => Sleep,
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
