//! The README's "Adding a swimmer" walkthrough, run on a temporary
//! directory: a swimmer file from a shape (`swimmer new --helix`, at a low
//! resolution so that it takes a second), `swimmer show` and `verify` on the
//! file, and the snapshot step — the first run of the snapshot assertion
//! fails and leaves `verify-quick-<name>.snap.new`, renaming it to `.snap`
//! accepts it, and the next run passes. The same swimmer from a plain 6×6
//! matrix (`--from-drag`) follows the same path.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use magswim::report;
use magswim::swimmer::file;

fn magswim(args: &[&str]) -> Output {
    let out = Command::new(env!("CARGO_BIN_EXE_magswim")).args(args).output().expect("the magswim binary runs");
    assert!(
        out.status.success(),
        "magswim {} failed: {}{}",
        args.join(" "),
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn stdout(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn scratch() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("magswim-walkthrough-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("snapshots")).unwrap();
    dir
}

/// The snapshot step as `cargo test` runs it for a shipped swimmer
/// (`tests/shipped_swimmers.rs`), with the snapshots in `dir`: the result of
/// the assertion.
fn assert_snapshot(dir: &Path, name: &str, text: &str) -> bool {
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path(dir);
    settings.set_prepend_module_to_snapshot(false);
    let _guard = settings.bind_to_scope();
    std::panic::catch_unwind(|| insta::assert_snapshot!(format!("verify-quick-{name}"), text)).is_ok()
}

#[test]
fn adding_a_swimmer_from_a_shape_or_a_matrix_up_to_its_accepted_snapshot() {
    // SAFETY: this binary has this one test, which sets the variable before
    // insta first reads it and before it starts any thread of its own.
    // `new` is what `cargo test` does on a developer's machine (insta's
    // `auto`); on CI, `auto` writes nothing, so the test says it explicitly.
    unsafe {
        std::env::set_var("INSTA_UPDATE", "new");
    }
    let dir = scratch();
    let toml = dir.join("fat-helix.toml");
    let toml_s = toml.to_str().unwrap();

    // 1. the swimmer file from the shape
    let out = magswim(&[
        "swimmer", "new", "--helix", "r=0.2,pitch=1.0,length=4.0,rod-radius=0.08", "--moment", "0,1,0", "--points", "300", "--out", toml_s,
    ]);
    let text = stdout(&out);
    assert!(text.starts_with(&format!("wrote {toml_s} (swimmer `fat-helix`: σ₁ = ")), "{text}");
    assert!(String::from_utf8_lossy(&out.stderr).contains("Stokeslets"), "the solver's summary goes to stderr");
    let written = std::fs::read_to_string(&toml).unwrap();
    assert!(written.contains("source = \"magswim ") && written.contains("method of fundamental solutions"), "{written}");
    assert!(written.contains("[geometry]") && written.contains("kind = \"helix\""), "{written}");

    // 2. what the numbers of the swimmer are
    let show = stdout(&magswim(&["swimmer", "show", "--swimmer", toml_s]));
    assert!(show.starts_with("swimmer fat-helix") && show.contains("σ₁"), "{show}");

    // 3. the fast claims on the file (the whole report is the snapshot below)
    let report_text = stdout(&magswim(&["verify", "--quick", "--only", "swimmer/", "--swimmer", toml_s]));
    assert!(report_text.contains("swimmer/svd-frames") && report_text.contains("confirmed"), "{report_text}");

    // 4. the snapshot: new, so the assertion fails and leaves `.snap.new`
    let sw = file::load(&toml).unwrap();
    let rep = report::verify(&sw, true, &|_| {}).unwrap();
    let snap = report::render_snapshot(&rep);
    assert!(snap.starts_with("swimmer fat-helix: "), "{snap}");
    let lines: Vec<&str> = snap.lines().skip(1).collect();
    assert_eq!(lines.len(), magswim::claims::registry::all().len(), "one line per claim");
    for line in &lines {
        let verdict = line.split_whitespace().nth(1).unwrap_or("");
        assert!(
            ["confirmed", "refuted", "inconclusive", "not-applicable", "proved", "contradiction"].contains(&verdict),
            "every line names a verdict: {line}"
        );
    }
    // the claim about the paper's own helix says nothing about this one
    let helix = lines.iter().find(|l| l.starts_with("swimmer/paper-helix ")).unwrap();
    assert!(!helix.contains(" confirmed ") && !helix.contains(" refuted "), "{helix}");

    let snapshots = dir.join("snapshots");
    let new = snapshots.join("verify-quick-fat-helix.snap.new");
    let accepted = snapshots.join("verify-quick-fat-helix.snap");
    assert!(!assert_snapshot(&snapshots, "fat-helix", &snap), "a new snapshot fails the test");
    assert!(new.exists() && !accepted.exists(), "the failing run leaves {}", new.display());
    let pending = std::fs::read_to_string(&new).unwrap();
    assert!(pending.contains(&snap), "the .snap.new holds the report:\n{pending}");

    // 6. accepting it without cargo-insta, as the README does: the
    // `.snap.new` without its `assertion_line` header line (which insta
    // writes into pending snapshots only) becomes the `.snap`; the next run
    // passes
    let clean: String = pending.lines().filter(|l| !l.starts_with("assertion_line:")).map(|l| format!("{l}\n")).collect();
    std::fs::write(&accepted, &clean).unwrap();
    std::fs::remove_file(&new).unwrap();
    assert!(assert_snapshot(&snapshots, "fat-helix", &snap), "the accepted snapshot passes");
    assert!(!new.exists());
    let kept = std::fs::read_to_string(&accepted).unwrap();
    assert!(!kept.contains("assertion_line"), "{kept}");
    // its header is that of the shipped snapshots
    let shipped = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/snapshots/verify-quick-paper-helix.snap")).unwrap();
    let keys = |t: &str| -> Vec<String> {
        t.lines().skip(1).take_while(|l| *l != "---").filter_map(|l| l.split_once(':').map(|(k, _)| k.to_string())).collect()
    };
    assert_eq!(keys(&kept), keys(&shipped), "the accepted header has the keys of the shipped snapshots");

    // the same swimmer from a plain 6×6 drag matrix
    let rows: Vec<String> = sw.matrix.iter().map(|r| r.iter().map(|x| x.text.clone()).collect::<Vec<_>>().join(" ")).collect();
    let plain = dir.join("fat-helix-drag.txt");
    std::fs::write(&plain, format!("# drag matrix, body frame\n{}\n", rows.join("\n"))).unwrap();
    let from_matrix = dir.join("fat-helix-matrix.toml");
    let text = stdout(&magswim(&[
        "swimmer",
        "new",
        "--from-drag",
        plain.to_str().unwrap(),
        "--moment",
        "0,1,0",
        "--name",
        "fat-helix",
        "--out",
        from_matrix.to_str().unwrap(),
    ]));
    assert!(text.starts_with("wrote "), "{text}");
    let again = file::load(&from_matrix).unwrap();
    assert_eq!(again.d, sw.d, "the matrix gives the same swimmer as the shape");
    let snap2 = report::render_snapshot(&report::verify(&again, true, &|_| {}).unwrap());
    assert_eq!(snap2, snap);
    assert!(assert_snapshot(&snapshots, "fat-helix", &snap2), "and the same snapshot");

    let _ = std::fs::remove_dir_all(&dir);
}
