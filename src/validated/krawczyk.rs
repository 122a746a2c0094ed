//! The Krawczyk operator on the two-dimensional section, and enclosures of
//! the Floquet multipliers.
//!
//! For P: ℝ² ⊇ X → ℝ² with DP(X) enclosed by \[DP\], a point x̂ ∈ X and a
//! point matrix C ≈ (mid\[DP\] − I)⁻¹, the Krawczyk operator of F = P − id is
//!
//! K(X) = x̂ − C (P(x̂) − x̂) + (I − C(\[DP\] − I)) (X − x̂).
//!
//! If K(X) ⊂ int X, F has exactly one zero in X, and it lies in K(X)
//! (Krawczyk 1969; Neumaier, *Interval methods for systems of equations*,
//! 1990, th. 5.1.8): P has a unique fixed point in X.

use super::ProofError;
use super::interval::{B64, Ball, Mid, add_up, down, mul_up, up};

/// K(X) for X = x̂ ± `rad`; `Err` unless K(X) ⊂ int X.
pub fn krawczyk<M: Mid>(
    xhat: &[Ball<M>; 2],
    px: &[Ball<M>; 2],
    dp: &[[B64; 2]; 2],
    rad: [f64; 2],
) -> Result<[Ball<M>; 2], ProofError> {
    let a = dp[0][0].m - 1.0;
    let b = dp[0][1].m;
    let c = dp[1][0].m;
    let d = dp[1][1].m - 1.0;
    let det = a * d - b * c;
    if !(det.abs() > 1e-300) || !det.is_finite() {
        return Err(ProofError::NotContracting("DP − I is singular at the centre of the box".into()));
    }
    let cm = [[d / det, -b / det], [-c / det, a / det]];
    let diff: [Ball<M>; 2] = std::array::from_fn(|i| px[i].sub(&xhat[i]));
    let mut k: [Ball<M>; 2] = std::array::from_fn(|i| {
        let t = diff[0].mul_f64(cm[i][0]).add(&diff[1].mul_f64(cm[i][1]));
        xhat[i].point().sub(&t)
    });
    for i in 0..2 {
        let mut spread = 0.0;
        for j in 0..2 {
            let mut m = B64::exact(if i == j { 1.0 } else { 0.0 }, 53);
            for l in 0..2 {
                let e = dp[l][j].sub(&B64::exact(if l == j { 1.0 } else { 0.0 }, 53));
                m = m.sub(&e.mul_f64(cm[i][l]));
            }
            spread = add_up(spread, mul_up(m.mag(), rad[j]));
        }
        k[i] = k[i].inflate(spread);
    }
    for i in 0..2 {
        let x = Ball::new(xhat[i].m.clone(), rad[i]);
        if !k[i].interior_of(&x) {
            return Err(ProofError::NotContracting(format!(
                "K(X) ⊄ int X in coordinate {i}: |K − x̂| + r(K) = {:.3e} against r(X) = {:.3e}",
                add_up(k[i].sub(&xhat[i]).m.abs_up(), k[i].r),
                rad[i]
            )));
        }
    }
    Ok(k)
}

/// An enclosure of a Floquet multiplier (an eigenvalue of DP).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Multiplier {
    /// A real multiplier in \[lo, hi\].
    Real {
        /// Lower bound.
        lo: f64,
        /// Upper bound.
        hi: f64,
    },
    /// One of a complex pair with modulus in \[lo, hi\].
    Complex {
        /// Lower bound of the modulus.
        modulus_lo: f64,
        /// Upper bound of the modulus.
        modulus_hi: f64,
    },
    /// Known only to lie in the disc |λ| ≤ radius.
    Disc {
        /// Radius.
        radius: f64,
    },
}

fn sqrt_ball(x: &B64) -> (f64, f64) {
    let lo = down(x.m - x.r).max(0.0);
    let hi = up(x.m + x.r);
    (down(lo.sqrt()).max(0.0), up(hi.sqrt()))
}

/// The two non-trivial multipliers enclosed from \[DP\] (2×2), and whether
/// stability (both inside the unit disc) or instability is proved.
pub fn multipliers(dp: &[[B64; 2]; 2]) -> (Vec<Multiplier>, Option<bool>) {
    let tr = dp[0][0].add(&dp[1][1]);
    let det = dp[0][0].mul(&dp[1][1]).sub(&dp[0][1].mul(&dp[1][0]));
    let disc = tr.sqr().sub(&det.mul_f64(4.0));
    // a disc bound valid in every case: |λ| ≤ ‖DP‖∞
    let norm = (0..2).map(|i| add_up(dp[i][0].mag(), dp[i][1].mag())).fold(0.0, f64::max);
    let half = |x: f64| x * 0.5;
    let (ms, rho_hi, rho_lo) = if disc.is_positive() {
        let (sl, sh) = sqrt_ball(&disc);
        let lo1 = down(half(down(tr.m - tr.r) + sl));
        let hi1 = up(half(up(tr.m + tr.r) + sh));
        let lo2 = down(half(down(tr.m - tr.r) - sh));
        let hi2 = up(half(up(tr.m + tr.r) - sl));
        let rho_hi = hi1.abs().max(lo1.abs()).max(hi2.abs()).max(lo2.abs()).min(norm);
        let mig = |l: f64, h: f64| if l > 0.0 { l } else if h < 0.0 { -h } else { 0.0 };
        let rho_lo = mig(lo1, hi1).max(mig(lo2, hi2));
        (vec![Multiplier::Real { lo: lo1, hi: hi1 }, Multiplier::Real { lo: lo2, hi: hi2 }], rho_hi, rho_lo)
    } else if disc.is_negative() && det.is_positive() {
        let (ml, mh) = sqrt_ball(&det);
        (vec![Multiplier::Complex { modulus_lo: ml, modulus_hi: mh }; 2], mh.min(norm), ml)
    } else {
        let r = add_up(half(tr.mag()), half(sqrt_ball(&B64::new(0.0, disc.mag())).1)).min(norm);
        (vec![Multiplier::Disc { radius: r }; 2], r, 0.0)
    };
    let stable = if rho_hi < 1.0 {
        Some(true)
    } else if rho_lo > 1.0 {
        Some(false)
    } else {
        None
    };
    (ms, stable)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A contraction with the fixed point in X is proved; one whose fixed
    /// point lies outside X is not.
    #[test]
    fn krawczyk_accepts_a_contraction_and_rejects_a_missed_box() {
        // P(x) = 0.1 x + (0.9, 0): fixed point (1, 0)
        let dp = [[B64::exact(0.1, 53), B64::exact(0.0, 53)], [B64::exact(0.0, 53), B64::exact(0.1, 53)]];
        let xh = [B64::exact(1.001, 53), B64::exact(0.0, 53)];
        let px = [B64::exact(0.1 * 1.001 + 0.9, 53), B64::exact(0.0, 53)];
        let k = krawczyk(&xh, &px, &dp, [0.01, 0.01]).unwrap();
        assert!(B64::exact(1.0, 53).subset_of(&k[0]));
        // the same map evaluated about x̂ = 1.5 with a box of radius 0.1 misses x = 1
        let xh = [B64::exact(1.5, 53), B64::exact(0.0, 53)];
        let px = [B64::exact(0.1 * 1.5 + 0.9, 53), B64::exact(0.0, 53)];
        assert!(krawczyk(&xh, &px, &dp, [0.1, 0.1]).is_err());
    }

    #[test]
    fn multipliers_of_a_diagonal_matrix() {
        let dp = [[B64::new(0.5, 1e-9), B64::new(0.0, 1e-9)], [B64::new(0.0, 1e-9), B64::new(-0.2, 1e-9)]];
        let (m, st) = multipliers(&dp);
        assert_eq!(st, Some(true));
        let has = |x: f64| m.iter().any(|mm| matches!(mm, Multiplier::Real { lo, hi } if *lo <= x && x <= *hi));
        assert!(has(0.5) && has(-0.2), "{m:?}");
        let dp = [[B64::new(1.5, 1e-9), B64::new(0.0, 1e-9)], [B64::new(0.0, 1e-9), B64::new(0.2, 1e-9)]];
        assert_eq!(multipliers(&dp).1, Some(false));
    }
}
