//! The period (periodlowa): measured, as an integral, at the boundary (infinite period) and against the bounds of section 6.

use super::*;

/// `low-a/period` (periodlowa): the SO(3) period of the motion is
/// 2π cos ι / (a √(cos(ι+ψ) cos(ι−ψ))) + O(1); relative error O(a). The
/// period is measured on SO(3) (not in the quaternion double cover) by
/// [`crate::period`], with the spread of two successive periods as its own
/// error.
pub struct Period;

/// `low-a/period`: its id, label, statement and kind (also used by the branch checks of [`crate::orbits::checks`]).
pub static PERIOD_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/period",
    label: "periodlowa",
    section: "3",
    statement: "period 2π cos ι / (a √(cos(ι+ψ) cos(ι−ψ))), measured in SO(3)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 1.0, norm: ErrorNorm::Relative },
    corrects: None,
};

impl Measure for Period {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let (t, spread) = measured_period(sim, &model)?;
        Ok(Comparison::scalar(period_formula(&sim.d, &model.params), t).with_own_error(spread))
    }
}

/// `low-a/period-integral` (periodlowa): $\int_{ζ−π}^{ζ+π} \frac{dλ}{\cos ψ − \sin ψ
/// \tan ι \sin(λ − ζ)} = \frac{2π \cos ι}{\sqrt{\cos(ι+ψ) \cos(ι−ψ)}}$. The integrand is
/// periodic and analytic in a strip of half-width acosh(|cos ψ|/(sin ψ tan ι))
/// (its poles), so the trapezoidal rule with N nodes has error
/// $\sim e^{−N \operatorname{acosh}(…)}$; N is chosen for 256 bits. As printed the right side is
/// positive; for ψ > π/2 + ι the integrand is negative. The `corrected`
/// claim multiplies the right side by sign(cos ψ).
pub struct PeriodIntegral {
    /// The corrected claim.
    pub corrected: bool,
}

pub(super) static PI_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/period-integral",
    label: "periodlowa",
    section: "3",
    statement: "∫_{ζ−π}^{ζ+π} dλ/(cos ψ − sin ψ tan ι sin(λ−ζ)) = 2π cos ι / √(cos(ι+ψ) cos(ι−ψ))",
    kind: ClaimKind::Identity,
    corrects: None,
};

pub(super) static PIC_INFO: ClaimInfo = ClaimInfo {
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
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let pr = &model.params;
        let d = &sim.d;
        let closed = period_formula(d, pr) * &pr.a;
        let pred = if self.corrected { closed * &pr.cos_psi.signum_like() } else { closed };
        Ok(Comparison::scalar(pred, period_integral(d, pr)))
    }
}

/// Outside the band |ψ − π/2| ≤ ι, where the poles of the integrand are off
/// the axis.
fn poles_off_axis(sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
    if (pt.psi - FRAC_PI_2).abs() > sw.d.iota { Ok(()) } else { Err(OutOfRegime::PolesOnAxis) }
}

impl PeriodIntegral {
    /// The claim's row: a sweep in ψ on both sides of the band at a = 1
    /// (quick: the middle of each side), at 256 bits.
    pub fn row(self) -> Box<dyn Claim> {
        let design = Design::study(|sw, quick| {
            let lo = FRAC_PI_2 - sw.d.iota;
            let hi = FRAC_PI_2 + sw.d.iota;
            let fr: &[f64] = if quick { &[0.5] } else { &[0.2, 0.5, 0.8] };
            let mut v: Vec<Point> = fr.iter().map(|f| Point::new(1.0, lo * f)).collect();
            v.extend(fr.iter().map(|f| Point::new(1.0, hi + (PI - hi) * f)));
            v
        });
        let info = if self.corrected { &PIC_INFO } else { &PI_INFO };
        Row::new(info, Regime::Custom(poles_off_axis), Param::Psi, design, Rungs::new(Rung::Mpfr256, Rung::Mpfr256), self).boxed()
    }
}

/// `low-a/infinite-period` (sec-lowa): the transition at ψ → π/2 ± ι goes
/// through a periodic orbit of infinite period. Measured: the SO(3) period
/// at ψ = π/2 − ι − δ for δ → 0 at small a, whose
/// growth law is fitted; a saddle-node on the invariant circle, as (dTlambda)
/// has, gives $T ∝ δ^{−1/2}$, which the formula (periodlowa) also has. The
/// Mason number is [`INFINITE_PERIOD_A_PER_DELTA`]·δ_min·σ₂, δ_min the study's
/// smallest δ: at finite a the boundary sits O(a) from π/2 − ι, which moves
/// the local exponent at δ by about s·a/(2δ) (see the constant).
pub struct InfinitePeriod;

/// `low-a/infinite-period`: its id, label, statement and kind (also used by the branch checks of [`crate::orbits::checks`]).
pub static INF_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/infinite-period",
    label: "sec-lowa",
    section: "3",
    statement: "the transition at ψ → π/2 ± ι goes through a periodic orbit of infinite period: T ∝ δψ^(−1/2)",
    kind: ClaimKind::Exponent { param: AsymptoticParam::DeltaPsi, exponent: -0.5, leading_term: None },
    corrects: None,
};

impl Measure for InfinitePeriod {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let (t, spread) = measured_period(sim, &model)?;
        Ok(Comparison::scalar(period_formula(&sim.d, &model.params), t).with_own_error(spread))
    }
}

/// Small a, a band wide enough ([`MIN_IOTA_INFINITE_PERIOD`]) and the
/// periodic side.
fn infinite_period_regime(sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
    small_a(sw, pt)?;
    if sw.d.iota < MIN_IOTA_INFINITE_PERIOD {
        return Err(OutOfRegime::NarrowBand { iota: sw.d.iota });
    }
    if (pt.psi - FRAC_PI_2).abs() <= sw.d.iota {
        return Err(OutOfRegime::NotPeriodic);
    }
    // δψ ≫ the O(a) shift of the boundary at finite a: no closer than the
    // full study's smallest δψ (an extension of the study stops there; below
    // it the generic body's local exponent leaves −1/2, −0.484 → −0.459)
    if distance_to_band(sw, pt) < min_delta(sw) * (1.0 - 1e-12) {
        return Err(OutOfRegime::ParameterRange { hint: format!("δψ = |ψ − π/2| − ι must be at least {:.3e}, where the O(a) shift of the boundary is still negligible", min_delta(sw)) });
    }
    Ok(())
}

/// The smallest δψ of `low-a/infinite-period`: min(0.2, ι/4)·2⁻⁵, the end of
/// its full study.
fn min_delta(sw: &Swimmer) -> f64 {
    0.2f64.min(sw.d.iota / 4.0) / 32.0
}

/// δψ = |ψ − π/2| − ι, the distance to the regime boundary of the formula.
fn distance_to_band(sw: &Swimmer, pt: &Point) -> f64 {
    (pt.psi - FRAC_PI_2).abs() - sw.d.iota
}

impl InfinitePeriod {
    /// The claim's row: δψ = min(0.2, ι/4)·2⁻ᵏ at a = [`INFINITE_PERIOD_A_PER_DELTA`]·δ_min·σ₂ (k < 6; quick:
    /// 4): the law T ∝ δψ^(−1/2) holds for δψ ≪ 2ι (cos(ι − ψ) = sin(2ι + δψ)
    /// stays O(1)) and δψ ≫ the O(a) shift of the boundary at finite a. On
    /// the f64 rungs.
    pub fn row(self) -> Box<dyn Claim> {
        let design = Design::study(|sw, quick| {
            let a = INFINITE_PERIOD_A_PER_DELTA * min_delta(sw) * sw.d.sigma2;
            let n = if quick { 4 } else { 6 };
            let d0 = 0.2f64.min(sw.d.iota / 4.0);
            (0..n).map(|k| Point::new(a, FRAC_PI_2 - sw.d.iota - d0 / 2f64.powi(k))).collect()
        });
        let rungs = Rungs::new(Rung::Dop853Coarse, Rung::TaylorF64);
        Row::new(&INF_INFO, Regime::Custom(infinite_period_regime), Param::Custom(distance_to_band), design, rungs, self).boxed()
    }
}

/// `low-a/paper-error-bounds` (sec-dni): for the paper's helix, the relative
/// error of the period formula against the numerical period is below
/// 7.6922·10⁻⁵ at a = 10⁻³ for ψ < π/2 − ι − 0.1988 and ψ > π/2 + ι + 0.2235;
/// below 0.0198 at a = 0.0159 on \[0, π/2 − ι − 0.2267) ∪ (π/2 + ι + 0.1002, π\];
/// below 0.0291 at a = 0.0208 on \[0, π/2 − ι − 0.2126) ∪ (π/2 + ι + 0.1297, π\].
/// A sweep of ψ over each range; each point is a bound check.
pub struct PaperErrorBounds;

pub(super) static PEB_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/paper-error-bounds",
    label: "sec-dni",
    section: "6.3",
    statement: "relative period error < 7.6922·10⁻⁵ (a = 10⁻³), < 0.0198 (a = 0.0159), < 0.0291 (a = 0.0208) on the stated ψ ranges, for the paper helix",
    kind: ClaimKind::Bound,
    corrects: None,
};

impl Measure for PaperErrorBounds {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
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
        Ok(Comparison::scalar(sim.num(bound), rel).with_own_error(rel_err))
    }
}

/// The paper's helix, at one of the paper's a, outside the excluded band
/// of that a.
pub fn paper_bounds_regime(sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
    if sw.name != "paper-helix" {
        return Err(OutOfRegime::NotPaperHelix { what: "the bounds are the paper's, for its helix" });
    }
    let Some(b) = PAPER_BOUNDS.iter().find(|b| (b.0 - pt.a).abs() < 1e-12) else {
        return Err(OutOfRegime::NotListed { what: "a must be one of 10⁻³, 0.0159, 0.0208" });
    };
    let (lo, hi) = (FRAC_PI_2 - sw.d.iota - b.2, FRAC_PI_2 + sw.d.iota + b.3);
    if pt.psi < lo || pt.psi > hi { Ok(()) } else { Err(OutOfRegime::InsideExcluded { lo, hi }) }
}

impl PaperErrorBounds {
    /// The claim's row: fractions of each stated range, from its end at the
    /// regime boundary (where the error is largest, so a bound that fails,
    /// fails there first) outwards; the quick study keeps the end and the
    /// middle. On the f64 rungs.
    pub fn row(self) -> Box<dyn Claim> {
        let design = Design::study(|sw, quick| {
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
        });
        let rungs = Rungs::new(Rung::Dop853Coarse, Rung::TaylorF64);
        Row::new(&PEB_INFO, Regime::Custom(paper_bounds_regime), Param::Psi, design, rungs, self).boxed()
    }
}
