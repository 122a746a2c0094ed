//! Ball (midpoint–radius) interval arithmetic with outward rounding.
//!
//! A ball ⟨m, r⟩ stands for the closed interval \[m − r, m + r\]. The centre
//! m is a floating-point number of the working precision ([`Mid`]: `f64`, or
//! MPFR through [`rug::Float`] at any precision); the radius r is an `f64`
//! that is always rounded upward. Every operation returns a ball that
//! contains the exact result of the operation applied to every pair of real
//! numbers in the operand balls (the inclusion property):
//!
//! * ⟨a, r⟩ ± ⟨b, s⟩ = ⟨fl(a ± b), r + s + e⟩,
//! * ⟨a, r⟩ · ⟨b, s⟩ = ⟨fl(ab), |a| s + |b| r + r s + e⟩,
//! * ⟨a, r⟩ / ⟨b, s⟩ = ⟨fl(a/b), (r + |a/b| s)/(|b| − s) + e⟩ (|b| > s),
//!
//! where e bounds the rounding error of the centre: half an ulp of the result,
//! ≤ 2^(−prec) |fl(·)|, plus the smallest subnormal for underflow; zero when
//! MPFR reports the result exact. Radii are computed in `f64` with every
//! operation followed by `next_up`, so that each is an upper bound without
//! changing the processor's rounding mode: the code is portable and needs no
//! target flags. This is the arithmetic of Arb (mag_t radii), with the radius
//! in a plain double: the relative rounding error is bounded by
//! [`unit_roundoff`], 2^(−prec) up to [`MAX_PRECISION`] = 1000 bits and
//! 2⁻¹⁰⁰⁰ above (an over-estimate, so every precision is sound, but widths
//! below ~10⁻³⁰¹ relative are not resolved; the commands refuse more bits).
//!
//! A non-finite radius (overflow, NaN) is an enclosure of everything: every
//! later test that asks for a bound fails, and a proof fails with it.

use std::cmp::Ordering;
use std::fmt::Debug;

use rug::Float;
use rug::float::Round;

/// 2⁻¹⁰⁷⁴, the smallest positive subnormal double: the absolute rounding
/// error of an underflowing product or quotient.
const TINY: f64 = 5e-324;

/// x rounded up after one rounded-to-nearest operation (NaN becomes +∞).
#[inline]
pub fn up(x: f64) -> f64 {
    if x.is_nan() { f64::INFINITY } else { x.next_up() }
}
/// x rounded down after one rounded-to-nearest operation (NaN becomes −∞).
#[inline]
pub fn down(x: f64) -> f64 {
    if x.is_nan() { f64::NEG_INFINITY } else { x.next_down() }
}
/// Upper bound of a + b for a, b ≥ 0.
#[inline]
pub fn add_up(a: f64, b: f64) -> f64 {
    up(a + b)
}
/// Upper bound of a·b for a, b ≥ 0.
#[inline]
pub fn mul_up(a: f64, b: f64) -> f64 {
    if a == 0.0 || b == 0.0 { 0.0 } else { up(a * b) }
}

/// The centre of a ball: a floating-point number with its own rounding.
pub trait Mid: Clone + Debug + Send + Sync + 'static {
    /// Significand bits.
    fn prec(&self) -> u32;
    /// The exact value of `x` (all supported precisions hold a double).
    fn exact_f64(x: f64, prec: u32) -> Self;
    /// Nearest double.
    fn to_f64(&self) -> f64;
    /// An upper bound of |self| as a double.
    fn abs_up(&self) -> f64;
    /// A lower bound of |self| as a double.
    fn abs_down(&self) -> f64;
    /// Rounded a + b and a bound of its error.
    fn add(&self, o: &Self) -> (Self, f64);
    /// Rounded a − b and a bound of its error.
    fn sub(&self, o: &Self) -> (Self, f64);
    /// Rounded a·b and a bound of its error.
    fn mul(&self, o: &Self) -> (Self, f64);
    /// Rounded a/b and a bound of its error.
    fn div(&self, o: &Self) -> (Self, f64);
    /// Exact negation.
    fn neg(&self) -> Self;
    /// self + x rounded toward +∞ (`up`) or −∞.
    fn add_f64_dir(&self, x: f64, up: bool) -> Self;
    /// Total order of the centres.
    fn cmp_mid(&self, o: &Self) -> Ordering;
    /// A decimal string, correctly rounded toward +∞ (`up`) or −∞ (`down`),
    /// as a parseable number in scientific notation.
    fn to_decimal_dir(&self, digits: usize, up: bool) -> String;
    /// The value of an MPFR number rounded to this precision, and the error.
    fn from_float(x: &Float, prec: u32) -> (Self, f64);
    /// As an MPFR number of `prec` bits (exact when `prec` ≥ own precision).
    fn to_float(&self, prec: u32) -> Float;
    /// The ball sum ⟨self, r₁⟩ + ⟨o, r₂⟩: centre and radius, the radius
    /// bounding r₁ + r₂ and the centre's rounding, rounded upwards.
    #[inline]
    fn ball_add(&self, r1: f64, o: &Self, r2: f64) -> (Self, f64) {
        let (m, e) = self.add(o);
        (m, add_up(add_up(r1, r2), e))
    }
    /// The ball difference, as [`Mid::ball_add`].
    #[inline]
    fn ball_sub(&self, r1: f64, o: &Self, r2: f64) -> (Self, f64) {
        let (m, e) = self.sub(o);
        (m, add_up(add_up(r1, r2), e))
    }
    /// The ball product ⟨self, r₁⟩·⟨o, r₂⟩: the radius bounds
    /// |self|r₂ + |o|r₁ + r₁r₂ and the centre's rounding, rounded upwards.
    #[inline]
    fn ball_mul(&self, r1: f64, o: &Self, r2: f64) -> (Self, f64) {
        let (m, e) = self.mul(o);
        let r = add_up(add_up(mul_up(self.abs_up(), r2), mul_up(o.abs_up(), r1)), mul_up(r1, r2));
        (m, add_up(r, e))
    }
}

/// 1 + 16·2⁻⁵³ (exact): the factor by which the `f64` balls' radii,
/// computed in round-to-nearest, are inflated to bound their own rounding
/// (see `impl Mid for f64`).
const RADIUS_INFLATION: f64 = 1.0 + 16.0 * f64::EPSILON / 2.0;

/// The largest precision whose unit roundoff the `f64` radii carry exactly.
///
/// Radii are doubles, whose normal range ends at 2⁻¹⁰²²: the relative
/// rounding error 2^(−prec) of a centre is a normal double (an exact power of
/// two) for every prec ≤ 1000. Above, [`unit_roundoff`] stays 2⁻¹⁰⁰⁰, which
/// is larger than the true error and so still an upper bound (sound), but the
/// enclosures stop shrinking: `magswim prove-orbit --precision` refuses more
/// than this many bits ([`check_precision`]).
pub const MAX_PRECISION: u32 = 1000;

/// An upper bound of the unit roundoff 2^(−prec) of a centre of `prec`
/// bits, as an exact power of two: 2^(−prec) for prec ≤ [`MAX_PRECISION`],
/// 2^(−MAX_PRECISION) (larger, still a bound) above.
#[inline]
pub fn unit_roundoff(prec: u32) -> f64 {
    let p = prec.clamp(1, MAX_PRECISION);
    f64::from_bits(u64::from(1023 - p) << 52)
}

/// Why a precision is refused: more bits than the radii resolve.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error(
    "precision {bits} bits exceeds {max} bits: the radii of the enclosures are doubles, whose normal range ends at 2^-1022, so the rounding errors of a wider centre are bounded by 2^-{max} and the enclosures cannot get tighter; use --precision {max} or less"
)]
pub struct PrecisionTooHigh {
    /// The precision asked for.
    pub bits: u32,
    /// [`MAX_PRECISION`].
    pub max: u32,
}

/// `Ok` when `bits` ≤ [`MAX_PRECISION`].
pub fn check_precision(bits: u32) -> Result<(), PrecisionTooHigh> {
    if bits > MAX_PRECISION { Err(PrecisionTooHigh { bits, max: MAX_PRECISION }) } else { Ok(()) }
}

fn round_err(abs_up: f64, prec: u32) -> f64 {
    // half an ulp ≤ 2^(−prec)·|x| ≤ unit_roundoff(prec)·|x|, plus an
    // underflow term (the product may round to a subnormal)
    add_up(mul_up(abs_up, unit_roundoff(prec)), TINY)
}

impl Mid for f64 {
    fn prec(&self) -> u32 {
        53
    }
    fn exact_f64(x: f64, _prec: u32) -> Self {
        x
    }
    fn to_f64(&self) -> f64 {
        *self
    }
    fn abs_up(&self) -> f64 {
        self.abs()
    }
    fn abs_down(&self) -> f64 {
        self.abs()
    }
    fn add(&self, o: &Self) -> (Self, f64) {
        let r = self + o;
        (r, if r.is_finite() { round_err(r.abs(), 53) } else { f64::INFINITY })
    }
    fn sub(&self, o: &Self) -> (Self, f64) {
        let r = self - o;
        (r, if r.is_finite() { round_err(r.abs(), 53) } else { f64::INFINITY })
    }
    fn mul(&self, o: &Self) -> (Self, f64) {
        let r = self * o;
        (r, if r.is_finite() { round_err(r.abs(), 53) } else { f64::INFINITY })
    }
    fn div(&self, o: &Self) -> (Self, f64) {
        let r = self / o;
        (r, if r.is_finite() { round_err(r.abs(), 53) } else { f64::INFINITY })
    }
    fn neg(&self) -> Self {
        -self
    }
    // The radii in round-to-nearest, then inflated once (Rump's
    // midpoint-radius arithmetic). With u = 2⁻⁵³: the centre's error is
    // ≤ u|m| (normal result) or ≤ 2⁻¹⁰⁷⁵ (subnormal); the radius sum s of
    // k ≤ 4 products and additions of non-negative terms, each rounded to
    // nearest, satisfies S ≤ s/(1 − u)^4 + 4·2⁻¹⁰⁷⁵ for the exact sum S;
    // fl(s(1 + 16u)) ≥ s(1 + 16u)(1 − u) − 2⁻¹⁰⁷⁵ ≥ s/(1 − u)^4 − 2⁻¹⁰⁷⁵;
    // and the final `add_up(·, 4·2⁻¹⁰⁷⁴)` covers every underflow term.
    // Infinite or NaN centres or radii give an infinite radius.
    #[inline]
    fn ball_add(&self, r1: f64, o: &Self, r2: f64) -> (Self, f64) {
        let m = self + o;
        if !m.is_finite() {
            return (m, f64::INFINITY);
        }
        let s = (r1 + r2) + m.abs() * (f64::EPSILON / 2.0);
        (m, add_up(s * RADIUS_INFLATION, 4.0 * TINY))
    }
    #[inline]
    fn ball_sub(&self, r1: f64, o: &Self, r2: f64) -> (Self, f64) {
        // a − b = a + (−b), the negation exact
        self.ball_add(r1, &-o, r2)
    }
    #[inline]
    fn ball_mul(&self, r1: f64, o: &Self, r2: f64) -> (Self, f64) {
        let m = self * o;
        if !m.is_finite() {
            return (m, f64::INFINITY);
        }
        let s = ((self.abs() * r2 + o.abs() * r1) + r1 * r2) + m.abs() * (f64::EPSILON / 2.0);
        (m, add_up(s * RADIUS_INFLATION, 4.0 * TINY))
    }
    fn add_f64_dir(&self, x: f64, dir_up: bool) -> Self {
        let s = self + x;
        if dir_up { up(s) } else { down(s) }
    }
    fn cmp_mid(&self, o: &Self) -> Ordering {
        self.partial_cmp(o).unwrap_or(Ordering::Equal)
    }
    fn to_decimal_dir(&self, digits: usize, dir_up: bool) -> String {
        Float::with_val(53, *self).to_decimal_dir(digits, dir_up)
    }
    fn from_float(x: &Float, _prec: u32) -> (Self, f64) {
        let r = x.to_f64();
        let e = if r.is_finite() { round_err(r.abs(), 53) } else { f64::INFINITY };
        (r, e)
    }
    fn to_float(&self, prec: u32) -> Float {
        Float::with_val(prec.max(53), *self)
    }
}

fn float_abs_up(x: &Float) -> f64 {
    if x.is_sign_negative() { -x.to_f64_round(Round::Down) } else { x.to_f64_round(Round::Up) }
}
fn float_abs_down(x: &Float) -> f64 {
    if x.is_sign_negative() { -x.to_f64_round(Round::Up) } else { x.to_f64_round(Round::Down) }
}
/// A bound of the error of an MPFR result `x` that MPFR reports as rounded
/// in direction `o` (zero when exact; +∞ for a non-finite result).
pub fn float_err(x: &Float, o: Ordering) -> f64 {
    if o == Ordering::Equal {
        0.0
    } else if !x.is_finite() {
        f64::INFINITY
    } else {
        round_err(float_abs_up(x), x.prec())
    }
}

impl Mid for Float {
    fn prec(&self) -> u32 {
        Float::prec(self)
    }
    fn exact_f64(x: f64, prec: u32) -> Self {
        Float::with_val(prec.max(53), x)
    }
    fn to_f64(&self) -> f64 {
        Float::to_f64(self)
    }
    fn abs_up(&self) -> f64 {
        float_abs_up(self)
    }
    fn abs_down(&self) -> f64 {
        float_abs_down(self)
    }
    fn add(&self, o: &Self) -> (Self, f64) {
        let (r, ord) = Float::with_val_round(Float::prec(self), self + o, Round::Nearest);
        let e = float_err(&r, ord);
        (r, e)
    }
    fn sub(&self, o: &Self) -> (Self, f64) {
        let (r, ord) = Float::with_val_round(Float::prec(self), self - o, Round::Nearest);
        let e = float_err(&r, ord);
        (r, e)
    }
    fn mul(&self, o: &Self) -> (Self, f64) {
        let (r, ord) = Float::with_val_round(Float::prec(self), self * o, Round::Nearest);
        let e = float_err(&r, ord);
        (r, e)
    }
    fn div(&self, o: &Self) -> (Self, f64) {
        let (r, ord) = Float::with_val_round(Float::prec(self), self / o, Round::Nearest);
        let e = float_err(&r, ord);
        (r, e)
    }
    fn neg(&self) -> Self {
        Float::with_val(Float::prec(self), -self)
    }
    fn add_f64_dir(&self, x: f64, dir_up: bool) -> Self {
        let rnd = if dir_up { Round::Up } else { Round::Down };
        Float::with_val_round(Float::prec(self), self + x, rnd).0
    }
    fn cmp_mid(&self, o: &Self) -> Ordering {
        self.partial_cmp(o).unwrap_or(Ordering::Equal)
    }
    fn to_decimal_dir(&self, digits: usize, dir_up: bool) -> String {
        let rnd = if dir_up { Round::Up } else { Round::Down };
        let s = self.to_string_radix_round(10, Some(digits.max(2)), rnd);
        // rug writes "1.2345e-3" or "1.2345": already parseable
        s
    }
    fn from_float(x: &Float, prec: u32) -> (Self, f64) {
        let (r, ord) = Float::with_val_round(prec.max(53), x, Round::Nearest);
        let e = float_err(&r, ord);
        (r, e)
    }
    fn to_float(&self, prec: u32) -> Float {
        Float::with_val(prec.max(Float::prec(self)), self)
    }
}

/// A ball ⟨m, r⟩ = \[m − r, m + r\].
#[derive(Clone, Debug)]
pub struct Ball<M> {
    /// Centre.
    pub m: M,
    /// Radius (an upper bound; +∞ when nothing is known).
    pub r: f64,
}

/// Balls with `f64` centres.
pub type B64 = Ball<f64>;
/// Balls with MPFR centres.
pub type BMp = Ball<Float>;

impl<M: Mid> Ball<M> {
    /// ⟨m, r⟩.
    pub fn new(m: M, r: f64) -> Self {
        Ball { m, r: if r.is_nan() { f64::INFINITY } else { r } }
    }
    /// The exact double `x` at precision `prec`.
    pub fn exact(x: f64, prec: u32) -> Self {
        Ball { m: M::exact_f64(x, prec), r: 0.0 }
    }
    /// The exact double `x` at this ball's precision.
    pub fn cst(&self, x: f64) -> Self {
        Ball::exact(x, self.m.prec())
    }
    /// Precision of the centre.
    pub fn prec(&self) -> u32 {
        self.m.prec()
    }
    /// A decimal number (such as "0.0159" or "1e-3") enclosed at `prec` bits.
    pub fn parse_decimal(s: &str, prec: u32) -> Option<Self> {
        let p = prec.max(53) + 32;
        let parsed = Float::parse(s.trim()).ok()?;
        let (x, ord) = Float::with_val_round(p, parsed, Round::Nearest);
        if !x.is_finite() {
            return None;
        }
        let e0 = float_err(&x, ord);
        let (m, e1) = M::from_float(&x, prec);
        Some(Ball::new(m, add_up(e0, e1)))
    }
    /// An MPFR number taken as exact, rounded to `prec` bits.
    pub fn from_float(x: &Float, prec: u32) -> Self {
        let (m, e) = M::from_float(x, prec);
        Ball::new(m, e)
    }
    /// Same value with a radius grown by `extra`.
    pub fn inflate(&self, extra: f64) -> Self {
        Ball::new(self.m.clone(), add_up(self.r, extra))
    }
    /// The centre as an exact point ball.
    pub fn point(&self) -> Self {
        Ball { m: self.m.clone(), r: 0.0 }
    }
    /// Upper bound of |x| over the ball.
    pub fn mag(&self) -> f64 {
        add_up(self.m.abs_up(), self.r)
    }
    /// Lower bound of |x| over the ball (0 if the ball holds 0).
    pub fn mig(&self) -> f64 {
        let d = down(self.m.abs_down() - self.r);
        if d > 0.0 { d } else { 0.0 }
    }
    /// Whether every point of the ball is > 0.
    pub fn is_positive(&self) -> bool {
        self.r.is_finite() && self.m.to_f64() > 0.0 && self.mig() > 0.0
    }
    /// Whether every point of the ball is < 0.
    pub fn is_negative(&self) -> bool {
        self.r.is_finite() && self.m.to_f64() < 0.0 && self.mig() > 0.0
    }
    /// Whether the radius is finite.
    pub fn is_finite(&self) -> bool {
        self.r.is_finite() && self.m.to_f64().is_finite()
    }
    /// Nearest double of the centre.
    pub fn mid_f64(&self) -> f64 {
        self.m.to_f64()
    }
    /// Sum.
    #[inline]
    pub fn add(&self, o: &Self) -> Self {
        let (m, r) = self.m.ball_add(self.r, &o.m, o.r);
        Ball::new(m, r)
    }
    /// Difference.
    #[inline]
    pub fn sub(&self, o: &Self) -> Self {
        let (m, r) = self.m.ball_sub(self.r, &o.m, o.r);
        Ball::new(m, r)
    }
    /// Product.
    #[inline]
    pub fn mul(&self, o: &Self) -> Self {
        let (m, r) = self.m.ball_mul(self.r, &o.m, o.r);
        Ball::new(m, r)
    }
    /// Quotient; the whole line (radius +∞) when the divisor may vanish.
    pub fn div(&self, o: &Self) -> Self {
        let den = down(o.m.abs_down() - o.r);
        let (m, e) = self.m.div(&o.m);
        if !(den > 0.0) || !o.r.is_finite() {
            return Ball::new(m, f64::INFINITY);
        }
        let q = add_up(m.abs_up(), e);
        let num = add_up(self.r, mul_up(q, o.r));
        let r = if num == 0.0 { 0.0 } else { up(num / den) };
        Ball::new(m, add_up(r, e))
    }
    /// Negation (exact).
    pub fn neg(&self) -> Self {
        Ball { m: self.m.neg(), r: self.r }
    }
    /// Square.
    pub fn sqr(&self) -> Self {
        self.mul(self)
    }
    /// Product with a double taken as exact.
    pub fn mul_f64(&self, x: f64) -> Self {
        self.mul(&self.cst(x))
    }
    /// Lower end, rounded down.
    pub fn lo(&self) -> M {
        self.m.add_f64_dir(-self.r, false)
    }
    /// Upper end, rounded up.
    pub fn hi(&self) -> M {
        self.m.add_f64_dir(self.r, true)
    }
    /// The smallest ball (up to rounding) holding \[lo, hi\].
    pub fn from_bounds(lo: &M, hi: &M) -> Self {
        let (s, e0) = lo.add(hi);
        let half = M::exact_f64(0.5, lo.prec());
        let (m, e1) = s.mul(&half);
        let (d1, e2) = hi.sub(&m);
        let (d2, e3) = m.sub(lo);
        let r = d1.abs_up().max(d2.abs_up());
        let r = add_up(add_up(r, e2.max(e3)), add_up(mul_up(e0, 0.5), e1));
        Ball::new(m, r)
    }
    /// Whether `self` lies in the interior of `o`.
    pub fn interior_of(&self, o: &Self) -> bool {
        if !self.is_finite() || !o.is_finite() {
            return false;
        }
        let (d, e) = self.m.sub(&o.m);
        add_up(add_up(d.abs_up(), e), self.r) < o.r
    }
    /// Whether `self` ⊆ `o`.
    pub fn subset_of(&self, o: &Self) -> bool {
        if !self.is_finite() || !o.is_finite() {
            return false;
        }
        let (d, e) = self.m.sub(&o.m);
        add_up(add_up(d.abs_up(), e), self.r) <= o.r
    }
    /// Whether the two balls have no common point.
    pub fn disjoint(&self, o: &Self) -> bool {
        if !self.is_finite() || !o.is_finite() {
            return false;
        }
        let (d, e) = self.m.sub(&o.m);
        down(down(d.abs_down() - e) - add_up(self.r, o.r)) > 0.0
    }
    /// The intersection (`None` if empty or unbounded).
    pub fn intersect(&self, o: &Self) -> Option<Self> {
        if !self.is_finite() {
            return o.is_finite().then(|| o.clone());
        }
        if !o.is_finite() {
            return Some(self.clone());
        }
        let (l1, h1, l2, h2) = (self.lo(), self.hi(), o.lo(), o.hi());
        let lo = if l1.cmp_mid(&l2) == Ordering::Greater { l1 } else { l2 };
        let hi = if h1.cmp_mid(&h2) == Ordering::Less { h1 } else { h2 };
        if lo.cmp_mid(&hi) == Ordering::Greater {
            return None;
        }
        Some(Ball::from_bounds(&lo, &hi))
    }
    /// The convex hull.
    pub fn hull(&self, o: &Self) -> Self {
        if !self.is_finite() || !o.is_finite() {
            return Ball::new(self.m.clone(), f64::INFINITY);
        }
        let (l1, h1, l2, h2) = (self.lo(), self.hi(), o.lo(), o.hi());
        let lo = if l1.cmp_mid(&l2) == Ordering::Less { l1 } else { l2 };
        let hi = if h1.cmp_mid(&h2) == Ordering::Greater { h1 } else { h2 };
        Ball::from_bounds(&lo, &hi)
    }
    /// The enclosure with an `f64` centre (outward).
    pub fn to_b64(&self) -> B64 {
        let m = self.m.to_f64();
        let e = if m.is_finite() { round_err(m.abs(), 53) } else { f64::INFINITY };
        // |centre − m| ≤ half an ulp of m when the conversion is to nearest
        Ball::new(m, add_up(self.r, e))
    }
    /// From an `f64` ball, at precision `prec` (exact).
    pub fn from_b64(b: &B64, prec: u32) -> Self {
        Ball { m: M::exact_f64(b.m, prec), r: b.r }
    }
    /// Lower and upper ends as decimal strings with `digits` significant
    /// digits, rounded outward.
    pub fn bounds_decimal(&self, digits: usize) -> (String, String) {
        (self.lo().to_decimal_dir(digits, false), self.hi().to_decimal_dir(digits, true))
    }
    /// Upper bound of the width 2r.
    pub fn width(&self) -> f64 {
        mul_up(self.r, 2.0)
    }
}

/// The arithmetic the generic kernels (Taylor recurrences, the chart) need.
pub trait Arith: Clone + Debug {
    /// Sum.
    fn a_add(&self, o: &Self) -> Self;
    /// Difference.
    fn a_sub(&self, o: &Self) -> Self;
    /// Product.
    fn a_mul(&self, o: &Self) -> Self;
    /// Quotient.
    fn a_div(&self, o: &Self) -> Self;
    /// The exact double `x` as a constant of this kind.
    fn a_cst(&self, x: f64) -> Self;
}

/// [`Arith`] by a type's own `add`, `sub`, `mul` and `div`, and a constant
/// made by `$cst` from `self` and the double.
macro_rules! arith_by_methods {
    (impl$(<$g:ident: $b:path>)? for $t:ty, |$s:ident, $x:ident| $cst:expr) => {
        impl$(<$g: $b>)? Arith for $t {
            fn a_add(&self, o: &Self) -> Self {
                self.add(o)
            }
            fn a_sub(&self, o: &Self) -> Self {
                self.sub(o)
            }
            fn a_mul(&self, o: &Self) -> Self {
                self.mul(o)
            }
            fn a_div(&self, o: &Self) -> Self {
                self.div(o)
            }
            fn a_cst(&self, $x: f64) -> Self {
                let $s = self;
                $cst
            }
        }
    };
}
pub(crate) use arith_by_methods;

arith_by_methods!(impl<M: Mid> for Ball<M>, |s, x| s.cst(x));

#[cfg(test)]
mod tests {
    use super::*;

    /// 0.1 + 0.2 − 0.3 is not 0 in doubles; the ball must hold 0.
    #[test]
    fn rounding_is_enclosed() {
        let x = B64::parse_decimal("0.1", 53).unwrap();
        let y = B64::parse_decimal("0.2", 53).unwrap();
        let z = B64::parse_decimal("0.3", 53).unwrap();
        let d = x.add(&y).sub(&z);
        assert!(d.r > 0.0 && d.mig() == 0.0, "{d:?}");
        // a ball without the error terms would have missed it
        assert!((0.1f64 + 0.2 - 0.3).abs() > 0.0);
    }

    /// (1/3)·3 − 1 at 256 bits: enclosed, and tighter than 2^-250.
    #[test]
    fn mpfr_division_is_enclosed_and_tight() {
        let one = BMp::exact(1.0, 256);
        let three = BMp::exact(3.0, 256);
        let d = one.div(&three).mul(&three).sub(&one);
        assert!(d.mig() == 0.0);
        assert!(d.r < 2f64.powi(-250) && d.r > 0.0, "{}", d.r);
    }

    /// A divisor ball that holds 0 gives the whole line.
    #[test]
    fn division_by_a_ball_holding_zero_is_unbounded() {
        let d = B64::exact(1.0, 53).div(&B64::new(0.1, 0.2));
        assert!(!d.is_finite());
        assert!(!d.interior_of(&B64::new(0.0, 1e300)));
    }

    #[test]
    fn intersection_and_hull() {
        let a = B64::new(0.0, 1.0);
        let b = B64::new(1.5, 1.0);
        let c = a.intersect(&b).unwrap();
        assert!(c.subset_of(&B64::new(0.75, 0.2501)) && B64::new(0.75, 0.24).subset_of(&c));
        assert!(a.intersect(&B64::new(3.0, 1.0)).is_none());
        assert!(a.disjoint(&B64::new(3.0, 1.0)) && !a.disjoint(&b));
        let h = a.hull(&b);
        assert!(a.subset_of(&h) && b.subset_of(&h));
    }

    /// Whether the exact value `v` lies in the ball ⟨m, r⟩ (exact MPFR
    /// comparisons at 2300 bits, which hold every sum of two doubles).
    fn holds(b: &B64, v: &Float) -> bool {
        let lo = Float::with_val(2300, b.m) - Float::with_val(2300, b.r);
        let hi = Float::with_val(2300, b.m) + Float::with_val(2300, b.r);
        lo <= *v && *v <= hi
    }

    fn arb_double() -> impl proptest::strategy::Strategy<Value = f64> {
        use proptest::prelude::*;
        // mantissas in [1, 2), exponents across the whole range, both signs,
        // and the edge cases
        prop_oneof![
            (1.0f64..2.0, -1074i32..1000, any::<bool>()).prop_map(|(m, e, neg)| {
                let x = m * 2f64.powi(e.max(-1022)) * if e < -1022 { 2f64.powi(e + 1022) } else { 1.0 };
                if neg { -x } else { x }
            }),
            Just(0.0),
            Just(5e-324),
            Just(f64::MAX / 4.0),
        ]
    }

    proptest::proptest! {
        #![proptest_config(proptest::test_runner::Config { cases: 4000, ..Default::default() })]

        /// The f64 balls' sum, difference and product hold the exact result
        /// at every corner of the operands (the extremes of x ± y and x·y over
        /// two balls are at corners), across the exponent range: the radii
        /// computed in round-to-nearest and inflated once bound every rounding.
        #[test]
        fn f64_ball_arithmetic_holds_every_corner(m1 in arb_double(), m2 in arb_double(), f1 in 0.0f64..1e-3, f2 in 0.0f64..1e-3, tiny in proptest::bool::ANY) {
            // radii relative to the centres (or subnormal when asked)
            let (r1, r2) = if tiny { (5e-324, 0.0) } else { (f1 * m1.abs(), f2 * m2.abs()) };
            let (x, y) = (B64::new(m1, r1), B64::new(m2, r2));
            let (s, d, p) = (x.add(&y), x.sub(&y), x.mul(&y));
            for sx in [-1.0, 1.0] {
                for sy in [-1.0, 1.0] {
                    let cx = Float::with_val(2300, m1) + Float::with_val(2300, sx * r1);
                    let cy = Float::with_val(2300, m2) + Float::with_val(2300, sy * r2);
                    if s.is_finite() {
                        proptest::prop_assert!(holds(&s, &(cx.clone() + &cy)), "{x:?} + {y:?} = {s:?}");
                    }
                    if d.is_finite() {
                        proptest::prop_assert!(holds(&d, &(cx.clone() - &cy)), "{x:?} − {y:?} = {d:?}");
                    }
                    if p.is_finite() {
                        let prod = Float::with_val(4600, &cx * &cy);
                        let lo = Float::with_val(4600, p.m) - Float::with_val(4600, p.r);
                        let hi = Float::with_val(4600, p.m) + Float::with_val(4600, p.r);
                        proptest::prop_assert!(lo <= prod && prod <= hi, "{x:?} · {y:?} = {p:?}");
                    }
                }
            }
        }
    }

    /// A product whose exact radius is far below a double's ulp, and one
    /// that underflows: both radii are positive and hold the rounding.
    #[test]
    fn f64_ball_products_that_underflow_keep_a_radius() {
        let p = B64::exact(1e-200, 53).mul(&B64::exact(1e-200, 53));
        assert_eq!(p.m, 0.0);
        assert!(p.r > 0.0 && p.r < 1e-320, "{p:?}");
        let q = B64::exact(1.0 / 3.0, 53).mul(&B64::exact(3.0, 53));
        assert!(q.r > 0.0 && q.r < 1e-15, "{q:?}");
        assert!(B64::exact(f64::MAX, 53).mul(&B64::exact(2.0, 53)).r.is_infinite());
    }

    #[test]
    fn decimal_bounds_are_outward() {
        let x = BMp::parse_decimal("0.0159", 128).unwrap();
        let (lo, hi) = x.bounds_decimal(30);
        let lo: f64 = lo.parse().unwrap();
        let hi: f64 = hi.parse().unwrap();
        assert!(lo <= 0.0159 && hi >= 0.0159);
    }
}
