//! Validated enclosures of the circle of section 5.2: the centre and the
//! radius of the curve that Qᵀm ⊥ e₃ traces over the proved periodic orbit
//! at small ε = sin ψ.
//!
//! **What is enclosed.** On the orbit, Qᵀm = (c₁·β₀, c₂·β₀, c₃·β₀) with
//! c₂ = c₃ × c₁. To first order (smallpsi-m mag) its first two components
//! are ε R₃ᵀ(φ) L (cos φ, sin φ) for a 2×2 matrix L, φ = at + τ⁽⁰⁾: a
//! constant (the centre m₀) plus a vector turning uniformly at 2φ (the
//! circle). So over the orbit's period τ
//!
//! * the time average c = (1/τ)∫₀^τ (x, y) dt is the centre, and
//! * the rms distance r = ((1/τ)∫₀^τ |(x, y) − c|² dt)^{1/2} is the radius,
//!
//! each up to O(ε²), the order of the claims. With |Qᵀm| = |β₀| = 1,
//! |(x, y)|² = 1 − z², z = c₃·β₀, so r² = 1 − (1/τ)∫z² − |c|².
//!
//! **How.** The orbit is proved ([`certify_period_str`], f64 balls): u* lies
//! in a box K of section coordinates and its period τ in an enclosure. The
//! set ι(K) is integrated by the validated Taylor method over [0, t_end],
//! t_end ≤ τ (the last step ends at the lower end of τ's enclosure). On
//! each step of length h the state is x(s) = T(s) + δ(s), T the point
//! part's Taylor polynomial and |δᵢ(s)| ≤ Eᵢ = hᵖ⁺¹|x⁽ᵖ⁺¹⁾(B)ᵢ| +
//! (|Dφ_{\[0,h\]}| |C r|)ᵢ (the Lagrange remainder and the spread of the set).
//! The integrals of x_T = c₁·β₀, y_T = (c₃ × c₁)·β₀ and z_T² (polynomials, by
//! Cauchy products) are exact in ball arithmetic; the rest is bounded by
//! h‖β₀‖₁ max Eᵢ for x and z, h·2(e₁ + e₃(1 + 2e₁)) for y (|c₃| = 1,
//! |c₁ᵀ| ≤ 1 + √3 e₁), and h e_z(2 + e_z) for z². The tail [t_end, τ], of
//! length at most the width of τ's enclosure, adds at most its length (every
//! integrand is bounded by 1).
//!
//! The model is the validated one (P, β₀ from the file's decimals). The
//! printed and corrected predictions are evaluated by the caller.

use rug::Float;

use super::ProofError;
use super::certificate::{ProveOptions, certify_period_str, field_at};
use super::interval::{B64, BMp, add_up, mul_up, up};
use super::model::sqrt_ball;
use super::poincare::initial_set;
use super::taylor::{StepOptions, advance, matvec, pmatvec, point_coefficients, step_data_with, suggest_step};
use crate::swimmer::Swimmer;

/// The enclosed centre and radius of the orbit's circle at one point.
#[derive(Clone, Debug)]
pub struct CircleEnclosure {
    /// Mason number (decimal as given).
    pub a: String,
    /// Cone angle (decimal as given).
    pub psi: String,
    /// The minimal period of the proved orbit.
    pub period: BMp,
    /// The time average of (x, y) = the first two components of Qᵀm.
    pub centre: [BMp; 2],
    /// The rms distance of (x, y) from the centre.
    pub radius: BMp,
    /// Validated steps of the integration over the period (the proof's own
    /// steps not counted).
    pub steps: usize,
}

/// ∫₀ʰ Σₖ cₖ sᵏ ds in balls.
fn integrate(c: &[B64], h: &B64) -> B64 {
    let mut acc = B64::exact(0.0, 53);
    for k in (0..c.len()).rev() {
        acc = acc.mul(h).add(&c[k].div(&B64::exact((k + 1) as f64, 53)));
    }
    acc.mul(h)
}

/// The Cauchy product of two series.
fn product(a: &[B64], b: &[B64]) -> Vec<B64> {
    let mut out = vec![B64::exact(0.0, 53); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] = out[i + j].add(&x.mul(y));
        }
    }
    out
}

/// The centre and radius of the circle of the orbit proved at (a, ψ)
/// (module docs).
pub fn enclose_circle(sw: &Swimmer, a: &str, psi: &str) -> Result<CircleEnclosure, ProofError> {
    let cert = certify_period_str(sw, a, psi, &ProveOptions { largest_box: false, ..ProveOptions::at(53) })?;
    let field = field_at::<f64>(&cert.model, a, psi, 53)?;
    let beta0: [B64; 3] = std::array::from_fn(|i| cert.model.moment[i].to_b64());
    let nb = beta0.iter().fold(0.0, |s, b| add_up(s, b.mag()));
    let tau = cert.period.to_b64();
    let t_lo = tau.lo();
    if !(t_lo > 0.0) {
        return Err(ProofError::StepFailed("the period's enclosure is not positive".into()));
    }
    let opts = StepOptions::for_precision(53);
    let mut set = initial_set(&cert.chart, &cert.fixed_point, false);
    let (mut ix, mut iy, mut iz2) = (B64::exact(0.0, 53), B64::exact(0.0, 53), B64::exact(0.0, 53));
    // elapsed time: a double while the steps are multiples of the quantum,
    // the last one added exactly in MPFR
    let mut t = 0.0f64;
    let mut t_end = Float::with_val(128, 0.0);
    let mut steps = 0usize;
    loop {
        let remaining = (t_lo - t).next_down();
        if !(remaining > 0.0) {
            break;
        }
        if steps > 100_000 {
            return Err(ProofError::NoReturn("the integration over the period took more than 10⁵ steps".into()));
        }
        let cx = point_coefficients(&field, &set.x, opts.order);
        let h0 = suggest_step(&cx, &opts).min(remaining);
        let d = if h0 >= remaining { step_data_with(&field, &set, cx, remaining, &opts, true)? } else { step_data_with(&field, &set, cx, h0, &opts, false)? };
        let hb = B64::exact(d.h, 53);
        // the bounds Eᵢ of the state's distance from the point polynomial
        let hp1 = (0..d.cx.len()).fold(B64::exact(1.0, 53), |p, _| p.mul(&hb));
        let jac = d.jac_at(&B64::new(0.5 * d.h, 0.5 * d.h));
        let spread = matvec(&jac, &pmatvec(&set.c, &set.r));
        let e: [f64; 6] = std::array::from_fn(|i| add_up(hp1.mul(&d.remc[i]).mag(), spread[i].mag()));
        let e1 = e[0].max(e[1]).max(e[2]);
        let e3 = e[3].max(e[4]).max(e[5]);
        // the series of x = c₁·β₀, z = c₃·β₀ and y = (c₃ × c₁)·β₀
        let dot = |k: usize, off: usize| (0..3).fold(B64::exact(0.0, 53), |s, i| s.add(&d.cx[k][off + i].mul(&beta0[i])));
        let xs: Vec<B64> = (0..d.cx.len()).map(|k| dot(k, 0)).collect();
        let zs: Vec<B64> = (0..d.cx.len()).map(|k| dot(k, 3)).collect();
        let comp = |off: usize, i: usize| -> Vec<B64> { d.cx.iter().map(|c| c[off + i].clone()).collect() };
        let (c1, c3): (Vec<Vec<B64>>, Vec<Vec<B64>>) = ((0..3).map(|i| comp(0, i)).collect(), (0..3).map(|i| comp(3, i)).collect());
        let cross = |i: usize, j: usize| -> Vec<B64> {
            let (p, q) = (product(&c3[i], &c1[j]), product(&c3[j], &c1[i]));
            p.iter().zip(&q).map(|(u, v)| u.sub(v)).collect()
        };
        let c2 = [cross(1, 2), cross(2, 0), cross(0, 1)];
        let ys: Vec<B64> = (0..c2[0].len()).map(|k| (0..3).fold(B64::exact(0.0, 53), |s, i| s.add(&c2[i][k].mul(&beta0[i])))).collect();
        let z2 = product(&zs, &zs);
        let ex = mul_up(nb, e1);
        let ez = mul_up(nb, e3);
        let ey = mul_up(2.0, add_up(e1, mul_up(e3, add_up(1.0, mul_up(2.0, e1)))));
        let ez2 = mul_up(ez, add_up(2.0, ez));
        let with = |i: B64, err: f64| i.add(&B64::new(0.0, mul_up(d.h, err)));
        ix = ix.add(&with(integrate(&xs, &hb), ex));
        iy = iy.add(&with(integrate(&ys, &hb), ey));
        iz2 = iz2.add(&with(integrate(&z2, &hb), ez2));
        set = advance(&set, &d)?;
        steps += 1;
        // the unquantised last step was taken whole
        if d.h.to_bits() == remaining.to_bits() {
            t_end = Float::with_val(128, t) + d.h;
            break;
        }
        t += d.h;
        t_end = Float::with_val(128, t);
    }
    // the tail [t_end, τ]: 0 ≤ τ − t_end ≤ τ_hi − t_end, integrands within [−1, 1]
    let tail_hi = (Float::with_val(128, tau.hi()) - &t_end).to_f64_round(rug::float::Round::Up);
    if !(0.0..1e-3).contains(&tail_hi) {
        return Err(ProofError::StepFailed(format!("the integration ended {tail_hi:e} before the period")));
    }
    let tail = B64::new(0.0, up(tail_hi));
    let (ix, iy, iz2) = (ix.add(&tail), iy.add(&tail), iz2.add(&tail));
    let p = 128;
    let tb = BMp::from_b64(&tau, p);
    let mean = |i: &B64| BMp::from_b64(i, p).div(&tb);
    let centre = [mean(&ix), mean(&iy)];
    let r2 = BMp::exact(1.0, p).sub(&mean(&iz2)).sub(&centre[0].sqr()).sub(&centre[1].sqr());
    // r² ≥ 0 for the true orbit: where the enclosure reaches 0 (a radius
    // below its resolution) the radius is enclosed in [0, √hi]
    let radius = if r2.is_positive() {
        sqrt_ball(&r2, "the orbit's mean square distance from its centre")?
    } else {
        let hi = r2.hi();
        if hi.is_sign_negative() {
            return Err(ProofError::StepFailed("the orbit's mean square distance from its centre is enclosed below 0".into()));
        }
        let (top, _) = Float::with_val_round(p, hi.sqrt_ref(), rug::float::Round::Up);
        BMp::from_bounds(&Float::with_val(p, 0.0), &top)
    };
    Ok(CircleEnclosure { a: a.trim().to_string(), psi: psi.trim().to_string(), period: cert.period, centre, radius, steps })
}
