//! The validated model: enclosures of P = M₂₂\[m×\], of cos ι and ι, and of
//! the period formula (periodlowa), computed in ball arithmetic from the
//! decimals of the swimmer file as they are written.
//!
//! Each step holds for every real matrix and vector inside the enclosures
//! of the step before, so the enclosure of P holds the P of the decimals
//! exactly as typed:
//!
//! 1. *decimals*: each entry of the matrix and of the moment is its decimal
//!    text (not its `f64` value), enclosed at the working precision
//!    ([`Ball::parse_decimal`]);
//! 2. *inverse* (a drag matrix D only): R ≈ mid(D)⁻¹ by MPFR Gauss–Jordan
//!    (not rigorous, any R will do), E = I − R D in balls, β = ‖E‖∞ < 1
//!    required; then D⁻¹ = R + E D⁻¹ gives, with Z = D⁻¹ − R,
//!    ‖Z‖∞ ≤ ‖E R‖∞ / (1 − β) (Neumann), and
//!    D⁻¹ ∈ R + E R ± (Σₖ|Eᵢₖ|) ‖Z‖∞ entrywise ([`verified_inverse`]);
//! 3. *symmetrisation*: M = ½(X + Xᵀ), X = D⁻¹ or the given mobility;
//!    M₂₂ is its rotational block (the whole matrix for a 3×3 file);
//! 4. *normalisation*: m / ‖m‖, with √ rounded outward at both ends;
//! 5. *P* = M₂₂\[m×\] by ball products;
//! 6. *ι*: η₀ = M₂₂⁻¹m/‖M₂₂⁻¹m‖ (verified inverse of the 3×3 ball matrix),
//!    cos ι = m·η₀ = (m·y)/‖y‖ with y = M₂₂⁻¹m, intersected with \[−1, 1\]
//!    (Cauchy–Schwarz), and ι = acos(cos ι) with outward rounding;
//! 7. *formula*: (periodlowa) T = 2π cos ι / (a √(cos(ι+ψ) cos(ι−ψ))) as
//!    printed, from balls of a, ψ, π, cos ι, ι; refused when the product
//!    under the root is not proved positive (ψ within the enclosure of the
//!    band edge π/2 ± ι or inside the band).
//!
//! A matrix that cannot be validated (β ≥ 1, a pivot that vanishes, a norm
//! that may vanish) is refused with [`ProofError::Unvalidated`]; nothing is
//! then proved on it.

use rug::Float;
use rug::float::{Constant, Round};

use super::ProofError;
use super::interval::{BMp, Ball, add_up, down, float_err, mul_up, up};
use crate::linalg::DenseMat;
use crate::real::Mpfr;
use crate::swimmer::{Decimal, MatrixKind, Swimmer};

/// The model of a swimmer, enclosed from its file's decimals.
#[derive(Clone, Debug)]
pub struct ValidatedModel {
    /// Precision of the centres.
    pub prec: u32,
    /// Which matrix the file gives.
    pub kind: MatrixKind,
    /// The matrix's decimals, enclosed.
    pub input: Vec<Vec<BMp>>,
    /// β = ‖I − R D‖∞ of the verified inverse of a drag matrix.
    pub inverse_residual: Option<f64>,
    /// M₂₂ (symmetrised).
    pub m22: [[BMp; 3]; 3],
    /// The unit moment β₀ = m/‖m‖.
    pub moment: [BMp; 3],
    /// P = M₂₂\[m×\].
    pub p: [[BMp; 3]; 3],
    /// β of the verified inverse of M₂₂.
    pub m22_inverse_residual: f64,
    /// cos ι = β₀·η₀.
    pub cos_iota: BMp,
    /// ι ∈ \[0, π/2).
    pub iota: BMp,
}

fn unvalidated(what: impl Into<String>) -> ProofError {
    ProofError::Unvalidated(what.into())
}

/// A decimal of the file enclosed at `prec` bits: its text, which must be
/// the number the file's `f64` value was read from.
pub fn enclose_decimal(d: &Decimal, what: &str, prec: u32) -> Result<BMp, ProofError> {
    let agrees = Decimal::parse(&d.text).is_some_and(|t| t.value.to_bits() == d.value.to_bits());
    if !agrees {
        return Err(unvalidated(format!("{what}: the text {:?} is not a decimal whose value is {:e}", d.text, d.value)));
    }
    let b = BMp::parse_decimal(&d.text, prec).ok_or_else(|| unvalidated(format!("{what}: {:?} is not a finite decimal", d.text)))?;
    if !b.is_finite() {
        return Err(unvalidated(format!("{what}: {:?} could not be enclosed", d.text)));
    }
    Ok(b)
}

/// The exact MPFR number `x` as a point ball.
fn point(x: &Float) -> BMp {
    Ball { m: x.clone(), r: 0.0 }
}

/// The exact double `x` at `prec` bits.
fn cst(x: f64, prec: u32) -> BMp {
    BMp::exact(x, prec)
}

/// Σᵢ aᵢ bᵢ in balls.
fn dot(a: &[BMp], b: &[BMp], prec: u32) -> BMp {
    a.iter().zip(b).fold(cst(0.0, prec), |s, (x, y)| s.add(&x.mul(y)))
}

/// A product of square ball matrices.
fn mat_mul(a: &[Vec<BMp>], b: &[Vec<BMp>], prec: u32) -> Vec<Vec<BMp>> {
    let n = a.len();
    (0..n).map(|i| (0..n).map(|j| (0..n).fold(cst(0.0, prec), |s, k| s.add(&a[i][k].mul(&b[k][j])))).collect()).collect()
}

/// An upper bound of ‖A‖∞ (the largest row sum of |Aᵢⱼ|) and the row sums.
fn inf_norm(a: &[Vec<BMp>]) -> (f64, Vec<f64>) {
    let rows: Vec<f64> = a.iter().map(|r| r.iter().fold(0.0, |s, x| add_up(s, x.mag()))).collect();
    (rows.iter().copied().fold(0.0, f64::max), rows)
}

/// An enclosure of the inverse of every matrix in the ball matrix `a`, and
/// β = ‖I − R A‖∞ (see the module documentation, step 2).
pub fn verified_inverse(a: &[Vec<BMp>], prec: u32, what: &str) -> Result<(Vec<Vec<BMp>>, f64), ProofError> {
    let n = a.len();
    if n == 0 || a.iter().any(|r| r.len() != n) || a.iter().flatten().any(|x| !x.is_finite()) {
        return Err(unvalidated(format!("{what}: not a finite square matrix")));
    }
    let mid = DenseMat::<Mpfr> { n, a: a.iter().flatten().map(|x| Mpfr(Float::with_val(prec, &x.m))).collect() };
    let r_approx = mid.inverse().ok_or_else(|| unvalidated(format!("{what}: singular at {prec} bits (a pivot vanished)")))?;
    let r: Vec<Vec<BMp>> = (0..n).map(|i| (0..n).map(|j| point(&r_approx.a[i * n + j].0)).collect()).collect();
    if r.iter().flatten().any(|x| !x.is_finite()) {
        return Err(unvalidated(format!("{what}: its approximate inverse is not finite")));
    }
    let ra = mat_mul(&r, a, prec);
    let e: Vec<Vec<BMp>> = (0..n)
        .map(|i| (0..n).map(|j| cst(if i == j { 1.0 } else { 0.0 }, prec).sub(&ra[i][j])).collect())
        .collect();
    let (beta, rows) = inf_norm(&e);
    if !(beta < 1.0) {
        return Err(unvalidated(format!(
            "{what}: ‖I − R·X‖∞ ≤ {beta:.3e} is not below 1 at {prec} bits, so the inverse cannot be enclosed (the matrix is singular or too ill-conditioned for this precision)"
        )));
    }
    let er = mat_mul(&e, &r, prec);
    let (ner, _) = inf_norm(&er);
    let den = down(1.0 - beta);
    let z = if ner == 0.0 { 0.0 } else { up(ner / den) };
    let x = (0..n).map(|i| (0..n).map(|j| r[i][j].add(&er[i][j]).inflate(mul_up(rows[i], z))).collect()).collect();
    Ok((x, beta))
}

/// ½(X + Xᵀ).
fn symmetrise(x: &[Vec<BMp>], prec: u32) -> Vec<Vec<BMp>> {
    let n = x.len();
    let half = cst(0.5, prec);
    (0..n).map(|i| (0..n).map(|j| x[i][j].add(&x[j][i]).mul(&half)).collect()).collect()
}

/// √x with both ends rounded outward; an error unless x > 0.
pub fn sqrt_ball(x: &BMp, what: &str) -> Result<BMp, ProofError> {
    if !x.is_positive() {
        return Err(unvalidated(format!("{what}: the square root of a number not proved positive")));
    }
    let prec = x.prec();
    let (lo, hi) = (x.lo(), x.hi());
    let lo = Float::with_val_round(prec, lo.sqrt_ref(), Round::Down).0;
    let hi = Float::with_val_round(prec, hi.sqrt_ref(), Round::Up).0;
    if !(lo.is_finite() && hi.is_finite()) {
        return Err(unvalidated(format!("{what}: the square root is not finite")));
    }
    Ok(BMp::from_bounds(&lo, &hi))
}

/// acos x for x ⊂ \[−1, 1\] (acos is decreasing: its ends are acos(hi)
/// rounded down and acos(lo) rounded up).
pub fn acos_ball(x: &BMp) -> Option<BMp> {
    let prec = x.prec();
    let one = Float::with_val(prec, 1);
    let m_one = Float::with_val(prec, -1);
    let (lo, hi) = (x.lo(), x.hi());
    if !(lo >= m_one && hi <= one) {
        return None;
    }
    let a_lo = Float::with_val_round(prec, hi.acos_ref(), Round::Down).0;
    let a_hi = Float::with_val_round(prec, lo.acos_ref(), Round::Up).0;
    Some(BMp::from_bounds(&a_lo, &a_hi))
}

/// cos x: the centre correctly rounded, the radius grown by r (|cos′| ≤ 1).
pub fn cos_ball(x: &BMp) -> BMp {
    let (c, o) = Float::with_val_round(x.prec(), x.m.cos_ref(), Round::Nearest);
    let e = float_err(&c, o);
    Ball::new(c, add_up(e, x.r))
}

/// sin x: the centre correctly rounded, the radius grown by r (|sin′| ≤ 1).
pub fn sin_ball(x: &BMp) -> BMp {
    let (c, o) = Float::with_val_round(x.prec(), x.m.sin_ref(), Round::Nearest);
    let e = float_err(&c, o);
    Ball::new(c, add_up(e, x.r))
}

/// π at `prec` bits.
pub fn pi_ball(prec: u32) -> BMp {
    let (p, o) = Float::with_val_round(prec, Constant::Pi, Round::Nearest);
    let e = float_err(&p, o);
    Ball::new(p, e)
}

/// The 3×3 block of `m` at (`off`, `off`).
fn block3(m: &[Vec<BMp>], off: usize) -> [[BMp; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[off + i][off + j].clone()))
}

impl ValidatedModel {
    /// The model of `sw` enclosed at `prec` bits from its decimals.
    pub fn new(sw: &Swimmer, prec: u32) -> Result<Self, ProofError> {
        let prec = prec.max(53);
        super::interval::check_precision(prec).map_err(|e| ProofError::Precision(e.to_string()))?;
        let what = sw.kind.table();
        let input: Vec<Vec<BMp>> = sw
            .matrix
            .iter()
            .enumerate()
            .map(|(i, row)| {
                row.iter()
                    .enumerate()
                    .map(|(j, d)| enclose_decimal(d, &format!("[{what}] matrix entry ({}, {})", i + 1, j + 1), prec))
                    .collect::<Result<Vec<_>, _>>()
            })
            .collect::<Result<_, _>>()?;
        let n = sw.kind.size();
        if input.len() != n || input.iter().any(|r| r.len() != n) {
            return Err(unvalidated(format!("[{what}] matrix: not {n}×{n}")));
        }
        let (m22, inverse_residual) = match sw.kind {
            MatrixKind::Drag => {
                let (x, beta) = verified_inverse(&input, prec, "the drag matrix D")?;
                (block3(&symmetrise(&x, prec), 3), Some(beta))
            }
            MatrixKind::Mobility => (block3(&symmetrise(&input, prec), 3), None),
            MatrixKind::RotationalMobility => (block3(&symmetrise(&input, prec), 0), None),
        };
        let m_raw: Vec<BMp> = sw
            .moment_input
            .iter()
            .enumerate()
            .map(|(i, d)| enclose_decimal(d, &format!("[moment] m component {}", i + 1), prec))
            .collect::<Result<_, _>>()?;
        let norm = sqrt_ball(&dot(&m_raw, &m_raw, prec), "‖m‖")?;
        let moment: [BMp; 3] = std::array::from_fn(|i| m_raw[i].div(&norm));
        if moment.iter().any(|x| !x.is_finite()) {
            return Err(unvalidated("the unit moment m/‖m‖ is not finite"));
        }
        // [m×] = [[0, −m₃, m₂], [m₃, 0, −m₁], [−m₂, m₁, 0]]
        let z = cst(0.0, prec);
        let [m1, m2, m3] = moment.clone();
        let cross = [[z.clone(), m3.neg(), m2.clone()], [m3, z.clone(), m1.neg()], [m2.neg(), m1, z]];
        let p: [[BMp; 3]; 3] =
            std::array::from_fn(|i| std::array::from_fn(|j| (0..3).fold(cst(0.0, prec), |s, k| s.add(&m22[i][k].mul(&cross[k][j])))));
        if p.iter().flatten().any(|x| !x.is_finite()) {
            return Err(unvalidated("P = M₂₂[m×] is not finite"));
        }
        // cos ι = m·y/‖y‖, y = M₂₂⁻¹ m
        let m22v: Vec<Vec<BMp>> = m22.iter().map(|r| r.to_vec()).collect();
        let (inv, beta22) = verified_inverse(&m22v, prec, "the rotational block M₂₂")?;
        let y: Vec<BMp> = (0..3).map(|i| dot(&inv[i], &moment, prec)).collect();
        let ny = sqrt_ball(&dot(&y, &y, prec), "‖M₂₂⁻¹m‖")?;
        let c = dot(&moment, &y, prec).div(&ny);
        let unit = BMp::from_bounds(&Float::with_val(prec, -1), &Float::with_val(prec, 1));
        let cos_iota = c.intersect(&unit).ok_or_else(|| unvalidated("cos ι is not enclosed in [−1, 1]"))?;
        if !cos_iota.is_positive() {
            return Err(unvalidated("cos ι is not proved positive (M₂₂ is not proved positive definite)"));
        }
        let iota = acos_ball(&cos_iota).ok_or_else(|| unvalidated("ι = acos(cos ι) could not be enclosed"))?;
        Ok(ValidatedModel { prec, kind: sw.kind, input, inverse_residual, m22, moment, p, m22_inverse_residual: beta22, cos_iota, iota })
    }

    /// P as balls with centres of type `M` at `prec` bits (outward).
    pub fn p_at<M: super::interval::Mid>(&self, prec: u32) -> [[Ball<M>; 3]; 3] {
        std::array::from_fn(|i| std::array::from_fn(|j| Ball::<M>::from_float(&self.p[i][j].m, prec).inflate(self.p[i][j].r)))
    }

    /// (periodlowa) at (a, ψ) given as decimals, enclosed, with the lower
    /// bound of cos(ι+ψ) cos(ι−ψ) (its distance from the band edge, where the
    /// formula is singular). Refused when that product is not proved
    /// positive.
    pub fn period_formula(&self, a: &str, psi: &str) -> Result<FormulaEnclosure, ProofError> {
        let prec = self.prec;
        let ab = BMp::parse_decimal(a, prec).ok_or_else(|| ProofError::Input(format!("a = {a:?} is not a decimal number")))?;
        let pb = BMp::parse_decimal(psi, prec).ok_or_else(|| ProofError::Input(format!("ψ = {psi:?} is not a decimal number")))?;
        if !ab.is_positive() {
            return Err(ProofError::Input(format!("a = {a} must be positive")));
        }
        let prod = cos_ball(&self.iota.add(&pb)).mul(&cos_ball(&self.iota.sub(&pb)));
        if !prod.is_positive() {
            return Err(ProofError::FormulaSingular(format!(
                "cos(ι+ψ)·cos(ι−ψ) ∈ [{:.3e}, {:.3e}] at ψ = {psi} with ι ∈ [{:.17}, {:.17}] is not proved positive: ψ is inside the band π/2 ± ι or within the enclosure of its edge, where (periodlowa) is singular",
                prod.lo().to_f64_round(Round::Down),
                prod.hi().to_f64_round(Round::Up),
                self.iota.lo().to_f64_round(Round::Down),
                self.iota.hi().to_f64_round(Round::Up),
            )));
        }
        let two_pi = pi_ball(prec).mul(&cst(2.0, prec));
        let t = two_pi.mul(&self.cos_iota).div(&ab.mul(&sqrt_ball(&prod, "cos(ι+ψ)·cos(ι−ψ)")?));
        if !t.is_finite() {
            return Err(ProofError::FormulaSingular("(periodlowa) is not finite".into()));
        }
        Ok(FormulaEnclosure { period: t, product_lo: prod.mig() })
    }
}

/// (periodlowa) enclosed.
#[derive(Clone, Debug)]
pub struct FormulaEnclosure {
    /// T_formula.
    pub period: BMp,
    /// A lower bound of cos(ι+ψ) cos(ι−ψ) > 0: T_formula's sensitivity to ψ
    /// and ι grows like its inverse near the band edge.
    pub product_lo: f64,
}

impl FormulaEnclosure {
    /// Relative width of the enclosure.
    pub fn relative_width(&self) -> f64 {
        let m = self.period.m.to_f64().abs();
        if m > 0.0 { up(self.period.width() / m) } else { f64::INFINITY }
    }
}

/// Whether the MPFR number `x` lies in the ball `b`.
pub fn ball_holds(b: &BMp, x: &Float) -> bool {
    let (d, o) = Float::with_val_round(b.prec().max(x.prec()) + 8, x - &b.m, Round::Nearest);
    let e = float_err(&d, o);
    let dm = if d.is_sign_negative() { -d.to_f64_round(Round::Down) } else { d.to_f64_round(Round::Up) };
    add_up(dm, e) <= b.r
}
