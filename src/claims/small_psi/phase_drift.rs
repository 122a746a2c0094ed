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
        let res: Vec<(R, R, f64, String, [R; 3])> = bl
            .par_iter()
            .map(|&(a, psi)| -> Result<(R, R, f64, String, [R; 3]), ClaimError> {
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
                Ok((so.drift.clone(), meas, own, note, drift_terms(d, &so)))
            })
            .collect::<Result<_, _>>()?;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        let mut own: f64 = 0.0;
        let mut notes = Vec::new();
        let mut terms: Vec<Term<R>> = DRIFT_TERMS.iter().map(|name| Term { name, values: Vec::new() }).collect();
        for (p, m, o, note, t) in res {
            let inv = m.like(1.0) / &m.abs();
            own = own.hypot(o * inv.to_f64());
            pred.push(p * &inv);
            meas.push(m * &inv);
            notes.push(note);
            for (term, v) in terms.iter_mut().zip(t) {
                term.values.push(v * &inv);
            }
        }
        Ok(Comparison::vector(pred, meas)
            .with_stride(1)
            .with_own_error(own)
            .with_terms(terms)
            .with_note(format!("blocks weighted by 1/|measured|: {}", notes.join("; "))))
    }
}

/// The three terms of d₂ ([`SecondOrder::drift`]).
const DRIFT_TERMS: [&str; 3] = ["−ς(a/2) U_c×U_s", "ς(Pβ₁·β₀ τ̃₂ − ς Pβ₂·β₀ τ̃₁)/2", "ς u₀·[Pβ₂·β₀, −Pβ₁·β₀]"];

/// d₂ = ς(−(a/2) U_c×U_s + (Pβ₁·β₀ τ̃₂ − ς Pβ₂·β₀ τ̃₁)/2 + u₀·[Pβ₂·β₀, −Pβ₁·β₀])
/// term by term (`DRIFT_TERMS`); their sum is [`SecondOrder::drift`].
pub fn drift_terms<R: Real>(d: &Derived<R>, so: &SecondOrder<R>) -> [R; 3] {
    let fo = &so.first;
    let vs = &fo.varsigma;
    let half = fo.a.like(0.5);
    let (p01, p02) = (d.beta_p_beta(0, 1), d.beta_p_beta(0, 2));
    let (t1, t2) = &so.tau1;
    let g = [p02.clone(), -p01.clone()];
    [
        -(vs.clone() * &fo.a * &half * &v2_cross(&fo.uc, &fo.us)),
        vs.clone() * &(p01 * t2 - &(vs.clone() * &p02 * t1)) * &half,
        vs.clone() * &v2_dot(&so.u0, &g),
    ]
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The terms of d₂ and of the second-order Qᵀm add up to the formulas
    /// (so perturbing a term perturbs the printed prediction), and the phase
    /// term is the derivative of the prediction along ετ⁽¹⁾.
    #[test]
    fn the_terms_add_up_to_the_predictions() {
        for sw in [Swimmer::paper_helix(), crate::swimmer::file::shipped("generic-body").unwrap()] {
            let d = &sw.d;
            for (a, vs) in [(0.05, 1.0), (0.7, -1.0), (20.0, 1.0)] {
                let so = SecondOrder::new(d, &a, &vs).unwrap();
                let t = drift_terms(d, &so);
                assert!((t.iter().sum::<f64>() - so.drift).abs() <= 1e-12 * so.drift.abs().max(1.0), "{t:?} vs {}", so.drift);
                let eps = 0.03;
                for phi in [0.3, 2.0, 4.4] {
                    for full in [false, true] {
                        let m = m_second(&so, &phi, &eps, full);
                        let terms = second_order_terms(&so, &phi, &eps, full);
                        for k in 0..3 {
                            let sum: f64 = terms.iter().filter(|(n, _)| !n.contains("phase")).map(|(_, v)| v[k]).sum();
                            assert!((sum - m.0[k]).abs() < 1e-14, "{k}: {sum} vs {}", m.0[k]);
                        }
                        if full {
                            // δ in τ⁽¹⁾ moves the prediction by δ·(phase term)
                            let h = 1e-6;
                            let tau1 = eps * so.tau1_at(&phi);
                            let inner = rot3_t(&(-(phi + tau1)), &m);
                            let moved = rot3_t(&(phi + tau1 * (1.0 + h)), &inner);
                            let (_, phase) = terms.iter().find(|(n, _)| n.contains("phase")).unwrap();
                            for k in 0..3 {
                                assert!(((moved.0[k] - m.0[k]) / h - phase[k]).abs() < 1e-6 * tau1.abs().max(1e-3), "{k}");
                            }
                        }
                    }
                }
            }
        }
    }
}
