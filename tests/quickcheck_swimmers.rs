//! Writing your own property with the crate's `quickcheck::Arbitrary`
//! impls (`magswim::swimmer::random::quick`): a property is a function of
//! a `RandomSwimmer`, or of a (swimmer, a, ψ) case in a regime (`LowA`,
//! `HighA`, `SmallPsi`), and quickcheck draws, checks and shrinks.

use magswim::claims::low_a::{period_formula, period_integral};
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
    QuickCheck::new().tests(100).quickcheck(prop as fn(LowA) -> TestResult);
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
    QuickCheck::new().tests(100).quickcheck(high as fn(HighA) -> bool);
    QuickCheck::new().tests(100).quickcheck(small as fn(SmallPsi) -> bool);
    QuickCheck::new().tests(100).quickcheck(ordered as fn(RandomSwimmer) -> bool);
}
