//! Periodic orbits: shooting, continuation, multipliers and special points
//! on the paper's helix. Each test runs in well under a second in release mode.

use std::f64::consts::{FRAC_PI_2, PI};

use magswim::claims::engine::Verdict;
use magswim::orbits::branch::{BranchSpec, StartFrom, continue_swimmer};
use magswim::orbits::checks::{closure_check, direct_check, formula_error, symmetry_check};

use magswim::orbits::euclid::{EuclideanCycles, FoldOfCycles};
use magswim::orbits::shooting::{Cycle, evaluate, suggested_segments};
use magswim::orbits::start::partner;
use magswim::orbits::{
    ContinuationOptions, CycleProblem, Flow, OrbitError, SpecialKind, SwimmerCycles, SwimmerParam, Termination, continue_branch,
};
use magswim::swimmer::Swimmer;
use magswim::tolerances::{CYCLE_CLOSURE_TOL, FLOQUET_TRIVIAL_GATE, SHOOTING_SEGMENT_GROWTH};

/// A short branch of the paper helix at a = 0.0159: every point a cycle,
/// stable, symmetric in the quaternion double cover, matching direct
/// integration; the period at ψ = 2.80 is the period finder's.
#[test]
fn paper_helix_branch_at_a_0159() {
    let sw = Swimmer::paper_helix();
    let b = continue_swimmer(&sw, &BranchSpec::psi(0.0159, 2.90, 2.80).starting(StartFrom::LowAFormula)).unwrap();
    assert_eq!(b.branch.termination, Termination::ReachedEnd);
    assert!(b.branch.points.len() >= 5, "{} points", b.branch.points.len());
    let c = closure_check(&b);
    assert_eq!(c.verdict, Verdict::Confirmed, "{c:?}");
    assert!(c.max_closure <= CYCLE_CLOSURE_TOL && c.max_trivial_deviation < 1e-7, "{c:?}");
    let rows = b.rows();
    for r in &rows {
        assert!(r.stable && r.lift == -1, "{r:?}");
        assert!(r.labels.is_empty(), "no special point on this stretch: {r:?}");
    }
    assert!(b.branch.special.is_empty());
    let last = rows.last().unwrap();
    assert!((last.psi - 2.80).abs() < 1e-14);
    // the value of the period finder (`magswim period`) at ψ = 2.80
    assert!((last.period - 612.69241705).abs() < 1e-6, "{}", last.period);
    // the formula misses it by 3.5 %
    let e = formula_error(&sw, 0.0159, 2.80, last.period);
    assert!((e - 0.03533).abs() < 1e-4, "{e}");
    let d = direct_check(&sw, &b, 2).unwrap();
    assert_eq!(d.verdict, Verdict::Confirmed, "{d:?}");
}

/// The time-reversal partner Q(t) ↦ Q(−t) R₂(π) of each point is a cycle
/// of the same period, unstable, with the inverse multipliers, and the same
/// lift sign.
#[test]
fn time_reversal_maps_the_branch_onto_the_other_family() {
    let sw = Swimmer::paper_helix();
    let b = continue_swimmer(&sw, &BranchSpec::psi(0.0159, 2.90, 2.86).starting(StartFrom::LowAFormula)).unwrap();
    let s = symmetry_check(&b, 3).unwrap();
    assert_eq!(s.verdict, Verdict::Confirmed, "{s:?}");
    for r in &s.rows {
        assert_eq!(r.stable, [true, false]);
        assert_eq!(r.lift, [-1, -1]);
        assert!(r.mapped_closure < 1e-8, "the mapped partner closes before any correction: {r:?}");
        assert!(r.ln_mismatch < 1e-6, "{r:?}");
        assert!(r.ln_moduli.iter().all(|l| *l < -20.0), "strongly stable: {r:?}");
    }
}

/// The helix's mirror symmetry Q ↦ S Q R₃(π) (S: π about β₁ = e₁) maps
/// each cycle at ψ onto a cycle at π − ψ with the same period and
/// multipliers.
#[test]
fn mirror_symmetry_maps_psi_to_pi_minus_psi() {
    let sw = Swimmer::paper_helix();
    let (axis, res) = magswim::orbits::checks::mirror_axis(&sw).unwrap();
    assert!(res < 1e-14 && (axis.0[0].abs() - 1.0).abs() < 1e-12, "{axis:?} {res:e}");
    let b = continue_swimmer(&sw, &BranchSpec::psi(0.0159, 0.20, 0.25).starting(StartFrom::LowAFormula)).unwrap();
    let m = magswim::orbits::checks::mirror_check(&sw, &b, 3).unwrap();
    assert_eq!(m.verdict, Verdict::Confirmed, "{m:?}");
    assert!(m.max_closure < 1e-8 && m.max_ln_mismatch < 1e-6, "{m:?}");
}

/// The gate: on a single segment, the unstable partner's monodromy (‖M‖ ≈
/// 10¹⁷) cannot carry the velocity onto itself to any accuracy, and the
/// gate says so; on the segments the multipliers ask for it passes. A
/// problem whose monodromy is wrong by 10⁻⁴ is refused at its first point.
#[test]
fn the_trivial_multiplier_gate() {
    let sw = Swimmer::paper_helix();
    let b = continue_swimmer(&sw, &BranchSpec::psi(0.0159, 2.90, 2.89).starting(StartFrom::LowAFormula)).unwrap();
    let p = &b.branch.points[0];
    let prob = b.problem.clone();
    let one = partner(&prob, &p.cycle, 1).unwrap();
    let f1 = evaluate(&prob, &one).unwrap().floquet();
    assert!(f1.trivial_deviation > FLOQUET_TRIVIAL_GATE, "single shooting: {:e}", f1.trivial_deviation);
    let m = suggested_segments(&p.floquet, SHOOTING_SEGMENT_GROWTH);
    assert!(m >= 5, "{m}");
    let many = partner(&prob, &p.cycle, m).unwrap();
    let fm = evaluate(&prob, &many).unwrap().floquet();
    assert!(fm.trivial_deviation < 1e-7, "{m} segments: {:e}", fm.trivial_deviation);
    assert!(!fm.stable);

    let fold = EuclideanCycles::new(FoldOfCycles { twist: 0.5 }, -0.1, 1e-12);
    let bad = Corrupted(fold);
    let r = outer_cycle(&bad.0, -0.1);
    match continue_branch(&bad, r, &ContinuationOptions::to(-0.2)) {
        Err(OrbitError::MultiplierGate { deviation, .. }) => assert!(deviation > 1e-5),
        other => panic!("expected the gate to refuse, got {:?}", other.map(|b| b.termination)),
    }
}

/// The fold of cycles of ṙ = r(μ + r² − r⁴), θ̇ = 1 + r²/2: found at
/// μ = −1/4, R² = 1/2, where the stable outer cycle turns into the unstable
/// inner one; multipliers along the branch are the exact
/// exp(T (2R² − 4R⁴)), T = 2π/(1 + R²/2).
#[test]
fn fold_of_cycles_is_detected_and_located() {
    let field = FoldOfCycles { twist: 0.5 };
    let prob = EuclideanCycles::new(field, -0.1, 1e-12);
    let start = outer_cycle(&prob, -0.1);
    let mut opts = ContinuationOptions::to(-0.4);
    opts.h_max = 0.05;
    opts.max_points = 60;
    // stop before the inner cycles shrink into the Hopf point at μ = 0,
    // through which the continuation would turn back (a turning point of
    // the parameter on a cycle of zero amplitude)
    opts.p_bounds = (-0.4, -0.02);
    let b = continue_branch(&prob, start, &opts).unwrap();
    let folds: Vec<_> = b.special.iter().filter(|s| s.kind == SpecialKind::Fold).collect();
    assert_eq!(folds.len(), 1, "{:?}", b.special);
    let f = folds[0];
    assert!(f.located);
    assert!((f.param + 0.25).abs() < 1e-8, "fold at μ = {}", f.param);
    assert!((f.period - field.period_of_radius(0.5f64.sqrt())).abs() < 1e-7, "{}", f.period);
    assert!((f.floquet.multipliers[1].re - 1.0).abs() < 1e-4, "{:?}", f.floquet.multipliers);
    // no other special point but the fold
    assert!(b.special.iter().all(|s| s.kind == SpecialKind::Fold), "{:?}", b.special);
    let mut saw_inner = false;
    for p in &b.points {
        let x = &p.cycle.points[0];
        let r = (x[0] * x[0] + x[1] * x[1]).sqrt();
        assert!((FoldOfCycles::mu_of_radius(r) - p.cycle.param).abs() < 1e-9, "on the circle μ(R)");
        assert!((p.cycle.period - field.period_of_radius(r)).abs() < 1e-9);
        let exact = field.multiplier_of_radius(r);
        assert!((p.floquet.multipliers[1].re - exact).abs() < 1e-8 * exact.max(1.0), "{} vs {exact}", p.floquet.multipliers[1].re);
        assert!(p.floquet.trivial_deviation < 1e-9);
        assert_eq!(p.floquet.stable, r * r > 0.5, "R² = {}", r * r);
        saw_inner |= r * r < 0.45;
    }
    assert!(saw_inner, "the branch went round the fold onto the inner cycles");
    assert!(matches!(b.termination, Termination::LeftBounds { .. }), "{:?}", b.termination);
}

/// At a = 1 the two families exchange stability at ψ = π/2, where a complex
/// pair of multipliers crosses the unit circle (the paper's "intersection
/// line seemingly close to ψ = π/2"); the detector labels it NS and locates
/// it at π/2 to 10⁻⁸.
#[test]
fn stability_exchange_at_psi_half_pi() {
    let sw = Swimmer::paper_helix();
    let b = continue_swimmer(&sw, &BranchSpec::psi(1.0, 1.3, 1.8)).unwrap();
    let ns: Vec<_> = b.special_rows().into_iter().filter(|s| s.kind == SpecialKind::NeimarkSacker).collect();
    assert_eq!(ns.len(), 1, "{:?}", b.special_rows());
    assert!((ns[0].psi - FRAC_PI_2).abs() < 1e-8, "{}", ns[0].psi);
    let rows = b.rows();
    assert!(rows.first().unwrap().stable && !rows.last().unwrap().stable);
    assert!(rows.iter().all(|r| r.lift == -1));
}

/// Every branch check on the paper's helix, with its numbers (about two
/// minutes): `cargo test --release --test suite orbits:: -- --ignored --nocapture`.
#[test]
#[ignore = "about two minutes: the branch checks in full"]
fn branch_checks_on_the_paper_helix() {
    let sw = Swimmer::paper_helix();
    let r = magswim::orbits::checks::report(&sw).unwrap();
    println!("{}", serde_json::to_string_pretty(&r).unwrap());
    assert_eq!(r.closure_0159.verdict, Verdict::Confirmed);
    assert_eq!(r.direct_0159.verdict, Verdict::Confirmed);
    assert_eq!(r.symmetry_0159.verdict, Verdict::Confirmed);
    for o in &r.orders {
        assert_eq!(o.verdict, Verdict::Confirmed, "{o:?}");
    }
    for e in &r.exponents {
        assert_eq!(e.verdict, Verdict::Confirmed, "{e:?}");
    }
    for f in &r.families {
        assert_eq!(f.verdict, Verdict::Confirmed, "{f:?}");
    }
    // the paper's bound at a = 10⁻³ holds on both sides; at 0.0159 and
    // 0.0208 it holds on the left and fails on the right, where the error
    // reaches the bound at the same distance from π/2 + ι as on the left
    // from π/2 − ι (the helix's dynamics is symmetric under ψ ↦ π − ψ)
    assert_eq!(r.bounds[0].verdict, Verdict::Confirmed);
    for b in &r.bounds[1..] {
        assert_eq!(b.sides[0].verdict, Verdict::Confirmed, "{b:?}");
        assert_eq!(b.sides[1].verdict, Verdict::Refuted, "{b:?}");
        let (l, rt) = (b.sides[0].margin_needed.unwrap(), b.sides[1].margin_needed.unwrap());
        assert!((l - rt).abs() < 1e-6, "{l} vs {rt}");
    }
}

/// The figures are written as SVG (a reduced families figure: two
/// Mason numbers).
#[test]
fn figures_are_written() {
    let sw = Swimmer::paper_helix();
    let dir = std::env::temp_dir().join(format!("magswim-orbits-{}", std::process::id()));
    let p1 = dir.join("small-a-comp-right.svg");
    let d = magswim::orbits::branch_figures::small_a_comp_right(&sw, &p1).unwrap();
    assert_eq!(d.curves.len(), 2);
    for (a, num, _) in &d.curves {
        // the continued periods start at 2π/a-ish near ψ = 0 and π
        let t0 = num.iter().filter(|p| p.0.is_finite()).map(|p| p.1).fold(f64::INFINITY, f64::min);
        assert!((t0 * a / (2.0 * PI) - 1.0).abs() < 0.05, "a = {a}: {t0}");
    }
    let fig = magswim::orbits::branch_figures::small_a_comp_right_figure(&sw).unwrap();
    // one panel per periodic range, each on its own side of cos ψ = 0
    assert_eq!(fig.panels.len(), 2);
    for (k, p) in fig.panels.iter().enumerate() {
        assert!(p.is_well_formed() && p.series.len() == 4, "{}", p.title);
        let sign = if k == 0 { 1.0 } else { -1.0 };
        assert!(p.series.iter().all(|s| s.points.iter().all(|q| q.0 * sign > 0.0)), "{}", p.title);
    }
    let svg = std::fs::read_to_string(&p1).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("cos ψ") && svg.contains("a = 0.0159"));
    let p2 = dir.join("families.svg");
    let opts = magswim::orbits::branch_figures::FamiliesOptions { a_levels: vec![0.3, 1.0], max_period: 1e3, psi_margin: 0.05 };
    let f = magswim::orbits::branch_figures::families(&sw, &p2, &opts).unwrap();
    assert!(f.failures.is_empty(), "{:?}", f.failures);
    assert_eq!(f.special.iter().filter(|s| s.kind == SpecialKind::NeimarkSacker).count(), 2, "{:?}", f.special);
    assert!(f.points.iter().any(|p| p.stable_a()) && f.points.iter().any(|p| p.stable_b()));
    assert!(std::fs::read_to_string(&p2).unwrap().contains("family B"));
    // the same as data for the shared renderer of `magswim figures`
    let fig = magswim::orbits::branch_figures::families_figure(&f);
    assert!(fig.panels.iter().all(|p| p.is_well_formed()));
    let svg = magswim::figures::render(&fig, &dir, magswim::figures::Format::Svg).unwrap();
    assert!(std::fs::metadata(svg).unwrap().len() > 1000);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Bad input gives typed errors, not panics.
#[test]
fn bad_input_is_refused() {
    let sw = Swimmer::paper_helix();
    assert!(SwimmerCycles::new(&sw, -1.0, 1.0, SwimmerParam::Psi, 1e-12).is_err());
    assert!(SwimmerCycles::new(&sw, 1.0, PI, SwimmerParam::Psi, 1e-12).is_err());
    assert!(SwimmerCycles::new(&sw, 1.0, 1.0, SwimmerParam::Psi, 0.5).is_err());
    assert!(continue_swimmer(&sw, &BranchSpec::psi(0.0159, 2.9, 4.0)).is_err());
    assert!(continue_swimmer(&sw, &BranchSpec::a(2.9, 0.0159, -1.0)).is_err());
    // the low-a formula has no cycle inside the equilibrium band
    assert!(continue_swimmer(&sw, &BranchSpec::psi(0.0159, FRAC_PI_2, 1.6).starting(StartFrom::LowAFormula)).is_err());
    let mut o = ContinuationOptions::to(1.0);
    o.h_min = 0.0;
    let prob = EuclideanCycles::new(FoldOfCycles { twist: 0.0 }, -0.1, 1e-12);
    assert!(matches!(continue_branch(&prob, outer_cycle(&prob, -0.1), &o), Err(OrbitError::Options(_))));
}

// ------------------------------------------------------- shared pieces

/// The outer cycle of [`FoldOfCycles`] at μ, perturbed off the circle.
fn outer_cycle(prob: &EuclideanCycles<FoldOfCycles>, mu: f64) -> Cycle<Vec<f64>> {
    let r2 = 0.5 * (1.0 + (1.0 + 4.0 * mu).sqrt());
    let r = r2.sqrt();
    Cycle { points: vec![vec![r * 1.01, 0.02]], period: prob.field.period_of_radius(r) * 1.01, param: mu }
}

/// A problem whose monodromy is wrong by 10⁻⁴: the gate must refuse it.
struct Corrupted(EuclideanCycles<FoldOfCycles>);

impl CycleProblem for Corrupted {
    type State = Vec<f64>;
    fn dim(&self) -> usize {
        self.0.dim()
    }
    fn param(&self) -> f64 {
        self.0.param()
    }
    fn with_param(&self, p: f64) -> Result<Self, OrbitError> {
        Ok(Corrupted(self.0.with_param(p)?))
    }
    fn param_valid(&self, p: f64) -> bool {
        self.0.param_valid(p)
    }
    fn param_name(&self) -> &'static str {
        "mu"
    }
    fn flow(&self, x: &Vec<f64>, t: f64) -> Result<Flow<Vec<f64>>, OrbitError> {
        let mut f = self.0.flow(x, t)?;
        f.monodromy *= 1.0 + 1e-4;
        Ok(f)
    }
    fn retract(&self, x: &Vec<f64>, v: &[f64]) -> Vec<f64> {
        self.0.retract(x, v)
    }
    fn chart(&self, x: &Vec<f64>, y: &Vec<f64>) -> Vec<f64> {
        self.0.chart(x, y)
    }
    fn velocity(&self, x: &Vec<f64>) -> Vec<f64> {
        self.0.velocity(x)
    }
}
