//! The f64 kernel of the (sysQ) Taylor recurrence (see [`super`]).

use super::QColumnsTaylor;

/// The kernel for f64: W₁, W₃ row-major (copied per call: 18 values against
/// the 6p² multiply-adds of the recurrence), then [`coefficients_f64`].
pub(super) fn coefficients(sys: &QColumnsTaylor<f64>, order: usize, c: &mut [f64], scratch: &mut [f64]) {
    let wm = flat_w(sys);
    coefficients_f64(&wm, sys.a, order, c, scratch)
}

/// W₁, W₃ row-major.
pub(super) fn flat_w(sys: &QColumnsTaylor<f64>) -> [[f64; 9]; 2] {
    let mut out = [[0.0; 9]; 2];
    for (o, m) in out.iter_mut().zip([&sys.w1, &sys.w3]) {
        for r in 0..3 {
            o[3 * r..3 * r + 3].copy_from_slice(&m.0[r]);
        }
    }
    out
}

/// Scratch values the f64 kernel needs: four permuted 6-vectors per order.
pub(super) fn scratch_len(order: usize) -> usize {
    24 * (order + 1)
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
///
/// The intrinsics (and the `unsafe` they need) are kept because they were
/// measured to matter: the same recurrence with the Cauchy sums as plain
/// loops, left to the auto-vectoriser, took 213–295 µs against heyoka's
/// 196–237 µs on the six-component problem of `cargo bench --bench peers`
/// (baseline build), and 220–288 µs against 220–255 µs compiled for AVX
/// through `#[target_feature]`; with the intrinsics, 176–214 µs against
/// 199–264 µs measured alongside them (six runs each). The safe SIMD of
/// `pulp` ([`coefficients_f64_pulp`], AVX2 registers of 4 lanes and the last
/// two components as scalars) is slower: best of 20 in three runs of
/// `cargo bench --bench peers -- --quick`, 127.8–142.4 µs against the
/// intrinsics' 118.0–131.6 µs (8 % slower every time) and heyoka's 6-component
/// 101.1–112.8 µs, so the intrinsics stay the default; the pulp build is kept
/// beside them, tested bitwise equal, as a row of that benchmark.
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
pub(super) fn coefficients_f64_base(wm: &[[f64; 9]; 2], a: f64, order: usize, c: &mut [f64], scratch: &mut [f64]) {
    coefficients_f64_body!(cauchy_sum_base, wm, a, order, c, scratch)
}

/// The f64 recurrence compiled for AVX.
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
#[target_feature(enable = "avx")]
pub(super) fn coefficients_f64_avx(wm: &[[f64; 9]; 2], a: f64, order: usize, c: &mut [f64], scratch: &mut [f64]) {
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

/// The f64 recurrence through `pulp`: safe SIMD, the instruction set chosen
/// at run time (AVX2 with its 4-lane registers where the CPU has it, else
/// the baseline). The Cauchy sums take the first lanes of each 6-vector in
/// SIMD registers and the rest as scalars; the operations and their order
/// are those of the other builds (no fused multiply-add), so the results
/// agree bitwise. Measured against the intrinsics in `cargo bench --bench
/// peers` (see [`coefficients_f64`]).
pub(super) fn coefficients_f64_pulp(wm: &[[f64; 9]; 2], a: f64, order: usize, c: &mut [f64], scratch: &mut [f64]) {
    struct Kernel<'a> {
        wm: &'a [[f64; 9]; 2],
        a: f64,
        order: usize,
        c: &'a mut [f64],
        scratch: &'a mut [f64],
    }
    impl pulp::WithSimd for Kernel<'_> {
        type Output = ();
        #[inline(always)]
        fn with_simd<S: pulp::Simd>(self, simd: S) {
            let Kernel { wm, a, order, c, scratch } = self;
            let cauchy = |wy: &[[f64; 6]], xz: &[[f64; 6]], wz: &[[f64; 6]], xy: &[[f64; 6]]| cauchy_pulp(simd, wy, xz, wz, xy);
            coefficients_f64_body!(cauchy, wm, a, order, c, scratch)
        }
    }
    pulp::Arch::new().dispatch(Kernel { wm, a, order, c, scratch })
}

/// Σᵢ (wyᵢ ∘ xz₍ₖ₋ᵢ₎ − wzᵢ ∘ xy₍ₖ₋ᵢ₎) in `pulp`'s registers of `S`.
#[inline(always)]
fn cauchy_pulp<S: pulp::Simd>(simd: S, wy: &[[f64; 6]], xz: &[[f64; 6]], wz: &[[f64; 6]], xy: &[[f64; 6]]) -> [f64; 6] {
    let mut pos = [0.0f64; 6];
    let mut neg = [0.0f64; 6];
    let terms = wy.iter().zip(xz.iter().rev()).zip(wz.iter().zip(xy.iter().rev()));
    for ((a, b), (d, e)) in terms {
        let (ph, pt) = S::as_mut_simd_f64s(&mut pos);
        let (ah, at) = S::as_simd_f64s(a);
        let (bh, bt) = S::as_simd_f64s(b);
        for ((p, x), y) in ph.iter_mut().zip(ah).zip(bh) {
            *p = simd.add_f64s(*p, simd.mul_f64s(*x, *y));
        }
        for ((p, x), y) in pt.iter_mut().zip(at).zip(bt) {
            *p += x * y;
        }
        let (nh, nt) = S::as_mut_simd_f64s(&mut neg);
        let (dh, dt) = S::as_simd_f64s(d);
        let (eh, et) = S::as_simd_f64s(e);
        for ((n, x), y) in nh.iter_mut().zip(dh).zip(eh) {
            *n = simd.add_f64s(*n, simd.mul_f64s(*x, *y));
        }
        for ((n, x), y) in nt.iter_mut().zip(dt).zip(et) {
            *n += x * y;
        }
    }
    let mut out = [0.0; 6];
    for comp in 0..6 {
        out[comp] = pos[comp] - neg[comp];
    }
    out
}

/// Σᵢ (wyᵢ ∘ xz₍ₖ₋ᵢ₎ − wzᵢ ∘ xy₍ₖ₋ᵢ₎) over the orders i = 0 … k (∘:
/// element-wise), in SSE2 pairs on x86-64 (part of its baseline).
#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
#[target_feature(enable = "sse2")]
pub(super) fn cauchy_cross(wy: &[[f64; 6]], xz: &[[f64; 6]], wz: &[[f64; 6]], xy: &[[f64; 6]]) -> [f64; 6] {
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
pub(super) fn cauchy_cross_avx(wy: &[[f64; 6]], xz: &[[f64; 6]], wz: &[[f64; 6]], xy: &[[f64; 6]]) -> [f64; 6] {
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
