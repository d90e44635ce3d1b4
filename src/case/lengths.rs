//! Refusing arrays longer than their key takes: serde fills a fixed-size array (`[f64; 2]`,
//! a point) from the first elements of a longer TOML array and drops the rest, so a 3D point
//! `[1.0, 2.0, 3.0]` would be read as `[1.0, 2.0]` without a word. (A shorter one is refused
//! by the parser itself.)

use super::Case;
use super::locate::invalid;
use crate::error::CaseError;
use serde_json::Value as Read;
use toml::{Table, Value};

impl Case {
    /// Compares every array of the case text with the same key of the parsed case (written
    /// back as JSON, which holds any value the case does): a length that differs is an array
    /// the schema read only part of.
    pub(super) fn check_array_lengths(
        &self,
        resolved: &str,
        source: &str,
        origin: &str,
    ) -> Result<(), CaseError> {
        // Both conversions succeed for any case that parsed; if one did not, there would be
        // nothing to compare against, and the parse itself has already said what is wrong.
        let (Ok(given), Ok(Read::Object(read))) =
            (resolved.parse::<Table>(), serde_json::to_value(self))
        else {
            return Ok(());
        };
        match first_cut(&given, &read, "") {
            Some((key, given, read)) => Err(invalid(
                source,
                origin,
                &key,
                format!("invalid length {given}, expected an array of length {read}"),
            )),
            None => Ok(()),
        }
    }
}

/// The first key (dotted path) whose array is longer in `given` than in `read`, with both
/// lengths.
fn first_cut(
    given: &Table,
    read: &serde_json::Map<String, Read>,
    prefix: &str,
) -> Option<(String, usize, usize)> {
    given.iter().find_map(|(k, g)| {
        let key = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        cut_in_value(g, read.get(k)?, key)
    })
}

fn cut_in_value(given: &Value, read: &Read, key: String) -> Option<(String, usize, usize)> {
    match (given, read) {
        (Value::Table(g), Read::Object(r)) => first_cut(g, r, &key),
        (Value::Array(g), Read::Array(r)) if g.len() != r.len() => Some((key, g.len(), r.len())),
        (Value::Array(g), Read::Array(r)) => g
            .iter()
            .zip(r)
            .enumerate()
            .find_map(|(i, (g, r))| cut_in_value(g, r, format!("{key}.{i}"))),
        _ => None,
    }
}
