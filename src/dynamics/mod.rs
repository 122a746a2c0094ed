//! The dynamics of section 2 in its four forms, generic over [`Real`].
//!
//! The body's angular velocity is ω = P B (ovw, defomega) with P = M₂₂\[m×\],
//! and B is the unit field in body components.
//!
//! | form | state | equation | label |
//! |---|---|---|---|
//! | [`LabForm`] | e₁, e₂, e₃ (lab frame, body components) | ėᵢ = −(P B) × eᵢ, B = sin ψ (cos(at) e₁ + sin(at) e₂) + cos ψ e₃ | (syses) |
//! | [`QForm`] | Q (9 entries, row-major) | Q̇ = \[(a Q e₃ − P Q b) ×\] Q, b = (sin ψ, 0, cos ψ) | (sysQ) |
//! | [`EbForm`] | e₃, B | ė₃ = −(P B) × e₃, Ḃ = (a e₃ − P B) × B | (syseB) |
//! | [`QuatForm`] | q = (q₁, q₂, q₃, q₄), q₄ scalar | q̇ = ½ Fᵀ(q) u(q) \[− ½(‖q‖² − 1) q\] | (quaternion form \[corrected\]) |
//! | [`QColumns`] | Q e₁, Q e₃ | the first and third columns of (sysQ); Q e₂ = Q e₃ × Q e₁ | (sysQ) |
//!
//! Q maps magnetic-frame components to body components (defQ: Q = Rᵀ R₃(at)),
//! so B = Q b, the lab axis e₃ is Q e₃ in body components, and the magnetic
//! moment seen in the magnetic frame is Qᵀm.

pub mod taylor_q;

use crate::error::ParamError;
use crate::integrate::OdeSystem;
use crate::linalg::{Mat3, Vec3};
use crate::real::Real;

/// The control parameters: Mason number a > 0 and cone angle ψ ∈ (0, π).
#[derive(Clone, Debug, PartialEq)]
pub struct Params<R> {
    /// Mason number a.
    pub a: R,
    /// Cone angle ψ.
    pub psi: R,
    /// sin ψ.
    pub sin_psi: R,
    /// cos ψ.
    pub cos_psi: R,
}

impl<R: Real> Params<R> {
    /// Validated parameters.
    pub fn new(a: R, psi: R) -> Result<Self, ParamError> {
        let zero = a.zero_like();
        if !a.is_finite() || a <= zero {
            return Err(ParamError::Mason(a.to_f64()));
        }
        let pi = R::pi(psi.prec());
        if !psi.is_finite() || psi <= zero || psi >= pi {
            return Err(ParamError::Psi(psi.to_f64()));
        }
        let (sin_psi, cos_psi) = (psi.sin(), psi.cos());
        Ok(Params { a, psi, sin_psi, cos_psi })
    }
    /// From f64 values at precision `prec` (decimal-exact for MPFR when the
    /// f64 is the shortest representation of a short decimal).
    pub fn from_f64(a: f64, psi: f64, prec: u32) -> Result<Self, ParamError> {
        if !a.is_finite() || a <= 0.0 {
            return Err(ParamError::Mason(a));
        }
        if !psi.is_finite() || psi <= 0.0 || psi >= std::f64::consts::PI {
            return Err(ParamError::Psi(psi));
        }
        let conv = |x: f64| R::parse_decimal(&format!("{x:?}"), prec).unwrap_or_else(|| R::from_f64(x, prec));
        Self::new(conv(a), conv(psi))
    }
    /// ς = sign(cos ψ) (+1 at ψ = π/2).
    pub fn varsigma(&self) -> R {
        self.cos_psi.signum_like()
    }
    /// b = (sin ψ, 0, cos ψ): the field in the magnetic frame (defB).
    pub fn b(&self) -> Vec3<R> {
        Vec3([self.sin_psi.clone(), self.sin_psi.zero_like(), self.cos_psi.clone()])
    }
    /// Precision.
    pub fn prec(&self) -> u32 {
        self.a.prec()
    }
}

/// P and (a, ψ): everything the right-hand sides need.
#[derive(Clone, Debug, PartialEq)]
pub struct Model<R> {
    /// P = M₂₂\[m×\].
    pub p: Mat3<R>,
    /// Parameters.
    pub params: Params<R>,
}

impl<R: Real> Model<R> {
    /// New model.
    pub fn new(p: Mat3<R>, params: Params<R>) -> Self {
        Model { p, params }
    }
    /// The angular velocity of the magnetic frame relative to the body,
    /// w = a Q e₃ − P Q b, from the columns of Q.
    pub fn w(&self, q1: &Vec3<R>, q3: &Vec3<R>) -> Vec3<R> {
        let pr = &self.params;
        let bb = q1.scale(&pr.sin_psi).axpy(&pr.cos_psi, q3);
        q3.scale(&pr.a).sub(&self.p.mul_vec(&bb))
    }
    /// Q̇ of (sysQ).
    pub fn q_dot(&self, q: &Mat3<R>) -> Mat3<R> {
        let w = self.w(&q.col(0), &q.col(2));
        let c = |j: usize| w.cross(&q.col(j));
        Mat3::from_cols(&c(0), &c(1), &c(2))
    }
    /// B(t) in body components from the lab frame (syses).
    pub fn field_lab(&self, t: &R, e: &[Vec3<R>; 3]) -> Vec3<R> {
        let pr = &self.params;
        let at = pr.a.clone() * t;
        let (s, c) = (at.sin(), at.cos());
        e[0].scale(&(pr.sin_psi.clone() * &c)).axpy(&(pr.sin_psi.clone() * &s), &e[1]).axpy(&pr.cos_psi, &e[2])
    }
}

fn vec_at<R: Real>(y: &[R], k: usize) -> Vec3<R> {
    Vec3([y[3 * k].clone(), y[3 * k + 1].clone(), y[3 * k + 2].clone()])
}
fn put<R: Real>(dy: &mut [R], k: usize, v: Vec3<R>) {
    let [x, y, z] = v.0;
    dy[3 * k] = x;
    dy[3 * k + 1] = y;
    dy[3 * k + 2] = z;
}

/// A form of the dynamics: an ODE plus the map from its state to Q.
pub trait Form<R: Real>: OdeSystem<R> {
    /// The rotation Q(t) the state stands for.
    fn rotation(&self, t: &R, y: &[R]) -> Mat3<R>;
    /// The state that stands for Q at time t.
    fn state(&self, t: &R, q: &Mat3<R>) -> Vec<R>;
    /// The model.
    fn model(&self) -> &Model<R>;
    /// Short name.
    fn name(&self) -> &'static str;
}

/// (syses): the lab frame in body components, non-autonomous.
#[derive(Clone, Debug)]
pub struct LabForm<R>(pub Model<R>);
/// (sysQ): the full matrix Q.
#[derive(Clone, Debug)]
pub struct QForm<R>(pub Model<R>);
/// (syseB): the rotation axis e₃ and the field B in body components.
#[derive(Clone, Debug)]
pub struct EbForm<R>(pub Model<R>);
/// (quaternion form) and, with `corrected`, (quaternion form corrected).
#[derive(Clone, Debug)]
pub struct QuatForm<R> {
    /// Model.
    pub model: Model<R>,
    /// Add the norm correction −½(‖q‖² − 1) q.
    pub corrected: bool,
}
/// The first and third columns of (sysQ).
#[derive(Clone, Debug)]
pub struct QColumns<R>(pub Model<R>);

impl<R: Real> OdeSystem<R> for LabForm<R> {
    fn dim(&self) -> usize {
        9
    }
    fn rhs(&self, t: &R, y: &[R], dy: &mut [R]) {
        let e = [vec_at(y, 0), vec_at(y, 1), vec_at(y, 2)];
        let omega = self.0.p.mul_vec(&self.0.field_lab(t, &e));
        for (k, ek) in e.iter().enumerate() {
            put(dy, k, ek.cross(&omega));
        }
    }
}

impl<R: Real> Form<R> for LabForm<R> {
    fn rotation(&self, t: &R, y: &[R]) -> Mat3<R> {
        let e = Mat3::from_cols(&vec_at(y, 0), &vec_at(y, 1), &vec_at(y, 2));
        e.mul_mat(&Mat3::rot3(&(self.0.params.a.clone() * t)))
    }
    fn state(&self, t: &R, q: &Mat3<R>) -> Vec<R> {
        let e = q.mul_mat(&Mat3::rot3(&(-(self.0.params.a.clone() * t))));
        (0..3).flat_map(|j| e.col(j).0).collect()
    }
    fn model(&self) -> &Model<R> {
        &self.0
    }
    fn name(&self) -> &'static str {
        "syses"
    }
}

impl<R: Real> OdeSystem<R> for QForm<R> {
    fn dim(&self) -> usize {
        9
    }
    fn rhs(&self, _t: &R, y: &[R], dy: &mut [R]) {
        let q = Mat3([
            [y[0].clone(), y[1].clone(), y[2].clone()],
            [y[3].clone(), y[4].clone(), y[5].clone()],
            [y[6].clone(), y[7].clone(), y[8].clone()],
        ]);
        let qd = self.0.q_dot(&q);
        for i in 0..3 {
            for j in 0..3 {
                dy[3 * i + j] = qd.0[i][j].clone();
            }
        }
    }
}

impl<R: Real> Form<R> for QForm<R> {
    fn rotation(&self, _t: &R, y: &[R]) -> Mat3<R> {
        Mat3([
            [y[0].clone(), y[1].clone(), y[2].clone()],
            [y[3].clone(), y[4].clone(), y[5].clone()],
            [y[6].clone(), y[7].clone(), y[8].clone()],
        ])
    }
    fn state(&self, _t: &R, q: &Mat3<R>) -> Vec<R> {
        q.0.iter().flatten().cloned().collect()
    }
    fn model(&self) -> &Model<R> {
        &self.0
    }
    fn name(&self) -> &'static str {
        "sysQ"
    }
}

impl<R: Real> OdeSystem<R> for EbForm<R> {
    fn dim(&self) -> usize {
        6
    }
    fn rhs(&self, _t: &R, y: &[R], dy: &mut [R]) {
        let (e3, b) = (vec_at(y, 0), vec_at(y, 1));
        let pb = self.0.p.mul_vec(&b);
        put(dy, 0, e3.cross(&pb));
        let v = e3.scale(&self.0.params.a).sub(&pb);
        put(dy, 1, v.cross(&b));
    }
}

impl<R: Real> Form<R> for EbForm<R> {
    fn rotation(&self, _t: &R, y: &[R]) -> Mat3<R> {
        let (e3, b) = (vec_at(y, 0), vec_at(y, 1));
        q_from_e3_b(&e3, &b, &self.0.params)
    }
    fn state(&self, _t: &R, q: &Mat3<R>) -> Vec<R> {
        let e3 = q.col(2);
        let b = q.mul_vec(&self.0.params.b());
        e3.0.into_iter().chain(b.0).collect()
    }
    fn model(&self) -> &Model<R> {
        &self.0
    }
    fn name(&self) -> &'static str {
        "syseB"
    }
}

/// Q from e₃ and B (section 2.1, needs sin ψ ≠ 0): Q e₁ = (B − cos ψ e₃)/sin ψ,
/// Q e₃ = e₃, Q e₂ = Q e₃ × Q e₁.
pub fn q_from_e3_b<R: Real>(e3: &Vec3<R>, b: &Vec3<R>, p: &Params<R>) -> Mat3<R> {
    let c1 = b.axpy(&(-p.cos_psi.clone()), e3).scale(&(p.sin_psi.like(1.0) / &p.sin_psi));
    let c2 = e3.cross(&c1);
    Mat3::from_cols(&c1, &c2, e3)
}

impl<R: Real> QuatForm<R> {
    /// u(q; a, ψ) = a Q(q) e₃ − P Q(q) b.
    fn u(&self, q: &[R]) -> Vec3<R> {
        let qq = quat_to_rotation(q);
        self.model.w(&qq.col(0), &qq.col(2))
    }
}

impl<R: Real> OdeSystem<R> for QuatForm<R> {
    fn dim(&self) -> usize {
        4
    }
    fn rhs(&self, _t: &R, q: &[R], dq: &mut [R]) {
        let u = self.u(q);
        let [u1, u2, u3] = &u.0;
        let (q1, q2, q3, q4) = (&q[0], &q[1], &q[2], &q[3]);
        let half = u1.like(0.5);
        // ½ Fᵀ(q) u, F of (quaternion form)
        let mut d = [u1.zero_like(), u1.zero_like(), u1.zero_like(), u1.zero_like()];
        d[0].add_mul(q4, u1);
        d[0].add_mul(q3, u2);
        d[0].sub_mul(q2, u3);
        d[1].sub_mul(q3, u1);
        d[1].add_mul(q4, u2);
        d[1].add_mul(q1, u3);
        d[2].add_mul(q2, u1);
        d[2].sub_mul(q1, u2);
        d[2].add_mul(q4, u3);
        d[3].sub_mul(q1, u1);
        d[3].sub_mul(q2, u2);
        d[3].sub_mul(q3, u3);
        let corr = if self.corrected {
            let mut n2 = q1.clone() * q1;
            n2.add_mul(q2, q2);
            n2.add_mul(q3, q3);
            n2.add_mul(q4, q4);
            Some((n2 - &u1.like(1.0)) * &half)
        } else {
            None
        };
        for i in 0..4 {
            let mut v = d[i].clone() * &half;
            if let Some(c) = &corr {
                v.sub_mul(c, &q[i]);
            }
            dq[i] = v;
        }
    }
}

impl<R: Real> Form<R> for QuatForm<R> {
    fn rotation(&self, _t: &R, y: &[R]) -> Mat3<R> {
        quat_to_rotation(y)
    }
    fn state(&self, _t: &R, q: &Mat3<R>) -> Vec<R> {
        rotation_to_quat(q).to_vec()
    }
    fn model(&self) -> &Model<R> {
        &self.model
    }
    fn name(&self) -> &'static str {
        if self.corrected { "quaternion form corrected" } else { "quaternion form" }
    }
}

impl<R: Real> OdeSystem<R> for QColumns<R> {
    fn dim(&self) -> usize {
        6
    }
    fn rhs(&self, _t: &R, y: &[R], dy: &mut [R]) {
        let (c1, c3) = (vec_at(y, 0), vec_at(y, 1));
        let w = self.0.w(&c1, &c3);
        put(dy, 0, w.cross(&c1));
        put(dy, 1, w.cross(&c3));
    }
}

impl<R: Real> Form<R> for QColumns<R> {
    fn rotation(&self, _t: &R, y: &[R]) -> Mat3<R> {
        let (c1, c3) = (vec_at(y, 0), vec_at(y, 1));
        Mat3::from_cols(&c1, &c3.cross(&c1), &c3)
    }
    fn state(&self, _t: &R, q: &Mat3<R>) -> Vec<R> {
        q.col(0).0.into_iter().chain(q.col(2).0).collect()
    }
    fn model(&self) -> &Model<R> {
        &self.0
    }
    fn name(&self) -> &'static str {
        "sysQ (columns 1, 3)"
    }
}

/// Q(q) of (quaternion form), normalised by ‖q‖².
pub fn quat_to_rotation<R: Real>(q: &[R]) -> Mat3<R> {
    let (q1, q2, q3, q4) = (&q[0], &q[1], &q[2], &q[3]);
    let sq = |x: &R| x.clone() * x;
    let n2 = sq(q1) + &sq(q2) + &sq(q3) + &sq(q4);
    let two = q1.like(2.0);
    let inv = q1.like(1.0) / &n2;
    let m = Mat3([
        [
            sq(q1) - &sq(q2) - &sq(q3) + &sq(q4),
            two.clone() * &(q1.clone() * q2 - q3.clone() * q4),
            two.clone() * &(q1.clone() * q3 + q2.clone() * q4),
        ],
        [
            two.clone() * &(q1.clone() * q2 + q3.clone() * q4),
            -sq(q1) + &sq(q2) - &sq(q3) + &sq(q4),
            two.clone() * &(q2.clone() * q3 - q1.clone() * q4),
        ],
        [
            two.clone() * &(q1.clone() * q3 - q2.clone() * q4),
            two.clone() * &(q2.clone() * q3 + q1.clone() * q4),
            -sq(q1) - &sq(q2) + &sq(q3) + &sq(q4),
        ],
    ]);
    m.scale(&inv)
}

/// A unit quaternion (q₁, q₂, q₃, q₄), q₄ ≥ 0, with Q(q) = `m` (Shepperd's
/// method: divide by the largest of the four squared components).
pub fn rotation_to_quat<R: Real>(m: &Mat3<R>) -> [R; 4] {
    let r = &m.0;
    let one = r[0][0].like(1.0);
    let quarter = one.like(0.25);
    let tr = r[0][0].clone() + &r[1][1] + &r[2][2];
    // 4 q_i² candidates
    let c = [
        one.clone() + &r[0][0] - &r[1][1] - &r[2][2],
        one.clone() - &r[0][0] + &r[1][1] - &r[2][2],
        one.clone() - &r[0][0] - &r[1][1] + &r[2][2],
        one.clone() + &tr,
    ];
    let mut k = 3;
    for i in 0..3 {
        if c[i] > c[k] {
            k = i;
        }
    }
    let s = c[k].sqrt() * &one.like(2.0); // 4|q_k|
    let d = |x: R| x / &s;
    let mut q = match k {
        0 => [
            s.clone() * &quarter,
            d(r[0][1].clone() + &r[1][0]),
            d(r[0][2].clone() + &r[2][0]),
            d(r[2][1].clone() - &r[1][2]),
        ],
        1 => [
            d(r[0][1].clone() + &r[1][0]),
            s.clone() * &quarter,
            d(r[1][2].clone() + &r[2][1]),
            d(r[0][2].clone() - &r[2][0]),
        ],
        2 => [
            d(r[0][2].clone() + &r[2][0]),
            d(r[1][2].clone() + &r[2][1]),
            s.clone() * &quarter,
            d(r[1][0].clone() - &r[0][1]),
        ],
        _ => [
            d(r[2][1].clone() - &r[1][2]),
            d(r[0][2].clone() - &r[2][0]),
            d(r[1][0].clone() - &r[0][1]),
            s.clone() * &quarter,
        ],
    };
    if q[3] < one.zero_like() {
        for x in &mut q {
            *x = -x.clone();
        }
    }
    q
}

/// The magnetic moment in the magnetic frame, Qᵀm.
pub fn moment_in_magnetic_frame<R: Real>(q: &Mat3<R>, m: &Vec3<R>) -> Vec3<R> {
    q.tr_mul_vec(m)
}

/// The lab frame in body components, E = \[e₁ e₂ e₃\] = Q R₃(−a t).
pub fn lab_frame<R: Real>(q: &Mat3<R>, a: &R, t: &R) -> Mat3<R> {
    q.mul_mat(&Mat3::rot3(&(-(a.clone() * t))))
}

/// The time-reversal partner of (subsec-numsol): if Q(t) solves (sysQ), so
/// does Q(−t) R₂(π). This maps a state Q to Q R₂(π).
pub fn time_reversal_partner<R: Real>(q: &Mat3<R>) -> Mat3<R> {
    q.mul_mat(&Mat3::rot2(&R::pi(q.prec())))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::swimmer::Swimmer;

    fn model() -> Model<f64> {
        let s = Swimmer::paper_helix();
        Model::new(s.d.p.clone(), Params::new(0.7, 0.9).unwrap())
    }

    fn some_rotation() -> Mat3<f64> {
        Mat3::exp_so3(&Vec3([0.3, -1.1, 0.6]))
    }

    #[test]
    fn quaternion_round_trip() {
        for v in [[0.3, -1.1, 0.6], [3.0, 0.1, 0.0], [0.0, 0.0, -3.1], [1e-8, 0.0, 0.0]] {
            let q = Mat3::exp_so3(&Vec3(v));
            let quat = rotation_to_quat(&q);
            let back = quat_to_rotation(&quat);
            assert!(back.sub(&q).max_abs() < 1e-14, "{v:?}");
        }
    }

    /// All forms give the same Q̇ at the same Q (the forms are one motion;
    /// the integrated version is the claim `forms/equivalence`).
    #[test]
    fn forms_agree_on_the_vector_field() {
        let m = model();
        let q = some_rotation();
        let t = 0.37;
        let qd = m.q_dot(&q);
        let h = 1e-6;
        let forms: Vec<Box<dyn Form<f64>>> = vec![
            Box::new(LabForm(m.clone())),
            Box::new(QForm(m.clone())),
            Box::new(EbForm(m.clone())),
            Box::new(QuatForm { model: m.clone(), corrected: false }),
            Box::new(QuatForm { model: m.clone(), corrected: true }),
            Box::new(QColumns(m.clone())),
        ];
        for f in &forms {
            let y = f.state(&t, &q);
            let mut dy = vec![0.0; f.dim()];
            f.rhs(&t, &y, &mut dy);
            // central difference of Q along the form's flow
            let yp: Vec<f64> = y.iter().zip(&dy).map(|(a, b)| a + h * b).collect();
            let ym: Vec<f64> = y.iter().zip(&dy).map(|(a, b)| a - h * b).collect();
            let num = f.rotation(&(t + h), &yp).sub(&f.rotation(&(t - h), &ym)).scale(&(0.5 / h));
            assert!(num.sub(&qd).max_abs() < 1e-8, "{}: {:?}", f.name(), num.sub(&qd));
            assert!(f.rotation(&t, &y).sub(&q).max_abs() < 1e-14, "{}", f.name());
        }
    }

    #[test]
    fn parameters_are_validated() {
        assert!(Params::<f64>::new(0.0, 1.0).is_err());
        assert!(Params::<f64>::new(-1.0, 1.0).is_err());
        assert!(Params::<f64>::new(f64::NAN, 1.0).is_err());
        assert!(Params::<f64>::new(1.0, 0.0).is_err());
        assert!(Params::<f64>::new(1.0, std::f64::consts::PI).is_err());
        assert!(Params::<f64>::new(1.0, f64::INFINITY).is_err());
        assert!(Params::<f64>::new(1e-9, 1e-12).is_ok());
    }
}
