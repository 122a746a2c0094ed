//! Structurally valid swimmer files with arbitrary numbers (the bytes read as
//! f64, so NaN, ±inf, 1e308, subnormals and nearly singular matrices all
//! occur): `Ok` with finite derived data, or a typed error.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut nums = data.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().unwrap()));
    let mut next = || nums.next().unwrap_or(0.0);
    let fmt = |x: f64| if x.is_nan() { "nan".to_string() } else if x.is_infinite() { if x > 0.0 { "inf".into() } else { "-inf".into() } } else { format!("{x:e}") };
    let mut m = String::new();
    for i in 0..3 {
        let row: Vec<String> = (0..3).map(|_| fmt(next())).collect();
        m.push_str(&format!("[{}]{}", row.join(", "), if i < 2 { ", " } else { "" }));
    }
    let moment: Vec<String> = (0..3).map(|_| fmt(next())).collect();
    let text = format!("name = \"f\"\n[rotational_mobility]\nmatrix = [{m}]\n[moment]\nm = [{}]\n", moment.join(", "));
    if let Ok(sw) = magswim::swimmer::file::parse(&text, "fuzz.toml") {
        assert!(sw.d.sigma1.is_finite() && sw.d.sigma2.is_finite() && sw.d.iota.is_finite());
        assert!(sw.d.beta.iter().all(|v| v.is_finite()));
    }
});
