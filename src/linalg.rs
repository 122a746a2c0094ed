//! Small fixed-size vectors and matrices over any [`Real`], for the generic
//! (f64 and MPFR) path.
//!
//! nalgebra does all f64 linear algebra of the crate (validation, Cholesky,
//! the SVD that fixes the frame conventions); nalgebra's scalar traits need
//! `Copy`, so the generic path has these few types of its own. Conversions to
//! and from nalgebra are at the bottom.

use crate::real::Real;

/// A 3-vector of components in the body frame unless stated otherwise.
#[derive(Clone, Debug, PartialEq)]
pub struct Vec3<R>(pub [R; 3]);

/// A 3×3 matrix stored by rows.
#[derive(Clone, Debug, PartialEq)]
pub struct Mat3<R>(pub [[R; 3]; 3]);

/// A 2×2 matrix stored by rows.
#[derive(Clone, Debug, PartialEq)]
pub struct Mat2<R>(pub [[R; 2]; 2]);

impl<R: Real> Vec3<R> {
    /// (x, y, z).
    pub fn new(x: R, y: R, z: R) -> Self {
        Vec3([x, y, z])
    }
    /// The zero vector at precision `prec`.
    pub fn zeros(prec: u32) -> Self {
        let z = R::from_f64(0.0, prec);
        Vec3([z.clone(), z.clone(), z])
    }
    /// From f64 components.
    pub fn from_f64(v: [f64; 3], prec: u32) -> Self {
        Vec3([R::from_f64(v[0], prec), R::from_f64(v[1], prec), R::from_f64(v[2], prec)])
    }
    /// Unit basis vector eᵢ.
    pub fn basis(i: usize, prec: u32) -> Self {
        let mut v = Self::zeros(prec);
        v.0[i] = R::from_f64(1.0, prec);
        v
    }
    /// Precision of the components.
    pub fn prec(&self) -> u32 {
        self.0[0].prec()
    }
    /// Components as f64.
    pub fn to_f64(&self) -> [f64; 3] {
        [self.0[0].to_f64(), self.0[1].to_f64(), self.0[2].to_f64()]
    }
    /// Dot product.
    pub fn dot(&self, o: &Self) -> R {
        let mut s = self.0[0].clone() * &o.0[0];
        s.add_mul(&self.0[1], &o.0[1]);
        s.add_mul(&self.0[2], &o.0[2]);
        s
    }
    /// Cross product.
    pub fn cross(&self, o: &Self) -> Self {
        let [a0, a1, a2] = &self.0;
        let [b0, b1, b2] = &o.0;
        let mut c = Self::zeros(self.prec());
        c.0[0].set_mul_sub_mul(a1, b2, a2, b1);
        c.0[1].set_mul_sub_mul(a2, b0, a0, b2);
        c.0[2].set_mul_sub_mul(a0, b1, a1, b0);
        c
    }
    /// Euclidean norm.
    pub fn norm(&self) -> R {
        self.dot(self).sqrt()
    }
    /// Unit vector along `self` (NaN components for the zero vector).
    pub fn normalize(&self) -> Self {
        let n = self.norm();
        self.scale(&(n.like(1.0) / &n))
    }
    /// `s·self`.
    pub fn scale(&self, s: &R) -> Self {
        Vec3([self.0[0].clone() * s, self.0[1].clone() * s, self.0[2].clone() * s])
    }
    /// `self + o`.
    pub fn add(&self, o: &Self) -> Self {
        Vec3([
            self.0[0].clone() + &o.0[0],
            self.0[1].clone() + &o.0[1],
            self.0[2].clone() + &o.0[2],
        ])
    }
    /// `self − o`.
    pub fn sub(&self, o: &Self) -> Self {
        Vec3([
            self.0[0].clone() - &o.0[0],
            self.0[1].clone() - &o.0[1],
            self.0[2].clone() - &o.0[2],
        ])
    }
    /// `self + s·o`.
    pub fn axpy(&self, s: &R, o: &Self) -> Self {
        let mut r = self.clone();
        for i in 0..3 {
            r.0[i].add_mul(s, &o.0[i]);
        }
        r
    }
    /// `−self`.
    pub fn neg(&self) -> Self {
        Vec3([-self.0[0].clone(), -self.0[1].clone(), -self.0[2].clone()])
    }
    /// Largest absolute component.
    pub fn max_abs(&self) -> R {
        let mut m = self.0[0].abs();
        for x in &self.0[1..] {
            m = m.max_of(x.abs());
        }
        m
    }
    /// All components finite.
    pub fn is_finite(&self) -> bool {
        self.0.iter().all(Real::is_finite)
    }
    /// The cross-product matrix \[v×\] of the paper's (defcross).
    pub fn cross_matrix(&self) -> Mat3<R> {
        let z = self.0[0].zero_like();
        let [x, y, w] = &self.0;
        Mat3([
            [z.clone(), -w.clone(), y.clone()],
            [w.clone(), z.clone(), -x.clone()],
            [-y.clone(), x.clone(), z],
        ])
    }
}

impl<R: Real> Mat3<R> {
    /// The zero matrix.
    pub fn zeros(prec: u32) -> Self {
        let z = R::from_f64(0.0, prec);
        let row = [z.clone(), z.clone(), z];
        Mat3([row.clone(), row.clone(), row])
    }
    /// The identity.
    pub fn identity(prec: u32) -> Self {
        let mut m = Self::zeros(prec);
        for i in 0..3 {
            m.0[i][i] = R::from_f64(1.0, prec);
        }
        m
    }
    /// From f64 rows.
    pub fn from_f64(rows: [[f64; 3]; 3], prec: u32) -> Self {
        Mat3(rows.map(|r| r.map(|x| R::from_f64(x, prec))))
    }
    /// Entries as f64 rows.
    pub fn to_f64(&self) -> [[f64; 3]; 3] {
        let r = |i: usize| [self.0[i][0].to_f64(), self.0[i][1].to_f64(), self.0[i][2].to_f64()];
        [r(0), r(1), r(2)]
    }
    /// Precision of the entries.
    pub fn prec(&self) -> u32 {
        self.0[0][0].prec()
    }
    /// The matrix whose columns are `c0, c1, c2`.
    pub fn from_cols(c0: &Vec3<R>, c1: &Vec3<R>, c2: &Vec3<R>) -> Self {
        let row = |i: usize| [c0.0[i].clone(), c1.0[i].clone(), c2.0[i].clone()];
        Mat3([row(0), row(1), row(2)])
    }
    /// Column `j`.
    pub fn col(&self, j: usize) -> Vec3<R> {
        Vec3([self.0[0][j].clone(), self.0[1][j].clone(), self.0[2][j].clone()])
    }
    /// Row `i`.
    pub fn row(&self, i: usize) -> Vec3<R> {
        Vec3(self.0[i].clone())
    }
    /// Transpose.
    pub fn transpose(&self) -> Self {
        Self::from_cols(&self.row(0), &self.row(1), &self.row(2))
    }
    /// Matrix–vector product.
    pub fn mul_vec(&self, v: &Vec3<R>) -> Vec3<R> {
        Vec3([self.row(0).dot(v), self.row(1).dot(v), self.row(2).dot(v)])
    }
    /// `selfᵀ v`.
    pub fn tr_mul_vec(&self, v: &Vec3<R>) -> Vec3<R> {
        Vec3([self.col(0).dot(v), self.col(1).dot(v), self.col(2).dot(v)])
    }
    /// Matrix product.
    pub fn mul_mat(&self, o: &Self) -> Self {
        let c = |j: usize| self.mul_vec(&o.col(j));
        Self::from_cols(&c(0), &c(1), &c(2))
    }
    /// `self + o`.
    pub fn add(&self, o: &Self) -> Self {
        let mut m = self.clone();
        for i in 0..3 {
            for j in 0..3 {
                m.0[i][j] += &o.0[i][j];
            }
        }
        m
    }
    /// `self − o`.
    pub fn sub(&self, o: &Self) -> Self {
        let mut m = self.clone();
        for i in 0..3 {
            for j in 0..3 {
                m.0[i][j] -= &o.0[i][j];
            }
        }
        m
    }
    /// `s·self`.
    pub fn scale(&self, s: &R) -> Self {
        let mut m = self.clone();
        for row in &mut m.0 {
            for x in row {
                *x *= s;
            }
        }
        m
    }
    /// Determinant.
    pub fn det(&self) -> R {
        self.col(0).dot(&self.col(1).cross(&self.col(2)))
    }
    /// Frobenius norm.
    pub fn norm(&self) -> R {
        let mut s = self.0[0][0].zero_like();
        for row in &self.0 {
            for x in row {
                s.add_mul(x, x);
            }
        }
        s.sqrt()
    }
    /// Largest absolute entry.
    pub fn max_abs(&self) -> R {
        let mut m = self.0[0][0].zero_like();
        for row in &self.0 {
            for x in row {
                m = m.max_of(x.abs());
            }
        }
        m
    }
    /// Inverse by the adjugate (`None` if singular or not finite).
    pub fn inverse(&self) -> Option<Self> {
        let d = self.det();
        if !d.is_finite() || d == d.zero_like() {
            return None;
        }
        let (c0, c1, c2) = (self.col(0), self.col(1), self.col(2));
        // rows of the inverse are the cross products of columns / det
        let r0 = c1.cross(&c2);
        let r1 = c2.cross(&c0);
        let r2 = c0.cross(&c1);
        let inv = Self::from_cols(&r0, &r1, &r2).transpose();
        Some(inv.scale(&(d.like(1.0) / &d)))
    }
    /// `‖selfᵀ self − I‖_F`: how far from orthogonal.
    pub fn orthogonality_defect(&self) -> R {
        self.transpose().mul_mat(self).sub(&Self::identity(self.prec())).norm()
    }
    /// All entries finite.
    pub fn is_finite(&self) -> bool {
        self.0.iter().flatten().all(Real::is_finite)
    }
    /// Rotation about e₃ by `phi`, the paper's R₃(φ) of (defEtilde).
    pub fn rot3(phi: &R) -> Self {
        let (s, c) = (phi.sin(), phi.cos());
        let z = phi.zero_like();
        let one = phi.like(1.0);
        Mat3([[c.clone(), -s.clone(), z.clone()], [s, c, z.clone()], [z.clone(), z, one]])
    }
    /// Rotation about e₂ by `phi`, R₂(φ).
    pub fn rot2(phi: &R) -> Self {
        let (s, c) = (phi.sin(), phi.cos());
        let z = phi.zero_like();
        let one = phi.like(1.0);
        Mat3([[c.clone(), z.clone(), s.clone()], [z.clone(), one, z.clone()], [-s, z, c]])
    }
    /// The rotation exp(\[v×\]) (Rodrigues' formula).
    pub fn exp_so3(v: &Vec3<R>) -> Self {
        let prec = v.prec();
        let th = v.norm();
        let k = v.cross_matrix();
        let k2 = k.mul_mat(&k);
        let (s, c) = if th.abs() < R::epsilon(prec).sqrt().sqrt() {
            // series: sin θ/θ = 1 − θ²/6 + θ⁴/120, (1−cos θ)/θ² = 1/2 − θ²/24 + θ⁴/720
            let t2 = th.sqr();
            let t4 = t2.sqr();
            (
                th.like(1.0) - t2.clone() / &th.like(6.0) + t4.clone() / &th.like(120.0),
                th.like(0.5) - t2 / &th.like(24.0) + t4 / &th.like(720.0),
            )
        } else {
            (th.sin() / &th, (th.like(1.0) - th.cos()) / &th.sqr())
        };
        Self::identity(prec).add(&k.scale(&s)).add(&k2.scale(&c))
    }
    /// The rotation vector v with exp(\[v×\]) = self, |v| ∈ [0, π]: the Log map
    /// of SO(3). Accurate near the identity and away from angle π.
    pub fn log_so3(&self) -> Vec3<R> {
        let m = &self.0;
        let one = m[0][0].like(1.0);
        let tr = m[0][0].clone() + &m[1][1] + &m[2][2];
        let w = Vec3::new(
            m[2][1].clone() - &m[1][2],
            m[0][2].clone() - &m[2][0],
            m[1][0].clone() - &m[0][1],
        );
        // sin θ = |w|/2, cos θ = (tr − 1)/2; atan2 is accurate at both ends
        let s = w.norm() / &one.like(2.0);
        let c = (tr - &one) / &one.like(2.0);
        let th = s.atan2(&c);
        if s.abs() < R::epsilon(one.prec()).sqrt() * &one.like(1e-3) && c > one.zero_like() {
            return w.scale(&one.like(0.5));
        }
        if c < one.zero_like() && s.abs() < one.like(1e-6) {
            // near π: axis from the symmetric part, (R + I)/2 ≈ n nᵀ
            let mut best = 0;
            for i in 1..3 {
                if m[i][i] > m[best][best] {
                    best = i;
                }
            }
            let mut col = Vec3::new(m[0][best].clone(), m[1][best].clone(), m[2][best].clone());
            col.0[best] += &one;
            let n = col.normalize();
            let sgn = if n.dot(&w) < one.zero_like() { -one.clone() } else { one.clone() };
            return n.scale(&(th * &sgn));
        }
        w.scale(&(th.clone() / &(s * &one.like(2.0))))
    }
}

impl<R: Real> Mat2<R> {
    /// Determinant.
    pub fn det(&self) -> R {
        let mut d = self.0[0][0].zero_like();
        d.set_mul_sub_mul(&self.0[0][0], &self.0[1][1], &self.0[0][1], &self.0[1][0]);
        d
    }
    /// Trace.
    pub fn trace(&self) -> R {
        self.0[0][0].clone() + &self.0[1][1]
    }
    /// Matrix product.
    pub fn mul_mat(&self, o: &Self) -> Self {
        let e = |i: usize, j: usize| {
            let mut s = self.0[i][0].clone() * &o.0[0][j];
            s.add_mul(&self.0[i][1], &o.0[1][j]);
            s
        };
        Mat2([[e(0, 0), e(0, 1)], [e(1, 0), e(1, 1)]])
    }
    /// Matrix–vector product.
    pub fn mul_vec(&self, v: &[R; 2]) -> [R; 2] {
        let r = |i: usize| {
            let mut s = self.0[i][0].clone() * &v[0];
            s.add_mul(&self.0[i][1], &v[1]);
            s
        };
        [r(0), r(1)]
    }
    /// Inverse (`None` if singular).
    pub fn inverse(&self) -> Option<Self> {
        let d = self.det();
        if !d.is_finite() || d == d.zero_like() {
            return None;
        }
        let m = &self.0;
        Some(Mat2([
            [m[1][1].clone() / &d, -(m[0][1].clone() / &d)],
            [-(m[1][0].clone() / &d), m[0][0].clone() / &d],
        ]))
    }
    /// `self + s I`.
    pub fn add_identity(&self, s: &R) -> Self {
        let mut m = self.clone();
        m.0[0][0] += s;
        m.0[1][1] += s;
        m
    }
    /// `s·self`.
    pub fn scale(&self, s: &R) -> Self {
        let mut m = self.clone();
        for row in &mut m.0 {
            for x in row {
                *x *= s;
            }
        }
        m
    }
    /// Entries as f64 rows.
    pub fn to_f64(&self) -> [[f64; 2]; 2] {
        [
            [self.0[0][0].to_f64(), self.0[0][1].to_f64()],
            [self.0[1][0].to_f64(), self.0[1][1].to_f64()],
        ]
    }
}

/// A dense square matrix of any size over [`Real`], row-major, for the
/// generic 6×6 inverse of a drag matrix at working precision.
#[derive(Clone, Debug, PartialEq)]
pub struct DenseMat<R> {
    /// Size.
    pub n: usize,
    /// Entries, row-major.
    pub a: Vec<R>,
}

impl<R: Real> DenseMat<R> {
    /// Entry (i, j).
    pub fn get(&self, i: usize, j: usize) -> &R {
        &self.a[i * self.n + j]
    }
    /// Inverse by Gauss–Jordan elimination with partial pivoting; `None` when a
    /// pivot vanishes or is not finite.
    pub fn inverse(&self) -> Option<Self> {
        let n = self.n;
        let prec = self.a[0].prec();
        let mut a = self.a.clone();
        let mut inv: Vec<R> = (0..n * n)
            .map(|k| R::from_f64(if k / n == k % n { 1.0 } else { 0.0 }, prec))
            .collect();
        for col in 0..n {
            let mut piv = col;
            for r in col + 1..n {
                if a[r * n + col].abs() > a[piv * n + col].abs() {
                    piv = r;
                }
            }
            let p = a[piv * n + col].clone();
            if !p.is_finite() || p == p.zero_like() {
                return None;
            }
            if piv != col {
                for j in 0..n {
                    a.swap(piv * n + j, col * n + j);
                    inv.swap(piv * n + j, col * n + j);
                }
            }
            for j in 0..n {
                a[col * n + j] /= &p;
                inv[col * n + j] /= &p;
            }
            for r in 0..n {
                if r == col {
                    continue;
                }
                let f = a[r * n + col].clone();
                for j in 0..n {
                    let (x, y) = (a[col * n + j].clone(), inv[col * n + j].clone());
                    a[r * n + j].sub_mul(&f, &x);
                    inv[r * n + j].sub_mul(&f, &y);
                }
            }
        }
        Some(DenseMat { n, a: inv })
    }
}

/// nalgebra ↔ generic conversions (f64).
pub mod na {
    use super::{Mat3, Vec3};
    use nalgebra::{Matrix3, Vector3};

    /// To nalgebra.
    pub fn vec3(v: &Vec3<f64>) -> Vector3<f64> {
        Vector3::new(v.0[0], v.0[1], v.0[2])
    }
    /// From nalgebra.
    pub fn from_vec3(v: &Vector3<f64>) -> Vec3<f64> {
        Vec3([v[0], v[1], v[2]])
    }
    /// To nalgebra.
    pub fn mat3(m: &Mat3<f64>) -> Matrix3<f64> {
        Matrix3::from_fn(|i, j| m.0[i][j])
    }
    /// From nalgebra.
    pub fn from_mat3(m: &Matrix3<f64>) -> Mat3<f64> {
        Mat3([
            [m[(0, 0)], m[(0, 1)], m[(0, 2)]],
            [m[(1, 0)], m[(1, 1)], m[(1, 2)]],
            [m[(2, 0)], m[(2, 1)], m[(2, 2)]],
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::real::Mpfr;

    #[test]
    fn cross_matrix_is_the_cross_product() {
        let a = Vec3::<f64>::new(0.3, -1.2, 2.0);
        let b = Vec3::<f64>::new(-0.7, 0.4, 1.1);
        let c1 = a.cross_matrix().mul_vec(&b);
        let c2 = a.cross(&b);
        assert!(c1.sub(&c2).max_abs() < 1e-15);
    }

    #[test]
    fn exp_and_log_are_inverse_on_so3() {
        for v in [[0.3, -0.2, 0.9], [1e-9, 2e-9, -1e-9], [0.0, 0.0, 3.1], [2.0, -1.0, 0.5]] {
            let v = Vec3::<f64>::from_f64(v, 53);
            let r = Mat3::exp_so3(&v);
            assert!(r.orthogonality_defect() < 1e-14);
            assert!((r.det() - 1.0).abs() < 1e-14);
            let w = r.log_so3();
            assert!(w.sub(&v).max_abs() < 1e-9 * (1.0 + v.norm()), "{w:?} vs {v:?}");
        }
    }

    #[test]
    fn generic_inverse_at_high_precision() {
        let p = 256;
        let vals = [4.0, 1.0, 0.5, 1.0, 3.0, 0.25, 0.5, 0.25, 2.0];
        let m = DenseMat::<Mpfr> { n: 3, a: vals.iter().map(|&x| Mpfr::from_f64(x, p)).collect() };
        let inv = m.inverse().unwrap();
        for i in 0..3 {
            for j in 0..3 {
                let mut s = Mpfr::from_f64(0.0, p);
                for k in 0..3 {
                    s.add_mul(m.get(i, k), inv.get(k, j));
                }
                let target = if i == j { 1.0 } else { 0.0 };
                assert!((s - Mpfr::from_f64(target, p)).abs().to_f64() < 1e-70);
            }
        }
    }
}
