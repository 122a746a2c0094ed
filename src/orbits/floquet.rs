//! Floquet multipliers from the monodromy, the trivial-multiplier gate,
//! stability, and the test functions of the special points.
//!
//! The monodromy of a cycle of m segments is M = M_{m−1} ⋯ M₀, but its
//! eigenvalues are not read off the product: an eigenvalue much smaller
//! than ‖M‖ has an absolute error of about ε‖M‖ and, at 10⁻¹¹ (a = 0.0159)
//! or 10⁻¹⁵⁰ (a = 10⁻³), no correct digit; and on an unstable cycle
//! (‖M‖ = 10²⁰ on the time-reversed small-a branches) not even the trivial
//! multiplier has one. Instead the flow direction is deflated segment by
//! segment: with orthonormal bases Uᵢ = \[±f̂(Xᵢ), Nᵢ\] (a Householder
//! reflector of the unit velocity f̂ at the segment start), U_{i+1}ᵀ Mᵢ Uᵢ
//! is block upper triangular up to the closure residual (Mᵢ f(Xᵢ) = f(Yᵢ)
//! and Yᵢ = X_{i+1}), with αᵢ = ±f̂_{i+1}·Mᵢf̂ᵢ in the corner and the
//! transverse block Bᵢ = N_{i+1}ᵀ Mᵢ Nᵢ. So the spectrum of M is
//! {∏ αᵢ} ∪ spec(B_{m−1} ⋯ B₀):
//!
//! * the trivial multiplier is μ₁ = ∏ ⟨f(Yᵢ), Mᵢ f(Xᵢ)⟩/|f(Yᵢ)|², how
//!   each segment's monodromy carries the velocity at its start onto the
//!   velocity at its integrated end Yᵢ (equal to ∏ αᵢ·|f(Xᵢ)|/|f(X_{i+1})|
//!   up to the closure residual, which it leaves out: where the flow is
//!   slow, near the ghost of the saddle-node at the regime boundary, a
//!   closure of 10⁻⁹ would otherwise move |f| by 10⁻⁶ relative). |μ₁ − 1|
//!   is the hard accuracy gate ([`crate::tolerances::FLOQUET_TRIVIAL_GATE`]):
//!   it is 0 exactly when the integrated monodromy carries the velocity of
//!   the cycle onto itself;
//! * the non-trivial multipliers are the eigenvalues of B = B_{m−1} ⋯ B₀,
//!   and
//!
//! * det B = ∏ det Mᵢ / ∏ αᵢ = exp(∮ tr A dt) / ∏ αᵢ exactly (Liouville;
//!   ∮ tr A is integrated as a component of its own, so det B keeps its
//!   relative accuracy at 10⁻³⁰⁰);
//! * n = 2: the multiplier is det B;
//! * n = 3: from tr B and det B — a complex pair has modulus √det B and
//!   cos θ = tr B/(2√det B); a real pair keeps the root of larger modulus,
//!   λ_b = (tr B + sign(tr B)√(tr²B − 4 det B))/2, accurate relative to
//!   ∏‖Bᵢ‖, and gets the smaller as det B/λ_b.
//!
//! With enough segments every Bᵢ is moderate and λ_b is resolved; a λ_b
//! below the noise level ε Σᵢ ‖Mᵢ‖ ∏_{j≠i} ‖Bⱼ‖, ε = max(|μ₁ − 1|, 64 ε_mach)
//! (the error ε‖Mᵢ‖ of each factor, carried through the product), is flagged
//! `resolved = false` (only the product is then known — both are reported
//! as its geometric mean when even that is below the noise — and the cycle
//! is stable whenever the noise level is below 1).
//!
//! Test functions (each changes sign at its special point):
//! * fold of cycles: the parameter component of the branch tangent;
//! * period doubling: ∏ (μᵢ + 1) over the non-trivial multipliers (a
//!   complex pair contributes |μ + 1|² > 0, so only a real multiplier
//!   through −1 changes its sign);
//! * Neimark–Sacker: |μ₂|² − 1 while μ₂, μ₃ are a complex pair;
//! * branch point: ∏ (μᵢ − 1) without a fold.
//!
//! The monodromy lives on SO(3), not on the quaternions: a cycle that is
//! symmetric in the double cover (q(T) = −q(0)) has its own multipliers
//! over its SO(3) period, and the lift sign is a separate, topological
//! label (constant along a continuous branch), so it can never be read as a
//! multiplier at −1.

use nalgebra::{Complex, DMatrix, DVector};

use super::problem::Flow;

/// The multipliers of a cycle and what follows from them.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Floquet {
    /// All multipliers, the trivial one first, then by decreasing modulus.
    #[serde(serialize_with = "ser_complex")]
    pub multipliers: Vec<Complex<f64>>,
    /// |μ₁ − 1|.
    pub trivial_deviation: f64,
    /// ln |μ| of each multiplier, kept where |μ| underflows (10⁻³⁰⁰ and
    /// below at a = 10⁻³).
    pub ln_moduli: Vec<f64>,
    /// ln det M = ∮ tr A dt.
    pub log_det: f64,
    /// All non-trivial multipliers inside the unit circle.
    pub stable: bool,
    /// Largest modulus of a non-trivial multiplier.
    pub max_modulus: f64,
    /// The non-trivial multipliers are a complex pair.
    pub complex_pair: bool,
    /// The non-trivial multipliers are resolved individually (else only
    /// their product is, and `max_modulus` is the noise level).
    pub resolved: bool,
}

fn ser_complex<S: serde::Serializer>(v: &[Complex<f64>], s: S) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeSeq;
    let mut seq = s.serialize_seq(Some(v.len()))?;
    for c in v {
        seq.serialize_element(&[c.re, c.im])?;
    }
    seq.end()
}

/// The multipliers of a cycle from its segment flows (in order).
pub fn multipliers<S>(flows: &[Flow<S>]) -> Floquet {
    let n = flows.first().map(|f| f.monodromy.nrows()).unwrap_or(0);
    let m = flows.len();
    let log_det: f64 = flows.iter().map(|f| f.log_det).sum();
    // deflation of the flow direction
    let bases: Vec<DMatrix<f64>> = flows.iter().map(|f| householder_basis(&f.velocity_start)).collect();
    let mut prod = DMatrix::<f64>::identity(n.saturating_sub(1), n.saturating_sub(1));
    let mut log_alpha = 0.0;
    let mut alpha_sign = 1.0;
    let mut ln_b = Vec::with_capacity(m);
    let mut ln_m = Vec::with_capacity(m);
    for (i, f) in flows.iter().enumerate() {
        let (u0, u1) = (&bases[i], &bases[(i + 1) % m]);
        let t = u1.transpose() * &f.monodromy * u0;
        let alpha = t[(0, 0)];
        log_alpha += alpha.abs().ln();
        alpha_sign *= alpha.signum();
        let b = t.view((1, 1), (n - 1, n - 1)).into_owned();
        ln_b.push(b.norm().max(f64::MIN_POSITIVE).ln());
        ln_m.push(f.monodromy.norm().max(f64::MIN_POSITIVE).ln());
        prod = b * prod;
    }
    // the trivial multiplier: how each Mᵢ carries the velocity at its start
    // onto the velocity at its integrated end, ⟨f(Yᵢ), Mᵢ f(Xᵢ)⟩/|f(Yᵢ)|²,
    // multiplied over the segments (the closure residual, which moves
    // Yᵢ off X_{i+1}, cancels from it)
    let one = Complex::new(1.0, 0.0);
    let mu1 = Complex::new(
        flows
            .iter()
            .map(|f| {
                let mf = &f.monodromy * &f.velocity_start;
                mf.dot(&f.velocity_end) / f.velocity_end.norm_squared()
            })
            .product(),
        0.0,
    );
    let trivial_deviation = (mu1 - one).norm();
    // ln |det B| and its sign
    let ln_det_b = log_det - log_alpha;
    let det_b = alpha_sign * ln_det_b.exp();
    // noise of B = ∏ Bᵢ: each Bᵢ carries an error ε‖Mᵢ‖, which the product
    // multiplies by the other factors: ε Σᵢ ‖Mᵢ‖ ∏_{j≠i} ‖Bⱼ‖ (in logs)
    let eps = trivial_deviation.max(64.0 * f64::EPSILON);
    let sum_ln_b: f64 = ln_b.iter().sum();
    let terms: Vec<f64> = (0..m).map(|i| ln_m[i] + sum_ln_b - ln_b[i]).collect();
    let top = terms.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let ln_noise = eps.ln() + top + terms.iter().map(|x| (x - top).exp()).sum::<f64>().ln();
    let mut complex_pair = false;
    let mut resolved = true;
    let (rest, ln_abs): (Vec<Complex<f64>>, Vec<f64>) = match n {
        0 | 1 => (Vec::new(), Vec::new()),
        2 => (vec![Complex::new(det_b, 0.0)], vec![ln_det_b]),
        3 => {
            let tr = prod.trace();
            let disc = tr * tr - 4.0 * det_b;
            let ln_geo = 0.5 * ln_det_b;
            let ln_tr = tr.abs().ln();
            if ln_geo <= ln_noise && (ln_tr.is_nan() || ln_tr <= ln_noise) {
                // both below the noise: only the product is known; report
                // its geometric mean for both
                resolved = false;
                let g = Complex::new(ln_geo.exp(), 0.0);
                (vec![g, g], vec![ln_geo; 2])
            } else if disc < 0.0 {
                complex_pair = true;
                let r = det_b.abs().sqrt();
                let c = (tr / (2.0 * r)).clamp(-1.0, 1.0);
                let th = c.acos();
                (vec![Complex::from_polar(r, th), Complex::from_polar(r, -th)], vec![ln_geo; 2])
            } else {
                let sq = disc.sqrt();
                let big = 0.5 * (tr + if tr >= 0.0 { sq } else { -sq });
                let ln_big = big.abs().ln();
                if ln_big.is_nan() || ln_big <= ln_noise {
                    resolved = false;
                    let small = 0.5 * (tr - if tr >= 0.0 { sq } else { -sq });
                    (vec![Complex::new(big, 0.0), Complex::new(small, 0.0)], vec![ln_big, small.abs().ln()])
                } else {
                    (vec![Complex::new(big, 0.0), Complex::new(det_b / big, 0.0)], vec![ln_big, ln_det_b - ln_big])
                }
            }
        }
        _ => {
            let mut e: Vec<Complex<f64>> = prod.complex_eigenvalues().iter().copied().collect();
            e.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
            let l = e.iter().map(|c| c.norm().ln()).collect();
            (e, l)
        }
    };
    let max_modulus = if resolved { rest.iter().map(|c| c.norm()).fold(0.0, f64::max) } else { ln_noise.exp() };
    let mut multipliers = vec![mu1];
    multipliers.extend(rest);
    let mut ln_moduli = vec![mu1.norm().ln()];
    ln_moduli.extend(ln_abs);
    Floquet { trivial_deviation, log_det, stable: max_modulus < 1.0, max_modulus, complex_pair, resolved, multipliers, ln_moduli }
}

/// An orthonormal basis whose first column is ±v/|v| (a Householder
/// reflector: the same construction, and orientation, for every v).
fn householder_basis(v: &DVector<f64>) -> DMatrix<f64> {
    let n = v.len();
    let norm = v.norm();
    let mut h = DMatrix::<f64>::identity(n, n);
    if norm.is_nan() || norm <= 0.0 {
        return h;
    }
    let mut u = v / norm;
    let s = if u[0] >= 0.0 { 1.0 } else { -1.0 };
    u[0] += s;
    let un = u.norm_squared();
    h -= (&u * u.transpose()) * (2.0 / un);
    h
}

impl Floquet {
    /// The non-trivial multipliers.
    pub fn nontrivial(&self) -> &[Complex<f64>] {
        &self.multipliers[1..]
    }
    /// ∏ (μᵢ + 1): changes sign when a real multiplier crosses −1.
    pub fn period_doubling_test(&self) -> f64 {
        self.nontrivial().iter().fold(Complex::new(1.0, 0.0), |acc, m| acc * (m + 1.0)).re
    }
    /// ∏ (μᵢ − 1): changes sign when a real multiplier crosses +1.
    pub fn plus_one_test(&self) -> f64 {
        self.nontrivial().iter().fold(Complex::new(1.0, 0.0), |acc, m| acc * (m - 1.0)).re
    }
    /// |μ₂μ₃| − 1 for a complex pair (n = 3), else `None`.
    pub fn neimark_sacker_test(&self) -> Option<f64> {
        if self.complex_pair { Some(self.nontrivial()[0].norm_sqr() - 1.0) } else { None }
    }
    /// The multipliers as \[re, im\] pairs.
    pub fn as_pairs(&self) -> Vec<[f64; 2]> {
        self.multipliers.iter().map(|c| [c.re, c.im]).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// S diag(d) S⁻¹ with a non-orthogonal S; the trivial direction is S e₁.
    fn diag_in_basis(d: [f64; 3]) -> DMatrix<f64> {
        let s = DMatrix::from_row_slice(3, 3, &[1.0, 0.3, -0.2, 0.1, 1.0, 0.4, 0.2, -0.5, 1.0]);
        let si = s.clone().try_inverse().unwrap();
        &s * DMatrix::from_diagonal(&DVector::from_row_slice(&d)) * si
    }

    fn seg(m: DMatrix<f64>, v: [f64; 3]) -> Flow<()> {
        let v = DVector::from_row_slice(&v);
        Flow {
            end: (),
            log_det: m.determinant().abs().ln(),
            monodromy: m,
            dparam: DVector::zeros(3),
            velocity_start: v.clone(),
            velocity_end: v,
            cover_end: Vec::new(),
            steps: 0,
        }
    }

    const F: [f64; 3] = [1.0, 0.1, 0.2];

    #[test]
    fn tiny_multipliers_keep_their_relative_accuracy() {
        let d = [1.0, 3e-9, 2e-12];
        let mut s = seg(diag_in_basis(d), F);
        s.log_det = (d[0] * d[1] * d[2]).ln();
        let f = multipliers(&[s]);
        assert!(f.trivial_deviation < 1e-12);
        assert!(f.resolved);
        assert!((f.multipliers[1].re - 3e-9).abs() < 1e-6 * 3e-9, "{:?}", f.multipliers);
        assert!((f.multipliers[2].re - 2e-12).abs() < 1e-3 * 2e-12, "{:?}", f.multipliers);
        assert!(f.stable);
    }

    #[test]
    fn segments_resolve_what_one_product_cannot() {
        // 1e-20 and 1e-30 over the cycle: four segments of 1e-5 and 1e-7.5
        let d = [1.0, 1e-5, 10f64.powf(-7.5)];
        let segs: Vec<Flow<()>> = (0..4)
            .map(|_| {
                let mut s = seg(diag_in_basis(d), F);
                s.log_det = (d[1] * d[2]).ln(); // exact, as Liouville gives it
                s
            })
            .collect();
        let f = multipliers(&segs);
        assert!(f.resolved);
        assert!((f.multipliers[1].re / 1e-20 - 1.0).abs() < 1e-6, "{:?}", f.multipliers);
        assert!((f.multipliers[2].re / 1e-30 - 1.0).abs() < 1e-6, "{:?}", f.multipliers);
        // one segment with the same product cannot resolve them
        let mut one = seg(diag_in_basis([1.0, 1e-20, 1e-30]), F);
        one.log_det = (1e-50f64).ln();
        let g = multipliers(&[one]);
        assert!(!g.resolved && g.stable, "{g:?}");
    }

    #[test]
    fn the_product_of_segments_is_taken_in_order() {
        let a = seg(diag_in_basis([1.0, 0.5, 0.2]), F);
        let b = seg(diag_in_basis([1.0, 4.0, 0.1]), F);
        let f = multipliers(&[a, b]);
        // same basis, so the product is diag(1, 2, 0.02)
        assert!((f.multipliers[1].re - 2.0).abs() < 1e-12);
        assert!((f.multipliers[2].re - 0.02).abs() < 1e-12);
        assert!(!f.stable);
    }

    #[test]
    fn a_complex_pair_gets_its_modulus_from_liouville() {
        let (r, th) = (0.9f64, 0.7f64);
        let m = DMatrix::from_row_slice(3, 3, &[1.0, 0.0, 0.0, 0.0, r * th.cos(), -r * th.sin(), 0.0, r * th.sin(), r * th.cos()]);
        let f = multipliers(&[seg(m, [1.0, 0.0, 0.0])]);
        assert!(f.complex_pair);
        assert!((f.multipliers[1].norm() - r).abs() < 1e-14);
        assert!((f.multipliers[1].arg().abs() - th).abs() < 1e-12);
        assert!(f.neimark_sacker_test().unwrap() < 0.0);
        assert!(f.period_doubling_test() > 0.0);
    }

    #[test]
    fn test_functions_change_sign_at_minus_one_and_plus_one() {
        // in a 3-dimensional flow det M = μ₂μ₃ > 0, so a real multiplier
        // through −1 comes with a second negative one
        let below = multipliers(&[seg(diag_in_basis([1.0, -0.95, -0.3]), F)]);
        let above = multipliers(&[seg(diag_in_basis([1.0, -1.05, -0.3]), F)]);
        assert!(below.period_doubling_test() > 0.0 && above.period_doubling_test() < 0.0);
        let a = multipliers(&[seg(diag_in_basis([1.0, 0.95, 0.3]), F)]);
        let b = multipliers(&[seg(diag_in_basis([1.0, 1.05, 0.3]), F)]);
        assert!(a.plus_one_test() * b.plus_one_test() < 0.0);
        assert!(a.stable && !b.stable);
    }
}
