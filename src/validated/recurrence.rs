//! The Taylor recurrence of (sysQ) on the columns c₁ = Q e₁, c₃ = Q e₃ in
//! any arithmetic with [`Arith`] (balls, dual numbers): with
//! w = W₁ c₁ + W₃ c₃ + a c₃, cⱼ⁽ᵏ⁺¹⁾ = 1/(k+1) Σᵢ w⁽ⁱ⁾ × cⱼ⁽ᵏ⁻ⁱ⁾. Shared by
//! the validated integrator ([`super::taylor`]) and the scale guess of the
//! fixed-point kernel ([`super::fixed_ball`]).

use super::interval::Arith;

fn cross<T: Arith>(u: &[T; 3], v: &[T; 3]) -> [T; 3] {
    [
        u[1].a_mul(&v[2]).a_sub(&u[2].a_mul(&v[1])),
        u[2].a_mul(&v[0]).a_sub(&u[0].a_mul(&v[2])),
        u[0].a_mul(&v[1]).a_sub(&u[1].a_mul(&v[0])),
    ]
}

/// The normalised Taylor coefficients x⁽⁰⁾ … x⁽ᵒʳᵈᵉʳ⁾ of (sysQ) on (c₁, c₃)
/// from x⁽⁰⁾ = `x0`, for any arithmetic (balls, duals). `w1`, `w3`, `a` are
/// the constants of [`super::taylor::Field`] in that arithmetic.
pub fn coefficients<T: Arith>(w1: &[[T; 3]; 3], w3: &[[T; 3]; 3], a: &T, x0: &[T; 6], order: usize) -> Vec<[T; 6]> {
    let mut c: Vec<[T; 6]> = Vec::with_capacity(order + 1);
    let mut w: Vec<[T; 3]> = Vec::with_capacity(order + 1);
    c.push(x0.clone());
    for k in 0..order {
        // w⁽ᵏ⁾
        let ck = &c[k];
        let wk: [T; 3] = std::array::from_fn(|i| {
            let mut s = ck[3 + i].a_mul(a);
            for j in 0..3 {
                s = s.a_add(&w1[i][j].a_mul(&ck[j])).a_add(&w3[i][j].a_mul(&ck[3 + j]));
            }
            s
        });
        w.push(wk);
        let kp1 = x0[0].a_cst((k + 1) as f64);
        let mut next: [T; 6] = std::array::from_fn(|_| x0[0].a_cst(0.0));
        for col in 0..2 {
            let mut acc: [T; 3] = std::array::from_fn(|_| x0[0].a_cst(0.0));
            for i in 0..=k {
                let cj: [T; 3] = std::array::from_fn(|m| c[k - i][3 * col + m].clone());
                let t = cross(&w[i], &cj);
                for m in 0..3 {
                    acc[m] = acc[m].a_add(&t[m]);
                }
            }
            for m in 0..3 {
                next[3 * col + m] = acc[m].a_div(&kp1);
            }
        }
        c.push(next);
    }
    c
}

