//! sin and cos of integer combinations of angles, exactly, and with a
//! small phase as a Taylor polynomial; square roots as registered
//! variables.

use rug::Rational;

use super::{ANGLES, CTX, ROOT_VARS, Sym, reduce};
use crate::exact::poly::{Poly, Var};

/// Registers an angle: a variable that stands for itself only inside sin
/// and cos, whose cosine and sine are the given expressions (for instance
/// ζ of the generic swimmer: sin ζ = β₁·η₀/sin ι, cos ζ = −β₂·η₀/sin ι, with
/// sin ι a registered root). The caller is responsible for cos² + sin² = 1
/// (a step that registers one checks it). Registering the variable again
/// replaces the expressions.
pub fn register_angle(angle: Var, cos: Sym, sin: Sym) {
    CTX.with(|c| {
        let mut c = c.borrow_mut();
        c.angles.retain(|(v, _, _)| *v != angle);
        c.angles.push((angle, cos, sin));
    });
}

/// (cos, sin) of one angle variable: its variables for φ, ψ, θ, its
/// registered expressions otherwise.
fn angle_cos_sin(v: Var) -> Option<(Sym, Sym)> {
    if let Some((_, c, s)) = ANGLES.iter().find(|(a, _, _)| *a == v) {
        return Some((Sym::var(*c), Sym::var(*s)));
    }
    if v == Var::HALF_PI {
        return Some((Sym::int(0), Sym::int(1)));
    }
    CTX.with(|c| c.borrow().angles.iter().find(|(a, _, _)| *a == v).map(|(_, c, s)| (c.clone(), s.clone())))
}

/// acos x (`acos`) or asin x as a fresh registered angle α with cos α = x,
/// sin α = √(1 − x²) (acos, α ∈ [0, π]) or sin α = x, cos α = √(1 − x²)
/// (asin, α ∈ [−π/2, π/2]): the principal branches. The same x gives the
/// same angle; poisoned when both slots are taken.
pub(super) fn inverse_trig(x: &Sym, acos: bool) -> Sym {
    if x.bad.is_some() {
        return x.clone();
    }
    let (c, s) = {
        let r = (Sym::int(1) - &(x.clone() * x)).sqrt_sym();
        if acos { (x.clone(), r) } else { (r, x.clone()) }
    };
    // (cloned out first: comparing symbols reduces, which reads the context)
    let angles = CTX.with(|ctx| ctx.borrow().angles.clone());
    let found = angles.iter().find(|(v, cv, sv)| Var::ALPHA.contains(v) && *cv == c && *sv == s).map(|(v, _, _)| *v);
    if let Some(v) = found {
        return Sym::var(v);
    }
    let used = CTX.with(|ctx| ctx.borrow().angles.iter().filter(|(v, _, _)| Var::ALPHA.contains(v)).count());
    let Some(&v) = Var::ALPHA.get(used) else {
        return Sym::poisoned("more than two inverse trigonometric angles in one computation");
    };
    register_angle(v, c, s);
    Sym::var(v)
}

/// cos kθ and sin kθ from (cos θ, sin θ), reduced.
fn multiple_angle(k: i64, cv: &Sym, sv: &Sym) -> (Sym, Sym) {
    let (mut ck, mut sk) = (Sym::int(1), Sym::int(0));
    for _ in 0..k.unsigned_abs() {
        let nc = ck.clone() * cv - &(sk.clone() * sv);
        let ns = sk * cv + &(ck * sv);
        ck = nc;
        sk = ns;
    }
    if k < 0 { (ck, -sk) } else { (ck, sk) }
}

/// (cos, sin) of a sum from those of the terms.
fn add_angles(x: (Sym, Sym), y: (Sym, Sym)) -> (Sym, Sym) {
    let c = x.0.clone() * &y.0 - &(x.1.clone() * &y.1);
    let s = x.1 * &y.0 + &(x.0 * &y.1);
    (c, s)
}

impl Sym {
    /// (cos, sin) of an integer combination Σ kᵢ θᵢ of angle variables
    /// (fixed or registered), by the addition theorems.
    pub(super) fn trig(&self) -> Result<(Sym, Sym), Sym> {
        if self.bad.is_some() {
            return Err(self.clone());
        }
        if self.num.is_zero() {
            return Ok((Sym::int(1), Sym::int(0)));
        }
        let fail = || Sym::poisoned(&format!("sin/cos of {self}, which is not an integer combination of angles"));
        if !self.den.is_empty() {
            return Err(fail());
        }
        let mut acc = (Sym::int(1), Sym::int(0));
        for (m, c) in self.num.terms() {
            let single = Poly::term(*m, Rational::from(1));
            let (Some((v, 1)), true) = (single.as_int_multiple_of_var(), *c.denom() == 1) else {
                return Err(fail());
            };
            let (Some(k), Some((cv, sv))) = (c.numer().to_i64(), angle_cos_sin(v)) else {
                return Err(fail());
            };
            acc = add_angles(acc, multiple_angle(k, &cv, &sv));
        }
        Ok(acc)
    }

    /// (cos, sin) of θ + δ, θ the part of `self` free of `v` (an integer
    /// combination of angles) and δ the rest, which must vanish at v = 0:
    /// cos(θ + δ), sin(θ + δ) as the Taylor polynomials of degree < n in v,
    /// exact modulo vⁿ (δʲ is O(vʲ)). A check that uses them must stop at
    /// O(vⁿ). Poisoned when the split is not of that form, or a denominator
    /// or a root depends on v.
    pub fn trig_series(&self, v: Var, n: u8) -> (Sym, Sym) {
        if self.bad.is_some() {
            return (self.clone(), self.clone());
        }
        if self.den.iter().any(|(f, _)| f.contains(v)) || self.has_root_in(v) {
            let p = Sym::poisoned(&format!("a phase whose denominator or root depends on {}", v.name()));
            return (p.clone(), p);
        }
        let (mut base, mut small) = (Vec::new(), Vec::new());
        for (m, c) in self.num.terms() {
            if m[v.0 as usize] == 0 { base.push((*m, c.clone())) } else { small.push((*m, c.clone())) }
        }
        let theta = Sym { num: Poly::from_terms(base), den: self.den.clone(), bad: None }.clean();
        let delta = Sym { num: Poly::from_terms(small), den: self.den.clone(), bad: None }.clean();
        let (cb, sb) = match theta.trig() {
            Ok(x) => x,
            Err(p) => return (p.clone(), p),
        };
        let k = n.saturating_sub(1);
        let (mut cd, mut sd) = (Sym::int(0), Sym::int(0));
        let mut pw = Sym::int(1);
        let mut fact = Rational::from(1);
        for j in 0..n {
            if j > 0 {
                pw = (pw * &delta).truncate(v, k);
                fact *= Rational::from(j);
            }
            let term = pw.clone() * &Sym::rat(Rational::from(1) / &fact);
            match j % 4 {
                0 => cd += &term,
                1 => sd += &term,
                2 => cd -= &term,
                _ => sd -= &term,
            }
        }
        let (c, s) = add_angles((cb, sb), (cd, sd));
        (c.truncate(v, k), s.truncate(v, k))
    }

    pub(super) fn sqrt_sym(&self) -> Sym {
        if self.bad.is_some() {
            return self.clone();
        }
        if self.num.is_zero() {
            return Sym::int(0);
        }
        if let Some(c) = self.as_constant()
            && c > 0
        {
            let (n, d) = (c.numer().clone(), c.denom().clone());
            if n.is_perfect_square() && d.is_perfect_square() {
                return Sym::rat(Rational::from((n.sqrt(), d.sqrt())));
            }
        }
        // (cloned out first: comparing symbols reduces, which reads the context)
        let roots = CTX.with(|c| c.borrow().roots.clone());
        let found = roots.iter().find(|(r, _, _)| r == self).map(|(_, v, _)| *v);
        let v = match found {
            Some(v) => v,
            None => {
                let n = CTX.with(|c| c.borrow().roots.len());
                let Some(&v) = ROOT_VARS.get(n) else {
                    return Sym::poisoned("more than four square roots in one computation");
                };
                let rel = reduce(&self.num.mul(&self.den_poly()));
                CTX.with(|c| {
                    let mut c = c.borrow_mut();
                    c.roots.push((self.clone(), v, rel));
                    c.rels = None;
                });
                v
            }
        };
        Sym { num: Poly::var(v), den: self.den.clone(), bad: None }
    }
}
