//! Finding the line of a dotted key path (`fluid.blocks.0.max`) in case text, so that
//! validation errors can point at the line to fix.

use crate::error::CaseError;

use std::ops::Range;
use toml_edit::{Document, Item, TableLike, Value};

/// 1-based line of the value at `key` in `text`, or of the deepest parent that exists.
pub fn line_of(text: &str, key: &str) -> Option<usize> {
    let doc = Document::parse(text).ok()?;
    let mut item: &Item = doc.as_item();
    let mut best: Option<usize> = None;
    for seg in key.split('.') {
        let (next, key_span) = match seg.parse::<usize>() {
            Ok(i) => (item.get(i), None),
            Err(_) => {
                let kv = item.as_table_like().and_then(|t| t.get_key_value(seg));
                (kv.map(|(_, v)| v), kv.and_then(|(k, _)| k.span()))
            }
        };
        let Some(next) = next else { break };
        if let Some(span) = next.span().or(key_span) {
            best = Some(span.start);
        }
        item = next;
    }
    best.map(|offset| line_at(text, offset))
}

/// 1-based line of byte `offset` of `text`.
pub fn line_at(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// The dotted path (`fluid.blocks.0.max`) of the deepest key whose name or value spans
/// byte `at` of `text`: what a parser's error at `at` is about.
pub fn key_at(text: &str, at: usize) -> Option<String> {
    let doc = Document::parse(text).ok()?;
    let mut found = None;
    walk_item(doc.as_item(), at, &mut Vec::new(), &mut found);
    found
}

fn spans(s: Option<Range<usize>>, at: usize) -> bool {
    s.is_some_and(|s| s.contains(&at))
}

fn walk_item(item: &Item, at: usize, path: &mut Vec<String>, found: &mut Option<String>) {
    match item {
        Item::Value(v) => walk_value(v, at, path, found),
        Item::ArrayOfTables(a) => {
            for (i, t) in a.iter().enumerate() {
                path.push(i.to_string());
                walk_table(t, at, path, found);
                path.pop();
            }
        }
        _ => {
            if let Some(t) = item.as_table_like() {
                walk_table(t, at, path, found);
            }
        }
    }
}

/// The keys of a table or an inline table.
fn walk_table(t: &dyn TableLike, at: usize, path: &mut Vec<String>, found: &mut Option<String>) {
    for (name, _) in t.iter() {
        let Some((key, value)) = t.get_key_value(name) else {
            continue;
        };
        path.push(name.to_string());
        if spans(key.span(), at) || spans(value.span(), at) {
            *found = Some(path.join("."));
        }
        walk_item(value, at, path, found);
        path.pop();
    }
}

fn walk_value(v: &Value, at: usize, path: &mut Vec<String>, found: &mut Option<String>) {
    match v {
        Value::Array(a) => {
            for (i, e) in a.iter().enumerate() {
                path.push(i.to_string());
                if spans(e.span(), at) {
                    *found = Some(path.join("."));
                }
                walk_value(e, at, path, found);
                path.pop();
            }
        }
        Value::InlineTable(t) => walk_table(t, at, path, found),
        _ => {}
    }
}

/// Builds [`CaseError::Invalid`] for `key`, with its line in `text`.
pub(crate) fn invalid(
    text: &str,
    origin: &str,
    key: &str,
    message: impl Into<String>,
) -> CaseError {
    CaseError::Invalid {
        origin: origin.to_string(),
        key: key.to_string(),
        line: line_of(text, key),
        message: message.into(),
    }
}

/// `Ok` when `v` is a finite positive number, else the error at `key`.
pub(super) fn positive(text: &str, origin: &str, key: &str, v: f64) -> Result<(), CaseError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(invalid(
            text,
            origin,
            key,
            format!("must be a positive number, got {v}"),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_key_at_an_offset_is_found_in_tables_arrays_and_inline_tables() {
        let text = "[fluid]\ndensity = \"x\"\n[[fluid.blocks]]\nmin = [0.0, 1.0]\n[bodies.box]\nshape = { kind = \"box\", size = 2 }\n";
        let at = |needle: &str| text.find(needle).unwrap();
        assert_eq!(key_at(text, at("\"x\"")).as_deref(), Some("fluid.density"));
        assert_eq!(
            key_at(text, at("density")).as_deref(),
            Some("fluid.density")
        );
        assert_eq!(
            key_at(text, at("1.0")).as_deref(),
            Some("fluid.blocks.0.min.1")
        );
        assert_eq!(
            key_at(text, at("size")).as_deref(),
            Some("bodies.box.shape.size")
        );
    }
}
