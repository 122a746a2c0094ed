//! `magswim survey` and the sharded `magswim campaign`: one shard and three
//! shards (with different thread counts) merge to byte-identical files; an
//! interrupted shard file resumes; merge refuses incomplete, duplicated and
//! mixed inputs with a clear error; the report and its figures are written.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const CLAIMS: &str = "swimmer/,low-a/pb1,high-a/g1";

fn magswim(args: &[&str], threads: usize) -> Output {
    Command::new(env!("CARGO_BIN_EXE_magswim"))
        .args(args)
        .env("RAYON_NUM_THREADS", threads.to_string())
        .output()
        .expect("the magswim binary runs")
}

fn ok(args: &[&str], threads: usize) -> String {
    let o = magswim(args, threads);
    assert!(o.status.success(), "magswim {args:?} failed: {}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn fails(args: &[&str]) -> String {
    let o = magswim(args, 1);
    assert_eq!(o.status.code(), Some(2), "magswim {args:?} should fail with status 2; stdout {}", String::from_utf8_lossy(&o.stdout));
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(err.trim().lines().count(), 1, "one-line error, got {err}");
    err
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

fn survey(out: &Path, shard: &str, seed: &str, threads: usize) {
    ok(&["survey", "--swimmers", "5", "--seed", seed, "--only", CLAIMS, "--quick", "--shard", shard, "--out", s(out), "--quiet"], threads);
}

#[test]
fn one_shard_and_three_shards_merge_to_the_same_bytes_and_resume() {
    let d = dir("survey-shards");
    let all = d.join("all.jsonl");
    survey(&all, "0/1", "7", 2);
    let shards: Vec<PathBuf> = (0..3).map(|i| d.join(format!("s{i}.jsonl"))).collect();
    for (i, p) in shards.iter().enumerate() {
        survey(p, &format!("{i}/3"), "7", 1 + i % 2);
    }
    let (m1, m3) = (d.join("m1.jsonl"), d.join("m3.jsonl"));
    ok(&["survey", "merge", s(&all), "--out", s(&m1)], 1);
    ok(&["survey", "merge", s(&shards[2]), s(&shards[0]), s(&shards[1]), "--out", s(&m3)], 1);
    let (b1, b3) = (std::fs::read(&m1).unwrap(), std::fs::read(&m3).unwrap());
    assert!(!b1.is_empty());
    assert_eq!(b1, b3, "one shard and three shards differ after merge");
    let text = String::from_utf8(b1.clone()).unwrap();
    let n_claims = text.lines().filter(|l| l.contains("\"job\":0,")).count();
    assert!(n_claims >= 3, "{n_claims} claims per swimmer");
    assert_eq!(text.lines().count(), 5 * n_claims);
    assert!(!text.contains("\"seconds\""), "merge drops the timings by default");
    for key in ["\"verdict\":", "\"measured_order\":", "\"sigma1\":", "\"sigma2\":", "\"iota\":", "\"zeta\":", "\"reason\":"] {
        assert!(text.contains(key), "rows carry {key}");
    }

    // an interrupted shard: keep its first job's rows and half of the next
    // line, then rerun the same command: it resumes to the same result
    let full = std::fs::read_to_string(&shards[0]).unwrap();
    let lines: Vec<&str> = full.lines().collect();
    assert!(lines.len() >= 2 * n_claims, "shard 0 has two jobs");
    let mut cut: String = lines[..n_claims + 1].iter().map(|l| format!("{l}\n")).collect();
    cut.push_str(&lines[n_claims + 1][..20]);
    std::fs::write(&shards[0], &cut).unwrap();
    let err = fails(&["survey", "merge", s(&shards[0]), s(&shards[1]), s(&shards[2]), "--out", s(&d.join("x.jsonl"))]);
    assert!(err.contains("partial row"), "{err}");
    survey(&shards[0], "0/3", "7", 2);
    let resumed = std::fs::read_to_string(&shards[0]).unwrap();
    assert!(resumed.ends_with('\n') && resumed.lines().count() == lines.len(), "resumed file:\n{resumed}");
    assert!(resumed.starts_with(&lines[..n_claims].join("\n")), "the complete job is kept, not rerun");
    let m3b = d.join("m3b.jsonl");
    ok(&["survey", "merge", s(&shards[0]), s(&shards[1]), s(&shards[2]), "--out", s(&m3b)], 1);
    assert_eq!(std::fs::read(&m3b).unwrap(), b1, "the resumed shard merges to the same bytes");

    // a rerun of a complete shard runs nothing and changes nothing
    let before = std::fs::read(&shards[1]).unwrap();
    survey(&shards[1], "1/3", "7", 1);
    assert_eq!(std::fs::read(&shards[1]).unwrap(), before);

    // merge refuses a missing shard, a shard given twice, and another survey
    let err = fails(&["survey", "merge", s(&shards[0]), s(&shards[1]), "--out", s(&d.join("x.jsonl"))]);
    assert!(err.contains("incomplete") && err.contains("job 2"), "{err}");
    let err = fails(&["survey", "merge", s(&shards[0]), s(&shards[0]), s(&shards[1]), s(&shards[2]), "--out", s(&d.join("x.jsonl"))]);
    assert!(err.contains("appears twice"), "{err}");
    let other = d.join("other.jsonl");
    ok(&["survey", "--swimmers", "5", "--seed", "8", "--only", "swimmer/svd", "--quick", "--shard", "2/3", "--out", s(&other), "--quiet"], 1);
    let err = fails(&["survey", "merge", s(&shards[0]), s(&shards[1]), s(&other), "--out", s(&d.join("x.jsonl"))]);
    assert!(err.contains("different surveys"), "{err}");
    // a shard's file rerun as another shard or survey is refused
    let err = fails(&["survey", "--swimmers", "5", "--seed", "7", "--only", CLAIMS, "--quick", "--shard", "1/3", "--out", s(&shards[0])]);
    assert!(err.contains("not in shard 1/3"), "{err}");
    let err = fails(&["survey", "--swimmers", "6", "--seed", "7", "--only", CLAIMS, "--quick", "--shard", "0/3", "--out", s(&shards[0])]);
    assert!(err.contains("swimmers is 5"), "{err}");
    assert!(fails(&["survey", "--swimmers", "5", "--shard", "3/3", "--out", s(&d.join("y.jsonl"))]).contains("--shard"));
    assert!(fails(&["survey", "--swimmers", "5", "--only", "nope/", "--out", s(&d.join("y.jsonl"))]).contains("no claim"));

    // the report: one line per claim with the fractions, and the figures
    let figs = d.join("figures");
    let rep = ok(&["survey", "report", s(&m1), "--figures", s(&figs)], 1);
    assert!(rep.contains("survey of 5 random swimmers (seed 7"), "{rep}");
    assert!(rep.contains("swimmer/svd-frames") && rep.contains("low-a/pb1"), "{rep}");
    let svgs = std::fs::read_dir(&figs).unwrap().count();
    assert_eq!(svgs, n_claims, "one figure per claim");
    let json = ok(&["survey", "report", s(&m1), "--format", "json"], 1);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let claims = v["claims"].as_array().unwrap();
    assert_eq!(claims.len(), n_claims);
    for c in claims {
        let n: u64 = c["counts"].as_array().unwrap().iter().map(|x| x.as_u64().unwrap()).sum();
        assert_eq!(n, 5, "every swimmer has one verdict for {}", c["claim"]);
    }
}

#[test]
fn a_sharded_campaign_merges_to_the_unsharded_report() {
    let d = dir("campaign-shards");
    let grid = "a=0.5;psi=0.3,1.2";
    let common = ["campaign", "--grid", grid, "--samples", "3", "--seed", "5", "--quiet"];
    let whole = ok(&[&common[..], &["--format", "json"]].concat(), 2);
    let files: Vec<PathBuf> = (0..2).map(|i| d.join(format!("c{i}.jsonl"))).collect();
    for (i, f) in files.iter().enumerate() {
        let shard = format!("{i}/2");
        ok(&[&common[..], &["--shard", &shard, "--out", s(f)]].concat(), 1);
    }
    let merged = ok(&["campaign", "merge", s(&files[1]), s(&files[0]), "--format", "json"], 1);
    let strip = |text: &str| {
        let mut v: serde_json::Value = serde_json::from_str(text).unwrap();
        for p in v["points"].as_array_mut().unwrap() {
            p.as_object_mut().unwrap().remove("cpu_seconds");
        }
        (v["points"].clone(), v["spec"].clone(), v["swimmer"].clone())
    };
    assert_eq!(strip(&whole), strip(&merged));
    let err = fails(&["campaign", "merge", s(&files[0]), "--format", "json"]);
    assert!(err.contains("incomplete"), "{err}");
    let err = fails(&["campaign", "--grid", grid, "--samples", "4", "--seed", "5", "--shard", "0/2", "--out", s(&files[0])]);
    assert!(err.contains("another campaign"), "{err}");
}
