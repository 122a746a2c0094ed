//! Simulation at a chosen accuracy: one interface over DOP853 (f64), the
//! Taylor method in f64, and the Taylor method in MPFR, so that claim code is
//! written once, generic over [`Real`], and run at whatever accuracy its
//! error budget needs.
//!
//! Every simulation integrates (sysQ) on the columns Q e₁, Q e₃
//! ([`QColumns`]); the other forms are checked against it by
//! `forms/equivalence`.
//!
//! The accuracy [`LADDER`] is climbed by the claims engine: a measurement at
//! rung k is compared with the same measurement at rung k + 1, whose value is
//! reported with |v_{k+1} − v_k| as its (conservative) integration error.

use crate::dynamics::taylor_q::QColumnsTaylor;
use crate::dynamics::{Form, Model, Params, QColumns};
use crate::error::{IntegrationError, ParamError};
use crate::integrate::dop853::{Dop853, Dop853Options};
use crate::integrate::radau::{Radau5, RadauOptions};
use crate::integrate::taylor::{Taylor, TaylorOptions};
use crate::integrate::{Limits, Stepper, integrate_to};
use crate::linalg::Mat3;
use crate::period::{PeriodOptions, PeriodResult, find_period};
use crate::real::{Mpfr, Real};
use crate::swimmer::{Derived, Swimmer};
use crate::tolerances::STIFF_A_MAX;

/// An integrator and its accuracy.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
#[serde(tag = "method", rename_all = "snake_case")]
pub enum Accuracy {
    /// DOP853 in f64 with rtol = atol = tol.
    Dop853 {
        /// Tolerance.
        tol: f64,
    },
    /// Taylor in f64.
    TaylorF64 {
        /// Tolerance.
        tol: f64,
    },
    /// Taylor in MPFR at `bits`, tolerance 64·2^(−bits).
    Mpfr {
        /// Precision in bits.
        bits: u32,
    },
}

impl Accuracy {
    /// The method and its tolerance or precision as two integers, for the
    /// keys of the memos ([`crate::memo::Key`]).
    pub fn key_bits(&self) -> [u64; 2] {
        match self {
            Accuracy::Dop853 { tol } => [0, tol.to_bits()],
            Accuracy::TaylorF64 { tol } => [1, tol.to_bits()],
            Accuracy::Mpfr { bits } => [2, u64::from(*bits)],
        }
    }
    /// Short label, e.g. `dop853(1e-12)` or `taylor-mpfr(128)`.
    pub fn label(&self) -> String {
        match self {
            Accuracy::Dop853 { tol } => format!("dop853({tol:.0e})"),
            Accuracy::TaylorF64 { tol } => format!("taylor-f64({tol:.0e})"),
            Accuracy::Mpfr { bits } => format!("taylor-mpfr({bits})"),
        }
    }
    /// The label of the integrator that runs this accuracy at Mason number
    /// `a`: below [`STIFF_A_MAX`] an f64 accuracy is run by Radau IIA at
    /// [`Accuracy::radau_tol`], e.g. `radau5(1e-12)`.
    pub fn label_at(&self, a: f64) -> String {
        match self.radau_tol() {
            Some(tol) if a < STIFF_A_MAX => format!("radau5({tol:.0e})"),
            _ => self.label(),
        }
    }
    /// The tolerance of the Radau IIA method that stands for this f64
    /// accuracy in the stiff regime a < [`STIFF_A_MAX`]: the rung's, capped
    /// at 10⁻¹¹ and floored at 10⁻¹³ (what Radau's Newton iteration resolves
    /// in f64), so that successive rungs still differ by their integration
    /// error; the Taylor rung (10⁻¹⁵) is one decade finer than the
    /// DOP853(10⁻¹²) rung. (At 10⁻⁹ the step-doubling control was measured
    /// to hold steps near 200 time units at a = 10⁻⁹, 10⁵ steps short of a
    /// period: not understood, so not used.) `None` for MPFR, whose Taylor
    /// method stays explicit.
    pub fn radau_tol(&self) -> Option<f64> {
        match *self {
            Accuracy::Dop853 { tol } => Some(tol.clamp(1e-13, 1e-11)),
            Accuracy::TaylorF64 { tol } => Some((tol * 100.0).max(1e-13)),
            Accuracy::Mpfr { .. } => None,
        }
    }
    /// Working precision in bits.
    pub fn bits(&self) -> u32 {
        match self {
            Accuracy::Mpfr { bits } => *bits,
            _ => 53,
        }
    }
}

/// The rungs the claims engine climbs, cheapest first.
pub const LADDER: [Accuracy; 6] = [
    Accuracy::Dop853 { tol: 1e-9 },
    Accuracy::Dop853 { tol: 1e-12 },
    Accuracy::TaylorF64 { tol: 1e-15 },
    Accuracy::Mpfr { bits: 128 },
    Accuracy::Mpfr { bits: 192 },
    Accuracy::Mpfr { bits: 256 },
];

/// A rung of [`LADDER`], by name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Rung {
    /// DOP853 at 10⁻⁹.
    Dop853Coarse = 0,
    /// DOP853 at 10⁻¹².
    Dop853Fine = 1,
    /// Taylor in f64 at 10⁻¹⁵.
    TaylorF64 = 2,
    /// Taylor in MPFR at 128 bits.
    Mpfr128 = 3,
    /// Taylor in MPFR at 192 bits.
    Mpfr192 = 4,
    /// Taylor in MPFR at 256 bits.
    Mpfr256 = 5,
}

impl Rung {
    /// Every rung, cheapest first (the order of [`LADDER`]).
    pub const ALL: [Rung; 6] = [Rung::Dop853Coarse, Rung::Dop853Fine, Rung::TaylorF64, Rung::Mpfr128, Rung::Mpfr192, Rung::Mpfr256];
    /// The most accurate rung.
    pub const TOP: Rung = Rung::Mpfr256;
    /// The integrator and accuracy of this rung.
    pub fn accuracy(self) -> Accuracy {
        LADDER[self as usize]
    }
    /// The next, more accurate rung (`None` at the top).
    pub fn next(self) -> Option<Rung> {
        Rung::ALL.get(self as usize + 1).copied()
    }
    /// The first rung with at least `bits` bits, but never the top one (a
    /// measurement needs a rung above it to estimate its integration error).
    /// `None` for 53 bits or fewer (the claim's own start) and above the top
    /// rung.
    pub fn of_bits(bits: u32) -> Option<Rung> {
        if bits <= 53 {
            return None;
        }
        let below_top = Rung::ALL[Rung::ALL.len() - 2];
        Rung::ALL.iter().find(|r| r.accuracy().bits() >= bits).map(|&r| r.min(below_top))
    }
}

/// The rungs a claim's measurements may use: they start at `first` and
/// climb, one rung at a time, at most to `last`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Rungs {
    /// The first rung measured.
    pub first: Rung,
    /// The last rung the engine may climb to (long integrations cap it).
    pub last: Rung,
}

impl Rungs {
    /// The whole ladder.
    pub const ALL: Rungs = Rungs { first: Rung::Dop853Coarse, last: Rung::TOP };
    /// From `first` to `last`.
    pub const fn new(first: Rung, last: Rung) -> Self {
        Rungs { first, last }
    }
    /// These rungs started no lower than `start`, and allowed one rung above
    /// the start so that the integration error is still estimated.
    pub fn starting_at(self, start: Rung) -> Rungs {
        let first = self.first.max(start);
        let above = first.next().unwrap_or(first);
        Rungs { first, last: self.last.max(above) }
    }
}

/// Scalars a simulation can run in: f64 (DOP853 or Taylor) and MPFR (Taylor).
pub trait SimReal: Real {
    /// A stepper for `form` at `acc`, starting at (t0, y0).
    fn stepper<'a>(
        form: &'a QColumns<Self>,
        t0: Self,
        y0: &[Self],
        acc: Accuracy,
    ) -> Result<Box<dyn Stepper<Self> + 'a>, IntegrationError>;
    /// The stepper that stands for `acc` in the stiff regime a <
    /// [`STIFF_A_MAX`]: Radau IIA at [`Accuracy::radau_tol`] in f64; `None`
    /// where there is none (MPFR).
    fn stiff_stepper<'a>(
        _form: &'a QColumns<Self>,
        _t0: Self,
        _y0: &[Self],
        _acc: Accuracy,
    ) -> Option<Result<Box<dyn Stepper<Self> + 'a>, IntegrationError>> {
        None
    }
}

impl SimReal for f64 {
    fn stepper<'a>(
        form: &'a QColumns<f64>,
        t0: f64,
        y0: &[f64],
        acc: Accuracy,
    ) -> Result<Box<dyn Stepper<f64> + 'a>, IntegrationError> {
        match acc {
            Accuracy::Dop853 { tol } => Ok(Box::new(Dop853::new(form, t0, y0, Dop853Options::with_tol(tol))?)),
            Accuracy::TaylorF64 { tol } => {
                Ok(Box::new(Taylor::new(QColumnsTaylor::new(&form.0), t0, y0, TaylorOptions::with_tol(tol))?))
            }
            Accuracy::Mpfr { .. } => Err(IntegrationError::InitialState("an MPFR accuracy asked of an f64 simulation".into())),
        }
    }
    fn stiff_stepper<'a>(
        form: &'a QColumns<f64>,
        t0: f64,
        y0: &[f64],
        acc: Accuracy,
    ) -> Option<Result<Box<dyn Stepper<f64> + 'a>, IntegrationError>> {
        let tol = acc.radau_tol()?;
        Some(Radau5::new(form, t0, y0, RadauOptions::with_tol(tol)).map(|s| Box::new(s) as Box<dyn Stepper<f64> + 'a>))
    }
}

impl SimReal for Mpfr {
    fn stepper<'a>(
        form: &'a QColumns<Mpfr>,
        t0: Mpfr,
        y0: &[Mpfr],
        acc: Accuracy,
    ) -> Result<Box<dyn Stepper<Mpfr> + 'a>, IntegrationError> {
        match acc {
            Accuracy::Mpfr { bits } => {
                Ok(Box::new(Taylor::new(QColumnsTaylor::new(&form.0), t0, y0, TaylorOptions::for_precision(bits))?))
            }
            _ => Err(IntegrationError::InitialState("an f64 accuracy asked of an MPFR simulation".into())),
        }
    }
}

/// A swimmer's data at one precision and an accuracy to integrate with.
#[derive(Clone, Debug)]
pub struct Sim<R> {
    /// Derived data at the working precision.
    pub d: Derived<R>,
    /// The same in f64 (for the f64-only methods, such as the enumeration of
    /// equilibria that seeds a high-precision Newton polish).
    pub d64: Derived<f64>,
    /// Integrator and tolerance.
    pub acc: Accuracy,
    /// Step and time budget.
    pub limits: Limits,
}

impl Sim<f64> {
    /// f64 simulation of `sw`.
    pub fn f64(sw: &Swimmer, acc: Accuracy) -> Self {
        Sim { d: sw.d.clone(), d64: sw.d.clone(), acc, limits: Limits::default() }
    }
}

impl<R: SimReal> Sim<R> {
    /// Simulation at the precision of `acc` (the swimmer's data recomputed
    /// there from its decimals).
    pub fn new(sw: &Swimmer, acc: Accuracy) -> Result<Self, crate::error::SwimmerError> {
        Ok(Sim { d: sw.derived_at::<R>(acc.bits())?, d64: sw.d.clone(), acc, limits: Limits::default() })
    }
    /// Precision in bits.
    pub fn prec(&self) -> u32 {
        self.acc.bits()
    }
    /// `x` at the working precision (decimal-exact for short decimals).
    pub fn num(&self, x: f64) -> R {
        // at 53 bits the shortest decimal of x reads back as x itself
        if self.prec() == crate::real::F64_BITS {
            return R::from_f64(x, self.prec());
        }
        R::parse_decimal(&format!("{x:?}"), self.prec()).unwrap_or_else(|| R::from_f64(x, self.prec()))
    }
    /// The stepper of this simulation for `form` from (t0, y0): the
    /// integrator of its accuracy, except in the stiff regime a <
    /// [`STIFF_A_MAX`], where an f64 accuracy is run by Radau IIA
    /// ([`SimReal::stiff_stepper`]): an explicit method is held there to
    /// steps O(1) by the fast relaxation, so its cost grows like 1/a, while
    /// Radau's steps follow the slow motion (`cargo bench --bench
    /// multiscale`: 259 steps per period at a = 10⁻⁶, DOP853 188 780).
    pub fn stepper<'a>(&self, form: &'a QColumns<R>, t0: R, y0: &[R]) -> Result<Box<dyn Stepper<R> + 'a>, IntegrationError> {
        if form.0.params.a.to_f64() < STIFF_A_MAX
            && let Some(st) = R::stiff_stepper(form, t0.clone(), y0, self.acc)
        {
            return st;
        }
        R::stepper(form, t0, y0, self.acc)
    }
    /// The label of the integrator [`Sim::stepper`] runs at Mason number `a`.
    pub fn method_label(&self, a: f64) -> String {
        self.acc.label_at(a)
    }
    /// The model at (a, ψ).
    pub fn model(&self, a: f64, psi: f64) -> Result<Model<R>, ParamError> {
        Ok(Model::new(self.d.p.clone(), Params::from_f64(a, psi, self.prec())?))
    }
    /// Integrates from Q(t0) = q0 to `t_end`, calling `observe` after each
    /// step; returns Q(t_end).
    pub fn run(
        &self,
        model: &Model<R>,
        q0: &Mat3<R>,
        t0: &R,
        t_end: &R,
        mut observe: impl FnMut(&dyn Stepper<R>, &QColumns<R>),
    ) -> Result<Mat3<R>, IntegrationError> {
        self.run_until(model, q0, t0, t_end, |st, form| {
            observe(st, form);
            std::ops::ControlFlow::Continue(())
        })
    }
    /// As [`Sim::run`], stopping after the first step at which `observe`
    /// breaks: Q there. The steps before it are those of the run to `t_end`
    /// (a step is shortened only to end at `t_end`), so what `observe` sees
    /// is bit for bit what the full run shows it.
    pub fn run_until(
        &self,
        model: &Model<R>,
        q0: &Mat3<R>,
        t0: &R,
        t_end: &R,
        mut observe: impl FnMut(&dyn Stepper<R>, &QColumns<R>) -> std::ops::ControlFlow<()>,
    ) -> Result<Mat3<R>, IntegrationError> {
        let form = QColumns(model.clone());
        let y0 = form.state(t0, q0);
        let mut st = self.stepper(&form, t0.clone(), &y0)?;
        integrate_to(&mut *st, t_end, &self.limits, |s| observe(s, &form))?;
        Ok(form.rotation(st.t(), st.y()))
    }
    /// Q at each of the (increasing) `times`, from Q(t0) = q0, by dense output.
    ///
    /// DOP853's continuous extension is of order 7: inside a long step its
    /// error can exceed the step's own error by one to two orders of magnitude
    /// (measured: 1.2·10⁻⁹ at mid-step for h ≈ 60 at tolerance 10⁻¹²,
    /// scaling as h⁸). The engine's integration-error estimate, the
    /// difference between two rungs, includes it; claims that need the
    /// state at the sample times to the tolerance integrate to each time
    /// (as the small-ψ claims do). The Taylor rungs interpolate with the
    /// step polynomial itself, as accurate as the step.
    pub fn sample(&self, model: &Model<R>, q0: &Mat3<R>, t0: &R, times: &[R]) -> Result<Vec<Mat3<R>>, IntegrationError> {
        let mut out = Vec::with_capacity(times.len());
        let Some(t_end) = times.last() else { return Ok(out) };
        let mut next = 0usize;
        let n = 6;
        let mut y = vec![t0.zero_like(); n];
        while next < times.len() && times[next] <= *t0 {
            out.push(q0.clone());
            next += 1;
        }
        self.run(model, q0, t0, t_end, |st, form| {
            while next < times.len() && times[next] <= *st.t() {
                st.dense(&times[next], &mut y);
                out.push(form.rotation(&times[next], &y));
                next += 1;
            }
        })?;
        Ok(out)
    }
    /// The SO(3) period of the motion from Q(0) = q0.
    pub fn period(&self, model: &Model<R>, q0: &Mat3<R>, opts: &PeriodOptions) -> Result<PeriodResult<R>, IntegrationError> {
        let form = QColumns(model.clone());
        let t0 = R::from_f64(0.0, self.prec());
        let y0 = form.state(&t0, q0);
        let mut st = self.stepper(&form, t0, &y0)?;
        find_period(&mut *st, &form, opts, &self.limits)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_rung_runs_the_same_motion() {
        let sw = Swimmer::paper_helix();
        let mut results = Vec::new();
        for acc in LADDER.iter().take(4) {
            let q = match acc {
                Accuracy::Mpfr { .. } => {
                    let s = Sim::<Mpfr>::new(&sw, *acc).unwrap();
                    let m = s.model(0.3, 0.8).unwrap();
                    let q0 = Mat3::identity(s.prec());
                    s.run(&m, &q0, &s.num(0.0), &s.num(20.0), |_, _| {}).unwrap().to_f64()
                }
                _ => {
                    let s = Sim::<f64>::new(&sw, *acc).unwrap();
                    let m = s.model(0.3, 0.8).unwrap();
                    s.run(&m, &Mat3::identity(53), &0.0, &20.0, |_, _| {}).unwrap().to_f64()
                }
            };
            results.push(q);
        }
        for (k, q) in results.iter().enumerate().skip(1) {
            let d = (0..3).flat_map(|i| (0..3).map(move |j| (i, j))).map(|(i, j)| (q[i][j] - results[0][i][j]).abs()).fold(0.0, f64::max);
            assert!(d < 1e-7, "rung {k}: {d:e}");
        }
    }
}

/// A high-precision result with the digits that survived recomputation.
#[derive(Clone, Debug)]
pub struct Confirmed {
    /// The value at the requested precision.
    pub value: Mpfr,
    /// |value − value at 64 more bits| (plus the method's own spread).
    pub error: f64,
    /// ⌊−log₁₀(error/|value|)⌋, capped by the precision's digits.
    pub digits: usize,
    /// Integrator statistics of the run at the requested precision.
    pub stats: crate::integrate::Stats,
}

/// The correct-digits rule: a result computed at `bits` is recomputed at
/// `bits + 64` bits (so with a tolerance 2⁻⁶⁴ tighter, as the Taylor
/// tolerance follows the precision); the digits reported are those of
/// ⌊−log₁₀(|v − v′|/|v|)⌋ (with the method's own error added to |v − v′|),
/// never more than the precision carries.
pub fn correct_digits(rel: f64, bits: u32) -> usize {
    let cap = (f64::from(bits) * std::f64::consts::LOG10_2).floor() as usize;
    if !(rel > 0.0) {
        return cap;
    }
    ((-rel.log10()).floor().max(0.0) as usize).min(cap)
}

/// The SO(3) period from Q(0) = I at `bits` (Taylor in MPFR): the period, the
/// spread of successive periods, and the statistics. `a` and `psi` are
/// decimals parsed at that precision.
pub fn period_mpfr(
    sw: &Swimmer,
    a: &str,
    psi: &str,
    bits: u32,
    opts: &PeriodOptions,
    limits: &Limits,
) -> Result<(Mpfr, f64, crate::integrate::Stats), crate::error::ClaimError> {
    let mut sim = Sim::<Mpfr>::new(sw, Accuracy::Mpfr { bits })?;
    sim.limits = limits.clone();
    let pa = Mpfr::parse_decimal(a, bits).ok_or(ParamError::Mason(f64::NAN))?;
    let pp = Mpfr::parse_decimal(psi, bits).ok_or(ParamError::Psi(f64::NAN))?;
    let model = Model::new(sim.d.p.clone(), Params::new(pa, pp)?);
    let r = sim.period(&model, &Mat3::identity(bits), opts)?;
    Ok((r.period, r.error_estimate.to_f64(), r.stats))
}

/// The SO(3) period at `bits` with its confirmed digits ([`correct_digits`]).
/// `a` and `psi` are decimals, parsed at the working precision.
pub fn confirmed_period(
    sw: &Swimmer,
    a: &str,
    psi: &str,
    bits: u32,
    opts: &PeriodOptions,
    limits: &Limits,
) -> Result<Confirmed, crate::error::ClaimError> {
    let run = |b: u32| period_mpfr(sw, a, psi, b, opts, limits);
    let (v, e1, stats) = run(bits)?;
    let (w, e2, _) = run(bits + 64)?;
    let diff = (Mpfr(rug::Float::with_val(bits + 64, &v.0)) - &w).abs().to_f64();
    let error = diff + e1.max(e2);
    let digits = correct_digits(error / v.to_f64().abs(), bits);
    Ok(Confirmed { value: v, error, digits, stats })
}
