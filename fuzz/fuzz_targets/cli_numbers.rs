//! The command line's number and rotation parsers on arbitrary text.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let mut parts = text.splitn(3, '\n');
        let (a, psi, q0) = (parts.next().unwrap_or(""), parts.next().unwrap_or(""), parts.next().unwrap_or(""));
        if let Ok(p) = magswim::parse::params::<f64>(a, psi, 53) {
            assert!(p.a > 0.0 && p.psi > 0.0 && p.psi < std::f64::consts::PI);
        }
        let _ = magswim::parse::params::<magswim::real::Mpfr>(a, psi, 80);
        if let Ok(q) = magswim::parse::rotation::<f64>(q0, 53) {
            assert!(q.orthogonality_defect() < 1e-5, "{q:?}");
        }
    }
});
