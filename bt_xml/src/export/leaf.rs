//! Leaves as BT.CPP nodes: a call on the context becomes a node with ports,
//! an expression over keys a script, anything else a node named after it.
//! Rust hooks go the same way, as decorators named after the hook.

use super::args::{Arg, Meta, argument, first_name, group_end, meta, split_args, task_name};
use crate::expr::{self, Stmt};
use crate::lex::{self, Tok, Token};
use crate::names::{hook_prefix, id_for, unraw};
use std::collections::HashMap;

/// How a leaf is written in the DSL.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum LeafKind {
    /// `condition(..)`.
    Condition,
    /// `action(..)`.
    Action,
    /// `task(..)`.
    Task,
    /// A hook whose expression is Rust rather than a script.
    Hook(bt_grammar::HookKind),
}

/// What a model entry declares.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum EntryKind {
    /// `<Condition>`.
    Condition,
    /// `<Action>`.
    Action,
    /// `<Decorator>`: a Rust hook around the node it hooks.
    Hook(bt_grammar::HookKind),
    /// `<Control>`: a custom control node, `control(..)`.
    Control,
    /// `<Decorator>`: a custom decorator, `decorator(..)`.
    Decorator,
}

impl LeafKind {
    fn entry(self) -> EntryKind {
        match self {
            LeafKind::Condition => EntryKind::Condition,
            LeafKind::Action | LeafKind::Task => EntryKind::Action,
            LeafKind::Hook(k) => EntryKind::Hook(k),
        }
    }
}

/// A port's direction in the model.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Dir {
    /// `<input_port>`.
    In,
    /// `<output_port>`.
    Out,
    /// `<inout_port>`.
    InOut,
}

impl Dir {
    /// The model's element for it.
    pub fn tag(self) -> &'static str {
        match self {
            Dir::In => "input_port",
            Dir::Out => "output_port",
            Dir::InOut => "inout_port",
        }
    }
}

/// A port of a model entry.
#[derive(Clone, Debug)]
pub struct PortModel {
    /// Its name.
    pub name: String,
    /// Its direction.
    pub dir: Dir,
    /// The type a comment gave (`Some(None)`: `_`, untyped).
    pub stated: Option<Option<String>>,
    /// The type a literal argument implies.
    pub implied: Option<&'static str>,
    /// The default a comment gave.
    pub default: Option<String>,
}

impl PortModel {
    /// The `type` attribute to write.
    pub fn ty(&self) -> Option<&str> {
        match &self.stated {
            Some(t) => t.as_deref(),
            None => self.implied,
        }
    }
}

/// One `<TreeNodesModel>` entry.
#[derive(Clone, Debug)]
pub struct Entry {
    /// The ID.
    pub id: String,
    /// Which element declares it.
    pub kind: EntryKind,
    /// The ports, in argument order.
    pub ports: Vec<PortModel>,
}

/// What a leaf node is written as.
pub struct LeafNode {
    /// The element's tag: an ID, `Script` or `ScriptCondition`.
    pub tag: String,
    /// Its ports (not `name`).
    pub attrs: Vec<(String, String)>,
    /// Whether the element says all the Rust says; otherwise the Rust goes
    /// in a comment, for whoever implements the node.
    pub exact: bool,
}

/// Every leaf ID given so far, and what it stands for.
#[derive(Default)]
pub struct Registry {
    /// The model entries, in first-use order.
    pub entries: Vec<Entry>,
    by_origin: HashMap<(String, EntryKind), usize>,
    /// Names a leaf ID must not take: the trees'.
    pub taken: Vec<String>,
}
impl Registry {
    /// A registry whose IDs avoid `taken`.
    pub fn new(taken: Vec<String>) -> Self {
        Registry {
            taken,
            ..Registry::default()
        }
    }

    /// The node for a leaf whose expression is `text`; `rename` gives a
    /// field's key in the current tree.
    pub fn leaf(
        &mut self,
        kind: LeafKind,
        text: &str,
        binding: &str,
        rename: &dyn Fn(&str) -> String,
    ) -> Result<LeafNode, String> {
        let tokens = lex::lex(text);
        let code = lex::code(&tokens);
        if kind != LeafKind::Task
            && let Some(node) = self.call(kind, text, &tokens, &code, binding, rename)?
        {
            return Ok(node);
        }
        // A hook reaches here only when it is not a script.
        if matches!(kind, LeafKind::Condition | LeafKind::Action)
            && let Ok(stmts) = expr::parse_rust(text, binding)
        {
            let script = match (kind, stmts.as_slice()) {
                (LeafKind::Condition, [Stmt::Expr(_)]) => Some("ScriptCondition"),
                (LeafKind::Action, s) if s.iter().all(|s| matches!(s, Stmt::Assign(..))) => {
                    Some("Script")
                }
                _ => None,
            };
            if let Some(tag) = script {
                let code = expr::script(&stmts, rename)?;
                return Ok(LeafNode {
                    tag: tag.into(),
                    attrs: vec![("code".into(), code)],
                    exact: true,
                });
            }
        }
        let base = match kind {
            LeafKind::Task => task_name(&code),
            _ => first_name(&code, binding),
        }
        .unwrap_or_else(|| {
            if kind == LeafKind::Condition {
                "Condition".into()
            } else {
                "Action".into()
            }
        });
        let origin = format!("{kind:?}:{}", lex::tidy(text));
        let i = self.entry(&base, &origin, kind.entry(), Vec::new());
        Ok(LeafNode {
            tag: self.entries[i].id.clone(),
            attrs: Vec::new(),
            exact: false,
        })
    }

    /// The node for a custom node whose expression is `text`: the type it
    /// builds names it, and `Type::new(..)`'s arguments are its ports.
    pub fn custom(
        &mut self,
        decorator: bool,
        text: &str,
        binding: &str,
        rename: &dyn Fn(&str) -> String,
    ) -> Result<LeafNode, String> {
        let kind = if decorator {
            EntryKind::Decorator
        } else {
            EntryKind::Control
        };
        let tokens = lex::lex(text);
        let code = lex::code(&tokens);
        let Some(ty) = task_name(&code) else {
            return Err("cannot tell the node's type".into());
        };
        // `Type::new(..)` (or `path::Type::new(..)`): the call's arguments.
        let open = code.iter().position(|t| t.tok == Tok::Open('('));
        let call = open.filter(|&o| {
            o >= 3
                && matches!(&code[o - 1].tok, Tok::Ident(m) if m == "new")
                && code[o - 2].tok == Tok::Punct("::")
                && group_end(&code[o..]) == Some(code.len() - 1 - o)
        });
        let origin = format!("{kind:?}:{ty}");
        let i = self.entry(&ty, &origin, kind, Vec::new());
        let Some(open) = call else {
            // `Type`, `Type { .. }`, `Type::default()`: no ports, and the
            // Rust kept in a comment, unless it is the type alone.
            let exact = code.len() == 1;
            return Ok(LeafNode {
                tag: self.entries[i].id.clone(),
                attrs: Vec::new(),
                exact,
            });
        };
        let args = match args_between(
            text,
            &tokens,
            code[open].end,
            code[code.len() - 1].start,
            binding,
        )? {
            Some(args) => args,
            None => return Err("an argument of `new` has no code".into()),
        };
        self.ported(i, &format!("{ty}::new"), args, rename)
    }

    /// The node of entry `i` called as `method` with `args`: each argument a
    /// port of the entry (made by the first call, checked by the others),
    /// an unset one written as no attribute.
    fn ported(
        &mut self,
        i: usize,
        method: &str,
        args: Args,
        rename: &dyn Fn(&str) -> String,
    ) -> Result<LeafNode, String> {
        let entry = &mut self.entries[i];
        let fresh = entry.ports.is_empty() && !args.is_empty();
        if !fresh && entry.ports.len() != args.len() {
            return Err(format!(
                "`{method}` is called with {} arguments here and {} elsewhere",
                args.len(),
                entry.ports.len()
            ));
        }
        let call = Called {
            method,
            fresh,
            rename,
        };
        let mut attrs = Vec::new();
        let mut exact = true;
        for (n, (meta, arg)) in args.into_iter().enumerate() {
            exact &= !matches!(arg, Arg::Rust(_));
            let attr = call.port(entry, n, meta, &arg)?;
            if !matches!(arg, Arg::Unset) {
                attrs.push(attr);
            }
        }
        Ok(LeafNode {
            tag: entry.id.clone(),
            attrs,
            exact,
        })
    }

    /// The entry for `origin`, made with ID `base` (or `base2`, ...) if new;
    /// a hook's ID starts with the hook's name.
    fn entry(&mut self, base: &str, origin: &str, kind: EntryKind, ports: Vec<PortModel>) -> usize {
        if let Some(&i) = self.by_origin.get(&(origin.to_owned(), kind)) {
            return i;
        }
        let base = match kind {
            EntryKind::Hook(k) => format!("{}{base}", hook_prefix(k).unwrap_or_default()),
            _ => base.to_owned(),
        };
        let mut id = base.clone();
        let mut n = 1;
        while self.entries.iter().any(|e| e.id == id)
            || self.taken.contains(&id)
            || crate::import::is_builtin(&id)
        {
            n += 1;
            id = format!("{base}{n}");
        }
        self.entries.push(Entry { id, kind, ports });
        self.by_origin
            .insert((origin.to_owned(), kind), self.entries.len() - 1);
        self.entries.len() - 1
    }

    /// `B.method(args)` with every argument a literal, a key or an output.
    fn call(
        &mut self,
        kind: LeafKind,
        text: &str,
        tokens: &[Token],
        code: &[Token],
        binding: &str,
        rename: &dyn Fn(&str) -> String,
    ) -> Result<Option<LeafNode>, String> {
        let Some(method) = called_method(code, binding) else {
            return Ok(None);
        };
        let Some(args) = call_args(text, tokens, code, binding)? else {
            return Ok(None);
        };
        let origin = format!("method:{}", unraw(&method));
        let i = self.entry(&id_for(&method), &origin, kind.entry(), Vec::new());
        self.ported(i, &method, args, rename).map(Some)
    }
}

/// The method of `B.method(..)`, when `code` is that whole call.
fn called_method(code: &[Token], binding: &str) -> Option<String> {
    match code {
        [
            Token {
                tok: Tok::Ident(b), ..
            },
            Token {
                tok: Tok::Punct("."),
                ..
            },
            Token {
                tok: Tok::Ident(m), ..
            },
            open,
            ..,
            close,
        ] if b == binding
            && open.tok == Tok::Open('(')
            && close.tok == Tok::Close(')')
            && group_end(&code[3..]) == Some(code.len() - 4) =>
        {
            Some(m.clone())
        }
        _ => None,
    }
}

/// A call's arguments, each with the port its comment names.
type Args = Vec<(Option<Meta>, Arg)>;

/// The arguments of the call `code` is, each with the port its comment
/// names; `None` when an argument has no code (a lone comment): then the
/// leaf is not such a call.
fn call_args(
    text: &str,
    tokens: &[Token],
    code: &[Token],
    binding: &str,
) -> Result<Option<Args>, String> {
    args_between(
        text,
        tokens,
        code[3].end,
        code[code.len() - 1].start,
        binding,
    )
}

/// The arguments between offsets `start` and `end` of `text`, as
/// [`call_args`] gives them.
fn args_between(
    text: &str,
    tokens: &[Token],
    start: usize,
    end: usize,
    binding: &str,
) -> Result<Option<Args>, String> {
    // From `tokens`, not `code`: the port comments are among them.
    let inner: Vec<Token> = tokens
        .iter()
        .filter(|t| t.start >= start && t.end <= end)
        .cloned()
        .collect();
    let mut args = Vec::new();
    for part in split_args(&inner) {
        let comment = part
            .iter()
            .take_while(|t| matches!(t.tok, Tok::Comment(_)))
            .filter_map(|t| match &t.tok {
                Tok::Comment(c) => Some(c.clone()),
                _ => None,
            })
            .last();
        let code_part = lex::code(part);
        if code_part.is_empty() {
            return Ok(None);
        }
        let meta = match comment {
            Some(c) => Some(meta(&c).ok_or_else(|| {
                format!("the comment `/*{c}*/` should name a port, as in `/* goal: Pose2D */`")
            })?),
            None => None,
        };
        let arg_text = &text[code_part[0].start..code_part[code_part.len() - 1].end];
        args.push((meta, argument(&code_part, arg_text, binding)));
    }
    Ok(Some(args))
}

/// One call of a method, whose arguments are matched to its entry's ports.
struct Called<'a> {
    /// The method's name, for messages.
    method: &'a str,
    /// Whether this call makes the entry's ports (no call has yet).
    fresh: bool,
    /// A field's key in the current tree.
    rename: &'a dyn Fn(&str) -> String,
}

impl Called<'_> {
    /// Argument `n` as the attribute `(port, value)`; a fresh entry gets the
    /// port, else the port must be the one other calls gave.
    fn port(
        &self,
        entry: &mut Entry,
        n: usize,
        meta: Option<Meta>,
        arg: &Arg,
    ) -> Result<(String, String), String> {
        let rename = self.rename;
        let (value, dir, implied) = match arg {
            Arg::Literal(v, t) => (v.clone(), Dir::In, *t),
            Arg::Key(k) => (format!("{{{}}}", rename(k)), Dir::In, None),
            Arg::Out(k) => (format!("{{{}}}", rename(k)), Dir::Out, None),
            Arg::Rust(t) => (t.clone(), Dir::In, None),
            Arg::Unset => (String::new(), Dir::In, None),
        };
        let dir = match (&meta, dir) {
            // An unset port says nothing of its direction.
            _ if matches!(arg, Arg::Unset) && !self.fresh => entry.ports[n].dir,
            (Some(m), _) if matches!(arg, Arg::Unset) && m.inout => Dir::InOut,
            (Some(m), Dir::Out) if m.inout => Dir::InOut,
            (_, d) => d,
        };
        let name = match (&meta, arg) {
            (Some(m), _) => m.name.clone(),
            (None, _) if !self.fresh => entry.ports[n].name.clone(),
            (None, Arg::Key(k) | Arg::Out(k)) if !entry.ports.iter().any(|p| p.name == *k) => {
                rename(k)
            }
            _ => format!("arg{n}"),
        };
        if self.fresh {
            if entry.ports.iter().any(|p| p.name == name) {
                return Err(format!(
                    "two arguments of `{}` are port `{name}`",
                    self.method
                ));
            }
            entry.ports.push(PortModel {
                name: name.clone(),
                dir,
                stated: None,
                implied: None,
                default: meta.as_ref().and_then(|m| m.default.clone()),
            });
        }
        let port = &mut entry.ports[n];
        self.agree(port, n, &name, dir, meta.and_then(|m| m.ty))?;
        port.implied = port.implied.or(implied);
        Ok((name, value))
    }

    /// Checks that port `n` is used here as everywhere else: the same name,
    /// direction and stated type; the first stated type is kept.
    fn agree(
        &self,
        port: &mut PortModel,
        n: usize,
        name: &str,
        dir: Dir,
        stated: Option<Option<String>>,
    ) -> Result<(), String> {
        let method = self.method;
        if port.name != name {
            return Err(format!(
                "argument {} of `{method}` is port `{name}` here but `{}` elsewhere",
                n + 1,
                port.name
            ));
        }
        if port.dir != dir {
            return Err(format!(
                "port `{name}` of `{method}` is written here but read elsewhere (or the other way round)"
            ));
        }
        if let Some(ty) = stated {
            match &port.stated {
                Some(t) if *t != ty => {
                    let show = |t: &Option<String>| t.clone().unwrap_or_else(|| "_".into());
                    return Err(format!(
                        "port `{name}` of `{method}` has type `{}` here but `{}` elsewhere",
                        show(&ty),
                        show(t)
                    ));
                }
                _ => port.stated = Some(ty),
            }
        }
        Ok(())
    }
}
