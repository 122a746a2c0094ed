//! Writing your own property with the crate's `quickcheck::Arbitrary`
//! impls (`magswim::swimmer::random::quick`): a property is a function of
//! a `RandomSwimmer`, or of a (swimmer, a, ψ) case in a regime (`LowA`,
//! `HighA`, `SmallPsi`), and quickcheck draws, checks and shrinks.

use crate::common;

use magswim::claims::low_a::period_integral;
use magswim::paper::low_a::{equilibrium_lambdas, period_formula};
use magswim::dynamics::Params;
use magswim::swimmer::random::quick::{HighA, LowA, RandomSwimmer, SmallPsi};
use quickcheck::{QuickCheck, TestResult};

/// The documented example: on the periodic side of the small-a regime the
/// printed period (periodlowa) is |∫ dλ/(dλ/dT)|/a, the period integral of
/// the λ equation divided by a (the corrected `low-a/period-integral`):
/// a property over random swimmers in five lines.
#[test]
fn example_the_printed_period_is_the_period_integral_over_a() {
    fn prop(c: LowA) -> TestResult {
        let p = Params::new(c.a, c.psi).unwrap();
        let t = period_formula(&c.swimmer.d, &p);
        let integral = period_integral(&c.swimmer.d, &p);
        TestResult::from_bool((integral.abs() / c.a - t).abs() <= 1e-9 * t)
    }
    QuickCheck::new().rng(common::quickcheck_gen("period-integral")).tests(100).quickcheck(prop as fn(LowA) -> TestResult);
}

/// The printed equilibria of section 3 are zeros of the printed λ equation
/// (dTlambda): cos ψ − sin ψ tan ι sin(λ± − ζ) = 0 at
/// λ± = ζ + π/2 ± arccos(cos ψ cos ι/(sin ψ sin ι)), on the equilibrium side
/// of every random swimmer. Catches a sign error on ζ or a swapped cos/sin in
/// either formula, which the shipped swimmers (ζ near 0 or π) cannot.
#[test]
fn the_printed_equilibria_are_zeros_of_the_lambda_equation() {
    fn prop(s: RandomSwimmer, u: u16) -> TestResult {
        let d = &s.d;
        if d.iota < 0.05 {
            return TestResult::discard();
        }
        // ψ inside (π/2 − ι, π/2 + ι), away from its ends
        let f = f64::from(u) / f64::from(u16::MAX);
        let psi = std::f64::consts::FRAC_PI_2 + (2.0 * f - 1.0) * 0.9 * d.iota;
        let Ok(p) = Params::new(0.01, psi) else { return TestResult::discard() };
        let (lm, lp) = equilibrium_lambdas(d, &p);
        let rate = |l: f64| psi.cos() - psi.sin() * d.iota.tan() * (l - d.zeta).sin();
        TestResult::from_bool(rate(lm).abs() <= 1e-9 && rate(lp).abs() <= 1e-9)
    }
    QuickCheck::new()
        .rng(common::quickcheck_gen("equilibria-zeros"))
        .tests(200)
        .quickcheck(prop as fn(RandomSwimmer, u16) -> TestResult);
}

/// The other regimes' cases are valid parameters, and σ₂ ≤ σ₁ everywhere.
#[test]
fn regime_cases_are_valid_parameters() {
    fn high(c: HighA) -> bool {
        Params::new(c.a, c.psi).is_ok() && c.swimmer.d.sigma2 <= c.swimmer.d.sigma1
    }
    fn small(c: SmallPsi) -> bool {
        Params::new(c.a, c.psi).is_ok()
    }
    fn ordered(s: RandomSwimmer) -> bool {
        s.d.sigma2 <= s.d.sigma1
    }
    QuickCheck::new().rng(common::quickcheck_gen("regimes-high")).tests(100).quickcheck(high as fn(HighA) -> bool);
    QuickCheck::new().rng(common::quickcheck_gen("regimes-small")).tests(100).quickcheck(small as fn(SmallPsi) -> bool);
    QuickCheck::new().rng(common::quickcheck_gen("regimes-ordered")).tests(100).quickcheck(ordered as fn(RandomSwimmer) -> bool);
}
