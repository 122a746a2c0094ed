//! Claims of section 2 (the model and its forms) and appendix B (the
//! example swimmer).

use super::regime::OutOfRegime;
use super::regime::Regime;
use super::table::{Design, Param, Row};
use super::{AsymptoticParam, Claim, ClaimInfo, ClaimKind, ErrorNorm, Measure, Point, Comparison};
use crate::dynamics::{EbForm, Form, LabForm, QForm, QuatForm, time_reversal_partner};
use crate::error::ClaimError;
use crate::integrate::dop853::{Dop853, Dop853Options};
use crate::integrate::{OdeSystem, Stepper, integrate_to};
use crate::paper::model::iota_zeta_components;
use crate::linalg::{Mat3, Vec3};
use crate::real::Real;
use crate::sim::{Rung, Rungs, Sim, SimReal};
use crate::swimmer::{MatrixKind, Swimmer};

/// All claims of this module.
pub fn claims() -> Vec<Box<dyn Claim>> {
    vec![
        Row::identity(&SYMM_INFO, SymmetrisedMobility).boxed(),
        Row::identity(&SVD_INFO, SvdFrames).boxed(),
        Row::identity(&IZ_INFO, IotaZeta).boxed(),
        PaperHelix.row(),
        forms_row(&EQ_INFO, FormsEquivalence),
        Row::identity(&QC_INFO, QuaternionCorrection).boxed(),
        Row::identity(&TR_INFO, TimeReversal).boxed(),
    ]
}

/// `swimmer/symmetrised-mobility` (app-swimmer).
///
/// M = ½D⁻¹ + ½D⁻ᵀ; M₂₂ symmetric positive definite. Checked at 256 bits:
/// the residual ‖D·D⁻¹ − I‖ of the working-precision inverse, the symmetry
/// of M, and the smallest eigenvalue of M₂₂ (as the indicator
/// 1 − \[λ_min > 0\], predicted 0). Bad drag matrices are rejected with typed
/// errors (unit tests of [`crate::swimmer`]).
pub struct SymmetrisedMobility;

static SYMM_INFO: ClaimInfo = ClaimInfo {
    id: "swimmer/symmetrised-mobility",
    label: "app-swimmer",
    section: "appendix B",
    statement: "M = ½D⁻¹ + ½D⁻ᵀ; M₂₂ is symmetric positive definite",
    kind: ClaimKind::Identity,
    corrects: None,
};

impl Measure for SymmetrisedMobility {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, _pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let d = &sim.d;
        let zero = d.sigma1.zero_like();
        let mut residuals = Vec::new();
        if let (MatrixKind::Drag, Some(dm), Some(mob)) = (d.kind, &d.input, &d.mobility) {
            // 2M = D⁻¹ + D⁻ᵀ  ⇔  D M Dᵀ = (D + Dᵀ)/2: checks the inverse
            // computed at the working precision
            let n = dm.n;
            let two = zero.like(2.0);
            let mut worst = zero.clone();
            for i in 0..n {
                for j in 0..n {
                    let mut lhs = zero.clone();
                    for k in 0..n {
                        for l in 0..n {
                            let t = dm.get(i, k).clone() * mob.get(k, l);
                            lhs.add_mul(&t, dm.get(j, l));
                        }
                    }
                    let rhs = (dm.get(i, j).clone() + dm.get(j, i)) / &two;
                    worst = worst.max_of((lhs - &rhs).abs());
                }
            }
            residuals.push(worst);
        }
        if let Some(mob) = &d.mobility {
            let mut asym = zero.clone();
            for i in 0..mob.n {
                for j in 0..mob.n {
                    asym = asym.max_of((mob.get(i, j).clone() - mob.get(j, i)).abs());
                }
            }
            residuals.push(asym);
        }
        let m = &d.m22;
        residuals.push(m.sub(&m.transpose()).max_abs());
        // Sylvester's criterion on M₂₂
        let mut m2 = zero.clone();
        m2.set_mul_sub_mul(&m.0[0][0], &m.0[1][1], &m.0[0][1], &m.0[1][0]);
        let pd = m.0[0][0] > zero && m2 > zero && m.det() > zero;
        residuals.push(if pd { zero.clone() } else { zero.like(1.0) });
        let n = residuals.len();
        Ok(Comparison::vector(vec![zero; n], residuals).with_note(
            "residuals: D M Dᵀ − (D + Dᵀ)/2 (drag input), asymmetry of M and of M₂₂, 1 − [M₂₂ positive definite]",
        ))
    }
}


/// `swimmer/svd-frames` (sec-Pmat, singvecttheory).
///
/// P = M₂₂\[m×\]; σ₀ = 0, β₀ = m, η₀ = M₂₂⁻¹m/‖M₂₂⁻¹m‖, Pβᵢ = σᵢηᵢ,
/// Pᵀηᵢ = σᵢβᵢ, both bases orthonormal and right-handed, β₀·η₀ > 0.
/// ηᵢ = Pβᵢ/σᵢ (i = 1, 2) by construction, so the residuals that can fail
/// are checked: Pβ₀, Pᵀηᵢ − σᵢβᵢ (i = 0, 1, 2), the orthonormality and the
/// determinants of both frames, and the sign of β₀·η₀.
pub struct SvdFrames;

static SVD_INFO: ClaimInfo = ClaimInfo {
    id: "swimmer/svd-frames",
    label: "sec-Pmat, singvecttheory",
    section: "2.2",
    statement: "Pβᵢ = σᵢηᵢ, Pᵀηᵢ = σᵢβᵢ with β₀ = m, η₀ = M₂₂⁻¹m/‖M₂₂⁻¹m‖; both bases orthonormal, right-handed; β₀·η₀ > 0",
    kind: ClaimKind::Identity,
    corrects: None,
};

/// The residuals of `swimmer/svd-frames` (also used by the property tests).
pub fn svd_residuals<R: Real>(d: &crate::swimmer::Derived<R>) -> Vec<R> {
    let zero = d.sigma1.zero_like();
    let pt = d.p.transpose();
    let mut r = Vec::new();
    r.push(d.p.mul_vec(&d.beta[0]).max_abs());
    let sig = [zero.clone(), d.sigma1.clone(), d.sigma2.clone()];
    for i in 0..3 {
        r.push(pt.mul_vec(&d.eta[i]).sub(&d.beta[i].scale(&sig[i])).max_abs());
    }
    let b = d.beta_matrix();
    let h = Mat3::from_cols(&d.eta[0], &d.eta[1], &d.eta[2]);
    r.push(b.orthogonality_defect());
    r.push(h.orthogonality_defect());
    r.push((b.det() - &zero.like(1.0)).abs());
    r.push((h.det() - &zero.like(1.0)).abs());
    r.push(if d.beta[0].dot(&d.eta[0]) > zero { zero.clone() } else { zero.like(1.0) });
    r
}

impl Measure for SvdFrames {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, _pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let r = svd_residuals(&sim.d);
        let zero = sim.d.sigma1.zero_like();
        Ok(Comparison::vector(vec![zero; r.len()], r))
    }
}


/// `swimmer/iota-zeta` (sec-Pmat): η₀ = cos ι β₀ + sin ι (sin ζ β₁ − cos ζ β₂)
/// with ι ∈ \[0, π/2), ζ ∈ \[0, 2π). Predicted: the components of the right
/// side in the β frame, (cos ι, sin ι sin ζ, −sin ι cos ζ), from the
/// swimmer's ι and ζ. Measured: the components (η₀·β₀, η₀·β₁, η₀·β₂) of
/// η₀ = M₂₂⁻¹m/‖M₂₂⁻¹m‖ solved afresh from the swimmer's M₂₂ and m by
/// Cramer's rule (not the η₀ that ι and ζ were computed from), and the ranges
/// as 0/1 indicators (predicted 0).
pub struct IotaZeta;

static IZ_INFO: ClaimInfo = ClaimInfo {
    id: "swimmer/iota-zeta",
    label: "sec-Pmat",
    section: "2.2",
    statement: "η₀ = cos ι β₀ + sin ι (sin ζ β₁ − cos ζ β₂) with ι ∈ [0, π/2), ζ ∈ [0, 2π)",
    kind: ClaimKind::Identity,
    corrects: None,
};

/// η₀ = M₂₂⁻¹m/‖M₂₂⁻¹m‖ by Cramer's rule on the swimmer's matrix and moment.
fn eta0_by_cramer<R: Real>(d: &crate::swimmer::Derived<R>) -> Vec3<R> {
    let m = &d.m22;
    let cols = [m.col(0), m.col(1), m.col(2)];
    let det = cols[0].dot(&cols[1].cross(&cols[2]));
    let mut x = Vec::with_capacity(3);
    for k in 0..3 {
        let mut c = cols.clone();
        c[k] = d.moment.clone();
        x.push(c[0].dot(&c[1].cross(&c[2])) / &det);
    }
    let v = Vec3::new(x[0].clone(), x[1].clone(), x[2].clone());
    v.normalize()
}

/// Prediction and measurement of `swimmer/iota-zeta`.
pub fn iota_zeta_residuals<R: Real>(d: &crate::swimmer::Derived<R>) -> (Vec<R>, Vec<R>) {
    let eta = eta0_by_cramer(d);
    let zero = d.iota.zero_like();
    let pi = R::pi(zero.prec());
    let half_pi = pi.clone() / &zero.like(2.0);
    let two_pi = pi * &zero.like(2.0);
    let in_iota = d.iota >= zero && d.iota < half_pi;
    let in_zeta = d.zeta >= zero && d.zeta < two_pi;
    let mut pred: Vec<R> = iota_zeta_components(d).to_vec();
    let mut meas: Vec<R> = (0..3).map(|k| eta.dot(&d.beta[k])).collect();
    pred.extend([zero.clone(), zero.clone()]);
    meas.push(if in_iota { zero.clone() } else { zero.like(1.0) });
    meas.push(if in_zeta { zero.clone() } else { zero.like(1.0) });
    (pred, meas)
}

impl Measure for IotaZeta {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, _pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let (pred, meas) = iota_zeta_residuals(&sim.d);
        Ok(Comparison::vector(pred, meas))
    }
}


/// `swimmer/paper-helix` (app-swimmer): for the example helix the minimal
/// singular value is σ₂ = 0.0497 — to the 4 digits printed, so
/// |σ₂ − 0.0497| ≤ 5·10⁻⁵. Applies to the paper helix only.
pub struct PaperHelix;

static PH_INFO: ClaimInfo = ClaimInfo {
    id: "swimmer/paper-helix",
    label: "app-swimmer",
    section: "6.3, appendix B",
    statement: "for the example helix the minimal singular value is σ₂ = 0.0497 (to 4 digits: |σ₂ − 0.0497| ≤ 5·10⁻⁵)",
    kind: ClaimKind::Bound,
    corrects: None,
};

impl Measure for PaperHelix {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, _pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let s2 = sim.d.sigma2.clone();
        let dev = (s2.clone() - &sim.num(0.0497)).abs();
        Ok(Comparison::scalar(sim.num(5e-5), dev).with_note(format!("σ₂ = {}", s2.to_decimal(12))))
    }
}

/// The paper's helix only.
fn paper_helix_only(sw: &Swimmer, _pt: &Point) -> Result<(), OutOfRegime> {
    if sw.name == "paper-helix" { Ok(()) } else { Err(OutOfRegime::NotPaperHelix { what: "the printed σ₂ is that of the paper's helix" }) }
}

impl PaperHelix {
    /// The claim's row: once, at 256 bits, on the paper's helix.
    pub fn row(self) -> Box<dyn Claim> {
        let rungs = Rungs::new(Rung::Mpfr256, Rung::Mpfr256);
        Row::new(&PH_INFO, Regime::Custom(paper_helix_only), Param::None, Design::ONCE, rungs, self).boxed()
    }
}

// ---------------------------------------------------------------------------
// The forms. Each integrates with DOP853 at tolerance ε (the point's eps) and
// compares with a reference at the engine's accuracy: the disagreement must
// vanish with the tolerance, at order 1 ("agree to the integration
// tolerance"). A form that described another motion would disagree at O(1).

/// (a, ψ) and the horizon of the form checks: a generic point of the
/// parameter plane, an initial rotation far from any symmetry, and T = 40
/// (several field turns and relaxation times).
const FORMS_A: f64 = 0.5;
const FORMS_PSI: f64 = 0.7;
const FORMS_T: f64 = 40.0;
/// Smallest DOP853 tolerance of the form checks (see [`forms_tolerance`]).
const FORMS_MIN_TOL: f64 = 1e-10;

fn forms_q0<R: Real>(prec: u32) -> Mat3<R> {
    Mat3::exp_so3(&Vec3::from_f64([0.3, -0.5, 0.8], prec))
}

fn dop853_to<F: Form<f64>>(form: &F, q0: &Mat3<f64>, t_end: f64, tol: f64) -> Result<(Mat3<f64>, Vec<f64>), ClaimError> {
    let y0 = form.state(&0.0, q0);
    let mut s = Dop853::new(form, 0.0, &y0, Dop853Options::with_tol(tol))?;
    integrate_to(&mut s, &t_end, &Default::default(), |_| std::ops::ControlFlow::Continue(()))?;
    Ok((form.rotation(&t_end, s.y()), s.y().to_vec()))
}

fn forms_points(quick: bool) -> Vec<Point> {
    let n = if quick { 4 } else { 6 };
    (0..n).map(|k| Point::with_eps(FORMS_A, FORMS_PSI, 10f64.powi(-6 - k))).collect()
}

fn max_diff(a: &Mat3<f64>, b: &Mat3<f64>) -> f64 {
    a.sub(b).max_abs()
}

/// The regime of the forms claims: the point's `eps` is the DOP853
/// tolerance, in [[`FORMS_MIN_TOL`], 1) (below 10⁻¹⁰ the rounding error of
/// f64, amplified along the motion, is no longer small against the
/// tolerance).
fn forms_tolerance(_sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
    match pt.eps {
        Some(e) if (FORMS_MIN_TOL..1.0).contains(&e) => Ok(()),
        _ => Err(OutOfRegime::ParameterRange { hint: format!("give the DOP853 tolerance as --eps in [{FORMS_MIN_TOL:e}, 1)") }),
    }
}

/// A forms claim: studied over the DOP853 tolerance ([`forms_points`]),
/// measured with the reference from the Taylor rungs.
fn forms_row<M: Measure + 'static>(info: &'static ClaimInfo, measure: M) -> Box<dyn Claim> {
    let design = Design::study(|_, quick| forms_points(quick));
    Row::new(info, Regime::Custom(forms_tolerance), Param::OwnEps, design, Rungs::new(Rung::TaylorF64, Rung::Mpfr128), measure).boxed()
}

/// `forms/equivalence` (syses, sysQ, syseB, jumptoQ): the lab-frame form, the
/// Q form, the (e₃, B) form and the quaternion form describe one motion.
/// Measured: the largest entry of Q_form(T) − Q_ref(T) over the forms, and
/// the drift of the constraints e₃·B = cos ψ, ‖B‖ = 1, ‖e₃‖ = 1 of (syseB).
pub struct FormsEquivalence;

static EQ_INFO: ClaimInfo = ClaimInfo {
    id: "forms/equivalence",
    label: "syses, sysQ, syseB, jumptoQ",
    section: "2.1",
    statement: "the lab-frame, Q, (e₃, B) and quaternion forms describe one motion and keep their constraints, to the integration tolerance",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::Eps, order: 1.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

impl Measure for FormsEquivalence {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let tol = pt.eps.unwrap_or(1e-8);
        let mref = sim.model(pt.a, pt.psi)?;
        let q_ref = sim.run(&mref, &forms_q0(sim.prec()), &sim.num(0.0), &sim.num(FORMS_T), |_, _| {})?;
        let q_ref = Mat3(q_ref.to_f64());
        let m = crate::dynamics::Model::new(Mat3(sim.d.p.to_f64()), crate::dynamics::Params::new(pt.a, pt.psi)?);
        let q0 = forms_q0::<f64>(53);
        let mut worst: f64 = 0.0;
        let mut names = Vec::new();
        for (name, q) in [
            ("syses", dop853_to(&LabForm(m.clone()), &q0, FORMS_T, tol)?.0),
            ("sysQ", dop853_to(&QForm(m.clone()), &q0, FORMS_T, tol)?.0),
            ("quaternion", dop853_to(&QuatForm { model: m.clone(), corrected: false }, &q0, FORMS_T, tol)?.0),
        ] {
            let d = max_diff(&q, &q_ref);
            names.push(format!("{name} {d:.1e}"));
            worst = worst.max(d);
        }
        let eb = EbForm(m.clone());
        let (q, y) = dop853_to(&eb, &q0, FORMS_T, tol)?;
        let d = max_diff(&q, &q_ref);
        names.push(format!("syseB {d:.1e}"));
        worst = worst.max(d);
        let e3 = Vec3([y[0], y[1], y[2]]);
        let b = Vec3([y[3], y[4], y[5]]);
        let c = (e3.dot(&b) - pt.psi.cos()).abs().max((b.norm() - 1.0).abs()).max((e3.norm() - 1.0).abs());
        names.push(format!("constraints {c:.1e}"));
        worst = worst.max(c);
        let zero = sim.num(0.0);
        Ok(Comparison::scalar(zero.clone(), zero.like(worst)).with_note(names.join(", ")))
    }
}


/// `forms/quaternion-correction` (quaternion form corrected): solutions of
/// the corrected form q̇ = ½Fᵀ(q)u − ½(‖q‖² − 1)q with unit initial
/// conditions keep ‖q‖ = 1 and are solutions of the uncorrected form
/// q̇ = ½Fᵀ(q)u. Both follow from two identities of the vector fields, which
/// are measured at the working precision (256 bits) at fixed quaternions, of
/// norm 1 and of norms 0.7 and 1.3, at the (a, ψ) of `TR_POINTS`:
/// - q·½Fᵀ(q)u = 0 for every q (the uncorrected field is tangent to the
///   spheres ‖q‖ = const), so that n = ‖q‖² obeys ṅ = −(n − 1)n under the
///   corrected one — q·q̇ + ½(n − 1)n = 0, also measured — and n(0) = 1
///   gives n ≡ 1 by uniqueness;
/// - on ‖q‖ = 1 the two fields are equal (the correction vanishes), so the
///   solution through a unit q is the same for both.
///
/// (Integrating both forms with DOP853 and comparing them measures the
/// integrator's tolerance law instead, which is not linear in the tolerance
/// on fast-relaxing bodies.)
pub struct QuaternionCorrection;

static QC_INFO: ClaimInfo = ClaimInfo {
    id: "forms/quaternion-correction",
    label: "quaternion form corrected",
    section: "6.1",
    statement: "the corrected quaternion ODE keeps ‖q‖ = 1 and has the same solutions as the uncorrected one",
    kind: ClaimKind::Identity,
    corrects: None,
};

/// The quaternions of the identities (normalised at the working precision).
const QC_QUATERNIONS: [[f64; 4]; 3] = [[0.3, -0.5, 0.8, 0.4], [0.9, 0.1, -0.2, 0.35], [-0.15, 0.6, 0.25, -0.7]];

impl Measure for QuaternionCorrection {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, _pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let res = quaternion_residuals(sim, true)?;
        let zero = sim.num(0.0);
        Ok(Comparison::vector(vec![zero; res.len()], res).with_note(
            "corrected − uncorrected field on ‖q‖ = 1, q·q̇ (uncorrected) and q·q̇ + ½(‖q‖² − 1)‖q‖² (corrected) at ‖q‖ = 0.7, 1, 1.3; 3 quaternions × 6 (a, ψ)",
        ))
    }
}

/// The residuals of `forms/quaternion-correction`, with the form under test
/// built with `corrected` (false plants the error of a missing correction,
/// which the tests show is refuted).
fn quaternion_residuals<R: SimReal>(sim: &Sim<R>, corrected: bool) -> Result<Vec<R>, ClaimError> {
    let zero = sim.num(0.0);
    let dot = |x: &[R], y: &[R]| {
        x.iter().zip(y).fold(zero.clone(), |mut s, (a, b)| {
            s.add_mul(a, b);
            s
        })
    };
    let mut res = Vec::new();
    for &(a, psi) in &TR_POINTS {
        let model = sim.model(a, psi)?;
        let plain = QuatForm { model: model.clone(), corrected: false };
        let corr = QuatForm { model, corrected };
        for q in QC_QUATERNIONS {
            let q: Vec<R> = q.iter().map(|&x| sim.num(x)).collect();
            let norm = dot(&q, &q).sqrt();
            let unit: Vec<R> = q.iter().map(|x| x.clone() / &norm).collect();
            let (mut dp, mut dc) = (vec![zero.clone(); 4], vec![zero.clone(); 4]);
            // on the unit sphere: the two fields agree
            plain.rhs(&zero, &unit, &mut dp);
            corr.rhs(&zero, &unit, &mut dc);
            res.extend(dc.iter().zip(&dp).map(|(c, p)| c.clone() - p));
            for s in [0.7, 1.0, 1.3] {
                let qs: Vec<R> = unit.iter().map(|x| x.clone() * &sim.num(s)).collect();
                let n = dot(&qs, &qs);
                plain.rhs(&zero, &qs, &mut dp);
                corr.rhs(&zero, &qs, &mut dc);
                // tangency of the uncorrected field, and ṅ = −(n − 1)n
                res.push(dot(&qs, &dp));
                res.push(dot(&qs, &dc) + &((n.clone() - &sim.num(1.0)) * &n * &sim.num(0.5)));
            }
        }
    }
    Ok(res)
}

/// `forms/time-reversal-symmetry` (subsec-numsol): (sysQ) is invariant under
/// Q(t) ↦ Q(−t) R₂(π). With Q̃(t) = Q(−t)R, R = R₂(π) = diag(−1, 1, −1),
/// Q̃′ = −[w(Q̃R)×]Q̃, so the symmetry is the identity w(QR) = −w(Q) of the
/// angular velocity w(Q) = aQe₃ − PQb of (sysQ) (Re₃ = −e₃ and Rb = −b).
/// Its residual is measured at the working precision (256 bits) for
/// rotations far from any symmetry at (a, ψ) on both sides of every regime,
/// and must vanish to the precision. (A check by integrating the motion
/// forwards and the partner back measures the integrator's tolerance law
/// instead, and fails on fast-relaxing bodies, whose reversed motion
/// amplifies the integration error exponentially.)
pub struct TimeReversal;

static TR_INFO: ClaimInfo = ClaimInfo {
    id: "forms/time-reversal-symmetry",
    label: "subsec-numsol",
    section: "6.2",
    statement: "(sysQ) is invariant under Q(t) ↦ Q(−t) R₂(π)",
    kind: ClaimKind::Identity,
    corrects: None,
};

/// The (a, ψ) of the time-reversal identity: small, moderate and large a,
/// both signs of cos ψ.
const TR_POINTS: [(f64, f64); 6] = [(1e-3, 0.3), (1e-3, 2.6), (0.5, 0.7), (0.5, 2.2), (50.0, 1.1), (50.0, 2.9)];

impl Measure for TimeReversal {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, _pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let prec = sim.prec();
        let mut res = Vec::new();
        for &(a, psi) in &TR_POINTS {
            let model = sim.model(a, psi)?;
            for v in [[0.3, -0.5, 0.8], [1.9, 0.4, -0.7], [-0.5, 0.2, 2.4]] {
                let q = Mat3::exp_so3(&Vec3::from_f64(v, prec));
                let qr = time_reversal_partner(&q);
                let w = model.w(&q.col(0), &q.col(2));
                let wr = model.w(&qr.col(0), &qr.col(2));
                res.extend(wr.add(&w).0);
            }
        }
        let zero = sim.num(0.0);
        Ok(Comparison::vector(vec![zero; res.len()], res).with_note("w(QR₂(π)) + w(Q) at 3 rotations × 6 (a, ψ)"))
    }
}

#[cfg(test)]
mod quaternion_tests {
    use super::*;
    use crate::real::Mpfr;
    use crate::sim::Accuracy;

    /// The identities hold to 256 bits; a form without the correction (the
    /// planted error) leaves ½(‖q‖² − 1)‖q‖² ≈ 0.2 at ‖q‖ = 0.7 and 1.3.
    #[test]
    fn the_quaternion_identities_hold_and_catch_a_missing_correction() {
        let sw = Swimmer::paper_helix();
        let sim = Sim::<Mpfr>::new(&sw, Accuracy::Mpfr { bits: 256 }).unwrap();
        let max = |v: Vec<Mpfr>| v.iter().map(|x| x.to_f64().abs()).fold(0.0, f64::max);
        assert!(max(quaternion_residuals(&sim, true).unwrap()) < 1e-70);
        assert!(max(quaternion_residuals(&sim, false).unwrap()) > 0.1);
    }
}
