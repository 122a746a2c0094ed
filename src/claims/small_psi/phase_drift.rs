//! `small-psi/phase-drift`: the O(ε²) drift of the phase τ⁽⁰⁾.

use super::*;

/// `small-psi/phase-drift` (derived, not printed; derivations/small-psi.md):
/// the mean of τ̇⁽²⁾ makes the phase drift, τ⁽⁰⁾ ↦ τ⁽⁰⁾ + ε²d₂t, with
/// d₂ = ς(−(a/2) U_c×U_s + (Pβ₁·β₀ τ̃₂ − ς Pβ₂·β₀ τ̃₁)/2 + u₀·[Pβ₂·β₀, −Pβ₁·β₀])
/// ([`SecondOrder::drift`]). Since τ(t + T) = τ(t) − aT + 2π over one
/// period T of the motion in the magnetic frame, the drift is 2π/T − a:
/// measured from the SO(3) period T of (sysQ) ([`crate::period`]) as
/// (2π/T − a)/ε², against d₂; relative error O(ε²) (the drift is even in ε:
/// ε ↦ −ε is the half-period time shift of the field). Blocks over a as in
/// the other sweeps.
pub struct PhaseDrift;

pub(super) static DRIFT_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/phase-drift",
    label: "sec-smallpsi (derived)",
    section: "5.1",
    statement: "derived, not in the paper: the magnetic-frame period is T = 2π/(a + ε²d₂) + …, d₂ = ⟨τ̇⁽²⁾⟩; relative error of (2π/T − a)/ε² O(ε²)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Relative },
    corrects: None,
};

/// The a of the drift sweep (at a ≥ 10 the drift, ~ε²/a, is below what the
/// period resolves in f64 once divided by ε²; there d₂ tends to the
/// large-a drift rate of section 4, see derivations/small-psi.md).
pub const DRIFT_A: [f64; 3] = [1e-2, 1e-1, 1.0];

/// ε of the drift studies.
pub const DRIFT_EPS: [f64; 5] = [0.16, 0.08, 0.04, 0.02, 0.01];

/// ε of the quick drift studies (half octaves; the drift divided by ε² loses
/// resolution fast as ε decreases).
pub const DRIFT_EPS_QUICK: [f64; 6] = [0.16, 0.113_137_084_989_847_6, 0.08, 0.056_568_542_494_923_8, 0.04, 0.028_284_271_247_461_9];

impl Measure for PhaseDrift {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let bl = blocks(pt, &DRIFT_A);
        let d = &sim.d;
        let res: Vec<(R, R, f64, String)> = bl
            .par_iter()
            .map(|&(a, psi)| -> Result<(R, R, f64, String), ClaimError> {
                let model = sim.model(a, psi)?;
                let pr = &model.params;
                let (av, eps, varsigma) = (pr.a.clone(), pr.sin_psi.clone(), pr.varsigma());
                let so = SecondOrder::new(d, &av, &varsigma).ok_or_else(|| ClaimError::Measurement {
                    claim: DRIFT_INFO.id.into(),
                    reason: "A or A² + 4a²I is singular".into(),
                })?;
                let q0 = first_order_start(d, &so.first, &eps);
                let t_tr = transient::small_psi(d, eps.to_f64());
                let opts = crate::period::PeriodOptions { transient: t_tr, periods: 2, max_time: 3.0 * TAU / a + 100.0 };
                let r = sim.period(&model, &q0, &opts)?;
                let e2 = eps.clone() * &eps;
                let two_pi = R::pi(sim.prec()) * &av.like(2.0);
                let meas = (two_pi.clone() / &r.period - &av) / &e2;
                // δ(2π/T)/ε² = 2π δT/(T² ε²)
                let own = (two_pi / &(r.period.clone() * &r.period * &e2)).to_f64() * r.error_estimate.to_f64();
                let rel = ((so.drift.clone() - &meas) / &meas).abs().to_f64();
                let note = format!("a={a:.0e} ς={:+}: d₂ {:.6e} measured {:.6e} rel {rel:.2e}", varsigma.to_f64(), so.drift.to_f64(), meas.to_f64());
                Ok((so.drift, meas, own, note))
            })
            .collect::<Result<_, _>>()?;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        let mut own: f64 = 0.0;
        let mut notes = Vec::new();
        for (p, m, o, note) in res {
            let inv = m.like(1.0) / &m.abs();
            own = own.hypot(o * inv.to_f64());
            pred.push(p * &inv);
            meas.push(m * &inv);
            notes.push(note);
        }
        Ok(Comparison::vector(pred, meas).with_stride(1).with_own_error(own).with_note(format!("blocks weighted by 1/|measured|: {}", notes.join("; "))))
    }
}

impl PhaseDrift {
    /// The claim's row: a sweep in ε at the largest a of the drift sweep,
    /// from DOP853 up to 192 bits (the MPFR rungs where f64 does not resolve
    /// the error at the smallest ε).
    pub fn row(self) -> Box<dyn Claim> {
        let design = Design::with_local(
            |_, quick| sweep_points(if quick { &DRIFT_EPS_QUICK } else { &DRIFT_EPS }, DRIFT_A[DRIFT_A.len() - 1]),
            |_, pt| sweep_local(pt),
        );
        Row::new(&DRIFT_INFO, Regime::SmallEps, Param::Eps, design, Rungs::new(Rung::Dop853Fine, Rung::Mpfr192), self).boxed()
    }
}
