//! Side-by-side benchmark: magswim's Taylor method (f64, 128, 256
//! bits) and DOP853 against heyoka (f64 and MPFR, LLVM JIT) and mpmath's
//! `odefun`, on the paper swimmer's (sysQ) at a = 10⁻³, ψ = 0.2 from
//! Q(0) = I over t ∈ [0, 2·10⁴] (mpmath: [0, 10]).
//!
//! One command runs everything and prints one table:
//!
//! ```text
//! cargo bench --bench peers            # full (about a minute)
//! cargo bench --bench peers -- --quick # fewer repetitions, no 320-bit heyoka, no mpmath
//! ```
//!
//! The Rust side times magswim, computes the reference (magswim's Taylor at
//! 320 bits, checked against its 256-bit run and against heyoka at 320 bits),
//! writes the problem at each precision (a, sin ψ, cos ψ and magswim's P, to
//! the last bit) to `target/peers/params.json`, runs
//! `python3 benches/peers/run_peers.py` for the peers, and computes every
//! error at 320 bits. A missing Python, heyoka or mpmath is reported and
//! skipped.
//!
//! What each integrates: magswim's Taylor integrates (sysQ) on its first and
//! third columns (6 components, 12 Cauchy products per order, Q e₂ = Q e₃ ×
//! Q e₁); heyoka and mpmath the full 9-component (sysQ) (18 products per
//! order), the peers' problem statement, and heyoka also the same 6
//! columns as magswim (rows "…, 6 components": the like-for-like
//! comparison). DOP853 integrates the same 6 columns. Error: max-abs over
//! the nine entries of Q(T).

mod common;

use std::collections::BTreeMap;
use std::process::Command;

use common::{A, PSI, REF_BITS, T_END, fmt_secs, markdown_table, max_abs_diff, max_abs_diff_f64, model, taylor_mpfr, time_runs};
use magswim::dynamics::taylor_q::{F64Kernel, QColumnsTaylor};
use magswim::dynamics::{Form, QColumns};
use magswim::integrate::dop853::{Dop853, Dop853Options};
use magswim::integrate::taylor::{Taylor, TaylorOptions, TaylorSystem};
use magswim::integrate::{Limits, Stepper, integrate_to};
use magswim::linalg::Mat3;
use magswim::real::{Mpfr, Real};
use serde_json::{Value, json};

/// The short span of the mpmath comparison.
const T_SHORT: f64 = 10.0;
/// mpmath's working digits (its precision is 103 bits).
const MPMATH_DPS: u32 = 30;
const MPMATH_BITS: u32 = 103;

struct Row {
    name: String,
    integrates: String,
    precision: String,
    tol: String,
    order: String,
    steps: String,
    seconds: Option<f64>,
    error: Option<f64>,
    note: String,
}

impl Row {
    fn cells(&self) -> Vec<String> {
        vec![
            self.name.clone(),
            self.integrates.clone(),
            self.precision.clone(),
            self.tol.clone(),
            self.order.clone(),
            self.steps.clone(),
            self.seconds.map_or("—".into(), fmt_secs),
            self.error.map_or("—".into(), |e| format!("{e:.1e}")),
            self.note.clone(),
        ]
    }
}

/// `x` as a decimal string that rounds back to the same value at its precision.
fn exact_decimal(x: &Mpfr) -> String {
    let digits = (f64::from(x.prec()) * std::f64::consts::LOG10_2).ceil() as usize + 3;
    x.0.to_string_radix(10, Some(digits))
}

/// The problem at `bits` as the peers receive it.
fn problem_json(bits: u32) -> Value {
    if bits == 53 {
        let m = model::<f64>(53);
        let p: Vec<Vec<String>> = m.p.0.iter().map(|r| r.iter().map(|x| format!("{x:?}")).collect()).collect();
        let pr = &m.params;
        return json!({"a": format!("{:?}", pr.a), "sin_psi": format!("{:?}", pr.sin_psi), "cos_psi": format!("{:?}", pr.cos_psi), "p": p});
    }
    let m = model::<Mpfr>(bits);
    let p: Vec<Vec<String>> = m.p.0.iter().map(|r| r.iter().map(exact_decimal).collect()).collect();
    let pr = &m.params;
    json!({"a": exact_decimal(&pr.a), "sin_psi": exact_decimal(&pr.sin_psi), "cos_psi": exact_decimal(&pr.cos_psi), "p": p})
}

/// Parses nine decimal strings (row-major) at `bits`.
fn parse_q(v: &Value, bits: u32) -> Option<Mat3<Mpfr>> {
    let xs: Vec<Mpfr> = v.as_array()?.iter().map(|s| Mpfr::parse_decimal(s.as_str()?, bits)).collect::<Option<_>>()?;
    (xs.len() == 9).then(|| Mat3([[xs[0].clone(), xs[1].clone(), xs[2].clone()], [xs[3].clone(), xs[4].clone(), xs[5].clone()], [xs[6].clone(), xs[7].clone(), xs[8].clone()]]))
}

/// (sysQ) on its columns with the f64 Taylor kernel's pulp build.
struct PulpColumns(QColumnsTaylor<f64>);

impl TaylorSystem<f64> for PulpColumns {
    fn dim(&self) -> usize {
        self.0.dim()
    }
    fn scratch_len(&self, order: usize) -> usize {
        self.0.scratch_len(order)
    }
    fn taylor_coefficients(&self, _t0: &f64, order: usize, c: &mut [f64], scratch: &mut [f64]) {
        self.0.coefficients_f64_with(F64Kernel::Pulp, order, c, scratch)
    }
}

/// The f64 Taylor integration of the benchmark, from `y0` to `T_END`.
fn taylor_f64<S: TaylorSystem<f64>>(sys: S, y0: &[f64]) -> Taylor<f64, S> {
    let mut st = Taylor::new(sys, 0.0, y0, TaylorOptions::with_tol(1e-12)).expect("valid start");
    integrate_to(&mut st, &T_END, &Limits::default(), |_| std::ops::ControlFlow::Continue(())).expect("completes");
    st
}

fn magswim_f64(runs: usize, budget: f64, rows: &mut Vec<Row>, q_ref: &Mat3<Mpfr>) {
    let m = model::<f64>(53);
    let cols = QColumns(m.clone());
    let y0 = cols.state(&0.0, &Mat3::identity(53));
    // the default kernel (intrinsics), then the same integration with the
    // kernel's pulp build (safe SIMD), which must agree bitwise
    let st = taylor_f64(QColumnsTaylor::new(&m), &y0);
    let sp = taylor_f64(PulpColumns(QColumnsTaylor::new(&m)), &y0);
    assert!(sp.y().iter().zip(st.y()).all(|(x, y)| x.to_bits() == y.to_bits()), "the pulp and intrinsics kernels integrate bitwise alike");
    let row = |name: &str, what: &str, st: &dyn Stepper<f64>, order: usize, t: common::Timing| Row {
        name: name.into(),
        integrates: "sysQ, columns 1, 3 (6)".into(),
        precision: "f64".into(),
        tol: "1e-12".into(),
        order: order.to_string(),
        steps: st.stats().accepted_steps.to_string(),
        seconds: Some(t.best),
        error: Some(max_abs_diff_f64(&cols.rotation(&T_END, st.y()), q_ref)),
        note: format!("{what}best of {}, median {}", t.runs, fmt_secs(t.median)),
    };
    let t = time_runs(runs, budget, || {
        std::hint::black_box(taylor_f64(QColumnsTaylor::new(&m), &y0).y()[0]);
    });
    rows.push(row("magswim Taylor f64", "", &st, st.order(), t));
    let t = time_runs(runs, budget, || {
        std::hint::black_box(taylor_f64(PulpColumns(QColumnsTaylor::new(&m)), &y0).y()[0]);
    });
    rows.push(row("magswim Taylor f64, pulp kernel", "safe SIMD (pulp, run-time dispatch), bitwise equal to the row above; ", &sp, sp.order(), t));
    let run_dop = || {
        let mut st = Dop853::new(&cols, 0.0, &y0, Dop853Options::with_tol(1e-12)).expect("valid start");
        integrate_to(&mut st, &T_END, &Limits::default(), |_| std::ops::ControlFlow::Continue(())).expect("completes");
        st
    };
    let st = run_dop();
    let t = time_runs(runs, budget, || {
        std::hint::black_box(run_dop().y()[0]);
    });
    let s = st.stats();
    rows.push(Row {
        name: "magswim DOP853".into(),
        integrates: "sysQ, columns 1, 3 (6)".into(),
        precision: "f64".into(),
        tol: "1e-12".into(),
        order: "8".into(),
        steps: format!("{} (+{} rejected)", s.accepted_steps, s.rejected_steps),
        seconds: Some(t.best),
        error: Some(max_abs_diff_f64(&cols.rotation(&T_END, st.y()), q_ref)),
        note: format!("{} RHS; best of {}, median {}", s.rhs_evaluations, t.runs, fmt_secs(t.median)),
    });
}

fn magswim_mpfr(bits: u32, t_end: f64, runs: usize, budget: f64, q_ref: &Mat3<Mpfr>) -> Row {
    let (q, stats) = taylor_mpfr(bits, t_end);
    let t = time_runs(runs, budget, || {
        std::hint::black_box(taylor_mpfr(bits, t_end));
    });
    let order = TaylorOptions::jorba_order_ln(TaylorOptions::for_precision(bits).ln_tol);
    Row {
        name: format!("magswim Taylor {bits} bits"),
        integrates: "sysQ, columns 1, 3 (6)".into(),
        precision: format!("{bits} bits"),
        tol: format!("{:.1e}", TaylorOptions::for_precision(bits).tol()),
        order: order.to_string(),
        steps: stats.accepted_steps.to_string(),
        seconds: Some(t.best),
        error: Some(max_abs_diff(&q, q_ref)),
        note: format!("t ≤ {t_end}; best of {}, median {} (set-up of P at {bits} bits included)", t.runs, fmt_secs(t.median)),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let filter: Vec<&String> = args.iter().filter(|a| !a.starts_with('-')).collect();
    if !filter.is_empty() && !filter.iter().any(|f| "peers".contains(f.as_str())) {
        return;
    }
    let quick = args.iter().any(|a| a == "--quick");
    let (runs_f64, runs_mp, budget) = if quick { (20, 1, 5.0) } else { (200, 3, 30.0) };

    println!("# magswim vs heyoka and mpmath\n");
    println!("Paper swimmer, (sysQ) at a = {A}, ψ = {PSI}, Q(0) = I, t ∈ [0, {T_END:e}] (mpmath: [0, {T_SHORT}]).");
    let t0 = std::time::Instant::now();
    let (q_ref, _) = taylor_mpfr(REF_BITS, T_END);
    let (q_ref_short, _) = taylor_mpfr(REF_BITS, T_SHORT);
    println!("Reference: magswim Taylor at {REF_BITS} bits ({}).", fmt_secs(t0.elapsed().as_secs_f64()));

    let mut rows = Vec::new();
    magswim_f64(runs_f64, budget, &mut rows, &q_ref);
    let mut mp_rows = BTreeMap::new();
    for bits in [128u32, 256] {
        mp_rows.insert(bits, magswim_mpfr(bits, T_END, runs_mp, budget, &q_ref));
    }
    let short = magswim_mpfr(MPMATH_BITS, T_SHORT, runs_mp.max(3), budget, &q_ref_short);
    let check_256 = mp_rows[&256].error.unwrap_or(f64::NAN);

    // the peers
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let out_dir = dir.join("target").join("peers");
    let _ = std::fs::create_dir_all(&out_dir);
    let params_path = out_dir.join("params.json");
    let results_path = out_dir.join("results.jsonl");
    let mut problems = serde_json::Map::new();
    for bits in [53u32, MPMATH_BITS, 128, 256, REF_BITS] {
        problems.insert(bits.to_string(), problem_json(bits));
    }
    let params = json!({"a": A, "psi": PSI, "t_end": T_END, "t_short": T_SHORT, "problems": problems});
    let _ = std::fs::write(&params_path, serde_json::to_string_pretty(&params).unwrap_or_default());
    let script = dir.join("benches").join("peers").join("run_peers.py");
    let mut cmd = Command::new("python3");
    cmd.arg(&script)
        .arg("--params")
        .arg(&params_path)
        .arg("--out")
        .arg(&results_path)
        .arg("--bits")
        .arg("128,256")
        .arg("--repeat")
        .arg(runs_f64.to_string())
        .arg("--repeat-mp")
        .arg(runs_mp.to_string())
        .arg("--mpmath-dps")
        .arg(MPMATH_DPS.to_string());
    if quick {
        cmd.arg("--no-mpmath");
    } else {
        cmd.arg("--ref-bits").arg(REF_BITS.to_string());
    }
    println!("Running the peers: python3 {} …", script.display());
    let peers: Vec<Value> = match cmd.status() {
        Ok(st) if st.success() => std::fs::read_to_string(&results_path)
            .unwrap_or_default()
            .lines()
            .filter_map(|l| serde_json::from_str(l).ok())
            .collect(),
        Ok(st) => {
            println!("(the peer script failed: {st}; peers skipped)");
            Vec::new()
        }
        Err(e) => {
            println!("(python3 not runnable: {e}; peers skipped)");
            Vec::new()
        }
    };

    let mut notes = Vec::new();
    let mut peer_rows: BTreeMap<String, Row> = BTreeMap::new();
    let mut heyoka_ref: Option<Mat3<Mpfr>> = None;
    for p in &peers {
        let name = p["name"].as_str().unwrap_or("?").to_string();
        if let Some(reason) = p["skipped"].as_str() {
            notes.push(format!("{name}: skipped — {reason}"));
            continue;
        }
        if let Some(d) = p.get("p_max_diff_mpmath_vs_magswim") {
            notes.push(format!("{name}: P from mpmath (the swimmer file's decimals) vs magswim's P: {d}"));
            continue;
        }
        let bits = p["bits"].as_u64().unwrap_or(0) as u32;
        let t_end = p["t_end"].as_f64().unwrap_or(T_END);
        let q = parse_q(&p["q"], REF_BITS);
        if bits == REF_BITS {
            heyoka_ref = q;
            continue;
        }
        let reference = if (t_end - T_SHORT).abs() < 1e-9 { &q_ref_short } else { &q_ref };
        let error = q.as_ref().map(|q| max_abs_diff(q, reference));
        let compile = p["compile_seconds"].as_f64().map(|c| format!("compile {} excluded; ", fmt_secs(c))).unwrap_or_default();
        peer_rows.insert(
            name.clone(),
            Row {
                name: name.clone(),
                integrates: p["integrates"].as_str().unwrap_or("").into(),
                precision: if bits == 53 { "f64".into() } else { format!("{bits} bits") },
                tol: p["tol"].as_f64().map_or("—".into(), |t| format!("{t:.1e}")),
                order: p["order"].as_u64().map_or("—".into(), |o| o.to_string()),
                steps: p["steps"].as_u64().map_or("—".into(), |s| s.to_string()),
                seconds: p["seconds"].as_f64(),
                error,
                note: format!("{compile}t ≤ {t_end}"),
            },
        );
    }

    // one table, pairs side by side
    let mut table = Vec::new();
    let take = |rows: &mut BTreeMap<String, Row>, key: &str| rows.remove(key);
    if let Some(r) = take(&mut peer_rows, "heyoka f64") {
        table.push(r);
    }
    if let Some(r) = take(&mut peer_rows, "heyoka f64, 6 components") {
        table.push(r);
    }
    table.extend(rows);
    for bits in [128u32, 256] {
        if let Some(r) = take(&mut peer_rows, &format!("heyoka mpfr {bits}")) {
            table.push(r);
        }
        if let Some(r) = take(&mut peer_rows, &format!("heyoka mpfr {bits}, 6 components")) {
            table.push(r);
        }
        if let Some(r) = mp_rows.remove(&bits) {
            table.push(r);
        }
    }
    if let Some(r) = take(&mut peer_rows, &format!("mpmath odefun {MPMATH_DPS} digits")) {
        table.push(r);
    }
    table.push(short);
    table.extend(peer_rows.into_values());

    let header = ["integrator", "integrates", "precision", "tol", "order", "steps", "time", "error Q(T)", "note"];
    let cells: Vec<Vec<String>> = table.iter().map(Row::cells).collect();
    let md = markdown_table(&header, &cells);
    println!("\n{md}");

    // speed ratios
    let secs = |name: &str| table.iter().find(|r| r.name == name).and_then(|r| r.seconds);
    let mut ratios = Vec::new();
    for (ours, theirs) in [
        ("magswim Taylor f64".to_string(), "heyoka f64".to_string()),
        ("magswim Taylor f64".into(), "heyoka f64, 6 components".into()),
        ("magswim Taylor 128 bits".into(), "heyoka mpfr 128".into()),
        ("magswim Taylor 128 bits".into(), "heyoka mpfr 128, 6 components".into()),
        ("magswim Taylor 256 bits".into(), "heyoka mpfr 256".into()),
        ("magswim Taylor 256 bits".into(), "heyoka mpfr 256, 6 components".into()),
        (format!("magswim Taylor {MPMATH_BITS} bits"), format!("mpmath odefun {MPMATH_DPS} digits")),
    ] {
        if let (Some(a), Some(b)) = (secs(&ours), secs(&theirs)) {
            ratios.push(format!("{theirs} / {ours}: {:.1}×", b / a));
        }
    }
    if !ratios.is_empty() {
        println!("Time ratios (peer / magswim): {}.", ratios.join("; "));
    }
    println!("Reference check: magswim 256 bits vs the {REF_BITS}-bit reference: {check_256:.1e}.");
    if let Some(h) = &heyoka_ref {
        println!("Reference check: heyoka at {REF_BITS} bits vs magswim at {REF_BITS} bits: {:.1e}.", max_abs_diff(h, &q_ref));
    }
    for n in &notes {
        println!("{n}");
    }
    let _ = std::fs::write(out_dir.join("table.md"), &md);
    println!("\n(table also in {})", out_dir.join("table.md").display());
}
