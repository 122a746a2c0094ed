//! `magswim verify --certify`: a certificate for each refuted claim and for
//! the period claims, at points a validated computation reaches in seconds.
//!
//! * `low-a/paper-error-bounds`: the period proved ([`certify_period`]) at
//!   the point of largest error (a refuting one when the claim is refuted),
//!   and (periodlowa) enclosed on the validated model: the bound of section
//!   6.3 *proved* or *refuted (proved)* there.
//! * `low-a/period`: the period proved at the two largest a of the study at
//!   one ψ (the cheapest points: the cost of a validated explicit
//!   integration grows like 1/a), the formula's relative error enclosed at
//!   both, the measured errors checked to lie in the enclosures, and the
//!   local order of the error between them enclosed. An O(a) law is not
//!   decided at two points: the certificate proves the errors there, not
//!   the law.
//! * `low-a/equilibrium-interval-iota`, refuted where the printed interval
//!   \[ι, π − ι\] predicts periodic motion and the integration finds an
//!   equilibrium: a relative equilibrium proved there by the Krawczyk
//!   operator on the equilibrium equations, with its stability
//!   ([`certify_equilibrium`]); where ι < π/4 the refuting points are where
//!   \[ι, π − ι\] predicts stable equilibria and the motion is periodic: the
//!   absence of any relative equilibrium is proved there
//!   ([`certify_no_equilibrium`]).
//! * `low-a/period-integral`, refuted where ψ > π/2 + ι: c = cos ψ < 0 and
//!   k = sin ψ tan ι < |c| are enclosed, so the integrand 1/(c − k sin μ) is
//!   negative for every μ and the integral is at most −2π/(|c| + k) < 0,
//!   while the printed right side is proved positive.
//! * `small-psi/circle-centre` and `small-psi/circle-radius`: their exact
//!   counterexamples, and validated enclosures of the proved small-ψ orbit's
//!   centre and radius at the two largest ε of the study
//!   ([`super::circle::enclose_circle`]), with the distances of the printed
//!   and the corrected predictions (evaluated at 256 bits, not validated)
//!   and the local order of the printed one's error between the two ε.
//! * every other refuted claim with an exact proof step: its exact
//!   counterexample ([`crate::proofs::for_claim`]).
//!
//! A certificate that could not be completed says why, with `proved: false`.

use std::f64::consts::{FRAC_PI_2, PI};

use rug::Float;
use rug::float::Round;

use super::certificate::{ProvedVerdict, certify_period, formula_certificate, model_for};
use super::equilibrium::{certify_equilibrium, certify_no_equilibrium};
use super::interval::BMp;
use super::model::{ValidatedModel, cos_ball, pi_ball, sin_ball};
use crate::claims::engine::{Certificate, ClaimResult, PointResult, Verdict};
use crate::swimmer::Swimmer;

/// A certificate of kind `kind` without a period.
fn plain(kind: &str, proved: bool, statement: String, a: f64, psi: f64) -> Certificate {
    Certificate {
        kind: kind.into(),
        proved,
        statement,
        a,
        psi,
        bits: 53,
        period_lo: String::new(),
        period_hi: String::new(),
        relative_error_lo: f64::NAN,
        relative_error_hi: f64::NAN,
        bound: None,
        decision: String::new(),
    }
}

/// The period proved at (a, ψ) and (periodlowa)'s relative error enclosed.
fn period_cert(sw: &Swimmer, a: f64, psi: f64, bits: u32, measured_rel: Option<f64>) -> Certificate {
    match certify_period(sw, a, psi, bits).and_then(|p| formula_certificate(sw, &p).map(|f| (p, f))) {
        Ok((p, f)) => {
            let decision = f.paper_bound_verdict.map_or("enclosed", ProvedVerdict::label).to_string();
            let inside = measured_rel.map(|e| {
                // the claim's measurement: |error| for a bound, the signed
                // relative error otherwise
                let (lo, hi) = (f.relative_error_lo, f.relative_error_hi);
                let tol = 1e-6 * lo.abs().max(hi.abs());
                (lo - tol <= e && e <= hi + tol) || (lo.abs().min(hi.abs()) - tol <= e && e <= lo.abs().max(hi.abs()) + tol)
            });
            let statement = format!(
                "T ∈ [{}, {}] ({} bits, validated, P from the file's decimals); (periodlowa) ∈ [{}, {}]; (T_formula − T)/T ∈ [{:.6e}, {:.6e}]{}{}",
                p.period_lo,
                p.period_hi,
                bits,
                f.formula_period_lo,
                f.formula_period_hi,
                f.relative_error_lo,
                f.relative_error_hi,
                f.paper_bound.map(|b| format!(" against the bound {b}: {decision}")).unwrap_or_default(),
                match inside {
                    Some(true) => "; the measured error lies inside",
                    Some(false) => "; the measured error lies OUTSIDE the enclosure",
                    None => "",
                }
            );
            let proved = match f.paper_bound_verdict {
                Some(v) => v != ProvedVerdict::Undecided,
                None => true,
            };
            Certificate {
                kind: "period".into(),
                proved,
                statement,
                a,
                psi,
                bits,
                period_lo: p.period_lo.clone(),
                period_hi: p.period_hi.clone(),
                relative_error_lo: f.relative_error_lo,
                relative_error_hi: f.relative_error_hi,
                bound: f.paper_bound,
                decision,
            }
        }
        Err(e) => {
            let mut c = plain("period", false, format!("failed: {e}"), a, psi);
            c.kind = "period".into();
            c.bits = bits;
            c.decision = format!("failed: {e}");
            c
        }
    }
}

/// ln(e₁/e₂)/ln(a₁/a₂) for enclosed errors of one sign, bounded away from
/// 0 (outward by 10⁻⁹ for the f64 logarithms).
fn local_order(p1: (f64, &Certificate), p2: (f64, &Certificate)) -> Option<(f64, f64)> {
    let (a1, c1) = p1;
    let (a2, c2) = p2;
    let abs = |c: &Certificate| {
        let (lo, hi) = (c.relative_error_lo, c.relative_error_hi);
        if lo > 0.0 { Some((lo, hi)) } else if hi < 0.0 { Some((-hi, -lo)) } else { None }
    };
    let ((l1, h1), (l2, h2)) = (abs(c1)?, abs(c2)?);
    if (c1.relative_error_lo > 0.0) != (c2.relative_error_lo > 0.0) || !(a1 > a2) {
        return None;
    }
    let la = (a1 / a2).ln();
    let lo = (l1 / h2).ln() / la - 1e-9;
    let hi = (h1 / l2).ln() / la + 1e-9;
    (lo.is_finite() && hi.is_finite()).then_some((lo, hi))
}

/// The decimal of an f64 as the proofs take it.
fn dec(x: f64) -> String {
    format!("{x:?}")
}

/// `low-a/equilibrium-interval-iota` at a refuting point where the printed
/// interval predicts periodic motion.
fn equilibrium_cert(sw: &Swimmer, model: &ValidatedModel, p: &PointResult) -> Certificate {
    let (a, psi) = (p.a, p.psi);
    let params = match crate::dynamics::Params::<f64>::new(a, psi) {
        Ok(x) => x,
        Err(e) => return plain("equilibrium", false, format!("bad point: {e}"), a, psi),
    };
    let m = crate::dynamics::Model::new(sw.d.p.clone(), params);
    let eqs = crate::fixed_points::all_equilibria(&m, &sw.d);
    let mut tried = Vec::new();
    for e in eqs.iter().filter(|e| e.stable) {
        match certify_equilibrium(model, &dec(a), &dec(psi), &e.q) {
            Ok(c) if c.stable == Some(true) => {
                return plain(
                    "equilibrium",
                    true,
                    format!(
                        "a stable relative equilibrium exists at a = {a}, ψ = {psi} (ψ ∉ [ι, π − ι], where the claim predicts periodic orbits): unique in a box of radius {:.1e} of the Cayley chart, enclosed to {:.1e}; Routh–Hurwitz c₂, c₁c₂ − c₀, c₀ ≥ [{:.3e}, {:.3e}, {:.3e}] > 0",
                        c.uniqueness_radius, c.radius, c.hurwitz_lo[0], c.hurwitz_lo[1], c.hurwitz_lo[2]
                    ),
                    a,
                    psi,
                );
            }
            Ok(c) => tried.push(format!("equilibrium proved, stability {:?}", c.stable)),
            Err(e) => tried.push(e.to_string()),
        }
    }
    plain("equilibrium", false, format!("no stable relative equilibrium proved at a = {a}, ψ = {psi}: {}", tried.join("; ")), a, psi)
}

/// `low-a/equilibrium-interval-iota` at a refuting point where the printed
/// interval predicts stable equilibria: no relative equilibrium at all.
fn no_equilibrium_cert(model: &ValidatedModel, a: f64, psi: f64) -> Certificate {
    match certify_no_equilibrium(model, &dec(a), &dec(psi)) {
        Ok(n) => plain(
            "equilibrium",
            true,
            format!(
                "no relative equilibrium exists at a = {a}, ψ = {psi} (ψ ∈ [ι, π − ι], where the claim predicts stable equilibria): |PB|² = a² and B·PB = a cos ψ have no common solution B on the sphere ({} cells, the smallest of half-width {:.1e})",
                n.cells, n.smallest_cell
            ),
            a,
            psi,
        ),
        Err(e) => plain("equilibrium", false, format!("the absence of equilibria at a = {a}, ψ = {psi} is not proved: {e}"), a, psi),
    }
}

/// `low-a/period-integral`: the integral's sign against the printed
/// positive right side.
fn integral_sign_cert(model: &ValidatedModel, a: f64, psi: f64) -> Certificate {
    let prec = model.prec;
    let Some(pb) = BMp::parse_decimal(&dec(psi), prec) else {
        return plain("integral-sign", false, format!("ψ = {psi} is not a decimal"), a, psi);
    };
    let c = cos_ball(&pb);
    let tan_iota = sin_ball(&model.iota).div(&model.cos_iota);
    let k = sin_ball(&pb).mul(&tan_iota);
    // |c| − k > 0 and c < 0: c − k sin μ ≤ c + k < 0 for every μ
    let margin = c.neg().sub(&k);
    let rhs = match model.period_formula(&dec(a), &dec(psi)) {
        Ok(f) => f.period.mul(&BMp::parse_decimal(&dec(a), prec).unwrap_or_else(|| BMp::exact(a, prec))),
        Err(e) => return plain("integral-sign", false, format!("the printed right side is not enclosed: {e}"), a, psi),
    };
    if !(c.is_negative() && k.is_positive() && margin.is_positive() && rhs.is_positive()) {
        return plain(
            "integral-sign",
            false,
            format!("at ψ = {psi} the signs are not proved (cos ψ < 0, 0 < sin ψ tan ι < |cos ψ|, printed side > 0)"),
            a,
            psi,
        );
    }
    // c − k sin μ ∈ [c − k, c + k] < 0, so 1/(c − k sin μ) ≤ 1/(c − k) < 0
    // and the integral over a period 2π is at most 2π/(c − k)
    let two_pi = pi_ball(prec).mul(&BMp::exact(2.0, prec));
    let upper = two_pi.div(&c.sub(&k));
    let hi = upper.hi().to_f64_round(Round::Up);
    let (rlo, rhi) = rhs.bounds_decimal(12);
    plain(
        "integral-sign",
        true,
        format!(
            "at ψ = {psi} > π/2 + ι: cos ψ ∈ [{:.6e}, {:.6e}] < 0 and sin ψ tan ι ∈ [{:.6e}, {:.6e}] < |cos ψ|, so the integrand is negative for every λ and ∫ ≤ {hi:.6e} < 0, while the printed right side 2π cos ι/√(cos(ι+ψ) cos(ι−ψ)) ∈ [{rlo}, {rhi}] > 0",
            c.lo().to_f64_round(Round::Down),
            c.hi().to_f64_round(Round::Up),
            k.lo().to_f64_round(Round::Down),
            k.hi().to_f64_round(Round::Up),
        ),
        a,
        psi,
    )
}

/// The distance of a point (x, y) from the enclosed centre, enclosed.
fn distance(c: &[BMp; 2], x: &BMp, y: &BMp) -> BMp {
    let dx = c[0].sub(x);
    let dy = c[1].sub(y);
    let d2 = dx.sqr().add(&dy.sqr());
    super::model::sqrt_ball(&d2, "a squared distance").unwrap_or_else(|_| BMp::new(Float::with_val(d2.prec(), 0.0), f64::INFINITY))
}

/// The (a, ψ) of a small-ψ study point's blocks, the one where the printed
/// prediction is farthest from the measurement (relative to it) first: the
/// blocks are (a, ψ) and (a, π − ψ) for each a of `SWEEP_A` up to the
/// point's a, each with `measured.len() / blocks` values.
fn blocks_by_error(p: &PointResult) -> Vec<(f64, f64)> {
    use crate::claims::small_psi::SWEEP_A;
    let s = p.psi.min(PI - p.psi);
    let blocks: Vec<(f64, f64)> = SWEEP_A.iter().filter(|&&a| a <= p.a * (1.0 + 1e-9)).flat_map(|&a| [(a, s), (a, PI - s)]).collect();
    let n = p.measured.len();
    if blocks.is_empty() || !n.is_multiple_of(blocks.len()) || p.predicted.len() != n {
        return vec![(p.a, p.psi)];
    }
    let per = n / blocks.len();
    let err = |i: usize| {
        let (m, q) = (&p.measured[per * i..per * (i + 1)], &p.predicted[per * i..per * (i + 1)]);
        let d: f64 = m.iter().zip(q).map(|(x, y)| (x - y).powi(2)).sum::<f64>().sqrt();
        d / m.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-300)
    };
    let mut idx: Vec<usize> = (0..blocks.len()).filter(|&i| err(i).is_finite()).collect();
    idx.sort_by(|&i, &j| err(j).total_cmp(&err(i)));
    idx.into_iter().map(|i| blocks[i]).collect()
}

/// `small-psi/circle-centre` and `small-psi/circle-radius` (printed): the
/// orbit's centre and radius enclosed ([`super::circle::enclose_circle`]) at the two
/// largest ε of the study (refuting points when there are), in the block
/// (a, ς) where the printed prediction is farthest off ([`blocks_by_error`];
/// the next one when the orbit there is not proved, up to three); their
/// distances from the printed and the corrected predictions (evaluated at
/// 256 bits from the swimmer's derived data, not validated) and the local
/// order of the printed one's between the two points. `None` when no
/// point is usable; the reason in the statement when the enclosure fails.
fn circle_statement(sw: &Swimmer, c: &ClaimResult, want_centre: bool) -> Option<(bool, String)> {
    use crate::paper::small_psi::{centre, radius};
    use crate::real::Real;
    let usable = |p: &&PointResult| p.psi < FRAC_PI_2 && p.a.is_finite() && p.verdict != Verdict::NotApplicable;
    let refuting: Vec<&PointResult> = c.points.iter().filter(usable).filter(|p| p.verdict == Verdict::Refuted).collect();
    let pool: Vec<&PointResult> = if refuting.is_empty() { c.points.iter().filter(usable).collect() } else { refuting };
    let p1 = pool.iter().max_by(|x, y| x.psi.total_cmp(&y.psi))?;
    let p2 = pool.iter().filter(|q| (q.a - p1.a).abs() <= 1e-12 * p1.a.abs() && q.psi < p1.psi).max_by(|x, y| x.psi.total_cmp(&y.psi));
    let sim = crate::sim::Sim::<crate::real::Mpfr>::new(sw, crate::sim::Accuracy::Mpfr { bits: 256 }).ok()?;
    let one = |p: &PointResult, a_block: f64, psi_block: f64| -> Result<(f64, BMp, BMp, String), String> {
        let upper = psi_block > FRAC_PI_2;
        let s = p.psi.min(PI - p.psi);
        let (pa, ppsi) = (a_block, if upper { PI - s } else { s });
        let e = super::circle::enclose_circle(sw, &dec(pa), &dec(ppsi)).map_err(|e| e.to_string())?;
        let m = sim.model(pa, ppsi).map_err(|e| e.to_string())?;
        let (a, eps, vs) = (m.params.a.clone(), m.params.sin_psi.clone(), m.params.varsigma());
        let ef = eps.to_f64();
        let (printed, corrected) = if want_centre {
            let f = |corr: bool| {
                let v = centre(&sim.d, &a, &eps, corr);
                distance(&e.centre, &BMp::from_float(&v[0].0, 128), &BMp::from_float(&v[1].0, 128))
            };
            (f(false), f(true))
        } else {
            let f = |corr: bool| e.radius.sub(&BMp::from_float(&radius(&sim.d, &a, &vs, &eps, corr).0, 128));
            let abs = |b: BMp| if b.mid_f64() < 0.0 { b.neg() } else { b };
            (abs(f(false)), abs(f(true)))
        };
        let lohi = |b: &BMp| (b.lo().to_f64_round(Round::Down), b.hi().to_f64_round(Round::Up));
        let (what, value) = if want_centre {
            let (x, y) = (lohi(&e.centre[0]), lohi(&e.centre[1]));
            ("centre (time average of Qᵀm ⊥ e₃)", format!("[{:.10e}, {:.10e}] × [{:.10e}, {:.10e}]", x.0, x.1, y.0, y.1))
        } else {
            let r = lohi(&e.radius);
            ("radius (rms distance from the centre)", format!("[{:.10e}, {:.10e}]", r.0, r.1))
        };
        let (pl, ph) = lohi(&printed);
        let (cl, ch) = lohi(&corrected);
        let e2 = ef * ef;
        let text = format!(
            "at a = {}, ψ = {} (ε = {ef:.6e}): the proved orbit's {what} ∈ {value}; the printed prediction is off by [{pl:.4e}, {ph:.4e}] = [{:.4}, {:.4}]·ε², the corrected by [{cl:.3e}, {ch:.3e}] = [{:.5}, {:.5}]·ε²",
            pa,
            ppsi,
            pl / e2,
            ph / e2,
            cl / e2,
            ch / e2
        );
        Ok((ef, printed, corrected, text))
    };
    let mut failed = Vec::new();
    let mut found = None;
    for (a_block, psi_block) in blocks_by_error(p1).into_iter().take(3) {
        match one(p1, a_block, psi_block) {
            Ok(x) => {
                found = Some((x, a_block, psi_block));
                break;
            }
            Err(e) => failed.push(format!("the orbit's circle at a = {a_block}, ψ = {psi_block} is not enclosed: {e}")),
        }
    }
    let Some((first, a_block, psi_block)) = found else {
        return Some((false, failed.join("; ")));
    };
    let mut text = format!("validated (P, β₀ from the file's decimals; the predictions evaluated at 256 bits from the derived data, not validated): {}", first.3);
    if !failed.is_empty() {
        text = format!("{}; {text}", failed.join("; "));
    }
    if let Some(q) = p2 {
        match one(q, a_block, psi_block) {
            Ok(second) => {
                text.push_str(&format!("; {}", second.3));
                let (l1, h1) = (first.1.lo().to_f64_round(Round::Down), first.1.hi().to_f64_round(Round::Up));
                let (l2, h2) = (second.1.lo().to_f64_round(Round::Down), second.1.hi().to_f64_round(Round::Up));
                if l1 > 0.0 && l2 > 0.0 {
                    let le = (first.0 / second.0).ln();
                    text.push_str(&format!(
                        "; the printed prediction's error has local order ln(e₁/e₂)/ln(ε₁/ε₂) ∈ [{:.4}, {:.4}] (the claim: 2)",
                        (l1 / h2).ln() / le - 1e-9,
                        (h1 / l2).ln() / le + 1e-9
                    ));
                }
            }
            Err(e) => text.push_str(&format!("; at ε = {} the circle is not enclosed: {e}", q.psi.sin())),
        }
    }
    Some((true, text))
}

/// The exact counterexample of a refuted claim, from its proof step.
fn exact_cert(id: &str) -> Option<Certificate> {
    let p = crate::proofs::for_claim(id)?;
    (p.verdict == Verdict::Refuted).then(|| {
        plain(
            "exact",
            true,
            format!(
                "refuted exactly ({}): {}{}",
                p.test,
                p.remainder.clone().unwrap_or_default(),
                p.counterexample.as_ref().map(|c| format!("; at {c}")).unwrap_or_default()
            ),
            f64::NAN,
            f64::NAN,
        )
    })
}

/// Certificates for the claims of a report (`magswim verify --certify`),
/// each proof at `bits` bits (53: f64 balls). A proof that fails is
/// recorded with its reason, never as a proof.
pub fn certify_results(sw: &Swimmer, claims: &mut [ClaimResult], bits: u32) {
    use rayon::prelude::*;
    let model = model_for(sw, bits);
    // the certificates are independent: one per claim, in parallel
    claims.par_iter_mut().for_each(|c| {
        let refuted = c.verdict == Verdict::Refuted;
        let measured = || c.points.iter().filter(|p| p.rel_error.is_finite() && p.verdict != Verdict::NotApplicable);
        let cert = match c.claim.as_str() {
            "low-a/paper-error-bounds" => {
                let refuting: Vec<&PointResult> = c.points.iter().filter(|p| p.verdict == Verdict::Refuted).collect();
                let pool: Vec<&PointResult> = if refuting.is_empty() { measured().collect() } else { refuting };
                pool.into_iter()
                    .max_by(|x, y| x.rel_error.total_cmp(&y.rel_error))
                    .map(|p| period_cert(sw, p.a, p.psi, bits, p.measured.first().copied()))
            }
            "low-a/period" => measured().max_by(|x, y| x.a.total_cmp(&y.a)).map(|p| {
                let rel = |p: &PointResult| p.predicted.first().zip(p.measured.first()).map(|(tf, t)| (tf - t) / t);
                let mut cert = period_cert(sw, p.a, p.psi, bits, rel(p));
                // the next a of the study at the same ψ: the local order of
                // the error between the two, enclosed
                let next = measured().filter(|q| q.psi == p.psi && q.a < p.a).max_by(|x, y| x.a.total_cmp(&y.a));
                if let (true, Some(q)) = (cert.proved, next) {
                    let c2 = period_cert(sw, q.a, q.psi, bits, rel(q));
                    cert.statement = match local_order((p.a, &cert), (q.a, &c2)) {
                        Some((lo, hi)) if c2.proved => format!(
                            "{}; at a = {}: {}; local order ln(e₁/e₂)/ln(a₁/a₂) ∈ [{lo:.6}, {hi:.6}] (claimed {})",
                            cert.statement,
                            q.a,
                            c2.statement,
                            c.claimed_order.map_or("—".to_string(), |o| format!("{o}"))
                        ),
                        _ => format!("{}; at a = {}: {}", cert.statement, q.a, c2.statement),
                    };
                    cert.proved = cert.proved && c2.proved;
                }
                cert
            }),
            "low-a/equilibrium-interval-iota" if refuted => {
                // a refuting point where the printed interval predicts periodic
                // motion and an equilibrium was observed
                let iota = sw.d.iota;
                let pt = c
                    .points
                    .iter()
                    .filter(|p| p.verdict == Verdict::Refuted)
                    .find(|p| !(p.psi >= iota && p.psi <= PI - iota) && (p.psi - FRAC_PI_2).abs() < iota);
                Some(match (pt, &model) {
                    (Some(p), Ok(m)) => equilibrium_cert(sw, m, p),
                    (Some(p), Err(e)) => plain("equilibrium", false, e.to_string(), p.a, p.psi),
                    (None, Ok(m)) => {
                        // ι < π/4: refuting points where [ι, π − ι] predicts
                        // stable equilibria and the motion is periodic
                        let pt = c
                            .points
                            .iter()
                            .filter(|p| p.verdict == Verdict::Refuted)
                            .find(|p| p.psi >= iota && p.psi <= PI - iota && (p.psi - FRAC_PI_2).abs() > iota);
                        match pt {
                            Some(p) => no_equilibrium_cert(m, p.a, p.psi),
                            None => plain("equilibrium", false, "no refuting point to certify".into(), f64::NAN, f64::NAN),
                        }
                    }
                    (None, Err(e)) => plain("equilibrium", false, e.to_string(), f64::NAN, f64::NAN),
                })
            }
            "low-a/period-integral" if refuted => {
                let pt = c.points.iter().filter(|p| p.verdict == Verdict::Refuted).find(|p| p.psi > FRAC_PI_2 + sw.d.iota);
                Some(match (pt, &model) {
                    (Some(p), Ok(m)) => integral_sign_cert(m, p.a, p.psi),
                    (Some(p), Err(e)) => plain("integral-sign", false, e.to_string(), p.a, p.psi),
                    (None, _) => plain("integral-sign", false, "no refuting point with ψ > π/2 + ι".into(), f64::NAN, f64::NAN),
                })
            }
            id @ ("small-psi/circle-centre" | "small-psi/circle-radius") if refuted => {
                let mut cert = exact_cert(id).unwrap_or_else(|| plain("exact", false, "no exact counterexample".into(), f64::NAN, f64::NAN));
                if let Some((ok, text)) = circle_statement(sw, c, id.ends_with("centre")) {
                    cert.kind = if ok { "exact+orbit".into() } else { cert.kind };
                    cert.statement = format!("{}; {text}", cert.statement);
                }
                Some(cert)
            }
            id if refuted => Some(exact_cert(id).unwrap_or_else(|| {
                plain("none", false, "no validated certificate of this refutation (the verdict rests on the convergence study)".into(), f64::NAN, f64::NAN)
            })),
            _ => None,
        };
        c.certificate = cert;
    });
}

/// CPU seconds of this process so far (all threads; user + system), for
/// reporting the cost of the certificates on a loaded machine.
pub fn process_cpu_seconds() -> f64 {
    // SAFETY: getrusage writes into the zero-initialised struct it is given
    // and has no other effect.
    unsafe {
        let mut u: libc::rusage = std::mem::zeroed();
        if libc::getrusage(libc::RUSAGE_SELF, &mut u) != 0 {
            return f64::NAN;
        }
        let tv = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
        tv(u.ru_utime) + tv(u.ru_stime)
    }
}
