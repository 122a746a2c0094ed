//! The sharded campaign: one JSON Lines row per classified sample, the
//! shards' files opened for resuming and merged into the report that the
//! unsharded run makes.

use std::time::Instant;

use rayon::prelude::*;

use crate::classify::Behaviour;
use crate::error::ClaimError;
use crate::sim::{Accuracy, Sim};
use crate::swimmer::Swimmer;

use super::grid::{CampaignSpec, RegimeData};
use super::runner::run_one;
use super::runner::{CampaignReport, PointSummary, Sample, initial_orientation};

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
/// writes it). Job k's sample depends on (seed, k) only, as in [`run`](super::runner::run).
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
/// campaign; checked by the caller), as [`run`](super::runner::run) would have made it, except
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
    File(#[from] crate::jsonl::JsonlError),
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
    use std::io::Read;
    let io = crate::jsonl::io(path);
    let mut file = std::fs::OpenOptions::new().read(true).append(true).create(true).open(path).map_err(&io)?;
    crate::jsonl::lock(&file, path)?;
    let mut bytes = Vec::new();
    file.read_to_end(&mut bytes).map_err(&io)?;
    let lines = crate::jsonl::parse_lines::<SampleRow>(path, &bytes)?;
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
        file.set_len(at).map_err(&io)?;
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
        let bytes = std::fs::read(path).map_err(crate::jsonl::io(path))?;
        let lines = crate::jsonl::parse_lines::<SampleRow>(path, &bytes)?;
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
