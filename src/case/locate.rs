//! Finding the line of a dotted key path (`fluid.blocks.0.max`) in case text, so that
//! validation errors can point at the line to fix.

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
