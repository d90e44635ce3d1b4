//! The inline form of a sweep on the command line: `--vary KEY=V1,V2,...` and `--set
//! KEY=VALUE`, values read as TOML where they are TOML.

use super::SweepError;
use super::axis::Axis;
use toml::Value;

/// Parses `KEY=V1,V2,...`; a value is a TOML value (`0.5`, `true`, `[1.0, 2.0]`, `"mls"`)
/// or else a bare string; commas inside brackets or quotes do not split.
pub fn parse_vary(arg: &str) -> Result<Axis, SweepError> {
    let invalid = |key: &str, message: &str| SweepError::Invalid {
        origin: "--vary".into(),
        key: key.to_string(),
        message: message.to_string(),
    };
    let (key, list) = arg.split_once('=').ok_or_else(|| {
        invalid(
            arg,
            "expected KEY=V1,V2,..., e.g. --vary discretization.dx=0.04,0.02",
        )
    })?;
    let key = key.trim();
    if key.is_empty() || key.split('.').any(str::is_empty) {
        return Err(invalid(key, "the key is empty or has an empty part"));
    }
    let pieces = split_top_level(list);
    if pieces.iter().all(|p| p.trim().is_empty()) {
        return Err(invalid(key, "an empty list of values"));
    }
    if pieces.iter().any(|p| p.trim().is_empty()) {
        return Err(invalid(key, "an empty value in the list"));
    }
    Ok(Axis {
        key: key.to_string(),
        values: pieces.iter().map(|p| parse_value(p.trim())).collect(),
    })
}

/// Parses `--set KEY=VALUE` arguments into fixed overrides (values as in `--vary`).
pub fn parse_set(set: &[String]) -> Result<Vec<(String, Value)>, SweepError> {
    set.iter()
        .map(|s| {
            let (key, raw) = s.split_once('=').ok_or_else(|| SweepError::Invalid {
                origin: "--set".into(),
                key: s.clone(),
                message: "expected KEY=VALUE".into(),
            })?;
            Ok((key.trim().to_string(), parse_value(raw.trim())))
        })
        .collect()
}

fn parse_value(raw: &str) -> Value {
    toml::from_str::<toml::Table>(&format!("v = {raw}"))
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| Value::String(raw.to_string()))
}

fn split_top_level(s: &str) -> Vec<String> {
    let mut out = vec![String::new()];
    let (mut depth, mut quote) = (0i32, None);
    for c in s.chars() {
        match (c, quote) {
            ('"' | '\'', None) => quote = Some(c),
            (q, Some(open)) if q == open => quote = None,
            ('[' | '{', None) => depth += 1,
            (']' | '}', None) => depth -= 1,
            (',', None) if depth == 0 => {
                out.push(String::new());
                continue;
            }
            _ => {}
        }
        out.last_mut().expect("never empty").push(c);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inline_lists() {
        let a = parse_vary("gravity=[0.0, -9.81],[0,-1], morris").unwrap();
        assert_eq!(a.values.len(), 3);
        assert_eq!(a.values[2], Value::String("morris".into()));
        assert!(parse_vary("x=").is_err());
        assert!(parse_vary("x=1,,2").is_err());
    }
}
