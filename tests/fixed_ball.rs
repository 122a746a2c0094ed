//! The fixed-point point coefficients of the validated integrator
//! (`magswim::validated::fixed_ball`) enclose the exact Taylor coefficients:
//! each ball holds the coefficient computed from the same data by the MPFR
//! ball recurrence at 1100 bits, whose radius is ~2⁻¹⁰⁰⁰; the radii are not
//! vacuous (some coefficient's error is a sizeable share of its radius, so a
//! radius a hundred times smaller would be refuted); data balls with radii
//! are enclosed at their corners.

use magswim::validated::fixed_ball::point_coefficients;
use magswim::validated::interval::{BMp, Ball};
use magswim::validated::taylor::{StepOptions, coefficients, suggest_step};
use rug::Float;

const REFERENCE_BITS: u32 = 1100;

/// W₁, W₃, a and a state x₀ (exact doubles), in the shape of (sysQ) at
/// (a, ψ) for a mobility-like matrix P.
struct Data {
    w1: [[f64; 3]; 3],
    w3: [[f64; 3]; 3],
    a: f64,
    x0: [f64; 6],
}

fn data(a: f64, psi: f64, seed: u64) -> Data {
    // a symmetric positive P with off-diagonal coupling, from the seed
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut next = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let mut p = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..=i {
            let v = if i == j { 0.6 + next() } else { 0.3 * next() };
            p[i][j] = v;
            p[j][i] = v;
        }
    }
    let (sn, cs) = (psi.sin(), psi.cos());
    let w1 = std::array::from_fn(|i| std::array::from_fn(|j| -sn * p[i][j]));
    let w3 = std::array::from_fn(|i| std::array::from_fn(|j| -cs * p[i][j]));
    // c₁ ⟂ c₃, unit
    let u = [0.6 + 0.1 * next(), 0.64, 0.48];
    let n = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt();
    let c1 = u.map(|x| x / n);
    let v = [-c1[1], c1[0], 0.0];
    let m = (v[0] * v[0] + v[1] * v[1]).sqrt();
    let c3 = v.map(|x| x / m);
    Data { w1, w3, a, x0: [c1[0], c1[1], c1[2], c3[0], c3[1], c3[2]] }
}

type Balls = ([[BMp; 3]; 3], [[BMp; 3]; 3], BMp, [BMp; 6]);

/// The data as balls at `prec` bits with radius `r` on W₁, W₃ and a, each
/// centre moved by `corner` × r (so the corners of the balls are exact data).
fn balls(d: &Data, prec: u32, r: f64, corner: f64) -> Balls {
    let b = |x: f64| {
        let m = Float::with_val(prec, x) + Float::with_val(prec, corner * r);
        Ball::new(m, r)
    };
    let w1 = std::array::from_fn(|i| std::array::from_fn(|j| b(d.w1[i][j])));
    let w3 = std::array::from_fn(|i| std::array::from_fn(|j| b(d.w3[i][j])));
    let x0 = std::array::from_fn(|i| Ball::new(Float::with_val(prec, d.x0[i]), 0.0));
    (w1, w3, b(d.a), x0)
}

/// The reference coefficients from exact data at 1100 bits.
fn reference(d: &Data, shift: f64, order: usize) -> Vec<[BMp; 6]> {
    let p = REFERENCE_BITS;
    let e = |x: f64| Ball::new(Float::with_val(p, x) + Float::with_val(p, shift), 0.0);
    let w1: [[BMp; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| e(d.w1[i][j])));
    let w3: [[BMp; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| e(d.w3[i][j])));
    let x0: [BMp; 6] = std::array::from_fn(|i| Ball::new(Float::with_val(p, d.x0[i]), 0.0));
    coefficients(&w1, &w3, &e(d.a), &x0, order)
}

/// Every reference ball inside the fixed-point ball; the largest
/// |centre − reference| / radius.
fn check(fixed: &[[BMp; 6]], refs: &[[BMp; 6]], what: &str) -> f64 {
    assert_eq!(fixed.len(), refs.len());
    let mut worst = 0.0f64;
    for (k, (f, r)) in fixed.iter().zip(refs).enumerate() {
        for j in 0..6 {
            assert!(r[j].r < 1e-280, "{what}: reference radius {:e} at k = {k}", r[j].r);
            let exact = f[j].r == 0.0 && r[j].r == 0.0 && r[j].m == f[j].m;
            assert!(exact || r[j].subset_of(&f[j]), "{what}: coefficient {k}, component {j}: reference {} not in ⟨{}, {:e}⟩", r[j].m, f[j].m, f[j].r);
            if f[j].r > 0.0 {
                let diff = Float::with_val(REFERENCE_BITS, &r[j].m - &f[j].m).to_f64().abs();
                worst = worst.max(diff / f[j].r);
            }
        }
    }
    worst
}

/// The largest radius of Σₖ c⁽ᵏ⁾hᵏ (Horner in balls).
fn step_radius(c: &[[BMp; 6]], h: f64) -> f64 {
    let prec = c[0][0].prec();
    let hb = BMp::exact(h, prec);
    let mut acc = c[c.len() - 1].clone();
    for k in (0..c.len() - 1).rev() {
        acc = std::array::from_fn(|j| acc[j].mul(&hb).add(&c[k][j]));
    }
    acc.iter().map(|b| b.r).fold(0.0, f64::max)
}

/// Exact data: every coefficient enclosed at 128, 256 and 448 bits (3, 5
/// and 8 limbs), at small and moderate a, with orders as the proofs use them.
#[test]
fn fixed_point_coefficients_enclose_the_exact_ones() {
    for (a, psi, seed) in [(1e-3, 0.2, 1u64), (0.5, 0.6, 2), (0.0159, 2.8, 3), (3.0, 1.4, 4)] {
        let d = data(a, psi, seed);
        for bits in [128u32, 256, 448] {
            let order = ((bits as f64 * std::f64::consts::LN_2 / 2.0).ceil() as usize) + 1;
            let (w1, w3, ab, x0) = balls(&d, bits, 0.0, 0.0);
            let fixed = point_coefficients(&w1, &w3, &ab, &x0, order).expect("in the kernel's range");
            let what = format!("a = {a}, ψ = {psi}, {bits} bits");
            let worst = check(&fixed, &reference(&d, 0.0, order), &what);
            // a radius a hundred times smaller would not hold the reference
            assert!(worst > 1e-2, "{what}: the radii are vacuous (largest error / radius {worst:e})");
            // the step's Taylor polynomial at the step size the proofs take
            // is as narrow as from the MPFR ball recurrence, to a factor 4
            let mpfr = coefficients(&w1, &w3, &ab, &x0, order);
            let h = suggest_step(&mpfr, &StepOptions::for_precision(bits));
            let (rf, rm) = (step_radius(&fixed, h), step_radius(&mpfr, h));

            assert!(rf <= 4.0 * rm, "{what}: radius of the step {rf:e} against {rm:e} from the MPFR ball recurrence");
        }
    }
}

/// Data balls of radius 10⁻⁵⁰: the coefficients of the data at both
/// corners (every entry at its lower, or every entry at its upper end) lie
/// in the enclosure.
#[test]
fn fixed_point_coefficients_enclose_every_datum_in_the_balls() {
    let r = 1e-50;
    for (a, psi, seed) in [(1e-3, 0.2, 5u64), (0.5, 0.6, 6)] {
        let d = data(a, psi, seed);
        let order = 90;
        let (w1, w3, ab, x0) = balls(&d, 256, r, 0.0);
        let fixed = point_coefficients(&w1, &w3, &ab, &x0, order).expect("in the kernel's range");
        for corner in [-1.0, 1.0] {
            check(&fixed, &reference(&d, corner * r, order), &format!("a = {a}, corner {corner}"));
        }
        // the centre's enclosure with the data taken as exact misses a corner
        let (w1p, w3p, abp, _) = balls(&d, 256, 0.0, 0.0);
        let narrow = point_coefficients(&w1p, &w3p, &abp, &x0, order).unwrap();
        let refs = reference(&d, r, order);
        assert!(
            (1..=order).any(|k| (0..6).any(|j| !refs[k][j].subset_of(&narrow[k][j]))),
            "the data radii must matter at this size"
        );
    }
}

/// Out of the kernel's range (more than 448 bits): none, and the ball
/// recurrence serves instead.
#[test]
fn above_eight_limbs_the_kernel_declines() {
    let d = data(1e-3, 0.2, 7);
    let (w1, w3, ab, x0) = balls(&d, 600, 0.0, 0.0);
    assert!(point_coefficients(&w1, &w3, &ab, &x0, 40).is_none());
}
