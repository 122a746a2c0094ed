//! Embeds every `swimmers/*.toml` file in the library, so that the binary runs
//! with no file and adding a swimmer is adding a file.

use std::fmt::Write as _;
use std::path::Path;

fn main() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("swimmers");
    println!("cargo:rerun-if-changed={}", dir.display());
    let mut entries: Vec<(String, String)> = Vec::new();
    if let Ok(rd) = std::fs::read_dir(&dir) {
        for e in rd.flatten() {
            let p = e.path();
            if p.extension().and_then(|x| x.to_str()) == Some("toml") {
                println!("cargo:rerun-if-changed={}", p.display());
                let name = p.file_stem().and_then(|s| s.to_str()).unwrap_or("").to_string();
                entries.push((name, p.display().to_string()));
            }
        }
    }
    entries.sort();
    let mut out = String::from("/// Shipped swimmer files: (name, text).\npub static SHIPPED: &[(&str, &str)] = &[\n");
    for (name, path) in &entries {
        writeln!(out, "    ({name:?}, include_str!({path:?})),").unwrap();
    }
    out.push_str("];\n");
    let dest = Path::new(&std::env::var("OUT_DIR").unwrap()).join("shipped_swimmers.rs");
    std::fs::write(dest, out).unwrap();
}
