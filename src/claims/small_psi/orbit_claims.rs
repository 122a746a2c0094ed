//! The claims measured on the sampled orbit ([`crate::measure::small_psi_orbit`]): (smallpsi-u1), τ⁽¹⁾, (smallpsi-m mag), the circle's centre and radius, and the second order, each printed claim beside its correction.

use super::*;

/// Which quantity an [`OrbitClaim`] compares.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum OrbitQuantity {
    /// `small-psi/u1`.
    U1,
    /// `small-psi/tau1` (and `/corrected`).
    Tau1 {
        /// Corrected τ̃.
        corrected: bool,
    },
    /// `small-psi/magnetic-frame`.
    MagneticFrame,
    /// `small-psi/circle-centre` (and `/corrected`).
    Centre {
        /// Corrected centre.
        corrected: bool,
    },
    /// `small-psi/circle-radius` (and `/corrected`).
    Radius {
        /// Corrected radius.
        corrected: bool,
    },
    /// `small-psi/second-order` (and `/corrected`).
    SecondOrder {
        /// Full phase.
        corrected: bool,
    },
}

/// A claim measured on sampled orbits (module docs).
pub struct OrbitClaim {
    /// What it compares.
    pub quantity: OrbitQuantity,
}

pub(super) static U1_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/u1",
    label: "smallpsi-u1",
    section: "5.1",
    statement: "[u₁, u₂] = −a(a²I + A²)⁻¹A[ς cos φ, sin φ] − (a²I + A²)⁻¹A²[−ς sin φ, cos φ], φ = a t + τ⁽⁰⁾; relative error O(ε)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: None,
};

pub(super) static TAU1_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/tau1",
    label: "sec-smallpsi exp",
    section: "5.1",
    statement: "τ⁽¹⁾ = τ̃₁ cos φ + τ̃₂ sin φ with the printed τ̃₁, τ̃₂; relative error O(ε)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: None,
};

pub(super) static TAU1C_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/tau1/corrected",
    label: "sec-smallpsi exp",
    section: "5.1",
    statement: "τ⁽¹⁾ = τ̃₁ cos φ + τ̃₂ sin φ with τ̃₁ = (Pβ₂·β₀ − ς g·U_s)/a, τ̃₂ = ς(g·U_c − Pβ₁·β₀)/a, g = [Pβ₂·β₀, −Pβ₁·β₀] (the negatives of the printed ones); relative error O(ε)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: Some("small-psi/tau1"),
};

pub(super) static MAG_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/magnetic-frame",
    label: "smallpsi-m mag",
    section: "5.2",
    statement: "Qᵀm = R₃ᵀ(a t + τ⁽⁰⁾)([0, 0, ς] + ε[−u₂, ςu₁, 0]) + O(ε²)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

pub(super) static CENTRE_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/circle-centre",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "Qᵀm ⊥ e₃ runs on a circle of centre m₀ = ε/(2 det(a²I+A²)) [2(σ₁σ₂cos ι)² − a²(β₁·PPᵀβ₁ + β₂·PPᵀβ₂), a(a² + σ₁σ₂cos ι)(β₂·Pβ₁ − β₁·Pβ₂)] + O(ε²)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

pub(super) static CENTREC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/circle-centre/corrected",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "centre m₀ = ε/(2 det(a²I+A²)) [2(σ₁σ₂cos ι)² + a² tr A², −a(a² + σ₁σ₂cos ι) tr A] + O(ε²) (two signs changed)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: Some("small-psi/circle-centre"),
};

pub(super) static RADIUS_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/circle-radius",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "radius r = ε a √(c₀ + c₁a + c₂a² + c₃a³ + c₄a⁴) / (2 det(a²I+A²)) with the printed c₀ … c₄, + O(ε²)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

pub(super) static RADIUSC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/circle-radius/corrected",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "radius r = ε a √c₄ / (2 √det(a²I+A²)) = ε a |λ₁ − λ₂| / (2√((a²+λ₁²)(a²+λ₂²))), λᵢ the eigenvalues of A, + O(ε²)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: Some("small-psi/circle-radius"),
};

pub(super) static SECOND_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/second-order",
    label: "smallpsi-m mag, sec-smallpsi",
    section: "5.1–5.2",
    statement: "Qᵀm = R₃ᵀ(a t + τ⁽⁰⁾)([0,0,ς] + ε[−u₂⁽¹⁾, ςu₁⁽¹⁾, 0] + ε²[−u⁽²⁾·β₂, ςu⁽²⁾·β₁, −ς|u⁽¹⁾|²/2]) + O(ε³), as printed, with the derived u⁽²⁾ (affine in cos 2φ, sin 2φ)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

pub(super) static SECONDC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/second-order/corrected",
    label: "smallpsi-m mag, sec-smallpsi",
    section: "5.1–5.2",
    statement: "Qᵀm = R₃ᵀ(a t + τ⁽⁰⁾ + ετ⁽¹⁾)(same vector) + O(ε³): the rotation at the full phase, with the corrected τ⁽¹⁾ and the derived u⁽²⁾",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: Some("small-psi/second-order"),
};

/// ε of the second-order studies (the error ε³ must stay resolvable in f64).
pub const SECOND_EPS: [f64; 4] = [0.08, 0.04, 0.02, 0.01];

/// The second-order sweep of a.
pub const SECOND_A: [f64; 4] = [1e-2, 1e-1, 1.0, 10.0];

/// The quick second-order sweep of ε (the full one: the O(ε²) term the
/// printed formula drops is small for some swimmers, e.g. ι ≈ 0.01, and
/// shows only below ε ≈ 0.02).
pub const SECOND_EPS_QUICK: [f64; 4] = SECOND_EPS;

impl OrbitClaim {
    fn second(&self) -> bool {
        matches!(self.quantity, OrbitQuantity::SecondOrder { .. })
    }
    fn sweep(&self) -> &'static [f64] {
        if self.second() { &SECOND_A } else { &SWEEP_A }
    }
    fn relative(&self) -> bool {
        matches!(self.quantity, OrbitQuantity::U1 | OrbitQuantity::Tau1 { .. })
    }

    /// One block: (predicted, measured, note).
    fn block<R: SimReal>(&self, sim: &Sim<R>, o: &Orbit<R>) -> Result<(Vec<R>, Vec<R>, String), ClaimError> {
        let d = &sim.d;
        let n = o.q.len();
        let fo = FirstOrder::new(d, &o.a, &o.varsigma).ok_or_else(|| ClaimError::Measurement {
            claim: self.quantity.info().id.into(),
            reason: "a²I + A² is singular".into(),
        })?;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        let mut note = String::new();
        match self.quantity {
            OrbitQuantity::U1 => {
                for k in 0..n {
                    pred.extend(fo.u(&o.phi(k)));
                    meas.extend(o.u(d, k));
                }
            }
            OrbitQuantity::Tau1 { corrected } => {
                let (t1, t2) = tau_tilde(d, &fo, corrected);
                for k in 0..n {
                    let phi = o.phi(k);
                    pred.push(t1.clone() * &phi.cos() + &(t2.clone() * &phi.sin()));
                    meas.push((o.tau[k].clone() - &o.tau0[k]) / &o.eps);
                }
            }
            OrbitQuantity::MagneticFrame => {
                for k in 0..n {
                    pred.extend(m_first(&fo, &o.phi(k), &o.eps).0);
                    meas.extend(o.m(d, k).0);
                }
            }
            OrbitQuantity::Centre { .. } | OrbitQuantity::Radius { .. } => {
                let (x, y): (Vec<f64>, Vec<f64>) = (0..n)
                    .map(|k| {
                        let m = o.m(d, k);
                        (m.0[0].to_f64(), m.0[1].to_f64())
                    })
                    .unzip();
                let c = fit::circle(&x, &y).ok_or_else(|| ClaimError::Measurement {
                    claim: self.quantity.info().id.into(),
                    reason: "the circle fit failed".into(),
                })?;
                note = format!("Kåsa fit: centre ({:.6e}, {:.6e}), r {:.6e}, geometric RMS residual {:.2e}", c.cx, c.cy, c.r, c.residual);
                if let OrbitQuantity::Centre { corrected } = self.quantity {
                    pred.extend(centre(d, &o.a, &o.eps, corrected));
                    meas.push(sim.num(c.cx));
                    meas.push(sim.num(c.cy));
                }
                if let OrbitQuantity::Radius { corrected } = self.quantity {
                    pred.push(radius(d, &o.a, &o.varsigma, &o.eps, corrected));
                    meas.push(sim.num(c.r));
                }
            }
            OrbitQuantity::SecondOrder { corrected } => {
                let so = SecondOrder::new(d, &o.a, &o.varsigma).ok_or_else(|| ClaimError::Measurement {
                    claim: self.quantity.info().id.into(),
                    reason: "A or A² + 4a²I is singular".into(),
                })?;
                for k in 0..n {
                    pred.extend(m_second(&so, &o.phi(k), &o.eps, corrected).0);
                    meas.extend(o.m(d, k).0);
                }
            }
        }
        Ok((pred, meas, note))
    }
}

pub(super) fn norm<R: Real>(v: &[R]) -> R {
    let mut s = v[0].zero_like();
    for x in v {
        s.add_mul(x, x);
    }
    s.sqrt()
}

impl Measure for OrbitClaim {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let bl = blocks(pt, self.sweep());
        let orbits: Vec<Arc<Orbit<R>>> =
            bl.par_iter().map(|&(a, psi)| cached_orbit(sim, a, psi, SAMPLES)).collect::<Result<_, _>>()?;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        let mut notes = Vec::new();
        let mut phys_pred = Vec::new();
        let mut phys_meas = Vec::new();
        let mut weights = Vec::new();
        for o in &orbits {
            let (p, m, note) = self.block(sim, o)?;
            phys_pred.extend(p.iter().map(Real::to_f64));
            phys_meas.extend(m.iter().map(Real::to_f64));
            let scale = if self.relative() {
                norm(&m)
            } else {
                FirstOrder::new(&sim.d, &o.a, &o.varsigma).map(|f| f.rms()).unwrap_or_else(|| o.a.like(1.0))
            };
            let err = {
                let dv: Vec<R> = p.iter().zip(&m).map(|(x, y)| x.clone() - y).collect();
                (norm(&dv) / &(if self.relative() { norm(&m) } else { o.a.like(1.0) })).to_f64()
            };
            notes.push(format!(
                "a={:.0e} ς={:+}: {} {:.3e}{}",
                o.a.to_f64(),
                o.varsigma.to_f64(),
                if self.relative() { "rel" } else { "abs" },
                err,
                if note.is_empty() { String::new() } else { format!(" ({note})") }
            ));
            let inv = o.a.like(1.0) / &scale;
            weights.push(format!("{:.6e} (a = {:.0e})", inv.to_f64(), o.a.to_f64()));
            pred.extend(p.into_iter().map(|x| x * &inv));
            meas.extend(m.into_iter().map(|x| x * &inv));
        }
        let head = if pt.eps.is_some() {
            "blocks weighted by 1/scale (relative: ‖meas‖; absolute: ‖u⁽¹⁾‖ rms); per block".to_string()
        } else {
            "one block".to_string()
        };
        let stride = match self.quantity {
            OrbitQuantity::U1 | OrbitQuantity::Centre { .. } => 2,
            OrbitQuantity::Tau1 { .. } | OrbitQuantity::Radius { .. } => 1,
            OrbitQuantity::MagneticFrame | OrbitQuantity::SecondOrder { .. } => 3,
        };
        let mut raw = Comparison::vector(pred, meas).with_stride(stride).with_note(format!("{head}: {}", notes.join("; ")));
        raw.physical = Some(crate::claims::Physical {
            predicted: phys_pred,
            measured: phys_meas,
            normalisation: format!(
                "each block multiplied by {} ({}) before pooling: {}",
                if self.relative() { "1/‖meas‖" } else { "1/(rms ‖u⁽¹⁾‖)" },
                if self.relative() { "relative" } else { "absolute" },
                weights.join(", ")
            ),
        });
        Ok(raw)
    }
}

impl OrbitQuantity {
    /// The claim that measures this quantity.
    pub fn info(self) -> &'static ClaimInfo {
        match self {
            OrbitQuantity::U1 => &U1_INFO,
            OrbitQuantity::Tau1 { corrected: false } => &TAU1_INFO,
            OrbitQuantity::Tau1 { corrected: true } => &TAU1C_INFO,
            OrbitQuantity::MagneticFrame => &MAG_INFO,
            OrbitQuantity::Centre { corrected: false } => &CENTRE_INFO,
            OrbitQuantity::Centre { corrected: true } => &CENTREC_INFO,
            OrbitQuantity::Radius { corrected: false } => &RADIUS_INFO,
            OrbitQuantity::Radius { corrected: true } => &RADIUSC_INFO,
            OrbitQuantity::SecondOrder { corrected: false } => &SECOND_INFO,
            OrbitQuantity::SecondOrder { corrected: true } => &SECONDC_INFO,
        }
    }
}

/// The sweeps in ε of the orbit claims: at the largest a of the sweep
/// (quick: [`QUICK_A_MAX`]).
const ORBIT_DESIGN: Design = Design::with_local(
    |_, quick| if quick { sweep_points(&STUDY_EPS_QUICK, QUICK_A_MAX) } else { sweep_points(&STUDY_EPS, SWEEP_A[SWEEP_A.len() - 1]) },
    |_, pt| sweep_local(pt),
);

/// The sweeps in ε of the second-order claims, at the largest a of their sweep.
const SECOND_DESIGN: Design = Design::with_local(
    |_, quick| sweep_points(if quick { &SECOND_EPS_QUICK } else { &SECOND_EPS }, SECOND_A[SECOND_A.len() - 1]),
    |_, pt| sweep_local(pt),
);

/// The row of the claim on `quantity`: small ε, fitted in ε, from the f64
/// rungs up to 192 bits. The corrected centre and radius are right to
/// O(ε³), an error of 10⁻¹⁰ at ε = 10⁻³ that the f64 rungs (integration
/// error 10⁻¹¹) do not resolve 10³× below on some swimmers (and τ̃ likewise
/// at the smallest ε); those points climb to the MPFR rungs, whose orbits
/// start by Newton's method after an f64 transient
/// ([`crate::measure::small_psi_orbit`]) and cost a few field turns.
pub fn orbit_row(quantity: OrbitQuantity) -> Box<dyn Claim> {
    let c = OrbitClaim { quantity };
    let design = if c.second() { SECOND_DESIGN } else { ORBIT_DESIGN };
    Row::new(quantity.info(), Regime::SmallEps, Param::Eps, design, Rungs::new(Rung::Dop853Fine, Rung::Mpfr192), c).boxed()
}
