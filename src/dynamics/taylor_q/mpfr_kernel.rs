//! The MPFR kernels of the (sysQ) Taylor recurrence (see [`super`]): the
//! scaled fixed-point recurrence ([`super::fixed_point`]) where it applies, else
//! the floating-point one below.

use rug::Assign;

use super::{QColumnsTaylor, fixed_point as fixed};
use crate::linalg::Mat3;
use crate::real::Mpfr;

/// The kernel for MPFR: fixed point at ≤ 448 bits (its scale kept in the last
/// scratch value between calls), the floating-point recurrence otherwise or
/// when the fixed-point kernel declines the state.
pub(super) fn coefficients(sys: &QColumnsTaylor<Mpfr>, order: usize, c: &mut [Mpfr], scratch: &mut [Mpfr]) {
    if let (Some(fw), Some(slot)) = (&sys.prepared.fixed, scratch.last_mut())
        && fixed::coefficients(fw, order, c, slot)
    {
        return;
    }
    coefficients_mpfr(&sys.w1, &sys.w3, &sys.a, order, c, scratch)
}
/// The MPFR recurrence: each product into the temporary `tmp`, then added,
/// in place in the caller's storage (`w`: 3 values per order).
pub(super) fn coefficients_mpfr(w1: &Mat3<Mpfr>, w3: &Mat3<Mpfr>, a: &Mpfr, order: usize, c: &mut [Mpfr], scratch: &mut [Mpfr]) {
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
