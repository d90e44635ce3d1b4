//! Small linear-algebra vocabulary shared by every module (2D; f64 throughout, except the
//! eight-lane f32 vectors of the mixed-precision pair loop).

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

/// Eight `f32` lanes: the mixed-precision pair loop ([`crate::lanes`]) computes the pair
/// terms of eight fluid particles at once in these (one AVX register).
pub type F8 = wide::f32x8;

/// Number of lanes of [`F8`].
pub const LANES: usize = 8;

/// `1/√x` in each lane to about two units in the last place: the hardware estimate (12
/// bits) refined by one Newton step, on the multiply-add units instead of the divider (a
/// square root and a division were the slowest of the mixed pass's pair terms).
#[inline(always)]
pub fn inv_sqrt(x: F8) -> F8 {
    let y = x.recip_sqrt();
    y * (F8::splat(1.5) - F8::splat(0.5) * x * y * y)
}

/// A vector of eight 2D vectors, one per lane.
#[derive(Clone, Copy, Debug)]
pub struct V8 {
    /// x components.
    pub x: F8,
    /// y components.
    pub y: F8,
}

impl V8 {
    /// `(x, y)` in every lane.
    #[inline(always)]
    pub fn splat(x: f32, y: f32) -> Self {
        Self {
            x: F8::splat(x),
            y: F8::splat(y),
        }
    }

    /// The dot product, lane by lane.
    #[inline(always)]
    pub fn dot(self, o: Self) -> F8 {
        self.x.mul_add(o.x, self.y * o.y)
    }

    /// `s · self`, lane by lane.
    #[inline(always)]
    pub fn scale(self, s: F8) -> Self {
        Self {
            x: self.x * s,
            y: self.y * s,
        }
    }
}

impl std::ops::Sub for V8 {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self {
            x: self.x - o.x,
            y: self.y - o.y,
        }
    }
}

impl std::ops::Neg for V8 {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self {
            x: -self.x,
            y: -self.y,
        }
    }
}

impl std::ops::AddAssign for V8 {
    #[inline(always)]
    fn add_assign(&mut self, o: Self) {
        self.x += o.x;
        self.y += o.y;
    }
}
