//! Sparse multivariate polynomials with exact rational coefficients.
//!
//! A polynomial is a sorted `Vec` of (exponent vector, coefficient) pairs
//! with no zero coefficient, in the fixed variables of [`VAR_NAMES`]. The
//! order of the vector is the lexicographic order of the exponent arrays;
//! [`Poly::leading`] reports the term of highest total degree (ties broken
//! by that order), which is what a remainder's "leading term" means here.

use std::collections::btree_map::Entry;
use std::collections::{BTreeMap, HashMap};
use std::fmt;

use rug::Rational;

/// Number of variables.
pub const NV: usize = 62;

/// The variables. Angles (φ, ψ, θ) stand for themselves only as arguments of
/// sin and cos; their cosines and sines are the variables cφ, sφ, … with the
/// relation s² = 1 − c². ρ₁ … ρ₄ are square roots registered on the fly. ζ
/// and ι are angles too, whose cosines and sines are registered expressions
/// (`sym::register_angle`), not variables.
pub const VAR_NAMES: [&str; NV] = [
    "σ₁", "x", "y", "z", "a", "ε", "ς", "φ", "cφ", "sφ", "ψ", "cψ", "sψ", "p", "q", "r", "θ", "cθ", "sθ", "τ₁", "u₁", "u₂",
    "u₃", "v₁", "v₂", "v₃", "μ", "ρ₁", "ρ₂", "ρ₃", "ρ₄", "w", "P₀₀", "P₀₁", "P₀₂", "P₁₀", "P₁₁", "P₁₂", "P₂₀", "P₂₁", "P₂₂",
    "c₁₁", "c₁₂", "c₁₃", "c₂₁", "c₂₂", "c₂₃", "c₃₁", "c₃₂", "c₃₃", "u̇₁⁽¹⁾", "u̇₂⁽¹⁾", "u̇₁⁽²⁾", "u̇₂⁽²⁾", "τ̇⁽¹⁾", "τ⁽²⁾",
    "τ̇⁽²⁾",
    "ζ", "ι", "½π", "α₁", "α₂",
];

/// The symbols of the second order of section 5: u̇⁽¹⁾ (2), u̇⁽²⁾ (2), τ̇⁽¹⁾,
/// τ⁽²⁾, τ̇⁽²⁾, in that order.
pub fn second_order_symbol(k: usize) -> Var {
    Var((50 + k) as u8)
}

/// The variable Pᵢⱼ of a generic matrix.
pub fn p_entry(i: usize, j: usize) -> Var {
    Var((32 + 3 * i + j) as u8)
}

/// The variable of component k of a generic vector cⱼ (j, k = 0, 1, 2).
pub fn c_entry(j: usize, k: usize) -> Var {
    Var((41 + 3 * j + k) as u8)
}

/// A variable, by index into [`VAR_NAMES`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Var(pub u8);

#[allow(missing_docs)]
impl Var {
    pub const SIGMA1: Var = Var(0);
    pub const X: Var = Var(1);
    pub const Y: Var = Var(2);
    pub const Z: Var = Var(3);
    pub const A: Var = Var(4);
    pub const EPS: Var = Var(5);
    pub const VARSIGMA: Var = Var(6);
    pub const PHI: Var = Var(7);
    pub const C_PHI: Var = Var(8);
    pub const S_PHI: Var = Var(9);
    pub const PSI: Var = Var(10);
    pub const C_PSI: Var = Var(11);
    pub const S_PSI: Var = Var(12);
    pub const P: Var = Var(13);
    pub const Q: Var = Var(14);
    pub const R: Var = Var(15);
    pub const THETA: Var = Var(16);
    pub const C_THETA: Var = Var(17);
    pub const S_THETA: Var = Var(18);
    pub const TAU1: Var = Var(19);
    pub const U1: Var = Var(20);
    pub const U2: Var = Var(21);
    pub const U3: Var = Var(22);
    pub const V1: Var = Var(23);
    pub const V2: Var = Var(24);
    pub const V3: Var = Var(25);
    pub const MU: Var = Var(26);
    pub const RHO1: Var = Var(27);
    pub const W: Var = Var(31);
    /// The angle ζ of section 2.2 (only inside sin and cos).
    pub const ZETA: Var = Var(57);
    /// The angle ι of section 2.2 (only inside sin and cos).
    pub const IOTA: Var = Var(58);
    /// π/2 as an angle (cos = 0, sin = 1; only inside sin and cos, or as a
    /// symbol where π multiplies).
    pub const HALF_PI: Var = Var(59);
    /// Angles registered for acos and asin of expressions (α₁, α₂).
    pub const ALPHA: [Var; 2] = [Var(60), Var(61)];
    /// The printable name.
    pub fn name(self) -> &'static str {
        VAR_NAMES[self.0 as usize]
    }
}

/// An exponent vector.
pub type Mono = [u8; NV];

/// The monomial 1.
pub const ONE_MONO: Mono = [0; NV];

/// The product of two monomials. An exponent above 255 does not fit a
/// [`Mono`]: that is an error of the computation (it would otherwise be a
/// wrong polynomial), raised as a panic with its reason, which a proof step
/// reports as not completed (`proofs::run_step`).
fn mono_mul(a: &Mono, b: &Mono) -> Mono {
    let mut m = *a;
    for (i, (x, y)) in m.iter_mut().zip(b).enumerate() {
        *x = x.checked_add(*y).unwrap_or_else(|| panic!("exponent overflow: {} to a power above 255 in one monomial", VAR_NAMES[i]));
    }
    m
}

fn mono_degree(m: &Mono) -> u32 {
    m.iter().map(|&e| u32::from(e)).sum()
}

/// A polynomial.
#[derive(Clone, PartialEq, Eq, Default, Hash)]
pub struct Poly {
    terms: Vec<(Mono, Rational)>,
}

impl Poly {
    /// 0.
    pub fn zero() -> Self {
        Poly { terms: Vec::new() }
    }
    /// A constant.
    pub fn constant(c: Rational) -> Self {
        if c == 0 { Self::zero() } else { Poly { terms: vec![(ONE_MONO, c)] } }
    }
    /// 1.
    pub fn one() -> Self {
        Self::constant(Rational::from(1))
    }
    /// The variable v.
    pub fn var(v: Var) -> Self {
        let mut m = ONE_MONO;
        m[v.0 as usize] = 1;
        Poly { terms: vec![(m, Rational::from(1))] }
    }
    /// c·m.
    pub fn term(m: Mono, c: Rational) -> Self {
        if c == 0 { Self::zero() } else { Poly { terms: vec![(m, c)] } }
    }
    /// From unsorted terms (merges equal monomials, drops zeros).
    pub fn from_terms(mut t: Vec<(Mono, Rational)>) -> Self {
        t.sort_by_key(|a| a.0);
        let mut out: Vec<(Mono, Rational)> = Vec::with_capacity(t.len());
        for (m, c) in t {
            match out.last_mut() {
                Some((lm, lc)) if *lm == m => *lc += c,
                _ => out.push((m, c)),
            }
        }
        out.retain(|(_, c)| *c != 0);
        Poly { terms: out }
    }
    /// The terms, sorted by exponent vector.
    pub fn terms(&self) -> &[(Mono, Rational)] {
        &self.terms
    }
    /// Number of terms.
    pub fn len(&self) -> usize {
        self.terms.len()
    }
    /// Whether it is 0.
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }
    /// Whether it is empty (0).
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }
    /// Total degree (0 for constants and 0).
    pub fn degree(&self) -> u32 {
        self.terms.iter().map(|(m, _)| mono_degree(m)).max().unwrap_or(0)
    }
    /// Degree in one variable.
    pub fn degree_in(&self, v: Var) -> u32 {
        self.terms.iter().map(|(m, _)| u32::from(m[v.0 as usize])).max().unwrap_or(0)
    }
    /// Lowest exponent of v over the terms (0 for the zero polynomial).
    pub fn valuation_in(&self, v: Var) -> u32 {
        self.terms.iter().map(|(m, _)| u32::from(m[v.0 as usize])).min().unwrap_or(0)
    }
    /// The constant, if the polynomial is one.
    pub fn as_constant(&self) -> Option<Rational> {
        match self.terms.as_slice() {
            [] => Some(Rational::new()),
            [(m, c)] if *m == ONE_MONO => Some(c.clone()),
            _ => None,
        }
    }
    /// `Some((v, k))` if the polynomial is k·v for an integer k.
    pub fn as_int_multiple_of_var(&self) -> Option<(Var, i64)> {
        match self.terms.as_slice() {
            [(m, c)] if mono_degree(m) == 1 && *c.denom() == 1 => {
                let i = m.iter().position(|&e| e == 1)?;
                Some((Var(i as u8), c.numer().to_i64()?))
            }
            _ => None,
        }
    }
    /// Whether variable v occurs.
    pub fn contains(&self, v: Var) -> bool {
        self.terms.iter().any(|(m, _)| m[v.0 as usize] > 0)
    }
    /// The term of highest total degree (ties: the largest exponent vector).
    pub fn leading(&self) -> Option<(Mono, Rational)> {
        self.terms.iter().max_by(|a, b| mono_degree(&a.0).cmp(&mono_degree(&b.0)).then(a.0.cmp(&b.0))).cloned()
    }
    /// The leading coefficient (of [`Poly::leading`]).
    pub fn leading_coeff(&self) -> Rational {
        self.leading().map(|t| t.1).unwrap_or_default()
    }
    /// self + o.
    pub fn add(&self, o: &Poly) -> Poly {
        let (mut i, mut j) = (0, 0);
        let (a, b) = (&self.terms, &o.terms);
        let mut out = Vec::with_capacity(a.len() + b.len());
        while i < a.len() && j < b.len() {
            match a[i].0.cmp(&b[j].0) {
                std::cmp::Ordering::Less => {
                    out.push(a[i].clone());
                    i += 1;
                }
                std::cmp::Ordering::Greater => {
                    out.push(b[j].clone());
                    j += 1;
                }
                std::cmp::Ordering::Equal => {
                    let c = Rational::from(&a[i].1 + &b[j].1);
                    if c != 0 {
                        out.push((a[i].0, c));
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        out.extend_from_slice(&a[i..]);
        out.extend_from_slice(&b[j..]);
        Poly { terms: out }
    }
    /// −self.
    pub fn neg(&self) -> Poly {
        Poly { terms: self.terms.iter().map(|(m, c)| (*m, Rational::from(-c))).collect() }
    }
    /// self − o.
    pub fn sub(&self, o: &Poly) -> Poly {
        self.add(&o.neg())
    }
    /// c·self.
    pub fn scale(&self, c: &Rational) -> Poly {
        if *c == 0 {
            return Poly::zero();
        }
        Poly { terms: self.terms.iter().map(|(m, x)| (*m, Rational::from(x * c))).collect() }
    }
    /// self·m (a monomial).
    pub fn mul_mono(&self, m: &Mono) -> Poly {
        Poly { terms: self.terms.iter().map(|(x, c)| (mono_mul(x, m), c.clone())).collect() }
    }
    /// self·o.
    pub fn mul(&self, o: &Poly) -> Poly {
        if self.is_zero() || o.is_zero() {
            return Poly::zero();
        }
        if let Some(c) = o.as_constant() {
            return self.scale(&c);
        }
        if let Some(c) = self.as_constant() {
            return o.scale(&c);
        }
        let mut acc: HashMap<Mono, Rational> = HashMap::with_capacity(self.len() * o.len());
        let mut tmp = Rational::new();
        for (ma, ca) in &self.terms {
            for (mb, cb) in &o.terms {
                let m = mono_mul(ma, mb);
                tmp.assign_mul(ca, cb);
                match acc.get_mut(&m) {
                    Some(x) => *x += &tmp,
                    None => {
                        acc.insert(m, tmp.clone());
                    }
                }
            }
        }
        let p = Poly::from_terms(acc.into_iter().collect());
        super::stats::note(p.len(), p.degree());
        p
    }
    /// selfᵏ.
    pub fn pow(&self, k: u32) -> Poly {
        let mut r = Poly::one();
        for _ in 0..k {
            r = r.mul(self);
        }
        r
    }
    /// Substitutes v ↦ q.
    pub fn subst(&self, v: Var, q: &Poly) -> Poly {
        let i = v.0 as usize;
        let maxe = self.degree_in(v);
        let mut pows = vec![Poly::one()];
        for k in 1..=maxe {
            let next = pows[k as usize - 1].mul(q);
            pows.push(next);
        }
        let mut out = Poly::zero();
        let mut plain = Vec::new();
        for (m, c) in &self.terms {
            let e = m[i] as usize;
            if e == 0 {
                plain.push((*m, c.clone()));
            } else {
                let mut m2 = *m;
                m2[i] = 0;
                out = out.add(&pows[e].mul_mono(&m2).scale(c));
            }
        }
        out.add(&Poly::from_terms(plain))
    }
    /// The coefficient of vᵏ (a polynomial free of v).
    pub fn coeff_of(&self, v: Var, k: u8) -> Poly {
        let i = v.0 as usize;
        Poly::from_terms(
            self.terms
                .iter()
                .filter(|(m, _)| m[i] == k)
                .map(|(m, c)| {
                    let mut m2 = *m;
                    m2[i] = 0;
                    (m2, c.clone())
                })
                .collect(),
        )
    }
    /// ∂/∂v.
    pub fn partial(&self, v: Var) -> Poly {
        let i = v.0 as usize;
        Poly::from_terms(
            self.terms
                .iter()
                .filter(|(m, _)| m[i] > 0)
                .map(|(m, c)| {
                    let mut m2 = *m;
                    m2[i] -= 1;
                    (m2, Rational::from(c * u32::from(m[i])))
                })
                .collect(),
        )
    }
    /// Value at a rational point (indexed by variable).
    pub fn eval(&self, pt: &[Rational; NV]) -> Rational {
        let mut s = Rational::new();
        for (m, c) in &self.terms {
            let mut t = c.clone();
            for (i, &e) in m.iter().enumerate() {
                for _ in 0..e {
                    t *= &pt[i];
                }
            }
            s += t;
        }
        s
    }
    /// Value in f64 at a point.
    pub fn eval_f64(&self, pt: &[f64; NV]) -> f64 {
        self.terms
            .iter()
            .map(|(m, c)| m.iter().enumerate().fold(c.to_f64(), |t, (i, &e)| t * pt[i].powi(i32::from(e))))
            .sum()
    }
    /// self/f when f divides self exactly (multivariate division by the
    /// largest exponent vector), else `None`.
    pub fn div_exact(&self, f: &Poly) -> Option<Poly> {
        let (lf, lc) = f.terms.last()?.clone();
        // the remainder as an ordered map: each step removes its leading term
        // and subtracts k·m·f term by term, O(|f| log |rem|), where a sorted
        // vector rebuilt per step cost O(|rem|) allocations
        let mut rem: BTreeMap<Mono, Rational> = self.terms.iter().cloned().collect();
        let mut q = Vec::new();
        let mut steps = 0usize;
        let mut t = Rational::new();
        while let Some((lm, c)) = rem.pop_last() {
            steps += 1;
            if steps > 4 * (self.len() + 1) {
                return None;
            }
            let mut m = lm;
            for (x, y) in m.iter_mut().zip(&lf) {
                if *x < *y {
                    return None;
                }
                *x -= *y;
            }
            let k = Rational::from(&c / &lc);
            // rem −= k·m·f; its leading term k·lc·m·lf = c·lm was popped
            for (mf, cf) in &f.terms[..f.terms.len() - 1] {
                t.assign(&k * cf);
                match rem.entry(mono_mul(&m, mf)) {
                    Entry::Occupied(mut e) => {
                        *e.get_mut() -= &t;
                        if *e.get() == 0 {
                            e.remove();
                        }
                    }
                    Entry::Vacant(e) => {
                        e.insert(Rational::from(-&t));
                    }
                }
            }
            q.push((m, k));
        }
        Some(Poly::from_terms(q))
    }
    /// The monomial content: the largest monomial dividing every term, and
    /// the quotient.
    pub fn split_content(&self) -> (Mono, Poly) {
        if self.is_zero() {
            return (ONE_MONO, Poly::zero());
        }
        let mut g = self.terms[0].0;
        for (m, _) in &self.terms[1..] {
            for (x, y) in g.iter_mut().zip(m) {
                *x = (*x).min(*y);
            }
        }
        let q = Poly {
            terms: self
                .terms
                .iter()
                .map(|(m, c)| {
                    let mut m2 = *m;
                    for (x, y) in m2.iter_mut().zip(&g) {
                        *x -= *y;
                    }
                    (m2, c.clone())
                })
                .collect(),
        };
        (g, Poly::from_terms(q.terms))
    }
}

/// A monomial as text (`σ₁²·x`).
pub fn mono_text(m: &Mono) -> String {
    let mut parts = Vec::new();
    for (i, &e) in m.iter().enumerate() {
        match e {
            0 => {}
            1 => parts.push(VAR_NAMES[i].to_string()),
            _ => parts.push(format!("{}^{}", VAR_NAMES[i], e)),
        }
    }
    parts.join("·")
}

/// A term as text (`−3/2·σ₁²·x`).
pub fn term_text(m: &Mono, c: &Rational) -> String {
    if *m == ONE_MONO {
        return c.to_string();
    }
    if *c == 1 {
        return mono_text(m);
    }
    if *c == -1 {
        return format!("-{}", mono_text(m));
    }
    format!("{}·{}", c, mono_text(m))
}

impl fmt::Display for Poly {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.is_zero() {
            return write!(f, "0");
        }
        let mut t: Vec<&(Mono, Rational)> = self.terms.iter().collect();
        t.sort_by(|a, b| mono_degree(&b.0).cmp(&mono_degree(&a.0)).then(b.0.cmp(&a.0)));
        let s: Vec<String> = t.iter().map(|(m, c)| term_text(m, c)).collect();
        write!(f, "{}", s.join(" + ").replace("+ -", "- "))
    }
}

impl fmt::Debug for Poly {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.len() > 8 {
            write!(f, "<{} terms, degree {}>", self.len(), self.degree())
        } else {
            write!(f, "{self}")
        }
    }
}

use rug::Assign as _;
trait AssignMul {
    fn assign_mul(&mut self, a: &Rational, b: &Rational);
}
impl AssignMul for Rational {
    fn assign_mul(&mut self, a: &Rational, b: &Rational) {
        self.assign(a * b);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn x() -> Poly {
        Poly::var(Var::X)
    }
    fn y() -> Poly {
        Poly::var(Var::Y)
    }

    /// Exact division returns the quotient of a product, with cancellations
    /// inside the remainder, and refuses a divisor that leaves a remainder.
    #[test]
    fn exact_division_recovers_the_quotient_and_refuses_a_remainder() {
        let c = |n: i32, d: u32| Poly::constant(Rational::from((n, d)));
        let f = x().mul(&x()).sub(&y().mul(&c(3, 2))).add(&c(1, 7));
        let q = x().pow(3).sub(&x().mul(&y()).mul(&c(5, 3))).add(&y().pow(2)).add(&Poly::one());
        assert_eq!(f.mul(&q).div_exact(&f), Some(q.clone()));
        assert_eq!(q.mul(&f).div_exact(&q), Some(f.clone()));
        // (x − y)(x + y) / (x − y), whose middle terms cancel in the product
        let s = x().sub(&y());
        assert_eq!(s.mul(&x().add(&y())).div_exact(&s), Some(x().add(&y())));
        assert_eq!(f.mul(&q).add(&Poly::one()).div_exact(&f), None);
        assert_eq!(x().div_exact(&y()), None);
        assert_eq!(Poly::zero().div_exact(&f), Some(Poly::zero()));
    }

    #[test]
    fn ring_laws() {
        let p = x().add(&y()).add(&Poly::one());
        let q = x().sub(&y());
        assert_eq!(p.mul(&q), q.mul(&p));
        // (x + y)(x − y) = x² − y²
        let s = x().add(&y()).mul(&q);
        assert_eq!(s, x().mul(&x()).sub(&y().mul(&y())));
        assert!(p.sub(&p).is_zero());
        assert_eq!(p.pow(3).degree(), 3);
        assert_eq!(p.pow(3).len(), 10);
    }

    #[test]
    fn substitution_and_derivative() {
        let p = x().mul(&x()).add(&y());
        let q = p.subst(Var::X, &y().add(&Poly::one())); // (y+1)² + y
        assert_eq!(q, y().mul(&y()).add(&y().scale(&Rational::from(3))).add(&Poly::one()));
        assert_eq!(p.partial(Var::X), x().scale(&Rational::from(2)));
        assert_eq!(p.coeff_of(Var::X, 2), Poly::one());
    }

    #[test]
    #[should_panic(expected = "exponent overflow")]
    fn exponent_overflow_is_an_error() {
        let _ = x().pow(200).mul(&x().pow(100));
    }

    #[test]
    fn display_leading_term() {
        let p = x().mul(&x()).scale(&Rational::from((-3, 2))).add(&y());
        assert_eq!(p.to_string(), "-3/2·x^2 + y");
        assert_eq!(p.leading().map(|(m, c)| term_text(&m, &c)).as_deref(), Some("-3/2·x^2"));
    }
}
