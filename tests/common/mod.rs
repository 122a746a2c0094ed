//! Shared proptest strategies (free functions built with `prop_compose!`, as
//! nalgebra's `tests/proptest/mod.rs`): they construct valid values rather
//! than filter, so shrinking ends on small readable counterexamples.
#![allow(dead_code)]

use magswim::linalg::{Mat3, Vec3};
use magswim::swimmer::Swimmer;
use magswim::swimmer::random::RandomSpec;
use proptest::prelude::*;

prop_compose! {
    /// A rotation vector with |v| < π (every rotation but the half turns).
    pub fn rotation_vector()(x in -1.8f64..1.8, y in -1.8f64..1.8, z in -1.8f64..1.8) -> [f64; 3] {
        [x, y, z]
    }
}

prop_compose! {
    /// A random right-handed orthonormal frame, as the columns of a rotation.
    pub fn frame()(v in rotation_vector()) -> Mat3<f64> {
        Mat3::exp_so3(&Vec3(v))
    }
}

prop_compose! {
    /// A random unit vector.
    pub fn unit_vector()(z in -1.0f64..1.0, phi in 0.0f64..std::f64::consts::TAU) -> Vec3<f64> {
        let r = (1.0 - z * z).sqrt();
        Vec3([r * phi.cos(), r * phi.sin(), z])
    }
}

prop_compose! {
    /// The parameters of a random swimmer, inside the ranges of
    /// [`RandomSpec`] (σ₂ ≥ 0.05, σ₁/σ₂ > 1.149, M₂₂ well conditioned).
    pub fn swimmer_spec()(
        frame in rotation_vector(),
        alpha2 in 0.05f64..0.5,
        ratio in 0.0f64..3.0,
        theta in 0.0f64..std::f64::consts::PI,
        v0 in -0.21f64..0.21,
        v1 in -0.21f64..0.21,
        delta in 0.05f64..2.0,
    ) -> RandomSpec {
        RandomSpec { frame, alpha2, ratio, theta, v: [v0, v1], delta }
    }
}

prop_compose! {
    /// A random valid swimmer (built from [`swimmer_spec`]; construction
    /// cannot fail inside those ranges, and a failure would be a finding).
    pub fn swimmer()(spec in swimmer_spec()) -> Swimmer {
        spec.build().expect("RandomSpec ranges guarantee a valid swimmer")
    }
}
