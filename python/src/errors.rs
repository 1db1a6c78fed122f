//! The package's exceptions: each a `ValueError`, so code that catches bad input catches them.

use babble::experiment::ConfigError as LibConfigError;
use babble::ik::ModelError as LibModelError;
use pyo3::create_exception;
use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyValueError};
use pyo3::prelude::*;

create_exception!(
    babble,
    ConfigError,
    PyValueError,
    "A config is not valid: an unknown key, a value of the wrong type or out of range, an \
     unknown preset. The message is the command line's; `.key` names the key at fault (None \
     when no one key is)."
);
create_exception!(
    babble,
    ModelError,
    PyValueError,
    "A model file can't be read or used: not a model file, another format, a field out of \
     range, or not the robot it was learned on."
);
create_exception!(
    babble,
    RobotError,
    PyValueError,
    "A robot can't be loaded: no built-in robot or file of that name, a URDF babble can't \
     read, or an effector link it lacks."
);

/// The config error as `babble.ConfigError`, its `.key` set.
pub fn config_error(py: Python<'_>, error: LibConfigError) -> PyErr {
    let key = match &error {
        LibConfigError::UnknownKey { key, .. }
        | LibConfigError::WrongType { key, .. }
        | LibConfigError::OutOfRange { key, .. } => Some(key.clone()),
        _ => None,
    };
    let err = ConfigError::new_err(error.to_string());
    // Setting an attribute on a fresh exception only fails when memory runs out.
    let _ = err.value(py).setattr("key", key);
    err
}

/// The model error as Python raises such things: a missing file as `FileNotFoundError`, a
/// failed write as `OSError`, the rest as `babble.ModelError`.
pub fn model_error(error: LibModelError) -> PyErr {
    use babble::engine::text_file::TextFileError;
    match &error {
        LibModelError::File(TextFileError::Io { source, .. })
            if source.kind() == std::io::ErrorKind::NotFound =>
        {
            PyFileNotFoundError::new_err(error.to_string())
        }
        LibModelError::Write(_) => PyOSError::new_err(error.to_string()),
        _ => ModelError::new_err(error.to_string()),
    }
}
