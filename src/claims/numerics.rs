//! Claims of section 6 (numerical integration) that are not about one
//! regime: the long-time campaign.

use super::table::{Design, Param, Row};
use std::f64::consts::FRAC_PI_2;

use super::regime::Regime;
use super::{Labels, Observed, Claim, ClaimInfo, ClaimKind, Measure, Point, Comparison};
use crate::campaign::{Budget, EQ_OR_PERIODIC, PointSummary, RegimeData, run_point};
use crate::error::ClaimError;
use crate::sim::{Rung, Rungs, Sim, SimReal};
use crate::swimmer::Swimmer;
use crate::tolerances::BOUNDARY_MARGIN;

/// All claims of this module.
pub fn claims() -> Vec<Box<dyn Claim>> {
    vec![LongTimeBehaviour.row()]
}

/// `numerics/long-time-behaviour` (subsec-numsol): "for various values of
/// the parameters a and ψ and for 100 randomly chosen initial condition
/// each time … only solutions corresponding to those already discussed
/// [stable equilibria and stable periodic orbits] were found".
///
/// At each study point, random initial orientations (uniform on SO(3),
/// seeded) are classified by [`crate::campaign::classify_sample`]; the
/// point's measured label is `equilibrium or periodic` when every sample
/// ends on a stable relative equilibrium or a periodic orbit (confirmed),
/// `neither` when one ends on an equilibrium whose linearisation has an
/// eigenvalue of non-negative real part (refuted), and `unresolved` when a
/// sample is undecided within 16 times the budget (inconclusive: the
/// classifier cannot certify a quasi-periodic or chaotic attractor, so such
/// a motion shows as unresolved, with its reason, never as a refutation).
///
/// The registry's study is small so that `verify` stays fast: one point per
/// regime for the swimmer (small a on each side of the regime boundary,
/// large a, small ψ) with 4 samples each (8 without `--quick`); the full
/// campaign is `magswim campaign`.
pub struct LongTimeBehaviour;

static INFO: ClaimInfo = ClaimInfo {
    id: "numerics/long-time-behaviour",
    label: "subsec-numsol",
    section: "6.2",
    statement: "for every (a, ψ) tried, random initial conditions end on a stable relative equilibrium or a stable periodic orbit",
    kind: ClaimKind::Classification,
    corrects: None,
};

/// Seed of the claim's initial orientations.
pub const SEED: u64 = 6_2;

impl Measure for LongTimeBehaviour {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let n = pt.eps.map(|e| e as usize).filter(|&n| n > 0).unwrap_or(4);
        // a stream index from the point, so that each point has its own draws
        let index = (pt.a.to_bits() ^ pt.psi.to_bits().rotate_left(17)) as usize;
        let samples = run_point(sim, index, pt.a, pt.psi, n, SEED, &Budget::default())?;
        let s = PointSummary::of(&RegimeData::of(&sim.d), pt.a, pt.psi, &samples);
        let zero = sim.num(0.0);
        let mut raw = Comparison::vector(vec![zero.clone()], vec![zero]);
        raw.labels = Some(Labels::new(EQ_OR_PERIODIC, Observed::from_label(s.label())));
        raw.note = Some(format!(
            "{} samples: {} equilibrium ({} distinct), {} periodic (periods {}), {} unresolved, {} unstable equilibrium{}",
            s.samples,
            s.equilibrium,
            s.distinct_equilibria,
            s.periodic,
            s.periods.iter().map(|p| format!("{p:.4}")).collect::<Vec<_>>().join(", "),
            s.unresolved,
            s.unstable_equilibrium,
            if s.unresolved_reasons.is_empty() { String::new() } else { format!("; {}", s.unresolved_reasons.join(" | ")) }
        ));
        Ok(raw)
    }
}

/// Small a (0.1 σ₂) in the middle of the periodic side and, when ι leaves
/// room, inside the equilibrium band; large a (10 σ₁) at ψ = 1; small ψ
/// (sin ψ = 0.15) at a = σ₂. `eps` carries the number of samples (quick: 4,
/// full: 8).
fn long_time_points(sw: &Swimmer, quick: bool) -> Vec<Point> {
    let n = if quick { 4.0 } else { 8.0 };
    let (s1, s2, iota) = (sw.d.sigma1, sw.d.sigma2, sw.d.iota);
    let mut v = vec![Point::with_eps(0.1 * s2, (FRAC_PI_2 - iota) / 2.0, n)];
    if iota > 2.0 * BOUNDARY_MARGIN {
        v.push(Point::with_eps(0.1 * s2, FRAC_PI_2 - iota / 2.0, n));
    }
    v.push(Point::with_eps(10.0 * s1, 1.0, n));
    v.push(Point::with_eps(s2, 0.15f64.asin(), n));
    v
}

impl LongTimeBehaviour {
    /// The claim's row: a classification at DOP853 10⁻¹².
    pub fn row(self) -> Box<dyn Claim> {
        let rungs = Rungs::new(Rung::Dop853Fine, Rung::Dop853Fine);
        Row::new(&INFO, Regime::Everywhere, Param::None, Design::study(long_time_points), rungs, self).boxed()
    }
}
