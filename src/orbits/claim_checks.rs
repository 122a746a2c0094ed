//! The low-a claims checked along whole branches.
//!
//! * [`paper_bound_check`]: `low-a/paper-error-bounds` (sec-dni) on the
//!   stated ψ ranges, from ψ-branches: the largest relative error of
//!   (periodlowa) against the branch's period, and where the error crosses
//!   the bound.
//! * [`period_order_check`]: `low-a/period` (periodlowa) along an a-branch:
//!   the order of the relative error in a.
//! * [`infinite_period_check`]: `low-a/infinite-period` (sec-lowa): the
//!   exponent of T near the end of a ψ-branch at the regime boundary.
//!
//! The verdicts are the engine's: the branch's measurements are handed to
//! [`crate::claims::engine::judge_measurements`] and
//! [`crate::claims::engine::bound_verdict`], the rules every study of
//! `magswim verify` is judged by.

use std::f64::consts::{FRAC_PI_2, PI};

use super::branch::{BranchSpec, StartFrom, SwimmerBranch, continue_swimmer};
use super::continuation::{BranchPoint, correct_cycle};
use super::error::OrbitError;
use super::problem::CycleProblem;
use super::shooting::{Cycle, NewtonOptions, difference, displace};
use super::swimmer_cycles::SwimmerCycles;
use crate::claims::engine::{ExternalMeasurement, Verdict, bound_verdict, judge_measurements};
use crate::claims::low_a::{INF_INFO, PERIOD_INFO};
use crate::paper::low_a::period_formula;
use crate::paper::numerics::PAPER_BOUNDS;
use crate::dynamics::Params;
use crate::fit::{PowerFit, line};
use crate::linalg::Mat3;
use crate::swimmer::Swimmer;
use crate::tolerances::CYCLE_CLOSURE_TOL;


/// The relative error of (periodlowa) against a period T at (a, ψ).
pub fn formula_error(sw: &Swimmer, a: f64, psi: f64, t: f64) -> f64 {
    match Params::<f64>::new(a, psi) {
        Ok(p) => ((period_formula(&sw.d, &p) - t) / t).abs(),
        Err(_) => f64::NAN,
    }
}


// ------------------------------------------------------- paper's bounds

/// One side of the regime boundary in [`paper_bound_check`].
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct BoundSide {
    /// `left` (ψ < π/2 − ι) or `right` (ψ > π/2 + ι).
    pub side: &'static str,
    /// The stated range, clipped to the branch's outer end.
    pub stated_range: [f64; 2],
    /// The stated margin from π/2 ∓ ι.
    pub stated_margin: f64,
    /// Points of the branch inside the stated range.
    pub points: usize,
    /// Largest relative error on the stated range.
    pub max_rel_error: f64,
    /// Where it is.
    pub max_at_psi: f64,
    /// Integration error of the relative error at that point (the same
    /// cycle recomputed at a 10× tighter tolerance).
    pub integration_error: f64,
    /// Scanning from the outer end toward the boundary: the first ψ where
    /// the relative error reaches the bound (located by bisection), if the
    /// branch gets there.
    pub crossing_psi: Option<f64>,
    /// The margin |crossing − (π/2 ∓ ι)| at which the bound actually holds.
    pub margin_needed: Option<f64>,
    /// Verdict on this side.
    pub verdict: Verdict,
}

/// `low-a/paper-error-bounds` at one of the paper's a.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct BoundCheck {
    /// a.
    pub a: f64,
    /// The bound.
    pub bound: f64,
    /// The two sides.
    pub sides: Vec<BoundSide>,
    /// Verdict (refuted if a side is).
    pub verdict: Verdict,
    /// Seconds.
    pub seconds: f64,
}

/// The cycle at parameter `p` between two points of a branch: the
/// interpolated guess corrected at fixed p.
fn cycle_between(
    problem: &SwimmerCycles,
    lo: &Cycle<Mat3<f64>>,
    hi: &Cycle<Mat3<f64>>,
    p: f64,
    newton: &NewtonOptions,
) -> Result<Cycle<Mat3<f64>>, OrbitError> {
    let prob = problem.with_param(lo.param)?;
    let f = (p - lo.param) / (hi.param - lo.param);
    let d = difference(&prob, lo, hi);
    let mut g = displace(&prob, lo, &d, f);
    g.param = p;
    Ok(correct_cycle(problem, g, newton)?.cycle)
}

/// Bisection for the ψ where `err(ψ) = bound`, between two branch points
/// with err(lo) < bound ≤ err(hi), to 10⁻⁸ in ψ.
fn bisect_crossing(sw: &Swimmer, b: &SwimmerBranch, lo: &Cycle<Mat3<f64>>, hi: &Cycle<Mat3<f64>>, bound: f64) -> Option<f64> {
    let newton = b.branch_newton();
    let (mut l, mut h) = (lo.clone(), hi.clone());
    for _ in 0..40 {
        if (h.param - l.param).abs() < 1e-8 {
            break;
        }
        let mid = 0.5 * (l.param + h.param);
        let c = cycle_between(&b.problem, &l, &h, mid, &newton).ok()?;
        let e = formula_error(sw, b.problem.a, mid, c.period);
        if e < bound {
            l = c;
        } else {
            h = c;
        }
    }
    Some(0.5 * (l.param + h.param))
}

impl SwimmerBranch {
    fn branch_newton(&self) -> NewtonOptions {
        NewtonOptions::default()
    }
}

/// The relative error at one branch point, and its integration error from
/// the same cycle recomputed at tolerance/10.
fn error_with_integration_error(sw: &Swimmer, b: &SwimmerBranch, p: &BranchPoint<Mat3<f64>>) -> Result<(f64, f64), OrbitError> {
    let (psi, a) = b.psi_a(p.cycle.param);
    let e = formula_error(sw, a, psi, p.cycle.period);
    let mut fine = b.problem.clone();
    fine.tol = (b.problem.tol / 10.0).max(1e-14);
    let newton = NewtonOptions { min_iter: 2, ..NewtonOptions::default() };
    let c = correct_cycle(&fine, p.cycle.clone(), &newton)?;
    let e2 = formula_error(sw, a, psi, c.cycle.period);
    Ok((e, (e2 - e).abs()))
}

fn bound_side(sw: &Swimmer, a: f64, bound: f64, margin: f64, left: bool, seconds: &mut f64) -> Result<BoundSide, OrbitError> {
    let iota = sw.d.iota;
    let outer = if left { 0.02 } else { PI - 0.02 };
    let edge = if left { FRAC_PI_2 - iota - margin } else { FRAC_PI_2 + iota + margin };
    let boundary = if left { FRAC_PI_2 - iota } else { FRAC_PI_2 + iota };
    // 1: the stated range, landing on its inner end
    let spec = BranchSpec::psi(a, outer, edge).starting(StartFrom::LowAFormula);
    let b1 = continue_swimmer(sw, &spec)?;
    *seconds += b1.seconds;
    let pts = &b1.branch.points;
    let errs: Vec<f64> = pts.iter().map(|p| formula_error(sw, a, p.cycle.param, p.cycle.period)).collect();
    let (imax, _) = errs.iter().enumerate().fold((0, f64::NEG_INFINITY), |acc, (i, &e)| if e > acc.1 { (i, e) } else { acc });
    let (max_e, int_err) = error_with_integration_error(sw, &b1, &pts[imax])?;
    let mut crossing = None;
    if let Some(j) = errs.iter().position(|&e| e >= bound) {
        crossing = if j == 0 { Some(pts[0].cycle.param) } else { bisect_crossing(sw, &b1, &pts[j - 1].cycle, &pts[j].cycle, bound) };
    } else {
        // 2: beyond the stated range toward the boundary, for where the bound stops holding
        let mut spec2 = BranchSpec::psi(a, edge, boundary + if left { -1e-3 } else { 1e-3 }).starting(StartFrom::LowAFormula);
        spec2.options.max_period = 20.0 * pts.last().map(|p| p.cycle.period).unwrap_or(1.0);
        if let Ok(b2) = continue_swimmer(sw, &spec2) {
            *seconds += b2.seconds;
            let p2 = &b2.branch.points;
            let e2: Vec<f64> = p2.iter().map(|p| formula_error(sw, a, p.cycle.param, p.cycle.period)).collect();
            if let Some(j) = e2.iter().position(|&e| e >= bound).filter(|&j| j > 0) {
                crossing = bisect_crossing(sw, &b2, &p2[j - 1].cycle, &p2[j].cycle, bound);
            }
        }
    }
    let verdict = bound_verdict(max_e, int_err, bound);
    let range = if left { [outer, edge] } else { [edge, outer] };
    Ok(BoundSide {
        side: if left { "left" } else { "right" },
        stated_range: range,
        stated_margin: margin,
        points: pts.len(),
        max_rel_error: max_e,
        max_at_psi: pts[imax].cycle.param,
        integration_error: int_err,
        margin_needed: crossing.map(|c| (c - boundary).abs()),
        crossing_psi: crossing,
        verdict,
    })
}

/// `low-a/paper-error-bounds` at the paper's a = `a` (one of
/// [`PAPER_BOUNDS`]): ψ-branches from ψ = 0.02 and from π − 0.02 to the
/// inner ends of the stated ranges (the ends ψ = 0 and π are singular for
/// the parametrisation of (sysQ) by ψ ∈ (0, π); the error there tends to
/// that of a uniform rotation, 0).
pub fn paper_bound_check(sw: &Swimmer, a: f64) -> Result<BoundCheck, OrbitError> {
    let &(_, bound, lm, rm) = PAPER_BOUNDS
        .iter()
        .find(|b| (b.0 - a).abs() < 1e-12)
        .ok_or_else(|| OrbitError::Options(format!("a = {a} is not one of the paper's 10⁻³, 0.0159, 0.0208")))?;
    let mut seconds = 0.0;
    let sides = vec![bound_side(sw, a, bound, lm, true, &mut seconds)?, bound_side(sw, a, bound, rm, false, &mut seconds)?];
    let verdict = if sides.iter().any(|s| s.verdict == Verdict::Refuted) {
        Verdict::Refuted
    } else if sides.iter().all(|s| s.verdict == Verdict::Confirmed) {
        Verdict::Confirmed
    } else {
        Verdict::Inconclusive
    };
    Ok(BoundCheck { a, bound, sides, verdict, seconds })
}

// ------------------------------------------------------------ order in a

/// `low-a/period` along an a-branch at fixed ψ.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct OrderCheck {
    /// ψ.
    pub psi: f64,
    /// a range fitted.
    pub a_range: [f64; 2],
    /// Points fitted.
    pub points: usize,
    /// (a, relative error) of every branch point.
    pub errors: Vec<[f64; 2]>,
    /// Fit of error ≈ C aᵠ on a ≤ `a_max_fit`.
    pub fit: Option<PowerFit>,
    /// Largest a in the fit.
    pub a_max_fit: f64,
    /// Claimed order.
    pub claimed: f64,
    /// Verdict, by the engine's rule for the asymptotic study of
    /// `low-a/period` ([`crate::claims::engine::judge_measurements`]).
    pub verdict: Verdict,
    /// Why, with the fitted orders.
    pub reason: String,
}

/// The relative error of (periodlowa) along an a-branch at ψ from
/// `a_from` to `a_to`; the order is fitted on a ≤ `a_max_fit` (the small-a
/// regime).
pub fn period_order_check(sw: &Swimmer, psi: f64, a_from: f64, a_to: f64, a_max_fit: f64) -> Result<OrderCheck, OrbitError> {
    let spec = BranchSpec::a(psi, a_from, a_to).starting(StartFrom::LowAFormula);
    let b = continue_swimmer(sw, &spec)?;
    let errors: Vec<[f64; 2]> = b
        .branch
        .points
        .iter()
        .map(|p| {
            let a = p.cycle.param.exp();
            [a, formula_error(sw, a, psi, p.cycle.period)]
        })
        .collect();
    let kind = PERIOD_INFO.kind;
    let mut measurements = Vec::new();
    for p in b.branch.points.iter().filter(|p| p.cycle.param.exp() <= a_max_fit * (1.0 + 1e-12)) {
        let a = p.cycle.param.exp();
        let period = Params::<f64>::new(a, psi).map(|pr| period_formula(&sw.d, &pr)).map_err(|e| OrbitError::Options(e.to_string()))?;
        let (_, integration_error) = error_with_integration_error(sw, &b, p)?;
        measurements.push(ExternalMeasurement {
            a,
            psi,
            param: a,
            predicted: vec![period],
            measured: vec![p.cycle.period],
            integration_error,
            source: "continuation",
        });
    }
    let (verdict, reason, fit) = judge_measurements(&kind, &measurements);
    let claimed = kind.claimed_order().unwrap_or(f64::NAN);
    let lo = measurements.iter().map(|m| m.a).fold(f64::INFINITY, f64::min);
    let hi = measurements.iter().map(|m| m.a).fold(f64::NEG_INFINITY, f64::max);
    Ok(OrderCheck { psi, a_range: [lo, hi], points: measurements.len(), errors, fit, a_max_fit, claimed, verdict, reason })
}

// ------------------------------------------------------ infinite period

/// `low-a/infinite-period` at the end of a ψ-branch.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ExponentCheck {
    /// a.
    pub a: f64,
    /// The boundary of the formula, π/2 ∓ ι.
    pub boundary_formula: f64,
    /// The fitted boundary ψ_c at this a.
    pub psi_c: f64,
    /// ψ_c − (π/2 ∓ ι).
    pub boundary_shift: f64,
    /// Fitted exponent of T ≈ C |ψ − ψ_c|^γ.
    pub exponent: f64,
    /// Its standard error.
    pub stderr: f64,
    /// RMS residual of ln T.
    pub residual: f64,
    /// Points fitted (T above `t_min`).
    pub points: usize,
    /// Smallest period fitted.
    pub t_min: f64,
    /// Largest period reached.
    pub t_max: f64,
    /// Range of |ψ − ψ_c| fitted.
    pub delta_range: [f64; 2],
    /// Claimed exponent.
    pub claimed: f64,
    /// Verdict, by the engine's rule for the exponent study of
    /// `low-a/infinite-period` on T against |ψ − ψ_c|
    /// ([`crate::claims::engine::judge_measurements`]).
    pub verdict: Verdict,
    /// Why, with the fitted exponents.
    pub reason: String,
}

/// Fits ln T = c + γ ln |ψ − ψ_c| with ψ_c chosen (golden section) to
/// minimise the residual, ψ_c beyond the last point on the side of `dir`.
fn fit_with_unknown_end(psis: &[f64], ts: &[f64], dir: f64) -> Option<(f64, crate::fit::LineFit)> {
    let last = *psis.last()?;
    let span = (psis[0] - last).abs();
    let resid = |pc: f64| -> f64 {
        let x: Vec<f64> = psis.iter().map(|p| (p - pc).abs().ln()).collect();
        let y: Vec<f64> = ts.iter().map(|t| t.ln()).collect();
        line(&x, &y).map(|f| f.residual).unwrap_or(f64::INFINITY)
    };
    // ψ_c = last + dir·e^u, u over a wide log range: golden section on a grid's best
    let us: Vec<f64> = (0..200)
        .map(|k| (span * 1e-14).max(1e-300).ln() + k as f64 * ((span * 10.0).ln() - (span * 1e-14).max(1e-300).ln()) / 199.0)
        .collect();
    let (mut best_u, mut best_r) = (us[0], f64::INFINITY);
    for &u in &us {
        let r = resid(last + dir * u.exp());
        if r < best_r {
            best_r = r;
            best_u = u;
        }
    }
    let step = us[1] - us[0];
    let (mut lo, mut hi) = (best_u - step, best_u + step);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..80 {
        let m1 = hi - g * (hi - lo);
        let m2 = lo + g * (hi - lo);
        if resid(last + dir * m1.exp()) < resid(last + dir * m2.exp()) {
            hi = m2;
        } else {
            lo = m1;
        }
    }
    let pc = last + dir * (0.5 * (lo + hi)).exp();
    let x: Vec<f64> = psis.iter().map(|p| (p - pc).abs().ln()).collect();
    let y: Vec<f64> = ts.iter().map(|t| t.ln()).collect();
    Some((pc, line(&x, &y)?))
}

/// The growth of T toward the regime boundary at Mason number `a`: a
/// ψ-branch from `psi_from` toward π/2 ∓ ι (`left`: from below) until T
/// passes `stop_factor` times the period of (periodlowa) at `psi_from`; the points with T
/// at least `fit_factor` times that period are fitted with ψ_c free
/// (δψ ∝ T^(−2) for the claimed law, so factors 4 and 60 span two and a
/// half decades of δψ).
pub fn infinite_period_check(
    sw: &Swimmer,
    a: f64,
    psi_from: f64,
    left: bool,
    fit_factor: f64,
    stop_factor: f64,
) -> Result<ExponentCheck, OrbitError> {
    let t0 = super::start::from_low_a_formula(sw, a, psi_from)?.1;
    let (t_min, t_stop) = (fit_factor * t0, stop_factor * t0);
    let boundary = if left { FRAC_PI_2 - sw.d.iota } else { FRAC_PI_2 + sw.d.iota };
    let target = if left { boundary + 0.05 } else { boundary - 0.05 };
    let mut spec = BranchSpec::psi(a, psi_from, target).starting(StartFrom::LowAFormula);
    spec.options.max_period = t_stop;
    let b = continue_swimmer(sw, &spec)?;
    let pts: Vec<(f64, f64)> =
        b.branch.points.iter().filter(|p| p.cycle.period >= t_min).map(|p| (p.cycle.param, p.cycle.period)).collect();
    let t_max = b.branch.points.iter().map(|p| p.cycle.period).fold(0.0, f64::max);
    let kind = INF_INFO.kind;
    let claimed = kind.claimed_order().unwrap_or(f64::NAN);
    let mk = |verdict, reason: String, psi_c: f64, exponent, stderr, residual, dr| ExponentCheck {
        a,
        boundary_formula: boundary,
        psi_c,
        boundary_shift: psi_c - boundary,
        exponent,
        stderr,
        residual,
        points: pts.len(),
        t_min,
        t_max,
        delta_range: dr,
        claimed,
        verdict,
        reason,
    };
    if pts.len() < 4 {
        let why = format!("only {} points with T ≥ {t_min:.3e}, at least 4 needed", pts.len());
        return Ok(mk(Verdict::Inconclusive, why, f64::NAN, f64::NAN, f64::NAN, f64::NAN, [f64::NAN; 2]));
    }
    let psis: Vec<f64> = pts.iter().map(|p| p.0).collect();
    let ts: Vec<f64> = pts.iter().map(|p| p.1).collect();
    let dir = if left { 1.0 } else { -1.0 };
    let Some((pc, fit)) = fit_with_unknown_end(&psis, &ts, dir) else {
        let why = "the fit of ln T against ln |ψ − ψ_c| failed".to_string();
        return Ok(mk(Verdict::Inconclusive, why, f64::NAN, f64::NAN, f64::NAN, f64::NAN, [f64::NAN; 2]));
    };
    let ds: Vec<f64> = psis.iter().map(|p| (p - pc).abs()).collect();
    let dr = [ds.iter().copied().fold(f64::INFINITY, f64::min), ds.iter().copied().fold(0.0, f64::max)];
    // T against the distance to the located end, judged by the engine; the
    // prediction beside each T is (periodlowa) at its ψ, as in the claim's
    // own study, and the integration error of T the cycle's closure
    // tolerance relative to it (its period is corrected by Newton's method)
    let measurements: Vec<ExternalMeasurement> = pts
        .iter()
        .zip(&ds)
        .map(|(&(psi, t), &d)| ExternalMeasurement {
            a,
            psi,
            param: d,
            predicted: vec![Params::<f64>::new(a, psi).map(|pr| period_formula(&sw.d, &pr)).unwrap_or(f64::NAN)],
            measured: vec![t],
            integration_error: CYCLE_CLOSURE_TOL * t,
            source: "continuation",
        })
        .collect();
    let (verdict, reason, _) = judge_measurements(&kind, &measurements);
    Ok(mk(verdict, reason, pc, fit.slope, fit.slope_stderr, fit.residual, dr))
}

