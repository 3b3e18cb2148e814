//! Shapes and implicit functions: thin wrappers over `isoswarm_core::shapes` and `implicit`.

use isoswarm_core::contour::{Bounds, ZeroContour};
use isoswarm_core::shapes::{Sampling, Shape};
use isoswarm_core::{Constraint, FitReport, ImplicitFunction, Similarity};
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::convert::{matrix_arg, points, points_arg, value_gradient_arrays, vector_arg};
use crate::errors::{PyResultExt, catch, guard, internal};

/// `(f (N,), grad (N, 2))` of a batched evaluation.
type ValueGradient<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray2<f64>>);

/// A similarity transform of the plane, `q = scale · R(rotation) · p + (tx, ty)`: how a plan
/// moves, turns and resizes a formation without refitting its function.
#[pyclass(module = "isoswarm", name = "Similarity", frozen, eq, from_py_object)]
#[derive(Clone, Copy, PartialEq)]
pub struct PySimilarity {
    pub inner: Similarity,
}

#[pymethods]
impl PySimilarity {
    /// `Similarity(tx=0.0, ty=0.0, rotation=0.0, scale=1.0)`: translation (m), rotation (rad,
    /// counter-clockwise) and uniform scale (> 0). Raises `ValueError` if not finite or the
    /// scale is not positive.
    #[new]
    #[pyo3(signature = (tx = 0.0, ty = 0.0, rotation = 0.0, scale = 1.0))]
    fn new(tx: f64, ty: f64, rotation: f64, scale: f64) -> PyResult<Self> {
        let inner = Similarity {
            tx,
            ty,
            rotation,
            scale,
        };
        if !inner.is_valid() {
            return Err(PyValueError::new_err(format!(
                "Similarity(tx={tx}, ty={ty}, rotation={rotation}, scale={scale}) must be finite with scale > 0"
            )));
        }
        Ok(Self { inner })
    }

    /// Translation x (m).
    #[getter]
    fn tx(&self) -> f64 {
        self.inner.tx
    }
    /// Translation y (m).
    #[getter]
    fn ty(&self) -> f64 {
        self.inner.ty
    }
    /// Rotation (rad), counter-clockwise.
    #[getter]
    fn rotation(&self) -> f64 {
        self.inner.rotation
    }
    /// Uniform scale (dimensionless).
    #[getter]
    fn scale(&self) -> f64 {
        self.inner.scale
    }

    /// Maps shape-frame points `(N, 2)` to the world: a new `(N, 2)` array.
    fn apply<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.map(py, points, false)
    }

    /// Maps world points `(N, 2)` back to the shape frame: a new `(N, 2)` array.
    fn invert<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.map(py, points, true)
    }

    fn __repr__(&self) -> String {
        let t = self.inner;
        format!(
            "Similarity(tx={}, ty={}, rotation={}, scale={})",
            t.tx, t.ty, t.rotation, t.scale
        )
    }
}

impl PySimilarity {
    fn map<'py>(
        &self,
        py: Python<'py>,
        pts: &Bound<'py, PyAny>,
        inverse: bool,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let a = points_arg(pts, "points")?;
        let v = a.as_array();
        let out = PyArray2::<f64>::zeros(py, [v.nrows(), 2], false);
        {
            let mut w = out.readwrite();
            let mut o = w.as_array_mut();
            for (i, row) in v.rows().into_iter().enumerate() {
                let (x, y) = if inverse {
                    self.inner.invert(row[0], row[1])
                } else {
                    self.inner.apply(row[0], row[1])
                };
                o[[i, 0]] = x;
                o[[i, 1]] = y;
            }
        }
        Ok(out)
    }
}

/// A transform argument: a `Similarity`, a `(tx, ty, rotation, scale)` tuple or `None`
/// (identity).
pub fn similarity_arg(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Similarity> {
    let Some(o) = obj else {
        return Ok(Similarity::IDENTITY);
    };
    if o.is_none() {
        return Ok(Similarity::IDENTITY);
    }
    if let Ok(s) = o.cast::<PySimilarity>() {
        return Ok(s.get().inner);
    }
    if let Ok((tx, ty, rotation, scale)) = o.extract::<(f64, f64, f64, f64)>() {
        return PySimilarity::new(tx, ty, rotation, scale).map(|s| s.inner);
    }
    Err(pyo3::exceptions::PyTypeError::new_err(
        "transform must be a Similarity, a (tx, ty, rotation, scale) tuple or None",
    ))
}

/// What a fit measured about its linear system.
#[pyclass(module = "isoswarm", name = "FitReport", frozen)]
#[derive(Clone)]
pub struct PyFitReport {
    inner: FitReport,
}

#[pymethods]
impl PyFitReport {
    /// Number of constraints (RBF centres).
    #[getter]
    fn constraints(&self) -> usize {
        self.inner.constraints
    }
    /// 2-norm condition number of the interpolation system (normalised coordinates).
    #[getter]
    fn condition(&self) -> f64 {
        self.inner.condition
    }
    /// Largest |f(p_j) − v_j| over the constraints, relative to the value scale.
    #[getter]
    fn max_relative_residual(&self) -> f64 {
        self.inner.max_relative_residual
    }
    fn __repr__(&self) -> String {
        format!(
            "FitReport(constraints={}, condition={:.3e}, max_relative_residual={:.3e})",
            self.inner.constraints, self.inner.condition, self.inner.max_relative_residual
        )
    }
}

/// A thin-plate-spline implicit function `f(q) = Σ w_j h(|q − p_j|) + a0 + a1 x + a2 y`,
/// `h(d) = d² ln d`: 0 on the curve, negative inside, positive outside. Immutable.
#[pyclass(module = "isoswarm", name = "ImplicitFunction", frozen)]
#[derive(Clone)]
pub struct PyImplicitFunction {
    pub inner: ImplicitFunction,
    report: Option<FitReport>,
}

impl PyImplicitFunction {
    pub fn wrap(inner: ImplicitFunction, report: Option<FitReport>) -> Self {
        Self { inner, report }
    }
}

fn constraints_from(
    arr: Option<&Bound<'_, PyAny>>,
    name: &str,
    default_value: f64,
    sign: f64,
    out: &mut Vec<Constraint>,
) -> PyResult<()> {
    let Some(obj) = arr else { return Ok(()) };
    if obj.is_none() {
        return Ok(());
    }
    let cols: &[usize] = if sign == 0.0 { &[2] } else { &[2, 3] };
    let a = matrix_arg(obj, name, cols)?;
    let v = a.as_array();
    for (i, row) in v.rows().into_iter().enumerate() {
        let value = if row.len() == 3 {
            row[2]
        } else {
            default_value
        };
        if sign != 0.0 && (value * sign).partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
            return Err(PyValueError::new_err(format!(
                "{name}[{i}] has value {value}: {name} values must be {}",
                if sign < 0.0 { "negative" } else { "positive" }
            )));
        }
        out.push(Constraint::new(row[0], row[1], value));
    }
    Ok(())
}

#[pymethods]
impl PyImplicitFunction {
    /// Fits the thin-plate spline through `on_curve` points `(M, 2)` (value 0), `inside`
    /// points (value `-value`, or their own negative values as an `(K, 3)` array) and `outside`
    /// points (value `+value`, or `(K, 3)` with positive values).
    ///
    /// With `value` the normal offset of the inside and outside points from the curve, `f`
    /// approximates a signed distance in metres. Raises `FitError` with the core's message
    /// (too few, collinear, duplicate or non-finite points, ill-conditioned system).
    #[staticmethod]
    #[pyo3(signature = (on_curve, inside = None, outside = None, *, value = 1.0))]
    fn fit(
        py: Python<'_>,
        on_curve: &Bound<'_, PyAny>,
        inside: Option<&Bound<'_, PyAny>>,
        outside: Option<&Bound<'_, PyAny>>,
        value: f64,
    ) -> PyResult<Self> {
        if !(value.is_finite() && value > 0.0) {
            return Err(PyValueError::new_err(format!(
                "value must be finite and > 0, got {value}"
            )));
        }
        let mut c = Vec::new();
        constraints_from(Some(on_curve), "on_curve", 0.0, 0.0, &mut c)?;
        constraints_from(inside, "inside", -value, -1.0, &mut c)?;
        constraints_from(outside, "outside", value, 1.0, &mut c)?;
        let (f, report) = py
            .detach(|| catch(|| ImplicitFunction::fit(&c)))
            .map_err(internal)?
            .py()?;
        Ok(Self::wrap(f, Some(report)))
    }

    /// Fits the thin-plate spline through constraints `(M, 3)`: rows `(x, y, value)`.
    #[staticmethod]
    fn from_constraints(py: Python<'_>, constraints: &Bound<'_, PyAny>) -> PyResult<Self> {
        let a = matrix_arg(constraints, "constraints", &[3])?;
        let c: Vec<Constraint> = a
            .as_array()
            .rows()
            .into_iter()
            .map(|r| Constraint::new(r[0], r[1], r[2]))
            .collect();
        let (f, report) = py
            .detach(|| catch(|| ImplicitFunction::fit(&c)))
            .map_err(internal)?
            .py()?;
        Ok(Self::wrap(f, Some(report)))
    }

    /// Builds a function from solved parameters: centres `(M, 2)`, weights `(M,)`, affine part
    /// `(a0, a1, a2)`.
    #[staticmethod]
    fn from_parts(
        centres: &Bound<'_, PyAny>,
        weights: &Bound<'_, PyAny>,
        affine: (f64, f64, f64),
    ) -> PyResult<Self> {
        let c = points_arg(centres, "centres")?;
        let m = c.as_array().nrows();
        let w = vector_arg(weights, "weights", Some(m))?;
        let p = points(&c);
        let f = ImplicitFunction::from_parts(
            p.x.into_owned(),
            p.y.into_owned(),
            w.as_array().to_vec(),
            [affine.0, affine.1, affine.2],
        )
        .py()?;
        Ok(Self::wrap(f, None))
    }

    /// The purely affine function `a0 + a1 x + a2 y` (a half-plane boundary).
    #[staticmethod]
    fn affine(a0: f64, a1: f64, a2: f64) -> Self {
        Self::wrap(ImplicitFunction::affine(a0, a1, a2), None)
    }

    /// Value and gradient at points `(N, 2)`: `(f, grad)` with `f` of shape `(N,)` and `grad`
    /// of shape `(N, 2)` (Fortran order, so Rust writes both columns without a copy). The GIL
    /// is released; a Fortran-order input is read without a copy.
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
    ) -> PyResult<ValueGradient<'py>> {
        let a = points_arg(points, "points")?;
        let p = crate::convert::points(&a);
        let n = p.x.len();
        let (f, g) = value_gradient_arrays(py, n);
        {
            let mut fw = f.readwrite();
            let mut gw = g.readwrite();
            let fs = fw.as_slice_mut()?;
            let (gx, gy) = gw.as_slice_mut()?.split_at_mut(n);
            let func = &self.inner;
            py.detach(|| catch(|| func.eval_batch_par(&p.x, &p.y, fs, gx, gy)))
                .map_err(internal)?;
        }
        Ok((f, g))
    }

    /// Value and gradient at separate coordinate arrays `x`, `y` `(N,)`: `(f, gx, gy)`.
    /// Contiguous inputs are read without a copy; the GIL is released.
    #[allow(clippy::type_complexity)]
    fn evaluate_xy<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        y: &Bound<'py, PyAny>,
    ) -> PyResult<(
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
    )> {
        let xa = vector_arg(x, "x", None)?;
        let n = xa.len();
        let ya = vector_arg(y, "y", Some(n))?;
        let xs = contiguous(&xa);
        let ys = contiguous(&ya);
        let f = PyArray1::<f64>::zeros(py, n, false);
        let gx = PyArray1::<f64>::zeros(py, n, false);
        let gy = PyArray1::<f64>::zeros(py, n, false);
        {
            let (mut fw, mut gxw, mut gyw) = (f.readwrite(), gx.readwrite(), gy.readwrite());
            let (fs, gxs, gys) = (fw.as_slice_mut()?, gxw.as_slice_mut()?, gyw.as_slice_mut()?);
            let func = &self.inner;
            py.detach(|| catch(|| func.eval_batch_par(&xs, &ys, fs, gxs, gys)))
                .map_err(internal)?;
        }
        Ok((f, gx, gy))
    }

    /// Values only at points `(N, 2)`: an `(N,)` array. Also `f(points)`.
    fn values<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        Ok(self.evaluate(py, points)?.0)
    }

    fn __call__<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        self.values(py, points)
    }

    /// The value at one point.
    fn value(&self, x: f64, y: f64) -> f64 {
        self.inner.value(x, y)
    }

    /// The gradient `(df/dx, df/dy)` at one point.
    fn gradient(&self, x: f64, y: f64) -> (f64, f64) {
        let (_, gx, gy) = self.inner.value_gradient(x, y);
        (gx, gy)
    }

    /// The function of the transformed shape, without refitting: `f_T(q) = s · f(T⁻¹ q)`.
    /// Pass a `Similarity` or the keywords `tx`, `ty`, `rotation`, `scale`.
    #[pyo3(signature = (transform = None, *, tx = 0.0, ty = 0.0, rotation = 0.0, scale = 1.0))]
    fn transformed(
        &self,
        transform: Option<&Bound<'_, PyAny>>,
        tx: f64,
        ty: f64,
        rotation: f64,
        scale: f64,
    ) -> PyResult<Self> {
        let t = match transform {
            Some(t) if !t.is_none() => similarity_arg(Some(t))?,
            _ => PySimilarity::new(tx, ty, rotation, scale)?.inner,
        };
        Ok(Self::wrap(self.inner.transformed(&t), None))
    }

    /// `grid(bounds, nx=200, ny=200)`: values on a regular grid over the rectangle `bounds`
    /// = `(min_x, min_y, max_x, max_y)` (m, as `zero_contour` and `Shape.bounds` take it): an
    /// `(ny, nx)` array, row j at `min_y + j·(max_y − min_y)/(ny − 1)`, for plotting with
    /// `matplotlib.pyplot.contour`. The former `grid(x0, x1, y0, y1, nx, ny)` still works,
    /// with a `DeprecationWarning`.
    #[pyo3(signature = (bounds, *args, nx = None, ny = None))]
    #[pyo3(text_signature = "(self, bounds, nx=200, ny=200)")]
    fn grid<'py>(
        &self,
        py: Python<'py>,
        bounds: &Bound<'py, PyAny>,
        args: &Bound<'py, pyo3::types::PyTuple>,
        nx: Option<usize>,
        ny: Option<usize>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let (b, rest): (Bounds, Vec<usize>) = if bounds.is_instance_of::<pyo3::types::PyFloat>()
            || bounds.is_instance_of::<pyo3::types::PyInt>()
        {
            // The former order: x0, x1, y0, y1 [, nx, ny].
            if args.len() < 3 || args.len() > 5 {
                return Err(PyTypeError::new_err(
                    "grid takes bounds = (min_x, min_y, max_x, max_y), then nx and ny",
                ));
            }
            crate::errors::deprecated(
                py,
                "grid(x0, x1, y0, y1) is deprecated: pass grid((min_x, min_y, max_x, max_y)), \
                 the order zero_contour and Shape.bounds use",
            )?;
            let x0: f64 = bounds.extract()?;
            let (x1, y0, y1): (f64, f64, f64) = (
                args.get_item(0)?.extract()?,
                args.get_item(1)?.extract()?,
                args.get_item(2)?.extract()?,
            );
            let rest = (3..args.len())
                .map(|i| args.get_item(i)?.extract())
                .collect::<PyResult<_>>()?;
            (
                Bounds {
                    min_x: x0,
                    min_y: y0,
                    max_x: x1,
                    max_y: y1,
                },
                rest,
            )
        } else {
            let t: (f64, f64, f64, f64) = bounds.extract().map_err(|_| {
                PyTypeError::new_err(format!(
                    "bounds must be a tuple (min_x, min_y, max_x, max_y), got {}",
                    bounds
                        .get_type()
                        .name()
                        .map(|n| n.to_string())
                        .unwrap_or_default()
                ))
            })?;
            if args.len() > 2 {
                return Err(PyTypeError::new_err(
                    "grid takes bounds = (min_x, min_y, max_x, max_y), then nx and ny",
                ));
            }
            let rest = (0..args.len())
                .map(|i| args.get_item(i)?.extract())
                .collect::<PyResult<_>>()?;
            (
                Bounds {
                    min_x: t.0,
                    min_y: t.1,
                    max_x: t.2,
                    max_y: t.3,
                },
                rest,
            )
        };
        let pick = |given: Option<usize>, at: usize, name: &str| match (given, rest.get(at)) {
            (Some(_), Some(_)) => Err(PyTypeError::new_err(format!(
                "grid got {name} twice (positionally and by keyword)"
            ))),
            (Some(v), None) | (None, Some(&v)) => Ok(v),
            (None, None) => Ok(200),
        };
        let (nx, ny) = (pick(nx, 0, "nx")?, pick(ny, 1, "ny")?);
        if nx < 2 || ny < 2 || nx.saturating_mul(ny) > 16_000_000 {
            return Err(PyValueError::new_err(format!(
                "nx and ny must be >= 2 with nx * ny <= 16e6, got {nx} x {ny}"
            )));
        }
        if !b.is_valid() {
            return Err(PyValueError::new_err(format!(
                "bounds ({}, {}, {}, {}) must be a non-empty finite rectangle (min_x, min_y, max_x, max_y)",
                b.min_x, b.min_y, b.max_x, b.max_y
            )));
        }
        let func = &self.inner;
        let v = py
            .detach(|| catch(|| func.sample_bounds(b, nx, ny)))
            .map_err(internal)?;
        PyArray1::from_vec(py, v).reshape([ny, nx])
    }

    /// The zero contour over the rectangle `(min_x, min_y, max_x, max_y)` (m), extracted at
    /// `resolution` (m): a list of `(K, 2)` polylines.
    #[pyo3(signature = (bounds, resolution = 0.04))]
    fn zero_contour<'py>(
        &self,
        py: Python<'py>,
        bounds: (f64, f64, f64, f64),
        resolution: f64,
    ) -> PyResult<Vec<Bound<'py, PyArray2<f64>>>> {
        let b = Bounds {
            min_x: bounds.0,
            min_y: bounds.1,
            max_x: bounds.2,
            max_y: bounds.3,
        };
        if !(b.is_valid() && resolution.is_finite() && resolution > 0.0) {
            return Err(PyValueError::new_err(format!(
                "bounds {bounds:?} must be a non-empty finite rectangle and resolution {resolution} > 0"
            )));
        }
        let func = &self.inner;
        let c = py
            .detach(|| catch(|| ZeroContour::extract(func, b, resolution)))
            .map_err(internal)?;
        c.pieces
            .iter()
            .map(|p| {
                let flat: Vec<f64> = p.points.iter().flat_map(|q| [q[0], q[1]]).collect();
                PyArray1::from_vec(py, flat).reshape([p.points.len(), 2])
            })
            .collect()
    }

    /// RBF centres `(M, 2)` (m).
    #[getter]
    fn centres<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let f = &self.inner;
        let flat: Vec<f64> = f
            .centres_x()
            .iter()
            .zip(f.centres_y())
            .flat_map(|(x, y)| [*x, *y])
            .collect();
        PyArray1::from_vec(py, flat).reshape([f.len(), 2])
    }

    /// RBF weights `(M,)`.
    #[getter]
    fn weights<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, self.inner.weights())
    }

    /// Affine part `(a0, a1, a2)`.
    #[getter]
    fn affine_part(&self) -> (f64, f64, f64) {
        let [a, b, c] = self.inner.affine_part();
        (a, b, c)
    }

    /// What the fit measured, or `None` for a function built from parts or transformed.
    #[getter]
    fn report(&self) -> Option<PyFitReport> {
        self.report.map(|inner| PyFitReport { inner })
    }

    /// Number of RBF centres.
    fn __len__(&self) -> usize {
        self.inner.len()
    }

    fn __repr__(&self) -> String {
        format!("ImplicitFunction(centres={})", self.inner.len())
    }
}

fn contiguous<'a>(a: &'a PyReadonlyArray1<'_, f64>) -> std::borrow::Cow<'a, [f64]> {
    match a.as_slice() {
        Ok(s) => std::borrow::Cow::Borrowed(s),
        Err(_) => std::borrow::Cow::Owned(a.as_array().to_vec()),
    }
}

/// A shape: its authored outlines, the constraints sampled from them and the fitted function.
#[pyclass(module = "isoswarm", name = "Shape", frozen)]
pub struct PyShape {
    pub inner: Shape,
}

#[pymethods]
impl PyShape {
    /// Names of the shipped shapes (`G`, `R`, `A`, `S`, `P`, `LUIZ`, `er1_ellipse`, …).
    #[staticmethod]
    fn builtin_names() -> Vec<&'static str> {
        Shape::builtin_names().to_vec()
    }

    /// A shipped shape by name (exact). Raises `ShapeError` for an unknown name.
    #[staticmethod]
    fn builtin(py: Python<'_>, name: &str) -> PyResult<Self> {
        let inner = py
            .detach(|| catch(|| Shape::builtin(name)))
            .map_err(internal)?
            .py()?;
        Ok(Self { inner })
    }

    /// A shipped shape if `name_or_path` names one, else the shape TOML file at that path.
    #[staticmethod]
    fn load(py: Python<'_>, name_or_path: std::path::PathBuf) -> PyResult<Self> {
        let s = name_or_path.to_string_lossy().into_owned();
        let inner = py
            .detach(|| catch(|| Shape::load(&s)))
            .map_err(internal)?
            .py()?;
        Ok(Self { inner })
    }

    /// The shape TOML file at `path`. Errors carry the path, line and column.
    #[staticmethod]
    fn from_file(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Self> {
        let inner = py
            .detach(|| catch(|| Shape::from_file(&path)))
            .map_err(internal)?
            .py()?;
        Ok(Self { inner })
    }

    /// A shape from TOML text (the shape-file format); `origin` prefixes every error.
    #[staticmethod]
    #[pyo3(signature = (text, origin = "<string>"))]
    fn from_toml(py: Python<'_>, text: &str, origin: &str) -> PyResult<Self> {
        let inner = py
            .detach(|| catch(|| Shape::from_toml_str(text, origin)))
            .map_err(internal)?
            .py()?;
        Ok(Self { inner })
    }

    /// A shape from closed polygon outlines (each `(K, 2)`, K >= 3, m): `on_curve` constraints
    /// spread along them, `inside` and `outside` ones at `normal_offset` (m) from them (shorter
    /// where the outline is too thin or sharp for it). With `inside = outside = 0` a quarter of
    /// `on_curve` of each is placed for you. `shape.check` says what the controller will feel,
    /// and its warnings are issued as `UserWarning`s.
    #[staticmethod]
    #[pyo3(signature = (name, outlines, *, on_curve = 60, inside = 0, outside = 0, normal_offset = 0.5))]
    fn from_polygons(
        py: Python<'_>,
        name: &str,
        outlines: Vec<Bound<'_, PyAny>>,
        on_curve: usize,
        inside: usize,
        outside: usize,
        normal_offset: f64,
    ) -> PyResult<Self> {
        let mut polys = Vec::with_capacity(outlines.len());
        for (k, o) in outlines.iter().enumerate() {
            let a = points_arg(o, &format!("outlines[{k}]"))?;
            polys.push(
                a.as_array()
                    .rows()
                    .into_iter()
                    .map(|r| [r[0], r[1]])
                    .collect::<Vec<_>>(),
            );
        }
        let sampling = Sampling {
            inside,
            outside,
            normal_offset,
            ..Sampling::on_curve(on_curve)
        };
        let inner = py
            .detach(|| catch(|| Shape::from_polygons(name, &polys, &sampling)))
            .map_err(internal)?
            .py()?;
        warn_fit(py, &inner)?;
        Ok(Self { inner })
    }

    /// What the controller will feel along the fit, as a dict: `min_gradient` and
    /// `median_gradient` (|grad f| along the zero contour), `well_depth` (|f| at 0.2 m from
    /// it over 0.2, 1 for a signed distance), `max_deviation` (m, between contour and outline),
    /// `pieces` and `warnings` (each naming its fix).
    #[getter]
    fn check<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
        let c = &self.inner.check;
        let d = pyo3::types::PyDict::new(py);
        d.set_item("min_gradient", c.min_gradient)?;
        d.set_item("median_gradient", c.median_gradient)?;
        d.set_item("well_depth", c.well_depth)?;
        d.set_item("max_deviation", c.max_deviation)?;
        d.set_item("pieces", c.pieces)?;
        d.set_item("warnings", c.warnings.clone())?;
        Ok(d)
    }

    /// A circle of radius `r` (m) at (`cx`, `cy`), fitted through `on_curve` points.
    #[staticmethod]
    #[pyo3(signature = (cx, cy, r, on_curve = 16))]
    fn circle(cx: f64, cy: f64, r: f64, on_curve: usize) -> PyResult<Self> {
        let inner = guard(|| Shape::circle(cx, cy, r, on_curve).py())?;
        Ok(Self { inner })
    }

    /// An ellipse with semi-axes `a`, `b` (m) rotated by `rotation` (rad) about (`cx`, `cy`).
    #[staticmethod]
    #[pyo3(signature = (cx, cy, a, b, rotation = 0.0, on_curve = 24))]
    fn ellipse(cx: f64, cy: f64, a: f64, b: f64, rotation: f64, on_curve: usize) -> PyResult<Self> {
        let inner = guard(|| Shape::ellipse(cx, cy, a, b, rotation, on_curve).py())?;
        Ok(Self { inner })
    }

    /// Name.
    #[getter]
    fn name(&self) -> &str {
        &self.inner.name
    }

    /// Where the shape's figures come from.
    #[getter]
    fn source(&self) -> &str {
        &self.inner.source
    }

    /// The dense authored outlines: a list of `(K, 2)` arrays (m), about 1 cm apart.
    #[getter]
    fn outlines<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyArray2<f64>>>> {
        self.inner
            .outlines
            .iter()
            .map(|o| {
                let flat: Vec<f64> = o.iter().flat_map(|p| [p[0], p[1]]).collect();
                PyArray1::from_vec(py, flat).reshape([o.len(), 2])
            })
            .collect()
    }

    /// The constraints the function interpolates: `(M, 3)` rows `(x, y, value)`.
    #[getter]
    fn constraints<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let c = &self.inner.constraints;
        let flat: Vec<f64> = c.iter().flat_map(|k| [k.x, k.y, k.value]).collect();
        PyArray1::from_vec(py, flat).reshape([c.len(), 3])
    }

    /// The fitted implicit function.
    #[getter]
    fn function(&self) -> PyImplicitFunction {
        PyImplicitFunction::wrap(self.inner.function.clone(), Some(self.inner.report))
    }

    /// What the fit measured.
    #[getter]
    fn report(&self) -> PyFitReport {
        PyFitReport {
            inner: self.inner.report,
        }
    }

    /// Bounding box of the outlines `(min_x, min_y, max_x, max_y)` (m).
    #[getter]
    fn bounds(&self) -> (f64, f64, f64, f64) {
        let b = self.inner.bounds();
        (b.min_x, b.min_y, b.max_x, b.max_y)
    }

    /// Total length of the outlines (m).
    #[getter]
    fn outline_length(&self) -> f64 {
        self.inner.outline_length()
    }

    /// Whether (`x`, `y`) is inside the authored outlines.
    fn contains(&self, x: f64, y: f64) -> bool {
        self.inner.contains(x, y)
    }

    /// Signed distance (m) from (`x`, `y`) to the authored outlines, negative inside.
    fn signed_distance(&self, x: f64, y: f64) -> f64 {
        self.inner.signed_distance(x, y)
    }

    /// Value and gradient of the shape's function at points `(N, 2)`; see
    /// `ImplicitFunction.evaluate`.
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
    ) -> PyResult<ValueGradient<'py>> {
        PyImplicitFunction::wrap(self.inner.function.clone(), None).evaluate(py, points)
    }

    /// The shape's function under a transform; see `ImplicitFunction.transformed`.
    #[pyo3(signature = (transform = None, *, tx = 0.0, ty = 0.0, rotation = 0.0, scale = 1.0))]
    fn transformed(
        &self,
        transform: Option<&Bound<'_, PyAny>>,
        tx: f64,
        ty: f64,
        rotation: f64,
        scale: f64,
    ) -> PyResult<PyImplicitFunction> {
        PyImplicitFunction::wrap(self.inner.function.clone(), None)
            .transformed(transform, tx, ty, rotation, scale)
    }

    fn __repr__(&self) -> String {
        format!(
            "Shape(name={:?}, outlines={}, constraints={})",
            self.inner.name,
            self.inner.outlines.len(),
            self.inner.constraints.len()
        )
    }
}

/// Issues each of a fit's warnings as a Python `UserWarning` at the caller's line.
fn warn_fit(py: Python<'_>, shape: &Shape) -> PyResult<()> {
    let warnings = py.import("warnings")?;
    for w in &shape.check.warnings {
        warnings.call_method1(
            "warn",
            (
                format!("shape '{}': {w}", shape.name),
                py.get_type::<pyo3::exceptions::PyUserWarning>(),
                2,
            ),
        )?;
    }
    Ok(())
}
