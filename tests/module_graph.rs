//! The crate's files import each other in one direction: the graph whose
//! nodes are the files of `src/` and whose edges are the paths a file names
//! (`use crate::…`, `super::…`, `self::…`, and fully qualified `crate::…`
//! paths in code; not `mod` declarations, comments or doc links) has no
//! cycle, and no source file (of `src/`, and of the Python binding's
//! `python/src/`) is longer than [`MAX_LINES`] lines.
//!
//! A path resolves to the file of its longest module prefix: `crate::a::b::C`
//! is `src/a/b.rs` (or `src/a/b/mod.rs`) when that file exists, else
//! `src/a.rs` / `src/a/mod.rs`. Inline modules (`mod tests { … }`) belong to
//! their file, and `super::` inside them is the file's own module.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The longest a source file may be.
const MAX_LINES: usize = 800;

/// Every `.rs` file below `dir`.
fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The module path of a file below `src/` (`src/lib.rs` and `src/main.rs`
/// are the root).
fn module_of(src: &Path, file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(src).unwrap();
    let mut segs: Vec<String> = rel.iter().map(|s| s.to_string_lossy().into_owned()).collect();
    let last = segs.pop().unwrap();
    let stem = last.trim_end_matches(".rs");
    if !(stem == "mod" || (segs.is_empty() && (stem == "lib" || stem == "main"))) {
        segs.push(stem.to_string());
    }
    segs
}

/// The code of a file without comments, string and char literals.
fn strip(text: &str) -> String {
    let b: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        let next = b.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < b.len() && b[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < b.len() {
                if b[i] == '/' && b.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if b[i] == '*' && b.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
        } else if c == 'r' && (next == Some('#') || next == Some('"')) && (i == 0 || !(b[i - 1].is_alphanumeric() || b[i - 1] == '_')) {
            // raw string r#"…"#
            let mut j = i + 1;
            let mut hashes = 0;
            while j < b.len() && b[j] == '#' {
                hashes += 1;
                j += 1;
            }
            if j < b.len() && b[j] == '"' {
                j += 1;
                loop {
                    if j >= b.len() {
                        break;
                    }
                    if b[j] == '"' && (0..hashes).all(|k| b.get(j + 1 + k) == Some(&'#')) {
                        j += 1 + hashes;
                        break;
                    }
                    j += 1;
                }
                out.push_str("\"\"");
                i = j;
            } else {
                out.push(c);
                i += 1;
            }
        } else if c == '"' {
            i += 1;
            while i < b.len() && b[i] != '"' {
                if b[i] == '\\' {
                    i += 1;
                }
                i += 1;
            }
            i += 1;
            out.push_str("\"\"");
        } else if c == '\'' {
            // a char literal ('x', '\n', '\u{..}') or a lifetime ('a)
            let close = if next == Some('\\') { b[i + 2..].iter().position(|&x| x == '\'').map(|p| i + 2 + p) } else if b.get(i + 2) == Some(&'\'') { Some(i + 2) } else { None };
            match close {
                Some(e) => {
                    out.push_str("' '");
                    i = e + 1;
                }
                None => {
                    out.push(c);
                    i += 1;
                }
            }
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

#[derive(Debug, PartialEq)]
enum Tok {
    Ident(String),
    Sep, // ::
    Open,
    Close,
    Comma,
    Semi,
    Other,
}

fn tokens(code: &str) -> Vec<Tok> {
    let b: Vec<char> = code.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        if c.is_alphabetic() || c == '_' {
            let s = i;
            while i < b.len() && (b[i].is_alphanumeric() || b[i] == '_') {
                i += 1;
            }
            out.push(Tok::Ident(b[s..i].iter().collect()));
            continue;
        }
        match c {
            ':' if b.get(i + 1) == Some(&':') => {
                out.push(Tok::Sep);
                i += 1;
            }
            '{' => out.push(Tok::Open),
            '}' => out.push(Tok::Close),
            ',' => out.push(Tok::Comma),
            ';' => out.push(Tok::Semi),
            c if c.is_whitespace() => {}
            _ => out.push(Tok::Other),
        }
        i += 1;
    }
    out
}

/// Parses a path tree starting at `toks[i]` (an identifier): returns the
/// full paths it names (a `{…}` group expanded) and the index after it.
fn path_tree(toks: &[Tok], mut i: usize, prefix: Vec<String>, out: &mut Vec<Vec<String>>) -> usize {
    let mut p = prefix;
    loop {
        match toks.get(i) {
            Some(Tok::Ident(s)) => {
                p.push(s.clone());
                i += 1;
                if toks.get(i) == Some(&Tok::Sep) {
                    i += 1;
                    continue;
                }
                out.push(p);
                return i;
            }
            Some(Tok::Open) => {
                i += 1;
                loop {
                    match toks.get(i) {
                        Some(Tok::Close) => return i + 1,
                        Some(Tok::Comma) => i += 1,
                        Some(Tok::Ident(_)) | Some(Tok::Open) => i = path_tree(toks, i, p.clone(), out),
                        Some(_) => i += 1,
                        None => return i,
                    }
                }
            }
            _ => {
                out.push(p);
                return i;
            }
        }
    }
}

/// The absolute module paths a file names, each with the file's module
/// (inline modules included) resolved.
fn named_paths(module: &[String], code: &str) -> Vec<Vec<String>> {
    let toks = tokens(code);
    let mut out = Vec::new();
    // inline modules: (name, brace depth inside it)
    let mut stack: Vec<(String, usize)> = Vec::new();
    let mut depth = 0usize;
    let mut i = 0;
    let mut prev_is_sep = false;
    while i < toks.len() {
        match &toks[i] {
            Tok::Open => depth += 1,
            Tok::Close => {
                if stack.last().is_some_and(|(_, d)| *d == depth) {
                    stack.pop();
                }
                depth = depth.saturating_sub(1);
            }
            Tok::Ident(s) if s == "mod" => {
                if let (Some(Tok::Ident(name)), Some(Tok::Open)) = (toks.get(i + 1), toks.get(i + 2)) {
                    stack.push((name.clone(), depth + 1));
                }
            }
            Tok::Ident(s) if !prev_is_sep && (s == "crate" || s == "super" || s == "self") && toks.get(i + 1) == Some(&Tok::Sep) => {
                let mut here: Vec<String> = module.to_vec();
                here.extend(stack.iter().map(|(n, _)| n.clone()));
                let inline = stack.len();
                let mut paths = Vec::new();
                let end = path_tree(&toks, i, Vec::new(), &mut paths);
                for p in paths {
                    let mut abs: Vec<String> = if p[0] == "crate" { Vec::new() } else { here.clone() };
                    let mut k = 0;
                    if p[0] == "crate" {
                        k = 1;
                    }
                    let mut ups = 0;
                    while k < p.len() && (p[k] == "super" || p[k] == "self") {
                        if p[k] == "super" {
                            abs.pop();
                            ups += 1;
                        }
                        k += 1;
                    }
                    // `super` out of an inline module stays in the file
                    if ups > 0 && ups <= inline {
                        continue;
                    }
                    abs.extend(p[k..].iter().cloned());
                    out.push(abs);
                }
                prev_is_sep = false;
                i = end;
                continue;
            }
            _ => {}
        }
        prev_is_sep = toks[i] == Tok::Sep;
        i += 1;
    }
    out
}

#[test]
fn no_module_cycle_and_no_file_over_the_limit() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut all = Vec::new();
    files(&src, &mut all);
    all.sort();
    let by_module: BTreeMap<Vec<String>, String> = all
        .iter()
        .filter(|f| !f.ends_with("main.rs"))
        .map(|f| (module_of(&src, f), f.strip_prefix(&src).unwrap().display().to_string()))
        .collect();
    assert!(by_module.len() > 50, "{} files found", by_module.len());

    let mut long = Vec::new();
    let mut edges: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in &all {
        if f.ends_with("main.rs") {
            continue;
        }
        let text = std::fs::read_to_string(f).unwrap();
        let name = f.strip_prefix(&src).unwrap().display().to_string();
        let n = text.lines().count();
        if n > MAX_LINES {
            long.push(format!("{name}: {n} lines"));
        }
        let module = module_of(&src, f);
        let set = edges.entry(name.clone()).or_default();
        for p in named_paths(&module, &strip(&text)) {
            let target = (0..=p.len()).rev().find_map(|k| by_module.get(&p[..k]));
            if let Some(t) = target
                && *t != name
                && !p.is_empty()
            {
                set.insert(t.clone());
            }
        }
    }
    // every cycle, by Tarjan's strongly connected components
    let names: Vec<&String> = edges.keys().collect();
    let index_of: BTreeMap<&String, usize> = names.iter().enumerate().map(|(i, n)| (*n, i)).collect();
    let adj: Vec<Vec<usize>> = names.iter().map(|n| edges[*n].iter().filter_map(|t| index_of.get(t).copied()).collect()).collect();
    let sccs = tarjan(&adj);
    let cycles: Vec<String> = sccs
        .into_iter()
        .filter(|c| c.len() > 1)
        .map(|c| {
            let mut v: Vec<&str> = c.iter().map(|&i| names[i].as_str()).collect();
            v.sort_unstable();
            // the imports inside the cycle, to see where to cut it
            let inside: Vec<String> = v
                .iter()
                .flat_map(|a| edges[*a].iter().filter(|b| v.contains(&b.as_str())).map(move |b| format!("    {a} → {b}")))
                .collect();
            format!("{}\n{}", v.join(" ⇄ "), inside.join("\n"))
        })
        .collect();
    let mut binding = Vec::new();
    files(&Path::new(env!("CARGO_MANIFEST_DIR")).join("python").join("src"), &mut binding);
    assert!(binding.len() > 3, "the binding's files are read");
    for f in &binding {
        let n = std::fs::read_to_string(f).unwrap().lines().count();
        if n > MAX_LINES {
            long.push(format!("python/src/{}: {n} lines", f.file_name().unwrap().to_string_lossy()));
        }
    }
    assert!(
        cycles.is_empty() && long.is_empty(),
        "module cycles (files that import each other, directly or through others):\n{}\nsource files over {MAX_LINES} lines:\n{}",
        cycles.join("\n"),
        long.join("\n")
    );
    // the test sees the edges it must: a known import of each kind
    assert!(edges["campaign/shard.rs"].contains("jsonl.rs"), "{:?}", edges["campaign/shard.rs"]);
    assert!(edges["campaign/shard.rs"].contains("campaign/grid.rs"));
    assert!(edges["survey/mod.rs"].contains("claims/registry.rs"), "{:?}", edges["survey/mod.rs"]);
}

fn tarjan(adj: &[Vec<usize>]) -> Vec<Vec<usize>> {
    struct S<'a> {
        adj: &'a [Vec<usize>],
        index: Vec<Option<usize>>,
        low: Vec<usize>,
        on: Vec<bool>,
        stack: Vec<usize>,
        next: usize,
        out: Vec<Vec<usize>>,
    }
    fn visit(s: &mut S, v: usize) {
        s.index[v] = Some(s.next);
        s.low[v] = s.next;
        s.next += 1;
        s.stack.push(v);
        s.on[v] = true;
        for k in 0..s.adj[v].len() {
            let w = s.adj[v][k];
            match s.index[w] {
                None => {
                    visit(s, w);
                    s.low[v] = s.low[v].min(s.low[w]);
                }
                Some(iw) if s.on[w] => s.low[v] = s.low[v].min(iw),
                _ => {}
            }
        }
        if Some(s.low[v]) == s.index[v] {
            let mut c = Vec::new();
            while let Some(w) = s.stack.pop() {
                s.on[w] = false;
                c.push(w);
                if w == v {
                    break;
                }
            }
            s.out.push(c);
        }
    }
    let n = adj.len();
    let mut s = S { adj, index: vec![None; n], low: vec![0; n], on: vec![false; n], stack: Vec::new(), next: 0, out: Vec::new() };
    for v in 0..n {
        if s.index[v].is_none() {
            visit(&mut s, v);
        }
    }
    s.out
}

#[test]
fn the_graph_sees_a_planted_cycle() {
    // two files naming each other, one through a `use` group and one
    // through a qualified path in code; a `super::*` in a test module and
    // paths in comments and strings are not edges
    let a = strip("use crate::b::{X, c::Y};\n// crate::z::Q\nfn f() { let s = \"crate::z::R\"; }\n#[cfg(test)]\nmod tests { use super::*; }\n");
    let b = strip("fn g() { crate::a::h(); }\n");
    let pa = named_paths(&["a".to_string()], &a);
    let pb = named_paths(&["b".to_string()], &b);
    assert_eq!(pa, vec![vec!["b", "X"], vec!["b", "c", "Y"]]);
    assert_eq!(pb, vec![vec!["a", "h"]]);
    let adj = vec![vec![1], vec![0]];
    assert_eq!(tarjan(&adj).into_iter().filter(|c| c.len() > 1).count(), 1);
}
