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

    /// What node `id` does when ticked, without its guards or hooks: the
    /// families written as statements and a status give their [`Body`],
    /// the others one block.
    pub(super) fn kind_tick(&self, id: usize) -> Body {
        match &self.node(id).kind {
            Kind::Control(c) => match *c {
                Control::Sequence => self.sequence(id, true),
                Control::Fallback => self.sequence(id, false),
                Control::SequenceWithMemory => self.sequence_with_memory(id),
                Control::ReactiveSequence => self.reactive(id, true),
                Control::ReactiveFallback => self.reactive(id, false),
                Control::Parallel {
                    success,
                    failure,
                    success_relative,
                } => self.parallel(id, success, failure, success_relative),
                Control::ParallelAll { max_failures } => self.parallel_all(id, max_failures),
                Control::IfThenElse => Body::block(self.if_then_else(id)),
                Control::WhileDoElse => Body::block(self.while_do_else(id)),
            },
            Kind::Decorator(d) => Body::block(self.decorator(id, *d)),
            Kind::Switch { expr, patterns } => Body::block(self.switch(id, expr, patterns)),
            Kind::Custom { .. } => Body::block(self.custom_tick(id)),
            _ => Body::block(self.leaf(id)),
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
