//! `high-a/drift-rate`: the slow drift of the phase (tau eq).

use super::*;

/// `high-a/drift-rate` (tau eq): τ(t) = τ₀ − ε ς σ₁σ₂ sin²ψ t/(2 cos ι) +
/// O(ε²): the drift rate is −ς σ₁σ₂ sin²ψ/(2 a cos ι), relative error O(1/a).
///
/// Measured: from the family frame at τ = 0, after the transient of
/// [`transient::high_a`], τ ([`tau_lab`]) is sampled once per period of the
/// motion relative to the field — at the crossings of a Poincaré section of
/// (sysQ) through the state at the end of the transient — over the window of
/// [`drift_window`] (τ turns by [`DRIFT_WINDOW`](crate::tolerances::DRIFT_WINDOW) rad), and fitted by a line
/// ([`crate::fit::line`]); the slope's standard error is the measurement's
/// own error.
///
/// Removing the fast oscillation: at the section crossings the attitude of
/// the body relative to the field repeats (after the transient (sysQ) is on a
/// periodic orbit), so every sample sees the same phase of the fast
/// oscillation and consecutive samples differ by exactly the same rotation
/// about e₃; the line is then exact up to the transient's tail and the
/// integration error. Stroboscopic sampling at the field period 2π/a is
/// not: the orbit's period differs from 2π/a, the sampled phase slips slowly
/// and the O(1/a) fast oscillation u⁽¹⁾ leaks into the fit as a slow
/// modulation (relative slope errors of 3·10⁻⁴–1.3·10⁻² at a = 5…40 on the
/// paper's helix, erratic in a and far above the error being measured);
/// averaging e₁, e₂ over each field period removes u⁽¹⁾ (zero mean) but
/// leaves a bias of up to 1.5·10⁻⁶ (3 % of the error at a = 5) that the fit's
/// standard error (10⁻⁹) does not show. `derivations/high-a.md` has the
/// table ([`Sampling`] keeps all three for the tests).
///
/// From [`DRIFT_ORBIT_A_MIN`](crate::tolerances::DRIFT_ORBIT_A_MIN) (a = 30) the
/// study measures on the MPFR rungs only, 128 bits checked at 192 (the f64
/// window's field turns grow like a²). At the MPFR rungs the transient
/// (10³–10⁴ field turns) is not integrated:
/// the state at its end is taken from an f64 run and the periodic orbit is
/// found by Newton's method at the working precision ([`orbit_drift`]); τ is
/// then sampled and fitted the same way over `ORBIT_FIT_PERIODS` periods.
/// That costs a few one-period integrations whatever a is, and resolves the
/// error where the f64 rungs cannot: the printed rate turns out right to
/// O(1/a²), and at a = 20 its relative error 2.7·10⁻⁶ is within 1000× of the
/// DOP853(10⁻¹²) error (4·10⁻⁸).
pub struct DriftRate;

pub(super) static DRIFT_INFO: ClaimInfo = ClaimInfo {
    id: "high-a/drift-rate",
    label: "tau eq",
    section: "4.2",
    statement: "τ(t) = τ₀ − ς σ₁σ₂ sin²ψ t / (2 a cos ι) + …: the slow rotation of the body about the average field",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::InvA, order: 1.0, norm: ErrorNorm::Relative },
    corrects: None,
};

/// ψ of the drift-rate study, on both sides of π/2.
pub(super) const DRIFT_PSIS: [f64; 2] = [0.5, PI - 0.5];

/// Periods fitted on the converged orbit at the MPFR rungs: three section
/// crossings, the first of them the return that ended Newton's method. On
/// the orbit the body repeats its attitude relative to the field at each
/// crossing, turned about e₃ by the same angle, so the samples lie on a line
/// to the working precision and more only repeat it (the slope moved by
/// less than 10⁻¹⁶ of itself from four periods to two on random swimmers 12
/// and 14 of seed 2026; the fit's standard error is 10⁻⁵⁹–10⁻⁵³).
pub const ORBIT_FIT_PERIODS: usize = 2;

impl Measure for DriftRate {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let pred = tau1_printed(&sim.d, &model.params) / &model.params.a;
        if pt.a >= crate::tolerances::MULTISCALE_A_MIN {
            // a-independent cost: the transient by stroboscopic averaging, the orbit by Newton
            let (o, sam) = crate::multiscale::drift_rate_multiscale(sim, &model, ORBIT_FIT_PERIODS)?;
            return Ok(Comparison::scalar(pred, o.slope.clone()).with_own_error(o.slope_stderr).with_note(format!(
                "transient to t = {:.1} by {}; periodic orbit by Newton on the return map ({} steps, residual {:.1e}); {} section crossings; slope ± {:.1e} (fit)",
                sam.t,
                crate::multiscale::transient_method(&sam),
                o.iterations,
                o.residual,
                o.crossings,
                o.slope_stderr
            )));
        }
        if let crate::sim::Accuracy::Mpfr { .. } = sim.acc {
            // the transient in f64, then the orbit by Newton at the working precision
            let m64 = Model::new(Mat3(sim.d.p.to_f64()), Params::new(pt.a, pt.psi)?);
            let q0 = Mat3(q_on_family(&sim.d, &model.params).to_f64());
            let t_tr = transient::high_a(&sim.d, pt.psi, &Vec3(q0.col(2).0));
            let form = crate::dynamics::QColumns(m64);
            let y0 = crate::dynamics::Form::state(&form, &0.0, &q0);
            let mut st = Dop853::new(&form, 0.0, &y0, Dop853Options::with_tol(1e-12))?;
            integrate_to(&mut st, &t_tr, &Default::default(), |_| std::ops::ControlFlow::Continue(()))?;
            let q_tr = crate::dynamics::Form::rotation(&form, &t_tr, st.y());
            let q_star = orthonormalised(&Mat3::from_f64(q_tr.0, sim.prec()));
            let o = orbit_drift(sim, &model, &q_star, ORBIT_FIT_PERIODS)?;
            return Ok(Comparison::scalar(pred, o.slope.clone()).with_own_error(o.slope_stderr).with_note(format!(
                "periodic orbit by Newton on the return map ({} steps, residual {:.1e}) from the f64 state at t = {t_tr:.1}; {} section crossings; T_Q = {}; slope ± {:.1e} (fit)",
                o.iterations,
                o.residual,
                o.crossings,
                o.period.to_decimal(25),
                o.slope_stderr
            )));
        }
        let window = drift_window(&sim.d, pt.a, pt.psi);
        let fit = drift_fit(sim, &model, window, Sampling::Section)?;
        Ok(Comparison::scalar(pred, sim.num(0.0) + &R::from_f64(fit.slope, sim.prec()))
            .with_own_error(fit.slope_stderr)
            .with_note(format!(
                "{} section samples on t ∈ [{:.1}, {:.1}]; slope {:.6e} ± {:.1e} (fit), rms residual {:.1e} rad",
                fit.samples,
                fit.t_start,
                fit.t_start + fit.window,
                fit.slope,
                fit.slope_stderr,
                fit.residual
            )))
    }
}
