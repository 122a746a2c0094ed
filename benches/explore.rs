mod common;
use magswim::dynamics::{Form, QuatForm, QColumns};
use magswim::dynamics::taylor_q::QColumnsTaylor;
use magswim::integrate::dop853::{Dop853, Dop853Options};
use magswim::integrate::taylor::{Taylor, TaylorOptions};
use magswim::integrate::{Limits, Stepper, integrate_to};
use magswim::linalg::Mat3;

fn main() {
    let what = std::env::args().nth(1).unwrap_or_default();
    let m = common::model::<f64>(53);
    if what == "dop" {
        let quat = QuatForm { model: m.clone(), corrected: true };
        let y0 = quat.state(&0.0, &Mat3::identity(53));
        let mut st = Dop853::new(&quat, 0.0, &y0, Dop853Options::with_tol(1e-12)).unwrap();
        integrate_to(&mut st, &2e4, &Limits::default(), |_| std::ops::ControlFlow::Continue(())).unwrap();
        println!("{:?}", st.stats());
    } else if what == "peer" {
        use ode_solvers::{System, SVector, OutputType};
        struct P<'a>(&'a QuatForm<f64>);
        impl System<f64, SVector<f64, 4>> for P<'_> { fn system(&self, t: f64, y: &SVector<f64, 4>, dy: &mut SVector<f64, 4>) { use magswim::integrate::OdeSystem; self.0.rhs(&t, y.as_slice(), dy.as_mut_slice()) } }
        let quat = QuatForm { model: m.clone(), corrected: true };
        let y0 = quat.state(&0.0, &Mat3::identity(53));
        let mut st = ode_solvers::Dop853::new(P(&quat), 0.0, 2e4, 20.0, SVector::<f64, 4>::from_column_slice(&y0), 1e-12, 1e-12);
        st.set_output(OutputType::Sparse);
        println!("{:?}", st.integrate().unwrap());
    } else if what == "taylor" {
        let cols = QColumns(m.clone());
        let y0 = cols.state(&0.0, &Mat3::identity(53));
        for _ in 0..100 {
        let mut st = Taylor::new(QColumnsTaylor::new(&m), 0.0, &y0, TaylorOptions::with_tol(1e-12)).unwrap();
        integrate_to(&mut st, &2e4, &Limits::default(), |_| std::ops::ControlFlow::Continue(())).unwrap();
        }
    } else {
        let (_, st) = common::taylor_mpfr(what.parse().unwrap_or(128), 2e4);
        println!("{st:?}");
    }
}
