//! BehaviorTree.CPP v4 XML to and from the `bt` DSL, so trees can move
//! between BT.CPP, Groot2 and compiled Rust.
//!
//! ```
//! let xml = r#"
//! <root BTCPP_format="4" main_tree_to_execute="MainTree">
//!   <BehaviorTree ID="MainTree">
//!     <Sequence name="root_sequence">
//!       <CheckBattery/>
//!       <SaySomething message="hello"/>
//!     </Sequence>
//!   </BehaviorTree>
//!   <TreeNodesModel>
//!     <Condition ID="CheckBattery"/>
//!     <Action ID="SaySomething">
//!       <input_port name="message" type="std::string"/>
//!     </Action>
//!   </TreeNodesModel>
//! </root>"#;
//! let imported = bt_xml::import(xml).unwrap();
//! assert!(imported.bt.contains(r#""root_sequence": sequence {"#));
//! assert!(imported.bt.contains("condition(ctx.check_battery())"));
//! assert!(imported.bt.contains(r#"action(ctx.say_something(/* message: std::string */ "hello"))"#));
//! assert!(imported.rust.contains("fn say_something(&mut self, message: &str) -> bt::Status;"));
//!
//! // The DSL text parses, and exports back to the same tree.
//! let parsed = bt_grammar::parse(&imported.bt);
//! assert!(parsed.errors.is_empty());
//! let again = bt_xml::export(&parsed.file, &imported.bt).unwrap();
//! assert!(again.contains(r#"<Sequence name="root_sequence">"#));
//! assert!(again.contains(r#"<SaySomething message="hello"/>"#));
//! ```
//!
//! # Import
//!
//! [`import`](fn@import) reads a `<root BTCPP_format="4">` document and writes two
//! texts ([`Imported`]): a `.bt` file with one `pub tree` per
//! `<BehaviorTree>` (the main tree first), and the Rust those trees need.
//! The names are [`ImportOptions`]', by default: every tree binds the
//! context as `ctx` and takes a context struct `Blackboard`, which has one
//! field per blackboard key; a trait `Leaves` has one method per condition
//! or action ID, its snake_case (`OpenDoor` → `open_door`, kept as written
//! when the conversion would not give the ID back, as `HTTPGet`). Conditions
//! return `bool` (and take `&self` unless they write a port), actions
//! `bt::Status`. Implement `Leaves` for `Blackboard`, with whatever fields
//! your leaves need added, and compile the trees with `bt::bt_file!`.
//!
//! Leaves become method calls with their ports as arguments, in the
//! model's order, each after a comment that keeps the port's name and model
//! type for export: `action(ctx.move_base(/* goal: Pose2D */ ctx.goal.clone()))`.
//! A literal becomes a Rust literal of the port's type (`int` and the other
//! integers → `i64` or `u64`, `double` → `f64`, `bool`, `std::string` and
//! untyped → `&str`, any other type `T` → `"text".into()`, which needs
//! `From<&str>` as BT.CPP needs `convertFromString`). A `{key}` is the
//! field: `ctx.key` for numbers and booleans, `&ctx.key` or
//! `&ctx.key.clone()` for strings, `ctx.key.clone()` for other types. Output
//! ports cannot borrow a field while the method borrows the context, so they
//! take an accessor, `|b| &mut b.key`, of type `Output<T>`
//! (`fn(&mut Blackboard) -> &mut T`): the method writes `*key(self) = value`.
//! Types come from `<TreeNodesModel>`; a key takes its port's type, else
//! the type a `<SubTree ID="Tree">` entry gives it as a port of its tree
//! (where export declares a switch's key), scripts hint at the rest, and
//! what stays open is a `String`. The comment is
//! `/* name */` for an untyped port given a key, `/* name: _ */` for one
//! given a literal (export would otherwise type it by the literal), and
//! `/* name: inout T */` for an `<inout_port>`.
//!
//! | BT.CPP 4.10 | DSL |
//! | --- | --- |
//! | `Sequence`, `SequenceWithMemory`, `ReactiveSequence`, `Fallback`, `ReactiveFallback` | `sequence`, `sequence_with_memory`, `reactive_sequence`, `fallback`, `reactive_fallback` |
//! | `Parallel success_count failure_count`, `ParallelAll max_failures` | `parallel(success = S, failure = F)`, `parallel_all(max_failures = M)` |
//! | `IfThenElse`, `WhileDoElse` | `if_then_else`, `while_do_else` |
//! | `Switch2` … `Switch6 variable="{k}" case_N` | `switch(ctx.k.as_str()) { "a" => .. _ => .. }` (integer patterns for an integer key, `E::Case` for a key of type `E`) |
//! | `Inverter`, `ForceSuccess`, `ForceFailure`, `KeepRunningUntilFailure` | `inverter`, `force_success`, `force_failure`, `keep_running_until_failure` |
//! | `Repeat num_cycles`, `RetryUntilSuccessful num_attempts` (-1: forever) | `repeat(N)`, `retry(N)`, `repeat(forever)` |
//! | `RunOnce then_skip`, `Delay delay_msec`, `Timeout msec` | `run_once(then_skip = ..)`, `delay(Nms)`, `timeout(Nms)` |
//! | `AlwaysSuccess`, `AlwaysFailure`, `Sleep msec` | `always_success`, `always_failure`, `sleep(Nms)` |
//! | `Script code`, `ScriptCondition code` | `action(ctx.a = 1)`, `condition(!ctx.a)` |
//! | `<SubTree ID="S" port="{key}" _autoremap="true"/>` | `subtree(S /* port="{key}" _autoremap="true" */)` |
//! | `name="x"` | `"x": node` |
//! | `_failureIf`, `_successIf`, `_skipIf`, `_while` | `#[failure_if(..)]`, `#[success_if(..)]`, `#[skip_if(..)]`, `#[while_(..)]` |
//! | `_onSuccess`, `_onFailure`, `_post`, `_onHalted` | `#[on_success(..)]`, `#[on_failure(..)]`, `#[post(..)]`, `#[on_halted(..)]` |
//! | `<!-- #[on_halted(..)] --><OnHaltedStop>child</OnHaltedStop>`, a `<Decorator>` of the model | `#[on_halted(ctx.stop())] child`, and `fn stop(&mut self)` |
//! | any other `<Control ID="RecoveryNode">` / `<Decorator ID="RateController">` of the model | `control(RecoveryNode::new(..)) { .. }`, `decorator(RateController::new(..)) { .. }`, and `pub trait NewRecoveryNode: bt::Control<Blackboard> + Sized { fn new(..) -> Self; }` |
//! | `<include path="sub/trees.xml"/>` ([`import_file`] only) | the included file's trees and models, as if they were in the document |
//!
//! A port the model gives no default, left unset by a node, is empty in
//! BT.CPP: the argument is `None` and the method takes an `Option` (the
//! others of that port are `Some(..)`). A custom node's constructor follows
//! the model alone, so that one implementation of a node serves every tree
//! of a family: its ports in the model's order, each port without a default
//! an `Option`, an input of a type of the user's an accessor `Input<T>`
//! (`fn(&Blackboard) -> &T`, given as `|b| &b.goal` and read when the node
//! ticks), an output an `Output<T>`, any other input a value given when
//! the tree is built (a key there is an error). The port comments carry the
//! model's defaults (`/* hz: double = 10.0 */`), which export writes back.
//!
//! Scripts map when they use keys (`door_open` or `{door_open}`), literals
//! (`3`, `0.5`, `'text'`, `true`), `!`, `-`, `+ - * /`, comparisons, `&&`,
//! `||` and parentheses, and, in hooks and `Script`, assignments (`:=`, `=`,
//! `+=` ...; several separated by `;`). `_onHalted` differs in one case
//! (semantics DIV-7): BT.CPP also runs it on a finished node when the whole
//! tree is halted; `#[on_halted]` runs only when a running node is halted.
//! A `SwitchN` on a string key matches the case texts exactly, where BT.CPP
//! also compares them as numbers.
//!
//! The DSL's subtrees run on the caller's context, so remapping is done by
//! naming: a subtree's remapped key is the caller's field (`target="{goal}"`
//! makes the subtree's `target` the field `goal`), which works when every
//! call of a subtree remaps the same way; the remapping is kept in a comment
//! for export. An unremapped key of a subtree without `_autoremap` is a
//! field of its own name, so it is private only while no other tree uses
//! that name.
//!
//! A `<Decorator>` of the model is a Rust hook export wrote, and becomes that
//! hook on its child again, when its ID is the hook's name followed by a
//! method's (`OnSuccessCheer`, `PostLog`, `OnFailureAlert`, `OnHaltedStop`)
//! and a comment naming the same hook (`<!-- #[on_success(..)] -->`) comes
//! right before it. Its ports are the method's arguments, as a leaf's; the
//! method returns nothing, unless a leaf calls the same method and lends it
//! its signature. A `name` is always a label, even one equal to the node's
//! text: export writes none for an unlabelled node.
//!
//! Anything else is an error at its line and column, never a panic:
//! malformed XML, unknown nodes (an ID that is neither built in nor in
//! `<TreeNodesModel>` is taken as an action when it has no children, as
//! BT.CPP's registered leaves are; with children it is an unknown control
//! node), wrong child counts, unknown ports, scripts outside the subset, a
//! `Parallel` threshold of 0 (which the DSL refuses), the nodes the DSL
//! lacks (`Precondition`, `SetBlackboard`, the `Loop*` and queue nodes),
//! `<include ros_pkg>`, and `<include>` when the text is given rather than
//! its file.
//!
//! # Export
//!
//! [`export`](fn@export) writes a parsed `.bt` file as BT.CPP v4 XML, the
//! first tree as `main_tree_to_execute` ([`ExportOptions`] picks another),
//! with a `<TreeNodesModel>` of every leaf, so Groot2 opens it, and reports
//! every refusal of the file at once. Labels become `name`; an unlabelled
//! node has none (Groot2 shows its ID). A call `ctx.open_door(..)` becomes
//! `<OpenDoor/>` with a port per argument (named by the import's comments,
//! else after the key or `argN`; an argument that is other Rust, such as
//! `Mode::Solo`, is kept as the text of an untyped port); a condition or
//! action that is only keys, literals and operators becomes
//! `ScriptCondition` or `Script`; a `task` is an `<Action>` named after its
//! type; any other leaf gets an ID made from its first name
//! (`ctx.battery() < 0.2` → `Battery`). Where the element does not say all
//! the Rust says, an XML comment before it holds the Rust.
//!
//! Rust's own constructs get the closest node BT.CPP has:
//!
//! - `switch` is a `SwitchN` (2 to 6 cases, then `_` for the default
//!   child) on the key its expression names: the path of fields and
//!   argument-less methods from the binding, joined by `_` (`ctx.mood`,
//!   `ctx.mood()` → `{mood}`, `ctx.body.mood` → `{body_mood}`, a final
//!   `.as_str()` dropped). Cases are literals or variants' names
//!   (`Mood::Angry` → `case_1="Angry"`, which BT.CPP's scripting enums
//!   match too). The key's type goes in a `<SubTree ID="Tree">` model entry
//!   as a port of its tree (`type="int"` for integer patterns, `type="Mood"`
//!   for `Mood::` ones), with `default="{key}"`, since BT.CPP refuses a
//!   subtree call that neither remaps a declared port nor finds a default.
//!   Or-patterns, bindings and `if` guards are errors: BT.CPP's one child
//!   per case would halt and restart an arm whose value moves between
//!   alternatives.
//! - A hook the script subset covers is its attribute. Any other, such as
//!   `#[on_halted(ctx.stop())]`, is a decorator around its node, declared a
//!   `<Decorator>` in the model and named after the hook and what it calls
//!   (`OnHaltedStop`), with the call's ports and a comment holding the
//!   Rust: BT.CPP's scripts cannot call anything and a halt ticks no node,
//!   so a decorator's own code is the one place BT.CPP runs user code on a
//!   node's success, failure or halt. Decorators nest in the hooks' order,
//!   the first innermost; guards, the label and `_onHalted` stay on the
//!   node, and a completion script after a Rust hook goes on that hook's
//!   decorator, so it runs after it. Guards must be scripts.
//! - `subtree(Name, npc.inventory)` is `<SubTree ID="Name"
//!   inventory="{inventory}"/>`: a port named after the place (its path
//!   from the binding, as a switch's key) remapped to the caller's key,
//!   declared in `Name`'s model entry as an `<inout_port>` of the subtree's
//!   context type; no `_autoremap`, since the subtree's keys are its own
//!   context's.
//! - A `subtree(Name)` without a remapping comment shares the context, so it
//!   is written with `_autoremap="true"` when that tree uses any key.
//!
//! # Round trips
//!
//! Import then export gives the same trees, nodes, attributes and model
//! ports and types, up to what BT.CPP itself treats alike: explicit
//! `<Action ID="X"/>` is written compact, defaulted ports explicitly,
//! scripts with `:=`, numbers and booleans in their usual spelling, and
//! unused model entries and port defaults and descriptions are dropped.
//! Export then import gives the same DSL trees for DSL written in the
//! import's form (methods on the context with literal and key arguments,
//! scripts over keys, hooks that are either, integer switches, enum
//! switches with `Enum::Variant` patterns), with the options' binding and
//! context type, and labels exactly where they were; a `task` comes back as
//! an `action`, Rust arguments as strings, other Rust leaves and hooks as
//! calls of the method their ID names, bare variant patterns as strings,
//! and a subtree on a place as a remapping comment, since import gives every
//! tree one context.

#![forbid(unsafe_code)]

/// The start of the XML comment in which export keeps a generic tree's
/// header (`<!-- bt header: <B: Brain>(b: B) where B: Clone -->`, before
/// its `<BehaviorTree>`), and from which import writes it back: BT.CPP's
/// XML has no place for generics.
pub const HEADER_COMMENT: &str = "bt header:";

mod error;
mod export;
mod expr;
mod import;
mod lex;
mod names;
mod remap;

pub use error::XmlError;

/// The two texts an import writes, and where the `.bt` text came from.
#[derive(Clone, PartialEq, Eq, Debug, Default)]
pub struct Imported {
    /// The `.bt` file: one tree per `<BehaviorTree>`, the main one first.
    pub bt: String,
    /// The Rust the trees need: the context struct and the leaves' trait.
    pub rust: String,
    /// Where each tree and node of `bt` comes from, by offset in `bt`:
    /// what points a mistake found in `bt` (a leaf a program lacks, say)
    /// back at the XML the user wrote.
    pub origins: Vec<Origin>,
}

impl Imported {
    /// The element the text at byte `offset` of [`bt`](Self::bt) was
    /// written for: the tree or node whose text starts last at or before
    /// it, which for an offset inside a leaf is that leaf. `None` before
    /// the first tree.
    pub fn origin(&self, offset: usize) -> Option<Origin> {
        let after = self.origins.partition_point(|o| o.offset <= offset);
        after.checked_sub(1).map(|i| self.origins[i])
    }
}

/// Where a tree or node of an import's `.bt` text comes from.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default)]
pub struct Origin {
    /// The byte offset in [`Imported::bt`] where its text starts: a tree's
    /// `pub tree`, a hook's `#[`, a node's label or keyword.
    pub offset: usize,
    /// The line of its element (or of its hook's attribute), from 1, in
    /// the document that element is in.
    pub line: u32,
    /// The column there, from 1, counted in characters.
    pub column: u32,
}

/// The names an import gives what BT.CPP leaves unnamed.
#[derive(Clone, PartialEq, Eq, Debug)]
pub struct ImportOptions {
    /// The trees' binding for the context (`ctx`).
    pub binding: String,
    /// The context struct (`Blackboard`).
    pub context: String,
    /// The trait of the leaves' methods (`Leaves`).
    pub trait_name: String,
}

impl Default for ImportOptions {
    fn default() -> Self {
        ImportOptions {
            binding: "ctx".into(),
            context: "Blackboard".into(),
            trait_name: "Leaves".into(),
        }
    }
}

/// Converts BehaviorTree.CPP v4 XML to DSL text and Rust, with the default
/// [`ImportOptions`]; every problem is an [`XmlError`] at its line and column.
pub fn import(xml: &str) -> Result<Imported, Vec<XmlError>> {
    import::import(xml, &Models::default(), &ImportOptions::default())
}

/// [`import`](fn@import) with the names of `options`.
pub fn import_with(xml: &str, options: &ImportOptions) -> Result<Imported, Vec<XmlError>> {
    import::import(xml, &Models::default(), options)
}

/// Node models read from documents other than the trees' own, as nav2
/// keeps its `<TreeNodesModel>` in a file of its own.
#[derive(Clone, Debug, Default)]
pub struct Models {
    decls: std::collections::BTreeMap<String, import::LeafDecl>,
}

impl Models {
    /// Reads every `<TreeNodesModel>` of `xml` (a `<root>` document; its
    /// trees, if any, are not read). Errors are at lines and columns of
    /// `xml`.
    pub fn read(xml: &str) -> Result<Models, Vec<XmlError>> {
        import::read_models(xml).map(|decls| Models { decls })
    }

    /// Adds `other`'s models; an ID both have keeps the first one read.
    pub fn extend(&mut self, other: Models) {
        for (id, decl) in other.decls {
            self.decls.entry(id).or_insert(decl);
        }
    }

    /// How many node IDs the models declare.
    pub fn len(&self) -> usize {
        self.decls.len()
    }

    /// Whether the models declare no node.
    pub fn is_empty(&self) -> bool {
        self.decls.is_empty()
    }

    pub(crate) fn decls(&self) -> &std::collections::BTreeMap<String, import::LeafDecl> {
        &self.decls
    }
}

/// [`import_with`] where the leaves the document itself does not model are
/// taken from `models`: their ports and types, as if the document declared
/// them.
pub fn import_with_models(
    xml: &str,
    models: &Models,
    options: &ImportOptions,
) -> Result<Imported, Vec<XmlError>> {
    import::import(xml, models, options)
}

/// [`import_with_models`] of the file at `path`, with the files its
/// `<include path=".."/>` elements name, each resolved relative to the file
/// that includes it (BehaviorTree.CPP's rule); the included documents'
/// trees and models join the main one's. Every error names its file.
pub fn import_file(
    path: &std::path::Path,
    models: &Models,
    options: &ImportOptions,
) -> Result<Imported, Vec<XmlError>> {
    import::import_file(path, models, options)
}

/// What an export may choose.
#[derive(Clone, PartialEq, Eq, Debug, Default)]
pub struct ExportOptions {
    /// The tree to write as `main_tree_to_execute`; `None` for the first.
    pub main: Option<String>,
}

/// Converts a parsed `.bt` file to BehaviorTree.CPP v4 XML. `text` is the
/// text `file` was parsed from (its spans index it); errors, every one the
/// file has, are at its lines and columns.
pub fn export(file: &bt_grammar::File, text: &str) -> Result<String, Vec<XmlError>> {
    export::export(file, text, &ExportOptions::default())
}

/// [`export`](fn@export) with the choices of `options`; a `main` the file
/// does not have is an error.
pub fn export_with(
    file: &bt_grammar::File,
    text: &str,
    options: &ExportOptions,
) -> Result<String, Vec<XmlError>> {
    export::export(file, text, options)
}
