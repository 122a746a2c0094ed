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
