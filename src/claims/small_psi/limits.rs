//! The limits of the small-ψ solution at small and at large a (sec-smallpsi).

use super::*;

/// `small-psi/limits` (smallpsi-a small): ‖u⁽¹⁾‖ ~ 1/a as a → ∞, and
/// `small-psi/limits-low-a` (smallpsi-a large): ‖u⁽¹⁾‖ ~ 1 as a → 0 (the
/// paper's two labels are attached to the opposite limits). Measured: the
/// RMS over a fast period of the measured u⁽¹⁾ at ε = 10⁻², ψ = asin ε; its
/// growth law in 1/a (resp. a) is fitted.
pub struct Limits {
    /// a → ∞ (else a → 0).
    pub large_a: bool,
}

pub(super) static LIM_HI_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/limits",
    label: "smallpsi-a small",
    section: "5.1",
    statement: "‖u⁽¹⁾‖ ~ 1/a as a → ∞ (fitted exponent in 1/a: 1)",
    kind: ClaimKind::Exponent { param: AsymptoticParam::InvA, exponent: 1.0, leading_term: None },
    corrects: None,
};

pub(super) static LIM_LO_INFO: ClaimInfo = ClaimInfo {
    id: "small-psi/limits-low-a",
    label: "smallpsi-a large",
    section: "5.1",
    statement: "‖u⁽¹⁾‖ ~ 1 as a → 0 (fitted exponent in a: 0)",
    kind: ClaimKind::Exponent { param: AsymptoticParam::A, exponent: 0.0, leading_term: None },
    corrects: None,
};

/// ε of the limits studies.
pub const LIMITS_EPS: f64 = 1e-2;

impl Measure for Limits {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let o = cached_orbit(sim, pt.a, pt.psi, SAMPLES)?;
        let d = &sim.d;
        let n = o.q.len();
        let mut s = o.a.zero_like();
        for k in 0..n {
            let u = o.u(d, k);
            s += &v2_dot(&u, &u);
        }
        let rms = (s / &o.a.like(n as f64)).sqrt();
        let pred = FirstOrder::new(d, &o.a, &o.varsigma).map(|f| f.rms()).unwrap_or_else(|| o.a.zero_like());
        Ok(Comparison::scalar(pred, rms).with_note("predicted: RMS of the printed u⁽¹⁾; measured: RMS of (−ς e₃·β₂, ς e₃·β₁)/ε"))
    }
}

/// The a of a limits study: five doublings from 10 max(σ₁, 1) (a → ∞,
/// quick: four) or eight halvings from σ₂/10 (a → 0, quick: seven). a → 0 is
/// cheap (the motion slows): a factor 128, so that an exponent 0.3 off (a
/// factor 4 over the range) shows; a → ∞ costs like a.
fn limits_points(sw: &Swimmer, quick: bool, large_a: bool) -> Vec<Point> {
    let n = match (large_a, quick) {
        (true, true) => 4,
        (true, false) => 5,
        (false, true) => 7,
        (false, false) => 8,
    };
    let psi = LIMITS_EPS.asin();
    (0..n)
        .map(|k| {
            let f = 2f64.powi(k);
            let a = if large_a { 10.0 * sw.d.sigma1.max(1.0) * f } else { 0.1 * sw.d.sigma2 / f };
            Point::new(a, psi)
        })
        .collect()
}

/// Small ε and large a: 1/a ≤ REGIME_FACTOR/σ₁.
fn limits_large_a_regime(sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
    small_eps(pt)?;
    let s1 = sw.d.sigma1;
    if 1.0 / pt.a <= REGIME_FACTOR / s1 { Ok(()) } else { Err(OutOfRegime::ANotLargeSigma1 { a: pt.a, sigma1: s1 }) }
}

/// Small ε and small a: a ≤ REGIME_FACTOR σ₂.
fn limits_small_a_regime(sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
    small_eps(pt)?;
    let s2 = sw.d.sigma2;
    if pt.a <= REGIME_FACTOR * s2 { Ok(()) } else { Err(OutOfRegime::ANotSmallSigma2 { a: pt.a, sigma2: s2 }) }
}

impl Limits {
    /// The claim's row: `small-psi/limits` (a → ∞, fitted in 1/a) or
    /// `small-psi/limits-low-a` (a → 0, fitted in a), on the f64 rungs.
    pub fn row(self) -> Box<dyn Claim> {
        let rungs = Rungs::new(Rung::Dop853Fine, Rung::TaylorF64);
        if self.large_a {
            let design = Design::study(|sw, quick| limits_points(sw, quick, true));
            Row::new(&LIM_HI_INFO, Regime::Custom(limits_large_a_regime), Param::InvA, design, rungs, self).boxed()
        } else {
            let design = Design::study(|sw, quick| limits_points(sw, quick, false));
            Row::new(&LIM_LO_INFO, Regime::Custom(limits_small_a_regime), Param::A, design, rungs, self).boxed()
        }
    }
}
