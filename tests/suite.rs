//! The integration tests, one module per file of `tests/`, built into one
//! test binary: the crate and its dependencies are linked once instead of
//! once per file, and libtest runs the tests of every file side by side
//! (its threads) instead of one binary after the other.
//!
//! Run one file's tests with its module name as the filter, e.g.
//! `cargo test --test suite shipped_swimmers::`. `tests/walkthrough.rs` is a
//! binary of its own: it sets `INSTA_UPDATE` for its process before any
//! other thread runs.

mod common;

mod build_script;
mod campaign_small;
mod circle;
mod cli;
mod determinism;
mod errata;
mod extreme_params;
mod figures;
mod fixed_ball;
mod high_a;
mod hostile_input;
mod low_a;
mod module_graph;
mod multiscale;
mod orbits;
mod precision;
mod proofs;
mod quickcheck_swimmers;
mod random_dynamics;
mod random_swimmers;
mod rerun_power;
mod roundtrip;
mod shipped_swimmers;
mod small_psi;
mod so3_expansion;
mod stokes;
mod survey;
mod swimmer_new_cli;
mod validated;

/// Every file of `tests/` runs: each is a module of this binary or a test
/// target of its own in `Cargo.toml` (with `autotests = false` a file
/// listed in neither would never be built, and its tests would pass
/// unseen).
#[test]
fn every_file_of_tests_is_a_module_of_the_suite() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests");
    let suite = include_str!("suite.rs");
    let manifest = include_str!("../Cargo.toml");
    let mut seen = 0;
    for entry in std::fs::read_dir(dir).expect("tests/ is readable") {
        let name = entry.expect("a directory entry").file_name().into_string().expect("a UTF-8 file name");
        let Some(stem) = name.strip_suffix(".rs") else { continue };
        if stem == "suite" {
            continue;
        }
        seen += 1;
        let module = suite.lines().any(|l| l.trim() == format!("mod {stem};"));
        let target = manifest.contains(&format!("path = \"tests/{name}\""));
        assert!(module || target, "tests/{name} is neither a module of tests/suite.rs nor a [[test]] target: add `mod {stem};` to tests/suite.rs");
    }
    assert!(seen > 20, "{seen} files");
}
