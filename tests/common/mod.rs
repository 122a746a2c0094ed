//! Shared proptest strategies (free functions built with `prop_compose!`, as
//! nalgebra's `tests/proptest/mod.rs`): they construct valid values rather
//! than filter, so every case is used and shrinking ends on small readable
//! counterexamples.
//!
//! Numbers are drawn on decimal grids (an integer divided by a power of
//! ten) and shrink towards zero or towards the low end of their range, so a
//! shrunk counterexample reads like `RandomSpec { frame: [0.0, 0.0, 0.0],
//! alpha2: 0.05, ratio: 0.0, theta: 0.0, v: [0.0, 0.0], delta: 0.05 }`.
//!
//! # Families and their margins (stated in `magswim::swimmer::random`)
//! * [`swimmer`] ([`swimmer_spec`], `RandomSpec`): a symmetric positive
//!   definite M₂₂ built in the frame of a random rotation whose first column
//!   is the moment; σ₂ ≥ 0.05, σ₁/σ₂ > 1.149, σ₁ ≤ 2.106, κ(M₂₂) ≤ 145, and
//!   ι ≤ atan 0.3 = 0.29 (a limit of this family).
//! * [`swimmer_wide`] ([`invariant_spec`], `InvariantSpec`): M₂₂ built from
//!   its invariants, σ₂ ∈ \[0.05, 0.5\], σ₁/σ₂ ∈ \[1.2, 4.2\], ι ∈ \[0, 1.2\]
//!   (the paper's helix has 1.128), ζ ∈ \[0, 2π), κ(M₂₂) < 8.5·10³.
#![allow(dead_code)]

use magswim::claims::so3::{Curve, Factor};
use magswim::linalg::{Mat3, Vec3};
use magswim::real::Real;
use magswim::swimmer::Swimmer;
use magswim::swimmer::random::quick::RandomSwimmer;
use magswim::swimmer::random::{InvariantSpec, RandomSpec};
use proptest::prelude::*;

prop_compose! {
    /// A rotation vector with |v| < π (every rotation but the half turns),
    /// components on a 0.01 grid in \[−1.8, 1.8\].
    pub fn rotation_vector()(x in -180i32..=180, y in -180i32..=180, z in -180i32..=180) -> [f64; 3] {
        [f64::from(x) / 100.0, f64::from(y) / 100.0, f64::from(z) / 100.0]
    }
}

prop_compose! {
    /// A random right-handed orthonormal frame, as the columns of a rotation.
    pub fn frame()(v in rotation_vector()) -> Mat3<f64> {
        Mat3::exp_so3(&Vec3(v))
    }
}

prop_compose! {
    /// A random unit vector (uniform on the sphere: z uniform in \[−1, 1\],
    /// azimuth uniform), shrinking towards (1, 0, 0)… via z → 0, φ → 0.
    pub fn unit_vector()(z in -1000i32..=1000, phi in 0i32..6283) -> Vec3<f64> {
        let (z, phi) = (f64::from(z) / 1000.0, f64::from(phi) / 1000.0);
        let r = (1.0 - z * z).sqrt();
        Vec3([r * phi.cos(), r * phi.sin(), z])
    }
}

prop_compose! {
    /// A symmetric positive definite 3×3 matrix with eigenvalues in
    /// \[λ_min, λ_min·κ\] for κ ≤ `max_condition` (so its condition number is
    /// at most `max_condition`), in a random frame.
    pub fn spd_block(lambda_min: f64, max_condition: f64)(
        f in frame(),
        t in proptest::array::uniform3(0i32..=1000),
    ) -> Mat3<f64> {
        let ev = t.map(|k| lambda_min * max_condition.powf(f64::from(k) / 1000.0));
        let d = Mat3([[ev[0], 0.0, 0.0], [0.0, ev[1], 0.0], [0.0, 0.0, ev[2]]]);
        let m = f.mul_mat(&d).mul_mat(&f.transpose());
        let mut s = m.0;
        for i in 0..3 {
            for j in 0..i {
                let avg = 0.5 * (s[i][j] + s[j][i]);
                s[i][j] = avg;
                s[j][i] = avg;
            }
        }
        Mat3(s)
    }
}

prop_compose! {
    /// The parameters of a random swimmer, inside the ranges of
    /// [`RandomSpec`] (σ₂ ≥ 0.05, σ₁/σ₂ > 1.149, κ(M₂₂) ≤ 145).
    pub fn swimmer_spec()(
        frame in rotation_vector(),
        alpha2 in 50i32..=500,
        ratio in 0i32..=300,
        theta in 0i32..3141,
        v0 in -21i32..=21,
        v1 in -21i32..=21,
        delta in 5i32..=200,
    ) -> RandomSpec {
        RandomSpec {
            frame,
            alpha2: f64::from(alpha2) / 1000.0,
            ratio: f64::from(ratio) / 100.0,
            theta: f64::from(theta) / 1000.0,
            v: [f64::from(v0) / 100.0, f64::from(v1) / 100.0],
            delta: f64::from(delta) / 100.0,
        }
    }
}

prop_compose! {
    /// A random valid swimmer (built from [`swimmer_spec`]; construction
    /// cannot fail inside those ranges, and a failure would be a finding).
    pub fn swimmer()(spec in swimmer_spec()) -> Swimmer {
        spec.build().expect("RandomSpec ranges guarantee a valid swimmer")
    }
}

prop_compose! {
    /// The parameters of a random swimmer given by its invariants
    /// ([`InvariantSpec`]): σ₂ on a 0.001 grid in \[0.05, 0.5\], σ₁/σ₂ − 1.2
    /// on a 0.01 grid in \[0, 3\], ι on a 0.001 grid in \[0, 1.2\], ζ on a 0.001
    /// grid in \[0, 2π), δ on a 0.01 grid in \[0.05, 2\].
    pub fn invariant_spec()(
        frame in rotation_vector(),
        sigma2 in 50i32..=500,
        ratio in 0i32..=300,
        iota in 0i32..=1200,
        zeta in 0i32..6283,
        delta in 5i32..=200,
    ) -> InvariantSpec {
        InvariantSpec {
            frame,
            sigma2: f64::from(sigma2) / 1000.0,
            ratio: f64::from(ratio) / 100.0,
            iota: f64::from(iota) / 1000.0,
            zeta: f64::from(zeta) / 1000.0,
            delta: f64::from(delta) / 100.0,
        }
    }
}

prop_compose! {
    /// A random valid swimmer over the whole range of ι up to 1.2 (built
    /// from [`invariant_spec`]; a failure to build would be a finding).
    /// The value derefs to the `Swimmer` and prints as its spec and
    /// invariants, so a shrunk counterexample is one line.
    pub fn swimmer_wide()(spec in invariant_spec()) -> RandomSwimmer {
        RandomSwimmer::from_spec(spec)
    }
}

prop_compose! {
    /// A factor exp(\[ε v₁ + ε² v₂ + ε³ v₃\]×) of an SO(3) curve, with
    /// |v₁| ∈ \[0.2, 1\] (so u⁽¹⁾ ≠ 0 for a single factor) and v₂, v₃ with
    /// components on a 0.01 grid in \[−1, 1\].
    pub fn curve_factor()(
        dir in unit_vector(),
        len in 20i32..=100,
        v2 in proptest::array::uniform3(-100i32..=100),
        v3 in proptest::array::uniform3(-100i32..=100),
    ) -> [[f64; 3]; 3] {
        let l = f64::from(len) / 100.0;
        [dir.scale(&l).0, v2.map(|k| f64::from(k) / 100.0), v3.map(|k| f64::from(k) / 100.0)]
    }
}

prop_compose! {
    /// A random smooth curve in SO(3): one to three factors and R₀, as f64
    /// data (exact at every precision); build it with [`curve_at`].
    pub fn so3_curve()(
        factors in proptest::collection::vec(curve_factor(), 1..=3),
        r0 in rotation_vector(),
    ) -> (Vec<[[f64; 3]; 3]>, [f64; 3]) {
        (factors, r0)
    }
}

/// The curve of [`so3_curve`]'s data at `prec` bits. R₀ = exp(\[r₀×\]) is
/// computed at `prec` (so it is orthogonal to that precision).
pub fn curve_at<R: Real>(data: &(Vec<[[f64; 3]; 3]>, [f64; 3]), prec: u32) -> Curve<R> {
    let factors = data
        .0
        .iter()
        .map(|f| Factor { v: [Vec3::from_f64(f[0], prec), Vec3::from_f64(f[1], prec), Vec3::from_f64(f[2], prec)] })
        .collect();
    Curve { factors, r0: Mat3::exp_so3(&Vec3::from_f64(data.1, prec)) }
}

/// The condition number of a symmetric positive definite M₂₂.
pub fn condition(m: &Mat3<f64>) -> f64 {
    let e = nalgebra::SymmetricEigen::new(magswim::linalg::na::mat3(m)).eigenvalues;
    e.max() / e.min()
}

/// The proptest configuration of one property block: `cases` cases (or
/// `PROPTEST_CASES` from the environment, for deeper runs) and its own seed,
/// `PROPTEST_RNG_SEED` (fixed in `.cargo/config.toml`, so CI draws the same
/// swimmers every run) salted with `salt`, so that each property draws its
/// own swimmers instead of every property drawing the same ones.
pub fn seeded(cases: u32, salt: &str) -> ProptestConfig {
    let base = std::env::var("PROPTEST_RNG_SEED").ok().and_then(|s| s.trim().parse::<u64>().ok()).unwrap_or(20191130);
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|s| s.trim().parse().ok()).unwrap_or(cases);
    ProptestConfig { cases, rng_seed: proptest::test_runner::RngSeed::Fixed(base ^ salt_of(salt)), ..ProptestConfig::default() }
}

/// FNV-1a of `s`: a stable 64-bit salt.
pub fn salt_of(s: &str) -> u64 {
    s.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3))
}

/// The seed of a quickcheck generator: `QUICKCHECK_SEED` from the environment
/// (default the proptest seed) salted with `salt`, so quickcheck properties
/// are as deterministic as the proptest ones.
pub fn quickcheck_gen(salt: &str) -> quickcheck::Gen {
    let base = std::env::var("QUICKCHECK_SEED")
        .or_else(|_| std::env::var("PROPTEST_RNG_SEED"))
        .ok()
        .and_then(|s| s.trim().parse::<u64>().ok())
        .unwrap_or(20191130);
    quickcheck::Gen::from_size_and_seed(100, base ^ salt_of(salt))
}

/// The printed formulas the studies refute on the paper's helix: the paper's
/// misprints (derivations/, docs/errata.md), each with a confirmed or proved
/// correction. Every other claim is confirmed or proved there; on another
/// swimmer a misprinted term can vanish, so these may or may not be refuted,
/// and every other claim must not be.
pub const PRINTED_MISPRINTS: [&str; 13] = [
    "low-a/equilibrium-interval-iota",
    "low-a/period-integral",
    "low-a/paper-error-bounds",
    "small-psi/rhs-expansion",
    "small-psi/zeroth-sol",
    "small-psi/first-order-eq",
    "small-psi/tau1",
    "small-psi/second-order-eq",
    "small-psi/circle-centre",
    "small-psi/circle-radius",
    "small-psi/second-order",
    "small-psi/field-magnetic-frame",
    "so3/expansion-matrix-form",
];

/// The verification report of the shipped swimmer `name` (quick or full),
/// computed once per test process for every test that asks for it: the
/// snapshot and pinning tests of `shipped_swimmers` and the errata test read
/// the same full report of the paper's helix. A report does not depend on
/// who asks first or on the number of threads.
pub fn shipped_report(name: &str, quick: bool) -> &'static magswim::report::VerifyReport {
    use std::collections::BTreeMap;
    use std::sync::{Mutex, OnceLock};
    type Cell = &'static OnceLock<magswim::report::VerifyReport>;
    static CELLS: Mutex<BTreeMap<(String, bool), Cell>> = Mutex::new(BTreeMap::new());
    let cell: Cell = *CELLS.lock().unwrap().entry((name.to_string(), quick)).or_insert_with(|| Box::leak(Box::new(OnceLock::new())));
    cell.get_or_init(|| magswim::report::verify(&magswim::swimmer::file::shipped(name).unwrap(), quick, &|_| {}).unwrap())
}
