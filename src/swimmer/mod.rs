//! The swimmer: a rigid permanent magnet described by its drag or mobility
//! matrix and its magnetic moment (section 2 and appendix B of the paper).
//!
//! A [`Swimmer`] is validated on construction: every problem with its
//! matrices or its moment is a typed [`SwimmerError`], never a panic or a
//! wrong number. Its derived data ([`Derived`]) are computed in f64 once, and
//! at any MPFR precision on demand from the decimals as written in the file
//! ([`Swimmer::derived_at`]).
//!
//! The file format is documented in [`file`](mod@file).

pub mod derived;
pub mod file;
pub mod random;

pub use derived::Derived;

use nalgebra::{DMatrix, Matrix3, SymmetricEigen, Vector3};

use crate::error::SwimmerError;
use crate::real::Real;
use crate::tolerances::{MAX_RELATIVE_ASYMMETRY, MIN_SIGMA_RATIO, MIN_SINGULAR_GAP};

/// A number as written in a swimmer file, with its f64 value.
#[derive(Clone, Debug, PartialEq)]
pub struct Decimal {
    /// The decimal text (underscores removed).
    pub text: String,
    /// Its f64 value.
    pub value: f64,
}

impl Decimal {
    /// From an f64 (shortest round-trip text).
    pub fn from_f64(x: f64) -> Self {
        Decimal { text: format!("{x:?}"), value: x }
    }
    /// From text; `None` unless it is a finite decimal.
    pub fn parse(text: &str) -> Option<Self> {
        let t: String = text.trim().chars().filter(|&c| c != '_').collect();
        let value: f64 = t.parse().ok()?;
        value.is_finite().then_some(Decimal { text: t, value })
    }
}

/// Which matrix the file gives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MatrixKind {
    /// 6×6 drag (resistance) matrix D; M = ½D⁻¹ + ½D⁻ᵀ.
    Drag,
    /// 6×6 mobility matrix M (symmetrised).
    Mobility,
    /// 3×3 rotational mobility block M₂₂ (symmetrised).
    RotationalMobility,
}

impl MatrixKind {
    /// Expected size.
    pub fn size(self) -> usize {
        match self {
            MatrixKind::Drag | MatrixKind::Mobility => 6,
            MatrixKind::RotationalMobility => 3,
        }
    }
    /// Name of the TOML table.
    pub fn table(self) -> &'static str {
        match self {
            MatrixKind::Drag => "drag",
            MatrixKind::Mobility => "mobility",
            MatrixKind::RotationalMobility => "rotational_mobility",
        }
    }
    fn what(self) -> &'static str {
        match self {
            MatrixKind::Drag => "the drag matrix D",
            MatrixKind::Mobility => "the mobility matrix M",
            MatrixKind::RotationalMobility => "the rotational mobility M₂₂",
        }
    }
}

/// Optional description of the body's shape (informative; `swimmer compare`
/// computes the drag matrix from it).
#[derive(Clone, Debug, Default, PartialEq, serde::Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    /// `helix`, `sphere`, `spheroid`, …
    pub kind: String,
    /// Helix radius r.
    pub radius: Option<f64>,
    /// Helix pitch p.
    pub pitch: Option<f64>,
    /// Total arc length L of the centreline.
    pub length: Option<f64>,
    /// Rod radius ρ.
    pub rod_radius: Option<f64>,
    /// Semi-axes (spheroids, ellipsoids).
    pub semi_axes: Option<Vec<f64>>,
    /// Discretisation used to compute the matrix, if computed.
    pub discretisation: Option<String>,
    /// Number of Stokeslets of the computation (`magswim swimmer new`).
    pub points: Option<usize>,
    /// Source depth λ of the computation.
    pub source_depth: Option<f64>,
    /// Free text.
    pub notes: Option<String>,
}

/// A validated swimmer.
#[derive(Clone, Debug, PartialEq)]
pub struct Swimmer {
    /// Short name (`paper-helix`).
    pub name: String,
    /// One-paragraph description.
    pub description: String,
    /// Where the numbers come from.
    pub source: Option<String>,
    /// Shape, if described.
    pub geometry: Option<Geometry>,
    /// Which matrix was given.
    pub kind: MatrixKind,
    /// The matrix as written.
    pub matrix: Vec<Vec<Decimal>>,
    /// The moment as written.
    pub moment_input: [Decimal; 3],
    /// ‖m‖ as written (the paper's is 1 − 1.6·10⁻⁵).
    pub moment_norm: f64,
    /// Relative asymmetry ‖X − Xᵀ‖/‖X‖ of the given matrix.
    pub asymmetry: f64,
    /// f64 sign/ordering seed for β₁ (see [`derived`]).
    pub seed_beta1: [f64; 3],
    /// Derived data in f64.
    pub d: Derived<f64>,
}

impl Swimmer {
    /// Validates the inputs and computes the derived data.
    pub fn new(
        name: &str,
        description: &str,
        source: Option<String>,
        geometry: Option<Geometry>,
        kind: MatrixKind,
        matrix: Vec<Vec<Decimal>>,
        moment: [Decimal; 3],
    ) -> Result<Self, SwimmerError> {
        let n = kind.size();
        let what = kind.what();
        if matrix.len() != n || matrix.iter().any(|r| r.len() != n) {
            let detail = if matrix.len() != n {
                format!("it has {} rows", matrix.len())
            } else {
                let (i, r) = matrix.iter().enumerate().find(|(_, r)| r.len() != n).unwrap_or((0, &matrix[0]));
                format!("row {} has {} entries", i + 1, r.len())
            };
            return Err(SwimmerError::Shape { file: String::new(), line: 0, what: what.into(), expected: n, detail });
        }
        let x = DMatrix::from_fn(n, n, |i, j| matrix[i][j].value);
        if !x.iter().all(|v| v.is_finite()) {
            return Err(SwimmerError::NonFinite { file: String::new(), line: 0, what: what.into(), text: "NaN/inf".into() });
        }
        let norm = x.norm();
        if norm == 0.0 {
            return Err(SwimmerError::Singular { what: what.into() });
        }
        let asymmetry = (&x - x.transpose()).norm() / norm;
        if asymmetry > MAX_RELATIVE_ASYMMETRY {
            return Err(SwimmerError::Asymmetric { what: what.into(), asymmetry, tolerance: MAX_RELATIVE_ASYMMETRY });
        }
        check_positive_definite(&x, what)?;
        let m22: Matrix3<f64> = match kind {
            MatrixKind::Drag => {
                let inv = x.clone().try_inverse().ok_or_else(|| SwimmerError::Singular { what: what.into() })?;
                if !inv.iter().all(|v| v.is_finite()) {
                    return Err(SwimmerError::Singular { what: what.into() });
                }
                let m = (&inv + inv.transpose()) * 0.5;
                check_positive_definite(&m, "the mobility M = ½D⁻¹ + ½D⁻ᵀ")?;
                m.fixed_view::<3, 3>(3, 3).into_owned()
            }
            MatrixKind::Mobility => {
                let m = (&x + x.transpose()) * 0.5;
                m.fixed_view::<3, 3>(3, 3).into_owned()
            }
            MatrixKind::RotationalMobility => {
                let m = (&x + x.transpose()) * 0.5;
                m.fixed_view::<3, 3>(0, 0).into_owned()
            }
        };
        check_positive_definite(&DMatrix::from_fn(3, 3, |i, j| m22[(i, j)]), "the rotational block M₂₂")?;
        let mv = [moment[0].value, moment[1].value, moment[2].value];
        let m_raw = crate::linalg::Vec3(mv);
        let unit = derived::robust_normalize(&m_raw).ok_or_else(|| SwimmerError::BadMoment {
            moment: mv,
            problem: if mv.iter().all(|v| v.is_finite()) { "zero".into() } else { "not finite".into() },
        })?;
        let moment_norm = {
            let s = m_raw.max_abs();
            (m_raw.scale(&(1.0 / s))).norm() * s
        };
        let m = Vector3::new(unit.0[0], unit.0[1], unit.0[2]);
        let p = m22 * m.cross_matrix();
        let svd = p.svd(false, true);
        let v_t = svd.v_t.ok_or_else(|| SwimmerError::RankDeficient { ratio: 0.0, tolerance: MIN_SIGMA_RATIO })?;
        let mut idx = [0usize, 1, 2];
        idx.sort_by(|&i, &j| svd.singular_values[j].total_cmp(&svd.singular_values[i]));
        let (s1, s2) = (svd.singular_values[idx[0]], svd.singular_values[idx[1]]);
        if !(s1 > 0.0) || !(s2 / s1 >= MIN_SIGMA_RATIO) {
            return Err(SwimmerError::RankDeficient {
                ratio: if s1 > 0.0 { s2 / s1 } else { 0.0 },
                tolerance: MIN_SIGMA_RATIO,
            });
        }
        let gap = (s1 - s2) / s1;
        if gap < MIN_SINGULAR_GAP {
            return Err(SwimmerError::DegenerateSingularValues {
                sigma1: s1,
                sigma2: s2,
                gap,
                tolerance: MIN_SINGULAR_GAP,
            });
        }
        let row = v_t.row(idx[0]);
        let mut b1 = [row[0], row[1], row[2]];
        let mut big = 0;
        for i in 1..3 {
            if b1[i].abs() > b1[big].abs() + 1e-12 {
                big = i;
            }
        }
        if b1[big] < 0.0 {
            b1 = b1.map(|v| -v);
        }
        let d = Derived::<f64>::compute(kind, &matrix, &moment, b1, 53).ok_or_else(|| SwimmerError::Singular { what: what.into() })?;
        Ok(Swimmer {
            name: name.into(),
            description: description.into(),
            source,
            geometry,
            kind,
            matrix,
            moment_input: moment,
            moment_norm,
            asymmetry,
            seed_beta1: b1,
            d,
        })
    }

    /// The derived data at `prec` bits, from the decimals as written.
    pub fn derived_at<R: Real>(&self, prec: u32) -> Result<Derived<R>, SwimmerError> {
        Derived::<R>::compute(self.kind, &self.matrix, &self.moment_input, self.seed_beta1, prec)
            .ok_or_else(|| SwimmerError::Singular { what: format!("{} at {prec} bits", self.kind.what()) })
    }

    /// The shipped paper helix (appendix B).
    pub fn paper_helix() -> Self {
        file::shipped("paper-helix").expect("the embedded paper helix is valid")
    }
}

fn check_positive_definite(x: &DMatrix<f64>, what: &str) -> Result<(), SwimmerError> {
    let s = (x + x.transpose()) * 0.5;
    let eig = SymmetricEigen::new(s);
    let min = eig.eigenvalues.iter().copied().fold(f64::INFINITY, f64::min);
    let max = eig.eigenvalues.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if !(min > 0.0) || !(min > max * 1e-14) {
        return Err(SwimmerError::NotPositiveDefinite { what: what.into(), min_eigenvalue: min });
    }
    Ok(())
}
