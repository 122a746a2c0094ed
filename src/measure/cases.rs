//! Fixed-seed random cases of the algebraic claims: swimmers, frames, ψ
//! and τ drawn by a deterministic generator, so that every run and every
//! precision checks the same cases.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use crate::dynamics::Params;
use crate::error::ClaimError;
use crate::linalg::{Mat3, Vec3};
use crate::paper::high_a::{Frame, f_frame, frame_of};
use crate::real::Real;
use crate::sim::{Sim, SimReal};
use crate::swimmer::Derived;
use crate::swimmer::random::RandomSpec;

/// SplitMix64: a deterministic generator for the registry's fixed cases.
#[derive(Clone, Debug)]
pub struct SplitMix(pub u64);

impl SplitMix {
    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in \[lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
    }
    /// A random rotation vector with |vᵢ| < 1.8.
    pub fn rotation_vector(&mut self) -> [f64; 3] {
        [self.uniform(-1.8, 1.8), self.uniform(-1.8, 1.8), self.uniform(-1.8, 1.8)]
    }
    /// A random swimmer inside the ranges of [`RandomSpec`].
    pub fn swimmer_spec(&mut self) -> RandomSpec {
        RandomSpec {
            frame: self.rotation_vector(),
            alpha2: self.uniform(0.05, 0.5),
            ratio: self.uniform(0.0, 3.0),
            theta: self.uniform(0.0, PI),
            v: [self.uniform(-0.21, 0.21), self.uniform(-0.21, 0.21)],
            delta: self.uniform(0.05, 2.0),
        }
    }
}

/// Seed of the registry's fixed cases.
const CASE_SEED: u64 = 0x4849_4748_2D41; // "HIGH-A"

/// One algebraic test case: a swimmer at the working precision, ψ, a random
/// right-handed frame c and a random τ for the frame f of (fasbetas).
#[derive(Clone, Debug)]
pub struct Case<R> {
    /// Swimmer data.
    pub d: Derived<R>,
    /// Parameters (a = 1; the algebra does not depend on a).
    pub params: Params<R>,
    /// A random frame.
    pub c: Frame<R>,
    /// A random τ.
    pub tau: R,
}

impl<R: Real> Case<R> {
    /// A case from f64 data (exact binary values carried to `prec`).
    pub fn new(d: Derived<R>, psi: f64, rotation_vector: [f64; 3], tau: f64) -> Result<Self, ClaimError> {
        let prec = d.sigma1.prec();
        let params = Params::from_f64(1.0, psi, prec)?;
        let c = frame_of(&Mat3::exp_so3(&Vec3::from_f64(rotation_vector, prec)));
        Ok(Case { d, params, c, tau: R::from_f64(tau, prec) })
    }
    /// The frame f of (fasbetas) at this case's τ and ς.
    pub fn f(&self) -> Frame<R> {
        f_frame(&self.d, &self.tau, &self.params.varsigma())
    }
}

/// The fixed cases: `n_given` on the given swimmer (the first at `psi`) and
/// `n_random` on each of two fixed random swimmers, ψ alternating between
/// (0, π/2) and (π/2, π) so that both signs ς occur.
pub fn cases<R: SimReal>(sim: &Sim<R>, psi: f64, n_given: usize, n_random: usize) -> Result<Vec<Case<R>>, ClaimError> {
    let mut rng = SplitMix(CASE_SEED);
    let mut out = Vec::new();
    let mut k = 0usize;
    let next_psi = |rng: &mut SplitMix, k: usize| {
        if k.is_multiple_of(2) { rng.uniform(0.05, FRAC_PI_2 - 0.05) } else { rng.uniform(FRAC_PI_2 + 0.05, PI - 0.05) }
    };
    for i in 0..n_given {
        let ps = if i == 0 { psi } else { next_psi(&mut rng, k) };
        k += 1;
        out.push(Case::new(sim.d.clone(), ps, rng.rotation_vector(), rng.uniform(0.0, TAU))?);
    }
    for _ in 0..2 {
        let sw = rng.swimmer_spec().build()?;
        let d = sw.derived_at::<R>(sim.prec())?;
        for _ in 0..n_random {
            let ps = next_psi(&mut rng, k);
            k += 1;
            out.push(Case::new(d.clone(), ps, rng.rotation_vector(), rng.uniform(0.0, TAU))?);
        }
    }
    Ok(out)
}
