//! JSON Lines files, the format of the survey and campaign outputs: one
//! record per line, read back with their line numbers and byte offsets, and
//! an exclusive lock for the process that appends to a file.
//!
//! This layer knows no record type: [`crate::survey`] and [`crate::campaign`]
//! both stand on it, so neither imports the other. Numbers round-trip bit
//! for bit: serde_json is built with `float_roundtrip`, whose parser is
//! correctly rounded, and its writer prints the shortest decimal that reads
//! back to the same `f64`.

use std::fs::File;
use std::path::Path;

/// What can go wrong reading, parsing or locking a JSON Lines file.
#[derive(Debug, thiserror::Error)]
pub enum JsonlError {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// Why.
        source: std::io::Error,
    },
    /// A line is not a record of the expected kind.
    #[error("{path}, line {line}: not a valid row ({why}); the file is not the output of this magswim command, or it was edited")]
    BadRow {
        /// The file.
        path: String,
        /// 1-based line.
        line: usize,
        /// Parser message.
        why: String,
    },
    /// Another process holds the file's lock.
    #[error("{0} is being written by another magswim process (it holds the file's lock); wait for it or choose another --out")]
    Locked(String),
}

/// A closure turning an I/O error on `path` into a [`JsonlError::Io`].
pub fn io(path: &Path) -> impl Fn(std::io::Error) -> JsonlError + '_ {
    move |source| JsonlError::Io { path: path.display().to_string(), source }
}

/// A file's records with their 1-based line numbers and byte offsets.
pub struct Lines<T> {
    /// (record, line, byte offset of the line, byte length with its newline).
    pub rows: Vec<(T, usize, u64, u64)>,
    /// Offset of the bytes after the last newline (a partial record), if any.
    pub partial_at: Option<u64>,
}

/// Parses JSON Lines: one record per complete line (blank lines skipped);
/// bytes after the last newline are reported, not parsed.
pub fn parse_lines<T: serde::de::DeserializeOwned>(path: &Path, bytes: &[u8]) -> Result<Lines<T>, JsonlError> {
    let mut rows = Vec::new();
    let mut off = 0usize;
    let mut line = 0usize;
    let mut partial_at = None;
    while off < bytes.len() {
        line += 1;
        let Some(nl) = bytes[off..].iter().position(|&b| b == b'\n') else {
            partial_at = Some(off as u64);
            break;
        };
        let text = &bytes[off..off + nl];
        if !text.iter().all(u8::is_ascii_whitespace) {
            let row: T = serde_json::from_slice(text).map_err(|e| JsonlError::BadRow {
                path: path.display().to_string(),
                line,
                why: e.to_string(),
            })?;
            rows.push((row, line, off as u64, nl as u64 + 1));
        }
        off += nl + 1;
    }
    Ok(Lines { rows, partial_at })
}

/// Takes the exclusive `flock` of an output file (a typed error when
/// another process holds it).
pub fn lock(file: &File, path: &Path) -> Result<(), JsonlError> {
    use std::os::fd::AsRawFd;
    // SAFETY: flock on a file descriptor we own; no memory is involved.
    let rc = unsafe { libc::flock(file.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) };
    if rc != 0 {
        let e = std::io::Error::last_os_error();
        if e.raw_os_error() == Some(libc::EWOULDBLOCK) {
            return Err(JsonlError::Locked(path.display().to_string()));
        }
        // file systems without locks (some network ones): go on unlocked
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// f64 values whose shortest decimals a parser that is not correctly
    /// rounded reads one ulp away (serde_json without `float_roundtrip`
    /// read the first as 0.967069667168212).
    const HARD: [f64; 6] = [0.9670696671682119, 2.2250738585072014e-308, 5e-324, 1.7976931348623157e308, 0.1 + 0.2, 9007199254740993.0];

    #[test]
    fn records_round_trip_bit_for_bit() {
        let mut text = String::new();
        for x in HARD {
            text.push_str(&serde_json::to_string(&vec![x, -x, x / 3.0, x * 0.7]).unwrap());
            text.push('\n');
        }
        let lines: Lines<Vec<f64>> = parse_lines(Path::new("x.jsonl"), text.as_bytes()).unwrap();
        assert_eq!(lines.rows.len(), HARD.len());
        assert!(lines.partial_at.is_none());
        for ((row, ..), x) in lines.rows.iter().zip(HARD) {
            let want = [x, -x, x / 3.0, x * 0.7];
            for (got, want) in row.iter().zip(want) {
                assert_eq!(got.to_bits(), want.to_bits(), "{want:e} read back as {got:e}");
            }
        }
    }

    #[test]
    fn a_partial_last_line_is_reported_not_parsed_and_a_bad_line_names_itself() {
        let lines: Lines<Vec<f64>> = parse_lines(Path::new("x.jsonl"), b"[1.0]\n\n[2.5]\n[3.").unwrap();
        assert_eq!(lines.rows.iter().map(|r| r.1).collect::<Vec<_>>(), [1, 3]);
        assert_eq!(lines.partial_at, Some(13));
        let err = parse_lines::<Vec<f64>>(Path::new("x.jsonl"), b"[1.0]\n{\n").err().unwrap();
        assert!(err.to_string().starts_with("x.jsonl, line 2: not a valid row"), "{err}");
    }

    #[test]
    fn a_second_writer_is_refused_with_the_file_named() {
        let path = std::env::temp_dir().join(format!("magswim-jsonl-lock-{}.jsonl", std::process::id()));
        let first = File::create(&path).unwrap();
        lock(&first, &path).unwrap();
        let second = std::fs::OpenOptions::new().append(true).open(&path).unwrap();
        let err = lock(&second, &path).err().expect("the lock is held");
        assert!(matches!(err, JsonlError::Locked(_)) && err.to_string().contains("holds the file's lock"), "{err}");
        drop(first);
        lock(&second, &path).unwrap();
        let _ = std::fs::remove_file(&path);
    }
}
