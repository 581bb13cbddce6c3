//! The Rust types of ports and blackboard keys, inferred the way rustc will
//! check them: a port and the key it is remapped to have one type; the
//! model's `type` attributes fix types; scripts hint at the rest; anything
//! still open is a `String`, as BT.CPP stores untyped ports.

use crate::error::Pos;
use std::collections::HashMap;

/// A Rust type a port or key can have.
#[derive(Clone, PartialEq, Eq, Debug)]
pub enum Ty {
    /// `i64`, for C++'s signed integers.
    Int,
    /// `u64`, for C++'s unsigned integers.
    UInt,
    /// `f64`, for `double` and `float`.
    Double,
    /// `bool`.
    Bool,
    /// `String` (a `&str` argument), for `std::string` and untyped ports.
    Str,
    /// `core::time::Duration`, for `std::chrono::milliseconds` and its
    /// kin (nanoseconds to seconds): the unit's `Duration` constructor.
    Duration(&'static str),
    /// A type the user defines, named by the last segment of the C++ type.
    User(String),
    /// `Vec<T>`, for `std::vector<T>`: BT.CPP writes its literals as
    /// values separated by `;`.
    List(Box<Ty>),
}

impl Ty {
    /// The Rust type of a C++ type as BT.CPP's model writes it; `None` for
    /// what cannot be named in Rust (templates, pointers), treated as untyped.
    pub fn from_cpp(text: &str) -> Option<Ty> {
        let t = text.trim();
        Some(match t {
            // ROS message fields name their integers `int32`, `uint16`, ...
            "int" | "long" | "long long" | "short" | "int8_t" | "int16_t" | "int32_t"
            | "int64_t" | "std::int32_t" | "std::int64_t" | "long int" | "int8" | "int16"
            | "int32" | "int64" => Ty::Int,
            "unsigned" | "unsigned int" | "unsigned long" | "unsigned long long"
            | "unsigned short" | "uint8_t" | "uint16_t" | "uint32_t" | "uint64_t" | "size_t"
            | "std::size_t" | "std::uint32_t" | "std::uint64_t" | "unsigned long int" | "uint8"
            | "uint16" | "uint32" | "uint64" => Ty::UInt,
            "double" | "float" | "float32" | "float64" => Ty::Double,
            "bool" => Ty::Bool,
            "std::string" | "string" | "std::string_view" | "BT::StringView" => Ty::Str,
            _ if t.contains("basic_string<char") => Ty::Str,
            _ if chrono(t).is_some() => Ty::Duration(chrono(t)?),
            _ if vector(t).is_some() => Ty::List(Box::new(Ty::from_cpp(vector(t)?)?)),
            // A pointer's or smart pointer's target: Rust keeps the value.
            _ if pointee(t).is_some() => Ty::from_cpp(pointee(t)?)?,
            _ => {
                let last = t.rsplit("::").next()?;
                let path_ok = t.split("::").all(crate::names::is_ident);
                if !path_ok || crate::names::is_keyword(last) {
                    // Any other template still names a type, for the user
                    // to define: `std::map<std::string, double>` → `MapStringDouble`.
                    return template_name(t).map(Ty::User);
                }
                Ty::User(last.to_owned())
            }
        })
    }

    /// The type of a field holding it.
    pub fn field(&self) -> String {
        match self {
            Ty::Int => "i64".into(),
            Ty::UInt => "u64".into(),
            Ty::Double => "f64".into(),
            Ty::Bool => "bool".into(),
            Ty::Str => "String".into(),
            Ty::Duration(..) => "::core::time::Duration".into(),
            Ty::User(t) => t.clone(),
            Ty::List(t) => format!("Vec<{}>", t.field()),
        }
    }

    /// The user's type this type names, if any (`PoseStamped` for a list of them).
    pub fn user(&self) -> Option<&str> {
        match self {
            Ty::User(u) => Some(u),
            Ty::List(t) => t.user(),
            _ => None,
        }
    }

    /// The type of an input argument taking it.
    pub fn param(&self) -> String {
        match self {
            Ty::Str => "&str".into(),
            other => other.field(),
        }
    }

    /// Whether a value is copied rather than cloned.
    pub fn is_copy(&self) -> bool {
        matches!(
            self,
            Ty::Int | Ty::UInt | Ty::Double | Ty::Bool | Ty::Duration(..)
        )
    }

    /// Whether it is a number.
    pub fn is_number(&self) -> bool {
        matches!(self, Ty::Int | Ty::UInt | Ty::Double)
    }

    /// How messages name it.
    pub fn describe(&self) -> String {
        match self {
            Ty::Duration(..) => "duration (a whole number of the port's unit)".into(),
            other => format!("`{}`", other.field()),
        }
    }
}

/// What `std::shared_ptr<T>`, `std::unique_ptr<T>`, `T*` and `const T&`
/// point to.
fn pointee(t: &str) -> Option<&str> {
    let t = t.strip_prefix("const ").unwrap_or(t).trim();
    if let Some(inner) = t.strip_suffix('*').or_else(|| t.strip_suffix('&')) {
        return Some(inner.trim().strip_prefix("const ").unwrap_or(inner.trim()));
    }
    let t = t.strip_prefix("std::").unwrap_or(t);
    ["shared_ptr<", "unique_ptr<"]
        .iter()
        .find_map(|p| t.strip_prefix(p))?
        .strip_suffix('>')
        .map(str::trim)
}

/// A type name made of a template's names, CamelCase, the namespaces
/// dropped: `std::map<std::string, double>` → `MapStringDouble`.
fn template_name(t: &str) -> Option<String> {
    let mut out = String::new();
    for word in t.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == ':')) {
        let Some(last) = word.rsplit("::").next().filter(|w| !w.is_empty()) else {
            continue;
        };
        out.push_str(&crate::names::camel(last));
    }
    (crate::names::is_ident(&out) && !out.is_empty()).then_some(out)
}

/// The element type of `std::vector<T>` (nav2 writes `vector<T>`).
fn vector(t: &str) -> Option<&str> {
    let t = t.strip_prefix("std::").unwrap_or(t);
    ["vector<", "deque<", "list<"]
        .iter()
        .find_map(|p| t.strip_prefix(p))?
        .strip_suffix('>')
        .map(str::trim)
}

/// `std::chrono::milliseconds` and its kin (nav2 writes `chrono::..`):
/// the `Duration` constructor of the unit. Minutes and hours have none, and
/// stay types for the user to define.
fn chrono(t: &str) -> Option<&'static str> {
    let t = t.strip_prefix("std::").unwrap_or(t);
    crate::names::CHRONO
        .iter()
        .find(|(cpp, _)| cpp.strip_prefix("std::") == Some(t))
        .map(|(_, ctor)| *ctor)
}

/// What a type variable stands for.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub enum Var {
    /// A leaf's port: `(ID, port)`.
    Port(String, String),
    /// A blackboard key, by its global field name.
    Key(String),
}

impl Var {
    fn describe(&self) -> String {
        match self {
            Var::Port(id, p) => format!("port `{p}` of `{id}`"),
            Var::Key(k) => format!("key `{k}`"),
        }
    }
}

/// Union-find over type variables, each class with at most one type and
/// where it came from.
#[derive(Default)]
pub struct Types {
    index: HashMap<Var, usize>,
    parent: Vec<usize>,
    ty: Vec<Option<(Ty, String, Pos)>>,
}

impl Types {
    fn var(&mut self, v: &Var) -> usize {
        if let Some(&i) = self.index.get(v) {
            return i;
        }
        let i = self.parent.len();
        self.parent.push(i);
        self.ty.push(None);
        self.index.insert(v.clone(), i);
        i
    }

    fn find(&mut self, mut i: usize) -> usize {
        while self.parent[i] != i {
            self.parent[i] = self.parent[self.parent[i]];
            i = self.parent[i];
        }
        i
    }

    /// Fixes `v`'s type; an error if its class has another.
    pub fn set(&mut self, v: &Var, ty: Ty, pos: Pos) -> Result<(), String> {
        let i = self.var(v);
        let r = self.find(i);
        match &self.ty[r] {
            None => {
                self.ty[r] = Some((ty, v.describe(), pos));
                Ok(())
            }
            Some((t, _, _)) if *t == ty => Ok(()),
            Some((t, from, at)) => Err(format!(
                "{} is {}, but {from} (line {}) makes it {}",
                v.describe(),
                ty.describe(),
                at.line,
                t.describe()
            )),
        }
    }

    /// Makes `a` and `b` one type; an error if they have different ones.
    pub fn union(&mut self, a: &Var, b: &Var) -> Result<(), String> {
        let (i, j) = (self.var(a), self.var(b));
        let (ri, rj) = (self.find(i), self.find(j));
        if ri == rj {
            return Ok(());
        }
        match (self.ty[ri].clone(), self.ty[rj].clone()) {
            (Some((x, fx, px)), Some((y, fy, py))) if x != y => {
                return Err(format!(
                    "{} and {} must have one type, but {fx} (line {}) is {} and {fy} (line {}) is {}",
                    a.describe(),
                    b.describe(),
                    px.line,
                    x.describe(),
                    py.line,
                    y.describe()
                ));
            }
            (None, Some(t)) => self.ty[ri] = Some(t),
            _ => {}
        }
        self.parent[rj] = ri;
        Ok(())
    }

    /// Gives `v` the type `ty` if its class has none yet; an integer hint
    /// widens to `f64` when a float hint follows.
    pub fn hint(&mut self, v: &Var, ty: Ty, pos: Pos) {
        let i = self.var(v);
        let r = self.find(i);
        match &self.ty[r] {
            None => self.ty[r] = Some((ty, format!("a script using {}", v.describe()), pos)),
            Some((Ty::Int, from, _)) if ty == Ty::Double && from.starts_with("a script") => {
                self.ty[r] = Some((ty, format!("a script using {}", v.describe()), pos));
            }
            _ => {}
        }
    }

    /// Gives `v` the type `ty`, which `from` states, if its class has none yet.
    pub fn default_to(&mut self, v: &Var, ty: Ty, from: String, pos: Pos) {
        let i = self.var(v);
        let r = self.find(i);
        if self.ty[r].is_none() {
            self.ty[r] = Some((ty, from, pos));
        }
    }

    /// `v`'s type: `String` where nothing decided.
    pub fn get(&mut self, v: &Var) -> Ty {
        let i = self.var(v);
        let r = self.find(i);
        self.ty[r].as_ref().map_or(Ty::Str, |(t, _, _)| t.clone())
    }
}

#[cfg(test)]
mod tests {
    use super::Ty;

    #[test]
    fn cpp_types_name_rust_types() {
        let user = |t: &str| Ty::User(t.into());
        let list = |t: Ty| Ty::List(Box::new(t));
        let cases = [
            ("uint16", Ty::UInt),
            ("float32", Ty::Double),
            ("geometry_msgs::msg::PoseStamped", user("PoseStamped")),
            (
                "vector<geometry_msgs::msg::PoseStamped>",
                list(user("PoseStamped")),
            ),
            ("std::deque<int>", list(Ty::Int)),
            ("std::shared_ptr<nav_msgs::msg::Path>", user("Path")),
            ("const nav_msgs::msg::Path&", user("Path")),
            ("std::map<std::string, double>", user("MapStringDouble")),
        ];
        for (cpp, rust) in cases {
            assert_eq!(Ty::from_cpp(cpp), Some(rust), "{cpp}");
        }
        assert_eq!(list(user("PoseStamped")).field(), "Vec<PoseStamped>");
        assert_eq!(list(user("PoseStamped")).user(), Some("PoseStamped"));
    }
}
