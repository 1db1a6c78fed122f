//! Config values between Python and TOML: keyword arguments become the `KEY=VALUE` overrides
//! the command line's `--set` takes, and a config's TOML comes back as Python values.

use numpy::PyUntypedArray;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

/// `value` as a TOML value: bool, int, float, str, a list / tuple / numpy array of them, or a
/// dict of them.
pub fn to_toml(key: &str, value: &Bound<'_, PyAny>) -> PyResult<toml::Value> {
    if value.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(value.extract()?));
    }
    if value.is_instance_of::<PyInt>() {
        return match value.extract::<i64>() {
            Ok(i) => Ok(toml::Value::Integer(i)),
            Err(_) => Err(PyTypeError::new_err(format!(
                "key `{key}`: {value} is too large; whole numbers go up to {}",
                i64::MAX
            ))),
        };
    }
    if value.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(value.extract()?));
    }
    if value.is_instance_of::<PyString>() {
        return Ok(toml::Value::String(value.extract()?));
    }
    if let Ok(dict) = value.cast::<PyDict>() {
        let mut table = toml::Table::new();
        for (k, v) in dict.iter() {
            let name: String = k.extract()?;
            let v = to_toml(key, &v)?;
            table.insert(name, v);
        }
        return Ok(toml::Value::Table(table));
    }
    let items = if value.is_instance_of::<PyUntypedArray>() {
        Some(value.call_method0("tolist")?)
    } else if value.is_instance_of::<PyList>() || value.is_instance_of::<PyTuple>() {
        Some(value.clone())
    } else if value.hasattr("item")? && value.hasattr("dtype")? {
        // A numpy scalar (numpy.float64(0.3), numpy.int64(5)).
        return to_toml(key, &value.call_method0("item")?);
    } else {
        None
    };
    match items {
        Some(items) if items.is_instance_of::<PyList>() || items.is_instance_of::<PyTuple>() => {
            let values = items
                .try_iter()?
                .map(|item| to_toml(key, &item?))
                .collect::<PyResult<Vec<_>>>()?;
            Ok(toml::Value::Array(values))
        }
        Some(scalar) => to_toml(key, &scalar),
        None => Err(PyTypeError::new_err(format!(
            "key `{key}`: a {} can't be a config value (give a bool, int, float, str, list or \
             dict)",
            value.get_type().name()?
        ))),
    }
}

/// A TOML value as Python: tables as dicts, arrays as lists.
pub fn to_python<'py>(py: Python<'py>, value: &toml::Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match value {
        toml::Value::String(s) => s.into_pyobject(py)?.into_any(),
        toml::Value::Integer(i) => i.into_pyobject(py)?.into_any(),
        toml::Value::Float(f) => f.into_pyobject(py)?.into_any(),
        toml::Value::Boolean(b) => b.into_pyobject(py)?.to_owned().into_any(),
        toml::Value::Datetime(d) => d.to_string().into_pyobject(py)?.into_any(),
        toml::Value::Array(values) => {
            let list = PyList::empty(py);
            for v in values {
                list.append(to_python(py, v)?)?;
            }
            list.into_any()
        }
        toml::Value::Table(table) => table_to_python(py, table)?.into_any(),
    })
}

pub fn table_to_python<'py>(py: Python<'py>, table: &toml::Table) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    for (k, v) in table {
        dict.set_item(k, to_python(py, v)?)?;
    }
    Ok(dict)
}
