//! The XML written: elements with attributes, printed with two-space
//! indentation and escaped values.

use crate::names::xml_attr;

/// One element.
#[derive(Clone, Debug, Default)]
pub struct Element {
    /// The tag.
    pub tag: String,
    /// The attributes, in order.
    pub attrs: Vec<(String, String)>,
    /// The children.
    pub children: Vec<Element>,
    /// For `<SubTree>` whose remapping export decides: the callee.
    pub autoremap_of: Option<usize>,
    /// XML comments written before the element.
    pub comments: Vec<String>,
}

impl Element {
    /// An element without attributes or children.
    pub fn new(tag: impl Into<String>) -> Self {
        Element {
            tag: tag.into(),
            ..Element::default()
        }
    }

    /// Adds an attribute.
    pub fn attr(&mut self, name: impl Into<String>, value: impl Into<String>) {
        self.attrs.push((name.into(), value.into()));
    }

    /// Writes the element at `depth`; `Err` with the offending value when a
    /// value holds a character XML cannot carry.
    pub fn write(&self, depth: usize, out: &mut String) -> Result<(), String> {
        let pad = "  ".repeat(depth);
        for c in &self.comments {
            let mut text = c.trim().replace("--", "- -");
            if text.ends_with('-') {
                text.push(' ');
            }
            out.push_str(&format!("{pad}<!-- {text} -->\n"));
        }
        out.push_str(&pad);
        out.push('<');
        out.push_str(&self.tag);
        for (n, v) in &self.attrs {
            let value = xml_attr(v).ok_or_else(|| v.clone())?;
            out.push_str(&format!(" {n}=\"{value}\""));
        }
        if self.children.is_empty() {
            out.push_str("/>\n");
            return Ok(());
        }
        out.push_str(">\n");
        for c in &self.children {
            c.write(depth + 1, out)?;
        }
        out.push_str(&format!("{pad}</{}>\n", self.tag));
        Ok(())
    }
}
