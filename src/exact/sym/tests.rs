//! Unit tests of the exact rational functions.

use super::*;
use crate::real::Real;

fn v(x: Var) -> Sym {
    Sym::var(x)
}

#[test]
fn fractions_cancel_and_combine() {
    reset();
    let x = v(Var::X);
    let y = v(Var::Y);
    // 1/x + 1/y − (x + y)/(xy) = 0
    let e = Sym::int(1) / &x + &(Sym::int(1) / &y) - &((x.clone() + &y) / &(x.clone() * &y));
    assert!(e.is_zero(), "{e}");
    // 1/(1+x²) − 1/(1+x²) with the factor built twice
    let f = Sym::int(1) / &(Sym::int(1) + &(x.clone() * &x));
    let twice = Sym::int(2) + &(x.clone() * &x * &Sym::int(2));
    assert!((f.clone() - &(Sym::int(2) / &twice)).is_zero());
    assert!(!(f + &Sym::int(1)).is_zero());
}

#[test]
fn relations_reduce() {
    reset();
    let c = v(Var::C_PHI);
    let s = v(Var::S_PHI);
    assert!((c.clone() * &c + &(s.clone() * &s) - &Sym::int(1)).is_zero());
    let vs = v(Var::VARSIGMA);
    assert!((vs.clone() * &vs - &Sym::int(1)).is_zero());
    // cos 2φ = 2c² − 1, sin 3φ = 3s − 4s³
    let phi = v(Var::PHI);
    let two = Sym::int(2) * &phi;
    assert!((two.cos() - &(Sym::int(2) * &c * &c - &Sym::int(1))).is_zero());
    let s3 = (Sym::int(3) * &phi).sin();
    assert!((s3 - &(Sym::int(3) * &s - &(Sym::int(4) * &s * &s * &s))).is_zero());
    // sin of a non-angle is poisoned, not a guess
    assert!((phi.clone() + &Sym::int(1)).sin().poison().is_some());
}

#[test]
fn averages_and_derivatives() {
    reset();
    let c = v(Var::C_PHI);
    let s = v(Var::S_PHI);
    let avg = |e: &Sym| e.average(Var::C_PHI, Var::S_PHI).unwrap();
    assert_eq!(avg(&(c.clone() * &c)), Sym::frac(1, 2));
    assert_eq!(avg(&(c.clone() * &s)), Sym::int(0));
    assert_eq!(avg(&c.pow(4)), Sym::frac(3, 8));
    assert_eq!(avg(&(s.clone() * &s * &c * &c)), Sym::frac(1, 8));
    let d = [(Var::C_PHI, -s.clone()), (Var::S_PHI, c.clone())];
    assert_eq!((s.clone() * &c).derive(&d), c.clone() * &c - &(s.clone() * &s));
    // quotient rule: d/dx (1/x) = −1/x²
    let x = v(Var::X);
    let q = (Sym::int(1) / &x).derive(&[(Var::X, Sym::int(1))]);
    assert_eq!(q, -(Sym::int(1) / &(x.clone() * &x)));
}

#[test]
fn square_roots_are_variables_with_their_relation() {
    reset();
    let x = v(Var::X);
    let r = (Sym::int(1) + &(x.clone() * &x)).sqrt();
    assert!((r.clone() * &r - &(Sym::int(1) + &(x.clone() * &x))).is_zero());
    let q = (Sym::int(1) / &(Sym::int(2) + &x)).sqrt();
    assert!((q.clone() * &q * &(Sym::int(2) + &x) - &Sym::int(1)).is_zero());
    assert_eq!(Sym::frac(9, 4).sqrt(), Sym::frac(3, 2));
    assert_eq!(roots().len(), 2);
}

#[test]
fn decimals_are_exact() {
    assert_eq!(parse_decimal_exact("0.1"), Some(Rational::from((1, 10))));
    assert_eq!(parse_decimal_exact("-1.25e2"), Some(Rational::from(-125)));
    assert_eq!(parse_decimal_exact("x"), None);
}

#[test]
fn registered_angles_combine_by_the_addition_theorems() {
    reset();
    // an angle ζ with cos ζ = 3/5, sin ζ = 4/5
    register_angle(Var::ZETA, Sym::frac(3, 5), Sym::frac(4, 5));
    let (phi, zeta) = (v(Var::PHI), v(Var::ZETA));
    let (c, s) = (v(Var::C_PHI), v(Var::S_PHI));
    // sin(φ − ζ) = sin φ cos ζ − cos φ sin ζ
    let lhs = (phi.clone() - &zeta).sin();
    assert_eq!(lhs, s.clone() * &Sym::frac(3, 5) - &(c.clone() * &Sym::frac(4, 5)));
    // cos 2ζ = cos²ζ − sin²ζ = −7/25
    assert_eq!((Sym::int(2) * &zeta).cos(), Sym::frac(-7, 25));
    // a non-integer multiple has no exact value
    assert!((Sym::frac(1, 2) * &zeta).sin().poison().is_some());
}

#[test]
fn a_small_phase_is_a_taylor_polynomial_to_the_stated_order() {
    reset();
    let (e, t) = (v(Var::EPS), v(Var::TAU1));
    let theta = v(Var::PHI) + &(e.clone() * &t);
    let (c, s) = theta.trig_series(Var::EPS, 3);
    let (cp, sp) = (v(Var::C_PHI), v(Var::S_PHI));
    // cos(φ + δ) = cos φ (1 − δ²/2) − sin φ δ + O(ε³), δ = ετ
    let d = e.clone() * &t;
    let half = Sym::frac(1, 2);
    assert_eq!(c, cp.clone() * &(Sym::int(1) - &(d.clone() * &d * &half)) - &(sp.clone() * &d));
    assert_eq!(s, sp * &(Sym::int(1) - &(d.clone() * &d * &half)) + &(cp * &d));
}

#[test]
fn roots_have_derivatives_and_no_coefficients_in_their_radicand_variables() {
    reset();
    let x = v(Var::X);
    let r = (Sym::int(1) + &(x.clone() * &x)).sqrt();
    // d/dx √(1 + x²) = x/√(1 + x²)
    let dr = r.derive(&[(Var::X, Sym::int(1))]);
    assert_eq!(dr, x.clone() / &r);
    assert!(r.coeff(Var::X, 0).is_none());
    assert!(r.truncate(Var::X, 1).poison().is_some());
    // a variable the radicand does not contain is fine
    assert!(r.coeff(Var::Y, 0).is_some());
}

#[test]
#[should_panic(expected = "comparison of symbols without an order")]
fn ordering_symbols_is_refused() {
    reset();
    let _ = v(Var::X) < v(Var::Y);
}

#[test]
fn constants_and_equal_symbols_compare() {
    reset();
    assert!(Sym::int(1) < Sym::int(2));
    assert_eq!(v(Var::X).try_cmp(&v(Var::Y)), None);
    assert_eq!(v(Var::X).partial_cmp(&v(Var::X)), Some(std::cmp::Ordering::Equal));
}
