//! `magswim swimmer new` end to end: a plain matrix file becomes a swimmer
//! file that every command accepts; bad files are rejected with the file,
//! the line and the problem.

use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_magswim");

const HELIX: &str = "# the paper's drag matrix (appendix B), comma- and space-separated
12.4654,  0.0000,  0.0000,  0.1433,  0.0000, -0.0000
-0.0000 12.4815 0.0582 0.0000 0.0122 0.1178
-0.0000,  0.0577,  9.2808,  0.0000, -0.5607, -0.2158
 0.1427, -0.0000, -0.0000, 20.1070, -0.0000,  0.0000
-0.0000,  0.0116, -0.5610, -0.0000, 20.1725,  0.4032
 0.0000,  0.1179, -0.2158,  0.0000,  0.4031,  1.0196
";

fn tmpdir(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("magswim-swimmer-new-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn a_plain_drag_matrix_becomes_a_swimmer_every_command_accepts() {
    let dir = tmpdir("ok");
    let m = dir.join("helix.txt");
    std::fs::write(&m, HELIX).unwrap();
    let out = dir.join("my-helix.toml");
    let o = Command::new(BIN)
        .args(["swimmer", "new", "--from-drag"])
        .arg(&m)
        .args(["--moment", "0,0.1736,0.9848", "--name", "my-helix", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let sw = magswim::swimmer::file::load(&out).unwrap();
    assert_eq!(sw.name, "my-helix");
    assert_eq!(sw.d, magswim::swimmer::Swimmer::paper_helix().d);
    // verify, show, period accept it
    for args in [
        vec!["verify", "--quick", "--quiet", "--only", "swimmer/svd", "--strict", "--swimmer"],
        vec!["swimmer", "show", "--swimmer"],
        vec!["period", "--a", "0.5", "--psi", "0.3", "--swimmer"],
    ] {
        let o = Command::new(BIN).args(&args).arg(&out).output().unwrap();
        assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    }
    // no silent overwrite
    let o = Command::new(BIN).args(["swimmer", "new", "--from-drag"]).arg(&m).args(["--moment", "0,0,1", "--out"]).arg(&out).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--force"));
    // a mobility file works too (here the same numbers read as M)
    let o = Command::new(BIN).args(["swimmer", "new", "--from-mobility"]).arg(&m).args(["--moment", "0,0,1", "--out", "-"]).output().unwrap();
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stdout).contains("[mobility]"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_matrix_files_name_the_file_the_line_and_the_problem() {
    let dir = tmpdir("bad");
    let cases = [
        (HELIX.replace("9.2808", "9.28o8"), "line 4: entry 3 `9.28o8` of row 3 is not a finite number"),
        (HELIX.replace(" 0.4032", ""), "line 6: row 5 has 5 entries"),
        (HELIX.replace("0.1427", "5.1427"), "line 2: the drag matrix D is not symmetric"),
        (HELIX.lines().take(4).collect::<Vec<_>>().join("\n"), "line 4: the file ends after 3 rows"),
    ];
    for (k, (text, want)) in cases.iter().enumerate() {
        let f = dir.join(format!("bad{k}.txt"));
        std::fs::write(&f, text).unwrap();
        let o = Command::new(BIN).args(["swimmer", "new", "--from-drag"]).arg(&f).args(["--moment", "0,0,1", "--out", "-"]).output().unwrap();
        assert_eq!(o.status.code(), Some(2), "case {k}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(&format!("{}: {want}", f.display())), "case {k}: {err}");
    }
    let o = Command::new(BIN).args(["swimmer", "new", "--from-drag", "/nonexistent/m.txt", "--moment", "0,0,1"]).output().unwrap();
    assert!(String::from_utf8_lossy(&o.stderr).contains("/nonexistent/m.txt"));
    std::fs::remove_dir_all(&dir).ok();
}
