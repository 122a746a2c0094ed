//! Section 5 (small sin ψ): every claim as a proof check on the paper's
//! helix, the algebraic ones also on random swimmers, and the numerical
//! ones also on a fixed random swimmer (the helix has A diagonal and
//! β₀·Pβ₂ = 0 by its mirror symmetry, which hides errors in the terms
//! those kill).

use crate::common;

use std::f64::consts::PI;

use magswim::claims::engine::{Verdict, check, study};
use magswim::claims::small_psi::{self, DetIdentity, OrbitQuantity, orbit_row};
use magswim::paper::small_psi::{FirstOrder, SecondOrder, centre, m_first, radius};
use magswim::claims::{Claim, Point};
use magswim::fit;
use magswim::swimmer::Swimmer;
use proptest::prelude::*;

/// The verdict the suite expects of each claim of the section on the
/// paper's helix: every printed formula found wrong is refuted, every
/// corrected one and every printed one that holds is confirmed.
fn expected(id: &str) -> Verdict {
    if common::PRINTED_MISPRINTS.contains(&id) { Verdict::Refuted } else { Verdict::Confirmed }
}

/// Every small-ψ claim's quick study on the paper's helix, with the orders.
#[test]
fn every_small_psi_claim_on_the_paper_helix() {
    let sw = Swimmer::paper_helix();
    let claims = small_psi::claims();
    assert!(claims.len() >= 23);
    for c in &claims {
        let r = study(c.as_ref(), &sw, true).unwrap();
        let id = c.info().id;
        assert_eq!(r.verdict, expected(id), "{id}: {}", r.reason);
        if let (Some(claimed), Some(q)) = (r.claimed_order, r.measured_order) {
            match (r.verdict, c.info().kind) {
                (Verdict::Confirmed, magswim::claims::ClaimKind::Asymptotic { .. }) => {
                    assert!(q > claimed - 0.3, "{id}: order {q}")
                }
                (Verdict::Confirmed, _) => {
                    // an exponent claim: the claimed exponent ± 0.1 is
                    // refuted by the same measurements
                    let shift = r.power.as_ref().and_then(|p| p.smallest_exponent_shift_detected);
                    assert!(shift.is_some_and(|d| d <= 0.1), "{id}: exponent {q}, shift detected {shift:?}")
                }
                _ => {}
            }
        }
        // every term of a confirmed study's prediction: a 10 % error in it
        // is refuted (the small terms included, not only the leading one)
        if r.verdict == Verdict::Confirmed {
            if let Some(p) = &r.power {
                for t in p.terms.iter().filter(|t| !t.vanishes) {
                    assert!(t.smallest_relative_detected.is_some_and(|d| d <= 0.1), "{id}: term {} {t:?}", t.name);
                }
            }
        }
    }
}

/// The orders that make the refutations: the printed formulas' errors do
/// not shrink at the claimed rate, by a margin far beyond the slack.
#[test]
fn printed_formulas_fail_by_whole_orders() {
    let sw = Swimmer::paper_helix();
    for (claim, order_at_most) in [
        (claim("small-psi/rhs-expansion"), 2.1),
        (claim("small-psi/zeroth-sol"), 1.1),
        (claim("small-psi/field-magnetic-frame"), 2.1),
        (orbit_row(OrbitQuantity::Centre { corrected: false }), 1.1),
        (orbit_row(OrbitQuantity::Radius { corrected: false }), 1.1),
        (orbit_row(OrbitQuantity::SecondOrder { corrected: false }), 2.1),
    ] {
        let r = study(claim.as_ref(), &sw, true).unwrap();
        let q = r.measured_order.unwrap();
        assert!(q < order_at_most, "{}: order {q}", claim.info().id);
    }
}

/// The numerical claims at one block on a random swimmer whose A is not
/// diagonal and whose β₀·Pβ₂ ≠ 0: the printed τ̃, centre and radius are
/// refuted there too, the corrected ones and u⁽¹⁾ confirmed.
#[test]
fn orbit_claims_on_a_random_swimmer() {
    let sw = small_psi::skew_swimmer().unwrap();
    let a = sw.d.a_matrix.0;
    assert!(a[0][1].abs() > 1e-3, "the test swimmer must have a non-diagonal A");
    assert!(sw.d.beta_p_beta(0, 2).abs() > 1e-3);
    let pt = Point::new(0.3, (0.02f64).asin());
    let pt_minus = Point::new(2.0, PI - (0.02f64).asin());
    for (what, verdict) in [
        (OrbitQuantity::U1, Verdict::Confirmed),
        (OrbitQuantity::Tau1 { corrected: false }, Verdict::Refuted),
        (OrbitQuantity::Tau1 { corrected: true }, Verdict::Confirmed),
        (OrbitQuantity::MagneticFrame, Verdict::Confirmed),
        (OrbitQuantity::Centre { corrected: false }, Verdict::Refuted),
        (OrbitQuantity::Centre { corrected: true }, Verdict::Confirmed),
        (OrbitQuantity::Radius { corrected: false }, Verdict::Refuted),
        (OrbitQuantity::Radius { corrected: true }, Verdict::Confirmed),
        (OrbitQuantity::SecondOrder { corrected: false }, Verdict::Refuted),
        (OrbitQuantity::SecondOrder { corrected: true }, Verdict::Confirmed),
    ] {
        let c = orbit_row(what);
        for p in [pt, pt_minus] {
            let r = check(c.as_ref(), &sw, &p).unwrap();
            assert_eq!(r.verdict, verdict, "{} at a = {}, ψ = {}: {}", c.info().id, p.a, p.psi, r.reason);
        }
    }
}

prop_compose! {
    /// A swimmer with a generic rotational mobility M₂₂ = s BBᵀ + δI and a
    /// generic moment: unlike [`common::swimmer`], whose moment is weakly
    /// coupled to the plane ⊥ m, its A is far from diagonal in (β₁, β₂).
    /// Conditioned (by construction of the ranges) so that σ₂ > 0 and the
    /// gap σ₁ − σ₂ is not tiny; a failure to build is a finding.
    fn generic_swimmer()(b in proptest::array::uniform9(-1.0f64..1.0), delta in 0.05f64..0.5, m in common::unit_vector()) -> Option<Swimmer> {
        use magswim::swimmer::{Decimal, MatrixKind};
        let bm = [[b[0], b[1], b[2]], [b[3], b[4], b[5]], [b[6], b[7], b[8]]];
        let mut mm = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                mm[i][j] = (0..3).map(|k| bm[i][k] * bm[j][k]).sum::<f64>() * 0.5 + if i == j { delta } else { 0.0 };
            }
        }
        let sw = Swimmer::new(
            "generic",
            "generic SPD rotational mobility",
            None,
            None,
            MatrixKind::RotationalMobility,
            mm.iter().map(|r| r.iter().map(|&x| Decimal::from_f64(x)).collect()).collect(),
            m.0.map(Decimal::from_f64),
        ).ok()?;
        ((sw.d.sigma1 - sw.d.sigma2) > 1e-3 * sw.d.sigma1).then_some(sw)
    }
}

proptest! {
    #![proptest_config(common::seeded(8, "small_psi/1"))]

    /// The algebraic claims on random swimmers: the identity holds at 256
    /// bits, the printed expansions are refuted and the corrected confirmed.
    #[test]
    fn algebraic_claims_on_random_swimmers(sw in common::swimmer(), g in generic_swimmer(), a in 0.001f64..100.0, pick in any::<bool>()) {
        let sw = match (pick, g) { (true, Some(g)) => g, _ => sw };
        let r = check(DetIdentity.row().as_ref(), &sw, &Point::new(a, 0.1)).unwrap();
        prop_assert_eq!(r.verdict, Verdict::Confirmed, "{}", r.reason);
        let pt = Point::with_eps(a, 0.01f64.asin(), 0.01);
        let pairs: [(Box<dyn Claim>, Box<dyn Claim>); 5] = [
            (claim("small-psi/rhs-expansion"), claim("small-psi/rhs-expansion/corrected")),
            (claim("small-psi/zeroth-sol"), claim("small-psi/zeroth-sol/corrected")),
            (claim("small-psi/first-order-eq"), claim("small-psi/first-order-eq/corrected")),
            (claim("small-psi/second-order-eq"), claim("small-psi/second-order-eq/corrected")),
            (claim("small-psi/field-magnetic-frame"), claim("small-psi/field-magnetic-frame/corrected")),
        ];
        for (printed, corrected) in &pairs {
            let r = check(printed.as_ref(), &sw, &pt).unwrap();
            prop_assert_eq!(r.verdict, Verdict::Refuted, "{}: {}", printed.info().id, r.reason);
            let r = check(corrected.as_ref(), &sw, &pt).unwrap();
            prop_assert_eq!(r.verdict, Verdict::Confirmed, "{}: {}", corrected.info().id, r.reason);
        }
    }

    /// The closed forms of the circle against a circle fitted to the
    /// first-order curve itself (no integration): the corrected centre and
    /// radius are exact, the printed ones are not (for this swimmer and a).
    #[test]
    fn circle_closed_forms_against_the_first_order_curve(sw in common::swimmer(), g in generic_swimmer(), la in -3.0f64..2.0, minus in any::<bool>(), pick in any::<bool>()) {
        let sw = match (pick, g) { (true, Some(g)) => g, _ => sw };
        let a = 10f64.powf(la);
        let vs = if minus { -1.0 } else { 1.0 };
        let fo = FirstOrder::new(&sw.d, &a, &vs).unwrap();
        let eps = 1.0;
        let (x, y): (Vec<f64>, Vec<f64>) = (0..64)
            .map(|k| m_first(&fo, &(2.0 * PI * f64::from(k) / 64.0), &eps))
            .map(|m| (m.0[0], m.0[1]))
            .unzip();
        let c = fit::circle(&x, &y).unwrap();
        prop_assert!(c.residual < 1e-12 * c.r.max(1e-3), "the first-order curve is a circle: residual {}", c.residual);
        let m0 = centre(&sw.d, &a, &eps, true);
        let scale = 1.0 + c.cx.abs() + c.cy.abs();
        prop_assert!((m0[0] - c.cx).abs() < 1e-10 * scale && (m0[1] - c.cy).abs() < 1e-10 * scale, "centre {m0:?} vs ({}, {})", c.cx, c.cy);
        let r = radius(&sw.d, &a, &vs, &eps, true);
        prop_assert!((r - c.r).abs() < 1e-10 * (1.0 + c.r), "radius {r} vs {}", c.r);
        // the printed centre has the wrong sign of y wherever y ≠ 0
        let p0 = centre(&sw.d, &a, &eps, false);
        prop_assert!((p0[1] + m0[1]).abs() < 1e-12 * scale);
    }

    /// u⁽²⁾ solves its equation u̇⁽²⁾ = −A u⁽²⁾ + f on random swimmers.
    #[test]
    fn second_order_solves_its_equation(sw in common::swimmer(), g in generic_swimmer(), la in -2.0f64..1.5, minus in any::<bool>(), pick in any::<bool>()) {
        let sw = match (pick, g) { (true, Some(g)) => g, _ => sw };
        let a = 10f64.powf(la);
        let vs = if minus { -1.0 } else { 1.0 };
        let so = SecondOrder::new(&sw.d, &a, &vs).unwrap();
        let h = 1e-5;
        for phi in [0.2, 1.9, 4.4] {
            let up = so.u2(&(phi + h));
            let um = so.u2(&(phi - h));
            let au = sw.d.a_matrix.mul_vec(&so.u2(&phi));
            let f = so.forcing_at(&sw.d, &phi);
            for i in 0..2 {
                let du = (up[i] - um[i]) / (2.0 * h) * a;
                prop_assert!((du + au[i] - f[i]).abs() < 1e-6 * (1.0 + f[i].abs() + au[i].abs()));
            }
        }
    }
}

/// The registered claim `id`.
fn claim(id: &str) -> Box<dyn Claim> {
    magswim::claims::registry::find(id).unwrap()
}
