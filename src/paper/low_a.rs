//! Section 3: small Mason number a.
//!
//! The rotation axis moves on the cone (deflambdalowa)
//! $e_3 = \cos\psi\\, \beta_0 + \sin\psi\\, (\cos\lambda\\, \beta_1 + \sin\lambda\\, \beta_2)$ with
//! (dTlambda) $d\lambda/dT = \cos\psi - \sin\psi\\, \tan\iota\\, \sin(\lambda - \zeta)$, $T = a t$;
//! outside $[\pi/2 - \iota, \pi/2 + \iota]$ the motion is periodic with the period (periodlowa).

use crate::dynamics::Params;
use crate::linalg::{Mat3, Vec3};
use crate::real::Real;
use crate::swimmer::Derived;

/// c = cos ψ and k = sin ψ tan ι of (dTlambda).
pub fn c_k<R: Real>(d: &Derived<R>, p: &Params<R>) -> (R, R) {
    let tan_iota = d.sin_iota.clone() / &d.cos_iota;
    (p.cos_psi.clone(), p.sin_psi.clone() * &tan_iota)
}

/// The right side of (dTlambda), dλ/dT = c − k sin(λ − ζ), with (c, k) of
/// [`c_k`]; [`lambda_solution`] is its exact solution.
pub fn lambda_rate<R: Real>(c: &R, k: &R, zeta: &R, lambda: &R) -> R {
    c.clone() - &(k.clone() * &(lambda.clone() - zeta).sin())
}

/// The period of (periodlowa) as printed: 2π cos ι / (a √(cos(ι+ψ) cos(ι−ψ))).
pub fn period_formula<R: Real>(d: &Derived<R>, p: &Params<R>) -> R {
    let two_pi = R::pi(p.prec()) * &p.a.like(2.0);
    let prod = (d.iota.clone() + &p.psi).cos() * &(d.iota.clone() - &p.psi).cos();
    two_pi * &d.cos_iota / &(p.a.clone() * &prod.sqrt())
}

/// λ of (deflambdalowa) from e₃ = Q e₃: atan2(e₃·β₂, e₃·β₁).
pub fn lambda_of<R: Real>(d: &Derived<R>, q: &Mat3<R>) -> R {
    let e3 = q.col(2);
    e3.dot(&d.beta[2]).atan2(&e3.dot(&d.beta[1]))
}

/// `x − 2π·round((x − y)/2π)`: the branch of the angle x nearest y.
pub fn nearest_branch<R: Real>(x: &R, y: &R) -> R {
    let two_pi = R::pi(x.prec()) * &x.like(2.0);
    let k = ((x.clone() - y) / &two_pi).to_f64().round();
    x.clone() - &(two_pi * &x.like(k))
}

/// The exact solution of (dTlambda) with λ(T₀) = λ₀, at T₀ + ΔT, when
/// |c| > k (no equilibrium): with μ = λ − ζ and s = √(c² − k²),
/// μ(T) = 2 atan((s tan φ + k)/c), φ = φ₀ + s ΔT/2, continued across the
/// poles of tan φ (each adds 2π sign c).
pub fn lambda_solution<R: Real>(c: &R, k: &R, zeta: &R, lambda0: &R, dt: &R) -> R {
    let pi = R::pi(c.prec());
    let two = c.like(2.0);
    let one = c.like(1.0);
    let s = (c.sqr() - &k.sqr()).sqrt();
    // μ₀ ∈ (−π, π], u₀ = tan(μ₀/2), tan φ₀ = (c u₀ − k)/s
    let mu0 = nearest_branch(&(lambda0.clone() - zeta), &c.zero_like());
    let half = mu0 / &two;
    let u0 = half.sin() / &half.cos();
    let phi0 = ((c.clone() * &u0 - k) / &s).atan2(&one);
    let phi = phi0 + &(s.clone() * dt / &two);
    let m = (phi.clone() / &pi).to_f64().round();
    let phir = phi - &(pi.clone() * &c.like(m));
    let tan = phir.sin() / &phir.cos();
    let mu = ((s * &tan + k) / c).atan2(&one) * &two;
    let sign = if *c > c.zero_like() { 1.0 } else { -1.0 };
    zeta.clone() + &mu + &(pi * &c.like(2.0 * m * sign))
}

/// (solvepb1lowa) as printed: P B⁽¹⁾ = sin ψ (cos λ β₁ + sin λ β₂ + sin(λ − ζ) tan ι β₀).
pub fn pb1_formula<R: Real>(d: &Derived<R>, p: &Params<R>, lambda: &R) -> Vec3<R> {
    let tan_iota = d.sin_iota.clone() / &d.cos_iota;
    let v = d.beta[1]
        .scale(&lambda.cos())
        .add(&d.beta[2].scale(&lambda.sin()))
        .add(&d.beta[0].scale(&((lambda.clone() - &d.zeta).sin() * &tan_iota)));
    v.scale(&p.sin_psi)
}

/// The relative equilibria of section 3 as printed (sec-lowa):
/// λ± = ζ + π/2 ± arccos(cos ψ cos ι / (sin ψ sin ι)); λ₋ stable, λ₊ unstable.
pub fn equilibrium_lambdas<R: Real>(d: &Derived<R>, p: &Params<R>) -> (R, R) {
    let arg = p.cos_psi.clone() * &d.cos_iota / &(p.sin_psi.clone() * &d.sin_iota);
    let ac = arg.acos();
    let base = d.zeta.clone() + &(R::pi(p.prec()) / &p.a.like(2.0));
    (base.clone() - &ac, base + &ac)
}
