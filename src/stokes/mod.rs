//! Drag (resistance) matrices of rigid bodies in unbounded Stokes flow, from
//! their shape, by the method of fundamental solutions (issue 9).
//!
//! See [`mfs`] for the method and its conventions, [`shape`] for the shapes
//! and their discretisations, [`reference`] for the closed forms used as
//! validation, and [`speed`] for the swimming speed computed from the full
//! mobility matrix.

pub mod error;
pub mod mfs;
pub mod reference;
pub mod shape;
pub mod speed;

pub use error::StokesError;
pub use mfs::Resistance;
pub use shape::{Ellipsoid, Helix, Shape, Surface};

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
        "{} computed by magswim from its shape; drag matrix in the body frame about ({:.6}, {:.6}, {:.6}){}.",
        shape.name(),
        x0[0],
        x0[1],
        x0[2],
        if matches!(shape, Shape::Helix(_)) { ", the centre of mass at uniform density" } else { ", the centre" }
    );
    Swimmer::new(
        name,
        &description,
        Some(format!("magswim {} (method of fundamental solutions, issue 9)", env!("CARGO_PKG_VERSION"))),
        Some(g),
        MatrixKind::Drag,
        matrix,
        moment,
    )
}
