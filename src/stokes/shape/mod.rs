//! The shapes the solver knows, their reference points, and their surface
//! discretisations (collocation points on the surface, Stokeslets on an
//! inner surface).
//!
//! Every shape is one file of this directory implementing [`BodyShape`]:
//!
//! * [`ellipsoid`]: sphere, prolate and oblate spheroids, triaxial
//!   ellipsoids (`kind = "sphere"`, `"spheroid"`, `"ellipsoid"`;
//!   `swimmer new --sphere`, `--ellipsoid`);
//! * [`helix`]: the helical rod of the paper's appendix B (`kind = "helix"`;
//!   `swimmer new --helix`).
//!
//! The shapes are registered in one place, the `shapes!` invocation
//! below: it makes the [`Shape`] enum (one variant per shape), reads a
//! swimmer file's `[geometry]` table with the shape that claims its `kind`
//! ([`Shape::from_geometry`]), and lists the flags of `magswim swimmer new`
//! ([`flags`]).
//!
//! # Adding a shape
//!
//! A torus, say: a file `src/stokes/shape/torus.rs` with the type, its
//! validation and its discretisation,
//!
//! ```ignore
//! //! A torus of major radius R and tube radius ρ about e₃, centred at the origin.
//! use super::{BodyShape, ShapeFlag, Surface, flag_numbers, positive};
//! use crate::stokes::StokesError;
//! use crate::swimmer::Geometry;
//!
//! #[derive(Clone, Debug, PartialEq)]
//! pub struct Torus { pub major: f64, pub tube: f64 }
//!
//! impl BodyShape for Torus {
//!     fn kinds() -> &'static [&'static str] { &["torus"] }
//!     fn from_geometry(g: &Geometry) -> Result<Self, StokesError> { /* radius, rod_radius */ }
//!     fn flags() -> Vec<ShapeFlag> {
//!         vec![ShapeFlag {
//!             long: "torus",
//!             value_name: "R,RHO",
//!             help: "Torus of major radius R and tube radius RHO about e₃ (drag computed)",
//!             parse: |text| { let v = flag_numbers(text, "--torus")?; /* … */ },
//!         }]
//!     }
//!     fn name(&self) -> &'static str { "torus" }
//!     fn geometry(&self) -> Geometry { /* kind = "torus", radius, rod_radius */ }
//!     fn reference_point(&self) -> [f64; 3] { [0.0; 3] }
//!     fn reference_point_name(&self) -> &'static str { "the centre" }
//!     fn default_depth(&self) -> f64 { 0.5 }
//!     fn default_points(&self) -> usize { 1200 }
//!     fn default_swimmer_name(&self) -> String { format!("torus-R{}-rho{}", self.major, self.tube) }
//!     fn discretise(&self, points: usize, depth: f64) -> Result<Surface, StokesError> { /* … */ }
//! }
//! ```
//!
//! and one line in the registry:
//!
//! ```ignore
//! shapes! {
//!     Ellipsoid(ellipsoid::Ellipsoid),
//!     Helix(helix::Helix),
//!     Torus(torus::Torus),
//! }
//! ```
//!
//! `magswim swimmer new --torus 2,0.3` and swimmer files with
//! `kind = "torus"` then work, and `Shape::Torus(…)` is a shape like the
//! others. (A shape whose `[geometry]` needs a key that
//! [`Geometry`] does not have yet adds the field there too.)

use super::error::StokesError;
use crate::swimmer::Geometry;

pub mod ellipsoid;
pub mod helix;

pub use ellipsoid::Ellipsoid;
pub use helix::Helix;

/// A body shape the solver can discretise: one implementation per file of
/// this directory, registered in the `shapes!` list of this module.
///
/// The associated functions without `self` (`kinds`, `from_geometry`,
/// `flags`) describe the shape's type; the methods describe one body.
pub trait BodyShape: std::fmt::Debug {
    /// The `[geometry]` kinds this shape reads (`kind = "…"`).
    fn kinds() -> &'static [&'static str]
    where
        Self: Sized;

    /// From a swimmer file's `[geometry]` table whose kind is one of
    /// [`kinds`](BodyShape::kinds).
    fn from_geometry(g: &Geometry) -> Result<Self, StokesError>
    where
        Self: Sized;

    /// The flags of `magswim swimmer new` that make this shape.
    fn flags() -> Vec<ShapeFlag>
    where
        Self: Sized;

    /// Short name for messages.
    fn name(&self) -> &'static str;

    /// The `[geometry]` table of this shape (no discretisation).
    fn geometry(&self) -> Geometry;

    /// The point about which torques are taken.
    fn reference_point(&self) -> [f64; 3];

    /// What the reference point is, in words ("the centre").
    fn reference_point_name(&self) -> &'static str;

    /// Default source depth λ (see [`crate::stokes`] for how it was chosen).
    fn default_depth(&self) -> f64;

    /// Default number of collocation points.
    fn default_points(&self) -> usize;

    /// The name of a swimmer made from this shape when none is given, made
    /// from its dimensions.
    fn default_swimmer_name(&self) -> String;

    /// The collocation points and Stokeslets for about `points` points (at
    /// most `points`) and source depth λ.
    fn discretise(&self, points: usize, depth: f64) -> Result<Surface, StokesError>;
}

/// A flag of `magswim swimmer new` that gives a shape: `--LONG VALUE`.
#[derive(Clone, Copy, Debug)]
pub struct ShapeFlag {
    /// The long flag without the dashes (`helix`).
    pub long: &'static str,
    /// The value's placeholder in the help (`R`, `A1,A2,A3`).
    pub value_name: &'static str,
    /// The help line (without a final period, as clap shows a doc comment).
    pub help: &'static str,
    /// The shape of a value; the errors name the flag.
    pub parse: fn(&str) -> Result<Shape, StokesError>,
}

/// The shapes, in one place: each line is a variant of [`Shape`] and the
/// type, implementing [`BodyShape`], that it holds.
macro_rules! shapes {
    ($($(#[$doc:meta])* $variant:ident($ty:ty),)+) => {
        /// A body shape: one of the registered [`BodyShape`]s.
        #[derive(Clone, Debug, PartialEq)]
        pub enum Shape {
            $($(#[$doc])* $variant($ty),)+
        }

        $(impl From<$ty> for Shape {
            fn from(s: $ty) -> Self {
                Shape::$variant(s)
            }
        })+

        impl Shape {
            /// The shape as its [`BodyShape`].
            pub fn body(&self) -> &dyn BodyShape {
                match self {
                    $(Shape::$variant(s) => s,)+
                }
            }
        }

        /// For each registered shape: the `[geometry]` kinds it reads and
        /// how it reads them.
        fn readers() -> Vec<(&'static [&'static str], fn(&Geometry) -> Result<Shape, StokesError>)> {
            vec![$((<$ty as BodyShape>::kinds(), |g| Ok(Shape::$variant(<$ty as BodyShape>::from_geometry(g)?))),)+]
        }

        /// The flags of `magswim swimmer new` of all registered shapes.
        pub fn flags() -> Vec<ShapeFlag> {
            let mut all = Vec::new();
            $(all.extend(<$ty as BodyShape>::flags());)+
            all
        }
    };
}

shapes! {
    /// Sphere, spheroid or triaxial ellipsoid.
    Ellipsoid(ellipsoid::Ellipsoid),
    /// Helical rod capped by half spheres.
    Helix(helix::Helix),
}

/// The points of one discretisation.
#[derive(Clone, Debug, PartialEq)]
pub struct Surface {
    /// Collocation points on the body surface.
    pub collocation: Vec<[f64; 3]>,
    /// Stokeslet positions inside the body (as many as collocation points).
    pub sources: Vec<[f64; 3]>,
    /// Human-readable description of the grid.
    pub description: String,
}

/// `v` if finite and > 0, else a [`StokesError::BadDimension`] naming `what`.
fn positive(what: &str, v: f64) -> Result<f64, StokesError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(StokesError::BadDimension { what: what.into(), value: v, reason: "must be finite and > 0".into() })
    }
}

/// A source depth λ in (0, 1).
fn check_depth(depth: f64) -> Result<(), StokesError> {
    if depth.is_finite() && depth > 0.0 && depth < 1.0 { Ok(()) } else { Err(StokesError::SourceDepth(depth)) }
}

/// The comma-separated finite numbers of a flag's value (`flag` names it in
/// the error).
fn flag_numbers(text: &str, flag: &str) -> Result<Vec<f64>, StokesError> {
    text.split(',')
        .map(|t| {
            let t = t.trim();
            t.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| StokesError::Flag { flag: flag.into(), message: format!("{flag}: `{t}` is not a finite number") })
        })
        .collect()
}

impl Shape {
    /// From a swimmer file's `[geometry]`: the registered shape whose
    /// [`kinds`](BodyShape::kinds) include its `kind` reads it
    /// (`"sphere"`: radius; `"spheroid"` or `"ellipsoid"`: semi_axes =
    /// [a₁, a₂, a₃], a spheroid has a₁ = a₂, its axis along e₃; `"helix"`:
    /// radius, pitch, length, rod_radius).
    pub fn from_geometry(g: &Geometry) -> Result<Self, StokesError> {
        let readers = readers();
        if let Some((_, read)) = readers.iter().find(|(kinds, _)| kinds.contains(&g.kind.as_str())) {
            return read(g);
        }
        let known: Vec<String> = readers.iter().flat_map(|(kinds, _)| kinds.iter()).map(|k| format!("{k:?}")).collect();
        let list = match known.split_last() {
            Some((last, rest)) if !rest.is_empty() => format!("{} and {last}", rest.join(", ")),
            _ => known.join(""),
        };
        Err(StokesError::Geometry { kind: g.kind.clone(), problem: format!("unknown shape; the solver knows {list}") })
    }

    /// The `[geometry]` table of this shape (no discretisation).
    pub fn geometry(&self) -> Geometry {
        self.body().geometry()
    }

    /// Short name for messages.
    pub fn name(&self) -> &'static str {
        self.body().name()
    }

    /// The point about which torques are taken: the centre of an ellipsoid,
    /// the centre of mass (uniform density) of a helix.
    pub fn reference_point(&self) -> [f64; 3] {
        self.body().reference_point()
    }

    /// What the reference point is, in words.
    pub fn reference_point_name(&self) -> &'static str {
        self.body().reference_point_name()
    }

    /// Default source depth λ (see [`crate::stokes`] for how it was chosen).
    pub fn default_depth(&self) -> f64 {
        self.body().default_depth()
    }

    /// Default number of collocation points.
    pub fn default_points(&self) -> usize {
        self.body().default_points()
    }

    /// The name of a swimmer made from this shape when none is given.
    pub fn default_swimmer_name(&self) -> String {
        self.body().default_swimmer_name()
    }

    /// The collocation points and Stokeslets for about `points` points (at
    /// most `points`) and source depth λ.
    pub fn discretise(&self, points: usize, depth: f64) -> Result<Surface, StokesError> {
        self.body().discretise(points, depth)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper() -> Helix {
        Helix::new(0.1330, 1.1076, 4.1628, 0.0936).unwrap()
    }

    #[test]
    fn bad_shapes_are_typed_errors() {
        assert!(matches!(Helix::new(0.1, 0.3, 2.0, 0.2), Err(StokesError::BadDimension { .. })));
        assert!(matches!(Helix::new(0.5, 1.0, 2.0, 0.6), Err(StokesError::BadDimension { .. })));
        assert!(matches!(Helix::new(f64::NAN, 1.0, 2.0, 0.1), Err(StokesError::BadDimension { .. })));
        assert!(matches!(Ellipsoid::new([1.0, 0.0, 1.0]), Err(StokesError::BadDimension { .. })));
        let g = Geometry { kind: "torus".into(), ..Geometry::default() };
        let e = Shape::from_geometry(&g).unwrap_err();
        assert!(matches!(e, StokesError::Geometry { .. }));
        assert_eq!(
            e.to_string(),
            "[geometry] kind = \"torus\": unknown shape; the solver knows \"sphere\", \"spheroid\", \"ellipsoid\" and \"helix\""
        );
        let g = Geometry { kind: "spheroid".into(), semi_axes: Some(vec![1.0, 2.0, 3.0]), ..Geometry::default() };
        assert!(matches!(Shape::from_geometry(&g), Err(StokesError::Geometry { .. })));
        assert!(matches!(paper().discretise(10, 0.4), Err(StokesError::TooFewPoints { .. })));
        assert!(matches!(paper().discretise(1000, 1.0), Err(StokesError::SourceDepth(_))));
    }

    #[test]
    fn geometry_tables_read_back_to_the_same_shape() {
        for s in [
            Shape::from(Ellipsoid::new([0.7; 3]).unwrap()),
            Shape::from(Ellipsoid::new([1.0, 1.0, 2.0]).unwrap()),
            Shape::from(Ellipsoid::new([1.0, 2.0, 3.0]).unwrap()),
            Shape::from(paper()),
        ] {
            assert_eq!(Shape::from_geometry(&s.geometry()).unwrap(), s);
        }
    }

    #[test]
    fn every_flag_names_itself_in_its_errors() {
        let all = flags();
        let longs: Vec<&str> = all.iter().map(|f| f.long).collect();
        assert_eq!(longs, ["sphere", "ellipsoid", "helix"]);
        for f in &all {
            let e = (f.parse)("x").unwrap_err().to_string();
            assert!(e.starts_with(&format!("--{}", f.long)), "{e}");
        }
    }
}
