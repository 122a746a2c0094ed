//! Arbitrary text as a swimmer file: parsing and validation end in `Ok` with
//! finite derived data, or in a typed error — never a panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(sw) = magswim::swimmer::file::parse(text, "fuzz.toml") {
            let d = &sw.d;
            assert!(d.sigma1.is_finite() && d.sigma2.is_finite() && d.iota.is_finite() && d.zeta.is_finite());
            assert!(d.beta.iter().chain(&d.eta).all(|v| v.is_finite()));
            // the same file at 96 bits is valid too
            assert!(sw.derived_at::<magswim::real::Mpfr>(96).is_ok());
        }
    }
});
