//! Finding the line of a dotted key path (`fluid.blocks.0.max`) in case text, so that
//! validation errors can point at the line to fix.

use crate::error::CaseError;

use toml_edit::{Document, Item};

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
    best.map(|offset| text[..offset.min(text.len())].matches('\n').count() + 1)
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
