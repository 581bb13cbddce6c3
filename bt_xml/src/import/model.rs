//! `<TreeNodesModel>`: the leaves the XML declares, with their ports.

use crate::error::{Errors, Pos};
use roxmltree::Node as X;
use std::collections::BTreeMap;

/// Which way a port goes.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Dir {
    /// `<input_port>`.
    In,
    /// `<output_port>`.
    Out,
    /// `<inout_port>`.
    InOut,
}

/// A declared port.
#[derive(Clone, Debug)]
pub struct PortDecl {
    /// Its name.
    pub name: String,
    /// Its direction.
    pub dir: Dir,
    /// The `type` attribute as written, if it names a type.
    pub type_text: Option<String>,
    /// The `default` attribute.
    pub default: Option<String>,
    /// The element's text.
    pub description: Option<String>,
}

/// What a model entry declares.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Category {
    /// `<Action ID>`.
    Action,
    /// `<Condition ID>`.
    Condition,
    /// `<Control ID>`: a custom node the DSL cannot have.
    Custom,
    /// `<Decorator ID>`: custom too, unless it is a Rust hook export wrote.
    Decorator,
    /// `<SubTree ID>`: ports of a subtree, for editors.
    SubTree,
}

/// One entry of the model, or a leaf known from its use only.
#[derive(Clone, Debug)]
pub struct LeafDecl {
    /// The category.
    pub category: Category,
    /// The ports, in order: the order of the method's arguments.
    pub ports: Vec<PortDecl>,
    /// Whether `<TreeNodesModel>` declares it (then ports are exactly these).
    pub declared: bool,
    /// Where it is declared or first used.
    pub pos: Pos,
}

impl LeafDecl {
    /// Whether the leaf is a condition.
    pub fn is_condition(&self) -> bool {
        self.category == Category::Condition
    }

    /// Whether it writes a port (then its method takes `&mut self`).
    pub fn writes(&self) -> bool {
        self.ports.iter().any(|p| p.dir != Dir::In)
    }

    /// Whether it is a Rust hook's decorator (the only decorators that
    /// import accepts).
    pub fn is_hook(&self) -> bool {
        self.category == Category::Decorator
    }

    /// The method the leaf, or the hook's decorator, calls: `OpenDoor` →
    /// `open_door`, `OnHaltedStop` → `stop`.
    pub fn method(&self, id: &str) -> Option<String> {
        let name = match self.category {
            Category::Decorator => bt_grammar::HookKind::ALL
                .into_iter()
                .filter_map(crate::names::hook_prefix)
                .find_map(|p| id.strip_prefix(p).filter(|r| !r.is_empty()))?,
            _ => id,
        };
        crate::names::method_for(name)
    }
}

/// Reads `<TreeNodesModel>` into `decls`.
pub fn read(
    model: X<'_, '_>,
    pos: &dyn Fn(usize) -> Pos,
    decls: &mut BTreeMap<String, LeafDecl>,
    errors: &mut Errors,
) {
    for entry in model.children().filter(X::is_element) {
        let at = pos(entry.range().start);
        let Some(category) = category(entry, at, errors) else {
            continue;
        };
        let Some(id) = entry.attribute("ID") else {
            errors.push(
                at,
                format!(
                    "<{}> in <TreeNodesModel> has no ID",
                    entry.tag_name().name()
                ),
            );
            continue;
        };
        if decls.contains_key(id) {
            errors.push(at, format!("`{id}` is declared twice in <TreeNodesModel>"));
            continue;
        }
        let ports = ports(entry, id, pos, errors);
        decls.insert(
            id.to_owned(),
            LeafDecl {
                category,
                ports,
                declared: true,
                pos: at,
            },
        );
    }
}

/// What a model entry's element declares; `None` after an error.
fn category(entry: X<'_, '_>, at: Pos, errors: &mut Errors) -> Option<Category> {
    Some(match entry.tag_name().name() {
        "Action" => Category::Action,
        "Condition" => Category::Condition,
        "Control" => Category::Custom,
        "Decorator" => Category::Decorator,
        "SubTree" => Category::SubTree,
        other => {
            errors.push(at, format!("unknown element <{other}> in <TreeNodesModel>; expected <Action>, <Condition>, <Control>, <Decorator> or <SubTree>"));
            return None;
        }
    })
}

/// The ports of entry `id`, in order; one in error is left out.
fn ports(
    entry: X<'_, '_>,
    id: &str,
    pos: &dyn Fn(usize) -> Pos,
    errors: &mut Errors,
) -> Vec<PortDecl> {
    let mut ports: Vec<PortDecl> = Vec::new();
    for port in entry.children().filter(X::is_element) {
        let p_at = pos(port.range().start);
        let dir = match port.tag_name().name() {
            "input_port" => Dir::In,
            "output_port" => Dir::Out,
            // nav2 and Groot 1 write `bidirectional_port` for an inout one.
            "inout_port" | "bidirectional_port" => Dir::InOut,
            "description" | "MetadataFields" => continue,
            other => {
                errors.push(p_at, format!("unknown element <{other}> in the model of `{id}`; expected <input_port>, <output_port> or <inout_port>"));
                continue;
            }
        };
        let Some(name) = port.attribute("name") else {
            errors.push(p_at, format!("a port of `{id}` has no name"));
            continue;
        };
        if ports.iter().any(|p| p.name == name) {
            errors.push(p_at, format!("`{id}` declares port `{name}` twice"));
            continue;
        }
        ports.push(port_decl(port, name, dir));
    }
    ports
}

/// A port element's declaration. A type that allows anything is no type,
/// as an untyped port is.
fn port_decl(port: X<'_, '_>, name: &str, dir: Dir) -> PortDecl {
    let type_text = port
        .attribute("type")
        .map(str::trim)
        .filter(|t| !t.is_empty() && !matches!(*t, "BT::AnyTypeAllowed" | "AnyTypeAllowed"))
        .map(str::to_owned);
    let description = port
        .text()
        .map(str::trim)
        .filter(|t| !t.is_empty())
        .map(str::to_owned);
    PortDecl {
        name: name.to_owned(),
        dir,
        type_text,
        default: port.attribute("default").map(str::to_owned),
        description,
    }
}
