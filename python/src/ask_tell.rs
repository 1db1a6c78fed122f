//! `babble.BatchAskTell` and `babble.OnlineAskTell`: a learner that asks for the postures it
//! wants tried and is told where the robot's effector went, so the forward model can be any
//! Python code (a simulator, a real robot, a camera).

use babble::ask_tell::{AskTellError, BatchAskTell, Joints, OnlineAskTell};
use babble::experiment::Config;
use babble::ik::IkModel;
use numpy::PyArray1;
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::arrays::{matrix, rows};
use crate::config::PyConfig;
use crate::errors::model_error;
use crate::model::PyModel;

create_exception!(
    babble,
    AskTellErrorPy,
    PyValueError,
    "An ask/tell learner refused a call: a told array of the wrong length or not finite, a \
     tell with no ask, a second ask before the tell, joint limits it can't use, or a model \
     that diverged. The learner is as it was before the call."
);

fn ask_tell_error(e: AskTellError) -> PyErr {
    AskTellErrorPy::new_err(e.to_string())
}

/// The joints from Python: `limits` (m, 2) with NaN or ±inf where a joint has no limit,
/// `home` (default: the config's home posture) and whether the learner normalises them
/// (default: the config's `normalise_joints` where every limit is finite).
fn joints_of(
    config: &Config,
    limits: Option<&Bound<'_, PyAny>>,
    home: Option<&Bound<'_, PyAny>>,
    normalised: Option<bool>,
) -> PyResult<Joints> {
    let home = match home {
        Some(home) => {
            let home = rows(home, "home", array_len(home)?, "one value per joint")?;
            if !home.single {
                return Err(PyValueError::new_err(
                    "home must be one posture, shape (m,)",
                ));
            }
            home.values
        }
        None => config
            .home_rad
            .clone()
            .ok_or_else(|| PyValueError::new_err("the config gives no home posture; pass home="))?,
    };
    let m = home.len();
    let (lower, upper) = match limits {
        Some(limits) => {
            let limits = limits_rows(limits, m)?;
            let lower = limits.iter().map(|(l, _)| *l).collect();
            let upper = limits.iter().map(|(_, u)| *u).collect();
            (lower, upper)
        }
        None => (vec![f64::NEG_INFINITY; m], vec![f64::INFINITY; m]),
    };
    let all_finite = lower.iter().chain(&upper).all(|v: &f64| v.is_finite());
    let normalised = normalised.unwrap_or(config.normalise_joints && all_finite);
    Ok(Joints {
        lower,
        upper,
        home,
        normalised,
    })
}

/// The length of a 1-D array-like, for reading it as one row.
fn array_len(obj: &Bound<'_, PyAny>) -> PyResult<usize> {
    let shape: Vec<usize> = obj
        .py()
        .import("numpy")?
        .call_method1("shape", (obj,))?
        .extract()?;
    Ok(shape.last().copied().unwrap_or(0))
}

/// (m, 2) limits: NaN or ±inf means none on that side.
fn limits_rows(limits: &Bound<'_, PyAny>, m: usize) -> PyResult<Vec<(f64, f64)>> {
    let py = limits.py();
    let array = py
        .import("numpy")?
        .call_method1("asarray", (limits, "float64"))
        .map_err(|e| {
            PyValueError::new_err(format!(
                "limits is not an array of numbers: {}",
                e.value(py)
            ))
        })?;
    let shape: Vec<usize> = array.getattr("shape")?.extract()?;
    if shape != [m, 2] {
        return Err(PyValueError::new_err(format!(
            "limits has shape {shape:?}; expected ({m}, 2): [lower, upper] per joint of home"
        )));
    }
    let values: Vec<Vec<f64>> = array.call_method0("tolist")?.extract()?;
    Ok(values
        .into_iter()
        .map(|row| {
            let lower = if row[0].is_nan() {
                f64::NEG_INFINITY
            } else {
                row[0]
            };
            let upper = if row[1].is_nan() {
                f64::INFINITY
            } else {
                row[1]
            };
            (lower, upper)
        })
        .collect())
}

/// The learner's model as a model file holds it, for `config`'s robot.
fn model_of(
    config: &Config,
    model: &babble::engine::LearnedModel,
    trial: usize,
    learned_for: u64,
) -> PyResult<PyModel> {
    let file = IkModel::from_learned(config, model, trial, learned_for).map_err(model_error)?;
    Ok(PyModel::new(file))
}

/// Batch goal babbling (Algorithm 1) with the robot in Python: `ask()` gives an epoch's
/// postures, (K, m), to execute open-loop; `tell(x)` takes where the effector went, (K, n).
#[pyclass(name = "BatchAskTell", module = "babble")]
pub struct PyBatchAskTell {
    learner: BatchAskTell,
    config: Config,
    trial: usize,
}

#[pymethods]
impl PyBatchAskTell {
    /// `config`'s learning keys (task, X*, strategy, R, V, ...; its robot keys aside) for a
    /// robot whose joints have `limits` (m, 2; NaN or ±inf for none) and `home` (m,); `seed`
    /// (default: the config's) and `trial` choose the random stream, as in `babble.run`.
    #[new]
    #[pyo3(signature = (config, *, limits = None, home = None, normalised = None, seed = None, trial = 0))]
    fn new(
        config: &PyConfig,
        limits: Option<&Bound<'_, PyAny>>,
        home: Option<&Bound<'_, PyAny>>,
        normalised: Option<bool>,
        seed: Option<u64>,
        trial: usize,
    ) -> PyResult<Self> {
        let config = config.config.clone();
        let joints = joints_of(&config, limits, home, normalised)?;
        let seed = seed.unwrap_or(config.seed);
        let learner =
            BatchAskTell::new(&config, &joints, seed, trial as u64).map_err(ask_tell_error)?;
        Ok(Self {
            learner,
            config,
            trial,
        })
    }

    /// The epoch's postures to execute: (K, m), robot units.
    fn ask<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let q = self.learner.ask().map_err(ask_tell_error)?;
        let m = self.learner.joints();
        matrix(py, q.clone(), q.len() / m, m, false)
    }

    /// Where the effector went for each asked posture, (K, n) metres, in the order asked; the
    /// learner learns the epoch.
    fn tell(&mut self, py: Python<'_>, x: &Bound<'_, PyAny>) -> PyResult<()> {
        let n = self.learner.dims();
        let reached = rows(x, "x", n, &format!("{n} observed coordinates, metres"))?;
        let learner = &mut self.learner;
        py.detach(|| learner.tell(&reached.values))
            .map_err(ask_tell_error)
    }

    /// g(X*) for the evaluation targets, (K, m): execute them, then `tell_evaluation`.
    fn ask_evaluation<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let q = self.learner.ask_evaluation().map_err(ask_tell_error)?;
        let m = self.learner.joints();
        matrix(py, q.clone(), q.len() / m, m, false)
    }

    /// Where the evaluation postures went, (K, n): the mean error over X*, metres.
    fn tell_evaluation(&mut self, x: &Bound<'_, PyAny>) -> PyResult<f64> {
        let n = self.learner.dims();
        let reached = rows(x, "x", n, &format!("{n} observed coordinates, metres"))?;
        let error = self
            .learner
            .tell_evaluation(&reached.values)
            .map_err(ask_tell_error)?;
        Ok(error.mean_m)
    }

    /// g(x*) for (N, n) targets: (N, m) postures, clamped to the limits.
    fn ik<'py>(&self, py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let n = self.learner.dims();
        let m = self.learner.joints();
        let targets = rows(x, "x", n, &format!("{n} target coordinates, metres"))?;
        let learner = &self.learner;
        let q = py
            .detach(|| learner.estimate(&targets.values))
            .map_err(ask_tell_error)?;
        matrix(py, q, targets.count, m, targets.single)
    }

    /// X*, the evaluation targets: (K, n).
    #[getter]
    fn evaluation_targets<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let x = self.learner.evaluation_targets().to_vec();
        let n = self.learner.dims();
        matrix(py, x.clone(), x.len() / n, n, false)
    }

    #[getter]
    fn epoch(&self) -> u64 {
        self.learner.epoch()
    }

    #[getter]
    fn diverged_at(&self) -> Option<u64> {
        self.learner.diverged_at()
    }

    /// m, a posture's joint values.
    #[getter]
    fn n_joints(&self) -> usize {
        self.learner.joints()
    }

    /// n, a reached point's coordinates.
    #[getter]
    fn n_inputs(&self) -> usize {
        self.learner.dims()
    }

    /// The model learned so far as a `babble.Model` of the config's robot (meaningful when
    /// the config names the robot that is asked, as for a URDF the simulator loads too).
    #[getter]
    fn model(&self) -> PyResult<PyModel> {
        model_of(
            &self.config,
            &self.learner.model(),
            self.trial,
            self.learner.epoch(),
        )
    }

    fn __repr__(&self) -> String {
        format!(
            "<babble.BatchAskTell {} joints, {} coordinates, epoch {}>",
            self.learner.joints(),
            self.learner.dims(),
            self.learner.epoch()
        )
    }
}

/// Online goal babbling with the robot in Python: `ask()` gives one posture (m,), `tell(x)`
/// where it went (n,). The first ask is the home posture.
#[pyclass(name = "OnlineAskTell", module = "babble")]
pub struct PyOnlineAskTell {
    learner: OnlineAskTell,
    config: Config,
    trial: usize,
}

#[pymethods]
impl PyOnlineAskTell {
    /// As `BatchAskTell`, for online learning's keys.
    #[new]
    #[pyo3(signature = (config, *, limits = None, home = None, normalised = None, seed = None, trial = 0))]
    fn new(
        config: &PyConfig,
        limits: Option<&Bound<'_, PyAny>>,
        home: Option<&Bound<'_, PyAny>>,
        normalised: Option<bool>,
        seed: Option<u64>,
        trial: usize,
    ) -> PyResult<Self> {
        let config = config.config.clone();
        let joints = joints_of(&config, limits, home, normalised)?;
        let seed = seed.unwrap_or(config.seed);
        let learner =
            OnlineAskTell::new(&config, &joints, seed, trial as u64).map_err(ask_tell_error)?;
        Ok(Self {
            learner,
            config,
            trial,
        })
    }

    /// The next posture to execute: (m,), robot units.
    fn ask<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let q = self.learner.ask().map_err(ask_tell_error)?;
        Ok(PyArray1::from_vec(py, q))
    }

    /// Where the effector went, (n,) metres; the learner learns the sample.
    fn tell(&mut self, x: &Bound<'_, PyAny>) -> PyResult<()> {
        let n = self.learner.dims();
        let reached = rows(x, "x", n, &format!("{n} observed coordinates, metres"))?;
        self.learner.tell(&reached.values).map_err(ask_tell_error)
    }

    /// g(X*) for the evaluation targets, (K, m).
    fn ask_evaluation<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let q = self.learner.ask_evaluation().map_err(ask_tell_error)?;
        let m = self.learner.joints();
        matrix(py, q.clone(), q.len() / m, m, false)
    }

    /// Where the evaluation postures went, (K, n): the mean error over X*, metres.
    fn tell_evaluation(&mut self, x: &Bound<'_, PyAny>) -> PyResult<f64> {
        let n = self.learner.dims();
        let reached = rows(x, "x", n, &format!("{n} observed coordinates, metres"))?;
        let error = self
            .learner
            .tell_evaluation(&reached.values)
            .map_err(ask_tell_error)?;
        Ok(error.mean_m)
    }

    /// g(x*) for (N, n) targets: (N, m) postures.
    fn ik<'py>(&self, py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let n = self.learner.dims();
        let m = self.learner.joints();
        let targets = rows(x, "x", n, &format!("{n} target coordinates, metres"))?;
        let learner = &self.learner;
        let q = py
            .detach(|| learner.estimate(&targets.values))
            .map_err(ask_tell_error)?;
        matrix(py, q, targets.count, m, targets.single)
    }

    #[getter]
    fn evaluation_targets<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let x = self.learner.evaluation_targets().to_vec();
        let n = self.learner.dims();
        matrix(py, x.clone(), x.len() / n, n, false)
    }

    /// Samples learned so far.
    #[getter]
    fn samples(&self) -> u64 {
        self.learner.samples()
    }

    #[getter]
    fn n_joints(&self) -> usize {
        self.learner.joints()
    }

    #[getter]
    fn n_inputs(&self) -> usize {
        self.learner.dims()
    }

    /// The model learned so far (see `BatchAskTell.model`); None before the home posture was
    /// told.
    #[getter]
    fn model(&self) -> PyResult<Option<PyModel>> {
        self.learner
            .model()
            .map(|model| model_of(&self.config, model, self.trial, self.learner.samples()))
            .transpose()
    }

    fn __repr__(&self) -> String {
        format!(
            "<babble.OnlineAskTell {} joints, {} coordinates, {} samples>",
            self.learner.joints(),
            self.learner.dims(),
            self.learner.samples()
        )
    }
}
