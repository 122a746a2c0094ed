//! Taylor coefficients of (sysQ), for the Taylor integrator.
//!
//! (sysQ) is quadratic in Q: with w = a Q e₃ − P Q b (linear in Q),
//! Q̇ eⱼ = w × Q eⱼ. Only the columns c₁ = Q e₁ and c₃ = Q e₃ are integrated
//! (w depends on them alone; c₂ = c₃ × c₁), and their normalised Taylor
//! coefficients obey
//!
//! w⁽ᵏ⁾ = W₁ c₁⁽ᵏ⁾ + W₃ c₃⁽ᵏ⁾, W₁ = −sin ψ P, W₃ = a I − cos ψ P,
//!
//! cⱼ⁽ᵏ⁺¹⁾ = 1/(k+1) Σᵢ₌₀ᵏ w⁽ⁱ⁾ × cⱼ⁽ᵏ⁻ⁱ⁾,
//!
//! a Cauchy product per component: 12 multiply-adds per term, 6p² per step
//! of order p, computed in place without allocation.

use super::Model;
use crate::integrate::taylor::TaylorSystem;
use crate::linalg::Mat3;
use crate::real::Real;

/// (sysQ) on the columns Q e₁, Q e₃, as a [`TaylorSystem`]. The state is
/// laid out as [`super::QColumns`]: (c₁, c₃).
#[derive(Clone, Debug)]
pub struct QColumnsTaylor<R> {
    w1: Mat3<R>,
    w3: Mat3<R>,
}

impl<R: Real> QColumnsTaylor<R> {
    /// From the model.
    pub fn new(model: &Model<R>) -> Self {
        let pr = &model.params;
        let w1 = model.p.scale(&(-pr.sin_psi.clone()));
        let w3 = Mat3::identity(model.p.prec()).scale(&pr.a).sub(&model.p.scale(&pr.cos_psi));
        QColumnsTaylor { w1, w3 }
    }
}

impl<R: Real> TaylorSystem<R> for QColumnsTaylor<R> {
    fn dim(&self) -> usize {
        6
    }
    fn scratch_len(&self, order: usize) -> usize {
        3 * (order + 1) + 1
    }
    fn taylor_coefficients(&self, _t0: &R, order: usize, c: &mut [R], scratch: &mut [R]) {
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
