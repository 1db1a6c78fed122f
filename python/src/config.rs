//! `babble.Config`, `babble.keys()` and `babble.presets()`: a config is built as the command
//! line builds one (a preset or a file, then `--set KEY=VALUE` for each keyword), so it is
//! checked by the same rules with the same messages.

use std::path::PathBuf;

use babble::experiment::keys::SPECS;
use babble::experiment::preset;
use babble::experiment::robot_keys::built_in_names;
use babble::experiment::{Config, ConfigSource};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::config_error;
use crate::toml_python::{table_to_python, to_toml};

/// A checked config: its keys as `babble run --config` takes them.
#[pyclass(name = "Config", module = "babble", frozen)]
pub struct PyConfig {
    pub config: Config,
    source: ConfigSource,
}

impl PyConfig {
    /// This config with `keys` set on top, checked again.
    pub fn with_overrides(&self, py: Python<'_>, keys: &[(String, toml::Value)]) -> PyResult<Self> {
        Self::load(py, self.source.clone(), keys)
    }

    fn load(
        py: Python<'_>,
        mut source: ConfigSource,
        keys: &[(String, toml::Value)],
    ) -> PyResult<Self> {
        source
            .overrides
            .extend(keys.iter().map(|(key, value)| format!("{key}={value}")));
        let config = source.load().map_err(|e| config_error(py, e))?;
        Ok(Self { config, source })
    }
}

/// The keyword arguments as (key, TOML value), in the order given.
pub fn keyword_values(keys: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<(String, toml::Value)>> {
    let Some(keys) = keys else {
        return Ok(Vec::new());
    };
    keys.iter()
        .map(|(k, v)| {
            let key: String = k.extract()?;
            let value = to_toml(&key, &v)?;
            Ok((key, value))
        })
        .collect()
}

#[pymethods]
impl PyConfig {
    #[new]
    #[pyo3(signature = (preset = None, *, file = None, **keys))]
    fn new(
        py: Python<'_>,
        preset: Option<String>,
        file: Option<PathBuf>,
        keys: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let source = ConfigSource {
            preset,
            file,
            overrides: Vec::new(),
        };
        Self::load(py, source, &keyword_values(keys)?)
    }

    /// A copy with `keys` changed, checked again.
    #[pyo3(signature = (**keys))]
    fn replace(&self, py: Python<'_>, keys: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        self.with_overrides(py, &keyword_values(keys)?)
    }

    /// The config as TOML, every key given, as `babble run --config FILE` reads it.
    fn to_toml(&self) -> String {
        self.config.to_toml()
    }

    /// Every key and its value, resolved (defaults filled in).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let table: toml::Table = self
            .config
            .to_toml()
            .parse()
            .map_err(|e: toml::de::Error| {
                pyo3::exceptions::PyRuntimeError::new_err(e.to_string())
            })?;
        table_to_python(py, &table)
    }

    fn __getitem__<'py>(&self, py: Python<'py>, key: &str) -> PyResult<Bound<'py, PyAny>> {
        let dict = self.to_dict(py)?;
        match dict.get_item(key)? {
            Some(value) => Ok(value),
            None => Err(pyo3::exceptions::PyKeyError::new_err(key.to_string())),
        }
    }

    #[getter]
    fn learning(&self) -> &'static str {
        match self.config.learning {
            babble::experiment::learning::Learning::Batch => "batch",
            babble::experiment::learning::Learning::Online => "online",
        }
    }

    #[getter]
    fn epochs(&self) -> u64 {
        self.config.epochs
    }

    #[getter]
    fn trials(&self) -> usize {
        self.config.trials
    }

    #[getter]
    fn seed(&self) -> u64 {
        self.config.seed
    }

    #[getter]
    fn robot(&self) -> &str {
        &self.config.robot
    }

    fn __repr__(&self) -> String {
        let mut parts = Vec::new();
        if let Some(name) = &self.source.preset {
            parts.push(format!("{name:?}"));
        }
        if let Some(file) = &self.source.file {
            parts.push(format!("file={:?}", file.display().to_string()));
        }
        parts.extend(self.source.overrides.iter().cloned());
        format!("babble.Config({})", parts.join(", "))
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyConfig>()
            .is_ok_and(|o| o.get().config.to_toml() == self.config.to_toml())
    }
}

/// Every config key: name → {type, allowed, unit, default, meaning}, as `babble keys` lists
/// them.
#[pyfunction]
pub fn keys(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let robots = built_in_names();
    let all = PyDict::new(py);
    for spec in SPECS {
        let entry = PyDict::new(py);
        entry.set_item("type", spec.type_name())?;
        entry.set_item("allowed", spec.allowed(&robots))?;
        entry.set_item("unit", spec.unit)?;
        entry.set_item("default", spec.default.describe(&|v| v.to_string()))?;
        entry.set_item("meaning", spec.meaning)?;
        all.set_item(spec.name, entry)?;
    }
    Ok(all)
}

/// The built-in presets: name → its one-line description.
#[pyfunction]
pub fn presets(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let all = PyDict::new(py);
    for p in preset::all() {
        all.set_item(p.name, p.description())?;
    }
    Ok(all)
}
