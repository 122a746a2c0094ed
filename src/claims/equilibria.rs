//! Claims about the relative equilibria of (sysQ) (the paper cites
//! their full classification to its references and uses them for fig.
//! "param regimes"): every equilibrium found is a zero of the vector field,
//! the count changes only where an eigenvalue crosses zero, and at small a
//! the stable one is the low-a prediction.

use super::table::{Design, Param, Row};
use std::f64::consts::FRAC_PI_2;

use super::regime::{Regime, Side};
use super::{Labels, Observed, AsymptoticParam, Claim, ClaimInfo, ClaimKind, ErrorNorm, Measure, Point, Comparison};
use crate::dynamics::{Model, Params};
use crate::fixed_points::{all_equilibria, newton};
use crate::error::ClaimError;
use crate::linalg::Mat3;
use crate::sim::{Rung, Rungs, Sim, SimReal};
use crate::tolerances::ZERO_EIGENVALUE_FRACTION;

/// All claims of this module.
pub fn claims() -> Vec<Box<dyn Claim>> {
    vec![Zeros.row(), CountChanges.row(), LowAMatch.row()]
}

/// `equilibria/zeros`: every relative equilibrium found by
/// [`all_equilibria`] (in f64) is, after a Newton polish at the working
/// precision from the decimals of the swimmer file, a zero of w = aQe₃ − PQb
/// to that precision (256 bits).
pub struct Zeros;

static ZEROS_INFO: ClaimInfo = ClaimInfo {
    id: "equilibria/zeros",
    label: "subsec-numsol (relative equilibria)",
    section: "6.2, fig. param regimes",
    statement: "each relative equilibrium found is a zero of the vector field of (sysQ) to working precision",
    kind: ClaimKind::Identity,
    corrects: None,
};

impl Measure for Zeros {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let m64 = Model::new(sim.d64.p.clone(), Params::new(pt.a, pt.psi)?);
        let found = all_equilibria(&m64, &sim.d64);
        if found.is_empty() {
            // nothing found is nothing checked, not a confirmation
            return Err(ClaimError::NotApplicable {
                claim: ZEROS_INFO.id.into(),
                reason: format!("no relative equilibrium was found at a = {}, ψ = {}: nothing to check", pt.a, pt.psi),
            });
        }
        let model = sim.model(pt.a, pt.psi)?;
        let mut res = Vec::new();
        for e in &found {
            let guess = Mat3::<R>::from_f64(e.q, sim.prec());
            let r = match newton(&model, &guess, 60) {
                Some(eq) => model.w(&eq.q.col(0), &eq.q.col(2)).norm(),
                None => sim.num(1.0),
            };
            res.push(r);
        }
        let zero = sim.num(0.0);
        Ok(Comparison::vector(vec![zero; res.len()], res).with_note(format!("{} equilibria", found.len())))
    }
}

impl Zeros {
    /// The claim's row: at (0.1σ₂, π/2 − ι/2) and (2σ₂, π/2), and in the full
    /// study (1.2σ₂, 1) and (3σ₂, 2), at 256 bits.
    pub fn row(self) -> Box<dyn Claim> {
        let design = Design::study(|sw, quick| {
            let s2 = sw.d.sigma2;
            let mut v = vec![Point::new(0.1 * s2, FRAC_PI_2 - sw.d.iota / 2.0), Point::new(2.0 * s2, FRAC_PI_2)];
            if !quick {
                v.push(Point::new(1.2 * s2, 1.0));
                v.push(Point::new(3.0 * s2, 2.0));
            }
            v
        });
        Row::new(&ZEROS_INFO, Regime::Everywhere, Param::Psi, design, Rungs::new(Rung::Mpfr256, Rung::Mpfr256), self).boxed()
    }
}

/// `equilibria/count-changes`: along ψ at fixed a, the number of relative
/// equilibria and of stable ones changes only where an eigenvalue of the
/// linearised flow crosses zero (a fold, where two equilibria merge, or a
/// Hopf point). Each change between neighbours of a 96-point ψ grid is
/// bisected to 10⁻¹² in ψ; at its ends some equilibrium must have
/// |Re μ| < [`ZERO_EIGENVALUE_FRACTION`] × relaxation rate, or the change
/// must be a fold: the number of equilibria changes by an even number while
/// their index Σ sign det J stays the same (pairs of opposite det J meet,
/// and a real eigenvalue crosses zero between the two of each pair).
pub struct CountChanges;

static CC_INFO: ClaimInfo = ClaimInfo {
    id: "equilibria/count-changes",
    label: "fig: param regimes",
    section: "6.2",
    statement: "the number of (stable) relative equilibria changes only across curves where an eigenvalue crosses zero",
    kind: ClaimKind::Classification,
    corrects: None,
};

/// (equilibria, stable ones, smallest |Re μ|, index Σ sign det J) at (a, ψ).
fn counts(sw_p: &Mat3<f64>, d: &crate::swimmer::Derived<f64>, a: f64, psi: f64) -> (usize, usize, f64, i64) {
    let Ok(pr) = Params::new(a, psi) else { return (0, 0, f64::INFINITY, 0) };
    let all = all_equilibria(&Model::new(sw_p.clone(), pr), d);
    let stable = all.iter().filter(|e| e.stable).count();
    let min_re = all.iter().flat_map(|e| e.eigenvalues.iter().map(|x| x.0.abs())).fold(f64::INFINITY, f64::min);
    // det J = the product of the eigenvalues (complex pairs give |μ|² > 0)
    let index = all
        .iter()
        .map(|e| {
            let det = e.eigenvalues.iter().fold((1.0f64, 0.0f64), |(re, im), &(x, y)| (re * x - im * y, re * y + im * x)).0;
            det.signum() as i64
        })
        .sum();
    (all.len(), stable, min_re, index)
}

/// Whether a change of the counts between the bracket's ends `l` and `h`
/// (each [`counts`]) happens where an eigenvalue crosses zero: some
/// equilibrium at the bracket has |Re μ| < `tol`, or the change is a fold —
/// the number of equilibria changes by an even number with the index
/// Σ sign det J unchanged, so the pairs that meet have opposite signs of
/// det J and a real eigenvalue crosses zero between the two of each pair.
fn crosses_zero(l: (usize, usize, f64, i64), h: (usize, usize, f64, i64), tol: f64) -> bool {
    let fold = l.0 != h.0 && l.0.abs_diff(h.0) % 2 == 0 && l.3 == h.3;
    l.2.min(h.2) < tol || fold
}

impl Measure for CountChanges {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let d = &sim.d64;
        let p = d.p.clone();
        let n = 96;
        let psis: Vec<f64> = (1..n).map(|k| std::f64::consts::PI * k as f64 / n as f64).collect();
        let c: Vec<(usize, usize, f64, i64)> = psis.iter().map(|&psi| counts(&p, d, pt.a, psi)).collect();
        let tol = ZERO_EIGENVALUE_FRACTION * d.relaxation_rate();
        let mut changes = 0;
        let mut bad: Vec<String> = Vec::new();
        for k in 0..psis.len() - 1 {
            if (c[k].0, c[k].1) == (c[k + 1].0, c[k + 1].1) {
                continue;
            }
            changes += 1;
            let (mut lo, mut hi) = (psis[k], psis[k + 1]);
            let left = (c[k].0, c[k].1);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                let cm = counts(&p, d, pt.a, mid);
                if (cm.0, cm.1) == left { lo = mid } else { hi = mid }
                if hi - lo < 1e-12 {
                    break;
                }
            }
            let (l, h) = (counts(&p, d, pt.a, lo), counts(&p, d, pt.a, hi));
            if !crosses_zero(l, h, tol) {
                bad.push(format!(
                    "ψ ≈ {lo:.9}: smallest |Re μ| = {:.2e}; {} → {} equilibria, index Σ sign det J {} → {}",
                    l.2.min(h.2),
                    l.0,
                    h.0,
                    l.3,
                    h.3
                ));
            }
        }
        if changes == 0 {
            // a count that never changes has no change to check
            return Err(ClaimError::NotApplicable {
                claim: CC_INFO.id.into(),
                reason: format!("the counts do not change along ψ at a = {}: nothing to check", pt.a),
            });
        }
        let pred = "changes at zero eigenvalues".to_string();
        let meas = if bad.is_empty() { pred.clone() } else { format!("change without a zero eigenvalue ({})", bad.join("; ")) };
        let zero = sim.num(0.0);
        let mut raw = Comparison::scalar(zero.clone(), zero).with_note(format!("{changes} changes of the counts along ψ"));
        raw.labels = Some(Labels::new(pred, Observed::Label(meas)));
        Ok(raw)
    }
}

impl CountChanges {
    /// The claim's row: at ψ = 1 and a = f σ₂ for f in 0.5, 1.3, 2, 2.5, 3.2
    /// (quick: 1.5, 2.5), at DOP853 10⁻¹².
    pub fn row(self) -> Box<dyn Claim> {
        let design = Design::study(|sw, quick| {
            let fs: &[f64] = if quick { &[1.5, 2.5] } else { &[0.5, 1.3, 2.0, 2.5, 3.2] };
            fs.iter().map(|f| Point::new(f * sw.d.sigma2, 1.0)).collect()
        });
        Row::new(&CC_INFO, Regime::Everywhere, Param::A, design, Rungs::new(Rung::Dop853Fine, Rung::Dop853Fine), self).boxed()
    }
}

/// `equilibria/low-a-match`: at small a inside (π/2 − ι, π/2 + ι), the one
/// stable equilibrium found by [`all_equilibria`] has
/// λ = ζ + π/2 − arccos(cos ψ cos ι/(sin ψ sin ι)) + O(a) (the low-a
/// prediction), an independent route to `low-a/equilibrium`.
pub struct LowAMatch;

static LM_INFO: ClaimInfo = ClaimInfo {
    id: "equilibria/low-a-match",
    label: "sec-lowa",
    section: "3, 6.2",
    statement: "at small a the stable relative equilibrium found by enumeration is the low-a prediction λ₋",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 1.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

impl Measure for LowAMatch {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let m64 = Model::new(sim.d64.p.clone(), Params::new(pt.a, pt.psi)?);
        let stable: Vec<_> = all_equilibria(&m64, &sim.d64).into_iter().filter(|e| e.stable).collect();
        let model = sim.model(pt.a, pt.psi)?;
        let (lm, _) = crate::paper::low_a::equilibrium_lambdas(&sim.d, &model.params);
        let meas = match stable.as_slice() {
            [e] => {
                let q = newton(&model, &Mat3::<R>::from_f64(e.q, sim.prec()), 60).map(|x| x.q).unwrap_or_else(|| Mat3::from_f64(e.q, sim.prec()));
                let l = crate::paper::low_a::lambda_of(&sim.d, &q);
                let two_pi = R::pi(sim.prec()) * &sim.num(2.0);
                let k = ((l.clone() - &lm) / &two_pi).to_f64().round();
                l - &(two_pi * &sim.num(k))
            }
            other => {
                return Err(ClaimError::Measurement { claim: LM_INFO.id.into(), reason: format!("{} stable equilibria, not one", other.len()) });
            }
        };
        Ok(Comparison::scalar(lm, meas))
    }
}

impl LowAMatch {
    /// The claim's row: as the studies of section 3, both signs of cos ψ at
    /// ψ = π/2 ∓ ι/3, the quick study one halving short of the full one.
    pub fn row(self) -> Box<dyn Claim> {
        let design = Design::study(|sw, quick| {
            let n = if quick { 7 } else { 8 };
            let psi = FRAC_PI_2 - sw.d.iota / 3.0;
            [psi, std::f64::consts::PI - psi]
                .into_iter()
                .flat_map(|psi| (0..n).map(move |k| Point::new(0.2 * sw.d.sigma2 / 2f64.powi(k), psi)))
                .collect()
        });
        Row::new(&LM_INFO, Regime::SmallA(Side::Equilibrium), Param::A, design, Rungs::ALL, self).boxed()
    }
}

#[cfg(test)]
mod tests {
    use super::crosses_zero;

    /// A fold whose smallest eigenvalue the bracket does not bring below
    /// the tolerance (random swimmer of seed 2026, job 61: two pairs of
    /// opposite det J meet at ψ ≈ 2.2434, a = 0.348) is a zero crossing;
    /// a lone equilibrium that vanishes (the index changes), a pair of the
    /// same sign of det J, and a change of stability with every |Re μ| at
    /// the scale of the rates are not (the planted errors the check catches).
    #[test]
    fn a_count_change_crosses_zero_at_a_fold_and_not_otherwise() {
        let tol = 1e-4;
        assert!(crosses_zero((4, 0, 5.73e-4, 0), (0, 0, f64::INFINITY, 0), tol));
        assert!(crosses_zero((2, 1, 3e-9, 0), (2, 0, 3e-9, 0), tol));
        assert!(!crosses_zero((3, 1, 0.05, 1), (2, 1, 0.05, 0), tol));
        assert!(!crosses_zero((4, 1, 0.05, 2), (2, 1, 0.05, 0), tol));
        assert!(!crosses_zero((2, 1, 0.05, 0), (2, 0, 0.05, 0), tol));
    }
}
