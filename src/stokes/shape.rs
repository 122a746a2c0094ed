//! The shapes the solver knows, their reference points, and their surface
//! discretisations (collocation points on the surface, Stokeslets on an
//! inner surface).
//!
//! * **Ellipsoids** (sphere, prolate and oblate spheroids, triaxial), semi-axes
//!   a₁, a₂, a₃ along the body axes e₁, e₂, e₃, centred at the origin (the
//!   reference point). Collocation points: a Fibonacci lattice on the unit
//!   sphere, u ↦ (a₁u₁, a₂u₂, a₃u₃). Stokeslets: the same lattice on the
//!   *confocal* ellipsoid aᵢ'² = aᵢ² − (1 − λ²)a_min², which for a sphere is
//!   the concentric sphere of radius λR and which always encloses the focal
//!   set where the analytic continuation of the exterior flow is singular
//!   (the focal segment of a prolate spheroid, the focal disc of an oblate
//!   one).
//! * **The helical rod** of the paper's appendix B: centreline
//!   c(s) = (r cos s, r sin s, p s/2π), s ∈ [0, S], S = L/√(r² + (p/2π)²),
//!   a tube of radius ρ about it capped by half spheres centred at the end
//!   points (a "capsule" swept along the helix). Reference point: the centre
//!   of mass at uniform density (computed exactly, see
//!   [`Helix::centre_of_mass`]). Points lie on rings: the tube rings are
//!   normal cross-sections at equal arc length, each with `nθ` points, spaced
//!   [`MFS_HELIX_RING_ASPECT`](crate::tolerances::MFS_HELIX_RING_ASPECT) ×
//!   2πρ/nθ apart; the cap rings are circles of latitude at meridian spacing
//!   2πρ/nθ, with round(nθ cos φ) points; successive rings are staggered by
//!   half a spacing. The Stokeslets sit on such a grid on the inner capsule
//!   of radius λρ swept along the same centreline (the point centre + λρn for
//!   the surface point centre + ρn); the collocation points on a finer grid
//!   on the surface, with
//!   [`MFS_HELIX_OVERSAMPLING`](crate::tolerances::MFS_HELIX_OVERSAMPLING) ×
//!   nθ points around, and the system is solved by least squares. The number
//!   of tube rings is made even, so that each grid is invariant under the
//!   helix's two-fold symmetry (rotation by π about the line through the
//!   centre of mass along e₁ when the helix has whole turns).

use nalgebra::Vector3;

use super::error::StokesError;
use crate::swimmer::Geometry;

type V3 = Vector3<f64>;

/// An ellipsoid centred at the origin, semi-axes along e₁, e₂, e₃.
#[derive(Clone, Debug, PartialEq)]
pub struct Ellipsoid {
    /// Semi-axes a₁, a₂, a₃.
    pub semi_axes: [f64; 3],
}

/// The helical rod of appendix B.
#[derive(Clone, Debug, PartialEq)]
pub struct Helix {
    /// Helix radius r ≥ 0 (of the centreline).
    pub radius: f64,
    /// Pitch p ≠ 0 (p > 0: right-handed).
    pub pitch: f64,
    /// Arc length L > 0 of the centreline (the caps come in addition).
    pub length: f64,
    /// Rod radius ρ > 0.
    pub rod_radius: f64,
}

/// A body shape.
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// Sphere, spheroid or triaxial ellipsoid.
    Ellipsoid(Ellipsoid),
    /// Helical rod capped by half spheres.
    Helix(Helix),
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

fn positive(what: &str, v: f64) -> Result<f64, StokesError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(StokesError::BadDimension { what: what.into(), value: v, reason: "must be finite and > 0".into() })
    }
}

fn check_depth(depth: f64) -> Result<(), StokesError> {
    if depth.is_finite() && depth > 0.0 && depth < 1.0 { Ok(()) } else { Err(StokesError::SourceDepth(depth)) }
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

/// The Frenet frame of the helix centreline at s.
#[derive(Clone, Copy, Debug)]
struct Frame {
    c: V3,
    t: V3,
    n: V3,
    b: V3,
}

/// The rings of a helix discretisation: which centre, which axis, latitude.
struct Ring {
    centre: V3,
    axis: V3,
    n: V3,
    b: V3,
    /// cos and sin of the latitude φ (φ = 0 on the tube).
    cos_phi: f64,
    sin_phi: f64,
    count: usize,
}

impl Helix {
    /// Validated helix: all dimensions finite, r ≥ 0, p ≠ 0, L > 0, ρ > 0,
    /// ρ below the radius of curvature, and turns that do not touch.
    pub fn new(radius: f64, pitch: f64, length: f64, rod_radius: f64) -> Result<Self, StokesError> {
        if !(radius.is_finite() && radius >= 0.0) {
            return Err(StokesError::BadDimension { what: "helix radius r".into(), value: radius, reason: "must be finite and ≥ 0".into() });
        }
        if !(pitch.is_finite() && pitch.abs() > 0.0) {
            return Err(StokesError::BadDimension { what: "pitch p".into(), value: pitch, reason: "must be finite and non-zero (negative: left-handed)".into() });
        }
        positive("arc length L", length)?;
        positive("rod radius ρ", rod_radius)?;
        let h = Helix { radius, pitch, length, rod_radius };
        if h.curvature() * rod_radius >= 1.0 {
            return Err(StokesError::BadDimension {
                what: "rod radius ρ".into(),
                value: rod_radius,
                reason: format!("is not below the centreline's radius of curvature 1/κ = {:.6}: the tube would fold onto itself", 1.0 / h.curvature()),
            });
        }
        let gap = h.closest_approach();
        if gap <= 2.0 * rod_radius {
            return Err(StokesError::BadDimension {
                what: "rod radius ρ".into(),
                value: rod_radius,
                reason: format!("2ρ exceeds the distance {gap:.6} between neighbouring turns: the rod would intersect itself"),
            });
        }
        Ok(h)
    }

    /// p/2π.
    pub fn rise(&self) -> f64 {
        self.pitch / (2.0 * std::f64::consts::PI)
    }
    /// |c'(s)| = √(r² + (p/2π)²).
    pub fn speed(&self) -> f64 {
        self.radius.hypot(self.rise())
    }
    /// Parameter range S = L/√(r² + (p/2π)²).
    pub fn s_max(&self) -> f64 {
        self.length / self.speed()
    }
    /// Curvature κ = r/(r² + (p/2π)²).
    pub fn curvature(&self) -> f64 {
        self.radius / (self.speed() * self.speed())
    }

    fn frame(&self, s: f64) -> Frame {
        let (r, h, al) = (self.radius, self.rise(), self.speed());
        let (sn, cs) = s.sin_cos();
        let c = V3::new(r * cs, r * sn, h * s);
        let t = V3::new(-r * sn, r * cs, h) / al;
        let n = V3::new(-cs, -sn, 0.0);
        let b = t.cross(&n);
        Frame { c, t, n, b }
    }

    /// Smallest distance between centreline points more than πρ apart in
    /// arc length (∞ when there are none): the tube is free of
    /// self-intersection when it exceeds 2ρ (for a circle of radius ≥ ρ the
    /// chord of an arc πρ is ≥ 2ρ, so only distinct turns can fail it).
    fn closest_approach(&self) -> f64 {
        let smax = self.s_max();
        let n = ((smax / (2.0 * std::f64::consts::PI)).ceil() as usize * 256).clamp(256, 200_000);
        let ds = smax / n as f64;
        let pts: Vec<V3> = (0..=n).map(|k| self.frame(k as f64 * ds).c).collect();
        let sep = (std::f64::consts::PI * self.rod_radius / (self.speed() * ds)).ceil() as usize;
        let mut best = f64::INFINITY;
        // the distance to a point of the same helix depends only on the
        // parameter difference: test from the first point only
        for k in sep.max(1)..=n {
            best = best.min((pts[k] - pts[0]).norm());
        }
        best
    }

    /// Volume πρ²L + (4/3)πρ³.
    pub fn volume(&self) -> f64 {
        let rho = self.rod_radius;
        std::f64::consts::PI * rho * rho * (self.length + 4.0 / 3.0 * rho)
    }

    /// Centre of mass at uniform density, in closed form. The tube slab at s
    /// has volume πρ² ds_arc and centroid c(s) − (κρ²/4) N(s) (the volume
    /// element (1 − κu) du dv shifts it away from the centre of curvature);
    /// each half sphere has volume (2/3)πρ³ and centroid 3ρ/8 from its centre
    /// along the outward tangent.
    pub fn centre_of_mass(&self) -> [f64; 3] {
        let (r, h, rho) = (self.radius, self.rise(), self.rod_radius);
        let smax = self.s_max();
        let pi = std::f64::consts::PI;
        let k = r + self.curvature() * rho * rho / 4.0;
        let tube_w = pi * rho * rho * self.speed();
        let tube = V3::new(k * smax.sin(), k * (1.0 - smax.cos()), h * smax * smax / 2.0) * tube_w;
        let cap_v = 2.0 / 3.0 * pi * rho.powi(3);
        let f0 = self.frame(0.0);
        let f1 = self.frame(smax);
        let caps = ((f0.c - f0.t * (3.0 * rho / 8.0)) + (f1.c + f1.t * (3.0 * rho / 8.0))) * cap_v;
        let com = (tube + caps) / self.volume();
        [com.x, com.y, com.z]
    }

    fn rings(&self, n_theta: usize) -> Vec<Ring> {
        let rho = self.rod_radius;
        let pi = std::f64::consts::PI;
        let spacing = 2.0 * pi * rho / n_theta as f64;
        let aspect = crate::tolerances::MFS_HELIX_RING_ASPECT;
        let n_cap = ((pi * rho / 2.0 / spacing).round() as usize).max(1);
        let mut n_tube = ((self.length / (spacing * aspect)).round() as usize).max(2);
        if n_tube % 2 == 1 {
            n_tube += 1;
        }
        let smax = self.s_max();
        let f0 = self.frame(0.0);
        let f1 = self.frame(smax);
        let mut rings = Vec::with_capacity(2 * n_cap + n_tube + 1);
        let cap = |f: &Frame, axis: V3, phi: f64| {
            let (sp, cp) = phi.sin_cos();
            let count = if sp.abs() > 1.0 - 1e-12 { 1 } else { ((n_theta as f64 * cp).round() as usize).max(1) };
            Ring { centre: f.c, axis, n: f.n, b: f.b, cos_phi: cp, sin_phi: sp, count }
        };
        for k in 0..n_cap {
            // from the tip (φ = π/2 along −T) towards the tube
            let phi = pi / 2.0 - k as f64 * (pi / 2.0) / n_cap as f64;
            rings.push(cap(&f0, -f0.t, phi));
        }
        for k in 0..=n_tube {
            let f = self.frame(smax * k as f64 / n_tube as f64);
            rings.push(Ring { centre: f.c, axis: f.t, n: f.n, b: f.b, cos_phi: 1.0, sin_phi: 0.0, count: n_theta });
        }
        for k in (0..n_cap).rev() {
            let phi = pi / 2.0 - k as f64 * (pi / 2.0) / n_cap as f64;
            rings.push(cap(&f1, f1.t, phi));
        }
        rings
    }

    /// Number of collocation points with `n_theta` points around the rod.
    pub fn count(&self, n_theta: usize) -> usize {
        self.rings(n_theta).iter().map(|r| r.count).sum()
    }

    /// The largest nθ ≥ 4 whose grid has at most `points` points.
    pub fn n_theta_for(&self, points: usize) -> Result<usize, StokesError> {
        let minimum = self.count(4);
        if points < minimum {
            return Err(StokesError::TooFewPoints { points, minimum, shape: "helix".into() });
        }
        let mut n = 4;
        while self.count(n + 1) <= points {
            n += 1;
        }
        Ok(n)
    }

    fn ring_points(&self, n_theta: usize, radius: f64) -> Vec<[f64; 3]> {
        let mut out = Vec::new();
        for (k, ring) in self.rings(n_theta).iter().enumerate() {
            let offset = if k % 2 == 1 { 0.5 } else { 0.0 };
            for j in 0..ring.count {
                let th = 2.0 * std::f64::consts::PI * (j as f64 + offset) / ring.count as f64;
                let (st, ct) = th.sin_cos();
                let normal = ring.axis * ring.sin_phi + (ring.n * ct + ring.b * st) * ring.cos_phi;
                let x = ring.centre + normal * radius;
                out.push([x.x, x.y, x.z]);
            }
        }
        out
    }

    /// nθ of the collocation grid for a source grid of `n_theta`.
    pub fn collocation_n_theta(n_theta: usize) -> usize {
        ((n_theta as f64 * crate::tolerances::MFS_HELIX_OVERSAMPLING).round() as usize).max(n_theta)
    }

    fn discretise(&self, points: usize, depth: f64) -> Result<Surface, StokesError> {
        check_depth(depth)?;
        let n_theta = self.n_theta_for(points)?;
        let n_c = Self::collocation_n_theta(n_theta);
        let rho = self.rod_radius;
        let sources = self.ring_points(n_theta, depth * rho);
        let collocation = self.ring_points(n_c, rho);
        let describe = |n: usize| {
            let rings = self.rings(n);
            let tube = rings.iter().filter(|r| r.sin_phi.abs() < 1e-15 && r.count == n).count();
            (tube, (rings.len() - tube) / 2)
        };
        let (ts, cs) = describe(n_theta);
        let (tc, cc) = describe(n_c);
        Ok(Surface {
            description: format!(
                "method of fundamental solutions, least squares: {} Stokeslets on the inner capsule of radius λρ about the centreline (source depth λ = {depth}; {n_theta} around the rod, {ts} tube rings, {cs} rings on each cap), {} collocation points on the surface ({n_c} around, {tc} tube rings, {cc} per cap); ring spacing {} × the spacing around",
                sources.len(),
                collocation.len(),
                crate::tolerances::MFS_HELIX_RING_ASPECT
            ),
            collocation,
            sources,
        })
    }
}

impl Shape {
    /// From a swimmer file's `[geometry]`: `kind = "sphere"` (radius),
    /// `"spheroid"` or `"ellipsoid"` (semi_axes = [a₁, a₂, a₃]; a spheroid has
    /// a₁ = a₂, its axis along e₃), `"helix"` (radius, pitch, length,
    /// rod_radius).
    pub fn from_geometry(g: &Geometry) -> Result<Self, StokesError> {
        let need = |v: Option<f64>, what: &str| {
            v.ok_or_else(|| StokesError::Geometry { kind: g.kind.clone(), problem: format!("`{what}` is missing") })
        };
        match g.kind.as_str() {
            "sphere" => {
                let r = need(g.radius, "radius")?;
                Ok(Shape::Ellipsoid(Ellipsoid::new([r, r, r])?))
            }
            "spheroid" | "ellipsoid" => {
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
                Ok(Shape::Ellipsoid(e))
            }
            "helix" => Ok(Shape::Helix(Helix::new(
                need(g.radius, "radius")?,
                need(g.pitch, "pitch")?,
                need(g.length, "length")?,
                need(g.rod_radius, "rod_radius")?,
            )?)),
            other => Err(StokesError::Geometry {
                kind: other.into(),
                problem: "unknown shape; the solver knows \"sphere\", \"spheroid\", \"ellipsoid\" and \"helix\"".into(),
            }),
        }
    }

    /// The `[geometry]` table of this shape (no discretisation).
    pub fn geometry(&self) -> Geometry {
        match self {
            Shape::Ellipsoid(e) => {
                let [a, b, c] = e.semi_axes;
                if a.total_cmp(&b).is_eq() && b.total_cmp(&c).is_eq() {
                    Geometry { kind: "sphere".into(), radius: Some(a), ..Geometry::default() }
                } else {
                    let kind = if a.total_cmp(&b).is_eq() { "spheroid" } else { "ellipsoid" };
                    Geometry { kind: kind.into(), semi_axes: Some(vec![a, b, c]), ..Geometry::default() }
                }
            }
            Shape::Helix(h) => Geometry {
                kind: "helix".into(),
                radius: Some(h.radius),
                pitch: Some(h.pitch),
                length: Some(h.length),
                rod_radius: Some(h.rod_radius),
                notes: Some("Centreline s ↦ (r cos s, r sin s, p s/2π), s ∈ [0, L/√(r² + (p/2π)²)]; capped by half spheres; drag matrix at the centre of mass (uniform density), body frame.".into()),
                ..Geometry::default()
            },
        }
    }

    /// Short name for messages.
    pub fn name(&self) -> &'static str {
        match self {
            Shape::Ellipsoid(_) => "ellipsoid",
            Shape::Helix(_) => "helix",
        }
    }

    /// The point about which torques are taken: the centre of an ellipsoid,
    /// the centre of mass (uniform density) of a helix.
    pub fn reference_point(&self) -> [f64; 3] {
        match self {
            Shape::Ellipsoid(_) => [0.0; 3],
            Shape::Helix(h) => h.centre_of_mass(),
        }
    }

    /// Default source depth λ (see [`crate::stokes`] for how it was chosen).
    pub fn default_depth(&self) -> f64 {
        match self {
            Shape::Ellipsoid(_) => crate::tolerances::MFS_DEPTH_ELLIPSOID,
            Shape::Helix(_) => crate::tolerances::MFS_DEPTH_HELIX,
        }
    }

    /// Default number of collocation points.
    pub fn default_points(&self) -> usize {
        match self {
            Shape::Ellipsoid(_) => crate::tolerances::MFS_POINTS_ELLIPSOID,
            Shape::Helix(_) => crate::tolerances::MFS_POINTS_HELIX,
        }
    }

    /// The collocation points and Stokeslets for about `points` points (at
    /// most `points`) and source depth λ.
    pub fn discretise(&self, points: usize, depth: f64) -> Result<Surface, StokesError> {
        match self {
            Shape::Ellipsoid(e) => e.discretise(points, depth),
            Shape::Helix(h) => h.discretise(points, depth),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper() -> Helix {
        Helix::new(0.1330, 1.1076, 4.1628, 0.0936).unwrap()
    }

    #[test]
    fn helix_has_three_turns_and_its_centre_of_mass_on_the_symmetry_axis() {
        let h = paper();
        let turns = h.s_max() / (2.0 * std::f64::consts::PI);
        assert!((turns - 3.0).abs() < 1e-3, "{turns}");
        let c = h.centre_of_mass();
        // whole turns: the centre of mass is at height 3p/2 and off the axis by
        // (4/3)ρ r/(L + 4ρ/3) (the caps; the tube's first moment cancels)
        let rho = h.rod_radius;
        let x_caps = 4.0 / 3.0 * rho * h.radius / (h.length + 4.0 / 3.0 * rho);
        assert!((c[0] - x_caps).abs() < 1e-4, "{c:?} vs {x_caps}");
        assert!(c[1].abs() < 1e-5);
        assert!((c[2] - h.rise() * h.s_max() / 2.0).abs() < 1e-12);
    }

    #[test]
    fn centre_of_mass_matches_a_monte_carlo_free_quadrature() {
        // midpoint rule over the tube's (s, u, v) coordinates and the caps
        let h = Helix::new(0.3, 1.7, 2.9, 0.12).unwrap();
        let (n_s, n_r, n_t) = (4000, 24, 48);
        let smax = h.s_max();
        let rho = h.rod_radius;
        let (mut m, mut first) = (0.0, V3::zeros());
        for i in 0..n_s {
            let s = (i as f64 + 0.5) * smax / n_s as f64;
            let f = h.frame(s);
            for j in 0..n_r {
                let rr = (j as f64 + 0.5) * rho / n_r as f64;
                for k in 0..n_t {
                    let th = (k as f64 + 0.5) * 2.0 * std::f64::consts::PI / n_t as f64;
                    let (u, v) = (rr * th.cos(), rr * th.sin());
                    let w = (1.0 - h.curvature() * u) * rr;
                    m += w;
                    first += (f.c + f.n * u + f.b * v) * w;
                }
            }
        }
        let scale = smax / n_s as f64 * h.speed() * rho / n_r as f64 * 2.0 * std::f64::consts::PI / n_t as f64;
        let (m, first) = (m * scale, first * scale);
        assert!((m - std::f64::consts::PI * rho * rho * h.length).abs() < 1e-6 * m);
        let cap_v = 2.0 / 3.0 * std::f64::consts::PI * rho.powi(3);
        let (f0, f1) = (h.frame(0.0), h.frame(smax));
        let caps = ((f0.c - f0.t * (3.0 * rho / 8.0)) + (f1.c + f1.t * (3.0 * rho / 8.0))) * cap_v;
        let com = (first + caps) / (m + 2.0 * cap_v);
        let c = h.centre_of_mass();
        for i in 0..3 {
            assert!((com[i] - c[i]).abs() < 1e-5, "{i}: {} vs {}", com[i], c[i]);
        }
    }

    #[test]
    fn grid_points_lie_on_the_surface_and_sources_inside() {
        let h = paper();
        let s = h.discretise(1500, 0.4).unwrap();
        assert!(s.sources.len() <= 1500 && s.sources.len() > 1100, "{}", s.sources.len());
        assert!(s.collocation.len() > s.sources.len());
        // distance from the centreline: sample densely and take the minimum
        let smax = h.s_max();
        let cl: Vec<V3> = (0..=20000).map(|k| h.frame(smax * k as f64 / 20000.0).c).collect();
        let dist = |p: &[f64; 3]| cl.iter().map(|c| (V3::from(*p) - c).norm()).fold(f64::INFINITY, f64::min);
        for (x, y) in s.collocation.iter().zip(&s.sources).step_by(37) {
            // (x and y are on different grids; each is checked alone)
            assert!((dist(x) - h.rod_radius).abs() < 1e-4, "{}", dist(x));
            assert!((dist(y) - 0.4 * h.rod_radius).abs() < 1e-4);
        }
    }

    #[test]
    fn bad_shapes_are_typed_errors() {
        assert!(matches!(Helix::new(0.1, 0.3, 2.0, 0.2), Err(StokesError::BadDimension { .. })));
        assert!(matches!(Helix::new(0.5, 1.0, 2.0, 0.6), Err(StokesError::BadDimension { .. })));
        assert!(matches!(Helix::new(f64::NAN, 1.0, 2.0, 0.1), Err(StokesError::BadDimension { .. })));
        assert!(matches!(Ellipsoid::new([1.0, 0.0, 1.0]), Err(StokesError::BadDimension { .. })));
        let g = Geometry { kind: "torus".into(), ..Geometry::default() };
        assert!(matches!(Shape::from_geometry(&g), Err(StokesError::Geometry { .. })));
        let g = Geometry { kind: "spheroid".into(), semi_axes: Some(vec![1.0, 2.0, 3.0]), ..Geometry::default() };
        assert!(matches!(Shape::from_geometry(&g), Err(StokesError::Geometry { .. })));
        assert!(matches!(paper().discretise(10, 0.4), Err(StokesError::TooFewPoints { .. })));
        assert!(matches!(paper().discretise(1000, 1.0), Err(StokesError::SourceDepth(_))));
    }
}
