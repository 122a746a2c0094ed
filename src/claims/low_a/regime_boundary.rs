//! Where the motion at small a is periodic and where it has relative equilibria: the boundary ψ = π/2 ± ι (both statements of section 3) and the equilibria λ±.

use super::*;
use crate::claims::{Labels, Observed};
use crate::fixed_points::all_equilibria;
use crate::tolerances::{EQUILIBRIUM_SET_T_SETTLE, FOLD_A_PER_SIGMA, FOLD_NEAR};
use crate::memo::Key;

/// `low-a/regime-boundary` (sec-lowa): relative equilibrium for
/// ψ ∈ (π/2 − ι, π/2 + ι), periodic motion outside. With
/// `closing_sentence`, the claim `low-a/equilibrium-interval-iota` of the
/// section's last sentence: "stable equilibria for ψ ∈ \[ι, π − ι\] and
/// periodic orbit when ψ ∉ \[ι, π − ι\]". Classified at a = 0.05 σ₂ on ψ
/// points 0.15 from the boundaries, including ψ = π/4 and 3π/4, where the
/// two statements always disagree (ι ≠ π/4); 10⁻³ either side of π/2 ± ι
/// at a = 3·10⁻⁴ σ₂ ([`BOUNDARY_NEAR`], [`BOUNDARY_NEAR_A_PER_SIGMA`]),
/// by their long-time motion; and 10⁻⁵ either side of each boundary of both
/// statements at a = 10⁻⁶ σ₂ ([`FOLD_NEAR`], [`FOLD_A_PER_SIGMA`]), where the
/// boundary's O(a) shift is a thirtieth of that and the class is read from
/// the equilibrium set ([`equilibrium_set_class`]): a boundary misplaced by
/// 10⁻⁵ is refuted, and each such point's note gives the change of class
/// nearest to it, bisected.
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
        let root = (k * k - c * c).abs().sqrt();
        let slow = pt.a * root.max(1e-3);
        let relax = 40.0 / (pt.a * root);
        let pred = self.predicted(iota, pt.psi);
        let zero = sim.num(0.0);
        let mut raw = Comparison::scalar(zero.clone(), zero);
        // both classifications of section 3 (this claim's two statements)
        // classify the same points the same way: once per process
        let key = class_key(&sim.d64.p, sim.acc, sim.limits.max_steps, pt);
        if let Some((label, note, method)) = CLASSIFIED.get(&key) {
            raw.labels = Some(Labels::new(pred, Observed::from_label(label)));
            raw.note = Some(note);
            raw.method = method.map(str::to_string);
            return Ok(raw);
        }
        let remember = |label: &'static str, note: &str, method: Option<&'static str>| {
            #[cfg(test)]
            tests::FRESH.with(|n| n.set(n.get() + 1));
            CLASSIFIED.put(key.clone(), (label, note.to_string(), method));
        };
        if relax > EQUILIBRIUM_SET_T_SETTLE || pt.a <= FOLD_A_PER_SIGMA * sim.d64.sigma2 * (1.0 + 1e-12) {
            // beyond any integration: the class of the equilibrium set, and
            // where that class changes nearest to ψ (bisected)
            let (label, what) = equilibrium_set_class(&sim.d64, pt.a, pt.psi)?;
            let change = match nearest_class_change(&sim.d64, pt.a, pt.psi, label)? {
                Some(x) => format!("; the class changes at ψ = {x:.12} (bisected), {:+.3e} from this point", x - pt.psi),
                None => format!("; no change of class within {FOLD_SEARCH_SPAN} of this point"),
            };
            let note = format!("relaxation time {relax:.1e}: classified by the equilibrium set, {what}{change}");
            remember(label, &note, Some(EQUILIBRIUM_SET_METHOD));
            raw.labels = Some(Labels::new(pred, Observed::from_label(label)));
            raw.note = Some(note);
            raw.method = Some(EQUILIBRIUM_SET_METHOD.to_string());
            return Ok(raw);
        }
        let t_settle = transient::inner_layer(d, 53) + 40.0 / slow;
        let t_search = 3.0 * 2.0 * PI / (pt.a * (c * c - k * k).abs().sqrt().max(1e-3));
        let b = classify(sim, &model, &Mat3::identity(sim.prec()), t_settle, t_search)?;
        let note = match &b {
            crate::classify::Behaviour::Periodic { period, .. } => format!("period {period:.6e}"),
            crate::classify::Behaviour::Equilibrium { speed, .. } => format!("|dQ/dt| = {speed:.1e}"),
            crate::classify::Behaviour::Unresolved { reason } => reason.clone(),
        };
        remember(b.label(), &note, None);
        raw.labels = Some(Labels::new(pred, Observed::from_label(b.label())));
        raw.note = Some(note);
        Ok(raw)
    }
}

/// The inputs of one classification of [`RegimeBoundary`], bit for bit:
/// P (f64), a, ψ, the rung and the step limit.
fn class_key(p: &Mat3<f64>, acc: crate::sim::Accuracy, max_steps: usize, pt: &Point) -> Key {
    Key::of(p.0.iter().flatten().copied()).and([pt.a, pt.psi]).and_int(acc.key_bits()).and_int([max_steps as u64])
}

/// The newest 256 classifications of [`RegimeBoundary`] made in this
/// process, with their notes. A classification depends only on
/// its inputs ([`class_key`]): the two claims (`low-a/regime-boundary` and
/// `low-a/equilibrium-interval-iota`), whose studies share their points,
/// classify each point once.
static CLASSIFIED: crate::memo::Kept<Key, Classified> = crate::memo::Kept::new(256);

/// A classification kept in [`CLASSIFIED`]: the class, the note, and the
/// method when it is not the rung's integrator.
type Classified = (&'static str, String, Option<&'static str>);

/// The method of a point classified by its set of relative equilibria
/// ([`equilibrium_set_class`]): it replaces the rung's integrator in the
/// point's `accuracy`, since no integration runs there.
pub const EQUILIBRIUM_SET_METHOD: &str = "equilibrium set (no integration)";

/// How far from ψ [`nearest_class_change`] looks for a change of class.
const FOLD_SEARCH_SPAN: f64 = 0.3;

/// The class of the long-time motion at small a read from the relative
/// equilibria at (a, ψ) ([`all_equilibria`]: every root of the reduced
/// one-dimensional function, the two close roots before a fold included):
/// `equilibrium` when a stable one exists, `periodic` when there is none at
/// all (on the slow circle of (dTlambda) a flow without fixed point is
/// periodic), `unresolved` when only unstable ones exist. With what was
/// found, for the note.
pub fn equilibrium_set_class(d: &Derived<f64>, a: f64, psi: f64) -> Result<(&'static str, String), ClaimError> {
    let m = Model::new(d.p.clone(), crate::dynamics::Params::new(a, psi)?);
    let all = all_equilibria(&m, d);
    let stable = all.iter().filter(|e| e.stable).count();
    let label = if stable > 0 {
        "equilibrium"
    } else if all.is_empty() {
        "periodic"
    } else {
        "unresolved"
    };
    Ok((label, format!("{} relative equilibria, {stable} stable", all.len())))
}

/// The ψ nearest to `psi` (within [`FOLD_SEARCH_SPAN`]) where the class of
/// the equilibrium set at this a differs from `label`: steps of
/// [`FOLD_NEAR`]/4 doubling outwards on both sides, then bisection of the
/// first bracket to 10⁻¹³.
fn nearest_class_change(d: &Derived<f64>, a: f64, psi: f64, label: &str) -> Result<Option<f64>, ClaimError> {
    let class = |x: f64| equilibrium_set_class(d, a, x).map(|c| c.0);
    let mut h = FOLD_NEAR / 4.0;
    let (mut lo, mut hi) = (psi, psi);
    while h <= FOLD_SEARCH_SPAN {
        for (side, inner) in [(-1.0, &mut lo), (1.0, &mut hi)] {
            let x = psi + side * h;
            if x <= 0.0 || x >= PI {
                continue;
            }
            if class(x)? != label {
                // the change lies between the last point of this class and x
                let (mut same, mut other) = (*inner, x);
                while (other - same).abs() > 1e-13 {
                    let mid = 0.5 * (same + other);
                    if class(mid)? == label {
                        same = mid;
                    } else {
                        other = mid;
                    }
                }
                return Ok(Some(0.5 * (same + other)));
            }
            *inner = x;
        }
        h *= 2.0;
    }
    Ok(None)
}

/// Small a, away from the boundaries π/2 ∓ ι, ι and π − ι by at least
/// [`FOLD_NEAR`] and [`BOUNDARY_SHIFT_FACTOR`]·a/σ₂ (the boundary's
/// O(a) shift at finite a).
fn away_from_boundaries(sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
    small_a(sw, pt)?;
    let iota = sw.d.iota;
    let margin = FOLD_NEAR.max(BOUNDARY_SHIFT_FACTOR * pt.a / sw.d.sigma2);
    let near = |b: f64| (pt.psi - b).abs() < margin;
    if near(FRAC_PI_2 - iota) || near(FRAC_PI_2 + iota) || near(iota) || near(PI - iota) {
        return Err(OutOfRegime::NearBoundary { psi: pt.psi, margin });
    }
    Ok(())
}

/// ψ = π/4, 3π/4 and 0.15 either side of π/2 ∓ ι and π/2 (quick: π/4, 3π/4,
/// π/2 − ι − 0.15 and π/2) at a = 0.05 σ₂; quick and full,
/// [`BOUNDARY_NEAR`] either side of π/2 ∓ ι at a = [`BOUNDARY_NEAR_A_PER_SIGMA`]·σ₂
/// (at most 0.9 [`crate::tolerances::STIFF_A_MAX`]), classified by their
/// long-time motion; and [`FOLD_NEAR`] either side of each of the four
/// boundaries π/2 ∓ ι, ι, π − ι (both statements') at
/// a = [`FOLD_A_PER_SIGMA`]·σ₂, classified by their equilibrium sets,
/// with the change of class nearest to each located by bisection. Those in
/// the regime.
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
    let a_fold = FOLD_A_PER_SIGMA * sw.d.sigma2;
    let df = 1.001 * FOLD_NEAR;
    let mut folds: Vec<f64> = [FRAC_PI_2 - iota, FRAC_PI_2 + iota, iota, PI - iota].into_iter().flat_map(|b| [b - df, b + df]).collect();
    folds.sort_by(f64::total_cmp);
    folds.dedup_by(|x, y| (*x - *y).abs() < 1e-12);
    psis.into_iter()
        .map(|p| Point::new(a, p))
        .chain(near.into_iter().map(|p| Point::new(a_near, p)))
        .chain(folds.into_iter().map(|p| Point::new(a_fold, p)))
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

#[cfg(test)]
mod tests {
    use super::*;

    thread_local! {
        /// Classifications made afresh (not taken from [`CLASSIFIED`]) on this thread.
        pub(super) static FRESH: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
    }

    fn classified<R: SimReal>(rb: &RegimeBoundary, sim: &Sim<R>, pt: &Point) -> (String, Observed, Option<String>, Option<String>) {
        let raw = rb.measure(sim, pt).unwrap();
        let l = raw.labels.unwrap();
        (l.predicted, l.observed, raw.note, raw.method)
    }

    /// The two statements of section 3 classify a point once: the second
    /// takes the first's class and note and predicts by its own interval;
    /// another swimmer at the same (a, ψ), or another rung, is classified
    /// afresh (a key without P, or without the rung, would hand it the
    /// first swimmer's class: this test fails on such a key).
    #[test]
    fn the_two_statements_classify_a_point_once_and_other_inputs_afresh() {
        let helix = Swimmer::paper_helix();
        let other = crate::swimmer::file::shipped("slender-spheroid-tilted-moment").unwrap();
        let acc = Rung::Dop853Coarse.accuracy();
        // an (a, ψ) of no study, classified by its equilibrium set
        let psi = FRAC_PI_2 - 0.9 * helix.d.iota.min(FRAC_PI_2 - helix.d.iota);
        let pt = Point::new(0.37 * FOLD_A_PER_SIGMA * helix.d.sigma2, psi);
        let printed = RegimeBoundary { closing_sentence: false, iota_shift: 0.0 };
        let closing = RegimeBoundary { closing_sentence: true, iota_shift: 0.0 };
        let sim = Sim::f64(&helix, acc);
        FRESH.with(|n| n.set(0));
        let first = classified(&printed, &sim, &pt);
        assert_eq!(FRESH.with(|n| n.get()), 1);
        let second = classified(&closing, &sim, &pt);
        assert_eq!(FRESH.with(|n| n.get()), 1, "the closing sentence classified the point again");
        assert_eq!((&first.1, &first.2, &first.3), (&second.1, &second.2, &second.3));
        assert_eq!(first.0, printed.predicted(helix.d.iota, psi));
        assert_eq!(second.0, closing.predicted(helix.d.iota, psi));
        let fresh = equilibrium_set_class(&helix.d, pt.a, pt.psi).unwrap().0;
        assert_eq!(first.3.as_deref(), Some(EQUILIBRIUM_SET_METHOD));
        assert_eq!(second.3.as_deref(), Some(EQUILIBRIUM_SET_METHOD), "the cached class lost its method");
        assert_eq!(first.1, Observed::from_label(fresh));
        // another swimmer, another rung: afresh
        classified(&printed, &Sim::f64(&other, acc), &pt);
        assert_eq!(FRESH.with(|n| n.get()), 2, "another swimmer's P took the helix's class");
        classified(&printed, &Sim::f64(&helix, Rung::Dop853Fine.accuracy()), &pt);
        assert_eq!(FRESH.with(|n| n.get()), 3, "another rung took the first rung's class");
    }
}
