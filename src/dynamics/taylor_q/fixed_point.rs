//! The recurrence at MPFR precisions in scaled fixed point.
//!
//! With s = 2^e, the scaled coefficients c̃⁽ᵏ⁾ = c⁽ᵏ⁾ sᵏ, w̃⁽ᵏ⁾ = w⁽ᵏ⁾ sᵏ obey
//! the same recurrence with a factor s: c̃⁽ᵏ⁺¹⁾ = s/(k+1) Σ w̃⁽ⁱ⁾ × c̃⁽ᵏ⁻ⁱ⁾.
//! When s is of the order of the radius of convergence the c̃⁽ᵏ⁾ are all of
//! moderate size, and the sums can be formed exactly in integer arithmetic:
//! a value is a sign and an L-limb magnitude m, x = m·2^(−F) with
//! F = 64L − 40 ≥ bits + 24 fractional bits; products are exact (2L limbs)
//! and summed exactly in a (2L+1)-limb two's-complement accumulator; each
//! coefficient is rounded once (truncated) to F bits. This replaces the two
//! MPFR calls per term (multiply, add — each with normalisation, rounding and
//! exponent handling) by L² word multiplications and 2L + 1 word additions.
//!
//! **Accuracy.** Every c̃⁽ᵏ⁾ carries an absolute error of a few units of
//! 2^(−F). In the step y(h) = Σ c̃⁽ᵏ⁾ (h/s)ᵏ it weighs (h/s)ᵏ ≤ max(1, (h/s)ᵖ),
//! and the step rule gives h ≤ safety·(ε̃/‖c⁽ᵖ⁾‖)^{1/p}, so (h/s)ᵖ ≤ ε̃/‖c̃⁽ᵖ⁾‖
//! for safety ≤ 1. The scale is accepted only if ‖c̃⁽ᵖ⁾‖ ≥ 2^(40−F), which
//! bounds the error of the step by p·2^(−F) + ε̃·2^(−40)·p: below both the
//! round-off of the floating-point recurrence (2^(−bits) per term) and the
//! tolerance. The top coefficients then keep ≥ 40 significant bits, so the
//! step size is the same as from the floating-point coefficients to
//! ~10⁻¹² relative.
//!
//! **Scale.** s is kept from the previous step (stored in the last scratch
//! value) and moved to put ‖c̃⁽ᵖ⁾‖ in the middle of its window
//! [2^(40−F), 2^36]; a step that overflows (a value ≥ 2^36) or whose top
//! coefficient falls below the window is recomputed with a corrected s. After
//! a few failed attempts (or for states ≥ 2^36, non-finite data, precisions
//! above 8 limbs) the caller falls back to the MPFR recurrence.

use rug::integer::Order;
use rug::ops::NegAssign;
use rug::{Assign, Float, Integer};

use crate::dynamics::Model;
use crate::linalg::Mat3;
use crate::real::Mpfr;

/// Integer bits of a value's L limbs (the rest is the fraction).
pub(crate) const INT_BITS: u32 = 40;
/// Values must stay below 2^LIMIT_BITS (else: overflow, smaller scale).
pub(crate) const LIMIT_BITS: i64 = 36;
/// Significant bits the top coefficient must keep (else: larger scale).
pub(crate) const TOP_BITS: i64 = 40;
/// Fraction bits beyond the working precision.
const GUARD_BITS: u32 = 24;
/// Largest number of limbs (precisions up to 448 bits).
const MAX_LIMBS: usize = 8;
const ACC: usize = 2 * MAX_LIMBS + 1;
/// Attempts at a scale before falling back to MPFR.
pub(crate) const MAX_ATTEMPTS: usize = 8;

/// Limbs for a working precision, if the fixed-point kernel covers it.
pub(crate) fn limbs_for(bits: u32) -> Option<usize> {
    let l = (bits + GUARD_BITS + INT_BITS).div_ceil(64) as usize;
    (l <= MAX_LIMBS).then_some(l)
}

/// A fixed-point value: sign mask (0 or all ones) and magnitude, m·2^(−F).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Fx<const L: usize> {
    pub(crate) neg: u64,
    pub(crate) mag: [u64; L],
}

impl<const L: usize> Fx<L> {
    pub(crate) const ZERO: Self = Fx { neg: 0, mag: [0; L] };
    /// ⌊log₂ m⌋ (None for zero).
    pub(crate) fn log2_mag(&self) -> Option<i64> {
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
pub(crate) fn reciprocal<const L: usize>(d: u64) -> [u64; L] {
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
pub(crate) fn to_fx<const L: usize>(x: &Float, shift: i64, f: u32, int: &mut Integer) -> Option<Fx<L>> {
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
/// [`crate::integrate::taylor::TaylorSystem::taylor_coefficients`]); `slot` keeps log₂ s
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
pub(crate) fn recurrence<const L: usize>(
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
