//! Every file in `swimmers/` is picked up here (they are embedded at build
//! time, `swimmer::file::shipped_names()`): it must validate, state its
//! source, round-trip through the file format, and its quick verification
//! report is snapshotted in `snapshots/verify-quick-<name>.snap`.
//!
//! Adding a swimmer is adding a file and accepting one snapshot
//! (`cargo insta review`). The snapshot is `report::render_snapshot`:
//! verdicts, orders to one decimal, error decades and point counts, no
//! timings and no full-precision numbers, so it is stable across machines
//! and thread counts and changes when a formula, an integrator or a
//! swimmer does.

use magswim::report;
use magswim::swimmer::file;

#[test]
fn every_shipped_swimmer_validates_and_states_its_source() {
    let names = file::shipped_names();
    assert!(names.contains(&"paper-helix"));
    for name in names {
        let sw = file::shipped(name).unwrap_or_else(|e| panic!("swimmers/{name}.toml: {e}"));
        assert_eq!(sw.name, name, "swimmers/{name}.toml: the `name` key must match the file name");
        assert!(sw.source.as_deref().is_some_and(|s| !s.trim().is_empty()), "swimmers/{name}.toml states no source");
        let back = file::parse(&file::to_toml(&sw), "round-trip").unwrap();
        assert_eq!(back.d, sw.d, "swimmers/{name}.toml does not round-trip");
    }
}

#[test]
fn every_shipped_swimmer_has_its_verification_snapshot() {
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path(concat!(env!("CARGO_MANIFEST_DIR"), "/snapshots"));
    settings.set_prepend_module_to_snapshot(false);
    let _guard = settings.bind_to_scope();
    // every swimmer is checked (and every new or changed snapshot written)
    // before the test fails, so one `cargo insta review` sees them all
    let mut failed = Vec::new();
    for name in file::shipped_names() {
        let sw = file::shipped(name).unwrap();
        let rep = report::verify(&sw, true, &|_| {}).unwrap();
        let text = report::render_snapshot(&rep);
        let r = std::panic::catch_unwind(|| insta::assert_snapshot!(format!("verify-quick-{name}"), text));
        if r.is_err() {
            failed.push(name);
        }
    }
    assert!(failed.is_empty(), "snapshots differ for {failed:?}: review them with `cargo insta review`");
}
