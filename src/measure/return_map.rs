//! The periodic orbit of (sysQ) relative to the field at large a, by
//! Newton's method on the return map of a Poincaré section
//! ([`orbit_point`]), and the accuracy ladder of one point, along which a
//! rung hands its orbit and Jacobian to the next ([`on_one_ladder`]).

use std::f64::consts::TAU;

use super::section::{QSection, frob, rising_crossings};
use crate::dynamics::{Model, Params};
use crate::error::ClaimError;
use crate::linalg::{Mat3, Vec3};
use crate::real::Real;
use crate::sim::{Sim, SimReal};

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
/// rung below (its error ~10⁻³⁶ at 128 bits: three or four returns at 192
/// bits instead of ten from Q\*), and the first MPFR rung from the orbit
/// found in f64. What a rung measures depends only on that point's rungs
/// below it, never on other points or on what the process did before:
/// outside `f` Newton starts from Q\*. Work that `f`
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
/// chord step contracts by the Jacobian's relative error, ~10⁻¹⁶ with that
/// of a Newton step at 128 bits (the f64 rounding of a Jacobian taken
/// ~10⁻²⁰ from the orbit), ~10⁻⁷ with the f64 one of the first MPFR rung
/// (`f64_start`); a step that contracts less is followed by Newton steps.
/// A chord step's residual can land anywhere between the rounding floor and
/// the tolerance: chord steps with the Jacobian of the first step from an
/// averaged start, 10⁻⁹ from the orbit, stopped just under the tolerance
/// and moved the 128-bit drift rate at a = 10⁵ by 2·10⁻²⁵ of itself, 100
/// times its integration error. Chord steps therefore go on past the
/// tolerance while a step still cuts the residual a hundredfold
/// (`CHORD_FLOOR_RATIO`), down to 64 ε, and stop at the floor.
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
/// the section equation, and log(Q Q\*ᵀ) projected on the plane ⊥ w\* inverts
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
    newton_on_return_map(sim, model, q_star, claim, false, false)
}

/// [`orbit_point`] from a start farther off the orbit: at an MPFR rung of
/// a ladder that no rung below handed an orbit to, the orbit is found first
/// in f64 and the rung takes chord steps from it (`f64_start`). From the
/// alignment's averaged start (Q(0) = I at 10⁻⁴, residual 10⁻⁸–10⁻⁶)
/// Newton's method at 128 bits takes 13 returns, this 5; from a start
/// 10⁻¹² off (the mismatch's and the drift rate's) it only moves returns
/// from the 128-bit rung to the 192-bit one, whose chord steps then have
/// the f64 Jacobian instead of a 128-bit one, and is not used there.
pub fn orbit_point_from_afar<R: SimReal>(sim: &Sim<R>, model: &Model<R>, q_star: &Mat3<R>, claim: &str) -> Result<OrbitPoint<R>, ClaimError> {
    newton_on_return_map(sim, model, q_star, claim, false, true)
}

/// The start of [`orbit_point`] at an MPFR rung that no rung below handed
/// an orbit to: the orbit near `q_star` found in f64 (Taylor at
/// [`F64_START_TOL`]) by Newton's method on the same section, and the
/// Jacobian of its return map there by central differences. The chord
/// steps at the working precision then start from a residual of ~10⁻¹⁵
/// and contract it by the Jacobian's relative error, ~10⁻⁷: four or
/// five returns at 128 bits where Newton's method from `q_star` takes seven
/// to ten (10⁻¹²–10⁻⁹ off the orbit) or more (a start farther off); the
/// 192-bit rung, handed the same Jacobian, takes three or four where it
/// took two or three with that of a 128-bit Newton step. None
/// when the f64 method does not converge: Newton's method at the working
/// precision then starts from `q_star`, as without it.
fn f64_start<R: SimReal>(sim: &Sim<R>, model: &Model<R>, q_star: &Mat3<R>, claim: &str) -> Option<FoundOrbit> {
    let sim64 = Sim { d: sim.d64.clone(), d64: sim.d64.clone(), acc: crate::sim::Accuracy::TaylorF64 { tol: F64_START_TOL }, limits: sim.limits.clone() };
    let m64 = Model::new(Mat3(model.p.to_f64()), Params::new(model.params.a.to_f64(), model.params.psi.to_f64()).ok()?);
    let q64 = Mat3(q_star.to_f64());
    newton_on_return_map(&sim64, &m64, &q64, claim, true, false).ok().map(|o| o.found)
}

/// Local tolerance of the f64 Taylor runs of [`f64_start`]: that of the
/// TaylorF64 rung.
const F64_START_TOL: f64 = 1e-15;

/// The residual of a chord step, as a fraction of the residual before it,
/// below which the residual is taken to be still falling (not yet at the
/// rounding floor of the return map): the chord steps then go on past the
/// tolerance until a step gains less than this or the residual is within
/// 64 ε. A chord step with a Jacobian of relative error δ contracts by
/// about δ, so that without this the last step could land anywhere between
/// the floor and the tolerance, 10³ times above it.
const CHORD_FLOOR_RATIO: f64 = 1e-2;

/// Newton's method on the return map of [`orbit_point`]; with
/// `central_jacobian`, the Jacobian handed on is taken afresh at the orbit
/// by central differences (step 2^(−bits/3)) instead of being that of the
/// last Newton step; with `f64_first`, an MPFR rung with no orbit from a
/// rung below starts from `f64_start`'s.
fn newton_on_return_map<R: SimReal>(
    sim: &Sim<R>,
    model: &Model<R>,
    q_star: &Mat3<R>,
    claim: &str,
    central_jacobian: bool,
    f64_first: bool,
) -> Result<OrbitPoint<R>, ClaimError> {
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
    let below = match below {
        None if f64_first && prec > 53 && ladder.is_some() => f64_start(sim, model, q_star, claim),
        b => b,
    };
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
    let handed = below.and_then(|f| f.jac);
    let mut last_fresh: Option<[[R; 2]; 2]> = None;
    let floor = eps.clone() * &zero.like(64.0);
    // the last step was a chord step that cut the residual by more than
    // CHORD_FLOOR_RATIO, to above 64 ε: it is still falling
    let mut falling = false;
    while (norm(&r) > tol || falling) && iterations < 12 {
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
        let after = norm(&r);
        falling = !fresh && after < before.clone() * &zero.like(CHORD_FLOOR_RATIO) && after > floor;
        if !fresh && after < before * &zero.like(CHORD_CONTRACTION) {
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
    let to64 = |j: [[R; 2]; 2]| j.map(|row| row.map(|x| x.to_f64()));
    let jac = if central_jacobian {
        // at the orbit, by central differences
        let hc = R::from_f64(2f64.powf(-(f64::from(prec)) / 3.0), prec);
        let mut jac = [[zero.clone(), zero.clone()], [zero.clone(), zero.clone()]];
        // the return map's residual, leaving the final iterate's return as it is
        let res = |w: &[R; 2]| -> Result<[R; 2], ClaimError> {
            let u = chart(&ret(&on_section(w))?.1);
            Ok([u[0].clone() - &w[0], u[1].clone() - &w[1]])
        };
        for k in 0..2 {
            let (mut vp, mut vm) = (v.clone(), v.clone());
            vp[k] += &hc;
            vm[k] -= &hc;
            let (rp, rm) = (res(&vp)?, res(&vm)?);
            for i in 0..2 {
                jac[i][k] = (rp[i].clone() - &rm[i]) / &(hc.clone() * &zero.like(2.0));
            }
        }
        Some(to64(jac))
    } else {
        // that of the last Newton step, or the one handed on if every step
        // was a chord step
        last_fresh.map(to64).or(handed)
    };
    let found = FoundOrbit { key, prec, v: [dd(&v[0]), dd(&v[1])], jac };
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
pub(crate) fn section_through<R: Real>(model: &Model<R>, q_star: &Mat3<R>) -> QSection<R> {
    QSection::new(crate::dynamics::QColumns(model.clone()), q_star.clone(), model.q_dot(q_star))
}
