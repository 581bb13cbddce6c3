//! What the XML says, read into a tree close to the DSL's but with BT.CPP's
//! names still in it: keys local to their BehaviorTree, ports as written.

use crate::error::Pos;
use crate::expr::Stmt;
use bt_grammar::HookKind;

/// One `<BehaviorTree>`.
#[derive(Debug)]
pub struct Tree {
    /// Its ID, which becomes the DSL tree's name.
    pub id: String,
    /// The XML comments right before it, which become doc comments.
    pub docs: Vec<String>,
    /// The header a generic tree was exported with (its comment
    /// `bt header: <B: Brain>(b: B) where B: Clone`), written back as it was.
    pub header: Option<String>,
    /// Its one root node; `None` after an error.
    pub root: Option<Node>,
    /// Where it is.
    pub pos: Pos,
}

/// A node with its label and hooks.
#[derive(Debug)]
pub struct Node {
    /// Where the element starts.
    pub pos: Pos,
    /// The `name` attribute.
    pub label: Option<String>,
    /// `_skipIf`, `_onSuccess`, ...: parsed scripts.
    pub hooks: Vec<Hook>,
    /// What the node is.
    pub kind: Kind,
}

/// A guard or hook: an attribute, or a decorator export wrote for a Rust hook.
#[derive(Debug)]
pub struct Hook {
    /// Which DSL hook it becomes.
    pub kind: HookKind,
    /// The attribute's name or the decorator's ID, for messages.
    pub attr: String,
    /// What it runs.
    pub body: HookBody,
    /// Where the attribute or decorator is.
    pub pos: Pos,
}

/// What a hook runs.
#[derive(Debug)]
pub enum HookBody {
    /// A script.
    Script(Vec<Stmt>),
    /// A hook decorator's registered code: a method call like a leaf's.
    Call {
        /// The decorator's ID.
        id: String,
        /// Its port attributes, in the model's order once analysed.
        ports: Vec<PortArg>,
    },
}

/// The kinds of node, by what the DSL writes for them.
#[derive(Debug)]
pub enum Kind {
    /// A control node or decorator: its DSL head (`parallel(success = 2)`)
    /// and children.
    Branch {
        /// The keyword with its parameters.
        head: String,
        /// The children, in order.
        children: Vec<Node>,
    },
    /// `SwitchN`: a key, N cases and N + 1 children, the last the default.
    Switch {
        /// The key the `variable` port reads.
        key: String,
        /// The `case_1` ... `case_N` values.
        cases: Vec<String>,
        /// The children.
        children: Vec<Node>,
    },
    /// A registered condition or action.
    Leaf {
        /// Its ID.
        id: String,
        /// The port attributes as written, in order.
        ports: Vec<PortArg>,
    },
    /// A custom `<Control>` or `<Decorator>` its model declares: the DSL's
    /// `control(..)` / `decorator(..)` over a type the user writes.
    Custom {
        /// Its ID, which names the type.
        id: String,
        /// Whether the model declares it a `<Decorator>`.
        decorator: bool,
        /// The port attributes as written, in order (the model's, once analysed).
        ports: Vec<PortArg>,
        /// The children.
        children: Vec<Node>,
    },
    /// `Script` or `ScriptCondition`.
    Script {
        /// Whether it is `ScriptCondition`.
        condition: bool,
        /// The `code`.
        stmts: Vec<Stmt>,
        /// Where `code` is.
        pos: Pos,
    },
    /// A catalogued leaf (`AlwaysSuccess`, `Sleep`, ..): the DSL text.
    Builtin(String),
    /// `<SubTree ID=".."/>`.
    Subtree {
        /// The tree it runs.
        id: String,
        /// `port="{key}"` remappings: the subtree's key, the caller's key.
        remaps: Vec<(String, String)>,
        /// `_autoremap="true"`.
        autoremap: bool,
        /// The remapping attributes as XML, kept in a comment for export.
        attrs: String,
    },
}

/// A port attribute of a leaf.
#[derive(Debug, Clone)]
pub struct PortArg {
    /// The port's name.
    pub name: String,
    /// Its value.
    pub value: Value,
    /// Where the attribute is.
    pub pos: Pos,
}

/// A port's value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// Text, converted to the port's type.
    Literal(String),
    /// `{key}`: a blackboard key, local to the tree.
    Key(String),
    /// Not set, and the model gives no default: BT.CPP leaves the port
    /// empty, and the Rust gets `None` for it.
    Unset,
}

impl Value {
    /// `{key}` (or `{=}`, the port's own name) is a key, anything else text.
    pub fn parse(text: &str, port: &str) -> Value {
        let t = text.trim();
        match t.strip_prefix('{').and_then(|r| r.strip_suffix('}')) {
            Some("=") => Value::Key(port.to_owned()),
            Some(key) if !key.contains(['{', '}']) => Value::Key(key.trim().to_owned()),
            _ => Value::Literal(text.to_owned()),
        }
    }
}

impl Node {
    /// The node's children, including switch arms.
    pub fn children(&self) -> &[Node] {
        match &self.kind {
            Kind::Branch { children, .. }
            | Kind::Switch { children, .. }
            | Kind::Custom { children, .. } => children,
            _ => &[],
        }
    }
}
