//! Every file in `swimmers/` is picked up here (they are embedded at build
//! time, `swimmer::file::shipped_names()`): it must validate, state its
//! source, round-trip through the file format, and its quick verification
//! report is snapshotted in `snapshots/verify-quick-<name>.snap`.
//!
//! Adding a swimmer is adding a file and accepting one snapshot
//! (`cargo insta review`). The snapshot is `report::render_snapshot`:
//! verdicts, orders to one decimal, error decades, point counts and the
//! power of each study, no timings and no full-precision numbers, so it is
//! stable across machines and thread counts and changes when a formula, an
//! integrator or a swimmer does.
//!
//! The tests run what the report says: the full studies of every shipped
//! swimmer too (the paper's helix among them, whose full report is pinned
//! verdict by verdict), and no quick study may confirm what the full study
//! of the same swimmer refutes.

use crate::common;

use std::collections::BTreeMap;
use std::sync::OnceLock;

use rayon::prelude::*;

use magswim::claims::ClaimKind;
use magswim::claims::engine::Verdict;
use magswim::report::{self, VerifyReport};
use magswim::swimmer::file;

/// The quick report of every shipped swimmer, computed once for all the
/// tests of this file (the snapshot test needs these alone, so that
/// `cargo test --test suite shipped_swimmers::every_shipped_swimmer_has_its_verification_snapshot`
/// runs the quick studies only). The swimmers are studied side by side, as
/// `verify` studies the claims of one (a report does not depend on the
/// number of threads), so that no core waits for one swimmer's longest study.
fn quick_reports() -> &'static BTreeMap<String, VerifyReport> {
    static R: OnceLock<BTreeMap<String, VerifyReport>> = OnceLock::new();
    R.get_or_init(|| file::shipped_names().into_par_iter().map(|name| (name.to_string(), common::shipped_report(name, true).clone())).collect())
}

/// The quick and the full report of every shipped swimmer, computed once
/// for all the tests of this file; the full studies side by side too, while
/// the snapshot test computes the quick ones.
fn reports() -> &'static BTreeMap<String, (VerifyReport, VerifyReport)> {
    static R: OnceLock<BTreeMap<String, (VerifyReport, VerifyReport)>> = OnceLock::new();
    R.get_or_init(|| {
        let full: BTreeMap<String, VerifyReport> =
            file::shipped_names().into_par_iter().map(|name| (name.to_string(), common::shipped_report(name, false).clone())).collect();
        let quick = quick_reports();
        full.into_iter().map(|(name, full)| (name.clone(), (quick[&name].clone(), full))).collect()
    })
}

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
    for (name, quick) in quick_reports() {
        let text = report::render_snapshot(quick);
        let r = std::panic::catch_unwind(|| insta::assert_snapshot!(format!("verify-quick-{name}"), text));
        if r.is_err() {
            failed.push(name.clone());
        }
    }
    assert!(failed.is_empty(), "snapshots differ for {failed:?}: review them with `cargo insta review`");
}


#[test]
fn the_full_report_of_the_paper_helix_is_pinned_verdict_by_verdict() {
    let (_, full) = &reports()["paper-helix"];
    for c in &full.claims {
        if common::PRINTED_MISPRINTS.contains(&c.claim.as_str()) {
            assert_eq!(c.verdict, Verdict::Refuted, "{}: {}", c.claim, c.reason);
        } else {
            assert!(matches!(c.verdict, Verdict::Confirmed | Verdict::Proved), "{}: {:?} {}", c.claim, c.verdict, c.reason);
        }
    }
}

#[test]
fn no_quick_study_confirms_what_the_full_study_refutes() {
    for (name, (quick, full)) in reports() {
        for (q, f) in quick.claims.iter().zip(&full.claims) {
            assert_eq!(q.claim, f.claim);
            if f.verdict == Verdict::Refuted {
                assert_ne!(q.verdict, Verdict::Confirmed, "{name}: {} is refuted by the full study ({}) but confirmed by the quick one ({})", f.claim, f.reason, q.reason);
            }
            if q.verdict == Verdict::Refuted {
                assert_ne!(f.verdict, Verdict::Confirmed, "{name}: {} is refuted by the quick study ({}) but confirmed by the full one ({})", q.claim, q.reason, f.reason);
            }
        }
    }
}

/// A claim whose prediction is not 0 everywhere, judged by a study.
fn predicts_something(c: &magswim::claims::engine::ClaimResult) -> bool {
    c.points.iter().any(|p| p.predicted.iter().any(|v| *v != 0.0))
}

#[test]
fn re_judging_the_unperturbed_measurements_gives_the_same_verdict() {
    for (name, (quick, full)) in reports() {
        for c in quick.claims.iter().chain(&full.claims) {
            if let Some(p) = &c.power {
                // a proved identity was confirmed by its numbers first
                let numeric = if c.verdict == Verdict::Proved { Verdict::Confirmed } else { c.verdict };
                assert_eq!(p.unperturbed, numeric, "{name}: {}", c.claim);
            }
        }
    }
}

/// The power of the full studies on the paper's helix: every confirmed
/// asymptotic or identity claim with a nonzero prediction refutes a 1 %
/// change of its prediction (both signs) and every sign flip of a
/// component, from the same measurements.
#[test]
fn the_full_studies_of_the_paper_helix_detect_one_percent_and_every_sign_flip() {
    let (_, full) = &reports()["paper-helix"];
    let mut weak = Vec::new();
    for c in full.claims.iter().filter(|c| matches!(c.verdict, Verdict::Confirmed | Verdict::Proved) && predicts_something(c)) {
        if !matches!(c.kind, ClaimKind::Asymptotic { .. } | ClaimKind::Identity) {
            continue;
        }
        let p = c.power.as_ref().expect("asymptotic and identity claims have a power");
        if !p.smallest_relative_detected.is_some_and(|d| d <= 1e-2) || p.sign_flips_detected < p.sign_flips {
            weak.push(format!("{}: {p:?}", c.claim));
        }
    }
    assert!(weak.is_empty(), "studies that miss a 1 % change or a sign flip:\n{}", weak.join("\n"));
}
