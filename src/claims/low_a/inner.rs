//! The motion on the cone at small a: the inner layer (expandlowa), P B⁽¹⁾ (solvepb1lowa) and the λ equation (dTlambda).

use super::*;

/// `low-a/inner-alignment` (expandlowa): on an O(1) time B → β₀; +β₀
/// attracts, −β₀ repels. Started with B(0) at 10⁻² rad from −β₀ (the
/// repelling state), the largest angle between B and β₀ over one period
/// after the transient is measured; predicted 0, error O(a).
pub struct InnerAlignment;

pub(super) static INNER_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/inner-alignment",
    label: "expandlowa",
    section: "3",
    statement: "on an O(1) time B → β₀ (the moment aligns with the field); +β₀ attracting, −β₀ unstable: ∠(B, β₀) = O(a) after the transient",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 1.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

/// A rotation Q₀ with Q₀ b at angle `off` from −β₀ (b the field in the
/// magnetic frame).
pub(super) fn q0_near_minus_beta0<R: Real>(d: &Derived<R>, model: &Model<R>, off: f64) -> Mat3<R> {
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
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let d = &sim.d;
        let q0 = q0_near_minus_beta0(d, &model, 1e-2);
        let b_start = q0.mul_vec(&model.params.b());
        let start_angle = b_start.cross(&d.beta[0]).norm().atan2(&b_start.dot(&d.beta[0])).to_f64();
        // escaping −β₀ takes ln(1/10⁻²)/r longer than the plain transient
        let t_tr = transient::inner_layer_sampled(d) + (1e2f64).ln() / d.relaxation_rate().to_f64();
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
        Ok(Comparison::scalar(sim.num(0.0), worst).with_note(format!("B(0) at {start_angle:.4} rad from β₀ (10⁻² from −β₀)")))
    }
}

/// `low-a/pb1` (solvepb1lowa): P B⁽¹⁾ = sin ψ (cos λ β₁ + sin λ β₂ +
/// sin(λ − ζ) tan ι β₀). Measured as P(B − β₀)/a at 9 times over one
/// period after the transient, with λ from the measured e₃ at the same
/// times; relative error O(a).
pub struct Pb1;

pub(super) static PB1_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/pb1",
    label: "solvepb1lowa",
    section: "3",
    statement: "P B⁽¹⁾ = sin ψ (cos λ β₁ + sin λ β₂ + sin(λ − ζ) tan ι β₀)",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 1.0, norm: ErrorNorm::Relative },
    corrects: None,
};

impl Measure for Pb1 {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let d = &sim.d;
        let t_tr = transient::inner_layer_sampled(d);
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
        Ok(Comparison::vector(pred, meas).with_stride(3))
    }
}

/// `low-a/lambda-ode` (deflambdalowa, dTlambda): e₃ stays on the cone
/// e₃·β₀ = cos ψ and λ obeys dλ/dT = cos ψ − sin ψ tan ι sin(λ − ζ).
/// From λ₀ measured after the transient, the exact solution of the scalar
/// ODE ([`lambda_solution`]) is compared with the measured λ at 9 times over
/// one period (T = O(1)), together with e₃·β₀ − cos ψ; absolute error O(a).
pub struct LambdaOde;

pub(super) static LAMBDA_INFO: ClaimInfo = ClaimInfo {
    id: "low-a/lambda-ode",
    label: "deflambdalowa, dTlambda",
    section: "3",
    statement: "e₃ = cos ψ β₀ + sin ψ (cos λ β₁ + sin λ β₂) with dλ/dT = cos ψ − sin ψ tan ι sin(λ − ζ), T = a t",
    kind: ClaimKind::Asymptotic { param: AsymptoticParam::A, order: 1.0, norm: ErrorNorm::Absolute },
    corrects: None,
};

impl Measure for LambdaOde {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        let model = sim.model(pt.a, pt.psi)?;
        let d = &sim.d;
        let (c, k) = c_k(d, &model.params);
        let t_tr = transient::inner_layer_sampled(d);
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
        Ok(Comparison::vector(pred, meas).with_stride(2))
    }
}
