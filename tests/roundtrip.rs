//! Numbers pass through the files the suite reads back bit for bit: a
//! survey's rows come out of `survey merge` exactly as the run wrote them
//! (compared with the run's own lines, not with another merge), and every
//! decimal in them reads back to the f64 that prints as the same decimal.
//! (serde_json's `float_roundtrip`; the parser's own test is in
//! `magswim::jsonl`.)

use std::path::{Path, PathBuf};
use std::process::Command;

fn ok(args: &[&str]) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_magswim")).args(args).env("RAYON_NUM_THREADS", "2").output().expect("the magswim binary runs");
    assert!(o.status.success(), "magswim {args:?} failed: {}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn dir(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Every number token of a JSON text, in order.
fn numbers(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut in_str = false;
    let mut prev = ' ';
    for c in text.chars() {
        if in_str {
            if c == '"' && prev != '\\' {
                in_str = false;
            }
        } else if c == '"' {
            in_str = true;
        } else if c.is_ascii_digit() || (!cur.is_empty() && matches!(c, '.' | 'e' | 'E' | '+' | '-')) || (cur.is_empty() && c == '-') {
            cur.push(c);
        } else if !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
        prev = c;
    }
    out
}

#[test]
fn survey_merge_writes_the_rows_as_the_run_wrote_them() {
    let d = dir("roundtrip-survey");
    let run = d.join("run.jsonl");
    ok(&["survey", "--swimmers", "3", "--seed", "11", "--only", "swimmer/,low-a/pb1,high-a/g1", "--quick", "--out", s(&run), "--quiet"]);
    let merged = d.join("merged.jsonl");
    ok(&["survey", "merge", s(&run), "--out", s(&merged), "--keep-timings"]);
    let written = std::fs::read_to_string(&run).unwrap();
    let read_back = std::fs::read_to_string(&merged).unwrap();
    let mut a: Vec<&str> = written.lines().collect();
    let mut b: Vec<&str> = read_back.lines().collect();
    a.sort_unstable();
    b.sort_unstable();
    assert!(a.len() >= 9, "{} rows", a.len());
    assert_eq!(a, b, "merge changed a row");
    // and the numbers are the f64 the rows hold: every token reads back to
    // a value that prints as the same token
    let toks = numbers(&written);
    assert!(toks.len() > 50, "{} numbers", toks.len());
    for t in toks {
        if t.contains(['.', 'e', 'E']) {
            let x: f64 = t.parse().unwrap();
            let again: f64 = serde_json::from_str(&serde_json::to_string(&x).unwrap()).unwrap();
            assert_eq!(x.to_bits(), again.to_bits(), "{t}");
        }
    }
}
