//! The scalar abstraction: one trait, [`Real`], implemented for `f64` and for
//! [`Mpfr`], a newtype over [`rug::Float`] that carries its precision in bits.
//!
//! `rug::Float` is not `Copy`, so neither num-traits' `Float` nor nalgebra's
//! `RealField` can carry it. Claim code, the Taylor integrator and the swimmer's
//! derived data are generic over [`Real`], so nothing that needs high precision
//! is written twice.
//!
//! Arithmetic goes through the standard operators, by value and by reference
//! (`a + &b`, `x *= &y`). The hot loops (Taylor coefficients, Horner) use the
//! in-place operations [`Real::add_mul`], [`Real::sub_mul`] and
//! [`Real::set_mul_sub_mul`], which map to MPFR's `fma`, `fms` and `fmms` and
//! allocate nothing.

use std::fmt::Debug;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use rug::float::{Constant, Round};
use rug::ops::Pow;
use rug::{Assign, Float};


/// Bits of an IEEE double's significand: the "precision" of `f64`.
pub const F64_BITS: u32 = 53;

/// A real scalar that may be `f64` or an MPFR float of any precision.
pub trait Real:
    Clone
    + Debug
    + PartialEq
    + PartialOrd
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + for<'a> Add<&'a Self, Output = Self>
    + for<'a> Sub<&'a Self, Output = Self>
    + for<'a> Mul<&'a Self, Output = Self>
    + for<'a> Div<&'a Self, Output = Self>
    + for<'a> AddAssign<&'a Self>
    + for<'a> SubAssign<&'a Self>
    + for<'a> MulAssign<&'a Self>
    + for<'a> DivAssign<&'a Self>
{
    /// Precision in bits of the significand (53 for `f64`).
    fn prec(&self) -> u32;
    /// `x` rounded to `prec` bits (`prec` is ignored by `f64`).
    fn from_f64(x: f64, prec: u32) -> Self;
    /// The exact integer `n` (for `f64`, exact up to 2⁵³).
    fn from_i64(n: i64, prec: u32) -> Self;
    /// A decimal string such as `"-0.5607"` or `"1e-3"`, correctly rounded to
    /// `prec` bits; `None` if it does not parse or is not finite.
    fn parse_decimal(s: &str, prec: u32) -> Option<Self>;
    /// π at `prec` bits.
    fn pi(prec: u32) -> Self;
    /// Machine epsilon at `prec` bits, 2^(1 − prec).
    fn epsilon(prec: u32) -> Self;
    /// Nearest `f64`.
    fn to_f64(&self) -> f64;
    /// Scientific decimal with `digits` significant digits.
    fn to_decimal(&self, digits: usize) -> String;
    /// Square root (NaN for negative input, as IEEE).
    fn sqrt(&self) -> Self;
    /// Sine.
    fn sin(&self) -> Self;
    /// Cosine.
    fn cos(&self) -> Self;
    /// Arc cosine.
    fn acos(&self) -> Self;
    /// Arc sine.
    fn asin(&self) -> Self;
    /// Four-quadrant arc tangent of `self / x`.
    fn atan2(&self, x: &Self) -> Self;
    /// Exponential.
    fn exp(&self) -> Self;
    /// Natural logarithm.
    fn ln(&self) -> Self;
    /// Absolute value.
    fn abs(&self) -> Self;
    /// Integer power.
    fn powi(&self, n: i32) -> Self;
    /// Neither NaN nor infinite.
    fn is_finite(&self) -> bool;
    /// `self += a * b` with one rounding (MPFR `fma`).
    fn add_mul(&mut self, a: &Self, b: &Self);
    /// `self -= a * b` with one rounding.
    fn sub_mul(&mut self, a: &Self, b: &Self);
    /// `self = a * b - c * d` with one rounding (MPFR `fmms`): the component of
    /// a cross product.
    fn set_mul_sub_mul(&mut self, a: &Self, b: &Self, c: &Self, d: &Self);
    /// `self = other`, keeping `self`'s storage.
    fn set(&mut self, other: &Self);
    /// `self = x`.
    fn set_f64(&mut self, x: f64);
    /// `self /= n` for a small positive integer.
    fn div_u32(&mut self, n: u32);
    /// `self *= n` for a small integer.
    fn mul_i32(&mut self, n: i32);

    /// Zero at this value's precision.
    fn zero_like(&self) -> Self {
        Self::from_f64(0.0, self.prec())
    }
    /// `x` at this value's precision.
    fn like(&self, x: f64) -> Self {
        Self::from_f64(x, self.prec())
    }
    /// Square.
    fn sqr(&self) -> Self {
        self.clone() * self
    }
    /// Larger of two values (the first if they compare equal or either is NaN).
    fn max_of(self, other: Self) -> Self {
        if other > self { other } else { self }
    }
    /// Smaller of two values.
    fn min_of(self, other: Self) -> Self {
        if other < self { other } else { self }
    }
    /// Sign as ±1 (+1 for zero).
    fn signum_like(&self) -> Self {
        if *self < self.zero_like() { self.like(-1.0) } else { self.like(1.0) }
    }
    /// Decimal digits that `prec` bits carry, ⌊prec·log₁₀2⌋.
    fn decimal_digits(&self) -> usize {
        (f64::from(self.prec()) * std::f64::consts::LOG10_2).floor() as usize
    }
}

impl Real for f64 {
    #[inline]
    fn prec(&self) -> u32 {
        F64_BITS
    }
    #[inline]
    fn from_f64(x: f64, _prec: u32) -> Self {
        x
    }
    #[inline]
    fn from_i64(n: i64, _prec: u32) -> Self {
        n as f64
    }
    fn parse_decimal(s: &str, _prec: u32) -> Option<Self> {
        s.trim().parse::<f64>().ok().filter(|x| x.is_finite())
    }
    fn pi(_prec: u32) -> Self {
        std::f64::consts::PI
    }
    fn epsilon(_prec: u32) -> Self {
        f64::EPSILON
    }
    #[inline]
    fn to_f64(&self) -> f64 {
        *self
    }
    fn to_decimal(&self, digits: usize) -> String {
        format!("{:.*e}", digits.saturating_sub(1), self)
    }
    #[inline]
    fn sqrt(&self) -> Self {
        f64::sqrt(*self)
    }
    #[inline]
    fn sin(&self) -> Self {
        f64::sin(*self)
    }
    #[inline]
    fn cos(&self) -> Self {
        f64::cos(*self)
    }
    fn acos(&self) -> Self {
        f64::acos(*self)
    }
    fn asin(&self) -> Self {
        f64::asin(*self)
    }
    fn atan2(&self, x: &Self) -> Self {
        f64::atan2(*self, *x)
    }
    fn exp(&self) -> Self {
        f64::exp(*self)
    }
    fn ln(&self) -> Self {
        f64::ln(*self)
    }
    #[inline]
    fn abs(&self) -> Self {
        f64::abs(*self)
    }
    fn powi(&self, n: i32) -> Self {
        f64::powi(*self, n)
    }
    #[inline]
    fn is_finite(&self) -> bool {
        f64::is_finite(*self)
    }
    #[inline]
    fn add_mul(&mut self, a: &Self, b: &Self) {
        *self += a * b;
    }
    #[inline]
    fn sub_mul(&mut self, a: &Self, b: &Self) {
        *self -= a * b;
    }
    #[inline]
    fn set_mul_sub_mul(&mut self, a: &Self, b: &Self, c: &Self, d: &Self) {
        *self = a * b - c * d;
    }
    #[inline]
    fn set(&mut self, other: &Self) {
        *self = *other;
    }
    #[inline]
    fn set_f64(&mut self, x: f64) {
        *self = x;
    }
    #[inline]
    fn div_u32(&mut self, n: u32) {
        *self /= f64::from(n);
    }
    #[inline]
    fn mul_i32(&mut self, n: i32) {
        *self *= f64::from(n);
    }
}

/// An MPFR float with its precision (bits), rounding to nearest.
///
/// Binary operations take the precision of the left operand, so values built
/// from one precision stay at it.
#[derive(Clone, Debug, PartialEq, PartialOrd)]
pub struct Mpfr(pub Float);

impl Mpfr {
    /// Value `x` at `prec` bits.
    pub fn new(x: f64, prec: u32) -> Self {
        Mpfr(Float::with_val(prec, x))
    }
    /// The inner `rug::Float`.
    pub fn inner(&self) -> &Float {
        &self.0
    }
}

impl std::fmt::Display for Mpfr {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.to_decimal(self.decimal_digits()))
    }
}

macro_rules! mpfr_binop {
    ($tr:ident, $m:ident, $tra:ident, $ma:ident) => {
        impl $tr for Mpfr {
            type Output = Mpfr;
            #[inline]
            fn $m(self, rhs: Mpfr) -> Mpfr {
                Mpfr((self.0).$m(&rhs.0))
            }
        }
        impl<'a> $tr<&'a Mpfr> for Mpfr {
            type Output = Mpfr;
            #[inline]
            fn $m(self, rhs: &'a Mpfr) -> Mpfr {
                Mpfr((self.0).$m(&rhs.0))
            }
        }
        impl<'a> $tra<&'a Mpfr> for Mpfr {
            #[inline]
            fn $ma(&mut self, rhs: &'a Mpfr) {
                (self.0).$ma(&rhs.0);
            }
        }
    };
}
mpfr_binop!(Add, add, AddAssign, add_assign);
mpfr_binop!(Sub, sub, SubAssign, sub_assign);
mpfr_binop!(Mul, mul, MulAssign, mul_assign);
mpfr_binop!(Div, div, DivAssign, div_assign);

impl Neg for Mpfr {
    type Output = Mpfr;
    #[inline]
    fn neg(self) -> Mpfr {
        Mpfr(-self.0)
    }
}

impl Real for Mpfr {
    #[inline]
    fn prec(&self) -> u32 {
        self.0.prec()
    }
    fn from_f64(x: f64, prec: u32) -> Self {
        Mpfr(Float::with_val(prec, x))
    }
    fn from_i64(n: i64, prec: u32) -> Self {
        Mpfr(Float::with_val(prec, n))
    }
    fn parse_decimal(s: &str, prec: u32) -> Option<Self> {
        let parsed = Float::parse(s.trim()).ok()?;
        let x = Float::with_val(prec, parsed);
        x.is_finite().then_some(Mpfr(x))
    }
    fn pi(prec: u32) -> Self {
        Mpfr(Float::with_val(prec, Constant::Pi))
    }
    fn epsilon(prec: u32) -> Self {
        let mut e = Float::with_val(prec, 1);
        e >>= prec - 1;
        Mpfr(e)
    }
    fn to_f64(&self) -> f64 {
        self.0.to_f64()
    }
    fn to_decimal(&self, digits: usize) -> String {
        if !self.0.is_finite() {
            return format!("{}", self.0.to_f64());
        }
        let digits = digits.max(1);
        self.0.to_string_radix_round(10, Some(digits), Round::Nearest)
    }
    fn sqrt(&self) -> Self {
        Mpfr(self.0.clone().sqrt())
    }
    fn sin(&self) -> Self {
        Mpfr(self.0.clone().sin())
    }
    fn cos(&self) -> Self {
        Mpfr(self.0.clone().cos())
    }
    fn acos(&self) -> Self {
        Mpfr(self.0.clone().acos())
    }
    fn asin(&self) -> Self {
        Mpfr(self.0.clone().asin())
    }
    fn atan2(&self, x: &Self) -> Self {
        Mpfr(self.0.clone().atan2(&x.0))
    }
    fn exp(&self) -> Self {
        Mpfr(self.0.clone().exp())
    }
    fn ln(&self) -> Self {
        Mpfr(self.0.clone().ln())
    }
    fn abs(&self) -> Self {
        Mpfr(self.0.clone().abs())
    }
    fn powi(&self, n: i32) -> Self {
        Mpfr(self.0.clone().pow(n))
    }
    fn is_finite(&self) -> bool {
        self.0.is_finite()
    }
    #[inline]
    fn add_mul(&mut self, a: &Self, b: &Self) {
        self.0 += &a.0 * &b.0;
    }
    #[inline]
    fn sub_mul(&mut self, a: &Self, b: &Self) {
        self.0 -= &a.0 * &b.0;
    }
    #[inline]
    fn set_mul_sub_mul(&mut self, a: &Self, b: &Self, c: &Self, d: &Self) {
        self.0.assign(&a.0 * &b.0 - &c.0 * &d.0);
    }
    #[inline]
    fn set(&mut self, other: &Self) {
        self.0.assign(&other.0);
    }
    #[inline]
    fn set_f64(&mut self, x: f64) {
        self.0.assign(x);
    }
    #[inline]
    fn div_u32(&mut self, n: u32) {
        self.0 /= n;
    }
    #[inline]
    fn mul_i32(&mut self, n: i32) {
        self.0 *= n;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn f64_and_mpfr_agree_on_elementary_functions() {
        let x = 0.7_f64;
        let y = Mpfr::from_f64(0.7, 200);
        for (a, b) in [
            (x.sin(), Real::sin(&y).to_f64()),
            (x.cos(), Real::cos(&y).to_f64()),
            (x.sqrt(), Real::sqrt(&y).to_f64()),
            (x.atan2(0.3), Real::atan2(&y, &Mpfr::from_f64(0.3, 200)).to_f64()),
            (x.acos(), Real::acos(&y).to_f64()),
        ] {
            assert_relative_eq!(a, b, max_relative = 4.0 * f64::EPSILON);
        }
    }

    #[test]
    fn decimal_parsing_is_exact_at_precision() {
        // 0.1 is not a binary fraction: at 300 bits it differs from the f64 0.1
        // in the 18th digit.
        let d = Mpfr::parse_decimal("0.1", 300).unwrap();
        let f = Mpfr::from_f64(0.1, 300);
        let diff = (d.clone() - &f).abs().to_f64();
        assert!(diff > 1e-18 && diff < 1e-17, "diff = {diff}");
        let ten = Mpfr::from_i64(10, 300);
        let one = d * &ten;
        let err = (one - &Mpfr::from_i64(1, 300)).abs().to_f64();
        assert!(err < 1e-88, "err = {err}");
        assert!(Mpfr::parse_decimal("nan", 100).is_none());
        assert!(Mpfr::parse_decimal("1e", 100).is_none());
        assert!(f64::parse_decimal("inf", 53).is_none());
    }

    #[test]
    fn fused_operations_match_plain_arithmetic() {
        let p = 128;
        let a = Mpfr::from_f64(1.5, p);
        let b = Mpfr::from_f64(-2.25, p);
        let c = Mpfr::from_f64(0.125, p);
        let d = Mpfr::from_f64(3.0, p);
        let mut z = Mpfr::from_f64(1.0, p);
        z.add_mul(&a, &b);
        assert_eq!(z.to_f64().to_bits(), (1.0f64 - 3.375).to_bits());
        z.set_mul_sub_mul(&a, &b, &c, &d);
        assert_eq!(z.to_f64().to_bits(), (-3.375f64 - 0.375).to_bits());
        z.div_u32(4);
        assert_eq!(z.to_f64().to_bits(), ((-3.375f64 - 0.375) / 4.0).to_bits());
        let e = Mpfr::epsilon(p);
        assert_eq!(e.to_f64().to_bits(), (2f64.powi(1 - 128)).to_bits());
    }
}
