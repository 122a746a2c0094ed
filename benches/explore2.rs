use magswim::dynamics::taylor_q::QColumnsTaylor;
use magswim::dynamics::{Form, Model, Params, QColumns};
use magswim::integrate::taylor::TaylorSystem;
use magswim::linalg::{Mat3, Vec3};
use magswim::real::{Mpfr, Real};
use magswim::swimmer::Swimmer;
use std::time::Instant;

fn ab<R: Real>(bits: u32, order: usize, reps: usize) {
    let s = Swimmer::paper_helix();
    let d = s.derived_at::<R>(bits).unwrap();
    let m = Model::new(d.p, Params::<R>::from_f64(1e-3, 0.2, bits).unwrap());
    let sys = QColumnsTaylor::new(&m);
    let q = Mat3::<R>::exp_so3(&Vec3::from_f64([0.3, -1.1, 0.6], bits));
    let zero = R::from_f64(0.0, bits);
    let y = QColumns(m.clone()).state(&zero, &q);
    let mut a = vec![zero.clone(); 6 * (order + 1)];
    for i in 0..6 { a[i * (order + 1)] = y[i].clone(); }
    let mut sc = vec![zero.clone(); sys.scratch_len(order).max(9 * (order + 1) + 3)];
    let (mut tg, mut ts) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..30 {
        let t0 = Instant::now();
        for _ in 0..reps { sys.coefficients_generic(order, &mut a, &mut sc); }
        tg = tg.min(t0.elapsed().as_secs_f64() / reps as f64);
        let t0 = Instant::now();
        for _ in 0..reps { sys.taylor_coefficients(&zero, order, &mut a, &mut sc); }
        ts = ts.min(t0.elapsed().as_secs_f64() / reps as f64);
    }
    println!("{bits} bits order {order}: generic {:.3} µs, specialised {:.3} µs, ratio {:.2}", tg * 1e6, ts * 1e6, tg / ts);
}

fn main() {
    ab::<f64>(53, 15, 2000);
    ab::<Mpfr>(128, 44, 20);
    ab::<Mpfr>(256, 88, 4);
}
