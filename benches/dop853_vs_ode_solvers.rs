//! Benchmark: magswim's DOP853 against the `ode_solvers` crate's
//! Dop853 on the same right-hand side.
//!
//! Problem: the corrected quaternion form of the paper swimmer
//! (`QuatForm { corrected: true }`, autonomous) at a = 10⁻³, ψ = 0.2, from
//! Q(0) = I over t ∈ [0, 2·10⁴], rtol = atol = 10⁻¹². Error: max-abs over
//! the nine entries of Q(q(2·10⁴)) against magswim's Taylor method at 320
//! bits (whose own error is estimated by the 256-bit run).
//!
//! Known peer defects, measured around: `ode_solvers`' Dop853 has its nodes
//! c₁₂, c₁₃ set to 0 instead of 1 (harmless on an autonomous system, wrong on
//! the non-autonomous lab-frame form, shown in the last rows), and its sparse
//! output is checked here against the dense one.
//!
//! Run: `cargo bench --features bench --bench dop853_vs_ode_solvers` (the
//! feature `bench` adds `ode_solvers`, which `cargo test` does not build).

mod common;

use std::cell::Cell;
use std::sync::atomic::{AtomicU64, Ordering};

use common::{A, PSI, T_END, fmt_secs, markdown_table, max_abs_diff_f64, model, reference, time_pair, time_runs};
use magswim::dynamics::{Form, LabForm, QColumns, QuatForm};
use magswim::integrate::dop853::{Dop853, Dop853Options};
use magswim::integrate::{Limits, OdeSystem, Stepper, integrate_to};
use magswim::linalg::Mat3;
use magswim::real::Mpfr;
use ode_solvers::{OutputType, SVector, System};

const TOL: f64 = 1e-12;
/// Grid of the dense-output comparison: output every T_END/GRID.
const GRID: usize = 1000;

/// An `ode_solvers` system that calls magswim's right-hand side.
struct Peer<'a, S, const N: usize> {
    form: &'a S,
    calls: Cell<u64>,
}

impl<S: OdeSystem<f64>, const N: usize> System<f64, SVector<f64, N>> for Peer<'_, S, N> {
    fn system(&self, t: f64, y: &SVector<f64, N>, dy: &mut SVector<f64, N>) {
        self.calls.set(self.calls.get() + 1);
        self.form.rhs(&t, y.as_slice(), dy.as_mut_slice());
    }
}

/// magswim's system with a call counter (for the check of the statistics,
/// not in the timed runs).
struct Counted<'a, S> {
    form: &'a S,
    calls: AtomicU64,
}

impl<S: OdeSystem<f64>> OdeSystem<f64> for Counted<'_, S> {
    fn dim(&self) -> usize {
        self.form.dim()
    }
    fn rhs(&self, t: &f64, y: &[f64], dy: &mut [f64]) {
        self.calls.fetch_add(1, Ordering::Relaxed);
        self.form.rhs(t, y, dy)
    }
}

struct Outcome {
    y_end: Vec<f64>,
    rhs: u64,
    accepted: u64,
    rejected: u64,
    counted: u64,
    /// max error at the grid points, where dense output is asked for
    grid_error: Option<f64>,
}

/// magswim's DOP853; with `grid`, dense output at every grid point.
fn run_ours<S: OdeSystem<f64>>(form: &S, y0: &[f64], grid: Option<&[f64]>, sink: &mut Vec<Vec<f64>>) -> Outcome {
    let counted = Counted { form, calls: AtomicU64::new(0) };
    let mut st = Dop853::new(&counted, 0.0, y0, Dop853Options::with_tol(TOL)).expect("valid start");
    let mut next = 0usize;
    let mut buf = vec![0.0; y0.len()];
    sink.clear();
    integrate_to(&mut st, &T_END, &Limits::default(), |s| {
        if let Some(g) = grid {
            while next < g.len() && g[next] <= *s.t() {
                s.dense(&g[next], &mut buf);
                sink.push(buf.clone());
                next += 1;
            }
        }
        std::ops::ControlFlow::Continue(())
    })
    .expect("the run completes");
    let stats = st.stats();
    Outcome {
        y_end: st.y().to_vec(),
        rhs: stats.rhs_evaluations,
        accepted: stats.accepted_steps,
        rejected: stats.rejected_steps,
        counted: counted.calls.load(Ordering::Relaxed),
        grid_error: None,
    }
}

fn ours_timed<S: OdeSystem<f64>>(form: &S, y0: &[f64], grid: Option<&[f64]>) -> Vec<f64> {
    let mut st = Dop853::new(form, 0.0, y0, Dop853Options::with_tol(TOL)).expect("valid start");
    let mut next = 0usize;
    let mut buf = vec![0.0; y0.len()];
    integrate_to(&mut st, &T_END, &Limits::default(), |s| {
        if let Some(g) = grid {
            while next < g.len() && g[next] <= *s.t() {
                s.dense(&g[next], &mut buf);
                next += 1;
            }
        }
        std::ops::ControlFlow::Continue(())
    })
    .expect("the run completes");
    st.y().to_vec()
}

/// `ode_solvers`' Dop853 with output at every step (sparse) or on the grid
/// (dense); Err: its error message.
fn run_peer<S: OdeSystem<f64>, const N: usize>(
    form: &S,
    y0: &[f64],
    out: OutputType,
) -> Result<(Outcome, Vec<f64>, Vec<Vec<f64>>), String> {
    let peer = Peer::<S, N> { form, calls: Cell::new(0) };
    let dx = T_END / GRID as f64;
    let mut st = ode_solvers::Dop853::new(peer, 0.0, T_END, dx, SVector::<f64, N>::from_column_slice(y0), TOL, TOL);
    st.set_output(out);
    let stats = st.integrate().map_err(|e| e.to_string())?;
    let xs = st.x_out().clone();
    let ys: Vec<Vec<f64>> = st.y_out().iter().map(|v| v.as_slice().to_vec()).collect();
    let last = ys.last().ok_or("no output")?.clone();
    let outcome = Outcome {
        y_end: last,
        rhs: u64::from(stats.num_eval),
        accepted: u64::from(stats.accepted_steps),
        rejected: u64::from(stats.rejected_steps),
        counted: 0,
        grid_error: None,
    };
    Ok((outcome, xs, ys))
}

fn peer_timed<S: OdeSystem<f64>, const N: usize>(form: &S, y0: &[f64], out: OutputType) -> usize {
    let peer = Peer::<S, N> { form, calls: Cell::new(0) };
    let mut st =
        ode_solvers::Dop853::new(peer, 0.0, T_END, T_END / GRID as f64, SVector::<f64, N>::from_column_slice(y0), TOL, TOL);
    st.set_output(out);
    let _ = st.integrate().expect("the peer completes");
    st.y_out().len()
}

fn main() {
    let filter: Vec<String> = std::env::args().skip(1).filter(|a| !a.starts_with('-')).collect();
    if !filter.is_empty() && !filter.iter().any(|f| "dop853_vs_ode_solvers".contains(f.as_str())) {
        return;
    }
    println!("# DOP853: magswim vs ode_solvers\n");
    println!(
        "Corrected quaternion form of the paper swimmer, a = {A}, ψ = {PSI}, Q(0) = I, t ∈ [0, {T_END:e}], rtol = atol = {TOL:e}."
    );
    let t0 = std::time::Instant::now();
    let (q_ref, ref_err) = reference(T_END);
    println!(
        "Reference: magswim Taylor at {} bits ({:.1} s); its difference from the {}-bit run: {ref_err:.1e}.\n",
        common::REF_BITS,
        t0.elapsed().as_secs_f64(),
        common::CHECK_BITS
    );
    // reference on the grid (for the dense-output rows), by sampling the 320-bit run
    let grid: Vec<f64> = (1..=GRID).map(|i| T_END * i as f64 / GRID as f64).collect();
    let sim = magswim::sim::Sim::<Mpfr>::new(
        &magswim::swimmer::Swimmer::paper_helix(),
        magswim::sim::Accuracy::Mpfr { bits: common::CHECK_BITS },
    )
    .expect("paper swimmer");
    let m_mp = sim.model(A, PSI).expect("valid parameters");
    let times_mp: Vec<Mpfr> = grid.iter().map(|&t| sim.num(t)).collect();
    let q_grid = sim.sample(&m_mp, &Mat3::identity(common::CHECK_BITS), &sim.num(0.0), &times_mp).expect("reference samples");

    let m = model::<f64>(53);
    let quat = QuatForm { model: m.clone(), corrected: true };
    let y0 = quat.state(&0.0, &Mat3::identity(53));
    let err_of = |y: &[f64]| max_abs_diff_f64(&quat.rotation(&0.0, y), &q_ref);
    let grid_err = |ys: &[Vec<f64>]| -> f64 {
        ys.iter().zip(&q_grid).map(|(y, q)| max_abs_diff_f64(&quat.rotation(&0.0, y), q)).fold(0.0, f64::max)
    };

    let runs = 200;
    let budget = 20.0;
    let mut rows = Vec::new();
    let mut sink = Vec::new();
    let mut push = |name: &str, o: &Outcome, t: common::Timing, note: String| {
        rows.push(vec![
            name.to_string(),
            o.rhs.to_string(),
            format!("{} / {}", o.accepted, o.rejected),
            fmt_secs(t.best),
            fmt_secs(t.median),
            format!("{:.2e}", err_of(&o.y_end)),
            o.grid_error.map_or("—".into(), |e| format!("{e:.2e}")),
            note,
        ]);
    };

    // every step, no dense output
    let ours = run_ours(&quat, &y0, None, &mut sink);
    assert_eq!(ours.counted, ours.rhs, "magswim's RHS count is exact");
    let (peer, xs, ys_sparse) = run_peer::<_, 4>(&quat, &y0, OutputType::Sparse).expect("the peer completes");
    let (t_ours, t_peer) = time_pair(
        runs,
        budget,
        || {
            std::hint::black_box(ours_timed(&quat, &y0, None));
        },
        || {
            std::hint::black_box(peer_timed::<_, 4>(&quat, &y0, OutputType::Sparse));
        },
    );
    push("magswim Dop853, every step", &ours, t_ours, "no dense output: 12 RHS per step".into());
    let sparse_note = format!("sparse output ({} states at {} step times)", ys_sparse.len(), xs.len());
    push("ode_solvers Dop853, sparse (every step)", &peer, t_peer, sparse_note);

    // dense output on a grid of GRID points
    let mut ours_d = run_ours(&quat, &y0, Some(&grid), &mut sink);
    ours_d.grid_error = Some(grid_err(&sink));
    let (mut peer_d, xs_d, ys_d) = run_peer::<_, 4>(&quat, &y0, OutputType::Dense).expect("the peer completes");
    // ode_solvers' dense output starts with t = 0
    let on_grid: Vec<Vec<f64>> = xs_d.iter().zip(&ys_d).filter(|(x, _)| **x > 0.0).map(|(_, y)| y.clone()).collect();
    peer_d.grid_error = (on_grid.len() == GRID).then(|| grid_err(&on_grid));
    let (t_ours_d, t_peer_d) = time_pair(
        runs,
        budget,
        || {
            std::hint::black_box(ours_timed(&quat, &y0, Some(&grid)));
        },
        || {
            std::hint::black_box(peer_timed::<_, 4>(&quat, &y0, OutputType::Dense));
        },
    );
    push("magswim Dop853, dense on grid", &ours_d, t_ours_d, format!("{GRID} points; 3 extra stages only in steps with a point"));
    push("ode_solvers Dop853, dense on grid", &peer_d, t_peer_d, format!("{} points; 3 extra stages every step", on_grid.len()));

    let header = ["integrator", "RHS evals", "steps acc / rej", "best", "median", "error Q(T)", "max error on grid", "note"];
    println!("{}", markdown_table(&header, &rows));

    // the sparse output against the step ends of our own run (same algorithm,
    // same steps): where does it go wrong, if it does?
    let mut st = Dop853::new(&quat, 0.0, &y0, Dop853Options::with_tol(TOL)).expect("valid start");
    let mut ours_steps: Vec<(f64, Vec<f64>)> = vec![(0.0, y0.clone())];
    integrate_to(&mut st, &T_END, &Limits::default(), |s| {
        ours_steps.push((*s.t(), s.y().to_vec()));
        std::ops::ControlFlow::Continue(())
    })
    .expect("the run completes");
    let same_steps = ours_steps.len() == xs.len() && ours_steps.iter().zip(&xs).all(|((t, _), x)| (t - x).abs() <= 1e-9 * t.abs().max(1.0));
    let worst_dt = ours_steps.iter().zip(&xs).map(|((t, _), x)| (t - x).abs()).fold(0.0, f64::max);
    let worst_sparse = ours_steps.iter().zip(&ys_sparse).map(|((_, a), b)| a.iter().zip(b).map(|(u, v)| (u - v).abs()).fold(0.0, f64::max)).fold(0.0, f64::max);
    println!(
        "ode_solvers sparse output: {} states (ours: {}); step times {} ours (largest difference {worst_dt:.2e}); largest difference from our step-end states: {worst_sparse:.2e}.",
        ys_sparse.len(),
        ours_steps.len(),
        if same_steps { "identical to" } else { "differ from" }
    );
    let sparse_vs_dense = ys_sparse.last().zip(ys_d.last()).map(|(a, b)| a.iter().zip(b).map(|(u, v)| (u - v).abs()).fold(0.0, f64::max));
    println!("ode_solvers: last sparse state vs last dense state: {:.2e}.\n", sparse_vs_dense.unwrap_or(f64::NAN));

    // the c₁₂ = c₁₃ = 0 defect on the non-autonomous lab-frame form
    let lab = LabForm(m.clone());
    let y0l = lab.state(&0.0, &Mat3::identity(53));
    let ours_l = run_ours(&lab, &y0l, None, &mut sink);
    let peer_l = run_peer::<_, 9>(&lab, &y0l, OutputType::Sparse);
    let err_l = |y: &[f64]| max_abs_diff_f64(&lab.rotation(&T_END, y), &q_ref);
    println!("Non-autonomous lab-frame form (syses), same tolerance (error of Q(T)):\n");
    let peer_row = match &peer_l {
        Ok((o, _, _)) => vec![o.rhs.to_string(), format!("{:.2e}", err_l(&o.y_end))],
        Err(e) => vec!["—".to_string(), format!("failed: {e}")],
    };
    let rows_l = vec![
        vec!["magswim Dop853".to_string(), ours_l.rhs.to_string(), format!("{:.2e}", err_l(&ours_l.y_end))],
        [vec!["ode_solvers Dop853 (c₁₂ = c₁₃ = 0)".to_string()], peer_row].concat(),
    ];
    println!("{}", markdown_table(&["integrator", "RHS evals", "error Q(T)"], &rows_l));

    // the same problem on the columns of (sysQ), for scale
    let cols = QColumns(m);
    let y0c = cols.state(&0.0, &Mat3::identity(53));
    let ours_c = run_ours(&cols, &y0c, None, &mut sink);
    let t_c = time_runs(runs, budget, || {
        std::hint::black_box(ours_timed(&cols, &y0c, None));
    });
    println!(
        "For scale, magswim Dop853 on (sysQ) columns: {} RHS, {} / {} steps, {} best, error {:.2e}.",
        ours_c.rhs,
        ours_c.accepted,
        ours_c.rejected,
        fmt_secs(t_c.best),
        max_abs_diff_f64(&cols.rotation(&T_END, &ours_c.y_end), &q_ref)
    );
}
