//! The proofs, one function per step. Each evaluates the claim's formula —
//! the `paper::` function its measurement compares with, received in a
//! [`Formulas`] (run here on [`Sym`]) — on the generic swimmer of
//! [`crate::exact::swimmer`], and hands the expressions that must vanish to
//! a [`Checker`]. What a step builds itself is the other side: the exact
//! equation, average or Taylor expansion the formula is claimed to satisfy.

use crate::paper::{high_a, small_psi};
use crate::paper::so3::Variant;
use crate::dynamics::Params;
use crate::exact::swimmer::{self, cayley, generic, generic_frame, params};
use crate::exact::poly::{c_entry, p_entry, second_order_symbol};
use crate::exact::{Sym, Var, average_vec, d_phi, derive_vec, entries, vec_of};
use crate::linalg::{Mat2, Mat3, Vec3};
use crate::real::Real;
use crate::swimmer::{Derived, MatrixKind};

use super::check::{Checker, Outcome};
use super::formulas::Formulas;

fn v(x: Var) -> Sym {
    Sym::var(x)
}
fn int(n: i64) -> Sym {
    Sym::int(n)
}
fn cols(m: &Mat3<Sym>) -> [Vec3<Sym>; 3] {
    [m.col(0), m.col(1), m.col(2)]
}
fn diff(a: &Vec3<Sym>, b: &Vec3<Sym>) -> Vec<Sym> {
    a.sub(b).0.to_vec()
}
fn mat_diff(a: &Mat3<Sym>, b: &Mat3<Sym>) -> Vec<Sym> {
    entries(&a.sub(b))
}
fn phi() -> Sym {
    v(Var::PHI)
}

// ------------------------------------------------------------ section 2.2

/// `swimmer/svd-frames`: for every symmetric M₂₂ and every right-handed
/// orthonormal (β₀ = m, β₁, β₂): Pm = 0 and Pᵀ adj(M₂₂) m = 0, so η₀ ∝ M₂₂⁻¹m
/// spans the left null space; (Pβ₁) × (Pβ₂) = adj(M₂₂) m = det M₂₂ · M₂₂⁻¹m,
/// so (η₀, η₁, η₂) is right-handed with η₀ on the side of M₂₂⁻¹m; the β
/// frame is orthonormal with det 1; and on the generic swimmer Pᵀηᵢ = σᵢβᵢ,
/// M₂₂ is symmetric and M₂₂[m×] = P.
pub fn svd_frames() -> Outcome {
    let mut c = Checker::new();
    let m = Mat3([
        [v(Var::U1), v(Var::U2), v(Var::U3)],
        [v(Var::U2), v(Var::V1), v(Var::V2)],
        [v(Var::U3), v(Var::V2), v(Var::V3)],
    ]);
    let b = generic_frame();
    let [b0, b1, b2] = cols(&b);
    let p = m.mul_mat(&b0.cross_matrix());
    // adj(M) = det(M) M⁻¹, as the transposed cofactors
    let adj = {
        let (c0, c1, c2) = (m.col(0), m.col(1), m.col(2));
        Mat3::from_cols(&c1.cross(&c2), &c2.cross(&c0), &c0.cross(&c1)).transpose()
    };
    let e0 = adj.mul_vec(&b0);
    c.zero("P m", &p.mul_vec(&b0).0);
    c.zero("Pᵀ adj(M₂₂) m", &p.transpose().mul_vec(&e0).0);
    c.zero("(Pβ₁) × (Pβ₂) − adj(M₂₂) m", &diff(&p.mul_vec(&b1).cross(&p.mul_vec(&b2)), &e0));
    c.zero("adj(M₂₂) M₂₂ − det M₂₂ I", &mat_diff(&adj.mul_mat(&m), &Mat3::identity(0).scale(&m.det())));
    c.zero("βᵀβ − I", &mat_diff(&b.transpose().mul_mat(&b), &Mat3::identity(0)));
    c.zero("det β − 1", &[b.det() - &int(1)]);
    let d = generic();
    let sig = [int(0), d.sigma1.clone(), d.sigma2.clone()];
    for i in 0..3 {
        c.zero(&format!("Pβ{i} − σ{i}η{i} (generic swimmer)"), &diff(&d.p.mul_vec(&d.beta[i]), &d.eta[i].scale(&sig[i])));
        c.zero(&format!("Pᵀη{i} − σ{i}β{i} (generic swimmer)"), &diff(&d.p.transpose().mul_vec(&d.eta[i]), &d.beta[i].scale(&sig[i])));
    }
    c.zero("M₂₂ − M₂₂ᵀ (generic swimmer)", &mat_diff(&d.m22, &d.m22.transpose()));
    c.zero("M₂₂[m×] − P (generic swimmer)", &mat_diff(&d.m22.mul_mat(&d.moment.cross_matrix()), &d.p));
    let h = Mat3::from_cols(&d.eta[0], &d.eta[1], &d.eta[2]);
    c.zero("ηᵀη − I, det η − 1 (generic swimmer)", &[mat_diff(&h.transpose().mul_mat(&h), &Mat3::identity(0)), vec![h.det() - &int(1)]].concat());
    c.finish()
}

/// `swimmer/iota-zeta`: with cos ι = β₀·η₀, sin ι sin ζ = β₁·η₀ and
/// −sin ι cos ζ = β₂·η₀ (the definitions of `swimmer::derived`),
/// cos ι β₀ + sin ι (sin ζ β₁ − cos ζ β₂) = η₀ for every orthonormal β frame
/// and every η₀, and (sin ι sin ζ)² + (sin ι cos ζ)² = 1 − cos²ι for a unit
/// η₀, so sin ι ≥ 0 and ζ exist. On the generic swimmer, whose ι and ζ are
/// the registered angles of `swimmer::derived::iota_zeta_parts`, the
/// claim's `iota_zeta_components` (what its measurement compares with η₀)
/// equals (β₀·η₀, β₁·η₀, β₂·η₀), and the registered cos, sin of ι and ζ lie
/// on the unit circle. (cos ι = m·M₂₂⁻¹m/‖M₂₂⁻¹m‖ > 0 because M₂₂⁻¹ is
/// positive definite: ι ∈ [0, π/2).)
pub fn iota_zeta(f: &Formulas) -> Outcome {
    let mut c = Checker::new();
    let b = generic_frame();
    let [b0, b1, b2] = cols(&b);
    let e0 = vec_of([Var::U1, Var::U2, Var::U3]);
    let (ci, sz, mcz) = (b0.dot(&e0), b1.dot(&e0), b2.dot(&e0));
    let rec = b0.scale(&ci).add(&b1.scale(&sz)).add(&b2.scale(&mcz));
    c.zero("cos ι β₀ + sin ι (sin ζ β₁ − cos ζ β₂) − η₀", &diff(&rec, &e0));
    c.zero("(β₁·η₀)² + (β₂·η₀)² − (|η₀|² − (β₀·η₀)²)", &[sz.sqr() + &mcz.sqr() - &(e0.dot(&e0) - &ci.sqr())]);
    let d = generic();
    let comps = (f.iota_zeta_components)(&d);
    let want: Vec<Sym> = (0..3).map(|k| d.eta[0].dot(&d.beta[k])).collect();
    c.zero("iota_zeta_components − (β₀·η₀, β₁·η₀, β₂·η₀) (generic swimmer)", &[comps[0].clone() - &want[0], comps[1].clone() - &want[1], comps[2].clone() - &want[2]]);
    let unit = |x: &Sym| x.cos().sqr() + &x.sin().sqr() - &int(1);
    c.zero("cos²ι + sin²ι − 1, cos²ζ + sin²ζ − 1 (generic swimmer)", &[unit(&d.iota), unit(&d.zeta)]);
    c.zero("cos ι − β₀·η₀ (generic swimmer)", &[d.iota.cos() - &want[0]]);
    c.finish()
}

// ------------------------------------------------------------ section 5 (A)

/// `small-psi/det-identity`: det(a²I + A²) = (σ₁σ₂ cos ι)² + a² tr A² + a⁴ on
/// the generic swimmer, with the claim's own `det_identity_sides`.
pub fn det_identity(f: &Formulas) -> Outcome {
    let mut c = Checker::new();
    let d = generic();
    let (lhs, rhs) = (f.det_identity_sides)(&d, &v(Var::A));
    c.zero("det(a²I + A²) − ((σ₁σ₂ cos ι)² + a² tr A² + a⁴)", &[lhs - &rhs]);
    c.zero("det A − σ₁σ₂ cos ι", &[d.a_matrix.det() - &(d.sigma1.clone() * &d.sigma2 * &d.cos_iota)]);
    c.finish()
}

// ------------------------------------------------------------ section 4

fn high_a_case() -> (Derived<Sym>, Params<Sym>, [Vec3<Sym>; 3]) {
    (generic(), params(), cols(&generic_frame()))
}

/// `high-a/g1`: −⟨P B⋆⟩_T = −cos ψ P c₃, the average exact over T (the
/// claim's `b_star` and `g1_printed`, T the angle φ), for every swimmer,
/// frame c and ψ.
pub fn g1(fx: &Formulas) -> Outcome {
    let mut c = Checker::new();
    let (d, p, f) = high_a_case();
    let bs = (fx.b_star)(&p, &f, &phi());
    let Some(avg) = average_vec(&d.p.mul_vec(&bs).neg()) else {
        return Outcome { failure: Some("average".into()), ..Default::default() };
    };
    c.zero("⟨−P B⋆⟩_T − g⁽¹⁾", &diff(&avg, &(fx.g1_printed)(&d.p, &p, &f)));
    c.finish()
}

/// `high-a/u1`: ∂_T u⁽¹⁾ = −P B⋆ − g⁽¹⁾ and ⟨u⁽¹⁾⟩_T = 0 exactly (u⁽¹⁾ is a
/// trigonometric polynomial in T, hence 2π-periodic).
pub fn u1(fx: &Formulas) -> Outcome {
    let mut c = Checker::new();
    let (d, p, f) = high_a_case();
    let u = (fx.u1_printed)(&d.p, &p, &f, &phi());
    let du = derive_vec(&u, &d_phi(&int(1)));
    let rhs = d.p.mul_vec(&(fx.b_star)(&p, &f, &phi())).neg().sub(&(fx.g1_printed)(&d.p, &p, &f));
    c.zero("∂_T u⁽¹⁾ + P B⋆ + g⁽¹⁾", &diff(&du, &rhs));
    match average_vec(&u) {
        Some(m) => c.zero("⟨u⁽¹⁾⟩_T", &m.0),
        None => return Outcome { failure: Some("average".into()), ..Default::default() },
    }
    c.finish()
}

/// `high-a/g2`: the exact T-average of the right side of (highaexp2) with
/// the printed u⁽¹⁾ and g⁽¹⁾ — −P(u⁽¹⁾ × B⋆) − ∂u⁽¹⁾/∂cⱼ·(g⁽¹⁾ × cⱼ) −
/// ½u⁽¹⁾ × ∂_T u⁽¹⁾ + g⁽¹⁾ × u⁽¹⁾, the directional derivative exact because
/// u⁽¹⁾ is linear in the frame — equals (g2); and on (fasbetas) (g2) equals
/// ς ½ sin²ψ (P(β₁ × Pβ₂ − β₂ × Pβ₁) − σ₁σ₂η₀) for every τ.
pub fn g2(fx: &Formulas) -> Outcome {
    let mut c = Checker::new();
    let (d, p, _) = high_a_case();
    // any matrix P and any three vectors: the averaging algebra does not use
    // the structure of P or the orthonormality of the frame
    let pm = Mat3(std::array::from_fn(|i| std::array::from_fn(|j| v(p_entry(i, j)))));
    let f: [Vec3<Sym>; 3] = std::array::from_fn(|j| Vec3(std::array::from_fn(|k| v(c_entry(j, k)))));
    let t = phi();
    let g1 = (fx.g1_printed)(&pm, &p, &f);
    let u = (fx.u1_printed)(&pm, &p, &f, &t);
    let du = derive_vec(&u, &d_phi(&int(1)));
    let dir = (fx.u1_printed)(&pm, &p, &[g1.cross(&f[0]), g1.cross(&f[1]), g1.cross(&f[2])], &t);
    let half = Sym::frac(1, 2);
    let integrand =
        pm.mul_vec(&u.cross(&(fx.b_star)(&p, &f, &t))).neg().sub(&dir).sub(&u.cross(&du).scale(&half)).add(&g1.cross(&u));
    let Some(avg) = average_vec(&integrand) else {
        return Outcome { failure: Some("average".into()), ..Default::default() };
    };
    c.zero("⟨(highaexp2) without −g⁽²⁾⟩_T − g⁽²⁾ (any P, any c₁, c₂, c₃)", &diff(&avg, &(fx.g2_printed)(&pm, &p, &f)));
    let fr = high_a::f_frame(&d, &v(Var::THETA), &p.varsigma());
    c.zero("g⁽²⁾(f(τ)) − ς ½ sin²ψ (P(β₁ × Pβ₂ − β₂ × Pβ₁) − σ₁σ₂η₀)", &diff(&(fx.g2_printed)(&d.p, &p, &fr), &(fx.g2_fasbetas_printed)(&d, &p)));
    c.finish()
}

fn on_family(fx: &Formulas) -> (Derived<Sym>, Params<Sym>, [Vec3<Sym>; 3], Vec3<Sym>) {
    let d = generic();
    let p = params();
    let f = high_a::f_frame(&d, &v(Var::THETA), &p.varsigma());
    let g2 = (fx.g2_printed)(&d.p, &p, &f);
    (d, p, f, g2)
}

/// `high-a/x-equilibrium`: the printed x equals the solution of ẋ₁ = ẋ₂ = 0
/// by Cramer's rule and the pseudo-inverse form, both x equations vanish at
/// it, and the printed components [x₁, x₂] are x·f₁, x·f₂ (the claim's own
/// functions), for every swimmer, τ and ψ (cos ψ ≠ 0).
pub fn x_equilibrium(fx: &Formulas) -> Outcome {
    let mut c = Checker::new();
    let (d, p, f, g2) = on_family(fx);
    let x = (fx.x_printed)(&d, &p, &f, &g2);
    c.zero("x(printed) − x(solved)", &diff(&x, &high_a::x_solved(&d, &p, &f, &g2)));
    c.zero("x(printed) − x(pseudo-inverse)", &diff(&x, &high_a::x_pseudo_inverse(&d, &p, &f, &g2)));
    let vv = high_a::v_of(&d, &p, &f, &g2, &x);
    c.zero("h(f₂)·f₃, h(f₃)·f₁ at x", &[vv.cross(&f[1]).dot(&f[2]), vv.cross(&f[2]).dot(&f[0])]);
    let [x1, x2] = (fx.x_components_printed)(&d, &p, &f, &g2);
    c.zero("[x₁, x₂](printed) − [x·f₁, x·f₂]", &[x1 - &x.dot(&f[0]), x2 - &x.dot(&f[1])]);
    c.finish()
}

/// `high-a/tau1`: with the printed x, ς h(f₁)·f₂ = −ς σ₁σ₂ sin²ψ/(2 cos ι),
/// independent of τ.
pub fn tau1_high_a(fx: &Formulas) -> Outcome {
    let mut c = Checker::new();
    let (d, p, f, g2) = on_family(fx);
    let x = (fx.x_printed)(&d, &p, &f, &g2);
    let vv = high_a::v_of(&d, &p, &f, &g2, &x);
    c.zero("ς h(f₁)·f₂ − τ̇⁽¹⁾(printed)", &[p.varsigma() * &vv.cross(&f[0]).dot(&f[1]) - &(fx.tau1_printed)(&d, &p)]);
    c.finish()
}

// ------------------------------------------------------------ section 5

/// ς√(1 − ε²) − z = O(ε^k) for a z = ς q with q a polynomial in ε: with
/// ρ = √(1 − ε²), ρ − q = (ρ² − q²)/(ρ + q), and ρ + q → 2 when q(0) = 1
/// (checked), so ρ − q = O(εᵏ) iff 1 − ε² − q² = O(εᵏ). The root is not
/// expanded: only polynomials in ε are compared.
fn sqrt_expansion(c: &mut Checker, name: &str, z: &Sym, varsigma: &Sym, k: u8) {
    let e = v(Var::EPS);
    let q = z.clone() * varsigma;
    match q.coeff(Var::EPS, 0) {
        Some(q0) => c.zero(&format!("{name}: q(0) − 1, q = ς·(third component) (so ρ + q → 2 ≠ 0)"), &[q0 - &int(1)]),
        None => c.zero(name, &[Sym::poisoned("the third component is not a polynomial in ε")]),
    }
    c.order(&format!("{name}: 1 − ε² − q²"), &[int(1) - &(e.clone() * &e) - &q.sqr()], Var::EPS, k);
}

/// `small-psi/rhs-expansion` (printed: `plus = true`, the −ς(ε²/2) term): the
/// exact right side −(P B) × eᵢ with B = ε(cos at e₁ + sin at e₂) + cos ψ e₃
/// minus the claim's `rhs_expansion`, for every matrix P and vectors eᵢ, is
/// −(cos ψ − ς(1 ± ε²/2))(P e₃) × eᵢ (an identity), and
/// cos ψ − ς(1 ± ε²/2) is O(ε³) (the claim's order) for the corrected sign
/// only (in fact O(ε⁴), checked for the correction).
pub fn rhs_expansion(f: &Formulas, plus: bool) -> Outcome {
    let mut c = Checker::new();
    // linear in P and in the frame: any matrix and any three vectors
    let pm = Mat3(std::array::from_fn(|i| std::array::from_fn(|j| v(p_entry(i, j)))));
    let es: [Vec3<Sym>; 3] = std::array::from_fn(|j| Vec3(std::array::from_fn(|k| v(c_entry(j, k)))));
    let (e, varsigma, cpsi) = (v(Var::EPS), v(Var::VARSIGMA), v(Var::C_PSI));
    let (ct, st) = (v(Var::C_THETA), v(Var::S_THETA));
    let b = es[0].scale(&(e.clone() * &ct)).axpy(&(e.clone() * &st), &es[1]).axpy(&cpsi, &es[2]);
    let omega = pm.mul_vec(&b);
    let expanded = (f.rhs_expansion)(&pm, &es, &e, &varsigma, &ct, &st, !plus);
    // the expansion's coefficient of −(Pe₃)×eᵢ, read off as the part of
    // ė₃'s … : z = ς(1 ± ε²/2) if the expansion has the printed form; the
    // identity below checks that form, then z against ς√(1 − ε²)
    let half_e2 = e.clone() * &e * &Sym::frac(1, 2);
    let z = if plus { varsigma.clone() + &(varsigma.clone() * &half_e2) } else { varsigma.clone() - &(varsigma.clone() * &half_e2) };
    let pe3 = pm.mul_vec(&es[2]);
    let coef = cpsi.clone() - &z;
    let mut rem = Vec::new();
    for (ei, pred) in es.iter().zip(&expanded) {
        let exact = ei.cross(&omega);
        rem.extend(exact.sub(pred).sub(&pe3.cross(ei).scale(&(-coef.clone()))).0);
    }
    c.zero("exact − expanded + (cos ψ − z)(Pe₃)×eᵢ, z = ς(1 ∓ ε²/2)", &rem);
    sqrt_expansion(&mut c, "cos ψ − z, cos ψ = ς√(1 − ε²)", &z, &varsigma, if plus { 3 } else { 4 });
    c.finish()
}

/// `small-psi/field-magnetic-frame` (printed: `plus = true`): b = (sin ψ, 0,
/// cos ψ) = (ε, 0, ς√(1 − ε²)) against the claim's
/// `field_in_magnetic_frame`: the first two components agree exactly, the
/// third to O(ε³) (the claim's order) for the printed sign, O(ε⁴) (the order
/// the correction states) for the corrected one.
pub fn field_magnetic_frame(f: &Formulas, plus: bool) -> Outcome {
    let mut c = Checker::new();
    let (e, varsigma) = (v(Var::EPS), v(Var::VARSIGMA));
    let b = (f.field_in_magnetic_frame)(&e, &varsigma, !plus);
    c.zero("b₁ − ε, b₂ − 0", &[b[0].clone() - &e, b[1].clone()]);
    sqrt_expansion(&mut c, "ς√(1 − ε²) − b₃", &b[2], &varsigma, if plus { 3 } else { 4 });
    c.finish()
}

/// `small-psi/zeroth-sol` (printed: `corrected = false`): the β₁, β₂
/// components of the printed e₁, e₂ against the Taylor expansion of the
/// exact e⁽⁰⁾(τ⁽⁰⁾ + ετ⁽¹⁾) = E₀(τ⁽⁰⁾) + ετ⁽¹⁾∂_τE₀(τ⁽⁰⁾) + O(ε²) (τ⁽⁰⁾ the
/// angle φ, τ⁽¹⁾ the variable τ₁; the printed sin τ⁽¹⁾, cos τ⁽¹⁾ are those
/// of the angle θ = τ⁽¹⁾): coefficients of ε⁰ and ε¹.
pub fn zeroth_sol(f: &Formulas, corrected: bool) -> Outcome {
    let mut c = Checker::new();
    let d = generic();
    let (e, varsigma, t1) = (v(Var::EPS), v(Var::VARSIGMA), v(Var::TAU1));
    let base = small_psi::e0_frame(&d, &phi(), &varsigma);
    let dbase = Mat3(base.0.clone().map(|row| row.map(|x| x.derive(&d_phi(&int(1))))));
    let exact = base.add(&dbase.scale(&(e.clone() * &t1)));
    // the printed ε terms are sin, cos of τ⁽¹⁾ alone: the angle θ stands for it there
    let tau1 = if corrected { t1.clone() } else { v(Var::THETA) };
    let mut rem = Vec::new();
    for (j, p) in (f.zeroth_sol)(&d, &phi(), &tau1, &e, &varsigma, corrected).into_iter().enumerate() {
        let x = exact.col(j);
        for b in [1usize, 2] {
            rem.push(p.dot(&d.beta[b]) - &x.dot(&d.beta[b]));
        }
    }
    c.order("printed e₁, e₂ − e⁽⁰⁾(τ⁽⁰⁾ + ετ⁽¹⁾) on β₁, β₂", &rem, Var::EPS, 2);
    c.finish()
}

/// `small-psi/first-order-eq` (printed: `corrected = false`): the frame
/// E = E₀(τ⁽⁰⁾) + ε([u×]E₀ + τ⁽¹⁾∂_τE₀) + O(ε²) (u = u₁β₁ + u₂β₂, any τ⁽¹⁾)
/// has angular velocity ε(u̇ + ςτ̇⁽¹⁾β₀) + O(ε²) because ∂_τE₀ E₀ᵀ = [ςβ₀×];
/// the O(ε) part of −P B there, with cos ψ = ς(1 − ε²/2) + O(ε⁴) (the
/// corrected expansion), at φ = at + τ⁽⁰⁾ (θ = at), is
/// −P(u × β₀) − P(cos φ β₁ + ς sin φ β₂): the right side of the equation.
pub fn first_order_eq(f: &Formulas, corrected: bool) -> Outcome {
    let mut c = Checker::new();
    c.set_jet("u₁, u₂ (u⁽¹⁾), τ₁ (τ⁽¹⁾) and the phases are free values, not a swimmer's solution");
    let d = generic();
    let (e, varsigma, t1) = (v(Var::EPS), v(Var::VARSIGMA), v(Var::TAU1));
    let e0 = small_psi::e0_frame(&d, &phi(), &varsigma);
    let de0 = Mat3(e0.0.clone().map(|row| row.map(|x| x.derive(&d_phi(&int(1))))));
    c.zero("∂_τE₀ E₀ᵀ − [ςβ₀×]", &mat_diff(&de0.mul_mat(&e0.transpose()), &d.beta[0].scale(&varsigma).cross_matrix()));
    let u = d.beta[1].scale(&v(Var::U1)).axpy(&v(Var::U2), &d.beta[2]);
    let frame = e0.add(&u.cross_matrix().mul_mat(&e0).add(&de0.scale(&t1)).scale(&e));
    let es = cols(&frame);
    let (ct, st) = (v(Var::C_THETA), v(Var::S_THETA));
    let cpsi = varsigma.clone() * &(int(1) - &(e.clone() * &e * &Sym::frac(1, 2)));
    let b = es[0].scale(&(e.clone() * &ct)).axpy(&(e.clone() * &st), &es[1]).axpy(&cpsi, &es[2]);
    let xi = d.p.mul_vec(&b).neg();
    // φ = θ + τ⁽⁰⁾: cos φ, sin φ by the addition theorem
    let (cp, sp) = (v(Var::C_PHI), v(Var::S_PHI));
    let cos_phi = ct.clone() * &cp - &(st.clone() * &sp);
    let sin_phi = st * &cp + &(ct * &sp);
    let rhs = (f.first_order_rhs)(&d, &u, &cos_phi, &sin_phi, &varsigma, corrected);
    let xi1: Vec<Sym> = xi.0.iter().map(|x| x.coeff(Var::EPS, 1).unwrap_or_else(|| Sym::poisoned("ε in a denominator"))).collect();
    let xi0: Vec<Sym> = xi.0.iter().map(|x| x.coeff(Var::EPS, 0).unwrap_or_else(|| Sym::poisoned("ε in a denominator"))).collect();
    c.zero("O(1) part of −P B on the family", &xi0);
    c.zero("O(ε) part of −P B − right side", &diff(&Vec3([xi1[0].clone(), xi1[1].clone(), xi1[2].clone()]), &rhs));
    c.finish()
}

/// The data of section 5 that depend on A and β₀·Pβⱼ only, for any 2×2 A
/// (A = [[p, q], [w, r]], not necessarily symmetric) and any β₀·Pβ₁ = v₁,
/// β₀·Pβ₂ = v₂: a `Derived` whose P has these entries (β the axes). A
/// statement proved on it holds for every swimmer, whose A and β₀·Pβⱼ are
/// particular values.
fn a_level() -> Derived<Sym> {
    let (a11, a12, a21, a22) = (v(Var::P), v(Var::Q), v(Var::W), v(Var::R));
    // A = [[−P₁₂, P₁₁], [−P₂₂, P₂₁]]
    let z = int(0);
    let p = Mat3([[z.clone(), v(Var::V1), v(Var::V2)], [z.clone(), a12.clone(), -a11.clone()], [z.clone(), a22.clone(), -a21.clone()]]);
    let beta = [Vec3::basis(0, 0), Vec3::basis(1, 0), Vec3::basis(2, 0)];
    let no = |w: &str| Sym::poisoned(w);
    Derived {
        kind: MatrixKind::RotationalMobility,
        input: None,
        mobility: None,
        m22: Mat3::zeros(0),
        moment: beta[0].clone(),
        p,
        sigma1: no("σ₁ (statement about A only)"),
        sigma2: no("σ₂ (statement about A only)"),
        beta: beta.clone(),
        eta: [Vec3::zeros(0), Vec3::zeros(0), Vec3::zeros(0)],
        cos_iota: no("cos ι (statement about A only)"),
        sin_iota: no("sin ι (statement about A only)"),
        iota: no("ι"),
        zeta: no("ζ"),
        a_matrix: Mat2([[a11, a12], [a21, a22]]),
    }
}

/// The first-order equation ςτ̇⁽¹⁾β₀ + u̇⁽¹⁾ = −P(u⁽¹⁾ × β₀) − P n(φ) along
/// φ = a t + τ⁽⁰⁾ with u⁽¹⁾ of (smallpsi-u1) and τ⁽¹⁾ = τ̃₁ cos φ + τ̃₂ sin φ
/// (the claim's `FirstOrder` and `tau_tilde`), on [`a_level`]: β₁, β₂
/// components (`small-psi/u1`) and β₀ component (`small-psi/tau1`).
/// (β₁, β₂ components, β₀ component, (τ̃₁, τ̃₂)) of the first-order residual.
type FirstOrderResidual = (Vec<Sym>, Sym, (Sym, Sym));

fn first_order_residual(f: &Formulas, corrected_tau: bool) -> Result<FirstOrderResidual, String> {
    let d = a_level();
    let (a, varsigma) = (v(Var::A), v(Var::VARSIGMA));
    let fo = (f.first_order)(&d, &a, &varsigma).ok_or("a²I + A² singular")?;
    let uu = fo.u(&phi());
    let u = d.beta[1].scale(&uu[0]).axpy(&uu[1], &d.beta[2]);
    let dt = d_phi(&a);
    let du = derive_vec(&u, &dt);
    let (t1, t2) = (f.tau_tilde)(&d, &fo, corrected_tau);
    let tau1 = t1.clone() * &phi().cos() + &(t2.clone() * &phi().sin());
    let dtau = tau1.derive(&dt);
    let n = d.beta[1].scale(&phi().cos()).axpy(&(varsigma.clone() * &phi().sin()), &d.beta[2]);
    let lhs = d.beta[0].scale(&(varsigma.clone() * &dtau)).add(&du);
    let rhs = d.p.mul_vec(&u.cross(&d.beta[0])).neg().sub(&d.p.mul_vec(&n));
    let r = lhs.sub(&rhs);
    Ok((vec![r.0[1].clone(), r.0[2].clone()], r.0[0].clone(), (t1, t2)))
}

/// `small-psi/u1`: the printed u⁽¹⁾ solves the β₁, β₂ components of the
/// corrected first-order equation exactly, for every 2×2 A and a.
pub fn u1_small_psi(f: &Formulas) -> Outcome {
    let mut c = Checker::new();
    c.set_a_level();
    match first_order_residual(f, true) {
        Ok((plane, _, _)) => c.zero("u̇ + A u + A w (β₁, β₂ components)", &plane),
        Err(e) => return Outcome { failure: Some(e), ..Default::default() },
    }
    c.finish()
}

/// `small-psi/tau1` (printed: `corrected = false`): the β₀ component of the
/// first-order equation with τ⁽¹⁾ = τ̃₁ cos φ + τ̃₂ sin φ; the printed τ̃ are
/// exactly the negatives of the corrected ones.
pub fn tau1_small_psi(f: &Formulas, corrected: bool) -> Outcome {
    let mut c = Checker::new();
    c.set_a_level();
    match first_order_residual(f, corrected) {
        Ok((_, b0, (t1, t2))) => {
            c.zero("ςτ̇⁽¹⁾ + β₀·P(u × β₀) + β₀·P n (β₀ component)", &[b0]);
            if !corrected && let Ok((_, _, (c1, c2))) = first_order_residual(f, true) {
                c.zero("τ̃(printed) + τ̃(corrected)", &[t1 + &c1, t2 + &c2]);
            }
        }
        Err(e) => return Outcome { failure: Some(e), ..Default::default() },
    }
    c.finish()
}

/// The facts about a swimmer that the circle's formulas use, on the generic
/// swimmer: A is symmetric, σ₁σ₂ cos ι = det A,
/// β₁·PPᵀβ₁ + β₂·PPᵀβ₂ = tr A², σ₁² + σ₂² − (β₀·Pβ₁)² − (β₀·Pβ₂)² = tr A²,
/// β₂·Pβ₁ − β₁·Pβ₂ = tr A. The formulas of `centre` and
/// `radius_coefficients` depend on the swimmer only through these
/// combinations, A and β₀·Pβⱼ, so the circle is proved on [`a_symmetric`].
fn circle_lemmas(c: &mut Checker) {
    let d = generic();
    let am = &d.a_matrix;
    let tr2 = am.mul_mat(am).trace();
    let bp = |i: usize, j: usize| d.beta_p_beta(i, j);
    let pt = d.p.transpose();
    let (q1, q2) = (pt.mul_vec(&d.beta[1]), pt.mul_vec(&d.beta[2]));
    c.zero("A − Aᵀ (generic swimmer)", &[am.0[0][1].clone() - &am.0[1][0]]);
    c.zero("σ₁σ₂ cos ι − det A (generic swimmer)", &[d.sigma1.clone() * &d.sigma2 * &d.cos_iota - &am.det()]);
    c.zero("β₁·PPᵀβ₁ + β₂·PPᵀβ₂ − tr A² (generic swimmer)", &[q1.dot(&q1) + &q2.dot(&q2) - &tr2]);
    c.zero(
        "σ₁² + σ₂² − (β₀·Pβ₁)² − (β₀·Pβ₂)² − tr A² (generic swimmer)",
        &[d.sigma1.sqr() + &d.sigma2.sqr() - &bp(0, 1).sqr() - &bp(0, 2).sqr() - &tr2],
    );
    c.zero("β₂·Pβ₁ − β₁·Pβ₂ − tr A (generic swimmer)", &[bp(2, 1) - &bp(1, 2) - &am.trace()]);
}

/// Swimmer data with the symmetric A = [[p, q], [q, r]], β₀·Pβ₁ = v₁,
/// β₀·Pβ₂ = v₂ and σ₁ free, σ₂ = √(tr A² + v₁² + v₂² − σ₁²) and
/// cos ι = det A/(σ₁σ₂): the combinations of [`circle_lemmas`] take the
/// values every swimmer has, whatever its σ₁ (η, ι, ζ are not used and
/// poisoned). No scale is fixed: a formula that used σ₁ or σ₂ other than
/// through those combinations would keep σ₁ in the remainder.
fn a_symmetric() -> Derived<Sym> {
    let (p, q, r) = (v(Var::P), v(Var::Q), v(Var::R));
    let am = Mat2([[p.clone(), q.clone()], [q.clone(), r.clone()]]);
    let z = int(0);
    let pm = Mat3([[z.clone(), v(Var::V1), v(Var::V2)], [z.clone(), q.clone(), -p.clone()], [z, r, -q]]);
    let tr2 = am.mul_mat(&am).trace();
    let s1 = v(Var::SIGMA1);
    let s2 = (tr2 + &v(Var::V1).sqr() + &v(Var::V2).sqr() - &s1.sqr()).sqrt();
    let beta = [Vec3::basis(0, 0), Vec3::basis(1, 0), Vec3::basis(2, 0)];
    let no = |w: &str| Sym::poisoned(w);
    let nov = || Vec3([no("η"), no("η"), no("η")]);
    Derived {
        kind: MatrixKind::RotationalMobility,
        input: None,
        mobility: None,
        m22: Mat3::zeros(0),
        moment: beta[0].clone(),
        p: pm,
        cos_iota: am.det() / &(s1.clone() * &s2),
        sigma1: s1,
        sigma2: s2,
        beta,
        eta: [nov(), nov(), nov()],
        sin_iota: no("sin ι"),
        iota: no("ι"),
        zeta: no("ζ"),
        a_matrix: am,
    }
}

/// `small-psi/circle-centre` and `…/circle-radius` (printed or corrected):
/// the first-order curve Qᵀm⊥(φ) of `m_first` (the claim's own, from
/// `FirstOrder` of (smallpsi-u1)): its exact average over φ is the centre,
/// and |Qᵀm⊥ − centre|² is the radius² for every φ (corrected); the printed
/// centre and radius² differ from these at order ε (resp. ε²). Proved on
/// `a_symmetric` after `circle_lemmas` on the generic swimmer.
pub fn circle(f: &Formulas, centre_claim: bool, corrected: bool) -> Outcome {
    let mut c = Checker::new();
    circle_lemmas(&mut c);
    c.set_a_level();
    let d = a_symmetric();
    let (a, varsigma, e) = (v(Var::A), v(Var::VARSIGMA), v(Var::EPS));
    let Some(fo) = (f.first_order)(&d, &a, &varsigma) else {
        return Outcome { failure: Some("a²I + A² singular".into()), ..Default::default() };
    };
    let m = (f.m_first)(&fo, &phi(), &e);
    let (x, y) = (m.0[0].clone(), m.0[1].clone());
    let (Some(x0), Some(y0)) = (x.average(Var::C_PHI, Var::S_PHI), y.average(Var::C_PHI, Var::S_PHI)) else {
        return Outcome { failure: Some("average".into()), ..Default::default() };
    };
    let true_r2 = (x.clone() - &x0).sqr() + &(y.clone() - &y0).sqr();
    if centre_claim {
        let [cx, cy] = (f.centre)(&d, &a, &e, corrected);
        c.order("centre − ⟨Qᵀm⊥⟩_φ", &[cx - &x0, cy - &y0], Var::EPS, 2);
    } else {
        let r = (f.radius)(&d, &a, &varsigma, &e, corrected);
        if corrected {
            c.zero("|Qᵀm⊥ − ⟨Qᵀm⊥⟩|² − r² (every φ)", &[true_r2 - &r.sqr()]);
        } else {
            // r(printed) − r = O(ε²) ⇔ r(printed)² − r² = O(ε³) (both are O(ε))
            let Some(avg_r2) = true_r2.average(Var::C_PHI, Var::S_PHI) else {
                return Outcome { failure: Some("average".into()), ..Default::default() };
            };
            c.order("r(printed)² − ⟨|Qᵀm⊥ − centre|²⟩", &[r.sqr() - &avg_r2], Var::EPS, 3);
        }
    }
    c.finish()
}

// ------------------------------------------------------------ appendix A

/// `so3/…`: for any R⁽⁰⁾ ∈ SO(3) (generic rotation) and u⁽¹⁾, u⁽²⁾ (generic
/// vectors), the Taylor coefficients of the solution of R′ = [u×]R,
/// u = u⁽¹⁾ + 2εu⁽²⁾ + O(ε²), are R⁽¹⁾ = [u⁽¹⁾×]R⁽⁰⁾ (order ε⁰ of the ODE)
/// and R⁽²⁾ = ½([u⁽¹⁾×]R⁽¹⁾ + 2[u⁽²⁾×]R⁽⁰⁾) (order ε¹); the claim's
/// `so3::expansion` of `variant` is compared with R⁽⁰⁾ + εR⁽¹⁾ + ε²R⁽²⁾ to
/// O(ε³): the frame form and the corrected matrix form agree, the printed
/// matrix form is off at ε².
pub fn so3_expansion(f: &Formulas, variant: Variant) -> Outcome {
    let mut c = Checker::new();
    let r0 = cayley(&v(Var::P), &v(Var::Q), &v(Var::R));
    let u1 = vec_of([Var::U1, Var::U2, Var::U3]).cross_matrix();
    let u2 = vec_of([Var::V1, Var::V2, Var::V3]).cross_matrix();
    let e = v(Var::EPS);
    let r1 = u1.mul_mat(&r0);
    let r2 = u1.mul_mat(&r1).add(&u2.mul_mat(&r0).scale(&int(2))).scale(&Sym::frac(1, 2));
    let truth = r0.add(&r1.scale(&e)).add(&r2.scale(&(e.clone() * &e)));
    let formula = (f.so3_expansion)(variant, &r0, &vec_of([Var::U1, Var::U2, Var::U3]), &vec_of([Var::V1, Var::V2, Var::V3]), &e);
    // the ODE R′ − [u×]R at orders ε⁰, ε¹ on the truth
    let ode = r1.add(&r2.scale(&(int(2) * &e))).sub(&u1.add(&u2.scale(&(int(2) * &e))).mul_mat(&truth));
    c.order("R′ − [u×]R for R⁽¹⁾, R⁽²⁾", &entries(&ode), Var::EPS, 2);
    let orth = truth.transpose().mul_mat(&truth).sub(&Mat3::identity(0));
    c.order("RᵀR − I", &entries(&orth), Var::EPS, 3);
    c.order("expansion − (R⁽⁰⁾ + εR⁽¹⁾ + ε²R⁽²⁾)", &mat_diff(&formula, &truth), Var::EPS, 3);
    c.finish()
}

// ------------------------------------------------------------ section 3

/// e₃⁽⁰⁾(λ) of (deflambdalowa), λ the angle φ.
fn e3_low_a(d: &Derived<Sym>, p: &Params<Sym>) -> Vec3<Sym> {
    let l = phi();
    d.beta[0].scale(&p.cos_psi).add(&d.beta[1].scale(&l.cos()).add(&d.beta[2].scale(&l.sin())).scale(&p.sin_psi))
}

/// `low-a/pb1`: the claim's `pb1_formula` (solvepb1lowa), evaluated on the
/// generic swimmer with ι, ζ its registered angles and λ the angle φ, is
/// orthogonal to η₀ (as every P x is: Pᵀη₀ = 0) and solves
/// (lowafourthagain) P B⁽¹⁾ × β₀ = e₃⁽⁰⁾ × β₀; the solution is unique because
/// two differ by a multiple of β₀ and β₀·η₀ = cos ι ≠ 0.
pub fn pb1(f: &Formulas) -> Outcome {
    let mut c = Checker::new();
    let d = generic();
    let p = params();
    let pb = (f.pb1_formula)(&d, &p, &phi());
    c.zero("η₀·P B⁽¹⁾", &[d.eta[0].dot(&pb)]);
    c.zero("P B⁽¹⁾ × β₀ − e₃⁽⁰⁾ × β₀", &diff(&pb.cross(&d.beta[0]), &e3_low_a(&d, &p).cross(&d.beta[0])));
    c.finish()
}

/// `low-a/lambda-ode`: with the claim's `pb1_formula` for P B⁽¹⁾ and its
/// rate dλ/dT = `lambda_rate`(`c_k`, ζ, λ) = c − k sin(λ − ζ) (the rate
/// `lambda_solution` integrates), de₃⁽⁰⁾/dT = −(P B⁽¹⁾) × e₃⁽⁰⁾ (the third equation of (sysla),
/// P B⁽⁰⁾ = Pβ₀ = 0) holds on the cone (deflambdalowa), and e₃·β₀ = cos ψ.
pub fn lambda_ode(f: &Formulas) -> Outcome {
    let mut c = Checker::new();
    let d = generic();
    let p = params();
    let pb = (f.pb1_formula)(&d, &p, &phi());
    let e3 = e3_low_a(&d, &p);
    let (cc, k) = (f.c_k)(&d, &p);
    let rate = (f.lambda_rate)(&cc, &k, &d.zeta, &phi());
    let de3 = derive_vec(&e3, &d_phi(&rate));
    c.zero("de₃/dT + (P B⁽¹⁾) × e₃", &diff(&de3, &pb.cross(&e3).neg()));
    c.zero("e₃·β₀ − cos ψ", &[e3.dot(&d.beta[0]) - &p.cos_psi]);
    c.finish()
}

/// `low-a/equilibrium`: the claim's `equilibrium_lambdas` (sec-lowa),
/// λ± = ζ + π/2 ± α, α = arccos(cos ψ cos ι/(sin ψ sin ι)) (α a registered
/// angle with cos α the argument and sin α = √(1 − cos²α) ≥ 0, π/2 exact),
/// are zeros of the claim's rate `lambda_rate`(`c_k`) = cos ψ − sin ψ tan ι
/// sin(λ − ζ), and the rate's λ-derivative there is ±k sin α (k = sin ψ tan ι):
/// with k ≥ 0 and sin α ≥ 0, λ₋ is stable and λ₊ unstable.
pub fn low_a_equilibrium(f: &Formulas) -> Outcome {
    let mut c = Checker::new();
    let d = generic();
    let p = params();
    let (lm, lp) = (f.equilibrium_lambdas)(&d, &p);
    let (cc, k) = (f.c_k)(&d, &p);
    let rate = |l: &Sym| (f.lambda_rate)(&cc, &k, &d.zeta, l);
    c.zero("lambda_rate(λ₋), lambda_rate(λ₊)", &[rate(&lm), rate(&lp)]);
    // d/dλ [c − k sin(λ − ζ)] = −k cos(λ − ζ); sin α from the registered angle
    let alpha = (p.cos_psi.clone() * &d.cos_iota / &(p.sin_psi.clone() * &d.sin_iota)).acos();
    let sa = alpha.sin();
    let slope = |l: &Sym| -(k.clone() * &(l.clone() - &d.zeta).cos());
    c.zero("rate′(λ₋) + k sin α, rate′(λ₊) − k sin α", &[slope(&lm) + &(k.clone() * &sa), slope(&lp) - &(k.clone() * &sa)]);
    c.finish()
}

/// `low-a/period`: the claim's `period_formula` (periodlowa),
/// T_Q = 2π cos ι/(a√(cos(ι + ψ) cos(ι − ψ))) (π and the angles ι ± ψ exact),
/// is 2π/(a s), s = √(c² − k²), (c, k) of `c_k`: (a T_Q/2π)² (c² − k²) = 1.
/// That 2π/s is the period of dλ/dT = c − k sin(λ − ζ) for |c| > k: with
/// t = tan(μ/2), μ = λ − ζ, F = (2/s) atan((c t − k)/s) has
/// dF/dμ = c(1 + t²)/(s²(1 + w²)), w = (ct − k)/s, which is 1/(c − k sin μ)
/// iff c(c(1 + t²) − 2kt) = s²(1 + w²) (checked, t a free symbol), and F
/// increases by 2π/s as μ runs over a period (atan runs over (−π/2, π/2)
/// once per branch of tan(μ/2): the analysis, not checked by the algebra).
pub fn low_a_period(f: &Formulas) -> Outcome {
    let mut c = Checker::new();
    let d = generic();
    let p = params();
    let tq = (f.period_formula)(&d, &p);
    let (cc, k) = (f.c_k)(&d, &p);
    let two_pi = Sym::var(Var::HALF_PI) * &int(4);
    let s2 = cc.sqr() - &k.sqr();
    let x = p.a.clone() * &tq / &two_pi;
    c.zero("(a T_Q/2π)² (c² − k²) − 1", &[x.sqr() * &s2 - &int(1)]);
    let t = v(Var::U3);
    let w2 = (cc.clone() * &t - &k).sqr() / &s2;
    c.zero("c(c(1 + t²) − 2kt) − s²(1 + w²)", &[cc.clone() * &(cc.clone() * &(int(1) + &t.sqr()) - &(int(2) * &k * &t)) - &(s2.clone() * &(int(1) + &w2))]);
    c.finish()
}

/// σ₂ of the generic swimmer, for the tests.
pub fn sigma2() -> Sym {
    swimmer::sigma2()
}

mod second_order;
pub use second_order::{magnetic_frame, second_order_eq};
