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
