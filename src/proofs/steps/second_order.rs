//! The second-order steps of section 5: the second-order equation on the
//! expanded frame, Qᵀm in the magnetic frame, and the derived second-order
//! solution.

use super::*;

/// The skew part of a matrix as a vector: M = [ξ×] + symmetric.
fn axial(m: &Mat3<Sym>) -> Vec3<Sym> {
    let h = Sym::frac(1, 2);
    Vec3([
        (m.0[2][1].clone() - &m.0[1][2]) * &h,
        (m.0[0][2].clone() - &m.0[2][0]) * &h,
        (m.0[1][0].clone() - &m.0[0][1]) * &h,
    ])
}

fn coeff_vec(x: &Vec3<Sym>, k: u8) -> Vec3<Sym> {
    Vec3(x.0.clone().map(|c| c.coeff(Var::EPS, k).unwrap_or_else(|| Sym::poisoned("ε in a denominator"))))
}

/// `small-psi/second-order-eq` (printed: `corrected = false`): the frame
/// E = exp([η×])E₀(τ) to O(ε²), η = εu⁽¹⁾ + ε²u⁽²⁾ (u⁽ⁱ⁾ ⊥ β₀),
/// τ = τ⁽⁰⁾ + ετ⁽¹⁾ + ε²τ⁽²⁾, with u⁽ⁱ⁾, u̇⁽ⁱ⁾, τ⁽ⁱ⁾, τ̇⁽ⁱ⁾ independent
/// symbols. Its angular velocity (the axial part of Ė Eᵀ) at O(ε²) is
/// u̇⁽²⁾ + ½u⁽¹⁾×u̇⁽¹⁾ + ςτ̇⁽²⁾β₀ + ςτ̇⁽¹⁾u⁽¹⁾×β₀ (the corrected left side), and
/// the O(ε²) part of −P B there (cos ψ = ς(1 − ε²/2), φ = at + τ⁽⁰⁾) is
/// −τ⁽¹⁾P(−sin φ β₁ + ς cos φ β₂) − P(u⁽²⁾×β₀) (the corrected right side,
/// the claim's `second_order_rhs_corrected`). For the printed equation, the
/// O(ε²) part of −P B must equal what the printed equation predicts for it,
/// the claim's `second_order_predicted_printed` (with the frame's own
/// τ̇⁽¹⁾): the values of u⁽¹⁾, u⁽²⁾, τ⁽¹⁾, τ̇⁽¹⁾ are free (a jet, not a
/// solution).
pub fn second_order_eq(fx: &Formulas, corrected: bool) -> Outcome {
    let mut c = Checker::new();
    // β the axes; P any matrix with Pβ₀ = 0 (every swimmer's P is one)
    let mut d = generic();
    let z = int(0);
    d.p = Mat3(std::array::from_fn(|i| std::array::from_fn(|j| if j == 0 { z.clone() } else { v(c_entry(j, i)) })));
    // (c₂ᵢ, c₃ᵢ) are the columns Pβ₁, Pβ₂
    let tr = |m: Mat3<Sym>| Mat3(m.0.map(|row| row.map(|x| x.truncate(Var::EPS, 2))));
    let (e, varsigma) = (v(Var::EPS), v(Var::VARSIGMA));
    let inplane = |x: Var, y: Var| d.beta[1].scale(&v(x)).axpy(&v(y), &d.beta[2]);
    let (u1, u2) = (inplane(Var::U1, Var::U2), inplane(Var::V1, Var::V2));
    let k = second_order_symbol;
    let (du1, du2) = (inplane(k(0), k(1)), inplane(k(2), k(3)));
    let (t1, dt1, t2, dt2) = (v(Var::TAU1), v(k(4)), v(k(5)), v(k(6)));
    let e2 = e.clone() * &e;
    let half = Sym::frac(1, 2);
    let dd = d_phi(&int(1));
    let dm = |m: &Mat3<Sym>| Mat3(m.0.clone().map(|row| row.map(|x| x.derive(&dd))));
    let e0 = small_psi::e0_frame(&d, &phi(), &varsigma);
    let (e0p, e0pp) = (dm(&e0), dm(&dm(&e0)));
    let delta = e.clone() * &t1 + &(e2.clone() * &t2);
    let ddelta = e.clone() * &dt1 + &(e2.clone() * &dt2);
    let eta = u1.scale(&e).add(&u2.scale(&e2));
    let deta = du1.scale(&e).add(&du2.scale(&e2));
    let (h, dh) = (eta.cross_matrix(), deta.cross_matrix());
    let x = tr(Mat3::identity(0).add(&h).add(&h.mul_mat(&h).scale(&half)));
    let dx = tr(dh.add(&dh.mul_mat(&h).add(&h.mul_mat(&dh)).scale(&half)));
    let f = tr(e0.add(&e0p.scale(&delta)).add(&e0pp.scale(&(delta.clone() * &delta * &half))));
    let df = tr(e0p.add(&e0pp.scale(&delta)).scale(&ddelta));
    let frame = tr(x.mul_mat(&f));
    let dframe = tr(dx.mul_mat(&f).add(&x.mul_mat(&df)));
    let xi = axial(&tr(dframe.mul_mat(&frame.transpose())));
    let xi2 = coeff_vec(&xi, 2);
    let b0 = &d.beta[0];
    let lhs_true = (fx.second_order_angular_velocity)(b0, &u1, &du1, &du2, &dt1, &dt2, &varsigma);
    // −P B at O(ε²)
    let es = cols(&frame);
    let (ct, st) = (v(Var::C_THETA), v(Var::S_THETA));
    let cpsi = varsigma.clone() * &(int(1) - &(e2.clone() * &half));
    let b = es[0].scale(&(e.clone() * &ct)).axpy(&(e.clone() * &st), &es[1]).axpy(&cpsi, &es[2]);
    let pb2 = coeff_vec(&d.p.mul_vec(&b).neg(), 2);
    let (cp, sp) = (v(Var::C_PHI), v(Var::S_PHI));
    let cos_phi = ct.clone() * &cp - &(st.clone() * &sp);
    let sin_phi = st * &cp + &(ct * &sp);
    if corrected {
        let rhs_true = (fx.second_order_rhs_corrected)(&d, &u2, &t1, &cos_phi, &sin_phi, &varsigma);
        c.zero("O(ε²) angular velocity − (u̇⁽²⁾ + ½u⁽¹⁾×u̇⁽¹⁾ + ςτ̇⁽²⁾β₀ + ςτ̇⁽¹⁾u⁽¹⁾×β₀)", &diff(&xi2, &lhs_true));
        c.zero("O(ε²) part of −P B − (−τ⁽¹⁾P n′(φ) − P(u⁽²⁾×β₀))", &diff(&pb2, &rhs_true));
        second_order_solution(fx, &mut c);
    } else {
        c.set_jet("u₁, u₂ (u⁽¹⁾), v₁, v₂ (u⁽²⁾), τ₁ (τ⁽¹⁾), τ̇⁽¹⁾ and the phases are free values, not a swimmer's solution");
        let pred = (fx.second_order_predicted_printed)(&d, &u1, &u2, &t1, &dt1, &cos_phi, &sin_phi, &varsigma);
        c.zero("O(ε²) part of −P B − (printed prediction)", &diff(&pb2, &pred));
        c.zero("O(ε²) angular velocity − (u̇⁽²⁾ + ½u⁽¹⁾×u̇⁽¹⁾ + ςτ̇⁽²⁾β₀ + ςτ̇⁽¹⁾u⁽¹⁾×β₀)", &diff(&xi2, &lhs_true));
    }
    c.finish()
}

/// `small-psi/magnetic-frame`, `small-psi/second-order` (printed) and
/// `…/second-order/corrected` (`full_phase`): Qᵀm = R₃ᵀ(at)[eᵢ·β₀] on the
/// frame E = exp([η×])E₀(τ) to O(ε²) (η = εu⁽¹⁾ + ε²u⁽²⁾ ⊥ β₀, τ = τ⁽⁰⁾ +
/// ετ⁽¹⁾ + ε²τ⁽²⁾, all independent symbols; θ = at, φ-angle = τ⁽⁰⁾) against
/// the claim's R₃ᵀ(`m_phase`)`m_inner`: R₃ᵀ(at + τ⁽⁰⁾ [+ ετ⁽¹⁾]) applied to
/// [0, 0, ς] + ε[−u₂⁽¹⁾, ςu₁⁽¹⁾, 0] (+ ε²[−u₂⁽²⁾, ςu₁⁽²⁾, −ς|u⁽¹⁾|²/2]), the
/// cosine and sine of the phase as Taylor polynomials exact to O(ε^`order`)
/// (`Sym::trig_series`); to O(ε^`order`).
pub fn magnetic_frame(fx: &Formulas, order: u8, full_phase: bool) -> Outcome {
    let mut c = Checker::new();
    let d = generic();
    let (e, varsigma) = (v(Var::EPS), v(Var::VARSIGMA));
    let inplane = |x: Var, y: Var| d.beta[1].scale(&v(x)).axpy(&v(y), &d.beta[2]);
    let (u1, u2) = (inplane(Var::U1, Var::U2), inplane(Var::V1, Var::V2));
    let (t1, t2) = (v(Var::TAU1), v(second_order_symbol(5)));
    let e2 = e.clone() * &e;
    let half = Sym::frac(1, 2);
    let dd = d_phi(&int(1));
    let dm = |m: &Mat3<Sym>| Mat3(m.0.clone().map(|row| row.map(|x| x.derive(&dd))));
    let e0 = small_psi::e0_frame(&d, &phi(), &varsigma);
    let (e0p, e0pp) = (dm(&e0), dm(&dm(&e0)));
    let delta = e.clone() * &t1 + &(e2.clone() * &t2);
    let h = u1.scale(&e).add(&u2.scale(&e2)).cross_matrix();
    let x = Mat3::identity(0).add(&h).add(&h.mul_mat(&h).scale(&half));
    let f = e0.add(&e0p.scale(&delta)).add(&e0pp.scale(&(delta.clone() * &delta * &half)));
    let frame = x.mul_mat(&f);
    let w = frame.transpose().mul_vec(&d.beta[0]);
    let (ct, st) = (v(Var::C_THETA), v(Var::S_THETA));
    let exact = small_psi::rot3_t_cs(&ct, &st, &w);
    let uu1 = [v(Var::U1), v(Var::U2)];
    let uu2 = [v(Var::V1), v(Var::V2)];
    let inner = (fx.m_inner)(&uu1, (order > 2).then_some(&uu2), &varsigma, &e);
    let phase = (fx.m_phase)(&(v(Var::THETA) + &phi()), &e, full_phase.then_some(&t1));
    let (cth, sth) = phase.trig_series(Var::EPS, order);
    let pred = small_psi::rot3_t_cs(&cth, &sth, &inner);
    c.order("Qᵀm(formula) − R₃ᵀ(at)Eᵀβ₀", &diff(&pred, &exact), Var::EPS, order);
    c.finish()
}

/// The derived second-order solution (`SecondOrder` of the claim module, on
/// [`a_level`] with A symmetric: every symmetric A, a, ς, β₀·Pβⱼ): with u⁽¹⁾ of (smallpsi-u1) and
/// the corrected τ⁽¹⁾, the β₁, β₂ components of the corrected second-order
/// equation read u̇⁽²⁾ = −A u⁽²⁾ + f(φ) with f the claim's `forcing_at`, the
/// claim's u⁽²⁾ solves it, and the drift d₂ is the φ-average of τ̇⁽²⁾ from
/// the β₀ component.
fn second_order_solution(fx: &Formulas, c: &mut Checker) {
    // A symmetric (every swimmer's A is: `circle_lemmas`)
    let mut d = a_level();
    d.a_matrix.0[1][0] = d.a_matrix.0[0][1].clone();
    d.p.0[2][2] = -d.a_matrix.0[1][0].clone();
    let (a, varsigma) = (v(Var::A), v(Var::VARSIGMA));
    let Some(so) = (fx.second_order)(&d, &a, &varsigma) else {
        c.zero("SecondOrder::new (A or A² + 4a² singular)", &[Sym::poisoned("singular")]);
        return;
    };
    let fo = &so.first;
    let ph = phi();
    let dt = d_phi(&a);
    let emb = |x: &[Sym; 2]| d.beta[1].scale(&x[0]).axpy(&x[1], &d.beta[2]);
    let u1 = emb(&fo.u(&ph));
    let du1 = derive_vec(&u1, &dt);
    let tau1 = so.tau1_at(&ph);
    let dtau1 = tau1.derive(&dt);
    let u2 = emb(&so.u2(&ph));
    let du2 = derive_vec(&u2, &dt);
    let b0 = &d.beta[0];
    let nprime = d.beta[1].scale(&(-ph.sin())).axpy(&(varsigma.clone() * &ph.cos()), &d.beta[2]);
    let half = Sym::frac(1, 2);
    // right side minus the left side's terms other than u̇⁽²⁾ and ςτ̇⁽²⁾β₀
    let rest = d.p.mul_vec(&nprime).scale(&(-tau1.clone())).sub(&d.p.mul_vec(&u2.cross(b0)))
        .sub(&u1.cross(&du1).scale(&half))
        .sub(&u1.cross(b0).scale(&(varsigma.clone() * &dtau1)));
    c.zero("u̇⁽²⁾ − (β₁, β₂ components of the corrected equation)", &[du2.0[1].clone() - &rest.0[1], du2.0[2].clone() - &rest.0[2]]);
    let f = so.forcing_at(&d, &ph);
    let au2 = d.a_matrix.mul_vec(&so.u2(&ph));
    c.zero("forcing_at − (u̇⁽²⁾ + A u⁽²⁾)", &[f[0].clone() - &(du2.0[1].clone() + &au2[0]), f[1].clone() - &(du2.0[2].clone() + &au2[1])]);
    // ςτ̇⁽²⁾ = β₀ component of `rest` (u̇⁽²⁾ ⊥ β₀): d₂ = ⟨τ̇⁽²⁾⟩
    let dtau2 = varsigma.clone() * &rest.0[0];
    match dtau2.average(Var::C_PHI, Var::S_PHI) {
        Some(m) => c.zero("d₂ − ⟨τ̇⁽²⁾⟩_φ", &[so.drift.clone() - &m]),
        None => c.zero("⟨τ̇⁽²⁾⟩", &[Sym::poisoned("average")]),
    }
}
