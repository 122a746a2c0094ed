//! Hostile input: arbitrary bytes as swimmer files, structurally
//! valid files with numerically hostile entries, and arbitrary command-line
//! numbers. Every case ends in `Ok` (with finite derived data) or in a typed
//! error: never a panic, a hang or a NaN in the output.

use magswim::swimmer::file::parse;
use proptest::prelude::*;

/// Numbers that break naive code.
fn hostile_number() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("-inf".to_string()),
        Just("1e308".to_string()),
        Just("-1e308".to_string()),
        Just("5e-324".to_string()),
        Just("2.2250738585072014e-308".to_string()),
        Just("1e-300".to_string()),
        Just("0".to_string()),
        Just("-0.0".to_string()),
        Just("1".to_string()),
        (-1e3f64..1e3).prop_map(|x| format!("{x:e}")),
        (-30i32..30).prop_map(|e| format!("1e{e}")),
    ]
}

fn matrix_text(n: usize, entries: &[String]) -> String {
    let rows: Vec<String> = entries.chunks(n).map(|r| format!("[{}]", r.join(", "))).collect();
    format!("[{}]", rows.join(", "))
}

fn assert_sane(text: &str) {
    match parse(text, "hostile.toml") {
        Ok(sw) => {
            let d = &sw.d;
            assert!(d.sigma1.is_finite() && d.sigma2.is_finite() && d.sigma2 > 0.0, "{text}");
            assert!(d.iota.is_finite() && d.zeta.is_finite(), "{text}");
            assert!(d.beta.iter().chain(&d.eta).all(|v| v.is_finite()), "{text}");
            assert!(d.p.is_finite() && d.m22.is_finite(), "{text}");
        }
        Err(e) => {
            let msg = e.to_string();
            assert!(!msg.is_empty(), "empty error message");
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        if let Ok(text) = std::str::from_utf8(&bytes) {
            assert_sane(text);
        }
    }

    #[test]
    fn arbitrary_text_never_panics(text in "\\PC{0,300}") {
        assert_sane(&text);
    }

    /// A 3×3 rotational block and a moment with hostile entries.
    #[test]
    fn hostile_rotational_blocks(m in proptest::collection::vec(hostile_number(), 9), mo in proptest::collection::vec(hostile_number(), 3)) {
        let text = format!("name = \"h\"\n[rotational_mobility]\nmatrix = {}\n[moment]\nm = [{}]\n", matrix_text(3, &m), mo.join(", "));
        assert_sane(&text);
    }

    /// A 6×6 drag matrix: a valid one perturbed by hostile entries at random places.
    #[test]
    fn hostile_drag_matrices(k in 0usize..36, j in 0usize..36, x in hostile_number(), y in hostile_number()) {
        let base = magswim::swimmer::Swimmer::paper_helix();
        let mut e: Vec<String> = base.matrix.iter().flatten().map(|d| d.text.clone()).collect();
        e[k] = x;
        e[j] = y;
        let text = format!("name = \"h\"\n[drag]\nmatrix = {}\n[moment]\nm = [0.0, 0.1736, 0.9848]\n", matrix_text(6, &e));
        assert_sane(&text);
    }

    /// Nearly singular, indefinite and asymmetric blocks built on purpose.
    #[test]
    fn nearly_singular_indefinite_asymmetric(eps in -1e-6f64..1e-6, skew in 0.0f64..0.5, neg in -1.0f64..1.0) {
        let m = [[1.0, skew, 0.0], [-skew, 1.0 + eps, 0.0], [0.0, 0.0, neg]];
        let e: Vec<String> = m.iter().flatten().map(|v| format!("{v:e}")).collect();
        let text = format!("name = \"h\"\n[rotational_mobility]\nmatrix = {}\n[moment]\nm = [1e-300, 0.0, 1e-300]\n", matrix_text(3, &e));
        assert_sane(&text);
    }

    #[test]
    fn cli_numbers_never_panic(a in "\\PC{0,40}", psi in "\\PC{0,40}", q in "\\PC{0,80}") {
        if let Ok(p) = magswim::parse::params::<f64>(&a, &psi, 53) {
            prop_assert!(p.a > 0.0 && p.a.is_finite() && p.psi > 0.0 && p.psi < std::f64::consts::PI);
        }
        if let Ok(r) = magswim::parse::rotation::<f64>(&q, 53) {
            prop_assert!(r.orthogonality_defect() < 1e-5);
        }
    }
}

/// The swimmer file the `swimmer_numbers` fuzz target builds from raw bytes
/// (read as little-endian f64: nine entries of M₂₂, then the moment).
fn swimmer_numbers_text(data: &[u8]) -> String {
    let mut nums = data.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().unwrap()));
    let mut next = || nums.next().unwrap_or(0.0);
    let fmt = |x: f64| {
        if x.is_nan() {
            "nan".to_string()
        } else if x.is_infinite() {
            if x > 0.0 { "inf".into() } else { "-inf".into() }
        } else {
            format!("{x:e}")
        }
    };
    let mut m = String::new();
    for i in 0..3 {
        let row: Vec<String> = (0..3).map(|_| fmt(next())).collect();
        m.push_str(&format!("[{}]{}", row.join(", "), if i < 2 { ", " } else { "" }));
    }
    let moment: Vec<String> = (0..3).map(|_| fmt(next())).collect();
    format!("name = \"f\"\n[rotational_mobility]\nmatrix = [{m}]\n[moment]\nm = [{}]\n", moment.join(", "))
}

/// Inputs on which a fuzz target failed, kept as regression tests
/// (`tests/fuzz_regressions/<target>-<hash>`, the raw bytes of the crash).
#[test]
fn fuzz_regressions() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fuzz_regressions");
    let mut n = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let data = std::fs::read(&path).unwrap();
        if name.starts_with("swimmer_numbers-") {
            assert_sane(&swimmer_numbers_text(&data));
        } else if name.starts_with("swimmer_file-") {
            if let Ok(text) = std::str::from_utf8(&data) {
                assert_sane(text);
            }
        } else {
            panic!("unknown fuzz target of {name}");
        }
        n += 1;
    }
    assert!(n >= 1);
}
