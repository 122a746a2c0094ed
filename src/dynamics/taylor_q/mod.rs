//! Taylor coefficients of (sysQ), for the Taylor integrator.
//!
//! (sysQ) is quadratic in Q: with w = a Q e₃ − P Q b (linear in Q),
//! Q̇ eⱼ = w × Q eⱼ. Only the columns c₁ = Q e₁ and c₃ = Q e₃ are integrated
//! (w depends on them alone; c₂ = c₃ × c₁), and their normalised Taylor
//! coefficients obey
//!
//! w⁽ᵏ⁾ = W₁ c₁⁽ᵏ⁾ + W₃ c₃⁽ᵏ⁾ + a c₃⁽ᵏ⁾, W₁ = −sin ψ P, W₃ = −cos ψ P,
//!
//! cⱼ⁽ᵏ⁺¹⁾ = 1/(k+1) Σᵢ₌₀ᵏ w⁽ⁱ⁾ × cⱼ⁽ᵏ⁻ⁱ⁾,
//!
//! a Cauchy product per component: 12 multiply-adds per term, 6p² per step
//! of order p, computed in place without allocation.
//!
//! The term a c₃ is kept apart from W₃: folded into the matrix as
//! a I − cos ψ P, the small Mason number would be rounded at the scale of P,
//! losing log₂(‖P‖/a) of its bits — a fixed error in the rotation rate that
//! grows linearly into the phase (at a = 10⁻³ over t = 2·10⁴ it was the
//! largest error of the f64 and 128-bit runs).
//!
//! **Kernels.** The recurrence has one definition, generic over [`Real`]
//! ([`QColumnsTaylor::coefficients_generic`]), and a kernel per scalar type
//! that computes the same arithmetic definition faster, each in its own file:
//! `f64_kernel` (coefficients copied into an order-major buffer, the
//! twelve running sums of a Cauchy term kept in registers, an AVX build chosen
//! at run time), `mpfr_kernel` (products into one preallocated temporary and a
//! plain add, cheaper than MPFR's fused `fma` at these precisions, and no
//! copies) and `fixed_point` (MPFR precisions ≤ 448 bits in exact scaled fixed
//! point). The kernel is chosen by the scalar type through the trait
//! [`QKernel`], which lives here with the kernels (the scalar trait
//! [`Real`] knows nothing of this ODE): its default methods are the generic
//! recurrence, and `f64` and [`Mpfr`] override them with their kernels.

mod f64_kernel;
pub(crate) mod fixed_point;
mod mpfr_kernel;

use super::Model;
use crate::integrate::taylor::TaylorSystem;
use crate::linalg::Mat3;
use crate::real::{Mpfr, Real};

/// (sysQ) on the columns Q e₁, Q e₃, as a [`TaylorSystem`]. The state is
/// laid out as [`super::QColumns`]: (c₁, c₃). The coefficients are computed by
/// the kernel of the scalar type `R` (module docs).
#[derive(Clone, Debug)]
pub struct QColumnsTaylor<R> {
    /// −sin ψ P.
    w1: Mat3<R>,
    /// −cos ψ P.
    w3: Mat3<R>,
    /// a.
    a: R,
    /// What the scalar's kernel precomputed ([`QKernel::prepare`]).
    prepared: Prepared,
}

/// Data a kernel precomputes from the model once per system: for MPFR, W₁
/// and W₃ in fixed point (at ≤ 448 bits); empty for the other scalars.
#[derive(Clone, Debug, Default)]
pub struct Prepared {
    fixed: Option<fixed_point::FixedW>,
}

impl Prepared {
    /// Nothing precomputed (the generic recurrence and the f64 kernel).
    pub fn none() -> Self {
        Prepared::default()
    }
    /// The precomputation of the MPFR kernels.
    pub fn for_mpfr(model: &Model<Mpfr>) -> Self {
        Prepared { fixed: fixed_point::FixedW::new(model) }
    }
}

/// Scratch values the generic recurrence and the MPFR kernels need: 3 per
/// order, an accumulator, a temporary, and the fixed-point kernel's scale in
/// the last value.
pub fn generic_scratch_len(order: usize) -> usize {
    3 * (order + 1) + 3
}

/// The scalar types that have a Taylor kernel for (sysQ): the choice of
/// kernel by the scalar type. The default methods are the generic recurrence
/// ([`QColumnsTaylor::coefficients_generic`]); `f64` and [`Mpfr`] override
/// them with their kernels.
pub trait QKernel: Real {
    /// The Taylor coefficients of (sysQ) on its columns, as
    /// [`TaylorSystem::taylor_coefficients`].
    fn coefficients(sys: &QColumnsTaylor<Self>, order: usize, c: &mut [Self], scratch: &mut [Self]) {
        sys.coefficients_generic(order, c, scratch)
    }
    /// Scratch values [`QKernel::coefficients`] needs at `order`.
    fn scratch_len(order: usize) -> usize {
        generic_scratch_len(order)
    }
    /// What this scalar's kernel precomputes from the model.
    fn prepare(_model: &Model<Self>) -> Prepared {
        Prepared::none()
    }
}

impl QKernel for f64 {
    fn coefficients(sys: &QColumnsTaylor<f64>, order: usize, c: &mut [f64], scratch: &mut [f64]) {
        f64_kernel::coefficients(sys, order, c, scratch)
    }
    fn scratch_len(order: usize) -> usize {
        f64_kernel::scratch_len(order)
    }
}

impl QKernel for Mpfr {
    fn coefficients(sys: &QColumnsTaylor<Mpfr>, order: usize, c: &mut [Mpfr], scratch: &mut [Mpfr]) {
        mpfr_kernel::coefficients(sys, order, c, scratch)
    }
    fn prepare(model: &Model<Mpfr>) -> Prepared {
        Prepared::for_mpfr(model)
    }
}

impl<R: QKernel> QColumnsTaylor<R> {
    /// From the model.
    pub fn new(model: &Model<R>) -> Self {
        let pr = &model.params;
        let w1 = model.p.scale(&(-pr.sin_psi.clone()));
        let w3 = model.p.scale(&(-pr.cos_psi.clone()));
        QColumnsTaylor { w1, w3, a: pr.a.clone(), prepared: R::prepare(model) }
    }

    /// The generic recurrence (any [`Real`]): the definition that the f64
    /// and MPFR kernels implement, kept callable for tests and benches.
    /// Arguments as [`TaylorSystem::taylor_coefficients`].
    pub fn coefficients_generic(&self, order: usize, c: &mut [R], scratch: &mut [R]) {
        let s = order + 1;
        let (w, acc) = scratch.split_at_mut(3 * s);
        let acc = &mut acc[0];
        for k in 0..order {
            // w⁽ᵏ⁾
            for r in 0..3 {
                let wr = &mut w[r * s + k];
                wr.set_f64(0.0);
                for col in 0..3 {
                    wr.add_mul(&self.w1.0[r][col], &c[col * s + k]);
                    wr.add_mul(&self.w3.0[r][col], &c[(3 + col) * s + k]);
                }
                wr.add_mul(&self.a, &c[(3 + r) * s + k]);
            }
            // cⱼ⁽ᵏ⁺¹⁾ = Σ w⁽ⁱ⁾ × cⱼ⁽ᵏ⁻ⁱ⁾ / (k+1)
            for base in [0usize, 3] {
                for comp in 0..3 {
                    let (y, z) = ((comp + 1) % 3, (comp + 2) % 3);
                    let target = (base + comp) * s + k + 1;
                    acc.set_f64(0.0);
                    for i in 0..=k {
                        acc.add_mul(&w[y * s + i], &c[(base + z) * s + k - i]);
                        acc.sub_mul(&w[z * s + i], &c[(base + y) * s + k - i]);
                    }
                    acc.div_u32((k + 1) as u32);
                    c[target].set(acc);
                }
            }
        }
    }
}

/// The builds of the f64 kernel, to measure them side by side (`cargo bench
/// --bench peers`); [`QKernel::coefficients`] for f64 is
/// [`F64Kernel::Intrinsics`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum F64Kernel {
    /// `std::arch` intrinsics: AVX where the CPU has it, else SSE2 pairs.
    Intrinsics,
    /// `pulp`'s safe SIMD with run-time dispatch.
    Pulp,
}

impl QColumnsTaylor<f64> {
    /// [`TaylorSystem::taylor_coefficients`] by the chosen build of the f64
    /// kernel (all builds agree bitwise).
    pub fn coefficients_f64_with(&self, kernel: F64Kernel, order: usize, c: &mut [f64], scratch: &mut [f64]) {
        match kernel {
            F64Kernel::Intrinsics => f64_kernel::coefficients(self, order, c, scratch),
            F64Kernel::Pulp => f64_kernel::coefficients_f64_pulp(&f64_kernel::flat_w(self), self.a, order, c, scratch),
        }
    }
}

impl<R: QKernel> TaylorSystem<R> for QColumnsTaylor<R> {
    fn dim(&self) -> usize {
        6
    }
    fn scratch_len(&self, order: usize) -> usize {
        R::scratch_len(order)
    }
    fn taylor_coefficients(&self, _t0: &R, order: usize, c: &mut [R], scratch: &mut [R]) {
        R::coefficients(self, order, c, scratch)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rug::Assign;
    use crate::dynamics::{Form, Params, QColumns};
    use crate::integrate::dop853::{Dop853, Dop853Options};
    use crate::integrate::taylor::{Taylor, TaylorOptions};
    use crate::integrate::{Limits, OdeSystem, Stepper, integrate_to};
    use crate::linalg::Vec3;
    use crate::real::Mpfr;
    use crate::swimmer::Swimmer;

    /// The f64 kernel computes the generic recurrence, coefficient by
    /// coefficient, to rounding.
    #[test]
    fn f64_kernel_agrees_with_the_generic_recurrence() {
        let s = Swimmer::paper_helix();
        let m = Model::new(s.d.p.clone(), Params::new(0.3, 1.1).unwrap());
        let sys = QColumnsTaylor::new(&m);
        let y = QColumns(m.clone()).state(&0.0, &Mat3::exp_so3(&Vec3([0.2, 0.5, -0.4])));
        let order = 20;
        let mut a = vec![0.0; 6 * (order + 1)];
        for i in 0..6 {
            a[i * (order + 1)] = y[i];
        }
        let mut b = a.clone();
        let mut sc = vec![0.0; sys.scratch_len(order)];
        sys.taylor_coefficients(&0.0, order, &mut a, &mut sc);
        sys.coefficients_generic(order, &mut b, &mut sc);
        for k in 0..=order {
            let scale = (0..6).map(|i| b[i * (order + 1) + k].abs()).fold(0.0, f64::max);
            assert!(scale > 0.0, "order {k} vanishes");
            for i in 0..6 {
                let diff = (a[i * (order + 1) + k] - b[i * (order + 1) + k]).abs();
                assert!(diff <= 1e-12 * scale, "component {i}, order {k}: {diff:e} vs {scale:e}");
            }
        }
    }

    /// The AVX and SSE2 Cauchy sums are the same operations lane by lane:
    /// bitwise equal results (so f64 runs do not depend on the CPU).
    #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
    #[test]
    fn avx_and_sse2_cauchy_sums_agree_bitwise() {
        if !std::arch::is_x86_feature_detected!("avx") {
            return;
        }
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for len in [1usize, 2, 7, 16, 45] {
            let mut row = |_: usize| -> [f64; 6] { std::array::from_fn(|_| next() * 10f64.powi((next() * 8.0) as i32)) };
            let v: Vec<Vec<[f64; 6]>> = (0..4).map(|_| (0..len).map(&mut row).collect()).collect();
            // SAFETY: SSE2 is enabled (cfg) and AVX was detected.
            let (a, b) = unsafe { (f64_kernel::cauchy_cross(&v[0], &v[1], &v[2], &v[3]), f64_kernel::cauchy_cross_avx(&v[0], &v[1], &v[2], &v[3])) };
            for i in 0..6 {
                assert_eq!(a[i].to_bits(), b[i].to_bits(), "length {len}, lane {i}");
            }
        }
    }

    /// The paper helix's (sysQ) at a = 0.3, ψ = 1.1, and its state at a
    /// generic rotation: the inputs of the f64 kernels' bitwise comparisons.
    fn kernel_case() -> (QColumnsTaylor<f64>, Vec<f64>) {
        let s = Swimmer::paper_helix();
        let m = Model::new(s.d.p.clone(), Params::new(0.3, 1.1).unwrap());
        let y = QColumns(m.clone()).state(&0.0, &Mat3::exp_so3(&Vec3([0.2, 0.5, -0.4])));
        (QColumnsTaylor::new(&m), y)
    }

    /// Coefficient arrays at `order` with the state `y` as order 0.
    fn zeroth_order(y: &[f64], order: usize) -> Vec<f64> {
        let mut c = vec![0.0; 6 * (order + 1)];
        for i in 0..6 {
            c[i * (order + 1)] = y[i];
        }
        c
    }

    /// The AVX and baseline builds of the whole f64 kernel agree bitwise.
    #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
    #[test]
    fn avx_and_baseline_f64_kernels_agree_bitwise() {
        if !std::arch::is_x86_feature_detected!("avx") {
            return;
        }
        let (sys, y) = kernel_case();
        let (wm, a) = (f64_kernel::flat_w(&sys), sys.a);
        for order in [2usize, 15, 30] {
            let mut c1 = zeroth_order(&y, order);
            let mut c2 = c1.clone();
            let mut sc = vec![0.0; sys.scratch_len(order)];
            f64_kernel::coefficients_f64_base(&wm, a, order, &mut c1, &mut sc);
            // SAFETY: AVX was detected.
            unsafe { f64_kernel::coefficients_f64_avx(&wm, a, order, &mut c2, &mut sc) };
            assert!(c1.iter().zip(&c2).all(|(x, y)| x.to_bits() == y.to_bits()), "order {order}");
        }
    }

    /// The pulp build of the f64 kernel agrees bitwise with the default.
    #[test]
    fn pulp_and_intrinsics_f64_kernels_agree_bitwise() {
        let (sys, y) = kernel_case();
        for order in [1usize, 2, 15, 30] {
            let mut c1 = zeroth_order(&y, order);
            let mut c2 = c1.clone();
            let mut sc = vec![0.0; sys.scratch_len(order)];
            sys.coefficients_f64_with(F64Kernel::Intrinsics, order, &mut c1, &mut sc);
            sys.coefficients_f64_with(F64Kernel::Pulp, order, &mut c2, &mut sc);
            assert!(c1.iter().zip(&c2).all(|(x, y)| x.to_bits() == y.to_bits()), "order {order}");
            assert!(c1[1..].iter().any(|x| *x != 0.0));
        }
    }

    /// Σ c⁽ᵏ⁾ τᵏ for each component (the step polynomial at τ).
    fn horner(c: &[Mpfr], order: usize, tau: &Mpfr) -> Vec<Mpfr> {
        (0..6)
            .map(|i| {
                let mut o = c[i * (order + 1) + order].clone();
                for k in (0..order).rev() {
                    o *= tau;
                    o += &c[i * (order + 1) + k];
                }
                o
            })
            .collect()
    }

    /// The step rule of the Taylor stepper, h = 0.9 min_{k∈{p−1,p}} (ε/‖c⁽ᵏ⁾‖)^{1/k}, in f64 logs.
    fn rule_step(c: &[Mpfr], order: usize, ln_eps: f64) -> f64 {
        [order - 1, order]
            .iter()
            .map(|&k| {
                let m = (0..6).map(|i| c[i * (order + 1) + k].abs().to_f64()).fold(0.0, f64::max);
                ((ln_eps - m.ln()) / k as f64).exp()
            })
            .fold(f64::INFINITY, f64::min)
            * 0.9
    }

    /// The MPFR kernels (fixed point and floating point) against the generic
    /// recurrence, where it matters: the step polynomial at the step the
    /// rule takes (and half of it) agrees to far below the tolerance, and the
    /// step sizes agree (0.1 ε: six ulps, the round-off of the polynomial
    /// evaluation itself). Over precisions, Mason numbers (W large at a = 50)
    /// and states; the fixed-point kernel must also accept each case (no
    /// silent fall-back), including after a scale change of 2¹⁶ between
    /// calls.
    #[test]
    fn mpfr_kernels_agree_with_the_generic_recurrence_on_the_step() {
        let sw = Swimmer::paper_helix();
        for bits in [128u32, 192, 256, 320] {
            let opts = TaylorOptions::for_precision(bits);
            let order = TaylorOptions::jorba_order_ln(opts.ln_tol);
            let d = sw.derived_at::<Mpfr>(bits).unwrap();
            for (a, psi, v) in [(1e-3, 0.2, [0.0, 0.0, 0.0]), (0.3, 1.1, [0.2, 0.5, -0.4]), (50.0, 2.5, [1.0, -2.0, 0.7])] {
                let m = Model::new(d.p.clone(), Params::<Mpfr>::from_f64(a, psi, bits).unwrap());
                let sys = QColumnsTaylor::new(&m);
                assert!(sys.prepared.fixed.is_some(), "{bits} bits: no fixed-point kernel");
                let zero = Mpfr::from_f64(0.0, bits);
                let y = QColumns(m.clone()).state(&zero, &Mat3::<Mpfr>::exp_so3(&Vec3::from_f64(v, bits)));
                let mut base = vec![zero.clone(); 6 * (order + 1)];
                for i in 0..6 {
                    base[i * (order + 1)] = y[i].clone();
                }
                let mut sc = vec![zero.clone(); sys.scratch_len(order)];
                let mut generic = base.clone();
                sys.coefficients_generic(order, &mut generic, &mut sc);
                let h = rule_step(&generic, order, opts.ln_tol);
                for start_scale in [0, 16, -16] {
                    let mut fx = base.clone();
                    sc.last_mut().unwrap().0.assign(start_scale);
                    assert!(fixed_point::coefficients(sys.prepared.fixed.as_ref().unwrap(), order, &mut fx, sc.last_mut().unwrap()));
                    let mut fl = base.clone();
                    mpfr_kernel::coefficients_mpfr(&sys.w1, &sys.w3, &sys.a, order, &mut fl, &mut sc);
                    for (name, c) in [("fixed", &fx), ("mpfr", &fl)] {
                        let hk = rule_step(c, order, opts.ln_tol);
                        assert!((hk / h - 1.0).abs() < 1e-9, "{bits} bits, a = {a}, {name}: step {hk:e} vs {h:e}");
                        for tau in [h, 0.5 * h] {
                            let tau = Mpfr::from_f64(tau, bits);
                            let (p1, p2) = (horner(c, order, &tau), horner(&generic, order, &tau));
                            for i in 0..6 {
                                let diff = (p1[i].clone() - &p2[i]).abs().to_f64();
                                assert!(
                                    diff < 0.1 * opts.tol(),
                                    "{bits} bits, a = {a}, {name}, scale 2^{start_scale}: component {i} differs by {diff:e}"
                                );
                            }
                        }
                    }
                }
            }
        }
    }

    /// A whole run with the fixed-point kernel against the same run with the
    /// generic recurrence: the end states agree to the tolerance.
    #[test]
    fn fixed_point_runs_agree_with_generic_runs() {
        struct Generic(QColumnsTaylor<Mpfr>);
        impl TaylorSystem<Mpfr> for Generic {
            fn dim(&self) -> usize {
                6
            }
            fn scratch_len(&self, order: usize) -> usize {
                self.0.scratch_len(order)
            }
            fn taylor_coefficients(&self, _t0: &Mpfr, order: usize, c: &mut [Mpfr], scratch: &mut [Mpfr]) {
                self.0.coefficients_generic(order, c, scratch)
            }
        }
        let bits = 128;
        let sw = Swimmer::paper_helix();
        let d = sw.derived_at::<Mpfr>(bits).unwrap();
        let m = Model::new(d.p, Params::<Mpfr>::from_f64(0.05, 0.3, bits).unwrap());
        let zero = Mpfr::from_f64(0.0, bits);
        let y0 = QColumns(m.clone()).state(&zero, &Mat3::identity(bits));
        let t_end = Mpfr::from_f64(200.0, bits);
        let opts = TaylorOptions::for_precision(bits);
        let mut a = Taylor::new(QColumnsTaylor::new(&m), zero.clone(), &y0, opts.clone()).unwrap();
        let mut b = Taylor::new(Generic(QColumnsTaylor::new(&m)), zero, &y0, opts.clone()).unwrap();
        integrate_to(&mut a, &t_end, &Limits::default(), |_| std::ops::ControlFlow::Continue(())).unwrap();
        integrate_to(&mut b, &t_end, &Limits::default(), |_| std::ops::ControlFlow::Continue(())).unwrap();
        assert_eq!(a.stats().accepted_steps, b.stats().accepted_steps);
        let diff = a.y().iter().zip(b.y()).map(|(x, y)| (x.clone() - y).abs().to_f64()).fold(0.0, f64::max);
        assert!(diff < 1e3 * opts.tol(), "diff {diff:e}");
    }

    #[test]
    fn first_coefficient_is_the_vector_field() {
        let s = Swimmer::paper_helix();
        let m = Model::new(s.d.p.clone(), Params::new(0.3, 1.1).unwrap());
        let sys = QColumnsTaylor::new(&m);
        let q = Mat3::exp_so3(&Vec3([0.2, 0.5, -0.4]));
        let form = QColumns(m.clone());
        let y = form.state(&0.0, &q);
        let order = 3;
        let mut c = vec![0.0; 6 * (order + 1)];
        for i in 0..6 {
            c[i * (order + 1)] = y[i];
        }
        let mut w = vec![0.0; sys.scratch_len(order)];
        sys.taylor_coefficients(&0.0, order, &mut c, &mut w);
        let mut f = vec![0.0; 6];
        form.rhs(&0.0, &y, &mut f);
        for i in 0..6 {
            assert!((c[i * (order + 1) + 1] - f[i]).abs() < 1e-15);
        }
    }

    /// With P = 0, (sysQ) is Q̇ = a Q \[e₃×\]: Q(t) = Q₀ R₃(a t) exactly.
    #[test]
    fn closed_form_rotation_to_sixty_digits() {
        let prec = 256;
        let zero = Mat3::<Mpfr>::zeros(prec);
        let params = Params::<Mpfr>::from_f64(0.75, 0.4, prec).unwrap();
        let m = Model::new(zero, params.clone());
        let q0 = Mat3::<Mpfr>::exp_so3(&Vec3::from_f64([0.3, -0.2, 0.7], prec));
        let y0 = QColumns(m.clone()).state(&Mpfr::from_f64(0.0, prec), &q0);
        let mut st =
            Taylor::new(QColumnsTaylor::new(&m), Mpfr::from_f64(0.0, prec), &y0, TaylorOptions::with_tol(1e-70)).unwrap();
        let t_end = Mpfr::from_f64(40.0, prec);
        integrate_to(&mut st, &t_end, &Limits::default(), |_| std::ops::ControlFlow::Continue(())).unwrap();
        let q = QColumns(m).rotation(&t_end, st.y());
        let exact = q0.mul_mat(&Mat3::rot3(&(params.a.clone() * &t_end)));
        let err = q.sub(&exact).max_abs().to_f64();
        assert!(err < 1e-60, "err {err:e}");
    }

    #[test]
    fn taylor_f64_agrees_with_dop853() {
        let s = Swimmer::paper_helix();
        let m = Model::new(s.d.p.clone(), Params::new(0.05, 0.3).unwrap());
        let form = QColumns(m.clone());
        let q0 = Mat3::<f64>::identity(53);
        let y0 = form.state(&0.0, &q0);
        let t_end = 300.0;
        let mut d = Dop853::new(&form, 0.0, &y0, Dop853Options::with_tol(1e-13)).unwrap();
        integrate_to(&mut d, &t_end, &Limits::default(), |_| std::ops::ControlFlow::Continue(())).unwrap();
        let mut t = Taylor::new(QColumnsTaylor::new(&m), 0.0, &y0, TaylorOptions::with_tol(1e-15)).unwrap();
        integrate_to(&mut t, &t_end, &Limits::default(), |_| std::ops::ControlFlow::Continue(())).unwrap();
        let diff = d.y().iter().zip(t.y()).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(diff < 1e-10, "diff {diff:e}");
    }
}
