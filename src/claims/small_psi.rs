//! Claims of section 5: asymptotic dynamics at small ε = sin ψ.
//!
//! Near the stable family $e_3 = \varsigma\beta_0$ ($\varsigma = \operatorname{sign}\cos\psi$)
//! the lab frame is
//!
//! $$e_i = \exp(\[\eta\times\])\\, e_i^{(0)}(\tau), \qquad \eta = \varepsilon u^{(1)} + \varepsilon^2 u^{(2)} + \dots,$$
//!
//! $$e_1^{(0)} = \cos\tau\\, \beta_1 + \varsigma\sin\tau\\, \beta_2, \qquad e_2^{(0)} = -\sin\tau\\, \beta_1 + \varsigma\cos\tau\\, \beta_2, \qquad e_3^{(0)} = \varsigma\beta_0,$$
//!
//! and $\tau = \tau^{(0)} + \varepsilon\tau^{(1)} + \varepsilon^2\tau^{(2)}$. The first-order tilt
//! $u^{(1)} = u_1\beta_1 + u_2\beta_2$ solves
//!
//! $$\dot u = -A u - A\\, w(\varphi), \qquad \varphi = a t + \tau^{(0)} \qquad \text{(smallpsi-u1)},$$
//!
//! and the magnetic moment seen in the magnetic frame, $Q^{T} m$, runs on a
//! circle (smallpsi-m mag).
//!
//! Every printed formula of the section is encoded as printed; where the
//! numbers refute one, a `…/corrected` claim carries the corrected formula,
//! derived in `derivations/small-psi.md`. The second-order solution u⁽²⁾,
//! τ⁽²⁾, which the paper does not print, is derived there and encoded in
//! [`SecondOrder`].
//!
//! # How the numerical claims measure
//! [`orbit`] starts (sysQ) on the first-order solution, discards a transient
//! of (ln(1/ε) + [`SMALL_PSI_TRANSIENT_DECADES`]·ln 10)/r (r the slower
//! relaxation rate), and samples Q at [`SAMPLES`] equispaced times over one
//! fast period 2π/a, integrating to each sample time ([`sample_exact`]).
//! The grid is locked to the orbit's own phase (φ ≈ 0 at the first sample,
//! from the phase measured at the end of the transient): the phase is a
//! neutral direction, so integration errors shift it without decay, and
//! without the lock the engine's rung-to-rung difference would measure the
//! phase error instead of the error of the quantity. From each sample: the lab frame E = Q R₃(−at)
//! ([`lab_frame`]); the phase τ = atan2(ς e₁·β₂, e₁·β₁), which is
//! τ⁽⁰⁾ + ετ⁽¹⁾ + O(ε²) because u⁽¹⁾ × e₁⁽⁰⁾ ∥ β₀; τ⁽⁰⁾ as the constant and
//! linear part of a least-squares fit of τ by 1, t, cos kat, sin kat
//! (k = 1, 2, 3), the linear term absorbing the O(ε²) drift of the phase;
//! u⁽¹⁾ = (−ς e₃·β₂, ς e₃·β₁)/ε, from e₃ = ςβ₀ + ε u⁽¹⁾ × ςβ₀ + O(ε²);
//! and Qᵀm.
//!
//! # Points: one block or a sweep of a
//! A point with `eps = None` is one block: the Mason number `a` and cone
//! angle `psi` given. A point with `eps = Some(ε)` is a sweep: the claim
//! measures every a of its sweep up to the point's `a`, each at ψ = asin ε (ς = +1) and at
//! π − asin ε (ς = −1), and concatenates the blocks, each divided by its own
//! scale (the norm of its measurement for relative claims, the first-order
//! amplitude ‖u⁽¹⁾‖ₘₛ of the printed (smallpsi-u1) for absolute ones, both
//! independent of ε at leading order), so that every a weighs alike and the
//! log–log fit over ε is the fit of one power law. The per-block errors are
//! in the note of each point. Studies are sweeps (quick studies: fewer,
//! larger ε, and a only up to [`QUICK_A_MAX`]). Orbits are memoised per process ([`cached_orbit`]) and
//! shared by the claims.

use std::f64::consts::{PI, TAU};
use std::sync::Arc;

use rayon::prelude::*;

use super::regime::{OutOfRegime, eps_of, small_eps};
use super::regime::Regime;
use super::table::{Design, Param, Row};
use super::{AsymptoticParam, Claim, ClaimInfo, ClaimKind, ErrorNorm, Measure, Point, Raw};
use crate::dynamics::{Model, Params};
use crate::error::ClaimError;
use crate::fit;
use crate::linalg::{Mat3, Vec3};
use crate::measure::small_psi_orbit::*;
use crate::measure::transient;
use crate::paper::small_psi::*;
use crate::real::Real;
use crate::sim::{Rung, Rungs, Sim, SimReal};
use crate::swimmer::random::RandomSpec;
use crate::swimmer::{Derived, Swimmer};
use crate::tolerances::REGIME_FACTOR;

/// All claims of section 5.
pub fn claims() -> Vec<Box<dyn Claim>> {
    vec![
        eps_row(false, (&RHSC_INFO, &RHS_INFO), RhsExpansion { corrected: false }),
        eps_row(true, (&RHSC_INFO, &RHS_INFO), RhsExpansion { corrected: true }),
        eps_row(false, (&ZSC_INFO, &ZS_INFO), ZerothSol { corrected: false }),
        eps_row(true, (&ZSC_INFO, &ZS_INFO), ZerothSol { corrected: true }),
        eps_row(false, (&FOEC_INFO, &FOE_INFO), FirstOrderEq { corrected: false }),
        eps_row(true, (&FOEC_INFO, &FOE_INFO), FirstOrderEq { corrected: true }),
        Box::new(OrbitClaim { what: What::U1 }),
        Box::new(OrbitClaim { what: What::Tau1 { corrected: false } }),
        Box::new(OrbitClaim { what: What::Tau1 { corrected: true } }),
        Box::new(Limits { large_a: true }),
        Box::new(Limits { large_a: false }),
        eps_row(false, (&SOEC_INFO, &SOE_INFO), SecondOrderEq { corrected: false }),
        eps_row(true, (&SOEC_INFO, &SOE_INFO), SecondOrderEq { corrected: true }),
        Box::new(OrbitClaim { what: What::MagneticFrame }),
        Box::new(DetIdentity),
        Box::new(OrbitClaim { what: What::Centre { corrected: false } }),
        Box::new(OrbitClaim { what: What::Centre { corrected: true } }),
        Box::new(OrbitClaim { what: What::Radius { corrected: false } }),
        Box::new(OrbitClaim { what: What::Radius { corrected: true } }),
        Box::new(OrbitClaim { what: What::SecondOrder { corrected: false } }),
        Box::new(OrbitClaim { what: What::SecondOrder { corrected: true } }),
        Box::new(PhaseDrift),
        eps_row(false, (&FIELDC_INFO, &FIELD_INFO), FieldInMagneticFrame { corrected: false }),
        eps_row(true, (&FIELDC_INFO, &FIELD_INFO), FieldInMagneticFrame { corrected: true }),
    ]
}

/// Samples per fast period 2π/a (the circle of Qᵀm is run twice in it).
pub const SAMPLES: usize = 32;

/// The Mason numbers of the sweeps: 10⁻³ … 10².
pub const SWEEP_A: [f64; 6] = [1e-3, 1e-2, 1e-1, 1.0, 10.0, 100.0];
/// ε of the first-order studies: 10⁻¹ … 10⁻³ by half decades.
pub const STUDY_EPS: [f64; 5] = [1e-1, 0.031_622_776_601_683_79, 1e-2, 0.003_162_277_660_168_379, 1e-3];
/// ε of the quick first-order studies: 10⁻¹ … 10^(−9/4) by quarter decades.
/// They reach ε ≈ 0.006 so that the first-order error (O(ε) relative) falls
/// well below a wrong constant of 1 %: at ε = 0.018 it is still a few per
/// cent on some swimmers. The a of the sweep stop at [`QUICK_A_MAX`].
pub const STUDY_EPS_QUICK: [f64; 6] = [
    1e-1,
    0.056_234_132_519_034_91,
    0.031_622_776_601_683_79,
    0.017_782_794_100_389_23,
    1e-2,
    0.005_623_413_251_903_491,
];

// ---------------------------------------------------------- the orbit

// -------------------------------------------------------- regime, points

/// The blocks (a, ψ) of a point (module docs): for a sweep, the a of the
/// sweep up to the point's own a.
fn blocks(pt: &Point, sweep: &[f64]) -> Vec<(f64, f64)> {
    match pt.eps {
        Some(e) => {
            let s = e.asin();
            sweep.iter().filter(|&&a| a <= pt.a * (1.0 + 1e-9)).flat_map(|&a| [(a, s), (a, PI - s)]).collect()
        }
        None => vec![(pt.a, pt.psi)],
    }
}

/// Local study of a sweep point: ε, ε/2, … ε/16 (five points, as every
/// `check`).
fn sweep_local(pt: &Point) -> Vec<Point> {
    match pt.eps {
        Some(e) => LOCAL_EPS_FACTORS.iter().map(|f| Point { eps: Some(e * f), ..*pt }).collect(),
        None => vec![*pt],
    }
}

/// The factors of ε of a local study (`check`).
const LOCAL_EPS_FACTORS: [f64; 5] = [1.0, 0.5, 0.25, 0.125, 0.0625];

/// Sweep points at each ε, sweeping the a up to `a_max`.
fn sweep_points(eps: &[f64], a_max: f64) -> Vec<Point> {
    eps.iter().map(|&e| Point::with_eps(a_max, e.asin(), e)).collect()
}

/// Largest a of the quick first-order sweeps (a = 10² alone costs more than
/// the rest of a quick sweep; the full studies reach it).
pub const QUICK_A_MAX: f64 = 10.0;

// ------------------------------------------------------ the orbit claims

/// Which quantity an [`OrbitClaim`] compares.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum What {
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
    pub what: What,
}

static U1_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/u1",
    label: "smallpsi-u1",
    section: "5.1",
    statement: "[u₁, u₂] = −a(a²I + A²)⁻¹A[ς cos φ, sin φ] − (a²I + A²)⁻¹A²[−ς sin φ, cos φ], φ = a t + τ⁽⁰⁾; relative error O(ε)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: None,
};
static TAU1_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/tau1",
    label: "sec-smallpsi exp",
    section: "5.1",
    statement: "τ⁽¹⁾ = τ̃₁ cos φ + τ̃₂ sin φ with the printed τ̃₁, τ̃₂; relative error O(ε)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: None,
};
static TAU1C_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/tau1/corrected",
    label: "sec-smallpsi exp",
    section: "5.1",
    statement: "τ⁽¹⁾ = τ̃₁ cos φ + τ̃₂ sin φ with τ̃₁ = (Pβ₂·β₀ − ς g·U_s)/a, τ̃₂ = ς(g·U_c − Pβ₁·β₀)/a, g = [Pβ₂·β₀, −Pβ₁·β₀] (the negatives of the printed ones); relative error O(ε)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: Some("small-psi/tau1"),
};
static MAG_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/magnetic-frame",
    label: "smallpsi-m mag",
    section: "5.2",
    statement: "Qᵀm = R₃ᵀ(a t + τ⁽⁰⁾)([0, 0, ς] + ε[−u₂, ςu₁, 0]) + O(ε²)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: None,
};
static CENTRE_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/circle-centre",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "Qᵀm ⊥ e₃ runs on a circle of centre m₀ = ε/(2 det(a²I+A²)) [2(σ₁σ₂cos ι)² − a²(β₁·PPᵀβ₁ + β₂·PPᵀβ₂), a(a² + σ₁σ₂cos ι)(β₂·Pβ₁ − β₁·Pβ₂)] + O(ε²)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: None,
};
static CENTREC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/circle-centre/corrected",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "centre m₀ = ε/(2 det(a²I+A²)) [2(σ₁σ₂cos ι)² + a² tr A², −a(a² + σ₁σ₂cos ι) tr A] + O(ε²) (two signs changed)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: Some("small-psi/circle-centre"),
};
static RADIUS_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/circle-radius",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "radius r = ε a √(c₀ + c₁a + c₂a² + c₃a³ + c₄a⁴) / (2 det(a²I+A²)) with the printed c₀ … c₄, + O(ε²)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: None,
};
static RADIUSC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/circle-radius/corrected",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "radius r = ε a √c₄ / (2 √det(a²I+A²)) = ε a |λ₁ − λ₂| / (2√((a²+λ₁²)(a²+λ₂²))), λᵢ the eigenvalues of A, + O(ε²)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: Some("small-psi/circle-radius"),
};
static SECOND_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/second-order",
    label: "smallpsi-m mag, sec-smallpsi",
    section: "5.1–5.2",
    statement: "Qᵀm = R₃ᵀ(a t + τ⁽⁰⁾)([0,0,ς] + ε[−u₂⁽¹⁾, ςu₁⁽¹⁾, 0] + ε²[−u⁽²⁾·β₂, ςu⁽²⁾·β₁, −ς|u⁽¹⁾|²/2]) + O(ε³), as printed, with the derived u⁽²⁾ (affine in cos 2φ, sin 2φ)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: None,
};
static SECONDC_INFO: ClaimInfo = ClaimInfo {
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
        matches!(self.what, What::SecondOrder { .. })
    }
    fn sweep(&self) -> &'static [f64] {
        if self.second() { &SECOND_A } else { &SWEEP_A }
    }
    fn relative(&self) -> bool {
        matches!(self.what, What::U1 | What::Tau1 { .. })
    }

    /// One block: (predicted, measured, note).
    fn block<R: SimReal>(&self, sim: &Sim<R>, o: &Orbit<R>) -> Result<(Vec<R>, Vec<R>, String), ClaimError> {
        let d = &sim.d;
        let n = o.q.len();
        let fo = FirstOrder::new(d, &o.a, &o.vs).ok_or_else(|| ClaimError::NotApplicable {
            claim: self.info().id.into(),
            reason: "a²I + A² is singular".into(),
        })?;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        let mut note = String::new();
        match self.what {
            What::U1 => {
                for k in 0..n {
                    pred.extend(fo.u(&o.phi(k)));
                    meas.extend(o.u(d, k));
                }
            }
            What::Tau1 { corrected } => {
                let (t1, t2) = tau_tilde(d, &fo, corrected);
                for k in 0..n {
                    let phi = o.phi(k);
                    pred.push(t1.clone() * &phi.cos() + &(t2.clone() * &phi.sin()));
                    meas.push((o.tau[k].clone() - &o.tau0[k]) / &o.eps);
                }
            }
            What::MagneticFrame => {
                for k in 0..n {
                    pred.extend(m_first(&fo, &o.phi(k), &o.eps).0);
                    meas.extend(o.m(d, k).0);
                }
            }
            What::Centre { .. } | What::Radius { .. } => {
                let (x, y): (Vec<f64>, Vec<f64>) = (0..n)
                    .map(|k| {
                        let m = o.m(d, k);
                        (m.0[0].to_f64(), m.0[1].to_f64())
                    })
                    .unzip();
                let c = fit::circle(&x, &y).ok_or_else(|| ClaimError::NotApplicable {
                    claim: self.info().id.into(),
                    reason: "the circle fit failed".into(),
                })?;
                note = format!("Kåsa fit: centre ({:.6e}, {:.6e}), r {:.6e}, geometric RMS residual {:.2e}", c.cx, c.cy, c.r, c.residual);
                if let What::Centre { corrected } = self.what {
                    pred.extend(centre(d, &o.a, &o.eps, corrected));
                    meas.push(sim.num(c.cx));
                    meas.push(sim.num(c.cy));
                }
                if let What::Radius { corrected } = self.what {
                    pred.push(radius(d, &o.a, &o.vs, &o.eps, corrected));
                    meas.push(sim.num(c.r));
                }
            }
            What::SecondOrder { corrected } => {
                let so = SecondOrder::new(d, &o.a, &o.vs).ok_or_else(|| ClaimError::NotApplicable {
                    claim: self.info().id.into(),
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

fn norm<R: Real>(v: &[R]) -> R {
    let mut s = v[0].zero_like();
    for x in v {
        s.add_mul(x, x);
    }
    s.sqrt()
}

impl Measure for OrbitClaim {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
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
                FirstOrder::new(&sim.d, &o.a, &o.vs).map(|f| f.rms()).unwrap_or_else(|| o.a.like(1.0))
            };
            let err = {
                let dv: Vec<R> = p.iter().zip(&m).map(|(x, y)| x.clone() - y).collect();
                (norm(&dv) / &(if self.relative() { norm(&m) } else { o.a.like(1.0) })).to_f64()
            };
            notes.push(format!(
                "a={:.0e} ς={:+}: {} {:.3e}{}",
                o.a.to_f64(),
                o.vs.to_f64(),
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
        let stride = match self.what {
            What::U1 | What::Centre { .. } => 2,
            What::Tau1 { .. } | What::Radius { .. } => 1,
            What::MagneticFrame | What::SecondOrder { .. } => 3,
        };
        let mut raw = Raw::vector(pred, meas).with_stride(stride).with_note(format!("{head}: {}", notes.join("; ")));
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

impl Claim for OrbitClaim {
    fn info(&self) -> &ClaimInfo {
        match self.what {
            What::U1 => &U1_INFO,
            What::Tau1 { corrected: false } => &TAU1_INFO,
            What::Tau1 { corrected: true } => &TAU1C_INFO,
            What::MagneticFrame => &MAG_INFO,
            What::Centre { corrected: false } => &CENTRE_INFO,
            What::Centre { corrected: true } => &CENTREC_INFO,
            What::Radius { corrected: false } => &RADIUS_INFO,
            What::Radius { corrected: true } => &RADIUSC_INFO,
            What::SecondOrder { corrected: false } => &SECOND_INFO,
            What::SecondOrder { corrected: true } => &SECONDC_INFO,
        }
    }
    fn applies(&self, _sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
        small_eps(pt)
    }
    fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
        eps_of(pt)
    }
    fn study_points(&self, _sw: &Swimmer, quick: bool) -> Vec<Point> {
        match (self.second(), quick) {
            (true, true) => sweep_points(&SECOND_EPS_QUICK, SECOND_A[SECOND_A.len() - 1]),
            (true, false) => sweep_points(&SECOND_EPS, SECOND_A[SECOND_A.len() - 1]),
            (false, true) => sweep_points(&STUDY_EPS_QUICK, QUICK_A_MAX),
            (false, false) => sweep_points(&STUDY_EPS, SWEEP_A[SWEEP_A.len() - 1]),
        }
    }
    fn local_points(&self, _sw: &Swimmer, pt: &Point) -> Vec<Point> {
        sweep_local(pt)
    }
    fn rungs(&self) -> Rungs {
        Rungs::new(Rung::Dop853Fine, Rung::TaylorF64)
    }
}

// ---------------------------------------------------------------- limits

/// `small-psi/limits` (smallpsi-a small): ‖u⁽¹⁾‖ ~ 1/a as a → ∞, and
/// `small-psi/limits-low-a` (smallpsi-a large): ‖u⁽¹⁾‖ ~ 1 as a → 0 (the
/// paper's two labels are attached to the opposite limits). Measured: the
/// RMS over a fast period of the measured u⁽¹⁾ at ε = 10⁻², ψ = asin ε; its
/// growth law in 1/a (resp. a) is fitted.
pub struct Limits {
    /// a → ∞ (else a → 0).
    pub large_a: bool,
}

static LIM_HI_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/limits",
    label: "smallpsi-a small",
    section: "5.1",
    statement: "‖u⁽¹⁾‖ ~ 1/a as a → ∞ (fitted exponent in 1/a: 1)",
    kind: ClaimKind::Exponent { param: AsymptoticParam::InvA, exponent: 1.0 },
    corrects: None,
};
static LIM_LO_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/limits-low-a",
    label: "smallpsi-a large",
    section: "5.1",
    statement: "‖u⁽¹⁾‖ ~ 1 as a → 0 (fitted exponent in a: 0)",
    kind: ClaimKind::Exponent { param: AsymptoticParam::A, exponent: 0.0 },
    corrects: None,
};

/// ε of the limits studies.
pub const LIMITS_EPS: f64 = 1e-2;

impl Measure for Limits {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let o = cached_orbit(sim, pt.a, pt.psi, SAMPLES)?;
        let d = &sim.d;
        let n = o.q.len();
        let mut s = o.a.zero_like();
        for k in 0..n {
            let u = o.u(d, k);
            s += &v2_dot(&u, &u);
        }
        let rms = (s / &o.a.like(n as f64)).sqrt();
        let pred = FirstOrder::new(d, &o.a, &o.vs).map(|f| f.rms()).unwrap_or_else(|| o.a.zero_like());
        Ok(Raw::scalar(pred, rms).with_note("predicted: RMS of the printed u⁽¹⁾; measured: RMS of (−ς e₃·β₂, ς e₃·β₁)/ε"))
    }
}

impl Claim for Limits {
    fn info(&self) -> &ClaimInfo {
        if self.large_a { &LIM_HI_INFO } else { &LIM_LO_INFO }
    }
    fn applies(&self, sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
        small_eps(pt)?;
        let (s1, s2) = (sw.d.sigma1, sw.d.sigma2);
        if self.large_a {
            if 1.0 / pt.a <= REGIME_FACTOR / s1 { Ok(()) } else { Err(OutOfRegime::ANotLargeSigma1 { a: pt.a, sigma1: s1 }) }
        } else if pt.a <= REGIME_FACTOR * s2 {
            Ok(())
        } else {
            Err(OutOfRegime::ANotSmallSigma2 { a: pt.a, sigma2: s2 })
        }
    }
    fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
        if self.large_a { 1.0 / pt.a } else { pt.a }
    }
    fn study_points(&self, sw: &Swimmer, quick: bool) -> Vec<Point> {
        // a → 0 is cheap (the motion slows): seven halvings, a factor 128,
        // so that an exponent 0.3 off (a factor 4 over the range) shows;
        // a → ∞ costs like a: five doublings in the full study
        let n = match (self.large_a, quick) {
            (true, true) => 4,
            (true, false) => 5,
            (false, true) => 7,
            (false, false) => 8,
        };
        let psi = LIMITS_EPS.asin();
        (0..n)
            .map(|k| {
                let f = 2f64.powi(k);
                let a = if self.large_a { 10.0 * sw.d.sigma1.max(1.0) * f } else { 0.1 * sw.d.sigma2 / f };
                Point::new(a, psi)
            })
            .collect()
    }
    fn rungs(&self) -> Rungs {
        Rungs::new(Rung::Dop853Fine, Rung::TaylorF64)
    }
}

// ------------------------------------------------------------ drift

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

static DRIFT_INFO: ClaimInfo = ClaimInfo {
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
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let bl = blocks(pt, &DRIFT_A);
        let d = &sim.d;
        let res: Vec<(R, R, f64, String)> = bl
            .par_iter()
            .map(|&(a, psi)| -> Result<(R, R, f64, String), ClaimError> {
                let model = sim.model(a, psi)?;
                let pr = &model.params;
                let (av, eps, vs) = (pr.a.clone(), pr.sin_psi.clone(), pr.varsigma());
                let so = SecondOrder::new(d, &av, &vs).ok_or_else(|| ClaimError::NotApplicable {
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
                let note = format!("a={a:.0e} ς={:+}: d₂ {:.6e} measured {:.6e} rel {rel:.2e}", vs.to_f64(), so.drift.to_f64(), meas.to_f64());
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
        Ok(Raw::vector(pred, meas).with_stride(1).with_own_error(own).with_note(format!("blocks weighted by 1/|measured|: {}", notes.join("; "))))
    }
}

impl Claim for PhaseDrift {
    fn info(&self) -> &ClaimInfo {
        &DRIFT_INFO
    }
    fn applies(&self, _sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
        small_eps(pt)
    }
    fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
        eps_of(pt)
    }
    fn study_points(&self, _sw: &Swimmer, quick: bool) -> Vec<Point> {
        sweep_points(if quick { &DRIFT_EPS_QUICK } else { &DRIFT_EPS }, DRIFT_A[DRIFT_A.len() - 1])
    }
    fn local_points(&self, _sw: &Swimmer, pt: &Point) -> Vec<Point> {
        sweep_local(pt)
    }
    fn rungs(&self) -> Rungs {
        Rungs::new(Rung::Dop853Fine, Rung::TaylorF64)
    }
}

// -------------------------------------------------------- det identity

/// `small-psi/det-identity` (sec-smallpsi): det(a²I + A²) =
/// (σ₁σ₂ cos ι)² + a² tr(A²) + a⁴, by identity testing at the working
/// precision (256 bits) on the swimmer and on [`IDENTITY_SWIMMERS`] fixed
/// random swimmers, at a = 10⁻³, 1, 10². Also compared, as the steps behind
/// it: A − Aᵀ = 0 and det A − σ₁σ₂ cos ι = 0 (A is the compression of M₂₂ to
/// span(β₁, β₂), so symmetric, with det A = det M₂₂ (β₀·M₂₂⁻¹β₀)).
pub struct DetIdentity;

/// Number of random swimmers of the identity claims.
pub const IDENTITY_SWIMMERS: usize = 4;

static DET_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/det-identity",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "det(a²I + A²) = (σ₁σ₂ cos ι)² + a² tr(A²) + a⁴",
    kind: ClaimKind::Identity,
    corrects: None,
};

/// A swimmer whose A is far from diagonal (A₁₂/A₁₁ ≈ 0.17) and whose
/// β₀·Pβ₁, β₀·Pβ₂ are both non-zero: M₂₂ a generic symmetric positive
/// definite matrix, the moment generic. The random swimmers of
/// [`RandomSpec`] couple m weakly to the plane ⊥ m (‖v‖ ≤ 0.3 α₂), so their
/// A is nearly diagonal in (β₁, β₂), as the helix's is exactly: this one
/// exercises the off-diagonal terms of the section's formulas.
pub fn skew_swimmer() -> Result<Swimmer, crate::error::SwimmerError> {
    use crate::swimmer::{Decimal, MatrixKind};
    let m = [[1.1372, -0.0092, -0.3892], [-0.0092, 0.1074, 0.1438], [-0.3892, 0.1438, 0.5383]];
    Swimmer::new(
        "skew",
        "generic rotational mobility with a strongly non-diagonal A (magswim small-psi tests)",
        Some("magswim::claims::small_psi::skew_swimmer".into()),
        None,
        MatrixKind::RotationalMobility,
        m.iter().map(|r| r.iter().map(|&x| Decimal::from_f64(x)).collect()).collect(),
        [0.9922, 0.0674, -0.1053].map(Decimal::from_f64),
    )
}

/// Fixed random swimmers (a deterministic spread of [`RandomSpec`]) and
/// [`skew_swimmer`].
pub fn identity_swimmers() -> Vec<Swimmer> {
    skew_swimmer().into_iter().chain((0..IDENTITY_SWIMMERS)
        .filter_map(|k| {
            let x = k as f64;
            RandomSpec {
                frame: [0.9 * x - 1.3, 1.7 - 0.6 * x, 0.4 + 0.5 * x],
                alpha2: 0.05 + 0.11 * x,
                ratio: 0.3 + 0.8 * x,
                theta: 0.35 + 0.7 * x,
                v: [0.2 - 0.13 * x, -0.15 + 0.1 * x],
                delta: 0.1 + 0.6 * x,
            }
            .build()
            .ok()
        }))
        .collect()
}

impl Measure for DetIdentity {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let prec = sim.prec();
        let mut ds = vec![sim.d.clone()];
        for sw in identity_swimmers() {
            ds.push(sw.derived_at::<R>(prec)?);
        }
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        let a = sim.num(pt.a);
        for d in &ds {
            let (lhs, rhs) = det_identity_sides(d, &a);
            pred.push(rhs);
            meas.push(lhs);
            let am = &d.a_matrix;
            pred.push(am.0[0][1].zero_like());
            meas.push(am.0[0][1].clone() - &am.0[1][0]);
            pred.push(d.sigma1.clone() * &d.sigma2 * &d.cos_iota);
            meas.push(am.det());
        }
        Ok(Raw::vector(pred, meas).with_note(format!(
            "per swimmer (this one and {IDENTITY_SWIMMERS} random): det(a²I+A²) vs (σ₁σ₂cos ι)² + a² tr A² + a⁴; A₁₂ − A₂₁ vs 0; det A vs σ₁σ₂ cos ι"
        )))
    }
}

impl Claim for DetIdentity {
    fn info(&self) -> &ClaimInfo {
        &DET_INFO
    }
    fn applies(&self, _sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
        if pt.a > 0.0 && pt.a.is_finite() { Ok(()) } else { Err(OutOfRegime::ANotPositive) }
    }
    fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
        pt.a
    }
    fn study_points(&self, _sw: &Swimmer, _quick: bool) -> Vec<Point> {
        [1e-3, 1.0, 1e2].iter().map(|&a| Point::new(a, 0.1)).collect()
    }
    fn rungs(&self) -> Rungs {
        Rungs::new(Rung::Mpfr256, Rung::Mpfr256)
    }
}

// ------------------------------------------------- algebraic expansions

/// Fixed test frames (rotation vectors) and times of the algebraic claims.
const FRAMES: [[f64; 3]; 3] = [[0.3, -1.1, 0.6], [1.9, 0.4, -0.7], [-0.5, 0.2, 2.4]];
const TIMES: [f64; 3] = [0.37, 2.1, 5.3];

/// Both signs ς at ε: ψ = asin ε and π − asin ε.
fn both_psi(eps: f64) -> [f64; 2] {
    let s = eps.asin();
    [s, PI - s]
}

/// An expansion identity in ε, checked along the exact motion at fixed
/// states: ε = 0.1 halved 7 times (quick: 6), at a = 1, both signs ς, at the
/// top rung (256 bits). These are evaluations of formulas, cheap: the quick
/// study is the full one less its last halving. `corrected` picks the row of
/// the correction.
fn eps_row<M: Measure + 'static>(corrected: bool, infos: (&'static ClaimInfo, &'static ClaimInfo), measure: M) -> Box<dyn Claim> {
    let info = if corrected { infos.0 } else { infos.1 };
    let design = Design::with_local(
        |_, quick| {
            let n = if quick { 7 } else { 8 };
            (0..n).map(|k| 0.1 / 2f64.powi(k)).map(|e| Point::with_eps(1.0, e.asin(), e)).collect()
        },
        |_, pt| {
            let e = eps_of(pt);
            LOCAL_EPS_FACTORS.iter().map(|f| Point::with_eps(pt.a, (e * f).asin(), e * f)).collect()
        },
    );
    Row::new(info, Regime::SmallEps, Param::Eps, design, Rungs::new(Rung::TOP, Rung::TOP), measure).boxed()
}

/// `small-psi/rhs-expansion` (sys-smallpsi): the lab-frame equation
/// ėᵢ = −(P B) × eᵢ at ε = sin ψ,
/// ėᵢ = −ς(P e₃) × eᵢ − ε(P R₃(at)e₁) × eᵢ − ς(ε²/2)(P e₃) × eᵢ + O(ε³),
/// "R₃(at)e₁" being cos(at) e₁ + sin(at) e₂. Compared with the exact right
/// side at three fixed frames and times, at ψ = asin ε and π − asin ε, at
/// 256 bits. `corrected`: + ς(ε²/2)(P e₃) × eᵢ, from cos ψ = ς(1 − ε²/2 + O(ε⁴)).
pub struct RhsExpansion {
    /// Corrected sign of the ε² term.
    pub corrected: bool,
}

static RHS_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/rhs-expansion",
    label: "sys-smallpsi",
    section: "5",
    statement: "ėᵢ = −ς(Pe₃)×eᵢ − ε(P R₃(at)e₁)×eᵢ − ς(ε²/2)(Pe₃)×eᵢ + O(ε³)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: None,
};
static RHSC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/rhs-expansion/corrected",
    label: "sys-smallpsi",
    section: "5",
    statement: "ėᵢ = −ς(Pe₃)×eᵢ − ε(P R₃(at)e₁)×eᵢ + ς(ε²/2)(Pe₃)×eᵢ + O(ε³) (cos ψ = ς(1 − ε²/2 + O(ε⁴)))",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: Some("small-psi/rhs-expansion"),
};

impl Measure for RhsExpansion {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let eps = eps_of(pt);
        let d = &sim.d;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        for psi in both_psi(eps) {
            let model = sim.model(pt.a, psi)?;
            let pr = &model.params;
            let (e, vs) = (pr.sin_psi.clone(), pr.varsigma());
            let half_e2 = e.clone() * &e * &e.like(0.5);
            let c2 = if self.corrected { vs.clone() * &half_e2 } else { -(vs.clone() * &half_e2) };
            for (v, t) in FRAMES.iter().zip(TIMES) {
                let ef = Mat3::exp_so3(&Vec3::from_f64(*v, sim.prec()));
                let es = [ef.col(0), ef.col(1), ef.col(2)];
                let t = sim.num(t);
                let omega = d.p.mul_vec(&model.field_lab(&t, &es));
                let at = pr.a.clone() * &t;
                let r = es[0].scale(&at.cos()).axpy(&at.sin(), &es[1]);
                let pe3 = d.p.mul_vec(&es[2]);
                let pr1 = d.p.mul_vec(&r);
                for ei in &es {
                    meas.extend(ei.cross(&omega).0);
                    let x = pe3.cross(ei).scale(&(-vs.clone())).axpy(&(-e.clone()), &pr1.cross(ei)).axpy(&c2, &pe3.cross(ei));
                    pred.extend(x.0);
                }
            }
        }
        Ok(Raw::vector(pred, meas))
    }
}


/// `small-psi/zeroth-sol` (smallpsi-zeroth-sol): with τ = τ⁽⁰⁾ + ετ⁽¹⁾, the
/// components of e₁, e₂ on β₁, β₂ (where u⁽¹⁾ × eᵢ⁽⁰⁾ ∥ β₀ contributes
/// nothing) are, as printed,
/// e₁ = cos τ⁽⁰⁾β₁ + ς sin τ⁽⁰⁾β₂ + ε(−sin τ⁽¹⁾β₁ + ς cos τ⁽¹⁾β₂) + O(ε²),
/// e₂ = −sin τ⁽⁰⁾β₁ + ς cos τ⁽⁰⁾β₂ − ε(cos τ⁽¹⁾β₁ + ς sin τ⁽¹⁾β₂) + O(ε²).
/// Compared with the exact e⁽⁰⁾(τ⁽⁰⁾ + ετ⁽¹⁾) at fixed (τ⁽⁰⁾, τ⁽¹⁾) pairs.
/// `corrected`: the ε terms read τ⁽¹⁾(−sin τ⁽⁰⁾β₁ + ς cos τ⁽⁰⁾β₂) and
/// −τ⁽¹⁾(cos τ⁽⁰⁾β₁ + ς sin τ⁽⁰⁾β₂) (the τ-derivative of e⁽⁰⁾ times τ⁽¹⁾).
pub struct ZerothSol {
    /// Corrected ε terms.
    pub corrected: bool,
}

static ZS_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/zeroth-sol",
    label: "smallpsi-zeroth-sol",
    section: "5.1",
    statement: "e₁ = cos τ⁽⁰⁾β₁ + ς sin τ⁽⁰⁾β₂ + ε(−sin τ⁽¹⁾β₁ + ς cos τ⁽¹⁾β₂) + O(ε²), e₂ likewise (components on β₁, β₂)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: None,
};
static ZSC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/zeroth-sol/corrected",
    label: "smallpsi-zeroth-sol",
    section: "5.1",
    statement: "e₁ = cos τ⁽⁰⁾β₁ + ς sin τ⁽⁰⁾β₂ + ετ⁽¹⁾(−sin τ⁽⁰⁾β₁ + ς cos τ⁽⁰⁾β₂) + O(ε²), e₂ = … − ετ⁽¹⁾(cos τ⁽⁰⁾β₁ + ς sin τ⁽⁰⁾β₂) + O(ε²) (components on β₁, β₂)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 2.0, norm: ErrorNorm::Absolute },
    corrects: Some("small-psi/zeroth-sol"),
};

/// (τ⁽⁰⁾, τ⁽¹⁾) pairs of the zeroth-order claim.
const TAU_PAIRS: [(f64, f64); 3] = [(0.7, 1.3), (2.9, -0.4), (-1.2, 2.2)];

impl Measure for ZerothSol {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let d = &sim.d;
        let e = sim.num(eps_of(pt));
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        for vs in [1.0, -1.0] {
            let vs = sim.num(vs);
            for (t0, t1) in TAU_PAIRS {
                let (t0, t1) = (sim.num(t0), sim.num(t1));
                let exact = e0_frame(d, &(t0.clone() + &(e.clone() * &t1)), &vs);
                let base = e0_frame(d, &t0, &vs);
                let (s1, c1) = if self.corrected {
                    (t1.clone() * &t0.sin(), t1.clone() * &t0.cos())
                } else {
                    (t1.sin(), t1.cos())
                };
                let d1 = d.beta[1].scale(&(-s1.clone())).axpy(&(vs.clone() * &c1), &d.beta[2]);
                let d2 = d.beta[1].scale(&(-c1)).axpy(&(-(vs.clone() * &s1)), &d.beta[2]);
                for (j, dj) in [(0usize, d1), (1, d2)] {
                    let p = base.col(j).axpy(&e, &dj);
                    let x = exact.col(j);
                    for b in [1usize, 2] {
                        pred.push(p.dot(&d.beta[b]));
                        meas.push(x.dot(&d.beta[b]));
                    }
                }
            }
        }
        Ok(Raw::vector(pred, meas))
    }
}


/// Fixed states (u⁽¹⁾ components, τ⁽¹⁾, t) of the equation claims.
const STATES: [([f64; 2], f64, f64); 3] = [([0.8, -0.3], 0.6, 0.37), ([-0.2, 1.1], -1.4, 2.1), ([0.5, 0.9], 0.2, 5.3)];
/// Second-order parts (u⁽²⁾ components, τ⁽²⁾) of the same states.
const STATES2: [([f64; 2], f64); 3] = [([0.4, 0.7], -0.3), ([-1.0, 0.2], 0.8), ([0.3, -0.6], 1.5)];

/// The exact angular velocity ξ = −P B of the frame E = exp([η×]) E₀(τ),
/// η = εu⁽¹⁾ + ε²u⁽²⁾, τ = τ⁽⁰⁾ + ετ⁽¹⁾ + ε²τ⁽²⁾ at time t (Ė = [ξ×]E).
#[allow(clippy::too_many_arguments)]
fn xi_exact<R: Real>(d: &Derived<R>, model: &Model<R>, t: &R, u1: &Vec3<R>, u2: &Vec3<R>, tau: &R, eps: &R) -> Vec3<R> {
    let vs = model.params.varsigma();
    let eta = u1.scale(eps).axpy(&(eps.clone() * eps), u2);
    let e = Mat3::exp_so3(&eta).mul_mat(&e0_frame(d, tau, &vs));
    let es = [e.col(0), e.col(1), e.col(2)];
    d.p.mul_vec(&model.field_lab(t, &es)).neg()
}

fn in_plane<R: Real>(d: &Derived<R>, x: &[R; 2]) -> Vec3<R> {
    d.beta[1].scale(&x[0]).axpy(&x[1], &d.beta[2])
}

/// `small-psi/first-order-eq` (smallpsi-first): the O(ε) part of the
/// lab-frame equation on the expansion is, as printed,
/// ςτ̇⁽¹⁾β₀ + u̇⁽¹⁾ = −ςP(u⁽¹⁾ × β₀) − P(cos φ β₁ + ς sin φ β₂).
/// Its left side is the O(ε) angular velocity of the expanded frame, so it
/// must equal ξ/ε + O(ε), ξ = −P B the exact angular velocity at
/// E = exp(ε[u⁽¹⁾×])E₀(τ⁽⁰⁾ + ετ⁽¹⁾), for any u⁽¹⁾ ⊥ β₀, τ⁽¹⁾ and t.
/// Checked at fixed states, at ψ = asin ε and π − asin ε, at 256 bits;
/// relative error O(ε). `corrected`: −P(u⁽¹⁾ × β₀), without the ς.
pub struct FirstOrderEq {
    /// Without the ς.
    pub corrected: bool,
}

static FOE_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/first-order-eq",
    label: "smallpsi-first",
    section: "5.1",
    statement: "ςτ̇⁽¹⁾β₀ + u̇⁽¹⁾ = −ςP(u⁽¹⁾ × β₀) − P(cos φ β₁ + ς sin φ β₂)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: None,
};
static FOEC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/first-order-eq/corrected",
    label: "smallpsi-first",
    section: "5.1",
    statement: "ςτ̇⁽¹⁾β₀ + u̇⁽¹⁾ = −P(u⁽¹⁾ × β₀) − P(cos φ β₁ + ς sin φ β₂) (no ς on the first term: ς² = 1)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: Some("small-psi/first-order-eq"),
};

/// τ⁽⁰⁾ of the equation claims.
const TAU0: f64 = 0.45;

impl Measure for FirstOrderEq {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let d = &sim.d;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        for psi in both_psi(eps_of(pt)) {
            let model = sim.model(pt.a, psi)?;
            let pr = &model.params;
            let (e, vs) = (pr.sin_psi.clone(), pr.varsigma());
            for (u, t1, t) in STATES {
                let u1 = in_plane(d, &[sim.num(u[0]), sim.num(u[1])]);
                let t = sim.num(t);
                let tau0 = sim.num(TAU0);
                let tau = tau0.clone() + &(e.clone() * &sim.num(t1));
                let xi = xi_exact(d, &model, &t, &u1, &Vec3::zeros(sim.prec()), &tau, &e);
                meas.extend(xi.scale(&(e.like(1.0) / &e)).0);
                let phi = pr.a.clone() * &t + &tau0;
                let n = d.beta[1].scale(&phi.cos()).axpy(&(vs.clone() * &phi.sin()), &d.beta[2]);
                let f = if self.corrected { e.like(-1.0) } else { -vs.clone() };
                let rhs = d.p.mul_vec(&u1.cross(&d.beta[0])).scale(&f).sub(&d.p.mul_vec(&n));
                pred.extend(rhs.0);
            }
        }
        Ok(Raw::vector(pred, meas))
    }
}


/// `small-psi/second-order-eq` (sec-smallpsi, second order): as printed,
/// ςτ̇⁽²⁾β₀ + u̇⁽²⁾ + ςτ⁽¹⁾ u⁽¹⁾×β₀ + ½u⁽¹⁾×u̇⁽¹⁾ =
/// −ςP(u⁽²⁾×β₀ + ½u⁽¹⁾×(u⁽¹⁾×β₀)) − P(cos φ u⁽¹⁾×β₁ + ς sin φ u⁽¹⁾×β₂).
/// The O(ε²) angular velocity of the expanded frame is
/// u̇⁽²⁾ + ½u⁽¹⁾×u̇⁽¹⁾ + ςτ̇⁽²⁾β₀ + ςτ̇⁽¹⁾u⁽¹⁾×β₀, with u̇⁽¹⁾, τ̇⁽¹⁾ from the
/// (corrected) first-order equation; with the printed equation it is the
/// printed right side plus ςτ̇⁽¹⁾u⁽¹⁾×β₀ − ςτ⁽¹⁾u⁽¹⁾×β₀. Compared with
/// (ξ − ε ξ₁)/ε², ξ the exact angular velocity at
/// E = exp([εu⁽¹⁾ + ε²u⁽²⁾]×)E₀(τ⁽⁰⁾ + ετ⁽¹⁾ + ε²τ⁽²⁾), at fixed states;
/// relative error O(ε). `corrected`: ςτ̇⁽²⁾β₀ + u̇⁽²⁾ + ςτ̇⁽¹⁾u⁽¹⁾×β₀ +
/// ½u⁽¹⁾×u̇⁽¹⁾ = −τ⁽¹⁾P(−sin φ β₁ + ς cos φ β₂) − P(u⁽²⁾×β₀)
/// (derivations/small-psi.md).
pub struct SecondOrderEq {
    /// The derived equation.
    pub corrected: bool,
}

static SOE_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/second-order-eq",
    label: "sec-smallpsi (second order)",
    section: "5.1",
    statement: "ςτ̇⁽²⁾β₀ + u̇⁽²⁾ + ςτ⁽¹⁾u⁽¹⁾×β₀ + ½u⁽¹⁾×u̇⁽¹⁾ = −ςP(u⁽²⁾×β₀ + ½u⁽¹⁾×(u⁽¹⁾×β₀)) − P(cos φ u⁽¹⁾×β₁ + ς sin φ u⁽¹⁾×β₂)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: None,
};
static SOEC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/second-order-eq/corrected",
    label: "sec-smallpsi (second order)",
    section: "5.1",
    statement: "ςτ̇⁽²⁾β₀ + u̇⁽²⁾ + ςτ̇⁽¹⁾u⁽¹⁾×β₀ + ½u⁽¹⁾×u̇⁽¹⁾ = −τ⁽¹⁾P(−sin φ β₁ + ς cos φ β₂) − P(u⁽²⁾×β₀)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 1.0, norm: ErrorNorm::Relative },
    corrects: Some("small-psi/second-order-eq"),
};

impl Measure for SecondOrderEq {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let d = &sim.d;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        let half = sim.num(0.5);
        for psi in both_psi(eps_of(pt)) {
            let model = sim.model(pt.a, psi)?;
            let pr = &model.params;
            let (e, vs) = (pr.sin_psi.clone(), pr.varsigma());
            for ((u, t1, t), (w, t2)) in STATES.iter().zip(STATES2) {
                let u1 = in_plane(d, &[sim.num(u[0]), sim.num(u[1])]);
                let u2 = in_plane(d, &[sim.num(w[0]), sim.num(w[1])]);
                let (t1, t2) = (sim.num(*t1), sim.num(t2));
                let t = sim.num(*t);
                let tau0 = sim.num(TAU0);
                let tau = tau0.clone() + &(e.clone() * &t1) + &(e.clone() * &e * &t2);
                let phi = pr.a.clone() * &t + &tau0;
                let n = d.beta[1].scale(&phi.cos()).axpy(&(vs.clone() * &phi.sin()), &d.beta[2]);
                let np = d.beta[1].scale(&(-phi.sin())).axpy(&(vs.clone() * &phi.cos()), &d.beta[2]);
                // first order (corrected): ςτ̇⁽¹⁾β₀ + u̇⁽¹⁾ = −P(u⁽¹⁾×β₀) − P n
                let xi1 = d.p.mul_vec(&u1.cross(&d.beta[0])).add(&d.p.mul_vec(&n)).neg();
                let t1dot = vs.clone() * &xi1.dot(&d.beta[0]);
                let u1xb0 = u1.cross(&d.beta[0]);
                let xi2 = if self.corrected {
                    d.p.mul_vec(&np).scale(&(-t1.clone())).sub(&d.p.mul_vec(&u2.cross(&d.beta[0])))
                } else {
                    // printed right side, minus the printed ςτ⁽¹⁾u×β₀ and ½u×u̇ moved over,
                    // plus the ½u×u̇ and ςτ̇⁽¹⁾u×β₀ of the frame's angular velocity
                    let inner = u2.cross(&d.beta[0]).axpy(&half, &u1.cross(&u1xb0));
                    let b1 = u1.cross(&d.beta[1]).scale(&phi.cos());
                    let b2 = u1.cross(&d.beta[2]).scale(&(vs.clone() * &phi.sin()));
                    let rhs = d.p.mul_vec(&inner).scale(&(-vs.clone())).sub(&d.p.mul_vec(&b1.add(&b2)));
                    rhs.axpy(&(-(vs.clone() * &t1)), &u1xb0).axpy(&(vs.clone() * &t1dot), &u1xb0)
                };
                // corrected: ξ₂ = u̇⁽²⁾ + ½u×u̇ + ςτ̇⁽²⁾β₀ + ςτ̇⁽¹⁾u×β₀ is the right side itself
                pred.extend(xi2.0);
                let xi = xi_exact(d, &model, &t, &u1, &u2, &tau, &e);
                let m = xi.sub(&xi1.scale(&e)).scale(&(e.like(1.0) / &(e.clone() * &e)));
                meas.extend(m.0);
            }
        }
        Ok(Raw::vector(pred, meas))
    }
}


/// `small-psi/field-magnetic-frame` (sec-smallpsi, after smallpsi-m mag):
/// "in the magnetic frame, the magnetic field is [ε, 0, ς(1 + ε²/2)] + O(ε³)".
/// Compared with b = (sin ψ, 0, cos ψ) at ψ = asin ε and π − asin ε.
/// `corrected`: [ε, 0, ς(1 − ε²/2)] + O(ε³) (in fact O(ε⁴)).
pub struct FieldInMagneticFrame {
    /// Corrected sign.
    pub corrected: bool,
}

static FIELD_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/field-magnetic-frame",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "in the magnetic frame, the field is [ε, 0, ς(1 + ε²/2)] + O(ε³)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: None,
};
static FIELDC_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/field-magnetic-frame/corrected",
    label: "sec-smallpsi",
    section: "5.2",
    statement: "in the magnetic frame, the field is [ε, 0, ς(1 − ε²/2)] + O(ε³)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::SinPsi, order: 3.0, norm: ErrorNorm::Absolute },
    corrects: Some("small-psi/field-magnetic-frame"),
};

impl Measure for FieldInMagneticFrame {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        for psi in both_psi(eps_of(pt)) {
            let pr = Params::<R>::from_f64(pt.a, psi, sim.prec())?;
            let (e, vs) = (pr.sin_psi.clone(), pr.varsigma());
            let h = e.clone() * &e * &e.like(0.5);
            let z = if self.corrected { vs.clone() - &(vs.clone() * &h) } else { vs.clone() + &(vs.clone() * &h) };
            pred.extend([e.clone(), e.zero_like(), z]);
            meas.extend(pr.b().0);
        }
        Ok(Raw::vector(pred, meas))
    }
}


#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn second_order_harmonics_match_a_discrete_fourier_transform_of_the_forcing() {
        for sw in std::iter::once(Swimmer::paper_helix()).chain(identity_swimmers()) {
            for (a, vs) in [(0.03, 1.0), (0.7, -1.0), (12.0, 1.0)] {
                let so = SecondOrder::new(&sw.d, &a, &vs).unwrap();
                let n = 8;
                let mut f = [[0.0; 2]; 3];
                for j in 0..n {
                    let phi = TAU * j as f64 / n as f64;
                    let v = so.forcing_at(&sw.d, &phi);
                    for i in 0..2 {
                        f[0][i] += v[i] / n as f64;
                        f[1][i] += 2.0 * v[i] * (2.0 * phi).cos() / n as f64;
                        f[2][i] += 2.0 * v[i] * (2.0 * phi).sin() / n as f64;
                    }
                }
                for (h, (fh, sh)) in f.iter().zip(&so.forcing).enumerate() {
                    for (i, (x, y)) in fh.iter().zip(sh).enumerate() {
                        assert!((x - y).abs() < 1e-12, "harmonic {h} comp {i}: {x} vs {y}");
                    }
                }
                // u⁽²⁾ solves u̇ = −A u + f: check by central differences
                let h = 1e-5;
                for phi in [0.3, 1.7, 4.0] {
                    let up = so.u2(&(phi + h));
                    let um = so.u2(&(phi - h));
                    let du = [(up[0] - um[0]) / (2.0 * h) * a, (up[1] - um[1]) / (2.0 * h) * a];
                    let au = sw.d.a_matrix.mul_vec(&so.u2(&phi));
                    let f = so.forcing_at(&sw.d, &phi);
                    for i in 0..2 {
                        assert!((du[i] + au[i] - f[i]).abs() < 1e-7 * (1.0 + f[i].abs()), "φ {phi}");
                    }
                }
            }
        }
    }

    #[test]
    fn first_order_solves_its_equation() {
        let sw = Swimmer::paper_helix();
        for (a, vs) in [(0.01, 1.0), (3.0, -1.0)] {
            let fo = FirstOrder::new(&sw.d, &a, &vs).unwrap();
            let h = 1e-5;
            for phi in [0.2, 2.5] {
                let up = fo.u(&(phi + h));
                let um = fo.u(&(phi - h));
                let du = fo.u_dot(&phi);
                let w = [-vs * f64::sin(phi), phi.cos()];
                let r = sw.d.a_matrix.mul_vec(&v2_add(&fo.u(&phi), &w));
                for i in 0..2 {
                    assert!(((up[i] - um[i]) / (2.0 * h) * a - du[i]).abs() < 1e-7);
                    assert!((du[i] + r[i]).abs() < 1e-12, "u̇ = −A(u + w)");
                }
            }
        }
    }

    /// The drift d₂ joins the other two regimes: as a → 0 the period of
    /// section 3, 2π cos ι/(a√(cos²ι − ε²)), gives 2π/T − a → −ε²a/(2cos²ι);
    /// as a → ∞ the drift rate of section 4, −ς σ₁σ₂ ε²/(2a cos ι), with
    /// section 4's τ, which for ς = +1 is this τ.
    #[test]
    fn drift_joins_the_small_and_large_a_limits() {
        for sw in std::iter::once(Swimmer::paper_helix()).chain(identity_swimmers()) {
            let d = &sw.d;
            let c = d.cos_iota;
            for vs in [1.0, -1.0] {
                let a = 1e-4 * d.sigma2;
                let so = SecondOrder::new(d, &a, &vs).unwrap();
                let low = -a / (2.0 * c * c);
                assert!((so.drift - low).abs() < 1e-3 * low.abs(), "a → 0: {} vs {low}", so.drift);
                let a = 1e4 * d.sigma1;
                let so = SecondOrder::new(d, &a, &vs).unwrap();
                let high = -d.sigma1 * d.sigma2 / (2.0 * a * c);
                assert!((so.drift - high).abs() < 1e-3 * high.abs(), "a → ∞: {} vs {high}", so.drift);
            }
        }
    }

    #[test]
    fn corrected_tau_tilde_is_minus_the_printed_one() {
        for sw in identity_swimmers() {
            let fo = FirstOrder::new(&sw.d, &0.4, &-1.0).unwrap();
            let (p1, p2) = tau_tilde(&sw.d, &fo, false);
            let (c1, c2) = tau_tilde(&sw.d, &fo, true);
            assert!((p1 + c1).abs() < 1e-12 && (p2 + c2).abs() < 1e-12);
            assert!(c1.abs() + c2.abs() > 1e-3, "a non-trivial check");
        }
    }
}
