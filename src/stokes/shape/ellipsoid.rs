//! **Ellipsoids** (sphere, prolate and oblate spheroids, triaxial), semi-axes
//! a₁, a₂, a₃ along the body axes e₁, e₂, e₃, centred at the origin (the
//! reference point). Collocation points: a Fibonacci lattice on the unit
//! sphere, u ↦ (a₁u₁, a₂u₂, a₃u₃). Stokeslets: the same lattice on the
//! *confocal* ellipsoid aᵢ'² = aᵢ² − (1 − λ²)a_min², which for a sphere is
//! the concentric sphere of radius λR and which always encloses the focal
//! set where the analytic continuation of the exterior flow is singular
//! (the focal segment of a prolate spheroid, the focal disc of an oblate
//! one).
//!
//! `[geometry]`: `kind = "sphere"` (radius), `"spheroid"` or `"ellipsoid"`
//! (semi_axes = [a₁, a₂, a₃]; a spheroid has a₁ = a₂, its axis along e₃).
//! `swimmer new`: `--sphere R`, `--ellipsoid A1,A2,A3`.

use nalgebra::Vector3;

use super::{BodyShape, Shape, ShapeFlag, Surface, check_depth, flag_numbers, positive};
use crate::stokes::StokesError;
use crate::swimmer::Geometry;

type V3 = Vector3<f64>;

/// An ellipsoid centred at the origin, semi-axes along e₁, e₂, e₃.
#[derive(Clone, Debug, PartialEq)]
pub struct Ellipsoid {
    /// Semi-axes a₁, a₂, a₃.
    pub semi_axes: [f64; 3],
}

/// Points i + ½ of a Fibonacci lattice of `n` points on the unit sphere.
fn fibonacci_sphere(n: usize) -> Vec<V3> {
    let golden = std::f64::consts::PI * (1.0 + 5f64.sqrt());
    (0..n)
        .map(|i| {
            let t = (i as f64 + 0.5) / n as f64;
            let z = 1.0 - 2.0 * t;
            let r = (1.0 - z * z).max(0.0).sqrt();
            let phi = golden * (i as f64 + 0.5);
            V3::new(r * phi.cos(), r * phi.sin(), z)
        })
        .collect()
}

impl Ellipsoid {
    /// Validated ellipsoid.
    pub fn new(semi_axes: [f64; 3]) -> Result<Self, StokesError> {
        for (i, a) in semi_axes.iter().enumerate() {
            positive(&format!("semi-axis a{}", i + 1), *a)?;
        }
        Ok(Ellipsoid { semi_axes })
    }

    /// The semi-axes of the confocal ellipsoid on which the Stokeslets sit.
    pub fn source_axes(&self, depth: f64) -> [f64; 3] {
        let amin = self.semi_axes.iter().copied().fold(f64::INFINITY, f64::min);
        let shrink = (1.0 - depth * depth) * amin * amin;
        self.semi_axes.map(|a| (a * a - shrink).max(0.0).sqrt())
    }
}

fn flag_error(flag: &str, message: &str) -> StokesError {
    StokesError::Flag { flag: flag.into(), message: message.into() }
}

impl BodyShape for Ellipsoid {
    fn kinds() -> &'static [&'static str] {
        &["sphere", "spheroid", "ellipsoid"]
    }

    fn from_geometry(g: &Geometry) -> Result<Self, StokesError> {
        if g.kind == "sphere" {
            let r = g.radius.ok_or_else(|| StokesError::Geometry { kind: g.kind.clone(), problem: "`radius` is missing".into() })?;
            return Ellipsoid::new([r, r, r]);
        }
        let ax = g.semi_axes.as_ref().ok_or_else(|| StokesError::Geometry {
            kind: g.kind.clone(),
            problem: "`semi_axes = [a1, a2, a3]` is missing".into(),
        })?;
        if ax.len() != 3 {
            return Err(StokesError::Geometry { kind: g.kind.clone(), problem: format!("semi_axes has {} entries; give three, [a1, a2, a3] along e1, e2, e3", ax.len()) });
        }
        let e = Ellipsoid::new([ax[0], ax[1], ax[2]])?;
        if g.kind == "spheroid" && (ax[0] - ax[1]).abs() > 1e-12 * ax[0].abs().max(ax[1].abs()) {
            return Err(StokesError::Geometry {
                kind: g.kind.clone(),
                problem: format!("a spheroid has a1 = a2 (axis along e3), got {} and {}; use kind = \"ellipsoid\" for three different axes", ax[0], ax[1]),
            });
        }
        Ok(e)
    }

    fn flags() -> Vec<ShapeFlag> {
        vec![
            ShapeFlag {
                long: "sphere",
                value_name: "R",
                help: "Sphere of this radius (drag computed)",
                parse: |text| {
                    let r = flag_numbers(text, "--sphere")?;
                    if r.len() != 1 {
                        return Err(flag_error("--sphere", "--sphere takes one radius"));
                    }
                    Ok(Shape::Ellipsoid(Ellipsoid::new([r[0]; 3])?))
                },
            },
            ShapeFlag {
                long: "ellipsoid",
                value_name: "A1,A2,A3",
                help: "Ellipsoid or spheroid with semi-axes along e₁, e₂, e₃ (drag computed)",
                parse: |text| {
                    let a = flag_numbers(text, "--ellipsoid")?;
                    if a.len() != 3 {
                        return Err(flag_error("--ellipsoid", "--ellipsoid takes three semi-axes A1,A2,A3"));
                    }
                    Ok(Shape::Ellipsoid(Ellipsoid::new([a[0], a[1], a[2]])?))
                },
            },
        ]
    }

    fn name(&self) -> &'static str {
        "ellipsoid"
    }

    /// `sphere` (radius) when the three semi-axes are equal, `spheroid` when
    /// a₁ = a₂, else `ellipsoid` (semi_axes).
    fn geometry(&self) -> Geometry {
        let [a, b, c] = self.semi_axes;
        if a.total_cmp(&b).is_eq() && b.total_cmp(&c).is_eq() {
            Geometry { kind: "sphere".into(), radius: Some(a), ..Geometry::default() }
        } else {
            let kind = if a.total_cmp(&b).is_eq() { "spheroid" } else { "ellipsoid" };
            Geometry { kind: kind.into(), semi_axes: Some(vec![a, b, c]), ..Geometry::default() }
        }
    }

    fn reference_point(&self) -> [f64; 3] {
        [0.0; 3]
    }

    fn reference_point_name(&self) -> &'static str {
        "the centre"
    }

    fn default_depth(&self) -> f64 {
        crate::tolerances::MFS_DEPTH_ELLIPSOID
    }

    fn default_points(&self) -> usize {
        crate::tolerances::MFS_POINTS_ELLIPSOID
    }

    fn default_swimmer_name(&self) -> String {
        format!("ellipsoid-{}-{}-{}", self.semi_axes[0], self.semi_axes[1], self.semi_axes[2])
    }

    fn discretise(&self, points: usize, depth: f64) -> Result<Surface, StokesError> {
        check_depth(depth)?;
        const MIN: usize = 12;
        if points < MIN {
            return Err(StokesError::TooFewPoints { points, minimum: MIN, shape: "ellipsoid".into() });
        }
        let a = self.semi_axes;
        let s = self.source_axes(depth);
        let u = fibonacci_sphere(points);
        let collocation = u.iter().map(|p| [a[0] * p.x, a[1] * p.y, a[2] * p.z]).collect();
        let sources = u.iter().map(|p| [s[0] * p.x, s[1] * p.y, s[2] * p.z]).collect();
        Ok(Surface {
            collocation,
            sources,
            description: format!(
                "method of fundamental solutions: {points} collocation points (Fibonacci lattice mapped to the ellipsoid), {points} Stokeslets on the confocal ellipsoid with semi-axes ({:.6}, {:.6}, {:.6}) (source depth λ = {depth})",
                s[0], s[1], s[2]
            ),
        })
    }
}
