//! `babble.run`: a config's trials in parallel (as `babble run`), with the GIL released and
//! Ctrl-C stopping every trial at its next evaluation.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Mutex, mpsc};
use std::time::Duration;

use babble::experiment::{Config, TrialResult, run_trials_until_cancelled};
use babble::ik::IkModel;
use numpy::PyArray1;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::config::PyConfig;
use crate::model::PyModel;

/// How often the waiting thread looks for Ctrl-C.
const SIGNAL_CHECK_INTERVAL: Duration = Duration::from_millis(50);

/// Runs every trial of `config` in parallel; `trials`, `epochs`, `samples` and `seed` set
/// those keys first.
#[pyfunction]
#[pyo3(signature = (config, *, trials = None, epochs = None, samples = None, seed = None))]
pub fn run(
    py: Python<'_>,
    config: &PyConfig,
    trials: Option<i64>,
    epochs: Option<i64>,
    samples: Option<i64>,
    seed: Option<i64>,
) -> PyResult<PyRunResult> {
    let keys: Vec<(String, toml::Value)> = [
        ("trials", trials),
        ("epochs", epochs),
        ("samples", samples),
        ("seed", seed),
    ]
    .into_iter()
    .filter_map(|(key, value)| value.map(|v| (key.to_string(), toml::Value::Integer(v))))
    .collect();
    let config = config.with_overrides(py, &keys)?.config;
    let (result, models) = run_cancellable(py, &config)?;
    let models = models
        .into_iter()
        .map(|model| model.map(|m| Py::new(py, PyModel::new(m))).transpose())
        .collect::<PyResult<Vec<_>>>()?;
    Ok(PyRunResult {
        trials: result.trials,
        summary_json: serde_json::to_string(&result.summary)
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))?,
        models,
    })
}

/// The trials on a thread of their own while this one waits with the GIL released, looking
/// for Ctrl-C; on it, the trials are cancelled and joined before the KeyboardInterrupt goes up.
fn run_cancellable(
    py: Python<'_>,
    config: &Config,
) -> PyResult<(babble::experiment::RunResult, Vec<Option<IkModel>>)> {
    let cancel = &AtomicBool::new(false);
    std::thread::scope(|scope| {
        let (done_tx, done_rx) = mpsc::channel::<()>();
        let done_rx = Mutex::new(done_rx);
        let worker = scope.spawn(move || {
            let result =
                run_trials_until_cancelled(config, config.reachable_share(), &|_| {}, cancel);
            let models = if cancel.load(Ordering::Relaxed) {
                Vec::new()
            } else {
                models_of(config, &result)
            };
            let _ = done_tx.send(());
            (result, models)
        });
        loop {
            let finished = py.detach(|| {
                let Ok(done) = done_rx.lock() else {
                    return true;
                };
                match done.recv_timeout(SIGNAL_CHECK_INTERVAL) {
                    Ok(()) | Err(mpsc::RecvTimeoutError::Disconnected) => true,
                    Err(mpsc::RecvTimeoutError::Timeout) => false,
                }
            });
            if finished {
                break;
            }
            if let Err(interrupt) = py.check_signals() {
                cancel.store(true, Ordering::Relaxed);
                let _ = py.detach(|| worker.join());
                return Err(interrupt);
            }
        }
        py.detach(|| worker.join())
            .map_err(|_| PyRuntimeError::new_err("a trial panicked; see the message above"))
    })
}

/// Each trial's model as a model file holds it; None for a trial that diverged or whose model
/// is too large for a model file.
fn models_of(config: &Config, result: &babble::experiment::RunResult) -> Vec<Option<IkModel>> {
    result
        .trials
        .iter()
        .zip(&result.models)
        .map(|(trial, model)| {
            if trial.diverged_at.is_some() {
                return None;
            }
            let learned_for = trial.curve.last().map_or(0, |p| p.epoch);
            IkModel::from_learned(config, model, trial.trial, learned_for).ok()
        })
        .collect()
}

/// What `babble.run` returns: each trial's learning curve and learned model.
#[pyclass(name = "RunResult", module = "babble", frozen)]
pub struct PyRunResult {
    trials: Vec<TrialResult>,
    summary_json: String,
    models: Vec<Option<Py<PyModel>>>,
}

#[pymethods]
impl PyRunResult {
    /// The learning curves as columns of numpy arrays, one row per evaluation of each trial
    /// (as `curves.csv`): trial, epoch, samples, error_mean_m, error_rms_m, elapsed_s.
    #[getter]
    fn curves<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let points = || {
            self.trials
                .iter()
                .flat_map(|t| t.curve.iter().map(move |p| (t.trial, p)))
        };
        let dict = PyDict::new(py);
        let ints = |f: &dyn Fn(usize, &babble::experiment::CurvePoint) -> i64| {
            PyArray1::from_vec(py, points().map(|(t, p)| f(t, p)).collect())
        };
        let floats = |f: &dyn Fn(&babble::experiment::CurvePoint) -> f64| {
            PyArray1::from_vec(py, points().map(|(_, p)| f(p)).collect())
        };
        dict.set_item("trial", ints(&|t, _| t as i64))?;
        dict.set_item("epoch", ints(&|_, p| p.epoch as i64))?;
        dict.set_item("samples", ints(&|_, p| p.samples as i64))?;
        dict.set_item("error_mean_m", floats(&|p| p.error.mean_m))?;
        dict.set_item("error_rms_m", floats(&|p| p.error.rms_m))?;
        dict.set_item("elapsed_s", floats(&|p| p.elapsed_secs))?;
        Ok(dict)
    }

    /// The curves as a pandas DataFrame (pandas must be installed).
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let pandas = py.import("pandas").map_err(|e| {
            pyo3::exceptions::PyImportError::new_err(format!(
                "to_pandas needs pandas (pip install pandas): {}",
                e.value(py)
            ))
        })?;
        pandas.call_method1("DataFrame", (self.curves(py)?,))
    }

    /// Each trial's learned model (`babble.Model`), in trial order; None for a trial that
    /// diverged or whose model is too large for a model file.
    #[getter]
    fn models<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(
            py,
            self.models
                .iter()
                .map(|m| m.as_ref().map(|m| m.clone_ref(py))),
        )
    }

    /// Each trial's error after its last evaluation, metres (NaN for a trial that diverged).
    #[getter]
    fn final_error_m<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let errors = self
            .trials
            .iter()
            .map(|t| t.final_error().map_or(f64::NAN, |e| e.mean_m))
            .collect();
        PyArray1::from_vec(py, errors)
    }

    /// Each trial's epoch (samples, online) of divergence, or None.
    #[getter]
    fn diverged_at(&self) -> Vec<Option<u64>> {
        self.trials.iter().map(|t| t.diverged_at).collect()
    }

    /// What `summary.json` holds, as a dict.
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        py.import("json")?
            .call_method1("loads", (&self.summary_json,))
    }

    fn __len__(&self) -> usize {
        self.trials.len()
    }

    fn __repr__(&self) -> String {
        let finals: Vec<f64> = self
            .trials
            .iter()
            .filter_map(|t| t.final_error().map(|e| e.mean_m))
            .collect();
        let mean = finals.iter().sum::<f64>() / finals.len().max(1) as f64;
        format!(
            "<babble.RunResult {} trials, mean final error {:.2} cm>",
            self.trials.len(),
            100.0 * mean
        )
    }
}
