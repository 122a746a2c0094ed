//! `magswim.Swimmer`: loading, building and the derived data of a swimmer.

use super::*;

/// A validated swimmer: a rigid permanent magnet given by its drag or
/// mobility matrix and its magnetic moment m (section 2 of the paper).
///
/// Its rotational mobility block M₂₂ and unit moment m give the matrix
/// P = M₂₂[m×], whose non-zero singular values σ₁ ≥ σ₂ > 0 and the angles
/// ι ∈ [0, π/2), ζ ∈ [0, 2π) of η₀ = cos ι β₀ + sin ι (sin ζ β₁ − cos ζ β₂)
/// are the swimmer's invariants.
///
/// Make one with `Swimmer.load(name)` (a shipped swimmer),
/// `Swimmer.from_file(path)`, `Swimmer.from_mobility(M, moment)`,
/// `Swimmer.from_drag(D, moment)`, `Swimmer.from_helix(...)`,
/// `Swimmer.from_ellipsoid(...)` (the drag matrix by the Stokes solver) or
/// `Swimmer.random(seed, index)`.
#[pyclass(name = "Swimmer", module = "magswim", frozen, skip_from_py_object)]
#[derive(Clone)]
pub(crate) struct PySwimmer {
    pub(crate) inner: Swimmer,
}

pub(crate) fn mat3<'py>(py: Python<'py>, m: &Mat3<f64>) -> Bound<'py, numpy::PyArray2<f64>> {
    Array2::from_shape_fn((3, 3), |(i, j)| m.0[i][j]).into_pyarray(py)
}

/// A square matrix of `n` rows (3 or 6, the sizes allowed), as decimals.
pub(crate) fn decimals_of(m: &[Vec<f64>], sizes: &[usize], what: &str) -> Res<Vec<Vec<Decimal>>> {
    let n = m.len();
    if !sizes.contains(&n) || m.iter().any(|r| r.len() != n) {
        let shape = format!("{n} rows of {:?} entries", m.iter().map(Vec::len).collect::<Vec<_>>());
        let allowed = sizes.iter().map(|k| format!("{k}×{k}")).collect::<Vec<_>>().join(" or ");
        return Err(input(format!("{what} must be {allowed}, got {shape}")));
    }
    Ok(m.iter().map(|r| r.iter().map(|&x| Decimal::from_f64(x)).collect()).collect())
}

pub(crate) fn moment_of(m: &[f64]) -> Res<[Decimal; 3]> {
    if m.len() != 3 {
        return Err(input(format!("the moment must have 3 components, got {}", m.len())));
    }
    Ok([Decimal::from_f64(m[0]), Decimal::from_f64(m[1]), Decimal::from_f64(m[2])])
}

pub(crate) fn from_shape(py: Python<'_>, shape: magswim::stokes::Shape, moment: [Decimal; 3], points: Option<usize>, depth: Option<f64>, name: Option<String>) -> PyResult<PySwimmer> {
    let budget = Budget::new(None, None).map_err(|f| f.into_py(py))?;
    run(py, budget, None, move |_| {
        let depth = depth.unwrap_or_else(|| shape.default_depth());
        let r = magswim::stokes::resistance(&shape, points, Some(depth))?;
        let name = name.unwrap_or_else(|| shape.default_swimmer_name());
        let sw = magswim::stokes::swimmer_from(&shape, &r, depth, moment, &name)?;
        Ok(PySwimmer { inner: sw })
    })
}

#[pymethods]
impl PySwimmer {
    /// The shipped swimmer `name` (`Swimmer.shipped()` lists them), e.g.
    /// "paper-helix", the helix of the paper's appendix B.
    #[staticmethod]
    pub(crate) fn load(py: Python<'_>, name: &str) -> PyResult<Self> {
        file::shipped(name).map(|inner| PySwimmer { inner }).map_err(|e| Failure::from(e).into_py(py))
    }

    /// The names of the shipped swimmers.
    #[staticmethod]
    pub(crate) fn shipped() -> Vec<&'static str> {
        file::shipped_names()
    }

    /// The swimmer of a swimmer file (TOML; the format of `magswim swimmer new`).
    #[staticmethod]
    pub(crate) fn from_file(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Self> {
        file::load(&path).map(|inner| PySwimmer { inner }).map_err(|e| Failure::from(e).into_py(py))
    }

    /// The swimmer of a mobility matrix: the 6×6 mobility M or its 3×3
    /// rotational block M₂₂ (symmetrised, M ↦ ½(M + Mᵀ)), and the magnetic
    /// moment m in the body frame (normalised).
    #[staticmethod]
    #[pyo3(signature = (mobility, moment, *, name = "swimmer".to_string(), description = String::new()))]
    pub(crate) fn from_mobility(py: Python<'_>, mobility: Vec<Vec<f64>>, moment: Vec<f64>, name: String, description: String) -> PyResult<Self> {
        let m = decimals_of(&mobility, &[6, 3], "the mobility (M, or its rotational block M₂₂)").map_err(|f| f.into_py(py))?;
        let kind = if m.len() == 6 { MatrixKind::Mobility } else { MatrixKind::RotationalMobility };
        let mo = moment_of(&moment).map_err(|f| f.into_py(py))?;
        Swimmer::new(&name, &description, Some("given from Python".into()), None, kind, m, mo)
            .map(|inner| PySwimmer { inner })
            .map_err(|e| Failure::from(e).into_py(py))
    }

    /// The swimmer of a 6×6 drag (resistance) matrix D, M = ½D⁻¹ + ½D⁻ᵀ
    /// (appendix B), and the magnetic moment m in the body frame.
    #[staticmethod]
    #[pyo3(signature = (drag, moment, *, name = "swimmer".to_string(), description = String::new()))]
    pub(crate) fn from_drag(py: Python<'_>, drag: Vec<Vec<f64>>, moment: Vec<f64>, name: String, description: String) -> PyResult<Self> {
        let m = decimals_of(&drag, &[6], "the drag matrix").map_err(|f| f.into_py(py))?;
        let mo = moment_of(&moment).map_err(|f| f.into_py(py))?;
        Swimmer::new(&name, &description, Some("given from Python".into()), None, MatrixKind::Drag, m, mo)
            .map(|inner| PySwimmer { inner })
            .map_err(|e| Failure::from(e).into_py(py))
    }

    /// A helical rod capped by half spheres (centreline radius r, pitch p,
    /// arc length L, rod radius ρ), its drag matrix computed by the method
    /// of fundamental solutions, with the moment m in the body frame.
    #[staticmethod]
    #[pyo3(signature = (radius, pitch, length, rod_radius, *, moment, points = None, depth = None, name = None))]
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn from_helix(
        py: Python<'_>,
        radius: f64,
        pitch: f64,
        length: f64,
        rod_radius: f64,
        moment: Vec<f64>,
        points: Option<usize>,
        depth: Option<f64>,
        name: Option<String>,
    ) -> PyResult<Self> {
        let shape = magswim::stokes::Helix::new(radius, pitch, length, rod_radius).map_err(|e| Failure::from(e).into_py(py))?;
        let mo = moment_of(&moment).map_err(|f| f.into_py(py))?;
        from_shape(py, shape.into(), mo, points, depth, name)
    }

    /// An ellipsoid of semi-axes (a₁, a₂, a₃) (a sphere or a spheroid when
    /// some are equal), its drag matrix computed by the method of
    /// fundamental solutions, with the moment m in the body frame.
    #[staticmethod]
    #[pyo3(signature = (semi_axes, *, moment, points = None, depth = None, name = None))]
    pub(crate) fn from_ellipsoid(py: Python<'_>, semi_axes: [f64; 3], moment: Vec<f64>, points: Option<usize>, depth: Option<f64>, name: Option<String>) -> PyResult<Self> {
        let shape = magswim::stokes::Ellipsoid::new(semi_axes).map_err(|e| Failure::from(e).into_py(py))?;
        let mo = moment_of(&moment).map_err(|f| f.into_py(py))?;
        from_shape(py, shape.into(), mo, points, depth, name)
    }

    /// Swimmer `index` of the random family seeded by `seed`: the swimmer of
    /// job `index` of `magswim survey --seed SEED` (σ₂, σ₁/σ₂, ι, ζ drawn
    /// uniformly over their ranges; it depends on (seed, index) only).
    #[staticmethod]
    #[pyo3(signature = (seed, index = 0))]
    pub(crate) fn random(py: Python<'_>, seed: u64, index: u64) -> PyResult<Self> {
        let sw = InvariantSpec::nth(seed, index).build().map_err(|e| Failure::from(e).into_py(py))?;
        Ok(PySwimmer { inner: Swimmer { name: format!("survey-{seed}-{index}"), ..sw } })
    }

    /// The swimmer file's text (TOML), loadable by `Swimmer.from_file`.
    pub(crate) fn to_toml(&self) -> String {
        file::to_toml(&self.inner)
    }

    /// Short name.
    #[getter]
    pub(crate) fn name(&self) -> String {
        self.inner.name.clone()
    }
    /// One-paragraph description.
    #[getter]
    pub(crate) fn description(&self) -> String {
        self.inner.description.clone()
    }
    /// σ₁, the larger non-zero singular value of P = M₂₂[m×].
    #[getter]
    pub(crate) fn sigma1(&self) -> f64 {
        self.inner.d.sigma1
    }
    /// σ₂, the smaller non-zero singular value of P = M₂₂[m×].
    #[getter]
    pub(crate) fn sigma2(&self) -> f64 {
        self.inner.d.sigma2
    }
    /// ι ∈ [0, π/2): cos ι = β₀·η₀ (section 2.2).
    #[getter]
    pub(crate) fn iota(&self) -> f64 {
        self.inner.d.iota
    }
    /// ζ ∈ [0, 2π): sin ι sin ζ = β₁·η₀, −sin ι cos ζ = β₂·η₀.
    #[getter]
    pub(crate) fn zeta(&self) -> f64 {
        self.inner.d.zeta
    }
    /// P = M₂₂[m×], a (3, 3) float64 array (body frame).
    #[getter(P)]
    pub(crate) fn p<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        mat3(py, &self.inner.d.p)
    }
    /// The rotational mobility block M₂₂ (symmetrised), a (3, 3) array.
    #[getter]
    pub(crate) fn m22<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        mat3(py, &self.inner.d.m22)
    }
    /// The symmetrised 6×6 mobility M, a (6, 6) array; None when the swimmer
    /// was given by its rotational block M₂₂ only.
    #[getter]
    pub(crate) fn mobility<'py>(&self, py: Python<'py>) -> Option<Bound<'py, numpy::PyArray2<f64>>> {
        self.inner.d.mobility.as_ref().map(|m| {
            let n = m.n;
            Array2::from_shape_fn((n, n), |(i, j)| *m.get(i, j)).into_pyarray(py)
        })
    }
    /// The unit magnetic moment m = β₀, a (3,) array.
    #[getter]
    pub(crate) fn moment<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray1<f64>> {
        Array1::from(self.inner.d.moment.0.to_vec()).into_pyarray(py)
    }
    /// The right singular vectors β₀ = m, β₁, β₂ of P, as the rows of a (3, 3) array.
    #[getter]
    pub(crate) fn beta<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        let b = &self.inner.d.beta;
        Array2::from_shape_fn((3, 3), |(i, j)| b[i].0[j]).into_pyarray(py)
    }
    /// The left singular vectors η₀, η₁, η₂ of P, as the rows of a (3, 3) array.
    #[getter]
    pub(crate) fn eta<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        let b = &self.inner.d.eta;
        Array2::from_shape_fn((3, 3), |(i, j)| b[i].0[j]).into_pyarray(py)
    }
    /// The 2×2 matrix A of section 5.1, as printed, a (2, 2) array.
    #[getter(A)]
    pub(crate) fn a_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        let a = self.inner.d.a_matrix.to_f64();
        Array2::from_shape_fn((2, 2), |(i, j)| a[i][j]).into_pyarray(py)
    }

    pub(crate) fn __repr__(&self) -> String {
        let d = &self.inner.d;
        format!("Swimmer({:?}: σ₁ = {:.6}, σ₂ = {:.6}, ι = {:.6}, ζ = {:.6})", self.inner.name, d.sigma1, d.sigma2, d.iota, d.zeta)
    }

    pub(crate) fn __eq__(&self, other: &Self) -> bool {
        self.inner == other.inner
    }
}
