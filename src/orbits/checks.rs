//! Checks made along whole branches.
//!
//! * [`closure_check`]: every point is a cycle to working precision (its
//!   closure residual) and passes the trivial-multiplier gate.
//! * [`direct_check`]: where the cycle is stable, direct integration from
//!   Q(0) = I (the period finder) finds the same period, and the point it
//!   stops on closes with the branch's period.
//! * [`paper_bound_check`]: `low-a/paper-error-bounds` (sec-dni) on the
//!   stated ψ ranges, from ψ-branches: the largest relative error of
//!   (periodlowa) against the branch's period, and where the error crosses
//!   the bound.
//! * [`period_order_check`]: `low-a/period` (periodlowa) along an a-branch:
//!   the order of the relative error in a.
//! * [`infinite_period_check`]: `low-a/infinite-period` (sec-lowa): the
//!   exponent of T near the end of a ψ-branch at the regime boundary.
//! * [`symmetry_check`]: the time-reversal partner of every point of a
//!   branch is a cycle of the other family, with inverted multipliers.
//!
//! Each result carries its numbers and a verdict. The claims' verdicts (the
//! order of (periodlowa), the exponent of T, the paper's bound) are the
//! engine's: the branch's measurements are handed to
//! [`crate::claims::engine::judge_measurements`] and
//! [`crate::claims::engine::bound_verdict`], the rules every study of
//! `magswim verify` is judged by. Closure, direct integration and symmetry
//! are checks of the continuation itself, against the thresholds in
//! [`crate::tolerances`].

use std::f64::consts::{FRAC_PI_2, PI};

use super::branch::{BranchSpec, StartFrom, SwimmerBranch, continue_swimmer};
use super::continuation::{BranchPoint, correct_cycle};
use super::error::OrbitError;
use super::problem::CycleProblem;
use super::shooting::{Cycle, NewtonOptions, difference, displace, suggested_segments};
use super::swimmer_cycles::SwimmerCycles;
use super::start::partner;
use crate::claims::engine::{ExternalMeasurement, Verdict, bound_verdict, judge_measurements};
use crate::claims::low_a::{INF_INFO, PERIOD_INFO};
use crate::paper::low_a::period_formula;
use crate::paper::numerics::PAPER_BOUNDS;
use crate::dynamics::Params;
use crate::fit::{PowerFit, line};
use crate::linalg::Mat3;
use crate::period::rotation_distance;
use crate::swimmer::Swimmer;
use crate::tolerances::{
    BRANCH_DIRECT_CLOSURE, BRANCH_DIRECT_PERIOD_REL, CYCLE_CLOSURE_TOL, FLOQUET_TRIVIAL_GATE, SHOOTING_SEGMENT_GROWTH,
    SYMMETRY_LN_MULTIPLIER_TOL,
};

/// The relative error of (periodlowa) against a period T at (a, ψ).
pub fn formula_error(sw: &Swimmer, a: f64, psi: f64, t: f64) -> f64 {
    match Params::<f64>::new(a, psi) {
        Ok(p) => ((period_formula(&sw.d, &p) - t) / t).abs(),
        Err(_) => f64::NAN,
    }
}

// ------------------------------------------------------------ closure

/// Closure and gate along a branch.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ClosureCheck {
    /// Points.
    pub points: usize,
    /// Range of the continued parameter (ψ or a).
    pub range: [f64; 2],
    /// Largest closure residual (rad).
    pub max_closure: f64,
    /// Largest |μ₁ − 1|.
    pub max_trivial_deviation: f64,
    /// The closure threshold.
    pub closure_tol: f64,
    /// The gate.
    pub gate: f64,
    /// Verdict.
    pub verdict: Verdict,
}

/// Every point a cycle to working precision, and the gate.
pub fn closure_check(b: &SwimmerBranch) -> ClosureCheck {
    let ps: Vec<f64> = b.branch.points.iter().map(|p| b.user_param(p.cycle.param)).collect();
    let lo = ps.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = ps.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mc = b.branch.max_closure();
    let md = b.branch.max_trivial_deviation();
    let ok = mc <= CYCLE_CLOSURE_TOL && md <= FLOQUET_TRIVIAL_GATE && !b.branch.points.is_empty();
    ClosureCheck {
        points: ps.len(),
        range: [lo, hi],
        max_closure: mc,
        max_trivial_deviation: md,
        closure_tol: CYCLE_CLOSURE_TOL,
        gate: FLOQUET_TRIVIAL_GATE,
        verdict: if ok { Verdict::Confirmed } else { Verdict::Refuted },
    }
}

// ----------------------------------------------------- direct integration

/// One comparison with direct integration.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct DirectRow {
    /// ψ.
    pub psi: f64,
    /// a.
    pub a: f64,
    /// The branch's period.
    pub period_branch: f64,
    /// The period finder's.
    pub period_direct: f64,
    /// |T_direct − T_branch| / T_branch.
    pub rel_diff: f64,
    /// The period finder's point, flowed for T_branch: rotation angle to itself.
    pub closure_of_direct_point: f64,
}

/// Direct integration at stable points of a branch.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct DirectCheck {
    /// The comparisons.
    pub rows: Vec<DirectRow>,
    /// Largest relative period difference.
    pub max_rel_diff: f64,
    /// Largest closure of the direct points.
    pub max_closure: f64,
    /// Verdict.
    pub verdict: Verdict,
}

/// Compares up to `n` stable points (evenly spaced along the branch) with
/// the period finder run from Q(0) = I at DOP853 tolerance 10⁻¹².
pub fn direct_check(sw: &Swimmer, b: &SwimmerBranch, n: usize) -> Result<DirectCheck, OrbitError> {
    let stable: Vec<&BranchPoint<Mat3<f64>>> = b.branch.points.iter().filter(|p| p.floquet.stable).collect();
    let picks: Vec<&BranchPoint<Mat3<f64>>> = if stable.len() <= n || n < 2 {
        stable.iter().take(n.max(1)).copied().collect()
    } else {
        (0..n).map(|k| stable[k * (stable.len() - 1) / (n - 1)]).collect()
    };
    let mut rows = Vec::new();
    for p in picks {
        let (psi, a) = b.psi_a(p.cycle.param);
        let (q, t) = super::start::from_direct_integration(sw, a, psi, 1e-12, Some(40.0 * p.cycle.period + 1e3))?;
        let prob = b.problem.with_param(p.cycle.param)?;
        let end = prob.flow(&q, p.cycle.period)?.end;
        rows.push(DirectRow {
            psi,
            a,
            period_branch: p.cycle.period,
            period_direct: t,
            rel_diff: ((t - p.cycle.period) / p.cycle.period).abs(),
            closure_of_direct_point: rotation_distance(&end, &q),
        });
    }
    let max_rel_diff = rows.iter().map(|r| r.rel_diff).fold(0.0, f64::max);
    let max_closure = rows.iter().map(|r| r.closure_of_direct_point).fold(0.0, f64::max);
    let verdict = if rows.is_empty() {
        Verdict::Inconclusive
    } else if max_rel_diff <= BRANCH_DIRECT_PERIOD_REL && max_closure <= BRANCH_DIRECT_CLOSURE {
        Verdict::Confirmed
    } else {
        Verdict::Refuted
    };
    Ok(DirectCheck { rows, max_rel_diff, max_closure, verdict })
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

// --------------------------------------------------------------- symmetry

/// One point and its time-reversal partner.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SymmetryRow {
    /// ψ.
    pub psi: f64,
    /// a.
    pub a: f64,
    /// Period.
    pub period: f64,
    /// Shooting segments of the partner.
    pub segments: usize,
    /// Closure residual of the mapped partner before any correction (rad).
    pub mapped_closure: f64,
    /// Largest chart distance between the mapped and the corrected partner.
    pub correction: f64,
    /// |T_partner − T| after correction.
    pub period_change: f64,
    /// ln |μ| of the branch point's non-trivial multipliers.
    pub ln_moduli: Vec<f64>,
    /// ln |μ̃| of the partner's.
    pub partner_ln_moduli: Vec<f64>,
    /// max |ln|μ̃ᵢ| + ln|μ_σ(i)|| over the non-trivial multipliers.
    pub ln_mismatch: f64,
    /// Stability of the point and of its partner.
    pub stable: [bool; 2],
    /// Lift signs of the point and its partner.
    pub lift: [i8; 2],
    /// The partner's |μ₁ − 1|.
    pub partner_trivial_deviation: f64,
}

/// The symmetry along a branch.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SymmetryCheck {
    /// Per point.
    pub rows: Vec<SymmetryRow>,
    /// Largest multiplier mismatch.
    pub max_ln_mismatch: f64,
    /// Largest correction.
    pub max_correction: f64,
    /// Verdict.
    pub verdict: Verdict,
}

/// Maps up to `n` points of `b` (evenly spaced) to their partners
/// ([`partner`]), on as many segments as the multipliers ask
/// ([`suggested_segments`]), corrects each at its parameter, and compares
/// the multipliers with the inverses.
pub fn symmetry_check(b: &SwimmerBranch, n: usize) -> Result<SymmetryCheck, OrbitError> {
    let pts = &b.branch.points;
    let picks: Vec<usize> = if pts.len() <= n || n < 2 {
        (0..pts.len().min(n.max(1))).collect()
    } else {
        (0..n).map(|k| k * (pts.len() - 1) / (n - 1)).collect()
    };
    let mut rows = Vec::new();
    for i in picks {
        let p = &pts[i];
        let (psi, a) = b.psi_a(p.cycle.param);
        let prob = b.problem.with_param(p.cycle.param)?;
        let m = suggested_segments(&p.floquet, SHOOTING_SEGMENT_GROWTH).max(p.cycle.points.len()).min(256);
        let mapped = partner(&prob, &p.cycle, m)?;
        let ev0 = super::shooting::evaluate(&prob, &mapped)?;
        let c = correct_cycle(&prob, mapped.clone(), &NewtonOptions::default())?;
        let correction = mapped.points.iter().zip(&c.cycle.points).map(|(x, y)| rotation_distance(x, y)).fold(0.0, f64::max);
        let f2 = c.eval.floquet();
        let mut own: Vec<f64> = p.floquet.ln_moduli[1..].to_vec();
        let mut inv: Vec<f64> = f2.ln_moduli[1..].iter().map(|l| -l).collect();
        own.sort_by(f64::total_cmp);
        inv.sort_by(f64::total_cmp);
        let mismatch = own.iter().zip(&inv).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
        rows.push(SymmetryRow {
            psi,
            a,
            period: p.cycle.period,
            segments: m,
            mapped_closure: ev0.closure,
            correction,
            period_change: (c.cycle.period - p.cycle.period).abs(),
            ln_moduli: p.floquet.ln_moduli[1..].to_vec(),
            partner_ln_moduli: f2.ln_moduli[1..].to_vec(),
            ln_mismatch: mismatch,
            stable: [p.floquet.stable, f2.stable],
            lift: [p.lift, c.eval.lift],
            partner_trivial_deviation: f2.trivial_deviation,
        });
    }
    let max_ln_mismatch = rows.iter().map(|r| r.ln_mismatch).fold(0.0, f64::max);
    let max_correction = rows.iter().map(|r| r.correction).fold(0.0, f64::max);
    let resolved = pts.iter().all(|p| p.floquet.resolved);
    let ok = max_ln_mismatch <= SYMMETRY_LN_MULTIPLIER_TOL
        && rows.iter().all(|r| r.lift[0] == r.lift[1] && r.partner_trivial_deviation <= FLOQUET_TRIVIAL_GATE);
    let verdict = if rows.is_empty() || !resolved {
        Verdict::Inconclusive
    } else if ok {
        Verdict::Confirmed
    } else {
        Verdict::Refuted
    };
    Ok(SymmetryCheck { rows, max_ln_mismatch, max_correction, verdict })
}

// --------------------------------------------------------------- families

/// The two families are one another's partners: at (a, ψ) where family A
/// (continued from its stable cycles at small ψ) is unstable, the stable
/// cycle that direct integration finds is A's time-reversal partner.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct FamiliesCheck {
    /// a.
    pub a: f64,
    /// ψ.
    pub psi: f64,
    /// Period of family A's cycle (continued from ψ = `psi_from`).
    pub period_a: f64,
    /// Period of the cycle found by direct integration (corrected).
    pub period_direct: f64,
    /// |T_direct − T_A| / T_A.
    pub rel_diff: f64,
    /// Rotation distance from the direct cycle's point, mapped by R₂(π), to
    /// family A's orbit: 0 when the direct cycle is A's partner.
    pub distance: f64,
    /// ln |μ| of A's non-trivial multipliers.
    pub ln_moduli_a: Vec<f64>,
    /// ln |μ| of the direct cycle's.
    pub ln_moduli_direct: Vec<f64>,
    /// max |ln|μ_direct| + ln|μ_A|| (sorted).
    pub ln_mismatch: f64,
    /// Verdict.
    pub verdict: Verdict,
}

/// The rotation distance from `q` to the orbit of the cycle `c`: sampled at
/// `n` points per segment, then refined by golden section in time.
pub fn distance_to_orbit(prob: &SwimmerCycles, c: &Cycle<Mat3<f64>>, q: &Mat3<f64>, n: usize) -> Result<f64, OrbitError> {
    let m = c.points.len();
    let dt = c.period / (m * n) as f64;
    let mut best = (f64::INFINITY, 0usize, 0usize);
    for (i, x) in c.points.iter().enumerate() {
        let mut y = x.clone();
        for k in 0..n {
            let d = rotation_distance(&y, q);
            if d < best.0 {
                best = (d, i, k);
            }
            y = prob.flow(&y, dt)?.end;
        }
    }
    let (_, i, k) = best;
    let base = &c.points[i];
    let dist_at = |t: f64| -> Result<f64, OrbitError> {
        if t <= 0.0 { Ok(rotation_distance(base, q)) } else { Ok(rotation_distance(&prob.flow(base, t)?.end, q)) }
    };
    let t0 = k as f64 * dt;
    let (mut lo, mut hi) = ((t0 - dt).max(0.0), t0 + dt);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..60 {
        let m1 = hi - g * (hi - lo);
        let m2 = lo + g * (hi - lo);
        if dist_at(m1)? < dist_at(m2)? {
            hi = m2;
        } else {
            lo = m1;
        }
    }
    Ok(dist_at(0.5 * (lo + hi))?.min(best.0))
}

/// Family A from direct integration at (a, `psi_from`) continued to ψ,
/// against the stable cycle that direct integration finds at (a, ψ).
pub fn families_check(sw: &Swimmer, a: f64, psi_from: f64, psi: f64) -> Result<FamiliesCheck, OrbitError> {
    let b = continue_swimmer(sw, &BranchSpec::psi(a, psi_from, psi))?;
    let pa = b.branch.points.last().ok_or_else(|| OrbitError::Start("empty branch".into()))?;
    if (pa.cycle.param - psi).abs() > 1e-12 {
        return Err(OrbitError::Start(format!("family A did not reach ψ = {psi}: {}", b.termination_text())));
    }
    let prob = b.problem.with_param(psi)?;
    let (q, t) = super::start::from_direct_integration(sw, a, psi, 1e-12, None)?;
    let guess = super::shooting::cycle_from_trajectory(&prob, &q, t, pa.cycle.points.len())?;
    let cd = correct_cycle(&prob, guess, &NewtonOptions::default())?;
    let fd = cd.eval.floquet();
    let mapped = crate::dynamics::time_reversal_partner(&cd.cycle.points[0]);
    let distance = distance_to_orbit(&prob, &pa.cycle, &mapped, 400)?;
    let mut la: Vec<f64> = pa.floquet.ln_moduli[1..].iter().map(|l| -l).collect();
    let mut ld: Vec<f64> = fd.ln_moduli[1..].to_vec();
    la.sort_by(f64::total_cmp);
    ld.sort_by(f64::total_cmp);
    let ln_mismatch = la.iter().zip(&ld).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    let rel_diff = ((cd.cycle.period - pa.cycle.period) / pa.cycle.period).abs();
    let ok = rel_diff <= BRANCH_DIRECT_PERIOD_REL && distance <= BRANCH_DIRECT_CLOSURE && ln_mismatch <= SYMMETRY_LN_MULTIPLIER_TOL;
    Ok(FamiliesCheck {
        a,
        psi,
        period_a: pa.cycle.period,
        period_direct: cd.cycle.period,
        rel_diff,
        distance,
        ln_moduli_a: pa.floquet.ln_moduli[1..].to_vec(),
        ln_moduli_direct: fd.ln_moduli[1..].to_vec(),
        ln_mismatch,
        verdict: if ok { Verdict::Confirmed } else { Verdict::Refuted },
    })
}

// ----------------------------------------------------------------- report

/// Every branch check of this module on the paper's helix, with timings.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct BranchReport {
    /// The ψ-branch at a = 0.0159 over its right range, ψ ∈ \[2.80, 3.12\].
    pub closure_0159: ClosureCheck,
    /// Direct integration at five of its points.
    pub direct_0159: DirectCheck,
    /// The symmetry at five of its points.
    pub symmetry_0159: SymmetryCheck,
    /// The mirror symmetry ψ ↦ π − ψ at five of its points.
    pub mirror_0159: MirrorCheck,
    /// `low-a/paper-error-bounds` at a = 10⁻³, 0.0159, 0.0208.
    pub bounds: Vec<BoundCheck>,
    /// `low-a/period` along a-branches at ψ = 0.2 and 2.95, a ∈ \[10⁻³, 0.0208\].
    pub orders: Vec<OrderCheck>,
    /// `low-a/infinite-period` at a = 0.0159 (both sides) and a = 10⁻³.
    pub exponents: Vec<ExponentCheck>,
    /// The families are one another's partners, at three points.
    pub families: Vec<FamiliesCheck>,
    /// Seconds per part.
    pub seconds: Vec<(String, f64)>,
}

/// Runs every check (about two minutes on one core).
pub fn report(sw: &Swimmer) -> Result<BranchReport, OrbitError> {
    let mut seconds = Vec::new();
    let mut clock = std::time::Instant::now();
    let mut lap = |name: &str, seconds: &mut Vec<(String, f64)>| {
        seconds.push((name.to_string(), clock.elapsed().as_secs_f64()));
        clock = std::time::Instant::now();
    };
    let b = continue_swimmer(sw, &BranchSpec::psi(0.0159, PI - 0.02, 2.80).starting(StartFrom::LowAFormula))?;
    let closure_0159 = closure_check(&b);
    lap("branch a = 0.0159", &mut seconds);
    let direct_0159 = direct_check(sw, &b, 5)?;
    lap("direct integration", &mut seconds);
    let symmetry_0159 = symmetry_check(&b, 5)?;
    lap("symmetry", &mut seconds);
    let mirror_0159 = mirror_check(sw, &b, 5)?;
    lap("mirror", &mut seconds);
    let bounds = PAPER_BOUNDS.iter().map(|b| paper_bound_check(sw, b.0)).collect::<Result<Vec<_>, _>>()?;
    lap("paper bounds", &mut seconds);
    let a_max = crate::tolerances::REGIME_FACTOR * sw.d.sigma2.min(sw.d.sigma1);
    let orders = vec![period_order_check(sw, 0.2, 1e-3, 0.0208, a_max)?, period_order_check(sw, 2.95, 1e-3, 0.0208, a_max)?];
    lap("order in a", &mut seconds);
    let exponents = vec![
        infinite_period_check(sw, 0.0159, 0.3, true, 4.0, 60.0)?,
        infinite_period_check(sw, 0.0159, PI - 0.3, false, 4.0, 60.0)?,
        infinite_period_check(sw, 1e-3, 0.3, true, 4.0, 60.0)?,
    ];
    lap("infinite period", &mut seconds);
    let families = vec![families_check(sw, 0.3, 0.3, 2.9)?, families_check(sw, 1.0, 0.3, 2.5)?, families_check(sw, 0.25, 0.3, 2.0)?];
    lap("families", &mut seconds);
    Ok(BranchReport { closure_0159, direct_0159, symmetry_0159, mirror_0159, bounds, orders, exponents, families, seconds })
}

// ----------------------------------------------------------------- mirror

/// A mirror symmetry of a swimmer: S, the rotation by π about a unit axis n
/// ⊥ m that is an eigenvector of M₂₂, satisfies S P Sᵀ = −P, and then
/// Q(t) ↦ S Q(t) R₃(π) maps solutions of (sysQ) at ψ onto solutions at
/// π − ψ, forward in time (derivations/orbits-mirror-symmetry.md). Returns
/// n and ‖S P Sᵀ + P‖/‖P‖ when the swimmer has such an axis.
pub fn mirror_axis(sw: &Swimmer) -> Option<(crate::linalg::Vec3<f64>, f64)> {
    let m22 = crate::linalg::na::mat3(&sw.d.m22);
    let eig = m22.symmetric_eigen();
    let m = crate::linalg::na::vec3(&sw.d.moment);
    let p = crate::linalg::na::mat3(&sw.d.p);
    let mut best: Option<(crate::linalg::Vec3<f64>, f64)> = None;
    for k in 0..3 {
        let n = eig.eigenvectors.column(k).into_owned();
        if n.dot(&m).abs() > 1e-9 {
            continue;
        }
        let s = nalgebra::Matrix3::identity() * -1.0 + n * n.transpose() * 2.0;
        let r = (s * p * s.transpose() + p).norm() / p.norm();
        if best.as_ref().is_none_or(|b| r < b.1) {
            best = Some((crate::linalg::na::from_vec3(&n), r));
        }
    }
    best
}

/// One point of a ψ-branch and its mirror image at π − ψ.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct MirrorRow {
    /// ψ of the point.
    pub psi: f64,
    /// a.
    pub a: f64,
    /// Period.
    pub period: f64,
    /// Closure of the mirrored cycle S Xᵢ R₃(π) at π − ψ, uncorrected.
    pub mapped_closure: f64,
    /// ln |μ| of the point's non-trivial multipliers.
    pub ln_moduli: Vec<f64>,
    /// ln |μ| of the mirrored cycle's.
    pub mirror_ln_moduli: Vec<f64>,
    /// max difference (sorted).
    pub ln_mismatch: f64,
}

/// The mirror symmetry along a ψ-branch.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct MirrorCheck {
    /// The axis n (body frame).
    pub axis: [f64; 3],
    /// ‖S P Sᵀ + P‖/‖P‖.
    pub algebraic_residual: f64,
    /// Per point.
    pub rows: Vec<MirrorRow>,
    /// Largest mapped closure.
    pub max_closure: f64,
    /// Largest multiplier mismatch.
    pub max_ln_mismatch: f64,
    /// Verdict (inconclusive when the swimmer has no mirror axis).
    pub verdict: Verdict,
}

/// Maps up to `n` points of the ψ-branch `b` by Q ↦ S Q R₃(π) to π − ψ and
/// checks that they are cycles there with the same multipliers.
pub fn mirror_check(sw: &Swimmer, b: &SwimmerBranch, n: usize) -> Result<MirrorCheck, OrbitError> {
    let Some((axis, res)) = mirror_axis(sw) else {
        return Ok(MirrorCheck {
            axis: [f64::NAN; 3],
            algebraic_residual: f64::NAN,
            rows: vec![],
            max_closure: f64::NAN,
            max_ln_mismatch: f64::NAN,
            verdict: Verdict::Inconclusive,
        });
    };
    if b.problem.param != super::swimmer_cycles::SwimmerParam::Psi {
        return Err(OrbitError::Options("the mirror check needs a ψ-branch".into()));
    }
    let s = {
        let nn = crate::linalg::na::vec3(&axis);
        crate::linalg::na::from_mat3(&(nalgebra::Matrix3::identity() * -1.0 + nn * nn.transpose() * 2.0))
    };
    let r3 = Mat3::rot3(&PI);
    let pts = &b.branch.points;
    let picks: Vec<usize> = if pts.len() <= n || n < 2 {
        (0..pts.len().min(n.max(1))).collect()
    } else {
        (0..n).map(|k| k * (pts.len() - 1) / (n - 1)).collect()
    };
    let mut rows = Vec::new();
    for i in picks {
        let p = &pts[i];
        let mirrored = Cycle {
            points: p.cycle.points.iter().map(|x| s.mul_mat(x).mul_mat(&r3)).collect(),
            period: p.cycle.period,
            param: PI - p.cycle.param,
        };
        let prob = b.problem.with_param(mirrored.param)?;
        let ev = super::shooting::evaluate(&prob, &mirrored)?;
        let f = ev.floquet();
        let mut own = p.floquet.ln_moduli[1..].to_vec();
        let mut mir = f.ln_moduli[1..].to_vec();
        own.sort_by(f64::total_cmp);
        mir.sort_by(f64::total_cmp);
        let ln_mismatch = own.iter().zip(&mir).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
        rows.push(MirrorRow {
            psi: p.cycle.param,
            a: b.problem.a,
            period: p.cycle.period,
            mapped_closure: ev.closure,
            ln_moduli: p.floquet.ln_moduli[1..].to_vec(),
            mirror_ln_moduli: f.ln_moduli[1..].to_vec(),
            ln_mismatch,
        });
    }
    let max_closure = rows.iter().map(|r| r.mapped_closure).fold(0.0, f64::max);
    let max_ln_mismatch = rows.iter().map(|r| r.ln_mismatch).fold(0.0, f64::max);
    let ok = res < 1e-12 && max_closure <= 10.0 * CYCLE_CLOSURE_TOL && max_ln_mismatch <= SYMMETRY_LN_MULTIPLIER_TOL;
    Ok(MirrorCheck {
        axis: axis.0,
        algebraic_residual: res,
        rows,
        max_closure,
        max_ln_mismatch,
        verdict: if ok { Verdict::Confirmed } else { Verdict::Refuted },
    })
}
