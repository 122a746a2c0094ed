//! The formulas the proofs evaluate: the functions of [`crate::paper`] that
//! the claims' measurements compare with, instantiated on [`Sym`].
//!
//! A step receives a [`Formulas`] and evaluates only what it holds, so the
//! proof of a claim is a proof about the very function its measurement
//! uses: [`Formulas::paper`] holds the `paper::` functions themselves, and a
//! change to one of them changes every step that uses it. The tests run the
//! steps on copies with one function wrapped by a planted error (a factor
//! 1 + 10⁻³ on one term, one sign flipped) and check that each step is then
//! refuted.

use crate::dynamics::Params;
use crate::exact::Sym;
use crate::linalg::{Mat3, Vec3};
use crate::paper::small_psi::{FirstOrder, SecondOrder, V2};
use crate::paper::so3::Variant;
use crate::paper::{high_a, low_a, model, small_psi, so3};
use crate::swimmer::Derived;

type S = Sym;
type D = Derived<Sym>;
type P = Params<Sym>;
type F3 = [Vec3<Sym>; 3];

/// A boxed formula (shared by the parallel steps).
pub type Fx<T> = Box<T>;

/// The formulas of the claims with proof steps. The fields are named after
/// the `paper::` functions they hold in [`Formulas::paper`].
#[allow(clippy::type_complexity)]
pub struct Formulas {
    /// `paper::model::iota_zeta_components` (swimmer/iota-zeta).
    pub iota_zeta_components: Fx<dyn Fn(&D) -> [S; 3] + Send + Sync>,
    /// `paper::low_a::pb1_formula` (low-a/pb1, low-a/lambda-ode).
    pub pb1_formula: Fx<dyn Fn(&D, &P, &S) -> Vec3<S> + Send + Sync>,
    /// `paper::low_a::c_k`: the rate dλ/dT = c − k sin(λ − ζ) (low-a/lambda-ode).
    pub c_k: Fx<dyn Fn(&D, &P) -> (S, S) + Send + Sync>,
    /// `paper::low_a::lambda_rate`: c − k sin(λ − ζ), which `lambda_solution` integrates.
    pub lambda_rate: Fx<dyn Fn(&S, &S, &S, &S) -> S + Send + Sync>,
    /// `paper::low_a::equilibrium_lambdas` (low-a/equilibrium).
    pub equilibrium_lambdas: Fx<dyn Fn(&D, &P) -> (S, S) + Send + Sync>,
    /// `paper::low_a::period_formula` (low-a/period).
    pub period_formula: Fx<dyn Fn(&D, &P) -> S + Send + Sync>,
    /// `paper::high_a::b_star`.
    pub b_star: Fx<dyn Fn(&P, &F3, &S) -> Vec3<S> + Send + Sync>,
    /// `paper::high_a::g1_printed`.
    pub g1_printed: Fx<dyn Fn(&Mat3<S>, &P, &F3) -> Vec3<S> + Send + Sync>,
    /// `paper::high_a::u1_printed`.
    pub u1_printed: Fx<dyn Fn(&Mat3<S>, &P, &F3, &S) -> Vec3<S> + Send + Sync>,
    /// `paper::high_a::g2_printed`.
    pub g2_printed: Fx<dyn Fn(&Mat3<S>, &P, &F3) -> Vec3<S> + Send + Sync>,
    /// `paper::high_a::g2_fasbetas_printed`.
    pub g2_fasbetas_printed: Fx<dyn Fn(&D, &P) -> Vec3<S> + Send + Sync>,
    /// `paper::high_a::x_printed`.
    pub x_printed: Fx<dyn Fn(&D, &P, &F3, &Vec3<S>) -> Vec3<S> + Send + Sync>,
    /// `paper::high_a::x_components_printed`.
    pub x_components_printed: Fx<dyn Fn(&D, &P, &F3, &Vec3<S>) -> [S; 2] + Send + Sync>,
    /// `paper::high_a::tau1_printed`.
    pub tau1_printed: Fx<dyn Fn(&D, &P) -> S + Send + Sync>,
    /// `paper::small_psi::rhs_expansion`.
    pub rhs_expansion: Fx<dyn Fn(&Mat3<S>, &F3, &S, &S, &S, &S, bool) -> F3 + Send + Sync>,
    /// `paper::small_psi::zeroth_sol`.
    pub zeroth_sol: Fx<dyn Fn(&D, &S, &S, &S, &S, bool) -> [Vec3<S>; 2] + Send + Sync>,
    /// `paper::small_psi::first_order_rhs`.
    pub first_order_rhs: Fx<dyn Fn(&D, &Vec3<S>, &S, &S, &S, bool) -> Vec3<S> + Send + Sync>,
    /// `paper::small_psi::FirstOrder::new` (u⁽¹⁾ of smallpsi-u1).
    pub first_order: Fx<dyn Fn(&D, &S, &S) -> Option<FirstOrder<S>> + Send + Sync>,
    /// `paper::small_psi::tau_tilde`.
    pub tau_tilde: Fx<dyn Fn(&D, &FirstOrder<S>, bool) -> (S, S) + Send + Sync>,
    /// `paper::small_psi::SecondOrder::new` (u⁽²⁾, τ⁽²⁾ and the drift d₂).
    pub second_order: Fx<dyn Fn(&D, &S, &S) -> Option<SecondOrder<S>> + Send + Sync>,
    /// `paper::small_psi::second_order_rhs_corrected`.
    pub second_order_rhs_corrected: Fx<dyn Fn(&D, &Vec3<S>, &S, &S, &S, &S) -> Vec3<S> + Send + Sync>,
    /// `paper::small_psi::second_order_predicted_printed`.
    pub second_order_predicted_printed: Fx<dyn Fn(&D, &Vec3<S>, &Vec3<S>, &S, &S, &S, &S, &S) -> Vec3<S> + Send + Sync>,
    /// `paper::small_psi::second_order_angular_velocity`.
    pub second_order_angular_velocity: Fx<dyn Fn(&Vec3<S>, &Vec3<S>, &Vec3<S>, &Vec3<S>, &S, &S, &S) -> Vec3<S> + Send + Sync>,
    /// `paper::small_psi::det_identity_sides`.
    pub det_identity_sides: Fx<dyn Fn(&D, &S) -> (S, S) + Send + Sync>,
    /// `paper::small_psi::m_inner`.
    pub m_inner: Fx<dyn Fn(&V2<S>, Option<&V2<S>>, &S, &S) -> Vec3<S> + Send + Sync>,
    /// `paper::small_psi::m_phase`.
    pub m_phase: Fx<dyn Fn(&S, &S, Option<&S>) -> S + Send + Sync>,
    /// `paper::small_psi::m_first`.
    pub m_first: Fx<dyn Fn(&FirstOrder<S>, &S, &S) -> Vec3<S> + Send + Sync>,
    /// `paper::small_psi::centre`.
    pub centre: Fx<dyn Fn(&D, &S, &S, bool) -> V2<S> + Send + Sync>,
    /// `paper::small_psi::radius`.
    pub radius: Fx<dyn Fn(&D, &S, &S, &S, bool) -> S + Send + Sync>,
    /// `paper::small_psi::field_in_magnetic_frame`.
    pub field_in_magnetic_frame: Fx<dyn Fn(&S, &S, bool) -> [S; 3] + Send + Sync>,
    /// `paper::so3::expansion`.
    pub so3_expansion: Fx<dyn Fn(Variant, &Mat3<S>, &Vec3<S>, &Vec3<S>, &S) -> Mat3<S> + Send + Sync>,
}

impl Formulas {
    /// The `paper::` functions themselves: what the claims measure against.
    pub fn paper() -> Formulas {
        Formulas {
            iota_zeta_components: Box::new(model::iota_zeta_components::<S>),
            pb1_formula: Box::new(low_a::pb1_formula::<S>),
            c_k: Box::new(low_a::c_k::<S>),
            lambda_rate: Box::new(low_a::lambda_rate::<S>),
            equilibrium_lambdas: Box::new(low_a::equilibrium_lambdas::<S>),
            period_formula: Box::new(low_a::period_formula::<S>),
            b_star: Box::new(high_a::b_star::<S>),
            g1_printed: Box::new(high_a::g1_printed::<S>),
            u1_printed: Box::new(high_a::u1_printed::<S>),
            g2_printed: Box::new(high_a::g2_printed::<S>),
            g2_fasbetas_printed: Box::new(high_a::g2_fasbetas_printed::<S>),
            x_printed: Box::new(high_a::x_printed::<S>),
            x_components_printed: Box::new(high_a::x_components_printed::<S>),
            tau1_printed: Box::new(high_a::tau1_printed::<S>),
            rhs_expansion: Box::new(small_psi::rhs_expansion::<S>),
            zeroth_sol: Box::new(small_psi::zeroth_sol::<S>),
            first_order_rhs: Box::new(small_psi::first_order_rhs::<S>),
            first_order: Box::new(FirstOrder::<S>::new),
            tau_tilde: Box::new(small_psi::tau_tilde::<S>),
            second_order: Box::new(SecondOrder::<S>::new),
            second_order_rhs_corrected: Box::new(small_psi::second_order_rhs_corrected::<S>),
            second_order_predicted_printed: Box::new(small_psi::second_order_predicted_printed::<S>),
            second_order_angular_velocity: Box::new(small_psi::second_order_angular_velocity::<S>),
            det_identity_sides: Box::new(small_psi::det_identity_sides::<S>),
            m_inner: Box::new(small_psi::m_inner::<S>),
            m_phase: Box::new(small_psi::m_phase::<S>),
            m_first: Box::new(small_psi::m_first::<S>),
            centre: Box::new(small_psi::centre::<S>),
            radius: Box::new(small_psi::radius::<S>),
            field_in_magnetic_frame: Box::new(small_psi::field_in_magnetic_frame::<S>),
            so3_expansion: Box::new(so3::expansion::<S>),
        }
    }
}

/// The `paper::` path of a field of [`Formulas`] (for the reports).
pub fn path_of(field: &str) -> &'static str {
    match field {
        "iota_zeta_components" => "model::iota_zeta_components",
        "pb1_formula" => "low_a::pb1_formula",
        "c_k" => "low_a::c_k",
        "lambda_rate" => "low_a::lambda_rate",
        "equilibrium_lambdas" => "low_a::equilibrium_lambdas",
        "period_formula" => "low_a::period_formula",
        "b_star" => "high_a::b_star",
        "g1_printed" => "high_a::g1_printed",
        "u1_printed" => "high_a::u1_printed",
        "g2_printed" => "high_a::g2_printed",
        "g2_fasbetas_printed" => "high_a::g2_fasbetas_printed",
        "x_printed" => "high_a::x_printed",
        "x_components_printed" => "high_a::x_components_printed",
        "tau1_printed" => "high_a::tau1_printed",
        "rhs_expansion" => "small_psi::rhs_expansion",
        "zeroth_sol" => "small_psi::zeroth_sol",
        "first_order_rhs" => "small_psi::first_order_rhs",
        "first_order" => "small_psi::FirstOrder::new",
        "tau_tilde" => "small_psi::tau_tilde",
        "second_order" => "small_psi::SecondOrder::new",
        "second_order_rhs_corrected" => "small_psi::second_order_rhs_corrected",
        "second_order_predicted_printed" => "small_psi::second_order_predicted_printed",
        "second_order_angular_velocity" => "small_psi::second_order_angular_velocity",
        "det_identity_sides" => "small_psi::det_identity_sides",
        "m_inner" => "small_psi::m_inner",
        "m_phase" => "small_psi::m_phase",
        "m_first" => "small_psi::m_first",
        "centre" => "small_psi::centre",
        "radius" => "small_psi::radius",
        "field_in_magnetic_frame" => "small_psi::field_in_magnetic_frame",
        "so3_expansion" => "so3::expansion",
        _ => "?",
    }
}
