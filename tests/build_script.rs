//! The build script's embedding of the shipped swimmers: the folder it reads
//! is the one it is given at run time (each copy of a checkout embeds its
//! own swimmers), and a missing or empty folder stops the build with a
//! message.

#[path = "../build/swimmers.rs"]
mod swimmers;

use std::path::{Path, PathBuf};

fn package(name: &str, files: &[(&str, &str)]) -> PathBuf {
    let root = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("build-script-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    std::fs::create_dir_all(root.join("swimmers")).unwrap();
    for (f, text) in files {
        std::fs::write(root.join("swimmers").join(f), text).unwrap();
    }
    root
}

#[test]
fn each_copy_embeds_its_own_swimmers() {
    let a = package("a", &[("one.toml", "name = \"one\"\n"), ("two.toml", "name = \"two\" # \"quoted\"\n"), ("README", "not a swimmer")]);
    let b = package("b", &[("three.toml", "name = \"three\"\n")]);
    let ea = swimmers::embed(&a).unwrap();
    let eb = swimmers::embed(&b).unwrap();
    assert_eq!(ea.names, ["one", "two"]);
    assert_eq!(eb.names, ["three"]);
    // the texts are in the source as literals, not as paths into a folder
    assert!(ea.source.contains(r#"("two", "name = \"two\" # \"quoted\"\n")"#), "{}", ea.source);
    assert!(!ea.source.contains(a.to_str().unwrap()), "{}", ea.source);
    assert!(eb.source.contains("three") && !eb.source.contains("one"), "{}", eb.source);
    // the folder and every file in it are watched, relative to the package
    let w: Vec<String> = ea.watch.iter().map(|p| p.display().to_string()).collect();
    assert_eq!(w, ["swimmers", "swimmers/README", "swimmers/one.toml", "swimmers/two.toml"]);
}

#[test]
fn a_missing_or_empty_folder_is_an_error() {
    let root = package("missing", &[]);
    std::fs::remove_dir(root.join("swimmers")).unwrap();
    let e = swimmers::embed(&root).unwrap_err();
    assert!(e.contains("cannot read the swimmers folder") && e.contains("git checkout -- swimmers"), "{e}");
    let root = package("empty", &[("notes.txt", "x")]);
    let e = swimmers::embed(&root).unwrap_err();
    assert!(e.contains("holds no `*.toml` file"), "{e}");
}

/// The real crate, copied elsewhere with a swimmer of its own and built
/// into this build's target folder: its binary lists that swimmer. A full
/// build of the crate (minutes): run it with
/// `cargo test --test suite build_script:: -- --ignored`.
#[test]
#[ignore = "builds the crate again from a copy (minutes)"]
fn a_moved_copy_sharing_the_target_folder_sees_its_own_swimmers() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR"));
    let target = Path::new(env!("CARGO_TARGET_TMPDIR")).parent().unwrap().to_path_buf();
    let copy = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("moved-checkout-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&copy);
    std::fs::create_dir_all(&copy).unwrap();
    for entry in ["Cargo.toml", "Cargo.lock", "build.rs", "build", "src", "swimmers", "benches", "assets", ".cargo"] {
        copy_tree(&src.join(entry), &copy.join(entry));
    }
    let extra = std::fs::read_to_string(src.join("swimmers/paper-helix.toml")).unwrap().replacen("name = \"paper-helix\"", "name = \"moved-only\"", 1);
    std::fs::write(copy.join("swimmers/moved-only.toml"), extra).unwrap();
    std::fs::remove_file(copy.join("swimmers/generic-body.toml")).unwrap();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let run = |dir: &Path| {
        let out = std::process::Command::new(&cargo)
            .args(["run", "--quiet", "--bin", "magswim", "--", "swimmer", "list"])
            .current_dir(dir)
            .env("CARGO_TARGET_DIR", &target)
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8_lossy(&out.stdout).into_owned()
    };
    let moved = run(&copy);
    assert!(moved.contains("moved-only") && !moved.contains("generic-body"), "{moved}");
    // and back: the original checkout sees its own again
    let here = run(src);
    assert!(!here.contains("moved-only") && here.contains("generic-body"), "{here}");
    let _ = std::fs::remove_dir_all(&copy);
}

fn copy_tree(from: &Path, to: &Path) {
    if from.is_dir() {
        std::fs::create_dir_all(to).unwrap();
        for e in std::fs::read_dir(from).unwrap() {
            let e = e.unwrap();
            copy_tree(&e.path(), &to.join(e.file_name()));
        }
    } else if from.exists() {
        std::fs::copy(from, to).unwrap();
    }
}
