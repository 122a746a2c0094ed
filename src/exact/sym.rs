//! Exact rational functions: a numerator polynomial over a denominator kept
//! as a product of powers of normalised factors, modulo the relations
//! ς² = 1, s² = 1 − c² (for each angle) and ρ² = radicand (square roots
//! registered on the fly). [`Sym`] implements [`Real`](crate::real::Real), so every formula of
//! `src/paper/` that is generic over the scalar runs on symbols unchanged:
//! an identity is proved when the numerator of the difference reduces to 0.
//!
//! sin and cos are exact of an integer combination of angles: the angle
//! variables φ, ψ, θ (whose cosines and sines are variables) and the angles
//! registered with [`register_angle`] (whose cosine and sine are given
//! expressions, such as ζ of the generic swimmer); [`Sym::trig_series`] adds
//! a small phase, as a Taylor polynomial exact to a stated order. π is
//! 2·(½π) with ½π an angle (cos 0, sin 1); acos and asin of an expression
//! are fresh registered angles on their principal branches. What has no
//! exact value (exp, atan2, sin of anything else) gives a *poisoned*
//! value carrying the reason; a proof that meets one fails with that reason
//! instead of guessing. An ordering (`<`, `>`) of two symbols that are not
//! constants has no answer and panics with that message (a step reports it
//! as not completed), instead of being silently false.
//!
//! The reduction is sound: it only replaces a power by an equal expression.
//! It is also complete for the fixed relations (their leading monomials
//! ς², sφ², sψ², sθ², ρ² are pairwise coprime, so they form a Gröbner basis),
//! which is why a nonzero remainder is reported with a counterexample point,
//! never taken as a refutation by itself.
//!
//! Derivatives, coefficients and truncations see the registered roots: the
//! derivative of ρ is (d radicand)/(2ρ), and a coefficient, truncation or
//! average in a variable that a radicand depends on has no exact form here
//! (`None` or poisoned), since ρ is not a polynomial in it.

use std::cell::RefCell;
use std::fmt;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};
use std::sync::Arc;

use rug::Rational;

use super::poly::{Mono, NV, ONE_MONO, Poly, Var};
pub use super::stats::{Sizes, restore_sizes, sizes};

mod real_impl;
mod trig;
#[cfg(test)]
mod tests;

pub use real_impl::parse_decimal_exact;
pub use trig::register_angle;

/// The angle variables: (angle, cosine, sine).
pub const ANGLES: [(Var, Var, Var); 3] =
    [(Var::PHI, Var::C_PHI, Var::S_PHI), (Var::PSI, Var::C_PSI, Var::S_PSI), (Var::THETA, Var::C_THETA, Var::S_THETA)];

/// Slots for registered square roots.
pub const ROOT_VARS: [Var; 4] = [Var(27), Var(28), Var(29), Var(30)];

#[derive(Default)]
struct Ctx {
    /// (radicand, root variable, relation ρ² = polynomial).
    roots: Vec<(Sym, Var, Poly)>,
    /// Registered angles: (angle variable, cos, sin).
    angles: Vec<(Var, Sym, Sym)>,
    /// The relations in force (fixed ones and the roots'), cached.
    rels: Option<Vec<(Var, Poly)>>,
}

thread_local! {
    static CTX: RefCell<Ctx> = RefCell::new(Ctx::default());
}

/// Starts a fresh context on this thread (no roots, no registered angles,
/// statistics zeroed).
pub fn reset() {
    CTX.with(|c| *c.borrow_mut() = Ctx::default());
    super::stats::reset();
}

/// The registered square roots: (root variable, radicand as text).
pub fn roots() -> Vec<(Var, String)> {
    CTX.with(|c| c.borrow().roots.iter().map(|(s, v, _)| (*v, s.to_string())).collect())
}

/// The registered roots: (root variable, relation ρ² = polynomial), in
/// registration order (a relation mentions earlier roots only).
pub fn root_relations() -> Vec<(Var, Poly)> {
    CTX.with(|c| c.borrow().roots.iter().map(|(_, v, p)| (*v, p.clone())).collect())
}

/// The root variables whose radicand depends on `v` (directly or through
/// an earlier root).
fn roots_depending_on(v: Var) -> Vec<Var> {
    let mut out: Vec<Var> = Vec::new();
    for (r, rel) in root_relations() {
        if rel.contains(v) || out.iter().any(|x| rel.contains(*x)) {
            out.push(r);
        }
    }
    out
}

fn relations() -> Vec<(Var, Poly)> {
    if let Some(r) = CTX.with(|c| c.borrow().rels.clone()) {
        return r;
    }
    let r = build_relations();
    CTX.with(|c| c.borrow_mut().rels = Some(r.clone()));
    r
}

fn build_relations() -> Vec<(Var, Poly)> {
    let one = Poly::one();
    let mut r = vec![(Var::VARSIGMA, one.clone())];
    for (_, c, s) in ANGLES {
        r.push((s, one.sub(&Poly::var(c).mul(&Poly::var(c)))));
    }
    CTX.with(|c| {
        for (_, v, p) in &c.borrow().roots {
            r.push((*v, p.clone()));
        }
    });
    r
}

/// Reduces a polynomial modulo the relations (no variable with a relation
/// keeps an exponent ≥ 2).
pub fn reduce(p: &Poly) -> Poly {
    let rels = relations();
    reduce_with(p, &rels)
}

fn reduce_with(p: &Poly, rels: &[(Var, Poly)]) -> Poly {
    let needs = |m: &Mono| rels.iter().any(|(v, _)| m[v.0 as usize] >= 2);
    if !p.terms().iter().any(|(m, _)| needs(m)) {
        return p.clone();
    }
    let mut keep = Vec::new();
    let mut todo = Poly::zero();
    for (m, c) in p.terms() {
        match rels.iter().find(|(v, _)| m[v.0 as usize] >= 2) {
            None => keep.push((*m, c.clone())),
            Some((v, rhs)) => {
                let i = v.0 as usize;
                let k = u32::from(m[i] / 2);
                let mut m2 = *m;
                m2[i] %= 2;
                todo = todo.add(&rhs.pow(k).mul(&Poly::term(m2, c.clone())));
            }
        }
    }
    Poly::from_terms(keep).add(&reduce_with(&todo, rels))
}

/// An exact value: `num / Π fᵢ^kᵢ`, or a poisoned value with the reason.
#[derive(Clone)]
pub struct Sym {
    num: Poly,
    den: Vec<(Poly, u32)>,
    bad: Option<Arc<str>>,
}

impl Sym {
    /// A polynomial.
    pub fn poly(p: Poly) -> Sym {
        Sym { num: reduce(&p), den: Vec::new(), bad: None }
    }
    /// A variable.
    pub fn var(v: Var) -> Sym {
        Sym::poly(Poly::var(v))
    }
    /// A rational constant.
    pub fn rat(c: Rational) -> Sym {
        Sym::poly(Poly::constant(c))
    }
    /// n/d.
    pub fn frac(n: i64, d: i64) -> Sym {
        Sym::rat(Rational::from((n, d)))
    }
    /// An integer.
    pub fn int(n: i64) -> Sym {
        Sym::rat(Rational::from(n))
    }
    /// A poisoned value.
    pub fn poisoned(why: &str) -> Sym {
        Sym { num: Poly::zero(), den: Vec::new(), bad: Some(Arc::from(why)) }
    }
    /// Why the value has no exact form, if it has none.
    pub fn poison(&self) -> Option<&str> {
        self.bad.as_deref()
    }
    /// The numerator.
    pub fn num(&self) -> &Poly {
        &self.num
    }
    /// The denominator factors.
    pub fn den_factors(&self) -> &[(Poly, u32)] {
        &self.den
    }
    /// The denominator, expanded.
    pub fn den_poly(&self) -> Poly {
        let mut d = Poly::one();
        for (f, k) in &self.den {
            d = d.mul(&f.pow(*k));
        }
        d
    }
    /// Whether the value is exactly 0 (not poisoned, numerator 0).
    pub fn is_zero(&self) -> bool {
        self.bad.is_none() && self.num.is_zero()
    }
    /// The constant, if the value is one.
    pub fn as_constant(&self) -> Option<Rational> {
        if self.bad.is_some() {
            return None;
        }
        if self.num.is_zero() {
            return Some(Rational::new());
        }
        let c = self.num.as_constant()?;
        if self.den.is_empty() { Some(c) } else { None }
    }
    fn poison_of(a: &Sym, b: &Sym) -> Option<Arc<str>> {
        a.bad.clone().or_else(|| b.bad.clone())
    }
    /// Normalises a factor: monomial content split into variables, the rest
    /// with leading coefficient 1; returns (constant to divide the numerator
    /// by, factors).
    fn factorise(p: &Poly) -> (Rational, Vec<(Poly, u32)>) {
        let (m, rest) = p.split_content();
        let mut out = Vec::new();
        for (i, &e) in m.iter().enumerate() {
            if e > 0 {
                out.push((Poly::var(Var(i as u8)), u32::from(e)));
            }
        }
        let lc = rest.leading_coeff();
        if let Some(c) = rest.as_constant() {
            return (c, out);
        }
        let normal = rest.scale(&lc.clone().recip());
        out.push((normal, 1));
        (lc, out)
    }
    fn merge(a: &[(Poly, u32)], b: &[(Poly, u32)], add: bool) -> Vec<(Poly, u32)> {
        let mut out: Vec<(Poly, u32)> = a.to_vec();
        for (f, k) in b {
            match out.iter_mut().find(|(g, _)| g == f) {
                Some((_, e)) => *e = if add { *e + k } else { (*e).max(*k) },
                None => out.push((f.clone(), *k)),
            }
        }
        out
    }
    /// num·Π over the factors of `target` missing from `have`.
    fn lift(num: &Poly, have: &[(Poly, u32)], target: &[(Poly, u32)]) -> Poly {
        let mut n = num.clone();
        for (f, k) in target {
            let e = have.iter().find(|(g, _)| g == f).map(|x| x.1).unwrap_or(0);
            if *k > e {
                n = n.mul(&f.pow(k - e));
            }
        }
        n
    }
    fn add_sym(&self, o: &Sym) -> Sym {
        if let Some(b) = Sym::poison_of(self, o) {
            return Sym { num: Poly::zero(), den: vec![], bad: Some(b) };
        }
        if o.num.is_zero() {
            return self.clone();
        }
        if self.num.is_zero() {
            return o.clone();
        }
        if self.den == o.den {
            return Sym { num: reduce(&self.num.add(&o.num)), den: self.den.clone(), bad: None }.clean();
        }
        let den = Sym::merge(&self.den, &o.den, false);
        let n = Sym::lift(&self.num, &self.den, &den).add(&Sym::lift(&o.num, &o.den, &den));
        Sym { num: reduce(&n), den, bad: None }.clean()
    }
    fn mul_sym(&self, o: &Sym) -> Sym {
        if let Some(b) = Sym::poison_of(self, o) {
            return Sym { num: Poly::zero(), den: vec![], bad: Some(b) };
        }
        if self.num.is_zero() || o.num.is_zero() {
            return Sym::int(0);
        }
        Sym { num: reduce(&self.num.mul(&o.num)), den: Sym::merge(&self.den, &o.den, true), bad: None }.clean()
    }
    /// 1/self.
    pub fn recip(&self) -> Sym {
        if self.bad.is_some() {
            return self.clone();
        }
        if self.num.is_zero() {
            return Sym::poisoned("division by zero");
        }
        let (c, factors) = Sym::factorise(&self.num);
        let n = self.den_poly().scale(&c.recip());
        Sym { num: reduce(&n), den: factors, bad: None }.clean()
    }
    fn clean(mut self) -> Sym {
        if self.num.is_zero() {
            self.den.clear();
        }
        // cancel the factors the numerator is divisible by
        for (f, k) in self.den.iter_mut() {
            while *k > 0 && f.len() <= self.num.len() {
                match self.num.div_exact(f) {
                    Some(q) => {
                        self.num = q;
                        *k -= 1;
                    }
                    None => break,
                }
            }
        }
        self.den.retain(|(_, k)| *k > 0);
        self.den.sort_by(|a, b| a.0.terms().cmp(b.0.terms()).then(a.1.cmp(&b.1)));
        self
    }
    /// Integer power.
    pub fn pow(&self, n: i32) -> Sym {
        let mut r = Sym::int(1);
        for _ in 0..n.unsigned_abs() {
            r = r.mul_sym(self);
        }
        if n < 0 { r.recip() } else { r }
    }
    /// Substitutes v ↦ value in numerator and denominator.
    pub fn subst(&self, v: Var, value: &Sym) -> Sym {
        if self.bad.is_some() {
            return self.clone();
        }
        let horner = |p: &Poly| -> Sym {
            let deg = p.degree_in(v);
            let mut acc = Sym::int(0);
            for k in (0..=deg).rev() {
                acc = acc.mul_sym(value).add_sym(&Sym::poly(p.coeff_of(v, k as u8)));
            }
            acc
        };
        let mut out = horner(&self.num);
        for (f, k) in &self.den {
            let fv = if f.contains(v) { horner(f) } else { Sym { num: f.clone(), den: vec![], bad: None } };
            if fv.is_zero() {
                return Sym::poisoned("a denominator vanishes under the substitution");
            }
            out = out.mul_sym(&fv.pow(*k as i32).recip());
        }
        out
    }
    /// The derivative along the derivation that sends each listed variable
    /// to the given value (all others to 0), by the quotient rule. A
    /// registered root ρ whose radicand r the derivation does not kill is
    /// sent to (dr)/(2ρ).
    pub fn derive(&self, rules: &[(Var, Sym)]) -> Sym {
        if self.bad.is_some() {
            return self.clone();
        }
        let mut all: Vec<(Var, Sym)> = rules.to_vec();
        for (r, rel) in root_relations() {
            if all.iter().any(|(v, _)| rel.contains(*v)) {
                let dr = Sym::poly(rel).derive_plain(&all);
                if !dr.is_zero() {
                    let two_rho = Sym::var(r).mul_sym(&Sym::int(2));
                    all.push((r, dr.mul_sym(&two_rho.recip())));
                }
            }
        }
        self.derive_plain(&all)
    }
    fn derive_plain(&self, rules: &[(Var, Sym)]) -> Sym {
        if self.bad.is_some() {
            return self.clone();
        }
        let dp = |p: &Poly| -> Sym {
            let mut s = Sym::int(0);
            for (v, dv) in rules {
                if p.contains(*v) {
                    s = s.add_sym(&Sym::poly(p.partial(*v)).mul_sym(dv));
                }
            }
            s
        };
        // d(N/F) = dN/F − N Σ kᵢ dfᵢ/(fᵢ F)
        let base = Sym { num: Poly::one(), den: self.den.clone(), bad: None };
        let mut out = dp(&self.num).mul_sym(&base);
        for (f, k) in &self.den {
            let df = dp(f);
            if df.is_zero() {
                continue;
            }
            let fi = Sym { num: Poly::one(), den: vec![(f.clone(), 1)], bad: None };
            let term = Sym { num: self.num.clone(), den: vec![], bad: None }
                .mul_sym(&base)
                .mul_sym(&fi)
                .mul_sym(&df)
                .mul_sym(&Sym::int(i64::from(*k)));
            out = out.sub_sym(&term);
        }
        out
    }
    /// Whether the value depends on `v` through a registered root (whose
    /// radicand contains `v`): it is then not a polynomial in `v`.
    pub fn has_root_in(&self, v: Var) -> bool {
        roots_depending_on(v).into_iter().any(|r| self.contains(r))
    }
    fn sub_sym(&self, o: &Sym) -> Sym {
        self.add_sym(&o.neg_sym())
    }
    fn neg_sym(&self) -> Sym {
        Sym { num: self.num.neg(), den: self.den.clone(), bad: self.bad.clone() }
    }
    /// Whether a variable occurs in the numerator or the denominator.
    pub fn contains(&self, v: Var) -> bool {
        self.num.contains(v) || self.den.iter().any(|(f, _)| f.contains(v))
    }
    /// The exact average over the angle whose cosine and sine are (c, s):
    /// ⟨cⁿ⟩ = C(n, n/2)/2ⁿ for even n, 0 for odd n, and every term odd in s
    /// averages to 0 (after reduction s appears at most linearly). `None`
    /// when the denominator depends on the angle.
    pub fn average(&self, c: Var, s: Var) -> Option<Sym> {
        if self.bad.is_some() {
            return Some(self.clone());
        }
        if self.den.iter().any(|(f, _)| f.contains(c) || f.contains(s)) || self.has_root_in(c) || self.has_root_in(s) {
            return None;
        }
        let (ci, si) = (c.0 as usize, s.0 as usize);
        let mut t = Vec::new();
        for (m, k) in self.num.terms() {
            if m[si] % 2 == 1 {
                continue;
            }
            let n = u32::from(m[ci]);
            let sn = u32::from(m[si]);
            // ⟨cⁿ s^{2j}⟩ with s² = 1 − c² is reduced already: sn = 0
            if sn != 0 || n % 2 == 1 {
                if sn != 0 {
                    return None;
                }
                continue;
            }
            let mut m2 = *m;
            m2[ci] = 0;
            let w = Rational::from((binom(n, n / 2), rug::Integer::from(1) << n));
            t.push((m2, Rational::from(k * &w)));
        }
        Some(Sym { num: Poly::from_terms(t), den: self.den.clone(), bad: None }.clean())
    }
    /// The coefficient of vᵏ, for a denominator free of v and no root whose
    /// radicand contains v.
    pub fn coeff(&self, v: Var, k: u8) -> Option<Sym> {
        if self.den.iter().any(|(f, _)| f.contains(v)) || self.has_root_in(v) {
            return None;
        }
        Some(Sym { num: self.num.coeff_of(v, k), den: self.den.clone(), bad: self.bad.clone() }.clean())
    }
    /// Drops the terms of degree > k in v (a truncated power series in v;
    /// unchanged when a denominator depends on v; poisoned when a root's
    /// radicand does, since ρ is then no polynomial in v).
    pub fn truncate(&self, v: Var, k: u8) -> Sym {
        if self.bad.is_some() || self.den.iter().any(|(f, _)| f.contains(v)) {
            return self.clone();
        }
        if self.has_root_in(v) {
            return Sym::poisoned(&format!("a truncation in {} of a square root that depends on it", v.name()));
        }
        let i = v.0 as usize;
        let t: Vec<_> = self.num.terms().iter().filter(|(m, _)| m[i] <= k).cloned().collect();
        Sym { num: Poly::from_terms(t), den: self.den.clone(), bad: None }.clean()
    }
    /// The value at a rational point (`None` where a denominator vanishes).
    pub fn eval(&self, pt: &[Rational; NV]) -> Option<Rational> {
        if self.bad.is_some() {
            return None;
        }
        let d = self.den.iter().fold(Rational::from(1), |acc, (f, k)| {
            let v = f.eval(pt);
            let mut p = Rational::from(1);
            for _ in 0..*k {
                p *= &v;
            }
            acc * p
        });
        if d == 0 {
            return None;
        }
        Some(self.num.eval(pt) / d)
    }
    /// Size of the numerator: (terms, total degree).
    pub fn size(&self) -> (usize, u32) {
        (self.num.len(), self.num.degree())
    }
}

fn binom(n: u32, k: u32) -> rug::Integer {
    let mut r = rug::Integer::from(1);
    for i in 0..k {
        r *= n - i;
        r /= i + 1;
    }
    r
}

impl fmt::Display for Sym {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(b) = &self.bad {
            return write!(f, "<no exact value: {b}>");
        }
        let show = |p: &Poly| if p.len() > 12 { format!("<{} terms, degree {}>", p.len(), p.degree()) } else { p.to_string() };
        if self.den.is_empty() {
            return write!(f, "{}", show(&self.num));
        }
        let d: Vec<String> = self
            .den
            .iter()
            .map(|(p, k)| if *k == 1 { format!("({})", show(p)) } else { format!("({})^{k}", show(p)) })
            .collect();
        write!(f, "({}) / {}", show(&self.num), d.join("·"))
    }
}

impl fmt::Debug for Sym {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

impl PartialEq for Sym {
    fn eq(&self, o: &Sym) -> bool {
        self.bad.is_none() && o.bad.is_none() && self.sub_sym(o).num.is_zero()
    }
}

impl Sym {
    /// The order of two values when both are constants (or equal); `None`
    /// otherwise.
    pub fn try_cmp(&self, o: &Sym) -> Option<std::cmp::Ordering> {
        match (self.as_constant(), o.as_constant()) {
            (Some(a), Some(b)) => a.partial_cmp(&b),
            _ if self == o => Some(std::cmp::Ordering::Equal),
            _ => None,
        }
    }
}

/// Constants compare as rationals; two symbols that are not constants have
/// no order here, and comparing them panics with that message (`<` would
/// otherwise be silently false). Code that can meet symbols uses
/// [`Sym::try_cmp`].
impl PartialOrd for Sym {
    fn partial_cmp(&self, o: &Sym) -> Option<std::cmp::Ordering> {
        match self.try_cmp(o) {
            Some(x) => Some(x),
            None => panic!("comparison of symbols without an order: {self} against {o}"),
        }
    }
}

macro_rules! binop {
    ($tr:ident, $m:ident, $tra:ident, $ma:ident, $f:expr) => {
        impl $tr for Sym {
            type Output = Sym;
            fn $m(self, o: Sym) -> Sym {
                $f(&self, &o)
            }
        }
        impl<'a> $tr<&'a Sym> for Sym {
            type Output = Sym;
            fn $m(self, o: &'a Sym) -> Sym {
                $f(&self, o)
            }
        }
        impl<'a> $tra<&'a Sym> for Sym {
            fn $ma(&mut self, o: &'a Sym) {
                *self = $f(self, o);
            }
        }
    };
}

binop!(Add, add, AddAssign, add_assign, |a: &Sym, b: &Sym| a.add_sym(b));
binop!(Sub, sub, SubAssign, sub_assign, |a: &Sym, b: &Sym| a.sub_sym(b));
binop!(Mul, mul, MulAssign, mul_assign, |a: &Sym, b: &Sym| a.mul_sym(b));
binop!(Div, div, DivAssign, div_assign, |a: &Sym, b: &Sym| a.mul_sym(&b.recip()));

impl Neg for Sym {
    type Output = Sym;
    fn neg(self) -> Sym {
        self.neg_sym()
    }
}

/// A rational point with every relation satisfied: ς = `vs`, each (c, s) on
/// the unit circle from tᵢ by c = (1 − t²)/(1 + t²), s = 2t/(1 + t²), the
/// angle variables at 0 (they only appear inside sin and cos), and the other
/// variables as given (`values`, by variable).
pub fn rational_point(values: &[(Var, Rational)], vs: i64, ts: [Rational; 3]) -> [Rational; NV] {
    let mut pt: [Rational; NV] = std::array::from_fn(|_| Rational::new());
    for (v, x) in values {
        pt[v.0 as usize] = x.clone();
    }
    pt[Var::VARSIGMA.0 as usize] = Rational::from(vs);
    for ((_, c, s), t) in ANGLES.iter().zip(ts) {
        let t2 = Rational::from(&t * &t);
        let d = Rational::from(1 + &t2);
        pt[c.0 as usize] = Rational::from(1 - &t2) / &d;
        pt[s.0 as usize] = Rational::from(2 * &t) / &d;
    }
    pt
}

/// The monomial 1 (re-export for callers that build terms).
pub const ONE: Mono = ONE_MONO;

