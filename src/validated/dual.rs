//! First-order dual numbers over `f64` balls: the variational equation of
//! the validated integrator by forward differentiation.

use super::interval::{Arith, B64, add_up, arith_by_methods};

/// 1 + 16·2⁻⁵³ (exact): the inflation of a fused radius (below).
const FUSED_INFLATION: f64 = 1.0 + 8.0 * f64::EPSILON;
/// 2⁻¹⁰⁷⁴, the smallest positive subnormal double.
const TINY: f64 = 5e-324;

/// The ball of x·y + z·w for the balls ⟨x, r_x⟩, ⟨y, r_y⟩, ⟨z, r_z⟩,
/// ⟨w, r_w⟩, with one radius computation (the gradient entry of a
/// product, gᵢ = a.gᵢ·b.v + a.v·b.gᵢ).
///
/// With u = 2⁻⁵³, p = fl(xy), q = fl(zw), m = fl(p + q): the centre's error
/// |xy + zw − m| ≤ u(|p| + |q| + |m|) up to second-order terms in u, plus
/// 3·2⁻¹⁰⁷⁵ for results that underflow; the spread of the product over
/// the balls is |x|r_y + |y|r_x + r_x r_y + |z|r_w + |w|r_z + r_z r_w. Their
/// sum s of 9 non-negative terms, formed in round-to-nearest with at most
/// 5 roundings on any term's path, satisfies S ≤ s/(1 − u)⁵ (plus
/// 9·2⁻¹⁰⁷⁵ for products that underflow); the centre's error is at most
/// (1 + 2u) times its term; fl(s(1 + 16u)) ≥ s(1 + 16u)(1 − u) ≥
/// (1 + 2u)s/(1 − u)⁵ for u this small, and the final
/// `add_up(·, 8·2⁻¹⁰⁷⁴)` covers every underflow term. Infinite or NaN results give an
/// infinite radius.
#[inline]
#[allow(clippy::too_many_arguments)]
fn fused_mul_add(x: f64, rx: f64, y: f64, ry: f64, z: f64, rz: f64, w: f64, rw: f64) -> B64 {
    let (p, q) = (x * y, z * w);
    let m = p + q;
    if !m.is_finite() {
        return B64::new(m, f64::INFINITY);
    }
    let half_u = f64::EPSILON / 2.0;
    let spread = (x.abs() * ry + y.abs() * rx + rx * ry) + (z.abs() * rw + w.abs() * rz + rz * rw);
    let round = (p.abs() + q.abs() + m.abs()) * half_u;
    B64::new(m, add_up((spread + round) * FUSED_INFLATION, 8.0 * TINY))
}

/// A first-order dual number over `f64` balls: a value and its gradient
/// with respect to the six initial values (c₁, c₃), for the variational
/// equation by forward differentiation.
#[derive(Clone, Debug)]
pub struct Dual {
    /// Value.
    pub v: B64,
    /// ∂ value / ∂ seedᵢ.
    pub g: [B64; 6],
}

impl Dual {
    /// A constant.
    pub fn constant(v: B64) -> Self {
        Dual { v, g: std::array::from_fn(|_| B64::exact(0.0, 53)) }
    }
    /// Sum.
    pub fn add(&self, o: &Self) -> Self {
        Dual { v: self.v.add(&o.v), g: std::array::from_fn(|i| self.g[i].add(&o.g[i])) }
    }
    /// Difference.
    pub fn sub(&self, o: &Self) -> Self {
        Dual { v: self.v.sub(&o.v), g: std::array::from_fn(|i| self.g[i].sub(&o.g[i])) }
    }
    /// Product: each gradient entry a.gᵢ·b.v + a.v·b.gᵢ as one fused ball
    /// (`fused_mul_add`: one radius bound instead of three).
    pub fn mul(&self, o: &Self) -> Self {
        let (a, b) = (&self.v, &o.v);
        Dual { v: a.mul(b), g: std::array::from_fn(|i| fused_mul_add(self.g[i].m, self.g[i].r, b.m, b.r, a.m, a.r, o.g[i].m, o.g[i].r)) }
    }
    /// Quotient.
    pub fn div(&self, o: &Self) -> Self {
        let q = self.v.div(&o.v);
        Dual { g: std::array::from_fn(|i| self.g[i].sub(&q.mul(&o.g[i])).div(&o.v)), v: q }
    }
    /// Product with a ball constant.
    pub fn scale(&self, c: &B64) -> Self {
        Dual { v: self.v.mul(c), g: std::array::from_fn(|i| self.g[i].mul(c)) }
    }
}

arith_by_methods!(impl for Dual, |_s, x| Dual::constant(B64::exact(x, 53)));

#[cfg(test)]
mod tests {
    use super::*;
    use rug::Float;

    /// Doubles of every size, signs and a few exact zeros.
    fn arb_double() -> impl proptest::strategy::Strategy<Value = f64> {
        use proptest::prelude::*;
        prop_oneof![
            Just(0.0),
            (-1.0f64..1.0, -300i32..300).prop_map(|(m, e)| m * 2f64.powi(e)),
            (-1.0f64..1.0, -1070i32..-1000).prop_map(|(m, e)| m * 2f64.powi(e)),
        ]
    }

    proptest::proptest! {
        /// x·y + z·w at every corner of the four balls lies in the fused ball
        /// (exact MPFR arithmetic on the corners).
        #[test]
        fn fused_product_holds_every_corner(
            x in arb_double(), y in arb_double(), z in arb_double(), w in arb_double(),
            f in proptest::array::uniform4(0.0f64..1e-3), tiny in proptest::bool::ANY,
        ) {
            let m = [x, y, z, w];
            let r: [f64; 4] = if tiny { [5e-324, 0.0, 5e-324, 0.0] } else { std::array::from_fn(|i| f[i] * m[i].abs()) };
            let b = fused_mul_add(x, r[0], y, r[1], z, r[2], w, r[3]);
            if b.r.is_finite() {
                let prec = 4600;
                let lo = Float::with_val(prec, b.m) - Float::with_val(prec, b.r);
                let hi = Float::with_val(prec, b.m) + Float::with_val(prec, b.r);
                for corner in 0..16u32 {
                    let c: [Float; 4] = std::array::from_fn(|i| {
                        let s = if corner >> i & 1 == 1 { 1.0 } else { -1.0 };
                        Float::with_val(prec, m[i]) + Float::with_val(prec, s * r[i])
                    });
                    let exact = Float::with_val(prec, &c[0] * &c[1]) + Float::with_val(prec, &c[2] * &c[3]);
                    proptest::prop_assert!(lo <= exact && exact <= hi, "{m:?} {r:?}: {b:?}");
                }
            }
        }
    }

    /// The fused product is no wider than the three ball operations it
    /// replaces, to a few ulps.
    #[test]
    fn fused_product_is_as_narrow_as_the_ball_operations() {
        let (a, b) = (B64::new(0.3, 1e-12), B64::new(-1.7, 3e-13));
        let (ga, gb) = (B64::new(2.5, 1e-11), B64::new(0.125, 0.0));
        let f = fused_mul_add(ga.m, ga.r, b.m, b.r, a.m, a.r, gb.m, gb.r);
        let three = ga.mul(&b).add(&a.mul(&gb));
        assert!(f.r <= three.r * (1.0 + 1e-12), "{f:?} against {three:?}");
        assert!((f.m - three.m).abs() <= 4.0 * f64::EPSILON * three.m.abs());
    }
}
