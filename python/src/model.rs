//! `babble.Model`: a learned inverse kinematics, read from or written to a model file
//! (`babble-ik/1`, docs/model-format.md) as `babble ik` reads it.

use std::path::PathBuf;
use std::sync::Arc;

use babble::ik::{IkModel, RefineOptions, SolveScratch};
use numpy::ndarray::Array2;
use numpy::{PyArray1, PyArray2, PyArrayDyn, PyArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::arrays::{Rows, column, matrix, rows};
use crate::errors::model_error;

/// A learned g(x*): joint values (radians, metres for prismatic joints) for targets x*
/// (metres).
#[pyclass(name = "Model", module = "babble", frozen)]
pub struct PyModel {
    pub model: Arc<IkModel>,
}

impl PyModel {
    pub fn new(model: IkModel) -> Self {
        Self {
            model: Arc::new(model),
        }
    }

    fn targets(&self, x: &Bound<'_, PyAny>, name: &str) -> PyResult<Rows> {
        let n = self.model.inputs();
        let axes = self.model.axis_names().join(", ");
        rows(
            x,
            name,
            n,
            &format!("{n} target coordinates ({axes}), metres"),
        )
    }

    fn postures(&self, q: &Bound<'_, PyAny>, name: &str) -> PyResult<Rows> {
        let m = self.model.joints();
        rows(
            q,
            name,
            m,
            &format!("{m} joint values in the order of `.joints`"),
        )
    }
}

#[pymethods]
impl PyModel {
    /// Reads and checks a model file (a URDF robot's file is the one the model recorded, else
    /// the file of its name beside the model).
    #[staticmethod]
    #[pyo3(signature = (path, *, robot_file = None))]
    fn load(py: Python<'_>, path: PathBuf, robot_file: Option<PathBuf>) -> PyResult<Self> {
        let model = py
            .detach(|| IkModel::load_with_robot_file(&path, robot_file.as_deref()))
            .map_err(model_error)?;
        Ok(Self::new(model))
    }

    /// Writes the model file (JSON), as `babble ik` and `babble gui --model` read it.
    fn save(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        py.detach(|| self.model.save(&path)).map_err(model_error)
    }

    /// The model file's text.
    fn to_json(&self) -> PyResult<String> {
        self.model.to_json().map_err(model_error)
    }

    /// q = g(x*) for every row of `x` (N, n): an (N, m) array, clamped to the joint limits as
    /// the robot executes it. A (n,) target gives an (m,) posture.
    fn ik<'py>(&self, py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let targets = self.targets(x, "x")?;
        let m = self.model.joints();
        // Written in place into numpy's own allocation, which takes large arrays in huge
        // pages: far fewer page faults than a fresh Vec of the same size.
        let q = if targets.single {
            PyArray1::<f64>::zeros(py, m, false).into_any()
        } else {
            PyArray2::<f64>::zeros(py, [targets.count, m], false).into_any()
        };
        {
            let q = q.cast::<PyArrayDyn<f64>>()?;
            let mut q = q.readwrite();
            let out = q.as_slice_mut()?;
            let model = Arc::clone(&self.model);
            let values = targets.values;
            py.detach(move || solve_rows(&model, &values, out));
        }
        Ok(q)
    }

    /// Where the effector arrives at joint values `q` (N, m): an (N, n) array of the observed
    /// coordinates, metres.
    fn fk<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let postures = self.postures(q, "q")?;
        let (n, m) = (self.model.inputs(), self.model.joints());
        let model = Arc::clone(&self.model);
        let values = postures.values;
        let x = py.detach(move || {
            let mut x = vec![0.0; values.len() / m.max(1) * n];
            for (q, x) in values.chunks_exact(m).zip(x.chunks_exact_mut(n)) {
                model.reached(q, x);
            }
            x
        });
        matrix(py, x, postures.count, n, postures.single)
    }

    /// Damped-least-squares steps on the robot's kinematics towards each target of `x`, from
    /// `q` (default: g(x)), within the joint limits. Returns (q, error_m, converged): the
    /// refined postures, ‖f(q) − x*‖ in metres and whether it is within `tolerance_m`.
    #[pyo3(signature = (x, q = None, *, max_steps = 100, tolerance_m = 1e-4, damping_m = 1e-2))]
    fn refine<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        q: Option<&Bound<'py, PyAny>>,
        max_steps: usize,
        tolerance_m: f64,
        damping_m: f64,
    ) -> PyResult<Bound<'py, PyTuple>> {
        if !(tolerance_m.is_finite() && tolerance_m > 0.0) {
            return Err(PyValueError::new_err(format!(
                "tolerance_m is {tolerance_m}; it must be a finite number > 0"
            )));
        }
        if !(damping_m.is_finite() && damping_m >= 0.0) {
            return Err(PyValueError::new_err(format!(
                "damping_m is {damping_m}; it must be a finite number ≥ 0"
            )));
        }
        let targets = self.targets(x, "x")?;
        let (n, m) = (self.model.inputs(), self.model.joints());
        let start = match q {
            Some(q) => {
                let start = self.postures(q, "q")?;
                if start.count != targets.count || start.single != targets.single {
                    return Err(PyValueError::new_err(format!(
                        "q has {} postures for {} targets of x; give one posture per target",
                        start.count, targets.count
                    )));
                }
                Some(start.values)
            }
            None => None,
        };
        let options = RefineOptions {
            max_steps,
            tolerance_m,
            damping_m,
        };
        let model = Arc::clone(&self.model);
        let values = targets.values;
        let count = targets.count;
        let (q, errors, converged) = py.detach(move || {
            let mut q = match start {
                Some(q) => q,
                None => {
                    let mut q = vec![0.0; count * m];
                    solve_rows(&model, &values, &mut q);
                    q
                }
            };
            let mut errors = vec![0.0; count];
            let mut converged = vec![false; count];
            for (((target, q), e), c) in values
                .chunks_exact(n)
                .zip(q.chunks_exact_mut(m))
                .zip(&mut errors)
                .zip(&mut converged)
            {
                let refined = model.refine(target, q, &options);
                *e = refined.error_m;
                *c = refined.converged;
            }
            (q, errors, converged)
        });
        let q = matrix(py, q, count, m, targets.single)?;
        let errors = column(py, errors, targets.single)?;
        let converged: Bound<'py, PyAny> = if targets.single {
            converged[0].into_pyobject(py)?.to_owned().into_any()
        } else {
            PyArray1::from_vec(py, converged).into_any()
        };
        PyTuple::new(py, [q, errors, converged])
    }

    /// Whether each target of `x` lies in the box of X* the model was trained on.
    fn in_region<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let targets = self.targets(x, "x")?;
        let n = self.model.inputs();
        let inside: Vec<bool> = targets
            .values
            .chunks_exact(n)
            .map(|t| self.model.in_region(t))
            .collect();
        if targets.single {
            return Ok(inside[0].into_pyobject(py)?.to_owned().into_any());
        }
        Ok(PyArray1::from_vec(py, inside).into_any())
    }

    /// The joints g commands, in the order of a posture's values.
    #[getter]
    fn joints(&self) -> Vec<String> {
        self.model.joint_names().to_vec()
    }

    /// The observed coordinates of a target, in the order of its values ("x", "y", "z").
    #[getter]
    fn axes(&self) -> Vec<&'static str> {
        self.model.axis_names()
    }

    /// n, a target's coordinates.
    #[getter]
    fn n_inputs(&self) -> usize {
        self.model.inputs()
    }

    /// m, a posture's joint values.
    #[getter]
    fn n_joints(&self) -> usize {
        self.model.joints()
    }

    /// (m, 2): each joint's [lower, upper] limit, NaN where it has none.
    #[getter]
    fn limits<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        limits_array(py, self.model.joint_limits())
    }

    /// The home posture the model was learned from, (m,).
    #[getter]
    fn home<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.model.home())
    }

    /// (n, 2): the box of X* the model was trained on, [min, max] per coordinate, metres.
    #[getter]
    fn region<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let region = self.model.region();
        let values = region.iter().flat_map(|&(a, b)| [a, b]).collect();
        matrix(py, values, region.len(), 2, false)
    }

    /// "polynomial" (batch goal babbling) or "llm" (online learning's local linear map).
    #[getter]
    fn kind(&self) -> &'static str {
        self.model.file().model.kind()
    }

    /// The epochs (samples, when learned online) it was learned for.
    #[getter]
    fn learned_for(&self) -> u64 {
        let provenance = &self.model.file().provenance;
        provenance.samples.unwrap_or(provenance.epochs)
    }

    /// The mean error over X*'s lattice when it was saved, metres.
    #[getter]
    fn error_m(&self) -> f64 {
        self.model.file().region.error.mean_m
    }

    fn __repr__(&self) -> String {
        format!(
            "<babble.Model {} of {} joints for {} coordinates, learned for {}, error {:.2} cm>",
            self.kind(),
            self.model.joints(),
            self.model.inputs(),
            self.learned_for(),
            100.0 * self.error_m()
        )
    }
}

/// Targets solved a block at a time: the solver's working memory (the conditioned targets, the
/// features) then stays the size of a block, in cache, however many targets there are. Each
/// row's answer is the same bits in any block.
const SOLVE_BLOCK_ROWS: usize = 4096;

/// g(x*) for every target of `targets` into `q`, as `IkModel::solve_batch` gives them.
pub fn solve_rows(model: &IkModel, targets: &[f64], q: &mut [f64]) {
    let (n, m) = (model.inputs(), model.joints());
    let mut scratch = SolveScratch::default();
    for (x, q) in targets
        .chunks(SOLVE_BLOCK_ROWS * n)
        .zip(q.chunks_mut(SOLVE_BLOCK_ROWS * m))
    {
        model.solve_batch(x, q, &mut scratch);
    }
}

/// (m, 2) limits, NaN where a joint has none.
pub fn limits_array<'py>(
    py: Python<'py>,
    limits: &[Option<(f64, f64)>],
) -> PyResult<Bound<'py, PyAny>> {
    let values: Vec<f64> = limits
        .iter()
        .flat_map(|l| l.map_or([f64::NAN, f64::NAN], |(a, b)| [a, b]))
        .collect();
    let array = Array2::from_shape_vec((limits.len(), 2), values)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    Ok(numpy::PyArray2::from_owned_array(py, array).into_any())
}
