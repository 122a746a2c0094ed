//! Property tests over random swimmers: the generators' stated margins, the
//! algebraic claims of sections 2 and 3 at working precision (f64 and 256
//! bits, and through the claims' own verdicts), the invariance of the
//! invariants, and a quick dynamic property of the small-a period.
//!
//! A failing property is a finding: it is reported with its shrunk
//! swimmer, never weakened. Case counts keep the file's runtime within a
//! few seconds of `cargo test --release`; the dynamic property is the
//! expensive one (8 cases).

use crate::common;

use std::f64::consts::{FRAC_PI_2, PI};

use magswim::claims::engine::{Verdict, run_points, study};
use magswim::claims::low_a::{PeriodIntegral, period_integral};
use magswim::paper::low_a::period_formula;
use magswim::claims::model::{iota_zeta_residuals, svd_residuals};
use magswim::claims::{Claim, Point, registry};
use magswim::dynamics::Params;
use magswim::linalg::{Mat3, Vec3};
use magswim::real::{Mpfr, Real};
use magswim::swimmer::random::{MAX_CONDITION, MAX_CONDITION_WIDE, MAX_SIGMA1, MIN_SIGMA_RATIO, MIN_SIGMA2};
use magswim::swimmer::{Decimal, MatrixKind, Swimmer};
use magswim::tolerances::{BOUNDARY_MARGIN, IDENTITY_ULPS};
use proptest::prelude::*;

/// The identity rule of the claims engine at `bits`: 10⁴ ulps.
fn ulps(bits: i32) -> f64 {
    IDENTITY_ULPS * 2f64.powi(1 - bits)
}

/// The swimmer of `m22` and `moment` in the body frame.
fn from_block(m22: &Mat3<f64>, moment: [f64; 3]) -> Swimmer {
    Swimmer::new(
        "rotated",
        "",
        None,
        None,
        MatrixKind::RotationalMobility,
        m22.0.iter().map(|r| r.iter().map(|&x| Decimal::from_f64(x)).collect()).collect(),
        moment.map(Decimal::from_f64),
    )
    .expect("a rotated valid swimmer is valid")
}

proptest! {
    #![proptest_config(common::seeded(64, "random_swimmers/1"))]

    /// The margins stated for `common::swimmer()` hold.
    #[test]
    fn standard_family_keeps_its_margins(spec in common::swimmer_spec()) {
        let sw = spec.build().unwrap();
        let d = &sw.d;
        prop_assert!(d.sigma2 >= MIN_SIGMA2 * (1.0 - 1e-12), "σ₂ = {} for {spec:?}", d.sigma2);
        prop_assert!(d.sigma1 / d.sigma2 > MIN_SIGMA_RATIO, "σ₁/σ₂ = {} for {spec:?}", d.sigma1 / d.sigma2);
        prop_assert!(d.sigma1 <= MAX_SIGMA1, "σ₁ = {} for {spec:?}", d.sigma1);
        prop_assert!(common::condition(&d.m22) <= MAX_CONDITION, "κ = {} for {spec:?}", common::condition(&d.m22));
        // the family's limit on ι: tan ι = ‖A′⁻¹v‖ ≤ 0.3
        prop_assert!(d.iota <= 0.3f64.atan() + 1e-12, "ι = {} for {spec:?}", d.iota);
    }

    /// `InvariantSpec` builds swimmers with exactly the σ₁, σ₂, ι asked for
    /// (ζ up to the sign convention of β₁, i.e. mod π) and κ(M₂₂) within
    /// its bound.
    #[test]
    fn wide_family_has_its_invariants(sw in common::swimmer_wide()) {
        let d = &sw.d;
        let spec = sw.spec;
        let (s1, s2) = spec.sigmas();
        prop_assert!((d.sigma1 - s1).abs() <= 1e-12 * s1 && (d.sigma2 - s2).abs() <= 1e-12 * s1, "{sw:?}");
        let kappa = common::condition(&d.m22);
        prop_assert!((d.iota - spec.iota).abs() <= 1e-12 * kappa, "{sw:?}: ι = {}", d.iota);
        if spec.iota > 1e-3 {
            let dz = (d.zeta - spec.zeta).rem_euclid(PI);
            prop_assert!(dz.min(PI - dz) <= 1e-11 * kappa / spec.iota, "{sw:?}: ζ = {}", d.zeta);
        }
        prop_assert!(kappa <= MAX_CONDITION_WIDE, "{sw:?}: κ = {kappa}");
    }

    /// `swimmer/svd-frames` in f64, to 10⁴ ulps (the engine's identity rule)
    /// on the standard family.
    #[test]
    fn svd_frames_hold_in_f64(sw in common::swimmer()) {
        for r in svd_residuals(&sw.d) {
            prop_assert!(r <= ulps(53), "residual {r:e} for {:?}", sw.description);
        }
    }

    /// `swimmer/iota-zeta` in f64, to 10⁴ ulps, on the standard family.
    #[test]
    fn iota_zeta_reconstruct_eta0(sw in common::swimmer()) {
        let (pred, meas) = iota_zeta_residuals(&sw.d);
        for (p, m) in pred.iter().zip(&meas) {
            prop_assert!((p - m).abs() <= ulps(53), "residual {:e} for {:?}", p - m, sw.description);
        }
    }

    /// `swimmer/svd-frames` and `swimmer/iota-zeta` in f64 on the wide
    /// family, to 10⁴ ulps times κ(M₂₂): η₀ = M₂₂⁻¹m/‖M₂₂⁻¹m‖ carries the
    /// conditioning of the inverse.
    #[test]
    fn svd_frames_and_iota_zeta_hold_in_f64_over_all_iota(sw in common::swimmer_wide()) {
        let tol = ulps(53) * common::condition(&sw.d.m22);
        let (pred, meas) = iota_zeta_residuals(&sw.d);
        let iz = pred.iter().zip(&meas).map(|(p, m)| (p - m).abs());
        for r in svd_residuals(&sw.d).into_iter().chain(iz) {
            prop_assert!(r <= tol, "residual {r:e} > {tol:e} for {sw:?}");
        }
    }

    /// σ₁, σ₂ and ι do not depend on the body frame: rotating M₂₂ and m by
    /// the same rotation leaves them unchanged, and ζ changes at most by π
    /// (the sign convention of β₁ is tied to the components).
    #[test]
    fn invariants_do_not_depend_on_the_body_frame(sw in common::swimmer_wide(), f in common::frame()) {
        let d = &sw.d;
        let rotated = from_block(&f.mul_mat(&d.m22).mul_mat(&f.transpose()), f.mul_vec(&d.moment).0);
        let e = &rotated.d;
        let kappa = common::condition(&d.m22);
        prop_assert!((e.sigma1 - d.sigma1).abs() <= 1e-13 * d.sigma1 && (e.sigma2 - d.sigma2).abs() <= 1e-13 * d.sigma1, "{sw:?}");
        prop_assert!((e.iota - d.iota).abs() <= 1e-12 * kappa, "{sw:?}: ι {} vs {}", e.iota, d.iota);
        if d.iota > 1e-3 {
            let dz = (e.zeta - d.zeta).rem_euclid(PI);
            prop_assert!(dz.min(PI - dz) <= 1e-11 * kappa / d.iota, "{sw:?}: ζ {} vs {}", e.zeta, d.zeta);
        }
        // and the frames rotate with the body (up to the sign of β₁)
        let b1 = f.mul_vec(&d.beta[1]);
        prop_assert!(b1.dot(&e.beta[1]).abs() > 1.0 - 1e-12, "{sw:?}");
    }

    /// The f64 and the 256-bit derived data agree (the f64 path is not
    /// merely self-consistent): σ₁, σ₂, ι to 10⁴ ulps × κ, ζ to that over ι.
    #[test]
    fn f64_and_mpfr_derived_data_agree(sw in common::swimmer_wide()) {
        let h = sw.derived_at::<Mpfr>(256).unwrap();
        let d = &sw.d;
        let tol = ulps(53) * common::condition(&d.m22);
        prop_assert!((h.sigma1.to_f64() - d.sigma1).abs() <= tol * d.sigma1, "{sw:?}");
        prop_assert!((h.sigma2.to_f64() - d.sigma2).abs() <= tol * d.sigma1, "{sw:?}");
        prop_assert!((h.iota.to_f64() - d.iota).abs() <= tol, "{sw:?}");
        if d.iota > 1e-3 {
            let dz = (h.zeta.to_f64() - d.zeta).abs();
            let dz = dz.min(2.0 * PI - dz);
            prop_assert!(dz <= tol / d.iota, "{sw:?}: ζ {} vs {}", h.zeta.to_f64(), d.zeta);
        }
    }
}

proptest! {
    #![proptest_config(common::seeded(16, "random_swimmers/2"))]

    /// `swimmer/svd-frames` at 256 bits: the decimals of the swimmer are
    /// re-parsed at 256 bits and every residual is within the engine's rule.
    #[test]
    fn svd_frames_hold_in_mpfr(sw in common::swimmer()) {
        let d = sw.derived_at::<Mpfr>(256).unwrap();
        for r in svd_residuals(&d) {
            prop_assert!(r.to_f64() <= ulps(256), "residual {:e}", r.to_f64());
        }
    }

    /// The claims `swimmer/svd-frames` and `swimmer/iota-zeta` themselves
    /// (their studies, their verdicts) confirm on random swimmers over all ι.
    #[test]
    fn the_frame_claims_confirm_over_all_iota(sw in common::swimmer_wide()) {
        for id in ["swimmer/svd-frames", "swimmer/iota-zeta"] {
            let c = registry::find(id).unwrap();
            let r = study(c.as_ref(), &sw, true).unwrap();
            prop_assert_eq!(r.verdict, Verdict::Confirmed, "{}: {} for {:?}", r.claim, r.reason, sw);
        }
    }
}

/// ψ on the periodic side of the small-a theory, at least [`BOUNDARY_MARGIN`]
/// outside \[π/2 − ι, π/2 + ι\] and 0.05 from 0 and π: `u` ∈ \[0, 1\] places it.
fn periodic_psi(iota: f64, u: f64, upper: bool) -> f64 {
    let (lo, hi) = (0.05, FRAC_PI_2 - iota - BOUNDARY_MARGIN);
    let x = lo + (hi - lo) * u;
    if upper { PI - x } else { x }
}

proptest! {
    #![proptest_config(common::seeded(32, "random_swimmers/3"))]

    /// `low-a/period-integral/corrected` in f64 and at 256 bits: the
    /// quadrature equals sign(cos ψ) 2π cos ι/√(cos(ι+ψ) cos(ι−ψ)) on both
    /// sides of the band, and the printed (positive) closed form equals it
    /// for ψ < π/2 − ι.
    #[test]
    fn period_integral_matches_the_corrected_closed_form(
        sw in common::swimmer_wide(),
        u in 0i32..=1000,
        upper in any::<bool>(),
    ) {
        let psi = periodic_psi(sw.d.iota, f64::from(u) / 1000.0, upper);
        let p = Params::new(1.0, psi).unwrap();
        let integral = period_integral(&sw.d, &p);
        let closed = period_formula(&sw.d, &p);
        let sign = psi.cos().signum();
        prop_assert!((integral - sign * closed).abs() <= ulps(53) * closed * common::condition(&sw.d.m22),
            "ψ = {psi}: integral {integral}, closed form {closed} for {sw:?}");
        let h = sw.derived_at::<Mpfr>(256).unwrap();
        let ph = Params::<Mpfr>::from_f64(1.0, psi, 256).unwrap();
        let ih = period_integral(&h, &ph);
        let ch = period_formula(&h, &ph);
        let res = (ih - &(ch.clone() * &ph.cos_psi.signum_like())).abs().to_f64();
        prop_assert!(res <= ulps(256) * ch.to_f64(), "ψ = {psi}: residual {res:e} at 256 bits for {sw:?}");
    }

    /// The printed `low-a/period-integral` is refuted for ψ > π/2 + ι on
    /// every random swimmer (the integrand is negative there; the printed
    /// right side is positive), and confirmed for ψ < π/2 − ι: the claim's
    /// own verdicts, at 256 bits.
    #[test]
    fn printed_period_integral_fails_exactly_above_the_band(
        sw in common::swimmer_wide(),
        u in 0i32..=1000,
    ) {
        let u = f64::from(u) / 1000.0;
        let below = Point::new(1.0, periodic_psi(sw.d.iota, u, false));
        let above = Point::new(1.0, periodic_psi(sw.d.iota, u, true));
        let printed = PeriodIntegral { corrected: false }.row();
        let corrected = PeriodIntegral { corrected: true }.row();
        prop_assert_eq!(run_points(printed.as_ref(), &sw, &[below]).unwrap().verdict, Verdict::Confirmed, "{:?}", sw);
        prop_assert_eq!(run_points(printed.as_ref(), &sw, &[above]).unwrap().verdict, Verdict::Refuted, "{:?}", sw);
        prop_assert_eq!(run_points(corrected.as_ref(), &sw, &[below, above]).unwrap().verdict, Verdict::Confirmed, "{:?}", sw);
    }
}

proptest! {
    #![proptest_config(common::seeded(8, "random_swimmers/4"))]

    /// Quick dynamic property of `low-a/period` (periodlowa): on a random
    /// swimmer (ι up to 1.2) at a random ψ on the periodic side, the claim's
    /// study over a = 0.2σ₂ … 0.2σ₂/2⁸ (nine values, one more than the
    /// registry's full study) confirms the relative error O(a) (the engine's
    /// verdict: order nearest the limit ≥ 1 − 0.3); where the error changes
    /// sign too near the end of the sequence, three halvings more decide.
    ///
    /// Finding (first run of this property, with three points a = 0.1σ₂,
    /// 0.05σ₂, 0.025σ₂): on some swimmers the period error changes sign near
    /// a ≈ 0.07σ₂ — T = T₀/a + C + C₂a + …, and C + C₂a vanishes there — so a
    /// three-point fit across the crossover gives order 0.27 and refutes a
    /// true claim. The shrunk case is pinned in
    /// `period_error_changes_sign_on_some_swimmers` below; the property now
    /// uses a deeper sequence, where the asymptotic regime is, and the engine
    /// fits only the points a factor 4 beyond a sign change of the error.
    #[test]
    fn low_a_period_converges_at_order_one(
        sw in common::swimmer_wide(),
        u in 0i32..=1000,
        upper in any::<bool>(),
    ) {
        let psi = periodic_psi(sw.d.iota, f64::from(u) / 1000.0, upper);
        let seq = |n: i32| -> Vec<Point> { (0..n).map(|k| Point::new(0.2 * sw.d.sigma2 / 2f64.powi(k), psi)).collect() };
        let mut r = run_points(period_claim().as_ref(), &sw, &seq(9)).unwrap();
        // a sign change of the error deep in the sequence (the O(1) term of
        // the period nearly cancels on some bodies at ψ > π/2) leaves too few
        // points beyond it: three halvings more, and then it must confirm
        if r.verdict == Verdict::Inconclusive && r.reason.contains("changes sign") {
            r = run_points(period_claim().as_ref(), &sw, &seq(12)).unwrap();
        }
        prop_assert_eq!(r.verdict, Verdict::Confirmed, "ψ = {}: {} for {:?}", psi, r.reason, sw);
    }
}

/// The strategies build every value they promise (a smoke test of the
/// SPD block and the unit vectors, whose margins are by construction).
#[test]
fn spd_blocks_and_unit_vectors_are_what_they_say() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    for _ in 0..64 {
        let m = common::spd_block(0.02, 100.0).new_tree(&mut runner).unwrap().current();
        let k = common::condition(&m);
        assert!(k <= 100.0 * (1.0 + 1e-9), "κ = {k}");
        let v: Vec3<f64> = common::unit_vector().new_tree(&mut runner).unwrap().current();
        assert!((v.norm() - 1.0).abs() < 1e-15);
    }
}

/// The shrunk counterexample of the first version of
/// `low_a_period_converges_at_order_one`: the signed period error
/// (formula − measured) is +2.03 at a = 0.01 and −0.52 at a = 0.0025, tends
/// to −1.3 as a → 0 (so the relative error is O(a) with the constant
/// 1.3/T₀·a). The engine sees the sign change between a = 0.01 and 0.005
/// and fits only a ≤ 0.0025 (a factor 4 beyond it), where the order is
/// ≈ 0.9: confirmed. For the paper helix the constant vanishes and the error
/// is O(a²).
#[test]
fn period_error_changes_sign_on_some_swimmers() {
    let sw = magswim::swimmer::random::InvariantSpec { frame: [0.0, 0.0, 0.0], sigma2: 0.05, ratio: 1.68, iota: 0.92, zeta: 5.612, delta: 1.09 }
        .build()
        .unwrap();
    let psi = 2.86623430653209;
    let pts: Vec<Point> = (0..9).map(|k| Point::new(0.2 * sw.d.sigma2 / 2f64.powi(k), psi)).collect();
    let r = run_points(period_claim().as_ref(), &sw, &pts).unwrap();
    let signed: Vec<f64> = r.points.iter().map(|p| p.predicted[0] - p.measured[0]).collect();
    assert!(signed[0] > 1.0 && signed[2] < -0.3, "{signed:?}");
    assert!((signed[5] + 1.3).abs() < 0.1, "{signed:?}");
    assert_eq!(r.verdict, Verdict::Confirmed, "{}", r.reason);
    assert!(r.reason.contains("changes sign"), "{}", r.reason);
}

/// The registered `low-a/period`.
fn period_claim() -> Box<dyn Claim> {
    registry::find("low-a/period").unwrap()
}
