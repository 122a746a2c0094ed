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
