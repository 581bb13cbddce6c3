//! One emitter per family of node kinds. Each family's file owns its
//! kinds' state fields, their tick and their halt; this module only
//! dispatches on the kind. A new kind is one more arm in each of the three
//! functions below, and its code in its family's file.

mod branching;
mod custom;
mod decorators;
mod leaves;
mod parallel;
mod sequences;

use super::Emitter;
use super::state::Field;
use super::tick::Body;
use crate::lower::Kind;
use bt_grammar::Control;
use proc_macro2::TokenStream;

impl Emitter<'_> {
    /// The state fields node `id`'s kind keeps between ticks (guards add
    /// their own flag, whatever the kind).
    pub(super) fn kind_fields(&self, id: usize) -> Vec<Field> {
        match &self.node(id).kind {
            Kind::Control(Control::Parallel { .. } | Control::ParallelAll { .. }) => {
                self.parallel_fields(id)
            }
            Kind::Control(Control::IfThenElse | Control::WhileDoElse) | Kind::Switch { .. } => {
                self.branching_fields(id)
            }
            Kind::Control(c) => self.sequence_fields(id, *c),
            Kind::Decorator(d) => self.decorator_fields(id, *d),
            Kind::Custom { .. } => self.custom_fields(id),
            _ => self.leaf_fields(id),
        }
    }

    /// What node `id` does when ticked, without its guards or hooks.
    pub(super) fn kind_tick(&self, id: usize) -> TokenStream {
        match &self.node(id).kind {
            Kind::Control(c) => match *c {
                Control::Sequence
                | Control::Fallback
                | Control::SequenceWithMemory
                | Control::Parallel { .. }
                | Control::ParallelAll { .. } => {
                    unreachable!("a flat body: kind_body")
                }
                Control::ReactiveSequence => self.reactive(id, true),
                Control::ReactiveFallback => self.reactive(id, false),
                Control::IfThenElse => self.if_then_else(id),
                Control::WhileDoElse => self.while_do_else(id),
            },
            Kind::Decorator(d) => self.decorator(id, *d),
            Kind::Switch { expr, patterns } => self.switch(id, expr, patterns),
            Kind::Custom { .. } => self.custom_tick(id),
            _ => self.leaf(id),
        }
    }

    /// What node `id` does when ticked as a flat [`Body`], for the kinds
    /// written that way; the others are one block, from [`Self::kind_tick`].
    pub(super) fn kind_body(&self, id: usize) -> Option<Body> {
        match &self.node(id).kind {
            Kind::Control(Control::Sequence) => Some(self.sequence(id, true)),
            Kind::Control(Control::Fallback) => Some(self.sequence(id, false)),
            Kind::Control(Control::SequenceWithMemory) => Some(self.sequence_with_memory(id)),
            Kind::Control(Control::Parallel {
                success,
                failure,
                success_relative,
            }) => Some(self.parallel(id, *success, *failure, *success_relative)),
            Kind::Control(Control::ParallelAll { max_failures }) => {
                Some(self.parallel_all(id, *max_failures))
            }

            _ => None,
        }
    }

    /// Whether node `id`'s state is a cursor (the running child plus one, 0
    /// when idle), which also says whether the node is running: sequences,
    /// fallbacks, reactive nodes and `switch`.
    pub(super) fn has_cursor(&self, id: usize) -> bool {
        matches!(
            self.node(id).kind,
            Kind::Control(
                Control::Sequence
                    | Control::Fallback
                    | Control::ReactiveSequence
                    | Control::ReactiveFallback
            ) | Kind::Switch { .. }
        )
    }

    /// What halting node `id` does to its children and its own state.
    pub(super) fn kind_halt(&self, id: usize) -> TokenStream {
        match &self.node(id).kind {
            Kind::Control(Control::Parallel { .. } | Control::ParallelAll { .. }) => {
                self.halt_parallel(id)
            }
            Kind::Control(Control::IfThenElse) => self.halt_if_then_else(id),
            Kind::Control(Control::WhileDoElse) => self.halt_while_do_else(id),
            // SEQM-2: keeps its place.
            Kind::Control(Control::SequenceWithMemory) => self.halt_sequence_with_memory(id),
            _ if self.has_cursor(id) => self.halt_cursor(id),
            Kind::Decorator(d) => self.halt_decorator(id, *d),
            Kind::Custom { .. } => self.halt_custom(id),
            _ => self.halt_leaf(id),
        }
    }
}
