//! The method of fundamental solutions: Stokeslets inside the body,
//! collocation of the rigid-body velocity on its surface, one dense LU solve
//! with six right-hand sides (faer), and the force and torque of each of the
//! six unit motions.
//!
//! With N Stokeslets of strengths fⱼ at yⱼ, the velocity at x is
//! u(x) = Σⱼ G(x − yⱼ) fⱼ, G(d) = (I/|d| + d dᵀ/|d|³)/(8π) (viscosity 1), the
//! Oseen tensor. Requiring u(xᵢ) = U + Ω × (xᵢ − x₀) at the N collocation
//! points gives a 3N×3N system. The force the body exerts on the fluid is
//! F = Σⱼ fⱼ exactly (the net force of a Stokeslet is its strength) and the
//! torque about x₀ is T = Σⱼ (yⱼ − x₀) × fⱼ. Column k of the resistance
//! matrix D is (F; T) for the k-th unit motion (U = eₖ for k < 3, Ω = eₖ₋₃
//! for k ≥ 3): D maps (linear; angular velocity) to (force; torque), as in
//! the paper's appendix B, and is symmetric positive definite for the exact
//! solution (Lorentz reciprocity). The computed D is not exactly symmetric;
//! its asymmetry is the error estimate.

use std::time::Instant;

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting as lu;
use faer::linalg::qr::no_pivoting as qr;
use faer::{Conj, Mat, Par};
use rayon::prelude::*;

use super::error::StokesError;
use super::shape::Surface;

/// The computed resistance matrix and how it was obtained.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Resistance {
    /// D (force; torque) from (linear; angular velocity), as computed (not
    /// symmetrised), rows of six.
    pub d: [[f64; 6]; 6],
    /// The reference point x₀ of the torques.
    pub reference_point: [f64; 3],
    /// Number of Stokeslets (the unknowns are three times as many).
    pub points: usize,
    /// Number of collocation points (≥ `points`; more: least squares).
    pub collocation_points: usize,
    /// Relative asymmetry ‖D − Dᵀ‖_F/‖D‖_F.
    pub asymmetry: f64,
    /// Largest |Dᵢⱼ − Dⱼᵢ|: the error estimate of every entry.
    pub max_entry_asymmetry: f64,
    /// The discretisation, in words.
    pub discretisation: String,
    /// Wall-clock seconds: assembly, LU factorisation, solve and sums.
    pub seconds: Timing,
}

/// Where the time went.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct Timing {
    /// Filling the dense matrix.
    pub assemble: f64,
    /// The LU factorisation.
    pub factor: f64,
    /// Triangular solves and the force/torque sums.
    pub solve: f64,
}

impl Timing {
    /// Total.
    pub fn total(&self) -> f64 {
        self.assemble + self.factor + self.solve
    }
}

impl Resistance {
    /// ½(D + Dᵀ).
    pub fn symmetrised(&self) -> [[f64; 6]; 6] {
        let mut s = [[0.0; 6]; 6];
        for i in 0..6 {
            for j in 0..6 {
                s[i][j] = 0.5 * (self.d[i][j] + self.d[j][i]);
            }
        }
        s
    }
}

/// Dense 3M×3N Oseen matrix, column-major, filled in parallel over sources.
fn assemble(x: &[[f64; 3]], y: &[[f64; 3]]) -> Mat<f64> {
    let (m, n) = (x.len(), y.len());
    let mut a = Mat::<f64>::zeros(3 * m, 3 * n);
    let c = 1.0 / (8.0 * std::f64::consts::PI);
    a.par_col_chunks_mut(3).enumerate().for_each(|(j, mut block)| {
        let yj = y[j];
        for k in 0..3 {
            let col = block.rb_mut().col_mut(k).try_as_col_major_mut().expect("a freshly allocated faer matrix is column-major");
            let col = col.as_slice_mut();
            for (i, xi) in x.iter().enumerate() {
                let d = [xi[0] - yj[0], xi[1] - yj[1], xi[2] - yj[2]];
                let r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
                let inv = 1.0 / r2.sqrt();
                let inv3 = inv / r2;
                for l in 0..3 {
                    let delta = if l == k { inv } else { 0.0 };
                    col[3 * i + l] = c * (delta + d[l] * d[k] * inv3);
                }
            }
        }
    });
    a
}

use faer::reborrow::ReborrowMut;

/// The resistance matrix for the Stokeslets and collocation points of
/// `surface`, torques about `x0`.
pub fn solve(surface: &Surface, x0: [f64; 3]) -> Result<Resistance, StokesError> {
    let x = &surface.collocation;
    let y = &surface.sources;
    let (m, n) = (x.len(), y.len());
    if m < n || n == 0 {
        return Err(StokesError::Singular(format!("{m} collocation points for {n} sources: give at least as many points as sources")));
    }
    let max = crate::tolerances::MFS_MAX_POINTS;
    if m > max {
        let unknowns = 3 * m;
        return Err(StokesError::TooManyPoints {
            points: m,
            unknowns,
            gib: (9 * m * n * 8) as f64 / (1u64 << 30) as f64,
            maximum: max,
        });
    }
    let t0 = Instant::now();
    let mut a = assemble(x, y);
    // six right-hand sides: the rigid motions at the collocation points
    let mut rhs = Mat::<f64>::zeros(3 * m, 6);
    for (i, xi) in x.iter().enumerate() {
        let r = [xi[0] - x0[0], xi[1] - x0[1], xi[2] - x0[2]];
        for k in 0..3 {
            rhs[(3 * i + k, k)] = 1.0;
        }
        // Ω = eₖ: u = eₖ × r
        let cross = [[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]];
        for k in 0..3 {
            for l in 0..3 {
                rhs[(3 * i + l, 3 + k)] = cross[k][l];
            }
        }
    }
    let assemble_s = t0.elapsed().as_secs_f64();

    let t1 = Instant::now();
    let (rows, cols) = (3 * m, 3 * n);
    let par = Par::rayon(0);
    let factor_s;
    let t2;
    if m == n {
        // square: LU with partial pivoting, in place
        let mut fwd = vec![0usize; rows];
        let mut bwd = vec![0usize; rows];
        let mut mem = MemBuffer::new(lu::factor::lu_in_place_scratch::<usize, f64>(rows, cols, par, Default::default()));
        let (_, perm) = lu::factor::lu_in_place(a.as_mut(), &mut fwd, &mut bwd, par, MemStack::new(&mut mem), Default::default());
        factor_s = t1.elapsed().as_secs_f64();
        t2 = Instant::now();
        let mut smem = MemBuffer::new(lu::solve::solve_in_place_scratch::<usize, f64>(rows, 6, par));
        lu::solve::solve_in_place_with_conj(a.as_ref(), a.as_ref(), perm, Conj::No, rhs.as_mut(), par, MemStack::new(&mut smem));
    } else {
        // overdetermined: least squares by Householder QR, in place
        let block = qr::factor::recommended_block_size::<f64>(rows, cols);
        let mut q_coeff = Mat::<f64>::zeros(block, cols);
        let mut mem = MemBuffer::new(qr::factor::qr_in_place_scratch::<f64>(rows, cols, block, par, Default::default()));
        qr::factor::qr_in_place(a.as_mut(), q_coeff.as_mut(), par, MemStack::new(&mut mem), Default::default());
        factor_s = t1.elapsed().as_secs_f64();
        t2 = Instant::now();
        // R apart; the Householder basis keeps the strictly lower part with a
        // unit diagonal (faer's own layout for its solver)
        let mut r = Mat::<f64>::zeros(cols, cols);
        for j in 0..cols {
            for i in 0..=j {
                r[(i, j)] = a[(i, j)];
                a[(i, j)] = if i == j { 1.0 } else { 0.0 };
            }
        }
        let mut smem = MemBuffer::new(qr::solve::solve_lstsq_in_place_scratch::<f64>(rows, cols, block, 6, par));
        qr::solve::solve_lstsq_in_place_with_conj(a.as_ref(), q_coeff.as_ref(), r.as_ref(), Conj::No, rhs.as_mut(), par, MemStack::new(&mut smem));
    }
    // the first 3N rows of rhs now hold the Stokeslet strengths
    let mut d = [[0.0f64; 6]; 6];
    for k in 0..6 {
        let (mut f, mut t) = ([0.0f64; 3], [0.0f64; 3]);
        for (j, yj) in y.iter().enumerate() {
            let g = [rhs[(3 * j, k)], rhs[(3 * j + 1, k)], rhs[(3 * j + 2, k)]];
            let r = [yj[0] - x0[0], yj[1] - x0[1], yj[2] - x0[2]];
            for l in 0..3 {
                f[l] += g[l];
            }
            t[0] += r[1] * g[2] - r[2] * g[1];
            t[1] += r[2] * g[0] - r[0] * g[2];
            t[2] += r[0] * g[1] - r[1] * g[0];
        }
        for l in 0..3 {
            d[l][k] = f[l];
            d[3 + l][k] = t[l];
        }
    }
    let solve_s = t2.elapsed().as_secs_f64();
    if !d.iter().flatten().all(|v| v.is_finite()) {
        return Err(StokesError::Singular("non-finite force or torque".into()));
    }
    let (mut asym, mut norm, mut max_entry) = (0.0f64, 0.0f64, 0.0f64);
    for i in 0..6 {
        for j in 0..6 {
            let e = d[i][j] - d[j][i];
            asym += e * e;
            norm += d[i][j] * d[i][j];
            max_entry = max_entry.max(e.abs());
        }
    }
    Ok(Resistance {
        d,
        reference_point: x0,
        points: n,
        collocation_points: m,
        asymmetry: (asym.sqrt() / norm.sqrt()),
        max_entry_asymmetry: max_entry,
        discretisation: surface.description.clone(),
        seconds: Timing { assemble: assemble_s, factor: factor_s, solve: solve_s },
    })
}

/// Seconds for an LU factorisation of a random dense n×n matrix (faer, all
/// rayon threads): the benchmark quoted in the module docs.
pub fn lu_seconds(n: usize) -> f64 {
    // a cheap deterministic pseudo-random fill (diagonally weighted so the
    // factorisation is well conditioned)
    let mut a = Mat::<f64>::from_fn(n, n, |i, j| {
        let h = (i.wrapping_mul(2_654_435_761) ^ j.wrapping_mul(40_503)).wrapping_mul(2_246_822_519) % 1_000_003;
        h as f64 / 1_000_003.0 - 0.5 + if i == j { n as f64 } else { 0.0 }
    });
    let par = Par::rayon(0);
    let mut fwd = vec![0usize; n];
    let mut bwd = vec![0usize; n];
    let mut mem = MemBuffer::new(faer::linalg::lu::partial_pivoting::factor::lu_in_place_scratch::<usize, f64>(n, n, par, Default::default()));
    let t = Instant::now();
    let _ = faer::linalg::lu::partial_pivoting::factor::lu_in_place(a.as_mut(), &mut fwd, &mut bwd, par, MemStack::new(&mut mem), Default::default());
    t.elapsed().as_secs_f64()
}
