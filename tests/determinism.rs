//! Determinism: the same command on the same input prints
//! byte-identical JSON, run to run and with 1 or 2 rayon threads.
//!
//! The only keys allowed to differ are wall-clock timings (`seconds`), which
//! are removed before the comparison; everything else, every digit of every
//! number, must be equal. What makes it hold: the integrators are sequential
//! and allocation-order independent, rayon is used only for independent
//! pieces whose results are collected in input order (`par_iter().map()
//! .collect()`), and no result depends on a hash-map iteration order
//! (`serde_json` is built with sorted maps).

use std::process::Command;

use serde_json::Value;

fn run(args: &[&str], threads: &str) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_magswim"))
        .args(args)
        .env("RAYON_NUM_THREADS", threads)
        .output()
        .expect("the magswim binary runs");
    assert!(out.status.success(), "magswim {args:?} failed: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).expect("UTF-8 output")
}

/// Removes the timing keys, recursively.
fn strip_timings(v: &mut Value) {
    match v {
        Value::Object(m) => {
            m.remove("seconds");
            m.values_mut().for_each(strip_timings);
        }
        Value::Array(a) => a.iter_mut().for_each(strip_timings),
        _ => {}
    }
}

fn canonical(text: &str) -> String {
    let mut v: Value = serde_json::from_str(text).expect("the output is JSON");
    strip_timings(&mut v);
    serde_json::to_string_pretty(&v).expect("serialises")
}

/// The printed bytes with the value of every `"seconds":` key replaced by 0
/// (key order, spacing and digits kept as printed).
fn bytes_without_timings(text: &str) -> String {
    let key = "\"seconds\":";
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(i) = rest.find(key) {
        out.push_str(&rest[..i + key.len()]);
        rest = &rest[i + key.len()..];
        let end = rest.find([',', '\n', '}']).unwrap_or(rest.len());
        out.push_str(" 0");
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

fn assert_deterministic(args: &[&str]) {
    let texts: Vec<String> = ["1", "2", "1", "2"].iter().map(|t| run(args, t)).collect();
    let raw: Vec<String> = texts.iter().map(|t| bytes_without_timings(t)).collect();
    for (i, r) in raw.iter().enumerate().skip(1) {
        assert!(r == &raw[0], "magswim {args:?}: run {i} differs from run 0 (threads 1, 2, 1, 2)");
    }
    // the parsed content agrees too (guards the byte filter above)
    let parsed: Vec<String> = texts.iter().map(|t| canonical(t)).collect();
    assert!(parsed.iter().all(|p| p == &parsed[0]));
    assert!(raw[0].len() > 50, "suspiciously short output for {args:?}");
}

#[test]
fn verify_quick_is_byte_identical() {
    assert_deterministic(&["verify", "--quick", "--format", "json", "--quiet"]);
}

#[test]
fn check_is_byte_identical() {
    assert_deterministic(&["check", "low-a/period", "--a", "0.01", "--psi", "0.2", "--format", "json"]);
    assert_deterministic(&["check", "high-a/drift-rate", "--a", "10", "--psi", "0.5", "--format", "json"]);
}

#[test]
fn period_is_byte_identical() {
    assert_deterministic(&["period", "--a", "0.01", "--psi", "0.2", "--format", "json"]);
    assert_deterministic(&["period", "--a", "0.01", "--psi", "0.2", "--precision", "128", "--format", "json"]);
}

#[test]
fn simulate_is_byte_identical() {
    assert_deterministic(&["simulate", "--a", "0.3", "--psi", "1.2", "--t", "200", "--format", "json"]);
    assert_deterministic(&["simulate", "--a", "0.3", "--psi", "1.2", "--t", "50", "--precision", "192", "--format", "json"]);
}

#[test]
fn timings_are_the_only_difference_allowed() {
    // the comparison would be vacuous if stripping removed the content
    let text = run(&["check", "low-a/period", "--a", "0.01", "--psi", "0.2", "--format", "json"], "1");
    let c = canonical(&text);
    assert!(c.contains("\"verdict\"") && c.contains("\"predicted\"") && !c.contains("\"seconds\""));
    let b = bytes_without_timings(&text);
    assert!(text.contains("\"seconds\"") && b.contains("\"seconds\": 0") && b.len() <= text.len());
    assert_eq!(bytes_without_timings("{\"seconds\": 1.5, \"x\": 2}"), "{\"seconds\": 0, \"x\": 2}");
}
