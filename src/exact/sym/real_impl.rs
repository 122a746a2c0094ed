//! [`Real`] for [`Sym`]: the operations the formulas use, exact where the
//! value has an exact form, poisoned where it has none.

use rug::Rational;

use super::Sym;
use crate::exact::poly::Var;
use crate::real::Real;

/// An exact decimal: `-1.25e2` is −125 exactly.
pub fn parse_decimal_exact(s: &str) -> Option<Rational> {
    let s = s.trim();
    let (mant, exp) = match s.find(['e', 'E']) {
        Some(i) => (&s[..i], s[i + 1..].parse::<i32>().ok()?),
        None => (s, 0),
    };
    let (neg, mant) = match mant.strip_prefix('-') {
        Some(m) => (true, m),
        None => (false, mant.strip_prefix('+').unwrap_or(mant)),
    };
    let (ip, fp) = mant.split_once('.').unwrap_or((mant, ""));
    if ip.is_empty() && fp.is_empty() || !ip.chars().chain(fp.chars()).all(|c| c.is_ascii_digit()) {
        return None;
    }
    let digits: rug::Integer = format!("0{ip}{fp}").parse().ok()?;
    let e = exp - fp.len() as i32;
    let mut r = Rational::from(digits);
    if e >= 0 {
        r *= Rational::from(rug::Integer::from(rug::Integer::u_pow_u(10, e as u32)));
    } else {
        r /= Rational::from(rug::Integer::from(rug::Integer::u_pow_u(10, (-e) as u32)));
    }
    Some(if neg { -r } else { r })
}

impl Real for Sym {
    fn prec(&self) -> u32 {
        0
    }
    fn from_f64(x: f64, _prec: u32) -> Self {
        match Rational::from_f64(x) {
            Some(r) => Sym::rat(r),
            None => Sym::poisoned("a non-finite number"),
        }
    }
    fn from_i64(n: i64, _prec: u32) -> Self {
        Sym::int(n)
    }
    fn parse_decimal(s: &str, _prec: u32) -> Option<Self> {
        parse_decimal_exact(s).map(Sym::rat)
    }
    /// π = 2·(½π), ½π an angle variable: exact inside sin and cos, a
    /// symbol elsewhere.
    fn pi(_prec: u32) -> Self {
        Sym::var(Var::HALF_PI) * &Sym::int(2)
    }
    fn epsilon(_prec: u32) -> Self {
        Sym::int(0)
    }
    fn to_f64(&self) -> f64 {
        self.as_constant().map(|c| c.to_f64()).unwrap_or(f64::NAN)
    }
    fn to_decimal(&self, _digits: usize) -> String {
        self.to_string()
    }
    fn sqrt(&self) -> Self {
        self.sqrt_sym()
    }
    fn sin(&self) -> Self {
        match self.trig() {
            Ok((_, s)) => s,
            Err(p) => p,
        }
    }
    fn cos(&self) -> Self {
        match self.trig() {
            Ok((c, _)) => c,
            Err(p) => p,
        }
    }
    fn acos(&self) -> Self {
        super::trig::inverse_trig(self, true)
    }
    fn asin(&self) -> Self {
        super::trig::inverse_trig(self, false)
    }
    fn atan2(&self, _x: &Self) -> Self {
        Sym::poisoned("atan2")
    }
    fn exp(&self) -> Self {
        Sym::poisoned("exp")
    }
    fn ln(&self) -> Self {
        Sym::poisoned("ln")
    }
    fn abs(&self) -> Self {
        match self.as_constant() {
            Some(c) => Sym::rat(c.abs()),
            None => Sym::poisoned("|·| of a non-constant"),
        }
    }
    fn powi(&self, n: i32) -> Self {
        self.pow(n)
    }
    fn is_finite(&self) -> bool {
        self.bad.is_none()
    }
    fn add_mul(&mut self, a: &Self, b: &Self) {
        *self = self.add_sym(&a.mul_sym(b));
    }
    fn sub_mul(&mut self, a: &Self, b: &Self) {
        *self = self.sub_sym(&a.mul_sym(b));
    }
    fn set_mul_sub_mul(&mut self, a: &Self, b: &Self, c: &Self, d: &Self) {
        *self = a.mul_sym(b).sub_sym(&c.mul_sym(d));
    }
    fn set(&mut self, other: &Self) {
        *self = other.clone();
    }
    fn set_f64(&mut self, x: f64) {
        *self = Sym::from_f64(x, 0);
    }
    fn div_u32(&mut self, n: u32) {
        *self = self.mul_sym(&Sym::rat(Rational::from((1, n))));
    }
    fn mul_i32(&mut self, n: i32) {
        *self = self.mul_sym(&Sym::int(i64::from(n)));
    }
    fn max_of(self, other: Self) -> Self {
        match self.try_cmp(&other) {
            Some(std::cmp::Ordering::Less) => other,
            Some(_) => self,
            None => Sym::poisoned("max of non-constants"),
        }
    }
    fn min_of(self, other: Self) -> Self {
        match self.try_cmp(&other) {
            Some(std::cmp::Ordering::Greater) => other,
            Some(_) => self,
            None => Sym::poisoned("min of non-constants"),
        }
    }
    /// ±1 for a constant; ±ς for ±cos ψ (ς = sign cos ψ is the variable ς
    /// with ς² = 1); poisoned otherwise.
    fn signum_like(&self) -> Self {
        if let Some(c) = self.as_constant() {
            return Sym::int(if c < 0 { -1 } else { 1 });
        }
        let cpsi = Sym::var(Var::C_PSI);
        if *self == cpsi {
            return Sym::var(Var::VARSIGMA);
        }
        if *self == -cpsi {
            return -Sym::var(Var::VARSIGMA);
        }
        Sym::poisoned("the sign of a non-constant")
    }
}

