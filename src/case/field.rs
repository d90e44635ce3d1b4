//! Scalar fields in case files: a number, or an expression of `x`, `y` (m) and `t` (s),
//! e.g. `"60 + 10*sin(PI*x/1e-3)"` (exmex syntax: `+ - * / ^`, `sin cos tan exp ln sqrt abs
//! …`, constants `PI` and `E`, each function from the `libm` crate: [`super::field_ops`]). Used for initial velocity and temperature fields and for wall
//! temperatures that vary along the wall and in time.

use super::field_ops::LibmOps;
use exmex::prelude::*;
use serde::{Deserialize, Serialize};

/// A number or an expression, as written in the case file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum FieldSpec {
    /// A constant.
    Constant(f64),
    /// An expression of `x`, `y`, `t`.
    Expression(String),
}

impl Default for FieldSpec {
    fn default() -> Self {
        FieldSpec::Constant(0.0)
    }
}

impl From<f64> for FieldSpec {
    fn from(v: f64) -> Self {
        FieldSpec::Constant(v)
    }
}

/// A compiled field, ready to evaluate.
#[derive(Debug, Clone)]
pub enum Field {
    /// A constant.
    Constant(f64),
    /// A compiled expression and, for each of its variables (sorted by name, as exmex
    /// orders them), which of `x`, `y`, `t` it is.
    Expression(Box<FlatEx<f64, LibmOps>>, Vec<usize>),
}

impl FieldSpec {
    /// Compiles the field; `vars` are the variables it may use (a subset of `x`, `y`, `t`).
    /// The error says what is wrong, for the caller to attach the key.
    pub fn compile(&self, vars: &[&str]) -> Result<Field, String> {
        match self {
            FieldSpec::Constant(v) if v.is_finite() => Ok(Field::Constant(*v)),
            FieldSpec::Constant(v) => Err(format!("must be finite, got {v}")),
            FieldSpec::Expression(text) => {
                let expr = FlatEx::<f64, LibmOps>::parse(&expand_exponents(text))
                    .map_err(|e| format!("cannot parse the expression \"{text}\": {e}"))?;
                let mut slots = Vec::new();
                for name in expr.var_names() {
                    match ["x", "y", "t"].iter().position(|v| v == name) {
                        Some(slot) if vars.contains(&name.as_str()) => slots.push(slot),
                        _ => {
                            return Err(format!(
                                "the expression \"{text}\" uses `{name}`; it may use only {}",
                                vars.join(", ")
                            ));
                        }
                    }
                }
                Ok(Field::Expression(Box::new(expr), slots))
            }
        }
    }

    /// Whether the field depends on time.
    pub fn depends_on_time(&self) -> bool {
        match self {
            FieldSpec::Constant(_) => false,
            FieldSpec::Expression(_) => self
                .compile(&["x", "y", "t"])
                .map(|f| matches!(&f, Field::Expression(_, s) if s.contains(&2)))
                .unwrap_or(false),
        }
    }

    /// Whether the field depends on `x` or `y`.
    pub fn depends_on_space(&self) -> bool {
        match self {
            FieldSpec::Constant(_) => false,
            FieldSpec::Expression(_) => self
                .compile(&["x", "y", "t"])
                .map(|f| matches!(&f, Field::Expression(_, s) if s.contains(&0) || s.contains(&1)))
                .unwrap_or(false),
        }
    }
}

/// Rewrites number literals with an exponent (`1e-3`, `2.5E4`), which exmex does not
/// read, as plain decimals (`0.001`, `25000`).
fn expand_exponents(text: &str) -> String {
    let b = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < b.len() {
        let starts_number = (b[i].is_ascii_digit() || b[i] == b'.')
            && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_'));
        if !starts_number {
            // A whole character: `π` and `τ` are more than one byte.
            let c = text[i..].chars().next().unwrap_or_default();
            out.push(c);
            i += c.len_utf8().max(1);
            continue;
        }
        let mut j = i;
        while j < b.len() && (b[j].is_ascii_digit() || b[j] == b'.') {
            j += 1;
        }
        let mut k = j;
        if k < b.len() && (b[k] == b'e' || b[k] == b'E') {
            k += 1;
            if k < b.len() && (b[k] == b'+' || b[k] == b'-') {
                k += 1;
            }
            let digits = k;
            while k < b.len() && b[k].is_ascii_digit() {
                k += 1;
            }
            if k > digits
                && let Ok(v) = text[i..k].parse::<f64>()
            {
                out.push_str(&format!("{v}"));
                i = k;
                continue;
            }
        }
        out.push_str(&text[i..j]);
        i = j;
    }
    out
}

impl Field {
    /// The value at `(x, y)` and time `t`; a non-finite result (a division by zero in the
    /// expression) is returned as is, for the caller to report.
    pub fn eval(&self, x: f64, y: f64, t: f64) -> f64 {
        match self {
            Field::Constant(v) => *v,
            Field::Expression(expr, slots) => {
                let all = [x, y, t];
                let mut vals = [0.0; 3];
                for (k, &s) in slots.iter().enumerate() {
                    vals[k] = all[s];
                }
                expr.eval(&vals[..slots.len()]).unwrap_or(f64::NAN)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_and_expression() {
        assert_eq!(
            FieldSpec::Constant(3.0)
                .compile(&[])
                .unwrap()
                .eval(1.0, 2.0, 0.0),
            3.0
        );
        let f = FieldSpec::Expression("y + 10*x + 100*t".into())
            .compile(&["x", "y", "t"])
            .unwrap();
        assert_eq!(f.eval(1.0, 2.0, 3.0), 312.0);
        let g = FieldSpec::Expression("sin(PI*x)".into())
            .compile(&["x"])
            .unwrap();
        assert!((g.eval(0.5, 0.0, 0.0) - 1.0).abs() < 1e-15);
    }

    /// Every function of exmex's default set is there, and computed by `libm`: the bits of
    /// an expression do not depend on the C library.
    #[test]
    fn functions_are_libm_s() {
        type Named = (&'static str, fn(f64) -> f64);
        let cases: [Named; 8] = [
            ("sin(x)", libm::sin),
            ("cos(x)", libm::cos),
            ("tan(x)", libm::tan),
            ("exp(x)", libm::exp),
            ("ln(x)", libm::log),
            ("tanh(x)", libm::tanh),
            ("cbrt(x)", libm::cbrt),
            ("x^0.7", |x| libm::pow(x, 0.7)),
        ];
        for (text, f) in cases {
            let field = FieldSpec::Expression(text.into()).compile(&["x"]).unwrap();
            for k in 1..200 {
                let x = 0.0137 * k as f64;
                assert_eq!(
                    field.eval(x, 0.0, 0.0).to_bits(),
                    f(x).to_bits(),
                    "{text} at {x}"
                );
            }
        }
        let all = "abs(x) + signum(x) + asin(x) + acos(x) + atan(x) + sinh(x) + cosh(x) \
                   + asinh(x) + acosh(1 + x) + atanh(x) + floor(x) + round(x) + ceil(x) \
                   + trunc(x) + fract(x) + sqrt(x) + log(x) + log2(x) + log10(x) \
                   + atan2(y, x) + min(x, y) + max(x, y) + PI + π + E + e + TAU + τ";
        let field = FieldSpec::Expression(all.into())
            .compile(&["x", "y"])
            .unwrap();
        assert!(field.eval(0.5, 0.25, 0.0).is_finite());
    }

    #[test]
    fn exponent_literals() {
        assert_eq!(
            expand_exponents("x/1e-3 + 2.5E2*y - 3"),
            "x/0.001 + 250*y - 3"
        );
        let f = FieldSpec::Expression("(x/1e-3)^2".into())
            .compile(&["x"])
            .unwrap();
        assert!((f.eval(0.5e-3, 0.0, 0.0) - 0.25).abs() < 1e-12);
    }

    #[test]
    fn unknown_variable_is_refused() {
        let e = FieldSpec::Expression("x + t".into())
            .compile(&["x", "y"])
            .unwrap_err();
        assert!(e.contains("`t`"), "{e}");
        assert!(
            FieldSpec::Expression("x +* 2".into())
                .compile(&["x"])
                .is_err()
        );
    }
}
