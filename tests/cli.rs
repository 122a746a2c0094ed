//! The command line: JSON keys, exit codes, one-line errors.

use std::process::Command;

fn magswim(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_magswim")).args(args).output().expect("runs");
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stdout).into_owned(), String::from_utf8_lossy(&out.stderr).into_owned())
}

fn json(args: &[&str]) -> serde_json::Value {
    let (code, out, err) = magswim(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("{args:?}: not JSON ({e}): {out}"))
}

#[test]
fn swimmer_show_json_keys() {
    let v = json(&["swimmer", "show", "--format", "json"]);
    for k in ["sigma1", "sigma2", "iota", "zeta", "beta", "eta", "A"] {
        assert!(v.get(k).is_some(), "missing {k}");
    }
    assert!((v["sigma2"].as_f64().unwrap() - 0.0497).abs() < 5e-5);
    assert_eq!(v["beta"].as_array().unwrap().len(), 3);
}

/// `swimmer show` takes the swimmer as a positional argument too (a name or
/// a file), the same as `--swimmer`, and refuses both at once.
#[test]
fn swimmer_show_takes_a_positional_swimmer() {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/swimmers/generic-body.toml");
    let by_option = json(&["swimmer", "show", "--swimmer", "generic-body", "--format", "json"]);
    for arg in ["generic-body", file] {
        let v = json(&["swimmer", "show", arg, "--format", "json"]);
        assert_eq!(v["sigma1"], by_option["sigma1"], "{arg}");
        assert_eq!(v["iota"], by_option["iota"], "{arg}");
    }
    let (code, _, err) = magswim(&["swimmer", "show", "generic-body", "--swimmer", "paper-helix"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("cannot be used with"), "{err}");
}

#[test]
fn period_json_keys_and_value() {
    let v = json(&["period", "--a", "0.001", "--psi", "0.2", "--format", "json"]);
    for k in ["period", "error_estimate", "rhs_evaluations"] {
        assert!(v.get(k).is_some(), "missing {k}");
    }
    assert!((v["period"].as_f64().unwrap() - 7092.3565).abs() < 1e-3);
}

#[test]
fn period_at_high_precision_reports_its_digits() {
    let v = json(&["period", "--a", "0.05", "--psi", "0.2", "--precision", "128", "--format", "json"]);
    let digits = v["correct_digits"].as_u64().unwrap();
    assert!(digits >= 30, "{digits}");
    let dec = v["period_decimal"].as_str().unwrap();
    // the f64 run agrees with the leading digits
    let f = json(&["period", "--a", "0.05", "--psi", "0.2", "--format", "json"]);
    let p: f64 = dec.parse().unwrap();
    assert!((p - f["period"].as_f64().unwrap()).abs() < 1e-8 * p);
}

#[test]
fn simulate_json_keys() {
    let v = json(&["simulate", "--a", "0.3", "--psi", "0.8", "--t", "10", "--precision", "128", "--format", "json"]);
    let q = v["Q"].as_array().unwrap();
    assert_eq!(q.len(), 3);
    for row in q {
        for x in row.as_array().unwrap() {
            let s = x.as_str().unwrap();
            assert!(s.len() > 30, "too few digits: {s}");
        }
    }
}

#[test]
fn errors_are_one_line_on_stderr_with_a_nonzero_exit() {
    for args in [
        vec!["period", "--a", "-1", "--psi", "0.2"],
        vec!["period", "--a", "0.1", "--psi", "4"],
        vec!["period", "--a", "nan", "--psi", "0.2"],
        vec!["swimmer", "show", "--swimmer", "no-such-swimmer"],
        vec!["check", "no/such-claim", "--a", "0.1", "--psi", "0.2"],
        vec!["simulate", "--a", "0.1", "--psi", "0.2", "--t", "1", "--q0", "1,2,3"],
        vec!["period", "--a", "0.1", "--psi", "0.2", "--precision", "20"],
    ] {
        let (code, out, err) = magswim(&args);
        assert_ne!(code, 0, "{args:?} succeeded: {out}");
        let lines: Vec<&str> = err.lines().collect();
        assert_eq!(lines.len(), 1, "{args:?}: {err}");
        assert!(lines[0].starts_with("magswim: error: "), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

#[test]
fn claims_lists_every_registered_claim() {
    let v = json(&["claims", "--format", "json"]);
    let ids: Vec<&str> = v.as_array().unwrap().iter().map(|c| c["id"].as_str().unwrap()).collect();
    assert!(ids.contains(&"low-a/period"));
    assert!(ids.contains(&"low-a/period-integral/corrected"));
}

#[test]
fn check_json_keys() {
    let v = json(&["check", "low-a/period", "--a", "0.002", "--psi", "0.2", "--format", "json"]);
    for k in ["claim", "label", "swimmer", "a", "psi", "predicted", "measured", "abs_error", "rel_error", "integration_error", "verdict", "reason"] {
        assert!(v.get(k).is_some(), "missing {k}");
    }
    assert_eq!(v["verdict"], "confirmed");
}

/// `check --precision` starts the accuracy ladder at that precision: every
/// point of the local study is measured in MPFR, and agrees with the f64
/// measurement to the f64 integration error.
#[test]
fn check_precision_starts_the_ladder_in_mpfr() {
    let args = ["check", "low-a/period", "--a", "0.01", "--psi", "0.2", "--format", "json"];
    let f = json(&args);
    let mut hi_args = args.to_vec();
    hi_args.extend(["--precision", "128"]);
    let m = json(&hi_args);
    for p in m["local_study"].as_array().unwrap() {
        assert!(p["accuracy"].as_str().unwrap().starts_with("taylor-mpfr"), "{p}");
    }
    assert!(f["local_study"][0]["accuracy"].as_str().unwrap().starts_with("dop853"));
    let (x, y) = (f["measured"][0].as_f64().unwrap(), m["measured"][0].as_f64().unwrap());
    assert!((x - y).abs() <= 1e3 * f["integration_error"].as_f64().unwrap().max(1e-12) * x.abs(), "{x} vs {y}");
    let (code, _, err) = magswim(&["check", "low-a/period", "--a", "0.01", "--psi", "0.2", "--precision", "512"]);
    assert_eq!(code, 2);
    assert!(err.contains("53 … 256 bits"), "{err}");
}

#[test]
fn prove_json_and_unknown_claim() {
    let v = json(&["prove", "high-a/g1", "--format", "json"]);
    let steps = v["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 1);
    assert_eq!(steps[0]["verdict"], "proved");
    assert!(steps[0]["max_terms"].as_u64().unwrap() > 0);
    let v = json(&["prove", "so3/expansion-matrix-form", "--format", "json"]);
    let printed = v["steps"].as_array().unwrap().iter().find(|s| s["claim"] == "so3/expansion-matrix-form").unwrap();
    assert_eq!(printed["verdict"], "refuted");
    assert!(printed["counterexample"].as_str().is_some());
    let (code, _, err) = magswim(&["prove", "no-such-claim"]);
    assert_eq!(code, 2);
    assert_eq!(err.trim().lines().count(), 1, "{err}");
}

#[test]
fn verify_json_marks_proved_identities_and_derivations() {
    let v = json(&["verify", "--only", "small-psi/det", "--quick", "--quiet", "--format", "json"]);
    assert_eq!(v["claims"][0]["verdict"], "proved");
    let v = json(&["verify", "--only", "so3/expansion-matrix-form", "--quick", "--quiet", "--format", "json"]);
    let c = v["claims"].as_array().unwrap();
    assert_eq!(c[0]["derivation"], "refuted");
    assert_eq!(c[1]["derivation"], "proved");
}

/// A bad command line gets clap's whole message: the missing argument by
/// name, the similar argument, the allowed values, and the subcommand's
/// usage, with status 2.
#[test]
fn argument_errors_are_clap_s_whole_message() {
    let (code, _, err) = magswim(&["period", "--a", "0.1"]);
    assert_eq!(code, 2);
    assert!(err.contains("--psi <PSI>") && err.contains("Usage: magswim period"), "{err}");
    let (code, _, err) = magswim(&["period", "--a", "0.1", "--psi", "0.5", "--swimer", "x"]);
    assert_eq!(code, 2);
    assert!(err.contains("'--swimmer'"), "{err}");
    // markdown is verify's alone: the others refuse it and name what they print
    let (code, _, err) = magswim(&["period", "--a", "0.1", "--psi", "0.5", "--format", "markdown"]);
    assert_eq!(code, 2);
    assert!(err.contains("[possible values: table, json]"), "{err}");
    let (code, _, err) = magswim(&["verify", "--format", "yaml"]);
    assert_eq!(code, 2);
    assert!(err.contains("table, json, markdown"), "{err}");
}

/// Unknown claims, swimmers and figures are answered with the nearest name.
#[test]
fn unknown_names_get_the_nearest_known_one() {
    for (args, want) in [
        (vec!["check", "low-a/perid", "--a", "0.1", "--psi", "0.2"], "did you mean `low-a/period`?"),
        (vec!["verify", "--only", "low-a/,smal-psi/", "--quick"], "did you mean `small-psi"),
        (vec!["survey", "--only", "low-a/perod", "--swimmers", "1", "--out", "/dev/null"], "did you mean `low-a/period`?"),
        (vec!["swimmer", "show", "--swimmer", "paper-helx"], "did you mean `paper-helix`?"),
        (vec!["figures", "--only", "spead"], "did you mean `speed`?"),
        (vec!["prove", "high-a/gg"], "did you mean `high-a/g"),
    ] {
        let (code, _, err) = magswim(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(err.starts_with("magswim: error: ") && err.contains(want), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    }
}

/// `--only` is one syntax everywhere: comma-separated prefixes.
#[test]
fn verify_only_takes_a_list_of_prefixes() {
    let v = json(&["verify", "--only", "small-psi/det, so3/expansion-matrix-form", "--quick", "--quiet", "--format", "json"]);
    let ids: Vec<&str> = v["claims"].as_array().unwrap().iter().map(|c| c["claim"].as_str().unwrap()).collect();
    assert!(ids.iter().any(|i| i.starts_with("small-psi/det")) && ids.iter().any(|i| i.starts_with("so3/expansion-matrix-form")), "{ids:?}");
    assert!(ids.iter().all(|i| i.starts_with("small-psi/det") || i.starts_with("so3/expansion-matrix-form")), "{ids:?}");
}

/// `figures --help` lists the figures by their file names.
#[test]
fn figures_help_lists_the_file_names() {
    let (code, out, _) = magswim(&["figures", "--help"]);
    assert_eq!(code, 0);
    for name in ["small-a-comp", "small-a-comp-right-continuation", "large-a-comp", "a-2", "small-psi-comp", "psi-pi-4", "param-regimes", "orbit-families", "speed", "convergence-"] {
        assert!(out.contains(name), "{name} missing from:\n{out}");
    }
}

/// `swimmer random` writes the swimmer of a survey job: the file gives the
/// same swimmer (matrix in the same body frame, so the same invariants and
/// the same start), named after the job.
#[test]
fn swimmer_random_writes_the_survey_swimmer() {
    let path = std::env::temp_dir().join(format!("magswim-random-{}.toml", std::process::id()));
    let (code, _, err) = magswim(&["swimmer", "random", "--seed", "7", "--index", "3", "--out", path.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let file = magswim::swimmer::file::load(&path).unwrap();
    let job = magswim::survey::swimmer(7, 3).unwrap();
    assert_eq!(file.name, "survey-7-3");
    assert_eq!(file.d, job.d, "the file is the survey's swimmer");
    assert_eq!(file.matrix, job.matrix);
    let other = magswim::survey::swimmer(7, 4).unwrap();
    assert_ne!(file.d, other.d);
    let _ = std::fs::remove_file(&path);
}

/// `swimmer list` keeps its columns aligned and its words whole.
#[test]
fn swimmer_list_is_aligned_and_wrapped_at_words() {
    let out = Command::new(env!("CARGO_BIN_EXE_magswim")).args(["swimmer", "list"]).env("COLUMNS", "80").output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    let names = magswim::swimmer::file::shipped_names();
    let col = names.iter().map(|n| n.len()).max().unwrap() + 2;
    for line in text.lines() {
        assert!(line.chars().count() <= 80, "{line}");
        let (head, rest) = line.split_at(col);
        assert!(head.trim().is_empty() || names.contains(&head.trim()), "{line}");
        assert!(!rest.starts_with(' '), "description column out of line: {line}");
    }
    // every word of every description is there, none cut
    let words: Vec<&str> = text.split_whitespace().collect();
    for n in names {
        let d = magswim::swimmer::file::shipped(n).unwrap().description;
        for w in d.split_whitespace() {
            assert!(words.contains(&w), "{w}");
        }
    }
}

/// A survey ends with its one-line summary on stderr, `--quiet` or not, and
/// its report names the deciding order and fits the terminal's width.
#[test]
fn a_survey_says_when_it_is_done_and_its_report_fits_the_width() {
    let dir = std::env::temp_dir().join(format!("magswim-survey-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("s.jsonl");
    let (code, _, err) = magswim(&["survey", "--swimmers", "2", "--seed", "5", "--only", "swimmer/svd,swimmer/iota", "--quick", "--quiet", "--out", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 1, "{err}");
    assert!(lines[0].starts_with("survey shard 0/1: 2 jobs × 2 claims in ") && lines[0].contains(out.to_str().unwrap()), "{err}");
    let rep = Command::new(env!("CARGO_BIN_EXE_magswim")).args(["survey", "report", out.to_str().unwrap()]).env("COLUMNS", "80").output().unwrap();
    let text = String::from_utf8_lossy(&rep.stdout);
    assert!(rep.status.success(), "{}", String::from_utf8_lossy(&rep.stderr));
    assert!(text.contains("the order is the one that"), "{text}");
    for line in text.lines() {
        assert!(line.chars().count() <= 80, "{line}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
