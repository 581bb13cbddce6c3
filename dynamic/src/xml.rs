//! Trees loaded from BehaviorTree.CPP v4 XML, through `bt_xml`'s import:
//! the `.bt` text `btc import` writes, loaded as any other.

use crate::error::LoadError;
use crate::registry::Registry;
use crate::tree::DynTree;
use bt_grammar::{Error, Span};
use bt_xml::{Imported, XmlError};

impl<C: ?Sized + 'static> DynTree<C> {
    /// Loads the main tree of BehaviorTree.CPP v4 XML: the one its
    /// `main_tree_to_execute` names, else its first `<BehaviorTree>`.
    ///
    /// The XML is imported as `btc import` imports it (`bt_xml::import`),
    /// and its leaves are looked up in `registry` by the canonical text of
    /// what the import writes for them: `<OpenDoor/>` is `ctx.open_door()`,
    /// `<Say message="hi"/>` is `ctx.say("hi")`, `<Script code="a:=1"/>` is
    /// `ctx.a = 1` (`btc import FILE.xml` shows every one). Every error,
    /// the import's and a leaf the registry lacks alike, is shown at its
    /// element's line and column of `xml`.
    pub fn load_xml(xml: &str, registry: &Registry<C>) -> Result<Self, LoadError> {
        let imported = import(xml)?;
        let mut tree =
            Self::load(&imported.bt, registry).map_err(|e| in_xml(xml, &imported, &e))?;
        tree.relines(xml_lines(&imported));
        Ok(tree)
    }

    /// Loads the tree of `xml` whose `<BehaviorTree ID>` is `name`.
    pub fn load_xml_tree(xml: &str, name: &str, registry: &Registry<C>) -> Result<Self, LoadError> {
        let imported = import(xml)?;
        let mut tree = Self::load_tree(&imported.bt, name, registry)
            .map_err(|e| in_xml(xml, &imported, &e))?;
        tree.relines(xml_lines(&imported));
        Ok(tree)
    }

    /// [`reload`](Self::reload) from XML: the new tree is built first, and
    /// on an error this tree is left exactly as it was; otherwise this tree
    /// is halted on `ctx` and the new one takes its place. The tree taken
    /// is the main one, or the one of the name it was loaded by.
    pub fn reload_xml(&mut self, xml: &str, ctx: &mut C) -> Result<(), LoadError> {
        let imported = import(xml)?;
        self.reload(&imported.bt, ctx)
            .map_err(|e| in_xml(xml, &imported, &e))?;
        self.relines(xml_lines(&imported));
        Ok(())
    }
}

/// The import of `xml`, its errors as a [`LoadError`] of the XML.
fn import(xml: &str) -> Result<Imported, LoadError> {
    bt_xml::import(xml).map_err(|errors| {
        let errors = errors.iter().map(|e| xml_error(xml, e)).collect();
        LoadError::new(xml, errors)
    })
}

/// An import error as a grammar error under the XML it is about.
fn xml_error(xml: &str, e: &XmlError) -> Error {
    Error::new(span_at(xml, e.line, e.column), e.message.clone())
}

/// The errors of loading the imported text, each moved to the element
/// (or hook attribute) its text was written for.
fn in_xml(xml: &str, imported: &Imported, error: &LoadError) -> LoadError {
    let errors = error
        .errors()
        .iter()
        .map(|e| {
            let span = imported
                .origin(e.span.start)
                .map_or(Span::new(0, 0), |o| span_at(xml, o.line, o.column));
            // The import's words: the DSL's "text" is the user's document.
            let message = e
                .message
                .replace("this text has no tree", "the XML has no tree");
            let moved = Error::new(span, message);
            match &e.help {
                Some(help) => moved.with_help(help.clone()),
                None => moved,
            }
        })
        .collect();
    LoadError::new(xml, errors)
}

/// The XML line of each line of the imported text: that of the last tree
/// or node whose text starts on it (one node a line, after its hooks'
/// lines), 0 for the lines of none.
fn xml_lines(imported: &Imported) -> impl Fn(u32) -> u32 + use<> {
    let bt = imported.bt.as_bytes();
    let mut lines = vec![0; 2];
    let (mut at, mut line) = (0, 1);
    // Origins come in the order of their offsets.
    for o in &imported.origins {
        let to = o.offset.min(bt.len());
        line += bt[at.min(to)..to].iter().filter(|&&b| b == b'\n').count();
        at = to;
        lines.resize(lines.len().max(line + 1), 0);
        lines[line] = o.line;
    }
    move |line| lines.get(line as usize).copied().unwrap_or(0)
}

/// The span of the name at `line`:`column` (from 1, in characters) of
/// `text`: an element's `<Name`, or an attribute's name.
fn span_at(text: &str, line: u32, column: u32) -> Span {
    let start = text
        .split_inclusive('\n')
        .take(line.saturating_sub(1) as usize)
        .map(str::len)
        .sum::<usize>();
    let rest = &text[start..];
    let rest = rest.split('\n').next().unwrap_or_default();
    let col = rest
        .char_indices()
        .nth(column.saturating_sub(1) as usize)
        .map_or(rest.len(), |(i, _)| i);
    let at = start + col;
    let word = text[at..]
        .char_indices()
        .skip(usize::from(text[at..].starts_with('<')))
        .find(|&(_, c)| !(c.is_alphanumeric() || matches!(c, '_' | '-' | ':' | '.')))
        .map_or(text.len() - at, |(i, _)| i);
    let first = text[at..].chars().next().map_or(0, char::len_utf8);
    Span::new(at, at + word.max(first))
}

#[cfg(test)]
mod tests {
    use super::span_at;

    #[test]
    fn a_span_covers_the_element_name_or_the_attribute() {
        let xml = "<root>\n  <Sequence name=\"s\">\n    <Été/>\n";
        let s = span_at(xml, 2, 3);
        assert_eq!(&xml[s.start..s.end], "<Sequence");
        let s = span_at(xml, 2, 13);
        assert_eq!(&xml[s.start..s.end], "name");
        let s = span_at(xml, 3, 5);
        assert_eq!(&xml[s.start..s.end], "<Été");
        // Past the end: an empty place at the end, never a panic.
        let s = span_at(xml, 9, 9);
        assert!(s.start <= xml.len() && s.end <= xml.len());
    }
}
