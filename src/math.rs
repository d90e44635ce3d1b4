//! Small linear-algebra vocabulary shared by every module (2D, f64 throughout).

/// A 2D vector (position, velocity, force per unit depth).
pub type Vec2 = nalgebra::Vector2<f64>;
/// A 2×2 matrix (velocity gradient, kernel-gradient correction).
pub type Mat2 = nalgebra::Matrix2<f64>;

/// Converts to parry's vector type at the geometry boundary.
pub fn to_parry(v: Vec2) -> parry2d_f64::math::Vector {
    parry2d_f64::math::Vector::new(v.x, v.y)
}

/// Converts from parry's vector type.
pub fn from_parry(v: parry2d_f64::math::Vector) -> Vec2 {
    Vec2::new(v.x, v.y)
}
