//! `quickcheck::Arbitrary` for random swimmers and for (swimmer, a, ψ) in
//! each regime, so that a property is a few lines:
//!
//! ```
//! use magswim::swimmer::random::quick::{LowA, RandomSwimmer};
//! use quickcheck::{QuickCheck, TestResult};
//!
//! // σ₂ ≤ σ₁ for every random swimmer
//! fn ordered(s: RandomSwimmer) -> bool {
//!     s.d.sigma2 <= s.d.sigma1
//! }
//! QuickCheck::new().tests(50).quickcheck(ordered as fn(RandomSwimmer) -> bool);
//!
//! // the low-a point is on the periodic side of its swimmer
//! fn periodic_side(c: LowA) -> TestResult {
//!     let iota = c.swimmer.d.iota;
//!     TestResult::from_bool((c.psi - std::f64::consts::FRAC_PI_2).abs() > iota)
//! }
//! QuickCheck::new().tests(50).quickcheck(periodic_side as fn(LowA) -> TestResult);
//! ```
//!
//! The orphan rule puts these impls in the crate (quickcheck's trait, our
//! types); the crate's `quickcheck` feature, on by default, brings them.
//!
//! Swimmers come from [`InvariantSpec`] (σ₂ ≥ 0.05, σ₁/σ₂ ≥ 1.2,
//! ι ≤ 1.2, κ(M₂₂) < 8.5·10³, exactly). Shrinking moves every parameter
//! towards a simple value (identity frame, σ₂ = 0.1, σ₁ = 2.2σ₂, ι = 0.5,
//! ζ = 0, δ = 1; a and ψ to the middle of their regime) and proposes values
//! rounded to one and two decimals, so a counterexample shrinks to a short,
//! readable spec.
//!
//! # Regimes (the margins the claims use, [`crate::tolerances`])
//! * [`LowA`]: a = f·σ₂ with f ∈ \[0.02, 0.2\] (the claims take a ≤ 0.3σ₂);
//!   ψ on the periodic side, at least 0.1 (`BOUNDARY_MARGIN`) outside
//!   \[π/2 − ι, π/2 + ι\] and 0.05 from 0 and π.
//! * [`HighA`]: a = k·σ₁ with k ∈ \[5, 50\] (the claims take 1/a ≤ 0.3/σ₁);
//!   ψ ∈ \[0.2, π/2 − 0.2\] ∪ \[π/2 + 0.2, π − 0.2\] (cos ψ bounded away from 0,
//!   where ς changes sign).
//! * [`SmallPsi`]: sin ψ ∈ \[0.01, 0.2\] on either side of π/2 (the claims
//!   take sin ψ ≤ 0.3); a log-uniform in \[0.01, 10\].

use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::fmt;
use std::ops::Deref;

use quickcheck::{Arbitrary, Gen};

use super::{InvariantSpec, MAX_IOTA, RandomSpec};
use crate::swimmer::Swimmer;
use crate::tolerances::BOUNDARY_MARGIN;

/// Uniform in \[0, 1\] from quickcheck's generator.
fn unit(g: &mut Gen) -> f64 {
    f64::from(u32::arbitrary(g)) / f64::from(u32::MAX)
}

fn in_range(g: &mut Gen, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * unit(g)
}

fn round_to(x: f64, decimals: i32) -> f64 {
    let s = 10f64.powi(decimals);
    (x * s).round() / s
}

/// x has at most two decimals.
fn is_round(x: f64) -> bool {
    round_to(x, 2).total_cmp(&x).is_eq()
}

/// Candidates for shrinking `x` towards `home` inside \[lo, hi\]: home, x
/// rounded to one and two decimals, and the midpoint.
fn toward(x: f64, home: f64, lo: f64, hi: f64) -> Vec<f64> {
    let mut c = vec![home, round_to(x, 1), round_to(x, 2)];
    if (x - home).abs() > 1e-3 {
        c.push(0.5 * (x + home));
    }
    let mut out: Vec<f64> = Vec::new();
    for v in c {
        let v = v.clamp(lo, hi);
        // strictly simpler: closer to home, or rounder at the same distance
        let simpler = (v - home).abs() < (x - home).abs() - 1e-15 || (is_round(v) && !is_round(x));
        if simpler && (v - x).abs() > 1e-15 && !out.iter().any(|o| (o - v).abs() < 1e-15) {
            out.push(v);
        }
    }
    out
}

/// A shrinkable field: getter, setter, home value, range.
type Field<T> = (fn(&T) -> f64, fn(&mut T, f64), f64, f64, f64);

/// Shrinks a struct field by field: for each field, every candidate with
/// the others unchanged.
fn shrink_fields<T: Clone + 'static>(x: &T, fields: &[Field<T>]) -> Box<dyn Iterator<Item = T>> {
    let mut out = Vec::new();
    for (get, set, home, lo, hi) in fields {
        for v in toward(get(x), *home, *lo, *hi) {
            let mut y = x.clone();
            set(&mut y, v);
            out.push(y);
        }
    }
    Box::new(out.into_iter())
}

impl Arbitrary for InvariantSpec {
    fn arbitrary(g: &mut Gen) -> Self {
        InvariantSpec {
            frame: [in_range(g, -1.8, 1.8), in_range(g, -1.8, 1.8), in_range(g, -1.8, 1.8)],
            sigma2: in_range(g, 0.05, 0.5),
            ratio: in_range(g, 0.0, 3.0),
            iota: in_range(g, 0.0, MAX_IOTA),
            zeta: in_range(g, 0.0, TAU),
            delta: in_range(g, 0.05, 2.0),
        }
    }
    fn shrink(&self) -> Box<dyn Iterator<Item = Self>> {
        shrink_fields(
            self,
            &[
                (|s| s.frame[0], |s, v| s.frame[0] = v, 0.0, -1.8, 1.8),
                (|s| s.frame[1], |s, v| s.frame[1] = v, 0.0, -1.8, 1.8),
                (|s| s.frame[2], |s, v| s.frame[2] = v, 0.0, -1.8, 1.8),
                (|s| s.sigma2, |s, v| s.sigma2 = v, 0.1, 0.05, 0.5),
                (|s| s.ratio, |s, v| s.ratio = v, 1.0, 0.0, 3.0),
                (|s| s.iota, |s, v| s.iota = v, 0.5, 0.0, MAX_IOTA),
                (|s| s.zeta, |s, v| s.zeta = v, 0.0, 0.0, TAU),
                (|s| s.delta, |s, v| s.delta = v, 1.0, 0.05, 2.0),
            ],
        )
    }
}

impl Arbitrary for RandomSpec {
    fn arbitrary(g: &mut Gen) -> Self {
        RandomSpec {
            frame: [in_range(g, -1.8, 1.8), in_range(g, -1.8, 1.8), in_range(g, -1.8, 1.8)],
            alpha2: in_range(g, 0.05, 0.5),
            ratio: in_range(g, 0.0, 3.0),
            theta: in_range(g, 0.0, PI),
            v: [in_range(g, -0.21, 0.21), in_range(g, -0.21, 0.21)],
            delta: in_range(g, 0.05, 2.0),
        }
    }
    fn shrink(&self) -> Box<dyn Iterator<Item = Self>> {
        shrink_fields(
            self,
            &[
                (|s| s.frame[0], |s, v| s.frame[0] = v, 0.0, -1.8, 1.8),
                (|s| s.frame[1], |s, v| s.frame[1] = v, 0.0, -1.8, 1.8),
                (|s| s.frame[2], |s, v| s.frame[2] = v, 0.0, -1.8, 1.8),
                (|s| s.alpha2, |s, v| s.alpha2 = v, 0.1, 0.05, 0.5),
                (|s| s.ratio, |s, v| s.ratio = v, 1.0, 0.0, 3.0),
                (|s| s.theta, |s, v| s.theta = v, 0.0, 0.0, PI),
                (|s| s.v[0], |s, v| s.v[0] = v, 0.0, -0.21, 0.21),
                (|s| s.v[1], |s, v| s.v[1] = v, 0.0, -0.21, 0.21),
                (|s| s.delta, |s, v| s.delta = v, 1.0, 0.05, 2.0),
            ],
        )
    }
}

/// A random valid swimmer with the spec it was built from (which is what
/// shrinks and what a failure prints).
#[derive(Clone)]
pub struct RandomSwimmer {
    /// The parameters.
    pub spec: InvariantSpec,
    /// The swimmer.
    pub swimmer: Swimmer,
}

impl RandomSwimmer {
    /// Builds the swimmer of `spec`. The ranges of [`InvariantSpec`]
    /// guarantee validity; a failure is a finding, reported with the spec.
    pub fn from_spec(spec: InvariantSpec) -> Self {
        let swimmer = spec.build().unwrap_or_else(|e| panic!("InvariantSpec {spec:?} built no valid swimmer: {e}"));
        RandomSwimmer { spec, swimmer }
    }
}

impl Deref for RandomSwimmer {
    type Target = Swimmer;
    fn deref(&self) -> &Swimmer {
        &self.swimmer
    }
}

impl fmt::Debug for RandomSwimmer {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let d = &self.swimmer.d;
        write!(
            f,
            "{:?} (σ₁ = {:.6}, σ₂ = {:.6}, ι = {:.6}, ζ = {:.6})",
            self.spec, d.sigma1, d.sigma2, d.iota, d.zeta
        )
    }
}

impl Arbitrary for RandomSwimmer {
    fn arbitrary(g: &mut Gen) -> Self {
        RandomSwimmer::from_spec(InvariantSpec::arbitrary(g))
    }
    fn shrink(&self) -> Box<dyn Iterator<Item = Self>> {
        Box::new(self.spec.shrink().map(RandomSwimmer::from_spec))
    }
}

macro_rules! regime_case {
    ($(#[$doc:meta])* $name:ident, $place:expr) => {
        $(#[$doc])*
        #[derive(Clone)]
        pub struct $name {
            /// The swimmer.
            pub swimmer: RandomSwimmer,
            /// Mason number a.
            pub a: f64,
            /// Cone angle ψ.
            pub psi: f64,
            /// The generating fractions (what shrinks): u ∈ \[0, 1\]².
            pub u: [f64; 2],
            /// Which side of π/2 ψ lies on.
            pub upper: bool,
        }

        impl $name {
            /// From the swimmer and the generating fractions.
            pub fn new(swimmer: RandomSwimmer, u: [f64; 2], upper: bool) -> Self {
                let place: fn(&Swimmer, [f64; 2], bool) -> (f64, f64) = $place;
                let (a, psi) = place(&swimmer, u, upper);
                $name { swimmer, a, psi, u, upper }
            }
        }

        impl fmt::Debug for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(f, "{} {{ a: {}, psi: {}, swimmer: {:?} }}", stringify!($name), self.a, self.psi, self.swimmer)
            }
        }

        impl Arbitrary for $name {
            fn arbitrary(g: &mut Gen) -> Self {
                let s = RandomSwimmer::arbitrary(g);
                let u = [unit(g), unit(g)];
                $name::new(s, u, bool::arbitrary(g))
            }
            fn shrink(&self) -> Box<dyn Iterator<Item = Self>> {
                let mut out: Vec<Self> = Vec::new();
                for s in self.swimmer.shrink() {
                    out.push($name::new(s, self.u, self.upper));
                }
                for k in 0..2 {
                    for v in toward(self.u[k], 0.5, 0.0, 1.0) {
                        let mut u = self.u;
                        u[k] = v;
                        out.push($name::new(self.swimmer.clone(), u, self.upper));
                    }
                }
                if self.upper {
                    out.push($name::new(self.swimmer.clone(), self.u, false));
                }
                Box::new(out.into_iter())
            }
        }
    };
}

regime_case!(
    /// (swimmer, a, ψ) in the small-a regime on the periodic side (module docs).
    LowA,
    |sw, u, upper| {
        let a = (0.02 + 0.18 * u[0]) * sw.d.sigma2;
        let lo = 0.05;
        let hi = FRAC_PI_2 - sw.d.iota - BOUNDARY_MARGIN;
        let x = lo + (hi - lo) * u[1];
        (a, if upper { PI - x } else { x })
    }
);

regime_case!(
    /// (swimmer, a, ψ) in the large-a regime (module docs).
    HighA,
    |sw, u, upper| {
        let a = (5.0 + 45.0 * u[0]) * sw.d.sigma1;
        let x = 0.2 + (FRAC_PI_2 - 0.4) * u[1];
        (a, if upper { PI - x } else { x })
    }
);

regime_case!(
    /// (swimmer, a, ψ) in the small-sin ψ regime (module docs).
    SmallPsi,
    |_sw, u, upper| {
        let a = 10f64.powf(-2.0 + 3.0 * u[0]);
        let x = (0.01 + 0.19 * u[1]).asin();
        (a, if upper { PI - x } else { x })
    }
);

#[cfg(test)]
mod tests {
    use super::*;
    use quickcheck::QuickCheck;

    #[test]
    fn regime_cases_are_in_their_regimes() {
        fn low(c: LowA) -> bool {
            c.a <= 0.3 * c.swimmer.d.sigma2 && (c.psi - FRAC_PI_2).abs() >= c.swimmer.d.iota + BOUNDARY_MARGIN - 1e-12 && c.psi > 0.0 && c.psi < PI
        }
        fn high(c: HighA) -> bool {
            1.0 / c.a <= 0.3 / c.swimmer.d.sigma1 && c.psi.cos().abs() >= 0.2f64.sin() - 1e-12
        }
        fn small(c: SmallPsi) -> bool {
            c.psi.sin() <= 0.2 + 1e-12 && c.psi.sin() >= 0.01 - 1e-12 && c.a > 0.0
        }
        QuickCheck::new().tests(100).quickcheck(low as fn(LowA) -> bool);
        QuickCheck::new().tests(100).quickcheck(high as fn(HighA) -> bool);
        QuickCheck::new().tests(100).quickcheck(small as fn(SmallPsi) -> bool);
    }

    #[test]
    fn shrinking_ends_on_a_short_spec() {
        // a property failing for every swimmer with ι > 0.3 shrinks to a
        // spec whose fields are all home values except ι, rounded
        let start = RandomSwimmer::from_spec(InvariantSpec {
            frame: [1.234567, -0.765432, 0.33333],
            sigma2: 0.3456,
            ratio: 2.6543,
            iota: 1.14159,
            zeta: 5.4321,
            delta: 0.123456,
        });
        let fails = |s: &RandomSwimmer| s.d.iota > 0.3;
        let mut cur = start;
        while let Some(next) = cur.shrink().find(|c| fails(c)) {
            cur = next;
        }
        let s = cur.spec;
        assert!(s.frame.iter().all(|x| x.abs() < 1e-15), "{s:?}");
        assert!((s.sigma2 - 0.1).abs() < 1e-12 && (s.ratio - 1.0).abs() < 1e-12 && (s.delta - 1.0).abs() < 1e-12);
        assert!(s.zeta.abs() < 1e-15);
        assert!(s.iota > 0.3 && s.iota <= 0.5 && is_round(s.iota), "{s:?}");
    }
}
