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

use std::any::{Any, TypeId};

use rug::Assign;

use super::Model;
use crate::integrate::taylor::TaylorSystem;
use crate::linalg::Mat3;
use crate::real::{Mpfr, Real};

/// (sysQ) on the columns Q e₁, Q e₃, as a [`TaylorSystem`]. The state is
/// laid out as [`super::QColumns`]: (c₁, c₃).
///
/// The recurrence has three implementations with the same arithmetic
/// definition: a generic one over [`Real`], and two chosen automatically by
/// the scalar type — f64 (coefficients copied into an order-major buffer, the
/// twelve running sums of a Cauchy term kept in registers) and MPFR (products
/// into one preallocated temporary and a plain add, cheaper than MPFR's fused
/// `fma` at these precisions, and no copies).
#[derive(Clone, Debug)]
pub struct QColumnsTaylor<R> {
    /// −sin ψ P.
    w1: Mat3<R>,
    /// −cos ψ P.
    w3: Mat3<R>,
    /// a.
    a: R,
    /// W₁, W₃ row-major and a as f64 when `R` is f64.
    w_f64: Option<([[f64; 9]; 2], f64)>,
    /// W₁, W₃ in fixed point when `R` is MPFR at ≤ 448 bits.
    w_fixed: Option<fixed::FixedW>,
}

impl<R: Real> QColumnsTaylor<R> {
    /// From the model.
    pub fn new(model: &Model<R>) -> Self {
        let pr = &model.params;
        let w1 = model.p.scale(&(-pr.sin_psi.clone()));
        let w3 = model.p.scale(&(-pr.cos_psi.clone()));
        let flat = |m: &Mat3<R>| -> Option<[f64; 9]> {
            let m = (m as &dyn Any).downcast_ref::<Mat3<f64>>()?;
            let mut out = [0.0; 9];
            for r in 0..3 {
                out[3 * r..3 * r + 3].copy_from_slice(&m.0[r]);
            }
            Some(out)
        };
        let a_f64 = (&pr.a as &dyn Any).downcast_ref::<f64>().copied();
        let w_f64 = flat(&w1).zip(flat(&w3)).zip(a_f64).map(|((w1, w3), a)| ([w1, w3], a));
        let w_fixed = (model as &dyn Any).downcast_ref::<Model<Mpfr>>().and_then(fixed::FixedW::new);
        QColumnsTaylor { w1, w3, a: pr.a.clone(), w_f64, w_fixed }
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

/// `xs` viewed as a slice of `T` when `R` is `T`.
fn same_type_slice<R: 'static, T: 'static>(xs: &mut [R]) -> Option<&mut [T]> {
    if TypeId::of::<R>() == TypeId::of::<T>() {
        // SAFETY: R and T are the same type, so the pointer, length and
        // lifetime describe a valid `[T]` borrowed exclusively from `xs`.
        Some(unsafe { std::slice::from_raw_parts_mut(xs.as_mut_ptr().cast::<T>(), xs.len()) })
    } else {
        None
    }
}

/// The f64 recurrence. The six cross-product components of a Cauchy term are
/// Σ (w_y x_z − w_z x_y); the factors are kept per order in permuted copies
/// (`xz`, `xy` for the state, `wy`, `wz` for w) so that a term is two
/// element-wise 6-vector products, which the compiler vectorises.
///
/// The body is written once (a macro) and compiled twice on x86-64: for the
/// baseline (SSE2 pairs) and, chosen at run time, for AVX (the Cauchy sums
/// in 256-bit registers and the whole kernel in one AVX function, so that
/// they inline). Both perform the same IEEE operations in the same order (no
/// fused multiply-add), so the results agree bitwise.
macro_rules! coefficients_f64_body {
    ($cauchy:ident, $wm:ident, $a:ident, $order:ident, $c:ident, $scratch:ident) => {{
        let (wm, a, order, c, scratch) = ($wm, $a, $order, $c, $scratch);
    let s = order + 1;
    let (chunks, _) = scratch.as_chunks_mut::<6>();
    let (xz, rest) = chunks.split_at_mut(s);
    let (xy, rest) = rest.split_at_mut(s);
    let (wy, rest) = rest.split_at_mut(s);
    let wz = &mut rest[..s];
    // comp → the component paired with w_y (z) and with w_z (y), per column
    const Z: [usize; 6] = [2, 0, 1, 5, 3, 4];
    const Y: [usize; 6] = [1, 2, 0, 4, 5, 3];
    const WY: [usize; 6] = [1, 2, 0, 1, 2, 0];
    const WZ: [usize; 6] = [2, 0, 1, 2, 0, 1];
    let put_x = |xz: &mut [f64; 6], xy: &mut [f64; 6], x: &[f64; 6]| {
        for comp in 0..6 {
            xz[comp] = x[Z[comp]];
            xy[comp] = x[Y[comp]];
        }
    };
    let mut xk = [0.0; 6];
    for (comp, v) in xk.iter_mut().enumerate() {
        *v = c[comp * s];
    }
    put_x(&mut xz[0], &mut xy[0], &xk);
    let (w1, w3) = (&wm[0], &wm[1]);
    for k in 0..order {
        let mut w = [0.0; 3];
        for (r, wr) in w.iter_mut().enumerate() {
            let mut v = 0.0;
            for col in 0..3 {
                v += w1[3 * r + col] * xk[col];
                v += w3[3 * r + col] * xk[3 + col];
            }
            *wr = v + a * xk[3 + r];
        }
        for comp in 0..6 {
            wy[k][comp] = w[WY[comp]];
            wz[k][comp] = w[WZ[comp]];
        }
        let sum = $cauchy(&wy[..=k], &xz[..=k], &wz[..=k], &xy[..=k]);
        let kp1 = (k + 1) as f64;
        for comp in 0..6 {
            xk[comp] = sum[comp] / kp1;
        }
        put_x(&mut xz[k + 1], &mut xy[k + 1], &xk);
    }
    // back into the caller's layout: component comp of order k is xz[k][ZI[comp]]
    const ZI: [usize; 6] = [1, 2, 0, 4, 5, 3];
    for comp in 0..6 {
        let row = &mut c[comp * s..(comp + 1) * s];
        for k in 1..s {
            row[k] = xz[k][ZI[comp]];
        }
    }
    }};
}

/// The f64 recurrence for the baseline target.
fn coefficients_f64_base(wm: &[[f64; 9]; 2], a: f64, order: usize, c: &mut [f64], scratch: &mut [f64]) {
    coefficients_f64_body!(cauchy_sum_base, wm, a, order, c, scratch)
}

/// The f64 recurrence compiled for AVX.
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
#[target_feature(enable = "avx")]
fn coefficients_f64_avx(wm: &[[f64; 9]; 2], a: f64, order: usize, c: &mut [f64], scratch: &mut [f64]) {
    coefficients_f64_body!(cauchy_cross_avx, wm, a, order, c, scratch)
}

/// The f64 recurrence: the AVX build where the CPU has AVX.
fn coefficients_f64(wm: &[[f64; 9]; 2], a: f64, order: usize, c: &mut [f64], scratch: &mut [f64]) {
    #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
    if std::arch::is_x86_feature_detected!("avx") {
        // SAFETY: the CPU has AVX (just checked).
        return unsafe { coefficients_f64_avx(wm, a, order, c, scratch) };
    }
    coefficients_f64_base(wm, a, order, c, scratch)
}

/// Σᵢ (wyᵢ ∘ xz₍ₖ₋ᵢ₎ − wzᵢ ∘ xy₍ₖ₋ᵢ₎) over the orders i = 0 … k (∘:
/// element-wise), in SSE2 pairs on x86-64 (part of its baseline).
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
#[target_feature(enable = "sse2")]
fn cauchy_cross(wy: &[[f64; 6]], xz: &[[f64; 6]], wz: &[[f64; 6]], xy: &[[f64; 6]]) -> [f64; 6] {
    use std::arch::x86_64::{__m128d, _mm_add_pd, _mm_cvtsd_f64, _mm_mul_pd, _mm_set_pd, _mm_setzero_pd, _mm_sub_pd, _mm_unpackhi_pd};
    let pair = |v: &[f64; 6], j: usize| -> __m128d { _mm_set_pd(v[2 * j + 1], v[2 * j]) };
    let mut pos = [_mm_setzero_pd(); 3];
    let mut neg = [_mm_setzero_pd(); 3];
    let terms = wy.iter().zip(xz.iter().rev()).zip(wz.iter().zip(xy.iter().rev()));
    for ((a, b), (d, e)) in terms {
        for j in 0..3 {
            pos[j] = _mm_add_pd(pos[j], _mm_mul_pd(pair(a, j), pair(b, j)));
            neg[j] = _mm_add_pd(neg[j], _mm_mul_pd(pair(d, j), pair(e, j)));
        }
    }
    let mut out = [0.0; 6];
    for j in 0..3 {
        let v = _mm_sub_pd(pos[j], neg[j]);
        out[2 * j] = _mm_cvtsd_f64(v);
        out[2 * j + 1] = _mm_cvtsd_f64(_mm_unpackhi_pd(v, v));
    }
    out
}

/// [`cauchy_cross`] in AVX: lanes 0–3 in one 256-bit register, 4–5 in a
/// 128-bit one. The same multiplications and additions in the same order
/// per lane as the SSE2 version (no fused multiply-add), so the results are
/// bitwise identical on every x86-64 machine; only faster where AVX exists.
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
#[target_feature(enable = "avx")]
fn cauchy_cross_avx(wy: &[[f64; 6]], xz: &[[f64; 6]], wz: &[[f64; 6]], xy: &[[f64; 6]]) -> [f64; 6] {
    use std::arch::x86_64::{
        _mm_add_pd, _mm_loadu_pd, _mm_mul_pd, _mm_setzero_pd, _mm_storeu_pd, _mm_sub_pd, _mm256_add_pd, _mm256_loadu_pd,
        _mm256_mul_pd, _mm256_setzero_pd, _mm256_storeu_pd, _mm256_sub_pd,
    };
    let len = wy.len().min(xz.len()).min(wz.len()).min(xy.len());
    let (mut p4, mut n4) = (_mm256_setzero_pd(), _mm256_setzero_pd());
    let (mut p2, mut n2) = (_mm_setzero_pd(), _mm_setzero_pd());
    for i in 0..len {
        let j = len - 1 - i;
        let (a, b, d, e) = (wy[i].as_ptr(), xz[j].as_ptr(), wz[i].as_ptr(), xy[j].as_ptr());
        // SAFETY: each pointer addresses a [f64; 6]: lanes 0–3 and 4–5 are in bounds.
        unsafe {
            p4 = _mm256_add_pd(p4, _mm256_mul_pd(_mm256_loadu_pd(a), _mm256_loadu_pd(b)));
            n4 = _mm256_add_pd(n4, _mm256_mul_pd(_mm256_loadu_pd(d), _mm256_loadu_pd(e)));
            p2 = _mm_add_pd(p2, _mm_mul_pd(_mm_loadu_pd(a.add(4)), _mm_loadu_pd(b.add(4))));
            n2 = _mm_add_pd(n2, _mm_mul_pd(_mm_loadu_pd(d.add(4)), _mm_loadu_pd(e.add(4))));
        }
    }
    let mut out = [0.0; 6];
    // SAFETY: `out` has room for lanes 0–3 and 4–5.
    unsafe {
        _mm256_storeu_pd(out.as_mut_ptr(), _mm256_sub_pd(p4, n4));
        _mm_storeu_pd(out.as_mut_ptr().add(4), _mm_sub_pd(p2, n2));
    }
    out
}

/// [`cauchy_cross`] (SSE2 is enabled on every x86-64 build).
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
fn cauchy_sum_base(wy: &[[f64; 6]], xz: &[[f64; 6]], wz: &[[f64; 6]], xy: &[[f64; 6]]) -> [f64; 6] {
    // SAFETY: the build enables SSE2 (checked by the cfg), so the CPU has it.
    unsafe { cauchy_cross(wy, xz, wz, xy) }
}

/// Σᵢ (wyᵢ ∘ xz₍ₖ₋ᵢ₎ − wzᵢ ∘ xy₍ₖ₋ᵢ₎) over the orders i = 0 … k (∘:
/// element-wise), portable.
#[cfg(not(all(target_arch = "x86_64", target_feature = "sse2")))]
fn cauchy_sum_base(wy: &[[f64; 6]], xz: &[[f64; 6]], wz: &[[f64; 6]], xy: &[[f64; 6]]) -> [f64; 6] {
    let mut pos = [0.0f64; 6];
    let mut neg = [0.0f64; 6];
    let terms = wy.iter().zip(xz.iter().rev()).zip(wz.iter().zip(xy.iter().rev()));
    for ((a, b), (d, e)) in terms {
        for comp in 0..6 {
            pos[comp] += a[comp] * b[comp];
            neg[comp] += d[comp] * e[comp];
        }
    }
    let mut out = [0.0; 6];
    for comp in 0..6 {
        out[comp] = pos[comp] - neg[comp];
    }
    out
}

/// The MPFR recurrence: each product into the temporary `tmp`, then added,
/// in place in the caller's storage (`w`: 3 values per order).
fn coefficients_mpfr(w1: &Mat3<Mpfr>, w3: &Mat3<Mpfr>, a: &Mpfr, order: usize, c: &mut [Mpfr], scratch: &mut [Mpfr]) {
    let s = order + 1;
    let (w, rest) = scratch.split_at_mut(3 * s);
    let (acc, rest) = rest.split_first_mut().expect("scratch holds an accumulator");
    let tmp = &mut rest[0].0;
    let acc = &mut acc.0;
    for k in 0..order {
        for r in 0..3 {
            let wr = &mut w[r * s + k].0;
            wr.assign(&w1.0[r][0].0 * &c[k].0);
            for col in 0..3 {
                if col > 0 {
                    tmp.assign(&w1.0[r][col].0 * &c[col * s + k].0);
                    *wr += &*tmp;
                }
                tmp.assign(&w3.0[r][col].0 * &c[(3 + col) * s + k].0);
                *wr += &*tmp;
            }
            tmp.assign(&a.0 * &c[(3 + r) * s + k].0);
            *wr += &*tmp;
        }
        for base in [0usize, 3] {
            for comp in 0..3 {
                let (y, z) = ((comp + 1) % 3, (comp + 2) % 3);
                let (wy, wz) = (&w[y * s..y * s + k + 1], &w[z * s..z * s + k + 1]);
                let (cy, cz) = (&c[(base + y) * s..(base + y) * s + k + 1], &c[(base + z) * s..(base + z) * s + k + 1]);
                acc.assign(&wy[0].0 * &cz[k].0);
                tmp.assign(&wz[0].0 * &cy[k].0);
                *acc -= &*tmp;
                for i in 1..=k {
                    tmp.assign(&wy[i].0 * &cz[k - i].0);
                    *acc += &*tmp;
                    tmp.assign(&wz[i].0 * &cy[k - i].0);
                    *acc -= &*tmp;
                }
                *acc /= (k + 1) as u32;
                std::mem::swap(&mut c[(base + comp) * s + k + 1].0, acc);
            }
        }
    }
}

/// The recurrence at MPFR precisions in scaled fixed point.
///
/// With s = 2^e, the scaled coefficients c̃⁽ᵏ⁾ = c⁽ᵏ⁾ sᵏ, w̃⁽ᵏ⁾ = w⁽ᵏ⁾ sᵏ obey
/// the same recurrence with a factor s: c̃⁽ᵏ⁺¹⁾ = s/(k+1) Σ w̃⁽ⁱ⁾ × c̃⁽ᵏ⁻ⁱ⁾.
/// When s is of the order of the radius of convergence the c̃⁽ᵏ⁾ are all of
/// moderate size, and the sums can be formed exactly in integer arithmetic:
/// a value is a sign and an L-limb magnitude m, x = m·2^(−F) with
/// F = 64L − 40 ≥ bits + 24 fractional bits; products are exact (2L limbs)
/// and summed exactly in a (2L+1)-limb two's-complement accumulator; each
/// coefficient is rounded once (truncated) to F bits. This replaces the two
/// MPFR calls per term (multiply, add — each with normalisation, rounding and
/// exponent handling) by L² word multiplications and 2L + 1 word additions.
///
/// **Accuracy.** Every c̃⁽ᵏ⁾ carries an absolute error of a few units of
/// 2^(−F). In the step y(h) = Σ c̃⁽ᵏ⁾ (h/s)ᵏ it weighs (h/s)ᵏ ≤ max(1, (h/s)ᵖ),
/// and the step rule gives h ≤ safety·(ε̃/‖c⁽ᵖ⁾‖)^{1/p}, so (h/s)ᵖ ≤ ε̃/‖c̃⁽ᵖ⁾‖
/// for safety ≤ 1. The scale is accepted only if ‖c̃⁽ᵖ⁾‖ ≥ 2^(40−F), which
/// bounds the error of the step by p·2^(−F) + ε̃·2^(−40)·p: below both the
/// round-off of the floating-point recurrence (2^(−bits) per term) and the
/// tolerance. The top coefficients then keep ≥ 40 significant bits, so the
/// step size is the same as from the floating-point coefficients to
/// ~10⁻¹² relative.
///
/// **Scale.** s is kept from the previous step (stored in the last scratch
/// value) and moved to put ‖c̃⁽ᵖ⁾‖ in the middle of its window
/// [2^(40−F), 2^36]; a step that overflows (a value ≥ 2^36) or whose top
/// coefficient falls below the window is recomputed with a corrected s. After
/// a few failed attempts (or for states ≥ 2^36, non-finite data, precisions
/// above 8 limbs) the caller falls back to the MPFR recurrence.
mod fixed {
    use rug::integer::Order;
    use rug::ops::NegAssign;
    use rug::{Assign, Float, Integer};

    use crate::dynamics::Model;
    use crate::linalg::Mat3;
    use crate::real::Mpfr;

    /// Integer bits of a value's L limbs (the rest is the fraction).
    const INT_BITS: u32 = 40;
    /// Values must stay below 2^LIMIT_BITS (else: overflow, smaller scale).
    const LIMIT_BITS: i64 = 36;
    /// Significant bits the top coefficient must keep (else: larger scale).
    const TOP_BITS: i64 = 40;
    /// Fraction bits beyond the working precision.
    const GUARD_BITS: u32 = 24;
    /// Largest number of limbs (precisions up to 448 bits).
    const MAX_LIMBS: usize = 8;
    const ACC: usize = 2 * MAX_LIMBS + 1;
    /// Attempts at a scale before falling back to MPFR.
    const MAX_ATTEMPTS: usize = 8;

    /// Limbs for a working precision, if the fixed-point kernel covers it.
    fn limbs_for(bits: u32) -> Option<usize> {
        let l = (bits + GUARD_BITS + INT_BITS).div_ceil(64) as usize;
        (l <= MAX_LIMBS).then_some(l)
    }

    /// A fixed-point value: sign mask (0 or all ones) and magnitude, m·2^(−F).
    #[derive(Clone, Copy, Debug)]
    struct Fx<const L: usize> {
        neg: u64,
        mag: [u64; L],
    }

    impl<const L: usize> Fx<L> {
        const ZERO: Self = Fx { neg: 0, mag: [0; L] };
        /// ⌊log₂ m⌋ (None for zero).
        fn log2_mag(&self) -> Option<i64> {
            (0..L).rev().find(|&i| self.mag[i] != 0).map(|i| 64 * i as i64 + 63 - i64::from(self.mag[i].leading_zeros()))
        }
    }

    /// `acc += (−1)^flip · a · b`, exactly (two's complement, 2L + 1 limbs).
    #[inline(always)]
    fn mac<const L: usize>(acc: &mut [u64; ACC], a: &Fx<L>, b: &Fx<L>, flip: u64) {
        let mut prod = [0u64; ACC];
        for i in 0..L {
            let ai = u128::from(a.mag[i]);
            let mut carry = 0u64;
            for j in 0..L {
                let t = ai * u128::from(b.mag[j]) + u128::from(prod[i + j]) + u128::from(carry);
                prod[i + j] = t as u64;
                carry = (t >> 64) as u64;
            }
            prod[i + L] = carry;
        }
        // subtracting is adding the complement plus one
        let m = a.neg ^ b.neg ^ flip;
        let mut carry = m & 1;
        for i in 0..2 * L {
            let t = u128::from(acc[i]) + u128::from(prod[i] ^ m) + u128::from(carry);
            acc[i] = t as u64;
            carry = (t >> 64) as u64;
        }
        acc[2 * L] = acc[2 * L].wrapping_add(m).wrapping_add(carry);
    }

    /// ⌊2^(64L)/d⌋ for d ≥ 2.
    fn reciprocal<const L: usize>(d: u64) -> [u64; L] {
        let mut r = [0u64; L];
        let mut rem: u128 = 1;
        for i in (0..L).rev() {
            let cur = rem << 64;
            r[i] = (cur / u128::from(d)) as u64;
            rem = cur % u128::from(d);
        }
        r
    }

    /// ⌊a·b / 2^(64L)⌋.
    fn mul_high<const L: usize>(a: &[u64; L], b: &[u64; L]) -> [u64; L] {
        let mut prod = [0u64; ACC];
        for i in 0..L {
            let ai = u128::from(a[i]);
            let mut carry = 0u64;
            for j in 0..L {
                let t = ai * u128::from(b[j]) + u128::from(prod[i + j]) + u128::from(carry);
                prod[i + j] = t as u64;
                carry = (t >> 64) as u64;
            }
            prod[i + L] = carry;
        }
        let mut out = [0u64; L];
        out.copy_from_slice(&prod[L..2 * L]);
        out
    }

    /// The accumulator (units 2^(−2F)) shifted right by `shift` bits and
    /// divided by d (`recip` = ⌊2^(64L)/d⌋, `None` for d = 1), truncated. Err:
    /// ⌊log₂⌋ of the value (units of 1) when it is ≥ 2^LIMIT_BITS.
    fn finish<const L: usize>(acc: &[u64; ACC], shift: u32, f: u32, recip: Option<&[u64; L]>) -> Result<Fx<L>, i64> {
        let n = 2 * L + 1;
        let neg = if (acc[n - 1] as i64) < 0 { u64::MAX } else { 0 };
        let mut m = [0u64; ACC];
        let mut carry = neg & 1;
        for i in 0..n {
            let t = u128::from(acc[i] ^ neg) + u128::from(carry);
            m[i] = t as u64;
            carry = (t >> 64) as u64;
        }
        let (ls, bs) = ((shift / 64) as usize, shift % 64);
        let mut out = [0u64; ACC];
        for (i, o) in out.iter_mut().enumerate().take(n.saturating_sub(ls)) {
            let src = i + ls;
            let lo = m[src] >> bs;
            let hi = if bs > 0 && src + 1 < n { m[src + 1] << (64 - bs) } else { 0 };
            *o = lo | hi;
        }
        let top_ok = out[L - 1] >> (64 - INT_BITS as i64 + LIMIT_BITS) == 0;
        if !top_ok || out[L..n].iter().any(|&x| x != 0) {
            let i = (0..n).rev().find(|&i| out[i] != 0).unwrap_or(0);
            return Err(64 * i as i64 + 63 - i64::from(out[i].leading_zeros()) - i64::from(f));
        }
        let mut mag = [0u64; L];
        mag.copy_from_slice(&out[..L]);
        if let Some(r) = recip {
            mag = mul_high(&mag, r);
        }
        let neg = if mag.iter().all(|&x| x == 0) { 0 } else { neg };
        Ok(Fx { neg, mag })
    }

    /// x·2^shift truncated to a fixed-point magnitude; None if it does not fit
    /// below 2^LIMIT_BITS (in units of 2^(−F)) or x is not finite.
    fn to_fx<const L: usize>(x: &Float, shift: i64, f: u32, int: &mut Integer) -> Option<Fx<L>> {
        if x.is_zero() {
            return Some(Fx::ZERO);
        }
        let exp = i64::from(x.to_integer_exp_in_place(int)?);
        let neg = if int.is_negative() { u64::MAX } else { 0 };
        int.abs_mut();
        let sh = exp + shift;
        if sh >= 0 {
            *int <<= u32::try_from(sh).ok()?;
        } else {
            *int >>= u32::try_from(-sh).unwrap_or(u32::MAX);
        }
        let limbs = int.as_limbs();
        if limbs.len() > L {
            return None;
        }
        let mut v = Fx { neg, mag: [0; L] };
        v.mag[..limbs.len()].copy_from_slice(limbs);
        if v.log2_mag().is_some_and(|l| l - i64::from(f) >= LIMIT_BITS) {
            return None;
        }
        if v.log2_mag().is_none() {
            v.neg = 0;
        }
        Some(v)
    }

    /// out = ±m·2^(−shift), rounded to out's precision.
    fn to_float<const L: usize>(v: &Fx<L>, shift: i64, out: &mut Float, int: &mut Integer) {
        int.assign_digits(&v.mag, Order::Lsf);
        out.assign(&*int);
        *out >>= i32::try_from(shift).unwrap_or(if shift > 0 { i32::MAX } else { i32::MIN });
        if v.neg != 0 {
            out.neg_assign();
        }
    }

    /// W₁, W₃ in fixed point, scaled by 2^(−g) so that their entries are ≤ 1.
    #[derive(Clone, Debug)]
    pub(super) struct FixedW {
        limbs: usize,
        g: i64,
        /// 18 entries (W₁ then W₃, row-major), each: sign mask, L limbs.
        words: Vec<u64>,
    }

    macro_rules! dispatch {
        ($limbs:expr, $f:ident, $($arg:expr),*) => {
            match $limbs {
                1 => $f::<1>($($arg),*),
                2 => $f::<2>($($arg),*),
                3 => $f::<3>($($arg),*),
                4 => $f::<4>($($arg),*),
                5 => $f::<5>($($arg),*),
                6 => $f::<6>($($arg),*),
                7 => $f::<7>($($arg),*),
                _ => $f::<8>($($arg),*),
            }
        };
    }

    impl FixedW {
        /// W₁ = −sin ψ P and W₃ = a I − cos ψ P from the model's data, formed
        /// exactly (at twice the precision and more) and only then truncated
        /// to F ≥ bits + 24 fraction bits: the integrated problem is that of
        /// the data as given, not one perturbed by the rounding of W to the
        /// working precision (a fixed relative perturbation of 2^(−bits) in
        /// W moves Q(2·10⁴) of the paper swimmer by ~60 ulps). None if the
        /// precision or the data are out of the kernel's range.
        pub(super) fn new(model: &Model<Mpfr>) -> Option<Self> {
            let bits = model.p.prec();
            let limbs = limbs_for(bits)?;
            let ext = 2 * bits + 64;
            let x = |v: &Mpfr| Mpfr(Float::with_val(ext, &v.0));
            let pr = &model.params;
            let (a, s, c) = (x(&pr.a), x(&pr.sin_psi), x(&pr.cos_psi));
            let mut w1 = Mat3::<Mpfr>::zeros(ext);
            let mut w3 = Mat3::<Mpfr>::zeros(ext);
            for r in 0..3 {
                for col in 0..3 {
                    let p = x(&model.p.0[r][col]);
                    w1.0[r][col] = -(p.clone() * &s);
                    w3.0[r][col] = if r == col { a.clone() - &(p * &c) } else { -(p * &c) };
                }
            }
            let (w1, w3) = (&w1, &w3);
            let mut g = 0i64;
            for m in [w1, w3] {
                for x in m.0.iter().flatten() {
                    if !x.0.is_finite() {
                        return None;
                    }
                    if let Some(ex) = x.0.get_exp() {
                        g = g.max(i64::from(ex)); // |x| < 2^ex
                    }
                }
            }
            dispatch!(limbs, build, w1, w3, g)
        }
    }

    fn build<const L: usize>(w1: &Mat3<Mpfr>, w3: &Mat3<Mpfr>, g: i64) -> Option<FixedW> {
        let f = 64 * L as u32 - INT_BITS;
        let mut int = Integer::new();
        let mut words = Vec::with_capacity(18 * (L + 1));
        for m in [w1, w3] {
            for x in m.0.iter().flatten() {
                let v = to_fx::<L>(&x.0, i64::from(f) - g, f, &mut int)?;
                words.push(v.neg);
                words.extend_from_slice(&v.mag);
            }
        }
        Some(FixedW { limbs: L, g, words })
    }

    /// The coefficients c⁽¹⁾ … c⁽ᵒʳᵈᵉʳ⁾ into `c` (layout of
    /// [`super::TaylorSystem::taylor_coefficients`]); `slot` keeps log₂ s
    /// between calls. false: not computed (the caller falls back).
    pub(super) fn coefficients(fw: &FixedW, order: usize, c: &mut [Mpfr], slot: &mut Mpfr) -> bool {
        dispatch!(fw.limbs, run, fw, order, c, slot)
    }

    fn run<const L: usize>(fw: &FixedW, order: usize, c: &mut [Mpfr], slot: &mut Mpfr) -> bool {
        let f = 64 * L as u32 - INT_BITS;
        let fi = i64::from(f);
        let s = order + 1;
        let mut wm = [Fx::<L>::ZERO; 18];
        for (i, v) in wm.iter_mut().enumerate() {
            let w = &fw.words[i * (L + 1)..(i + 1) * (L + 1)];
            v.neg = w[0];
            v.mag.copy_from_slice(&w[1..]);
        }
        let mut int = Integer::new();
        let mut x = vec![Fx::<L>::ZERO; 6 * s];
        let mut w = vec![Fx::<L>::ZERO; 3 * s];
        for comp in 0..6 {
            match to_fx::<L>(&c[comp * s].0, fi, f, &mut int) {
                Some(v) => x[comp] = v,
                None => return false,
            }
        }
        let recip: Vec<[u64; L]> = (0..order).map(|k| reciprocal::<L>(k as u64 + 2)).collect();
        // middle of the window for log₂‖c̃⁽ᵖ⁾‖
        let target = (LIMIT_BITS + TOP_BITS - fi) / 2;
        let p = order as i64;
        let mut e = i64::from(slot.0.to_i32_saturating().unwrap_or(0));
        for _ in 0..MAX_ATTEMPTS {
            if let Err((k, l2)) = recurrence(&wm, fw.g, e, f, order, &mut x, &mut w, &recip) {
                // c̃⁽ᵏ⁾ ≈ 2^l2 too large: lower s so that it lands near 1
                e -= (l2 / k as i64).max(0) + 1;
                continue;
            }
            let top = (0..6).filter_map(|comp| x[6 * order + comp].log2_mag()).max().map(|l| l - fi);
            match top {
                Some(t) if t >= TOP_BITS - fi => {
                    slot.0.assign(e + (target - t) / p);
                    for k in 1..=order {
                        for comp in 0..6 {
                            to_float(&x[6 * k + comp], fi + e * k as i64, &mut c[comp * s + k].0, &mut int);
                        }
                    }
                    return true;
                }
                Some(t) => e += ((target - t) / p).max(1),
                None => e += (fi / p).max(1),
            }
        }
        false
    }

    /// One attempt at scale 2^e. Err((k, l)): c̃⁽ᵏ⁾ or w̃ reached 2^l ≥ 2^LIMIT_BITS.
    #[allow(clippy::too_many_arguments)]
    fn recurrence<const L: usize>(
        wm: &[Fx<L>; 18],
        g: i64,
        e: i64,
        f: u32,
        order: usize,
        x: &mut [Fx<L>],
        w: &mut [Fx<L>],
        recip: &[[u64; L]],
    ) -> Result<(), (usize, i64)> {
        // from units 2^(−2F) to 2^(−F), times s·2^g
        let shift_c = i64::from(f) - e - g;
        let total_bits = 64 * (2 * L as i64 + 1);
        if shift_c < 0 {
            return Err((1, LIMIT_BITS - shift_c));
        }
        let shift_c = shift_c.min(total_bits) as u32;
        for k in 0..order {
            for r in 0..3 {
                let mut acc = [0u64; ACC];
                for col in 0..3 {
                    mac(&mut acc, &wm[3 * r + col], &x[6 * k + col], 0);
                    mac(&mut acc, &wm[9 + 3 * r + col], &x[6 * k + 3 + col], 0);
                }
                w[3 * k + r] = finish(&acc, f, f, None).map_err(|l| (k.max(1), l))?;
            }
            let mut acc = [[0u64; ACC]; 6];
            for i in 0..=k {
                let wi = [w[3 * i], w[3 * i + 1], w[3 * i + 2]];
                let xj = &x[6 * (k - i)..6 * (k - i) + 6];
                for base in [0usize, 3] {
                    mac(&mut acc[base], &wi[1], &xj[base + 2], 0);
                    mac(&mut acc[base], &wi[2], &xj[base + 1], u64::MAX);
                    mac(&mut acc[base + 1], &wi[2], &xj[base], 0);
                    mac(&mut acc[base + 1], &wi[0], &xj[base + 2], u64::MAX);
                    mac(&mut acc[base + 2], &wi[0], &xj[base + 1], 0);
                    mac(&mut acc[base + 2], &wi[1], &xj[base], u64::MAX);
                }
            }
            for (comp, a) in acc.iter().enumerate() {
                x[6 * (k + 1) + comp] = finish(a, shift_c, f, if k == 0 { None } else { Some(&recip[k - 1]) })
                    .map_err(|l| (k + 1, l))?;
            }
        }
        Ok(())
    }
}

impl<R: Real> TaylorSystem<R> for QColumnsTaylor<R> {
    fn dim(&self) -> usize {
        6
    }
    fn scratch_len(&self, order: usize) -> usize {
        if self.w_f64.is_some() {
            // four permuted 6-vectors per order
            24 * (order + 1)
        } else {
            // 3 per order, accumulator, temporary, and the fixed-point
            // kernel's scale in the last value
            3 * (order + 1) + 3
        }
    }
    fn taylor_coefficients(&self, _t0: &R, order: usize, c: &mut [R], scratch: &mut [R]) {
        if let (Some((wm, a)), Some(c64), Some(sc64)) =
            (&self.w_f64, same_type_slice::<R, f64>(c), same_type_slice::<R, f64>(scratch))
        {
            return coefficients_f64(wm, *a, order, c64, sc64);
        }
        if let (Some(w1), Some(w3), Some(a), Some(c), Some(sc)) = (
            (&self.w1 as &dyn Any).downcast_ref::<Mat3<Mpfr>>(),
            (&self.w3 as &dyn Any).downcast_ref::<Mat3<Mpfr>>(),
            (&self.a as &dyn Any).downcast_ref::<Mpfr>(),
            same_type_slice::<R, Mpfr>(c),
            same_type_slice::<R, Mpfr>(scratch),
        ) {
            if let (Some(fw), Some(slot)) = (&self.w_fixed, sc.last_mut())
                && fixed::coefficients(fw, order, c, slot)
            {
                return;
            }
            return coefficients_mpfr(w1, w3, a, order, c, sc);
        }
        self.coefficients_generic(order, c, scratch)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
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
            let (a, b) = unsafe { (cauchy_cross(&v[0], &v[1], &v[2], &v[3]), cauchy_cross_avx(&v[0], &v[1], &v[2], &v[3])) };
            for i in 0..6 {
                assert_eq!(a[i].to_bits(), b[i].to_bits(), "length {len}, lane {i}");
            }
        }
    }

    /// The AVX and baseline builds of the whole f64 kernel agree bitwise.
    #[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
    #[test]
    fn avx_and_baseline_f64_kernels_agree_bitwise() {
        if !std::arch::is_x86_feature_detected!("avx") {
            return;
        }
        let s = Swimmer::paper_helix();
        let m = Model::new(s.d.p.clone(), Params::new(0.3, 1.1).unwrap());
        let sys = QColumnsTaylor::new(&m);
        let y = QColumns(m.clone()).state(&0.0, &Mat3::exp_so3(&Vec3([0.2, 0.5, -0.4])));
        let (wm, a) = sys.w_f64.unwrap();
        for order in [2usize, 15, 30] {
            let mut c1 = vec![0.0; 6 * (order + 1)];
            for i in 0..6 {
                c1[i * (order + 1)] = y[i];
            }
            let mut c2 = c1.clone();
            let mut sc = vec![0.0; sys.scratch_len(order)];
            coefficients_f64_base(&wm, a, order, &mut c1, &mut sc);
            // SAFETY: AVX was detected.
            unsafe { coefficients_f64_avx(&wm, a, order, &mut c2, &mut sc) };
            assert!(c1.iter().zip(&c2).all(|(x, y)| x.to_bits() == y.to_bits()), "order {order}");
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
                assert!(sys.w_fixed.is_some(), "{bits} bits: no fixed-point kernel");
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
                    assert!(fixed::coefficients(sys.w_fixed.as_ref().unwrap(), order, &mut fx, sc.last_mut().unwrap()));
                    let mut fl = base.clone();
                    coefficients_mpfr(&sys.w1, &sys.w3, &sys.a, order, &mut fl, &mut sc);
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
