//! The proof of one periodic orbit at (a, ψ): [`certify_period`].
//!
//! 1. *Candidate* (not rigorous): DOP853 in f64 from Q = I over the
//!    relaxation transient and two periods ([`crate::period`]) gives a
//!    rotation on the orbit and the period T̂. The chart is centred there.
//! 2. *Refinement* (rigorous, f64 balls): one return from u = 0 gives û
//!    = mid P(0).
//! 3. *C¹ proof over the box* X = û ± δ (f64 balls, with the variational
//!    part): enclosures of DP(X), Dτ(X), the crossing window, and the checks
//!    that exclude an earlier return; then P(û) from the point û and the
//!    Krawczyk test K(X) ⊂ int X: a unique fixed point u* in X, hence a
//!    periodic orbit whose minimal period is τ(u*).
//! 4. *Tight enclosure* at the working precision (MPFR balls, when
//!    `bits` > 53; in f64 the period is taken from step 3, τ(u*) ∈
//!    τ(û) + Dτ(X)(K(X) − û)): P(û) → x̂₂ = mid P(û), then P(x̂₂) and the Krawczyk test on
//!    the small box X₂ = x̂₂ ± ρ₂ ⊂ X with the same \[DP(X)\]:
//!    u* ∈ K(X₂).
//! 5. *Period*: τ(u*) ∈ τ(x̂) + Dτ(X)(K − x̂) (mean value theorem).
//!
//! The model data are enclosed as follows: a and ψ are the decimals given,
//! enclosed at the working precision; sin ψ, cos ψ correctly rounded (MPFR);
//! P = M₂₂\[m×\] is enclosed from the swimmer file's decimals by
//! [`ValidatedModel`] (a verified inverse, the symmetrisation and the
//! normalisation in ball arithmetic); a swimmer whose matrix cannot be
//! validated is refused ([`ProofError::Unvalidated`]). The non-rigorous
//! derived data ([`crate::swimmer::Derived`]) serve only the candidate.

use std::time::Instant;

use rug::Float;

use super::ProofError;
use super::interval::{B64, BMp, Ball, MAX_PRECISION, Mid, add_up, check_precision, mul_up, unit_roundoff};
use super::krawczyk::{Multiplier, krawczyk, multipliers};
use super::model::ValidatedModel;
use super::poincare::{Chart, Return, ReturnOptions, first_return, initial_set};
use super::taylor::{Field, StepOptions};
use crate::dynamics::{Model, Params};
use crate::linalg::Mat3;
use crate::period::PeriodOptions;
use crate::real::{Mpfr, Real};
use crate::sim::{Accuracy, Sim, SimReal};
use crate::swimmer::Swimmer;
use crate::tolerances::{PROOF_BOX_RADIUS, PROOF_MAX_PASSES};

/// Options of a proof.
#[derive(Clone, Debug)]
pub struct ProveOptions {
    /// Working precision of the tight enclosure (53: `f64` balls only).
    pub bits: u32,
    /// Radius δ of the box X of section coordinates in which uniqueness is
    /// proved.
    pub box_radius: f64,
    /// Step budget of each validated integration.
    pub max_steps: usize,
    /// A displacement of the box X from the refined point (zero for a
    /// proof; a test plants a wrong candidate with it).
    pub shift: [f64; 2],
    /// After the proof in the box of radius `box_radius`, prove uniqueness
    /// in boxes ten, a hundred, … times larger (one validated C¹ return
    /// each, up to 10⁻²), until one fails: the certificate's
    /// `uniqueness_radius` is the largest box proved. The period and the
    /// multipliers stay those of the first box. On by default above 53 bits
    /// (three to four f64 C¹ returns, 1.6 s at a = 10⁻³, ψ = 0.2 on the
    /// helix, beside 4.5 s for the 256-bit proof); in f64 it would take
    /// three times as long as the proof.
    pub largest_box: bool,
    /// Enclose DP for the multipliers over the box K(X₂) ∋ u* (one more
    /// validated C¹ return) instead of over X, whose width the enclosure of
    /// DP follows: multiplier discs of 3.7·10⁻⁷ instead of 2.7·10⁻⁴ at
    /// a = 10⁻³, ψ = 0.2 on the helix. On by default above 53 bits (where
    /// the f64 return costs little beside the MPFR stage); in f64 it takes
    /// half as long again.
    pub tight_multipliers: bool,
}

impl ProveOptions {
    /// Defaults at `bits`.
    pub fn at(bits: u32) -> Self {
        ProveOptions { bits, box_radius: PROOF_BOX_RADIUS, max_steps: 2_000_000, shift: [0.0, 0.0], largest_box: bits > 53, tight_multipliers: bits > 53 }
    }
}

/// A proved periodic orbit.
#[derive(Clone, Debug, serde::Serialize)]
pub struct PeriodCertificate {
    /// Mason number (decimal as given).
    pub a: String,
    /// Cone angle (decimal as given).
    pub psi: String,
    /// Swimmer.
    pub swimmer: String,
    /// Working precision of the tight enclosure.
    pub bits: u32,
    /// Lower bound of the minimal period (decimal, rounded down).
    pub period_lo: String,
    /// Upper bound of the minimal period (decimal, rounded up).
    pub period_hi: String,
    /// Upper bound of the width of the period enclosure.
    pub width: f64,
    /// width / period.
    pub relative_width: f64,
    /// The non-rigorous period of the candidate (DOP853, f64).
    pub candidate_period: f64,
    /// Radius δ of the box of section coordinates in which the orbit is the
    /// only one.
    pub uniqueness_radius: f64,
    /// With [`ProveOptions::largest_box`], the radius of the first larger
    /// box in which uniqueness could not be proved, and why (null without
    /// the search, or when the search reached 10⁻²).
    pub uniqueness_not_proved: Option<(f64, String)>,
    /// Enclosures of the two non-trivial Floquet multipliers.
    pub multipliers: Vec<Multiplier>,
    /// Stability proved (true), instability proved (false), neither (null).
    pub stable: Option<bool>,
    /// Always true: a certificate exists only for a proof.
    pub proved: bool,
    /// ‖I − R D‖∞ of the verified inverse of the drag matrix (null when the
    /// file gives a mobility): the model P is enclosed from the decimals.
    pub model_inverse_residual: Option<f64>,
    /// The largest radius of the enclosure of P.
    pub model_p_radius: f64,
    /// Validated steps of all integrations.
    pub steps: usize,
    /// Wall-clock seconds.
    pub seconds: f64,
    /// The period enclosure at the working precision.
    #[serde(skip)]
    pub period: BMp,
    /// The chart of the proof.
    #[serde(skip)]
    pub chart: Chart,
    /// The validated model the proof ran on.
    #[serde(skip)]
    pub model: ValidatedModel,
    /// A box of section coordinates that holds the fixed point u* (K(X₂),
    /// or K(X) when the small box was not available), in `f64` balls.
    #[serde(skip)]
    pub fixed_point: [B64; 2],
}

/// Enclosures of a, sin ψ, cos ψ.
type ParamBalls<M> = (Ball<M>, Ball<M>, Ball<M>);

fn params_balls<M: Mid>(a: &str, psi: &str, prec: u32) -> Result<ParamBalls<M>, ProofError> {
    let ab = Ball::<M>::parse_decimal(a, prec).ok_or_else(|| ProofError::Input(format!("a = {a:?} is not a decimal number")))?;
    let pf = Float::parse(psi.trim()).map_err(|_| ProofError::Input(format!("ψ = {psi:?} is not a decimal number")))?;
    let p = prec.max(53) + 32;
    let pfl = Float::with_val(p, pf);
    // sin, cos correctly rounded at p bits, of ψ rounded at p bits:
    // |error| ≤ ulp(ψ) + ulp(result) (|sin'|, |cos'| ≤ 1)
    let e_psi = super::interval::mul_up(pfl.to_f64().abs(), 2f64.powi(-(p as i32) + 1));
    let s = Float::with_val(p, pfl.sin_ref());
    let c = Float::with_val(p, pfl.cos_ref());
    let sb = Ball::<M>::from_float(&s, prec).inflate(add_up(e_psi, mul_up(s.to_f64().abs(), 2f64.powi(-(p as i32) + 1))));
    let cb = Ball::<M>::from_float(&c, prec).inflate(add_up(e_psi, mul_up(c.to_f64().abs(), 2f64.powi(-(p as i32) + 1))));
    Ok((ab, sb, cb))
}

pub(super) fn field_at<M: Mid>(model: &ValidatedModel, a: &str, psi: &str, prec: u32) -> Result<Field<M>, ProofError> {
    let p = model.p_at::<M>(prec);
    let (ab, sb, cb) = params_balls::<M>(a, psi, prec)?;
    Ok(Field::new(&p, &ab, &sb, &cb))
}

/// The precision of the model's centres for a proof at `bits`: 32 guard
/// bits, within [`MAX_PRECISION`].
fn model_precision(bits: u32) -> u32 {
    (bits.max(53) + 32).min(MAX_PRECISION)
}

/// The validated model of `sw` for a proof at `bits` bits.
pub fn model_for(sw: &Swimmer, bits: u32) -> Result<ValidatedModel, ProofError> {
    ValidatedModel::new(sw, model_precision(bits))
}

/// The proper signed permutation nearest Q (largest trace of Q_bᵀ Q).
fn signed_permutation(q: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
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
    best.0
}

/// The chart at a rotation near `q` (columns: body components), with the
/// section normal to the fastest component of ξ̇.
fn chart_at<M: Mid>(field: &Field<M>, q: &[[f64; 3]; 3]) -> Chart {
    let qb = signed_permutation(q);
    // η₀ = ξ(Q_bᵀ Q) in f64
    let m: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| qb[k][i] * q[k][j]).sum()));
    let den = 1.0 + m[0][0] + m[1][1] + m[2][2];
    let eta0 = [(m[2][1] - m[1][2]) / den, (m[0][2] - m[2][0]) / den, (m[1][0] - m[0][1]) / den];
    let mut chart = Chart { qb, eta0, k: 0, uidx: [1, 2], sigma: 1.0 };
    // ξ̇ at Q₀: ∇ξ · f at the centre
    let x0 = chart.embed(&[B64::exact(0.0, 53), B64::exact(0.0, 53)]);
    let gx = chart.grad_xi(&x0);
    let f = super::taylor::rhs64(field, &x0);
    let xd: [f64; 3] = std::array::from_fn(|m| (0..6).map(|i| gx[m][i].m * f[i].m).sum());
    let k = (0..3).max_by(|&i, &j| xd[i].abs().partial_cmp(&xd[j].abs()).unwrap_or(std::cmp::Ordering::Equal)).unwrap_or(0);
    chart.k = k;
    chart.uidx = match k {
        0 => [1, 2],
        1 => [0, 2],
        _ => [0, 1],
    };
    chart.sigma = if xd[k] < 0.0 { -1.0 } else { 1.0 };
    chart
}

fn point_return<M: Mid>(
    field: &Field<M>,
    chart: &Chart,
    u: &[Ball<M>; 2],
    t_hat: f64,
    window: Option<(f64, f64)>,
    max_steps: usize,
    prec: u32,
) -> Result<Return<M>, ProofError> {
    let set = initial_set(chart, u, false);
    let ro = ReturnOptions { t_search: 0.75 * t_hat, t_max: 1.25 * t_hat, check_minimal: false, window, max_steps };
    first_return(field, chart, set, &ro, &StepOptions::for_precision(prec))
}

/// The candidate: a rotation on the orbit and the period, non-rigorously.
fn candidate(sw: &Swimmer, a: f64, psi: f64) -> Result<([[f64; 3]; 3], f64), ProofError> {
    let sim = Sim::<f64>::new(sw, Accuracy::Dop853 { tol: 1e-13 }).map_err(|e| ProofError::Swimmer(e.to_string()))?;
    let params = Params::<f64>::new(a, psi).map_err(|e| ProofError::Input(e.to_string()))?;
    let model = Model::new(sim.d.p.clone(), params);
    let tr = crate::measure::transient::inner_layer(&sim.d, 53);
    let mt = 200.0 * std::f64::consts::PI / a.min(1.0) + 1e4;
    let r = sim
        .period(&model, &Mat3::identity(53), &PeriodOptions { transient: tr, periods: 2, max_time: mt })
        .map_err(|e| ProofError::NoCandidate(e.to_string()))?;
    if r.crossings_per_period != 1 {
        return Err(ProofError::NoCandidate(format!("the orbit crosses its section {} times per period", r.crossings_per_period)));
    }
    Ok((r.q_at_closing.0, r.period))
}

/// A ball centre whose arithmetic has a [`SimReal`] twin (`f64` for `f64`,
/// [`Mpfr`] for MPFR), for the non-rigorous returns that place the points
/// about which the proof runs.
trait MidReal: Mid {
    type R: SimReal;
    fn to_real(&self) -> Self::R;
    fn from_real(r: &Self::R) -> Self;
}

impl MidReal for f64 {
    type R = f64;
    fn to_real(&self) -> f64 {
        *self
    }
    fn from_real(r: &f64) -> f64 {
        *r
    }
}

impl MidReal for Float {
    type R = Mpfr;
    fn to_real(&self) -> Mpfr {
        Mpfr(self.clone())
    }
    fn from_real(r: &Mpfr) -> Float {
        r.0.clone()
    }
}

/// Non-rigorous returns to the chart's section, by the non-rigorous
/// integrator of `acc` (f64 Taylor, or Taylor in MPFR) on the centres of the
/// validated P and on a and ψ as typed: the first rising crossing after
/// 0.75 t̂ of the chart's section σ ξ_k = 0, written as the linear section
/// ⟨Q, N⟩_F = σ vex(Q₀ᵀQ − QᵀQ₀)_k = 0 (the same zero set near Q₀, where
/// 1 + tr Q₀ᵀQ > 0) for the period finder's crossing search. They only
/// choose the points about which the proof runs: every such point is sound,
/// and a better one gives a smaller box X₂ and a tighter period.
struct ApproxReturn<'c, M: MidReal> {
    sim: Sim<M::R>,
    form: crate::dynamics::QColumns<M::R>,
    sec: crate::measure::section::QSection<M::R>,
    chart: &'c Chart,
    t_hat: f64,
    prec: u32,
}

impl<'c, M: MidReal> ApproxReturn<'c, M> {
    fn new(sw: &Swimmer, p: &ValidatedModel, a: &str, psi: &str, chart: &'c Chart, t_hat: f64, acc: Accuracy) -> Result<Self, ProofError> {
        let prec = acc.bits();
        let sim = Sim::<M::R>::new(sw, acc).map_err(|e| ProofError::Swimmer(e.to_string()))?;
        let pc = p.p_at::<M>(prec);
        let pm = Mat3(std::array::from_fn(|i| std::array::from_fn(|j| pc[i][j].m.to_real())));
        let num = |s: &str| M::R::parse_decimal(s, prec).ok_or_else(|| ProofError::Input(format!("{s:?} is not a decimal number")));
        let params = Params::new(num(a)?, num(psi)?).map_err(|e| ProofError::Input(e.to_string()))?;
        let form = crate::dynamics::QColumns(Model::new(pm, params));
        // vex(M − Mᵀ)_k = M[i][j] − M[j][i] with M = Q₀ᵀQ, (i, j) = (2, 1), (0, 2), (1, 0)
        let q0 = chart.q0(&Ball::<M>::exact(0.0, prec));
        let (i, j) = [(2, 1), (0, 2), (1, 0)][chart.k];
        let mut normal = Mat3::<M::R>::zeros(prec);
        let sigma = M::R::from_f64(chart.sigma, prec);
        for l in 0..3 {
            normal.0[l][j] += &(q0[l][i].m.to_real() * &sigma);
            normal.0[l][i] -= &(q0[l][j].m.to_real() * &sigma);
        }
        let sec = crate::measure::section::QSection::new(form.clone(), Mat3::<M::R>::zeros(prec), normal);
        Ok(ApproxReturn { sim, form, sec, chart, t_hat, prec })
    }

    /// P(u), the section coordinates of the return from ι(u).
    fn ret(&self, u: &[M; 2]) -> Result<[M; 2], ProofError> {
        use crate::dynamics::Form;
        use crate::measure::section::rising_crossings;
        let prec = self.prec;
        let x0 = self.chart.embed(&[Ball::<M>::new(u[0].clone(), 0.0), Ball::<M>::new(u[1].clone(), 0.0)]);
        let x: [M::R; 6] = std::array::from_fn(|i| x0[i].m.to_real());
        let (c1, c3) = ([&x[0], &x[1], &x[2]], [&x[3], &x[4], &x[5]]);
        let c2 = [
            c3[1].clone() * c1[2] - &(c3[2].clone() * c1[1]),
            c3[2].clone() * c1[0] - &(c3[0].clone() * c1[2]),
            c3[0].clone() * c1[1] - &(c3[1].clone() * c1[0]),
        ];
        let q = Mat3(std::array::from_fn(|i| [c1[i].clone(), c2[i].clone(), c3[i].clone()]));
        let zero = M::R::from_f64(0.0, prec);
        let (t_from, t_to) = (M::R::from_f64(0.75 * self.t_hat, prec), M::R::from_f64(1.25 * self.t_hat, prec));
        let mut st = self.sim.stepper(&self.form, zero.clone(), &self.form.state(&zero, &q)).map_err(|e| ProofError::NoCandidate(e.to_string()))?;
        let mut found: Option<[M; 2]> = None;
        crate::integrate::integrate_to(&mut *st, &t_to, &self.sim.limits, |s| {
            if *s.t() < t_from {
                return std::ops::ControlFlow::Continue(());
            }
            if let Some((t, y)) = rising_crossings(s, &self.sec).into_iter().find(|(t, _)| *t > t_from) {
                let r = self.form.rotation(&t, &y);
                let state: [Ball<M>; 6] = std::array::from_fn(|i| Ball::<M>::new(M::from_real(if i < 3 { &r.0[i][0] } else { &r.0[i - 3][2] }), 0.0));
                let p = self.chart.proj(&state);
                found = Some([p[0].m.clone(), p[1].m.clone()]);
                return std::ops::ControlFlow::Break(());
            }
            std::ops::ControlFlow::Continue(())
        })
        .map_err(|e| ProofError::NoCandidate(e.to_string()))?;
        found.ok_or_else(|| ProofError::NoCandidate(format!("no return to the section within 1.25 t̂ = {:.6e}", 1.25 * self.t_hat)))
    }
}

/// û: two returns P(P(0)) by the non-rigorous f64 Taylor integrator
/// (tolerance 10⁻¹⁵), [`ApproxReturn`].
fn approx_fixed_point(sw: &Swimmer, p: &ValidatedModel, a: &str, psi: &str, chart: &Chart, t_hat: f64) -> Result<[f64; 2], ProofError> {
    let r = ApproxReturn::<f64>::new(sw, p, a, psi, chart, t_hat, Accuracy::TaylorF64 { tol: 1e-15 })?;
    r.ret(&r.ret(&[0.0, 0.0])?)
}

/// The start of the tight stage at `bits` > 53: the chord iteration
/// u ← u − (mid DP − I)⁻¹ (P(u) − u) on the non-rigorous returns in MPFR
/// ([`ApproxReturn`], Taylor at `bits` + 32), from the f64 point `start`,
/// while the defect falls by half or more. Not rigorous: it only places
/// x̂, so that one validated pass at the working precision finds a defect
/// at the rounding of its own return instead of refining x̂ over several.
/// `None` when a return fails (the tight stage then starts from `start`).
#[allow(clippy::too_many_arguments)]
fn approx_fixed_point_mp(
    sw: &Swimmer,
    p: &ValidatedModel,
    a: &str,
    psi: &str,
    chart: &Chart,
    t_hat: f64,
    start: [f64; 2],
    newton: [[f64; 2]; 2],
    bits: u32,
) -> Option<[Float; 2]> {
    let prec = (bits + 32).min(MAX_PRECISION);
    let r = ApproxReturn::<Float>::new(sw, p, a, psi, chart, t_hat, Accuracy::Mpfr { bits: prec }).ok()?;
    let mut u: [Float; 2] = std::array::from_fn(|i| Float::with_val(prec, start[i]));
    let target = unit_roundoff(bits);
    let mut last = f64::INFINITY;
    for _ in 0..PROOF_MAX_PASSES * 4 {
        let pu = r.ret(&u).ok()?;
        let d: [Float; 2] = std::array::from_fn(|i| Float::with_val(prec, &pu[i] - &u[i]));
        let defect = d.iter().map(|x| x.to_f64().abs()).fold(0.0, f64::max);
        if std::env::var_os("MAGSWIM_PROOF_TRACE").is_some() {
            eprintln!("placing x̂ at {prec} bits: defect {defect:.3e}");
        }
        if !(defect < 0.5 * last) {
            break;
        }
        last = defect;
        u = std::array::from_fn(|i| {
            let step = Float::with_val(prec, &d[0] * newton[i][0]) + Float::with_val(prec, &d[1] * newton[i][1]);
            Float::with_val(prec, &u[i] - &step)
        });
        if defect < target {
            break;
        }
    }
    Some(u)
}

/// The proof at (a, ψ) given as decimal strings.
pub fn certify_period_str(sw: &Swimmer, a: &str, psi: &str, opts: &ProveOptions) -> Result<PeriodCertificate, ProofError> {
    let start = Instant::now();
    let af: f64 = a.trim().parse().map_err(|_| ProofError::Input(format!("a = {a:?} is not a number")))?;
    let pf: f64 = psi.trim().parse().map_err(|_| ProofError::Input(format!("ψ = {psi:?} is not a number")))?;
    if !(af > 0.0 && af.is_finite()) {
        return Err(ProofError::Input(format!("a = {a} must be a positive number")));
    }
    if !(pf > 0.0 && pf < std::f64::consts::PI) {
        return Err(ProofError::Input(format!("ψ = {psi} must lie in (0, π)")));
    }
    if opts.bits < 53 {
        return Err(ProofError::Input(format!("precision {} bits: at least 53", opts.bits)));
    }
    check_precision(opts.bits).map_err(|e| ProofError::Precision(e.to_string()))?;
    if !(opts.box_radius > 0.0 && opts.box_radius < 0.1) {
        return Err(ProofError::Input(format!("box radius {} must lie in (0, 0.1)", opts.box_radius)));
    }
    let model = model_for(sw, opts.bits)?;
    let (q, t_hat) = candidate(sw, af, pf)?;
    let f64f = field_at::<f64>(&model, a, psi, 53)?;
    let chart = chart_at(&f64f, &q);
    let mut steps = 0;
    // 2. refinement: û from two returns of the non-rigorous integrator
    let u2 = approx_fixed_point(sw, &model, a, psi, &chart, t_hat)?;
    let uh: [B64; 2] = std::array::from_fn(|i| B64::exact(u2[i] + opts.shift[i], 53));
    // 3. C¹ proof over the box
    let delta = opts.box_radius;
    let ubox: [B64; 2] = std::array::from_fn(|i| B64::new(uh[i].m, delta));
    let set = initial_set(&chart, &ubox, true);
    let ro = ReturnOptions { t_search: 0.75 * t_hat, t_max: 1.25 * t_hat, check_minimal: true, window: None, max_steps: opts.max_steps };
    let rb = first_return(&f64f, &chart, set, &ro, &StepOptions::for_precision(53))?;
    steps += rb.steps;
    let (Some(dp), Some(dtau)) = (rb.dp.clone(), rb.dtau.clone()) else {
        return Err(ProofError::StepFailed("the derivative of the return map was not computed".into()));
    };
    // uniqueness in X: P(û) from the point û, the Krawczyk test over X
    let r1 = point_return(&f64f, &chart, &uh, t_hat, Some(rb.window), opts.max_steps, 53)?;
    steps += r1.steps;
    let kx = krawczyk(&uh, &r1.u, &dp, [delta, delta])?;
    // the small box X₂ = û ± 8(|P(û) − û| + 2⁻⁵³) when it lies in X and
    // the Krawczyk test holds there (DP(X) encloses DP over X₂): u* ∈ K(X₂)
    let rho = small_box(&uh, &r1.u, 53);
    let k2 = within(&uh, rho, &ubox).then(|| krawczyk(&uh, &r1.u, &dp, rho).ok()).flatten();
    // the box that holds u*: K(X₂), else K(X)
    let k_star = k2.clone().unwrap_or(kx);
    // the multipliers: with `tight_multipliers`, DP over the box K(X₂) ∋ u*,
    // one more C¹ return (the enclosure of DP widens in proportion to its
    // box: multiplier discs of 2.7·10⁻⁴ from X = û ± 10⁻⁹ at a = 10⁻³ on the
    // helix, 3.7·10⁻⁷ from K(X₂)); from DP(X) otherwise, or when K(X₂) is
    // not available or that return fails
    let mut dp_small = None;
    let (mults, stable) = match k2.as_ref().filter(|_| opts.tight_multipliers) {
        Some(k) => {
            let ro_y = ReturnOptions { check_minimal: false, window: Some(rb.window), ..ro.clone() };
            match first_return(&f64f, &chart, initial_set(&chart, k, true), &ro_y, &StepOptions::for_precision(53)) {
                Ok(ry) => {
                    steps += ry.steps;
                    dp_small = ry.dp.clone();
                    multipliers(ry.dp.as_ref().unwrap_or(&dp))
                }
                Err(_) => multipliers(&dp),
            }
        }
        None => multipliers(&dp),
    };
    let start_u: [f64; 2] = std::array::from_fn(|i| r1.u[i].m);
    let stage = Stage { chart: &chart, t_hat, window: rb.window, dp: &dp, dtau: &dtau, ubox: &ubox, max_steps: opts.max_steps };
    let (period, s_steps) = if opts.bits > 53 {
        let mpf = field_at::<Float>(&model, a, psi, opts.bits)?;
        // x̂ placed by non-rigorous MPFR returns, with the Newton matrix of
        // the narrower DP(K(X₂)) when it was computed
        let newton = newton_matrix(dp_small.as_ref().unwrap_or(&dp));
        let placed = newton.and_then(|m| approx_fixed_point_mp(sw, &model, a, psi, &chart, t_hat, start_u, m, opts.bits));
        let start: [BMp; 2] = match placed {
            Some(u) => std::array::from_fn(|i| BMp::from_float(&u[i], opts.bits).point()),
            None => std::array::from_fn(|i| BMp::exact(start_u[i], opts.bits)),
        };
        let (p, n) = stage.tight(&mpf, start, PROOF_MAX_PASSES, opts.bits)?;
        (p, n)
    } else {
        // f64: the return from û already has the working precision; the
        // period from u* ∈ K(X₂) by the mean value theorem over the small
        // box X₂ = û ± 8(|P(û) − û| + 2⁻⁵³) when it lies in X and the
        // Krawczyk test holds there (DP(X) encloses DP over X₂), else over X
        (BMp::from_b64(&period_from(&r1, &uh, &k_star, &dtau), 64), 0)
    };
    steps += s_steps;
    // uniqueness in larger boxes, one validated C¹ return each
    let (mut uniqueness_radius, mut uniqueness_not_proved) = (delta, None);
    if opts.largest_box {
        let mut big = delta * 10.0;
        while big <= 1e-2 {
            let bbox: [B64; 2] = std::array::from_fn(|i| B64::new(uh[i].m, big));
            let tried = first_return(&f64f, &chart, initial_set(&chart, &bbox, true), &ro, &StepOptions::for_precision(53)).and_then(|rb| {
                steps += rb.steps;
                let dp = rb.dp.ok_or_else(|| ProofError::StepFailed("the derivative of the return map was not computed".into()))?;
                krawczyk(&uh, &r1.u, &dp, [big, big])
            });
            match tried {
                Ok(_) => {
                    uniqueness_radius = big;
                    big *= 10.0;
                }
                Err(e) => {
                    uniqueness_not_proved = Some((big, e.to_string()));
                    break;
                }
            }
        }
    }
    let (lo, hi) = period.bounds_decimal((f64::from(opts.bits) * std::f64::consts::LOG10_2).ceil() as usize + 2);
    let width = period.width();
    Ok(PeriodCertificate {
        a: a.trim().to_string(),
        psi: psi.trim().to_string(),
        swimmer: sw.name.clone(),
        bits: opts.bits,
        period_lo: lo,
        period_hi: hi,
        width,
        relative_width: width / period.mid_f64(),
        candidate_period: t_hat,
        uniqueness_radius,
        uniqueness_not_proved,
        multipliers: mults,
        stable,
        proved: true,
        model_inverse_residual: model.inverse_residual,
        model_p_radius: model.p.iter().flatten().map(|x| x.r).fold(0.0, f64::max),
        steps,
        seconds: start.elapsed().as_secs_f64(),
        period,
        fixed_point: k_star,
        chart,
        model,
    })
}

/// (mid[DP] − I)⁻¹ in f64, `None` when singular.
fn newton_matrix(dp: &[[B64; 2]; 2]) -> Option<[[f64; 2]; 2]> {
    let (a, b, c, d) = (dp[0][0].m - 1.0, dp[0][1].m, dp[1][0].m, dp[1][1].m - 1.0);
    let det = a * d - b * c;
    (det.is_finite() && det.abs() > 1e-300).then(|| [[d / det, -b / det], [-c / det, a / det]])
}

/// The tight stage: returns from a point at the working precision and the
/// Krawczyk test on a small box about it.
struct Stage<'a> {
    chart: &'a Chart,
    t_hat: f64,
    window: (f64, f64),
    dp: &'a [[B64; 2]; 2],
    dtau: &'a [B64; 2],
    ubox: &'a [B64; 2],
    max_steps: usize,
}

impl Stage<'_> {
    /// Up to `passes` returns from `start` (each from the centre of the
    /// last P, while the defect |P(x̂) − x̂| falls by half or more and stays
    /// above 64·2^−bits), then K(X₂) ⊂ int X₂ on X₂ = x̂ ± ρ₂, ρ₂ = 8(|P(x̂) − x̂| + 2^−bits),
    /// which must lie in X. Returns the period enclosure and the steps.
    fn tight<M: Mid>(&self, field: &Field<M>, start: [Ball<M>; 2], passes: usize, bits: u32) -> Result<(Ball<M>, usize), ProofError> {
        let mut x = start;
        let mut steps = 0;
        let scale = unit_roundoff(bits);
        let mut last_defect = f64::INFINITY;
        let newton = newton_matrix(self.dp);
        for pass in 0..passes.max(1) {
            for i in 0..2 {
                if !x[i].to_b64().subset_of(&self.ubox[i]) {
                    return Err(ProofError::NotContracting("the refined point left the box X".into()));
                }
            }
            let r = point_return(field, self.chart, &x, self.t_hat, Some(self.window), self.max_steps, bits)?;
            steps += r.steps;
            let defect = (0..2).map(|i| r.u[i].sub(&x[i]).mag()).fold(0.0, f64::max);
            // the return's own enclosure: below a few times it, another
            // pass only moves x̂ within the rounding of the integration
            let floor = 4.0 * r.u.iter().map(|u| u.r).fold(0.0, f64::max);
            if std::env::var_os("MAGSWIM_PROOF_TRACE").is_some() {
                eprintln!("tight pass {pass}: defect {defect:.3e}, return radius {:.3e}, {} steps", floor / 4.0, r.steps);
            }
            // Newton's method on P(u) − u with the centre of [DP(X)] (not
            // rigorous: it only places x̂; P itself where P is a strong
            // contraction, C ≈ −I) while the defect still falls well above
            // the precision and the return's rounding
            let more = pass + 1 < passes && defect > 64.0 * scale && defect > floor && defect < 0.5 * last_defect;
            if more {
                last_defect = defect;
                x = match newton {
                    Some(cm) => std::array::from_fn(|i| {
                        let d0 = r.u[0].sub(&x[0]).point();
                        let d1 = r.u[1].sub(&x[1]).point();
                        x[i].sub(&d0.mul_f64(cm[i][0]).add(&d1.mul_f64(cm[i][1]))).point()
                    }),
                    None => std::array::from_fn(|i| r.u[i].point()),
                };
                continue;
            }
            let rho = small_box(&x, &r.u, bits);
            if !within(&x, rho, self.ubox) {
                return Err(ProofError::NotContracting("the small box X₂ is not inside X".into()));
            }
            let k = krawczyk(&x, &r.u, self.dp, rho)?;
            return Ok((period_from(&r, &x, &k, self.dtau), steps));
        }
        Err(ProofError::Input("at least one pass".into()))
    }
}

/// The radii 8(|P(x̂) − x̂| + 2^−bits) of the small box X₂ about x̂, from the
/// return `px` = P(x̂).
fn small_box<M: Mid>(x: &[Ball<M>; 2], px: &[Ball<M>; 2], bits: u32) -> [f64; 2] {
    let scale = unit_roundoff(bits);
    std::array::from_fn(|i| mul_up(add_up(px[i].sub(&x[i]).mag(), scale), 8.0))
}

/// Whether the box x̂ ± ρ lies inside X.
fn within<M: Mid>(x: &[Ball<M>; 2], rho: [f64; 2], ubox: &[B64; 2]) -> bool {
    (0..2).all(|i| Ball::<M>::new(x[i].m.clone(), rho[i]).to_b64().subset_of(&ubox[i]))
}

/// τ(u*) ∈ τ(x̂) + Dτ(X)(K − x̂).
fn period_from<M: Mid>(r: &Return<M>, xhat: &[Ball<M>; 2], k: &[Ball<M>; 2], dtau: &[B64; 2]) -> Ball<M> {
    let mut spread = 0.0;
    for i in 0..2 {
        let d = k[i].sub(&xhat[i]);
        spread = add_up(spread, mul_up(dtau[i].mag(), d.mag()));
    }
    r.tau.inflate(spread)
}

/// The proof at (a, ψ) (f64 values written as their shortest decimals).
pub fn certify_period(sw: &Swimmer, a: f64, psi: f64, bits: u32) -> Result<PeriodCertificate, ProofError> {
    // a claim's certificate states the period, not the uniqueness radius
    let opts = ProveOptions { largest_box: false, ..ProveOptions::at(bits) };
    certify_period_str(sw, &format!("{a:?}"), &format!("{psi:?}"), &opts)
}

/// The period formula's relative error (T_formula − T)/T, enclosed from a
/// certificate; (periodlowa) enclosed from the validated model
/// ([`ValidatedModel::period_formula`]) at the certificate's precision + 64
/// bits. Refused ([`ProofError::FormulaSingular`]) where the formula is
/// singular within the enclosures.
pub fn formula_relative_error(sw: &Swimmer, cert: &PeriodCertificate) -> Result<BMp, ProofError> {
    Ok(formula_enclosures(sw, cert)?.0)
}

/// The relative error and the formula's enclosure.
fn formula_enclosures(sw: &Swimmer, cert: &PeriodCertificate) -> Result<(BMp, super::model::FormulaEnclosure), ProofError> {
    let prec = (cert.bits.max(53) + 64).min(MAX_PRECISION);
    let model = ValidatedModel::new(sw, prec)?;
    let f = model.period_formula(&cert.a, &cert.psi)?;
    let t = &cert.period;
    if !t.is_positive() {
        return Err(ProofError::StepFailed("the period enclosure is not positive".into()));
    }
    let e = f.period.sub(t).div(t);
    Ok((e, f))
}

/// What a certificate proves about a claim at its point.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ProvedVerdict {
    /// The claim holds at the point: a theorem.
    Proved,
    /// The claim fails at the point: a theorem.
    RefutedProved,
    /// The enclosure straddles the claim's threshold.
    Undecided,
}

impl ProvedVerdict {
    /// `proved`, `refuted (proved)`, `undecided`.
    pub fn label(self) -> &'static str {
        match self {
            ProvedVerdict::Proved => "proved",
            ProvedVerdict::RefutedProved => "refuted (proved)",
            ProvedVerdict::Undecided => "undecided",
        }
    }
}

/// The period formula (periodlowa) against a proved period: the
/// certificate of `low-a/period` at the point, and of
/// `low-a/paper-error-bounds` when the point is one of that claim's.
#[derive(Clone, Debug, serde::Serialize)]
pub struct FormulaCertificate {
    /// (periodlowa) at (a, ψ) (the centre of its enclosure).
    pub formula_period: f64,
    /// Lower end of the enclosure of (periodlowa) (decimal, rounded down).
    pub formula_period_lo: String,
    /// Upper end (decimal, rounded up).
    pub formula_period_hi: String,
    /// A lower bound of cos(ι+ψ) cos(ι−ψ) > 0, the distance from the band
    /// edge where the formula is singular.
    pub formula_product_lo: f64,
    /// Lower bound of (T_formula − T)/T.
    pub relative_error_lo: f64,
    /// Upper bound of (T_formula − T)/T.
    pub relative_error_hi: f64,
    /// The paper's bound on |(T_formula − T)/T| at this a, when the point
    /// is one of `low-a/paper-error-bounds`.
    pub paper_bound: Option<f64>,
    /// The verdict on that bound.
    pub paper_bound_verdict: Option<ProvedVerdict>,
}

/// The formula's relative error enclosed, and the verdict on the paper's
/// bound (section 6.3) where it applies.
pub fn formula_certificate(sw: &Swimmer, cert: &PeriodCertificate) -> Result<FormulaCertificate, ProofError> {
    use crate::claims::Point;
    use crate::paper::numerics::PAPER_BOUNDS;
    let (e, fe) = formula_enclosures(sw, cert)?;
    let (lo, hi) = (e.lo().to_f64_round(rug::float::Round::Down), e.hi().to_f64_round(rug::float::Round::Up));
    let (flo, fhi) = fe.period.bounds_decimal((f64::from(cert.bits) * std::f64::consts::LOG10_2).ceil() as usize + 2);
    let af: f64 = cert.a.parse().unwrap_or(f64::NAN);
    let pf: f64 = cert.psi.parse().unwrap_or(f64::NAN);
    let bound = PAPER_BOUNDS
        .iter()
        .find(|b| (b.0 - af).abs() < 1e-12)
        .filter(|_| crate::claims::low_a::paper_bounds_regime(sw, &Point::new(af, pf)).is_ok())
        .map(|b| b.1);
    let verdict = bound.map(|b| {
        if e.mag() < b {
            ProvedVerdict::Proved
        } else if e.mig() > b {
            ProvedVerdict::RefutedProved
        } else {
            ProvedVerdict::Undecided
        }
    });
    Ok(FormulaCertificate {
        formula_period: fe.period.mid_f64(),
        formula_period_lo: flo,
        formula_period_hi: fhi,
        formula_product_lo: fe.product_lo,
        relative_error_lo: lo,
        relative_error_hi: hi,
        paper_bound: bound,
        paper_bound_verdict: verdict,
    })
}
