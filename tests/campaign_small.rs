//! The long-time campaign on a small grid (one point per regime and one in
//! between) for the paper helix: every sample ends on a stable equilibrium
//! or a periodic orbit, the equilibria are where section 3 puts them at
//! small a, and the output does not depend on the number of threads.

use magswim::campaign::{CampaignSpec, EQ_OR_PERIODIC, render_csv, run};
use magswim::swimmer::Swimmer;

#[test]
fn small_campaign_on_the_paper_helix() {
    let sw = Swimmer::paper_helix();
    let spec = CampaignSpec { samples: 4, ..CampaignSpec::small() };
    let rep = run(&sw, &spec, &|| {}).unwrap();
    assert_eq!(rep.points.len(), 9);
    for p in &rep.points {
        assert_eq!(p.samples, 4);
        assert_eq!(p.label(), EQ_OR_PERIODIC, "a = {}, ψ = {}: {p:?}", p.a, p.psi);
        if let Some(pred) = p.low_a_prediction {
            // at small a, section 3: equilibria inside (π/2 − ι, π/2 + ι),
            // periodic motion outside
            let got = if p.equilibrium == p.samples { "equilibrium" } else if p.periodic == p.samples { "periodic" } else { "mixed" };
            assert_eq!(got, pred, "a = {}, ψ = {}", p.a, p.psi);
        }
    }
    // the same run on one thread gives the same numbers
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    let one = pool.install(|| run(&sw, &spec, &|| {}).unwrap());
    assert_eq!(render_csv(&one).lines().map(strip_time).collect::<Vec<_>>(), render_csv(&rep).lines().map(strip_time).collect::<Vec<_>>());
}

/// A CSV row without its last field (cpu seconds).
fn strip_time(line: &str) -> String {
    line.rsplit_once(',').map(|(a, _)| a.to_string()).unwrap_or_default()
}
