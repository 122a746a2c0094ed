//! The swimming speed: the translation the paper leaves aside.
//!
//! With no external force and the magnetic torque m × B, the body's linear
//! velocity in body components is V = M₁₂ (m × B) (the upper-right block of
//! the symmetrised 6×6 mobility, m the unit moment, B = Q b the unit field in
//! body components). Its components along the magnetic frame (e₁, e₂ rotating
//! with the field, e₃ the field's axis) are g = Qᵀ V, and in the lab frame
//! v_lab(t) = R₃(at) g(t) (`dynamics::lab_frame`).
//!
//! * On a **relative equilibrium** Q is constant, so g is constant: the body
//!   advances along e₃ at g₃ and turns on a circle of radius |g⊥|/a about the
//!   field axis (no lab-frame drift across it).
//! * On a **periodic motion** of period T (in SO(3)), g is T-periodic and the
//!   mean axial speed is ⟨g₃⟩ = (1/T)∫g₃ dt, computed by the trapezoid rule on
//!   equally spaced samples of the dense output (spectrally accurate for a
//!   smooth periodic function). The mean transverse velocity in the frame
//!   rotating with the field, ⟨g⊥⟩, again makes a circle of radius |⟨g⊥⟩|/a in
//!   the lab; the lab-frame long-time transverse drift is zero unless aT/2π is
//!   an integer (a resonance the period finder does not resolve).
//!
//! The mean speed along e₃ against a at fixed ψ is the step-out curve that
//! experiments measure: on relative equilibria (small a, synchronous
//! rotation) it grows linearly with a; past the step-out it drops.

use crate::classify::{Behaviour, classify};
use crate::figures::{Figure, Panel, Series, Style};
use crate::dynamics::Model;
use crate::fixed_points::newton;
use crate::error::IntegrationError;
use crate::linalg::{Mat3, Vec3};
use crate::period::PeriodOptions;
use crate::sim::{Accuracy, Sim};
use crate::swimmer::Swimmer;

/// Problems computing a speed.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum SpeedError {
    /// Only M₂₂ is known.
    #[error("swimmer `{0}` gives only the rotational mobility M₂₂; the swimming speed needs the full 6×6 drag or mobility matrix (write one with `magswim swimmer new --helix …`)")]
    NoTranslation(String),
    /// Bad (a, ψ).
    #[error(transparent)]
    Param(#[from] crate::error::ParamError),
    /// The integration failed.
    #[error(transparent)]
    Integration(#[from] IntegrationError),
    /// Neither an equilibrium nor a periodic motion was found.
    #[error("the motion at a = {a}, ψ = {psi} is neither a relative equilibrium nor periodic within the time budget ({reason}); no mean speed is defined")]
    Unresolved {
        /// a.
        a: f64,
        /// ψ.
        psi: f64,
        /// From the classifier.
        reason: String,
    },
}

/// The mean velocity at one (a, ψ).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Speed {
    /// Mason number.
    pub a: f64,
    /// Cone angle.
    pub psi: f64,
    /// `equilibrium` or `periodic`.
    pub motion: &'static str,
    /// SO(3) period (periodic motions).
    pub period: Option<f64>,
    /// ⟨V·e₃⟩: mean speed along the field axis.
    pub axial: f64,
    /// ⟨(V·e₁, V·e₂)⟩: mean transverse velocity in the frame rotating with
    /// the field.
    pub transverse: [f64; 2],
    /// |⟨g⊥⟩|/a: radius of the circle the mean transverse velocity traces in
    /// the lab.
    pub circle_radius: f64,
    /// Largest |V·e₃| − smallest over the period (0 on an equilibrium): how
    /// much the axial speed oscillates.
    pub axial_range: f64,
    /// Samples averaged (1 on an equilibrium).
    pub samples: usize,
}

/// V = M₁₂ (m × B) in body components for the rotation Q (B = Q b).
pub fn body_velocity(m12: &Mat3<f64>, moment: &Vec3<f64>, model: &Model<f64>, q: &Mat3<f64>) -> Vec3<f64> {
    let b_body = q.mul_vec(&model.params.b());
    m12.mul_vec(&moment.cross(&b_body))
}

/// g = Qᵀ V: the velocity in the magnetic frame (e₁, e₂, e₃).
pub fn field_frame_velocity(m12: &Mat3<f64>, moment: &Vec3<f64>, model: &Model<f64>, q: &Mat3<f64>) -> Vec3<f64> {
    q.transpose().mul_vec(&body_velocity(m12, moment, model, q))
}

/// The upper-right block M₁₂ of the swimmer's symmetrised mobility.
pub fn m12(sw: &Swimmer) -> Result<Mat3<f64>, SpeedError> {
    let m = sw.d.mobility.as_ref().ok_or_else(|| SpeedError::NoTranslation(sw.name.clone()))?;
    let mut b = Mat3::<f64>::zeros(53);
    for i in 0..3 {
        for j in 0..3 {
            b.0[i][j] = *m.get(i, 3 + j);
        }
    }
    Ok(b)
}

/// Averages g over one period from `q0` (on the orbit) with `samples`
/// equally spaced points: (mean g, range of g₃).
pub fn average_over_period(
    sim: &Sim<f64>,
    model: &Model<f64>,
    m12: &Mat3<f64>,
    q0: &Mat3<f64>,
    period: f64,
    samples: usize,
) -> Result<(Vec3<f64>, f64), IntegrationError> {
    let times: Vec<f64> = (0..samples).map(|k| period * k as f64 / samples as f64).collect();
    let qs = sim.sample(model, q0, &0.0, &times)?;
    let mut mean = [0.0f64; 3];
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for q in &qs {
        let g = field_frame_velocity(m12, &sim.d.moment, model, q);
        for i in 0..3 {
            mean[i] += g.0[i] / samples as f64;
        }
        lo = lo.min(g.0[2]);
        hi = hi.max(g.0[2]);
    }
    Ok((Vec3(mean), hi - lo))
}

/// Samples per period of the trapezoid average.
pub const SAMPLES: usize = 256;

/// The mean velocity of `sw` at (a, ψ), from Q(0) = I after the relaxation
/// transient (DOP853 at 10⁻¹²).
pub fn speed(sw: &Swimmer, a: f64, psi: f64) -> Result<Speed, SpeedError> {
    let m12 = m12(sw)?;
    let sim = Sim::f64(sw, Accuracy::Dop853 { tol: 1e-12 });
    let model = sim.model(a, psi)?;
    let settle = crate::measure::transient::inner_layer(&sim.d, 53);
    let search = 200.0 * std::f64::consts::PI / a.min(1.0) + 1e4;
    let q0 = Mat3::identity(53);
    let transverse_of = |g: &Vec3<f64>| [g.0[0], g.0[1]];
    match classify(&sim, &model, &q0, settle, search)? {
        Behaviour::Equilibrium { q, .. } => {
            let q = Mat3(q);
            let q = newton(&model, &q, 50).map(|e| e.q).unwrap_or(q);
            let g = field_frame_velocity(&m12, &sim.d.moment, &model, &q);
            let t = transverse_of(&g);
            Ok(Speed { a, psi, motion: "equilibrium", period: None, axial: g.0[2], transverse: t, circle_radius: t[0].hypot(t[1]) / a, axial_range: 0.0, samples: 1 })
        }
        Behaviour::Periodic { .. } => {
            let r = sim.period(&model, &q0, &PeriodOptions { transient: settle, periods: 2, max_time: search })?;
            let (g, range) = average_over_period(&sim, &model, &m12, &r.q_at_closing, r.period, SAMPLES)?;
            let t = transverse_of(&g);
            Ok(Speed { a, psi, motion: "periodic", period: Some(r.period), axial: g.0[2], transverse: t, circle_radius: t[0].hypot(t[1]) / a, axial_range: range, samples: SAMPLES })
        }
        Behaviour::Unresolved { reason } => Err(SpeedError::Unresolved { a, psi, reason }),
    }
}

/// The step-out curves: mean axial speed on a grid of a for each ψ, as a
/// [`Figure`] (one panel; per ψ a solid line through every resolved point and
/// markers on the relative equilibria), with the computed speeds. Points
/// whose motion is unresolved are left out of the figure.
pub fn step_out_figure(sw: &Swimmer, a_values: &[f64], psis: &[f64]) -> (Figure, Vec<Vec<Result<Speed, SpeedError>>>) {
    use rayon::prelude::*;
    let curves: Vec<Vec<Result<Speed, SpeedError>>> =
        psis.iter().map(|&psi| a_values.par_iter().map(|&a| speed(sw, a, psi)).collect()).collect();
    let mut panel = Panel {
        title: format!("{}: mean speed along the field axis (dots: relative equilibria)", sw.name),
        x_label: "log₁₀ a (Mason number)".into(),
        y_label: "mean V·e₃".into(),
        series: vec![],
        markers: vec![],
        shading: None,
        equal_aspect: false,
        min_y_span: 0.0,
    };
    for (k, (psi, curve)) in psis.iter().zip(&curves).enumerate() {
        let all: Vec<(f64, f64)> = curve.iter().flatten().map(|s| (s.a.log10(), s.axial)).collect();
        let eq: Vec<(f64, f64)> = curve.iter().flatten().filter(|s| s.motion == "equilibrium").map(|s| (s.a.log10(), s.axial)).collect();
        panel.series.push(Series { name: format!("ψ = {psi:.4}"), points: all, style: Style::Solid, color: k });
        if !eq.is_empty() {
            panel.series.push(Series { name: format!("ψ = {psi:.4}, relative equilibria"), points: eq, style: Style::Points, color: k });
        }
    }
    let fig = Figure { name: "speed".into(), title: "Step-out curves: mean swimming speed along e₃ against a".into(), panels: vec![panel], columns: 1 };
    (fig, curves)
}
