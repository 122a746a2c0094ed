//! The engine's tests: the verdict rules on synthetic studies whose error
//! law is known, the self-extension of each kind of study, and the power.

use super::*;
use crate::fit::PowerFit;
use crate::claims::{ClaimInfo, Measure, Comparison};
use crate::sim::{Sim, SimReal};

/// A synthetic claim: prediction 1 + a, measurement e^a − a²/2·(1 − k)…:
/// the error is (a²/2)·k + O(a³), order 2.
struct Synthetic {
    info: ClaimInfo,
    /// 0: error ~ a² (order 2); 1: a wrong formula (error ~ a); 2: noisy
    mode: u8,
}
impl Measure for Synthetic {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let a = sim.num(pt.a);
        let one = a.like(1.0);
        let exact = a.exp();
        let pred = match self.mode {
            0 => one + &a,                 // exp(a) − (1 + a) ~ a²/2
            1 => one + &(a.clone() * &a.like(0.5)), // ~ 0.5 a: order 1
            // the right formula with a planted relative error of 10⁻³:
            // the error stops at 10⁻³ below a ≈ 0.045
            3 => (one + &a) * &a.like(1.0 + 1e-3),
            // a true order-2 law whose error changes sign at a = 0.05:
            // exp a − pred = a² − 20a³ + O(a³)
            4 => one + &a + &(a.clone() * &a * &a.like(-0.5)) + &(a.clone() * &a * &a * &a.like(20.0 - 1.0 / 6.0)),
            // a formula whose radicand turns negative below a = 0.01:
            // right (to O(a²)) above it, not a real number below
            5 => one + &a + &((a.clone() - &a.like(0.01)).sqrt() * &a.like(1e-9)),
            _ => one + &a,
        };
        // mode 2: a "measurement" whose value depends on the rung by
        // more than its error: integration too coarse
        let meas = if self.mode == 2 {
            exact + &a.like(match sim.acc {
                crate::sim::Accuracy::Dop853 { tol } => tol * 1e9,
                crate::sim::Accuracy::TaylorF64 { tol } => tol * 1e9,
                crate::sim::Accuracy::Mpfr { .. } => 1e-3,
            })
        } else {
            exact
        };
        Ok(Comparison::scalar(pred, meas))
    }
}
impl Claim for Synthetic {
    fn info(&self) -> &ClaimInfo {
        &self.info
    }
    fn applies(&self, _sw: &Swimmer, _pt: &Point) -> Result<(), crate::claims::OutOfRegime> {
        Ok(())
    }
    fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
        pt.a
    }
    fn study_points(&self, _sw: &Swimmer, _quick: bool) -> Vec<Point> {
        let start = if self.mode == 4 { 0.2 } else { 0.1 };
        (0..7).map(|k| Point::new(start / 2f64.powi(k), 1.0)).collect()
    }
    fn rungs(&self) -> Rungs {
        Rungs::new(Rung::Dop853Coarse, Rung::TaylorF64)
    }
}
fn synthetic(mode: u8) -> Synthetic {
    Synthetic {
        info: ClaimInfo {
            id: "test/synthetic",
            label: "none",
            section: "none",
            statement: "exp a = 1 + a + O(a²)",
            kind: ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 2.0, norm: ErrorNorm::Absolute },
            corrects: None,
        },
        mode,
    }
}

/// Measurements made outside the ladder are judged by the study rule:
/// a relative error C·a is confirmed at order 1, a constant one (a
/// wrong factor 1.002) refuted, and an error below the integration
/// error leaves the points unresolved.
#[test]
fn external_measurements_are_judged_by_the_study_rule() {
    let kind = ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 1.0, norm: ErrorNorm::Relative };
    let series = |factor: &dyn Fn(f64) -> f64, ie: f64| -> Vec<ExternalMeasurement> {
        (0..10)
            .map(|k| {
                let a = 0.02 / 2f64.powi(k);
                ExternalMeasurement { a, psi: 0.2, param: a, predicted: vec![10.0 * factor(a)], measured: vec![10.0], integration_error: ie, source: "test" }
            })
            .collect()
    };
    assert_eq!(judge_measurements(&kind, &series(&|a| 1.0 + 3.0 * a, 1e-12)).0, Verdict::Confirmed);
    assert_eq!(judge_measurements(&kind, &series(&|a| 1.002 + 3.0 * a, 1e-12)).0, Verdict::Refuted);
    assert_eq!(judge_measurements(&kind, &series(&|a| 1.0 + 3.0 * a, 1e-3)).0, Verdict::Inconclusive);
}

/// An error still approaching its O(ε) law (local orders 0.07, 0.14,
/// 0.48, 0.88 towards the limit: the corrected τ̃ on a fat helix with
/// ι = 0.0012, whose O(ε) remainder has a constant near 130) is not
/// refuted by the whole-study order, 0.37: the study does not decide. The
/// errors of a wrong term, flattening towards a constant (local orders
/// 0.25, 0.35, 0.25, 0.06), are refuted.
#[test]
fn an_error_still_converging_is_not_refuted_but_one_that_flattens_is() {
    let kind = ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative };
    let series = |errors: &[f64]| -> Vec<ExternalMeasurement> {
        errors
            .iter()
            .enumerate()
            .map(|(k, e)| {
                let eps = 0.1 / 10f64.powf(0.5 * k as f64);
                ExternalMeasurement { a: 100.0, psi: eps.asin(), param: eps, predicted: vec![10.0 * (1.0 + e)], measured: vec![10.0], integration_error: 1e-12, source: "test" }
            })
            .collect()
    };
    let converging = judge_measurements(&kind, &series(&[0.794, 0.7305, 0.6246, 0.3603, 0.1312]));
    assert_eq!(converging.0, Verdict::Inconclusive, "{}", converging.1);
    let flattening = judge_measurements(&kind, &series(&[0.4, 0.3, 0.2, 0.15, 0.14]));
    assert_eq!(flattening.0, Verdict::Refuted, "{}", flattening.1);
}

/// A claim of a given kind whose study is given: the error of
/// prediction 1 + x against e^x (order 2, absolute), x the asymptotic
/// parameter read off the point as the engine moves it ([`set_param`]);
/// for an exponent claim, the quantity x(1 + x) (exponent 1).
struct Extending {
    info: ClaimInfo,
    points: Vec<Point>,
    /// Measured 1 + x + x/(1 + x/x₀) instead (order 1, reached only
    /// well below x₀): a study whose whole-study order is short of its
    /// tail's.
    curve: Option<f64>,
    /// Added to the curved measurement: a wrong constant in the prediction.
    offset: f64,
    /// Below this x the measurement carries an error estimate of 1: its
    /// points stay unresolved on every rung.
    unresolved_below: f64,
}
impl Extending {
    fn x(&self, pt: &Point) -> f64 {
        match self.info.kind {
            ClaimKind::Asymptotic { param, .. } | ClaimKind::Exponent { param, .. } => match param {
                AsymptoticParam::A => pt.a,
                AsymptoticParam::InvA => 1.0 / pt.a,
                AsymptoticParam::SinPsi => pt.eps.unwrap_or_else(|| pt.psi.sin()),
                AsymptoticParam::Eps => pt.eps.unwrap_or(f64::NAN),
                AsymptoticParam::DeltaPsi => std::f64::consts::FRAC_PI_2 - pt.psi,
            },
            _ => f64::NAN,
        }
    }
}
thread_local! {
    /// The points [`Extending`] measured on this thread, one entry a rung.
    static MEASURED: std::cell::RefCell<Vec<Point>> = const { std::cell::RefCell::new(Vec::new()) };
}
impl Measure for Extending {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        MEASURED.with(|m| m.borrow_mut().push(*pt));
        let x = sim.num(self.x(pt));
        let one = x.like(1.0);
        if matches!(self.info.kind, ClaimKind::Exponent { .. }) {
            return Ok(Comparison::scalar(x.clone(), x.clone() * &(one + &x)));
        }
        if let Some(x0) = self.curve {
            let bend = x.clone() / &(one.clone() + &(x.clone() / &x.like(x0)));
            return Ok(Comparison::scalar(one.clone() + &x, one + &x + &bend + &x.like(self.offset)));
        }
        let c = Comparison::scalar(one + &x, x.exp());
        Ok(if self.x(pt) < self.unresolved_below { c.with_own_error(1.0) } else { c })
    }
}
impl Claim for Extending {
    fn info(&self) -> &ClaimInfo {
        &self.info
    }
    fn applies(&self, _sw: &Swimmer, _pt: &Point) -> Result<(), crate::claims::OutOfRegime> {
        Ok(())
    }
    fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
        self.x(pt)
    }
    fn study_points(&self, _sw: &Swimmer, _quick: bool) -> Vec<Point> {
        self.points.clone()
    }
    fn rungs(&self) -> Rungs {
        Rungs::new(Rung::Dop853Coarse, Rung::TaylorF64)
    }
}
fn extending(kind: ClaimKind, points: Vec<Point>) -> Extending {
    Extending {
        info: ClaimInfo { id: "test/extending", label: "none", section: "none", statement: "e^x = 1 + x + O(x²)", kind, corrects: None },
        points,
        curve: None,
        offset: 0.0,
        unresolved_below: 0.0,
    }
}

/// A round of extension that resolves no new point ends the extension: a
/// study of three points (undecided) whose points beyond x = 0.02 never
/// resolve adds one round of two points and stops, instead of two rounds.
#[test]
fn an_extension_round_that_resolves_nothing_is_the_last() {
    let sw = Swimmer::paper_helix();
    let kind = ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 2.0, norm: ErrorNorm::Absolute };
    let points: Vec<Point> = [0.1, 0.05, 0.025].iter().map(|&x| Point::new(x, 1.0)).collect();
    let c = Extending { unresolved_below: 0.02, ..extending(kind, points.clone()) };
    let r = study(&c, &sw, true).unwrap();
    assert_eq!(r.verdict, Verdict::Inconclusive, "{}", r.reason);
    assert_eq!(r.points.len(), points.len() + STUDY_EXTENSION, "{}", r.reason);
    // resolved beyond 0.02 too: both rounds run, and the study decides
    let r = study(&extending(kind, points.clone()), &sw, true).unwrap();
    assert_eq!(r.verdict, Verdict::Confirmed, "{}", r.reason);
}

/// A block confirmed by its tail while its whole-study order is short
/// by more than the slack extends towards the limit until they agree:
/// the error x/(1 + x/0.08) of an O(x) law, studied from x = 0.2, is
/// confirmed by its tail (0.86) while the whole study reads 0.67; two
/// more points bring the whole study to 0.83.
#[test]
fn a_block_whose_whole_study_order_is_short_of_its_tail_extends() {
    let sw = Swimmer::paper_helix();
    let kind = ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 1.0, norm: ErrorNorm::Absolute };
    let points: Vec<Point> = (0..6).map(|k| Point::new(0.2 / 2f64.powi(k), 0.5)).collect();
    let c = Extending { curve: Some(0.08), ..extending(kind, points.clone()) };
    let whole = |r: &ClaimResult| r.measured_order.unwrap();
    let before = run_points(&c, &sw, &points).unwrap();
    assert_eq!(before.verdict, Verdict::Confirmed, "{}", before.reason);
    assert!(whole(&before) < 1.0 - ORDER_SLACK, "{}", before.reason);
    let r = study(&c, &sw, true).unwrap();
    assert_eq!(r.verdict, Verdict::Confirmed, "{}", r.reason);
    assert!(r.points.len() > points.len() && whole(&r) >= 1.0 - ORDER_SLACK, "{}", r.reason);
    assert!(r.reason.contains("whole-study order was short") && !r.reason.contains("still short"), "{}", r.reason);
}

/// A study that extends itself measures each point once: the rounds judge
/// the old points again with the new ones, from the measurements already
/// made. Each point of the extended study is measured on as many rungs as
/// a lone evaluation of it takes, and the verdict is the one of the same
/// points run afresh. (Before, every round measured every point again: the
/// first points of this study twice.)
#[test]
fn an_extended_study_measures_each_point_once() {
    let sw = Swimmer::paper_helix();
    let kind = ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 1.0, norm: ErrorNorm::Absolute };
    let points: Vec<Point> = (0..6).map(|k| Point::new(0.2 / 2f64.powi(k), 0.5)).collect();
    let c = Extending { curve: Some(0.08), ..extending(kind, points.clone()) };
    MEASURED.with(|m| m.borrow_mut().clear());
    let r = study(&c, &sw, true).unwrap();
    let calls = MEASURED.with(|m| m.take());
    assert!(r.points.len() > points.len(), "{}", r.reason);
    for p in &r.points {
        let pt = Point::new(p.a, p.psi);
        let n = calls.iter().filter(|q| **q == pt).count();
        evaluate(&c, &sw, &pt).unwrap();
        let alone = MEASURED.with(|m| m.take()).len();
        assert_eq!(n, alone, "a = {}: measured {n} times in the study, {alone} alone", p.a);
    }
    let all: Vec<Point> = r.points.iter().map(|p| Point::new(p.a, p.psi)).collect();
    let afresh = run_points(&c, &sw, &all).unwrap();
    assert_eq!((afresh.verdict, afresh.measured_order.map(f64::to_bits)), (r.verdict, r.measured_order.map(f64::to_bits)));
}

/// A true O(x) law reached only after a long pre-asymptotic range, the error
/// x/(1 + x/0.01) on eight halvings from x = 0.2, is confirmed by its tail
/// (0.755 ± 0.036, the local order rising towards 1) although the whole
/// study reads 0.394 ± 0.055, short even two standard errors up; before
/// `APPROACH_TAIL_STDERR` the study was refuted (its tail 0.92 ± 0.01 after
/// extending, the whole 0.52 ± 0.06). A wrong constant added to the same law
/// (0.001, which takes over below x = 0.001) is refuted.
#[test]
fn a_long_pre_asymptotic_range_is_not_a_refutation_but_a_wrong_constant_is() {
    let sw = Swimmer::paper_helix();
    let kind = ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 1.0, norm: ErrorNorm::Absolute };
    let points: Vec<Point> = (0..6).map(|k| Point::new(0.2 / 2f64.powi(k), 0.5)).collect();
    let c = Extending { curve: Some(0.01), ..extending(kind, points.clone()) };
    // eight points, as the first extension leaves the study: the rule alone
    let eight: Vec<Point> = (0..8).map(|k| Point::new(0.2 / 2f64.powi(k), 0.5)).collect();
    let r = run_points(&c, &sw, &eight).unwrap();
    assert_eq!(r.verdict, Verdict::Confirmed, "{}", r.reason);
    assert!(r.measured_order.unwrap() + 2.0 * r.fit.unwrap().order_stderr < 1.0 - ORDER_SLACK, "{}", r.reason);
    assert!(r.reason.contains("approaches it towards the limit"), "{}", r.reason);
    // the whole study extends (and its whole-study order stays short: the
    // reason says so)
    let r = study(&c, &sw, true).unwrap();
    assert_eq!(r.verdict, Verdict::Confirmed, "{}", r.reason);
    assert!(r.points.len() > eight.len() && r.reason.contains("still short"), "{}", r.reason);
    let wrong = Extending { curve: Some(0.01), offset: 1e-3, ..extending(kind, points.clone()) };
    let r = study(&wrong, &sw, true).unwrap();
    assert_eq!(r.verdict, Verdict::Refuted, "{}", r.reason);
}

/// Each kind of study that cannot decide (three parameter values, one
/// fewer than a study needs) extends towards its limit and decides: a
/// study in a, in 1/a, a sweep in ε (the point's ε moves, not ψ), a block
/// in sin ψ on either side of π/2, and an exponent study.
#[test]
fn an_undecided_study_of_each_kind_extends_and_decides() {
    let sw = Swimmer::paper_helix();
    let asym = |param| ClaimKind::Asymptotic { param, order: 2.0, norm: ErrorNorm::Absolute };
    let xs = [0.1, 0.05, 0.025];
    let cases: Vec<(&str, ClaimKind, Vec<Point>)> = vec![
        ("a", asym(AsymptoticParam::A), xs.iter().map(|&x| Point::new(x, 1.0)).collect()),
        ("1/a", asym(AsymptoticParam::InvA), xs.iter().map(|&x| Point::new(1.0 / x, 1.0)).collect()),
        ("ε sweep", asym(AsymptoticParam::SinPsi), xs.iter().map(|&x| Point::with_eps(1.0, 0.01f64.asin(), x)).collect()),
        ("sin ψ < π/2", asym(AsymptoticParam::SinPsi), xs.iter().map(|&x| Point::new(1.0, x.asin())).collect()),
        ("sin ψ > π/2", asym(AsymptoticParam::SinPsi), xs.iter().map(|&x| Point::new(1.0, std::f64::consts::PI - x.asin())).collect()),
        ("exponent", ClaimKind::Exponent { param: AsymptoticParam::A, exponent: 1.0, leading_term: None }, xs.iter().map(|&x| Point::new(x, 1.0)).collect()),
    ];
    for (name, kind, points) in cases {
        let c = extending(kind, points.clone());
        let before = run_points(&c, &sw, &points).unwrap();
        assert_eq!(before.verdict, Verdict::Inconclusive, "{name}: {}", before.reason);
        let r = study(&c, &sw, true).unwrap();
        assert_eq!(r.verdict, Verdict::Confirmed, "{name}: {}", r.reason);
        assert!(r.reason.contains("extended"), "{name}: {}", r.reason);
        let mut x: Vec<f64> = r.points.iter().map(|p| p.param).collect();
        x.sort_by(f64::total_cmp);
        assert!(x.len() > 3 && x[0] < 0.02 && (x[0] - 0.025 * 0.5f64.powi(x.len() as i32 - 3)).abs() < 1e-12, "{name}: {x:?}");
    }
}

/// A block that cannot decide extends although another block confirms
/// the claim.
#[test]
fn an_undecided_block_extends_beside_a_confirming_one() {
    let sw = Swimmer::paper_helix();
    let kind = ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 2.0, norm: ErrorNorm::Absolute };
    let mut points: Vec<Point> = (0..6).map(|k| Point::new(0.1 / 2f64.powi(k), 0.5)).collect();
    points.extend((0..3).map(|k| Point::new(0.1 / 2f64.powi(k), 2.5)));
    let c = extending(kind, points);
    let r = study(&c, &sw, true).unwrap();
    assert_eq!(r.verdict, Verdict::Confirmed, "{}", r.reason);
    let second = r.points.iter().filter(|p| p.psi == 2.5).count();
    assert!(second >= MIN_STUDY_POINTS, "{second} points at ψ = 2.5: {}", r.reason);
    assert_eq!(r.points.iter().filter(|p| p.psi == 0.5).count(), 6);
}

/// Exponents are judged by their measured precision: a quantity
/// x^(−1/2)(1 + 0.3x) is confirmed at −1/2 and an exponent off by 0.1
/// either way (the planted exponent) is refuted; the power of the study
/// detects a shift of 0.01.
#[test]
fn an_exponent_off_by_a_tenth_is_refuted() {
    let series = |exponent: f64| -> (Verdict, String, Option<PowerFit>) {
        let kind = ClaimKind::Exponent { param: AsymptoticParam::DeltaPsi, exponent, leading_term: None };
        let m: Vec<ExternalMeasurement> = (0..6)
            .map(|k| {
                let x = 0.2 / 2f64.powi(k);
                let y = x.powf(-0.5) * (1.0 + 0.3 * x);
                ExternalMeasurement { a: 1e-3, psi: 0.4, param: x, predicted: vec![x.powf(-0.5)], measured: vec![y], integration_error: 1e-12, source: "test" }
            })
            .collect();
        judge_measurements(&kind, &m)
    };
    let (v, why, _) = series(-0.5);
    assert_eq!(v, Verdict::Confirmed, "{why}");
    for planted in [-0.4, -0.6] {
        let (v, why, _) = series(planted);
        assert_eq!(v, Verdict::Refuted, "{planted}: {why}");
    }
}

#[test]
fn a_known_error_law_is_measured_at_its_order_and_confirmed() {
    let sw = Swimmer::paper_helix();
    let r = study(&synthetic(0), &sw, true).unwrap();
    assert_eq!(r.verdict, Verdict::Confirmed, "{}", r.reason);
    let q = r.measured_order.unwrap();
    assert!((q - 2.0).abs() < 0.1, "order {q}");
}

#[test]
fn a_wrong_formula_is_refuted() {
    let sw = Swimmer::paper_helix();
    let r = study(&synthetic(1), &sw, true).unwrap();
    assert_eq!(r.verdict, Verdict::Refuted, "{}", r.reason);
    assert!((r.measured_order.unwrap() - 1.0).abs() < 0.15, "{:?}", r.measured_order);
}

#[test]
fn a_planted_relative_error_of_a_thousandth_is_refuted() {
    let sw = Swimmer::paper_helix();
    let r = study(&synthetic(3), &sw, true).unwrap();
    assert_eq!(r.verdict, Verdict::Refuted, "{}", r.reason);
    assert!(r.reason.contains("nearest the limit"), "{}", r.reason);
}

/// A prediction that is not a real number at some points of the regime
/// (a negative radicand) refutes the claim, although the points where it
/// is defined follow the claimed law; the points are not climbed.
#[test]
fn an_undefined_prediction_is_refuted() {
    let sw = Swimmer::paper_helix();
    let r = study(&synthetic(5), &sw, true).unwrap();
    assert_eq!(r.verdict, Verdict::Refuted, "{}", r.reason);
    assert!(r.reason.contains("not a real number"), "{}", r.reason);
    let undefined: Vec<&PointResult> = r.points.iter().filter(|p| p.a < 0.01).collect();
    assert!(!undefined.is_empty());
    assert!(undefined.iter().all(|p| p.verdict == Verdict::Refuted && p.accuracy == Rung::Dop853Coarse.accuracy().label_at(p.a)), "{:?}", undefined[0]);
    assert_eq!(r.power.as_ref().map(|p| p.unperturbed), Some(Verdict::Refuted));
}

#[test]
fn a_true_law_whose_error_changes_sign_is_not_refuted() {
    let sw = Swimmer::paper_helix();
    let r = study(&synthetic(4), &sw, true).unwrap();
    assert_ne!(r.verdict, Verdict::Refuted, "{}", r.reason);
    assert!(r.reason.contains("changes sign"), "{}", r.reason);
}

#[test]
fn power_of_a_clean_study_detects_small_changes_and_sign_flips() {
    let sw = Swimmer::paper_helix();
    let r = study(&synthetic(0), &sw, true).unwrap();
    let p = r.power.clone().expect("an asymptotic claim has a power");
    assert_eq!(p.unperturbed, r.verdict);
    // the smallest error of the study is a²/2 ≈ 5·10⁻⁶ at a = 1.6·10⁻³
    assert!(p.smallest_relative_detected.is_some_and(|d| d <= 1e-3), "{p:?}");
    assert_eq!((p.sign_flips_detected, p.sign_flips), (1, 1), "{p:?}");
}

#[test]
fn check_judges_from_five_points() {
    let sw = Swimmer::paper_helix();
    let r = check(&synthetic(0), &sw, &Point::new(1e-3, 1.0)).unwrap();
    assert_eq!(r.points.len(), 5);
    assert_eq!(r.verdict, Verdict::Confirmed, "{}", r.reason);
}

#[test]
fn too_coarse_an_integrator_is_inconclusive() {
    let sw = Swimmer::paper_helix();
    let r = check(&synthetic(2), &sw, &Point::new(1e-3, 1.0)).unwrap();
    assert_eq!(r.verdict, Verdict::Inconclusive, "{}", r.reason);
    assert!(r.points.iter().all(|p| !p.resolved));
}

/// An exponent claim whose prediction is the quantity's leading term
/// (`leading_term: Some(1)`, as `high-a/guiding-system`): a distance D =
/// x + 40x² (x = 1/a from 1/15 to 1/960) reaches its 1/a law only at a ≫ 40,
/// so that its own tail exponent is still 1.1 at the end of the study; it
/// approaches its leading term x with a relative error O(x) and is
/// confirmed. Refuted: a claimed exponent off by 0.1 either way, and a
/// distance that stops shrinking (D + 10⁻³, the signature of a 1 % error in
/// the guiding system's drift) once the study has extended. A leading term
/// 5 % off confirms nothing.
#[test]
fn an_exponent_reached_late_is_decided_by_its_leading_term() {
    let series_of = |n: i32, exponent: f64, leading_term: Option<f64>, offset: f64, lead_factor: f64| {
        let kind = ClaimKind::Exponent { param: AsymptoticParam::InvA, exponent, leading_term };
        let m: Vec<ExternalMeasurement> = (0..n)
            .map(|k| {
                let x = 1.0 / (15.0 * 2f64.powi(k));
                let d = x + 40.0 * x * x + offset;
                ExternalMeasurement { a: 1.0 / x, psi: 1.0, param: x, predicted: vec![lead_factor * x], measured: vec![d], integration_error: 1e-12, source: "test" }
            })
            .collect();
        judge_measurements(&kind, &m)
    };
    let series = |exponent: f64, leading_term: Option<f64>, offset: f64, lead_factor: f64| series_of(7, exponent, leading_term, offset, lead_factor);
    let (v, why, _) = series(1.0, None, 0.0, 1.0);
    assert_ne!(v, Verdict::Confirmed, "without its leading term: {why}");
    let (v, why, _) = series(1.0, Some(1.0), 0.0, 1.0);
    assert_eq!(v, Verdict::Confirmed, "{why}");
    assert!(why.contains("leading term"), "{why}");
    for exponent in [1.1, 0.9] {
        let (v, why, _) = series(exponent, Some(1.0), 0.0, 1.0);
        assert_eq!(v, Verdict::Refuted, "{exponent}: {why}");
    }
    // a leading term 5 % off confirms nothing (the quantity's own exponent
    // decides, when the study reaches it)
    let (v, why, _) = series(1.0, Some(1.0), 0.0, 0.95);
    assert_eq!(v, Verdict::Inconclusive, "lead × 0.95: {why}");
    // the distance that stops shrinking: its own exponent is still undecided
    // on the study (the study extends), its approach to the leading term is
    // refuted; with the points of the extension (STUDY_EXTENSION_ROUNDS ×
    // STUDY_EXTENSION) both are
    let (v, why, _) = series(1.0, Some(1.0), 1e-3, 1.0);
    assert_eq!(v, Verdict::Inconclusive, "offset: {why}");
    assert!(why.contains("the error does not follow the claimed law"), "offset: {why}");
    let n = 7 + (STUDY_EXTENSION_ROUNDS * STUDY_EXTENSION) as i32;
    let (v, why, _) = series_of(n, 1.0, Some(1.0), 1e-3, 1.0);
    assert_eq!(v, Verdict::Refuted, "offset, extended: {why}");
}

/// A relative error above the ceiling that has started to fall, its local
/// order rising towards the limit, is a study short of the prediction's
/// regime, not a refutation: the measurement 10⁻³ + x of the prediction
/// 10⁻³ (relative error x/(10⁻³ + x), an O(x) law whose constant is 1000
/// times the quantity, as τ⁽¹⁾ on a swimmer whose magnet is 8·10⁻⁴ from a
/// principal axis) is inconclusive on seven halvings from x = 0.1 and
/// confirmed with the points of the extension; the prediction 5·10⁻⁴ (a
/// wrong value) is deferred as well on seven halvings and refuted with the
/// points of the extension, where its local order falls towards 0.
#[test]
fn a_relative_error_near_one_that_falls_faster_towards_the_limit_is_deferred() {
    let series = |n: i32, pred: f64| {
        let kind = ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative };
        let m: Vec<ExternalMeasurement> = (0..n)
            .map(|k| {
                let x = 0.1 / 2f64.powi(k);
                ExternalMeasurement { a: 1.0, psi: x.asin(), param: x, predicted: vec![pred], measured: vec![1e-3 + x], integration_error: 1e-15, source: "test" }
            })
            .collect();
        judge_measurements(&kind, &m)
    };
    let extended = 7 + (STUDY_EXTENSION_ROUNDS * STUDY_EXTENSION) as i32;
    let (v, why, _) = series(7, 1e-3);
    assert_eq!(v, Verdict::Inconclusive, "{why}");
    assert!(why.contains("has not reached the prediction's regime"), "{why}");
    let (v, why, _) = series(extended, 1e-3);
    assert_eq!(v, Verdict::Confirmed, "{why}");
    let (v, why, _) = series(7, 5e-4);
    assert_eq!(v, Verdict::Inconclusive, "wrong value: {why}");
    let (v, why, _) = series(extended, 5e-4);
    assert_eq!(v, Verdict::Refuted, "wrong value, extended: {why}");
}
