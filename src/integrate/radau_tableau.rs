//! The Radau IIA tableau of order 5 (s = 3), and its stage system's
//! simplified Newton matrix I − h A ⊗ J factorised in the eigenbasis of
//! A⁻¹ = T Λ T⁻¹: one real and one complex n × n LU instead of one 3n × 3n
//! (E. Hairer, G. Wanner, *Solving Ordinary Differential Equations II*,
//! 2nd ed., Springer (1996), section IV.8, and their code `radau5.f`, whose
//! T these constants reproduce). The stepper is [`super::radau`].

/// The Radau IIA matrix, its nodes.
pub(super) fn tableau() -> ([[f64; 3]; 3], [f64; 3]) {
    let s6 = 6f64.sqrt();
    let a = [
        [(88.0 - 7.0 * s6) / 360.0, (296.0 - 169.0 * s6) / 1800.0, (-2.0 + 3.0 * s6) / 225.0],
        [(296.0 + 169.0 * s6) / 1800.0, (88.0 + 7.0 * s6) / 360.0, (-2.0 - 3.0 * s6) / 225.0],
        [(16.0 - s6) / 36.0, (16.0 + s6) / 36.0, 1.0 / 9.0],
    ];
    let c = [(4.0 - s6) / 10.0, (4.0 + s6) / 10.0, 1.0];
    (a, c)
}

/// T of A⁻¹ = T Λ T⁻¹ for the Radau IIA matrix A (row-major), with Λ =
/// γ ⊕ \[\[α, −β\], \[β, α\]\]; the constants of Hairer and Wanner's RADAU5
/// (checked against the tableau by `the_transformation_diagonalises_the_inverse_matrix`).
const T: [[f64; 3]; 3] = [
    [9.1232394870892942792e-02, -0.14125529502095420843, -3.0029194105147424492e-02],
    [0.24171793270710701896, 0.20412935229379993199, 0.38294211275726193779],
    [0.96604818261509293619, 1.0, 0.0],
];

/// T⁻¹ (see [`T`]).
const T_INV: [[f64; 3]; 3] = [
    [4.3255798900631553510, 0.33919925181580986954, 0.54177053993587487119],
    [-4.1787185915519047273, -0.32768282076106238708, 0.47662355450055045196],
    [-0.50287263494578687595, 2.5719269498556054292, -0.59603920482822492497],
];

/// The eigenvalues γ and α ± iβ of A⁻¹: γ = 30/(6 + 81^⅓ − 9^⅓), α + iβ =
/// 60/(12 − 81^⅓ + 9^⅓ − i√3 (81^⅓ + 9^⅓)).
fn eigenvalues() -> (f64, f64, f64) {
    let (c81, c9) = (81f64.cbrt(), 9f64.cbrt());
    let gamma = 30.0 / (6.0 + c81 - c9);
    let (al, be) = ((12.0 - c81 + c9) / 60.0, (c81 + c9) * 3f64.sqrt() / 60.0);
    let cno = al * al + be * be;
    (gamma, al / cno, be / cno)
}

/// The simplified Newton matrix I − h A ⊗ J of one step, factorised in the
/// eigenbasis of A⁻¹ (module docs): γ/h − J and (α + iβ)/h − J, on the
/// stack for the six components of (sysQ) in columns, on the heap otherwise
/// (the same factorisation either way).
pub(super) enum Newton {
    Six(Factors<nalgebra::Const<6>>),
    Any(Factors<nalgebra::Dyn>),
}

impl Newton {
    /// None when either matrix is singular to working precision or not finite.
    pub(super) fn new(jac: &[f64], n: usize, h: f64) -> Option<Self> {
        if n == 6 {
            Factors::new(jac, nalgebra::Const::<6>, h).map(Newton::Six)
        } else {
            Factors::new(jac, nalgebra::Dyn(n), h).map(Newton::Any)
        }
    }
    /// Solves (I − h A ⊗ J) x = r in place (r: the three stages, n each).
    pub(super) fn solve(&mut self, r: &mut [f64]) {
        match self {
            Newton::Six(f) => f.solve(r),
            Newton::Any(f) => f.solve(r),
        }
    }
}

/// The two LU factorisations of [`Newton`] for n = `D` components.
pub(super) struct Factors<D: nalgebra::DimMin<D, Output = D>>
where
    nalgebra::DefaultAllocator: nalgebra::allocator::Allocator<D, D> + nalgebra::allocator::Allocator<D>,
{
    real: nalgebra::LU<f64, D, D>,
    complex: nalgebra::LU<nalgebra::Complex<f64>, D, D>,
    n: usize,
    h: f64,
    gamma: f64,
    alpha: f64,
    beta: f64,
    /// The right-hand sides of the two solves (kept between iterations).
    w1: nalgebra::OVector<f64, D>,
    w23: nalgebra::OVector<nalgebra::Complex<f64>, D>,
}

impl<D: nalgebra::DimMin<D, Output = D>> Factors<D>
where
    nalgebra::DefaultAllocator: nalgebra::allocator::Allocator<D, D> + nalgebra::allocator::Allocator<D>,
{
    fn new(jac: &[f64], dim: D, h: f64) -> Option<Self> {
        if !h.is_finite() || jac.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let n = dim.value();
        let (gamma, alpha, beta) = eigenvalues();
        let diag = |i: usize, j: usize, v: f64| if i == j { v } else { 0.0 };
        let real = nalgebra::OMatrix::<f64, D, D>::from_fn_generic(dim, dim, |i, j| diag(i, j, gamma / h) - jac[i * n + j]).lu();
        let complex = nalgebra::OMatrix::<nalgebra::Complex<f64>, D, D>::from_fn_generic(dim, dim, |i, j| {
            nalgebra::Complex::new(diag(i, j, alpha / h) - jac[i * n + j], diag(i, j, beta / h))
        })
        .lu();
        if !real.is_invertible() || !complex.is_invertible() {
            return None;
        }
        let one = nalgebra::Const::<1>;
        let w1 = nalgebra::OVector::<f64, D>::zeros_generic(dim, one);
        let w23 = nalgebra::OVector::<nalgebra::Complex<f64>, D>::zeros_generic(dim, one);
        Some(Factors { real, complex, n, h, gamma, alpha, beta, w1, w23 })
    }
    fn solve(&mut self, r: &mut [f64]) {
        let n = self.n;
        for i in 0..n {
            let rs = |k: usize| T_INV[k][0] * r[i] + T_INV[k][1] * r[n + i] + T_INV[k][2] * r[2 * n + i];
            let (s1, s2, s3) = (rs(0), rs(1), rs(2));
            self.w1[i] = self.gamma / self.h * s1;
            self.w23[i] =
                nalgebra::Complex::new((self.alpha * s2 - self.beta * s3) / self.h, (self.beta * s2 + self.alpha * s3) / self.h);
        }
        // invertible (checked in `new`): the solves succeed
        let ok = self.real.solve_mut(&mut self.w1) & self.complex.solve_mut(&mut self.w23);
        debug_assert!(ok);
        for i in 0..n {
            let w = [self.w1[i], self.w23[i].re, self.w23[i].im];
            for (j, row) in T.iter().enumerate() {
                r[j * n + i] = row[0] * w[0] + row[1] * w[1] + row[2] * w[2];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// T⁻¹ A⁻¹ T is γ ⊕ [[α, −β], [β, α]] and T T⁻¹ = I to rounding; a
    /// digit changed in T (10⁻⁸ in T₂₁) is seen.
    #[test]
    fn the_transformation_diagonalises_the_inverse_matrix() {
        let (a, _) = tableau();
        let a = nalgebra::Matrix3::from_fn(|i, j| a[i][j]);
        let ai = a.try_inverse().unwrap();
        let (g, al, be) = eigenvalues();
        let lambda = nalgebra::Matrix3::new(g, 0.0, 0.0, 0.0, al, -be, 0.0, be, al);
        let off = |t: [[f64; 3]; 3]| {
            let t = nalgebra::Matrix3::from_fn(|i, j| t[i][j]);
            let ti = nalgebra::Matrix3::from_fn(|i, j| T_INV[i][j]);
            let id = (t * ti - nalgebra::Matrix3::identity()).abs().max();
            (id, (ti * ai * t - lambda).abs().max())
        };
        let (id, d) = off(T);
        assert!(id < 1e-14 && d < 1e-13, "T T⁻¹ − I {id:e}, T⁻¹A⁻¹T − Λ {d:e}");
        let mut bad = T;
        bad[1][0] += 1e-8;
        let (id, d) = off(bad);
        assert!(id > 1e-9 && d > 1e-8, "{id:e} {d:e}");
    }

    /// The transformed solve is the 3n × 3n system's solution.
    #[test]
    fn the_transformed_solve_solves_the_stage_system() {
        let n = 3;
        let jac = [-2.0, 0.5, 0.1, 0.3, -40.0, 1.0, 0.0, 2.0, -0.7];
        let h = 0.37;
        let (a, _) = tableau();
        let big = nalgebra::DMatrix::from_fn(3 * n, 3 * n, |r, c| {
            let (bi, i, bj, j) = (r / n, r % n, c / n, c % n);
            (if r == c { 1.0 } else { 0.0 }) - h * a[bi][bj] * jac[i * n + j]
        });
        let b: Vec<f64> = (0..3 * n).map(|k| (k as f64 * 0.7).sin()).collect();
        let mut x = b.clone();
        Newton::new(&jac, n, h).unwrap().solve(&mut x);
        let res = (&big * nalgebra::DVector::from_column_slice(&x) - nalgebra::DVector::from_column_slice(&b)).abs().max();
        assert!(res < 1e-13, "residual {res:e}");
    }
}
