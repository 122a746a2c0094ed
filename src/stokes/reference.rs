//! Closed-form resistances the solver is validated against (viscosity 1).
//!
//! * Sphere of radius R: force 6πR per unit velocity, torque 8πR³ per unit
//!   angular velocity (Stokes 1851; Kirchhoff).
//! * Prolate spheroid, semi-axes a (along its axis) > b, eccentricity
//!   e = √(1 − b²/a²), 𝓛 = ln((1 + e)/(1 − e)) — A. T. Chwang and
//!   T. Y.-T. Wu, J. Fluid Mech. 67 (1975) 787, eqs. (55), (56), (67), (68);
//!   the same in Kim & Karrila, *Microhydrodynamics*, table 3.4:
//!   - axial force      6πa · (8/3) e³ / (−2e + (1 + e²)𝓛)
//!   - transverse force 6πa · (16/3) e³ / (2e + (3e² − 1)𝓛)
//!   - axial torque     8πa³ · (4/3) e³ (1 − e²) / (2e − (1 − e²)𝓛)
//!   - transverse torque 8πa³ · (4/3) e³ (2 − e²) / (−2e + (1 + e²)𝓛)
//!
//!   For a = 2, b = 1 these are 22.6938, 25.9916, 40.5480, 75.6458.
//! * Any ellipsoid, semi-axes a₁, a₂, a₃ (Oberbeck 1876, Edwardes 1892,
//!   Jeffery 1922): with Δ(λ) = √((a₁² + λ)(a₂² + λ)(a₃² + λ)),
//!   χ = ∫₀^∞ dλ/Δ = 2R_F(a₁², a₂², a₃²) and
//!   αᵢ = ∫₀^∞ dλ/((aᵢ² + λ)Δ) = (2/3)R_D(aⱼ², aₖ², aᵢ²) (Carlson's
//!   symmetric integrals), the force along eᵢ is 16π/(χ + aᵢ²αᵢ) and the
//!   torque about eᵢ is 16π(aⱼ² + aₖ²)/(3(aⱼ²αⱼ + aₖ²αₖ)). This covers
//!   oblate spheroids, for which no closed form is encoded here; on prolate
//!   spheroids it agrees with Chwang & Wu (a unit test).

/// Force per unit velocity of a sphere of radius `r`: 6πr.
pub fn sphere_force(r: f64) -> f64 {
    6.0 * std::f64::consts::PI * r
}

/// Torque per unit angular velocity of a sphere: 8πr³.
pub fn sphere_torque(r: f64) -> f64 {
    8.0 * std::f64::consts::PI * r.powi(3)
}

/// Chwang & Wu's resistances of a prolate spheroid with semi-axes
/// `axial` > `equatorial`: (axial force, transverse force, axial torque,
/// transverse torque). `None` unless axial > equatorial > 0.
pub fn prolate_chwang_wu(axial: f64, equatorial: f64) -> Option<[f64; 4]> {
    if !(equatorial > 0.0 && axial > equatorial && axial.is_finite()) {
        return None;
    }
    let a = axial;
    let e = (1.0 - (equatorial / axial).powi(2)).sqrt();
    let e2 = e * e;
    let e3 = e2 * e;
    let l = ((1.0 + e) / (1.0 - e)).ln();
    let pi = std::f64::consts::PI;
    let fa = 6.0 * pi * a * (8.0 / 3.0) * e3 / (-2.0 * e + (1.0 + e2) * l);
    let ft = 6.0 * pi * a * (16.0 / 3.0) * e3 / (2.0 * e + (3.0 * e2 - 1.0) * l);
    let ta = 8.0 * pi * a.powi(3) * (4.0 / 3.0) * e3 * (1.0 - e2) / (2.0 * e - (1.0 - e2) * l);
    let tt = 8.0 * pi * a.powi(3) * (4.0 / 3.0) * e3 * (2.0 - e2) / (-2.0 * e + (1.0 + e2) * l);
    Some([fa, ft, ta, tt])
}

/// Carlson's R_F(x, y, z) by duplication (Carlson 1995, Numer. Algorithms
/// 10, 13), to about 1e-15 relative.
pub fn carlson_rf(x: f64, y: f64, z: f64) -> f64 {
    let (mut x, mut y, mut z) = (x, y, z);
    loop {
        let mu = (x + y + z) / 3.0;
        let (dx, dy, dz) = (1.0 - x / mu, 1.0 - y / mu, 1.0 - z / mu);
        if dx.abs().max(dy.abs()).max(dz.abs()) < 1e-4 {
            let e2 = dx * dy - dz * dz;
            let e3 = dx * dy * dz;
            return (1.0 - e2 / 10.0 + e3 / 14.0 + e2 * e2 / 24.0 - 3.0 * e2 * e3 / 44.0) / mu.sqrt();
        }
        let (sx, sy, sz) = (x.sqrt(), y.sqrt(), z.sqrt());
        let lam = sx * sy + sx * sz + sy * sz;
        x = (x + lam) / 4.0;
        y = (y + lam) / 4.0;
        z = (z + lam) / 4.0;
    }
}

/// Carlson's R_D(x, y, z) = (3/2)∫₀^∞ dt/((t + z)√((t + x)(t + y)(t + z))).
pub fn carlson_rd(x: f64, y: f64, z: f64) -> f64 {
    let (mut x, mut y, mut z) = (x, y, z);
    let (mut sum, mut fac) = (0.0, 1.0);
    loop {
        let mu = (x + y + 3.0 * z) / 5.0;
        let (dx, dy, dz) = (1.0 - x / mu, 1.0 - y / mu, 1.0 - z / mu);
        if dx.abs().max(dy.abs()).max(dz.abs()) < 1e-4 {
            let ea = dx * dy;
            let eb = dz * dz;
            let ec = ea - eb;
            let ed = ea - 6.0 * eb;
            let ee = ed + ec + ec;
            let s = 1.0 + ed * (-3.0 / 14.0 + 9.0 / 88.0 * ed - 9.0 / 52.0 * dz * ee)
                + dz * (ee / 6.0 + dz * (-9.0 / 22.0 * ec + dz * 3.0 / 26.0 * ea));
            return 3.0 * sum + fac * s / (mu * mu.sqrt());
        }
        let (sx, sy, sz) = (x.sqrt(), y.sqrt(), z.sqrt());
        let lam = sx * sy + sx * sz + sy * sz;
        sum += fac / (sz * (z + lam));
        fac /= 4.0;
        x = (x + lam) / 4.0;
        y = (y + lam) / 4.0;
        z = (z + lam) / 4.0;
    }
}

/// The diagonal resistances of an ellipsoid: ([F₁, F₂, F₃], [T₁, T₂, T₃]).
pub fn ellipsoid(semi_axes: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let s = semi_axes.map(|a| a * a);
    let chi = 2.0 * carlson_rf(s[0], s[1], s[2]);
    let alpha = [
        2.0 / 3.0 * carlson_rd(s[1], s[2], s[0]),
        2.0 / 3.0 * carlson_rd(s[2], s[0], s[1]),
        2.0 / 3.0 * carlson_rd(s[0], s[1], s[2]),
    ];
    let pi = std::f64::consts::PI;
    let f = [0, 1, 2].map(|i| 16.0 * pi / (chi + s[i] * alpha[i]));
    let t = [0, 1, 2].map(|i| {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        16.0 * pi * (s[j] + s[k]) / (3.0 * (s[j] * alpha[j] + s[k] * alpha[k]))
    });
    (f, t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chwang_wu_gives_the_values_for_semi_axes_2_and_1() {
        let v = prolate_chwang_wu(2.0, 1.0).unwrap();
        for (x, r) in v.iter().zip([22.6938, 25.9916, 40.5480, 75.6458]) {
            assert!((x - r).abs() < 5e-5, "{x} vs {r}");
        }
    }

    #[test]
    fn carlson_integrals_match_known_values() {
        // R_F(1,2,0) = 1.3110287771461, R_D(0,2,1) = 1.7972103521034 (Carlson 1995)
        assert!((carlson_rf(1.0, 2.0, 0.0) - 1.311_028_777_146_1).abs() < 1e-12);
        assert!((carlson_rd(0.0, 2.0, 1.0) - 1.797_210_352_103_4).abs() < 1e-12);
    }

    #[test]
    fn ellipsoid_formula_reduces_to_sphere_and_to_chwang_wu() {
        let (f, t) = ellipsoid([1.3, 1.3, 1.3]);
        for i in 0..3 {
            assert!((f[i] / sphere_force(1.3) - 1.0).abs() < 1e-13);
            assert!((t[i] / sphere_torque(1.3) - 1.0).abs() < 1e-13);
        }
        for (a, b) in [(2.0, 1.0), (5.0, 0.7), (1.01, 1.0)] {
            let cw = prolate_chwang_wu(a, b).unwrap();
            let (f, t) = ellipsoid([b, b, a]);
            for (x, y) in [(f[2], cw[0]), (f[0], cw[1]), (t[2], cw[2]), (t[0], cw[3])] {
                // 1.01:1 loses digits to cancellation in Chwang & Wu's forms
                assert!((x / y - 1.0).abs() < 1e-9, "{a}:{b}: {x} vs {y}");
            }
        }
    }
}
