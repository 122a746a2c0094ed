//! Poincaré sections of (sysQ) at large a: g(Q) = ⟨Q − Q_ref, N⟩_F on the
//! columns form, and the rising crossings of a Taylor or Runge–Kutta step
//! (`rising_crossings`): sampled at eight points of the step (signs read in
//! f64 where rounding cannot change them) and refined by regula falsi,
//! except in a step whose two ends keep the sign of g by more than
//! h²/8 · max|g̈| (`QSection::cannot_cross`, with |g̈| ≤ 2√3 (|a| + ‖P‖_F)²
//! ‖N‖_F along any motion of (sysQ)), which holds no zero and is not
//! sampled. The return map of [`super::return_map`], the drift fit of
//! [`super::drift`] and the validated period enclosures of
//! [`crate::validated`] cross these sections.

use crate::integrate::events::EventFn;
use crate::integrate::Stepper;
use crate::linalg::{Mat3, Vec3};
use crate::real::Real;

/// A section g(Q) = ⟨Q − Q_ref, N⟩_F of the motion relative to the field
/// (the state of (sysQ)), on the columns form: here N = Q̇_ref
/// ([`section_through`]); `validated::certificate` uses its chart's.
pub(crate) struct QSection<R: Real> {
    /// The form the states are read through.
    pub form: crate::dynamics::QColumns<R>,
    /// Q_ref.
    pub q_ref: Mat3<R>,
    /// N.
    pub normal: Mat3<R>,
    /// Q_ref and N rounded to f64, and the guard of [`SectionSigns`] above
    /// 53 bits (`None` at 53 bits, where the samples are read in f64 anyway).
    in_f64: Option<(Mat3<f64>, Mat3<f64>, f64)>,
    /// What [`QSection::cannot_cross`] reads: Q_ref and N in f64, the bound
    /// on |g̈| and the margin for the dense output's error.
    bound: SectionBound,
}

/// Q_ref and N in f64 and the bounds of [`QSection::cannot_cross`].
struct SectionBound {
    q_ref: Mat3<f64>,
    normal: Mat3<f64>,
    /// An upper bound of |g̈| along any motion of (sysQ): with
    /// W = |a| + ‖P‖_F ≥ |ω| (|b| = 1), |ω̇| ≤ W² and
    /// ‖Q̈‖_F ≤ √2 (|ω̇| + |ω|²) ≤ 2√2 W², so |g̈| ≤ 2√2 W² ‖N‖_F; taken as
    /// 2√3 W² ‖N‖_F.
    curvature: f64,
    /// [`CROSSING_DENSE_MARGIN`] (1 + ‖N‖_F).
    dense: f64,
}

/// The part of |g| at a step's ends, relative to 1 + ‖N‖_F, set aside for
/// the difference between the dense output that [`rising_crossings`]
/// samples and the motion itself (10⁻⁶: a thousand times the tolerance of
/// the coarsest rung).
const CROSSING_DENSE_MARGIN: f64 = 1e-6;

impl<R: Real> QSection<R> {
    /// The section ⟨Q − `q_ref`, `normal`⟩_F = 0 on `form`.
    pub fn new(form: crate::dynamics::QColumns<R>, q_ref: Mat3<R>, normal: Mat3<R>) -> Self {
        let in_f64 = (q_ref.0[0][0].prec() > crate::real::F64_BITS).then(|| {
            let n64 = Mat3(normal.to_f64());
            let scale = n64.0.iter().flatten().map(|v| v.abs()).sum::<f64>();
            (Mat3(q_ref.to_f64()), n64, SECTION_SIGN_GUARD * (1.0 + scale))
        });
        let n64 = Mat3(normal.to_f64());
        let n_f = n64.0.iter().flatten().map(|v| v * v).sum::<f64>().sqrt();
        let p_f = Mat3(form.0.p.to_f64()).0.iter().flatten().map(|v| v * v).sum::<f64>().sqrt();
        let w = form.0.params.a.to_f64().abs() + p_f;
        let bound = SectionBound {
            q_ref: Mat3(q_ref.to_f64()),
            normal: n64,
            curvature: 2.0 * 3f64.sqrt() * w * w * n_f,
            dense: CROSSING_DENSE_MARGIN * (1.0 + n_f),
        };
        QSection { form, q_ref, normal, in_f64, bound }
    }

    /// Whether the last step of `st` certainly holds no zero of the section
    /// function, read from its two ends alone: g has one sign at both, and
    /// |g| there exceeds what the curvature allows between them,
    /// h²/8 · max|g̈| (the deviation of g from its chord), plus the dense
    /// output's margin. The samples of [`rising_crossings`] then all share
    /// that sign, and the step's dense output is not formed (for DOP853,
    /// three evaluations of f a step). Needs the step's start in f64
    /// ([`Stepper::start_f64`]) and the six components of the columns form.
    pub fn cannot_cross(&self, st: &dyn Stepper<R>) -> bool {
        let y = st.y();
        if y.len() != 6 {
            return false;
        }
        let mut y0 = [0.0; 6];
        if !st.start_f64(&mut y0) {
            return false;
        }
        let y1: [f64; 6] = std::array::from_fn(|i| y[i].to_f64());
        let b = &self.bound;
        let g = |y: &[f64; 6]| {
            let (c1, c3) = (Vec3([y[0], y[1], y[2]]), Vec3([y[3], y[4], y[5]]));
            frob(&Mat3::from_cols(&c1, &c3.cross(&c1), &c3).sub(&b.q_ref), &b.normal)
        };
        let (g0, g1) = (g(&y0), g(&y1));
        let h = (st.t().clone() - st.t_prev()).to_f64();
        let m = h * h / 8.0 * b.curvature + b.dense;
        m.is_finite() && ((g0 > m && g1 > m) || (g0 < -m && g1 < -m))
    }
}

pub(crate) fn frob<R: Real>(a: &Mat3<R>, b: &Mat3<R>) -> R {
    let mut s = a.0[0][0].zero_like();
    for i in 0..3 {
        for j in 0..3 {
            s.add_mul(&a.0[i][j], &b.0[i][j]);
        }
    }
    s
}

impl<R: Real> EventFn<R> for QSection<R> {
    fn value(&self, t: &R, y: &[R]) -> R {
        use crate::dynamics::Form;
        frob(&self.form.rotation(t, y).sub(&self.q_ref), &self.normal)
    }
    fn derivative(&self, t: &R, y: &[R], _dy: &[R]) -> R {
        use crate::dynamics::Form;
        frob(&self.form.0.q_dot(&self.form.rotation(t, y)), &self.normal)
    }
}

/// Sub-intervals per step in which the section function is sampled: a
/// high-order Taylor step at 128–256 bits can span more than half a field
/// turn, and a rising and a falling zero inside one step would cancel in the
/// signs at its ends; 8 samples per step leave at most 1/8 of a step between
/// samples, far less than the half turn between the zeros.
const SECTION_SUBSTEPS: usize = 8;

/// The rising zeros of the section function inside the last accepted step,
/// located on the dense output by the Illinois (modified regula falsi)
/// method to a few units of the working precision in time; none, without
/// sampling, for a step that [`QSection::cannot_cross`].
pub(crate) fn rising_crossings<R: Real>(st: &dyn Stepper<R>, ev: &QSection<R>) -> Vec<(R, Vec<R>)> {
    if ev.cannot_cross(st) {
        return Vec::new();
    }
    let (t0, t1) = (st.t_prev().clone(), st.t().clone());
    let n = st.y().len();
    let zero = t0.zero_like();
    let mut y = vec![zero.clone(); n];
    let g_at = |t: &R, y: &mut Vec<R>| {
        st.dense(t, y);
        ev.value(t, y)
    };
    let width = t1.clone() - &t0;
    let tol_t = t1.abs().max_of(width.abs()) * &R::epsilon(zero.prec()) * &zero.like(4.0);
    let mut signs = SectionSigns::new(st, ev, width.to_f64());
    let mut out = Vec::new();
    let mut ta = t0.clone();
    let mut ga = signs.at(0, &ta, &mut y, &g_at);
    for k in 1..=SECTION_SUBSTEPS {
        let tb = if k == SECTION_SUBSTEPS {
            t1.clone()
        } else {
            t0.clone() + &(width.clone() * &zero.like(k as f64) / &zero.like(SECTION_SUBSTEPS as f64))
        };
        let mut gb = signs.at(k, &tb, &mut y, &g_at);
        if ga.negative(&zero) && !gb.negative(&zero) {
            // the refinement starts from the values at the working precision
            let ga = ga.exact(&ta, &mut y, &g_at);
            let gb = gb.exact(&tb, &mut y, &g_at);
            let (mut lo, mut hi, mut glo, mut ghi) = (ta.clone(), tb.clone(), ga, gb);
            let mut side = 0i8;
            for _ in 0..200 {
                if (hi.clone() - &lo).abs() <= tol_t || ghi == zero {
                    break;
                }
                let mut t = (lo.clone() * &ghi - hi.clone() * &glo) / &(ghi.clone() - &glo);
                if !(t > lo && t < hi) {
                    t = (lo.clone() + &hi) / &zero.like(2.0);
                }
                let g = g_at(&t, &mut y);
                if g < zero {
                    lo = t.clone();
                    glo = g;
                    if side == -1 {
                        ghi /= &zero.like(2.0);
                    }
                    side = -1;
                } else {
                    hi = t.clone();
                    ghi = g;
                    if side == 1 {
                        glo /= &zero.like(2.0);
                    }
                    side = 1;
                }
            }
            st.dense(&hi, &mut y);
            out.push((hi, y.clone()));
        }
        ta = tb;
        ga = gb;
    }
    out
}

/// The section function at a sample of [`rising_crossings`]: its value at
/// the working precision, or only its sign, read in f64 where the f64 value
/// is too far from zero for the rounding to change it.
enum SectionValue<R> {
    Exact(R),
    Negative(bool),
}

impl<R: Real> SectionValue<R> {
    fn negative(&self, zero: &R) -> bool {
        match self {
            SectionValue::Exact(g) => g < zero,
            SectionValue::Negative(neg) => *neg,
        }
    }
    /// The value at the working precision at `t` (computed, with the state
    /// buffer `y`, if only the sign was read; kept for the next bracket).
    fn exact(&mut self, t: &R, y: &mut Vec<R>, g_at: &dyn Fn(&R, &mut Vec<R>) -> R) -> R {
        let g = match self {
            SectionValue::Exact(g) => g.clone(),
            SectionValue::Negative(_) => g_at(t, y),
        };
        *self = SectionValue::Exact(g.clone());
        g
    }
}

/// The signs of the section function at the [`SECTION_SUBSTEPS`] + 1 samples
/// of a step: above 53 bits, from the stepper's f64 dense output
/// ([`Stepper::dense_f64`]) and the section in f64, trusted where
/// |g| > [`SECTION_SIGN_GUARD`]·(1 + Σ|Nᵢⱼ|) (the f64 error of g is about
/// 10⁻¹⁴ of that scale); otherwise, and at 53 bits, the value at the working
/// precision. Both give the same signs, so the brackets, and the crossings
/// refined in them, are those of the samples at the working precision.
struct SectionSigns<'a, R: Real> {
    st: &'a dyn Stepper<R>,
    /// The section in f64 ([`QSection`]), when the stepper has an f64 dense
    /// output of the six components.
    fast: Option<&'a (Mat3<f64>, Mat3<f64>, f64)>,
    width: f64,
    y64: [f64; 6],
}

/// See [`SectionSigns`].
const SECTION_SIGN_GUARD: f64 = 1e-8;

impl<'a, R: Real> SectionSigns<'a, R> {
    fn new(st: &'a dyn Stepper<R>, ev: &'a QSection<R>, width: f64) -> Self {
        let mut y64 = [0.0; 6];
        let fast = ev.in_f64.as_ref().filter(|_| st.y().len() == 6 && st.dense_f64(0.0, &mut y64));
        SectionSigns { st, fast, width, y64 }
    }
    /// The section function at sample `k` (time `t`; `y` is the state
    /// buffer of the working precision).
    fn at(&mut self, k: usize, t: &R, y: &mut Vec<R>, g_at: &dyn Fn(&R, &mut Vec<R>) -> R) -> SectionValue<R> {
        if let Some((q_ref, normal, guard)) = self.fast {
            let tau = if k == SECTION_SUBSTEPS { self.width } else { self.width * k as f64 / SECTION_SUBSTEPS as f64 };
            if self.st.dense_f64(tau, &mut self.y64) {
                let c1 = Vec3([self.y64[0], self.y64[1], self.y64[2]]);
                let c3 = Vec3([self.y64[3], self.y64[4], self.y64[5]]);
                let q = Mat3::from_cols(&c1, &c3.cross(&c1), &c3);
                let g = frob(&q.sub(q_ref), normal);
                if g.abs() > *guard {
                    return SectionValue::Negative(g < 0.0);
                }
            }
        }
        SectionValue::Exact(g_at(t, y))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{Form, QColumns};
    use crate::real::Mpfr;
    use crate::sim::{Accuracy, Sim};
    use crate::swimmer::Swimmer;

    /// A stepper seen without its f64 dense output and its start in f64:
    /// every sample of [`rising_crossings`] at the working precision, and
    /// every step sampled.
    struct WorkingPrecisionOnly<'a, R>(&'a dyn Stepper<R>);
    impl<R: Real> Stepper<R> for WorkingPrecisionOnly<'_, R> {
        fn t(&self) -> &R {
            self.0.t()
        }
        fn y(&self) -> &[R] {
            self.0.y()
        }
        fn t_prev(&self) -> &R {
            self.0.t_prev()
        }
        fn step(&mut self, _t_end: &R) -> Result<(), crate::error::IntegrationError> {
            unreachable!("only read")
        }
        fn dense(&self, t: &R, out: &mut [R]) {
            self.0.dense(t, out)
        }
        fn dense_derivative(&self, t: &R, out: &mut [R]) {
            self.0.dense_derivative(t, out)
        }
        fn stats(&self) -> crate::integrate::Stats {
            self.0.stats()
        }
        fn tolerance(&self) -> f64 {
            self.0.tolerance()
        }
    }

    /// At 128 bits on `sw` at a = 10³, ψ = 0.5: the simulation, Q(0) = I, the
    /// section through it and the columns form.
    fn at_128_bits(sw: &Swimmer) -> (Sim<Mpfr>, Mat3<Mpfr>, QSection<Mpfr>, QColumns<Mpfr>) {
        let sim = Sim::<Mpfr>::new(sw, Accuracy::Mpfr { bits: 128 }).unwrap();
        let model = sim.model(1e3, 0.5).unwrap();
        let q0 = Mat3::identity(128);
        let sec = QSection::new(QColumns(model.clone()), q0.clone(), model.q_dot(&q0));
        (sim, q0, sec, QColumns(model))
    }

    /// Runs `st` to `t_end`; at every step the crossings [`rising_crossings`]
    /// finds are those of every sample at the working precision, bit for
    /// bit. Returns the crossings, the steps, the steps spared by
    /// [`QSection::cannot_cross`], and the steps with a crossing that a
    /// test of the step's start alone (|g| beyond the same margin there)
    /// would have spared: the planted error the equality catches.
    fn crossings_as_sampled<R: Real>(st: &mut dyn Stepper<R>, sec: &QSection<R>, t_end: &R) -> (usize, usize, usize, usize) {
        let (mut crossings, mut steps, mut spared, mut one_end) = (0, 0, 0, 0);
        while st.t() < t_end {
            st.step(t_end).unwrap();
            steps += 1;
            spared += usize::from(sec.cannot_cross(&*st));
            let fast = rising_crossings(&*st, sec);
            let exact = rising_crossings(&WorkingPrecisionOnly(&*st), sec);
            assert_eq!(fast.len(), exact.len());
            for ((ta, ya), (tb, yb)) in fast.iter().zip(&exact) {
                assert!(ta == tb && ya == yb, "crossing at {} vs {}", ta.to_decimal(40), tb.to_decimal(40));
            }
            let mut y0 = [0.0; 6];
            assert!(st.start_f64(&mut y0));
            let g = |y: &[f64]| {
                let (c1, c3) = (Vec3([y[0], y[1], y[2]]), Vec3([y[3], y[4], y[5]]));
                frob(&Mat3::from_cols(&c1, &c3.cross(&c1), &c3).sub(&sec.bound.q_ref), &sec.bound.normal)
            };
            let h = (st.t().clone() - st.t_prev()).to_f64();
            let m = h * h / 8.0 * sec.bound.curvature + sec.bound.dense;
            if !exact.is_empty() && g(&y0).abs() > m {
                one_end += 1;
            }
            crossings += exact.len();
        }
        (crossings, steps, spared, one_end)
    }

    /// A step whose ends keep the sign of the section function by more than
    /// its curvature allows between them holds no crossing
    /// ([`QSection::cannot_cross`]): on the paper's helix, over 50 field
    /// turns at a = 20 by DOP853 (10⁻¹²), 20 at a = 10³ by Taylor in f64 and
    /// 5 at a = 10³ by Taylor at 128 bits, the crossings found with the test
    /// are those of every sample of every step, bit for bit. It spares most
    /// of DOP853's steps (measured 1353 of 1465) and fewer of Taylor's long
    /// ones (80 of 144 in f64, 13 of 30 at 128 bits). A test that read one
    /// end only would skip steps that hold a crossing, and the equality of
    /// the crossings would fail.
    #[test]
    fn steps_that_cannot_cross_the_section_are_not_sampled() {
        let sw = Swimmer::paper_helix();
        let runs: [(&str, Accuracy, f64, f64); 2] =
            [("dop853(1e-12)", Accuracy::Dop853 { tol: 1e-12 }, 20.0, 50.0), ("taylor-f64(1e-15)", Accuracy::TaylorF64 { tol: 1e-15 }, 1e3, 20.0)];
        for (name, acc, a, turns) in runs {
            let sim = Sim::<f64>::new(&sw, acc).unwrap();
            let model = sim.model(a, 0.5).unwrap();
            let q0 = Mat3::identity(53);
            let sec = QSection::new(QColumns(model.clone()), q0.clone(), model.q_dot(&q0));
            let form = QColumns(model.clone());
            let mut st = sim.stepper(&form, 0.0, &form.state(&0.0, &q0)).unwrap();
            let (crossings, steps, spared, one_end) = crossings_as_sampled(&mut *st, &sec, &(turns * std::f64::consts::TAU / a));
            println!("{name}, a = {a}: {crossings} crossings, {steps} steps, {spared} spared; a test of the start alone would skip {one_end} steps with a crossing");
            assert!(crossings as f64 >= turns - 2.0, "{crossings} crossings");
            assert!(spared * 2 > steps, "{spared} of {steps} steps spared");
            assert!(one_end > 0, "a test of one end would skip no crossing: the planted error is not seen");
        }
        let (sim, q0, sec, form) = at_128_bits(&sw);
        let zero = sim.num(0.0);
        let mut st = sim.stepper(&form, zero.clone(), &form.state(&zero, &q0)).unwrap();
        let (crossings, steps, spared, one_end) = crossings_as_sampled(&mut *st, &sec, &sim.num(5.0 * std::f64::consts::TAU / 1e3));
        println!("taylor-mpfr(128), a = 1000: {crossings} crossings, {steps} steps, {spared} spared; a test of the start alone would skip {one_end} steps with a crossing");
        assert!(crossings >= 4, "{crossings} crossings");
        assert!(spared > 0 && one_end > 0, "{spared} spared, {one_end}");
    }

    /// The section's signs read in f64 give the crossings found from the
    /// samples at 128 bits, bit for bit, over five field turns at a = 10³ on
    /// the paper's helix; and the f64 section function is within 10⁻¹¹ of
    /// the 128-bit one (relative to 1 + Σ|Nᵢⱼ|; measured 2·10⁻¹⁶) at every
    /// sample, 1000 times inside the guard under which the sign is read at
    /// the working precision instead. A dense output read at the wrong time
    /// (τ off by a hundredth of the step) is at least 4·10⁻⁵ off and fails
    /// the bound.
    #[test]
    fn section_signs_read_in_f64_give_the_crossings_of_the_working_precision() {
        let sw = Swimmer::paper_helix();
        let (sim, q0, sec, form) = at_128_bits(&sw);
        let zero = sim.num(0.0);
        let mut st = sim.stepper(&form, zero.clone(), &form.state(&zero, &q0)).unwrap();
        let t_end = sim.num(5.0 * std::f64::consts::TAU / 1e3);
        let scale = 1.0 + Mat3(sec.normal.to_f64()).0.iter().flatten().map(|v| v.abs()).sum::<f64>();
        let (mut crossings, mut worst, mut shifted) = (0, 0.0f64, f64::INFINITY);
        while *st.t() < t_end {
            st.step(&t_end).unwrap();
            let fast = rising_crossings(&*st, &sec);
            let exact = rising_crossings(&WorkingPrecisionOnly(&*st), &sec);
            assert_eq!(fast.len(), exact.len());
            for ((ta, ya), (tb, yb)) in fast.iter().zip(&exact) {
                assert!(ta == tb && ya == yb, "crossing at {} vs {}", ta.to_decimal(40), tb.to_decimal(40));
            }
            crossings += fast.len();
            let width = (st.t().clone() - st.t_prev()).to_f64();
            let g64 = |tau: f64| {
                let mut y = [0.0; 6];
                assert!(st.dense_f64(tau, &mut y));
                let (c1, c3) = (Vec3([y[0], y[1], y[2]]), Vec3([y[3], y[4], y[5]]));
                frob(&Mat3::from_cols(&c1, &c3.cross(&c1), &c3).sub(&Mat3(sec.q_ref.to_f64())), &Mat3(sec.normal.to_f64()))
            };
            for k in 0..=SECTION_SUBSTEPS {
                let tau = width * k as f64 / SECTION_SUBSTEPS as f64;
                let t = st.t_prev().clone() + &sim.num(tau);
                let mut y = vec![zero.clone(); 6];
                st.dense(&t, &mut y);
                let g = sec.value(&t, &y).to_f64();
                worst = worst.max((g64(tau) - g).abs() / scale);
                shifted = shifted.min((g64(tau + 0.01 * width) - g).abs() / scale);
            }
        }
        println!("{crossings} crossings; f64 section function within {worst:.1e}; read 1 % of a step late: {shifted:.1e}");
        assert!(crossings >= 4, "{crossings} crossings");
        assert!(worst < 1e-11, "{worst:.1e}");
        assert!(shifted > 1e-11, "{shifted:.1e}");
    }

}
