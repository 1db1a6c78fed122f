//! `babble._babble`, the compiled half of the Python package `babble`: configs, parallel runs,
//! learned models, robots and frames, numpy arrays in and out. `python/babble/__init__.py`
//! re-exports it; `python/babble/_babble.pyi` states its types.

mod arrays;
mod ask_tell;
mod bench;
mod config;
mod errors;
#[cfg(feature = "render")]
mod frame;
mod learner;
mod model;
mod robot;
mod run;
mod toml_python;

use pyo3::prelude::*;

#[pymodule]
fn _babble(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("ConfigError", py.get_type::<errors::ConfigError>())?;
    m.add("ModelError", py.get_type::<errors::ModelError>())?;
    m.add("RobotError", py.get_type::<errors::RobotError>())?;
    m.add("AskTellError", py.get_type::<ask_tell::AskTellErrorPy>())?;
    m.add_function(wrap_pyfunction!(config::keys, m)?)?;
    m.add_function(wrap_pyfunction!(config::presets, m)?)?;
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_function(wrap_pyfunction!(bench::rust_ik_seconds_per_target, m)?)?;
    m.add_class::<config::PyConfig>()?;
    m.add_class::<run::PyRunResult>()?;
    m.add_class::<model::PyModel>()?;
    m.add_class::<robot::PyRobot>()?;
    m.add_class::<learner::PyLearner>()?;
    m.add_class::<ask_tell::PyBatchAskTell>()?;
    m.add_class::<ask_tell::PyOnlineAskTell>()?;
    #[cfg(feature = "render")]
    m.add_class::<frame::PyFrame>()?;
    Ok(())
}
