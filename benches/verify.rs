//! The cost of a quick `verify` of a random swimmer: the quick study of every
//! claim on swimmers 0 … N−1 of the surveys of seed 2026 (`magswim survey
//! --seed 2026`), each run on one thread so that its wall time is its CPU
//! time; the median, the three costliest claims of each swimmer, and each
//! claim's mean study time over the swimmers (claims of 5 ms or more). The
//! exact proofs are computed once per process, before the first swimmer, and
//! are not counted (a `verify` process spends about 0.5 s on them).
//!
//! ```text
//! cargo bench --bench verify            # 20 swimmers
//! cargo bench --bench verify -- --quick # 5 swimmers
//! ```

use std::time::Instant;

use magswim::report::verify;
use magswim::survey::swimmer;

const SEED: u64 = 2026;

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let n = if quick { 5 } else { 20 };
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("a one-thread pool");
    // the proofs, once per process (the first verify computes them)
    let t = Instant::now();
    let _ = magswim::proofs::all();
    println!("exact proofs (once per process): {:.2} s\n", t.elapsed().as_secs_f64());
    println!("| job | σ₁ | σ₂ | ι | quick verify, 1 thread | costliest claims |");
    println!("|---|---|---|---|---|---|");
    let mut times = Vec::with_capacity(n);
    let mut per_claim: std::collections::BTreeMap<String, f64> = std::collections::BTreeMap::new();
    for j in 0..n {
        let sw = swimmer(SEED, j).expect("survey swimmer");
        let t = Instant::now();
        let r = pool.install(|| verify(&sw, true, &|_| {})).expect("quick verify");
        let s = t.elapsed().as_secs_f64();
        times.push(s);
        for c in &r.claims {
            *per_claim.entry(c.claim.clone()).or_insert(0.0) += c.seconds;
        }
        let mut c: Vec<(&str, f64)> = r.claims.iter().map(|c| (c.claim.as_str(), c.seconds)).collect();
        c.sort_by(|x, y| y.1.total_cmp(&x.1));
        let top: Vec<String> = c.iter().take(3).map(|(id, s)| format!("{id} {s:.2} s")).collect();
        println!("| {j} | {:.3} | {:.3} | {:.3} | {s:.2} s | {} |", sw.d.sigma1, sw.d.sigma2, sw.d.iota, top.join(", "));
    }
    let mut sorted = times.clone();
    sorted.sort_by(f64::total_cmp);
    let median = if n % 2 == 1 { sorted[n / 2] } else { 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]) };
    println!(
        "\nquick verify of {n} random swimmers (seed {SEED}), one thread: median {median:.2} s, min {:.2} s, max {:.2} s, total {:.1} s",
        sorted[0],
        sorted[n - 1],
        times.iter().sum::<f64>()
    );
    let mut claims: Vec<(String, f64)> = per_claim.into_iter().collect();
    claims.sort_by(|x, y| y.1.total_cmp(&x.1));
    println!("\n| claim | mean study time per swimmer |");
    println!("|---|---|");
    for (id, s) in claims.iter().filter(|(_, s)| *s / n as f64 >= 0.005) {
        println!("| {id} | {:.3} s |", s / n as f64);
    }
}
