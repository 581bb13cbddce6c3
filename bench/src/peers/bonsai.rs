//! The seed's tree in `bonsai-bt` 0.14.0.
//!
//! Conditions and actions are variants of one action enum; the tree is a
//! `Behavior` of `Select` / `Sequence` / `Action` nodes mirroring the seed's
//! `build_bt`. The agent is lent to the closure that `BT::tick` calls for
//! every `Action` leaf it reaches (the crate's own examples pass state this
//! way; the blackboard is unused, `()`).
//!
//! Every tick of this tree finishes (no leaf ever returns `Running`), and a
//! finished `BT` refuses further ticks (`tick` returns `None`) until
//! `reset_bt`, which rebuilds the whole execution state from a clone of the
//! initial `Behavior`. So each decision is one tick plus one reset.

use bonsai_bt::{
    Action, ActionArgs, BT, Behavior, Event, Failure, Float, Select, Sequence, Status, Success,
    UpdateArgs,
};

use crate::scenarios::seed::{Agent, Decision};

/// The leaves of the seed's tree: three conditions and one action.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Explore {
    /// Succeeds if an unknown area has been detected.
    UnknownAreaDetected,
    /// Succeeds if a teammate is nearby.
    TeammateNearby,
    /// Succeeds if the model's confidence is above the threshold.
    ConfidenceAbove(Float),
    /// Records the decision; always succeeds.
    Decide(Decision),
}

/// The seed's `build_bt`, as a bonsai `Behavior`.
pub fn behavior() -> Behavior<Explore> {
    use Decision::{CollaborativeDetailed, CollaborativeRiskReduction, Patrol, Solo};
    use Explore::{ConfidenceAbove, Decide, TeammateNearby, UnknownAreaDetected};
    Select(vec![
        Sequence(vec![
            Action(UnknownAreaDetected),
            Select(vec![
                Sequence(vec![
                    Action(TeammateNearby),
                    Action(ConfidenceAbove(0.7)),
                    Action(Decide(CollaborativeDetailed)),
                ]),
                Sequence(vec![
                    Action(TeammateNearby),
                    Action(Decide(CollaborativeRiskReduction)),
                ]),
                Action(Decide(Solo)),
            ]),
        ]),
        Action(Decide(Patrol)),
    ])
}

/// Runs one leaf on the agent: what the closure given to `BT::tick` does.
#[inline]
fn run(args: ActionArgs<Event, Explore>, agent: &mut Agent) -> (Status, Float) {
    let ok = match *args.action {
        Explore::UnknownAreaDetected => agent.unknown_area_detected,
        Explore::TeammateNearby => agent.teammate_nearby,
        Explore::ConfidenceAbove(threshold) => agent.model_confidence > threshold,
        Explore::Decide(d) => {
            agent.decide(d);
            true
        }
    };
    // Leaves finish at once: they consume none of the tick's time.
    (if ok { Success } else { Failure }, args.dt)
}

/// The seed's tree as a bonsai `BT`, built once. (No `Debug`: bonsai's
/// `Event` has none.)
#[derive(Clone)]
pub struct SeedBonsai {
    bt: BT<Explore, ()>,
    event: Event,
}

impl SeedBonsai {
    /// Builds the tree.
    pub fn new() -> Self {
        SeedBonsai {
            bt: BT::new(behavior(), ()),
            event: UpdateArgs { dt: 0.0 }.into(),
        }
    }

    /// Ticks the tree once on `agent`, leaving its decision in
    /// `agent.decision`, then resets the finished tree for the next decision.
    #[inline]
    pub fn decide(&mut self, agent: &mut Agent) {
        let (status, _dt) = self
            .bt
            .tick(&self.event, &mut |args, _: &mut ()| run(args, agent))
            .expect("the tree is reset after every finished tick");
        debug_assert_eq!(status, Success);
        if self.bt.is_finished() {
            self.bt.reset_bt();
        }
    }
}

impl Default for SeedBonsai {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::SeedBonsai;
    use crate::peers::check;

    #[test]
    fn decides_as_if_then_on_the_inputs() {
        let mut peer = SeedBonsai::new();
        check::same_as_if_then(&check::inputs(), |a| peer.decide(a));
    }

    #[test]
    fn decides_as_if_then_on_the_grid() {
        let mut peer = SeedBonsai::new();
        // Twice over, so every grid point is also decided by a tree that has
        // already been ticked and reset.
        let grid = check::grid();
        check::same_as_if_then(&grid, |a| peer.decide(a));
        check::same_as_if_then(&grid, |a| peer.decide(a));
    }

    #[test]
    fn every_tick_finishes_and_is_reset() {
        let mut peer = SeedBonsai::new();
        for mut agent in check::grid() {
            peer.decide(&mut agent);
            assert!(!peer.bt.is_finished());
        }
    }
}
