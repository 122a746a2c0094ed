//! Surveys: the claims over a population of random swimmers.
//!
//! # The job list
//! A survey is fixed by (seed S, number of swimmers N, claim selection,
//! quick or full studies). Job j ∈ \[0, N) is swimmer j of the seeded family
//! [`InvariantSpec::nth`]`(S, j)` (σ₂ ∈ \[0.05, 0.5\], σ₁/σ₂ ∈ \[1.2, 4.2\],
//! ι ∈ \[0, 1.2\], ζ ∈ \[0, 2π), drawn uniformly from the stream (S, j) of
//! [`SplitMix64`](crate::swimmer::random::SplitMix64)), and the job runs the
//! study ([`study`]) of every selected claim on it. The swimmer of job j
//! and so its rows depend on (S, j) only: not on the shard, the order of
//! the jobs or the number of threads.
//!
//! # Shards
//! Shard I of K (`--shard I/K`, 0 ≤ I < K) runs the jobs j ≡ I (mod K)
//! (round robin, so that every shard gets swimmers from the whole list and
//! about the same work). The shards together run every job exactly once;
//! [`store::merge`] checks that and sorts the rows by (job, claim).
//!
//! # Rows
//! One [`Row`] per (swimmer, claim), written as one JSON object per line
//! ([`store`]). Every row repeats the survey's identity (seed, N, quick,
//! selection, crate version), so a file is self-describing and files of
//! different surveys cannot be merged by mistake. The one field that is not
//! a function of (S, j) is `seconds`, the wall time of the claim's study;
//! merge drops it unless asked to keep it, so merged files are
//! byte-identical however the survey was split.

pub mod store;
pub mod summary;

#[cfg(feature = "parquet")]
pub mod parquet;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::claims::engine::study;
use crate::jsonl::JsonlError;
use crate::claims::{Claim, registry};
use crate::swimmer::random::InvariantSpec;

/// Format version of the rows (the `format` field).
pub const FORMAT: &str = "magswim-survey/1";

/// What can go wrong with a survey: each says what is wrong and what to do.
#[derive(Debug, thiserror::Error)]
pub enum SurveyError {
    /// `--shard` is not `I/K` with 0 ≤ I < K.
    #[error("--shard must be I/K with 0 ≤ I < K (e.g. 0/4 … 3/4), got `{0}`")]
    Shard(String),
    /// `--swimmers 0`.
    #[error("--swimmers must be at least 1")]
    NoSwimmers,
    /// `--only` selects nothing.
    #[error("no claim id starts with {0:?}; `magswim claims` lists them")]
    NoClaims(String),
    /// A file could not be read, written or parsed as JSON Lines.
    #[error(transparent)]
    File(#[from] JsonlError),
    /// A file ends in the middle of a row (merge and report refuse it).
    #[error("{path} ends with a partial row (an interrupted run); rerun the same `magswim survey` command to complete it")]
    PartialRow {
        /// The file.
        path: String,
    },
    /// Rows of different surveys.
    #[error("{path}, line {line}: {field} is {found}, where the survey run or merged has {expected}: the files come from different surveys (or an existing --out holds another survey; choose another file or the same arguments)")]
    Inconsistent {
        /// The file.
        path: String,
        /// 1-based line.
        line: usize,
        /// Which field differs.
        field: &'static str,
        /// Its value here.
        found: String,
        /// Its value in the first row.
        expected: String,
    },
    /// A job of another shard in a shard's output file.
    #[error("{path}, line {line}: job {job} is not in shard {shard}/{shards} (j ≡ {shard} mod {shards}); this file belongs to another shard")]
    WrongShard {
        /// The file.
        path: String,
        /// 1-based line.
        line: usize,
        /// The job.
        job: usize,
        /// I.
        shard: usize,
        /// K.
        shards: usize,
    },
    /// The same (job, claim) twice.
    #[error("job {job}, claim {claim} appears twice ({first} and {second}): a shard was given twice, or two runs wrote one file")]
    Duplicate {
        /// The job.
        job: usize,
        /// The claim.
        claim: String,
        /// Where first.
        first: String,
        /// Where again.
        second: String,
    },
    /// A row of a claim outside the survey's selection.
    #[error("{path}, line {line}: claim {claim} is not one of the survey's claims (selection {only:?})")]
    UnknownClaim {
        /// The file.
        path: String,
        /// 1-based line.
        line: usize,
        /// The claim.
        claim: String,
        /// The selection prefix.
        only: String,
    },
    /// Jobs or rows missing.
    #[error("the survey is incomplete: {missing} of {total} (swimmer, claim) rows are missing, e.g. {examples}; run the missing shards (or rerun them: they resume) and merge again")]
    Incomplete {
        /// Missing rows.
        missing: usize,
        /// Expected rows.
        total: usize,
        /// A few (job, claim) pairs.
        examples: String,
    },
    /// No rows at all.
    #[error("no survey rows in {0}")]
    Empty(String),
    /// Parquet asked without the feature.
    #[error("{0}: Parquet output needs the `parquet` feature (cargo build --release --features parquet); without it write JSON Lines (.jsonl)")]
    NoParquet(String),
    /// A Parquet file given to merge or report.
    #[error("{0}: merge and report read JSON Lines (the shards' files or a merged .jsonl); Parquet is an output for other tools")]
    ParquetInput(String),
    /// A claim's study failed outright.
    #[error("job {job} (swimmer {seed}/{job}), claim {claim}: {source}")]
    Claim {
        /// The survey seed.
        seed: u64,
        /// The job.
        job: usize,
        /// The claim.
        claim: String,
        /// Why.
        source: Box<crate::error::ClaimError>,
    },
    /// The swimmer could not be built (a finding: the family is valid by construction).
    #[error("swimmer {seed}/{job}: {source}")]
    Swimmer {
        /// The survey seed.
        seed: u64,
        /// The job.
        job: usize,
        /// Why.
        source: Box<crate::error::SwimmerError>,
    },
    /// A figure could not be drawn.
    #[error("figure: {0}")]
    Figure(String),
}


/// Shard I of K.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// I.
    pub index: usize,
    /// K.
    pub count: usize,
}

impl Shard {
    /// The whole job list.
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    /// Parses `I/K`.
    pub fn parse(text: &str) -> Result<Self, SurveyError> {
        let bad = || SurveyError::Shard(text.into());
        let (i, k) = text.trim().split_once('/').ok_or_else(bad)?;
        let (index, count) = (i.trim().parse::<usize>().map_err(|_| bad())?, k.trim().parse::<usize>().map_err(|_| bad())?);
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }

    /// Whether job `j` is in this shard (j ≡ I mod K).
    pub fn has(&self, j: usize) -> bool {
        j % self.count == self.index
    }

    /// The jobs of this shard among `0..n`.
    pub fn jobs(&self, n: usize) -> impl Iterator<Item = usize> + '_ {
        (self.index..n).step_by(self.count)
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// The survey's identity: what the rows depend on.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SurveySpec {
    /// Number of swimmers N.
    pub swimmers: usize,
    /// Seed S.
    pub seed: u64,
    /// Claim-id prefixes, comma-separated (empty: every claim).
    pub only: String,
    /// Quick studies.
    pub quick: bool,
}

impl SurveySpec {
    /// Validates N and the selection.
    pub fn new(swimmers: usize, seed: u64, only: Option<&str>, quick: bool) -> Result<Self, SurveyError> {
        if swimmers == 0 {
            return Err(SurveyError::NoSwimmers);
        }
        let s = SurveySpec { swimmers, seed, only: only.unwrap_or("").into(), quick };
        if s.claim_ids().is_empty() {
            return Err(SurveyError::NoClaims(s.only.clone()));
        }
        Ok(s)
    }

    /// The selected claims, in registry order.
    pub fn claims(&self) -> Vec<Box<dyn Claim>> {
        selected(&self.only)
    }

    /// Their ids, in registry order.
    pub fn claim_ids(&self) -> Vec<String> {
        self.claims().iter().map(|c| c.info().id.to_string()).collect()
    }
}

/// The registered claims whose id starts with one of the comma-separated
/// prefixes of `only` (every claim for an empty `only`).
pub fn selected(only: &str) -> Vec<Box<dyn Claim>> {
    let prefixes: Vec<&str> = only.split(',').map(str::trim).collect();
    registry::all().into_iter().filter(|c| prefixes.iter().any(|p| c.info().id.starts_with(p))).collect()
}

/// One (swimmer, claim) result.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// [`FORMAT`].
    pub format: String,
    /// Crate version that wrote the row.
    pub version: String,
    /// Survey seed S.
    pub seed: u64,
    /// Number of swimmers N.
    pub swimmers: usize,
    /// Claim-id prefix of the selection (empty: every claim).
    pub only: String,
    /// Quick studies.
    pub quick: bool,
    /// Job j: the swimmer's index.
    pub job: usize,
    /// Claim id.
    pub claim: String,
    /// `confirmed`, `refuted`, `inconclusive`, `not-applicable` or `proved`.
    pub verdict: String,
    /// Claimed order or exponent.
    pub claimed_order: Option<f64>,
    /// Fitted order or exponent.
    pub measured_order: Option<f64>,
    /// Standard error of the fitted order.
    pub order_stderr: Option<f64>,
    /// The headline error (see `max_error_kind`).
    pub max_error: Option<f64>,
    /// `rel`, `abs`, `residual`, `of bound` or empty.
    pub max_error_kind: String,
    /// Largest relative error over the study's points.
    pub max_rel_error: Option<f64>,
    /// Why, in words.
    pub reason: String,
    /// σ₁ of the swimmer.
    pub sigma1: f64,
    /// σ₂.
    pub sigma2: f64,
    /// ι.
    pub iota: f64,
    /// ζ.
    pub zeta: f64,
    /// Wall time of the study, seconds (not part of the result's identity).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seconds: Option<f64>,
}

impl Row {
    /// The `i`-th claim's position in `ids` (for sorting).
    fn key(&self, ids: &[String]) -> (usize, usize) {
        (self.job, ids.iter().position(|c| *c == self.claim).unwrap_or(usize::MAX))
    }
}

/// Swimmer j of the surveys of seed `seed`, named `survey-S-j`: the one
/// [`run_job`] studies (`magswim swimmer random` writes its file).
pub fn swimmer(seed: u64, j: usize) -> Result<crate::swimmer::Swimmer, SurveyError> {
    let sw = InvariantSpec::nth(seed, j as u64).build().map_err(|e| SurveyError::Swimmer { seed, job: j, source: Box::new(e) })?;
    Ok(crate::swimmer::Swimmer {
        name: format!("survey-{seed}-{j}"),
        description: format!("swimmer {j} of the surveys of seed {seed} (magswim survey --seed {seed})"),
        ..sw
    })
}

/// Runs job `j` of `spec`: the study of every selected claim on swimmer j,
/// one row per claim in registry order (claims in parallel; the rows do not
/// depend on the thread count).
pub fn run_job(spec: &SurveySpec, claims: &[Box<dyn Claim>], j: usize) -> Result<Vec<Row>, SurveyError> {
    let sw = swimmer(spec.seed, j)?;
    claims
        .par_iter()
        .map(|c| {
            let mut r = study(c.as_ref(), &sw, spec.quick).map_err(|e| SurveyError::Claim {
                seed: spec.seed,
                job: j,
                claim: c.info().id.into(),
                source: Box::new(e),
            })?;
            // the exact proofs, folded in as `verify` folds them: a printed
            // formula refuted exactly is refuted on every swimmer, an
            // identity proved exactly is `proved`
            if let Some(p) = crate::proofs::for_claim(&r.claim) {
                crate::proofs::apply_one(&mut r, p);
            }
            Ok(Row {
                format: FORMAT.into(),
                version: env!("CARGO_PKG_VERSION").into(),
                seed: spec.seed,
                swimmers: spec.swimmers,
                only: spec.only.clone(),
                quick: spec.quick,
                job: j,
                claim: r.claim,
                verdict: r.verdict.name().into(),
                claimed_order: r.claimed_order.filter(|x| x.is_finite()),
                measured_order: r.measured_order.filter(|x| x.is_finite()),
                order_stderr: r.fit.map(|f| f.order_stderr).filter(|x| x.is_finite()),
                max_error: r.max_error.filter(|x| x.is_finite()),
                max_error_kind: r.max_error_kind,
                max_rel_error: r.max_rel_error.filter(|x| x.is_finite()),
                reason: r.reason,
                sigma1: sw.d.sigma1,
                sigma2: sw.d.sigma2,
                iota: sw.d.iota,
                zeta: sw.d.zeta,
                seconds: Some(r.seconds),
            })
        })
        .collect()
}

/// Sorts rows by (job, claim in registry order).
pub fn sort_rows(rows: &mut [Row], ids: &[String]) {
    rows.sort_by_key(|r| r.key(ids));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_jobs() {
        let n = 17;
        let mut seen = vec![0; n];
        for i in 0..3 {
            for j in Shard::parse(&format!("{i}/3")).unwrap().jobs(n) {
                seen[j] += 1;
            }
        }
        assert!(seen.iter().all(|&c| c == 1));
        assert!(Shard::parse("3/3").is_err());
        assert!(Shard::parse("0/0").is_err());
        assert!(Shard::parse("1").is_err());
        assert!(Shard::parse("a/2").is_err());
    }

    #[test]
    fn swimmer_j_depends_on_seed_and_j_only() {
        assert_eq!(InvariantSpec::nth(5, 3), InvariantSpec::nth(5, 3));
        assert_ne!(InvariantSpec::nth(5, 3), InvariantSpec::nth(5, 4));
        assert_ne!(InvariantSpec::nth(5, 3), InvariantSpec::nth(6, 3));
        for j in 0..50 {
            let s = InvariantSpec::nth(11, j);
            assert!(s.build().is_ok(), "{s:?}");
        }
    }

    #[test]
    fn an_empty_selection_is_an_error() {
        assert!(matches!(SurveySpec::new(3, 1, Some("no-such-claim"), true), Err(SurveyError::NoClaims(_))));
        assert!(matches!(SurveySpec::new(0, 1, None, true), Err(SurveyError::NoSwimmers)));
    }
}
