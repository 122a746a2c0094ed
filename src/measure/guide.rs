//! The guiding system (guide) of section 4 integrated on its own: the frame
//! c of the near-identity transformation, dcᵢ/dt = (g⁽¹⁾ + g⁽²⁾/a) × cᵢ,
//! compared by `high-a/guiding-system` with the full equation.

use crate::dynamics::Params;
use crate::error::ClaimError;
use crate::integrate::dop853::{Dop853, Dop853Options};
use crate::integrate::{OdeSystem, Stepper, integrate_to};
use crate::linalg::{Mat3, Vec3};
use crate::paper::high_a::{Frame, g1_printed, g2_printed};
use crate::real::Real;

/// The guiding system (guide) in the time t: dcᵢ/dt = (g⁽¹⁾ + g⁽²⁾/a) × cᵢ
/// with the printed g⁽¹⁾, g⁽²⁾; state (c₁, c₂, c₃), 9 components. Without
/// `second_order` it is (guide0).
#[derive(Clone, Debug)]
pub struct Guide<R> {
    /// P.
    pub p: Mat3<R>,
    /// (a, ψ).
    pub params: Params<R>,
    /// Keep the ε g⁽²⁾ term.
    pub second_order: bool,
    /// The factor of g⁽²⁾: 1 for the printed system; another value plants
    /// an error in it (the power of `high-a/guiding-system` is measured by
    /// re-running the study with it).
    pub g2_factor: f64,
}

impl<R: Real> Guide<R> {
    /// The angular velocity g⁽¹⁾ + ε g⁽²⁾ at c.
    pub fn omega(&self, c: &Frame<R>) -> Vec3<R> {
        let g1 = g1_printed(&self.p, &self.params, c);
        if self.second_order {
            let eps = self.params.a.like(self.g2_factor) / &self.params.a;
            g1.axpy(&eps, &g2_printed(&self.p, &self.params, c))
        } else {
            g1
        }
    }
}

fn frame_from_slice<R: Real>(y: &[R]) -> Frame<R> {
    let v = |k: usize| Vec3([y[3 * k].clone(), y[3 * k + 1].clone(), y[3 * k + 2].clone()]);
    [v(0), v(1), v(2)]
}

impl<R: Real> OdeSystem<R> for Guide<R> {
    fn dim(&self) -> usize {
        9
    }
    fn rhs(&self, _t: &R, y: &[R], dy: &mut [R]) {
        let c = frame_from_slice(y);
        let w = self.omega(&c);
        for (k, ck) in c.iter().enumerate() {
            let [x, yy, z] = w.cross(ck).0;
            dy[3 * k] = x;
            dy[3 * k + 1] = yy;
            dy[3 * k + 2] = z;
        }
    }
}

/// The guiding system sampled at `times` (increasing, ≥ 0) from c(0) = c0,
/// by DOP853 at `tol` with dense output.
pub fn guide_samples(g: &Guide<f64>, c0: &Frame<f64>, times: &[f64], tol: f64) -> Result<Vec<Frame<f64>>, ClaimError> {
    let y0: Vec<f64> = c0.iter().flat_map(|v| v.0).collect();
    let mut st = Dop853::new(g, 0.0, &y0, Dop853Options::with_tol(tol))?;
    let mut out = Vec::with_capacity(times.len());
    let mut next = 0usize;
    while next < times.len() && times[next] <= 0.0 {
        out.push(c0.clone());
        next += 1;
    }
    let Some(&t_end) = times.last() else { return Ok(out) };
    let mut y = vec![0.0; 9];
    integrate_to(&mut st, &t_end, &Default::default(), |s| {
        while next < times.len() && times[next] <= *s.t() {
            s.dense(&times[next], &mut y);
            out.push(frame_from_slice(&y));
            next += 1;
        }
        std::ops::ControlFlow::Continue(())
    })?;
    Ok(out)
}
