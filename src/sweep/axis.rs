//! One varied key of a sweep and its values, as a sweep file or `--vary` gives it.

use toml::Value;

/// One varied key and its values, in order.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// Dotted key of the case (`discretization.dx`).
    pub key: String,
    /// Its values.
    pub values: Vec<Value>,
}
