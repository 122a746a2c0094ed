//! The paper's figures, drawn from magswim's own integrations and encoded
//! formulas (the paper's source has none of its figure files).
//!
//! A figure is data first ([`Figure`]: panels of named series and markers),
//! then drawing ([`render`](fn@render), SVG or PNG with plotters). Tests check the data
//! (non-empty, finite) and that the files are produced and well formed.
//!
//! | function | paper | content |
//! |---|---|---|
//! | [`small_a_comp`] | fig: small a comp | periods vs cos ψ at a = 10⁻³, 0.0159, 0.0208 on the two periodic ranges: measured (solid) vs (periodlowa) (dashed) |
//! | [`magnetic_frame`] with a = 2 | fig: a=2 | Qᵀm in the magnetic frame, projected ⊥ e₃, several ψ |
//! | [`magnetic_frame`] with ψ = π/4 | fig: psi=pi/4 | the same at ψ = π/4 for several a, e₃ and B marked |
//! | [`param_regimes`] | fig: param regimes | number of stable relative equilibria over (a, ψ) |
//! | [`convergence`] | (ours) | every convergence study of a verification report, log–log |

pub mod render;

pub use render::{Format, render};

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

use crate::claims::engine::ClaimResult;
use crate::measure::period::measured_period;
use crate::measure::transient::inner_layer as transient;
use crate::paper::low_a::period_formula;
use crate::dynamics::{Model, Params};
use crate::fixed_points::all_equilibria;
use crate::error::ClaimError;
use crate::linalg::Mat3;
use crate::period::PeriodOptions;
use crate::sim::{Accuracy, Sim};
use crate::swimmer::Swimmer;

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// Solid line (numerics).
    Solid,
    /// Dashed line (predictions).
    Dashed,
    /// Markers only.
    Points,
    /// Open circles at sparse points, drawn over the lines: a prediction
    /// that stays visible where it lies on the numerics.
    Open,
}

/// A named curve.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Legend text.
    pub name: String,
    /// (x, y) points.
    pub points: Vec<(f64, f64)>,
    /// Line style.
    pub style: Style,
    /// Colour index (palette in [`render`](mod@render)).
    pub color: usize,
}

/// A marked point (e₃, B, …).
#[derive(Clone, Debug, PartialEq)]
pub struct Marker {
    /// Legend text.
    pub name: String,
    /// Position.
    pub at: (f64, f64),
    /// `dot`, `star` or `cross`.
    pub shape: MarkerShape,
}

/// Marker shapes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MarkerShape {
    /// Filled circle (e₃ in the paper).
    Dot,
    /// Star (B in the paper), drawn as a triangle.
    Star,
    /// Cross (parameter points).
    Cross,
}

/// A shaded grid of cells: value → grey level.
#[derive(Clone, Debug, PartialEq)]
pub struct Shading {
    /// Cell edges in x.
    pub x_edges: Vec<f64>,
    /// Cell edges in y.
    pub y_edges: Vec<f64>,
    /// Values, `values[i][j]` for x-cell i, y-cell j.
    pub values: Vec<Vec<u8>>,
    /// Legend text per value.
    pub legend: Vec<(u8, String)>,
}

/// One panel.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    /// Title.
    pub title: String,
    /// x-axis label.
    pub x_label: String,
    /// y-axis label.
    pub y_label: String,
    /// Curves.
    pub series: Vec<Series>,
    /// Marked points.
    pub markers: Vec<Marker>,
    /// Background shading.
    pub shading: Option<Shading>,
    /// Force equal scales on both axes (trajectories).
    pub equal_aspect: bool,
    /// The y axis spans at least this much (0: the data's range), so that
    /// differences far below the scale of the data do not fill the panel.
    pub min_y_span: f64,
}

impl Panel {
    fn new(title: impl Into<String>, x: impl Into<String>, y: impl Into<String>) -> Self {
        Panel {
            title: title.into(),
            x_label: x.into(),
            y_label: y.into(),
            series: vec![],
            markers: vec![],
            shading: None,
            equal_aspect: false,
            min_y_span: 0.0,
        }
    }
    /// Every point of every series finite, and at least one non-empty series
    /// or shading.
    pub fn is_well_formed(&self) -> bool {
        let finite = self.series.iter().all(|s| s.points.iter().all(|(x, y)| x.is_finite() && y.is_finite()));
        let nonempty = self.series.iter().any(|s| !s.points.is_empty()) || self.shading.is_some();
        finite && nonempty
    }
}

/// A figure: a title, a file stem and panels laid out in `columns`.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// File stem (`small-a-comp`).
    pub name: String,
    /// Title.
    pub title: String,
    /// Panels.
    pub panels: Vec<Panel>,
    /// Panels per row.
    pub columns: usize,
}

/// About `n` points of `points`, evenly spaced along it (the first and the
/// last kept), for [`Style::Open`] markers.
pub fn sparse(points: &[(f64, f64)], n: usize) -> Vec<(f64, f64)> {
    if points.len() <= n.max(2) {
        return points.to_vec();
    }
    let step = (points.len() - 1) as f64 / (n.max(2) - 1) as f64;
    (0..n.max(2)).map(|k| points[((k as f64 * step).round() as usize).min(points.len() - 1)]).collect()
}

fn f64_sim(sw: &Swimmer) -> Result<Sim<f64>, ClaimError> {
    Ok(Sim::<f64>::new(sw, Accuracy::Dop853 { tol: 1e-11 })?)
}

/// Fig. "small a comp": periods vs cos ψ at a = 10⁻³, 0.0159, 0.0208, measured
/// in SO(3) (solid) against (periodlowa) (dashed), `n` values of ψ on each
/// periodic range, ψ ∈ [0.02, π/2 − ι − 0.02] and [π/2 + ι + 0.02, π − 0.02].
/// On the paper's helix these are cos ψ ∈ [0.91, 1] and [−1, −0.91]: one
/// panel per range (left and right) and per a (rows), each with its own axes,
/// so that the data fill them; between the ranges (the relative equilibria)
/// there is no period.
pub fn small_a_comp(sw: &Swimmer, n: usize) -> Result<Figure, ClaimError> {
    let sim = f64_sim(sw)?;
    let iota = sw.d.iota;
    let mut panels = Vec::new();
    for (k, a) in [1e-3, 0.0159, 0.0208].into_iter().enumerate() {
        for side in 0..2 {
            let range = if side == 0 { "ψ < π/2 − ι" } else { "ψ > π/2 + ι" };
            let mut p = Panel::new(format!("a = {a}, {range}"), "cos ψ", "period T");
            let (mut meas, mut pred) = (Vec::new(), Vec::new());
            for j in 0..n {
                let f = (j as f64 + 0.5) / n as f64;
                let psi = if side == 0 { 0.02 + (FRAC_PI_2 - iota - 0.04) * f } else { FRAC_PI_2 + iota + 0.02 + (PI - FRAC_PI_2 - iota - 0.04) * f };
                let model = sim.model(a, psi)?;
                if let Ok((t, _)) = measured_period(&sim, &model) {
                    meas.push((psi.cos(), t));
                }
                pred.push((psi.cos(), period_formula(&sim.d, &model.params)));
            }
            p.series.push(Series { name: "numerics: measured SO(3) period".into(), points: meas, style: Style::Solid, color: k });
            p.series.push(Series { name: "prediction: low-a period formula (periodlowa)".into(), points: pred, style: Style::Open, color: k });
            panels.push(p);
        }
    }
    Ok(Figure { name: "small-a-comp".into(), title: "Periods of the periodic solutions vs cos ψ (fig. small a comp)".into(), panels, columns: 2 })
}

/// The trajectory of Qᵀm in the magnetic frame projected ⊥ e₃, over one
/// period (or `window` time units when the motion is not periodic), after
/// the transient.
pub fn moment_curve(sim: &Sim<f64>, a: f64, psi: f64, samples: usize) -> Result<Vec<(f64, f64)>, ClaimError> {
    let model = sim.model(a, psi)?;
    let tr = transient(&sim.d, 53);
    let q0 = Mat3::identity(53);
    let span = match sim.period(&model, &q0, &PeriodOptions { transient: tr, periods: 2, max_time: 2e4 / a.min(1.0) }) {
        Ok(r) => r.period,
        Err(_) => 2.0 * PI / a,
    };
    let times: Vec<f64> = (0..=samples).map(|k| tr + span * k as f64 / samples as f64).collect();
    let qs = sim.sample(&model, &q0, &0.0, &times)?;
    Ok(qs.iter().map(|q| {
        let m = q.tr_mul_vec(&sim.d.moment);
        (m.0[0], m.0[1])
    }).collect())
}

/// Figs. "a=2" and "psi=pi/4": trajectories of the moment in the magnetic
/// frame (numerics only), one series per (a, ψ), e₃ at the origin and, when
/// ψ is fixed, B marked; a relative equilibrium (the moment at rest in the
/// magnetic frame) is a dot. An orbit smaller than [`SMALL_ORBIT`] of the
/// first panel's extent gets a panel of its own, magnified.
pub fn magnetic_frame(sw: &Swimmer, name: &str, title: &str, points: &[(f64, f64)], samples: usize) -> Result<Figure, ClaimError> {
    let sim = f64_sim(sw)?;
    let mut p = Panel::new("all orbits, one scale", "(Qᵀm)·ẽ₁", "(Qᵀm)·ẽ₂");
    p.equal_aspect = true;
    for (k, &(a, psi)) in points.iter().enumerate() {
        let c = moment_curve(&sim, a, psi, samples)?;
        let still = c.len() > 1 && c.iter().all(|q| (q.0 - c[0].0).abs() < 1e-9 && (q.1 - c[0].1).abs() < 1e-9);
        let (style, what) = if still { (Style::Points, ": relative equilibrium") } else { (Style::Solid, "") };
        p.series.push(Series { name: format!("a = {a}, ψ = {psi:.4}{what}"), points: c, style, color: k });
    }
    p.markers.push(Marker { name: "e₃".into(), at: (0.0, 0.0), shape: MarkerShape::Dot });
    let psis: Vec<f64> = points.iter().map(|p| p.1).collect();
    if psis.iter().all(|x| (x - psis[0]).abs() < 1e-12) {
        p.markers.push(Marker { name: "B".into(), at: (psis[0].sin(), 0.0), shape: MarkerShape::Star });
    }
    let mut panels = magnified(&p, false);
    panels.insert(0, p);
    let columns = panels.len().min(2);
    Ok(Figure { name: name.into(), title: title.into(), panels, columns })
}

/// An orbit of [`magnetic_frame`] or [`small_psi_comp`] below this fraction
/// of its panel's extent gets a magnified panel of its own.
pub const SMALL_ORBIT: f64 = 0.15;

/// The largest extent (width or height) of a set of points.
fn extent(pts: &[(f64, f64)]) -> f64 {
    let (x0, x1, y0, y1) = pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY), |b, q| {
        (b.0.min(q.0), b.1.max(q.0), b.2.min(q.1), b.3.max(q.1))
    });
    (x1 - x0).max(y1 - y0)
}

/// One magnified panel for each orbit of `p` (its solid series with the
/// other series of the same colour: its prediction) smaller than
/// [`SMALL_ORBIT`] of the panel's extent, in equal scales, titled with the
/// orbit's name (after the panel's title `with_title`) and the magnification.
fn magnified(p: &Panel, with_title: bool) -> Vec<Panel> {
    let mut all: Vec<(f64, f64)> = p.series.iter().flat_map(|s| s.points.iter().copied()).collect();
    all.extend(p.markers.iter().map(|m| m.at));
    let whole = extent(&all);
    let mut out = Vec::new();
    for s in p.series.iter().filter(|s| s.style == Style::Solid) {
        let e = extent(&s.points);
        if e > 0.0 && e < SMALL_ORBIT * whole {
            let prefix = if with_title { format!("{}: ", p.title) } else { String::new() };
            let label = s.name.split(", numerics").next().unwrap_or(&s.name);
            let mut z = Panel::new(format!("{prefix}{label}, magnified ×{:.0}", (0.8 * whole / e).floor().max(2.0)), p.x_label.clone(), p.y_label.clone());
            z.equal_aspect = true;
            for t in p.series.iter().filter(|t| t.color == s.color) {
                z.series.push(Series { name: String::new(), ..t.clone() });
            }
            out.push(z);
        }
    }
    out
}

/// The (a, ψ) points of fig. "a=2".
pub fn a2_points() -> Vec<(f64, f64)> {
    [0.1, 0.3, 0.6, 0.9, 1.2].iter().map(|&psi| (2.0, psi)).collect()
}

/// The (a, ψ) points of fig. "psi=pi/4".
pub fn psi_pi4_points() -> Vec<(f64, f64)> {
    [0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 3.0].iter().map(|&a| (a, FRAC_PI_4)).collect()
}

/// Fig. "param regimes": the number of stable relative equilibria over a
/// grid of (log₁₀ a, ψ), from [`all_equilibria`], with `marks` (the
/// parameters of the other figures) as crosses and `periodic` (where the
/// long-time campaign found stable periodic orbits) as dots.
pub fn param_regimes(sw: &Swimmer, na: usize, npsi: usize, marks: &[(f64, f64)], periodic: &[(f64, f64)]) -> Result<Figure, ClaimError> {
    let (la0, la1) = (-3.0f64, 1.0f64);
    let x_edges: Vec<f64> = (0..=na).map(|i| la0 + (la1 - la0) * i as f64 / na as f64).collect();
    let y_edges: Vec<f64> = (0..=npsi).map(|j| PI * j as f64 / npsi as f64).collect();
    use rayon::prelude::*;
    let values: Vec<Vec<u8>> = (0..na)
        .into_par_iter()
        .map(|i| {
            let a = 10f64.powf(0.5 * (x_edges[i] + x_edges[i + 1]));
            (0..npsi)
                .map(|j| {
                    let psi = 0.5 * (y_edges[j] + y_edges[j + 1]);
                    match Params::new(a, psi) {
                        Ok(pr) => all_equilibria(&Model::new(sw.d.p.clone(), pr), &sw.d).iter().filter(|e| e.stable).count().min(3) as u8,
                        Err(_) => 0,
                    }
                })
                .collect()
        })
        .collect();
    let mut p = Panel::new("stable relative equilibria", "log₁₀ a", "ψ");
    p.shading = Some(Shading {
        x_edges,
        y_edges,
        values,
        legend: vec![(0, "none".into()), (1, "one".into()), (2, "two".into()), (3, "three or more".into())],
    });
    p.series.push(Series {
        name: "ψ = π/2 ± ι".into(),
        points: vec![(la0, FRAC_PI_2 - sw.d.iota), (la1, FRAC_PI_2 - sw.d.iota)],
        style: Style::Dashed,
        color: 0,
    });
    p.series.push(Series { name: String::new(), points: vec![(la0, FRAC_PI_2 + sw.d.iota), (la1, FRAC_PI_2 + sw.d.iota)], style: Style::Dashed, color: 0 });
    for &(a, psi) in marks {
        p.markers.push(Marker { name: "figure points".into(), at: (a.log10(), psi), shape: MarkerShape::Cross });
    }
    if !periodic.is_empty() {
        p.series.push(Series {
            name: "stable periodic orbit found".into(),
            points: periodic.iter().map(|&(a, psi)| (a.log10(), psi)).collect(),
            style: Style::Points,
            color: 2,
        });
    }
    Ok(Figure { name: "param-regimes".into(), title: format!("The parameter plane of `{}` (fig. param regimes)", sw.name), panels: vec![p], columns: 1 })
}

/// Our fig. 7: every convergence study (asymptotic and exponent claims) of a
/// verification report, log₁₀ error (or measured quantity) vs log₁₀ of the
/// claim's asymptotic parameter (a, 1/a, sin ψ, ε or δψ, named on the axis),
/// with the fitted line and the claimed slope through the last point: one
/// figure per family of claims (`convergence-low-a`, …, the family being the
/// id up to its first `/`), in the report's order. The y axis of a panel
/// spans at least one decade.
pub fn convergence(results: &[ClaimResult]) -> Vec<Figure> {
    let mut figures: Vec<Figure> = Vec::new();
    for r in results {
        let (Some(claimed), Some(fit)) = (r.claimed_order, r.fit) else { continue };
        let (exponent_kind, param) = match r.kind {
            crate::claims::ClaimKind::Exponent { param, .. } => (true, param),
            crate::claims::ClaimKind::Asymptotic { param, .. } => (false, param),
            _ => continue,
        };
        let pts: Vec<(f64, f64)> = r
            .points
            .iter()
            .filter(|p| p.resolved && p.param > 0.0)
            .filter_map(|p| {
                let y = if exponent_kind { p.measured.iter().map(|x| x * x).sum::<f64>().sqrt() } else if r.max_error_kind == "rel" { p.rel_error } else { p.abs_error };
                (y > 0.0 && y.is_finite()).then(|| (p.param.log10(), y.log10()))
            })
            .collect();
        if pts.len() < 2 {
            continue;
        }
        let what = if exponent_kind { "log₁₀ measured quantity" } else if r.max_error_kind == "rel" { "log₁₀ relative error" } else { "log₁₀ error" };
        let mut p = Panel::new(format!("{} [{}]", r.claim, r.verdict.name()), format!("log₁₀ {}", param.name()), what);
        p.min_y_span = 1.0;
        let (x0, x1) = pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), q| (a.min(q.0), b.max(q.0)));
        let lc = fit.constant.log10();
        p.series.push(Series { name: "measured".into(), points: pts.clone(), style: Style::Points, color: 0 });
        p.series.push(Series {
            name: format!("least-squares fit over the study, slope {:.2}", fit.order),
            points: vec![(x0, lc + fit.order * x0), (x1, lc + fit.order * x1)],
            style: Style::Solid,
            color: 1,
        });
        let (xa, ya) = pts[pts.len() - 1];
        p.series.push(Series {
            name: format!("claimed slope {claimed}, through the last point"),
            points: vec![(x0, ya + claimed * (x0 - xa)), (x1, ya + claimed * (x1 - xa))],
            style: Style::Dashed,
            color: 2,
        });
        let family = r.claim.split('/').next().unwrap_or("other").to_string();
        let name = format!("convergence-{family}");
        match figures.iter_mut().find(|f| f.name == name) {
            Some(f) => f.panels.push(p),
            None => figures.push(Figure { name, title: format!("Convergence studies of the {family} claims"), panels: vec![p], columns: 3 }),
        }
    }
    figures
}

/// The first-order large-a prediction of Qᵀm over one field turn (section
/// 4): with the frame f of (fasbetas) (τ = 0; the curve as a set does not
/// depend on τ), g⁽²⁾ and x as printed, u⁽¹⁾(T) as printed,
/// eᵢ = fᵢ + (x + u⁽¹⁾(T)) × fᵢ / a and Qᵀm = R₃ᵀ(T)(eᵢ·m)ᵢ, projected ⊥ e₃.
pub fn large_a_prediction(sw: &Swimmer, a: f64, psi: f64, samples: usize) -> Result<Vec<(f64, f64)>, ClaimError> {
    use crate::paper::high_a::{f_frame, g2_fasbetas_printed, u1_printed, x_printed};
    let d = &sw.d;
    let p = Params::new(a, psi)?;
    let f = f_frame(d, &0.0, &p.varsigma());
    let g2 = g2_fasbetas_printed(d, &p);
    let x = x_printed(d, &p, &f, &g2);
    Ok((0..=samples)
        .map(|k| {
            let t = 2.0 * PI * k as f64 / samples as f64;
            let w = x.add(&u1_printed(&d.p, &p, &f, &t)).scale(&(1.0 / a));
            let e: Vec<f64> = f.iter().map(|fi| fi.add(&w.cross(fi)).dot(&d.moment)).collect();
            // R₃ᵀ(T) (e₁·m, e₂·m)
            let (s, c) = t.sin_cos();
            (c * e[0] + s * e[1], -s * e[0] + c * e[1])
        })
        .collect())
}

/// Fig. "large a comp": Qᵀm in the magnetic frame at a = 100 for several ψ,
/// numerics (solid) against the first-order large-a prediction (dashed),
/// projected ⊥ e₃, e₃ marked.
pub fn large_a_comp(sw: &Swimmer, a: f64, psis: &[f64], samples: usize) -> Result<Figure, ClaimError> {
    let sim = f64_sim(sw)?;
    let mut p = Panel::new("projection on the plane ⊥ e₃ (circles: prediction)", "(Qᵀm)·ẽ₁", "(Qᵀm)·ẽ₂");
    p.equal_aspect = true;
    for (k, &psi) in psis.iter().enumerate() {
        p.series.push(Series { name: format!("ψ = {psi}, numerics"), points: moment_curve(&sim, a, psi, samples)?, style: Style::Solid, color: k });
        p.series.push(Series {
            name: format!("ψ = {psi}, prediction to first order in 1/a (section 4)"),
            points: sparse(&large_a_prediction(sw, a, psi, samples)?, 36),
            style: Style::Open,
            color: k,
        });
    }
    p.markers.push(Marker { name: "e₃".into(), at: (0.0, 0.0), shape: MarkerShape::Dot });
    Ok(Figure { name: "large-a-comp".into(), title: format!("Moment in the magnetic frame, a = {a} (fig. large a comp)"), panels: vec![p], columns: 1 })
}

/// The small-ψ predictions of Qᵀm over one turn φ ∈ [0, 2π): first order
/// (smallpsi-m mag) and second order with the corrections of
/// derivations/small-psi.md (u⁽²⁾ derived there, full phase τ⁽⁰⁾ + ετ⁽¹⁾).
pub fn small_psi_prediction(sw: &Swimmer, a: f64, psi: f64, second: bool, samples: usize) -> Option<Vec<(f64, f64)>> {
    use crate::paper::small_psi::{FirstOrder, SecondOrder, m_first, m_second};
    let d = &sw.d;
    let vs = psi.cos().signum();
    let eps = psi.sin();
    let fo = FirstOrder::new(d, &a, &vs)?;
    let so = if second { Some(SecondOrder::new(d, &a, &vs)?) } else { None };
    Some(
        (0..=samples)
            .map(|k| {
                let phi = 2.0 * PI * k as f64 / samples as f64;
                let m = match &so {
                    Some(s) => m_second(s, &phi, &eps, true),
                    None => m_first(&fo, &phi, &eps),
                };
                (m.0[0], m.0[1])
            })
            .collect(),
    )
}

/// Fig. "small psi comp": ψ = 0.1 and several a, numerics (solid) against
/// the first-order (left) and second-order (right) small-ψ predictions
/// (dashed); e₃ and B marked.
///
/// Over one SO(3) period (≈ 2π/a) the moment goes twice round its circle:
/// the first-order tilt u⁽¹⁾(φ) is a first harmonic of φ = a t + τ⁽⁰⁾, and
/// R₃ᵀ(φ) turns it into a constant (the centre) plus a second harmonic (the
/// circle), so the first-order curve is one circle run twice
/// ([`loop_split`] = 0). The second order adds odd harmonics, which move the
/// two passes apart: the two solid loops of each a, which the second-order
/// prediction (right) shows as well.
pub fn small_psi_comp(sw: &Swimmer, psi: f64, a_values: &[f64], samples: usize) -> Result<Figure, ClaimError> {
    let sim = f64_sim(sw)?;
    let mut panels = Vec::new();
    for (second, title, what) in [
        (false, "first order (smallpsi-m mag)", "prediction to first order in ε: one circle, run twice"),
        (true, "second order (derivations/small-psi.md)", "prediction to second order in ε: two loops"),
    ] {
        let mut p = Panel::new(title, "(Qᵀm)·ẽ₁", "(Qᵀm)·ẽ₂");
        p.equal_aspect = true;
        for (k, &a) in a_values.iter().enumerate() {
            p.series.push(Series {
                name: format!("a = {a}, numerics: one period, two loops"),
                points: moment_curve(&sim, a, psi, samples)?,
                style: Style::Solid,
                color: k,
            });
            if let Some(pred) = small_psi_prediction(sw, a, psi, second, samples) {
                p.series.push(Series { name: format!("a = {a}, {what}"), points: sparse(&pred, 40), style: Style::Open, color: k });
            }
        }
        p.markers.push(Marker { name: "e₃".into(), at: (0.0, 0.0), shape: MarkerShape::Dot });
        p.markers.push(Marker { name: "B".into(), at: (psi.sin(), 0.0), shape: MarkerShape::Star });
        panels.push(p);
    }
    // the small orbits magnified, below the two panels
    let zooms: Vec<Panel> = panels.iter().flat_map(|p| magnified(p, true)).collect();
    panels.extend(zooms);
    Ok(Figure { name: "small-psi-comp".into(), title: format!("Moment in the magnetic frame, ψ = {psi} (fig. small psi comp)"), panels, columns: 2 })
}

/// How far apart the two halves of a closed curve sampled at `2n + 1`
/// equispaced points (first = last) are: the largest distance between the
/// points k and k + n. 0 for a curve that runs twice round the same loop.
pub fn loop_split(curve: &[(f64, f64)]) -> f64 {
    let n = curve.len().saturating_sub(1) / 2;
    (0..n).map(|k| (curve[k].0 - curve[k + n].0).hypot(curve[k].1 - curve[k + n].1)).fold(0.0, f64::max)
}

/// The (a, ψ) points of fig. "small psi comp".
pub fn small_psi_points() -> Vec<(f64, f64)> {
    [0.01, 0.05, 0.2, 1.0].iter().map(|&a| (a, 0.1)).collect()
}
