//! Pair loops take a particle's neighbour candidates four at a time: the candidates' data is
//! gathered into lanes first, then the terms compute on all four pairs at once with
//! [`Scalar`] and [`Vector`], whose operations act lane by lane in vector instructions
//! (`wide`'s f64x4: two lanes per SSE2 instruction). Every lane keeps partial sums
//! of its own, added in a fixed order at the end, so no sum depends on the thread count.

use glam::DVec2;
use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};
use wide::{f64x4, u64x4};

/// Lanes per group of candidates: measured faster than 2 and 8.
pub const LANES: usize = 4;

/// A value per lane: arithmetic on it is two SSE2 instructions (or one AVX), whatever the
/// compiler's vectoriser would make of the same lines on arrays.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Scalar(pub f64x4);

impl Scalar {
    pub const ZERO: Self = Self(f64x4::ZERO);

    #[inline(always)]
    pub fn splat(value: f64) -> Self {
        Self(f64x4::splat(value))
    }

    #[inline(always)]
    pub fn from_array(lanes: [f64; LANES]) -> Self {
        Self(f64x4::from_array(lanes))
    }

    /// The value of lane `k`.
    #[inline(always)]
    pub fn lane(self, k: usize) -> f64 {
        self.0.as_array()[k]
    }

    /// `f` of each lane, one lane at a time: for functions with no lane-wise form.
    #[inline(always)]
    pub fn map(self, f: impl Fn(f64) -> f64) -> Self {
        Self::from_array(self.0.to_array().map(f))
    }

    #[inline(always)]
    pub fn sqrt(self) -> Self {
        Self(self.0.sqrt())
    }

    /// The lane's own value where it exceeds `other`'s, else `other`'s (x86 `maxpd`).
    #[inline(always)]
    pub fn max(self, other: Self) -> Self {
        Self(self.0.fast_max(other.0))
    }

    /// The lane's own value where it is below `other`'s, else `other`'s (x86 `minpd`).
    #[inline(always)]
    pub fn min(self, other: Self) -> Self {
        Self(self.0.fast_min(other.0))
    }

    /// `value` in the lanes where `self` is below `limit`, zero in the others.
    #[inline(always)]
    pub fn below_or_zero(self, limit: f64, value: Self) -> Self {
        Self(self.0.simd_lt(f64x4::splat(limit)).select(value.0, f64x4::ZERO))
    }

    /// The sum of the lanes, in a fixed order.
    #[inline(always)]
    pub fn total(self) -> f64 {
        let a = self.0.as_array();
        (a[0] + a[1]) + (a[2] + a[3])
    }
}

/// A 2D vector per lane, a component per [`Scalar`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vector {
    pub x: Scalar,
    pub y: Scalar,
}

impl Vector {
    #[inline(always)]
    pub fn splat(v: DVec2) -> Self {
        Self { x: Scalar::splat(v.x), y: Scalar::splat(v.y) }
    }

    #[inline(always)]
    pub fn from_arrays(x: [f64; LANES], y: [f64; LANES]) -> Self {
        Self { x: Scalar::from_array(x), y: Scalar::from_array(y) }
    }

    /// x x' + y y', lane by lane (as `DVec2::dot`).
    #[inline(always)]
    pub fn dot(self, other: Self) -> Scalar {
        self.x * other.x + self.y * other.y
    }

    /// The vector of lane `k`.
    #[inline(always)]
    pub fn lane(self, k: usize) -> DVec2 {
        DVec2::new(self.x.lane(k), self.y.lane(k))
    }

    /// The sum of the lanes, in a fixed order.
    #[inline(always)]
    pub fn total(self) -> DVec2 {
        DVec2::new(self.x.total(), self.y.total())
    }
}

/// `Scalar op Scalar`, `Scalar op f64` and `f64 op Scalar`, lane by lane.
macro_rules! scalar_op {
    ($op:ident, $method:ident) => {
        impl $op for Scalar {
            type Output = Scalar;
            #[inline(always)]
            fn $method(self, rhs: Scalar) -> Scalar {
                Scalar(self.0.$method(rhs.0))
            }
        }
        impl $op<f64> for Scalar {
            type Output = Scalar;
            #[inline(always)]
            fn $method(self, rhs: f64) -> Scalar {
                Scalar(self.0.$method(f64x4::splat(rhs)))
            }
        }
        impl $op<Scalar> for f64 {
            type Output = Scalar;
            #[inline(always)]
            fn $method(self, rhs: Scalar) -> Scalar {
                Scalar(f64x4::splat(self).$method(rhs.0))
            }
        }
    };
}
scalar_op!(Add, add);
scalar_op!(Sub, sub);
scalar_op!(Mul, mul);
scalar_op!(Div, div);

impl Neg for Scalar {
    type Output = Scalar;
    #[inline(always)]
    fn neg(self) -> Scalar {
        Scalar(-self.0)
    }
}

impl Add for Vector {
    type Output = Vector;
    #[inline(always)]
    fn add(self, rhs: Vector) -> Vector {
        Vector { x: self.x + rhs.x, y: self.y + rhs.y }
    }
}

impl Sub for Vector {
    type Output = Vector;
    #[inline(always)]
    fn sub(self, rhs: Vector) -> Vector {
        Vector { x: self.x - rhs.x, y: self.y - rhs.y }
    }
}

impl Neg for Vector {
    type Output = Vector;
    #[inline(always)]
    fn neg(self) -> Vector {
        Vector { x: -self.x, y: -self.y }
    }
}

/// Each lane's vector scaled by that lane's value.
impl Mul<Vector> for Scalar {
    type Output = Vector;
    #[inline(always)]
    fn mul(self, v: Vector) -> Vector {
        Vector { x: self * v.x, y: self * v.y }
    }
}

impl Mul<Vector> for f64 {
    type Output = Vector;
    #[inline(always)]
    fn mul(self, v: Vector) -> Vector {
        Vector { x: self * v.x, y: self * v.y }
    }
}

/// `a op= b` as `a = a op b`.
macro_rules! assign_op {
    ($t:ty, $op:ident, $method:ident, $binary:ident) => {
        impl $op for $t {
            #[inline(always)]
            fn $method(&mut self, rhs: $t) {
                *self = (*self).$binary(rhs);
            }
        }
    };
}
assign_op!(Scalar, AddAssign, add_assign, add);
assign_op!(Scalar, SubAssign, sub_assign, sub);
assign_op!(Vector, AddAssign, add_assign, add);
assign_op!(Vector, SubAssign, sub_assign, sub);

/// cos x of each lane for 0 <= x <= 2 pi, within 1e-16 of the correctly rounded value, in
/// vector arithmetic (the library cosine is a call per lane):
/// x = q pi/2 + y with |y| <= pi/4, then the fdlibm kernels for sin y and cos y (musl
/// `__sin`, `__cos`).
#[inline(always)]
pub fn cos(x: Scalar) -> Scalar {
    // Round to nearest by adding and subtracting 1.5 * 2^52 (no rounding instruction in SSE2).
    const ROUND: f64 = 6755399441055744.0;
    // pi/2 as a 33-bit head, exact when multiplied by a small integer, and the tail.
    const PIO2_HI: f64 = 1.570_796_326_734_125_6;
    const PIO2_LO: f64 = 6.077_100_506_506_192e-11;
    let shifted = x * std::f64::consts::FRAC_2_PI + ROUND;
    let q = shifted - ROUND;
    let y = (x - q * PIO2_HI) - q * PIO2_LO;
    let z = y * y;
    let w = z * z;
    let cos_y = {
        const C: [f64; 6] = [
            0.041_666_666_666_666_6,
            -0.001_388_888_888_887_411,
            2.480_158_728_947_673e-5,
            -2.755_731_435_139_066_3e-7,
            2.087_572_321_298_175e-9,
            -1.135_964_755_778_819_5e-11,
        ];
        let r = z * (C[0] + z * (C[1] + z * C[2])) + w * w * (C[3] + z * (C[4] + z * C[5]));
        let hz = 0.5 * z;
        let one_minus_hz = 1.0 - hz;
        one_minus_hz + (((1.0 - one_minus_hz) - hz) + z * r)
    };
    let sin_y = {
        const S: [f64; 6] = [
            -0.166_666_666_666_666_32,
            0.008_333_333_333_322_49,
            -1.984_126_982_985_795e-4,
            2.755_731_370_707_006_8e-6,
            -2.505_076_025_340_686_3e-8,
            1.589_690_995_211_55e-10,
        ];
        let r = S[1] + z * (S[2] + z * S[3]) + z * w * (S[4] + z * S[5]);
        y + z * y * (S[0] + z * r)
    };
    // cos(q pi/2 + y) is cos y, -sin y, -cos y, sin y for q = 0, 1, 2, 3 (and cos y at 4).
    // The low bits of `shifted` hold q: bit masks select and negate.
    let (q_bits, one) = (shifted.0.to_bits(), u64x4::splat(1));
    let odd = u64x4::ZERO - (q_bits & one);
    let magnitude = (sin_y.0.to_bits() & odd) | (cos_y.0.to_bits() & !odd);
    Scalar(f64x4::from_bits(magnitude ^ (((q_bits + one) & u64x4::splat(2)) << 62)))
}
