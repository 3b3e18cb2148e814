//! NumPy in and out: argument checks that name the argument and the expected shape, zero-copy
//! views where the memory layout allows, and JSON-like values to Python objects.

use std::borrow::Cow;

use numpy::{PyArray1, PyArray2, PyArrayMethods, PyUntypedArray, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};

/// Formats a shape as Python prints it: `(3,)`, `(4, 2)`.
pub fn shape_str(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// `obj` as a NumPy array: an `ndarray` as is (its dtype is checked by the caller), a list or
/// tuple through `numpy.asarray(obj, dtype=list_dtype)`. Anything else is a `TypeError` naming
/// `name` and the expected shape.
pub fn array_like<'py>(
    obj: &Bound<'py, PyAny>,
    name: &str,
    expected: &str,
    list_dtype: &str,
) -> PyResult<Bound<'py, PyUntypedArray>> {
    if let Ok(a) = obj.cast::<PyUntypedArray>() {
        return Ok(a.clone());
    }
    if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        let py = obj.py();
        let np = numpy::get_array_module(py)?;
        let kw = PyDict::new(py);
        kw.set_item("dtype", list_dtype)?;
        let a = np.call_method("asarray", (obj,), Some(&kw)).map_err(|e| {
            PyValueError::new_err(format!(
                "{name} must be array-like of shape {expected}: {e}"
            ))
        })?;
        return a.cast_into::<PyUntypedArray>().map_err(|_| {
            PyTypeError::new_err(format!("{name} must be a numpy array of shape {expected}"))
        });
    }
    Err(PyTypeError::new_err(format!(
        "{name} must be a numpy.ndarray of shape {expected}, got {}",
        obj.get_type().name()?
    )))
}

/// The dtype name of an array (`float64`, `int64`, `bool` …).
pub fn dtype_name(a: &Bound<'_, PyUntypedArray>) -> String {
    a.dtype().str().map(|s| s.to_string()).unwrap_or_default()
}

/// An array argument of dtype `kind` (`"float64"`, `"int64"`, `"bool"`): a `TypeError` naming
/// `name`, the dtype and the expected shape otherwise.
pub fn typed_array<'py>(
    obj: &Bound<'py, PyAny>,
    name: &str,
    expected: &str,
    kind: &str,
) -> PyResult<Bound<'py, PyUntypedArray>> {
    let a = array_like(obj, name, expected, kind)?;
    let d = dtype_name(&a);
    if d != kind {
        return Err(PyTypeError::new_err(format!(
            "{name} must be a {kind} array of shape {expected}, got dtype {d}"
        )));
    }
    Ok(a)
}

/// An input array argument of dtype `kind` (`"float64"` or `"int64"`; `"bool"` as
/// [`typed_array`]): an integer array of another dtype is converted when every value converts
/// exactly (any integer up to 2⁵³ in magnitude to float64, any integer that fits to int64).
/// Anything else is a `TypeError` naming `name`, the dtype and the expected shape.
pub fn input_array<'py>(
    obj: &Bound<'py, PyAny>,
    name: &str,
    expected: &str,
    kind: &str,
) -> PyResult<Bound<'py, PyUntypedArray>> {
    use numpy::PyArrayDescrMethods;
    let a = array_like(obj, name, expected, kind)?;
    let d = dtype_name(&a);
    if d == kind {
        return Ok(a);
    }
    let refused = |why: &str| {
        PyTypeError::new_err(format!(
            "{name} must be a {kind} array of shape {expected}, got dtype {d}{why}"
        ))
    };
    let dtype = a.dtype();
    let (signed, bytes) = match dtype.kind() {
        b'i' => (true, dtype.itemsize()),
        b'u' => (false, dtype.itemsize()),
        _ => return Err(refused("")),
    };
    // The largest magnitude every value of this dtype converts exactly, if a value could be
    // beyond it.
    let bound: Option<u64> = match (kind, signed, bytes) {
        ("float64", _, 8) => Some(1 << 53),
        ("float64", _, _) => None,
        ("int64", true, _) | ("int64", false, 1..=7) => None,
        ("int64", false, _) => Some(i64::MAX as u64),
        _ => return Err(refused("")),
    };
    if let Some(bound) = bound
        && a.len() > 0
    {
        let out_of_range = if signed {
            let lo: i64 = a.call_method0("min")?.extract()?;
            let hi: i64 = a.call_method0("max")?.extract()?;
            lo.unsigned_abs() > bound || hi.unsigned_abs() > bound
        } else {
            let hi: u64 = a.call_method0("max")?.extract()?;
            hi > bound
        };
        if out_of_range {
            return Err(refused(&format!(
                " with values {kind} cannot hold exactly (beyond ±{bound})"
            )));
        }
    }
    a.call_method1("astype", (kind,))?
        .cast_into::<PyUntypedArray>()
        .map_err(|_| refused(""))
}

/// A float64 array argument (an integer array converted when exact: [`input_array`]).
pub fn f64_array<'py>(
    obj: &Bound<'py, PyAny>,
    name: &str,
    expected: &str,
) -> PyResult<Bound<'py, PyUntypedArray>> {
    input_array(obj, name, expected, "float64")
}

/// Points as structure-of-arrays (x, y), borrowed without a copy when the array's columns are
/// contiguous (Fortran order, or a single point), copied otherwise.
pub struct Points<'a> {
    /// x (m).
    pub x: Cow<'a, [f64]>,
    /// y (m).
    pub y: Cow<'a, [f64]>,
}

/// Reads an `(N, 2)` float64 array as [`Points`].
pub fn points<'a>(a: &'a numpy::PyReadonlyArray2<'_, f64>) -> Points<'a> {
    let v = a.as_array();
    let n = v.nrows();
    if let Ok(s) = a.as_slice()
        && !a.is_c_contiguous()
    {
        // Fortran order: x column then y column, each contiguous.
        let (x, y) = s.split_at(n);
        return Points {
            x: Cow::Borrowed(x),
            y: Cow::Borrowed(y),
        };
    }
    Points {
        x: Cow::Owned(v.column(0).to_vec()),
        y: Cow::Owned(v.column(1).to_vec()),
    }
}

/// Checks and reads an `(N, 2)` float64 argument.
pub fn points_arg<'py>(
    obj: &Bound<'py, PyAny>,
    name: &str,
) -> PyResult<numpy::PyReadonlyArray2<'py, f64>> {
    let a = f64_array(obj, name, "(N, 2)")?;
    let sh = a.shape();
    if sh.len() != 2 || sh[1] != 2 {
        return Err(PyValueError::new_err(format!(
            "{name} must have shape (N, 2), got {}",
            shape_str(sh)
        )));
    }
    Ok(a.cast_into::<numpy::PyArray2<f64>>()?.readonly())
}

/// Checks and reads an `(N, k)` float64 argument whose second dimension is one of `cols`.
pub fn matrix_arg<'py>(
    obj: &Bound<'py, PyAny>,
    name: &str,
    cols: &[usize],
) -> PyResult<numpy::PyReadonlyArray2<'py, f64>> {
    let expected = cols
        .iter()
        .map(|c| format!("(N, {c})"))
        .collect::<Vec<_>>()
        .join(" or ");
    let a = f64_array(obj, name, &expected)?;
    let sh = a.shape();
    if sh.len() != 2 || !cols.contains(&sh[1]) {
        return Err(PyValueError::new_err(format!(
            "{name} must have shape {expected}, got {}",
            shape_str(sh)
        )));
    }
    Ok(a.cast_into::<numpy::PyArray2<f64>>()?.readonly())
}

/// Checks and reads a 1-D float64 argument of length `len` (any length if `None`).
pub fn vector_arg<'py>(
    obj: &Bound<'py, PyAny>,
    name: &str,
    len: Option<usize>,
) -> PyResult<numpy::PyReadonlyArray1<'py, f64>> {
    let expected = len.map_or("(N,)".to_string(), |n| format!("({n},)"));
    let a = f64_array(obj, name, &expected)?;
    let sh = a.shape();
    if sh.len() != 1 || len.is_some_and(|n| sh[0] != n) {
        return Err(PyValueError::new_err(format!(
            "{name} must have shape {expected}, got {}",
            shape_str(sh)
        )));
    }
    Ok(a.cast_into::<numpy::PyArray1<f64>>()?.readonly())
}

/// A new `(N,)` float64 array and an `(N, 2)` Fortran-order one, zeroed: the outputs of a
/// batched evaluation, written by Rust without an intermediate copy.
pub fn value_gradient_arrays(
    py: Python<'_>,
    n: usize,
) -> (Bound<'_, PyArray1<f64>>, Bound<'_, PyArray2<f64>>) {
    (
        PyArray1::<f64>::zeros(py, n, false),
        PyArray2::<f64>::zeros(py, [n, 2], true),
    )
}

/// A `serde_json` value as the Python object `json.loads` would give.
pub fn json_to_py<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use pyo3::IntoPyObjectExt;
    use serde_json::Value;
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_bound_py_any(py)?,
        Value::Number(n) => {
            if let Some(i) = n.as_i64() {
                i.into_bound_py_any(py)?
            } else if let Some(u) = n.as_u64() {
                u.into_bound_py_any(py)?
            } else {
                n.as_f64().unwrap_or(f64::NAN).into_bound_py_any(py)?
            }
        }
        Value::String(s) => s.into_bound_py_any(py)?,
        Value::Array(a) => {
            let l = PyList::empty(py);
            for x in a {
                l.append(json_to_py(py, x)?)?;
            }
            l.into_any()
        }
        Value::Object(o) => {
            let d = PyDict::new(py);
            for (k, x) in o {
                d.set_item(k, json_to_py(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// Any serialisable value as a Python object (dicts, lists, floats…).
pub fn to_py<'py, T: serde::Serialize>(py: Python<'py>, v: &T) -> PyResult<Bound<'py, PyAny>> {
    let j = serde_json::to_value(v)
        .map_err(|e| crate::errors::internal(format!("cannot convert to Python: {e}")))?;
    json_to_py(py, &j)
}

/// A Python object (dict of numbers, bools, strings, nested dicts) as a deserialised value,
/// through `json.dumps`; a refusal is a `ValueError` that names `name` and carries serde's text.
pub fn from_py<T: serde::de::DeserializeOwned>(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<T> {
    let json = obj.py().import("json")?;
    let text: String = json
        .call_method1("dumps", (obj,))
        .map_err(|e| PyTypeError::new_err(format!("{name}: {e}")))?
        .extract()?;
    serde_json::from_str(&text).map_err(|e| PyValueError::new_err(format!("{name}: {e}")))
}
