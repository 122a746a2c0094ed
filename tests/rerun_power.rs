//! The power of the studies whose measurement uses the formula under test
//! (`claims::rerun`): each such claim declares what it uses, and its quick
//! study re-run with that use changed by 1 % is refuted (a formula) or
//! unmoved (a weight), on the paper helix and on `generic-body`. The guiding
//! system's re-runs take minutes: they are `tests/high_a.rs`'s ignored
//! `a_one_percent_error_in_g2_is_refuted_by_the_quick_study`.

use magswim::claims::engine::{Verdict, study};
use magswim::claims::power::{PowerKind, UseRole};
use magswim::claims::registry;
use magswim::claims::rerun::{rerun_factors, rerun_power};
use magswim::swimmer::{Swimmer, file};

/// A claim is marked formula-dependent exactly when it declares the uses a
/// re-run can change, and each use can be planted.
#[test]
fn formula_dependent_claims_declare_their_uses() {
    for c in registry::all() {
        let id = c.info().id;
        let uses = c.formula_uses();
        assert_eq!(c.power_kind() == PowerKind::FormulaDependent, !uses.is_empty(), "{id}: power kind {:?}, uses {uses:?}", c.power_kind());
        for u in uses {
            let planted = c.planted(u.name, 1.01).unwrap_or_else(|| panic!("{id}: `{}` cannot be planted", u.name));
            assert_eq!(planted.info().id, id);
            assert!(c.planted("no such use", 1.01).is_none(), "{id}");
        }
    }
}

/// The re-runs of the cheap formula-dependent studies: the first-order side
/// that `second-order-eq/corrected` subtracts, the arccos term that
/// `low-a/equilibrium` starts Newton's method from, each off by ±1 % or
/// flipped, are refuted; the weight of the corrected centre's and radius's
/// blocks, off by ±1 %, leaves them confirmed.
#[test]
fn a_changed_use_of_the_formula_is_refuted_and_a_changed_weight_is_not() {
    let ids = [
        "small-psi/second-order-eq/corrected",
        "low-a/equilibrium",
        "small-psi/circle-centre/corrected",
        "small-psi/circle-radius/corrected",
    ];
    for sw in [Swimmer::paper_helix(), file::shipped("generic-body").unwrap()] {
        for id in ids {
            let c = registry::find(id).unwrap();
            let unchanged = study(c.as_ref(), &sw, true).unwrap();
            assert_eq!(unchanged.verdict, Verdict::Confirmed, "{id} on {}: {}", sw.name, unchanged.reason);
            let runs = rerun_power(c.as_ref(), &sw, Some(unchanged.verdict)).unwrap();
            let expected: usize = c.formula_uses().iter().map(|u| rerun_factors(u.role).len()).sum();
            assert_eq!(runs.len(), expected, "{id}");
            for r in &runs {
                let want = match r.role {
                    UseRole::Formula => Verdict::Refuted,
                    UseRole::Weight => Verdict::Confirmed,
                };
                assert_eq!(r.verdict, want, "{id} on {}: {} × {}", sw.name, r.term, r.factor);
                assert!(r.as_required);
            }
        }
    }
}
