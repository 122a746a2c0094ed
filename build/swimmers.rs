//! The shipped swimmers: every `*.toml` file of the `swimmers/` folder of the
//! package being built, as Rust source for the library to `include!`.
//!
//! Shared by `build.rs` (which runs it on the folder of the package that
//! cargo builds, read from `CARGO_MANIFEST_DIR` when the build script runs,
//! not when it was compiled) and by `tests/build_script.rs`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// What the build script writes and watches.
#[derive(Debug)]
pub struct Embedded {
    /// The generated source: `pub static SHIPPED: &[(&str, &str)]`, the
    /// (name, text) of each swimmer file, sorted by name, the texts as
    /// literals (so the library does not depend on where the files were).
    pub source: String,
    /// The names, sorted (read by `tests/build_script.rs`).
    #[allow(dead_code)]
    pub names: Vec<String>,
    /// The paths to watch (`cargo:rerun-if-changed`): the folder and every
    /// file in it, relative to the package root.
    pub watch: Vec<PathBuf>,
}

/// Reads `package_root/swimmers/*.toml`. A missing or unreadable folder, an
/// unreadable file, a file name that is not UTF-8, or a folder with no
/// `.toml` file is an error whose message says what to do.
pub fn embed(package_root: &Path) -> Result<Embedded, String> {
    let rel = Path::new("swimmers");
    let dir = package_root.join(rel);
    let rd = std::fs::read_dir(&dir).map_err(|e| {
        format!(
            "cannot read the swimmers folder {}: {e}; the shipped swimmers are the `*.toml` files of `swimmers/` next to Cargo.toml (restore it, e.g. with `git checkout -- swimmers`)",
            dir.display()
        )
    })?;
    let mut watch = vec![rel.to_path_buf()];
    let mut entries: Vec<(String, String)> = Vec::new();
    for e in rd {
        let e = e.map_err(|e| format!("cannot list the swimmers folder {}: {e}", dir.display()))?;
        let file_name = e.file_name();
        watch.push(rel.join(&file_name));
        let p = e.path();
        if p.extension().and_then(|x| x.to_str()) != Some("toml") {
            continue;
        }
        let name = p
            .file_stem()
            .and_then(|s| s.to_str())
            .ok_or_else(|| format!("the swimmer file name {} is not UTF-8; rename it", p.display()))?
            .to_string();
        let text = std::fs::read_to_string(&p).map_err(|e| format!("cannot read the swimmer file {}: {e}", p.display()))?;
        entries.push((name, text));
    }
    if entries.is_empty() {
        return Err(format!(
            "the swimmers folder {} holds no `*.toml` file; the shipped swimmers are its files (restore them, e.g. with `git checkout -- swimmers`)",
            dir.display()
        ));
    }
    entries.sort();
    watch.sort();
    let mut source = String::from("/// Shipped swimmer files: (name, text).\npub static SHIPPED: &[(&str, &str)] = &[\n");
    for (name, text) in &entries {
        writeln!(source, "    ({name:?}, {text:?}),").expect("writing to a String");
    }
    source.push_str("];\n");
    Ok(Embedded { source, names: entries.into_iter().map(|(n, _)| n).collect(), watch })
}
