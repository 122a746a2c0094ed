//! The orbit near the stable family at small ε = sin ψ, sampled over one
//! fast period, shared by the claims of section 5.
//!
//! [`orbit`] starts (sysQ) on the first-order solution (smallpsi-u1),
//! discards the transient of [`super::transient::small_psi`] (at an MPFR
//! precision: the transient in f64, then the orbit by Newton's method,
//! `orbit_start`), and samples Q
//! at equispaced times over one fast period 2π/a, integrating to each sample
//! time ([`sample_exact`]). The grid is locked to the orbit's own phase
//! (φ ≈ 0 at the first sample, from the phase measured at the end of the
//! transient): the phase is a neutral direction, so integration errors shift
//! it without decay, and without the lock the engine's rung-to-rung
//! difference would measure the phase error instead of the error of the
//! quantity. From each sample: the lab frame E = Q R₃(−at); the phase
//! τ = atan2(ς e₁·β₂, e₁·β₁), which is τ⁽⁰⁾ + ετ⁽¹⁾ + O(ε²); τ⁽⁰⁾ as the
//! constant and linear part of a least-squares fit of τ by 1, t, cos kat,
//! sin kat (k = 1, 2, 3), the linear term absorbing the O(ε²) drift of the
//! phase; u⁽¹⁾ = (−ς e₃·β₂, ς e₃·β₁)/ε; and Qᵀm. Orbits are memoised per
//! process ([`cached_orbit`]) and shared by the claims.

use std::any::Any;
use std::collections::HashMap;
use std::f64::consts::TAU;
use std::sync::{Arc, Mutex, OnceLock};

use super::transient;
use crate::dynamics::{Model, lab_frame, moment_in_magnetic_frame};
use crate::error::ClaimError;
use crate::linalg::{Mat3, Vec3};
use crate::dynamics::Params;
use crate::paper::small_psi::{FirstOrder, V2, tau_tilde};
use crate::real::Real;
use crate::measure::drift::orthonormalised;
use crate::measure::return_map::{FoundOrbit, orbit_point, record_found};
use crate::sim::{Rung, Sim, SimReal};
use crate::swimmer::Derived;

/// A sampled orbit after its transient (module docs).
#[derive(Clone, Debug)]
pub struct Orbit<R> {
    /// a.
    pub a: R,
    /// ε = sin ψ.
    pub eps: R,
    /// ς.
    pub varsigma: R,
    /// Sample times.
    pub times: Vec<R>,
    /// Q at the samples.
    pub q: Vec<Mat3<R>>,
    /// Measured phase τ (unwrapped).
    pub tau: Vec<R>,
    /// τ⁽⁰⁾ at the samples (constant + linear part of the fit).
    pub tau0: Vec<R>,
    /// Fitted drift dτ⁽⁰⁾/dt.
    pub drift: f64,
    /// At an MPFR precision, the orbit Newton's method found at the end of
    /// the transient: recorded in the ladder of every point that takes this
    /// orbit from the cache ([`cached_orbit`]), so that its next rung starts
    /// from it whether it computed the orbit or not.
    pub found: Option<FoundOrbit>,
}

impl<R: Real> Orbit<R> {
    /// φ = a t + τ⁽⁰⁾ at sample k.
    pub fn phi(&self, k: usize) -> R {
        self.a.clone() * &self.times[k] + &self.tau0[k]
    }
    /// u⁽¹⁾ measured at sample k: (−ς e₃·β₂, ς e₃·β₁)/ε.
    pub fn u(&self, d: &Derived<R>, k: usize) -> V2<R> {
        let e3 = self.q[k].col(2);
        let f = self.varsigma.clone() / &self.eps;
        [-(e3.dot(&d.beta[2]) * &f), e3.dot(&d.beta[1]) * &f]
    }
    /// Qᵀm at sample k.
    pub fn m(&self, d: &Derived<R>, k: usize) -> Vec3<R> {
        moment_in_magnetic_frame(&self.q[k], &d.beta[0])
    }
}

/// The state on the first-order solution at t = 0, τ⁽⁰⁾ = 0:
/// E = exp(ε[u⁽¹⁾(0)×]) E⁽⁰⁾(0), Q(0) = E(0).
pub fn first_order_start<R: Real>(d: &Derived<R>, fo: &FirstOrder<R>, eps: &R) -> Mat3<R> {
    let varsigma = &fo.varsigma;
    let e0 = Mat3::from_cols(&d.beta[1], &d.beta[2].scale(varsigma), &d.beta[0].scale(varsigma));
    let u = fo.u(&eps.zero_like());
    let uv = d.beta[1].scale(&(eps.clone() * &u[0])).axpy(&(eps.clone() * &u[1]), &d.beta[2]);
    Mat3::exp_so3(&uv).mul_mat(&e0)
}

fn nearest<R: Real>(x: R, y: &R) -> R {
    let k = ((x.clone() - y).to_f64() / TAU).round();
    x - &(R::pi(y.prec()) * &y.like(2.0 * k))
}

/// Q at each of the increasing `times`, integrating to each in turn (the
/// steps land on the sample times: no dense-output interpolation, whose
/// error exceeds DOP853's tolerance when the steps are long, at small a).
pub fn sample_exact<R: SimReal>(sim: &Sim<R>, model: &Model<R>, q0: &Mat3<R>, t0: &R, times: &[R]) -> Result<Vec<Mat3<R>>, ClaimError> {
    let mut out = Vec::with_capacity(times.len());
    let (mut q, mut t) = (q0.clone(), t0.clone());
    for tk in times {
        if *tk > t {
            q = sim.run(model, &q, &t, tk, |_, _| {})?;
            t = tk.clone();
        }
        out.push(q.clone());
    }
    Ok(out)
}

/// The state at the end of the transient, at an MPFR precision: the
/// transient from the first-order start in f64 (Taylor, 10⁻¹⁵), then the
/// point of the periodic orbit near its end by Newton's method on the return
/// map at the working precision ([`orbit_point`]). Waiting out the transient
/// at 128 or 192 bits costs 10⁴–10⁵ field turns at a = 100 (minutes per
/// swimmer); Newton costs a few turns. The f64 transient leaves the state
/// 10⁻⁹ε³ from the orbit ([`transient::small_psi`]) plus its integration
/// error; Newton removes both from the transverse directions, and the phase
/// along the orbit, which the f64 error also shifts, is the neutral
/// direction the samples are locked to (module docs).
fn orbit_start<R: SimReal>(sim: &Sim<R>, model: &Model<R>, a: f64, psi: f64, t_tr: &R) -> Result<(Mat3<R>, FoundOrbit), ClaimError> {
    let s64 = Sim { d: sim.d64.clone(), d64: sim.d64.clone(), acc: Rung::TaylorF64.accuracy(), limits: sim.limits.clone() };
    let m64: Model<f64> = s64.model(a, psi)?;
    let p64 = &m64.params;
    let fo = FirstOrder::new(&s64.d, &p64.a, &p64.varsigma()).ok_or_else(|| ClaimError::Measurement {
        claim: "small-psi".into(),
        reason: "a²I + A² is singular".into(),
    })?;
    let q0 = first_order_start(&s64.d, &fo, &p64.sin_psi);
    let q64 = s64.run(&m64, &q0, &0.0, &t_tr.to_f64(), |_, _| {})?;
    let q_star = orthonormalised(&Mat3::from_f64(q64.0, sim.prec()));
    let o = orbit_point(sim, model, &q_star, "small-psi")?;
    Ok((o.q, o.found))
}

/// Integrates and samples the orbit at (a, ψ) (module docs).
pub fn orbit<R: SimReal>(sim: &Sim<R>, a: f64, psi: f64, n: usize) -> Result<Orbit<R>, ClaimError> {
    let model: Model<R> = sim.model(a, psi)?;
    let d = &sim.d;
    let pr: &Params<R> = &model.params;
    let (av, eps, varsigma) = (pr.a.clone(), pr.sin_psi.clone(), pr.varsigma());
    let fo = FirstOrder::new(d, &av, &varsigma).ok_or_else(|| ClaimError::Measurement {
        claim: "small-psi".into(),
        reason: "a²I + A² is singular".into(),
    })?;
    let t_tr = sim.num(transient::small_psi(d, eps.to_f64()));
    let (q_tr, found) = if sim.prec() > 53 {
        let (q, f) = orbit_start(sim, &model, a, psi, &t_tr)?;
        (q, Some(f))
    } else {
        (sim.run(&model, &first_order_start(d, &fo, &eps), &sim.num(0.0), &t_tr, |_, _| {})?, None)
    };
    let phase = |qk: &Mat3<R>, t: &R| {
        let e1 = lab_frame(qk, &av, t).col(0);
        (varsigma.clone() * &e1.dot(&d.beta[2])).atan2(&e1.dot(&d.beta[1]))
    };
    // lock the samples to the orbit's own phase (module docs): φ ≈ 0 at the
    // first sample, with τ⁽⁰⁾ ≈ τ − ετ⁽¹⁾ at the end of the transient
    let tau_tr = phase(&q_tr, &t_tr);
    let (t1, t2) = tau_tilde(d, &fo, true);
    let phi_tr = av.clone() * &t_tr + &tau_tr;
    let tau0_tr = tau_tr - &(eps.clone() * &(t1 * &phi_tr.cos() + &(t2 * &phi_tr.sin())));
    let two_pi = R::pi(sim.prec()) * &av.like(2.0);
    let phi0 = av.clone() * &t_tr + &tau0_tr;
    let turns = (phi0.to_f64() / TAU).ceil();
    let delay = (two_pi.clone() * &av.like(turns) - &phi0) / &av;
    let t_start = t_tr.clone() + &delay;
    let period = two_pi / &av;
    let times: Vec<R> = (0..n).map(|k| t_start.clone() + &(period.clone() * &av.like(k as f64 / n as f64))).collect();
    let q = sample_exact(sim, &model, &q_tr, &t_tr, &times)?;
    let mut tau: Vec<R> = Vec::with_capacity(n);
    for (k, qk) in q.iter().enumerate() {
        let t = phase(qk, &times[k]);
        let t = match tau.last() {
            Some(prev) => nearest(t, prev),
            None => t,
        };
        tau.push(t);
    }
    // τ ≈ c₀ + c₁ s + Σ_{k≤3} (α_k cos kas + β_k sin kas), s = t − t₀
    let s: Vec<f64> = times.iter().map(|t| (t.clone() - &times[0]).to_f64()).collect();
    let cols = 8;
    let x = nalgebra::DMatrix::from_fn(n, cols, |i, j| match j {
        0 => 1.0,
        1 => s[i],
        _ => {
            let k = ((j - 2) / 2 + 1) as f64;
            if j % 2 == 0 { (k * a * s[i]).cos() } else { (k * a * s[i]).sin() }
        }
    });
    let y = nalgebra::DVector::from_fn(n, |i, _| (tau[i].clone() - &tau[0]).to_f64());
    let c = x.svd(true, true).solve(&y, 1e-14).map_err(|e| ClaimError::Measurement {
        claim: "small-psi".into(),
        reason: format!("the fit of τ failed: {e}"),
    })?;
    let tau0: Vec<R> = (0..n).map(|i| tau[0].clone() + &sim.num(c[0] + c[1] * s[i])).collect();
    Ok(Orbit { a: av, eps, varsigma, times, q, tau, tau0, drift: c[1], found })
}

/// One memoised orbit: computed once; `None` when its computation failed
/// (the caller then recomputes it, uncached, to report the error).
type Cell = Arc<OnceLock<Option<Arc<dyn Any + Send + Sync>>>>;

type Cache = Mutex<HashMap<String, Cell>>;

fn cache() -> &'static Cache {
    static C: OnceLock<Cache> = OnceLock::new();
    C.get_or_init(|| Mutex::new(HashMap::new()))
}

/// [`orbit`], memoised per process: the numerical claims of the section
/// share their orbits (key: P, accuracy, a, ψ, samples). Claims running in
/// parallel that ask for the same orbit wait for the one computation.
pub fn cached_orbit<R: SimReal>(sim: &Sim<R>, a: f64, psi: f64, n: usize) -> Result<Arc<Orbit<R>>, ClaimError> {
    let key = format!("{:?}|{}|{a:?}|{psi:?}|{n}", sim.d.p.to_f64(), sim.acc.label());
    let cell: Option<Cell> = cache().lock().ok().map(|mut c| c.entry(key).or_default().clone());
    let Some(cell) = cell else {
        return Ok(Arc::new(orbit(sim, a, psi, n)?));
    };
    let v = cell.get_or_init(|| orbit(sim, a, psi, n).ok().map(|o| Arc::new(o) as Arc<dyn Any + Send + Sync>));
    match v.clone().map(|v| v.downcast::<Orbit<R>>()) {
        Some(Ok(o)) => {
            if let Some(f) = &o.found {
                record_found(f);
            }
            Ok(o)
        }
        _ => Ok(Arc::new(orbit(sim, a, psi, n)?)),
    }
}
