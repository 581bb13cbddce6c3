//! The parameters of the catalogue's kinds, read from their BT.CPP ports
//! and converted by their `ParamKind`, so a new parameterised kind needs no
//! code here.

use super::*;
use bt_nodes::{KindInfo, NodeKind, Param, ParamKind};

impl Reader<'_> {
    /// The DSL head of a catalogued node: `keyword`, `keyword(value)` for a
    /// sole required parameter (`repeat(3)`), or `keyword(name = value, ..)`
    /// with only the optional parameters that were written, so the text says
    /// which defaults it overrides. `n` is the number of children.
    pub(super) fn head(
        &mut self,
        e: X<'_, '_>,
        id: &str,
        info: &KindInfo,
        n: usize,
    ) -> Option<String> {
        let mut written = Vec::new();
        for p in info.params {
            if let Some(v) = self.param(e, id, info, p, n)? {
                written.push((p.name, v));
            }
        }
        let kw = info.keyword;
        Some(match (info.params, written.as_slice()) {
            (_, []) => kw.to_owned(),
            ([only], [(_, v)]) if only.default.is_none() => format!("{kw}({v})"),
            _ => {
                let params: Vec<String> =
                    written.iter().map(|(k, v)| format!("{k} = {v}")).collect();
                format!("{kw}({})", params.join(", "))
            }
        })
    }

    /// Parameter `p` as DSL text; `Some(None)` when it is absent and has a
    /// default, `None` after an error.
    fn param(
        &mut self,
        e: X<'_, '_>,
        id: &str,
        info: &KindInfo,
        p: &Param,
        n: usize,
    ) -> Option<Option<String>> {
        let attr = p.btcpp;
        let value = match p.kind {
            ParamKind::Count => self.count(e, id, attr)?,
            ParamKind::Threshold => self.threshold(e, id, info, p, n)?,
            ParamKind::Duration => self.millis(e, id, attr)?,
            ParamKind::Flag => self.flag(e, attr)?,
        };
        if value.is_some() || p.default.is_some() {
            return Some(value);
        }
        let what = match p.kind {
            ParamKind::Count => "a count or -1 for forever",
            ParamKind::Threshold => "a number of children",
            ParamKind::Duration => "in milliseconds",
            ParamKind::Flag => "`true` or `false`",
        };
        self.error(self.at(e), format!("`{id}` needs `{attr}`, {what}"));
        None
    }

    /// A count, `-1` being `forever`.
    fn count(&mut self, e: X<'_, '_>, id: &str, attr: &str) -> Option<Option<String>> {
        match self.int(e, id, attr)? {
            None => Some(None),
            Some(-1) => Some(Some("forever".to_owned())),
            Some(v) if v >= 0 => Some(Some(v.to_string())),
            Some(v) => {
                self.error(
                    self.attr_at(e, attr),
                    format!("`{attr}=\"{v}\"`: expected a count, or -1 for forever"),
                );
                None
            }
        }
    }

    /// A duration in milliseconds, as a DSL literal.
    fn millis(&mut self, e: X<'_, '_>, id: &str, attr: &str) -> Option<Option<String>> {
        match self.int(e, id, attr)? {
            None => Some(None),
            Some(v) if v >= 0 => Some(Some(format!("{v}ms"))),
            Some(v) => {
                self.error(
                    self.attr_at(e, attr),
                    format!("`{attr}=\"{v}\"` of `{id}` must not be negative"),
                );
                None
            }
        }
    }

    /// A flag, in any of BT.CPP's boolean spellings.
    fn flag(&mut self, e: X<'_, '_>, attr: &str) -> Option<Option<String>> {
        let Some(v) = e.attribute(attr).map(str::trim) else {
            return Some(None);
        };
        match parse_bool(v) {
            Some(b) => Some(Some(b.to_string())),
            None => {
                self.error(
                    self.attr_at(e, attr),
                    format!("`{attr}=\"{v}\"`: expected `true` or `false`"),
                );
                None
            }
        }
    }

    /// PAR-1: a threshold counts back from the children when negative and
    /// cannot exceed their number.
    fn threshold(
        &mut self,
        e: X<'_, '_>,
        id: &str,
        info: &KindInfo,
        p: &Param,
        n: usize,
    ) -> Option<Option<String>> {
        let attr = p.btcpp;
        let Some(v) = self.int(e, id, attr)? else {
            return Some(None);
        };
        let n_i = n as i64;
        let resolved = if v < 0 { n_i + v + 1 } else { v };
        if resolved == 0 && info.kind == NodeKind::Parallel {
            self.parallel_zero(e, p, v);
            return None;
        }
        if (0..=n_i).contains(&resolved) {
            return Some(Some(v.to_string()));
        }
        self.error(
            self.attr_at(e, attr),
            format!(
                "`{attr}=\"{v}\"` does not fit {n} children; use a value from -{} to {n}",
                n + 1
            ),
        );
        None
    }

    /// `Parallel`'s thresholds cannot be 0, which the DSL refuses as the
    /// grammar does for `parallel` (semantics section 10).
    fn parallel_zero(&mut self, e: X<'_, '_>, p: &Param, v: i64) {
        let attr = p.btcpp;
        let instead = if p.name == "success" { "1" } else { "-1" };
        self.error(
            self.attr_at(e, attr),
            format!("`{attr}=\"{v}\"` is 0, which makes BT.CPP's Parallel decide after its first child whatever it returned; the DSL refuses it: write {instead}"),
        );
    }

    /// An optional integer parameter; `Err` (as `None`) after an error.
    fn int(&mut self, e: X<'_, '_>, id: &str, attr: &str) -> Option<Option<i64>> {
        let Some(v) = e.attribute(attr) else {
            return Some(None);
        };
        match v.trim().parse::<i64>() {
            Ok(i) => Some(Some(i)),
            Err(_) => {
                let why = if v.trim().starts_with('{') {
                    "reads the blackboard; the DSL takes a literal"
                } else {
                    "is not an integer"
                };
                self.error(
                    self.attr_at(e, attr),
                    format!("`{attr}=\"{v}\"` of `{id}` {why}"),
                );
                None
            }
        }
    }
}
