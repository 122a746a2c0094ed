//! A rigorous Poincaré map of (sysQ) on a section of SO(3), with an
//! enclosure of the return time.
//!
//! **Chart.** Near a rotation Q₀ = Q_b Cay(η₀) (Q_b a signed permutation,
//! exact; Cay the Cayley map, so Q₀ is exactly a rotation although it is
//! computed in balls), rotations are Q = Q₀ Cay(ξ) with
//! Cay(ξ) = I + 2/(1 + |ξ|²) (\[ξ×\] + \[ξ×\]²), and the inverse chart is
//! rational: with M = Q₀ᵀ Q, ξ = vex(M − Mᵀ)/(1 + tr M).
//!
//! **Section.** Σ = {Q : σ ξ_k(Q) = 0}, k the component of ξ along which
//! the flow moves fastest at Q₀, σ = ±1 so that the flow crosses with
//! g = σ ξ_k rising. The section coordinates are the two other components
//! u = (ξ_i, ξ_j); the embedding ι(u) = Q₀ Cay(u) (ξ_k = 0) and the
//! projection π(Q) = (ξ_i, ξ_j) satisfy π∘ι = id exactly.
//!
//! **Return.** The set from ι(U) is integrated by [`super::taylor`]; in the
//! crossing step (chosen so that the point trajectory crosses mid-step) the
//! a-priori box B must satisfy ġ = ∇g·f > 0 on B (transversality: one
//! crossing per trajectory), g < 0 on the set at the step's start and > 0 at
//! its end. The crossing time S is then enclosed by the interval Newton
//! operator N(S) = s_m − g(x(s_m))/ġ(B), and the crossing point by
//! x(s_m) + (S − s_m) f(B). Before the crossing step every step must satisfy
//! one of: ġ > 0 on B from time 0 on (the set leaving the section), B
//! disjoint from the initial box, or g < 0 on B; so no trajectory of the set
//! returns to its initial box on the section earlier, and the return time of
//! a fixed point is its minimal period.
//!
//! **Derivative.** With V(τ) = Dφ_τ Dι (the C¹ part of the set),
//! Dτ = −∇g·V/(∇g·f) and DP = Dπ (V + f Dτ), all over enclosures.

use super::dual::Dual;
use super::interval::{Arith, B64, Ball, Mid};
use super::taylor::{Field, LohnerSet, StepData, StepOptions, VarSet, advance, step_data, rhs64, suggest_step};
use super::ProofError;

/// Cay(ξ).
pub fn cayley<T: Arith>(xi: &[T; 3]) -> [[T; 3]; 3] {
    let one = xi[0].a_cst(1.0);
    let s = xi[0].a_mul(&xi[0]).a_add(&xi[1].a_mul(&xi[1])).a_add(&xi[2].a_mul(&xi[2]));
    let f = xi[0].a_cst(2.0).a_div(&one.a_add(&s));
    let zero = xi[0].a_cst(0.0);
    let k = [
        [zero.clone(), xi[2].a_sub(&zero).a_mul(&xi[0].a_cst(-1.0)), xi[1].clone()],
        [xi[2].clone(), zero.clone(), xi[0].a_mul(&xi[0].a_cst(-1.0))],
        [xi[1].a_mul(&xi[0].a_cst(-1.0)), xi[0].clone(), zero.clone()],
    ];
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let mut e = k[i][j].a_add(&xi[i].a_mul(&xi[j]));
            if i == j {
                e = e.a_sub(&s);
            }
            let v = f.a_mul(&e);
            if i == j { one.a_add(&v) } else { v }
        })
    })
}

fn matmul3<T: Arith>(a: &[[T; 3]; 3], b: &[[T; 3]; 3]) -> [[T; 3]; 3] {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| a[i][0].a_mul(&b[0][j]).a_add(&a[i][1].a_mul(&b[1][j])).a_add(&a[i][2].a_mul(&b[2][j])))
    })
}

/// The chart at Q₀ and the section.
#[derive(Clone, Debug)]
pub struct Chart {
    /// Q_b: a signed permutation (exact).
    pub qb: [[f64; 3]; 3],
    /// η₀ (exact doubles).
    pub eta0: [f64; 3],
    /// The component of ξ normal to the section.
    pub k: usize,
    /// The two section coordinates.
    pub uidx: [usize; 2],
    /// σ = ±1.
    pub sigma: f64,
}

impl Chart {
    /// Q₀ = Q_b Cay(η₀) in the given arithmetic (`proto` gives the kind).
    pub fn q0<T: Arith>(&self, proto: &T) -> [[T; 3]; 3] {
        let eta: [T; 3] = std::array::from_fn(|i| proto.a_cst(self.eta0[i]));
        let qb: [[T; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| proto.a_cst(self.qb[i][j])));
        matmul3(&qb, &cayley(&eta))
    }
    /// ι(u): the state (c₁, c₃) of Q₀ Cay(ξ(u)).
    pub fn embed<T: Arith>(&self, u: &[T; 2]) -> [T; 6] {
        let zero = u[0].a_cst(0.0);
        let mut xi: [T; 3] = std::array::from_fn(|_| zero.clone());
        xi[self.uidx[0]] = u[0].clone();
        xi[self.uidx[1]] = u[1].clone();
        let q = matmul3(&self.q0(&u[0]), &cayley(&xi));
        [q[0][0].clone(), q[1][0].clone(), q[2][0].clone(), q[0][2].clone(), q[1][2].clone(), q[2][2].clone()]
    }
    /// ξ of the state x = (c₁, c₃), with Q = \[c₁, c₃ × c₁, c₃\].
    pub fn xi<T: Arith>(&self, x: &[T; 6]) -> [T; 3] {
        let c1 = [x[0].clone(), x[1].clone(), x[2].clone()];
        let c3 = [x[3].clone(), x[4].clone(), x[5].clone()];
        let c2 = [
            c3[1].a_mul(&c1[2]).a_sub(&c3[2].a_mul(&c1[1])),
            c3[2].a_mul(&c1[0]).a_sub(&c3[0].a_mul(&c1[2])),
            c3[0].a_mul(&c1[1]).a_sub(&c3[1].a_mul(&c1[0])),
        ];
        let q: [[T; 3]; 3] = std::array::from_fn(|i| [c1[i].clone(), c2[i].clone(), c3[i].clone()]);
        let q0 = self.q0(&x[0]);
        let q0t: [[T; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| q0[j][i].clone()));
        let m = matmul3(&q0t, &q);
        let den = x[0].a_cst(1.0).a_add(&m[0][0]).a_add(&m[1][1]).a_add(&m[2][2]);
        [m[2][1].a_sub(&m[1][2]).a_div(&den), m[0][2].a_sub(&m[2][0]).a_div(&den), m[1][0].a_sub(&m[0][1]).a_div(&den)]
    }
    /// g = σ ξ_k.
    pub fn g<T: Arith>(&self, x: &[T; 6]) -> T {
        self.xi(x)[self.k].a_mul(&x[0].a_cst(self.sigma))
    }
    /// π = (ξ_i, ξ_j).
    pub fn proj<T: Arith>(&self, x: &[T; 6]) -> [T; 2] {
        let xi = self.xi(x);
        [xi[self.uidx[0]].clone(), xi[self.uidx[1]].clone()]
    }
    /// ∇ξ over a box: rows of ∂ξ_m/∂x_i.
    pub fn grad_xi(&self, x: &[B64; 6]) -> [[B64; 6]; 3] {
        let d: [Dual; 6] = std::array::from_fn(|j| {
            let mut g: [B64; 6] = std::array::from_fn(|_| B64::exact(0.0, 53));
            g[j] = B64::exact(1.0, 53);
            Dual { v: x[j].clone(), g }
        });
        let xi = self.xi(&d);
        std::array::from_fn(|m| xi[m].g.clone())
    }
    /// Dι over a box of section coordinates (6×2).
    pub fn embed_jacobian(&self, u: &[B64; 2]) -> ([B64; 6], [[B64; 2]; 6]) {
        let d: [Dual; 2] = std::array::from_fn(|j| {
            let mut g: [B64; 6] = std::array::from_fn(|_| B64::exact(0.0, 53));
            g[j] = B64::exact(1.0, 53);
            Dual { v: u[j].clone(), g }
        });
        let x = self.embed(&d);
        (std::array::from_fn(|i| x[i].v.clone()), std::array::from_fn(|i| [x[i].g[0].clone(), x[i].g[1].clone()]))
    }
    /// ġ = ∇g·f over a box.
    pub fn g_dot<M: Mid>(&self, field: &Field<M>, b: &[B64; 6]) -> B64 {
        let gx = self.grad_xi(b);
        let f = rhs64(field, b);
        let mut s = B64::exact(0.0, 53);
        for i in 0..6 {
            s = s.add(&gx[self.k][i].mul(&f[i]));
        }
        s.mul_f64(self.sigma)
    }
}

/// What to check and where to look for the return.
#[derive(Clone, Debug)]
pub struct ReturnOptions {
    /// The crossing is looked for from this time on.
    pub t_search: f64,
    /// Give up at this time.
    pub t_max: f64,
    /// Prove that no trajectory returns to its initial box before the
    /// crossing (needed for "the period is minimal").
    pub check_minimal: bool,
    /// The crossing must lie in this window (the crossing step of a proof
    /// over a larger set).
    pub window: Option<(f64, f64)>,
    /// Step budget.
    pub max_steps: usize,
}

/// The enclosed return.
#[derive(Clone, Debug)]
pub struct Return<M> {
    /// Return time τ, over the whole set.
    pub tau: Ball<M>,
    /// P over the set.
    pub u: [Ball<M>; 2],
    /// DP over the set (with the C¹ part).
    pub dp: Option<[[B64; 2]; 2]>,
    /// Dτ over the set (with the C¹ part).
    pub dtau: Option<[B64; 2]>,
    /// The crossing step \[t_k, t_k + h\].
    pub window: (f64, f64),
    /// Steps taken.
    pub steps: usize,
}

/// Integrates the set to its return to the section.
pub fn first_return<M: Mid>(
    field: &Field<M>,
    chart: &Chart,
    set0: LohnerSet<M>,
    opts: &ReturnOptions,
    sopts: &StepOptions,
) -> Result<Return<M>, ProofError> {
    let prec = set0.x[0].prec();
    let hull0 = set0.hull64();
    let mut set = set0;
    let mut t = 0.0f64; // exact: a sum of multiples of 2⁻²⁴
    let mut leaving = opts.check_minimal;
    let mut steps = 0usize;
    let mut h_next = sopts.h_max;
    let disjoint0 = |b: &[B64; 6]| (0..6).any(|i| b[i].disjoint(&hull0[i]));
    loop {
        if steps >= opts.max_steps {
            return Err(ProofError::NoReturn(format!("step budget {} spent at t = {t:.6}", opts.max_steps)));
        }
        if t >= opts.t_max {
            return Err(ProofError::NoReturn(format!("the section was not crossed by t = {:.6}", opts.t_max)));
        }
        let cx = super::taylor::point_coefficients(field, &set.x, sopts.order);
        let h0 = suggest_step(&cx, sopts).min(h_next).min(opts.t_max - t + 1e-9).max(super::taylor::H_QUANTUM);
        let d = super::taylor::step_data_with(field, &set, cx, h0, sopts, false)?;
        steps += 1;
        if std::env::var_os("MAGSWIM_PROOF_TRACE").is_some() {
            eprintln!("step {steps} t = {t:.4} h = {:.4e} (suggested {h0:.4e})", d.h);
        }
        let in_search = t + d.h >= opts.t_search;
        let gb = chart.g(&d.b);
        if in_search && !gb.is_negative() {
            // the crossing may be in this step: place it mid-step
            let gend = point_g(chart, &d, d.h, prec);
            if !(gend > 0.0) {
                // not crossed yet: a shorter step
                h_next = 0.5 * d.h;
                steps -= 1;
                if h_next < 1e-6 {
                    return Err(ProofError::NoReturn(format!(
                        "the set touches the section at t = {t:.6} without the reference trajectory crossing it"
                    )));
                }
                continue;
            }
            let s_star = bisect_root(chart, &d, prec);
            if s_star > 0.5 * d.h {
                // approach: a step ending well before the crossing
                let approach = super::taylor::step_data(field, &set, 0.5 * s_star, sopts)?;
                if opts.check_minimal {
                    check_before(chart, field, &approach, leaving, &disjoint0, t)?;
                }
                leaving = leaving && !disjoint0(&approach.b);
                set = advance(&set, &approach)?;
                t += approach.h;
                h_next = 1.1 * approach.h.max(d.h);
                continue;
            }
            let hc = 2.0 * s_star;
            let dc = step_data(field, &set, hc, sopts)?;
            return crossing(field, chart, &set, &dc, t, steps, opts, prec);
        }
        if opts.check_minimal
            && let Err(e) = check_before(chart, field, &d, leaving, &disjoint0, t)
        {
            // a shorter step has a smaller a-priori box, on which the set is
            // more likely proved to leave Σ, to be away from its initial box
            // or on the negative side (fast motion at large a)
            h_next = 0.5 * d.h;
            steps -= 1;
            if h_next < 1e-6 {
                return Err(e);
            }
            continue;
        }
        leaving = leaving && !disjoint0(&d.b);
        set = advance(&set, &d)?;
        t += d.h;
        // the step size that worked, grown a little only when it was
        // accepted at the first try: a rejected try costs a whole
        // a-priori enclosure (the choice does not affect soundness)
        h_next = if d.h < h0 { d.h } else { 1.03 * d.h };
    }
}

fn check_before<M: Mid>(
    chart: &Chart,
    field: &Field<M>,
    d: &StepData<M>,
    leaving: bool,
    disjoint0: &dyn Fn(&[B64; 6]) -> bool,
    t: f64,
) -> Result<(), ProofError> {
    if disjoint0(&d.b) || chart.g(&d.b).is_negative() {
        return Ok(());
    }
    if leaving && chart.g_dot(field, &d.b).is_positive() {
        return Ok(());
    }
    Err(ProofError::NoReturn(format!(
        "at t = {t:.6} the set may be back in its initial box: an earlier return cannot be excluded"
    )))
}

fn point_g<M: Mid>(chart: &Chart, d: &StepData<M>, s: f64, prec: u32) -> f64 {
    let y = d.point_at(&Ball::<M>::exact(s, prec));
    let y64: [f64; 6] = std::array::from_fn(|i| y[i].mid_f64());
    let yb: [B64; 6] = std::array::from_fn(|i| B64::exact(y64[i], 53));
    chart.g(&yb).m
}

fn bisect_root<M: Mid>(chart: &Chart, d: &StepData<M>, prec: u32) -> f64 {
    let (mut lo, mut hi) = (0.0, d.h);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if point_g(chart, d, mid, prec) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

#[allow(clippy::too_many_arguments)]
fn crossing<M: Mid>(
    field: &Field<M>,
    chart: &Chart,
    set: &LohnerSet<M>,
    d: &StepData<M>,
    t: f64,
    steps: usize,
    opts: &ReturnOptions,
    prec: u32,
) -> Result<Return<M>, ProofError> {
    let gdot = chart.g_dot(field, &d.b);
    if !gdot.is_positive() {
        return Err(ProofError::NotTransversal(format!("ġ over the crossing step at t = {t:.6} is {:?}", gdot)));
    }
    let g_start = chart.g(&set.hull());
    if !g_start.is_negative() {
        return Err(ProofError::NoReturn(format!("the set straddles the section at the crossing step's start (t = {t:.6})")));
    }
    let end = d.set_at(set, &Ball::<M>::exact(d.h, prec));
    if !chart.g(&end).is_positive() {
        return Err(ProofError::NoReturn(format!("the set has not passed the section at the crossing step's end (t = {t:.6})")));
    }
    // interval Newton on the crossing time
    let dd = Ball::<M>::from_b64(&gdot, prec);
    let mut s = Ball::<M>::new(Ball::<M>::exact(0.5 * d.h, prec).m, 0.5 * d.h);
    for _ in 0..12 {
        let sm = s.point();
        let gm = chart.g(&d.set_at(set, &sm));
        let n = sm.sub(&gm.div(&dd));
        let Some(next) = s.intersect(&n) else {
            return Err(ProofError::NoReturn("the interval Newton operator on the crossing time left its interval".into()));
        };
        let shrunk = next.r < 0.5 * s.r;
        s = next;
        if !shrunk {
            break;
        }
    }
    let sm = s.point();
    let ym = d.set_at(set, &sm);
    let y: [Ball<M>; 6] = std::array::from_fn(|i| ym[i].inflate(super::interval::mul_up(d.fb[i].mag(), s.r)));
    let u = chart.proj(&y);
    let tau = Ball::<M>::exact(t, prec).add(&s);
    if let Some((w0, w1)) = opts.window {
        let tb = tau.to_b64();
        if !(tb.subset_of(&B64::from_bounds(&w0, &w1))) {
            return Err(ProofError::NoReturn(format!(
                "the crossing at t ≈ {:.6} is outside the crossing step [{w0:.6}, {w1:.6}] of the proof over the box",
                tb.m
            )));
        }
    }
    let (dp, dtau) = match set.v_hull() {
        None => (None, None),
        Some(v) => {
            let j = d.jac_at(&s.to_b64());
            let vt: [[B64; 2]; 6] = std::array::from_fn(|i| {
                std::array::from_fn(|c| {
                    let mut acc = B64::exact(0.0, 53);
                    for k in 0..6 {
                        acc = acc.add(&j[i][k].mul(&v[k][c]));
                    }
                    acc
                })
            });
            let y64: [B64; 6] = std::array::from_fn(|i| y[i].to_b64());
            let gx = chart.grad_xi(&y64);
            let f = rhs64(field, &y64);
            let dot = |row: &[B64; 6], col: &dyn Fn(usize) -> B64| {
                let mut acc = B64::exact(0.0, 53);
                for i in 0..6 {
                    acc = acc.add(&row[i].mul(&col(i)));
                }
                acc
            };
            let gk: [B64; 6] = std::array::from_fn(|i| gx[chart.k][i].mul_f64(chart.sigma));
            let den = dot(&gk, &|i| f[i].clone());
            let dtau: [B64; 2] = std::array::from_fn(|c| dot(&gk, &|i| vt[i][c].clone()).div(&den).neg());
            let dp: [[B64; 2]; 2] = std::array::from_fn(|r| {
                let row = &gx[chart.uidx[r]];
                std::array::from_fn(|c| dot(row, &|i| vt[i][c].add(&f[i].mul(&dtau[c]))))
            });
            (Some(dp), Some(dtau))
        }
    };
    Ok(Return { tau, u, dp, dtau, window: (t, t + d.h), steps })
}

/// The initial set ι(U) for a box U of section coordinates (radius `rad`
/// around `u`), with the C¹ part when `with_derivative`.
pub fn initial_set<M: Mid>(chart: &Chart, u: &[Ball<M>; 2], with_derivative: bool) -> LohnerSet<M> {
    let x = chart.embed(u);
    let mut set = LohnerSet::from_box(&x);
    if with_derivative {
        let u64: [B64; 2] = std::array::from_fn(|i| u[i].to_b64());
        let (_, dj) = chart.embed_jacobian(&u64);
        let vhat: [[f64; 2]; 6] = std::array::from_fn(|i| std::array::from_fn(|c| dj[i][c].m));
        let rr: [[B64; 2]; 6] = std::array::from_fn(|i| std::array::from_fn(|c| B64::new(0.0, dj[i][c].r)));
        set.v = Some(VarSet { vhat, rr });
    }
    set
}
