//! Where the motion at small a is periodic and where it has relative equilibria: the boundary ψ = π/2 ± ι (both statements of section 3) and the equilibria λ±.

use super::*;
use crate::claims::{Labels, Observed};

/// `low-a/regime-boundary` (sec-lowa): relative equilibrium for
/// ψ ∈ (π/2 − ι, π/2 + ι), periodic motion outside. With
/// `closing_sentence`, the claim `low-a/equilibrium-interval-iota` of the
/// section's last sentence: "stable equilibria for ψ ∈ \[ι, π − ι\] and
/// periodic orbit when ψ ∉ \[ι, π − ι\]". Classified at a = 0.05 σ₂ on ψ
/// points 0.15 from the boundaries, including ψ = π/4 and 3π/4, where the
/// two statements always disagree (ι ≠ π/4); and 10⁻³ either side of
/// π/2 ± ι at a = 3·10⁻⁴ σ₂ ([`BOUNDARY_NEAR`], [`BOUNDARY_NEAR_A_PER_SIGMA`]),
/// where the boundary's O(a) shift is a tenth of that: a boundary misplaced
/// by 10⁻³ is refuted.
pub struct RegimeBoundary {
    /// Encode the closing sentence's interval \[ι, π − ι\] instead.
    pub closing_sentence: bool,
    /// Added to ι in the predicted interval: 0 as printed; another value
    /// plants a misplaced boundary (the test of the near-boundary points).
    pub iota_shift: f64,
}

pub(super) static RB_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/regime-boundary",
    label: "sec-lowa",
    section: "3",
    statement: "relative equilibrium for ψ ∈ (π/2 − ι, π/2 + ι), periodic motion outside",
    kind: ClaimKind::Classification,
    corrects: None,
};

pub(super) static RB2_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/equilibrium-interval-iota",
    label: "sec-lowa",
    section: "3 (last sentence)",
    statement: "the bifurcation is between stable equilibria for ψ ∈ [ι, π − ι] and periodic orbits for ψ ∉ [ι, π − ι]",
    kind: ClaimKind::Classification,
    corrects: None,
};

impl RegimeBoundary {
    fn predicted(&self, iota: f64, psi: f64) -> &'static str {
        let iota = iota + self.iota_shift;
        let inside = if self.closing_sentence {
            psi >= iota && psi <= PI - iota
        } else {
            (psi - FRAC_PI_2).abs() < iota
        };
        if inside { "equilibrium" } else { "periodic" }
    }
}

impl Measure for RegimeBoundary {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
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
        let mut raw = Comparison::scalar(zero.clone(), zero);
        raw.labels = Some(Labels::new(pred, Observed::from_label(b.label())));
        raw.note = Some(match &b {
            crate::classify::Behaviour::Periodic { period, .. } => format!("period {period:.6e}"),
            crate::classify::Behaviour::Equilibrium { speed, .. } => format!("|dQ/dt| = {speed:.1e}"),
            crate::classify::Behaviour::Unresolved { reason } => reason.clone(),
        });
        Ok(raw)
    }
}

/// Small a, away from the boundaries π/2 ∓ ι, ι and π − ι by at least
/// [`BOUNDARY_NEAR`] and [`BOUNDARY_SHIFT_FACTOR`]·a/σ₂ (the boundary's
/// O(a) shift at finite a).
fn away_from_boundaries(sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
    small_a(sw, pt)?;
    let iota = sw.d.iota;
    let margin = BOUNDARY_NEAR.max(BOUNDARY_SHIFT_FACTOR * pt.a / sw.d.sigma2);
    let near = |b: f64| (pt.psi - b).abs() < margin;
    if near(FRAC_PI_2 - iota) || near(FRAC_PI_2 + iota) || near(iota) || near(PI - iota) {
        return Err(OutOfRegime::NearBoundary { psi: pt.psi, margin });
    }
    Ok(())
}

/// ψ = π/4, 3π/4 and 0.15 either side of π/2 ∓ ι and π/2 (quick: π/4, 3π/4,
/// π/2 − ι − 0.15 and π/2) at a = 0.05 σ₂; and, quick and full,
/// [`BOUNDARY_NEAR`] either side of π/2 ∓ ι at a = [`BOUNDARY_NEAR_A_PER_SIGMA`]·σ₂
/// (at most 0.9 [`crate::tolerances::STIFF_A_MAX`]); those in the regime.
fn regime_boundary_points(sw: &Swimmer, quick: bool) -> Vec<Point> {
    let a = 0.05 * sw.d.sigma2;
    let iota = sw.d.iota;
    let mut psis = vec![PI / 4.0, 3.0 * PI / 4.0];
    if !quick {
        psis.extend([FRAC_PI_2 - iota - 0.15, FRAC_PI_2 - iota + 0.15, FRAC_PI_2, FRAC_PI_2 + iota - 0.15, FRAC_PI_2 + iota + 0.15]);
    } else {
        psis.extend([FRAC_PI_2 - iota - 0.15, FRAC_PI_2]);
    }
    psis.sort_by(f64::total_cmp);
    // below STIFF_A_MAX the f64 rungs are Radau IIA, whose steps follow the
    // slow passage past the boundary: 0.15 s a point where DOP853 takes
    // 0.5–1 s (random swimmers with σ₂ ≈ 0.46)
    let a_near = (BOUNDARY_NEAR_A_PER_SIGMA * sw.d.sigma2).min(0.9 * crate::tolerances::STIFF_A_MAX);
    // 1.001: the decimal ψ of a point must not round inside the margin
    let d = 1.001 * BOUNDARY_NEAR;
    let near = [FRAC_PI_2 - iota - d, FRAC_PI_2 - iota + d, FRAC_PI_2 + iota - d, FRAC_PI_2 + iota + d];
    psis.into_iter()
        .map(|p| Point::new(a, p))
        .chain(near.into_iter().map(|p| Point::new(a_near, p)))
        .filter(|q| q.psi > 0.02 && q.psi < PI - 0.02)
        .filter(|q| away_from_boundaries(sw, q).is_ok())
        .collect()
}

impl RegimeBoundary {
    /// The claim's row: a classification sweep in ψ, at DOP853 10⁻¹².
    pub fn row(self) -> Box<dyn Claim> {
        let info = if self.closing_sentence { &RB2_INFO } else { &RB_INFO };
        let design = Design::study(regime_boundary_points);
        let rungs = Rungs::new(Rung::Dop853Fine, Rung::Dop853Fine);
        Row::new(info, Regime::Custom(away_from_boundaries), Param::Psi, design, rungs, self).boxed()
    }
}

/// `low-a/equilibrium` (sec-lowa): inside (π/2 − ι, π/2 + ι) the λ equation
/// has equilibria λ = ζ + π/2 ± arccos(cos ψ cos ι/(sin ψ sin ι)), the minus
/// sign stable, the plus sign unstable. Both relative equilibria of (sysQ)
/// are found by Newton's method from the predicted λ (with B = β₀), and their
/// stability from the eigenvalues of the linearised flow. Compared:
/// (λ₋, λ₊, sign max Re μ₋, sign max Re μ₊) against (λ₋, λ₊, −1, +1); a
/// stability mismatch is an O(1) error, so it cannot hide. Error O(a).
pub struct Equilibrium {
    /// The factor of the arccos term in the λ the study predicts and starts
    /// Newton's method from: 1 as printed; another value plants an error
    /// there ([`Measure::planted`]).
    pub arccos_factor: f64,
}

/// The arccos term of the predicted λ, which Newton's method starts from.
const EQ_USES: [FormulaUse; 1] = [FormulaUse { name: "arccos(cos ψ cos ι/(sin ψ sin ι))", role: UseRole::Formula }];

pub(super) static EQ_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/equilibrium",
    label: "sec-lowa",
    section: "3",
    statement: "λ = ζ + π/2 ± arccos(cos ψ cos ι / (sin ψ sin ι)); minus sign stable, plus unstable",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 1.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

impl Measure for Equilibrium {
    fn formula_uses(&self) -> &'static [FormulaUse] {
        &EQ_USES
    }
    fn planted(&self, name: &str, factor: f64) -> Option<Self> {
        (name == EQ_USES[0].name).then_some(Equilibrium { arccos_factor: self.arccos_factor * factor })
    }
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let d = &sim.d;
        let pr = &model.params;
        let (lm, lp) = equilibrium_lambdas(d, pr);
        // ζ + π/2 ∓ f·arccos(…), f = 1 as printed
        let (lm, lp) = if self.arccos_factor == 1.0 {
            (lm, lp)
        } else {
            let half = lm.like(0.5);
            let (mid, ac) = ((lm.clone() + &lp) * &half, (lp - &lm) * &half * &lm.like(self.arccos_factor));
            (mid.clone() - &ac, mid + &ac)
        };
        let mut pred = Vec::new();
        let mut meas = Vec::new();
        let mut notes = Vec::new();
        for (lam, sign) in [(lm, -1.0), (lp, 1.0)] {
            let e3 = d.beta[0]
                .scale(&pr.cos_psi)
                .add(&d.beta[1].scale(&(pr.sin_psi.clone() * &lam.cos())))
                .add(&d.beta[2].scale(&(pr.sin_psi.clone() * &lam.sin())));
            let guess = q_from_e3_b(&e3, &d.beta[0], pr);
            let eq = newton(&model, &guess, 60).ok_or_else(|| ClaimError::Measurement {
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
        Ok(Comparison::vector(pred, meas).with_stride(2).with_note(notes.join("; ")))
    }
}

impl Equilibrium {
    /// The claim's row: the study in a at ψ = π/2 ∓ ι/2, inside the band.
    pub fn row(self) -> Box<dyn Claim> {
        let design = Design::study(|sw, quick| {
            let psi = FRAC_PI_2 - sw.d.iota / 2.0;
            study_grid(sw, quick, &[psi, PI - psi])
        });
        // Newton's method starts from the predicted equilibrium
        Row::new(&EQ_INFO, Regime::SmallA(Side::Equilibrium), Param::A, design, Rungs::ALL, self).formula_dependent().boxed()
    }
}
