//! Survey files: JSON Lines, one [`Row`] per line, appended job by job.
//!
//! # Crash safety and resuming
//! The rows of a finished job are serialised into one buffer and written
//! with one `write` and a flush, under the file's lock, so a run that is
//! killed loses at most the jobs in flight. Opening an existing output
//! ([`Output::open`]) reads it back: a trailing partial line (a write cut
//! short by a crash or a full disk) is truncated, the rows of a job that is
//! not complete are dropped, every other row must belong to the same survey
//! and shard (or the open fails with a typed error), and the complete jobs
//! are skipped. The file is held with an exclusive `flock` while the run
//! writes to it, so two runs cannot interleave their rows.

use std::collections::{BTreeMap, BTreeSet};
use std::fs::{File, OpenOptions};
use std::io::{Read, Seek, SeekFrom, Write};
use std::path::Path;
use std::sync::Mutex;

use super::{FORMAT, Row, Shard, SurveyError, SurveySpec, sort_rows};
use crate::jsonl::{Lines, lock, parse_lines};

fn io(path: &Path) -> impl Fn(std::io::Error) -> SurveyError + '_ {
    move |source| SurveyError::File(crate::jsonl::JsonlError::Io { path: path.display().to_string(), source })
}

/// A survey file's rows.
pub type Parsed = Lines<Row>;

/// Parses a survey file's bytes.
pub fn parse(path: &Path, bytes: &[u8]) -> Result<Parsed, SurveyError> {
    Ok(parse_lines(path, bytes)?)
}

/// Reads and parses a file.
pub fn read(path: &Path) -> Result<Parsed, SurveyError> {
    let bytes = std::fs::read(path).map_err(io(path))?;
    parse(path, &bytes)
}

/// The identity fields of a row, compared one by one.
fn identity(r: &Row) -> [(&'static str, String); 6] {
    [
        ("format", r.format.clone()),
        ("version", r.version.clone()),
        ("seed", r.seed.to_string()),
        ("swimmers", r.swimmers.to_string()),
        ("only", format!("{:?}", r.only)),
        ("quick", r.quick.to_string()),
    ]
}

fn same_survey(expected: &Row, r: &Row, path: &Path, line: usize) -> Result<(), SurveyError> {
    for ((field, e), (_, f)) in identity(expected).into_iter().zip(identity(r)) {
        if e != f {
            return Err(SurveyError::Inconsistent { path: path.display().to_string(), line, field, found: f, expected: e });
        }
    }
    Ok(())
}

/// A row carrying only `spec`'s identity (to compare files against).
pub fn template(spec: &SurveySpec) -> Row {
    Row {
        format: FORMAT.into(),
        version: env!("CARGO_PKG_VERSION").into(),
        seed: spec.seed,
        swimmers: spec.swimmers,
        only: spec.only.clone(),
        quick: spec.quick,
        job: 0,
        claim: String::new(),
        verdict: String::new(),
        claimed_order: None,
        measured_order: None,
        order_stderr: None,
        max_error: None,
        max_error_kind: String::new(),
        max_rel_error: None,
        reason: String::new(),
        sigma1: 0.0,
        sigma2: 0.0,
        iota: 0.0,
        zeta: 0.0,
        seconds: None,
    }
}

/// The spec a row belongs to.
pub fn spec_of(r: &Row) -> SurveySpec {
    SurveySpec { swimmers: r.swimmers, seed: r.seed, only: r.only.clone(), quick: r.quick }
}

/// A survey's output file, open for appending.
pub struct Output {
    file: Mutex<File>,
    path: String,
}

/// What [`Output::open`] found in an existing file.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Resumed {
    /// Jobs already complete (skipped).
    pub done: BTreeSet<usize>,
    /// Rows dropped because their job was incomplete.
    pub dropped_rows: usize,
    /// Bytes of a trailing partial line that were truncated.
    pub truncated_bytes: u64,
}

impl Output {
    /// Opens (or creates) the output of `spec`'s shard `shard`, resuming it
    /// (module docs).
    pub fn open(path: &Path, spec: &SurveySpec, shard: Shard) -> Result<(Output, Resumed), SurveyError> {
        let mut file = OpenOptions::new().read(true).append(true).create(true).open(path).map_err(io(path))?;
        lock(&file, path)?;
        let mut bytes = Vec::new();
        file.read_to_end(&mut bytes).map_err(io(path))?;
        let parsed = parse(path, &bytes)?;
        let expected = template(spec);
        let ids = spec.claim_ids();
        let mut per_job: BTreeMap<usize, BTreeMap<String, usize>> = BTreeMap::new();
        for (r, line, _, _) in &parsed.rows {
            same_survey(&expected, r, path, *line)?;
            if !shard.has(r.job) || r.job >= spec.swimmers {
                return Err(SurveyError::WrongShard { path: path.display().to_string(), line: *line, job: r.job, shard: shard.index, shards: shard.count });
            }
            if !ids.contains(&r.claim) {
                return Err(SurveyError::UnknownClaim { path: path.display().to_string(), line: *line, claim: r.claim.clone(), only: spec.only.clone() });
            }
            if let Some(first) = per_job.entry(r.job).or_default().insert(r.claim.clone(), *line) {
                return Err(SurveyError::Duplicate {
                    job: r.job,
                    claim: r.claim.clone(),
                    first: format!("{} line {first}", path.display()),
                    second: format!("line {line}"),
                });
            }
        }
        let done: BTreeSet<usize> = per_job.iter().filter(|(_, c)| c.len() == ids.len()).map(|(j, _)| *j).collect();
        let keep: Vec<bool> = parsed.rows.iter().map(|(r, ..)| done.contains(&r.job)).collect();
        let dropped_rows = keep.iter().filter(|k| !**k).count();
        let truncated_bytes = parsed.partial_at.map_or(0, |at| bytes.len() as u64 - at);
        if dropped_rows > 0 || truncated_bytes > 0 {
            // the kept rows are usually a prefix (an incomplete job is the
            // last one written); otherwise rewrite the file in place
            let n_keep = keep.iter().take_while(|k| **k).count();
            let prefix_len = parsed.rows.get(n_keep).map_or_else(|| parsed.partial_at.unwrap_or(bytes.len() as u64), |(_, _, off, _)| *off);
            if keep[n_keep..].iter().all(|k| !*k) {
                file.set_len(prefix_len).map_err(io(path))?;
            } else {
                let mut text = Vec::new();
                for ((_, _, off, len), k) in parsed.rows.iter().zip(&keep) {
                    if *k {
                        text.extend_from_slice(&bytes[*off as usize..(*off + *len) as usize]);
                    }
                }
                file.set_len(0).map_err(io(path))?;
                file.write_all(&text).map_err(io(path))?;
                file.sync_data().map_err(io(path))?;
            }
            file.seek(SeekFrom::End(0)).map_err(io(path))?;
        }
        Ok((Output { file: Mutex::new(file), path: path.display().to_string() }, Resumed { done, dropped_rows, truncated_bytes }))
    }

    /// Appends one job's rows: one buffer, one write, one flush.
    pub fn write_job(&self, rows: &[Row]) -> Result<(), SurveyError> {
        let mut buf = String::new();
        for r in rows {
            buf.push_str(&serde_json::to_string(r).map_err(|e| SurveyError::Figure(e.to_string()))?);
            buf.push('\n');
        }
        let mut f = self.file.lock().unwrap_or_else(|e| e.into_inner());
        let err = |source| SurveyError::File(crate::jsonl::JsonlError::Io { path: self.path.clone(), source });
        f.write_all(buf.as_bytes()).map_err(err)?;
        f.flush().map_err(err)
    }
}

/// Loads survey files: every row, checked to be of one survey, with no
/// duplicate (job, claim) and no claim outside the selection; a partial
/// trailing line is an error. Returns the rows sorted by (job, claim).
pub fn load(paths: &[&Path]) -> Result<(SurveySpec, Vec<Row>), SurveyError> {
    let mut all: Vec<Row> = Vec::new();
    let mut first: Option<Row> = None;
    let mut seen: BTreeMap<(usize, String), String> = BTreeMap::new();
    let mut ids: Option<Vec<String>> = None;
    for path in paths {
        if is_parquet(path) {
            return Err(SurveyError::ParquetInput(path.display().to_string()));
        }
        let parsed = read(path)?;
        if parsed.partial_at.is_some() {
            return Err(SurveyError::PartialRow { path: path.display().to_string() });
        }
        for (r, line, _, _) in parsed.rows {
            let f = first.get_or_insert_with(|| r.clone());
            same_survey(f, &r, path, line)?;
            let ids = ids.get_or_insert_with(|| spec_of(f).claim_ids());
            if !ids.contains(&r.claim) {
                return Err(SurveyError::UnknownClaim { path: path.display().to_string(), line, claim: r.claim, only: r.only });
            }
            let here = format!("{} line {line}", path.display());
            if let Some(prev) = seen.insert((r.job, r.claim.clone()), here.clone()) {
                return Err(SurveyError::Duplicate { job: r.job, claim: r.claim, first: prev, second: here });
            }
            all.push(r);
        }
    }
    let Some(first) = first else {
        return Err(SurveyError::Empty(paths.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", ")));
    };
    let spec = spec_of(&first);
    let ids = ids.unwrap_or_default();
    sort_rows(&mut all, &ids);
    Ok((spec, all))
}

/// The (job, claim) rows of `spec` missing from `rows` (sorted rows).
pub fn missing(spec: &SurveySpec, rows: &[Row]) -> Vec<(usize, String)> {
    let ids = spec.claim_ids();
    let have: BTreeSet<(usize, &str)> = rows.iter().map(|r| (r.job, r.claim.as_str())).collect();
    let mut out = Vec::new();
    for j in 0..spec.swimmers {
        for c in &ids {
            if !have.contains(&(j, c.as_str())) {
                out.push((j, c.clone()));
            }
        }
    }
    out
}

/// Merges shard files: [`load`], then checks that every (job, claim) of
/// the survey is there. Rows come back sorted by (job, claim in registry
/// order), with their timings unless `keep_timings` is false.
pub fn merge(paths: &[&Path], keep_timings: bool) -> Result<(SurveySpec, Vec<Row>), SurveyError> {
    let (spec, mut rows) = load(paths)?;
    let miss = missing(&spec, &rows);
    if !miss.is_empty() {
        let examples = miss.iter().take(3).map(|(j, c)| format!("job {j} {c}")).collect::<Vec<_>>().join(", ");
        return Err(SurveyError::Incomplete { missing: miss.len(), total: spec.swimmers * spec.claim_ids().len(), examples });
    }
    if !keep_timings {
        for r in &mut rows {
            r.seconds = None;
        }
    }
    Ok((spec, rows))
}

/// Writes rows as JSON Lines to `path` (through a temporary file renamed
/// into place, so a reader never sees half a file).
pub fn write_jsonl(path: &Path, rows: &[Row]) -> Result<(), SurveyError> {
    let mut buf = String::new();
    for r in rows {
        buf.push_str(&serde_json::to_string(r).map_err(|e| SurveyError::Figure(e.to_string()))?);
        buf.push('\n');
    }
    let tmp = path.with_extension("jsonl.partial");
    std::fs::write(&tmp, buf).map_err(io(&tmp))?;
    std::fs::rename(&tmp, path).map_err(io(path))
}

/// Whether `path` asks for Parquet (by its extension).
pub fn is_parquet(path: &Path) -> bool {
    path.extension().is_some_and(|e| e.eq_ignore_ascii_case("parquet"))
}

/// Writes merged rows: Parquet for a `.parquet` path (with the `parquet`
/// feature), JSON Lines otherwise.
pub fn write(path: &Path, rows: &[Row]) -> Result<(), SurveyError> {
    if is_parquet(path) {
        #[cfg(feature = "parquet")]
        return super::parquet::write(path, rows);
        #[cfg(not(feature = "parquet"))]
        return Err(SurveyError::NoParquet(path.display().to_string()));
    }
    write_jsonl(path, rows)
}
