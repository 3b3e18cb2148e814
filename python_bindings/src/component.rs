//! The component contract, generic over any `isoswarm_core::Component`: the variable table as
//! Python objects, get/set by name or value reference with NumPy arrays, and the shared
//! argument checks. The controller and the world wrappers both call these.

use isoswarm_core::Component;
use isoswarm_core::component::{Causality, ValueType, Variable};
use numpy::{PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::IntoPyObjectExt;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyFloat, PyInt, PyString};

use crate::convert::{dtype_name, input_array, shape_str, typed_array};
use crate::errors::{ComponentError, PyResultExt};

/// One row of a component's variable table.
#[pyclass(module = "isoswarm", name = "Variable", frozen)]
#[derive(Clone)]
pub struct PyVariable {
    pub inner: Variable,
}

#[pymethods]
impl PyVariable {
    /// Dotted name, e.g. `repulsion.range`, or `x` (an array over robots).
    #[getter]
    fn name(&self) -> &str {
        &self.inner.name
    }
    /// Value reference, unique in the table (starts at 1).
    #[getter]
    fn value_reference(&self) -> u32 {
        self.inner.value_reference
    }
    /// `parameter`, `structuralParameter`, `input`, `output` or `local` (FMI's names).
    #[getter]
    fn causality(&self) -> &'static str {
        self.inner.causality.as_str()
    }
    /// `fixed`, `tunable`, `discrete` or `continuous`.
    #[getter]
    fn variability(&self) -> &'static str {
        self.inner.variability.as_str()
    }
    /// `real`, `integer` or `boolean`.
    #[getter]
    fn r#type(&self) -> &'static str {
        self.inner.value_type.as_str()
    }
    /// The NumPy dtype of its values: `float64`, `int64` or `bool`.
    #[getter]
    fn dtype(&self) -> &'static str {
        dtype_of(self.inner.value_type)
    }
    /// SI unit (`m`, `m/s`, `rad`, `1/s2` …) or `None`.
    #[getter]
    fn unit(&self) -> Option<&str> {
        self.inner.unit.as_deref()
    }
    /// Start value (the same for every element of an array).
    #[getter]
    fn start(&self) -> f64 {
        self.inner.start
    }
    /// What it is.
    #[getter]
    fn description(&self) -> &str {
        &self.inner.description
    }
    /// Array shape: `()` for a scalar, `(robots,)` or `(robots, max_neighbours)`.
    #[getter]
    fn shape(&self) -> Vec<usize> {
        self.inner.dims.clone()
    }
    /// For each array dimension, the structural parameter that sets it.
    #[getter]
    fn dim_names(&self) -> Vec<String> {
        self.inner.dim_names.clone()
    }
    /// Number of elements (1 for a scalar).
    #[getter]
    fn size(&self) -> usize {
        self.inner.len()
    }
    /// Whether it is an array.
    #[getter]
    fn is_array(&self) -> bool {
        self.inner.is_array()
    }
    fn __repr__(&self) -> String {
        let v = &self.inner;
        format!(
            "Variable({:?}, vr={}, {}, {}, {}{}{})",
            v.name,
            v.value_reference,
            v.causality.as_str(),
            v.variability.as_str(),
            v.value_type.as_str(),
            v.unit
                .as_ref()
                .map(|u| format!(", unit={u:?}"))
                .unwrap_or_default(),
            if v.is_array() {
                format!(", shape={}", shape_str(&v.dims))
            } else {
                String::new()
            }
        )
    }
}

fn dtype_of(t: ValueType) -> &'static str {
    match t {
        ValueType::Real => "float64",
        ValueType::Integer => "int64",
        ValueType::Boolean => "bool",
    }
}

/// Every variable, in value-reference order.
pub fn variables(c: &dyn Component) -> Vec<PyVariable> {
    c.table()
        .variables()
        .iter()
        .map(|v| PyVariable { inner: v.clone() })
        .collect()
}

/// The variables of some causalities.
pub fn with_causality(c: &dyn Component, which: &[Causality]) -> Vec<PyVariable> {
    c.table()
        .variables()
        .iter()
        .filter(|v| which.contains(&v.causality))
        .map(|v| PyVariable { inner: v.clone() })
        .collect()
}

/// Resolves a name (`str`) or value reference (`int`) to its row.
pub fn lookup(c: &dyn Component, key: &Bound<'_, PyAny>) -> PyResult<Variable> {
    if key.is_instance_of::<PyBool>() {
        return Err(PyTypeError::new_err(
            "a variable is named by its name (str) or value reference (int), not a bool",
        ));
    }
    if let Ok(name) = key.cast::<PyString>() {
        let name = name.to_str()?;
        return c.variable(name).cloned().ok_or_else(|| {
            ComponentError::new_err(format!(
                "unknown variable '{name}' (see the component's `variables`)"
            ))
        });
    }
    if key.is_instance_of::<PyInt>() {
        let vr: i64 = key.extract()?;
        let vr = u32::try_from(vr)
            .map_err(|_| ComponentError::new_err(format!("unknown value reference {vr}")))?;
        return c.table().get(vr).cloned().py();
    }
    Err(PyTypeError::new_err(format!(
        "a variable is named by its name (str) or value reference (int), got {}",
        key.get_type().name()?
    )))
}

fn count_for(v: &Variable, start: usize, count: Option<usize>) -> PyResult<usize> {
    let len = v.len();
    if start > len {
        return Err(PyValueError::new_err(format!(
            "start {start} is past the end of '{}' ({len} elements)",
            v.name
        )));
    }
    let n = count.unwrap_or(len - start);
    if n > len - start {
        return Err(PyValueError::new_err(format!(
            "count {n} from start {start} runs past the end of '{}' ({len} elements)",
            v.name
        )));
    }
    Ok(n)
}

/// Reads a variable: a Python scalar for a scalar, a new NumPy array (shaped like the
/// variable, or 1-D from `start` for `count` elements) for an array.
pub fn get<'py>(
    py: Python<'py>,
    c: &dyn Component,
    key: &Bound<'py, PyAny>,
    start: usize,
    count: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    // A panic in the component is an `InternalError`, never pyo3's `PanicException`.
    crate::errors::guard(|| get_unguarded(py, c, key, start, count))
}

fn get_unguarded<'py>(
    py: Python<'py>,
    c: &dyn Component,
    key: &Bound<'py, PyAny>,
    start: usize,
    count: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    let v = lookup(c, key)?;
    let vr = v.value_reference;
    let n = count_for(&v, start, count)?;
    let whole = start == 0 && n == v.len();
    if !v.is_array() && whole {
        return match v.value_type {
            ValueType::Real => {
                let mut o = [0.0];
                c.get_real(vr, 0, &mut o).py()?;
                o[0].into_bound_py_any(py)
            }
            ValueType::Integer => {
                let mut o = [0i64];
                c.get_integer(vr, 0, &mut o).py()?;
                o[0].into_bound_py_any(py)
            }
            ValueType::Boolean => {
                let mut o = [false];
                c.get_boolean(vr, 0, &mut o).py()?;
                o[0].into_bound_py_any(py)
            }
        };
    }
    let dims: Vec<usize> = if whole { v.dims.clone() } else { vec![n] };
    macro_rules! read {
        ($t:ty, $get:ident) => {{
            let a = PyArrayDyn::<$t>::zeros(py, dims.as_slice(), false);
            {
                let mut w = a.readwrite();
                c.$get(vr, start, w.as_slice_mut()?).py()?;
            }
            a.into_any()
        }};
    }
    Ok(match v.value_type {
        ValueType::Real => read!(f64, get_real),
        ValueType::Integer => read!(i64, get_integer),
        ValueType::Boolean => read!(bool, get_boolean),
    })
}

/// Reads a real array variable into a caller's float64 array (no allocation): for a
/// tight orchestration loop.
pub fn get_into(
    c: &dyn Component,
    key: &Bound<'_, PyAny>,
    out: &Bound<'_, PyAny>,
    start: usize,
) -> PyResult<()> {
    crate::errors::guard(|| get_into_unguarded(c, key, out, start))
}

fn get_into_unguarded(
    c: &dyn Component,
    key: &Bound<'_, PyAny>,
    out: &Bound<'_, PyAny>,
    start: usize,
) -> PyResult<()> {
    let v = lookup(c, key)?;
    let expected = if v.is_array() {
        shape_str(&v.dims)
    } else {
        "(1,)".into()
    };
    if v.value_type == ValueType::Integer
        && let Ok(a) = out.cast::<numpy::PyUntypedArray>()
        && dtype_name(a) == "uint32"
    {
        // The dtype of a controller's `neighbour_count` view.
        let a = a.cast::<PyArrayDyn<u32>>()?;
        if !a.is_c_contiguous() {
            return Err(PyValueError::new_err("out must be a C-contiguous array"));
        }
        let mut w = a
            .try_readwrite()
            .map_err(|e| PyValueError::new_err(format!("out cannot be written: {e}")))?;
        let s = w.as_slice_mut()?;
        let mut values = vec![0i64; s.len()];
        c.get_integer(v.value_reference, start, &mut values).py()?;
        for (i, (o, x)) in s.iter_mut().zip(values).enumerate() {
            *o = u32::try_from(x).map_err(|_| {
                PyValueError::new_err(format!(
                    "{}[{}] = {x} does not fit out's dtype uint32",
                    v.name,
                    start + i
                ))
            })?;
        }
        return Ok(());
    }
    let a = typed_array(out, "out", &expected, dtype_of(v.value_type))?;
    macro_rules! fill {
        ($t:ty, $get:ident) => {{
            let a = a.cast::<PyArrayDyn<$t>>()?;
            if !a.is_c_contiguous() {
                return Err(PyValueError::new_err("out must be a C-contiguous array"));
            }
            // A read-only or borrowed array is refused, not a panic.
            let mut w = a
                .try_readwrite()
                .map_err(|e| PyValueError::new_err(format!("out cannot be written: {e}")))?;
            let s = w.as_slice_mut()?;
            c.$get(v.value_reference, start, s).py()
        }};
    }
    match v.value_type {
        ValueType::Real => fill!(f64, get_real),
        ValueType::Integer => fill!(i64, get_integer),
        ValueType::Boolean => fill!(bool, get_boolean),
    }
}

/// Writes a variable from a Python scalar (for a scalar, or broadcast to every element from
/// `start` of an array) or an array-like of the variable's dtype.
pub fn set(
    c: &mut dyn Component,
    key: &Bound<'_, PyAny>,
    value: &Bound<'_, PyAny>,
    start: usize,
) -> PyResult<()> {
    crate::errors::guard(|| set_unguarded(c, key, value, start))
}

fn set_unguarded(
    c: &mut dyn Component,
    key: &Bound<'_, PyAny>,
    value: &Bound<'_, PyAny>,
    start: usize,
) -> PyResult<()> {
    let v = lookup(c, key)?;
    let vr = v.value_reference;
    let len = v.len();
    if start > len {
        return Err(PyValueError::new_err(format!(
            "start {start} is past the end of '{}' ({len} elements)",
            v.name
        )));
    }
    let is_scalar_value = value.is_instance_of::<PyFloat>()
        || value.is_instance_of::<PyInt>()
        || value.is_instance_of::<PyBool>();
    if is_scalar_value {
        let n = if v.is_array() { len - start } else { 1 };
        return match v.value_type {
            ValueType::Real => {
                if value.is_instance_of::<PyBool>() {
                    return Err(PyTypeError::new_err(format!(
                        "'{}' is real: pass a float, not a bool",
                        v.name
                    )));
                }
                let x: f64 = value.extract()?;
                c.set_real(vr, start, &vec![x; n]).py()
            }
            ValueType::Integer => {
                if !value.is_instance_of::<PyInt>() || value.is_instance_of::<PyBool>() {
                    return Err(PyTypeError::new_err(format!(
                        "'{}' is an integer: pass an int, got {}",
                        v.name,
                        value.get_type().name()?
                    )));
                }
                let x: i64 = value.extract()?;
                c.set_integer(vr, start, &vec![x; n]).py()
            }
            ValueType::Boolean => {
                if !value.is_instance_of::<PyBool>() {
                    return Err(PyTypeError::new_err(format!(
                        "'{}' is a boolean: pass a bool, got {}",
                        v.name,
                        value.get_type().name()?
                    )));
                }
                let x: bool = value.extract()?;
                c.set_boolean(vr, start, &vec![x; n]).py()
            }
        };
    }
    let expected = if v.is_array() && start == 0 {
        shape_str(&v.dims)
    } else if v.is_array() {
        format!("(<= {},)", len - start)
    } else {
        "a scalar".to_string()
    };
    let a = input_array(value, &v.name, &expected, dtype_of(v.value_type))?;
    let sh = a.shape().to_vec();
    let size: usize = sh.iter().product();
    let shape_ok = if start == 0 {
        sh == v.dims || (sh.len() == 1 && size == len)
    } else {
        sh.len() == 1 && size <= len - start
    };
    if !v.is_array() || !shape_ok {
        return Err(PyValueError::new_err(format!(
            "'{}' expects {}{}, got an array of shape {}",
            v.name,
            if v.is_array() { "shape " } else { "" },
            expected,
            shape_str(&sh)
        )));
    }
    macro_rules! write {
        ($t:ty, $set:ident) => {{
            let a = a.cast::<PyArrayDyn<$t>>()?.readonly();
            match a.as_slice() {
                Ok(s) if a.is_c_contiguous() => c.$set(vr, start, s).py(),
                _ => {
                    let s: Vec<$t> = a.as_array().iter().cloned().collect();
                    c.$set(vr, start, &s).py()
                }
            }
        }};
    }
    match v.value_type {
        ValueType::Real => write!(f64, set_real),
        ValueType::Integer => write!(i64, set_integer),
        ValueType::Boolean => write!(bool, set_boolean),
    }
}
