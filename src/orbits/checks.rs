//! Checks made along whole branches.
//!
//! * [`closure_check`]: every point is a cycle to working precision (its
//!   closure residual) and passes the trivial-multiplier gate.
//! * [`direct_check`]: where the cycle is stable, direct integration from
//!   Q(0) = I (the period finder) finds the same period, and the point it
//!   stops on closes with the branch's period.
//! * the low-a claims along branches ([`super::claim_checks`], re-exported
//!   here): the paper's bounds, the order of (periodlowa) in a, the
//!   exponent of T at the regime boundary.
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

use std::f64::consts::PI;

use super::branch::{BranchSpec, StartFrom, SwimmerBranch, continue_swimmer};
use super::continuation::{BranchPoint, correct_cycle};
use super::error::OrbitError;
use super::problem::CycleProblem;
use super::shooting::{Cycle, NewtonOptions, suggested_segments};
use super::swimmer_cycles::SwimmerCycles;
use super::start::partner;
use crate::claims::engine::Verdict;
use crate::paper::numerics::PAPER_BOUNDS;
use crate::linalg::Mat3;
use crate::period::rotation_distance;
use crate::swimmer::Swimmer;
use crate::tolerances::{
    BRANCH_DIRECT_CLOSURE, BRANCH_DIRECT_PERIOD_REL, CYCLE_CLOSURE_TOL, FLOQUET_TRIVIAL_GATE, SHOOTING_SEGMENT_GROWTH,
    SYMMETRY_LN_MULTIPLIER_TOL,
};

pub use super::claim_checks::{
    BoundCheck, BoundSide, ExponentCheck, OrderCheck, formula_error, infinite_period_check, paper_bound_check, period_order_check,
};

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
