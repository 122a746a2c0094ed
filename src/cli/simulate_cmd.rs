//! `magswim simulate`: Q(T) from Q(0) = I (or `--q0`), every digit shown
//! confirmed by a second, more accurate integration.

use anyhow::{Context, bail};
use serde_json::json;

use magswim::dynamics::{Model, rotation_to_quat};
use magswim::integrate::Limits;
use magswim::linalg::Mat3;
use magswim::real::{Mpfr, Real};
use magswim::sim::{Accuracy, Sim, SimReal};
use magswim::swimmer::Swimmer;

use super::args::{Budget, Format, PointArgs, SwimmerArg};

/// Arguments of `simulate`.
#[derive(clap::Args, Debug)]
pub struct SimulateArgs {
    /// The point (a, ψ).
    #[command(flatten)]
    pub point: PointArgs,
    /// Final time.
    #[arg(long, allow_hyphen_values = true)]
    pub t: String,
    /// Initial rotation: 9 numbers (row-major) or a quaternion (q₁,q₂,q₃,q₄), comma-separated.
    #[arg(long, allow_hyphen_values = true)]
    pub q0: Option<String>,
    /// Working precision in bits.
    #[arg(long)]
    pub precision: Option<u32>,
    /// The swimmer.
    #[command(flatten)]
    pub swimmer: SwimmerArg,
    /// The integration budget.
    #[command(flatten)]
    pub budget: Budget,
    /// Output format.
    #[arg(long, value_enum, default_value = "table")]
    pub format: Format,
}

fn parse_q0<R: Real>(text: &str, bits: u32) -> anyhow::Result<Mat3<R>> {
    Ok(magswim::parse::rotation::<R>(text, bits)?)
}

fn simulate_at<R: SimReal>(
    sw: &Swimmer,
    a: &str,
    psi: &str,
    t: &str,
    q0: Option<&str>,
    acc: Accuracy,
    lim: &Limits,
) -> anyhow::Result<(Mat3<R>, magswim::integrate::Stats)> {
    let bits = acc.bits();
    let mut sim = Sim::<R>::new(sw, acc)?;
    sim.limits = lim.clone();
    let params = magswim::parse::params::<R>(a, psi, bits)?;
    let t_end = R::parse_decimal(t, bits).with_context(|| format!("--t {t:?} is not a finite number"))?;
    if t_end < R::from_f64(0.0, bits) {
        bail!("--t must be ≥ 0");
    }
    let q0 = match q0 {
        Some(s) => parse_q0::<R>(s, bits)?,
        None => Mat3::identity(bits),
    };
    let model = Model::new(sim.d.p.clone(), params);
    let mut stats = magswim::integrate::Stats::default();
    let q = sim.run(&model, &q0, &R::from_f64(0.0, bits), &t_end, |s, _| stats = s.stats())?;
    Ok((q, stats))
}

/// Runs `simulate`.
pub fn run(args: SimulateArgs) -> anyhow::Result<i32> {
    let lim = args.budget.install()?;
    let (a, psi, t, q0) = (args.point.a.text(), args.point.psi.text(), args.t.as_str(), args.q0.as_deref());
    let (precision, format) = (args.precision, args.format);
    let sw = args.swimmer.load()?;
    let pb = super::progress::spinner(format!("Q({t}) at a = {a}, ψ = {psi}, and again more accurately to confirm the digits"));
    let (entries, err, stats, method, q_f64) = match super::args::precision(precision)? {
        None => {
            let acc = Accuracy::Dop853 { tol: 1e-13 };
            let (q, stats) = simulate_at::<f64>(&sw, a, psi, t, q0, acc, &lim)?;
            let (qr, _) = simulate_at::<f64>(&sw, a, psi, t, q0, Accuracy::TaylorF64 { tol: 1e-15 }, &lim)?;
            let err = q.sub(&qr).max_abs();
            let digits = magswim::sim::correct_digits(err, 53);
            (fixed(&q, digits), err, stats, acc.label(), q.to_f64())
        }
        Some(bits) => {
            let acc = Accuracy::Mpfr { bits };
            let (q, stats) = simulate_at::<Mpfr>(&sw, a, psi, t, q0, acc, &lim)?;
            let (qr, _) = simulate_at::<Mpfr>(&sw, a, psi, t, q0, Accuracy::Mpfr { bits: bits + 64 }, &lim)?;
            let qr = Mat3(qr.0.map(|r| r.map(|x| Mpfr(rug::Float::with_val(bits + 64, &x.0)))));
            let mut err = 0.0f64;
            for i in 0..3 {
                for j in 0..3 {
                    let d = Mpfr(rug::Float::with_val(bits + 64, &q.0[i][j].0)) - &qr.0[i][j];
                    err = err.max(d.abs().to_f64());
                }
            }
            let digits = magswim::sim::correct_digits(err, bits);
            (fixed(&q, digits), err, stats, acc.label(), q.to_f64())
        }
    };
    pb.finish_and_clear();
    match format {
        Format::Json => {
            let v = json!({
                "Q": entries,
                "error_estimate": err,
                "quaternion": rotation_to_quat(&Mat3(q_f64)),
                "rhs_evaluations": stats.rhs_evaluations,
                "accepted_steps": stats.accepted_steps,
                "rejected_steps": stats.rejected_steps,
                "method": method,
                "swimmer": sw.name,
            });
            println!("{}", serde_json::to_string_pretty(&v)?);
        }
        _ => {
            println!("Q(t = {t}) ({method}; every digit shown survives recomputation, error ≤ {err:.1e}):");
            for row in &entries {
                println!("  [{}]", row.join(", "));
            }
            println!("rhs evaluations {}, accepted steps {}, rejected steps {}", stats.rhs_evaluations, stats.accepted_steps, stats.rejected_steps);
        }
    }
    Ok(0)
}

/// Entries written with `places` decimal places (all believed correct).
fn fixed<R: Real>(q: &Mat3<R>, places: usize) -> Vec<Vec<String>> {
    q.0.iter()
        .map(|row| {
            row.iter()
                .map(|x| {
                    let v = x.to_f64();
                    let lead = if v == 0.0 { 1 } else { (v.abs().log10().floor() as i64 + 1).max(-(places as i64)) };
                    let sig = (places as i64 + lead).max(1) as usize;
                    x.to_decimal(sig)
                })
                .collect()
        })
        .collect()
}
