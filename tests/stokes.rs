//! The Stokes-flow solver against closed forms and the paper's
//! helix, the swimmer files it writes, and the swimming speed.
//!
//! Resolutions here keep the file inside its budget (about 15 s of CPU in
//! release); the full-resolution helix study is behind `#[ignore]`:
//! `cargo test --release --test suite stokes:: -- --ignored --nocapture`.

use magswim::stokes::speed::{self, field_frame_velocity};
use magswim::stokes::{self, Ellipsoid, Helix, Shape, reference};
use magswim::swimmer::{Decimal, Swimmer, file};
use magswim::tolerances::{DRAG_COMPARE_THRESHOLD, PAPER_DRAG_RELATIVE, SPHERE_DRAG_RELATIVE, SPHEROID_DRAG_RELATIVE};

fn ellipsoid(a: [f64; 3], points: usize) -> stokes::Resistance {
    stokes::resistance(&Shape::Ellipsoid(Ellipsoid::new(a).unwrap()), Some(points), None).unwrap()
}

/// Largest |Dᵢⱼ| off the diagonal.
fn off_diagonal(d: &[[f64; 6]; 6]) -> f64 {
    let mut m: f64 = 0.0;
    for i in 0..6 {
        for j in 0..6 {
            if i != j {
                m = m.max(d[i][j].abs());
            }
        }
    }
    m
}

#[test]
fn sphere_has_stokes_drag_to_1e_4() {
    let r = ellipsoid([1.0; 3], 400);
    for i in 0..3 {
        let f = r.d[i][i] / reference::sphere_force(1.0) - 1.0;
        let t = r.d[3 + i][3 + i] / reference::sphere_torque(1.0) - 1.0;
        assert!(f.abs() < SPHERE_DRAG_RELATIVE, "force {i}: {f:e}");
        assert!(t.abs() < SPHERE_DRAG_RELATIVE, "torque {i}: {t:e}");
    }
    assert!(off_diagonal(&r.d) < SPHERE_DRAG_RELATIVE * reference::sphere_force(1.0));
    // symmetric to the discretisation error
    assert!(r.asymmetry < SPHERE_DRAG_RELATIVE, "{}", r.asymmetry);
}

#[test]
fn sphere_scales_with_radius() {
    let r = ellipsoid([0.37; 3], 300);
    assert!((r.d[0][0] / reference::sphere_force(0.37) - 1.0).abs() < SPHERE_DRAG_RELATIVE);
    assert!((r.d[5][5] / reference::sphere_torque(0.37) - 1.0).abs() < SPHERE_DRAG_RELATIVE);
}

#[test]
fn prolate_spheroid_matches_chwang_and_wu_to_1e_3() {
    // semi-axes 2 (axis e₃) and 1: Chwang & Wu's values
    let printed = [22.6938, 25.9916, 40.5480, 75.6458];
    let cw = reference::prolate_chwang_wu(2.0, 1.0).unwrap();
    for (c, p) in cw.iter().zip(printed) {
        assert!((c - p).abs() < 5e-5);
    }
    let r = ellipsoid([1.0, 1.0, 2.0], 600);
    let computed = [r.d[2][2], r.d[0][0], r.d[5][5], r.d[3][3]];
    for (k, (c, e)) in computed.iter().zip(cw).enumerate() {
        assert!((c / e - 1.0).abs() < SPHEROID_DRAG_RELATIVE, "entry {k}: {c} vs {e}");
    }
    assert!((r.d[1][1] / cw[1] - 1.0).abs() < SPHEROID_DRAG_RELATIVE);
    assert!((r.d[4][4] / cw[3] - 1.0).abs() < SPHEROID_DRAG_RELATIVE);
    assert!(r.asymmetry < SPHEROID_DRAG_RELATIVE);
}

#[test]
fn oblate_spheroid_matches_the_ellipsoid_integrals() {
    let axes = [1.0, 1.0, 0.5];
    let (f, t) = reference::ellipsoid(axes);
    let r = ellipsoid(axes, 1200);
    for i in 0..3 {
        assert!((r.d[i][i] / f[i] - 1.0).abs() < SPHEROID_DRAG_RELATIVE, "force {i}: {} vs {}", r.d[i][i], f[i]);
        assert!((r.d[3 + i][3 + i] / t[i] - 1.0).abs() < SPHEROID_DRAG_RELATIVE, "torque {i}");
    }
}

#[test]
fn the_asymmetry_falls_with_the_resolution() {
    // the error estimate converges with the solution
    let coarse = ellipsoid([1.0, 1.0, 2.0], 200);
    let fine = ellipsoid([1.0, 1.0, 2.0], 800);
    assert!(fine.max_entry_asymmetry < 0.1 * coarse.max_entry_asymmetry, "{} vs {}", fine.max_entry_asymmetry, coarse.max_entry_asymmetry);
    let cw = reference::prolate_chwang_wu(2.0, 1.0).unwrap();
    let err = |r: &stokes::Resistance| (r.d[2][2] / cw[0] - 1.0).abs().max((r.d[3][3] / cw[3] - 1.0).abs());
    assert!(err(&fine) < err(&coarse));
}

fn paper_helix_shape() -> Shape {
    let sw = Swimmer::paper_helix();
    Shape::from_geometry(sw.geometry.as_ref().unwrap()).unwrap()
}

/// Largest relative error of the entries of the printed D above the
/// threshold, and where.
fn worst_against_paper(d: &[[f64; 6]; 6]) -> (f64, usize, usize) {
    let sw = Swimmer::paper_helix();
    let mut worst = (0.0, 0, 0);
    for i in 0..6 {
        for j in 0..6 {
            let p = sw.matrix[i][j].value;
            if p.abs() > DRAG_COMPARE_THRESHOLD {
                let e = (d[i][j] - p).abs() / p.abs();
                if e > worst.0 {
                    worst = (e, i + 1, j + 1);
                }
            }
        }
    }
    worst
}

#[test]
fn paper_helix_reproduced_to_one_percent_at_the_default_resolution() {
    let r = stokes::resistance(&paper_helix_shape(), None, None).unwrap();
    let (e, i, j) = worst_against_paper(&r.d);
    assert!(e < PAPER_DRAG_RELATIVE, "D{i}{j} off by {e:e}");
    // symmetric to well below the comparison
    assert!(r.max_entry_asymmetry < 1e-2 * DRAG_COMPARE_THRESHOLD, "{}", r.max_entry_asymmetry);
    // the printed sign and ordering conventions: D₁₁ translational, the
    // coupling D₃₆ (force along the axis from spinning about it) negative
    assert!(r.d[0][0] > 12.0 && r.d[0][0] < 13.0 && r.d[5][5] < 1.1);
    assert!(r.d[2][5] < -0.2);
}

#[test]
fn a_wrong_reference_point_is_detected() {
    // the comparison is sensitive to the conventions: about the centreline's
    // midpoint height on the axis instead of the centre of mass, D₂₆ moves
    // by x_c·D₂₂ ≈ 0.05, far beyond 1 %
    let shape = paper_helix_shape();
    let s = shape.discretise(900, 0.3).unwrap();
    let mut x0 = shape.reference_point();
    x0[0] = 0.0;
    let r = stokes::mfs::solve(&s, x0).unwrap();
    let (e, _, _) = worst_against_paper(&r.d);
    assert!(e > 0.1, "{e}");
}

#[test]
fn helix_converges_with_the_number_of_points() {
    let shape = paper_helix_shape();
    let coarse = stokes::resistance(&shape, Some(500), None).unwrap();
    let mid = stokes::resistance(&shape, Some(900), None).unwrap();
    let (ec, _, _) = worst_against_paper(&coarse.d);
    let (em, _, _) = worst_against_paper(&mid.d);
    assert!(em < ec, "{em} vs {ec}");
    assert!(mid.max_entry_asymmetry < coarse.max_entry_asymmetry);
}

#[test]
fn swimmer_new_writes_a_file_that_reads_back() {
    let shape = Shape::Helix(Helix::new(0.2, 1.0, 3.0, 0.08).unwrap());
    let r = stokes::resistance(&shape, Some(500), None).unwrap();
    let m = [Decimal::parse("0").unwrap(), Decimal::parse("0.5").unwrap(), Decimal::parse("1").unwrap()];
    let sw = stokes::swimmer_from(&shape, &r, 0.3, m, "test-helix").unwrap();
    let text = file::to_toml(&sw);
    let back = file::parse(&text, "t.toml").unwrap();
    assert_eq!(back.matrix, sw.matrix);
    let g = back.geometry.unwrap();
    assert_eq!(g.kind, "helix");
    assert_eq!(g.points, Some(r.points));
    assert!(g.discretisation.unwrap().contains("Stokeslets"));
    // and its geometry recomputes the same matrix
    let again = stokes::resistance(&Shape::from_geometry(sw.geometry.as_ref().unwrap()).unwrap(), g.points, g.source_depth).unwrap();
    for i in 0..6 {
        for j in 0..6 {
            assert!((again.d[i][j] - r.d[i][j]).abs() < 1e-9);
        }
    }
}

#[test]
fn speed_on_a_relative_equilibrium_is_a_m12_m22_inverse_e3() {
    // on a relative equilibrium the body turns with the field, ω = a e₃, so
    // V = M₁₂ M₂₂⁻¹ ω: an independent expression of the same velocity
    let sw = Swimmer::paper_helix();
    let s = speed::speed(&sw, 0.05, 1.0).unwrap();
    assert_eq!(s.motion, "equilibrium");
    let sim = magswim::sim::Sim::f64(&sw, magswim::sim::Accuracy::Dop853 { tol: 1e-12 });
    let model = sim.model(0.05, 1.0).unwrap();
    let m = sw.d.mobility.as_ref().unwrap();
    let m12 = speed::m12(&sw).unwrap();
    let m22 = nalgebra::Matrix3::from_fn(|i, j| *m.get(3 + i, 3 + j));
    let m12n = nalgebra::Matrix3::from_fn(|i, j| m12.0[i][j]);
    // the equilibrium again, from the classifier's route
    let settle = magswim::measure::transient::inner_layer(&sim.d, 53);
    let q = sim.run(&model, &magswim::linalg::Mat3::identity(53), &0.0, &settle, |_, _| {}).unwrap();
    let q = magswim::fixed_points::newton(&model, &q, 50).unwrap().q;
    let e3 = nalgebra::Vector3::new(q.0[0][2], q.0[1][2], q.0[2][2]);
    let v = m12n * m22.try_inverse().unwrap() * e3 * 0.05;
    let g = field_frame_velocity(&m12, &sim.d.moment, &model, &q);
    assert!((v.dot(&e3) - s.axial).abs() < 1e-10 * s.axial.abs().max(1e-6), "{} vs {}", v.dot(&e3), s.axial);
    assert!((g.0[2] - s.axial).abs() < 1e-12);
    assert!(s.axial.abs() > 1e-5, "a helix swims: {}", s.axial);
}

#[test]
fn speed_on_a_periodic_motion_does_not_depend_on_the_phase_or_the_samples() {
    let sw = Swimmer::paper_helix();
    let s = speed::speed(&sw, 0.3, 1.0).unwrap();
    assert_eq!(s.motion, "periodic");
    let t = s.period.unwrap();
    let sim = magswim::sim::Sim::f64(&sw, magswim::sim::Accuracy::Dop853 { tol: 1e-12 });
    let model = sim.model(0.3, 1.0).unwrap();
    let m12 = speed::m12(&sw).unwrap();
    let settle = magswim::measure::transient::inner_layer(&sim.d, 53);
    let r = sim.period(&model, &magswim::linalg::Mat3::identity(53), &magswim::period::PeriodOptions { transient: settle, periods: 2, max_time: 1e4 }).unwrap();
    // start a third of a period further along the orbit
    let q1 = sim.sample(&model, &r.q_at_closing, &0.0, &[t / 3.0]).unwrap().remove(0);
    let (g1, _) = speed::average_over_period(&sim, &model, &m12, &q1, t, 128).unwrap();
    assert!((g1.0[2] - s.axial).abs() < 1e-8 * s.axial.abs(), "{} vs {}", g1.0[2], s.axial);
    assert!(s.axial_range > 0.0);
}

#[test]
fn speed_needs_the_full_mobility() {
    let text = "name = \"rot\"\n[rotational_mobility]\nmatrix = [[0.05, 0.0, 0.0], [0.0, 0.05, -0.019], [0.0, -0.019, 1.0]]\n[moment]\nm = [0.0, 0.1736, 0.9848]\n";
    let sw = file::parse(text, "t").unwrap();
    assert!(matches!(speed::speed(&sw, 0.1, 1.0), Err(speed::SpeedError::NoTranslation(_))));
}

#[test]
#[ignore = "full-resolution helix study, a few minutes on 2 cores: cargo test --release --test suite stokes:: -- --ignored --nocapture"]
fn paper_helix_full_resolution_study() {
    let shape = paper_helix_shape();
    println!("Stokeslets  collocation  seconds  max rel. error (|D|>0.1)  max |Dij-Dji|");
    let mut last = f64::INFINITY;
    for n in [900, 1300, 1800, 2400] {
        let r = stokes::resistance(&shape, Some(n), None).unwrap();
        let (e, i, j) = worst_against_paper(&r.d);
        println!("{:>10}  {:>11}  {:>7.1}  {e:.3e} (D{i}{j})  {:.2e}", r.points, r.collocation_points, r.seconds.total(), r.max_entry_asymmetry);
        if n >= 1300 {
            assert!(e < PAPER_DRAG_RELATIVE);
        }
        assert!(r.max_entry_asymmetry < last);
        last = r.max_entry_asymmetry;
    }
    println!("LU of a 6000×6000 matrix: {:.2} s", stokes::mfs::lu_seconds(6000));
}

fn magswim(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_magswim")).args(args).output().unwrap()
}

#[test]
fn cli_swimmer_new_writes_a_valid_swimmer() {
    let out = magswim(&["swimmer", "new", "--helix", "r=0.2,pitch=1.0,length=3.0,rod-radius=0.08", "--moment", "0,0.5,1", "--points", "400", "--name", "cli-helix", "--out", "-"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    let sw = file::parse(&text, "stdout").unwrap();
    assert_eq!(sw.name, "cli-helix");
    assert!(sw.geometry.unwrap().discretisation.unwrap().contains("error estimate"));
    // a bad shape is a one-line error, exit status 2
    let bad = magswim(&["swimmer", "new", "--helix", "r=0.2,pitch=0.1,length=3.0,rod-radius=0.08", "--moment", "0,0,1", "--out", "-"]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("intersect"));
}

#[test]
fn cli_speed_prints_json() {
    let out = magswim(&["speed", "--a", "0.05", "--psi", "1.0", "--format", "json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["speed"]["motion"], "equilibrium");
    assert!(v["speed"]["axial"].as_f64().unwrap().is_finite());
}
