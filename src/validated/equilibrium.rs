//! A validated relative equilibrium of (sysQ) and its stability.
//!
//! A relative equilibrium is a rotation Q with w(Q) = a Q e₃ − P Q b = 0,
//! b = (sin ψ, 0, cos ψ). In the Cayley chart Q = Q_b Cay(ξ) (Q_b a signed
//! permutation, so every ξ ∈ ℝ³ gives an exact rotation) the equations are
//! F(ξ) = a Q e₃ − P Q b = 0, three equations in three unknowns. With
//! ξ̂ the non-rigorous Newton solution and X = ξ̂ ± δ, the Krawczyk operator
//!
//!   K(X) = ξ̂ − C F(ξ̂) + (I − C \[DF(X)\])(X − ξ̂),   C ≈ mid\[DF\]⁻¹,
//!
//! evaluated in `f64` balls (DF by forward differentiation over X) proves,
//! when K(X) ⊂ int X, that F has exactly one zero ξ* in X, inside K(X).
//!
//! **Stability.** About Q*, with Q = Q* exp(\[v×\]), the linearised flow is
//! v̇ = J v, J = Q*ᵀ(−a Q* \[e₃×\] + P Q* \[b×\]) = −a\[e₃×\] + Q*ᵀ P Q* \[b×\]
//! (as in [`crate::fixed_points::linearisation`]), enclosed over Q* ∈ Q_b Cay(K).
//! With det(λ − J) = λ³ + c₂λ² + c₁λ + c₀ (c₂ = −tr J, c₁ the sum of the
//! principal 2×2 minors, c₀ = −det J), all eigenvalues have negative real
//! part iff c₂ > 0, c₀ > 0 and c₂c₁ > c₀ (Routh–Hurwitz): proved *stable*
//! when the three enclosures are positive. det J > 0 proves an eigenvalue
//! of positive real part (*unstable*). Otherwise undecided.

use super::ProofError;
use super::dual::Dual;
use super::interval::{Arith, B64};
use super::model::ValidatedModel;
use super::poincare::cayley;

/// A proved relative equilibrium.
#[derive(Clone, Debug, serde::Serialize)]
pub struct EquilibriumCertificate {
    /// Mason number (decimal as given).
    pub a: String,
    /// Cone angle (decimal as given).
    pub psi: String,
    /// Q* ∈ enclosure (row-major centres).
    pub q: [[f64; 3]; 3],
    /// The largest radius of the enclosure of ξ* (Cayley chart at Q_b).
    pub radius: f64,
    /// The radius δ of the box X in which ξ* is the only zero.
    pub uniqueness_radius: f64,
    /// Lower bounds of c₂, c₁c₂ − c₀, c₀ (Routh–Hurwitz).
    pub hurwitz_lo: [f64; 3],
    /// Stability proved (true), instability proved (false), neither (null).
    pub stable: Option<bool>,
}

fn mm<T: Arith>(a: &[[T; 3]; 3], b: &[[T; 3]; 3]) -> [[T; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| a[i][0].a_mul(&b[0][j]).a_add(&a[i][1].a_mul(&b[1][j])).a_add(&a[i][2].a_mul(&b[2][j]))))
}

/// F(ξ) = a Q e₃ − P Q b, Q = Q_b Cay(ξ), and Q.
fn residual<T: Arith>(qb: &[[f64; 3]; 3], xi: &[T; 3], p: &[[T; 3]; 3], a: &T, sin: &T, cos: &T) -> ([T; 3], [[T; 3]; 3]) {
    let qbt: [[T; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| xi[0].a_cst(qb[i][j])));
    let q = mm(&qbt, &cayley(xi));
    let e3: [T; 3] = std::array::from_fn(|i| q[i][2].clone());
    let qbv: [T; 3] = std::array::from_fn(|i| q[i][0].a_mul(sin).a_add(&q[i][2].a_mul(cos)));
    let f = std::array::from_fn(|i| {
        let pqb = p[i][0].a_mul(&qbv[0]).a_add(&p[i][1].a_mul(&qbv[1])).a_add(&p[i][2].a_mul(&qbv[2]));
        a.a_mul(&e3[i]).a_sub(&pqb)
    });
    (f, q)
}

/// The signed permutation nearest `q` and ξ̂ with q ≈ Q_b Cay(ξ̂).
fn chart_of(q: &[[f64; 3]; 3]) -> ([[f64; 3]; 3], [f64; 3]) {
    let perms = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]];
    let mut best = ([[0.0; 3]; 3], f64::NEG_INFINITY);
    for p in perms {
        for signs in 0..8u32 {
            let mut m = [[0.0; 3]; 3];
            for i in 0..3 {
                m[i][p[i]] = if signs >> i & 1 == 1 { -1.0 } else { 1.0 };
            }
            let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
            if det < 0.0 {
                continue;
            }
            let tr: f64 = (0..3).map(|i| (0..3).map(|j| m[j][i] * q[j][i]).sum::<f64>()).sum();
            if tr > best.1 {
                best = (m, tr);
            }
        }
    }
    let qb = best.0;
    let m: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| qb[k][i] * q[k][j]).sum()));
    let den = 1.0 + m[0][0] + m[1][1] + m[2][2];
    (qb, [(m[2][1] - m[1][2]) / den, (m[0][2] - m[2][0]) / den, (m[1][0] - m[0][1]) / den])
}

fn inv3(m: &[[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    if !(det.abs() > 0.0) || !det.is_finite() {
        return None;
    }
    let c = |i: usize, j: usize| {
        let (i1, i2) = ((i + 1) % 3, (i + 2) % 3);
        let (j1, j2) = ((j + 1) % 3, (j + 2) % 3);
        m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1]
    };
    Some(std::array::from_fn(|i| std::array::from_fn(|j| c(j, i) / det)))
}

/// The proof of a relative equilibrium near `q_guess` at (a, ψ) given as
/// decimals, with its stability, on the validated model.
pub fn certify_equilibrium(model: &ValidatedModel, a: &str, psi: &str, q_guess: &[[f64; 3]; 3]) -> Result<EquilibriumCertificate, ProofError> {
    let p64: [[B64; 3]; 3] = model.p_at::<f64>(53);
    let ab = B64::parse_decimal(a, 53).ok_or_else(|| ProofError::Input(format!("a = {a:?} is not a decimal number")))?;
    let pm = super::interval::BMp::parse_decimal(psi, model.prec).ok_or_else(|| ProofError::Input(format!("ψ = {psi:?} is not a decimal number")))?;
    let sin = super::model::sin_ball(&pm).to_b64();
    let cos = super::model::cos_ball(&pm).to_b64();
    let (qb, mut xh) = chart_of(q_guess);
    // polish ξ̂ by a few Newton steps in f64 (not rigorous: only the centre)
    let dual_of = |x: &B64, i: usize| -> Dual {
        let mut d = Dual::constant(x.clone());
        d.g[i] = B64::exact(1.0, 53);
        d
    };
    let cd = |b: &B64| Dual::constant(b.clone());
    let pd: [[Dual; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| cd(&p64[i][j])));
    let (ad, sd, cosd) = (cd(&ab), cd(&sin), cd(&cos));
    let eval = |x: &[B64; 3]| -> ([Dual; 3], [[Dual; 3]; 3]) {
        let xi: [Dual; 3] = std::array::from_fn(|i| dual_of(&x[i], i));
        residual(&qb, &xi, &pd, &ad, &sd, &cosd)
    };
    for _ in 0..8 {
        let x: [B64; 3] = std::array::from_fn(|i| B64::exact(xh[i], 53));
        let (f, _) = eval(&x);
        let jm: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| f[i].g[j].m));
        let Some(c) = inv3(&jm) else { break };
        let step: [f64; 3] = std::array::from_fn(|i| (0..3).map(|j| c[i][j] * f[j].v.m).sum());
        for i in 0..3 {
            xh[i] -= step[i];
        }
    }
    // the Krawczyk test on X = ξ̂ ± δ, δ from the residual
    let xp: [B64; 3] = std::array::from_fn(|i| B64::exact(xh[i], 53));
    let (fhat, _) = residual(&qb, &xp, &p64, &ab, &sin, &cos);
    let jm = {
        let (f, _) = eval(&xp);
        std::array::from_fn(|i| std::array::from_fn(|j| f[i].g[j].m))
    };
    let c = inv3(&jm).ok_or_else(|| ProofError::NotContracting("the Jacobian of the equilibrium equations is singular".into()))?;
    let cb: [[B64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| B64::exact(c[i][j], 53)));
    let defect = (0..3).map(|i| (0..3).fold(B64::exact(0.0, 53), |s, j| s.add(&cb[i][j].mul(&fhat[j]))).mag()).fold(0.0, f64::max);
    // boxes of 10³ … 10⁸ times the Newton defect first (the largest
    // uniqueness box wins), then down to twice it: a box must exceed the
    // defect to contain K(X) and stay below the contraction radius
    // ~1/(‖C‖‖D²F‖), which near a fold at small a (‖C‖ ~ 1/(a√δ)) leaves a
    // window of a decade or two
    let base = defect.max(1e-15);
    let radii = [1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 3e2, 1e2, 3e1, 1e1, 4.0, 2.0].map(|f| (f * base).max(1e-12));
    for &delta in &radii {
        let xbox: [B64; 3] = std::array::from_fn(|i| B64::new(xh[i], delta));
        let (f, _) = eval(&xbox);
        let k: [B64; 3] = std::array::from_fn(|i| {
            let cf = (0..3).fold(B64::exact(0.0, 53), |s, j| s.add(&cb[i][j].mul(&fhat[j])));
            let mut acc = xp[i].sub(&cf);
            for j in 0..3 {
                // (I − C DF)ᵢⱼ
                let cdf = (0..3).fold(B64::exact(0.0, 53), |s, l| s.add(&cb[i][l].mul(&f[l].g[j])));
                let mij = B64::exact(if i == j { 1.0 } else { 0.0 }, 53).sub(&cdf);
                acc = acc.add(&mij.mul(&B64::new(0.0, delta)));
            }
            acc
        });
        if (0..3).all(|i| k[i].interior_of(&xbox[i])) {
            return Ok(stability(model, a, psi, &qb, &k, delta, &p64, &ab, &sin, &cos));
        }
    }
    Err(ProofError::NotContracting(format!(
        "the Krawczyk operator of the equilibrium equations did not contract on any box of radius {:.1e} … {:.1e}",
        radii[11], radii[5]
    )))
}

#[allow(clippy::too_many_arguments)]
fn stability(
    _model: &ValidatedModel,
    a: &str,
    psi: &str,
    qb: &[[f64; 3]; 3],
    k: &[B64; 3],
    delta: f64,
    p: &[[B64; 3]; 3],
    ab: &B64,
    sin: &B64,
    cos: &B64,
) -> EquilibriumCertificate {
    let (_, q) = residual(qb, k, p, ab, sin, cos);
    let z = B64::exact(0.0, 53);
    // J = −a[e₃×] + Qᵀ P Q [b×]
    let qt: [[B64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| q[j][i].clone()));
    let qpq = mm(&qt, &mm(p, &q));
    let bx = [[z.clone(), cos.neg(), z.clone()], [cos.clone(), z.clone(), sin.neg()], [z.clone(), sin.clone(), z.clone()]];
    let t = mm(&qpq, &bx);
    let e3x = [[z.clone(), B64::exact(-1.0, 53), z.clone()], [B64::exact(1.0, 53), z.clone(), z.clone()], [z.clone(), z.clone(), z.clone()]];
    let j: [[B64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|l| t[i][l].sub(&ab.mul(&e3x[i][l]))));
    let tr = j[0][0].add(&j[1][1]).add(&j[2][2]);
    let minor = |r: usize, s: usize| j[r][r].mul(&j[s][s]).sub(&j[r][s].mul(&j[s][r]));
    let c1 = minor(0, 1).add(&minor(0, 2)).add(&minor(1, 2));
    let det = j[0][0]
        .mul(&j[1][1].mul(&j[2][2]).sub(&j[1][2].mul(&j[2][1])))
        .sub(&j[0][1].mul(&j[1][0].mul(&j[2][2]).sub(&j[1][2].mul(&j[2][0]))))
        .add(&j[0][2].mul(&j[1][0].mul(&j[2][1]).sub(&j[1][1].mul(&j[2][0]))));
    let c2 = tr.neg();
    let c0 = det.neg();
    let h = c2.mul(&c1).sub(&c0);
    let lo = |b: &B64| if b.is_finite() { (b.m - b.r).next_down() } else { f64::NEG_INFINITY };
    let stable = if c2.is_positive() && c0.is_positive() && h.is_positive() {
        Some(true)
    } else if det.is_positive() {
        Some(false)
    } else {
        None
    };
    EquilibriumCertificate {
        a: a.trim().into(),
        psi: psi.trim().into(),
        q: std::array::from_fn(|i| std::array::from_fn(|l| q[i][l].m)),
        radius: k.iter().map(|x| x.r).fold(0.0, f64::max),
        uniqueness_radius: delta,
        hurwitz_lo: [lo(&c2), lo(&h), lo(&c0)],
        stable,
    }
}

/// A proof that (sysQ) has no relative equilibrium at (a, ψ).
#[derive(Clone, Debug, serde::Serialize)]
pub struct NoEquilibrium {
    /// Mason number (decimal as given).
    pub a: String,
    /// Cone angle (decimal as given).
    pub psi: String,
    /// Cells of the six faces of the cube examined.
    pub cells: usize,
    /// Half-width of the smallest cell.
    pub smallest_cell: f64,
}

/// Largest number of cells the exclusion examines.
const MAX_EXCLUSION_CELLS: usize = 4_000_000;

/// Proves that no relative equilibrium exists at (a, ψ).
///
/// An equilibrium Q gives e = Q e₃ and B = Q b, unit vectors with
/// e·B = cos ψ and a e = P B; so |PB|² = a² and B·PB = a cos ψ. With
/// B = v/|v| for v on the faces of the cube \[−1, 1\]³ (which cover every
/// direction), the homogeneous forms G₁(v) = |Pv|² − a²|v|² and
/// G₂(v) = v·Pv − a cos ψ |v|² would both vanish. Each face is bisected
/// until, on every cell, the ball enclosure of G₁ or of G₂ excludes 0: then
/// no B ∈ S² solves both equations, and there is no equilibrium. Fails when
/// a cell below 10⁻¹⁰ cannot be excluded (an equilibrium, or a near
/// tangency) or the cell budget is spent.
pub fn certify_no_equilibrium(model: &ValidatedModel, a: &str, psi: &str) -> Result<NoEquilibrium, ProofError> {
    let p = model.p_at::<f64>(53);
    let ab = B64::parse_decimal(a, 53).ok_or_else(|| ProofError::Input(format!("a = {a:?} is not a decimal number")))?;
    let pm = super::interval::BMp::parse_decimal(psi, model.prec).ok_or_else(|| ProofError::Input(format!("ψ = {psi:?} is not a decimal number")))?;
    let cos = super::model::cos_ball(&pm).to_b64();
    let a2 = ab.sqr();
    let acos = ab.mul(&cos);
    let mut stack: Vec<(usize, [f64; 2], f64)> = (0..6).map(|f| (f, [0.0, 0.0], 1.0)).collect();
    let mut cells = 0usize;
    let mut smallest = 1.0f64;
    while let Some((face, c, h)) = stack.pop() {
        cells += 1;
        if cells > MAX_EXCLUSION_CELLS {
            return Err(ProofError::NotContracting(format!("the exclusion of equilibria spent its {MAX_EXCLUSION_CELLS} cells")));
        }
        smallest = smallest.min(h);
        let k = face / 2;
        let mut v: [B64; 3] = std::array::from_fn(|_| B64::exact(0.0, 53));
        v[k] = B64::exact(if face % 2 == 0 { 1.0 } else { -1.0 }, 53);
        v[(k + 1) % 3] = B64::new(c[0], h);
        v[(k + 2) % 3] = B64::new(c[1], h);
        let pv: [B64; 3] = std::array::from_fn(|i| p[i][0].mul(&v[0]).add(&p[i][1].mul(&v[1])).add(&p[i][2].mul(&v[2])));
        let vv = v[0].sqr().add(&v[1].sqr()).add(&v[2].sqr());
        let g1 = pv[0].sqr().add(&pv[1].sqr()).add(&pv[2].sqr()).sub(&a2.mul(&vv));
        let g2 = v[0].mul(&pv[0]).add(&v[1].mul(&pv[1])).add(&v[2].mul(&pv[2])).sub(&acos.mul(&vv));
        let excluded = |g: &B64| g.is_positive() || g.is_negative();
        if excluded(&g1) || excluded(&g2) {
            continue;
        }
        if h < 1e-10 {
            return Err(ProofError::NotContracting(format!(
                "an equilibrium cannot be excluded near the direction of v = ({:.6}, {:.6}, {:.6})",
                v[0].m, v[1].m, v[2].m
            )));
        }
        let q = 0.5 * h;
        for (dx, dy) in [(-q, -q), (-q, q), (q, -q), (q, q)] {
            stack.push((face, [c[0] + dx, c[1] + dy], q));
        }
    }
    Ok(NoEquilibrium { a: a.trim().into(), psi: psi.trim().into(), cells, smallest_cell: smallest })
}
