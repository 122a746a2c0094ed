//! Criterion benches of the integrators' hot paths on the paper swimmer's
//! (sysQ) at a = 10⁻³, ψ = 0.2: the Taylor-coefficient recurrence of
//! [`QColumnsTaylor`] (f64 at order 15, MPFR at 128 and 256 bits), one whole
//! Taylor step, one DOP853 step, and the right-hand sides.
//!
//! Run: `cargo bench --features bench --bench hot_paths` (add a filter, e.g.
//! `-- coefficients`; the feature `bench` adds criterion, which `cargo test`
//! does not build).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use magswim::dynamics::taylor_q::{QColumnsTaylor, QKernel};
use magswim::dynamics::{Form, Model, Params, QColumns, QuatForm};
use magswim::integrate::dop853::{Dop853, Dop853Options};
use magswim::integrate::taylor::{Taylor, TaylorOptions, TaylorSystem};
use magswim::integrate::{OdeSystem, Stepper};
use magswim::linalg::{Mat3, Vec3};
use magswim::real::{Mpfr, Real};
use magswim::swimmer::Swimmer;

const A: f64 = 1e-3;
const PSI: f64 = 0.2;

fn model<R: Real>(bits: u32) -> Model<R> {
    let sw = Swimmer::paper_helix();
    let d = sw.derived_at::<R>(bits).expect("paper swimmer at precision");
    Model::new(d.p, Params::from_f64(A, PSI, bits).expect("valid parameters"))
}

/// A generic orientation (not the start Q = I, where many entries vanish).
fn q0<R: Real>(bits: u32) -> Mat3<R> {
    Mat3::exp_so3(&Vec3::from_f64([0.3, -1.1, 0.6], bits))
}

fn bench_coefficients<R: QKernel>(c: &mut Criterion, label: &str, bits: u32, opts: TaylorOptions) {
    let m = model::<R>(bits);
    let sys = QColumnsTaylor::new(&m);
    let form = QColumns(m);
    let zero = R::from_f64(0.0, bits);
    let y = form.state(&zero, &q0(bits));
    let order = opts.order.unwrap_or_else(|| TaylorOptions::jorba_order_ln(opts.ln_tol));
    let mut coeffs = vec![zero.clone(); 6 * (order + 1)];
    let mut scratch = vec![zero.clone(); sys.scratch_len(order)];
    for (i, yi) in y.iter().enumerate() {
        coeffs[i * (order + 1)] = yi.clone();
    }
    c.bench_function(&format!("coefficients/{label} (order {order})"), |b| {
        b.iter(|| {
            sys.taylor_coefficients(&zero, order, black_box(&mut coeffs), &mut scratch);
        })
    });
}

fn bench_taylor_step<R: QKernel>(c: &mut Criterion, label: &str, bits: u32, opts: TaylorOptions) {
    let m = model::<R>(bits);
    let form = QColumns(m.clone());
    let zero = R::from_f64(0.0, bits);
    let y = form.state(&zero, &q0(bits));
    let far = R::from_f64(1e300, bits);
    c.bench_function(&format!("taylor step/{label}"), |b| {
        b.iter_batched_ref(
            || Taylor::new(QColumnsTaylor::new(&m), zero.clone(), &y, opts.clone()).expect("stepper"),
            |st| st.step(&far).expect("step"),
            criterion::BatchSize::SmallInput,
        )
    });
}

fn coefficients(c: &mut Criterion) {
    bench_coefficients::<f64>(c, "f64", 53, TaylorOptions::with_tol(1e-12));
    bench_coefficients::<Mpfr>(c, "mpfr128", 128, TaylorOptions::for_precision(128));
    bench_coefficients::<Mpfr>(c, "mpfr256", 256, TaylorOptions::for_precision(256));
}

fn taylor_steps(c: &mut Criterion) {
    bench_taylor_step::<f64>(c, "f64 tol 1e-12", 53, TaylorOptions::with_tol(1e-12));
    bench_taylor_step::<Mpfr>(c, "mpfr128", 128, TaylorOptions::for_precision(128));
    bench_taylor_step::<Mpfr>(c, "mpfr256", 256, TaylorOptions::for_precision(256));
}

fn dop853_steps(c: &mut Criterion) {
    let m = model::<f64>(53);
    let cols = QColumns(m.clone());
    let quat = QuatForm { model: m, corrected: true };
    let q = q0::<f64>(53);
    let yc = cols.state(&0.0, &q);
    let yq = quat.state(&0.0, &q);
    c.bench_function("dop853 step/QColumns tol 1e-12", |b| {
        b.iter_batched_ref(
            || Dop853::new(&cols, 0.0, &yc, Dop853Options::with_tol(1e-12)).expect("stepper"),
            |st| st.step(&1e300).expect("step"),
            criterion::BatchSize::SmallInput,
        )
    });
    c.bench_function("dop853 step/quaternion corrected tol 1e-12", |b| {
        b.iter_batched_ref(
            || Dop853::new(&quat, 0.0, &yq, Dop853Options::with_tol(1e-12)).expect("stepper"),
            |st| st.step(&1e300).expect("step"),
            criterion::BatchSize::SmallInput,
        )
    });
    let mut dy = vec![0.0; 6];
    c.bench_function("rhs/QColumns f64", |b| b.iter(|| cols.rhs(&0.0, black_box(&yc), &mut dy)));
    let mut dq = vec![0.0; 4];
    c.bench_function("rhs/quaternion corrected f64", |b| b.iter(|| quat.rhs(&0.0, black_box(&yq), &mut dq)));
}

criterion_group! {
    name = benches;
    config = Criterion::default().without_plots().sample_size(20).measurement_time(std::time::Duration::from_secs(3)).warm_up_time(std::time::Duration::from_secs(1));
    targets = coefficients, taylor_steps, dop853_steps
}
criterion_main!(benches);
