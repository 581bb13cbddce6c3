//! The tree's state fields: only what each node must remember between
//! ticks, each slot compiled out (zero-sized) when its node cannot run.

use super::Emitter;
use crate::crate_path::PRIVATE;
use crate::lower::Runs;

use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};

/// The suffix of a node's flag saying its child is running, for nodes whose
/// own state cannot say (a `sequence_with_memory` that yields, `repeat`,
/// `retry`, `keep_running_until_failure`).
pub(super) const CHILD_RUNNING: &str = "child_running";

/// The field that says the root is running, for a root whose own state
/// cannot say.
pub(super) fn root_running() -> Ident {
    format_ident!("running")
}

/// The suffix of a guarded node's flag saying it is running under its
/// guards (GUARD-2 re-checks only `while_` then).
pub(super) const GUARDED_RUNNING: &str = "guarded_running";

/// One field of the state struct.
pub(super) struct Field {
    pub name: Ident,
    pub ty: TokenStream,
    pub init: TokenStream,
    /// Whether the field can hold state while its node is idle and a halt
    /// clears it, so halting the tree resets it even when the node is not
    /// running (TICK-4): a `repeat` or `retry` count kept since a skip.
    pub held_while_idle: bool,
    /// Whose type the field has, which decides what the tree's standard
    /// impls ask of it.
    pub kind: FieldKind,
}

/// Whose type a state field has.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum FieldKind {
    /// The runtime's: plain data with an idle value, every standard trait.
    Runtime,
    /// A task slot: the tree has a standard trait where its task does.
    Task,
    /// A subtree's state: likewise, where the subtree does.
    Subtree,
}

impl Field {
    /// A slot that exists only when `gate` holds.
    pub(super) fn slot(name: Ident, int: TokenStream, gate: TokenStream) -> Field {
        // A literal needs no braces (and would draw `unused_braces`).
        let gate = match gate.to_string().as_str() {
            "true" | "false" => gate,
            _ => quote!({ #gate }),
        };
        Field {
            name,
            ty: quote!(#PRIVATE::Slot<#int, #gate>),
            init: quote!(#PRIVATE::idle()),
            held_while_idle: false,
            kind: FieldKind::Runtime,
        }
    }

    pub(super) fn plain(name: Ident, ty: TokenStream, init: TokenStream) -> Field {
        Field {
            name,
            ty,
            init,
            held_while_idle: false,
            kind: FieldKind::Runtime,
        }
    }

    /// The field with a type of `kind`.
    pub(super) fn of_kind(self, kind: FieldKind) -> Field {
        Field { kind, ..self }
    }

    pub(super) fn held_while_idle(self) -> Field {
        Field {
            held_while_idle: true,
            ..self
        }
    }
}

/// The smallest unsigned integer with at least `bits` bits.
pub(super) fn mask_type(bits: usize) -> TokenStream {
    match bits {
        0..=8 => quote!(u8),
        9..=16 => quote!(u16),
        17..=32 => quote!(u32),
        33..=64 => quote!(u64),
        _ => quote!(u128),
    }
}

/// The smallest unsigned integer that holds `n`.
pub(super) fn count_type(n: u64) -> TokenStream {
    if n <= u64::from(u8::MAX) {
        quote!(u8)
    } else if n <= u64::from(u16::MAX) {
        quote!(u16)
    } else if n <= u64::from(u32::MAX) {
        quote!(u32)
    } else {
        quote!(u64)
    }
}

impl Emitter<'_> {
    /// The main state field of node `id`, named after its kind.
    pub(super) fn field(&self, id: usize) -> Ident {
        let kind = super::kind_of(&self.node(id).kind).keyword();
        format_ident!("{}_{}", kind, id)
    }

    /// A second field of node `id`: `{field}_{what}`.
    pub(super) fn field_of(&self, id: usize, what: &str) -> Ident {
        format_ident!("{}_{}", self.field(id), what)
    }

    /// Each state field with its type and idle value, worked out once: the
    /// struct, `new` and the tree's halt all read them.
    pub(super) fn fields(&self) -> &[Field] {
        self.fields.get_or_init(|| self.compute_fields())
    }

    fn compute_fields(&self) -> Vec<Field> {
        let mut out = Vec::new();
        if self.root_runs() && self.root_state().is_none() {
            out.push(Field::slot(root_running(), quote!(bool), self.gate(0)));
        }
        for node in &self.tree.nodes {
            let id = node.id;
            let runs = node.runs != Runs::Never;
            out.extend(self.kind_fields(id));
            if node.hooks.has_guards() && runs {
                out.push(Field::slot(
                    self.field_of(id, GUARDED_RUNNING),
                    quote!(bool),
                    self.gate(id),
                ));
            }
        }
        out
    }
}
