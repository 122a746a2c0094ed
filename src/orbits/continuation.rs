//! Pseudo-arclength continuation of a branch of cycles, with stability and
//! special points.
//!
//! From a corrected cycle x_k with unit direction τ (the tangent at the
//! first point, the secant x_k − x_{k−1} after), the predictor is
//! x_k ⊕ hτ and the corrector is Newton on closure, phase (the section
//! through x_k, re-centred at every step) and ⟨x ⊖ pred, τ⟩_w = 0, in the
//! weighted norm of [`StepNorm`] in which the period counts by its
//! relative change times `period_weight`. A step is refused, and h halved,
//! when Newton fails, when the new point is further than h from the
//! prediction, when the tangent turns by more than `max_turn`, or when the
//! lift sign changes (a jump to another branch: the sign is a topological
//! invariant of a continuous branch). Successful steps grow h by a factor
//! set by the Newton iterations.
//!
//! Every accepted point must pass the trivial-multiplier gate; otherwise
//! the branch ends ([`Termination::MultiplierGate`]). Between consecutive
//! points the test functions of [`super::floquet`] are compared; a sign
//! change is a special point, located by bisection in arclength along the
//! step's hyperplane family when `locate` is set.

use super::error::OrbitError;
use super::floquet::Floquet;
use super::problem::CycleProblem;
use super::shooting::{
    Constraint, Corrected, Cycle, Direction, NewtonOptions, Phase, StepNorm, correct, difference, displace, resegment, suggested_segments,
    tangent,
};
use crate::tolerances::{CONTINUATION_LOCATE_TOL, FLOQUET_TRIVIAL_GATE, SHOOTING_SEGMENT_GROWTH};

/// Options of a continuation.
#[derive(Clone, Debug, PartialEq)]
pub struct ContinuationOptions {
    /// Stop when the parameter reaches this value (the last point lands on it).
    pub p_end: f64,
    /// First step (weighted norm).
    pub h_init: f64,
    /// Smallest step before giving up.
    pub h_min: f64,
    /// Largest step.
    pub h_max: f64,
    /// Most points.
    pub max_points: usize,
    /// Stop when the parameter leaves this interval (after a fold the
    /// branch may never reach `p_end`).
    pub p_bounds: (f64, f64),
    /// Stop when the period exceeds this (approach of an infinite-period orbit).
    pub max_period: f64,
    /// θ of [`StepNorm`].
    pub period_weight: f64,
    /// Newton's options.
    pub newton: NewtonOptions,
    /// Locate special points by bisection.
    pub locate: bool,
    /// Largest turn of the tangent per step, as 1 − cos(angle).
    pub max_turn: f64,
    /// The trivial-multiplier gate.
    pub gate: f64,
    /// Re-segment (multiple shooting) so that no segment multiplies a
    /// perturbation by more than this.
    pub segment_growth: f64,
    /// Most shooting segments.
    pub max_segments: usize,
}

impl ContinuationOptions {
    /// Defaults for a continuation to `p_end`.
    pub fn to(p_end: f64) -> Self {
        ContinuationOptions {
            p_end,
            h_init: 0.01,
            h_min: 1e-7,
            h_max: 0.05,
            max_points: 2000,
            max_period: f64::INFINITY,
            p_bounds: (f64::NEG_INFINITY, f64::INFINITY),
            period_weight: 1.0,
            newton: NewtonOptions::default(),
            locate: true,
            max_turn: 0.3,
            gate: FLOQUET_TRIVIAL_GATE,
            segment_growth: SHOOTING_SEGMENT_GROWTH,
            max_segments: 128,
        }
    }
    fn validate(&self) -> Result<(), OrbitError> {
        let ok = self.h_min > 0.0 && self.h_init >= self.h_min && self.h_max >= self.h_init && self.p_end.is_finite();
        if !ok {
            return Err(OrbitError::Options(format!(
                "need 0 < h_min ≤ h_init ≤ h_max and a finite end (h_min {}, h_init {}, h_max {}, end {})",
                self.h_min, self.h_init, self.h_max, self.p_end
            )));
        }
        if !(self.period_weight > 0.0 && self.period_weight.is_finite()) {
            return Err(OrbitError::Options(format!("period weight {} must be positive", self.period_weight)));
        }
        Ok(())
    }
}

/// Why a branch ended.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(tag = "termination", rename_all = "snake_case")]
pub enum Termination {
    /// The last point is at `p_end`.
    ReachedEnd,
    /// `max_points` points.
    MaxPoints,
    /// The parameter left `p_bounds`.
    LeftBounds {
        /// The last parameter.
        param: f64,
    },
    /// The period passed `max_period`.
    PeriodLimit {
        /// The last period.
        period: f64,
    },
    /// The step fell below `h_min`.
    StepTooSmall {
        /// Parameter at the last point.
        param: f64,
        /// The step that failed.
        h: f64,
        /// The last failure.
        reason: String,
    },
    /// A new point failed the trivial-multiplier gate.
    MultiplierGate {
        /// Its parameter.
        param: f64,
        /// |μ₁ − 1|.
        deviation: f64,
    },
}

/// One point of a branch.
#[derive(Clone, Debug)]
pub struct BranchPoint<S> {
    /// The cycle.
    pub cycle: Cycle<S>,
    /// Its multipliers.
    pub floquet: Floquet,
    /// Closure residual (max over segments, in the charts).
    pub closure: f64,
    /// Lift sign in the double cover (+1 without one).
    pub lift: i8,
    /// Unit tangent of the branch.
    pub tangent: Direction,
    /// Newton iterations.
    pub iterations: usize,
    /// Arclength from the first point (weighted norm).
    pub arclength: f64,
    /// Accepted integration steps of its last evaluation.
    pub steps: u64,
}

/// Kinds of special points.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SpecialKind {
    /// Fold (limit point) of cycles: the parameter turns back.
    Fold,
    /// A real multiplier through −1.
    PeriodDoubling,
    /// A complex pair through the unit circle.
    NeimarkSacker,
    /// A real multiplier through +1 without a fold.
    BranchPoint,
    /// The stability changed without one of the above being detected.
    StabilityChange,
}

impl SpecialKind {
    /// Short label (MatCont's).
    pub fn label(self) -> &'static str {
        match self {
            SpecialKind::Fold => "LPC",
            SpecialKind::PeriodDoubling => "PD",
            SpecialKind::NeimarkSacker => "NS",
            SpecialKind::BranchPoint => "BPC",
            SpecialKind::StabilityChange => "STAB",
        }
    }
}

/// A special point between two branch points.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SpecialPoint {
    /// Kind.
    pub kind: SpecialKind,
    /// Parameter (located, or interpolated when `located` is false).
    pub param: f64,
    /// Period there.
    pub period: f64,
    /// Multipliers there (of the nearer end point when not located).
    pub floquet: Floquet,
    /// Index of the branch point before it.
    pub after_point: usize,
    /// Bracket of the parameter after localisation.
    pub bracket: (f64, f64),
    /// Located by bisection to [`CONTINUATION_LOCATE_TOL`].
    pub located: bool,
}

/// A continued branch.
#[derive(Clone, Debug)]
pub struct Branch<S> {
    /// Name of the parameter.
    pub param_name: &'static str,
    /// Points in order of arclength.
    pub points: Vec<BranchPoint<S>>,
    /// Special points found.
    pub special: Vec<SpecialPoint>,
    /// Why it ended.
    pub termination: Termination,
    /// Total accepted integration steps.
    pub total_steps: u64,
}

impl<S> Branch<S> {
    /// Largest closure residual of its points.
    pub fn max_closure(&self) -> f64 {
        self.points.iter().map(|p| p.closure).fold(0.0, f64::max)
    }
    /// Largest |μ₁ − 1| of its points.
    pub fn max_trivial_deviation(&self) -> f64 {
        self.points.iter().map(|p| p.floquet.trivial_deviation).fold(0.0, f64::max)
    }
}

fn norm_at(t: f64, theta: f64) -> StepNorm {
    StepNorm { period_weight: theta, t_ref: t }
}

fn scaled(d: &Direction, k: f64) -> Direction {
    Direction { v: d.v.iter().map(|v| v.iter().map(|x| x * k).collect()).collect(), t: d.t * k, p: d.p * k }
}

/// Corrects a single cycle at fixed parameter (phase through its first point).
pub fn correct_cycle<P: CycleProblem>(
    problem: &P,
    guess: Cycle<P::State>,
    newton: &NewtonOptions,
) -> Result<Corrected<P::State>, OrbitError> {
    let prob = problem.with_param(guess.param)?;
    let phase = Phase::at(&prob, &guess.points[0])?;
    correct(&prob, guess, &phase, Constraint::FixedParam, newton)
}

fn make_point<P: CycleProblem>(
    problem: &P,
    c: Corrected<P::State>,
    prev: Option<&Direction>,
    sign_p: f64,
    theta: f64,
    arclength: f64,
) -> Result<BranchPoint<P::State>, OrbitError> {
    let prob = problem.with_param(c.cycle.param)?;
    let tan = tangent(&prob, &c, prev, sign_p, norm_at(c.cycle.period, theta))?;
    let floquet = c.eval.floquet();
    Ok(BranchPoint {
        floquet,
        closure: c.eval.closure,
        lift: c.eval.lift,
        tangent: tan,
        iterations: c.iterations,
        arclength,
        steps: c.eval.steps(),
        cycle: c.cycle,
    })
}

/// Re-segments a point when its multipliers ask for more segments than it
/// has ([`suggested_segments`]); the cycle is cut, corrected again at its
/// parameter, and its tangent oriented like the old one. Returns whether
/// it did.
fn maybe_resegment<P: CycleProblem>(
    problem: &P,
    pt: BranchPoint<P::State>,
    opts: &ContinuationOptions,
    sign_p: f64,
) -> Result<(BranchPoint<P::State>, bool), OrbitError> {
    let m = pt.cycle.points.len();
    let want = suggested_segments(&pt.floquet, opts.segment_growth).min(opts.max_segments.max(1));
    if want <= m {
        return Ok((pt, false));
    }
    let k = want.div_ceil(m).min(opts.max_segments.max(1) / m);
    if k <= 1 {
        return Ok((pt, false));
    }
    let prob = problem.with_param(pt.cycle.param)?;
    let cut = resegment(&prob, &pt.cycle, k)?;
    let c = correct_cycle(problem, cut, &opts.newton)?;
    let prev = Direction { v: vec![vec![0.0; problem.dim()]; m * k], t: pt.tangent.t, p: pt.tangent.p };
    let new = make_point(problem, c, Some(&prev), sign_p, opts.period_weight, pt.arclength)?;
    Ok((new, true))
}

/// Continues the branch through `start` (corrected first) toward
/// `opts.p_end`.
pub fn continue_branch<P: CycleProblem>(
    problem: &P,
    start: Cycle<P::State>,
    opts: &ContinuationOptions,
) -> Result<Branch<P::State>, OrbitError> {
    continue_branch_observed(problem, start, opts, &|_| {})
}

/// [`continue_branch`], calling `on_point` with every point added to the
/// branch (the first one included), e.g. to show progress.
pub fn continue_branch_observed<P: CycleProblem>(
    problem: &P,
    start: Cycle<P::State>,
    opts: &ContinuationOptions,
    on_point: &dyn Fn(&BranchPoint<P::State>),
) -> Result<Branch<P::State>, OrbitError> {
    opts.validate()?;
    let theta = opts.period_weight;
    let first = correct_cycle(problem, start, &opts.newton)?;
    let sign_p = if opts.p_end >= first.cycle.param { 1.0 } else { -1.0 };
    let p0 = make_point(problem, first, None, sign_p, theta, 0.0)?;
    let (p0, _) = maybe_resegment(problem, p0, opts, sign_p)?;
    if p0.floquet.trivial_deviation > opts.gate {
        return Err(OrbitError::MultiplierGate {
            param_name: problem.param_name(),
            param: p0.cycle.param,
            deviation: p0.floquet.trivial_deviation,
            gate: opts.gate,
        });
    }
    let mut total_steps = p0.steps;
    on_point(&p0);
    let mut points = vec![p0];
    let mut special = Vec::new();
    let mut h = opts.h_init;
    let mut use_tangent = true;
    let at_end = (points[0].cycle.param - opts.p_end).abs() <= 4.0 * f64::EPSILON * opts.p_end.abs().max(1.0);
    let termination = loop {
        if at_end {
            break Termination::ReachedEnd;
        }
        if points.len() >= opts.max_points {
            break Termination::MaxPoints;
        }
        let k = points.len() - 1;
        let cur = &points[k];
        let norm = norm_at(cur.cycle.period, theta);
        let prob_k = problem.with_param(cur.cycle.param)?;
        let dir = if use_tangent {
            cur.tangent.clone()
        } else {
            let back = difference(&prob_k, &cur.cycle, &points[k - 1].cycle);
            let len = norm.norm(&back);
            if len > 0.0 { scaled(&back, -1.0 / len) } else { cur.tangent.clone() }
        };
        let phase = Phase::at(&prob_k, &cur.cycle.points[0])?;
        let mut last_reason = String::new();
        let mut accepted = None;
        while h >= opts.h_min {
            let pred = displace(&prob_k, &cur.cycle, &dir, h);
            if !problem.param_valid(pred.param) {
                last_reason = format!("the prediction {} = {} is outside the domain", problem.param_name(), pred.param);
                h *= 0.5;
                continue;
            }
            let cons = Constraint::Arclength { pred: &pred, dir: &dir, norm };
            match correct(problem, pred.clone(), &phase, cons, &opts.newton) {
                Err(e) => {
                    last_reason = e.to_string();
                    h *= 0.5;
                }
                Ok(c) => {
                    let dist = norm.norm(&difference(&prob_k, &pred, &c.cycle));
                    if dist > h {
                        last_reason = format!("the corrector moved {dist:.3e} from the prediction (step {h:.3e})");
                        h *= 0.5;
                        continue;
                    }
                    if c.eval.lift != cur.lift {
                        last_reason = "the lift sign changed: the corrector jumped to another branch".into();
                        h *= 0.5;
                        continue;
                    }
                    let arcl = cur.arclength + norm.norm(&difference(&prob_k, &cur.cycle, &c.cycle));
                    match make_point(problem, c, Some(&cur.tangent), sign_p, theta, arcl) {
                        Err(e) => {
                            last_reason = e.to_string();
                            h *= 0.5;
                        }
                        Ok(pt) => {
                            let turn = 1.0 - norm.dot(&pt.tangent, &cur.tangent);
                            if turn > opts.max_turn {
                                last_reason = format!("the tangent turned by 1 − cos = {turn:.3}");
                                h *= 0.5;
                                continue;
                            }
                            accepted = Some(pt);
                            break;
                        }
                    }
                }
            }
        }
        let Some(mut next) = accepted else {
            break Termination::StepTooSmall { param: points[k].cycle.param, h, reason: last_reason };
        };
        let h_used = h;
        total_steps += next.steps;
        if next.floquet.trivial_deviation > opts.gate {
            break Termination::MultiplierGate { param: next.cycle.param, deviation: next.floquet.trivial_deviation };
        }
        // the end of the range: land on p_end
        let cur = &points[k];
        let crossed = (next.cycle.param - opts.p_end) * (cur.cycle.param - opts.p_end) <= 0.0;
        let mut landed = false;
        if crossed {
            let f = (opts.p_end - cur.cycle.param) / (next.cycle.param - cur.cycle.param);
            let diff = difference(&prob_k, &cur.cycle, &next.cycle);
            let mut guess = displace(&prob_k, &cur.cycle, &diff, f);
            guess.param = opts.p_end;
            let prob_e = problem.with_param(opts.p_end)?;
            let c = correct(&prob_e, guess, &phase, Constraint::FixedParam, &opts.newton)?;
            let arcl = cur.arclength + norm.norm(&difference(&prob_k, &cur.cycle, &c.cycle));
            next = make_point(problem, c, Some(&cur.tangent), sign_p, theta, arcl)?;
            landed = true;
        }
        let found = detect(problem, &points[k], &next, k, &dir, norm, opts, h_used, landed);
        special.extend(found);
        let period = next.cycle.period;
        let iters = next.iterations;
        let (next, cut) = maybe_resegment(problem, next, opts, sign_p)?;
        use_tangent = cut;
        on_point(&next);
        points.push(next);
        if landed {
            break Termination::ReachedEnd;
        }
        if period > opts.max_period {
            break Termination::PeriodLimit { period };
        }
        let p_last = points.last().map(|p| p.cycle.param).unwrap_or(f64::NAN);
        if !(p_last >= opts.p_bounds.0 && p_last <= opts.p_bounds.1) {
            break Termination::LeftBounds { param: p_last };
        }
        let grow = match iters {
            0..=1 => 2.0,
            2 => 1.5,
            3 => 1.2,
            4 => 1.0,
            _ => 0.7,
        };
        h = (h * grow).clamp(opts.h_min, opts.h_max);
    };
    Ok(Branch { param_name: problem.param_name(), points, special, termination, total_steps })
}

/// The test values of a point: fold, period doubling, +1, Neimark–Sacker.
fn tests<S>(p: &BranchPoint<S>) -> [Option<f64>; 4] {
    [Some(p.tangent.p), Some(p.floquet.period_doubling_test()), Some(p.floquet.plus_one_test()), p.floquet.neimark_sacker_test()]
}

#[allow(clippy::too_many_arguments)]
fn detect<P: CycleProblem>(
    problem: &P,
    a: &BranchPoint<P::State>,
    b: &BranchPoint<P::State>,
    k: usize,
    dir: &Direction,
    norm: StepNorm,
    opts: &ContinuationOptions,
    h: f64,
    landed: bool,
) -> Vec<SpecialPoint> {
    let (ta, tb) = (tests(a), tests(b));
    let flips: Vec<bool> = (0..4)
        .map(|i| match (ta[i], tb[i]) {
            (Some(x), Some(y)) => x * y < 0.0,
            _ => false,
        })
        .collect();
    let mut kinds = Vec::new();
    if flips[0] {
        kinds.push((SpecialKind::Fold, 0));
    } else if flips[2] {
        kinds.push((SpecialKind::BranchPoint, 2));
    }
    if flips[1] {
        kinds.push((SpecialKind::PeriodDoubling, 1));
    }
    if flips[3] {
        kinds.push((SpecialKind::NeimarkSacker, 3));
    }
    if kinds.is_empty() && a.floquet.stable != b.floquet.stable {
        kinds.push((SpecialKind::StabilityChange, usize::MAX));
    }
    let mut out = Vec::new();
    for (kind, idx) in kinds {
        let mut sp = SpecialPoint {
            kind,
            param: 0.5 * (a.cycle.param + b.cycle.param),
            period: 0.5 * (a.cycle.period + b.cycle.period),
            floquet: b.floquet.clone(),
            after_point: k,
            bracket: (a.cycle.param.min(b.cycle.param), a.cycle.param.max(b.cycle.param)),
            located: false,
        };
        if let (Some(ga), Some(gb)) = (ta.get(idx).copied().flatten(), tb.get(idx).copied().flatten())
            && opts.locate
            && !landed
        {
            // linear interpolation of the test function, then bisection
            let f = ga / (ga - gb);
            sp.param = a.cycle.param + f * (b.cycle.param - a.cycle.param);
            sp.period = a.cycle.period + f * (b.cycle.period - a.cycle.period);
            if let Some(loc) = locate(problem, a, dir, norm, opts, h, idx, ga) {
                sp = SpecialPoint { kind, after_point: k, ..loc };
            }
        }
        out.push(sp);
    }
    out
}

/// Bisection in arclength s ∈ (0, h) along the step from `a`.
#[allow(clippy::too_many_arguments)]
fn locate<P: CycleProblem>(
    problem: &P,
    a: &BranchPoint<P::State>,
    dir: &Direction,
    norm: StepNorm,
    opts: &ContinuationOptions,
    h: f64,
    idx: usize,
    g_a: f64,
) -> Option<SpecialPoint> {
    let prob_a = problem.with_param(a.cycle.param).ok()?;
    let phase = Phase::at(&prob_a, &a.cycle.points[0]).ok()?;
    let sign_p = if opts.p_end >= a.cycle.param { 1.0 } else { -1.0 };
    let (mut lo, mut hi) = (0.0, h);
    let mut g_lo = g_a;
    let mut best: Option<BranchPoint<P::State>> = None;
    let mut bracket = (f64::NAN, f64::NAN);
    for _ in 0..60 {
        if hi - lo <= CONTINUATION_LOCATE_TOL * h.max(1e-300) {
            break;
        }
        let s = 0.5 * (lo + hi);
        let pred = displace(&prob_a, &a.cycle, dir, s);
        let cons = Constraint::Arclength { pred: &pred, dir, norm };
        let c = correct(problem, pred.clone(), &phase, cons, &opts.newton).ok()?;
        let pt = make_point(problem, c, Some(&a.tangent), sign_p, norm.period_weight, a.arclength + s).ok()?;
        let g = tests(&pt)[idx]?;
        if g * g_lo > 0.0 {
            lo = s;
            g_lo = g;
            bracket.0 = pt.cycle.param;
        } else {
            hi = s;
            bracket.1 = pt.cycle.param;
        }
        best = Some(pt);
    }
    let pt = best?;
    let b0 = if bracket.0.is_nan() { a.cycle.param } else { bracket.0 };
    let b1 = if bracket.1.is_nan() { pt.cycle.param } else { bracket.1 };
    Some(SpecialPoint {
        kind: SpecialKind::Fold,
        param: pt.cycle.param,
        period: pt.cycle.period,
        floquet: pt.floquet,
        after_point: 0,
        bracket: (b0.min(b1), b0.max(b1)),
        located: true,
    })
}
