//! `high-a/guiding-system`: the guiding system (guide) against the full equation (govhigha).

use super::*;

/// Tolerances of the two guiding-system runs of `high-a/guiding-system`:
/// the distance is taken with the first, and the change between the two is
/// that run's own error (the guiding system is slow: both are cheap). The
/// runs are one decade apart, so that the estimate is that of a run of
/// comparable accuracy (at two decades it was 10²–10⁵ times the change
/// between the 10⁻¹² and 10⁻¹³ runs, and left the points a ≥ 160 of some
/// swimmers unresolved).
pub(super) const GUIDE_TOLS: [f64; 2] = [1e-13, 1e-12];

/// The rungs of `high-a/guiding-system`: DOP853 10⁻¹², then Taylor f64
/// 10⁻¹⁵. The full system runs for O(a²/(σ₁σ₂)) field turns; the change
/// between DOP853 10⁻⁹ and 10⁻¹² (the error estimate of the 10⁻¹² run when
/// the ladder started at 10⁻⁹ and stopped there) is the 10⁻⁹ run's
/// accumulated error: 1.3·10⁻³ against a distance of 5.8·10⁻⁴ at a = 960
/// on random swimmer (seed 7, job 0), and 2.8·10⁻⁵ against 2.1·10⁻³ at a = 16
/// on `triaxial-ellipsoid` (σ₁σ₂ = 0.0023), where the points stayed
/// unresolved. The 10⁻¹² run agrees with Taylor to 2.8·10⁻¹³ at a = 480
/// on the former and 6.4·10⁻⁸ at a = 32 on the latter.
pub(super) const GUIDE_RUNGS: Rungs = Rungs::new(Rung::Dop853Fine, Rung::TaylorF64);

/// Field turns around each of the largest sampled distances that are
/// sampled again, [`GUIDE_REFINED_SAMPLES_PER_TURN`] times per turn, from the
/// states at the sample before: the distance oscillates at the field's
/// frequency, and [`GUIDE_SAMPLES_PER_TURN`] samples per turn see its peak
/// only to within 1 − cos(π/8) ≈ 8 %, by an amount that varies with a (the
/// phase of the oscillation against the samples moves with the slow phase
/// of the motion): up to 0.01 in the fitted exponent. Refined, within
/// 1 − cos(π/64) ≈ 1.2·10⁻³.
pub(super) const GUIDE_REFINED_PEAKS: usize = 4;

/// Samples per field turn of the refined peaks (see [`GUIDE_REFINED_PEAKS`]).
pub(super) const GUIDE_REFINED_SAMPLES_PER_TURN: usize = 64;

/// `high-a/guiding-system` (guide, guideT): solutions of the guiding system
/// stay O(1/a) close to the full system on t = O(a). The full system (sysQ)
/// starts at E(0) = Q(0) = I; the guiding system at the matched
/// c(0) = exp(−ε\[u⁽¹⁾(E(0), 0)×\]) E(0), the inverse of (nearidentity) to
/// first order. Measured: D(a) = max over t ∈ \[0, [`GUIDE_HORIZON`]·a/(σ₁σ₂)\]
/// (the time over which the drift of (tau eq) turns the frame by O(1), so that
/// an error in g⁽²⁾ would show as an O(1) distance) of maxᵢ ‖eᵢ − cᵢ‖,
/// sampled [`GUIDE_SAMPLES_PER_TURN`] times per field turn. The claim is
/// D ∝ (1/a)¹: the fitted exponent of D against 1/a. The prediction shown is
/// the leading term ε maxₜ maxᵢ ‖u⁽¹⁾(c(t), at) × cᵢ‖ over the same samples.
pub struct GuidingSystem {
    /// The factor of g⁽²⁾ in the guiding system integrated: 1 as printed;
    /// another value plants an error in g⁽²⁾ (the measurement integrates the
    /// claimed system, so its power is measured by re-running the study with
    /// a planted factor, [`guiding_system_with_g2_factor`]).
    pub g2_factor: f64,
}

/// The row of `high-a/guiding-system` with g⁽²⁾ multiplied by `g2_factor`
/// in the guiding system the measurement integrates (1: the claim).
pub fn guiding_system_with_g2_factor(g2_factor: f64) -> Box<dyn Claim> {
    Row::new(
        &GUIDE_INFO,
        Regime::LargeA,
        Param::InvA,
        Design::study(|sw, quick| study_grid(sw, quick, GUIDE_PSI)),
        GUIDE_RUNGS,
        GuidingSystem { g2_factor },
    )
    // the measurement integrates the claimed guiding system
    .formula_dependent()
    .boxed()
}

pub(super) static GUIDE_INFO: ClaimInfo = ClaimInfo {
    id: "high-a/guiding-system",
    label: "guide, guideT",
    section: "4.1",
    statement: "solutions of the guiding system stay O(1/a) close to the full system for t = O(a): max distance ∝ 1/a on t ≤ a/(σ₁σ₂)",
    kind: ClaimKind::Exponent { param: AsymptoticParam::InvA, exponent: 1.0, leading_term: Some(1.0) },
    corrects: None,
};

/// The guiding system's second-order drift, which the measurement integrates.
pub(super) const GUIDE_USES: [FormulaUse; 1] = [FormulaUse { name: "g⁽²⁾", role: UseRole::Formula }];

impl Measure for GuidingSystem {
    fn formula_uses(&self) -> &'static [FormulaUse] {
        &GUIDE_USES
    }
    fn planted(&self, name: &str, factor: f64) -> Option<Self> {
        (name == GUIDE_USES[0].name).then_some(GuidingSystem { g2_factor: self.g2_factor * factor })
    }
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let d = &sim.d;
        let (s1, s2) = (d.sigma1.to_f64(), d.sigma2.to_f64());
        let t_end = GUIDE_HORIZON * pt.a / (s1 * s2);
        let dt = TAU / pt.a / GUIDE_SAMPLES_PER_TURN as f64;
        let n = (t_end / dt).ceil() as usize + 1;
        let times: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
        let p64 = Mat3(d.p.to_f64());
        let par64 = Params::new(pt.a, pt.psi)?;
        let e0 = frame_of(&Mat3::<f64>::identity(53));
        let u0 = u1_printed(&p64, &par64, &e0, &0.0);
        let back = Mat3::exp_so3(&u0.scale(&(-1.0 / pt.a)));
        let c0: Frame<f64> = [back.mul_vec(&e0[0]), back.mul_vec(&e0[1]), back.mul_vec(&e0[2])];
        let guide = Guide { p: p64.clone(), params: par64.clone(), second_order: true, g2_factor: self.g2_factor };
        let cs = guide_samples(&guide, &c0, &times, GUIDE_TOLS[0])?;
        let cs_coarse = guide_samples(&guide, &c0, &times, GUIDE_TOLS[1])?;
        let rt: Vec<R> = times.iter().map(|&t| sim.num(t)).collect();
        let qs = sim.sample(&model, &Mat3::identity(sim.prec()), &sim.num(0.0), &rt)?;
        // the distance at one sample: maxᵢ ‖eᵢ − cᵢ‖ (and with the coarser
        // guide run), and the leading term ε maxᵢ ‖u⁽¹⁾ × cᵢ‖
        let at = |t: &R, q: &Mat3<R>, c: &Frame<f64>, cc: &Frame<f64>| -> (R, f64, f64) {
            let e = lab_frame(q, &model.params.a, t);
            let u = u1_printed(&p64, &par64, c, &(pt.a * t.to_f64()));
            let mut worst = sim.num(0.0);
            let (mut coarse, mut lead) = (0.0f64, 0.0f64);
            for i in 0..3 {
                let di = e.col(i).sub(&Vec3::<R>::from_f64(c[i].0, sim.prec())).norm();
                if di > worst {
                    worst = di;
                }
                coarse = coarse.max(Vec3(e.col(i).to_f64()).sub(&cc[i]).norm());
                lead = lead.max(u.cross(&c[i]).norm() / pt.a);
            }
            (worst, coarse, lead)
        };
        let sampled: Vec<(R, f64, f64)> = (0..n).map(|k| at(&rt[k], &qs[k], &cs[k], &cs_coarse[k])).collect();
        let (mut dist_r, mut dist_coarse, mut t_worst) = (sim.num(0.0), 0.0f64, 0.0f64);
        let mut lead = 0.0f64;
        for (k, (dk, ck, lk)) in sampled.iter().enumerate() {
            lead = lead.max(*lk);
            if *dk > dist_r {
                dist_r = dk.clone();
                dist_coarse = *ck;
                t_worst = times[k];
            }
        }
        // the largest sampled distances, one per field turn, sampled again
        // around them from the states at the sample before
        // each the largest (the first of equals) of the samples more than a
        // turn from the peaks before it: the peaks taken in decreasing order
        // of distance, each more than a turn from those taken
        let dist64: Vec<f64> = sampled.iter().map(|x| x.0.to_f64()).collect();
        let mut peaks: Vec<usize> = Vec::new();
        while peaks.len() < GUIDE_REFINED_PEAKS {
            let mut best: Option<usize> = None;
            for (k, v) in dist64.iter().enumerate() {
                if peaks.iter().any(|&j| j.abs_diff(k) <= GUIDE_SAMPLES_PER_TURN) {
                    continue;
                }
                if best.is_none_or(|b| v.total_cmp(&dist64[b]) == std::cmp::Ordering::Greater) {
                    best = Some(k);
                }
            }
            match best {
                Some(k) => peaks.push(k),
                None => break,
            }
        }
        let m = 2 * GUIDE_REFINED_SAMPLES_PER_TURN / GUIDE_SAMPLES_PER_TURN;
        for &k in &peaks {
            let (k0, k1) = (k.saturating_sub(1), (k + 1).min(n - 1));
            if k1 == k0 {
                continue;
            }
            let fine: Vec<f64> = (1..m).map(|j| times[k0] + (times[k1] - times[k0]) * j as f64 / m as f64).collect();
            let local: Vec<f64> = fine.iter().map(|t| t - times[k0]).collect();
            let cf = guide_samples(&guide, &cs[k0], &local, GUIDE_TOLS[0])?;
            let cf_coarse = guide_samples(&guide, &cs_coarse[k0], &local, GUIDE_TOLS[1])?;
            let rf: Vec<R> = fine.iter().map(|&t| sim.num(t)).collect();
            let qf = sim.sample(&model, &qs[k0], &rt[k0], &rf)?;
            for j in 0..fine.len() {
                let (dj, cj, lj) = at(&rf[j], &qf[j], &cf[j], &cf_coarse[j]);
                lead = lead.max(lj);
                if dj > dist_r {
                    dist_r = dj;
                    dist_coarse = cj;
                    t_worst = fine[j];
                }
            }
        }
        let dist = dist_r.to_f64();
        Ok(Comparison::scalar(sim.num(lead), dist_r).with_own_error((dist - dist_coarse).abs()).with_note(format!(
            "t ≤ {t_end:.1} ({n} samples, {} peaks refined at {GUIDE_REFINED_SAMPLES_PER_TURN} per turn), largest distance at t = {t_worst:.2}; a·D = {:.4}",
            peaks.len(),
            dist * pt.a
        )))
    }
}

/// ψ of the guiding-system study: sin²ψ = 0.71 makes the drift (∝ sin²ψ)
/// turn the frame by ~0.8 rad over the horizon on the paper's helix.
pub(super) const GUIDE_PSI: f64 = 1.0;
