//! The expected cost of each claim's study, for the estimate of the time
//! left in `verify`'s progress bar: wall seconds of one study on one core,
//! measured with `magswim verify --format json` (its `seconds` per claim) on
//! the paper's helix, quick and full, on two shared cores (sums 116 s and
//! 187 s). Another swimmer or machine scales
//! them all alike, which leaves the bar's estimate (work left at the rate
//! measured so far) as good; a claim missing from the table counts as the
//! median study.

/// (claim id, quick seconds, full seconds).
const COSTS: &[(&str, f64, f64)] = &[
    ("swimmer/symmetrised-mobility", 0.00, 0.00),
    ("swimmer/svd-frames", 0.00, 0.00),
    ("swimmer/iota-zeta", 0.00, 0.00),
    ("swimmer/paper-helix", 0.00, 0.00),
    ("forms/equivalence", 0.68, 0.33),
    ("forms/quaternion-correction", 0.00, 0.00),
    ("forms/time-reversal-symmetry", 0.00, 0.00),
    ("low-a/inner-alignment", 1.25, 0.57),
    ("low-a/pb1", 1.24, 0.63),
    ("low-a/lambda-ode", 1.15, 0.50),
    ("low-a/regime-boundary", 0.00, 0.00),
    ("low-a/equilibrium-interval-iota", 0.06, 0.03),
    ("low-a/equilibrium", 0.00, 0.00),
    ("low-a/period", 4.45, 1.76),
    ("low-a/period-integral", 0.00, 0.02),
    ("low-a/period-integral/corrected", 0.08, 0.02),
    ("low-a/infinite-period", 0.94, 0.61),
    ("low-a/paper-error-bounds", 0.18, 0.12),
    ("high-a/g1", 0.00, 0.00),
    ("high-a/u1", 0.28, 0.07),
    ("high-a/g2", 0.88, 0.27),
    ("high-a/guiding-system", 8.00, 16.13),
    ("high-a/alignment", 39.66, 64.97),
    ("high-a/x-equilibrium", 0.02, 0.00),
    ("high-a/mismatch", 7.78, 24.69),
    ("high-a/tau1", 0.00, 0.00),
    ("high-a/drift-rate", 31.31, 41.32),
    ("small-psi/rhs-expansion", 0.04, 0.04),
    ("small-psi/rhs-expansion/corrected", 0.09, 0.03),
    ("small-psi/zeroth-sol", 0.00, 0.01),
    ("small-psi/zeroth-sol/corrected", 0.05, 0.01),
    ("small-psi/first-order-eq", 0.06, 0.03),
    ("small-psi/first-order-eq/corrected", 0.06, 0.03),
    ("small-psi/u1", 4.91, 13.57),
    ("small-psi/tau1", 0.03, 0.02),
    ("small-psi/tau1/corrected", 0.04, 13.76),
    ("small-psi/limits", 5.47, 2.86),
    ("small-psi/limits-low-a", 0.28, 0.07),
    ("small-psi/second-order-eq", 0.07, 0.02),
    ("small-psi/second-order-eq/corrected", 0.21, 0.02),
    ("small-psi/magnetic-frame", 0.35, 0.08),
    ("small-psi/det-identity", 0.01, 0.02),
    ("small-psi/circle-centre", 0.00, 0.01),
    ("small-psi/circle-centre/corrected", 0.00, 0.02),
    ("small-psi/circle-radius", 0.00, 0.00),
    ("small-psi/circle-radius/corrected", 0.00, 0.02),
    ("small-psi/second-order", 1.22, 1.00),
    ("small-psi/second-order/corrected", 0.25, 0.05),
    ("small-psi/phase-drift", 0.40, 0.19),
    ("small-psi/field-magnetic-frame", 0.06, 0.01),
    ("small-psi/field-magnetic-frame/corrected", 0.00, 0.00),
    ("so3/expansion", 0.08, 0.05),
    ("so3/expansion-matrix-form", 0.06, 0.09),
    ("so3/expansion-matrix-form/corrected", 0.02, 0.05),
    ("numerics/long-time-behaviour", 0.11, 0.11),
    ("equilibria/zeros", 0.01, 0.02),
    ("equilibria/count-changes", 4.18, 3.15),
    ("equilibria/low-a-match", 0.12, 0.07),
];

/// The expected seconds of `id`'s study (quick or full).
pub fn expected_seconds(id: &str, quick: bool) -> f64 {
    let pick = |&(_, q, f): &(&str, f64, f64)| if quick { q } else { f };
    if let Some(c) = COSTS.iter().find(|c| c.0 == id) {
        return pick(c).max(0.01);
    }
    let mut all: Vec<f64> = COSTS.iter().map(pick).collect();
    all.sort_by(f64::total_cmp);
    all.get(all.len() / 2).copied().unwrap_or(1.0).max(0.01)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_names_registered_claims_and_others_cost_the_median() {
        let ids: Vec<&str> = magswim::claims::registry::all().iter().map(|c| c.info().id).collect();
        let stale: Vec<&str> = COSTS.iter().map(|c| c.0).filter(|id| !ids.contains(id)).collect();
        assert!(stale.is_empty(), "no such claims: {stale:?}");
        assert!(expected_seconds("no/such-claim", true) > 0.0);
        let total = |quick| COSTS.iter().map(|c| expected_seconds(c.0, quick)).sum::<f64>();
        assert!(total(false) > total(true), "the full studies cost more than the quick ones");
    }
}
