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
    /// The factor of the weight of the blocks at ς = +1 (the printed u⁽¹⁾'s
    /// rms amplitude, for the absolute claims): 1 as defined; another value
    /// changes the weights unevenly, as an error in u⁽¹⁾ would
    /// ([`Measure::planted`]).
    pub weight_factor: f64,
}

/// The weight of the absolute claims' blocks, the printed u⁽¹⁾'s amplitude.
const WEIGHT_USES: [FormulaUse; 1] = [FormulaUse { name: "u⁽¹⁾ rms weight of the ς = +1 blocks", role: UseRole::Weight }];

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

    /// One block: (predicted, measured, note, the prediction's terms).
    fn block<R: SimReal>(&self, sim: &Sim<R>, o: &Orbit<R>) -> Result<(Vec<R>, Vec<R>, String, Vec<Term<R>>), ClaimError> {
        let d = &sim.d;
        let n = o.q.len();
        let fo = FirstOrder::new(d, &o.a, &o.varsigma).ok_or_else(|| ClaimError::Measurement {
            claim: self.quantity.info().id.into(),
            reason: "a²I + A² is singular".into(),
        })?;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        let mut note = String::new();
        let mut terms = TermsBuilder::default();
        match self.quantity {
            OrbitQuantity::U1 => {
                for k in 0..n {
                    let phi = o.phi(k);
                    pred.extend(fo.u(&phi));
                    meas.extend(o.u(d, k));
                    let (c, s) = (phi.cos(), phi.sin());
                    let v = [o.varsigma.clone() * &c, s.clone()];
                    let w = [-(o.varsigma.clone() * &s), c];
                    terms.push("−a(a²I+A²)⁻¹A v(φ)", mat2_vec(&fo.m1, &v));
                    terms.push("−(a²I+A²)⁻¹A² w(φ)", mat2_vec(&fo.m2, &w));
                }
            }
            OrbitQuantity::Tau1 { corrected } => {
                let (t1, t2) = tau_tilde(d, &fo, corrected);
                for k in 0..n {
                    let phi = o.phi(k);
                    let (c1, c2) = (t1.clone() * &phi.cos(), t2.clone() * &phi.sin());
                    pred.push(c1.clone() + &c2);
                    meas.push((o.tau[k].clone() - &o.tau0[k]) / &o.eps);
                    terms.push("τ̃₁ cos φ", vec![c1]);
                    terms.push("τ̃₂ sin φ", vec![c2]);
                }
            }
            OrbitQuantity::MagneticFrame => {
                for k in 0..n {
                    let phi = o.phi(k);
                    pred.extend(m_first(&fo, &phi, &o.eps).0);
                    meas.extend(o.m(d, k).0);
                    let u = fo.u(&phi);
                    let zero = o.eps.zero_like();
                    terms.push("ς", vec![zero.clone(), zero.clone(), o.varsigma.clone()]);
                    let first = Vec3([-(o.eps.clone() * &u[1]), o.eps.clone() * &o.varsigma * &u[0], zero]);
                    terms.push("ε u⁽¹⁾", rot3_t(&phi, &first).0.to_vec());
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
                    let m0 = centre(d, &o.a, &o.eps, corrected);
                    // x = ε(2(σ₁σ₂cos ι)² ∓ a² tr A²)/(2 det), y = ±ε a(a² + σ₁σ₂cos ι)(…)/(2 det)
                    let am = &d.a_matrix;
                    let det = am.mul_mat(am).add_identity(&(o.a.clone() * &o.a)).det();
                    let s12 = d.sigma1.clone() * &d.sigma2 * &d.cos_iota;
                    let lead = o.eps.like(2.0) * &s12.sqr() * &o.eps / &(o.eps.like(2.0) * &det);
                    let zero = o.eps.zero_like();
                    terms.push("x: 2(σ₁σ₂cos ι)²", vec![lead.clone(), zero.clone()]);
                    terms.push("x: a² tr A²", vec![m0[0].clone() - &lead, zero.clone()]);
                    terms.push("y", vec![zero, m0[1].clone()]);
                    pred.extend(m0);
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
                    let phi = o.phi(k);
                    pred.extend(m_second(&so, &phi, &o.eps, corrected).0);
                    meas.extend(o.m(d, k).0);
                    for (name, t) in second_order_terms(&so, &phi, &o.eps, corrected) {
                        terms.push(name, t);
                    }
                }
            }
        }
        Ok((pred, meas, note, terms.finish()))
    }
}

/// M v for a 2×2 matrix.
fn mat2_vec<R: Real>(m: &crate::linalg::Mat2<R>, v: &V2<R>) -> Vec<R> {
    let (c0, c1) = (col(m, 0), col(m, 1));
    vec![c0[0].clone() * &v[0] + &(c1[0].clone() * &v[1]), c0[1].clone() * &v[0] + &(c1[1].clone() * &v[1])]
}

/// The terms of a prediction, gathered sample by sample in a fixed order of
/// names.
struct TermsBuilder<R> {
    terms: Vec<Term<R>>,
}

impl<R> Default for TermsBuilder<R> {
    fn default() -> Self {
        TermsBuilder { terms: Vec::new() }
    }
}

impl<R: Real> TermsBuilder<R> {
    fn push(&mut self, name: &'static str, values: Vec<R>) {
        match self.terms.iter_mut().find(|t| t.name == name) {
            Some(t) => t.values.extend(values),
            None => self.terms.push(Term { name, values }),
        }
    }
    fn finish(self) -> Vec<Term<R>> {
        self.terms
    }
}

/// The terms of (smallpsi-m mag) to second order at φ ([`m_second`]): the
/// vector [0, 0, ς] + ε[−u₂⁽¹⁾, ςu₁⁽¹⁾, 0] + ε²[−u₂⁽²⁾, ςu₁⁽²⁾, −ς|u⁽¹⁾|²/2]
/// term by term, each rotated by R₃ᵀ(θ), and, at the full phase θ = φ +
/// ετ⁽¹⁾, the phase term ετ⁽¹⁾ ∂θ R₃ᵀ(θ)(…) = ετ⁽¹⁾ R₃ᵀ(θ + π/2)(…)ₓᵧ (a
/// relative error δ in τ⁽¹⁾ moves the prediction by δ times it, to first
/// order). Their sum (without the phase term) is the prediction.
pub fn second_order_terms<R: Real>(so: &SecondOrder<R>, phi: &R, eps: &R, full_phase: bool) -> Vec<(&'static str, Vec<R>)> {
    let fo = &so.first;
    let vs = &fo.varsigma;
    let u1 = fo.u(phi);
    let u2 = so.u2(phi);
    let e2 = eps.clone() * eps;
    let zero = eps.zero_like();
    let tau1 = eps.clone() * &so.tau1_at(phi);
    let theta = if full_phase { phi.clone() + &tau1 } else { phi.clone() };
    let rot = |x: [R; 3]| rot3_t(&theta, &Vec3(x)).0.to_vec();
    let first = [-(eps.clone() * &u1[1]), vs.clone() * eps * &u1[0], zero.clone()];
    let second = [-(e2.clone() * &u2[1]), vs.clone() * &e2 * &u2[0], zero.clone()];
    let half = eps.like(0.5);
    let mut out = vec![
        ("ς", rot([zero.clone(), zero.clone(), vs.clone()])),
        ("ε u⁽¹⁾", rot(first.clone())),
        ("ε² u⁽²⁾", rot(second.clone())),
        ("ε² |u⁽¹⁾|²/2", rot([zero.clone(), zero.clone(), -(vs.clone() * &e2 * &v2_dot(&u1, &u1) * &half)])),
    ];
    if full_phase {
        let xy = [first[0].clone() + &second[0], first[1].clone() + &second[1], zero];
        let quarter = phi.like(std::f64::consts::FRAC_PI_2);
        let d = rot3_t(&(theta.clone() + &quarter), &Vec3(xy));
        out.push(("ε τ⁽¹⁾ (phase)", d.0.iter().map(|x| x.clone() * &tau1).collect()));
    }
    out
}

pub(super) fn norm<R: Real>(v: &[R]) -> R {
    let mut s = v[0].zero_like();
    for x in v {
        s.add_mul(x, x);
    }
    s.sqrt()
}

impl Measure for OrbitClaim {
    fn formula_uses(&self) -> &'static [FormulaUse] {
        if self.relative() { &[] } else { &WEIGHT_USES }
    }
    fn planted(&self, name: &str, factor: f64) -> Option<Self> {
        (!self.relative() && name == WEIGHT_USES[0].name)
            .then_some(OrbitClaim { quantity: self.quantity, weight_factor: self.weight_factor * factor })
    }
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let bl = blocks(pt, self.sweep());
        let ladder = crate::measure::return_map::current_ladder();
        let orbits: Vec<Arc<Orbit<R>>> = bl
            .par_iter()
            .map(|&(a, psi)| crate::measure::return_map::in_ladder(ladder.clone(), || cached_orbit(sim, a, psi, SAMPLES)))
            .collect::<Result<_, _>>()?;
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        let mut notes = Vec::new();
        let mut phys_pred = Vec::new();
        let mut phys_meas = Vec::new();
        let mut weights = Vec::new();
        let mut all_terms: Vec<Term<R>> = Vec::new();
        for o in &orbits {
            let (p, m, note, terms) = self.block(sim, o)?;
            phys_pred.extend(p.iter().map(Real::to_f64));
            phys_meas.extend(m.iter().map(Real::to_f64));
            let scale = if self.relative() {
                norm(&m)
            } else {
                let w = if o.varsigma.to_f64() > 0.0 { self.weight_factor } else { 1.0 };
                FirstOrder::new(&sim.d, &o.a, &o.varsigma).map(|f| f.rms() * &o.a.like(w)).unwrap_or_else(|| o.a.like(w))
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
            // each term in every block, 0 in the blocks that do not have it
            for t in terms {
                if !all_terms.iter().any(|u| u.name == t.name) {
                    all_terms.push(Term { name: t.name, values: vec![o.a.zero_like(); pred.len()] });
                }
                let u = all_terms.iter_mut().find(|u| u.name == t.name).expect("just added");
                u.values.extend(t.values.into_iter().map(|x| x * &inv));
            }
            pred.extend(p.into_iter().map(|x| x * &inv));
            meas.extend(m.into_iter().map(|x| x * &inv));
            for u in all_terms.iter_mut() {
                u.values.resize(pred.len(), o.a.zero_like());
            }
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
        let mut raw =
            Comparison::vector(pred, meas).with_stride(stride).with_terms(all_terms).with_note(format!("{head}: {}", notes.join("; ")));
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
    let c = OrbitClaim { quantity, weight_factor: 1.0 };
    let design = if c.second() { SECOND_DESIGN } else { ORBIT_DESIGN };
    let relative = c.relative();
    let row = Row::new(quantity.info(), Regime::SmallEps, Param::Eps, design, Rungs::new(Rung::Dop853Fine, Rung::Mpfr192), c);
    // the absolute claims are normalised by the printed u⁽¹⁾'s amplitude
    if relative { row.boxed() } else { row.formula_dependent().boxed() }
}
