//! The campaign's report as CSV and as a plain-text table.

use super::runner::CampaignReport;


/// CSV, one row per grid point (periods separated by `;`).
pub fn render_csv(r: &CampaignReport) -> String {
    let mut s = String::from(
        "swimmer,a,psi,regime,low_a_prediction,samples,equilibrium,periodic,unresolved,unstable_equilibrium,distinct_periods,periods,distinct_equilibria,escalated,cpu_seconds\n",
    );
    for p in &r.points {
        s.push_str(&format!(
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{:.3}\n",
            r.swimmer,
            p.a,
            p.psi,
            p.regime,
            p.low_a_prediction.unwrap_or(""),
            p.samples,
            p.equilibrium,
            p.periodic,
            p.unresolved,
            p.unstable_equilibrium,
            p.periods.len(),
            p.periods.iter().map(|x| format!("{x:.6e}")).collect::<Vec<_>>().join(";"),
            p.distinct_equilibria,
            p.escalated,
            p.cpu_seconds
        ));
    }
    s
}

/// A plain-text table.
pub fn render_table(r: &CampaignReport) -> String {
    let mut s = format!(
        "long-time campaign on `{}`: {} × {} grid, {} random initial orientations each (seed {}, {})\n",
        r.swimmer,
        r.spec.a.len(),
        r.spec.psi.len(),
        r.spec.samples,
        r.spec.seed,
        r.spec.accuracy.label()
    );
    s.push_str(&format!(
        "{:>8} {:>7} {:<22} {:<11} {:>5} {:>5} {:>5} {:>5} {:>5}  {}\n",
        "a", "ψ", "regime", "low-a pred", "eq", "per", "unres", "unst", "esc", "attractors"
    ));
    for p in &r.points {
        let attractors = {
            let mut v = Vec::new();
            if p.distinct_equilibria > 0 {
                v.push(format!("{} equilibri{}", p.distinct_equilibria, if p.distinct_equilibria == 1 { "um" } else { "a" }));
            }
            if !p.periods.is_empty() {
                v.push(format!("T = {}", p.periods.iter().map(|x| format!("{x:.5}")).collect::<Vec<_>>().join(", ")));
            }
            v.join("; ")
        };
        s.push_str(&format!(
            "{:>8} {:>7.4} {:<22} {:<11} {:>5} {:>5} {:>5} {:>5} {:>5}  {}\n",
            p.a,
            p.psi,
            p.regime,
            p.low_a_prediction.unwrap_or("—"),
            p.equilibrium,
            p.periodic,
            p.unresolved,
            p.unstable_equilibrium,
            p.escalated,
            attractors
        ));
    }
    s.push_str("(eq: stable relative equilibrium, per: periodic orbit, unres: unresolved within 16× the budget, unst: unstable equilibrium, esc: samples that needed a larger budget)\n");
    let (e, per, u, un) = r.totals();
    s.push_str(&format!(
        "\ntotal: {e} equilibrium, {per} periodic, {u} unresolved, {un} unstable equilibrium; {:.1} s wall on {} threads\n",
        r.seconds, r.threads
    ));
    for p in r.points.iter().filter(|p| p.unresolved > 0) {
        s.push_str(&format!("  unresolved at a = {}, ψ = {}: {}\n", p.a, p.psi, p.unresolved_reasons.join(" | ")));
    }
    s
}
