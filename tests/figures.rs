//! The figures: each is produced, its data are non-empty and finite, and
//! the SVG parses as XML with the expected title.

use magswim::claims::engine::study;
use magswim::claims::registry;
use magswim::figures::{self, Figure, Format, render};
use magswim::swimmer::Swimmer;

fn check(fig: &Figure, dir: &std::path::Path) {
    assert!(!fig.panels.is_empty(), "{}: no panels", fig.name);
    for p in &fig.panels {
        assert!(p.is_well_formed(), "{}: panel {} has empty or non-finite data", fig.name, p.title);
    }
    let path = render(fig, dir, Format::Svg).unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{}: SVG does not parse: {e}", path.display()));
    assert_eq!(doc.root_element().tag_name().name(), "svg");
    let texts: String = doc.descendants().filter(|n| n.is_text()).map(|n| n.text().unwrap_or("")).collect();
    assert!(texts.contains(&fig.title), "{}: title missing", fig.name);
    let png = render(fig, dir, Format::Png).unwrap();
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[1..4], b"PNG", "{}: not a PNG", png.display());
}

fn out() -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("magswim-figures-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn small_a_comparison() {
    let sw = Swimmer::paper_helix();
    let f = figures::small_a_comp(&sw, 3).unwrap();
    // measured and predicted periods agree at a = 10⁻³ to the O(a²)
    // relative error of the helix (4.5·10⁻³ at a = 0.01, so ~5·10⁻⁵ here);
    // 10⁻³ is 20 times that and 50 times below a 5 % mismatch
    let meas = &f.panels[0].series[0].points;
    let pred = &f.panels[0].series[1].points;
    assert!(!meas.is_empty() && meas.len() == pred.len());
    for (m, p) in meas.iter().zip(pred) {
        assert!((m.1 - p.1).abs() / m.1 < 1e-3, "{m:?} vs {p:?}");
    }
    check(&f, &out());
}

#[test]
fn magnetic_frame_trajectories() {
    let sw = Swimmer::paper_helix();
    let d = out();
    check(&figures::magnetic_frame(&sw, "a-2", "a = 2", &figures::a2_points()[..2], 40).unwrap(), &d);
    let f = figures::magnetic_frame(&sw, "psi-pi-4", "ψ = π/4", &figures::psi_pi4_points()[..3], 40).unwrap();
    assert_eq!(f.panels[0].markers.len(), 2, "e₃ and B are marked");
    check(&f, &d);
}

#[test]
fn parameter_plane() {
    let sw = Swimmer::paper_helix();
    let f = figures::param_regimes(&sw, 12, 12, &figures::a2_points(), &[]).unwrap();
    let sh = f.panels[0].shading.as_ref().unwrap();
    // small a, ψ = π/2: one stable equilibrium; small a, ψ near 0: none
    assert_eq!(sh.values[0][6], 1);
    assert_eq!(sh.values[0][0], 0);
    check(&f, &out());
}

#[test]
fn convergence_panels() {
    let sw = Swimmer::paper_helix();
    let results: Vec<_> = ["low-a/period", "low-a/pb1", "low-a/infinite-period"]
        .iter()
        .map(|id| study(registry::find(id).unwrap().as_ref(), &sw, true).unwrap())
        .collect();
    let figs = figures::convergence(&results);
    // one figure per family, named as its file, each axis naming the parameter
    assert_eq!(figs.len(), 1);
    let f = &figs[0];
    assert_eq!(f.name, "convergence-low-a");
    assert_eq!(f.panels.len(), 3);
    let labels: Vec<&str> = f.panels.iter().map(|p| p.x_label.as_str()).collect();
    assert_eq!(labels, ["log₁₀ a", "log₁₀ a", "log₁₀ δψ"]);
    assert!(f.panels.iter().all(|p| p.min_y_span >= 1.0));
    check(f, &out());
}

#[test]
fn large_a_and_small_psi_comparisons() {
    let sw = Swimmer::paper_helix();
    let d = out();
    let f = figures::large_a_comp(&sw, 100.0, &[0.3], 40).unwrap();
    // numerics and the first-order prediction are within O(1/a²) of each other
    let (num, pred) = (&f.panels[0].series[0].points, &f.panels[0].series[1].points);
    let size = |c: &Vec<(f64, f64)>| c.iter().map(|p| p.0.hypot(p.1)).fold(0.0, f64::max);
    assert!((size(num) - size(pred)).abs() < 0.1 * size(pred), "{} vs {}", size(num), size(pred));
    check(&f, &d);
    let f = figures::small_psi_comp(&sw, 0.1, &[0.05], 40).unwrap();
    assert_eq!(f.panels.len(), 2);
    check(&f, &d);
}

/// The two solid loops of fig. "small psi comp": over one SO(3) period the
/// moment goes twice round its circle; the first-order prediction runs its
/// circle exactly twice, the numerics' two passes are apart, and the
/// second-order prediction reproduces that split.
#[test]
fn small_psi_two_loops_are_the_second_order() {
    let sw = Swimmer::paper_helix();
    let sim = magswim::sim::Sim::<f64>::new(&sw, magswim::sim::Accuracy::Dop853 { tol: 1e-11 }).unwrap();
    for a in [0.05, 0.2] {
        let num = figures::moment_curve(&sim, a, 0.1, 200).unwrap();
        let first = figures::small_psi_prediction(&sw, a, 0.1, false, 200).unwrap();
        let second = figures::small_psi_prediction(&sw, a, 0.1, true, 200).unwrap();
        let size = num.iter().map(|p| (p.0 - num[0].0).hypot(p.1 - num[0].1)).fold(0.0, f64::max);
        let (sn, s1, s2) = (figures::loop_split(&num), figures::loop_split(&first), figures::loop_split(&second));
        println!("a = {a}: loop size {size:.3e}, split numerics {sn:.3e}, first order {s1:.3e}, second order {s2:.3e}");
        assert!(s1 < 1e-12, "a = {a}: the first-order curve is one circle run twice ({s1:e})");
        assert!(sn > 0.05 * size, "a = {a}: the numerical passes are apart ({sn:e} of {size:e})");
        // the split is O(ε²) and its prediction good to O(ε³): relative error O(ε), ε = sin 0.1
        assert!((s2 / sn - 1.0).abs() < 2.0 * 0.1f64.sin(), "a = {a}: the second order splits them alike ({s2:e} vs {sn:e})");
    }
}
