//! The slow drift of the phase τ at large a (tau eq): τ measured in the lab
//! ([`tau_lab`]), sampled once per field period on a Poincaré section, and
//! its rate fitted over a window ([`drift_fit`]) or along a closed orbit of
//! the stroboscopic map ([`orbit_drift`]).

use std::f64::consts::TAU;

use super::transient;
use crate::dynamics::{Model, Params, lab_frame};
use crate::measure::averaging::mean;
use crate::paper::high_a::f_frame;
use crate::error::ClaimError;
use crate::fit::line;
use super::return_map::{orbit_point, section_through};
use super::section::{QSection, rising_crossings};
use crate::linalg::{Mat3, Vec3};
use crate::period::rotation_distance;
use crate::real::Real;
use crate::sim::{Sim, SimReal};
use crate::swimmer::Derived;
use crate::tolerances::{DRIFT_WINDOW, PERIOD_CLOSURE_ANGLE};

/// τ as the rotation of the body about the lab axis e₃ seen from the lab:
/// τ = −ς atan2(e₂·β₁, e₁·β₁), the azimuth of the body vector β₁ in the lab
/// (e₁, e₂) plane up to the sign ς. On (fasbetas) e₁·β₁ = cos τ and
/// e₂·β₁ = −ς sin τ, so this is the paper's τ up to O(1/a); unlike
/// atan2(e₁·β₂, e₁·β₁) it advances by exactly α when the body turns by α
/// about e₃ (E ↦ E R₃(−α)), whatever the tilt of e₃.
pub fn tau_lab<R: Real>(d: &Derived<R>, e: &Mat3<R>, varsigma: &R) -> R {
    let (x, y) = (e.col(0).dot(&d.beta[1]), e.col(1).dot(&d.beta[1]));
    -(varsigma.clone() * &y.atan2(&x))
}

/// What a drift-rate measurement found.
#[derive(Clone, Debug, PartialEq)]
pub struct DriftFit {
    /// Fitted slope dτ/dt.
    pub slope: f64,
    /// Its standard error.
    pub slope_stderr: f64,
    /// RMS residual of the line (rad).
    pub residual: f64,
    /// Samples (section crossings) fitted.
    pub samples: usize,
    /// Start of the fit window (end of the transient).
    pub t_start: f64,
    /// Length of the window.
    pub window: f64,
}

/// How the fast oscillation is removed from the τ samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sampling {
    /// At the crossings of a Poincaré section of (sysQ): once per period of
    /// the motion relative to the field, at the same point of that period.
    Section,
    /// Stroboscopically at t₀ + k·2π/a (the field's period).
    Stroboscopic,
    /// Averages of e₁, e₂ over each field period ([`PERIOD_SAMPLES`] nodes).
    PeriodAverage,
}

/// Fits τ(t) by a line over `window` after the transient, from the family
/// frame at τ = 0 (see [`DriftRate`](crate::claims::high_a::DriftRate) for why the section sampling is used).
pub fn drift_fit<R: SimReal>(sim: &Sim<R>, model: &Model<R>, window: f64, sampling: Sampling) -> Result<DriftFit, ClaimError> {
    let d = &sim.d;
    let p = &model.params;
    let vs = p.varsigma();
    let psi = p.psi.to_f64();
    let q0 = q_on_family(d, p);
    let t_tr = transient::high_a(d, psi, &Vec3(q0.col(2).to_f64()));
    let a = p.a.to_f64();
    let (mut ts, mut taus) = (Vec::new(), Vec::new());
    match sampling {
        Sampling::Section => {
            let q_ref = sim.run(model, &q0, &sim.num(0.0), &sim.num(t_tr), |_, _| {})?;
            let form = crate::dynamics::QColumns(model.clone());
            let normal = model.q_dot(&q_ref);
            let sec = QSection::new(form, q_ref.clone(), normal);
            let closure = sim.num(PERIOD_CLOSURE_ANGLE);
            let t0 = sim.num(t_tr);
            let t1 = sim.num(t_tr + window);
            sim.run(model, &q_ref, &t0, &t1, |st, form| {
                use crate::dynamics::Form;
                for (t, y) in rising_crossings(st, &sec) {
                    let q = form.rotation(&t, &y);
                    if rotation_distance(&q, &q_ref) < closure {
                        let e = lab_frame(&q, &p.a, &t);
                        ts.push(t.to_f64() - t_tr);
                        taus.push(tau_lab(d, &e, &vs).to_f64());
                    }
                }
            })?;
        }
        Sampling::Stroboscopic | Sampling::PeriodAverage => {
            let per = TAU / a;
            let k_max = (window / per).floor() as usize;
            let n = if sampling == Sampling::Stroboscopic { 1 } else { PERIOD_SAMPLES };
            let times: Vec<R> = (0..k_max * n)
                .map(|j| sim.num(t_tr) + &(R::pi(sim.prec()) * &p.a.like(2.0) * &p.a.like(j as f64 / n as f64) / &p.a))
                .collect();
            let qs = sim.sample(model, &q0, &sim.num(0.0), &times)?;
            for k in 0..k_max {
                let es: Vec<Mat3<R>> = (0..n).map(|j| lab_frame(&qs[k * n + j], &p.a, &times[k * n + j])).collect();
                let e1 = mean(&es.iter().map(|e| e.col(0)).collect::<Vec<_>>());
                let e2 = mean(&es.iter().map(|e| e.col(1)).collect::<Vec<_>>());
                let e = Mat3::from_cols(&e1, &e2, &e1.cross(&e2));
                ts.push(times[k * n].to_f64() - t_tr + per * (n as f64 - 1.0) / (2.0 * n as f64));
                taus.push(tau_lab(d, &e, &vs).to_f64());
            }
        }
    }
    // unwrap
    for k in 1..taus.len() {
        let dlt = taus[k] - taus[k - 1];
        taus[k] -= TAU * (dlt / TAU).round();
    }
    let fit = line(&ts, &taus).ok_or_else(|| ClaimError::Measurement {
        claim: "high-a/drift-rate".into(),
        reason: format!("only {} samples of τ in the window of length {window:.1}", ts.len()),
    })?;
    Ok(DriftFit {
        slope: fit.slope,
        slope_stderr: fit.slope_stderr,
        residual: fit.residual,
        samples: ts.len(),
        t_start: t_tr,
        window,
    })
}

/// The periodic orbit of (sysQ) after the transient, found by Newton's
/// method near `q_star` ([`orbit_point`]), and the line fitted to τ at
/// `periods` further crossings of the section through `q_star`, all at the
/// working precision.
pub fn orbit_drift<R: SimReal>(sim: &Sim<R>, model: &Model<R>, q_star: &Mat3<R>, periods: usize) -> Result<OrbitDrift<R>, ClaimError> {
    let d = &sim.d;
    let p = &model.params;
    let prec = sim.prec();
    let zero = sim.num(0.0);
    let pt = orbit_point(sim, model, q_star, "high-a/drift-rate")?;
    let sec = section_through(model, q_star);
    let t_guess = TAU / p.a.to_f64();
    // τ at the next crossings of the converged orbit: the first is the
    // return of Newton's last residual, and the run goes on from it
    let q0 = pt.q;
    let (t1, q1) = pt.first_return;
    let vs = p.varsigma();
    let half = sim.num(0.5 * t_guess);
    let mut ts = vec![zero.clone(), t1.clone()];
    let mut taus = vec![tau_lab(d, &q0, &vs), tau_lab(d, &lab_frame(&q1, &p.a, &t1), &vs)];
    // the run stops at the step of the last crossing it needs (the orbit's
    // period is the field's to O(1/a), so `periods` crossings fall before
    // (periods + ½) turns and no further one does)
    let t_end = t1.clone() + &sim.num((periods as f64 - 0.5) * t_guess);
    sim.run_until(model, &q1, &t1, &t_end, |st, form| {
        use crate::dynamics::Form;
        for (t, y) in rising_crossings(st, &sec) {
            if ts.len() <= periods && t > ts[ts.len() - 1].clone() + &half {
                let q = form.rotation(&t, &y);
                taus.push(tau_lab(d, &lab_frame(&q, &p.a, &t), &vs));
                ts.push(t);
            }
        }
        if ts.len() > periods { std::ops::ControlFlow::Break(()) } else { std::ops::ControlFlow::Continue(()) }
    })?;
    let two_pi = R::pi(prec) * &zero.like(2.0);
    for k in 1..taus.len() {
        let dl = (taus[k].clone() - &taus[k - 1]) / &two_pi;
        let n = dl.to_f64().round();
        taus[k] -= &(two_pi.clone() * &zero.like(n));
    }
    let (slope, stderr) = line_r(&ts, &taus);
    let period = ts.get(1).cloned().unwrap_or_else(|| zero.clone());
    Ok(OrbitDrift { slope, slope_stderr: stderr, period, iterations: pt.iterations, residual: pt.residual, crossings: ts.len() })
}

/// What [`orbit_drift`] found.
#[derive(Clone, Debug)]
pub struct OrbitDrift<R> {
    /// Fitted slope dτ/dt.
    pub slope: R,
    /// Its standard error.
    pub slope_stderr: f64,
    /// The orbit's period T_Q.
    pub period: R,
    /// Newton and chord steps.
    pub iterations: usize,
    /// Final residual of the return map.
    pub residual: f64,
    /// Crossings fitted.
    pub crossings: usize,
}

/// Least-squares line y ≈ c + s x at the working precision: (s, standard error of s).
fn line_r<R: Real>(x: &[R], y: &[R]) -> (R, f64) {
    let n = x.len().min(y.len());
    let zero = x.first().map(|v| v.zero_like()).unwrap_or_else(|| R::from_f64(0.0, 53));
    if n < 2 {
        return (zero, f64::INFINITY);
    }
    let nf = zero.like(n as f64);
    let mx = x[..n].iter().fold(zero.clone(), |s, v| s + v) / &nf;
    let my = y[..n].iter().fold(zero.clone(), |s, v| s + v) / &nf;
    let (mut sxx, mut sxy) = (zero.clone(), zero.clone());
    for (a, b) in x[..n].iter().zip(&y[..n]) {
        let dx = a.clone() - &mx;
        sxx.add_mul(&dx, &dx);
        sxy.add_mul(&dx, &(b.clone() - &my));
    }
    let s = sxy / &sxx;
    let c = my - &(s.clone() * &mx);
    let mut ss = zero.clone();
    for (a, b) in x[..n].iter().zip(&y[..n]) {
        let r = b.clone() - &c - &(s.clone() * a);
        ss.add_mul(&r, &r);
    }
    let se = if n > 2 { (ss / &zero.like((n - 2) as f64) / &sxx).sqrt().to_f64() } else { 0.0 };
    (s, se)
}

/// The fit window: the time over which the predicted drift turns τ by
/// [`DRIFT_WINDOW`] rad, |τ̇|⁻¹·DRIFT_WINDOW = DRIFT_WINDOW·2a cos ι/(σ₁σ₂ sin²ψ).
pub fn drift_window<R: Real>(d: &Derived<R>, a: f64, psi: f64) -> f64 {
    DRIFT_WINDOW * 2.0 * a * d.cos_iota.to_f64() / (d.sigma1.to_f64() * d.sigma2.to_f64() * psi.sin().powi(2))
}

/// Q(0) = E(0) = \[f₁ f₂ f₃\] at τ = 0: a start on the stable family of
/// (fasbetas), which leaves only an O(1/a) transient.
pub fn q_on_family<R: Real>(d: &Derived<R>, p: &Params<R>) -> Mat3<R> {
    let f = f_frame(d, &p.a.zero_like(), &p.varsigma());
    Mat3::from_cols(&f[0], &f[1], &f[2])
}

/// Samples per field period for the period averages and maxima: the motion
/// is smooth and periodic on the field's period up to an O(1/a³) slip, so the
/// uniform rule converges geometrically; 32 nodes put its error far below
/// the O(1/a²) terms the averages are compared with.
pub const PERIOD_SAMPLES: usize = 32;

/// Q with its columns re-orthonormalised (Gram–Schmidt on columns 1 and 3):
/// the start of [`orbit_drift`] from a state rounded from f64.
pub fn orthonormalised<R: Real>(q: &Mat3<R>) -> Mat3<R> {
    let c1 = q.col(0).normalize();
    let c3 = q.col(2);
    let c3 = c3.axpy(&(-c3.dot(&c1)), &c1).normalize();
    Mat3::from_cols(&c1, &c3.cross(&c1), &c3)
}
