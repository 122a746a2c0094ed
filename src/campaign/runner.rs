//! The campaign's method: one sample classified with the escalating budget,
//! the samples of a point, and the whole campaign in parallel.

use std::time::Instant;

use rayon::prelude::*;

use crate::classify::{Behaviour, classify};
use crate::dynamics::Model;
use crate::fixed_points::{eigenvalues, linearisation, newton};
use crate::error::{ClaimError, IntegrationError};
use crate::linalg::Mat3;
use crate::period::rotation_distance;
use crate::real::Real;
use crate::sim::{Accuracy, Sim, SimReal};
use crate::swimmer::Swimmer;
use crate::swimmer::random::SplitMix64;
use crate::tolerances::REGIME_FACTOR;

use super::grid::{Budget, CampaignSpec, RegimeData, SAME_EQUILIBRIUM, SAME_PERIOD, regime};


/// Uniform random initial orientation j of grid point i.
pub fn initial_orientation<R: Real>(seed: u64, i: usize, j: usize, prec: u32) -> Mat3<R> {
    let q = SplitMix64::stream(seed, i as u64, j as u64).quaternion().map(|x| R::from_f64(x, prec));
    crate::dynamics::quat_to_rotation(&q)
}

/// The outcome of one initial orientation.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Sample {
    /// The behaviour found.
    pub behaviour: Behaviour,
    /// For an equilibrium: the largest real part of the linearisation's
    /// eigenvalues at the Newton-polished state (< 0: stable).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub max_real_eigenvalue: Option<f64>,
    /// Budget scale that decided (1, 4, 16) or was last tried.
    pub budget_scale: f64,
}

impl Sample {
    /// `equilibrium`, `periodic`, `unresolved`, or `unstable_equilibrium`.
    pub fn label(&self) -> &'static str {
        match (&self.behaviour, self.max_real_eigenvalue) {
            (Behaviour::Equilibrium { .. }, Some(re)) if re >= 0.0 => "unstable_equilibrium",
            (b, _) => b.label(),
        }
    }
}

/// Classifies the motion from `q0` with the escalating budget (module docs).
pub fn classify_sample<R: SimReal>(sim: &Sim<R>, model: &Model<R>, q0: &Mat3<R>, budget: &Budget) -> Result<Sample, IntegrationError> {
    let r = sim.d.relaxation_rate().to_f64();
    let a = model.params.a.to_f64();
    let mut sim = sim.clone();
    sim.limits.timeout_seconds = budget.timeout_seconds;
    let mut scale = 1.0;
    let mut last = Behaviour::Unresolved { reason: "not run".into() };
    for attempt in 0..=budget.retries {
        if attempt > 0 {
            scale *= budget.growth;
        }
        let (t_settle, t_search) = budget.times(r, a, scale);
        let b = match classify(&sim, model, q0, t_settle, t_search) {
            Ok(b) => b,
            Err(e @ (IntegrationError::MaxSteps { .. } | IntegrationError::Timeout { .. } | IntegrationError::StepSizeUnderflow { .. })) => {
                return Ok(Sample {
                    behaviour: Behaviour::Unresolved { reason: format!("budget of one classification exhausted: {e}") },
                    max_real_eigenvalue: None,
                    budget_scale: scale,
                });
            }
            Err(e) => return Err(e),
        };
        match b {
            Behaviour::Equilibrium { q, .. } => {
                let q = Mat3(q.map(|row| row.map(|x| R::from_f64(x, sim.prec()))));
                let polished = newton(model, &q, 60).map(|e| e.q).unwrap_or(q);
                let re = eigenvalues(&linearisation(model, &polished)).iter().map(|e| e.0).fold(f64::NEG_INFINITY, f64::max);
                let speed = model.q_dot(&polished).max_abs().to_f64();
                return Ok(Sample {
                    behaviour: Behaviour::Equilibrium { q: polished.to_f64(), speed },
                    max_real_eigenvalue: Some(re),
                    budget_scale: scale,
                });
            }
            Behaviour::Periodic { .. } => return Ok(Sample { behaviour: b, max_real_eigenvalue: None, budget_scale: scale }),
            Behaviour::Unresolved { .. } => last = b,
        }
    }
    Ok(Sample { behaviour: last, max_real_eigenvalue: None, budget_scale: scale })
}

/// What the samples of one grid point found.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PointSummary {
    /// a.
    pub a: f64,
    /// ψ.
    pub psi: f64,
    /// Regime(s), see [`regime`].
    pub regime: String,
    /// Section 3's prediction at small a: `equilibrium` for
    /// |ψ − π/2| < ι, `periodic` outside (none outside the small-a regime).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub low_a_prediction: Option<&'static str>,
    /// Samples run.
    pub samples: usize,
    /// Ended on a stable relative equilibrium.
    pub equilibrium: usize,
    /// Ended on a periodic orbit.
    pub periodic: usize,
    /// Undecided within 16× the budget.
    pub unresolved: usize,
    /// Ended on an equilibrium with an eigenvalue of non-negative real part.
    pub unstable_equilibrium: usize,
    /// The distinct periods found (sorted).
    pub periods: Vec<f64>,
    /// Number of distinct equilibria found.
    pub distinct_equilibria: usize,
    /// Samples that needed a larger budget than the first.
    pub escalated: usize,
    /// Up to three reasons given by unresolved samples.
    pub unresolved_reasons: Vec<String>,
    /// Wall time summed over the samples (seconds).
    pub cpu_seconds: f64,
}

impl PointSummary {
    /// Summarises the samples of (a, ψ).
    pub fn of(sw: &RegimeData, a: f64, psi: f64, samples: &[(Sample, f64)]) -> Self {
        let count = |l: &str| samples.iter().filter(|(s, _)| s.label() == l).count();
        let mut periods: Vec<f64> = Vec::new();
        let mut eqs: Vec<Mat3<f64>> = Vec::new();
        let mut reasons = Vec::new();
        for (s, _) in samples {
            match &s.behaviour {
                Behaviour::Periodic { period, .. } => {
                    if !periods.iter().any(|p| (p - period).abs() <= SAME_PERIOD * p.abs()) {
                        periods.push(*period);
                    }
                }
                Behaviour::Equilibrium { q, .. } => {
                    let q = Mat3(*q);
                    if !eqs.iter().any(|e| rotation_distance(e, &q) < SAME_EQUILIBRIUM) {
                        eqs.push(q);
                    }
                }
                Behaviour::Unresolved { reason } => {
                    if reasons.len() < 3 && !reasons.contains(reason) {
                        reasons.push(reason.clone());
                    }
                }
            }
        }
        periods.sort_by(f64::total_cmp);
        let low_a = a <= REGIME_FACTOR * sw.sigma2.min(sw.sigma1);
        let inside = (psi - std::f64::consts::FRAC_PI_2).abs() < sw.iota;
        PointSummary {
            a,
            psi,
            regime: regime(sw, a, psi),
            low_a_prediction: low_a.then_some(if inside { "equilibrium" } else { "periodic" }),
            samples: samples.len(),
            equilibrium: count("equilibrium"),
            periodic: count("periodic"),
            unresolved: count("unresolved"),
            unstable_equilibrium: count("unstable_equilibrium"),
            periods,
            distinct_equilibria: eqs.len(),
            escalated: samples.iter().filter(|(s, _)| s.budget_scale > 1.0).count(),
            unresolved_reasons: reasons,
            cpu_seconds: samples.iter().map(|(_, t)| t).sum(),
        }
    }

    /// The claim's measured label: `equilibrium or periodic` when every
    /// sample ended on a stable equilibrium or a periodic orbit,
    /// `neither` when one ended on something the claim excludes (an unstable
    /// equilibrium), `unresolved` otherwise.
    pub fn label(&self) -> &'static str {
        if self.unstable_equilibrium > 0 {
            "neither"
        } else if self.unresolved > 0 {
            "unresolved"
        } else {
            EQ_OR_PERIODIC
        }
    }
}

/// The claim's prediction and the label of a point that agrees.
pub const EQ_OR_PERIODIC: &str = "equilibrium or periodic";

/// The campaign's result.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CampaignReport {
    /// Swimmer name.
    pub swimmer: String,
    /// The problem.
    pub spec: CampaignSpec,
    /// One summary per grid point (a outer, ψ inner).
    pub points: Vec<PointSummary>,
    /// Wall time.
    pub seconds: f64,
    /// Threads used.
    pub threads: usize,
}

impl CampaignReport {
    /// Totals over the grid: (equilibrium, periodic, unresolved, unstable).
    pub fn totals(&self) -> (usize, usize, usize, usize) {
        self.points.iter().fold((0, 0, 0, 0), |t, p| (t.0 + p.equilibrium, t.1 + p.periodic, t.2 + p.unresolved, t.3 + p.unstable_equilibrium))
    }
}

pub(super) fn run_one<R: SimReal>(sim: &Sim<R>, a: f64, psi: f64, q0: &Mat3<R>, budget: &Budget) -> Result<Sample, ClaimError> {
    let model = sim.model(a, psi)?;
    Ok(classify_sample(sim, &model, q0, budget)?)
}

/// The samples of one grid point, at the precision of `sim` (sequential;
/// the claim uses this).
pub fn run_point<R: SimReal>(sim: &Sim<R>, index: usize, a: f64, psi: f64, samples: usize, seed: u64, budget: &Budget) -> Result<Vec<(Sample, f64)>, ClaimError> {
    (0..samples)
        .map(|j| {
            let t = Instant::now();
            let q0 = initial_orientation::<R>(seed, index, j, sim.prec());
            run_one(sim, a, psi, &q0, budget).map(|s| (s, t.elapsed().as_secs_f64()))
        })
        .collect()
}

/// Runs the campaign in parallel (rayon) over every (point, sample) pair;
/// `progress` is called once per finished sample. The result does not
/// depend on the number of threads.
pub fn run(sw: &Swimmer, spec: &CampaignSpec, progress: &(dyn Fn() + Sync)) -> Result<CampaignReport, ClaimError> {
    let start = Instant::now();
    let points = spec.points();
    let sim = Sim::<f64>::new(sw, spec.accuracy)?;
    if matches!(spec.accuracy, Accuracy::Mpfr { .. }) {
        return Err(ClaimError::NotApplicable {
            claim: "numerics/long-time-behaviour".into(),
            reason: "the campaign runs in f64 (DOP853 or Taylor); MPFR would take days".into(),
        });
    }
    let jobs: Vec<(usize, usize)> = (0..points.len()).flat_map(|i| (0..spec.samples).map(move |j| (i, j))).collect();
    let results: Result<Vec<(Sample, f64)>, ClaimError> = jobs
        .par_iter()
        .map(|&(i, j)| {
            let t = Instant::now();
            let (a, psi) = points[i];
            let q0 = initial_orientation::<f64>(spec.seed, i, j, 53);
            let r = run_one(&sim, a, psi, &q0, &spec.budget).map(|s| (s, t.elapsed().as_secs_f64()));
            progress();
            r
        })
        .collect();
    let results = results?;
    let rd = RegimeData::from(sw);
    let summaries = points
        .iter()
        .enumerate()
        .map(|(i, &(a, psi))| PointSummary::of(&rd, a, psi, &results[i * spec.samples..(i + 1) * spec.samples]))
        .collect();
    Ok(CampaignReport {
        swimmer: sw.name.clone(),
        spec: spec.clone(),
        points: summaries,
        seconds: start.elapsed().as_secs_f64(),
        threads: rayon::current_num_threads(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::campaign::grid::{Budget, CampaignSpec, RegimeData};

    #[test]
    fn grid_parsing() {
        let s = CampaignSpec::small().with_grid("psi=0.3, 1.2; a=0.01,0.1").unwrap();
        assert_eq!(s.a, vec![0.01, 0.1]);
        assert_eq!(s.psi, vec![0.3, 1.2]);
        assert_eq!(s.points().len(), 4);
        assert!(CampaignSpec::small().with_grid("a=0,1").unwrap_err().contains("> 0"));
        assert!(CampaignSpec::small().with_grid("psi=4").unwrap_err().contains("(0, π)"));
        assert!(CampaignSpec::small().with_grid("b=1").unwrap_err().contains("unknown key"));
        assert!(CampaignSpec::small().with_grid("a=x").unwrap_err().contains("not a number"));
        assert_eq!(CampaignSpec::small().with_grid("paper").unwrap().a, CampaignSpec::paper().a);
    }

    #[test]
    fn initial_orientations_are_deterministic_rotations() {
        let q: Mat3<f64> = initial_orientation(1, 2, 3, 53);
        let p: Mat3<f64> = initial_orientation(1, 2, 3, 53);
        assert_eq!(q, p);
        assert!(q.orthogonality_defect() < 1e-14);
        let r: Mat3<f64> = initial_orientation(1, 2, 4, 53);
        assert!(rotation_distance(&q, &r) > 1e-3);
    }

    #[test]
    fn low_a_points_end_where_section_3_says() {
        // paper helix, a = 0.005 (≪ σ₂ = 0.0497): ψ = 0.2 is periodic,
        // ψ = 1.5 (inside (π/2 − ι, π/2 + ι)) ends on a stable equilibrium
        let sw = Swimmer::paper_helix();
        let sim = Sim::<f64>::new(&sw, Accuracy::Dop853 { tol: 1e-10 }).unwrap();
        let b = Budget::default();
        let per = run_point(&sim, 0, 0.005, 0.2, 2, 7, &b).unwrap();
        assert!(per.iter().all(|(s, _)| s.label() == "periodic"), "{per:?}");
        let eq = run_point(&sim, 1, 0.005, 1.5, 2, 7, &b).unwrap();
        assert!(eq.iter().all(|(s, _)| s.label() == "equilibrium"), "{eq:?}");
        assert!(eq.iter().all(|(s, _)| s.max_real_eigenvalue.unwrap() < 0.0));
        let sum = PointSummary::of(&(&sw).into(), 0.005, 1.5, &eq);
        assert_eq!(sum.low_a_prediction, Some("equilibrium"));
        assert_eq!(sum.label(), EQ_OR_PERIODIC);
    }

    #[test]
    fn the_labels_of_a_point() {
        let sw = RegimeData::from(&Swimmer::paper_helix());
        let eq = |re: f64| Sample {
            behaviour: Behaviour::Equilibrium { q: Mat3::<f64>::identity(53).0, speed: 0.0 },
            max_real_eigenvalue: Some(re),
            budget_scale: 1.0,
        };
        let un = Sample { behaviour: Behaviour::Unresolved { reason: "x".into() }, max_real_eigenvalue: None, budget_scale: 16.0 };
        assert_eq!(PointSummary::of(&sw, 1.0, 1.0, &[(eq(-1.0), 0.0)]).label(), EQ_OR_PERIODIC);
        assert_eq!(PointSummary::of(&sw, 1.0, 1.0, &[(eq(-1.0), 0.0), (un.clone(), 0.0)]).label(), "unresolved");
        assert_eq!(PointSummary::of(&sw, 1.0, 1.0, &[(eq(0.1), 0.0), (un, 0.0)]).label(), "neither");
    }
}
