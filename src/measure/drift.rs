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
use crate::integrate::events::EventFn;
use crate::integrate::Stepper;
use crate::linalg::{Mat3, Vec3};
use crate::period::rotation_distance;
use crate::real::Real;
use crate::sim::{Sim, SimReal};
use crate::swimmer::Derived;
use crate::tolerances::{DRIFT_WINDOW, PERIOD_CLOSURE_ANGLE};

/// A section g(Q) = ⟨Q − Q_ref, N⟩_F of the motion relative to the field
/// (the state of (sysQ)), on the columns form: here N = Q̇_ref
/// ([`section_through`]); `validated::certificate` uses its chart's.
pub(crate) struct QSection<R: Real> {
    /// The form the states are read through.
    pub form: crate::dynamics::QColumns<R>,
    /// Q_ref.
    pub q_ref: Mat3<R>,
    /// N.
    pub normal: Mat3<R>,
    /// Q_ref and N rounded to f64, and the guard of [`SectionSigns`] above
    /// 53 bits (`None` at 53 bits, where the samples are read in f64 anyway).
    in_f64: Option<(Mat3<f64>, Mat3<f64>, f64)>,
}

impl<R: Real> QSection<R> {
    /// The section ⟨Q − `q_ref`, `normal`⟩_F = 0 on `form`.
    pub fn new(form: crate::dynamics::QColumns<R>, q_ref: Mat3<R>, normal: Mat3<R>) -> Self {
        let in_f64 = (q_ref.0[0][0].prec() > crate::real::F64_BITS).then(|| {
            let n64 = Mat3(normal.to_f64());
            let scale = n64.0.iter().flatten().map(|v| v.abs()).sum::<f64>();
            (Mat3(q_ref.to_f64()), n64, SECTION_SIGN_GUARD * (1.0 + scale))
        });
        QSection { form, q_ref, normal, in_f64 }
    }
}

fn frob<R: Real>(a: &Mat3<R>, b: &Mat3<R>) -> R {
    let mut s = a.0[0][0].zero_like();
    for i in 0..3 {
        for j in 0..3 {
            s.add_mul(&a.0[i][j], &b.0[i][j]);
        }
    }
    s
}

impl<R: Real> EventFn<R> for QSection<R> {
    fn value(&self, t: &R, y: &[R]) -> R {
        use crate::dynamics::Form;
        frob(&self.form.rotation(t, y).sub(&self.q_ref), &self.normal)
    }
    fn derivative(&self, t: &R, y: &[R], _dy: &[R]) -> R {
        use crate::dynamics::Form;
        frob(&self.form.0.q_dot(&self.form.rotation(t, y)), &self.normal)
    }
}

/// Sub-intervals per step in which the section function is sampled: a
/// high-order Taylor step at 128–256 bits can span more than half a field
/// turn, and a rising and a falling zero inside one step would cancel in the
/// signs at its ends; 8 samples per step leave at most 1/8 of a step between
/// samples, far less than the half turn between the zeros.
const SECTION_SUBSTEPS: usize = 8;

/// The rising zeros of the section function inside the last accepted step,
/// located on the dense output by the Illinois (modified regula falsi)
/// method to a few units of the working precision in time.
pub(crate) fn rising_crossings<R: Real>(st: &dyn Stepper<R>, ev: &QSection<R>) -> Vec<(R, Vec<R>)> {
    let (t0, t1) = (st.t_prev().clone(), st.t().clone());
    let n = st.y().len();
    let zero = t0.zero_like();
    let mut y = vec![zero.clone(); n];
    let g_at = |t: &R, y: &mut Vec<R>| {
        st.dense(t, y);
        ev.value(t, y)
    };
    let width = t1.clone() - &t0;
    let tol_t = t1.abs().max_of(width.abs()) * &R::epsilon(zero.prec()) * &zero.like(4.0);
    let mut signs = SectionSigns::new(st, ev, width.to_f64());
    let mut out = Vec::new();
    let mut ta = t0.clone();
    let mut ga = signs.at(0, &ta, &mut y, &g_at);
    for k in 1..=SECTION_SUBSTEPS {
        let tb = if k == SECTION_SUBSTEPS {
            t1.clone()
        } else {
            t0.clone() + &(width.clone() * &zero.like(k as f64) / &zero.like(SECTION_SUBSTEPS as f64))
        };
        let mut gb = signs.at(k, &tb, &mut y, &g_at);
        if ga.negative(&zero) && !gb.negative(&zero) {
            // the refinement starts from the values at the working precision
            let ga = ga.exact(&ta, &mut y, &g_at);
            let gb = gb.exact(&tb, &mut y, &g_at);
            let (mut lo, mut hi, mut glo, mut ghi) = (ta.clone(), tb.clone(), ga, gb);
            let mut side = 0i8;
            for _ in 0..200 {
                if (hi.clone() - &lo).abs() <= tol_t || ghi == zero {
                    break;
                }
                let mut t = (lo.clone() * &ghi - hi.clone() * &glo) / &(ghi.clone() - &glo);
                if !(t > lo && t < hi) {
                    t = (lo.clone() + &hi) / &zero.like(2.0);
                }
                let g = g_at(&t, &mut y);
                if g < zero {
                    lo = t.clone();
                    glo = g;
                    if side == -1 {
                        ghi /= &zero.like(2.0);
                    }
                    side = -1;
                } else {
                    hi = t.clone();
                    ghi = g;
                    if side == 1 {
                        glo /= &zero.like(2.0);
                    }
                    side = 1;
                }
            }
            st.dense(&hi, &mut y);
            out.push((hi, y.clone()));
        }
        ta = tb;
        ga = gb;
    }
    out
}

/// The section function at a sample of [`rising_crossings`]: its value at
/// the working precision, or only its sign, read in f64 where the f64 value
/// is too far from zero for the rounding to change it.
enum SectionValue<R> {
    Exact(R),
    Negative(bool),
}

impl<R: Real> SectionValue<R> {
    fn negative(&self, zero: &R) -> bool {
        match self {
            SectionValue::Exact(g) => g < zero,
            SectionValue::Negative(neg) => *neg,
        }
    }
    /// The value at the working precision at `t` (computed, with the state
    /// buffer `y`, if only the sign was read; kept for the next bracket).
    fn exact(&mut self, t: &R, y: &mut Vec<R>, g_at: &dyn Fn(&R, &mut Vec<R>) -> R) -> R {
        let g = match self {
            SectionValue::Exact(g) => g.clone(),
            SectionValue::Negative(_) => g_at(t, y),
        };
        *self = SectionValue::Exact(g.clone());
        g
    }
}

/// The signs of the section function at the [`SECTION_SUBSTEPS`] + 1 samples
/// of a step: above 53 bits, from the stepper's f64 dense output
/// ([`Stepper::dense_f64`]) and the section in f64, trusted where
/// |g| > [`SECTION_SIGN_GUARD`]·(1 + Σ|Nᵢⱼ|) (the f64 error of g is about
/// 10⁻¹⁴ of that scale); otherwise, and at 53 bits, the value at the working
/// precision. Both give the same signs, so the brackets, and the crossings
/// refined in them, are those of the samples at the working precision.
struct SectionSigns<'a, R: Real> {
    st: &'a dyn Stepper<R>,
    /// The section in f64 ([`QSection`]), when the stepper has an f64 dense
    /// output of the six components.
    fast: Option<&'a (Mat3<f64>, Mat3<f64>, f64)>,
    width: f64,
    y64: [f64; 6],
}

/// See [`SectionSigns`].
const SECTION_SIGN_GUARD: f64 = 1e-8;

impl<'a, R: Real> SectionSigns<'a, R> {
    fn new(st: &'a dyn Stepper<R>, ev: &'a QSection<R>, width: f64) -> Self {
        let mut y64 = [0.0; 6];
        let fast = ev.in_f64.as_ref().filter(|_| st.y().len() == 6 && st.dense_f64(0.0, &mut y64));
        SectionSigns { st, fast, width, y64 }
    }
    /// The section function at sample `k` (time `t`; `y` is the state
    /// buffer of the working precision).
    fn at(&mut self, k: usize, t: &R, y: &mut Vec<R>, g_at: &dyn Fn(&R, &mut Vec<R>) -> R) -> SectionValue<R> {
        if let Some((q_ref, normal, guard)) = self.fast {
            let tau = if k == SECTION_SUBSTEPS { self.width } else { self.width * k as f64 / SECTION_SUBSTEPS as f64 };
            if self.st.dense_f64(tau, &mut self.y64) {
                let c1 = Vec3([self.y64[0], self.y64[1], self.y64[2]]);
                let c3 = Vec3([self.y64[3], self.y64[4], self.y64[5]]);
                let q = Mat3::from_cols(&c1, &c3.cross(&c1), &c3);
                let g = frob(&q.sub(q_ref), normal);
                if g.abs() > *guard {
                    return SectionValue::Negative(g < 0.0);
                }
            }
        }
        SectionValue::Exact(g_at(t, y))
    }
}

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

/// An orbit found by [`orbit_point`]: the f64 bits of the model and of the
/// start Q* (the same at every rung: the start comes from an f64 run), the
/// precision, and the chart coordinates v of the orbit as double-doubles
/// (hi + lo, 10⁻⁴³ of a v of 10⁻¹¹).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FoundOrbit {
    key: [u64; 20],
    prec: u32,
    v: [[f64; 2]; 2],
    /// The Jacobian of the return map of the last Newton step, rounded to
    /// f64 (taken within ~10⁻²⁰ of the orbit at 128 bits, its relative error
    /// ~10⁻¹⁶ makes the next rung's chord steps contract by about that).
    jac: Option<[[f64; 2]; 2]>,
}

/// The orbits found during the accuracy ladder of one point
/// ([`on_one_ladder`]), shared by the threads that measure it.
#[derive(Clone, Debug, Default)]
pub struct Ladder(std::sync::Arc<std::sync::Mutex<Vec<FoundOrbit>>>);

impl Ladder {
    fn below(&self, key: &[u64; 20], prec: u32) -> Option<FoundOrbit> {
        let l = self.0.lock().ok()?;
        l.iter().rev().find(|f| f.key == *key && f.prec < prec).copied()
    }
    fn push(&self, f: FoundOrbit) {
        if let Ok(mut l) = self.0.lock() {
            l.push(f);
        }
    }
}

thread_local! {
    static LADDER: std::cell::RefCell<Option<Ladder>> = const { std::cell::RefCell::new(None) };
}

/// Runs `f`, the rungs of one point's accuracy ladder, so that Newton's
/// method in [`orbit_point`] at a rung starts from the orbit found at the
/// rung below (its error ~10⁻³⁶ at 128 bits: one Newton step at 192 bits
/// instead of two or three from Q*). What a rung measures depends only on
/// that point's rungs below it, never on other points or on what the
/// process did before: outside `f` Newton starts from Q*. Work that `f`
/// hands to other threads carries the ladder with [`current_ladder`] and
/// [`in_ladder`]; an orbit taken from a cache instead of computed is
/// recorded with [`record_found`].
pub fn on_one_ladder<T>(f: impl FnOnce() -> T) -> T {
    in_ladder(Some(Ladder::default()), f)
}

/// The ladder of the point being measured on this thread, if any.
pub fn current_ladder() -> Option<Ladder> {
    LADDER.with(|c| c.borrow().clone())
}

/// Runs `f` in `ladder` (from [`current_ladder`] on the thread that
/// handed the work over).
pub fn in_ladder<T>(ladder: Option<Ladder>, f: impl FnOnce() -> T) -> T {
    let outer = LADDER.with(|c| c.replace(ladder));
    let out = f();
    LADDER.with(|c| *c.borrow_mut() = outer);
    out
}

/// Records an orbit found earlier (by another point's ladder, kept in a
/// cache) in the current ladder, as if found in it.
pub fn record_found(f: &FoundOrbit) {
    if let Some(l) = current_ladder() {
        l.push(*f);
    }
}

/// How much a chord step of [`orbit_point`] (with the Jacobian the rung
/// below handed on) must shrink the residual for the Jacobian to be kept: a
/// chord step contracts by the Jacobian's relative error, ~10⁻¹⁶ here (the
/// f64 rounding of a Jacobian taken ~10⁻²⁰ from the orbit at 128 bits); a
/// step that contracts less is followed by Newton steps. (Chord steps with
/// the Jacobian of the first step from an averaged start, 10⁻⁹ from the
/// orbit, contract by only ~10⁻⁹, stop with the residual just under the
/// tolerance instead of at the rounding floor, and moved the 128-bit drift
/// rate at a = 10⁵ by 2·10⁻²⁵ of itself, 100 times its integration error:
/// within a rung the steps are Newton's.)
pub const CHORD_CONTRACTION: f64 = 1e-3;

fn ladder_key<R: Real>(model: &Model<R>, q_star: &Mat3<R>) -> [u64; 20] {
    let mut k = [0u64; 20];
    for (i, x) in model.p.0.iter().flatten().chain(q_star.0.iter().flatten()).enumerate() {
        k[i] = x.to_f64().to_bits();
    }
    k[18] = model.params.a.to_f64().to_bits();
    k[19] = model.params.psi.to_f64().to_bits();
    k
}

/// A point of the periodic orbit of (sysQ) near `q_star` (a state near the
/// orbit), found by Newton's method on the return map of the section
/// through `q_star`, at the working precision. The section is the hyperplane
/// ⟨Q − Q*, Q̇(Q*)⟩_F = 0; its points are charted by v ⊥ w* (w* the angular
/// velocity of the flow at Q*): Q(v) = exp(\[(v + s ŵ*)×\]) Q* with s solving
/// the section equation, and log(Q Q*ᵀ) projected on the plane ⊥ w* inverts
/// the chart. The Jacobian of the return map is taken by forward
/// differences with step 2^(−bits/2). Within a ladder the rung below hands
/// on, with its orbit, the Jacobian of its last Newton step, and the steps
/// here are chord steps with it while it contracts the residual by
/// [`CHORD_CONTRACTION`] at least (Newton steps after). A Newton step costs
/// three integrations over one period of the motion relative to the field
/// (about 2π/a), a chord step one, whatever the transient that led to
/// `q_star`: this is what
/// makes the MPFR rungs cheap where waiting out the transient would cost
/// ~10⁴–10⁵ field turns. `claim` names the measurement in the errors.
pub fn orbit_point<R: SimReal>(sim: &Sim<R>, model: &Model<R>, q_star: &Mat3<R>, claim: &str) -> Result<OrbitPoint<R>, ClaimError> {
    let p = &model.params;
    let prec = sim.prec();
    let zero = sim.num(0.0);
    let sec = section_through(model, q_star);
    let what = model.w(&q_star.col(0), &q_star.col(2)).normalize();
    // an orthonormal basis of the plane ⊥ w*
    let trial = if what.0[0].abs() < zero.like(0.6) { Vec3::basis(0, prec) } else { Vec3::basis(1, prec) };
    let n1 = trial.axpy(&(-trial.dot(&what)), &what).normalize();
    let n2 = what.cross(&n1);
    let eps = R::epsilon(prec);
    let g = |q: &Mat3<R>| frob(&q.sub(q_star), &sec.normal);
    let on_section = |v: &[R; 2]| -> Mat3<R> {
        let u = n1.scale(&v[0]).axpy(&v[1], &n2);
        let mut s = zero.clone();
        for _ in 0..60 {
            let q = Mat3::exp_so3(&u.axpy(&s, &what)).mul_mat(q_star);
            let gv = g(&q);
            let dg = frob(&what.cross_matrix().mul_mat(&q), &sec.normal);
            let ds = gv / &dg;
            s -= &ds;
            if ds.abs() <= eps.clone() * &zero.like(16.0) {
                break;
            }
        }
        Mat3::exp_so3(&u.axpy(&s, &what)).mul_mat(q_star)
    };
    let chart = |q: &Mat3<R>| -> [R; 2] {
        let u = q.mul_mat(&q_star.transpose()).log_so3();
        [u.dot(&n1), u.dot(&n2)]
    };
    let t_guess = TAU / p.a.to_f64();
    // first rising crossing after half a turn
    let ret = |q0: &Mat3<R>| -> Result<(R, Mat3<R>), ClaimError> {
        let half = sim.num(0.5 * t_guess);
        let mut found: Option<(R, Mat3<R>)> = None;
        // the run stops at the step of that crossing: the steps before it
        // are those of the run to 1.5 turns
        sim.run_until(model, q0, &zero, &sim.num(1.5 * t_guess), |st, form| {
            use crate::dynamics::Form;
            for (t, y) in rising_crossings(st, &sec) {
                if found.is_none() && t > half {
                    let q = form.rotation(&t, &y);
                    found = Some((t, q));
                }
            }
            if found.is_some() { std::ops::ControlFlow::Break(()) } else { std::ops::ControlFlow::Continue(()) }
        })?;
        found.ok_or_else(|| ClaimError::Measurement {
            claim: claim.into(),
            reason: "the motion did not return to its section within 1.5 field turns".into(),
        })
    };
    // the last return computed: that of the final iterate, whose residual
    // ends Newton's method
    let mut last_return: Option<(R, Mat3<R>)> = None;
    let mut returns = 0usize;
    let mut residual = |v: &[R; 2]| -> Result<[R; 2], ClaimError> {
        let q0 = on_section(v);
        let (t1, q1) = ret(&q0)?;
        returns += 1;
        let u = chart(&q1);
        last_return = Some((t1, q1));
        Ok([u[0].clone() - &v[0], u[1].clone() - &v[1]])
    };
    let key = ladder_key(model, q_star);
    let ladder = current_ladder();
    let below = ladder.as_ref().and_then(|l| l.below(&key, prec));
    let mut v = match &below {
        // the orbit of the rung below, at that rung's accuracy
        Some(f) => [R::from_f64(f.v[0][0], prec) + &R::from_f64(f.v[0][1], prec), R::from_f64(f.v[1][0], prec) + &R::from_f64(f.v[1][1], prec)],
        None => [zero.clone(), zero.clone()],
    };
    let h = R::from_f64(2f64.powf(-(f64::from(prec)) / 2.0), prec);
    let tol = eps.clone() * &zero.like(1024.0);
    let norm = |r: &[R; 2]| r[0].abs().max_of(r[1].abs());
    let mut iterations = 0usize;
    let mut r = residual(&v)?;
    let r_start = norm(&r).to_f64();
    // Newton steps, each with the Jacobian by differences; within a ladder
    // the rung below hands on the Jacobian of its last step (taken within
    // ~10⁻²⁰ of the orbit), and it serves chord steps while it contracts
    // the residual by CHORD_CONTRACTION at least.
    let mut held: Option<[[R; 2]; 2]> = below.and_then(|f| f.jac).map(|j| j.map(|row| row.map(|x| R::from_f64(x, prec))));
    let mut last_fresh: Option<[[R; 2]; 2]> = None;
    while norm(&r) > tol && iterations < 12 {
        iterations += 1;
        let (jac, fresh) = match held.take() {
            Some(j) => (j, false),
            None => {
                let mut jac = [[zero.clone(), zero.clone()], [zero.clone(), zero.clone()]];
                for k in 0..2 {
                    let mut vk = v.clone();
                    vk[k] += &h;
                    let rk = residual(&vk)?;
                    for i in 0..2 {
                        jac[i][k] = (rk[i].clone() - &r[i]) / &h;
                    }
                }
                last_fresh = Some(jac.clone());
                (jac, true)
            }
        };
        let mut det = zero.clone();
        det.set_mul_sub_mul(&jac[0][0], &jac[1][1], &jac[0][1], &jac[1][0]);
        let mut d0 = zero.clone();
        d0.set_mul_sub_mul(&r[0], &jac[1][1], &jac[0][1], &r[1]);
        let mut d1 = zero.clone();
        d1.set_mul_sub_mul(&jac[0][0], &r[1], &r[0], &jac[1][0]);
        v[0] -= &(d0 / &det);
        v[1] -= &(d1 / &det);
        let before = norm(&r);
        r = residual(&v)?;
        if !fresh && norm(&r) < before * &zero.like(CHORD_CONTRACTION) {
            held = Some(jac);
        }
    }
    let r_end = norm(&r).to_f64();
    if r_end.is_nan() || r_end > tol.to_f64() * 1e6 {
        return Err(ClaimError::Measurement {
            claim: claim.into(),
            reason: format!("Newton's method on the return map did not converge: residual {r_start:.1e} → {r_end:.1e} after {iterations} steps"),
        });
    }
    let dd = |x: &R| {
        let hi = x.to_f64();
        [hi, (x.clone() - &R::from_f64(hi, prec)).to_f64()]
    };
    let found = FoundOrbit { key, prec, v: [dd(&v[0]), dd(&v[1])], jac: last_fresh.map(|j| j.map(|row| row.map(|x| x.to_f64()))) };
    if let Some(l) = &ladder {
        l.push(found);
    }
    let first_return = last_return.ok_or_else(|| ClaimError::Measurement { claim: claim.into(), reason: "Newton's method computed no return".into() })?;
    Ok(OrbitPoint { q: on_section(&v), iterations, returns, residual: r_end, found, first_return })
}

/// A point of a periodic orbit, found by [`orbit_point`].
#[derive(Clone, Debug)]
pub struct OrbitPoint<R> {
    /// The point, on the section through the start.
    pub q: Mat3<R>,
    /// Newton and chord steps.
    pub iterations: usize,
    /// Returns to the section integrated (three a Newton step, one a chord
    /// step, one for the start's residual).
    pub returns: usize,
    /// Final residual of the return map.
    pub residual: f64,
    /// The orbit as the next rung's Newton start ([`on_one_ladder`]).
    pub found: FoundOrbit,
    /// The orbit's first return to its section from `q`, (T_Q, Q(T_Q)):
    /// the return map of Newton's last residual.
    pub first_return: (R, Mat3<R>),
}

/// The section ⟨Q − Q*, Q̇(Q*)⟩_F = 0 through `q_star`.
fn section_through<R: Real>(model: &Model<R>, q_star: &Mat3<R>) -> QSection<R> {
    QSection::new(crate::dynamics::QColumns(model.clone()), q_star.clone(), model.q_dot(q_star))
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{Form, QColumns};
    use crate::real::Mpfr;
    use crate::sim::Accuracy;
    use crate::swimmer::Swimmer;

    /// A stepper seen without its f64 dense output: every sample of
    /// [`rising_crossings`] at the working precision.
    struct WorkingPrecisionOnly<'a>(&'a dyn Stepper<Mpfr>);
    impl Stepper<Mpfr> for WorkingPrecisionOnly<'_> {
        fn t(&self) -> &Mpfr {
            self.0.t()
        }
        fn y(&self) -> &[Mpfr] {
            self.0.y()
        }
        fn t_prev(&self) -> &Mpfr {
            self.0.t_prev()
        }
        fn step(&mut self, _t_end: &Mpfr) -> Result<(), crate::error::IntegrationError> {
            unreachable!("only read")
        }
        fn dense(&self, t: &Mpfr, out: &mut [Mpfr]) {
            self.0.dense(t, out)
        }
        fn dense_derivative(&self, t: &Mpfr, out: &mut [Mpfr]) {
            self.0.dense_derivative(t, out)
        }
        fn stats(&self) -> crate::integrate::Stats {
            self.0.stats()
        }
        fn tolerance(&self) -> f64 {
            self.0.tolerance()
        }
    }

    /// The section's signs read in f64 give the crossings found from the
    /// samples at 128 bits, bit for bit, over five field turns at a = 10³ on
    /// the paper's helix; and the f64 section function is within 10⁻¹¹ of
    /// the 128-bit one (relative to 1 + Σ|Nᵢⱼ|; measured 2·10⁻¹⁶) at every
    /// sample, 1000 times inside the guard under which the sign is read at
    /// the working precision instead. A dense output read at the wrong time
    /// (τ off by a hundredth of the step) is at least 4·10⁻⁵ off and fails
    /// the bound.
    #[test]
    fn section_signs_read_in_f64_give_the_crossings_of_the_working_precision() {
        let sw = Swimmer::paper_helix();
        let sim = Sim::<Mpfr>::new(&sw, Accuracy::Mpfr { bits: 128 }).unwrap();
        let model = sim.model(1e3, 0.5).unwrap();
        let q0 = Mat3::identity(128);
        let sec = section_through(&model, &q0);
        let form = QColumns(model.clone());
        let zero = sim.num(0.0);
        let mut st = sim.stepper(&form, zero.clone(), &form.state(&zero, &q0)).unwrap();
        let t_end = sim.num(5.0 * TAU / 1e3);
        let scale = 1.0 + Mat3(sec.normal.to_f64()).0.iter().flatten().map(|v| v.abs()).sum::<f64>();
        let (mut crossings, mut worst, mut shifted) = (0, 0.0f64, f64::INFINITY);
        while *st.t() < t_end {
            st.step(&t_end).unwrap();
            let fast = rising_crossings(&*st, &sec);
            let exact = rising_crossings(&WorkingPrecisionOnly(&*st), &sec);
            assert_eq!(fast.len(), exact.len());
            for ((ta, ya), (tb, yb)) in fast.iter().zip(&exact) {
                assert!(ta == tb && ya == yb, "crossing at {} vs {}", ta.to_decimal(40), tb.to_decimal(40));
            }
            crossings += fast.len();
            let width = (st.t().clone() - st.t_prev()).to_f64();
            let g64 = |tau: f64| {
                let mut y = [0.0; 6];
                assert!(st.dense_f64(tau, &mut y));
                let (c1, c3) = (Vec3([y[0], y[1], y[2]]), Vec3([y[3], y[4], y[5]]));
                frob(&Mat3::from_cols(&c1, &c3.cross(&c1), &c3).sub(&Mat3(sec.q_ref.to_f64())), &Mat3(sec.normal.to_f64()))
            };
            for k in 0..=SECTION_SUBSTEPS {
                let tau = width * k as f64 / SECTION_SUBSTEPS as f64;
                let t = st.t_prev().clone() + &sim.num(tau);
                let mut y = vec![zero.clone(); 6];
                st.dense(&t, &mut y);
                let g = sec.value(&t, &y).to_f64();
                worst = worst.max((g64(tau) - g).abs() / scale);
                shifted = shifted.min((g64(tau + 0.01 * width) - g).abs() / scale);
            }
        }
        println!("{crossings} crossings; f64 section function within {worst:.1e}; read 1 % of a step late: {shifted:.1e}");
        assert!(crossings >= 4, "{crossings} crossings");
        assert!(worst < 1e-11, "{worst:.1e}");
        assert!(shifted > 1e-11, "{shifted:.1e}");
    }
}
