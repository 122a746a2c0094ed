//! Drawing a [`Figure`] with plotters, as SVG or PNG. Text uses the DejaVu
//! Sans font embedded in the binary (assets/DejaVuSans.ttf, Bitstream Vera
//! licence), so no system font is needed.

use std::path::{Path, PathBuf};
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{Figure, MarkerShape, Panel, Style};

/// Output format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// Scalable vector graphics.
    Svg,
    /// Portable network graphics.
    Png,
}

impl Format {
    /// File extension.
    pub fn ext(self) -> &'static str {
        match self {
            Format::Svg => "svg",
            Format::Png => "png",
        }
    }
}

static FONT: Once = Once::new();
static FONT_BYTES: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

fn ensure_font() {
    FONT.call_once(|| {
        // a failure here would only lose text; the embedded font is valid
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT_BYTES);
    });
}

const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    // olive, not the pink of the palette this follows: the markers e₃ and B
    // are magenta
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// The magenta of the paper's e₃ and B markers.
const MAGENTA: RGBColor = RGBColor(221, 0, 147);

/// Writes `fig` to `dir/<name>.<ext>` and returns the path.
pub fn render(fig: &Figure, dir: &Path, format: Format) -> Result<PathBuf, String> {
    ensure_font();
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let path = dir.join(format!("{}.{}", fig.name, format.ext()));
    let cols = fig.columns.max(1);
    let rows = fig.panels.len().div_ceil(cols).max(1);
    let legend = fig.panels.iter().map(|p| legend_width(&legend_entries(p))).max().unwrap_or(0) as usize;
    let (w, h) = (((520 + legend) * cols).max(760) as u32, (440 * rows + 50).max(560) as u32);
    match format {
        Format::Svg => {
            let root = SVGBackend::new(&path, (w, h)).into_drawing_area();
            draw(&root, fig, rows, cols).map_err(|e| format!("drawing {}: {e}", fig.name))?;
            root.present().map_err(|e| format!("writing {}: {e}", path.display()))?;
        }
        Format::Png => {
            let root = BitMapBackend::new(&path, (w, h)).into_drawing_area();
            draw(&root, fig, rows, cols).map_err(|e| format!("drawing {}: {e}", fig.name))?;
            root.present().map_err(|e| format!("writing {}: {e}", path.display()))?;
        }
    }
    Ok(path)
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, fig: &Figure, rows: usize, cols: usize) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let titled = root.titled(&fig.title, ("sans-serif", 22)).map_err(|e| e.to_string())?;
    let areas = titled.split_evenly((rows, cols));
    for (panel, area) in fig.panels.iter().zip(areas.iter()) {
        draw_panel(area, panel)?;
    }
    Ok(())
}

fn bounds(panel: &Panel) -> (f64, f64, f64, f64) {
    let mut xs: Vec<f64> = Vec::new();
    let mut ys: Vec<f64> = Vec::new();
    for s in &panel.series {
        for &(x, y) in &s.points {
            xs.push(x);
            ys.push(y);
        }
    }
    for m in &panel.markers {
        xs.push(m.at.0);
        ys.push(m.at.1);
    }
    if let Some(sh) = &panel.shading {
        xs.extend([sh.x_edges[0], *sh.x_edges.last().unwrap_or(&1.0)]);
        ys.extend([sh.y_edges[0], *sh.y_edges.last().unwrap_or(&1.0)]);
    }
    let fold = |v: &[f64]| v.iter().filter(|x| x.is_finite()).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
    let (mut x0, mut x1) = fold(&xs);
    let (mut y0, mut y1) = fold(&ys);
    if !(x0.is_finite() && x1.is_finite()) {
        (x0, x1) = (0.0, 1.0);
    }
    if !(y0.is_finite() && y1.is_finite()) {
        (y0, y1) = (0.0, 1.0);
    }
    if panel.equal_aspect {
        let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
        let half = 0.5 * (x1 - x0).max(y1 - y0).max(1e-12) * 1.1;
        return (cx - half, cx + half, cy - half, cy + half);
    }
    let pad = |a: f64, b: f64| {
        let d = (b - a).abs().max(1e-12 * a.abs().max(1.0));
        (a - 0.05 * d, b + 0.05 * d)
    };
    let (x0, x1) = if panel.shading.is_some() { (x0, x1) } else { pad(x0, x1) };
    let (y0, y1) = if panel.shading.is_some() { (y0, y1) } else { pad(y0, y1) };
    let (y0, y1) = if y1 - y0 < panel.min_y_span {
        let c = 0.5 * (y0 + y1);
        (c - 0.5 * panel.min_y_span, c + 0.5 * panel.min_y_span)
    } else {
        (y0, y1)
    };
    (x0, x1, y0, y1)
}

/// A tick label: as many decimals as the axis's span needs (about five
/// ticks), and 0 for a value that is zero at that resolution (never "−0.0").
fn tick(v: f64, span: f64) -> String {
    let step = (span.abs() / 5.0).max(1e-300);
    let digits = (-step.log10().floor()).clamp(0.0, 10.0) as usize;
    let text = format!("{v:.digits$}");
    if text.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') { "0".into() } else { text }
}

/// What a legend line shows beside its text.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Swatch {
    Line(RGBColor),
    Dashed(RGBColor),
    Dot(RGBColor),
    Open(RGBColor),
    Marker(MarkerShape),
    Cell(RGBColor),
}

fn grey(v: u8) -> RGBColor {
    let g = 255u8.saturating_sub(55 * v);
    RGBColor(g, g, g)
}

/// The legend of a panel: every shading level, named series and marker, in
/// drawing order (a name given twice is listed once).
fn legend_entries(panel: &Panel) -> Vec<(String, Swatch)> {
    let mut out: Vec<(String, Swatch)> = Vec::new();
    if let Some(sh) = &panel.shading {
        for (v, name) in &sh.legend {
            out.push((format!("{name} stable"), Swatch::Cell(grey(*v))));
        }
    }
    for s in panel.series.iter().filter(|s| !s.name.is_empty()) {
        let color = PALETTE[s.color % PALETTE.len()];
        let swatch = match s.style {
            Style::Solid => Swatch::Line(color),
            Style::Dashed => Swatch::Dashed(color),
            Style::Points => Swatch::Dot(color),
            Style::Open => Swatch::Open(color),
        };
        out.push((s.name.clone(), swatch));
    }
    for m in &panel.markers {
        out.push((m.name.clone(), Swatch::Marker(m.shape)));
    }
    let mut seen = std::collections::BTreeSet::new();
    out.retain(|(name, _)| seen.insert(name.clone()));
    out
}

const LEGEND_FONT: u32 = 12;
const LEGEND_LINE: i32 = 18;

/// Pixel width of the legend strip beside a panel (0 without a legend): the
/// longest text at [`LEGEND_FONT`] (DejaVu Sans needs at most about 0.62 of
/// the font size per character) plus the swatch.
fn legend_width(entries: &[(String, Swatch)]) -> u32 {
    let chars = entries.iter().map(|(n, _)| n.chars().count()).max().unwrap_or(0) as u32;
    if entries.is_empty() { 0 } else { 48 + (chars * LEGEND_FONT * 62).div_ceil(100) }
}

/// Draws the legend in its own strip beside the data, never over it.
fn draw_legend<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, entries: &[(String, Swatch)]) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    for (k, (name, swatch)) in entries.iter().enumerate() {
        let y = 48 + LEGEND_LINE * k as i32;
        match *swatch {
            Swatch::Line(c) => area.draw(&PathElement::new(vec![(6, y), (30, y)], c.stroke_width(2))).map_err(e)?,
            Swatch::Dashed(c) => {
                area.draw(&PathElement::new(vec![(6, y), (13, y)], c.stroke_width(2))).map_err(e)?;
                area.draw(&PathElement::new(vec![(18, y), (25, y)], c.stroke_width(2))).map_err(e)?;
            }
            Swatch::Dot(c) => area.draw(&Circle::new((18, y), 3, c.filled())).map_err(e)?,
            Swatch::Open(c) => area.draw(&Circle::new((18, y), 4, c.stroke_width(2))).map_err(e)?,
            Swatch::Cell(c) => {
                area.draw(&Rectangle::new([(8, y - 6), (28, y + 6)], c.filled())).map_err(e)?;
                area.draw(&Rectangle::new([(8, y - 6), (28, y + 6)], BLACK.stroke_width(1))).map_err(e)?;
            }
            Swatch::Marker(MarkerShape::Dot) => area.draw(&Circle::new((18, y), 5, MAGENTA.filled())).map_err(e)?,
            Swatch::Marker(MarkerShape::Star) => area.draw(&TriangleMarker::new((18, y), 7, MAGENTA.filled())).map_err(e)?,
            Swatch::Marker(MarkerShape::Cross) => area.draw(&Cross::new((18, y), 5, BLACK.stroke_width(2))).map_err(e)?,
        }
        area.draw(&Text::new(name.clone(), (38, y - 7), ("sans-serif", LEGEND_FONT).into_font())).map_err(e)?;
    }
    Ok(())
}

fn draw_panel<DB: DrawingBackend>(whole: &DrawingArea<DB, Shift>, panel: &Panel) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let entries = legend_entries(panel);
    let lw = legend_width(&entries);
    let (area, strip) = if lw == 0 {
        (whole.clone(), None)
    } else {
        let (l, r) = whole.split_horizontally(whole.dim_in_pixel().0 as i32 - lw as i32);
        (l, Some(r))
    };
    let area = &area;
    let (x0, x1, y0, y1) = bounds(panel);
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 16))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(64)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .x_desc(panel.x_label.as_str())
        .y_desc(panel.y_label.as_str())
        .label_style(("sans-serif", 12))
        .x_label_formatter(&|v| tick(*v, x1 - x0))
        .y_label_formatter(&|v| tick(*v, y1 - y0))
        .axis_desc_style(("sans-serif", 14))
        .draw()
        .map_err(|e| e.to_string())?;
    if let Some(sh) = &panel.shading {
        let mut cells = Vec::new();
        for (i, col) in sh.values.iter().enumerate() {
            for (j, &v) in col.iter().enumerate() {
                if v > 0 {
                    cells.push(Rectangle::new([(sh.x_edges[i], sh.y_edges[j]), (sh.x_edges[i + 1], sh.y_edges[j + 1])], grey(v).filled()));
                }
            }
        }
        chart.draw_series(cells).map_err(|e| e.to_string())?;
    }
    // open markers (predictions) over every line
    let (lines, open): (Vec<_>, Vec<_>) = panel.series.iter().partition(|s| s.style != Style::Open);
    for s in lines.into_iter().chain(open) {
        let color = PALETTE[s.color % PALETTE.len()];
        match s.style {
            Style::Solid => {
                chart.draw_series(LineSeries::new(s.points.iter().copied(), color.stroke_width(2))).map_err(|e| e.to_string())?;
            }
            Style::Dashed => {
                chart
                    .draw_series(DashedLineSeries::new(s.points.iter().copied(), 6, 4, color.stroke_width(2)))
                    .map_err(|e| e.to_string())?;
            }
            Style::Points => {
                chart.draw_series(s.points.iter().map(|&p| Circle::new(p, 3, color.filled()))).map_err(|e| e.to_string())?;
            }
            Style::Open => {
                chart.draw_series(s.points.iter().map(|&p| Circle::new(p, 4, color.stroke_width(2)))).map_err(|e| e.to_string())?;
            }
        }
    }
    for m in &panel.markers {
        match m.shape {
            MarkerShape::Dot => chart.draw_series(std::iter::once(Circle::new(m.at, 5, MAGENTA.filled()))).map_err(|e| e.to_string())?,
            MarkerShape::Star => chart
                .draw_series(std::iter::once(TriangleMarker::new(m.at, 7, MAGENTA.filled())))
                .map_err(|e| e.to_string())?,
            MarkerShape::Cross => chart.draw_series(std::iter::once(Cross::new(m.at, 5, BLACK.stroke_width(2)))).map_err(|e| e.to_string())?,
        };
    }
    if let Some(strip) = &strip {
        draw_legend(strip, &entries)?;
    }
    Ok(())
}
