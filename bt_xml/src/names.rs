//! Names across the two worlds: BT.CPP's CamelCase IDs and Rust's
//! snake_case methods, Rust identifiers, and the escaping of Rust string
//! literals and XML text.

/// Rust's keywords, strict and reserved: a name that is one needs `r#`.
const KEYWORDS: &[&str] = &[
    "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum", "extern",
    "false", "fn", "for", "gen", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut",
    "pub", "ref", "return", "self", "Self", "static", "struct", "super", "trait", "true", "type",
    "unsafe", "use", "where", "while", "abstract", "become", "box", "do", "final", "macro",
    "override", "priv", "try", "typeof", "unsized", "virtual", "yield",
];

/// Whether `name` is spelt as a Rust identifier (ASCII only, as BT.CPP IDs are).
pub fn is_ident(name: &str) -> bool {
    let mut chars = name.chars();
    match chars.next() {
        Some(c) if c.is_ascii_alphabetic() || c == '_' => {}
        _ => return false,
    }
    name != "_" && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// Whether `name` is a keyword.
pub fn is_keyword(name: &str) -> bool {
    KEYWORDS.contains(&name)
}

/// `name` as Rust writes it: raw (`r#move`) when it is a keyword that may be
/// raw, `None` when it cannot be an identifier at all.
pub fn rust_ident(name: &str) -> Option<String> {
    if !is_ident(name) {
        return None;
    }
    if is_keyword(name) {
        if matches!(name, "self" | "Self" | "super" | "crate") {
            return None;
        }
        return Some(format!("r#{name}"));
    }
    Some(name.to_owned())
}

/// `r#move` back to `move`.
pub fn unraw(name: &str) -> &str {
    name.strip_prefix("r#").unwrap_or(name)
}

/// `OpenDoor` → `open_door`, `HTTPGet` → `http_get`, `Move2D` → `move2_d`.
pub fn snake(id: &str) -> String {
    let chars: Vec<char> = id.chars().collect();
    let mut out = String::with_capacity(id.len() + 4);
    for (i, &c) in chars.iter().enumerate() {
        if c.is_ascii_uppercase() && i > 0 {
            let prev = chars[i - 1];
            let next_lower = chars.get(i + 1).is_some_and(|n| n.is_ascii_lowercase());
            if prev.is_ascii_lowercase()
                || prev.is_ascii_digit()
                || (prev.is_ascii_uppercase() && next_lower)
            {
                out.push('_');
            }
        }
        out.push(c.to_ascii_lowercase());
    }
    out
}

/// `open_door` → `OpenDoor`.
pub fn camel(name: &str) -> String {
    let mut out = String::with_capacity(name.len());
    for part in name.split('_').filter(|p| !p.is_empty()) {
        let mut chars = part.chars();
        if let Some(first) = chars.next() {
            out.push(first.to_ascii_uppercase());
            out.extend(chars);
        }
    }
    out
}

/// Whether `name` is a snake_case method name (what export turns into CamelCase).
pub fn is_snake(name: &str) -> bool {
    name.chars()
        .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_')
}

/// The Rust method a leaf ID becomes: its snake_case when that converts back
/// to the same ID, else the ID as written (so export finds it again).
pub fn method_for(id: &str) -> Option<String> {
    let s = snake(id);
    if is_snake(&s) && camel(&s) == id && is_ident(&s) {
        return rust_ident(&s);
    }
    rust_ident(id)
}

/// The Rust type a custom node's ID names: the ID itself, which must be an
/// identifier and not a keyword (`RecoveryNode`).
pub fn type_for(id: &str) -> Option<String> {
    (is_ident(id) && !is_keyword(id)).then(|| id.to_owned())
}

/// The leaf ID a Rust method name stands for: the inverse of [`method_for`].
pub fn id_for(method: &str) -> String {
    let m = unraw(method);
    if is_snake(m) { camel(m) } else { m.to_owned() }
}

/// The start of the ID of the decorator a Rust hook of `kind` becomes
/// (`#[on_halted(npc.stop())]` → `OnHaltedStop`); `None` for guards, which
/// must be scripts.
pub fn hook_prefix(kind: bt_grammar::HookKind) -> Option<&'static str> {
    use bt_grammar::HookKind as K;
    match kind {
        K::OnSuccess => Some("OnSuccess"),
        K::OnFailure => Some("OnFailure"),
        K::Post => Some("Post"),
        K::OnHalted => Some("OnHalted"),
        K::FailureIf | K::SuccessIf | K::SkipIf | K::While => None,
    }
}

/// A Rust string literal, quotes included.
pub fn rust_string(value: &str) -> String {
    let mut out = String::with_capacity(value.len() + 2);
    out.push('"');
    for c in value.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            '\0' => out.push_str("\\0"),
            c if c.is_control() => out.push_str(&format!("\\u{{{:x}}}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// Text escaped for an XML attribute value in double quotes; `None` if it
/// holds a character XML 1.0 cannot carry.
pub fn xml_attr(value: &str) -> Option<String> {
    let mut out = String::with_capacity(value.len());
    for c in value.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            '\t' => out.push_str("&#9;"),
            c if (c as u32) < 0x20 || c == '\u{FFFE}' || c == '\u{FFFF}' => return None,
            c => out.push(c),
        }
    }
    Some(out)
}

/// BT.CPP's chrono port types that a `core::time::Duration` constructor
/// takes whole: import writes `Duration::from_millis(N)` for the first,
/// export reads the second back to the first.
pub const CHRONO: [(&str, &str); 4] = [
    ("std::chrono::nanoseconds", "from_nanos"),
    ("std::chrono::microseconds", "from_micros"),
    ("std::chrono::milliseconds", "from_millis"),
    ("std::chrono::seconds", "from_secs"),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_and_methods_convert_both_ways() {
        for (id, method) in [
            ("OpenDoor", "open_door"),
            ("IsDoorClosed", "is_door_closed"),
            ("SaySomething2", "say_something2"),
            ("Move2D", "move2_d"),
            ("HTTPGet", "HTTPGet"),
            ("open_door", "open_door"),
            ("Move", "r#move"),
        ] {
            assert_eq!(method_for(id).as_deref(), Some(method), "{id}");
        }
        assert_eq!(id_for("open_door"), "OpenDoor");
        assert_eq!(id_for("HTTPGet"), "HTTPGet");
        assert_eq!(id_for("r#move"), "Move");
        assert_eq!(method_for("Open Door"), None);
    }

    #[test]
    fn literals_escape() {
        assert_eq!(rust_string("a\"b\\c\n"), r#""a\"b\\c\n""#);
        assert_eq!(
            xml_attr("a<b & \"c\"").unwrap(),
            "a&lt;b &amp; &quot;c&quot;"
        );
        assert_eq!(xml_attr("\u{1}"), None);
    }
}
