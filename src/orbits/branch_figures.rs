//! Figures from continuation, as SVG files.
//!
//! * [`small_a_comp_right`]: the right panel of the paper's
//!   fig. "small a comp" — periods against cos ψ at a = 0.0159 and 0.0208,
//!   from continuation (solid) and from (periodlowa) (dashed).
//! * [`families`]: the two families of cycles across (ψ, a), related by
//!   Q(t) ↦ Q(−t) R₂(π), with their stability and special points.
//!
//! The lines, markers and frames are drawn with plotters' SVG backend;
//! every text (ticks, axis names, legends) is written as SVG `<text>`
//! directly, so no font file is read (plotters' text layout needs one).

use std::f64::consts::{FRAC_PI_2, PI};
use std::path::Path;

use plotters::prelude::*;

use super::branch::{BranchSpec, SpecialRow, StartFrom, SwimmerBranch, continue_swimmer};
use super::continuation::{SpecialKind, Termination};
use super::error::OrbitError;
use crate::paper::low_a::period_formula;
use crate::dynamics::Params;
use crate::swimmer::Swimmer;

// ------------------------------------------------------------ plumbing

/// A rectangular plot in pixel space with linear data ranges.
#[derive(Clone, Copy, Debug)]
struct Frame {
    x0: i32,
    y0: i32,
    w: i32,
    h: i32,
    xr: (f64, f64),
    yr: (f64, f64),
}

impl Frame {
    fn px(&self, x: f64, y: f64) -> (i32, i32) {
        let fx = (x - self.xr.0) / (self.xr.1 - self.xr.0);
        let fy = (self.yr.1 - y) / (self.yr.1 - self.yr.0);
        (self.x0 + (fx * f64::from(self.w)).round() as i32, self.y0 + (fy * f64::from(self.h)).round() as i32)
    }
}

/// SVG text elements added after plotters has drawn.
#[derive(Default)]
struct Texts(Vec<String>);

impl Texts {
    fn add(&mut self, (x, y): (i32, i32), s: &str, size: u32, anchor: &str) {
        let esc = s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;");
        self.0.push(format!(
            r#"<text x="{x}" y="{y}" font-family="sans-serif" font-size="{size}" text-anchor="{anchor}" fill="black">{esc}</text>"#
        ));
    }
    fn add_rotated(&mut self, (x, y): (i32, i32), s: &str, size: u32) {
        self.0.push(format!(
            r#"<text x="{x}" y="{y}" font-family="sans-serif" font-size="{size}" text-anchor="middle" fill="black" transform="rotate(-90 {x} {y})">{s}</text>"#
        ));
    }
    fn inject(self, svg: &str) -> String {
        match svg.rfind("</svg>") {
            Some(i) => format!("{}{}\n{}", &svg[..i], self.0.join("\n"), &svg[i..]),
            None => svg.to_string(),
        }
    }
}

fn fig_err(path: &Path, e: impl std::fmt::Display) -> OrbitError {
    OrbitError::Figure { path: path.display().to_string(), reason: e.to_string() }
}

fn write(path: &Path, svg: String) -> Result<(), OrbitError> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| fig_err(path, e))?;
    }
    std::fs::write(path, svg).map_err(|e| fig_err(path, e))
}

/// Frame, ticks and axis names of one panel.
#[allow(clippy::too_many_arguments)]
fn axes<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    f: &Frame,
    texts: &mut Texts,
    xticks: &[(f64, String)],
    yticks: &[(f64, String)],
    xname: &str,
    yname: &str,
    title: &str,
) -> Result<(), String> {
    let grey = RGBColor(200, 200, 200);
    let (x1, y1) = (f.x0 + f.w, f.y0 + f.h);
    for (x, _) in xticks {
        let (px, _) = f.px(*x, f.yr.0);
        area.draw(&PathElement::new(vec![(px, f.y0), (px, y1)], grey.stroke_width(1))).map_err(|e| e.to_string())?;
        area.draw(&PathElement::new(vec![(px, y1), (px, y1 + 5)], BLACK.stroke_width(1))).map_err(|e| e.to_string())?;
    }
    for (y, _) in yticks {
        let (_, py) = f.px(f.xr.0, *y);
        area.draw(&PathElement::new(vec![(f.x0, py), (x1, py)], grey.stroke_width(1))).map_err(|e| e.to_string())?;
        area.draw(&PathElement::new(vec![(f.x0 - 5, py), (f.x0, py)], BLACK.stroke_width(1))).map_err(|e| e.to_string())?;
    }
    area.draw(&Rectangle::new([(f.x0, f.y0), (x1, y1)], BLACK.stroke_width(1))).map_err(|e| e.to_string())?;
    for (x, s) in xticks {
        let (px, _) = f.px(*x, f.yr.0);
        texts.add((px, y1 + 18), s, 12, "middle");
    }
    for (y, s) in yticks {
        let (_, py) = f.px(f.xr.0, *y);
        texts.add((f.x0 - 8, py + 4), s, 12, "end");
    }
    texts.add((f.x0 + f.w / 2, y1 + 38), xname, 13, "middle");
    texts.add_rotated((f.x0 - 48, f.y0 + f.h / 2), yname, 13);
    texts.add((f.x0 + f.w / 2, f.y0 - 10), title, 14, "middle");
    Ok(())
}

fn polyline<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    f: &Frame,
    pts: &[(f64, f64)],
    style: ShapeStyle,
    dashed: bool,
) -> Result<(), String> {
    // split where the curve leaves the frame, so that nothing is drawn outside
    let inside = |p: &(f64, f64)| p.0 >= f.xr.0 && p.0 <= f.xr.1 && p.1 >= f.yr.0 && p.1 <= f.yr.1 && p.1.is_finite();
    let mut run: Vec<(i32, i32)> = Vec::new();
    let flush = |run: &mut Vec<(i32, i32)>| -> Result<(), String> {
        if run.len() >= 2 {
            if dashed {
                for d in dashes(run, 6.0, 4.0) {
                    area.draw(&PathElement::new(d, style)).map_err(|e| e.to_string())?;
                }
            } else {
                area.draw(&PathElement::new(run.clone(), style)).map_err(|e| e.to_string())?;
            }
        }
        run.clear();
        Ok(())
    };
    for p in pts {
        if inside(p) {
            run.push(f.px(p.0, p.1));
        } else {
            flush(&mut run)?;
        }
    }
    flush(&mut run)
}

/// Cuts a pixel polyline into dashes `on` long with gaps `off`.
fn dashes(run: &[(i32, i32)], on: f64, off: f64) -> Vec<Vec<(i32, i32)>> {
    let mut out = Vec::new();
    let mut cur: Vec<(i32, i32)> = vec![run[0]];
    let (mut drawing, mut left) = (true, on);
    for win in run.windows(2) {
        let (a, b) = ((f64::from(win[0].0), f64::from(win[0].1)), (f64::from(win[1].0), f64::from(win[1].1)));
        let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        let mut pos = 0.0;
        while len - pos > left {
            pos += left;
            let p = ((a.0 + (b.0 - a.0) * pos / len).round() as i32, (a.1 + (b.1 - a.1) * pos / len).round() as i32);
            if drawing {
                cur.push(p);
                out.push(std::mem::take(&mut cur));
            } else {
                cur = vec![p];
            }
            drawing = !drawing;
            left = if drawing { on } else { off };
        }
        left -= len - pos;
        if drawing {
            cur.push(win[1]);
        }
    }
    if drawing && cur.len() >= 2 {
        out.push(cur);
    }
    out
}

// ------------------------------------------------- fig. "small a comp"

/// One a of [`small_a_comp_right`]: (a, branch points (cos ψ, T), formula
/// points (cos ψ, T)); NaN points separate the pieces.
pub type PeriodCurves = (f64, Vec<(f64, f64)>, Vec<(f64, f64)>);

/// The data of [`small_a_comp_right`]: for each a, the branches
/// (cos ψ, T) from continuation and the formula's curve.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SmallACompData {
    /// Per a: (a, branch points (cos ψ, T), formula points (cos ψ, T)).
    pub curves: Vec<PeriodCurves>,
    /// Top of the period axis.
    pub t_max: f64,
}

/// The periods of the low-a cycles against cos ψ at `a`, both sides of the
/// regime boundary, continued from ψ = 0.02 and π − 0.02 until the period
/// passes `t_cap`.
pub fn small_a_branches(sw: &Swimmer, a: f64, t_cap: f64) -> Result<Vec<SwimmerBranch>, OrbitError> {
    let iota = sw.d.iota;
    let mut out = Vec::new();
    for (from, to) in [(0.02, FRAC_PI_2 - iota + 0.05), (PI - 0.02, FRAC_PI_2 + iota - 0.05)] {
        let mut spec = BranchSpec::psi(a, from, to).starting(StartFrom::LowAFormula);
        spec.options.max_period = t_cap;
        out.push(continue_swimmer(sw, &spec)?);
    }
    Ok(out)
}

/// The right panel of fig. "small a comp": periods of the numerical and
/// analytical limit cycles against cos ψ at a = 0.0159 and a = 0.0208,
/// the numerical ones from continuation in ψ started from (periodlowa)'s
/// cycle (the paper started from direct integration; both converge to
/// the same cycle). Written to `path` as SVG.
pub fn small_a_comp_right(sw: &Swimmer, path: &Path) -> Result<SmallACompData, OrbitError> {
    let t_max = 1600.0;
    let mut curves = Vec::new();
    for a in [0.0159, 0.0208] {
        let mut num = Vec::new();
        for b in small_a_branches(sw, a, 1.3 * t_max)? {
            let mut side: Vec<(f64, f64)> = b.branch.points.iter().map(|p| (p.cycle.param.cos(), p.cycle.period)).collect();
            side.sort_by(|x, y| x.0.total_cmp(&y.0));
            num.extend(side);
            num.push((f64::NAN, f64::NAN));
        }
        let mut formula = Vec::new();
        for k in 0..=2000 {
            let psi = 0.001 + (PI - 0.002) * f64::from(k) / 2000.0;
            let t = Params::<f64>::new(a, psi).map(|p| period_formula(&sw.d, &p)).unwrap_or(f64::NAN);
            formula.push((psi.cos(), if t.is_finite() { t } else { f64::NAN }));
        }
        formula.sort_by(|x, y| x.0.total_cmp(&y.0));
        curves.push((a, num, formula));
    }
    let (w, h) = (640u32, 440u32);
    let frame = Frame { x0: 80, y0: 40, w: 520, h: 340, xr: (-1.0, 1.0), yr: (0.0, t_max) };
    let mut svg = String::new();
    let mut texts = Texts::default();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| fig_err(path, e))?;
        let xt: Vec<(f64, String)> = (-4..=4).map(|k| (f64::from(k) * 0.25, format!("{:.2}", f64::from(k) * 0.25))).collect();
        let yt: Vec<(f64, String)> = (0..=8).map(|k| (f64::from(k) * 200.0, format!("{}", k * 200))).collect();
        axes(
            &root,
            &frame,
            &mut texts,
            &xt,
            &yt,
            "cos ψ",
            "SO(3) period T",
            "fig. small a comp, right: continuation (solid) vs (periodlowa) (dashed)",
        )
        .map_err(|e| fig_err(path, e))?;
        let colours = [RGBColor(0, 0, 0), RGBColor(30, 90, 200)];
        for (k, (a, num, formula)) in curves.iter().enumerate() {
            let c = colours[k % 2];
            polyline(&root, &frame, num, c.stroke_width(2), false).map_err(|e| fig_err(path, e))?;
            polyline(&root, &frame, formula, c.mix(0.8).stroke_width(2), true).map_err(|e| fig_err(path, e))?;
            let (lx, ly) = (frame.x0 + 20, frame.y0 + 20 + 18 * k as i32);
            root.draw(&PathElement::new(vec![(lx, ly - 4), (lx + 30, ly - 4)], c.stroke_width(2))).map_err(|e| fig_err(path, e))?;
            texts.add((lx + 36, ly), &format!("a = {a}"), 12, "start");
        }
    }
    write(path, texts.inject(&svg))?;
    Ok(SmallACompData { curves, t_max })
}

// ------------------------------------------------------------ families

/// Which branches [`families`] computes.
#[derive(Clone, Debug, PartialEq)]
pub struct FamiliesOptions {
    /// The Mason numbers of the ψ-branches.
    pub a_levels: Vec<f64>,
    /// Stop a branch when its period passes this (the regime boundary).
    pub max_period: f64,
    /// ψ-branches run over [margin, π − margin].
    pub psi_margin: f64,
}

impl Default for FamiliesOptions {
    fn default() -> Self {
        FamiliesOptions {
            a_levels: vec![0.0159, 0.03, 0.05, 0.08, 0.1, 0.13, 0.16, 0.19, 0.2, 0.25, 0.4, 0.7, 1.0, 2.0, 5.0, 10.0, 30.0],
            max_period: 5e3,
            psi_margin: 0.05,
        }
    }
}

/// A point of family A (the branch whose cycles are stable for small ψ);
/// family B holds its time-reversal partner, with the inverse multipliers.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct FamilyPoint {
    /// ψ.
    pub psi: f64,
    /// a.
    pub a: f64,
    /// Period (the same for both families).
    pub period: f64,
    /// ln |μ| of family A's non-trivial multipliers (B's are their negatives).
    pub ln_moduli: Vec<f64>,
}

impl FamilyPoint {
    /// Family A's cycle is stable.
    pub fn stable_a(&self) -> bool {
        self.ln_moduli.iter().all(|l| *l < 0.0)
    }
    /// Family B's cycle is stable.
    pub fn stable_b(&self) -> bool {
        self.ln_moduli.iter().all(|l| *l > 0.0)
    }
}

/// What [`families`] computed.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct FamiliesData {
    /// Family A's points.
    pub points: Vec<FamilyPoint>,
    /// Special points on the branches.
    pub special: Vec<SpecialRow>,
    /// (ψ, a) where a branch ended on an infinite-period orbit.
    pub infinite_period_ends: Vec<(f64, f64)>,
    /// Branches that could not be computed, and why.
    pub failures: Vec<String>,
}

fn collect(b: &SwimmerBranch, partner_side: bool, data: &mut FamiliesData) {
    for r in b.rows() {
        let ln: Vec<f64> = r.ln_moduli[1..].iter().map(|l| if partner_side { -l } else { *l }).collect();
        data.points.push(FamilyPoint { psi: r.psi, a: r.a, period: r.period, ln_moduli: ln });
    }
    data.special.extend(b.special_rows());
    if let (Termination::PeriodLimit { .. }, Some(last)) = (&b.branch.termination, b.branch.points.last()) {
        data.infinite_period_ends.push(b.psi_a(last.cycle.param));
    }
}

/// Computes family A on ψ-branches at the Mason numbers of `opts` and
/// draws both families in the (ψ, log₁₀ a) plane, stable cycles filled,
/// with the special points and the ends on infinite-period orbits; the
/// dashed lines are the small-a boundary π/2 ± ι. At each a the branch is
/// started by direct integration at ψ = margin (a stable cycle of family
/// A); where it ends on an infinite-period orbit before reaching π −
/// margin, the cycles beyond the boundary are continued from direct
/// integration at π − margin — they are stable and of family B (checked
/// by [`super::checks::families_check`]) — and family A there is their
/// partner.
pub fn families(sw: &Swimmer, path: &Path, opts: &FamiliesOptions) -> Result<FamiliesData, OrbitError> {
    let mut data = FamiliesData { points: Vec::new(), special: Vec::new(), infinite_period_ends: Vec::new(), failures: Vec::new() };
    let (lo, hi) = (opts.psi_margin, PI - opts.psi_margin);
    for &a in &opts.a_levels {
        let mut spec = BranchSpec::psi(a, lo, hi);
        spec.options.max_period = opts.max_period;
        match continue_swimmer(sw, &spec) {
            Ok(b) => {
                let reached = b.branch.termination == Termination::ReachedEnd;
                collect(&b, false, &mut data);
                if !reached {
                    let mut spec = BranchSpec::psi(a, hi, lo);
                    spec.options.max_period = opts.max_period;
                    match continue_swimmer(sw, &spec) {
                        Ok(b2) => collect(&b2, true, &mut data),
                        Err(e) => data.failures.push(format!("a = {a}, from ψ = {hi}: {e}")),
                    }
                }
            }
            Err(e) => data.failures.push(format!("a = {a}, from ψ = {lo}: {e}")),
        }
    }
    draw_families(sw, path, &data)?;
    Ok(data)
}

fn draw_families(sw: &Swimmer, path: &Path, data: &FamiliesData) -> Result<(), OrbitError> {
    let (w, h) = (1000u32, 480u32);
    let yr = (-2.0, 2.0);
    let frames =
        [Frame { x0: 80, y0: 40, w: 380, h: 360, xr: (0.0, PI), yr }, Frame { x0: 580, y0: 40, w: 380, h: 360, xr: (0.0, PI), yr }];
    let mut svg = String::new();
    let mut texts = Texts::default();
    let iota = sw.d.iota;
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| fig_err(path, e))?;
        let xt: Vec<(f64, String)> = [(0.0, "0"), (FRAC_PI_2 / 2.0, "π/4"), (FRAC_PI_2, "π/2"), (3.0 * FRAC_PI_2 / 2.0, "3π/4"), (PI, "π")]
            .iter()
            .map(|(x, s)| (*x, s.to_string()))
            .collect();
        let yt: Vec<(f64, String)> = (-2..=2).map(|k| (f64::from(k), format!("1e{k}"))).collect();
        let stable_c = RGBColor(20, 140, 60);
        let unstable_c = RGBColor(170, 170, 170);
        for (k, f) in frames.iter().enumerate() {
            let title = if k == 0 { "family A (stable for small ψ)" } else { "family B = A under Q(t) ↦ Q(−t) R₂(π)" };
            axes(&root, f, &mut texts, &xt, &yt, "ψ", "Mason number a", title).map_err(|e| fig_err(path, e))?;
            for x in [FRAC_PI_2 - iota, FRAC_PI_2 + iota] {
                polyline(&root, f, &[(x, yr.0), (x, yr.1)], BLACK.mix(0.6).stroke_width(1), true).map_err(|e| fig_err(path, e))?;
            }
            for p in &data.points {
                let y = p.a.log10();
                if !(y >= yr.0 && y <= yr.1) {
                    continue;
                }
                let stable = if k == 0 { p.stable_a() } else { p.stable_b() };
                let c = f.px(p.psi, y);
                let shape: Circle<(i32, i32), i32> =
                    if stable { Circle::new(c, 3, stable_c.filled()) } else { Circle::new(c, 2, unstable_c.filled()) };
                root.draw(&shape).map_err(|e| fig_err(path, e))?;
            }
            for s in &data.special {
                let c = f.px(s.psi, s.a.log10());
                let col = match s.kind {
                    SpecialKind::NeimarkSacker => RGBColor(0, 0, 0),
                    SpecialKind::Fold => RGBColor(200, 30, 30),
                    SpecialKind::PeriodDoubling => RGBColor(200, 120, 0),
                    _ => RGBColor(120, 0, 160),
                };
                root.draw(&TriangleMarker::new(c, 6, col.filled())).map_err(|e| fig_err(path, e))?;
            }
            for (psi, a) in &data.infinite_period_ends {
                let (x, y) = f.px(*psi, a.log10());
                let red = RGBColor(200, 30, 30).stroke_width(2);
                root.draw(&PathElement::new(vec![(x - 4, y - 4), (x + 4, y + 4)], red)).map_err(|e| fig_err(path, e))?;
                root.draw(&PathElement::new(vec![(x - 4, y + 4), (x + 4, y - 4)], red)).map_err(|e| fig_err(path, e))?;
            }
        }
        texts.add(
            (500, 460),
            "green: stable cycle, grey: unstable; ▲ special point (black NS, red LPC, orange PD); × infinite-period end; dashed: ψ = π/2 ± ι",
            12,
            "middle",
        );
    }
    write(path, texts.inject(&svg))
}

// ------------------------------------- the same figures as crate::figures data

/// [`small_a_comp_right`] as a [`crate::figures::Figure`], for the shared
/// renderer of `magswim figures` ([`crate::figures::render()`], SVG or PNG with
/// text): one panel per periodic range (ψ < π/2 − ι, ψ > π/2 + ι, i.e.
/// cos ψ near 1 and near −1), each on its own axes, with per a the continued
/// periods (solid) and (periodlowa) (dashed), T ≤ 1600.
pub fn small_a_comp_right_figure(sw: &Swimmer) -> Result<crate::figures::Figure, OrbitError> {
    use crate::figures::{Figure, Panel, Series, Style};
    let t_max = 1600.0;
    let iota = sw.d.iota;
    let mut panels: Vec<Panel> = ["ψ < π/2 − ι", "ψ > π/2 + ι"]
        .iter()
        .map(|range| Panel {
            title: range.to_string(),
            x_label: "cos ψ".into(),
            y_label: "SO(3) period T".into(),
            series: vec![],
            markers: vec![],
            shading: None,
            equal_aspect: false,
            min_y_span: 0.0,
        })
        .collect();
    for (k, a) in [0.0159, 0.0208].into_iter().enumerate() {
        for (side, b) in small_a_branches(sw, a, 1.3 * t_max)?.into_iter().enumerate() {
            let mut num: Vec<(f64, f64)> =
                b.branch.points.iter().filter(|p| p.cycle.period <= t_max).map(|p| (p.cycle.param.cos(), p.cycle.period)).collect();
            num.sort_by(|x, y| x.0.total_cmp(&y.0));
            let (lo, hi) = if side == 0 { (0.001, FRAC_PI_2 - iota - 1e-6) } else { (FRAC_PI_2 + iota + 1e-6, PI - 0.001) };
            let mut formula: Vec<(f64, f64)> = (0..=600)
                .filter_map(|j| {
                    let psi = lo + (hi - lo) * f64::from(j) / 600.0;
                    let t = Params::<f64>::new(a, psi).map(|p| period_formula(&sw.d, &p)).ok()?;
                    (t.is_finite() && t <= t_max).then_some((psi.cos(), t))
                })
                .collect();
            formula.sort_by(|x, y| x.0.total_cmp(&y.0));
            let panel = &mut panels[side.min(1)];
            panel.series.push(Series { name: format!("a = {a}, numerics: continued periodic orbits"), points: num, style: Style::Solid, color: k });
            panel.series.push(Series {
                name: format!("a = {a}, prediction: low-a period formula (periodlowa)"),
                points: crate::figures::sparse(&formula, 40),
                style: Style::Open,
                color: k,
            });
        }
    }
    Ok(Figure {
        name: "small-a-comp-right-continuation".into(),
        title: "Periods against cos ψ from continuation in ψ (fig. small a comp, right panel)".into(),
        panels,
        columns: 2,
    })
}

/// A special point's label in words (the legends of the figures).
fn special_words(label: &str) -> String {
    match label {
        "NS" => "Neimark–Sacker bifurcation".into(),
        "LPC" => "fold of cycles".into(),
        "PD" => "period doubling".into(),
        "BPC" => "branch point of cycles".into(),
        _ => "stability change".into(),
    }
}

/// [`families`]' data as a [`crate::figures::Figure`]: two panels (family
/// A, family B) in (ψ, log₁₀ a), stable cycles and unstable ones as point
/// series, special points as stars, infinite-period ends as crosses.
pub fn families_figure(data: &FamiliesData) -> crate::figures::Figure {
    use crate::figures::{Figure, Marker, MarkerShape, Panel, Series, Style};
    let panel = |b: bool| {
        let title = if b { "family B = A under Q(t) ↦ Q(−t) R₂(π)" } else { "family A (stable for small ψ)" };
        let pick = |stable: bool| -> Vec<(f64, f64)> {
            data.points.iter().filter(|p| (if b { p.stable_b() } else { p.stable_a() }) == stable).map(|p| (p.psi, p.a.log10())).collect()
        };
        let mut markers: Vec<Marker> =
            data.special.iter().map(|s| Marker { name: special_words(&s.label), at: (s.psi, s.a.log10()), shape: MarkerShape::Star }).collect();
        markers.extend(data.infinite_period_ends.iter().map(|(psi, a)| Marker {
            name: "infinite period".into(),
            at: (*psi, a.log10()),
            shape: MarkerShape::Cross,
        }));
        Panel {
            title: title.into(),
            x_label: "ψ".into(),
            y_label: "log₁₀ a".into(),
            series: vec![
                Series { name: "stable cycle".into(), points: pick(true), style: Style::Points, color: 2 },
                Series { name: "unstable cycle".into(), points: pick(false), style: Style::Points, color: 7 },
            ],
            markers,
            shading: None,
            equal_aspect: false,
            min_y_span: 0.0,
        }
    };
    Figure {
        name: "orbit-families".into(),
        title: "the two families of cycles across (ψ, a), with stability and special points".into(),
        panels: vec![panel(false), panel(true)],
        columns: 2,
    }
}
