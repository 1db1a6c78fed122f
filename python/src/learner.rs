//! `babble.Learner`: one trial stepped from Python, its model and its frames, for notebooks.
//! A step is an epoch, or one sample of online learning. The learner lives on a thread of its own (it is not `Send`) and each method
//! hands it a job, waiting with the GIL released.

use std::sync::mpsc;

use babble::experiment::Config;
use babble::experiment::stepped_trial::SteppedTrial;
use babble::ik::IkModel;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;

use crate::config::PyConfig;
use crate::errors::{config_error, model_error};
use crate::model::PyModel;

type Job = Box<dyn FnOnce(&mut SteppedTrial) + Send>;

/// Trial `trial` of a config, stepped by `run`.
#[pyclass(name = "Learner", module = "babble", frozen)]
pub struct PyLearner {
    config: Config,
    trial: usize,
    jobs: mpsc::Sender<Job>,
}

/// Steps (epochs, or samples online) run between checks for Ctrl-C.
const STEPS_BETWEEN_SIGNAL_CHECKS: u64 = 10;

impl PyLearner {
    /// `job` run on the learner's thread, waited for with the GIL released.
    fn call<R: Send + 'static>(
        &self,
        py: Python<'_>,
        job: impl FnOnce(&mut SteppedTrial) -> R + Send + 'static,
    ) -> PyResult<R> {
        let (answer_tx, answer_rx) = mpsc::channel();
        self.jobs
            .send(Box::new(move |trial| {
                let _ = answer_tx.send(job(trial));
            }))
            .map_err(|_| PyRuntimeError::new_err("the learner's thread has stopped"))?;
        py.detach(move || answer_rx.recv()).map_err(|_| {
            PyRuntimeError::new_err("the learner's thread failed; see the message above")
        })
    }
}

#[pymethods]
impl PyLearner {
    #[new]
    #[pyo3(signature = (config, *, trial = 0))]
    fn new(config: &PyConfig, trial: usize) -> PyResult<Self> {
        let config = config.config.clone();
        let (jobs, queue) = mpsc::channel::<Job>();
        let own = config.clone();
        std::thread::Builder::new()
            .name("babble learner".into())
            .spawn(move || {
                let mut recorded = SteppedTrial::new(&own, trial as u64);
                // Ends when the Python object, and with it the sender, goes.
                for job in queue {
                    job(&mut recorded);
                }
            })
            .map_err(|e| PyRuntimeError::new_err(format!("cannot start the learner: {e}")))?;
        Ok(Self {
            config,
            trial,
            jobs,
        })
    }

    /// Runs `epochs` more epochs (samples, online; fewer if the model diverges) with the GIL
    /// released; Ctrl-C stops it within a few steps, the learner as far as it got.
    fn run(&self, py: Python<'_>, epochs: u64) -> PyResult<()> {
        let end = self.call(py, move |t| t.steps().saturating_add(epochs))?;
        loop {
            let more = self.call(py, move |t| {
                let next = (t.steps() + STEPS_BETWEEN_SIGNAL_CHECKS).min(end);
                t.advance_to(next);
                t.steps() < end && t.diverged_at().is_none()
            })?;
            if !more {
                break;
            }
            py.check_signals()?;
        }
        self.call(py, |t| t.record_now())
    }

    /// Epochs run so far (samples, online).
    #[getter]
    fn epoch(&self, py: Python<'_>) -> PyResult<u64> {
        self.call(py, |t| t.steps())
    }

    /// The mean error over X*'s lattice now, metres.
    #[getter]
    fn error_m(&self, py: Python<'_>) -> PyResult<f64> {
        self.call(py, |t| t.snapshot().error.mean_m)
    }

    /// The epoch (sample, online) at which the model became non-finite, or None.
    #[getter]
    fn diverged_at(&self, py: Python<'_>) -> PyResult<Option<u64>> {
        self.call(py, |t| t.diverged_at())
    }

    /// The model as it is now, as a model file holds it.
    #[getter]
    fn model(&self, py: Python<'_>) -> PyResult<PyModel> {
        let config = self.config.clone();
        let trial = self.trial;
        let model = self
            .call(py, move |t| {
                IkModel::from_learned(&config, &t.snapshot().model, trial, t.steps())
            })?
            .map_err(model_error)?;
        Ok(PyModel::new(model))
    }

    /// The learner's views now, drawn with no display: all of them (`view="frame"`) or one
    /// ("workspace", "joint-space", "learning-curve"); `legend` says what each mark means;
    /// `reach` is a target x* the frame reaches for, as the window's Reach mode.
    #[cfg(feature = "render")]
    #[pyo3(signature = (*, width = 960, height = 540, view = "frame", legend = false, reach = None))]
    fn render(
        &self,
        py: Python<'_>,
        width: u32,
        height: u32,
        view: &str,
        legend: bool,
        reach: Option<Vec<f64>>,
    ) -> PyResult<crate::frame::PyFrame> {
        use babble::render::FrameOptions;
        use babble::render::views::reach_marks::ReachRequest;
        let maximised = crate::frame::parse_view(view)?;
        let mut options = FrameOptions {
            show_legend: legend,
            ..FrameOptions::default()
        };
        if let Some(target) = reach {
            let n = self
                .config
                .observation()
                .map_err(|e| config_error(py, e))?
                .dims();
            if target.len() != n || !target.iter().all(|v| v.is_finite()) {
                return Err(pyo3::exceptions::PyValueError::new_err(format!(
                    "reach {target:?}: expected {n} finite target coordinates, metres"
                )));
            }
            options.reach = Some(ReachRequest {
                target,
                refine: false,
            });
        }
        self.call(py, move |t| {
            crate::frame::render(&t.snapshot(), &options, maximised, (width, height))
        })?
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let (epoch, error_m) = self.call(py, |t| (t.steps(), t.snapshot().error.mean_m))?;
        Ok(format!(
            "<babble.Learner trial {} at epoch {epoch}, error {:.2} cm>",
            self.trial,
            100.0 * error_m
        ))
    }
}
