//! **The helical rod** of the paper's appendix B: centreline
//! c(s) = (r cos s, r sin s, p s/2π), s ∈ [0, S], S = L/√(r² + (p/2π)²),
//! a tube of radius ρ about it capped by half spheres centred at the end
//! points (a "capsule" swept along the helix). Reference point: the centre
//! of mass at uniform density (computed exactly, see
//! [`Helix::centre_of_mass`]). Points lie on rings: the tube rings are
//! normal cross-sections at equal arc length, each with `nθ` points, spaced
//! [`MFS_HELIX_RING_ASPECT`](crate::tolerances::MFS_HELIX_RING_ASPECT) ×
//! 2πρ/nθ apart; the cap rings are circles of latitude at meridian spacing
//! 2πρ/nθ, with round(nθ cos φ) points; successive rings are staggered by
//! half a spacing. The Stokeslets sit on such a grid on the inner capsule
//! of radius λρ swept along the same centreline (the point centre + λρn for
//! the surface point centre + ρn); the collocation points on a finer grid
//! on the surface, with
//! [`MFS_HELIX_OVERSAMPLING`](crate::tolerances::MFS_HELIX_OVERSAMPLING) ×
//! nθ points around, and the system is solved by least squares. The number
//! of tube rings is made even, so that each grid is invariant under the
//! helix's two-fold symmetry (rotation by π about the line through the
//! centre of mass along e₁ when the helix has whole turns).
//!
//! `[geometry]`: `kind = "helix"` (radius, pitch, length, rod_radius).
//! `swimmer new`: `--helix r=…,pitch=…,length=…,rod-radius=…`.

use nalgebra::Vector3;

use super::{BodyShape, Shape, ShapeFlag, Surface, check_depth, positive};
use crate::stokes::StokesError;
use crate::swimmer::Geometry;

type V3 = Vector3<f64>;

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
}

fn flag_error(message: String) -> StokesError {
    StokesError::Flag { flag: "--helix".into(), message }
}

/// `r=…,pitch=…,length=…,rod-radius=…` (also `radius`, `p`, `L`, `rho`, `rod_radius`).
fn parse_flag(text: &str) -> Result<Helix, StokesError> {
    let (mut r, mut p, mut l, mut rho) = (None, None, None, None);
    for part in text.split(',') {
        let (k, v) = part
            .split_once('=')
            .ok_or_else(|| flag_error(format!("--helix: `{part}` is not key=value (keys r, pitch, length, rod-radius)")))?;
        let v: f64 = v
            .trim()
            .parse()
            .ok()
            .filter(|x: &f64| x.is_finite())
            .ok_or_else(|| flag_error(format!("--helix: `{}` is not a finite number", v.trim())))?;
        let slot = match k.trim() {
            "r" | "radius" => &mut r,
            "pitch" | "p" => &mut p,
            "length" | "L" => &mut l,
            "rod-radius" | "rod_radius" | "rho" => &mut rho,
            other => return Err(flag_error(format!("--helix: unknown key `{other}` (keys: r, pitch, length, rod-radius)"))),
        };
        if slot.replace(v).is_some() {
            return Err(flag_error(format!("--helix: `{}` given twice", k.trim())));
        }
    }
    let need = |v: Option<f64>, k: &str| v.ok_or_else(|| flag_error(format!("--helix: `{k}=` is missing (give r, pitch, length, rod-radius)")));
    Helix::new(need(r, "r")?, need(p, "pitch")?, need(l, "length")?, need(rho, "rod-radius")?)
}

impl BodyShape for Helix {
    fn kinds() -> &'static [&'static str] {
        &["helix"]
    }

    fn from_geometry(g: &Geometry) -> Result<Self, StokesError> {
        let need = |v: Option<f64>, what: &str| {
            v.ok_or_else(|| StokesError::Geometry { kind: g.kind.clone(), problem: format!("`{what}` is missing") })
        };
        Helix::new(need(g.radius, "radius")?, need(g.pitch, "pitch")?, need(g.length, "length")?, need(g.rod_radius, "rod_radius")?)
    }

    fn flags() -> Vec<ShapeFlag> {
        vec![ShapeFlag {
            long: "helix",
            value_name: "r=…,pitch=…,length=…,rod-radius=…",
            help: "Helical rod capped by half spheres, r=…,pitch=…,length=…,rod-radius=…: the drag matrix is computed by the Stokes solver (`src/stokes/`)",
            parse: |text| Ok(Shape::Helix(parse_flag(text)?)),
        }]
    }

    fn name(&self) -> &'static str {
        "helix"
    }

    fn geometry(&self) -> Geometry {
        Geometry {
            kind: "helix".into(),
            radius: Some(self.radius),
            pitch: Some(self.pitch),
            length: Some(self.length),
            rod_radius: Some(self.rod_radius),
            notes: Some("Centreline s ↦ (r cos s, r sin s, p s/2π), s ∈ [0, L/√(r² + (p/2π)²)]; capped by half spheres; drag matrix at the centre of mass (uniform density), body frame.".into()),
            ..Geometry::default()
        }
    }

    fn reference_point(&self) -> [f64; 3] {
        self.centre_of_mass()
    }

    fn reference_point_name(&self) -> &'static str {
        "the centre of mass at uniform density"
    }

    fn default_depth(&self) -> f64 {
        crate::tolerances::MFS_DEPTH_HELIX
    }

    fn default_points(&self) -> usize {
        crate::tolerances::MFS_POINTS_HELIX
    }

    fn default_swimmer_name(&self) -> String {
        format!("helix-r{}-p{}-L{}-rho{}", self.radius, self.pitch, self.length, self.rod_radius)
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
    fn the_flag_reads_every_key_once() {
        let h = parse_flag("r=0.1330,p=1.1076,L=4.1628,rho=0.0936").unwrap();
        assert_eq!(h, paper());
        assert!(parse_flag("r=1").unwrap_err().to_string().contains("`pitch=` is missing"));
        assert!(parse_flag("r=0.1,r=0.2").unwrap_err().to_string().contains("given twice"));
        assert!(parse_flag("q=1").unwrap_err().to_string().contains("unknown key `q`"));
    }
}
