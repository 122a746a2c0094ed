//! `docs/errata.md` is the output of `magswim errata` (the paper's
//! misprints generated from the verdicts of the full verification of the
//! paper's helix and from the exact proofs): it must be up to date.
//! Regenerate with `cargo run --release -- errata --out docs/errata.md`.

use crate::common;
use magswim::proofs::errata;

#[test]
fn docs_errata_is_up_to_date() {
    // the full report of the paper's helix, shared with `shipped_swimmers`
    let rep = common::shipped_report("paper-helix", false);
    let items = errata::errata(rep);
    assert!(items.len() >= 10, "{} misprints", items.len());
    // every printed formula the algebra refutes is in the errata with its exact evidence
    for p in magswim::proofs::all().iter().filter(|p| p.verdict == magswim::claims::engine::Verdict::Refuted) {
        let e = items.iter().find(|e| e.claim == p.claim).unwrap_or_else(|| panic!("{} refuted exactly but not in the errata", p.claim));
        assert!(e.exact.is_some(), "{}", p.claim);
    }
    let text = errata::render_markdown(rep, &items);
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/errata.md");
    let on_disk = std::fs::read_to_string(path).unwrap_or_default();
    assert!(on_disk == text, "docs/errata.md is out of date: regenerate it with `cargo run --release -- errata --out docs/errata.md`");
}
