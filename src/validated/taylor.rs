//! A validated Taylor integrator for (sysQ) on the columns c₁ = Q e₁,
//! c₃ = Q e₃, with a Lohner-type representation of the set of states.
//!
//! **Coefficients.** With w = W₁ c₁ + W₃ c₃ + a c₃ (W₁ = −sin ψ P,
//! W₃ = −cos ψ P; the term a c₃ kept apart as in
//! [`crate::dynamics::taylor_q`]), the normalised Taylor coefficients obey
//! cⱼ⁽ᵏ⁺¹⁾ = 1/(k+1) Σᵢ w⁽ⁱ⁾ × cⱼ⁽ᵏ⁻ⁱ⁾. The same recurrence runs on balls
//! ([`Ball`], the point trajectory at the working precision) and on dual
//! numbers over `f64` balls ([`Dual`], the first variational equation by
//! forward differentiation: the coefficients of V(t) = ∂x(t)/∂x(0)·V(0)).
//!
//! **One step** from a set x ∈ x̂ + C r (x̂ a point, C a point matrix, r a
//! ball vector) over \[0, h\]:
//!
//! 1. *a-priori enclosure* (high-order enclosure test, Corliss & Rihm): a
//!    box B with Σ_{k≤q} \[X\]⁽ᵏ⁾ Tᵏ + T^{q+1} x⁽q+1⁾(B) ⊆ int B, T = \[0, h\],
//!    so every solution from \[X\] stays in B on \[0, h\];
//! 2. *variational a-priori enclosure*: the same test for V̇ = Df(x) V,
//!    V(0) = I, with B fixed, giving 𝒱 and V⁽q+1⁾(B, 𝒱);
//! 3. *point part*: φ_h(x̂) ∈ Σ_{k≤p} x̂⁽ᵏ⁾ hᵏ + h^{p+1} x⁽ᵖ⁺¹⁾(B) (Lagrange
//!    remainder, the coefficient evaluated over B);
//! 4. *derivative*: Dφ_h(\[X\]) ⊆ Σ_{k≤q} V⁽ᵏ⁾(\[X\], I) hᵏ
//!    + h^{q+1} V⁽q+1⁾(B, 𝒱), in `f64` balls;
//! 5. *Lohner update* (mean value theorem, φ_h(x) = φ_h(x̂) + Dφ_h(ξ)(x − x̂)):
//!    with A = \[J\] C, C' the orthonormalised mid(A) (Gram–Schmidt, columns
//!    sorted by their share of the set), x̂' = mid(φ_h(x̂)), s = φ_h(x̂) − x̂'
//!    and \[C'⁻¹\] enclosed by a Neumann series,
//!    r' = (\[C'⁻¹\] A) r + \[C'⁻¹\] s.
//!
//! The rotation of the box into the axes of C' keeps the wrapping effect
//! from growing exponentially; the point part alone runs at the working
//! precision, the matrices in `f64` balls (their widths multiply r, which is
//! as small as the rounding of x̂).
//!
//! Optionally the set carries the derivative with respect to the section
//! coordinates, V = V̂ + C R (6×2), updated as V' = \[J\] V̂ + A R: the C¹
//! part, for the derivative of the Poincaré map.
//!
//! With the environment variable `MAGSWIM_PROOF_TRACE` set, every step size
//! tried and the reason it was shortened go to stderr.

use super::dual::Dual;
pub use super::recurrence::coefficients;
use super::interval::{B64, Ball, Mid, add_up, down, mul_up, up};
use super::ProofError;

/// (sysQ) on (c₁, c₃) with ball coefficients at precision `M`, and in `f64`
/// balls for the variational parts.
#[derive(Clone, Debug)]
pub struct Field<M> {
    /// −sin ψ P.
    pub w1: [[Ball<M>; 3]; 3],
    /// −cos ψ P.
    pub w3: [[Ball<M>; 3]; 3],
    /// a.
    pub a: Ball<M>,
    /// The same in `f64` balls.
    pub w1_64: [[B64; 3]; 3],
    /// The same in `f64` balls.
    pub w3_64: [[B64; 3]; 3],
    /// The same in `f64` balls.
    pub a_64: B64,
    /// Working precision.
    pub prec: u32,
}

impl<M: Mid> Field<M> {
    /// From enclosures of P, a, sin ψ, cos ψ.
    pub fn new(p: &[[Ball<M>; 3]; 3], a: &Ball<M>, sin_psi: &Ball<M>, cos_psi: &Ball<M>) -> Self {
        let w1: [[Ball<M>; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| p[i][j].mul(sin_psi).neg()));
        let w3: [[Ball<M>; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| p[i][j].mul(cos_psi).neg()));
        let to64 = |w: &[[Ball<M>; 3]; 3]| -> [[B64; 3]; 3] { std::array::from_fn(|i| std::array::from_fn(|j| w[i][j].to_b64())) };
        Field { w1_64: to64(&w1), w3_64: to64(&w3), a_64: a.to_b64(), w1, w3, a: a.clone(), prec: a.prec() }
    }
}

/// The point coefficients x̂⁽⁰⁾ … x̂⁽ᵒʳᵈᵉʳ⁾ of a step: at MPFR precisions by
/// the fixed-point kernel with rigorous radii ([`super::fixed_ball`]), when
/// the data are in its range; otherwise (and in `f64`) by the ball
/// recurrence [`coefficients`]. Both are enclosures of the same
/// coefficients.
pub fn point_coefficients<M: Mid>(field: &Field<M>, x: &[Ball<M>; 6], order: usize) -> Vec<[Ball<M>; 6]> {
    use std::any::Any;
    let fast = || -> Option<Vec<[Ball<M>; 6]>> {
        let f = (field as &dyn Any).downcast_ref::<Field<rug::Float>>()?;
        let x0 = (x as &dyn Any).downcast_ref::<[Ball<rug::Float>; 6]>()?;
        let out: Box<dyn Any> = Box::new(super::fixed_ball::point_coefficients(&f.w1, &f.w3, &f.a, x0, order)?);
        out.downcast::<Vec<[Ball<M>; 6]>>().ok().map(|b| *b)
    };
    fast().unwrap_or_else(|| coefficients(&field.w1, &field.w3, &field.a, x, order))
}

/// f(x) = (w × c₁, w × c₃) over `f64` balls.
pub fn rhs64<M: Mid>(field: &Field<M>, x: &[B64; 6]) -> [B64; 6] {
    coefficients(&field.w1_64, &field.w3_64, &field.a_64, x, 1)[1].clone()
}

fn duals_of(x: &[B64; 6], seeds: &[[B64; 6]; 6]) -> [Dual; 6] {
    // seeds[j][i] = ∂x_j/∂(seed i)
    std::array::from_fn(|j| Dual { v: x[j].clone(), g: seeds[j].clone() })
}

fn dual_consts<M: Mid>(field: &Field<M>) -> ([[Dual; 3]; 3], [[Dual; 3]; 3], Dual) {
    let d = |w: &[[B64; 3]; 3]| -> [[Dual; 3]; 3] { std::array::from_fn(|i| std::array::from_fn(|j| Dual::constant(w[i][j].clone()))) };
    (d(&field.w1_64), d(&field.w3_64), Dual::constant(field.a_64.clone()))
}

/// The identity as seeds.
pub fn identity_seeds() -> [[B64; 6]; 6] {
    std::array::from_fn(|j| std::array::from_fn(|i| B64::exact(if i == j { 1.0 } else { 0.0 }, 53)))
}

/// Variational coefficients over a box with given seeds, up to `order`.
pub fn dual_coefficients<M: Mid>(field: &Field<M>, x: &[B64; 6], seeds: &[[B64; 6]; 6], order: usize) -> Vec<[Dual; 6]> {
    let (w1, w3, a) = dual_consts(field);
    coefficients(&w1, &w3, &a, &duals_of(x, seeds), order)
}

/// Df over a box: Df\[j\]\[i\] = ∂f_j/∂x_i.
pub fn jacobian64<M: Mid>(field: &Field<M>, x: &[B64; 6]) -> [[B64; 6]; 6] {
    let c = dual_coefficients(field, x, &identity_seeds(), 1);
    std::array::from_fn(|j| c[1][j].g.clone())
}

fn horner<M: Mid>(c: &[[Ball<M>; 6]], s: &Ball<M>) -> [Ball<M>; 6] {
    let n = c.len();
    let mut acc = c[n - 1].clone();
    for k in (0..n - 1).rev() {
        acc = std::array::from_fn(|j| acc[j].mul(s).add(&c[k][j]));
    }
    acc
}

fn powi<M: Mid>(s: &Ball<M>, n: usize) -> Ball<M> {
    let mut r = s.cst(1.0);
    let mut b = s.clone();
    let mut e = n;
    while e > 0 {
        if e & 1 == 1 {
            r = r.mul(&b);
        }
        b = b.sqr();
        e >>= 1;
    }
    r
}

/// 6×6 times 6-vector, balls.
pub fn matvec(a: &[[B64; 6]; 6], x: &[B64; 6]) -> [B64; 6] {
    std::array::from_fn(|i| {
        let mut s = B64::exact(0.0, 53);
        for j in 0..6 {
            s = s.add(&a[i][j].mul(&x[j]));
        }
        s
    })
}
/// Point matrix times ball vector.
pub fn pmatvec(a: &[[f64; 6]; 6], x: &[B64; 6]) -> [B64; 6] {
    std::array::from_fn(|i| {
        let mut s = B64::exact(0.0, 53);
        for j in 0..6 {
            s = s.add(&x[j].mul_f64(a[i][j]));
        }
        s
    })
}
/// Ball matrix times point matrix.
pub fn matpmat(a: &[[B64; 6]; 6], c: &[[f64; 6]; 6]) -> [[B64; 6]; 6] {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let mut s = B64::exact(0.0, 53);
            for k in 0..6 {
                s = s.add(&a[i][k].mul_f64(c[k][j]));
            }
            s
        })
    })
}
fn matmat<const N: usize>(a: &[[B64; 6]; 6], b: &[[B64; N]; 6]) -> [[B64; N]; 6] {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let mut s = B64::exact(0.0, 53);
            for k in 0..6 {
                s = s.add(&a[i][k].mul(&b[k][j]));
            }
            s
        })
    })
}

/// A set of states x̂ + C r, optionally with V = V̂ + C R.
#[derive(Clone, Debug)]
pub struct LohnerSet<M> {
    /// The reference point x̂ (a point: radius 0).
    pub x: [Ball<M>; 6],
    /// The point matrix C.
    pub c: [[f64; 6]; 6],
    /// The ball vector r.
    pub r: [B64; 6],
    /// The C¹ part.
    pub v: Option<VarSet>,
}

/// V = V̂ + C R: the derivative of the state with respect to the two
/// section coordinates.
#[derive(Clone, Debug)]
pub struct VarSet {
    /// V̂ (6×2).
    pub vhat: [[f64; 2]; 6],
    /// R (6×2).
    pub rr: [[B64; 2]; 6],
}

impl<M: Mid> LohnerSet<M> {
    /// A box \[X\] as a set: x̂ = mid, C = I, r = the radii.
    pub fn from_box(x: &[Ball<M>; 6]) -> Self {
        let mut c = [[0.0; 6]; 6];
        for (i, row) in c.iter_mut().enumerate() {
            row[i] = 1.0;
        }
        LohnerSet { x: std::array::from_fn(|i| x[i].point()), c, r: std::array::from_fn(|i| B64::new(0.0, x[i].r)), v: None }
    }
    /// The box enclosure in `f64` balls.
    pub fn hull64(&self) -> [B64; 6] {
        let cr = pmatvec(&self.c, &self.r);
        std::array::from_fn(|i| self.x[i].to_b64().add(&cr[i]))
    }
    /// The box enclosure at the working precision.
    pub fn hull(&self) -> [Ball<M>; 6] {
        let cr = pmatvec(&self.c, &self.r);
        let p = self.x[0].prec();
        std::array::from_fn(|i| self.x[i].add(&Ball::from_b64(&cr[i], p)))
    }
    /// V = V̂ + C R as a ball matrix.
    pub fn v_hull(&self) -> Option<[[B64; 2]; 6]> {
        let v = self.v.as_ref()?;
        Some(std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                let mut s = B64::exact(v.vhat[i][j], 53);
                for k in 0..6 {
                    s = s.add(&v.rr[k][j].mul_f64(self.c[i][k]));
                }
                s
            })
        }))
    }
}

/// Everything one step computed, to evaluate the set at any s ∈ \[0, h\].
#[derive(Clone, Debug)]
pub struct StepData<M> {
    /// Step.
    pub h: f64,
    /// Point coefficients x̂⁽⁰⁾ … x̂⁽ᵖ⁾.
    pub cx: Vec<[Ball<M>; 6]>,
    /// x⁽ᵖ⁺¹⁾(B).
    pub remc: [B64; 6],
    /// ∂x⁽ᵏ⁾/∂x(0) over \[X\], k ≤ q: jc\[k\]\[j\]\[i\].
    pub jc: Vec<[[B64; 6]; 6]>,
    /// V⁽q+1⁾(B, 𝒱).
    pub remv: [[B64; 6]; 6],
    /// The a-priori enclosure B.
    pub b: [B64; 6],
    /// f(B).
    pub fb: [B64; 6],
}

impl<M: Mid> StepData<M> {
    /// An enclosure of φ_s(x̂), s ∈ \[0, h\].
    pub fn point_at(&self, s: &Ball<M>) -> [Ball<M>; 6] {
        let p = self.cx.len() - 1;
        let y = horner(&self.cx, s);
        let sp = powi(s, p + 1);
        let prec = s.prec();
        std::array::from_fn(|j| y[j].add(&sp.mul(&Ball::from_b64(&self.remc[j], prec))))
    }
    /// An enclosure of Dφ_s over the set, s ∈ \[0, h\].
    pub fn jac_at(&self, s: &B64) -> [[B64; 6]; 6] {
        let q = self.jc.len() - 1;
        let mut acc = self.jc[q].clone();
        for k in (0..q).rev() {
            acc = std::array::from_fn(|j| std::array::from_fn(|i| acc[j][i].mul(s).add(&self.jc[k][j][i])));
        }
        let sq = powi(s, q + 1);
        std::array::from_fn(|j| std::array::from_fn(|i| acc[j][i].add(&sq.mul(&self.remv[j][i]))))
    }
    /// An enclosure of the set at time s: φ_s(x̂) + Dφ_s(\[X\]) C r.
    pub fn set_at(&self, set: &LohnerSet<M>, s: &Ball<M>) -> [Ball<M>; 6] {
        let y = self.point_at(s);
        let cr = pmatvec(&set.c, &set.r);
        let jcr = matvec(&self.jac_at(&s.to_b64()), &cr);
        let prec = s.prec();
        std::array::from_fn(|j| y[j].add(&Ball::from_b64(&jcr[j], prec)))
    }
}

/// Orders and tolerances of the integrator.
#[derive(Clone, Debug)]
pub struct StepOptions {
    /// Order p of the point part.
    pub order: usize,
    /// Order q of the derivative part.
    pub var_order: usize,
    /// Local truncation target ε (absolute, for components of size ≤ 1).
    pub eps: f64,
    /// Largest step.
    pub h_max: f64,
}

impl StepOptions {
    /// Jorba's order for ε = 2^(−prec): p = ⌈−ln ε / 2⌉ + 1; q from f64.
    pub fn for_precision(prec: u32) -> Self {
        let ln_eps = -(prec as f64) * std::f64::consts::LN_2;
        let order = ((-ln_eps / 2.0).ceil() as usize) + 1;
        let var_order = order.min(24);
        StepOptions { order, var_order, eps: (ln_eps).exp().max(1e-300), h_max: 1e4 }
    }
}

/// Smallest step: 2⁻²⁴ (steps are multiples of it, so that times add exactly).
pub const H_QUANTUM: f64 = 1.0 / 16_777_216.0;

fn quantise(h: f64) -> f64 {
    (h / H_QUANTUM).floor() * H_QUANTUM
}

/// The step size the point coefficients suggest (Jorba–Zou rule).
pub fn suggest_step<M: Mid>(cx: &[[Ball<M>; 6]], opts: &StepOptions) -> f64 {
    let p = cx.len() - 1;
    let norm = |k: usize| cx[k].iter().map(|b| b.m.to_f64().abs()).fold(0.0, f64::max);
    let mut h = opts.h_max;
    for k in [p - 1, p] {
        let n = norm(k);
        if n > 0.0 {
            h = h.min((opts.eps / n).powf(1.0 / k as f64));
        }
    }
    0.9 * h
}

/// Horner over the interval T = \[0, h\] = ⟨h/2, h/2⟩ of ball polynomials.
fn horner_interval(c: &[[B64; 6]], t: &B64) -> [B64; 6] {
    let n = c.len();
    let mut acc = c[n - 1].clone();
    for k in (0..n - 1).rev() {
        acc = std::array::from_fn(|j| acc[j].mul(t).add(&c[k][j]));
    }
    acc
}

/// A-priori enclosure by the high-order enclosure test (Corliss & Rihm
/// 1996; Nedialkov, Jackson & Corliss 1999): if
/// Σ_{k≤q} \[X\]⁽ᵏ⁾ T^k + T^{q+1} x⁽q+1⁾(B) ⊆ int B for T = \[0, h\], every
/// solution from \[X\] stays in B on \[0, h\] (and in the left-hand side).
/// `xk` are the coefficients over \[X\] up to q.
pub fn a_priori<M: Mid>(field: &Field<M>, xk: &[[B64; 6]], h: f64) -> Option<[B64; 6]> {
    let q = xk.len() - 1;
    let t = B64::new(0.5 * h, 0.5 * h);
    let poly = horner_interval(xk, &t);
    let tq = powi(&t, q + 1);
    let mut b: [B64; 6] = std::array::from_fn(|i| B64::new(poly[i].m, add_up(mul_up(poly[i].r, 1.25), 1e-12 * poly[i].m.abs() + 1e-300)));
    for _ in 0..12 {
        let c = coefficients(&field.w1_64, &field.w3_64, &field.a_64, &b, q + 1);
        let cand: [B64; 6] = std::array::from_fn(|i| poly[i].add(&tq.mul(&c[q + 1][i])));
        if (0..6).all(|i| cand[i].interior_of(&b[i])) {
            return Some(cand);
        }
        b = std::array::from_fn(|i| {
            let hh = b[i].hull(&cand[i]);
            B64::new(hh.m, add_up(mul_up(hh.r, 1.5), 1e-300))
        });
    }
    None
}

/// The same test for the variational equation V̇ = Df(x) V, V(0) = I, with
/// B fixed: returns 𝒱 and V⁽q+1⁾(B, 𝒱).
fn a_priori_var<M: Mid>(
    field: &Field<M>,
    jc: &[[[B64; 6]; 6]],
    b: &[B64; 6],
    h: f64,
) -> Option<[[B64; 6]; 6]> {
    let q = jc.len() - 1;
    let t = B64::new(0.5 * h, 0.5 * h);
    let n = jc.len();
    let mut poly = jc[n - 1].clone();
    for k in (0..n - 1).rev() {
        poly = std::array::from_fn(|j| std::array::from_fn(|i| poly[j][i].mul(&t).add(&jc[k][j][i])));
    }
    let tq = powi(&t, q + 1);
    let mut v: [[B64; 6]; 6] =
        std::array::from_fn(|j| std::array::from_fn(|i| B64::new(poly[j][i].m, add_up(mul_up(poly[j][i].r, 1.25), 1e-12))));
    for _ in 0..12 {
        let d = dual_coefficients(field, b, &v, q + 1);
        let remv: [[B64; 6]; 6] = std::array::from_fn(|j| d[q + 1][j].g.clone());
        let cand: [[B64; 6]; 6] = std::array::from_fn(|j| std::array::from_fn(|i| poly[j][i].add(&tq.mul(&remv[j][i]))));
        if (0..6).all(|j| (0..6).all(|i| cand[j][i].interior_of(&v[j][i]))) {
            return Some(remv);
        }
        v = std::array::from_fn(|j| {
            std::array::from_fn(|i| {
                let hh = v[j][i].hull(&cand[j][i]);
                B64::new(hh.m, add_up(mul_up(hh.r, 1.5), 1e-300))
            })
        });
    }
    None
}

/// One validated step of size ≈ `h_try` (reduced until the enclosures
/// close and the remainders are within their targets). Returns the step
/// data; the set is advanced by [`advance`].
pub fn step_data<M: Mid>(
    field: &Field<M>,
    set: &LohnerSet<M>,
    h_try: f64,
    opts: &StepOptions,
) -> Result<StepData<M>, ProofError> {
    let cx = point_coefficients(field, &set.x, opts.order);
    step_data_with(field, set, cx, h_try, opts, false)
}

/// As [`step_data`], with the point coefficients already computed; with
/// `exact`, the step `h_try` itself (shortened, when it must be, by factors
/// below 1 but not to a multiple of [`H_QUANTUM`]): the last step to a time
/// that is not a multiple of the quantum.
pub fn step_data_with<M: Mid>(
    field: &Field<M>,
    set: &LohnerSet<M>,
    cx: Vec<[Ball<M>; 6]>,
    h_try: f64,
    opts: &StepOptions,
    exact: bool,
) -> Result<StepData<M>, ProofError> {
    let x64 = set.hull64();
    let quantise = |h: f64| if exact { h } else { quantise(h) };
    let min_h = if exact { 0.0 } else { H_QUANTUM };
    let mut h = quantise(h_try);
    let p = opts.order;
    let q = opts.var_order;
    // coefficients of the set and of V over [X], independent of h
    let dx = dual_coefficients(field, &x64, &identity_seeds(), q);
    let xk: Vec<[B64; 6]> = dx.iter().map(|c| std::array::from_fn(|j| c[j].v.clone())).collect();
    let jc: Vec<[[B64; 6]; 6]> = dx.iter().map(|c| std::array::from_fn(|j| c[j].g.clone())).collect();
    let mut why = "the a-priori enclosure does not close";
    let trace = std::env::var_os("MAGSWIM_PROOF_TRACE").is_some();
    for _ in 0..40 {
        if trace {
            eprintln!("  try h = {h:.4e} (after: {why})");
        }
        if h < min_h || !(h > 0.0) {
            break;
        }
        let Some(b) = a_priori(field, &xk, h) else {
            why = "the a-priori enclosure does not close";
            h = quantise(h * 0.7);
            continue;
        };
        let Some(remv) = a_priori_var(field, &jc, &b, h) else {
            why = "the a-priori enclosure of the variational equation does not close";
            h = quantise(h * 0.7);
            continue;
        };
        let remc: [B64; 6] = coefficients(&field.w1_64, &field.w3_64, &field.a_64, &b, p + 1)[p + 1].clone();
        // the remainders within their targets, else a shorter step
        let hp = B64::exact(h, 53);
        let hp1 = powi(&hp, p + 1);
        let rem = remc.iter().map(|c| hp1.mul(c).mag()).fold(0.0, f64::max);
        let hq1 = powi(&hp, q + 1);
        let remj = remv.iter().flatten().map(|c| hq1.mul(c).mag()).fold(0.0, f64::max);
        if !(rem <= 16.0 * opts.eps) || !(remj <= crate::tolerances::PROOF_JACOBIAN_REMAINDER) {
            why = "the Lagrange remainder is above its target";
            let ratio = if rem > 0.0 && rem.is_finite() { (opts.eps / rem).powf(1.0 / (p + 1) as f64) } else { 0.5 };
            h = quantise(h * ratio.clamp(0.3, 0.9));
            continue;
        }
        let fb = rhs64(field, &b);
        let d = StepData { h, cx, remc, jc, remv, b, fb };
        // the Jacobian's own width (cancellation in its series) bounded
        let j = d.jac_at(&B64::exact(h, 53));
        let jw = j.iter().flatten().map(|e| e.r).fold(0.0, f64::max);
        let jm = j.iter().flatten().map(|e| e.mag()).fold(1.0, f64::max);
        let set_rad = x64.iter().map(|b| b.r).fold(0.0, f64::max);
        if !(jw <= (crate::tolerances::PROOF_JACOBIAN_WIDTH + 1e3 * set_rad) * jm) {
            why = "the enclosure of the Jacobian is too wide";
            let h = quantise(h * 0.5);
            if h < min_h || !(h > 0.0) {
                return Err(ProofError::StepFailed(format!("no step size works: {why}")));
            }
            return step_data_with(field, set, d.cx, h, opts, exact);
        }
        return Ok(d);
    }
    Err(ProofError::StepFailed(format!("no step size works (last tried h = {h:.3e}): {why}; the set is too wide or the precision too low")))
}

/// Orthonormalises the columns of `a` (modified Gram–Schmidt), in the order
/// of decreasing `weight`; a degenerate column is replaced by a unit vector.
fn orthonormal(a: &[[f64; 6]; 6], weight: &[f64; 6]) -> [[f64; 6]; 6] {
    let mut order: Vec<usize> = (0..6).collect();
    order.sort_by(|&i, &j| weight[j].partial_cmp(&weight[i]).unwrap_or(std::cmp::Ordering::Equal));
    let mut q = [[0.0; 6]; 6];
    let mut cols: Vec<[f64; 6]> = Vec::new();
    for &j in &order {
        let mut v: [f64; 6] = std::array::from_fn(|i| a[i][j]);
        let mut done = false;
        for attempt in 0..7 {
            for u in &cols {
                let d: f64 = (0..6).map(|i| u[i] * v[i]).sum();
                for i in 0..6 {
                    v[i] -= d * u[i];
                }
            }
            let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
            if n > 1e-10 && n.is_finite() {
                for x in v.iter_mut() {
                    *x /= n;
                }
                // a second pass for orthogonality
                for u in &cols {
                    let d: f64 = (0..6).map(|i| u[i] * v[i]).sum();
                    for i in 0..6 {
                        v[i] -= d * u[i];
                    }
                }
                let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
                for x in v.iter_mut() {
                    *x /= n;
                }
                done = true;
                break;
            }
            v = [0.0; 6];
            v[(j + attempt) % 6] = 1.0;
        }
        if !done {
            v = [0.0; 6];
            v[j] = 1.0;
        }
        cols.push(v);
    }
    for (k, u) in cols.iter().enumerate() {
        for i in 0..6 {
            q[i][k] = u[i];
        }
    }
    q
}

/// An enclosure of C⁻¹ for a nearly orthogonal point matrix C: with
/// E = I − CᵀC, δ = ‖E‖∞ < 1, C⁻¹ = (CᵀC)⁻¹Cᵀ ∈ Cᵀ ± δ/(1−δ)‖Cᵀ‖∞.
fn inverse_enclosure(c: &[[f64; 6]; 6]) -> Result<[[B64; 6]; 6], ProofError> {
    let ct: [[f64; 6]; 6] = std::array::from_fn(|i| std::array::from_fn(|j| c[j][i]));
    let ctb: [[B64; 6]; 6] = std::array::from_fn(|i| std::array::from_fn(|j| B64::exact(ct[i][j], 53)));
    let ctc = matpmat(&ctb, c);
    let mut delta: f64 = 0.0;
    for i in 0..6 {
        let mut s = 0.0;
        for j in 0..6 {
            let e = B64::exact(if i == j { 1.0 } else { 0.0 }, 53).sub(&ctc[i][j]);
            s = add_up(s, e.mag());
        }
        delta = delta.max(s);
    }
    let nct = ct.iter().map(|row| row.iter().fold(0.0, |s, x| add_up(s, x.abs()))).fold(0.0, f64::max);
    if !(delta < 0.5) {
        return Err(ProofError::StepFailed(format!("the Lohner basis lost orthogonality (‖I − CᵀC‖ = {delta:.2e})")));
    }
    let rad = up(mul_up(delta, nct) / down(1.0 - delta));
    Ok(std::array::from_fn(|i| std::array::from_fn(|j| B64::new(ct[i][j], rad))))
}

/// Advances the set by the step: the Lohner update.
pub fn advance<M: Mid>(set: &LohnerSet<M>, d: &StepData<M>) -> Result<LohnerSet<M>, ProofError> {
    let prec = set.x[0].prec();
    let hb = Ball::<M>::exact(d.h, prec);
    let y = d.point_at(&hb);
    let j = d.jac_at(&B64::exact(d.h, 53));
    let a = matpmat(&j, &set.c);
    let amid: [[f64; 6]; 6] = std::array::from_fn(|i| std::array::from_fn(|k| a[i][k].m));
    let weight: [f64; 6] = std::array::from_fn(|k| {
        let n = (0..6).map(|i| amid[i][k] * amid[i][k]).sum::<f64>().sqrt();
        n * set.r[k].mag()
    });
    let c2 = orthonormal(&amid, &weight);
    let cinv = inverse_enclosure(&c2)?;
    let s: [B64; 6] = std::array::from_fn(|i| B64::new(0.0, y[i].r));
    let m = matmat(&cinv, &a);
    let r1 = matvec(&m, &set.r);
    let r2 = matvec(&cinv, &s);
    let r: [B64; 6] = std::array::from_fn(|i| r1[i].add(&r2[i]));
    let x: [Ball<M>; 6] = std::array::from_fn(|i| y[i].point());
    let v = match &set.v {
        None => None,
        Some(v) => {
            let vh: [[B64; 2]; 6] = std::array::from_fn(|i| std::array::from_fn(|k| B64::exact(v.vhat[i][k], 53)));
            let w = matmat(&j, &vh);
            let vhat: [[f64; 2]; 6] = std::array::from_fn(|i| std::array::from_fn(|k| w[i][k].m));
            let sv: [[B64; 2]; 6] = std::array::from_fn(|i| std::array::from_fn(|k| B64::new(0.0, w[i][k].r)));
            let ra = matmat(&m, &v.rr);
            let rb = matmat(&cinv, &sv);
            let rr: [[B64; 2]; 6] = std::array::from_fn(|i| std::array::from_fn(|k| ra[i][k].add(&rb[i][k])));
            Some(VarSet { vhat, rr })
        }
    };
    if !r.iter().all(|b| b.is_finite()) {
        return Err(ProofError::StepFailed("the enclosure of the set became unbounded".into()));
    }
    Ok(LohnerSet { x, c: c2, r, v })
}
