//! Every tolerance and verdict threshold of the crate, each with the reason
//! for its size. Nothing is tuned per claim: claims take their thresholds from
//! here and from their own claimed order.

/// Largest relative asymmetry ‖X − Xᵀ‖_F/‖X‖_F accepted in a drag or mobility
/// matrix. The paper's own drag matrix (appendix B) is asymmetric at 4·10⁻⁴
/// (0.1433 vs 0.1427), the discretisation error of the Nyström code that made
/// it; 10⁻² leaves room for coarser solvers and still rejects a transposed or
/// mistyped block.
pub const MAX_RELATIVE_ASYMMETRY: f64 = 1e-2;

/// Smallest relative gap (σ₁ − σ₂)/σ₁ for which β₁, β₂ and ζ are computed.
/// The singular vectors move by δP/(σ₁ − σ₂): at a gap of 10⁻⁶ the f64
/// frames are still good to about 10⁻¹⁰, below that they are noise.
pub const MIN_SINGULAR_GAP: f64 = 1e-6;

/// Smallest σ₂/σ₁: below it P is numerically of rank one.
pub const MIN_SIGMA_RATIO: f64 = 1e-9;

/// Default step budget of one integration call: far more than any claim
/// needs (the longest, the drift rate at a = 100, takes about 10⁷ steps), so
/// it only stops runaway runs.
pub const DEFAULT_MAX_STEPS: usize = 50_000_000;

/// Identity and algebraic claims hold "to the working precision": the
/// residual may be this many ulps (2^(1−bits)) of the data's scale. The
/// computations behind them are a few hundred operations deep, each with a
/// relative error of one ulp, and the swimmer's data are O(1) conditioned.
pub const IDENTITY_ULPS: f64 = 1e4;

/// A measurement's integration error must be at least this many times
/// smaller than the asymptotic error it is compared with, so that the
/// fitted order is the claim's and not the integrator's.
pub const INTEGRATION_MARGIN: f64 = 1e3;

/// A fitted order is accepted as the claimed order `p` when it is at least
/// `p − ORDER_SLACK` over the [`TAIL_POINTS`] values of the study nearest the
/// limit (exponents are judged by their own precision instead:
/// [`EXPONENT_STDERRS`], [`EXPONENT_NEXT_ORDER_FACTOR`],
/// [`EXPONENT_RESOLUTION`]).
/// The slack covers the pre-asymptotic curvature of a log–log line over a
/// decade or two of the parameter, where the next term of the expansion still
/// bends the fit by a few tenths. It is fixed: the fit's own uncertainty never
/// widens it (a noisier fit is not easier to accept; see [`FIT_NOISE_LIMIT`]).
pub const ORDER_SLACK: f64 = 0.3;

/// Standard errors of the tail fit in the precision of a measured exponent
/// (`low-a/infinite-period`, `small-psi/limits`, `…/limits-low-a`,
/// `high-a/guiding-system`). The tail fit has [`TAIL_POINTS`] values, one
/// degree of freedom: its standard error is itself uncertain by a factor of
/// order one, so three of them, not two.
pub const EXPONENT_STDERRS: f64 = 3.0;

/// Multiple of the change of the local exponent between the last two windows
/// of a study (the window before the tail and the tail, one parameter value
/// apart) counted as the next-order correction still in the tail exponent.
/// A quantity C pᵉ(1 + c pᵏ + …) has local exponents e + c k pᵏ + …; with
/// parameter values a factor 2 apart the correction left in the tail is
/// Δ·r/(1 − r), r = 2⁻ᵏ, where Δ is the change between the windows: at most
/// Δ for k ≥ 1, 2Δ for k ≈ 0.58, 4Δ for k ≈ 0.32. Four, because not every
/// study's correction is regular: at small a the infinite period's boundary
/// sits O(a) from the printed π/2 ± ι, so T ∝ (δψ + O(a))^(−1/2), whose
/// correction grows relative to δψ⁰ towards the smallest δψ. On a random
/// swimmer (σ₁ = 1.054, σ₂ = 0.297, ι = 0.293) the tail exponent −0.5248
/// was 3.5 times the last change (−0.5318 → −0.5248) from −1/2, which a
/// factor two called a refutation of a true law. A change either way counts:
/// at the end of a study a true law's local exponent can leave the claimed
/// one too (the generic body's infinite period at the smallest δψ), and the
/// study is then too imprecise to decide, not refuted. An exponent off by
/// 0.1 is still refuted wherever the true one is confirmed
/// ([`EXPONENT_RESOLUTION`]).
pub const EXPONENT_NEXT_ORDER_FACTOR: f64 = 4.0;

/// Bound on the next-order correction of a local exponent, per unit of the
/// parameter nearest the limit measured in units of the study's first one
/// (x_near/x_first; a study starts where its expansion begins to hold, at a
/// point chosen from the swimmer's own rates). A quantity C xᵉ(1 + c x + …)
/// has local exponents e + c x + …; the exponent nearest the limit is
/// credited a precision of at least this times x_near/x_first, whatever the
/// change between windows says. That change ([`EXPONENT_NEXT_ORDER_FACTOR`])
/// measures the correction only where one power dominates it: where two
/// corrections of opposite signs make the local exponent level off, it
/// vanishes while the offset does not. On a random swimmer (survey seed
/// 2026, job 41: σ₁ = 0.176, σ₂ = 0.145, ι = 1.19) the guiding system's
/// distance had local exponents 1.0126 and 1.0128 over the last two windows
/// of its quick study (1/a from 0.5 to 0.0625, x_near/x_first = 1/8): a
/// change of 2·10⁻⁴ against an offset of 0.013, and its true law was refuted
/// against the precision ±0.009. 0.2 credits it ±0.025. A bound in 1/a
/// itself would not do: the near-degenerate ellipsoid's studies end at
/// 1/a = 0.5 (its rates are 0.018), where the expansion in σ/a is already
/// good. An exponent off by 0.1 is still refuted by every study whose last
/// point is at most half its first (all of them: quick studies span a factor
/// 8, the infinite period's 32).
pub const EXPONENT_NEXT_ORDER_SPAN: f64 = 0.2;

/// Finest precision credited to a measured exponent: the local exponents of
/// the studies' measurements wander below it for reasons no fit sees. The
/// largest guiding-system distance is a refined sampled peak, biased by up
/// to 1 − cos(π/64) = 1.2·10⁻³ by an amount that moves with the slow phase,
/// 9·10⁻⁴ in the exponent over a tail window (a factor 4 in 1/a); the
/// triaxial ellipsoid's tail exponent 1.0004 ± 0.0001 is that. A tenth of
/// [`EXPONENT_RESOLUTION`]: an exponent off by 0.01 is still refuted.
pub const EXPONENT_PRECISION_FLOOR: f64 = 5e-3;

/// Coarsest precision with which a measured exponent confirms the claimed
/// one: the precision must be at most half the smallest error an exponent
/// study must refute, 0.1 (an exponent off by a sixth or a quarter is a
/// different law), so that the claimed exponent ± 0.1 falls outside it
/// whenever the true one is confirmed. A study measuring its exponent more
/// coarsely is `inconclusive` and extends.
pub const EXPONENT_RESOLUTION: f64 = 0.05;

/// Largest standard error of a fitted order for which the fit decides. A
/// log–log line through errors that follow a power law has a standard error
/// of a few hundredths; one above 0.25 means the errors do not follow any
/// single power (a sign change of the error inside the study, a plateau
/// starting, noise from the measurement), and an order read off it could be
/// wrong by the slack itself. Such a study is `inconclusive` (after extending
/// itself), never confirmed.
pub const FIT_NOISE_LIMIT: f64 = 0.25;

/// Distinct parameter values at the end of a study nearest the limit that
/// are fitted on their own. A formula with a wrong constant or term has an
/// error that stops shrinking once the wrong part dominates, and it dominates
/// first at the smallest parameter: three values (a factor 4 in the
/// parameter) see that turn even when a fit over the whole study averages it
/// away.
pub const TAIL_POINTS: usize = 3;

/// Fewest distinct resolved parameter values for a study to decide: the
/// whole-study fit and the tail fit then share at most all but one point.
pub const MIN_STUDY_POINTS: usize = 4;

/// An error that changes sign between two parameter values p₁ > p₂ of a
/// study is pre-asymptotic there: next to its zero it is smaller than its
/// leading term and its local slope is meaningless. For e = c₁p − c₂p² the
/// local order at p is 1 + p/(p* − p), within the slack 0.3 of 1 only for
/// p ≤ p*/4.3; the points at most p₁/4 are fitted (p* < p₁, so they are
/// at least that far beyond the zero).
pub const SIGN_CHANGE_MARGIN: f64 = 4.0;

/// The error of a study "changes sign" between consecutive parameter values
/// when the cosine of the angle between its difference vectors is below
/// this (for a scalar, −1: a sign flip). A vector whose direction drifts
/// (samples at other phases of the motion at each parameter) turns by less
/// than 120° between neighbours; a reversal is a zero crossing.
pub const SIGN_CHANGE_ANGLE_COS: f64 = -0.5;

/// A tail fit short of the claimed order is `inconclusive` instead of
/// `refuted` when its order is closer to the claimed one than the fit over
/// the preceding window by more than this (the error is still converging,
/// as past a sign change) and the error still decreases towards the limit. A
/// wrong constant or term does the opposite: the local order falls towards
/// 0 as the wrong part takes over. The step is the scatter of local orders of
/// clean power laws measured in the studies (a few hundredths) times three.
pub const CONVERGING_ORDER_STEP: f64 = 0.1;

/// Largest standard error of a tail fit that decides against the fit over
/// the whole study. A study whose whole-study order is short of the claimed
/// one even two standard errors up is refuted, unless its tail confirms
/// with at most this standard error while the local order approaches the
/// claimed one (the tail no farther from it than the window before): the
/// error then reaches its law after a long pre-asymptotic range (measured
/// on x/(1 + x/x₀), an O(x) error bent below x₀, on eight halvings from
/// 20x₀: the whole study reads 0.394 ± 0.055, the tail 0.755 ± 0.036, the
/// preceding window less; it was refuted). A wrong constant or term does the opposite: the local
/// order falls towards the limit, and the tail refutes. The bound is the
/// "few hundredths" of a clean power law's fit (see [`FIT_NOISE_LIMIT`]).
pub const APPROACH_TAIL_STDERR: f64 = 0.05;

/// Points a study adds towards the limit, in each block that cannot decide,
/// per round of extension.
pub const STUDY_EXTENSION: usize = 2;

/// Rounds of extension of a study that cannot decide (or has blocks that
/// cannot): each adds [`STUDY_EXTENSION`] points per undecided block, a
/// factor (ratio of the block's two smallest values)² further towards the
/// limit; two rounds reach a factor 16 beyond a halving study's end, where
/// the next-order term of a true claim has shrunk by 16 (order 1) or more.
/// A round that resolves no new point ends the extension (points further
/// towards the limit are dearer and no likelier to resolve).
pub const STUDY_EXTENSION_ROUNDS: usize = 2;

/// A study whose smallest error is above this fraction of the size of the
/// measured quantity is refuted whatever its slope: the prediction does not
/// approach the measurement. This applies to every claim with a nonzero
/// prediction, in the relative and the absolute norm alike (a prediction of 0
/// for a quantity of size 1 has relative error 1).
pub const RELATIVE_ERROR_CEILING: f64 = 0.5;

/// Relative accuracy with which the period finder closes an orbit on SO(3):
/// two section crossings belong to the same point of the orbit when the
/// rotation between them is below this angle (radians) — far above the
/// integration error, far below the distance between distinct crossings of
/// the section on a periodic orbit.
pub const PERIOD_CLOSURE_ANGLE: f64 = 1e-4;

/// An asymptotic parameter counts as small when it is at most this fraction
/// of its natural scale (a ≤ 0.3·min(σ₁, σ₂) for small a, 1/a ≤ 0.3/σ₁ for
/// large a, sin ψ ≤ 0.3): beyond it the first neglected term of an expansion
/// is commonly as large as the last kept one. Points beyond it are
/// `inconclusive` for a single-point `check`; studies stay well inside.
pub const REGIME_FACTOR: f64 = 0.3;

/// Distance in ψ (radians) kept from the regime boundary ψ = π/2 ± ι by the
/// claims that hold on one side of it: at finite a the boundary itself moves
/// by O(a/σ₂), and the period diverges at it.
pub const BOUNDARY_MARGIN: f64 = 0.1;

/// The classifications of section 3 (`low-a/regime-boundary`,
/// `low-a/equilibrium-interval-iota`) hold at a point whose distance in ψ
/// from every boundary is at least [`FOLD_NEAR`] and this factor times
/// a/σ₂: at finite a the boundary where the stable relative equilibrium
/// appears moves by O(a). Measured (the stable equilibria counted by
/// `fixed_points::all_equilibria` across π/2 ± ι, bisected), the shift is
/// at most 0.32·a/σ₂ on the five shipped swimmers, random swimmer (seed 7,
/// job 0), (seed 2026, job 41) and (seed 99, jobs 1–6) at a/σ₂ = 0.005:
/// 0.31 on (seed 99, job 4), 0.27 on `generic-body`, 6·10⁻⁵ on the paper's
/// helix, whose ζ = π makes the first order vanish (the shift there is
/// O(a²)).
pub const BOUNDARY_SHIFT_FACTOR: f64 = 2.0;

/// The distance in ψ from π/2 ± ι at which the classifications of
/// section 3 also integrate the long-time behaviour (there the period or the
/// relaxation time, ∝ 1/(a√δ), is still affordable): their studies classify
/// at this distance either side of π/2 ± ι, at
/// a = [`BOUNDARY_NEAR_A_PER_SIGMA`]·σ₂.
pub const BOUNDARY_NEAR: f64 = 1e-3;

/// The smallest distance in ψ from a boundary of section 3 at which the
/// classifications are judged. Their studies classify at this distance
/// either side of each boundary (π/2 ± ι, ι, π − ι), at
/// a = [`FOLD_A_PER_SIGMA`]·σ₂, where the boundary's O(a) shift
/// (≤ 0.32·a/σ₂, [`BOUNDARY_SHIFT_FACTOR`]) is 3·10⁻⁷, a thirtieth of it:
/// a boundary misplaced by 10⁻⁵ is refuted. There the relaxation time
/// ∝ 1/(a√δ) is ~10¹⁰, beyond any integration, and the class is read from
/// the set of relative equilibria ([`EQUILIBRIUM_SET_T_SETTLE`]).
pub const FOLD_NEAR: f64 = 1e-5;

/// a/σ₂ of the classification points [`FOLD_NEAR`] from each boundary.
pub const FOLD_A_PER_SIGMA: f64 = 1e-6;

/// Beyond this relaxation time (40/(a√|sin²ψ tan²ι − cos²ψ|) after the
/// inner layer), and at every a ≤ [`FOLD_A_PER_SIGMA`]·σ₂ (where a period
/// alone is ≥ 2π·10⁶/σ₂), the classifications of section 3 read the class from
/// the set of relative equilibria (`fixed_points::all_equilibria`, every
/// root of the reduced one-dimensional function): a stable one is
/// `equilibrium`, none at all `periodic` (the flow on the slow circle of
/// (dTlambda) without a fixed point), only unstable ones `unresolved`.
/// Below it they integrate the long-time behaviour. The points
/// [`BOUNDARY_NEAR`] from π/2 ± ι relax in ~10⁷, those [`FOLD_NEAR`] from a
/// boundary in ~10¹⁰.
pub const EQUILIBRIUM_SET_T_SETTLE: f64 = 1e9;

/// a/σ₂ of the classification points [`BOUNDARY_NEAR`] from π/2 ± ι: the
/// boundary's O(a) shift there is below 0.32·3·10⁻⁴ ≈ 10⁻⁴, a tenth of the
/// distance (see [`BOUNDARY_SHIFT_FACTOR`]). Classified in at most 0.16 s
/// per point (random swimmer (seed 99, job 4), by Radau IIA below
/// [`STIFF_A_MAX`]; 0.4 s at a/σ₂ = 10⁻⁴).
pub const BOUNDARY_NEAR_A_PER_SIGMA: f64 = 3e-4;

/// The long-time classifier calls a state a relative equilibrium when
/// |dQ/dt| < this × a after its relaxation time (the residual rotation of a
/// relative equilibrium is exactly 0; this leaves 10⁻⁶ for the tail of the
/// exponential approach).
pub const EQUILIBRIUM_SPEED: f64 = 1e-6;

/// A change in the number of (stable) relative equilibria along ψ, bracketed
/// to 10⁻¹² in ψ, happens "where an eigenvalue crosses zero" when some
/// equilibrium at the bracket has an eigenvalue with |Re μ| below this
/// fraction of the relaxation rate: at a fold |μ| ~ C √δψ ~ 10⁻⁶ C, at a
/// Hopf point |Re μ| ~ C δψ, far below 10⁻³ for any O(1)…O(10²) constant C,
/// while a genuine jump without a zero crossing keeps |Re μ| at the scale of
/// the rates. Where the enumeration loses a merging pair before its smallest
/// eigenvalue reaches that (near a Bogdanov–Takens point, a double zero, it
/// falls only like δψ^(1/4); random swimmer of seed 2026, job 61: 4.6·10⁻³,
/// 8.0·10⁻⁴, 5.7·10⁻⁴ at brackets 10⁻⁶, 10⁻⁹, 10⁻¹², a = 0.348, ψ ≈ 2.2434),
/// the change is a fold when the equilibria's index Σ sign det J is the same
/// on both sides: the pair that disappears has opposite signs of det J, so a
/// real eigenvalue crosses zero between them.
pub const ZERO_EIGENVALUE_FRACTION: f64 = 1e-3;

/// Smallest ι for which `low-a/infinite-period` is studied. The law
/// T ∝ δψ^(−1/2) holds for δψ ≪ 2ι (for δψ ≫ 2ι the formula itself goes as
/// δψ^(−1)), and δψ must stay ≫ the O(a) shift of the boundary: below
/// ι = 0.1 the window needs a < 10⁻⁵ and periods beyond 10⁷, out of reach of
/// a test; such swimmers are `inconclusive` for this claim, with the reason.
pub const MIN_IOTA_INFINITE_PERIOD: f64 = 0.1;

/// Mason number of `low-a/infinite-period` per unit of its smallest δψ and
/// of σ₂: a = 0.03·δ_min·σ₂. At finite a the transition sits O(a) from the
/// printed π/2 − ι, so T ∝ (δ − s·a)^(−1/2) and the local exponent at δ is
/// −1/2 · δ/(δ − s·a): off by about s·a/(2δ). At a = 0.002 σ₂ (δ_min/a ≈ 5)
/// a random swimmer (σ₁ = 2.61, σ₂ = 0.46, ι = 1.18) read −0.481 ± 0.001
/// nearest the limit, refuted against its precision ±0.008, while its
/// next-order term δ/(2|tan 2ι|) accounts for only 0.006 of the 0.019; at
/// a = 0.03·δ_min·σ₂ (16 times smaller) it reads −0.492, within ±0.031, and
/// the shift is below 10⁻³. Smaller a costs more: the period grows like
/// 1/a on the explicit rungs, and the stiff rungs below
/// [`STIFF_A_MAX`] take about 0.25 s a period (at 10⁻³·δ_min·σ₂ the quick
/// study took 3–10 s of CPU on the shipped swimmers against 3.3–4.8 s here).
pub const INFINITE_PERIOD_A_PER_DELTA: f64 = 0.03;

/// Length of the transient the small-sin ψ claims (section 5) discard, in
/// decades: they start on the first-order solution, an O(ε²) distance from the
/// attracting orbit, and integrate for (ln(1/ε) + this·ln 10)/r, r the slower
/// relaxation rate (the smaller eigenvalue of A), so the start has decayed to
/// 10⁻⁹ε³. The smallest error any of them resolves is the O(ε³) error of the
/// second-order prediction, whose constant is above 10⁻⁴ for every a they
/// sweep: the left-over transient stays 10⁵ times below it, far inside the
/// engine's margin of 10³.
pub const SMALL_PSI_TRANSIENT_DECADES: f64 = 9.0;
/// Large-a claims (section 4) need |cos ψ| at least this: the relaxation
/// rate of the guiding system is |cos ψ|·λ_min(A) and the mismatch x carries
/// 1/cos ψ, so near ψ = π/2 the transient grows without bound and the
/// first-order terms stop dominating; at 0.2 the paper helix's transient is
/// ~1200 time units, the longest the studies afford.
pub const HIGH_A_MIN_COS_PSI: f64 = 0.2;

/// Precision (bits) whose inner layer a small-a measurement that samples
/// the motion at given times waits out, at every rung: the top of
/// [`crate::sim::LADDER`], so that no rung samples before its own precision
/// has relaxed and all rungs sample the same times
/// ([`crate::measure::transient::inner_layer_sampled`]).
pub const INNER_LAYER_SAMPLING_BITS: u32 = 256;

/// e-folds of the guiding system's slowest relaxation waited before a
/// large-a measurement: the transient starts at O(1) (or O(1/a) from the
/// stable family) and must fall below 10⁻³ of the O(1/a)–O(1/a²) effects
/// measured; e⁻¹⁸ = 1.5·10⁻⁸ does that down to 1/a ~ 10⁻².
pub const HIGH_A_TRANSIENT_E_FOLDS: f64 = 18.0;

/// Horizon of `high-a/guiding-system`, in units of a/(σ₁σ₂): the time over
/// which the second-order drift turns the frame by O(sin²ψ/cos ι) rad, so a
/// wrong or missing g⁽²⁾ would show as an O(1) distance, not O(1/a).
pub const GUIDE_HORIZON: f64 = 1.0;

/// Samples per field turn for the largest distance of
/// `high-a/guiding-system`: the distance oscillates at the field's
/// frequency; 8 samples per turn see its maximum to within cos(π/8) ≈ 8 %,
/// the same fraction at every a, so the fitted exponent is unaffected.
pub const GUIDE_SAMPLES_PER_TURN: usize = 8;

/// The drift-rate fit covers the time in which the predicted drift turns τ
/// by this many radians: long enough for thousands of samples (a/2π per
/// unit time), short enough that the study stays within seconds.
pub const DRIFT_WINDOW: f64 = 0.1;

/// Default source depth λ of the method of fundamental solutions on
/// ellipsoids: the Stokeslets sit on the confocal ellipsoid whose smallest
/// semi-axis is λ times the body's (the convergence study in
/// [`crate::stokes`] shows λ between 0.3 and 0.5 converging alike, 0.7 ten
/// times slower).
pub const MFS_DEPTH_ELLIPSOID: f64 = 0.5;

/// Default source depth λ on the helical rod: Stokeslets on the capsule of
/// radius λρ about the centreline (see the study in [`crate::stokes`]).
pub const MFS_DEPTH_HELIX: f64 = 0.3;

/// Default number of collocation points on an ellipsoid: the prolate
/// spheroid 2:1 is then within 10⁻⁵ of Chwang & Wu (study in
/// [`crate::stokes`]).
pub const MFS_POINTS_ELLIPSOID: usize = 1200;

/// Default number of collocation points on the helical rod: the paper's
/// helix is then within 1 % of every printed entry above 0.1 (study in
/// [`crate::stokes`]).
pub const MFS_POINTS_HELIX: usize = 1300;

/// Largest number M of collocation points accepted: the dense matrix (3M
/// rows, at most 3M columns) then takes at most 3.5 GB, a seventh of the
/// machine's memory. On the helix M is about 1.7 × the Stokeslets, so this
/// allows up to about 4000 Stokeslets (two minutes on two cores).
pub const MFS_MAX_POINTS: usize = 7000;

/// Helix grids: the spacing between rings along the rod is this fraction of
/// the spacing around it. Found by the study in [`crate::stokes`]: at equal
/// cost, 0.7 is three times more accurate than square cells (1.0), which
/// under-resolve the variation along the coils, and than 0.6, which
/// under-resolves the circumference.
pub const MFS_HELIX_RING_ASPECT: f64 = 0.7;

/// Helix grids: the collocation grid has this many times more points around
/// the rod than the source grid (about 1.7 times the points), and the
/// system is solved in the least-squares sense. A square system (as many
/// points as Stokeslets) converges erratically on the helix: at some
/// resolutions the collocation matrix is nearly singular for the rotation
/// about the two-fold axis (coefficients 100 times larger, D₁₄ off by 60 %);
/// oversampling removes that at a third of the cost of the square system of
/// the same accuracy.
pub const MFS_HELIX_OVERSAMPLING: f64 = 1.3;

/// `swimmer compare` and the helix validation judge the entries of a given
/// drag matrix whose magnitude exceeds this (every entry of the printed D
/// larger than 0.1 in magnitude): smaller entries are printed
/// with 4 decimals, so their relative error is set by rounding, not by the
/// solver.
pub const DRAG_COMPARE_THRESHOLD: f64 = 0.1;

/// Largest relative error accepted per entry above
/// [`DRAG_COMPARE_THRESHOLD`] against the paper's drag matrix. The
/// paper's matrix itself is asymmetric by up to 0.4 % (D₁₄ = 0.1433,
/// D₄₁ = 0.1427), its own discretisation error.
pub const PAPER_DRAG_RELATIVE: f64 = 1e-2;

/// Relative accuracy required of the sphere against Stokes' 6π, 8π.
pub const SPHERE_DRAG_RELATIVE: f64 = 1e-4;

/// Relative accuracy required against Chwang & Wu's spheroid.
pub const SPHEROID_DRAG_RELATIVE: f64 = 1e-3;

/// Hard accuracy gate of a computed cycle: its trivial Floquet multiplier
/// (exactly 1 for an autonomous flow, the phase direction) must be within
/// this of 1, or the point is refused. The monodromy is integrated with the
/// flow at DOP853 tolerances 10⁻¹²…10⁻¹⁰, which leaves |μ₁ − 1| at 10⁻⁹ or
/// below on every branch computed (measured: `tests/orbits.rs`); 10⁻⁶ is
/// three orders above that and still far below the distance from the unit
/// circle at which the stability of a cycle is read.
pub const FLOQUET_TRIVIAL_GATE: f64 = 1e-6;

/// Special points of a branch are located by bisection until the arclength
/// bracket is this fraction of the continuation step: 2⁻³⁰, where the
/// bracket in the parameter is below the resolution of the test functions
/// computed from an f64 monodromy.
pub const CONTINUATION_LOCATE_TOL: f64 = 1e-9;

/// Multiple shooting: the number of segments is chosen so that no segment
/// stretches or contracts a perturbation by more than this factor. The
/// segment monodromies are integrated to a relative accuracy of about
/// 10⁻¹²; a factor of 10⁴ leaves every transverse block resolved to 10⁻⁸
/// relative, and keeps the Newton matrix of an unstable cycle conditioned
/// like 10⁴ per segment instead of like its multiplier (10¹¹ and more on
/// the time-reversed small-a branches).
pub const SHOOTING_SEGMENT_GROWTH: f64 = 1e4;

/// A computed cycle closes to this (radians of rotation, the largest
/// closure residual Log(X_{i+1}ᵀ Y_i) over its segments), and Newton's
/// method for cycles stops below it. DOP853 at 10⁻¹² carries a global error
/// of 10⁻¹¹…10⁻⁹ over the periods continued (10² … 10⁶ time units, the
/// longest near the regime boundary), so a smaller residual would be a
/// cycle of the discretised flow only.
pub const CYCLE_CLOSURE_TOL: f64 = 1e-9;

/// Branch against direct integration: the period finder's SO(3) period
/// (section crossings on dense output at 10⁻¹²) and the branch's (Newton
/// on the shooting equations at 10⁻¹²) agree to this relative difference.
/// Both carry errors of about 10⁻¹¹ relative; 10⁻⁸ leaves room for the
/// longest periods and is far below every difference a wrong cycle makes.
pub const BRANCH_DIRECT_PERIOD_REL: f64 = 1e-8;

/// The point where the period finder stops, flowed for the branch's period,
/// returns to itself within this angle (radians) when it lies on the
/// branch's cycle: the transient has decayed to the working precision and
/// the flow over one period adds about 10⁻¹⁰.
pub const BRANCH_DIRECT_CLOSURE: f64 = 1e-7;

/// The multipliers of a cycle's time-reversal partner are the inverses of
/// its own: |ln|μ̃ᵢ| + ln|μ_σ(i)|| below this. Both sets are computed on
/// segments stretching by at most [`SHOOTING_SEGMENT_GROWTH`], with a
/// relative accuracy of about 10⁻⁸ each.
pub const SYMMETRY_LN_MULTIPLIER_TOL: f64 = 1e-6;

/// Radius δ of the box of section coordinates (Cayley coordinates of SO(3),
/// radians at small ξ) in which a proved periodic orbit is proved unique
/// (`magswim prove-orbit`). The candidate from DOP853 at 10⁻¹³ and one
/// validated return lie within ~10⁻¹² of the fixed point; 10⁻⁹ leaves that
/// margin a thousandfold. The enclosure of DP over the box widens in
/// proportion to δ (about 2·10⁻⁴ at 10⁻⁹ on the paper helix), and that width
/// is the contraction factor of the Krawczyk operator on the small boxes of
/// the tight stage.
pub const PROOF_BOX_RADIUS: f64 = 1e-9;

/// The Lagrange remainder h^{q+1} V⁽q+1⁾(B, 𝒱) of the derivative of a
/// validated step (`magswim prove-orbit`) stays below this: it widens the
/// Jacobian that multiplies the set, and the derivative of the Poincaré map
/// through it; 10⁻¹⁴ is a few ulps of the f64 balls it lives in.
pub const PROOF_JACOBIAN_REMAINDER: f64 = 1e-14;

/// The radius of the Jacobian enclosure of a validated step stays below this
/// times its largest entry, plus 10³ times the radius of the set (whose
/// own spread widens the Jacobian in proportion), else the step is
/// halved: over long steps the
/// series of a strongly contracting mode cancels, and its f64 rounding would
/// widen the derivative of the Poincaré map beyond use.
pub const PROOF_JACOBIAN_WIDTH: f64 = 1e-9;

/// At most this many validated returns at the working precision refine the
/// point of the tight stage of `magswim prove-orbit` (each pass multiplies
/// the defect |P(x̂) − x̂| by the contraction of P: ~10⁻¹⁰ at a = 0.0159,
/// ~10⁻³⁰⁰ at a = 10⁻³ on the paper helix), so that 256 bits are reached
/// from the f64 point where the orbit is least attracting.
pub const PROOF_MAX_PASSES: usize = 8;
/// Tolerance of the micro-integrator of stroboscopic averaging (Taylor in
/// f64, [`crate::multiscale`]): 10⁻¹⁵ per step. The averaged field divides differences of strobes by T = 2π/a,
/// amplifying their error by Σ|dₖ|·2/T ≈ 0.3 a (stencil n = 3): at a = 10⁴
/// the field then carries ~3·10⁻¹², far below the macro tolerance.
pub const STROBOSCOPIC_MICRO_TOL: f64 = 1e-15;

/// Local tolerance of the macro steps of stroboscopic averaging (max-abs
/// over Q e₁, Q e₃) at which the averaged state is a measurement in its own
/// right (validated against direct integration in `tests/multiscale.rs`).
/// Where it only starts Newton's method on the orbit, the looser
/// [`STROBOSCOPIC_START_TOL`] is used.
pub const STROBOSCOPIC_MACRO_TOL: f64 = 1e-10;

/// Local tolerance of the macro steps of `multiscale::stroboscopic_state`,
/// whose state only starts Newton's method on the periodic orbit (the
/// large-a rungs of `high-a/alignment`, `high-a/mismatch` and
/// `high-a/drift-rate`). Newton's method converges to the orbit of the full
/// (sysQ) from anywhere well inside its basin, so the averaging error never
/// reaches a measurement: from the alignment's start (Q(0) = I) at a = 10⁴
/// the averaged state is within 2·10⁻⁶ at 10⁻⁸ (383 macro steps, 0.09 s)
/// and within 5·10⁻⁸ at [`STROBOSCOPIC_MACRO_TOL`] (941 steps, 0.24 s),
/// and Newton's method at 128 bits takes one step more.
pub const STROBOSCOPIC_START_TOL: f64 = 1e-8;

/// Local tolerance of the averaging that starts Newton's method for
/// `high-a/alignment` from [`MULTISCALE_A_MIN`] on
/// ([`crate::multiscale::StartAveraging::ALIGNMENT`], with the stencil of
/// [`ALIGNMENT_START_STENCIL`]). Its start, Q(0) = I, lies near the
/// repelling family at ψ = π − 0.5 and off both families at ψ = 0.5, and the
/// averaging's macro steps follow the escape. The alignment reads the
/// largest angle over a whole field period, which does not depend on where
/// on the orbit the start falls, and Newton's method needs its start only
/// inside the basin: at an MPFR rung it first converges in f64
/// (`measure::return_map::orbit_point_from_afar`), from ~10⁻⁸–10⁻⁶ (residual of the return
/// map at this start) to ~10⁻¹⁵ in one or two steps, then takes four or five
/// chord steps' returns at 128 bits. On random swimmer 12 of seed 2026, at
/// a = 10³ and 10⁴, ψ = 0.5: 322 and 520 macro steps at
/// [`STROBOSCOPIC_START_TOL`] (11 676 and 18 804 field turns integrated),
/// 140 and 237 at 10⁻⁶ with n = 3 (5 160 and 8 688), 70 and 120 here
/// (1 880 and 3 008); at ψ = π − 0.5, 116 and 175, 53 and 77 (2 028 and
/// 2 928), 29 and 40 here (848 and 1 088). The averaged state is then
/// 2·10⁻²–4·10⁻² from that of a run at 10⁻¹⁰ (its phase along the orbit),
/// and every point of the quick studies of random swimmers 0–19 gave the
/// same measurement to the f64 print as from the start at 10⁻⁶ (the 192-bit
/// values moved by 10⁻⁵⁵ of themselves). The mismatch, a mean over 32
/// samples of a field period, moved by 1.3·10⁻¹⁰ of itself from a start at
/// 10⁻⁶ and keeps [`STROBOSCOPIC_START_TOL`].
/// Test: `claims::high_a::tests::the_alignment_is_the_same_from_either_averaged_start`.
pub const ALIGNMENT_START_TOL: f64 = 1e-4;

/// Half stencil n of the averaged field of the alignment's start
/// ([`crate::multiscale::StartAveraging::ALIGNMENT`]): central differences
/// of order 2n = 4, 4 field turns an evaluation instead of 6 (n = 3). From
/// [`MULTISCALE_A_MIN`] on the stencil's error, O((2π/a)⁴), is below 2·10⁻⁵
/// of the slow field.
pub const ALIGNMENT_START_STENCIL: usize = 2;

/// How far above the error of the averaged field (0.3 a ×
/// [`STROBOSCOPIC_MICRO_TOL`], from its strobes) the macro tolerance of
/// `multiscale::stroboscopic_state` stays (`multiscale::macro_tol`).
pub const STROBOSCOPIC_NOISE_MARGIN: f64 = 30.0;

/// From this Mason number on, the large-a claims measured on the periodic
/// orbit after the transient (`high-a/drift-rate`, `high-a/alignment`,
/// `high-a/mismatch`) take the transient by stroboscopic averaging and the
/// orbit by Newton's method at every rung (`multiscale::orbit_multiscale`),
/// at a cost independent of a. Below it the transient is integrated
/// directly: the averaged field's stencil error O(T⁶) = O((2π/a)⁶) is then
/// no longer small (0.06 at a = 10), and direct integration is cheap there
/// (0.3 s at a = 20).
pub const MULTISCALE_A_MIN: f64 = 100.0;

/// From this Mason number on, `high-a/drift-rate` is measured on the
/// periodic orbit found by Newton's method at 128 bits, checked at 192
/// ([`crate::claims::high_a::ORBIT_NEWTON_RUNGS`]); below
/// [`MULTISCALE_A_MIN`] its transient is integrated directly in f64 first.
/// Below it the f64 rungs fit τ over the window of [`DRIFT_WINDOW`], whose
/// length grows like a and whose field turns like a²: 0.15 s a rung at
/// a = 40 and 0.5 s at a = 80, against 0.05 s for both MPFR rungs on the
/// orbit, whose slope carries an integration error of ~10⁻³⁰ instead of
/// ~10⁻⁷. The study's points below it keep the window's fit, a method
/// independent of the orbit's.
pub const DRIFT_ORBIT_A_MIN: f64 = 30.0;

/// Up to this many field turns, [`crate::multiscale::stroboscopic_state`]
/// integrates the transient directly (Taylor in f64 at
/// [`STROBOSCOPIC_MICRO_TOL`], the averaging's micro-integrator) instead of
/// averaging it: each macro step of the averaging integrates 36 field turns
/// (six evaluations of a stencil of six turns), and its steps follow the
/// relaxation, so it integrated more turns than the transient spans below
/// about 10⁴ of them. Measured on random swimmer (seed 7, job 0), the
/// transient of `high-a/alignment` at a = 120, 240, 480: 20 244, 22 692 and
/// 25 716 turns averaged for 2 175, 4 350 and 8 701 spanned; of
/// `high-a/mismatch` at a = 120, 240: 5 952 and 4 404 for 3 151 and 6 302.
/// Either start only seeds Newton's method on the orbit, which converges to
/// the same orbit (`tests/multiscale.rs`, `short_transients_are_integrated_directly`:
/// the two states agree within the averaging's error estimate).
pub const MULTISCALE_DIRECT_TURNS: u64 = 10_000;

/// Below this Mason number every f64 integration of the motion (the f64
/// rungs of the claims' studies, `magswim period` in f64) runs Radau IIA
/// instead of the explicit DOP853 and Taylor methods: the problem is stiff
/// there (relaxation rate O(1), motion at rate a), the explicit methods'
/// step count grows as 1/a, and the claims engine does not climb to the
/// MPFR rungs, whose Taylor method is explicit ([`crate::claims::engine`]).
/// For one period alone the cross-over is lower (`cargo bench --bench
/// multiscale`, ψ = 0.2: at a = 10⁻⁴ DOP853 takes 10 ms, 1 979 steps, and
/// Radau 16 ms; at 10⁻⁵ DOP853 153 ms, 18 928 steps, and Radau 36 ms), but a
/// study's measurement must resolve an error O(a) of a quantity divided by
/// a: between 2·10⁻⁵ and 10⁻⁴ the explicit f64 rungs did not (DOP853 at
/// 10⁻¹² against the Taylor rung), and `low-a/pb1` climbed to 128 bits at
/// each such point: 8.9 s of its quick study on a random swimmer (σ₁ = 2.61,
/// σ₂ = 0.46), against 0.54 s with Radau from 10⁻⁴, the same points
/// resolved and its order unchanged to seven digits. (Below 2·10⁻⁵ it was
/// Radau already.)
pub const STIFF_A_MAX: f64 = 1e-4;

/// Local tolerance of the Radau IIA period measurement (f64). With the
/// order-5 Hermite dense output the section crossings are located to about
/// the same relative accuracy, far below the O(a) relative errors of the
/// low-a period law down to a = 10⁻⁹.
pub const RADAU_PERIOD_TOL: f64 = 1e-11;

/// Steps of the probe run from which the cost of a request is extrapolated
/// (the rate is taken over the second half, after the step size has grown
/// out of the initial transient).
pub const MULTISCALE_PROBE_STEPS: usize = 4000;

/// Wall-clock cap of the probe run, seconds (MPFR steps take milliseconds).
pub const MULTISCALE_PROBE_SECONDS: f64 = 0.3;
