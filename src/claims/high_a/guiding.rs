//! `high-a/guiding-system`: the guiding system (guide) against the full equation (govhigha).

use super::*;

/// Tolerances of the two guiding-system runs of `high-a/guiding-system`:
/// the distance is taken with the first, and the change between the two is
/// that run's own error (the guiding system is slow: both are cheap).
pub(super) const GUIDE_TOLS: [f64; 2] = [1e-13, 1e-11];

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
pub struct GuidingSystem;

pub(super) static GUIDE_INFO: ClaimInfo = ClaimInfo {
    id: "high-a/guiding-system",
    label: "guide, guideT",
    section: "4.1",
    statement: "solutions of the guiding system stay O(1/a) close to the full system for t = O(a): max distance ∝ 1/a on t ≤ a/(σ₁σ₂)",
    kind: ClaimKind::Exponent { param: AsymptoticParam::InvA, exponent: 1.0 },
    corrects: None,
};

impl Measure for GuidingSystem {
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
        let guide = Guide { p: p64.clone(), params: par64.clone(), second_order: true };
        let cs = guide_samples(&guide, &c0, &times, GUIDE_TOLS[0])?;
        let cs_coarse = guide_samples(&guide, &c0, &times, GUIDE_TOLS[1])?;
        let rt: Vec<R> = times.iter().map(|&t| sim.num(t)).collect();
        let qs = sim.sample(&model, &Mat3::identity(sim.prec()), &sim.num(0.0), &rt)?;
        let (mut dist, mut dist_coarse, mut lead) = (0.0f64, 0.0f64, 0.0f64);
        let mut dist_r = sim.num(0.0);
        let mut t_worst = 0.0;
        for (((t, q), c), cc) in rt.iter().zip(&qs).zip(&cs).zip(&cs_coarse) {
            let e = lab_frame(q, &model.params.a, t);
            let tf = t.to_f64();
            let u = u1_printed(&p64, &par64, c, &(pt.a * tf));
            for i in 0..3 {
                let ci = Vec3::<R>::from_f64(c[i].0, sim.prec());
                let di = e.col(i).sub(&ci).norm();
                let df = di.to_f64();
                if df > dist {
                    dist = df;
                    dist_r = di;
                    t_worst = tf;
                }
                let ec = Vec3(e.col(i).to_f64());
                dist_coarse = dist_coarse.max(ec.sub(&cc[i]).norm());
                lead = lead.max(u.cross(&c[i]).norm() / pt.a);
            }
        }
        Ok(Comparison::scalar(sim.num(lead), dist_r).with_own_error((dist - dist_coarse).abs()).with_note(format!(
            "t ≤ {t_end:.1} ({n} samples), largest distance at t = {t_worst:.2}; a·D = {:.4}",
            dist * pt.a
        )))
    }
}

/// ψ of the guiding-system study: sin²ψ = 0.71 makes the drift (∝ sin²ψ)
/// turn the frame by ~0.8 rad over the horizon on the paper's helix.
pub(super) const GUIDE_PSI: f64 = 1.0;
