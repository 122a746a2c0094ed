//! The point part's Taylor coefficients at MPFR precisions in scaled fixed
//! point, with rigorous radii: the kernel of the non-rigorous MPFR
//! integrator ([`crate::dynamics::taylor_q`]'s fixed-point recurrence) for
//! the centres, and a recurrence of `f64` radii that bounds everything it
//! leaves out.
//!
//! **Centres.** With s = 2^e and W₃′ = W₃ + aI, the scaled coefficients
//! c̃⁽ᵏ⁾ = c⁽ᵏ⁾sᵏ obey c̃⁽ᵏ⁺¹⁾ = s/(k+1) Σᵢ w̃⁽ⁱ⁾ × c̃⁽ᵏ⁻ⁱ⁾,
//! w̃⁽ᵏ⁾ = W₁c̃₁⁽ᵏ⁾ + W₃′c̃₃⁽ᵏ⁾. The recurrence runs on fixed-point numbers
//! with F = 64L − 40 fraction bits (F ≥ bits + 24): Ŵ, the entries of
//! W₁ and W₃′ truncated to F bits after a scaling by 2^(−g) (exact), ĉ⁽⁰⁾
//! the initial point truncated, and every product summed exactly. Each ŵ⁽ᵏ⁾
//! is truncated once (error < 2^(g−F)); each ĉ⁽ᵏ⁺¹⁾ is truncated, divided
//! by k + 1 through a truncated reciprocal and truncated again: with m the
//! truncated magnitude and r = ⌊2^(64L)/d⌋ ∈ (2^(64L)/d − 1, 2^(64L)/d],
//! m r/2^(64L) ∈ (m/d − 1, m/d] (m < 2^(64L)), so the error is below
//! 1/d + 1 + 1 ≤ 3·2^(−F).
//!
//! **Radii** (componentwise, in the scaled units): with the true data
//! W ∈ Ŵ ± R_W and c̃⁽ᵏ⁾ ∈ ĉ⁽ᵏ⁾ ± ρ⁽ᵏ⁾,
//!
//! * ω⁽ᵏ⁾ = |Ŵ| ρ⁽ᵏ⁾ + R_W (|ĉ⁽ᵏ⁾| + ρ⁽ᵏ⁾) + 2^(g−F) bounds |w̃⁽ᵏ⁾ − ŵ⁽ᵏ⁾|;
//! * |u × v − û × v̂| ≤ (|û| + ω) ⊠ ρ + ω ⊠ |v̂| componentwise for
//!   |u − û| ≤ ω, |v − v̂| ≤ ρ, with (x ⊠ y)₁ = x₂y₃ + x₃y₂ (and cyclically),
//!   so ρ⁽ᵏ⁺¹⁾ = s/(k+1) Σᵢ [(|ŵ⁽ⁱ⁾| + ω⁽ⁱ⁾) ⊠ ρ⁽ᵏ⁻ⁱ⁾ + ω⁽ⁱ⁾ ⊠ |ĉ⁽ᵏ⁻ⁱ⁾|] +
//!   3·2^(−F) bounds |c̃⁽ᵏ⁺¹⁾ − ĉ⁽ᵏ⁺¹⁾|.
//!
//! The sums of non-negative products are formed in round-to-nearest and
//! then multiplied by 1 + 2⁻⁴⁰ and rounded up: a sum of n ≤ 4096 such
//! products is within (n + 1)·2⁻⁵³ < 2⁻⁴⁰ of its computed value (Higham,
//! *Accuracy and Stability of Numerical Algorithms*, §3.1), and n·2⁻¹⁰⁷⁴
//! more covers products that underflow. The recurrence is monotone in its
//! inputs, so each stored radius bounds the exact one by induction. The
//! coefficient c⁽ᵏ⁾ = c̃⁽ᵏ⁾ s⁻ᵏ is the ball ⟨ĉ⁽ᵏ⁾s⁻ᵏ rounded to the working
//! precision, ρ⁽ᵏ⁾ s⁻ᵏ rounded up, plus that rounding⟩.
//!
//! **Scale.** s is chosen, as in the non-rigorous kernel, so that
//! ‖c̃⁽ᵖ⁾‖ lies in [2^(40−F), 2^36] and no value overflows 2^36; its first
//! guess comes from the growth of the `f64`-ball recurrence to order 16 on the
//! same point, so that the result depends on the point alone. Out of range
//! (no scale found, more than 8 limbs, non-finite data): `None`, and the
//! caller runs the MPFR ball recurrence.

use rug::float::Round;
use rug::integer::Order;
use rug::ops::NegAssign;
use rug::{Assign, Float, Integer};

use super::interval::{B64, BMp, Ball, add_up, mul_up, up};
use super::recurrence::coefficients;
use crate::dynamics::taylor_q::fixed_point::{Fx, INT_BITS, LIMIT_BITS, MAX_ATTEMPTS, TOP_BITS, limbs_for, reciprocal, recurrence, to_fx};

/// 1 + 2⁻⁴⁰: the inflation of a round-to-nearest sum of non-negative
/// products (at most [`MAX_TERMS`] of them).
const SUM_INFLATION: f64 = 1.0 + 1.0 / 1_099_511_627_776.0;
/// The most products a radius sum may have for [`SUM_INFLATION`] to hold.
const MAX_TERMS: usize = 4096;
/// Order of the `f64` recurrence that guesses the scale.
const GUESS_ORDER: usize = 16;

/// The normalised Taylor coefficients x⁽⁰⁾ … x⁽ᵒʳᵈᵉʳ⁾ of (sysQ) on (c₁, c₃)
/// from `x0`, as MPFR balls: the same enclosures as the ball recurrence
/// [`coefficients`] (each ball holds the exact coefficient of
/// every solution from `x0` with data in the balls `w1`, `w3`, `a`), formed
/// in fixed point. `None` when out of the kernel's range.
pub fn point_coefficients(w1: &[[BMp; 3]; 3], w3: &[[BMp; 3]; 3], a: &BMp, x0: &[BMp; 6], order: usize) -> Option<Vec<[BMp; 6]>> {
    let prec = a.prec();
    let limbs = limbs_for(prec)?;
    if order == 0 || 6 * (order + 1) > MAX_TERMS {
        return None;
    }
    match limbs {
        1 => run::<1>(w1, w3, a, x0, order),
        2 => run::<2>(w1, w3, a, x0, order),
        3 => run::<3>(w1, w3, a, x0, order),
        4 => run::<4>(w1, w3, a, x0, order),
        5 => run::<5>(w1, w3, a, x0, order),
        6 => run::<6>(w1, w3, a, x0, order),
        7 => run::<7>(w1, w3, a, x0, order),
        _ => run::<8>(w1, w3, a, x0, order),
    }
}

/// 2^n as a double (n within the normal range).
fn pow2(n: i64) -> f64 {
    2f64.powi(n as i32)
}

/// An upper bound of |v|·2^(shift) as a double.
fn fx_abs_up<const L: usize>(v: &Fx<L>, shift: i64) -> f64 {
    let Some(i) = (0..L).rev().find(|&i| v.mag[i] != 0) else {
        return 0.0;
    };
    let (t, base) = if i == 0 {
        (u128::from(v.mag[0]), 0i64)
    } else {
        // the limbs below i − 1 add less than one unit of the top 128 bits
        ((u128::from(v.mag[i]) << 64 | u128::from(v.mag[i - 1])) + 1, 64 * (i as i64 - 1))
    };
    // t as f64 is within a relative 2⁻⁵³ of t
    let x = up(up(t as f64) * (1.0 + f64::EPSILON));
    up(x * pow2(base + shift))
}

/// x·2^n rounded up (to +∞ on overflow, to the next subnormal on underflow).
fn scale_up(x: f64, n: i64) -> f64 {
    if x == 0.0 {
        return 0.0;
    }
    let shifted = Float::with_val(53, x) << i32::try_from(n).unwrap_or(if n > 0 { i32::MAX } else { i32::MIN });
    shifted.to_f64_round(Round::Up)
}

/// The scale exponent e whose ‖c̃⁽ᵖ⁾‖ = ‖c⁽ᵖ⁾‖2^(ep) is near 2^target, from
/// the growth of the coefficients of the centres in `f64` balls up to order
/// 16 ([`coefficients`]).
fn guess_scale(w1: &[[BMp; 3]; 3], w3: &[[BMp; 3]; 3], a: &BMp, x0: &[BMp; 6], order: usize, target: i64) -> i64 {
    let mid = |b: &BMp| B64::exact(b.m.to_f64(), 53);
    let mat = |m: &[[BMp; 3]; 3]| -> [[B64; 3]; 3] { std::array::from_fn(|i| std::array::from_fn(|j| mid(&m[i][j]))) };
    let k_max = order.min(GUESS_ORDER);
    let c = coefficients(&mat(w1), &mat(w3), &mid(a), &std::array::from_fn(|i| mid(&x0[i])), k_max);
    let n = c[k_max].iter().fold(0.0f64, |m, x| m.max(x.m.abs()));
    if !(n > 0.0 && n.is_finite()) {
        return 0;
    }
    // ‖c⁽ᵏ⁾‖ ≈ ρ⁻ᵏ: log₂ρ ≈ −log₂n/k, and e = target/p + log₂ρ
    (target as f64 / order as f64 - n.log2() / k_max as f64).round() as i64
}

#[allow(clippy::needless_range_loop)]
fn run<const L: usize>(w1: &[[BMp; 3]; 3], w3: &[[BMp; 3]; 3], a: &BMp, x0: &[BMp; 6], order: usize) -> Option<Vec<[BMp; 6]>> {
    let prec = a.prec();
    let f = 64 * L as u32 - INT_BITS;
    let fi = i64::from(f);
    let mut int = Integer::new();
    // W₁ and W₃′ = W₃ + aI: centres at twice the precision and more, radii
    let ext = 2 * prec + 64;
    let mut wmid: Vec<Float> = Vec::with_capacity(18);
    let mut wrad = [0.0f64; 18];
    for (half, m) in [w1, w3].into_iter().enumerate() {
        for r in 0..3 {
            for c in 0..3 {
                let idx = 9 * half + 3 * r + c;
                let b = &m[r][c];
                if half == 1 && r == c {
                    let (x, ord) = Float::with_val_round(ext, &b.m + &a.m, Round::Nearest);
                    let e = if ord == std::cmp::Ordering::Equal { 0.0 } else { mul_up(x.to_f64().abs(), pow2(2 - i64::from(ext))) };
                    wrad[idx] = add_up(add_up(b.r, a.r), e);
                    wmid.push(x);
                } else {
                    wrad[idx] = b.r;
                    wmid.push(Float::with_val(ext, &b.m));
                }
            }
        }
    }
    if wmid.iter().any(|x| !x.is_finite()) || wrad.iter().any(|r| !r.is_finite()) {
        return None;
    }
    // scale 2^(−g) so that the entries are below 1
    let g = wmid.iter().filter_map(|x| x.get_exp()).map(i64::from).max().unwrap_or(0);
    let mut wm = [Fx::<L>::ZERO; 18];
    for i in 0..18 {
        wm[i] = to_fx::<L>(&wmid[i], fi - g, f, &mut int)?;
        // truncation: below one unit of 2^(g−F)
        wrad[i] = add_up(wrad[i], pow2(g - fi));
    }
    let wabs: [f64; 18] = std::array::from_fn(|i| fx_abs_up(&wm[i], g - fi));
    let s_len = order + 1;
    let mut x = vec![Fx::<L>::ZERO; 6 * s_len];
    let mut w = vec![Fx::<L>::ZERO; 3 * s_len];
    let mut rho = vec![[0.0f64; 6]; s_len];
    for comp in 0..6 {
        if !x0[comp].m.is_finite() || !x0[comp].r.is_finite() {
            return None;
        }
        x[comp] = to_fx::<L>(&x0[comp].m, fi, f, &mut int)?;
        rho[0][comp] = add_up(x0[comp].r, pow2(-fi));
    }
    let recip: Vec<[u64; L]> = (0..order).map(|k| reciprocal::<L>(k as u64 + 2)).collect();
    let target = (LIMIT_BITS + TOP_BITS - fi) / 2;
    let p = order as i64;
    let mut e = guess_scale(w1, w3, a, x0, order, target);
    let mut done = false;
    for _ in 0..MAX_ATTEMPTS {
        if let Err((k, l2)) = recurrence(&wm, g, e, f, order, &mut x, &mut w, &recip) {
            e -= (l2 / k as i64).max(0) + 1;
            continue;
        }
        let top = (0..6).filter_map(|comp| x[6 * order + comp].log2_mag()).max().map(|l| l - fi);
        match top {
            Some(t) if t >= TOP_BITS - fi => {
                done = true;
                break;
            }
            Some(t) => e += ((target - t) / p).max(1),
            None => e += (fi / p).max(1),
        }
    }
    if !done {
        return None;
    }
    // |ĉ⁽ᵏ⁾| and |ŵ⁽ᵏ⁾| (real units of the scaled coefficients)
    let cabs: Vec<[f64; 6]> = (0..s_len).map(|k| std::array::from_fn(|j| fx_abs_up(&x[6 * k + j], -fi))).collect();
    let ws: Vec<[f64; 3]> = (0..order).map(|k| std::array::from_fn(|r| fx_abs_up(&w[3 * k + r], g - fi))).collect();
    let unit_w = pow2(g - fi);
    let unit_c = mul_up(3.0, pow2(-fi));
    let s = pow2(e);
    let mut omega: Vec<[f64; 3]> = Vec::with_capacity(order);
    let mut amp: Vec<[f64; 3]> = Vec::with_capacity(order);
    for k in 0..order {
        // ω⁽ᵏ⁾: 12 products per component
        let (rk, ck) = (rho[k], cabs[k]);
        let om: [f64; 3] = std::array::from_fn(|r| {
            let mut sum = 0.0;
            for col in 0..3 {
                for half in 0..2 {
                    let (idx, j) = (9 * half + 3 * r + col, 3 * half + col);
                    sum += wabs[idx] * rk[j] + wrad[idx] * (ck[j] + rk[j]);
                }
            }
            add_up(add_up(up(sum * SUM_INFLATION), 24.0 * 5e-324), unit_w)
        });
        amp.push(std::array::from_fn(|r| add_up(ws[k][r], om[r])));
        omega.push(om);
        // ρ⁽ᵏ⁺¹⁾: 4(k + 1) products per component
        let factor = up(s / (k + 1) as f64);
        let mut next = [0.0f64; 6];
        for base in [0usize, 3] {
            let mut acc = [0.0f64; 3];
            for i in 0..=k {
                let (am, om, rr, cc) = (&amp[i], &omega[i], &rho[k - i], &cabs[k - i]);
                let (r, c) = (&rr[base..base + 3], &cc[base..base + 3]);
                acc[0] += am[1] * r[2] + am[2] * r[1] + om[1] * c[2] + om[2] * c[1];
                acc[1] += am[2] * r[0] + am[0] * r[2] + om[2] * c[0] + om[0] * c[2];
                acc[2] += am[0] * r[1] + am[1] * r[0] + om[0] * c[1] + om[1] * c[0];
            }
            let under = 4.0 * (k + 1) as f64 * 5e-324;
            for m in 0..3 {
                next[base + m] = add_up(mul_up(add_up(up(acc[m] * SUM_INFLATION), under), factor), unit_c);
            }
        }
        rho[k + 1] = next;
    }
    // c⁽ᵏ⁾ = c̃⁽ᵏ⁾ s⁻ᵏ: the exact fixed-point value, rounded to the working
    // precision, and the radius scaled (rounded up)
    let mut out: Vec<[BMp; 6]> = Vec::with_capacity(s_len);
    out.push(x0.clone());
    let mut exact = Float::new(64 * L as u32 + 64);
    for k in 1..=order {
        let shift = fi + e * k as i64;
        let row: [BMp; 6] = std::array::from_fn(|j| {
            let v = &x[6 * k + j];
            int.assign_digits(&v.mag, Order::Lsf);
            exact.assign(&int);
            exact >>= i32::try_from(shift).unwrap_or(if shift > 0 { i32::MAX } else { i32::MIN });
            if v.neg != 0 {
                exact.neg_assign();
            }
            Ball::<Float>::from_float(&exact, prec).inflate(scale_up(rho[k][j], -e * k as i64))
        });
        out.push(row);
    }
    Some(out)
}
