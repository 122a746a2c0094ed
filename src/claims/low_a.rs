//! Claims of section 3: periodic orbits at small Mason number a.
//!
//! After an inner layer of O(1) time in which the field $B$ aligns with the
//! moment $\beta_0 = m$, the rotation axis $e_3$ moves on the cone
//!
//! $$e_3 = \cos\psi\\, \beta_0 + \sin\psi\\, (\cos\lambda\\, \beta_1 + \sin\lambda\\, \beta_2) \qquad \text{(deflambdalowa)}$$
//!
//! with
//!
//! $$\frac{d\lambda}{dT} = \cos\psi - \sin\psi\\, \tan\iota\\, \sin(\lambda - \zeta), \qquad T = a t \qquad \text{(dTlambda)}.$$
//!
//! Outside $\psi \in \[\pi/2 - \iota,\ \pi/2 + \iota\]$ this has no equilibrium and the
//! motion is periodic with period
//!
//! $$T_Q = \frac{2\pi\cos\iota}{a\sqrt{\cos(\iota+\psi)\cos(\iota-\psi)}} \qquad \text{(periodlowa)}.$$
//!
//! Section 3 states the regime boundary twice, differently: ψ = π/2 ± ι in
//! its summary and its analysis, and "stable equilibria for ψ ∈ \[ι, π − ι\]"
//! in its last sentence. Both are encoded (`low-a/regime-boundary` and
//! `low-a/equilibrium-interval-iota`) and the numbers decide.

use std::f64::consts::{FRAC_PI_2, LN_2, PI};

use super::regime::{OutOfRegime, equilibrium_side, small_a};
use super::regime::{Regime, Side};
use super::table::{Design, Param, Row};
use super::{AsymptoticParam, Claim, ClaimInfo, ClaimKind, ErrorNorm, Measure, Point, Raw};
use crate::classify::classify;
use crate::dynamics::{Model, q_from_e3_b};
use crate::equilibria::{eigenvalues, linearisation, newton};
use crate::error::ClaimError;
use crate::linalg::Mat3;
use crate::measure::period::measured_period;
use crate::measure::transient;
use crate::paper::low_a::*;
use crate::paper::numerics::PAPER_BOUNDS;
use crate::real::Real;
use crate::sim::{Rung, Rungs, Sim, SimReal};
use crate::swimmer::{Derived, Swimmer};
use crate::tolerances::{BOUNDARY_MARGIN, MIN_IOTA_INFINITE_PERIOD};

/// All claims of section 3.
pub fn claims() -> Vec<Box<dyn Claim>> {
    vec![
        low_a_row(&INNER_INFO, InnerAlignment),
        low_a_row(&PB1_INFO, Pb1),
        low_a_row(&LAMBDA_INFO, LambdaOde),
        Box::new(RegimeBoundary { closing_sentence: false }),
        Box::new(RegimeBoundary { closing_sentence: true }),
        Box::new(Equilibrium),
        low_a_row(&PERIOD_INFO, Period),
        Box::new(PeriodIntegral { corrected: false }),
        Box::new(PeriodIntegral { corrected: true }),
        Box::new(InfinitePeriod),
        Box::new(PaperErrorBounds),
    ]
}

// ------------------------------------------------------- shared pieces

/// A claim of the periodic side at small a: measured over [`study_grid`] at
/// the two ψ of [`study_psis`], on the rungs up to 128 bits.
fn low_a_row<M: Measure + 'static>(info: &'static ClaimInfo, measure: M) -> Box<dyn Claim> {
    let design = Design::study(|sw, quick| study_grid(sw, quick, &study_psis(sw)));
    Row::new(info, Regime::SmallA(Side::Periodic), Param::A, design, Rungs::new(Rung::Dop853Coarse, Rung::Mpfr128), measure).boxed()
}

/// The ψ of the studies on the periodic side: the middle of (0, π/2 − ι)
/// and its mirror image in π − ψ (cos ψ of both signs: every term odd in
/// cos ψ is exercised).
fn study_psis(sw: &Swimmer) -> [f64; 2] {
    let psi = (FRAC_PI_2 - sw.d.iota) / 2.0;
    [psi, PI - psi]
}

/// Points of the studies in a: 0.2·σ₂ halved n − 1 times, `n` =
/// [`LOW_A_QUICK`] or [`LOW_A_FULL`], at each ψ of `psis`. The quick study
/// reaches the same smallest a as the full one less one halving: a wrong
/// term or constant shows where the O(a) error has fallen below it, and the
/// cost of a point grows only like 1/a (its period).
fn study_grid(sw: &Swimmer, quick: bool, psis: &[f64]) -> Vec<Point> {
    let n = if quick { LOW_A_QUICK } else { LOW_A_FULL };
    psis.iter().flat_map(|&psi| (0..n).map(move |k| Point::new(0.2 * sw.d.sigma2 / 2f64.powi(k as i32), psi))).collect()
}

/// Points per ψ of the quick studies in a.
const LOW_A_QUICK: usize = 7;
/// Points per ψ of the full studies in a.
const LOW_A_FULL: usize = 8;

/// Q at the times `t_tr + k·span/(n−1)`, k = 0 … n−1, from Q(0) = I.
fn samples<R: SimReal>(sim: &Sim<R>, model: &Model<R>, t_tr: f64, span: f64, n: usize) -> Result<Vec<(R, Mat3<R>)>, ClaimError> {
    let times: Vec<R> = (0..n).map(|k| sim.num(t_tr) + &sim.num(span * k as f64 / (n - 1).max(1) as f64)).collect();
    let qs = sim.sample(model, &Mat3::identity(sim.prec()), &sim.num(0.0), &times)?;
    Ok(times.into_iter().zip(qs).collect())
}


// ------------------------------------------------------- inner alignment

/// `low-a/inner-alignment` (expandlowa): on an O(1) time B → β₀; +β₀
/// attracts, −β₀ repels. Started with B(0) at 10⁻² rad from −β₀ (the
/// repelling state), the largest angle between B and β₀ over one period
/// after the transient is measured; predicted 0, error O(a).
pub struct InnerAlignment;

static INNER_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/inner-alignment",
    label: "expandlowa",
    section: "3",
    statement: "on an O(1) time B → β₀ (the moment aligns with the field); +β₀ attracting, −β₀ unstable: ∠(B, β₀) = O(a) after the transient",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 1.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

/// A rotation Q₀ with Q₀ b at angle `off` from −β₀ (b the field in the
/// magnetic frame).
fn q0_near_minus_beta0<R: Real>(d: &Derived<R>, model: &Model<R>, off: f64) -> Mat3<R> {
    let prec = d.sigma1.prec();
    let b = model.params.b();
    let target = d.beta[0].neg().scale(&R::from_f64(off, prec).cos()).axpy(&R::from_f64(off, prec).sin(), &d.beta[1]);
    // rotation taking b to target, about b × target
    let axis = b.cross(&target);
    let s = axis.norm();
    let c = b.dot(&target);
    let angle = s.atan2(&c);
    Mat3::exp_so3(&axis.normalize().scale(&angle))
}

impl Measure for InnerAlignment {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let d = &sim.d;
        let q0 = q0_near_minus_beta0(d, &model, 1e-2);
        let b_start = q0.mul_vec(&model.params.b());
        let start_angle = b_start.cross(&d.beta[0]).norm().atan2(&b_start.dot(&d.beta[0])).to_f64();
        // escaping −β₀ takes ln(1/10⁻²)/r longer than the plain transient
        let t_tr = transient::inner_layer(d, sim.prec()) + (1e2f64).ln() / d.relaxation_rate().to_f64();
        let span = period_formula(d, &model.params).to_f64();
        let n = 9;
        let times: Vec<R> = (0..n).map(|k| sim.num(t_tr + span * k as f64 / (n - 1) as f64)).collect();
        let qs = sim.sample(&model, &q0, &sim.num(0.0), &times)?;
        let mut worst = sim.num(0.0);
        for q in &qs {
            let bb = q.mul_vec(&model.params.b());
            let ang = bb.cross(&d.beta[0]).norm().atan2(&bb.dot(&d.beta[0]));
            worst = worst.max_of(ang);
        }
        Ok(Raw::scalar(sim.num(0.0), worst).with_note(format!("B(0) at {start_angle:.4} rad from β₀ (10⁻² from −β₀)")))
    }
}


// ------------------------------------------------------------------- P B¹

/// `low-a/pb1` (solvepb1lowa): P B⁽¹⁾ = sin ψ (cos λ β₁ + sin λ β₂ +
/// sin(λ − ζ) tan ι β₀). Measured as P(B − β₀)/a at 9 times over one
/// period after the transient, with λ from the measured e₃ at the same
/// times; relative error O(a).
pub struct Pb1;

static PB1_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/pb1",
    label: "solvepb1lowa",
    section: "3",
    statement: "P B⁽¹⁾ = sin ψ (cos λ β₁ + sin λ β₂ + sin(λ − ζ) tan ι β₀)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 1.0, norm: ErrorNorm::Relative },
    corrects: None,
};

impl Measure for Pb1 {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let d = &sim.d;
        let t_tr = transient::inner_layer(d, sim.prec());
        let span = period_formula(d, &model.params).to_f64();
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        for (_, q) in samples(sim, &model, t_tr, span, 9)? {
            let b = q.mul_vec(&model.params.b());
            let lam = lambda_of(d, &q);
            let m = d.p.mul_vec(&b.sub(&d.beta[0])).scale(&(model.params.a.like(1.0) / &model.params.a));
            pred.extend(pb1_formula(d, &model.params, &lam).0);
            meas.extend(m.0);
        }
        Ok(Raw::vector(pred, meas).with_stride(3))
    }
}


// -------------------------------------------------------------- λ equation

/// `low-a/lambda-ode` (deflambdalowa, dTlambda): e₃ stays on the cone
/// e₃·β₀ = cos ψ and λ obeys dλ/dT = cos ψ − sin ψ tan ι sin(λ − ζ).
/// From λ₀ measured after the transient, the exact solution of the scalar
/// ODE ([`lambda_solution`]) is compared with the measured λ at 9 times over
/// one period (T = O(1)), together with e₃·β₀ − cos ψ; absolute error O(a).
pub struct LambdaOde;

static LAMBDA_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/lambda-ode",
    label: "deflambdalowa, dTlambda",
    section: "3",
    statement: "e₃ = cos ψ β₀ + sin ψ (cos λ β₁ + sin λ β₂) with dλ/dT = cos ψ − sin ψ tan ι sin(λ − ζ), T = a t",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 1.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

impl Measure for LambdaOde {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let d = &sim.d;
        let (c, k) = c_k(d, &model.params);
        let t_tr = transient::inner_layer(d, sim.prec());
        let span = period_formula(d, &model.params).to_f64();
        let s = samples(sim, &model, t_tr, span, 9)?;
        let (t0, q0) = &s[0];
        let lam0 = lambda_of(d, q0);
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        for (t, q) in &s[1..] {
            let dt = (t.clone() - t0) * &model.params.a;
            let lp = lambda_solution(&c, &k, &d.zeta, &lam0, &dt);
            let lm = nearest_branch(&lambda_of(d, q), &lp);
            pred.push(lp);
            meas.push(lm);
            pred.push(model.params.cos_psi.clone());
            meas.push(q.col(2).dot(&d.beta[0]));
        }
        Ok(Raw::vector(pred, meas).with_stride(2))
    }
}


// --------------------------------------------------------- regime boundary

/// `low-a/regime-boundary` (sec-lowa): relative equilibrium for
/// ψ ∈ (π/2 − ι, π/2 + ι), periodic motion outside. With
/// `closing_sentence`, the claim `low-a/equilibrium-interval-iota` of the
/// section's last sentence: "stable equilibria for ψ ∈ \[ι, π − ι\] and
/// periodic orbit when ψ ∉ \[ι, π − ι\]". Classified at a = 0.05 σ₂ on ψ
/// points at least [`BOUNDARY_MARGIN`] from both boundaries, including
/// ψ = π/4 and 3π/4, where the two statements always disagree (ι ≠ π/4).
pub struct RegimeBoundary {
    /// Encode the closing sentence's interval \[ι, π − ι\] instead.
    pub closing_sentence: bool,
}

static RB_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/regime-boundary",
    label: "sec-lowa",
    section: "3",
    statement: "relative equilibrium for ψ ∈ (π/2 − ι, π/2 + ι), periodic motion outside",
    kind: ClaimKind::Classification,
    corrects: None,
};

static RB2_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/equilibrium-interval-iota",
    label: "sec-lowa",
    section: "3 (last sentence)",
    statement: "the bifurcation is between stable equilibria for ψ ∈ [ι, π − ι] and periodic orbits for ψ ∉ [ι, π − ι]",
    kind: ClaimKind::Classification,
    corrects: None,
};

impl RegimeBoundary {
    fn predicted(&self, iota: f64, psi: f64) -> &'static str {
        let inside = if self.closing_sentence {
            psi >= iota && psi <= PI - iota
        } else {
            (psi - FRAC_PI_2).abs() < iota
        };
        if inside { "equilibrium" } else { "periodic" }
    }
}

impl Measure for RegimeBoundary {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let d = &sim.d;
        let iota = d.iota.to_f64();
        let (c, k) = (pt.psi.cos(), pt.psi.sin() * iota.tan());
        // slow relaxation onto the λ-equilibrium: rate a √(k² − c²)
        let slow = pt.a * (k * k - c * c).abs().sqrt().max(1e-3);
        let t_settle = transient::inner_layer(d, 53) + 40.0 / slow;
        let t_search = 3.0 * 2.0 * PI / (pt.a * (c * c - k * k).abs().sqrt().max(1e-3));
        let b = classify(sim, &model, &Mat3::identity(sim.prec()), t_settle, t_search)?;
        let pred = self.predicted(iota, pt.psi);
        let zero = sim.num(0.0);
        let mut raw = Raw::scalar(zero.clone(), zero);
        raw.labels = Some((pred.to_string(), b.label().to_string()));
        raw.note = Some(match &b {
            crate::classify::Behaviour::Periodic { period, .. } => format!("period {period:.6e}"),
            crate::classify::Behaviour::Equilibrium { speed, .. } => format!("|dQ/dt| = {speed:.1e}"),
            crate::classify::Behaviour::Unresolved { reason } => reason.clone(),
        });
        Ok(raw)
    }
}

impl Claim for RegimeBoundary {
    fn info(&self) -> &ClaimInfo {
        if self.closing_sentence { &RB2_INFO } else { &RB_INFO }
    }
    fn applies(&self, sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
        small_a(sw, pt)?;
        let iota = sw.d.iota;
        let near = |b: f64| (pt.psi - b).abs() < BOUNDARY_MARGIN;
        if near(FRAC_PI_2 - iota) || near(FRAC_PI_2 + iota) || near(iota) || near(PI - iota) {
            return Err(OutOfRegime::NearBoundary { psi: pt.psi });
        }
        Ok(())
    }
    fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
        pt.psi
    }
    fn study_points(&self, sw: &Swimmer, quick: bool) -> Vec<Point> {
        let a = 0.05 * sw.d.sigma2;
        let iota = sw.d.iota;
        let mut psis = vec![PI / 4.0, 3.0 * PI / 4.0];
        if !quick {
            psis.extend([FRAC_PI_2 - iota - 0.15, FRAC_PI_2 - iota + 0.15, FRAC_PI_2, FRAC_PI_2 + iota - 0.15, FRAC_PI_2 + iota + 0.15]);
        } else {
            psis.extend([FRAC_PI_2 - iota - 0.15, FRAC_PI_2]);
        }
        psis.sort_by(f64::total_cmp);
        psis.into_iter()
            .filter(|&p| p > 0.02 && p < PI - 0.02)
            .map(|p| Point::new(a, p))
            .filter(|q| self.applies(sw, q).is_ok())
            .collect()
    }
    fn rungs(&self) -> Rungs {
        Rungs::new(Rung::Dop853Fine, Rung::Dop853Fine)
    }
}

// -------------------------------------------------------------- equilibria

/// `low-a/equilibrium` (sec-lowa): inside (π/2 − ι, π/2 + ι) the λ equation
/// has equilibria λ = ζ + π/2 ± arccos(cos ψ cos ι/(sin ψ sin ι)), the minus
/// sign stable, the plus sign unstable. Both relative equilibria of (sysQ)
/// are found by Newton's method from the predicted λ (with B = β₀), and their
/// stability from the eigenvalues of the linearised flow. Compared:
/// (λ₋, λ₊, sign max Re μ₋, sign max Re μ₊) against (λ₋, λ₊, −1, +1); a
/// stability mismatch is an O(1) error, so it cannot hide. Error O(a).
pub struct Equilibrium;

static EQ_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/equilibrium",
    label: "sec-lowa",
    section: "3",
    statement: "λ = ζ + π/2 ± arccos(cos ψ cos ι / (sin ψ sin ι)); minus sign stable, plus unstable",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 1.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

impl Measure for Equilibrium {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let d = &sim.d;
        let pr = &model.params;
        let (lm, lp) = equilibrium_lambdas(d, pr);
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        let mut notes = Vec::new();
        for (lam, sign) in [(lm, -1.0), (lp, 1.0)] {
            let e3 = d.beta[0]
                .scale(&pr.cos_psi)
                .add(&d.beta[1].scale(&(pr.sin_psi.clone() * &lam.cos())))
                .add(&d.beta[2].scale(&(pr.sin_psi.clone() * &lam.sin())));
            let guess = q_from_e3_b(&e3, &d.beta[0], pr);
            let eq = newton(&model, &guess, 60).ok_or_else(|| ClaimError::NotApplicable {
                claim: EQ_INFO.id.into(),
                reason: "Newton's method did not converge from the predicted equilibrium".into(),
            })?;
            let lam_meas = nearest_branch(&lambda_of(d, &eq.q), &lam);
            let ev = eigenvalues(&linearisation(&model, &eq.q));
            let max_re = ev.iter().map(|e| e.0).fold(f64::NEG_INFINITY, f64::max);
            notes.push(format!("eigenvalues {:?}", ev.iter().map(|e| format!("{:.3e}{:+.3e}i", e.0, e.1)).collect::<Vec<_>>()));
            pred.push(lam);
            meas.push(lam_meas);
            pred.push(sim.num(sign));
            meas.push(sim.num(if max_re < 0.0 { -1.0 } else { 1.0 }));
        }
        Ok(Raw::vector(pred, meas).with_stride(2).with_note(notes.join("; ")))
    }
}

impl Claim for Equilibrium {
    fn info(&self) -> &ClaimInfo {
        &EQ_INFO
    }
    fn applies(&self, sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
        small_a(sw, pt)?;
        equilibrium_side(sw, pt.psi)
    }
    fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
        pt.a
    }
    fn study_points(&self, sw: &Swimmer, quick: bool) -> Vec<Point> {
        let psi = FRAC_PI_2 - sw.d.iota / 2.0;
        study_grid(sw, quick, &[psi, PI - psi])
    }
}

// ------------------------------------------------------------------ period

/// `low-a/period` (periodlowa): the SO(3) period of the motion is
/// 2π cos ι / (a √(cos(ι+ψ) cos(ι−ψ))) + O(1); relative error O(a). The
/// period is measured on SO(3) (not in the quaternion double cover) by
/// [`crate::period`], with the spread of two successive periods as its own
/// error.
pub struct Period;

static PERIOD_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/period",
    label: "periodlowa",
    section: "3",
    statement: "period 2π cos ι / (a √(cos(ι+ψ) cos(ι−ψ))), measured in SO(3)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 1.0, norm: ErrorNorm::Relative },
    corrects: None,
};

impl Measure for Period {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let (t, spread) = measured_period(sim, &model)?;
        Ok(Raw::scalar(period_formula(&sim.d, &model.params), t).with_own_error(spread))
    }
}


// ---------------------------------------------------------- period integral

/// `low-a/period-integral` (periodlowa): ∫_{ζ−π}^{ζ+π} dλ/(cos ψ − sin ψ
/// tan ι sin(λ − ζ)) = 2π cos ι / √(cos(ι+ψ) cos(ι−ψ)). The integrand is
/// periodic and analytic in a strip of half-width acosh(|cos ψ|/(sin ψ tan ι))
/// (its poles), so the trapezoidal rule with N nodes has error
/// ~ e^{−N·acosh(…)}; N is chosen for 256 bits. As printed the right side is
/// positive; for ψ > π/2 + ι the integrand is negative. The `corrected`
/// claim multiplies the right side by sign(cos ψ).
pub struct PeriodIntegral {
    /// The corrected claim.
    pub corrected: bool,
}

static PI_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/period-integral",
    label: "periodlowa",
    section: "3",
    statement: "∫_{ζ−π}^{ζ+π} dλ/(cos ψ − sin ψ tan ι sin(λ−ζ)) = 2π cos ι / √(cos(ι+ψ) cos(ι−ψ))",
    kind: ClaimKind::Identity,
    corrects: None,
};

static PIC_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/period-integral/corrected",
    label: "periodlowa",
    section: "3",
    statement: "∫_{ζ−π}^{ζ+π} dλ/(cos ψ − sin ψ tan ι sin(λ−ζ)) = sign(cos ψ) · 2π cos ι / √(cos(ι+ψ) cos(ι−ψ)); the period is its absolute value / a",
    kind: ClaimKind::Identity,
    corrects: Some("low-a/period-integral"),
};

/// The trapezoidal value of the period integral at the working precision.
pub fn period_integral<R: Real>(d: &Derived<R>, p: &crate::dynamics::Params<R>) -> R {
    let (c, k) = c_k(d, p);
    let prec = p.prec();
    let ratio = (c.abs() / &k).to_f64();
    let width = if ratio.is_finite() && ratio > 1.0 { ratio.acosh() } else { 10.0 };
    let n = ((f64::from(prec) * LN_2 + 20.0) / width).ceil() as usize + 8;
    let pi = R::pi(prec);
    let two_pi = pi.clone() * &c.like(2.0);
    let h = two_pi / &c.like(n as f64);
    let mut sum = c.zero_like();
    for j in 0..n {
        let mu = h.clone() * &c.like(j as f64) - &pi;
        let f = c.like(1.0) / &(c.clone() - &(k.clone() * &mu.sin()));
        sum += &f;
    }
    sum * &h
}

impl Measure for PeriodIntegral {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let pr = &model.params;
        let d = &sim.d;
        let closed = period_formula(d, pr) * &pr.a;
        let pred = if self.corrected { closed * &pr.cos_psi.signum_like() } else { closed };
        Ok(Raw::scalar(pred, period_integral(d, pr)))
    }
}

impl Claim for PeriodIntegral {
    fn info(&self) -> &ClaimInfo {
        if self.corrected { &PIC_INFO } else { &PI_INFO }
    }
    fn applies(&self, sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
        if (pt.psi - FRAC_PI_2).abs() > sw.d.iota {
            Ok(())
        } else {
            Err(OutOfRegime::PolesOnAxis)
        }
    }
    fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
        pt.psi
    }
    fn study_points(&self, sw: &Swimmer, quick: bool) -> Vec<Point> {
        let lo = FRAC_PI_2 - sw.d.iota;
        let hi = FRAC_PI_2 + sw.d.iota;
        let fr: &[f64] = if quick { &[0.5] } else { &[0.2, 0.5, 0.8] };
        let mut v: Vec<Point> = fr.iter().map(|f| Point::new(1.0, lo * f)).collect();
        v.extend(fr.iter().map(|f| Point::new(1.0, hi + (PI - hi) * f)));
        v
    }
    fn rungs(&self) -> Rungs {
        Rungs::new(Rung::Mpfr256, Rung::Mpfr256)
    }
}

// --------------------------------------------------------- infinite period

/// `low-a/infinite-period` (sec-lowa): the transition at ψ → π/2 ± ι goes
/// through a periodic orbit of infinite period. Measured: the SO(3) period
/// at ψ = π/2 − ι − δ for δ → 0 at a = 10⁻³ σ₂/0.05·… (a = 0.002 σ₂), whose
/// growth law is fitted; a saddle-node on the invariant circle, as (dTlambda)
/// has, gives T ∝ δ^{−1/2}, which the formula (periodlowa) also has.
pub struct InfinitePeriod;

static INF_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/infinite-period",
    label: "sec-lowa",
    section: "3",
    statement: "the transition at ψ → π/2 ± ι goes through a periodic orbit of infinite period: T ∝ δψ^(−1/2)",
    kind: ClaimKind::Exponent { param: AsymptoticParam::DeltaPsi, exponent: -0.5 },
    corrects: None,
};

impl Measure for InfinitePeriod {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let (t, spread) = measured_period(sim, &model)?;
        Ok(Raw::scalar(period_formula(&sim.d, &model.params), t).with_own_error(spread))
    }
}

impl Claim for InfinitePeriod {
    fn info(&self) -> &ClaimInfo {
        &INF_INFO
    }
    fn applies(&self, sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
        small_a(sw, pt)?;
        if sw.d.iota < MIN_IOTA_INFINITE_PERIOD {
            return Err(OutOfRegime::NarrowBand { iota: sw.d.iota });
        }
        if (pt.psi - FRAC_PI_2).abs() > sw.d.iota { Ok(()) } else { Err(OutOfRegime::NotPeriodic) }
    }
    fn param_value(&self, sw: &Swimmer, pt: &Point) -> f64 {
        (pt.psi - FRAC_PI_2).abs() - sw.d.iota
    }
    /// δψ = min(0.2, ι/4)·2⁻ᵏ at a = 0.002 σ₂: the law T ∝ δψ^(−1/2) holds for
    /// δψ ≪ 2ι (cos(ι − ψ) = sin(2ι + δψ) stays O(1)) and δψ ≫ the O(a) shift
    /// of the boundary at finite a.
    fn study_points(&self, sw: &Swimmer, quick: bool) -> Vec<Point> {
        let a = 0.002 * sw.d.sigma2;
        let n = if quick { 4 } else { 6 };
        let d0 = 0.2f64.min(sw.d.iota / 4.0);
        (0..n).map(|k| Point::new(a, FRAC_PI_2 - sw.d.iota - d0 / 2f64.powi(k))).collect()
    }
    fn rungs(&self) -> Rungs {
        Rungs::new(Rung::Dop853Coarse, Rung::TaylorF64)
    }
}

// ---------------------------------------------------- the paper's bounds

/// `low-a/paper-error-bounds` (sec-dni): for the paper's helix, the relative
/// error of the period formula against the numerical period is below
/// 7.6922·10⁻⁵ at a = 10⁻³ for ψ < π/2 − ι − 0.1988 and ψ > π/2 + ι + 0.2235;
/// below 0.0198 at a = 0.0159 on \[0, π/2 − ι − 0.2267) ∪ (π/2 + ι + 0.1002, π\];
/// below 0.0291 at a = 0.0208 on \[0, π/2 − ι − 0.2126) ∪ (π/2 + ι + 0.1297, π\].
/// A sweep of ψ over each range; each point is a bound check.
pub struct PaperErrorBounds;

static PEB_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/paper-error-bounds",
    label: "sec-dni",
    section: "6.3",
    statement: "relative period error < 7.6922·10⁻⁵ (a = 10⁻³), < 0.0198 (a = 0.0159), < 0.0291 (a = 0.0208) on the stated ψ ranges, for the paper helix",
    kind: ClaimKind::Bound,
    corrects: None,
};

impl Measure for PaperErrorBounds {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Raw<R>, ClaimError> {
        let (_, bound, _, _) = PAPER_BOUNDS
            .iter()
            .find(|b| (b.0 - pt.a).abs() < 1e-12)
            .copied()
            .ok_or_else(|| ClaimError::NotApplicable { claim: PEB_INFO.id.into(), reason: "a must be one of 10⁻³, 0.0159, 0.0208".into() })?;
        let model = sim.model(pt.a, pt.psi)?;
        let (t, spread) = measured_period(sim, &model)?;
        let pred = period_formula(&sim.d, &model.params);
        let rel = ((pred - &t) / &t).abs();
        let rel_err = spread / t.to_f64();
        Ok(Raw::scalar(sim.num(bound), rel).with_own_error(rel_err))
    }
}

impl Claim for PaperErrorBounds {
    fn info(&self) -> &ClaimInfo {
        &PEB_INFO
    }
    fn applies(&self, sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
        if sw.name != "paper-helix" {
            return Err(OutOfRegime::NotPaperHelix { what: "the bounds are the paper's, for its helix" });
        }
        let Some(b) = PAPER_BOUNDS.iter().find(|b| (b.0 - pt.a).abs() < 1e-12) else {
            return Err(OutOfRegime::NotListed { what: "a must be one of 10⁻³, 0.0159, 0.0208" });
        };
        let (lo, hi) = (FRAC_PI_2 - sw.d.iota - b.2, FRAC_PI_2 + sw.d.iota + b.3);
        if pt.psi < lo || pt.psi > hi { Ok(()) } else { Err(OutOfRegime::InsideExcluded { lo, hi }) }
    }
    fn param_value(&self, _sw: &Swimmer, pt: &Point) -> f64 {
        pt.psi
    }
    fn study_points(&self, sw: &Swimmer, quick: bool) -> Vec<Point> {
        // fractions of each range, from its end at the regime boundary
        // (where the error is largest, so a bound that fails, fails there
        // first) outwards; the quick study keeps the end and the middle
        let fs: &[f64] = if quick { &[0.05, 0.5] } else { &[0.05, 0.1, 0.3, 0.5, 0.7, 0.9] };
        let mut v = Vec::new();
        for (a, _, l, r) in PAPER_BOUNDS {
            let lo = FRAC_PI_2 - sw.d.iota - l;
            let hi = FRAC_PI_2 + sw.d.iota + r;
            for &f in fs {
                // the left range runs from the boundary end lo down to 0
                let f_left = 1.0 - f;
                v.push(Point::new(a, lo * f_left));
                v.push(Point::new(a, hi + (PI - hi) * f));
            }
        }
        v
    }
    fn rungs(&self) -> Rungs {
        Rungs::new(Rung::Dop853Coarse, Rung::TaylorF64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lambda_solution_solves_the_scalar_ode() {
        let (c, k, zeta) = (0.9f64, 0.4f64, 0.7f64);
        let l0 = 2.5;
        let h = 1e-5;
        for dt in [0.0, 0.3, 2.0, 7.5, 20.0] {
            let l = lambda_solution(&c, &k, &zeta, &l0, &dt);
            let lp = lambda_solution(&c, &k, &zeta, &l0, &(dt + h));
            let lm = lambda_solution(&c, &k, &zeta, &l0, &(dt - h));
            let deriv = (lp - lm) / (2.0 * h);
            assert!((deriv - (c - k * (l - zeta).sin())).abs() < 1e-7, "dt {dt}");
        }
        assert!((lambda_solution(&c, &k, &zeta, &l0, &0.0) - l0).abs() < 1e-14);
        // decreasing for c < 0
        let l = lambda_solution(&-0.9, &0.4, &zeta, &l0, &10.0);
        assert!(l < l0 - 5.0);
    }

    #[test]
    fn period_integral_matches_the_period_at_low_psi() {
        let sw = Swimmer::paper_helix();
        let p = crate::dynamics::Params::new(1.0, 0.2).unwrap();
        let i = period_integral(&sw.d, &p);
        let f = period_formula(&sw.d, &p);
        assert!((i - f).abs() < 1e-12 * f);
    }
}
