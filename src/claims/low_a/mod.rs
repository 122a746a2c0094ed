//! Claims of section 3: periodic orbits at small Mason number a.
//!
//! After an inner layer of O(1) time in which the field $B$ aligns with the
//! moment $\beta_0 = m$, the rotation axis $e_3$ moves on the cone
//!
//! $$e_3 = \cos\psi\\, \beta_0 + \sin\psi\\, (\cos\lambda\\, \beta_1 + \sin\lambda\\, \beta_2) \qquad \text{(deflambdalowa)}$$
//!
//! with
//!
//! $$\frac{d\lambda}{dT} = \cos\psi - \sin\psi\\, \tan\iota\\, \sin(\lambda - \zeta), \qquad T = a t \qquad \text{(dTlambda)}.$$
//!
//! Outside $\psi \in \[\pi/2 - \iota,\ \pi/2 + \iota\]$ this has no equilibrium and the
//! motion is periodic with period
//!
//! $$T_Q = \frac{2\pi\cos\iota}{a\sqrt{\cos(\iota+\psi)\cos(\iota-\psi)}} \qquad \text{(periodlowa)}.$$
//!
//! Section 3 states the regime boundary twice, differently: ψ = π/2 ± ι in
//! its summary and its analysis, and "stable equilibria for ψ ∈ \[ι, π − ι\]"
//! in its last sentence. Both are encoded (`low-a/regime-boundary` and
//! `low-a/equilibrium-interval-iota`) and the numbers decide.

use std::f64::consts::{FRAC_PI_2, LN_2, PI};

use super::regime::{OutOfRegime, small_a};
use super::regime::{Regime, Side};
use super::table::{Design, Param, Row};
use super::{AsymptoticParam, Claim, ClaimInfo, ClaimKind, Comparison, ErrorNorm, FormulaUse, Measure, Point};
use super::power::UseRole;
use crate::classify::classify;
use crate::dynamics::{Model, q_from_e3_b};
use crate::fixed_points::{eigenvalues, linearisation, newton};
use crate::error::ClaimError;
use crate::linalg::Mat3;
use crate::memo::Key;
use crate::measure::period::measured_period;
use crate::measure::transient;
use crate::paper::low_a::*;
use crate::paper::numerics::PAPER_BOUNDS;
use crate::real::Real;
use crate::sim::{Accuracy, Rung, Rungs, Sim, SimReal};
use crate::swimmer::{Derived, Swimmer};
use crate::tolerances::{BOUNDARY_NEAR, BOUNDARY_NEAR_A_PER_SIGMA, BOUNDARY_SHIFT_FACTOR, INFINITE_PERIOD_A_PER_DELTA, MIN_IOTA_INFINITE_PERIOD};

mod inner;
pub use inner::*;
mod regime_boundary;
pub use regime_boundary::*;
mod period;
pub use period::*;

/// All claims of section 3.
pub fn claims() -> Vec<Box<dyn Claim>> {
    vec![
        low_a_row(&INNER_INFO, InnerAlignment),
        low_a_row(&PB1_INFO, Pb1),
        low_a_row(&LAMBDA_INFO, LambdaOde),
        RegimeBoundary { closing_sentence: false, iota_shift: 0.0 }.row(),
        RegimeBoundary { closing_sentence: true, iota_shift: 0.0 }.row(),
        Equilibrium { arccos_factor: 1.0 }.row(),
        low_a_row(&PERIOD_INFO, Period),
        PeriodIntegral { corrected: false }.row(),
        PeriodIntegral { corrected: true }.row(),
        InfinitePeriod.row(),
        PaperErrorBounds.row(),
    ]
}

// ------------------------------------------------------- shared pieces

/// A claim of the periodic side at small a: measured over [`study_grid`] at
/// the two ψ of [`study_psis`], on the rungs up to 128 bits.
fn low_a_row<M: Measure + 'static>(info: &'static ClaimInfo, measure: M) -> Box<dyn Claim> {
    let design = Design::study(|sw, quick| study_grid(sw, quick, &study_psis(sw)));
    Row::new(info, Regime::SmallA(Side::Periodic), Param::A, design, Rungs::new(Rung::Dop853Coarse, Rung::Mpfr128), measure).boxed()
}

/// The ψ of the studies on the periodic side: the middle of (0, π/2 − ι)
/// and its mirror image in π − ψ (cos ψ of both signs: every term odd in
/// cos ψ is exercised).
fn study_psis(sw: &Swimmer) -> [f64; 2] {
    let psi = (FRAC_PI_2 - sw.d.iota) / 2.0;
    [psi, PI - psi]
}

/// Points of the studies in a: 0.2·σ₂ halved down to [`LOW_A_SMALLEST`]
/// (the full study) at each ψ of `psis`; the quick study stops one halving
/// earlier. A wrong term or constant shows where the O(a) error has fallen
/// below it, so the smallest a sets the study's power. Below
/// [`crate::tolerances::STIFF_A_MAX`] the f64 rungs are Radau IIA, whose
/// cost per period does not grow as a falls
/// ([`crate::sim::Sim::stepper`]); a point there whose error the f64 rungs
/// do not resolve stays unresolved and the study decides on the others.
fn study_grid(sw: &Swimmer, quick: bool, psis: &[f64]) -> Vec<Point> {
    let top = 0.2 * sw.d.sigma2;
    let full = ((top / LOW_A_SMALLEST).log2().floor().max(0.0) as usize + 1).max(LOW_A_MIN_POINTS);
    let n = if quick { full - 1 } else { full };
    psis.iter().flat_map(|&psi| (0..n).map(move |k| Point::new(top / 2f64.powi(k as i32), psi))).collect()
}

/// The smallest Mason number of the full studies in a.
const LOW_A_SMALLEST: f64 = 1e-6;
/// Fewest points per ψ of a full study in a (for a swimmer with σ₂ so small
/// that 0.2 σ₂ is near [`LOW_A_SMALLEST`]).
const LOW_A_MIN_POINTS: usize = 8;

/// Q at the times `t_tr + k·span/(n−1)`, k = 0 … n−1, from Q(0) = I.
///
/// In f64 the samples are kept in [`SAMPLED`]: `low-a/pb1` and
/// `low-a/lambda-ode` read the same samples at the same points and rungs,
/// and each is integrated once per process.
fn samples<R: SimReal>(sim: &Sim<R>, model: &Model<R>, t_tr: f64, span: f64, n: usize) -> Result<Vec<(R, Mat3<R>)>, ClaimError> {
    let in_f64 = matches!(sim.acc, Accuracy::Dop853 { .. } | Accuracy::TaylorF64 { .. });
    // the run's inputs, bit for bit: P, a, ψ, the transient, the span, the
    // rung, the step limit and the count
    let key = Key::of(sim.d64.p.0.iter().flatten().copied())
        .and([model.params.a.to_f64(), model.params.psi.to_f64(), t_tr, span])
        .and_int(sim.acc.key_bits())
        .and_int([sim.limits.max_steps as u64, n as u64]);
    if in_f64 && let Some(kept) = SAMPLED.get(&key) {
        // f64 to f64: the very values computed
        return Ok(kept.into_iter().map(|(t, q)| (sim.num(t), Mat3::from_f64(q, sim.prec()))).collect());
    }
    let times: Vec<R> = (0..n).map(|k| sim.num(t_tr) + &sim.num(span * k as f64 / (n - 1).max(1) as f64)).collect();
    let qs = sim.sample(model, &Mat3::identity(sim.prec()), &sim.num(0.0), &times)?;
    #[cfg(test)]
    tests::SAMPLED_FRESH.with(|c| c.set(c.get() + 1));
    let out: Vec<(R, Mat3<R>)> = times.into_iter().zip(qs).collect();
    if in_f64 {
        SAMPLED.put(key, out.iter().map(|(t, q)| (t.to_f64(), q.to_f64())).collect());
    }
    Ok(out)
}

/// The newest 128 f64 runs of [`samples`] made in this process (a quick
/// study of `low-a/pb1` has about 75: 30 points on two or three rungs).
static SAMPLED: crate::memo::Kept<Key, Vec<(f64, [[f64; 3]; 3])>> = crate::memo::Kept::new(128);

#[cfg(test)]
mod tests {
    use super::*;

    thread_local! {
        /// Runs of [`samples`] integrated afresh on this thread.
        pub(super) static SAMPLED_FRESH: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
    }

    /// `low-a/pb1` and `low-a/lambda-ode` integrate their shared samples
    /// once per point and rung, and take exactly the values a fresh run
    /// gives; another rung (a key without the rung fails this test), another
    /// swimmer at the same point, another a, and an MPFR rung integrate
    /// afresh. (The transient and the span in the key depend on the swimmer
    /// and on a as well, so a key without P or a alone would still tell these
    /// apart; the key keeps the inputs themselves.)
    #[test]
    fn the_claims_on_the_cone_integrate_their_samples_once() {
        use crate::claims::Measure;
        let helix = Swimmer::paper_helix();
        let other = crate::swimmer::file::shipped("triaxial-ellipsoid").unwrap();
        let pt = Point::new(3.1e-3, 0.43);
        let acc = Rung::Dop853Coarse.accuracy();
        let sim = Sim::f64(&helix, acc);
        let fresh = || SAMPLED_FRESH.with(|c| c.get());
        let start = fresh();
        let pb1 = Pb1.measure(&sim, &pt).unwrap();
        assert_eq!(fresh(), start + 1);
        let lam = LambdaOde.measure(&sim, &pt).unwrap();
        assert_eq!(fresh(), start + 1, "the samples were integrated again");
        // the kept samples are the computed ones, bit for bit
        let model = sim.model(pt.a, pt.psi).unwrap();
        let (t_tr, span) = (transient::inner_layer_sampled(&sim.d), period_formula(&sim.d, &model.params).to_f64());
        let kept = samples(&sim, &model, t_tr, span, 9).unwrap();
        let times: Vec<f64> = (0..9).map(|k| t_tr + span * k as f64 / 8.0).collect();
        let direct = sim.sample(&model, &Mat3::identity(53), &0.0, &times).unwrap();
        for ((t, q), (u, r)) in kept.iter().zip(times.iter().zip(&direct)) {
            assert_eq!(t.to_bits(), u.to_bits());
            assert!(q.0.iter().flatten().zip(r.0.iter().flatten()).all(|(x, y)| x.to_bits() == y.to_bits()));
        }
        assert_eq!(fresh(), start + 1);
        assert_eq!(Pb1.measure(&sim, &pt).unwrap().measured, pb1.measured);
        assert_eq!(LambdaOde.measure(&sim, &pt).unwrap().measured, lam.measured);
        Pb1.measure(&Sim::f64(&other, acc), &pt).unwrap();
        assert_eq!(fresh(), start + 2, "another swimmer's P took the helix's samples");
        Pb1.measure(&Sim::f64(&helix, Rung::Dop853Fine.accuracy()), &pt).unwrap();
        assert_eq!(fresh(), start + 3, "another rung took the first rung's samples");
        Pb1.measure(&sim, &Point::new(1.6e-3, 0.43)).unwrap();
        assert_eq!(fresh(), start + 4, "another a took the first point's samples");
        let s128 = Sim::<crate::real::Mpfr>::new(&helix, crate::sim::Accuracy::Mpfr { bits: 128 }).unwrap();
        Pb1.measure(&s128, &Point::new(0.05, 0.43)).unwrap();
        Pb1.measure(&s128, &Point::new(0.05, 0.43)).unwrap();
        assert_eq!(fresh(), start + 6, "MPFR samples are not kept");
    }

    #[test]
    fn lambda_solution_solves_the_scalar_ode() {
        let (c, k, zeta) = (0.9f64, 0.4f64, 0.7f64);
        let l0 = 2.5;
        let h = 1e-5;
        for dt in [0.0, 0.3, 2.0, 7.5, 20.0] {
            let l = lambda_solution(&c, &k, &zeta, &l0, &dt);
            let lp = lambda_solution(&c, &k, &zeta, &l0, &(dt + h));
            let lm = lambda_solution(&c, &k, &zeta, &l0, &(dt - h));
            let deriv = (lp - lm) / (2.0 * h);
            assert!((deriv - (c - k * (l - zeta).sin())).abs() < 1e-7, "dt {dt}");
        }
        assert!((lambda_solution(&c, &k, &zeta, &l0, &0.0) - l0).abs() < 1e-14);
        // decreasing for c < 0
        let l = lambda_solution(&-0.9, &0.4, &zeta, &l0, &10.0);
        assert!(l < l0 - 5.0);
    }

    #[test]
    fn period_integral_matches_the_period_at_low_psi() {
        let sw = Swimmer::paper_helix();
        let p = crate::dynamics::Params::new(1.0, 0.2).unwrap();
        let i = period_integral(&sw.d, &p);
        let f = period_formula(&sw.d, &p);
        assert!((i - f).abs() < 1e-12 * f);
    }
}
