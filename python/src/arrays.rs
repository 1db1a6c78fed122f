//! numpy arrays in and out: an input is checked (float64, its shape, every value finite) and
//! copied before the GIL is released, so no Python thread can change it under a computation.

use numpy::ndarray::{Array1, Array2};
use numpy::{
    PyArray1, PyArray2, PyArrayDescrMethods, PyArrayDyn, PyArrayMethods, PyUntypedArray,
    PyUntypedArrayMethods, dtype,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// Rows of `width` values from an (N, width) array, or one row from a (width,) array.
pub struct Rows {
    pub values: Vec<f64>,
    pub count: usize,
    /// A 1-D array was given: the answer is 1-D too.
    pub single: bool,
}

/// `obj` as rows of `width` float64 values. `name` is how messages call the argument and
/// `columns` what its columns are ("3 target coordinates (x, y, z)").
pub fn rows(obj: &Bound<'_, PyAny>, name: &str, width: usize, columns: &str) -> PyResult<Rows> {
    let array = float64_array(obj, name)?;
    let shape = array.shape().to_vec();
    let (count, single) = match shape.as_slice() {
        [w] if *w == width => (1, true),
        [n, w] if *w == width => (*n, false),
        _ => {
            return Err(PyValueError::new_err(format!(
                "{name} has shape {}; expected (N, {width}) or ({width},): {columns}",
                shape_text(&shape)
            )));
        }
    };
    let readonly = array.readonly();
    let view = readonly.as_array();
    let values: Vec<f64> = match view.as_slice() {
        Some(slice) => slice.to_vec(),
        None => view.iter().copied().collect(),
    };
    if let Some(i) = values.iter().position(|v| !v.is_finite()) {
        let at = if single {
            format!("{name}[{i}]")
        } else {
            format!("{name}[{}, {}]", i / width, i % width)
        };
        return Err(PyValueError::new_err(format!(
            "{at} is {}; every value must be finite",
            values[i]
        )));
    }
    Ok(Rows {
        values,
        count,
        single,
    })
}

/// `obj` as a float64 numpy array: an array of another dtype is refused (as pinocchio does,
/// no silent conversion), anything else is converted by `numpy.asarray` if it can be.
fn float64_array<'py>(
    obj: &Bound<'py, PyAny>,
    name: &str,
) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let py = obj.py();
    if let Ok(array) = obj.cast::<PyUntypedArray>() {
        let found = array.dtype();
        if !found.is_equiv_to(&dtype::<f64>(py)) {
            return Err(PyValueError::new_err(format!(
                "{name} has dtype {}; expected float64 (convert with {name}.astype(numpy.float64))",
                found
                    .str()
                    .map_or_else(|_| "?".to_string(), |s| s.to_string())
            )));
        }
    }
    let numpy = py.import("numpy")?;
    let converted = numpy
        .call_method1("asarray", (obj, "float64"))
        .map_err(|e| {
            PyValueError::new_err(format!(
                "{name} is not an array of numbers: {}",
                e.value(py)
            ))
        })?;
    converted
        .cast_into::<PyArrayDyn<f64>>()
        .map_err(|_| PyValueError::new_err(format!("{name} is not an array of numbers")))
}

fn shape_text(shape: &[usize]) -> String {
    match shape {
        [one] => format!("({one},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(|d| d.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// `values` as an (count, width) array, or a (width,) one for a single row given 1-D.
pub fn matrix<'py>(
    py: Python<'py>,
    values: Vec<f64>,
    count: usize,
    width: usize,
    single: bool,
) -> PyResult<Bound<'py, PyAny>> {
    if single {
        return Ok(PyArray1::from_vec(py, values).into_any());
    }
    let array = Array2::from_shape_vec((count, width), values)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    Ok(PyArray2::from_owned_array(py, array).into_any())
}

/// A 1-D float64 array, or a plain float for a single row given 1-D.
pub fn column<'py>(py: Python<'py>, values: Vec<f64>, single: bool) -> PyResult<Bound<'py, PyAny>> {
    if single && values.len() == 1 {
        return Ok(values[0].into_pyobject(py)?.into_any());
    }
    Ok(PyArray1::from_owned_array(py, Array1::from_vec(values)).into_any())
}
