//! The bookkeeping of an exact proof: named expressions that must vanish
//! (identities) or vanish to an order in ε (expansions), the remainder's
//! leading term when one does not, and a rational counterexample point.

use rug::Rational;

use crate::exact::poly::{NV, Var, c_entry, term_text};
use crate::exact::sym::{self, Sym, rational_point};

/// The result of one proof.
#[derive(Clone, Debug, Default)]
pub struct Outcome {
    /// Every expression vanished.
    pub holds: bool,
    /// What was checked, one entry per named expression.
    pub checked: Vec<String>,
    /// The first expression that did not vanish: its name and the leading
    /// term of its remainder.
    pub remainder: Option<String>,
    /// A rational point where that remainder is not 0.
    pub counterexample: Option<String>,
    /// A computation failed (a value without exact form).
    pub failure: Option<String>,
}

/// Collects the checks of one proof.
#[derive(Default)]
pub struct Checker {
    out: Outcome,
    a_level: bool,
    jet: Option<String>,
}

/// The swimmer behind a counterexample point, as text: its M₂₂ and m, and
/// its singular values (σ₁ ≥ σ₂, checked). `None` when the point's swimmer
/// variables do not make an admissible swimmer (the point is then not used).
fn swimmer_text(pt: &[Rational; NV], used: &[Var], a_level: bool) -> Option<String> {
    let show = |m: &[[Rational; 3]; 3], s1: &str, s2: &str| {
        let rows: Vec<String> = m.iter().map(|r| format!("[{}, {}, {}]", r[0], r[1], r[2])).collect();
        format!("the swimmer M₂₂ = [{}], m = (1, 0, 0), σ₁ = {s1} ≥ σ₂ = {s2}", rows.join(", "))
    };
    let g = |v: Var| pt[v.0 as usize].clone();
    if a_level {
        if used.iter().any(|v| [Var::P, Var::Q, Var::R, Var::W, Var::V1, Var::V2].contains(v)) {
            let (p, q, r, v1, v2) = (g(Var::P), g(Var::Q), g(Var::R), g(Var::V1), g(Var::V2));
            let m = [[Rational::from(10), Rational::from(-&v2), v1.clone()], [Rational::from(-&v2), p.clone(), q.clone()], [v1.clone(), q.clone(), r.clone()]];
            // P = M₂₂[m×]: Pβ₁ = (v₁, q, r), Pβ₂ = (v₂, −p, −q), orthogonal
            let n1 = Rational::from(&v1 * &v1) + Rational::from(&q * &q) + Rational::from(&r * &r);
            let n2 = Rational::from(&v2 * &v2) + Rational::from(&p * &p) + Rational::from(&q * &q);
            let orth = Rational::from(&v1 * &v2) - Rational::from(&q * &p) - Rational::from(&r * &q);
            if orth != 0 || n1 < n2 || g(Var::W) != q || !positive_definite(&m) {
                return None;
            }
            return Some(format!(" ({})", show(&m, &format!("√({n1})"), &format!("√({n2})"))));
        }
        return Some(String::new());
    }
    let p_columns = (0..3).flat_map(|i| [c_entry(1, i), c_entry(2, i)]).any(|v| used.contains(&v));
    if p_columns || used.iter().any(|v| [Var::SIGMA1, Var::X, Var::Y, Var::Z].contains(v)) {
        let m = crate::exact::swimmer::rational_swimmer(&g(Var::SIGMA1), &g(Var::X), &g(Var::Y), &g(Var::Z), &g(Var::MU))?;
        let s2 = crate::exact::swimmer::sigma2_at(pt)?;
        return Some(format!(" ({})", show(&m, &g(Var::SIGMA1).to_string(), &s2.to_string())));
    }
    Some(String::new())
}

fn positive_definite(m: &[[Rational; 3]; 3]) -> bool {
    let m2 = Rational::from(&m[0][0] * &m[1][1]) - Rational::from(&m[0][1] * &m[1][0]);
    let det = (&m[0][0] * (Rational::from(&m[1][1] * &m[2][2]) - Rational::from(&m[1][2] * &m[2][1])))
        - (&m[0][1] * (Rational::from(&m[1][0] * &m[2][2]) - Rational::from(&m[1][2] * &m[2][0])))
        + (&m[0][2] * (Rational::from(&m[1][0] * &m[2][1]) - Rational::from(&m[1][1] * &m[2][0])));
    m[0][0] > 0 && m2 > 0 && det > 0
}

/// Values tried for a counterexample. Both (σ₁, x, y, z, μ) are swimmers of
/// the generic parametrisation (σ₂ ∈ (0, σ₁), cos ι > 0, M₂₂ positive
/// definite: `swimmer::rational_swimmer`), and (p, q, r, w, v₁, v₂) is the
/// A-level data of a swimmer too (see the comment below).
fn candidate_points() -> Vec<[Rational; NV]> {
    let q = |n: i64, d: i64| Rational::from((n, d));
    let mut pts = Vec::new();
    let saved = sym::sizes();
    let p = crate::exact::swimmer::generic().p;
    sym::restore_sizes(saved);
    let swimmers = [[q(1, 1), q(1, 2), q(1, 10), q(1, 1)], [q(2, 1), q(1, 3), q(1, 5), q(1, 1)]];
    // τ₁ = 0 first: where θ stands for τ⁽¹⁾ (zeroth order), θ = 0 matches it
    for tau1 in [q(0, 1), q(1, 2)] {
        for s in &swimmers {
            for vs in [1, -1] {
                for ts in [[q(0, 1), q(0, 1), q(0, 1)], [q(1, 2), q(1, 3), q(0, 1)], [q(1, 3), q(-1, 2), q(0, 1)]] {
                    let values = vec![
                        (Var::SIGMA1, s[0].clone()),
                        (Var::X, s[1].clone()),
                        (Var::Y, s[2].clone()),
                        (Var::Z, s[3].clone()),
                        (Var::MU, q(10, 1)),
                        (Var::A, q(1, 2)),
                        (Var::EPS, q(1, 10)),
                        // A = [[p, q], [w, r]] = [[1, 1/2], [1/2, 2]] with β₀·Pβ₁ = v₁ = 3/2,
                        // β₀·Pβ₂ = v₂ = 1 (v₁v₂ = q(p + r): β₁, β₂ singular vectors, with
                        // |Pβ₁|² = 13/2 ≥ |Pβ₂|² = 9/4) is the swimmer
                        // M₂₂ = [[μ, −v₂, v₁], [−v₂, p, q], [v₁, q, r]] (positive definite at μ = 10)
                        (Var::P, q(1, 1)),
                        (Var::Q, q(1, 2)),
                        (Var::R, q(2, 1)),
                        (Var::TAU1, tau1.clone()),
                        (Var::U1, q(1, 2)),
                        (Var::U2, q(-1, 3)),
                        (Var::U3, q(1, 5)),
                        (Var::V1, q(3, 2)),
                        (Var::V2, q(1, 1)),
                        (Var::V3, q(-1, 2)),
                        (Var::W, q(1, 2)),
                    ];
                    let mut pt = rational_point(&values, vs, ts.clone());
                    // ς = sign cos ψ
                    let cpsi = &mut pt[Var::C_PSI.0 as usize];
                    if (*cpsi < 0 && vs > 0) || (*cpsi > 0 && vs < 0) {
                        *cpsi = Rational::from(-&*cpsi);
                    }
                    // the other symbols (derivatives, τ⁽²⁾ in the second order): small distinct values
                    for (k, x) in pt.iter_mut().enumerate().skip(32) {
                        *x = q(k as i64 - 30, 7);
                    }
                    // where c₂ᵢ, c₃ᵢ stand for the columns Pβ₁, Pβ₂ of a P with Pβ₀ = 0
                    // (second order), they are those of this point's swimmer
                    for i in 0..3 {
                        for j in 1..3 {
                            if let Some(x) = p.0[i][j].eval(&pt) {
                                pt[c_entry(j, i).0 as usize] = x;
                            }
                        }
                    }
                    pts.push(pt);
                }
            }
        }
    }
    pts
}

fn describe_point(pt: &[Rational; NV], used: &[Var]) -> String {
    if used.is_empty() {
        return "every point".into();
    }
    let mut parts = Vec::new();
    for v in used {
        let i = v.0 as usize;
        parts.push(format!("{} = {}", v.name(), pt[i]));
    }
    parts.join(", ")
}

fn used_vars(e: &Sym) -> Vec<Var> {
    (0..NV as u8).map(Var).filter(|v| e.contains(*v)).collect()
}

/// A rational point where one of `es` is defined and not 0, as text: an
/// admissible swimmer (σ₁ ≥ σ₂, M₂₂ symmetric positive definite) where the
/// expression involves the swimmer, and the values of the other symbols.
/// `jet` names the values that are free (not a swimmer's solution).
pub fn counterexample(es: &[Sym], a_level: bool, jet: Option<&str>) -> Option<String> {
    let pts = candidate_points();
    for pt in &pts {
        for (k, e) in es.iter().enumerate() {
            let used = used_vars(e);
            if used.iter().any(|v| crate::exact::sym::ROOT_VARS.contains(v)) || e.is_zero() {
                continue;
            }
            let Some(sw) = swimmer_text(pt, &used, a_level) else { continue };
            if let Some(x) = e.eval(pt)
                && x != 0
            {
                let which = if es.len() > 1 { format!(" (expression {} of {})", k + 1, es.len()) } else { String::new() };
                let jet = jet.map(|j| format!("; a jet: {j}")).unwrap_or_default();
                return Some(format!("{}{sw}: the remainder{which} is {} ≠ 0{jet}", describe_point(pt, &used), x));
            }
        }
    }
    None
}

fn leading(e: &Sym) -> String {
    match e.num().leading() {
        Some((m, c)) => {
            let (t, d) = e.size();
            format!("leading term {} of a numerator of {t} terms, degree {d}", term_text(&m, &c))
        }
        None => "0".into(),
    }
}

impl Checker {
    /// A fresh checker (and a fresh algebra context on this thread).
    pub fn new() -> Self {
        sym::reset();
        Checker::default()
    }
    /// Counterexample points are A-level data (see `steps::a_level`).
    pub fn set_a_level(&mut self) {
        self.a_level = true;
    }
    /// The expressions are evaluated on a jet: `free` names the values that
    /// are free (a counterexample says so).
    pub fn set_jet(&mut self, free: &str) {
        self.jet = Some(free.into());
    }
    fn fail(&mut self, name: &str, why: &str) {
        if self.out.failure.is_none() {
            self.out.failure = Some(format!("{name}: {why}"));
        }
    }
    /// Every expression must be exactly 0.
    pub fn zero(&mut self, name: &str, exprs: &[Sym]) {
        self.out.checked.push(format!("{name} ({} expressions)", exprs.len()));
        for e in exprs {
            if let Some(p) = e.poison() {
                self.fail(name, p);
                return;
            }
            if !e.is_zero() {
                if self.out.remainder.is_none() {
                    self.out.remainder = Some(format!("{name}: {}", leading(e)));
                    self.out.counterexample = counterexample(exprs, self.a_level, self.jet.as_deref());
                }
                return;
            }
        }
    }
    /// Every expression must be O(vᵏ): its coefficients of v⁰ … vᵏ⁻¹ vanish
    /// (the denominators must not depend on v). A nonzero coefficient is
    /// reported with its power (the order the expansion actually has).
    pub fn order(&mut self, name: &str, exprs: &[Sym], v: Var, k: u8) {
        self.out.checked.push(format!("{name} = O({}^{k}) ({} expressions)", v.name(), exprs.len()));
        for j in 0..k {
            let mut coeffs = Vec::new();
            for e in exprs {
                if let Some(p) = e.poison() {
                    self.fail(name, p);
                    return;
                }
                match e.coeff(v, j) {
                    Some(c) => coeffs.push(c),
                    None => {
                        self.fail(name, &format!("a denominator depends on {}", v.name()));
                        return;
                    }
                }
            }
            if let Some(c) = coeffs.iter().find(|c| !c.is_zero()) {
                if self.out.remainder.is_none() {
                    self.out.remainder = Some(format!(
                        "{name}: the {}^{j} coefficient is not 0 ({}), so the expansion holds to O({}^{j}) only",
                        v.name(),
                        leading(c),
                        v.name()
                    ));
                    self.out.counterexample = counterexample(&coeffs, self.a_level, self.jet.as_deref());
                }
                return;
            }
        }
    }
    /// The outcome.
    pub fn finish(mut self) -> Outcome {
        self.out.holds = self.out.remainder.is_none() && self.out.failure.is_none();
        self.out
    }
}
