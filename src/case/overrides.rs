//! `--set KEY=VALUE` overrides by dotted TOML path, applied to the case text before parsing,
//! so the resolved case (what `case.toml` records) is ordinary TOML.

use crate::error::CaseError;
use toml_edit::{DocumentMut, Item, Table, Value};

/// Applies each `KEY=VALUE` to `text` and returns the resolved TOML. `VALUE` is read as a
/// TOML value (`0.5`, `true`, `[1.0, 2.0]`, `"mls"`); anything that is not one is taken as a
/// string (`--set scheme.viscosity=morris`).
pub fn apply_overrides(text: &str, overrides: &[String]) -> Result<String, CaseError> {
    let mut doc: DocumentMut =
        text.parse()
            .map_err(|e: toml_edit::TomlError| CaseError::Parse {
                origin: "case file".into(),
                message: e.to_string(),
                key: None,
                line: e
                    .span()
                    .map(|s| crate::case::locate::line_at(text, s.start)),
            })?;
    for assignment in overrides {
        let err = |message: &str| CaseError::Override {
            assignment: assignment.clone(),
            message: message.to_string(),
        };
        let (key, raw) = assignment
            .split_once('=')
            .ok_or_else(|| err("expected KEY=VALUE, e.g. --set time.end=0.5"))?;
        let key = key.trim();
        let raw = raw.trim();
        if key.is_empty() || key.split('.').any(|s| s.is_empty()) {
            return Err(err("the key is empty or has an empty part"));
        }
        let value: Value = raw
            .parse::<Value>()
            .unwrap_or_else(|_| Value::from(raw.to_string()));
        let segments: Vec<&str> = key.split('.').collect();
        set_path(doc.as_table_mut(), &segments, value).map_err(|m| err(&m))?;
    }
    Ok(doc.to_string())
}

fn set_path(table: &mut Table, segments: &[&str], value: Value) -> Result<(), String> {
    let (first, rest) = segments.split_first().expect("non-empty path");
    if rest.is_empty() {
        table.insert(first, Item::Value(value));
        return Ok(());
    }
    let entry = table
        .entry(first)
        .or_insert_with(|| Item::Table(Table::new()));
    set_item(entry, first, rest, value)
}

fn set_item(item: &mut Item, name: &str, rest: &[&str], value: Value) -> Result<(), String> {
    if let Ok(index) = rest[0].parse::<usize>() {
        // An index into an array of tables (`fluid.blocks.0.max`) or an inline array.
        match item {
            Item::ArrayOfTables(aot) => {
                let len = aot.len();
                let t = aot
                    .get_mut(index)
                    .ok_or_else(|| format!("`{name}` has {len} entries, no index {index}"))?;
                if rest.len() == 1 {
                    return Err(format!("`{name}.{index}` is a table; name a key inside it"));
                }
                set_path(t, &rest[1..], value)
            }
            Item::Value(Value::Array(arr)) if rest.len() == 1 => {
                let len = arr.len();
                let slot = arr
                    .get_mut(index)
                    .ok_or_else(|| format!("`{name}` has {len} entries, no index {index}"))?;
                *slot = value;
                Ok(())
            }
            _ => Err(format!("`{name}` is not an array")),
        }
    } else if let Some(t) = item.as_table_mut() {
        set_path(t, rest, value)
    } else if let Some(t) = item.as_inline_table_mut() {
        if rest.len() == 1 {
            t.insert(rest[0], value);
            Ok(())
        } else {
            Err(format!(
                "`{name}` is an inline table; set its keys one level deep"
            ))
        }
    } else {
        Err(format!("`{name}` is a value, not a table"))
    }
}
