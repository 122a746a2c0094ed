//! The campaign's problem: the grid of (a, ψ), the samples, the seed, the
//! integration budget, and the regimes a point lies in.

use std::f64::consts::TAU;


use crate::real::Real;
use crate::sim::Accuracy;
use crate::swimmer::Swimmer;
use crate::tolerances::REGIME_FACTOR;


/// Relative distance under which two periods are the same attractor.
pub const SAME_PERIOD: f64 = 1e-3;
/// Rotation distance (rad) under which two equilibria are the same.
pub const SAME_EQUILIBRIUM: f64 = 1e-3;

/// How long a classification may integrate (module docs).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Budget {
    /// t_settle = settle·(1/r + 1/a).
    pub settle: f64,
    /// t_search = search·2π/a + settle/r.
    pub search: f64,
    /// Re-runs of an unresolved sample, each with both times ×`growth`.
    pub retries: u32,
    /// Growth factor of the re-runs.
    pub growth: f64,
    /// Wall-clock budget of one classification, seconds (`None`: none).
    pub timeout_seconds: Option<f64>,
}

impl Default for Budget {
    fn default() -> Self {
        Budget { settle: 20.0, search: 6.0, retries: 2, growth: 4.0, timeout_seconds: Some(120.0) }
    }
}

impl Budget {
    /// (t_settle, t_search) for the swimmer's relaxation rate r at a.
    pub fn times(&self, r: f64, a: f64, scale: f64) -> (f64, f64) {
        (scale * self.settle * (1.0 / r + 1.0 / a), scale * (self.search * TAU / a + self.settle / r))
    }
}

/// The campaign's problem: where, how many, from which seed, how.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CampaignSpec {
    /// Mason numbers of the grid.
    pub a: Vec<f64>,
    /// Cone angles of the grid.
    pub psi: Vec<f64>,
    /// Random initial orientations per grid point.
    pub samples: usize,
    /// Seed of the random orientations.
    pub seed: u64,
    /// Integrator.
    pub accuracy: Accuracy,
    /// Time budget.
    pub budget: Budget,
}

impl CampaignSpec {
    /// The default grid: a from 0.002 to 20 (small a for swimmers with
    /// σ₂ ≳ 0.03, large a for σ₁ ≲ 1.5), ψ from 0.1 to π − 0.1 (both
    /// small-ψ ends), 100 samples as in the paper, DOP853 at 10⁻¹⁰.
    pub fn paper() -> Self {
        CampaignSpec {
            a: vec![0.002, 0.01, 0.05, 0.2, 1.0, 5.0, 20.0],
            psi: vec![0.1, 0.3, 0.6, 1.0, 1.3, 1.5, 1.65, 1.9, 2.3, 2.6, 2.85, 3.04],
            samples: 100,
            seed: 2019,
            accuracy: Accuracy::Dop853 { tol: 1e-10 },
            budget: Budget::default(),
        }
    }
    /// A small grid, one point per regime and one in between (the test
    /// suite's), 8 samples.
    pub fn small() -> Self {
        CampaignSpec { a: vec![0.005, 0.5, 10.0], psi: vec![0.15, 1.2, 2.2], samples: 8, ..Self::paper() }
    }
    /// The grid points in order (a outer, ψ inner).
    pub fn points(&self) -> Vec<(f64, f64)> {
        self.a.iter().flat_map(|&a| self.psi.iter().map(move |&p| (a, p))).collect()
    }
    /// Parses `a=0.01,0.1;psi=0.3,1.2` (either order), or the presets
    /// `paper` and `small`; keeps the other fields of `self`.
    pub fn with_grid(mut self, text: &str) -> Result<Self, String> {
        match text.trim() {
            "paper" | "default" => {
                let p = Self::paper();
                self.a = p.a;
                self.psi = p.psi;
                return Ok(self);
            }
            "small" => {
                let p = Self::small();
                self.a = p.a;
                self.psi = p.psi;
                return Ok(self);
            }
            _ => {}
        }
        let (mut a, mut psi) = (None, None);
        for part in text.split(';').map(str::trim).filter(|s| !s.is_empty()) {
            let (key, vals) = part
                .split_once('=')
                .ok_or_else(|| format!("--grid: `{part}` is not `a=…` or `psi=…` (example: a=0.01,0.1;psi=0.3,1.2)"))?;
            let nums: Result<Vec<f64>, String> = vals
                .split(',')
                .map(str::trim)
                .filter(|s| !s.is_empty())
                .map(|s| s.parse::<f64>().map_err(|_| format!("--grid: `{s}` in `{part}` is not a number")))
                .collect();
            let nums = nums?;
            if nums.is_empty() {
                return Err(format!("--grid: `{part}` lists no values"));
            }
            match key.trim() {
                "a" => {
                    if let Some(x) = nums.iter().find(|x| !(x.is_finite() && **x > 0.0)) {
                        return Err(format!("--grid: a = {x} must be finite and > 0"));
                    }
                    a = Some(nums);
                }
                "psi" | "ψ" => {
                    if let Some(x) = nums.iter().find(|x| !(**x > 0.0 && **x < std::f64::consts::PI)) {
                        return Err(format!("--grid: ψ = {x} must lie in (0, π)"));
                    }
                    psi = Some(nums);
                }
                other => return Err(format!("--grid: unknown key `{other}` (use a= and psi=)")),
            }
        }
        if let Some(a) = a {
            self.a = a;
        }
        if let Some(p) = psi {
            self.psi = p;
        }
        Ok(self)
    }
}

/// The numbers of a swimmer that decide its regimes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RegimeData {
    /// σ₁.
    pub sigma1: f64,
    /// σ₂.
    pub sigma2: f64,
    /// ι.
    pub iota: f64,
}

impl RegimeData {
    /// From derived data at any precision.
    pub fn of<R: Real>(d: &crate::swimmer::Derived<R>) -> Self {
        RegimeData { sigma1: d.sigma1.to_f64(), sigma2: d.sigma2.to_f64(), iota: d.iota.to_f64() }
    }
}

impl From<&Swimmer> for RegimeData {
    fn from(sw: &Swimmer) -> Self {
        RegimeData::of(&sw.d)
    }
}

/// The regime(s) (a, ψ) lies in, by the claims' own margins
/// ([`REGIME_FACTOR`]): `low-a`, `high-a`, `small-psi`, joined by `+`, or
/// `intermediate`.
pub fn regime(sw: &RegimeData, a: f64, psi: f64) -> String {
    let mut r = Vec::new();
    if a <= REGIME_FACTOR * sw.sigma2.min(sw.sigma1) {
        r.push("low-a");
    }
    if 1.0 / a <= REGIME_FACTOR / sw.sigma1 {
        r.push("high-a");
    }
    if psi.sin() <= REGIME_FACTOR {
        r.push("small-psi");
    }
    if r.is_empty() { "intermediate".into() } else { r.join("+") }
}
