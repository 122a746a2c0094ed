//! Embeds every `swimmers/*.toml` file in the library, so that the binary runs
//! with no file and adding a swimmer is adding a file.
//!
//! The folder is the one of the package cargo builds, read from
//! `CARGO_MANIFEST_DIR` when this script runs (`env!` would freeze the
//! folder of the checkout that compiled the script, which a moved or copied
//! checkout sharing a target folder would then reuse). The folder and each
//! of its files are watched, relative to the package root.

#[path = "build/swimmers.rs"]
mod swimmers;

use std::path::PathBuf;

fn main() {
    let Some(root) = std::env::var_os("CARGO_MANIFEST_DIR") else {
        fail("CARGO_MANIFEST_DIR is not set; build with cargo");
    };
    let embedded = swimmers::embed(&PathBuf::from(root)).unwrap_or_else(|e| fail(&e));
    for p in &embedded.watch {
        println!("cargo:rerun-if-changed={}", p.display());
    }
    let Some(out) = std::env::var_os("OUT_DIR") else {
        fail("OUT_DIR is not set; build with cargo");
    };
    let dest = PathBuf::from(out).join("shipped_swimmers.rs");
    if let Err(e) = std::fs::write(&dest, &embedded.source) {
        fail(&format!("cannot write {}: {e}", dest.display()));
    }
}

/// Stops the build with the message (cargo shows the script's stderr).
fn fail(msg: &str) -> ! {
    eprintln!("error: {msg}");
    std::process::exit(1);
}
