//! Drag (resistance) matrices of rigid bodies in unbounded Stokes flow, from
//! their shape, by the method of fundamental solutions, and the
//! swimming speed they imply.
//!
//! * [`mfs`]: the method and its conventions — D maps (linear; angular
//!   velocity) to (force; torque) exerted on the fluid, viscosity 1, torques
//!   about a reference point, body frame; the paper's appendix B ordering
//!   (D₁₁ ≈ 12.47 is translational, D₆₆ ≈ 1.02 the spin about the helix
//!   axis). Square systems are solved by LU, oversampled ones by Householder
//!   least squares, both dense (faer, all rayon threads).
//! * [`shape`]: ellipsoids (sphere, spheroids), the capped helical rod of
//!   appendix B, their reference points and discretisations; one file per
//!   shape implementing [`BodyShape`], registered in one list.
//! * [`reference`](mod@reference): the closed forms used for validation.
//! * [`speed`]: the swimming velocity M₁₂(m × B), averaged over relative
//!   equilibria and periodic motions, and the step-out curves.
//!
//! The computed D is not exactly symmetric; max |Dᵢⱼ − Dⱼᵢ| is reported as
//! its error estimate (it falls with the resolution like the error itself).
//!
//! # Convergence (measured on 2 cores shared with other builds, load 7–10)
//!
//! N is the number of Stokeslets (3N unknowns); errors are the largest
//! relative error of the diagonal resistances against the exact values
//! (sphere: 6π, 8π; spheroids: the ellipsoid integrals of [`reference`](mod@reference),
//! which agree with Chwang & Wu to 10⁻⁹), source depth λ = 0.5, square
//! systems.
//!
//! | N | sphere | prolate 2:1 | oblate 2:1 |
//! |---:|---:|---:|---:|
//! | 200 | 1.6e-6 | 2.9e-3 | 1.5e-2 |
//! | 400 | 1.1e-8 | 1.2e-4 | 3.8e-3 |
//! | 800 | 2.3e-12 | 2.7e-6 | 2.5e-4 |
//! | 1200 | – | 9.2e-8 | 3.4e-5 |
//! | 1600 | – | 2.7e-8 | 6.2e-6 |
//!
//! The paper's helix (r = 0.1330, p = 1.1076, L = 4.1628, ρ = 0.0936), λ = 0.3,
//! rings 0.7 × the spacing around apart, collocation grid 1.3 × finer around
//! (about 1.7 × the points), least squares. "error" is the largest relative
//! error over the entries of the printed D above 0.1 in magnitude; "asym."
//! is max |Dᵢⱼ − Dⱼᵢ| of the computed D. The error settles at 0.2–0.26 %:
//! the printed matrix's own discretisation error (its asymmetry is
//! 0.1433 − 0.1427 = 6·10⁻⁴ on D₁₄, 0.4 %), while our asymmetry keeps
//! falling. Seconds are wall-clock on the loaded machine (the CPU time is
//! about a third to a half of it).
//!
//! | N | collocation | error | asym. | seconds |
//! |---:|---:|---:|---:|---:|
//! | 523 | 851 | 2.8e-2 | 5.4e-3 | 0.8 |
//! | 851 | 1510 | 1.3e-2 | 1.1e-3 | 3.3–4.3 |
//! | 1275 (default) | 2060 | 2.6e-3 | 6.6e-4 | 8–12.6 |
//! | 1510 | 2674 | 2.1e-3 | 4.2e-4 | 16 |
//! | 1765 | 3013 | 2.1e-3 | 1.9e-4 | 34 |
//! | 2359 | 4168 | 2.3e-3 | 4.1e-5 | 113 |
//!
//! At N = 1275 the source depth hardly matters (λ = 0.2, 0.3, 0.4, 0.5:
//! errors 2.67, 2.61, 2.68, 2.67 ·10⁻³). A square system (as many
//! collocation points as Stokeslets, λ = 0.3, square cells) needs N ≈ 3000
//! for 0.6 % and converges erratically (N = 1510: 58 % on D₁₄, from a nearly
//! singular collocation matrix); the oversampled least squares removes that
//! at a third of the cost.
//!
//! Dense LU of a 6000×6000 matrix with faer: see the `--ignored` study in
//! `tests/stokes.rs`, which prints it.

pub mod error;
pub mod mfs;
pub mod reference;
pub mod shape;
pub mod speed;

pub use error::StokesError;
pub use mfs::Resistance;
pub use shape::{BodyShape, Ellipsoid, Helix, Shape, ShapeFlag, Surface};

/// The resistance matrix of `shape` about its reference point, with at most
/// `points` collocation points (default: the shape's default) and source
/// depth λ (default: the shape's default).
pub fn resistance(shape: &Shape, points: Option<usize>, depth: Option<f64>) -> Result<Resistance, StokesError> {
    let n = points.unwrap_or_else(|| shape.default_points());
    let lam = depth.unwrap_or_else(|| shape.default_depth());
    let surface = shape.discretise(n, lam)?;
    mfs::solve(&surface, shape.reference_point())
}

/// The swimmer of a computed resistance: its `[drag]` matrix as computed
/// (written with 6 decimals, far below the discretisation error), its
/// `[geometry]` with the discretisation and the error estimate, and the
/// moment as given.
pub fn swimmer_from(
    shape: &Shape,
    r: &Resistance,
    depth: f64,
    moment: [crate::swimmer::Decimal; 3],
    name: &str,
) -> Result<crate::swimmer::Swimmer, crate::error::SwimmerError> {
    use crate::swimmer::{Decimal, MatrixKind, Swimmer};
    let matrix: Vec<Vec<Decimal>> = r
        .d
        .iter()
        .map(|row| row.iter().map(|v| Decimal::parse(&format!("{v:.6}")).unwrap_or_else(|| Decimal::from_f64(*v))).collect())
        .collect();
    let mut g = shape.geometry();
    g.points = Some(r.points);
    g.source_depth = Some(depth);
    g.discretisation = Some(format!(
        "{}; error estimate (asymmetry) max |D_ij − D_ji| = {:.2e}, ‖D − Dᵀ‖/‖D‖ = {:.2e}",
        r.discretisation, r.max_entry_asymmetry, r.asymmetry
    ));
    let x0 = r.reference_point;
    let description = format!(
        "{} computed by magswim from its shape; drag matrix in the body frame about ({:.6}, {:.6}, {:.6}), {}.",
        shape.name(),
        x0[0],
        x0[1],
        x0[2],
        shape.reference_point_name()
    );
    Swimmer::new(
        name,
        &description,
        Some(format!("magswim {}, method of fundamental solutions", env!("CARGO_PKG_VERSION"))),
        Some(g),
        MatrixKind::Drag,
        matrix,
        moment,
    )
}
