//! The long-time campaign of section 6.2 (subsec-numsol): for a grid of
//! (a, ψ) and, at each point, random initial orientations, the long-time
//! behaviour of (sysQ) is classified as a stable relative equilibrium, a
//! stable periodic orbit, or unresolved. The paper ran 100 initial
//! conditions per point and "only found" stable equilibria and periodic
//! orbits.
//!
//! # Method (the problem, the method and the result are kept apart)
//! * **Initial orientations**: Q(0) uniform (Haar) on SO(3), from a unit
//!   quaternion uniform on S³ ([`SplitMix64::quaternion`]); sample j of grid
//!   point i comes from the stream (seed, i, j), so the output is the same
//!   bit for bit whatever the number of threads.
//! * **Classification**: [`crate::classify::classify`], whose criteria are
//!   documented there, with the budget of [`Budget`]:
//!   t_settle = 20 (1/r + 1/a), r the relaxation rate of the inner layer
//!   (the smaller eigenvalue of A) and 1/a the slow time of section 3 (an
//!   equilibrium must be reached to |Q̇| < 10⁻⁶ a, ≈ 14 e-folds of the
//!   slowest of the two rates); t_search = 6·2π/a + 20/r (the SO(3) period
//!   is 2π/a times a factor that is ≥ 1 and O(1) away from the regime
//!   boundaries). An unresolved sample is re-run with both times ×4, twice
//!   (so up to ×16): near ψ = π/2 ± ι the period diverges and the approach
//!   to an equilibrium slows down, and the label stays `unresolved` only if
//!   16 times the budget does not decide. A sample that exceeds the step or
//!   wall-clock budget of one classification is unresolved with that reason.
//! * **Stability**: an equilibrium is reached from a random start, so it
//!   attracts; it is nonetheless polished by Newton's method and its
//!   linearisation's eigenvalues computed ([`crate::fixed_points`]): one with
//!   an eigenvalue of non-negative real part is counted as
//!   `unstable_equilibrium` (a slow passage near a saddle misread), which
//!   contradicts the claim. A periodic orbit closed twice on SO(3) from a
//!   random start attracts that start.
//! * **Distinct attractors**: periods within a relative 10⁻³ of each other,
//!   and equilibria within 10⁻³ rad (rotation distance), are counted once.
//!
//! The claim `numerics/long-time-behaviour` ([`crate::claims::numerics`])
//! runs a small version of this on every `verify`.

use std::f64::consts::TAU;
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

/// Relative distance under which two periods are the same attractor.
pub const SAME_PERIOD: f64 = 1e-3;
/// Rotation distance (rad) under which two equilibria are the same.
pub const SAME_EQUILIBRIUM: f64 = 1e-3;

/// How long a classification may integrate (module docs).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Budget {
    /// t_settle = settle·(1/r + 1/a).
    pub settle: f64,
    /// t_search = search·2π/a + settle/r.
    pub search: f64,
    /// Re-runs of an unresolved sample, each with both times ×`growth`.
    pub retries: u32,
    /// Growth factor of the re-runs.
    pub growth: f64,
    /// Wall-clock budget of one classification, seconds (`None`: none).
    pub timeout_seconds: Option<f64>,
}

impl Default for Budget {
    fn default() -> Self {
        Budget { settle: 20.0, search: 6.0, retries: 2, growth: 4.0, timeout_seconds: Some(120.0) }
    }
}

impl Budget {
    /// (t_settle, t_search) for the swimmer's relaxation rate r at a.
    pub fn times(&self, r: f64, a: f64, scale: f64) -> (f64, f64) {
        (scale * self.settle * (1.0 / r + 1.0 / a), scale * (self.search * TAU / a + self.settle / r))
    }
}

/// The campaign's problem: where, how many, from which seed, how.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CampaignSpec {
    /// Mason numbers of the grid.
    pub a: Vec<f64>,
    /// Cone angles of the grid.
    pub psi: Vec<f64>,
    /// Random initial orientations per grid point.
    pub samples: usize,
    /// Seed of the random orientations.
    pub seed: u64,
    /// Integrator.
    pub accuracy: Accuracy,
    /// Time budget.
    pub budget: Budget,
}

impl CampaignSpec {
    /// The default grid: a from 0.002 to 20 (small a for swimmers with
    /// σ₂ ≳ 0.03, large a for σ₁ ≲ 1.5), ψ from 0.1 to π − 0.1 (both
    /// small-ψ ends), 100 samples as in the paper, DOP853 at 10⁻¹⁰.
    pub fn paper() -> Self {
        CampaignSpec {
            a: vec![0.002, 0.01, 0.05, 0.2, 1.0, 5.0, 20.0],
            psi: vec![0.1, 0.3, 0.6, 1.0, 1.3, 1.5, 1.65, 1.9, 2.3, 2.6, 2.85, 3.04],
            samples: 100,
            seed: 2019,
            accuracy: Accuracy::Dop853 { tol: 1e-10 },
            budget: Budget::default(),
        }
    }
    /// A small grid, one point per regime and one in between (the test
    /// suite's), 8 samples.
    pub fn small() -> Self {
        CampaignSpec { a: vec![0.005, 0.5, 10.0], psi: vec![0.15, 1.2, 2.2], samples: 8, ..Self::paper() }
    }
    /// The grid points in order (a outer, ψ inner).
    pub fn points(&self) -> Vec<(f64, f64)> {
        self.a.iter().flat_map(|&a| self.psi.iter().map(move |&p| (a, p))).collect()
    }
    /// Parses `a=0.01,0.1;psi=0.3,1.2` (either order), or the presets
    /// `paper` and `small`; keeps the other fields of `self`.
    pub fn with_grid(mut self, text: &str) -> Result<Self, String> {
        match text.trim() {
            "paper" | "default" => {
                let p = Self::paper();
                self.a = p.a;
                self.psi = p.psi;
                return Ok(self);
            }
            "small" => {
                let p = Self::small();
                self.a = p.a;
                self.psi = p.psi;
                return Ok(self);
            }
            _ => {}
        }
        let (mut a, mut psi) = (None, None);
        for part in text.split(';').map(str::trim).filter(|s| !s.is_empty()) {
            let (key, vals) = part
                .split_once('=')
                .ok_or_else(|| format!("--grid: `{part}` is not `a=…` or `psi=…` (example: a=0.01,0.1;psi=0.3,1.2)"))?;
            let nums: Result<Vec<f64>, String> = vals
                .split(',')
                .map(str::trim)
                .filter(|s| !s.is_empty())
                .map(|s| s.parse::<f64>().map_err(|_| format!("--grid: `{s}` in `{part}` is not a number")))
                .collect();
            let nums = nums?;
            if nums.is_empty() {
                return Err(format!("--grid: `{part}` lists no values"));
            }
            match key.trim() {
                "a" => {
                    if let Some(x) = nums.iter().find(|x| !(x.is_finite() && **x > 0.0)) {
                        return Err(format!("--grid: a = {x} must be finite and > 0"));
                    }
                    a = Some(nums);
                }
                "psi" | "ψ" => {
                    if let Some(x) = nums.iter().find(|x| !(**x > 0.0 && **x < std::f64::consts::PI)) {
                        return Err(format!("--grid: ψ = {x} must lie in (0, π)"));
                    }
                    psi = Some(nums);
                }
                other => return Err(format!("--grid: unknown key `{other}` (use a= and psi=)")),
            }
        }
        if let Some(a) = a {
            self.a = a;
        }
        if let Some(p) = psi {
            self.psi = p;
        }
        Ok(self)
    }
}

/// The numbers of a swimmer that decide its regimes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RegimeData {
    /// σ₁.
    pub sigma1: f64,
    /// σ₂.
    pub sigma2: f64,
    /// ι.
    pub iota: f64,
}

impl RegimeData {
    /// From derived data at any precision.
    pub fn of<R: Real>(d: &crate::swimmer::Derived<R>) -> Self {
        RegimeData { sigma1: d.sigma1.to_f64(), sigma2: d.sigma2.to_f64(), iota: d.iota.to_f64() }
    }
}

impl From<&Swimmer> for RegimeData {
    fn from(sw: &Swimmer) -> Self {
        RegimeData::of(&sw.d)
    }
}

/// The regime(s) (a, ψ) lies in, by the claims' own margins
/// ([`REGIME_FACTOR`]): `low-a`, `high-a`, `small-psi`, joined by `+`, or
/// `intermediate`.
pub fn regime(sw: &RegimeData, a: f64, psi: f64) -> String {
    let mut r = Vec::new();
    if a <= REGIME_FACTOR * sw.sigma2.min(sw.sigma1) {
        r.push("low-a");
    }
    if 1.0 / a <= REGIME_FACTOR / sw.sigma1 {
        r.push("high-a");
    }
    if psi.sin() <= REGIME_FACTOR {
        r.push("small-psi");
    }
    if r.is_empty() { "intermediate".into() } else { r.join("+") }
}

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

fn run_one<R: SimReal>(sim: &Sim<R>, a: f64, psi: f64, q0: &Mat3<R>, budget: &Budget) -> Result<Sample, ClaimError> {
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

// ---------------------------------------------------------------------
// Shards
// ---------------------------------------------------------------------

/// Format version of the sample rows of a sharded campaign.
pub const SAMPLE_FORMAT: &str = "magswim-campaign/1";

/// What a sharded campaign's samples depend on (compared across shards).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ShardSpec {
    /// Swimmer name.
    pub swimmer: String,
    /// σ₁, σ₂, ι of the swimmer (for the regimes of the merged report).
    pub sigma: (f64, f64, f64),
    /// Grid a.
    pub a: Vec<f64>,
    /// Grid ψ.
    pub psi: Vec<f64>,
    /// Samples per point.
    pub samples: usize,
    /// Seed.
    pub seed: u64,
    /// DOP853 tolerance (the campaign's integrator).
    pub tol: f64,
    /// Wall-clock budget of one classification.
    pub timeout_seconds: Option<f64>,
}

impl ShardSpec {
    /// Of a swimmer and a campaign (DOP853 only; other integrators: `None`).
    pub fn of(sw: &Swimmer, spec: &CampaignSpec) -> Option<Self> {
        let Accuracy::Dop853 { tol } = spec.accuracy else { return None };
        Some(ShardSpec {
            swimmer: sw.name.clone(),
            sigma: (sw.d.sigma1, sw.d.sigma2, sw.d.iota),
            a: spec.a.clone(),
            psi: spec.psi.clone(),
            samples: spec.samples,
            seed: spec.seed,
            tol,
            timeout_seconds: spec.budget.timeout_seconds,
        })
    }
    /// The campaign it describes (default budget times).
    pub fn campaign(&self) -> CampaignSpec {
        let mut c = CampaignSpec { a: self.a.clone(), psi: self.psi.clone(), samples: self.samples, seed: self.seed, ..CampaignSpec::paper() };
        c.accuracy = Accuracy::Dop853 { tol: self.tol };
        c.budget.timeout_seconds = self.timeout_seconds;
        c
    }
    /// Number of jobs: grid points × samples; job k is sample k mod samples
    /// of grid point k / samples.
    pub fn jobs(&self) -> usize {
        self.a.len() * self.psi.len() * self.samples
    }
}

/// One classified sample of a sharded campaign: one line of its output.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SampleRow {
    /// [`SAMPLE_FORMAT`].
    pub format: String,
    /// The campaign.
    pub spec: ShardSpec,
    /// Job k = i·samples + j.
    pub job: usize,
    /// Grid point i.
    pub point: usize,
    /// Sample j.
    pub sample: usize,
    /// a of the point.
    pub a: f64,
    /// ψ of the point.
    pub psi: f64,
    /// `equilibrium`, `periodic` or `unresolved`.
    pub behaviour: String,
    /// Period (periodic).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub period: Option<f64>,
    /// Spread of the periods (periodic).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spread: Option<f64>,
    /// Q (equilibrium), row-major.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub q: Option<[[f64; 3]; 3]>,
    /// |dQ/dt| at the equilibrium.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed: Option<f64>,
    /// Why unresolved.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// Largest real part of the linearisation's eigenvalues (equilibrium).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_real_eigenvalue: Option<f64>,
    /// Budget scale that decided.
    pub budget_scale: f64,
    /// Wall time of the classification, seconds.
    pub seconds: f64,
}

impl SampleRow {
    fn new(spec: &ShardSpec, k: usize, a: f64, psi: f64, s: &Sample, seconds: f64) -> Self {
        let mut r = SampleRow {
            format: SAMPLE_FORMAT.into(),
            spec: spec.clone(),
            job: k,
            point: k / spec.samples,
            sample: k % spec.samples,
            a,
            psi,
            behaviour: s.behaviour.label().into(),
            period: None,
            spread: None,
            q: None,
            speed: None,
            reason: None,
            max_real_eigenvalue: s.max_real_eigenvalue,
            budget_scale: s.budget_scale,
            seconds,
        };
        match &s.behaviour {
            Behaviour::Equilibrium { q, speed } => (r.q, r.speed) = (Some(*q), Some(*speed)),
            Behaviour::Periodic { period, spread } => (r.period, r.spread) = (Some(*period), Some(*spread)),
            Behaviour::Unresolved { reason } => r.reason = Some(reason.clone()),
        }
        r
    }

    /// The sample it records.
    pub fn to_sample(&self) -> Sample {
        let behaviour = match (self.behaviour.as_str(), self.q, self.period) {
            ("equilibrium", Some(q), _) => Behaviour::Equilibrium { q, speed: self.speed.unwrap_or(f64::NAN) },
            ("periodic", _, Some(period)) => Behaviour::Periodic { period, spread: self.spread.unwrap_or(f64::NAN) },
            _ => Behaviour::Unresolved { reason: self.reason.clone().unwrap_or_else(|| "unresolved".into()) },
        };
        Sample { behaviour, max_real_eigenvalue: self.max_real_eigenvalue, budget_scale: self.budget_scale }
    }
}

/// Runs the jobs k ≡ `index` (mod `count`) of the campaign that are not in
/// `skip`, in parallel, handing each finished sample to `sink` (which
/// writes it). Job k's sample depends on (seed, k) only, as in [`run`].
pub fn run_shard<E: From<ClaimError> + Send>(
    sw: &Swimmer,
    spec: &CampaignSpec,
    (index, count): (usize, usize),
    skip: &std::collections::BTreeSet<usize>,
    sink: &(dyn Fn(SampleRow) -> Result<(), E> + Sync),
) -> Result<usize, E> {
    let key = ShardSpec::of(sw, spec).ok_or_else(|| ClaimError::NotApplicable {
        claim: "numerics/long-time-behaviour".into(),
        reason: "a sharded campaign runs DOP853 (--tol)".into(),
    })?;
    let sim = Sim::<f64>::new(sw, spec.accuracy).map_err(ClaimError::from)?;
    let points = spec.points();
    let jobs: Vec<usize> = (index..key.jobs()).step_by(count.max(1)).filter(|k| !skip.contains(k)).collect();
    jobs.par_iter().try_for_each(|&k| {
        let (i, j) = (k / spec.samples, k % spec.samples);
        let (a, psi) = points[i];
        let t = Instant::now();
        let q0 = initial_orientation::<f64>(spec.seed, i, j, 53);
        let s = run_one(&sim, a, psi, &q0, &spec.budget)?;
        sink(SampleRow::new(&key, k, a, psi, &s, t.elapsed().as_secs_f64()))
    })?;
    Ok(jobs.len())
}

/// The report of a complete set of sample rows (every job once, one
/// campaign; checked by the caller), as [`run`] would have made it, except
/// for the times: `seconds` is what the caller passes (the merge passes the
/// classifications' summed time) and `threads` is 1.
pub fn assemble(spec: &ShardSpec, rows: &[SampleRow], seconds: f64) -> CampaignReport {
    let mut by_job: Vec<Option<&SampleRow>> = vec![None; spec.jobs()];
    for r in rows {
        if r.job < by_job.len() {
            by_job[r.job] = Some(r);
        }
    }
    let rd = RegimeData { sigma1: spec.sigma.0, sigma2: spec.sigma.1, iota: spec.sigma.2 };
    let c = spec.campaign();
    let samples: Vec<(Sample, f64)> = by_job.iter().flatten().map(|r| (r.to_sample(), r.seconds)).collect();
    let points = c
        .points()
        .iter()
        .enumerate()
        .map(|(i, &(a, psi))| PointSummary::of(&rd, a, psi, &samples[i * c.samples..((i + 1) * c.samples).min(samples.len())]))
        .collect();
    CampaignReport { swimmer: spec.swimmer.clone(), spec: c, points, seconds, threads: 1 }
}

/// What can go wrong with the files of a sharded campaign.
#[derive(Debug, thiserror::Error)]
pub enum ShardError {
    /// Reading, writing, locking or parsing a file.
    #[error(transparent)]
    File(#[from] crate::survey::SurveyError),
    /// A row of another campaign.
    #[error("{path}, line {line}: the row is of another campaign (swimmer, grid, samples, seed, tolerance or timeout differ): use the same arguments for every shard, or another --out")]
    Inconsistent {
        /// The file.
        path: String,
        /// 1-based line.
        line: usize,
    },
    /// A job of another shard.
    #[error("{path}, line {line}: job {job} is not in shard {index}/{count}; this file belongs to another shard")]
    WrongShard {
        /// The file.
        path: String,
        /// 1-based line.
        line: usize,
        /// Job.
        job: usize,
        /// I.
        index: usize,
        /// K.
        count: usize,
    },
    /// The same job twice.
    #[error("job {job} appears twice ({first} and {second}): a shard was given twice")]
    Duplicate {
        /// Job.
        job: usize,
        /// Where first.
        first: String,
        /// Where again.
        second: String,
    },
    /// Jobs missing.
    #[error("the campaign is incomplete: {missing} of {total} samples are missing (e.g. jobs {examples}); run the missing shards and merge again")]
    Incomplete {
        /// Missing jobs.
        missing: usize,
        /// All jobs.
        total: usize,
        /// A few.
        examples: String,
    },
    /// A file ends in a partial row.
    #[error("{0} ends with a partial row (an interrupted run); rerun its shard to complete it")]
    Partial(String),
    /// No rows.
    #[error("no campaign rows in the files given")]
    Empty,
}

/// Opens (or creates) the output of shard (index, count) of the campaign
/// `key` for appending, locked; truncates a trailing partial row and returns
/// the jobs already done (the resume of a rerun).
pub fn open_shard_output(
    path: &std::path::Path,
    key: &ShardSpec,
    (index, count): (usize, usize),
) -> Result<(std::fs::File, std::collections::BTreeSet<usize>), ShardError> {
    use crate::survey::SurveyError;
    use std::io::Read;
    let io = |source| SurveyError::Io { path: path.display().to_string(), source };
    let mut file = std::fs::OpenOptions::new().read(true).append(true).create(true).open(path).map_err(io)?;
    crate::survey::store::lock(&file, path)?;
    let mut bytes = Vec::new();
    file.read_to_end(&mut bytes).map_err(io)?;
    let lines = crate::survey::store::parse_lines::<SampleRow>(path, &bytes)?;
    let mut done = std::collections::BTreeMap::new();
    for (r, line, _, _) in &lines.rows {
        if r.format != SAMPLE_FORMAT || r.spec != *key {
            return Err(ShardError::Inconsistent { path: path.display().to_string(), line: *line });
        }
        if r.job % count != index || r.job >= key.jobs() {
            return Err(ShardError::WrongShard { path: path.display().to_string(), line: *line, job: r.job, index, count });
        }
        if let Some(first) = done.insert(r.job, *line) {
            return Err(ShardError::Duplicate { job: r.job, first: format!("{} line {first}", path.display()), second: format!("line {line}") });
        }
    }
    if let Some(at) = lines.partial_at {
        file.set_len(at).map_err(io)?;
    }
    Ok((file, done.into_keys().collect()))
}

/// Reads the shard files of one campaign, checks that every job is there
/// once, and returns the campaign and its rows sorted by job.
pub fn merge_shards(paths: &[&std::path::Path]) -> Result<(ShardSpec, Vec<SampleRow>), ShardError> {
    let mut rows: Vec<SampleRow> = Vec::new();
    let mut key: Option<ShardSpec> = None;
    let mut seen = std::collections::BTreeMap::new();
    for path in paths {
        let bytes = std::fs::read(path).map_err(|source| crate::survey::SurveyError::Io { path: path.display().to_string(), source })?;
        let lines = crate::survey::store::parse_lines::<SampleRow>(path, &bytes)?;
        if lines.partial_at.is_some() {
            return Err(ShardError::Partial(path.display().to_string()));
        }
        for (r, line, _, _) in lines.rows {
            let k = key.get_or_insert_with(|| r.spec.clone());
            if r.format != SAMPLE_FORMAT || r.spec != *k {
                return Err(ShardError::Inconsistent { path: path.display().to_string(), line });
            }
            let here = format!("{} line {line}", path.display());
            if let Some(first) = seen.insert(r.job, here.clone()) {
                return Err(ShardError::Duplicate { job: r.job, first, second: here });
            }
            rows.push(r);
        }
    }
    let key = key.ok_or(ShardError::Empty)?;
    let missing: Vec<usize> = (0..key.jobs()).filter(|k| !seen.contains_key(k)).collect();
    if !missing.is_empty() || rows.len() != key.jobs() {
        let examples = missing.iter().take(5).map(usize::to_string).collect::<Vec<_>>().join(", ");
        return Err(ShardError::Incomplete { missing: missing.len().max(rows.len().abs_diff(key.jobs())), total: key.jobs(), examples });
    }
    rows.sort_by_key(|r| r.job);
    Ok((key, rows))
}

/// CSV, one row per grid point (periods separated by `;`).
pub fn render_csv(r: &CampaignReport) -> String {
    let mut s = String::from(
        "swimmer,a,psi,regime,low_a_prediction,samples,equilibrium,periodic,unresolved,unstable_equilibrium,distinct_periods,periods,distinct_equilibria,escalated,cpu_seconds\n",
    );
    for p in &r.points {
        s.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{:.3}\n",
            r.swimmer,
            p.a,
            p.psi,
            p.regime,
            p.low_a_prediction.unwrap_or(""),
            p.samples,
            p.equilibrium,
            p.periodic,
            p.unresolved,
            p.unstable_equilibrium,
            p.periods.len(),
            p.periods.iter().map(|x| format!("{x:.6e}")).collect::<Vec<_>>().join(";"),
            p.distinct_equilibria,
            p.escalated,
            p.cpu_seconds
        ));
    }
    s
}

/// A plain-text table.
pub fn render_table(r: &CampaignReport) -> String {
    let mut s = format!(
        "long-time campaign on `{}`: {} × {} grid, {} random initial orientations each (seed {}, {})\n",
        r.swimmer,
        r.spec.a.len(),
        r.spec.psi.len(),
        r.spec.samples,
        r.spec.seed,
        r.spec.accuracy.label()
    );
    s.push_str(&format!(
        "{:>8} {:>7} {:<22} {:<11} {:>5} {:>5} {:>5} {:>5} {:>5}  {}\n",
        "a", "ψ", "regime", "low-a pred", "eq", "per", "unres", "unst", "esc", "attractors"
    ));
    for p in &r.points {
        let attractors = {
            let mut v = Vec::new();
            if p.distinct_equilibria > 0 {
                v.push(format!("{} equilibri{}", p.distinct_equilibria, if p.distinct_equilibria == 1 { "um" } else { "a" }));
            }
            if !p.periods.is_empty() {
                v.push(format!("T = {}", p.periods.iter().map(|x| format!("{x:.5}")).collect::<Vec<_>>().join(", ")));
            }
            v.join("; ")
        };
        s.push_str(&format!(
            "{:>8} {:>7.4} {:<22} {:<11} {:>5} {:>5} {:>5} {:>5} {:>5}  {}\n",
            p.a,
            p.psi,
            p.regime,
            p.low_a_prediction.unwrap_or("—"),
            p.equilibrium,
            p.periodic,
            p.unresolved,
            p.unstable_equilibrium,
            p.escalated,
            attractors
        ));
    }
    s.push_str("(eq: stable relative equilibrium, per: periodic orbit, unres: unresolved within 16× the budget, unst: unstable equilibrium, esc: samples that needed a larger budget)\n");
    let (e, per, u, un) = r.totals();
    s.push_str(&format!(
        "\ntotal: {e} equilibrium, {per} periodic, {u} unresolved, {un} unstable equilibrium; {:.1} s wall on {} threads\n",
        r.seconds, r.threads
    ));
    for p in r.points.iter().filter(|p| p.unresolved > 0) {
        s.push_str(&format!("  unresolved at a = {}, ψ = {}: {}\n", p.a, p.psi, p.unresolved_reasons.join(" | ")));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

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
