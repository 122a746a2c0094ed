//! The declarative form of a claim: a [`Row`] is what the paper says
//! ([`ClaimInfo`]), where it applies ([`Regime`]), what the asymptotic
//! parameter is ([`Param`]), where it is measured ([`Design`]), on which
//! rungs of the accuracy ladder ([`Rungs`]), and the measurement itself (a
//! [`Measure`]). A section's `claims()` lists its rows; a printed claim and
//! its correction are two rows of the same measurement with a flag.

use super::regime::{OutOfRegime, Regime, eps_of};
use super::{Claim, ClaimInfo, Measure, Point, Comparison};
use crate::error::ClaimError;
use crate::sim::{Rung, Rungs, Sim, SimReal};
use crate::swimmer::Swimmer;

/// The x of a convergence study, read off a point.
#[derive(Clone, Copy, Debug)]
pub enum Param {
    /// No asymptotic parameter (identities, classifications): NaN.
    None,
    /// The Mason number a.
    A,
    /// 1/a.
    InvA,
    /// ε: the point's `eps` for a sweep, sin ψ for a block.
    Eps,
    /// The point's own expansion parameter `eps` (NaN when absent).
    OwnEps,
    /// The cone angle ψ (sweeps in ψ).
    Psi,
    /// A parameter of the claim's own, by a named function of the swimmer
    /// and the point (a distance to the swimmer's regime boundary).
    Custom(fn(&Swimmer, &Point) -> f64),
}

impl Param {
    /// The value at `pt`.
    pub fn value(self, sw: &Swimmer, pt: &Point) -> f64 {
        match self {
            Param::None => f64::NAN,
            Param::A => pt.a,
            Param::InvA => 1.0 / pt.a,
            Param::Eps => eps_of(pt),
            Param::OwnEps => pt.eps.unwrap_or(f64::NAN),
            Param::Psi => pt.psi,
            Param::Custom(f) => f(sw, pt),
        }
    }
}

/// The points a claim is measured at: its study (quick or full) and,
/// optionally, its own local study around a point for `check`.
#[derive(Clone, Copy)]
pub struct Design {
    /// The points of the convergence study (`quick`: the shorter one).
    pub study: fn(&Swimmer, bool) -> Vec<Point>,
    /// The points of the local study around a point (`None`: the engine's
    /// default, the parameter doubled and quadrupled).
    pub local: Option<fn(&Swimmer, &Point) -> Vec<Point>>,
}

impl Design {
    /// Measured once, at a generic point (algebraic identities).
    pub const ONCE: Design = Design { study: |_, _| vec![super::ANY], local: None };
    /// A study with the engine's default local study.
    pub const fn study(study: fn(&Swimmer, bool) -> Vec<Point>) -> Design {
        Design { study, local: None }
    }
    /// A study and a local study of its own.
    pub const fn with_local(study: fn(&Swimmer, bool) -> Vec<Point>, local: fn(&Swimmer, &Point) -> Vec<Point>) -> Design {
        Design { study, local: Some(local) }
    }
}

/// One claim, declared (module docs).
pub struct Row<M> {
    /// What the paper says.
    pub info: &'static ClaimInfo,
    /// Where it applies.
    pub regime: Regime,
    /// The x of its studies.
    pub param: Param,
    /// Where it is measured.
    pub design: Design,
    /// The rungs of the ladder its measurements use.
    pub rungs: Rungs,
    /// From this Mason number on, the measurements start no lower than
    /// these rungs (see [`Row::with_rungs_from`]).
    pub rungs_from: Option<(f64, Rungs)>,
    /// How the power of its studies is measured (see
    /// [`Row::formula_dependent`]).
    pub power_kind: super::power::PowerKind,
    /// The measurement.
    pub measure: M,
}

impl<M: Measure> Row<M> {
    /// An algebraic identity: everywhere, once, at the top rung (256 bits).
    pub fn identity(info: &'static ClaimInfo, measure: M) -> Self {
        Row {
            info,
            regime: Regime::Everywhere,
            param: Param::None,
            design: Design::ONCE,
            rungs: Rungs::new(Rung::TOP, Rung::TOP),
            rungs_from: None,
            power_kind: super::power::PowerKind::Rejudged,
            measure,
        }
    }
    /// A row with every field given.
    pub fn new(info: &'static ClaimInfo, regime: Regime, param: Param, design: Design, rungs: Rungs, measure: M) -> Self {
        Row { info, regime, param, design, rungs, rungs_from: None, power_kind: super::power::PowerKind::Rejudged, measure }
    }
    /// From Mason number `a_min` on, the measurements start at
    /// `rungs.first` and may climb to `rungs.last`: where the measurement
    /// changes method there (the orbit by averaging and Newton's method at
    /// large a), and the f64 rungs of that method would agree with each other
    /// while sharing an error the ladder cannot see.
    pub fn with_rungs_from(mut self, a_min: f64, rungs: Rungs) -> Self {
        self.rungs_from = Some((a_min, rungs));
        self
    }
    /// The measurement uses the formula under test (subtracts it, starts
    /// from it, is normalised by it): the power of re-judging its fixed
    /// measurements is marked as such ([`super::power::PowerKind`]).
    pub fn formula_dependent(mut self) -> Self {
        self.power_kind = super::power::PowerKind::FormulaDependent;
        self
    }
    /// Boxed, for a section's list.
    pub fn boxed(self) -> Box<dyn Claim>
    where
        M: 'static,
    {
        Box::new(self)
    }
}

impl<M: Measure> Measure for Row<M> {
    fn measure<R: SimReal>(&self, sim: &Sim<R>, pt: &Point) -> Result<Comparison<R>, ClaimError> {
        self.measure.measure(sim, pt)
    }
}

impl<M: Measure + 'static> Claim for Row<M> {
    fn info(&self) -> &ClaimInfo {
        self.info
    }
    fn applies(&self, sw: &Swimmer, pt: &Point) -> Result<(), OutOfRegime> {
        self.regime.check(sw, pt)
    }
    fn param_value(&self, sw: &Swimmer, pt: &Point) -> f64 {
        self.param.value(sw, pt)
    }
    fn study_points(&self, sw: &Swimmer, quick: bool) -> Vec<Point> {
        (self.design.study)(sw, quick)
    }
    fn local_points(&self, sw: &Swimmer, pt: &Point) -> Vec<Point> {
        match self.design.local {
            Some(f) => f(sw, pt),
            None => vec![*pt],
        }
    }
    fn rungs(&self) -> Rungs {
        self.rungs
    }
    fn power_kind(&self) -> super::power::PowerKind {
        self.power_kind
    }
    fn formula_uses(&self) -> &'static [super::FormulaUse] {
        self.measure.formula_uses()
    }
    fn planted(&self, name: &str, factor: f64) -> Option<Box<dyn Claim>> {
        let measure = self.measure.planted(name, factor)?;
        let Row { info, regime, param, design, rungs, rungs_from, power_kind, .. } = *self;
        Some(Box::new(Row { info, regime, param, design, rungs, rungs_from, power_kind, measure }))
    }
    fn rungs_at(&self, pt: &Point, rungs: Rungs) -> Rungs {
        match self.rungs_from {
            Some((a_min, from)) if pt.a >= a_min => {
                let started = rungs.starting_at(from.first);
                Rungs::new(started.first, started.last.max(from.last))
            }
            _ => rungs,
        }
    }
}
