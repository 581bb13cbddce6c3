//! Sequences and fallbacks: SEQ, SEQM, RSEQ, FB, RFB.

use crate::calls;
use crate::pair::Twin;
use crate::script::*;

bt::bt_file!("tests/semantics/trees/control.bt");
const TREES: &str = include_str!("trees/control.bt");

// SEQ-1: success moves on within the tick; all done returns S.
#[test]
fn seq_1_children_succeed_in_one_tick() {
    let mut t = Twin::<Seq3>::new(TREES);
    t.plan("a", &[S]).plan("b", &[S]).plan("c", &[S]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
    t.assert_plans_used();
}

// SEQ-1: a running child is resumed; earlier children are not ticked again.
#[test]
fn seq_1_resumes_at_the_running_child() {
    let mut t = Twin::<Seq3>::new(TREES);
    t.plan("a", &[S, S])
        .plan("b", &[R, R, S, S])
        .plan("c", &[S, F]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["b", "c"]);
    // TICK-3: completed, so the next tick starts from child 0.
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b", "c"]);
    t.assert_plans_used();
}

// SEQ-1: a failure returns F and the next tick starts again from child 0.
#[test]
fn seq_1_failure_restarts_from_the_first_child() {
    let mut t = Twin::<Seq3>::new(TREES);
    t.plan("a", &[S, S]).plan("b", &[R, F, S]).plan("c", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
}

// SEQ-1: a skipped child is passed over; all skipped returns K.
#[test]
fn seq_1_skipped_children() {
    let mut t = Twin::<Seq3>::new(TREES);
    t.plan("a", &[K, K]).plan("b", &[S, K]).plan("c", &[K, K]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), K);
    calls!(t, ["a", "b", "c"]);
}

// SEQ-2: a halted sequence starts again from child 0, and its running child is halted.
#[test]
fn seq_2_halt_restarts_from_the_first_child() {
    let mut t = Twin::<Seq3>::new(TREES);
    t.plan("a", &[S, S]).plan("b", &[R, S]).plan("c", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    t.halt();
    calls!(t, ["halt b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
}

// SEQM-1: on failure it keeps its place; the next activation re-ticks the failed child.
#[test]
fn seqm_1_failure_keeps_the_place() {
    let mut t = Twin::<SeqMem3>::new(TREES);
    t.plan("a", &[S, S])
        .plan("b", &[F, R, S, S])
        .plan("c", &[S, S]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["b", "c"]);
    // Completing every child brings it back to child 0.
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
    t.assert_plans_used();
}

// SEQM-2: a halted memory sequence keeps its place too.
#[test]
fn seqm_2_halt_keeps_the_place() {
    let mut t = Twin::<SeqMem3>::new(TREES);
    t.plan("a", &[S]).plan("b", &[R, R, S]).plan("c", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    t.halt();
    calls!(t, ["halt b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["b", "c"]);
}

// RSEQ-1: every tick starts at child 0; a later running child is resumed after them.
#[test]
fn rseq_1_rechecks_earlier_children_every_tick() {
    let mut t = Twin::<RSeq3>::new(TREES);
    t.plan("a", &[S, S, S])
        .plan("b", &[R, R, S])
        .plan("c", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
}

// RSEQ-1: an earlier child failing halts the running later child and returns F.
#[test]
fn rseq_1_failure_halts_the_running_child() {
    let mut t = Twin::<RSeq3>::new(TREES);
    t.plan("a", &[S, S, F, S])
        .plan("b", &[S, S, R])
        .plan("c", &[R, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "halt c"]);
    // Nothing is left running: the next activation starts afresh, no second halt.
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
}

// RSEQ-1, RSEQ-2: an earlier child returning R resets the other children:
// the later running child is halted after the earlier one is ticked.
#[test]
fn rseq_2_earlier_running_child_halts_the_later_one() {
    let mut t = Twin::<RSeq3>::new(TREES);
    t.plan("a", &[S, R, S]).plan("b", &[R, S]).plan("c", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "halt b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
    t.assert_plans_used();
}

// RSEQ-1: a running child that finished is not halted when a later child runs.
#[test]
fn rseq_1_finished_child_is_not_halted() {
    let mut t = Twin::<RSeq3>::new(TREES);
    t.plan("a", &[R, S]).plan("b", &[R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    t.halt();
    calls!(t, ["halt b"]);
}

// RSEQ-1: skipped children are passed over; all skipped returns K.
#[test]
fn rseq_1_all_skipped() {
    let mut t = Twin::<RSeq3>::new(TREES);
    t.plan("a", &[K, K]).plan("b", &[K, S]).plan("c", &[K, K]);
    assert_eq!(t.tick(), K);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
}

// FB-1: failure moves on within the tick; success returns S; all failed returns F.
#[test]
fn fb_1_mirror_of_sequence() {
    let mut t = Twin::<Fb3>::new(TREES);
    t.plan("a", &[F, F]).plan("b", &[S, R, F]).plan("c", &[F]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    // Resumes at the running child, not at child 0.
    assert_eq!(t.tick(), F);
    calls!(t, ["b", "c"]);
    t.assert_plans_used();
}

// FB-1: `selector` is the same node as `fallback`.
#[test]
fn fb_1_selector_is_fallback() {
    let mut t = Twin::<Selector2>::new(TREES);
    t.plan("x", &[S, F]).plan("a", &[F]);
    assert_eq!(t.tick(), S);
    calls!(t, ["x?"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["x?", "a"]);
    assert_eq!(Selector2::NODES[0].kind, bt::NodeKind::Fallback);
}

// FB-1: all skipped returns K; skipped children are passed over.
#[test]
fn fb_1_skipped() {
    let mut t = Twin::<Fb3>::new(TREES);
    t.plan("a", &[K, K]).plan("b", &[K, F]).plan("c", &[K, K]);
    assert_eq!(t.tick(), K);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b", "c"]);
}

// FB-2: a halted fallback starts again from child 0.
#[test]
fn fb_2_halt_restarts() {
    let mut t = Twin::<Fb3>::new(TREES);
    t.plan("a", &[F, F]).plan("b", &[R, S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    t.halt();
    calls!(t, ["halt b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b"]);
}

// RFB-1: every tick starts at child 0; an earlier success halts the running child.
#[test]
fn rfb_1_success_preempts_the_running_child() {
    let mut t = Twin::<RFb3>::new(TREES);
    t.plan("a", &[F, F, S, F])
        .plan("b", &[F, F, R])
        .plan("c", &[R, R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "halt c"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
}

// RFB-1: an earlier child returning R halts a later running one.
#[test]
fn rfb_1_earlier_running_child_halts_the_later_one() {
    let mut t = Twin::<RFb3>::new(TREES);
    t.plan("a", &[F, R, F]).plan("b", &[R, F]).plan("c", &[F]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "halt b"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b", "c"]);
}

// RFB-1: the running child ticked again and finishing is not halted, whether
// the node then ends with every child done or that child stops it.
#[test]
fn rfb_1_running_child_that_finishes_is_not_halted() {
    let mut t = Twin::<RFb3>::new(TREES);
    t.plan("a", &[F, F, F, F])
        .plan("b", &[R, F, R, S])
        .plan("c", &[F]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), F);
    calls!(t, ["a", "b", "c"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b"]);
    t.assert_plans_used();
}

// RSEQ-1: a running child ticked again and skipped is passed over, not
// halted ("reset it, go on").
#[test]
fn rseq_1_running_child_then_skipped_is_not_halted() {
    let mut t = Twin::<RSeq3>::new(TREES);
    t.plan("a", &[S, S]).plan("b", &[R, K]).plan("c", &[S]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    assert_eq!(t.tick(), S);
    calls!(t, ["a", "b", "c"]);
    t.assert_plans_used();
}

// RFB-1: all skipped returns K.
#[test]
fn rfb_1_all_skipped() {
    let mut t = Twin::<RFb3>::new(TREES);
    t.plan("a", &[K]).plan("b", &[K]).plan("c", &[K]);
    assert_eq!(t.tick(), K);
    calls!(t, ["a", "b", "c"]);
}

// STATUS-1: K reaches the parent but is never stored: the skipped child stays
// idle, so a halt afterwards halts only the child that is really running.
#[test]
fn status_1_skipped_is_not_stored() {
    let mut t = Twin::<Seq3>::new(TREES);
    t.plan("a", &[S, S]).plan("b", &[K, R]).plan("c", &[R]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b", "c"]);
    t.halt();
    calls!(t, ["halt c"]);
    assert_eq!(t.tick(), R);
    calls!(t, ["a", "b"]);
    t.halt();
    calls!(t, ["halt b"]);
}

/// A context for wide nodes: `hit(i)` is whether `i` is `hit`, and counts
/// the conditions checked.
#[derive(Default)]
pub struct Wide {
    pub hit: usize,
    pub checked: usize,
    pub halted: bool,
}

impl Wide {
    pub fn hit(&mut self, i: usize) -> bool {
        self.checked += 1;
        i == self.hit
    }
}

bt::bt! {
    /// 256 conditions, each holding unless it is `hit`: marks past `u8`,
    /// and no cursor (no child can run).
    tree WideConditions(c: Wide) {
        reactive_sequence {
            condition(!c.hit(0))
            condition(!c.hit(1))
            condition(!c.hit(2))
            condition(!c.hit(3))
            condition(!c.hit(4))
            condition(!c.hit(5))
            condition(!c.hit(6))
            condition(!c.hit(7))
            condition(!c.hit(8))
            condition(!c.hit(9))
            condition(!c.hit(10))
            condition(!c.hit(11))
            condition(!c.hit(12))
            condition(!c.hit(13))
            condition(!c.hit(14))
            condition(!c.hit(15))
            condition(!c.hit(16))
            condition(!c.hit(17))
            condition(!c.hit(18))
            condition(!c.hit(19))
            condition(!c.hit(20))
            condition(!c.hit(21))
            condition(!c.hit(22))
            condition(!c.hit(23))
            condition(!c.hit(24))
            condition(!c.hit(25))
            condition(!c.hit(26))
            condition(!c.hit(27))
            condition(!c.hit(28))
            condition(!c.hit(29))
            condition(!c.hit(30))
            condition(!c.hit(31))
            condition(!c.hit(32))
            condition(!c.hit(33))
            condition(!c.hit(34))
            condition(!c.hit(35))
            condition(!c.hit(36))
            condition(!c.hit(37))
            condition(!c.hit(38))
            condition(!c.hit(39))
            condition(!c.hit(40))
            condition(!c.hit(41))
            condition(!c.hit(42))
            condition(!c.hit(43))
            condition(!c.hit(44))
            condition(!c.hit(45))
            condition(!c.hit(46))
            condition(!c.hit(47))
            condition(!c.hit(48))
            condition(!c.hit(49))
            condition(!c.hit(50))
            condition(!c.hit(51))
            condition(!c.hit(52))
            condition(!c.hit(53))
            condition(!c.hit(54))
            condition(!c.hit(55))
            condition(!c.hit(56))
            condition(!c.hit(57))
            condition(!c.hit(58))
            condition(!c.hit(59))
            condition(!c.hit(60))
            condition(!c.hit(61))
            condition(!c.hit(62))
            condition(!c.hit(63))
            condition(!c.hit(64))
            condition(!c.hit(65))
            condition(!c.hit(66))
            condition(!c.hit(67))
            condition(!c.hit(68))
            condition(!c.hit(69))
            condition(!c.hit(70))
            condition(!c.hit(71))
            condition(!c.hit(72))
            condition(!c.hit(73))
            condition(!c.hit(74))
            condition(!c.hit(75))
            condition(!c.hit(76))
            condition(!c.hit(77))
            condition(!c.hit(78))
            condition(!c.hit(79))
            condition(!c.hit(80))
            condition(!c.hit(81))
            condition(!c.hit(82))
            condition(!c.hit(83))
            condition(!c.hit(84))
            condition(!c.hit(85))
            condition(!c.hit(86))
            condition(!c.hit(87))
            condition(!c.hit(88))
            condition(!c.hit(89))
            condition(!c.hit(90))
            condition(!c.hit(91))
            condition(!c.hit(92))
            condition(!c.hit(93))
            condition(!c.hit(94))
            condition(!c.hit(95))
            condition(!c.hit(96))
            condition(!c.hit(97))
            condition(!c.hit(98))
            condition(!c.hit(99))
            condition(!c.hit(100))
            condition(!c.hit(101))
            condition(!c.hit(102))
            condition(!c.hit(103))
            condition(!c.hit(104))
            condition(!c.hit(105))
            condition(!c.hit(106))
            condition(!c.hit(107))
            condition(!c.hit(108))
            condition(!c.hit(109))
            condition(!c.hit(110))
            condition(!c.hit(111))
            condition(!c.hit(112))
            condition(!c.hit(113))
            condition(!c.hit(114))
            condition(!c.hit(115))
            condition(!c.hit(116))
            condition(!c.hit(117))
            condition(!c.hit(118))
            condition(!c.hit(119))
            condition(!c.hit(120))
            condition(!c.hit(121))
            condition(!c.hit(122))
            condition(!c.hit(123))
            condition(!c.hit(124))
            condition(!c.hit(125))
            condition(!c.hit(126))
            condition(!c.hit(127))
            condition(!c.hit(128))
            condition(!c.hit(129))
            condition(!c.hit(130))
            condition(!c.hit(131))
            condition(!c.hit(132))
            condition(!c.hit(133))
            condition(!c.hit(134))
            condition(!c.hit(135))
            condition(!c.hit(136))
            condition(!c.hit(137))
            condition(!c.hit(138))
            condition(!c.hit(139))
            condition(!c.hit(140))
            condition(!c.hit(141))
            condition(!c.hit(142))
            condition(!c.hit(143))
            condition(!c.hit(144))
            condition(!c.hit(145))
            condition(!c.hit(146))
            condition(!c.hit(147))
            condition(!c.hit(148))
            condition(!c.hit(149))
            condition(!c.hit(150))
            condition(!c.hit(151))
            condition(!c.hit(152))
            condition(!c.hit(153))
            condition(!c.hit(154))
            condition(!c.hit(155))
            condition(!c.hit(156))
            condition(!c.hit(157))
            condition(!c.hit(158))
            condition(!c.hit(159))
            condition(!c.hit(160))
            condition(!c.hit(161))
            condition(!c.hit(162))
            condition(!c.hit(163))
            condition(!c.hit(164))
            condition(!c.hit(165))
            condition(!c.hit(166))
            condition(!c.hit(167))
            condition(!c.hit(168))
            condition(!c.hit(169))
            condition(!c.hit(170))
            condition(!c.hit(171))
            condition(!c.hit(172))
            condition(!c.hit(173))
            condition(!c.hit(174))
            condition(!c.hit(175))
            condition(!c.hit(176))
            condition(!c.hit(177))
            condition(!c.hit(178))
            condition(!c.hit(179))
            condition(!c.hit(180))
            condition(!c.hit(181))
            condition(!c.hit(182))
            condition(!c.hit(183))
            condition(!c.hit(184))
            condition(!c.hit(185))
            condition(!c.hit(186))
            condition(!c.hit(187))
            condition(!c.hit(188))
            condition(!c.hit(189))
            condition(!c.hit(190))
            condition(!c.hit(191))
            condition(!c.hit(192))
            condition(!c.hit(193))
            condition(!c.hit(194))
            condition(!c.hit(195))
            condition(!c.hit(196))
            condition(!c.hit(197))
            condition(!c.hit(198))
            condition(!c.hit(199))
            condition(!c.hit(200))
            condition(!c.hit(201))
            condition(!c.hit(202))
            condition(!c.hit(203))
            condition(!c.hit(204))
            condition(!c.hit(205))
            condition(!c.hit(206))
            condition(!c.hit(207))
            condition(!c.hit(208))
            condition(!c.hit(209))
            condition(!c.hit(210))
            condition(!c.hit(211))
            condition(!c.hit(212))
            condition(!c.hit(213))
            condition(!c.hit(214))
            condition(!c.hit(215))
            condition(!c.hit(216))
            condition(!c.hit(217))
            condition(!c.hit(218))
            condition(!c.hit(219))
            condition(!c.hit(220))
            condition(!c.hit(221))
            condition(!c.hit(222))
            condition(!c.hit(223))
            condition(!c.hit(224))
            condition(!c.hit(225))
            condition(!c.hit(226))
            condition(!c.hit(227))
            condition(!c.hit(228))
            condition(!c.hit(229))
            condition(!c.hit(230))
            condition(!c.hit(231))
            condition(!c.hit(232))
            condition(!c.hit(233))
            condition(!c.hit(234))
            condition(!c.hit(235))
            condition(!c.hit(236))
            condition(!c.hit(237))
            condition(!c.hit(238))
            condition(!c.hit(239))
            condition(!c.hit(240))
            condition(!c.hit(241))
            condition(!c.hit(242))
            condition(!c.hit(243))
            condition(!c.hit(244))
            condition(!c.hit(245))
            condition(!c.hit(246))
            condition(!c.hit(247))
            condition(!c.hit(248))
            condition(!c.hit(249))
            condition(!c.hit(250))
            condition(!c.hit(251))
            condition(!c.hit(252))
            condition(!c.hit(253))
            condition(!c.hit(254))
            condition(!c.hit(255))
        }
    }
    /// 255 conditions and an action that runs: marks past `u8`, with a cursor.
    tree WideRunning(c: Wide) {
        reactive_fallback {
            condition(c.hit(0))
            condition(c.hit(1))
            condition(c.hit(2))
            condition(c.hit(3))
            condition(c.hit(4))
            condition(c.hit(5))
            condition(c.hit(6))
            condition(c.hit(7))
            condition(c.hit(8))
            condition(c.hit(9))
            condition(c.hit(10))
            condition(c.hit(11))
            condition(c.hit(12))
            condition(c.hit(13))
            condition(c.hit(14))
            condition(c.hit(15))
            condition(c.hit(16))
            condition(c.hit(17))
            condition(c.hit(18))
            condition(c.hit(19))
            condition(c.hit(20))
            condition(c.hit(21))
            condition(c.hit(22))
            condition(c.hit(23))
            condition(c.hit(24))
            condition(c.hit(25))
            condition(c.hit(26))
            condition(c.hit(27))
            condition(c.hit(28))
            condition(c.hit(29))
            condition(c.hit(30))
            condition(c.hit(31))
            condition(c.hit(32))
            condition(c.hit(33))
            condition(c.hit(34))
            condition(c.hit(35))
            condition(c.hit(36))
            condition(c.hit(37))
            condition(c.hit(38))
            condition(c.hit(39))
            condition(c.hit(40))
            condition(c.hit(41))
            condition(c.hit(42))
            condition(c.hit(43))
            condition(c.hit(44))
            condition(c.hit(45))
            condition(c.hit(46))
            condition(c.hit(47))
            condition(c.hit(48))
            condition(c.hit(49))
            condition(c.hit(50))
            condition(c.hit(51))
            condition(c.hit(52))
            condition(c.hit(53))
            condition(c.hit(54))
            condition(c.hit(55))
            condition(c.hit(56))
            condition(c.hit(57))
            condition(c.hit(58))
            condition(c.hit(59))
            condition(c.hit(60))
            condition(c.hit(61))
            condition(c.hit(62))
            condition(c.hit(63))
            condition(c.hit(64))
            condition(c.hit(65))
            condition(c.hit(66))
            condition(c.hit(67))
            condition(c.hit(68))
            condition(c.hit(69))
            condition(c.hit(70))
            condition(c.hit(71))
            condition(c.hit(72))
            condition(c.hit(73))
            condition(c.hit(74))
            condition(c.hit(75))
            condition(c.hit(76))
            condition(c.hit(77))
            condition(c.hit(78))
            condition(c.hit(79))
            condition(c.hit(80))
            condition(c.hit(81))
            condition(c.hit(82))
            condition(c.hit(83))
            condition(c.hit(84))
            condition(c.hit(85))
            condition(c.hit(86))
            condition(c.hit(87))
            condition(c.hit(88))
            condition(c.hit(89))
            condition(c.hit(90))
            condition(c.hit(91))
            condition(c.hit(92))
            condition(c.hit(93))
            condition(c.hit(94))
            condition(c.hit(95))
            condition(c.hit(96))
            condition(c.hit(97))
            condition(c.hit(98))
            condition(c.hit(99))
            condition(c.hit(100))
            condition(c.hit(101))
            condition(c.hit(102))
            condition(c.hit(103))
            condition(c.hit(104))
            condition(c.hit(105))
            condition(c.hit(106))
            condition(c.hit(107))
            condition(c.hit(108))
            condition(c.hit(109))
            condition(c.hit(110))
            condition(c.hit(111))
            condition(c.hit(112))
            condition(c.hit(113))
            condition(c.hit(114))
            condition(c.hit(115))
            condition(c.hit(116))
            condition(c.hit(117))
            condition(c.hit(118))
            condition(c.hit(119))
            condition(c.hit(120))
            condition(c.hit(121))
            condition(c.hit(122))
            condition(c.hit(123))
            condition(c.hit(124))
            condition(c.hit(125))
            condition(c.hit(126))
            condition(c.hit(127))
            condition(c.hit(128))
            condition(c.hit(129))
            condition(c.hit(130))
            condition(c.hit(131))
            condition(c.hit(132))
            condition(c.hit(133))
            condition(c.hit(134))
            condition(c.hit(135))
            condition(c.hit(136))
            condition(c.hit(137))
            condition(c.hit(138))
            condition(c.hit(139))
            condition(c.hit(140))
            condition(c.hit(141))
            condition(c.hit(142))
            condition(c.hit(143))
            condition(c.hit(144))
            condition(c.hit(145))
            condition(c.hit(146))
            condition(c.hit(147))
            condition(c.hit(148))
            condition(c.hit(149))
            condition(c.hit(150))
            condition(c.hit(151))
            condition(c.hit(152))
            condition(c.hit(153))
            condition(c.hit(154))
            condition(c.hit(155))
            condition(c.hit(156))
            condition(c.hit(157))
            condition(c.hit(158))
            condition(c.hit(159))
            condition(c.hit(160))
            condition(c.hit(161))
            condition(c.hit(162))
            condition(c.hit(163))
            condition(c.hit(164))
            condition(c.hit(165))
            condition(c.hit(166))
            condition(c.hit(167))
            condition(c.hit(168))
            condition(c.hit(169))
            condition(c.hit(170))
            condition(c.hit(171))
            condition(c.hit(172))
            condition(c.hit(173))
            condition(c.hit(174))
            condition(c.hit(175))
            condition(c.hit(176))
            condition(c.hit(177))
            condition(c.hit(178))
            condition(c.hit(179))
            condition(c.hit(180))
            condition(c.hit(181))
            condition(c.hit(182))
            condition(c.hit(183))
            condition(c.hit(184))
            condition(c.hit(185))
            condition(c.hit(186))
            condition(c.hit(187))
            condition(c.hit(188))
            condition(c.hit(189))
            condition(c.hit(190))
            condition(c.hit(191))
            condition(c.hit(192))
            condition(c.hit(193))
            condition(c.hit(194))
            condition(c.hit(195))
            condition(c.hit(196))
            condition(c.hit(197))
            condition(c.hit(198))
            condition(c.hit(199))
            condition(c.hit(200))
            condition(c.hit(201))
            condition(c.hit(202))
            condition(c.hit(203))
            condition(c.hit(204))
            condition(c.hit(205))
            condition(c.hit(206))
            condition(c.hit(207))
            condition(c.hit(208))
            condition(c.hit(209))
            condition(c.hit(210))
            condition(c.hit(211))
            condition(c.hit(212))
            condition(c.hit(213))
            condition(c.hit(214))
            condition(c.hit(215))
            condition(c.hit(216))
            condition(c.hit(217))
            condition(c.hit(218))
            condition(c.hit(219))
            condition(c.hit(220))
            condition(c.hit(221))
            condition(c.hit(222))
            condition(c.hit(223))
            condition(c.hit(224))
            condition(c.hit(225))
            condition(c.hit(226))
            condition(c.hit(227))
            condition(c.hit(228))
            condition(c.hit(229))
            condition(c.hit(230))
            condition(c.hit(231))
            condition(c.hit(232))
            condition(c.hit(233))
            condition(c.hit(234))
            condition(c.hit(235))
            condition(c.hit(236))
            condition(c.hit(237))
            condition(c.hit(238))
            condition(c.hit(239))
            condition(c.hit(240))
            condition(c.hit(241))
            condition(c.hit(242))
            condition(c.hit(243))
            condition(c.hit(244))
            condition(c.hit(245))
            condition(c.hit(246))
            condition(c.hit(247))
            condition(c.hit(248))
            condition(c.hit(249))
            condition(c.hit(250))
            condition(c.hit(251))
            condition(c.hit(252))
            condition(c.hit(253))
            condition(c.hit(254))
            #[on_halted(c.halted = true)]
            action(bt::Status::Running)
        }
    }
}

// RSEQ-1 and RFB-1 with more children than a `u8` mark can name: the
// sequence stops at the condition that fails, the 256th; the fallback's
// running 256th child is halted when an earlier one succeeds.
#[test]
fn rseq_1_rfb_1_more_than_255_children() {
    let mut c = Wide {
        hit: usize::MAX,
        ..Wide::default()
    };
    assert_eq!(WideConditions::new().tick(&mut c), S);
    assert_eq!(c.checked, 256);
    c.hit = 255;
    assert_eq!(WideConditions::new().tick(&mut c), F);
    assert_eq!(c.checked, 512);
    let mut c = Wide {
        hit: usize::MAX,
        ..Wide::default()
    };
    let mut t = WideRunning::new();
    assert_eq!(t.tick(&mut c), R);
    assert_eq!((c.checked, c.halted), (255, false));
    c.hit = 254;
    assert_eq!(t.tick(&mut c), S);
    assert_eq!((c.checked, c.halted), (510, true));
}
