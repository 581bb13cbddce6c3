use core::fmt;

/// The result of ticking a node (semantics STATUS-1).
///
/// `Skipped` is returned to the parent but never stored: a skipped node
/// stays idle.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Status {
    /// The node finished and achieved its goal.
    Success,
    /// The node finished and did not achieve its goal.
    Failure,
    /// The node has not finished; tick it again.
    Running,
    /// The node was not executed (a guard skipped it).
    Skipped,
}

/// The wire code of a node that is idle (semantics STATUS-2).
pub const IDLE_WIRE_CODE: u8 = 0;

impl Status {
    /// BehaviorTree.CPP's numeric code, used by its logs and tools
    /// (semantics STATUS-2): idle 0, running 1, success 2, failure 3, skipped 4.
    #[inline]
    pub const fn wire_code(self) -> u8 {
        match self {
            Status::Running => 1,
            Status::Success => 2,
            Status::Failure => 3,
            Status::Skipped => 4,
        }
    }

    /// The status for a wire code, or `None` for idle (0) and unknown codes.
    #[inline]
    pub const fn from_wire_code(code: u8) -> Option<Status> {
        match code {
            1 => Some(Status::Running),
            2 => Some(Status::Success),
            3 => Some(Status::Failure),
            4 => Some(Status::Skipped),
            _ => None,
        }
    }

    /// True for `Success` and `Failure`: the node finished.
    #[inline]
    pub const fn is_completed(self) -> bool {
        matches!(self, Status::Success | Status::Failure)
    }

    /// True for `Success`.
    #[inline]
    pub const fn is_success(self) -> bool {
        matches!(self, Status::Success)
    }

    /// True for `Failure`.
    #[inline]
    pub const fn is_failure(self) -> bool {
        matches!(self, Status::Failure)
    }

    /// True for `Running`.
    #[inline]
    pub const fn is_running(self) -> bool {
        matches!(self, Status::Running)
    }

    /// The name BehaviorTree.CPP prints for this status.
    pub const fn as_str(self) -> &'static str {
        match self {
            Status::Success => "SUCCESS",
            Status::Failure => "FAILURE",
            Status::Running => "RUNNING",
            Status::Skipped => "SKIPPED",
        }
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(self.as_str())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // STATUS-2: the wire codes BT.CPP tools read.
    #[test]
    fn wire_codes_match_behaviortree_cpp() {
        let all = [
            Status::Running,
            Status::Success,
            Status::Failure,
            Status::Skipped,
        ];
        let codes: [u8; 4] = all.map(Status::wire_code);
        assert_eq!(codes, [1, 2, 3, 4]);
        for s in all {
            assert_eq!(Status::from_wire_code(s.wire_code()), Some(s));
        }
        assert_eq!(Status::from_wire_code(IDLE_WIRE_CODE), None);
        assert_eq!(Status::from_wire_code(9), None);
    }

    #[test]
    fn completion_predicates() {
        assert!(Status::Success.is_completed() && Status::Failure.is_completed());
        assert!(!Status::Running.is_completed() && !Status::Skipped.is_completed());
        assert!(Status::Running.is_running() && !Status::Success.is_running());
    }
}
