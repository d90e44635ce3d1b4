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

/// Eight `f32` lanes: the mixed-precision pair loop ([`crate::passes::mixed`]) computes the pair
/// terms of eight fluid particles at once in these (one AVX register).
pub type F8 = wide::f32x8;

/// Number of lanes of [`F8`].
pub const LANES: usize = 8;

/// `(√x, 1/√x)` in each lane: the exactly rounded square root, then the exactly rounded
/// reciprocal of it (the pair loop needs both, for the kernel's gradient factor). Both are
/// IEEE-754 operations, so every processor gives the same bits.
///
/// Not the hardware's reciprocal-square-root estimate (`rsqrt`, refined by a Newton step, as
/// once here): the instruction set leaves its bits to each processor, and Intel and AMD gave
/// one run two courses (`tests/determinism.rs` checks the binary for it). On the dam break
/// this costs about what the estimate did, and less than a first guess from the bit pattern
/// refined by Newton steps to the same accuracy (docs/determinism.md).
#[inline(always)]
pub fn sqrt_and_recip(x: F8) -> (F8, F8) {
    let r = x.sqrt();
    (r, F8::ONE / r)
}

/// The arithmetic the model's formulas are written in, once: `f64` for the scalar passes
/// and [`F8`] (eight `f32` lanes) for the mixed-precision ones. A formula generic over
/// `Real` is the one statement of its equation; each path instantiates it.
pub trait Real:
    Copy
    + std::ops::Add<Output = Self>
    + std::ops::Sub<Output = Self>
    + std::ops::Mul<Output = Self>
    + std::ops::Div<Output = Self>
    + std::ops::Neg<Output = Self>
    + std::ops::AddAssign
{
    /// The constant `x` (rounded to `f32` in lanes).
    fn c(x: f64) -> Self;
    /// `self · a + b`: one fused rounding in lanes (the multiply-add units), two in `f64`,
    /// whose scalar passes keep the separate products and sums they are validated with.
    fn mul_add(self, a: Self, b: Self) -> Self;
    /// The larger of `self` and `o` (finite values).
    fn max(self, o: Self) -> Self;
    /// The smaller of `self` and `o` (finite values).
    fn min(self, o: Self) -> Self;
    /// `yes()` where `self < bound`, else `no()`: a branch in `f64`, which evaluates only
    /// the piece it takes; both pieces and a blend in lanes.
    fn if_below(self, bound: Self, yes: impl FnOnce() -> Self, no: impl FnOnce() -> Self) -> Self;
}

impl Real for f64 {
    #[inline(always)]
    fn c(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn mul_add(self, a: Self, b: Self) -> Self {
        self * a + b
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        f64::max(self, o)
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        f64::min(self, o)
    }
    #[inline(always)]
    fn if_below(self, bound: Self, yes: impl FnOnce() -> Self, no: impl FnOnce() -> Self) -> Self {
        if self < bound { yes() } else { no() }
    }
}

impl Real for F8 {
    #[inline(always)]
    fn c(x: f64) -> Self {
        F8::splat(x as f32)
    }
    #[inline(always)]
    fn mul_add(self, a: Self, b: Self) -> Self {
        wide::f32x8::mul_add(self, a, b)
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        self.fast_max(o)
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        self.fast_min(o)
    }
    #[inline(always)]
    fn if_below(self, bound: Self, yes: impl FnOnce() -> Self, no: impl FnOnce() -> Self) -> Self {
        wide::Select::select(self.simd_lt(bound), yes(), no())
    }
}

/// A 2D vector of [`Real`]s: the vectors of the generic formulas.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Xy<T> {
    /// x component.
    pub x: T,
    /// y component.
    pub y: T,
}

/// Eight 2D vectors, one per lane.
pub type V8 = Xy<F8>;

impl<T: Real> Xy<T> {
    /// `(x, y)`.
    #[inline(always)]
    pub fn new(x: T, y: T) -> Self {
        Self { x, y }
    }

    /// The dot product `x·o.x + y·o.y`.
    #[inline(always)]
    pub fn dot(self, o: Self) -> T {
        self.x.mul_add(o.x, self.y * o.y)
    }

    /// `self · s`.
    #[inline(always)]
    pub fn scale(self, s: T) -> Self {
        Self {
            x: self.x * s,
            y: self.y * s,
        }
    }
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
}

impl From<Vec2> for Xy<f64> {
    #[inline(always)]
    fn from(v: Vec2) -> Self {
        Self { x: v.x, y: v.y }
    }
}

impl From<Xy<f64>> for Vec2 {
    #[inline(always)]
    fn from(v: Xy<f64>) -> Self {
        Vec2::new(v.x, v.y)
    }
}

impl<T: Real> std::ops::Add for Xy<T> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self {
            x: self.x + o.x,
            y: self.y + o.y,
        }
    }
}

impl<T: Real> std::ops::Sub for Xy<T> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self {
            x: self.x - o.x,
            y: self.y - o.y,
        }
    }
}

impl<T: Real> std::ops::Neg for Xy<T> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self {
            x: -self.x,
            y: -self.y,
        }
    }
}

impl<T: Real> std::ops::AddAssign for Xy<T> {
    #[inline(always)]
    fn add_assign(&mut self, o: Self) {
        self.x += o.x;
        self.y += o.y;
    }
}
