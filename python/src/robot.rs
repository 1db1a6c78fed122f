//! `babble.Robot`: a built-in robot or a URDF file, read as `babble robot` reads it, with its
//! forward kinematics on many postures at once.

use std::path::Path;

use babble::engine::urdf::{self, ParsedUrdf, RobotSpec};
use babble::engine::{JointKind, KinematicTree};
use numpy::PyArray1;
use pyo3::prelude::*;

use crate::arrays::{matrix, rows};
use crate::errors::RobotError;
use crate::model::limits_array;

/// A robot as babble reads it: the serial chain from its root to the effector point.
#[pyclass(name = "Robot", module = "babble", frozen)]
pub struct PyRobot {
    tree: KinematicTree,
    source: String,
}

fn robot_error(e: impl std::fmt::Display) -> PyErr {
    RobotError::new_err(e.to_string())
}

/// The robot `name` (a built-in) or at the path `name`, its effector where given.
fn load(
    name: &str,
    effector_link: Option<&str>,
    effector_point_m: Option<[f64; 3]>,
) -> PyResult<KinematicTree> {
    let (parsed, mut spec) = match (urdf::built_in_urdf(name), urdf::built_in_spec(name)) {
        (Some(text), Some(spec)) => (ParsedUrdf::parse(text).map_err(robot_error)?, spec),
        _ => {
            let path = Path::new(name);
            if !path.exists() {
                return Err(robot_error(format!(
                    "no built-in robot or file named {name:?}; the built-ins are {}",
                    urdf::BUILT_IN_ROBOTS.join(", ")
                )));
            }
            let text = urdf::read_urdf_file(path).map_err(robot_error)?;
            let parsed = ParsedUrdf::parse(&text).map_err(robot_error)?;
            let effector_link = match effector_link {
                Some(link) => link.to_string(),
                None => parsed.sole_leaf_link().map_err(robot_error)?,
            };
            let spec = RobotSpec {
                effector_link,
                effector_point: [0.0; 3],
                active_joints: None,
                frozen_joints: Vec::new(),
            };
            (parsed, spec)
        }
    };
    if let Some(link) = effector_link {
        spec.effector_link = link.to_string();
    }
    if let Some(point) = effector_point_m {
        spec.effector_point = point;
    }
    parsed.into_tree(&spec).map_err(robot_error)
}

#[pymethods]
impl PyRobot {
    /// `robot`: a built-in robot's name (`babble robot list`) or a URDF file's path;
    /// `effector_link`: the link carrying the effector (default: the built-in's, or the file's
    /// only leaf link); `effector_point`: the point in that link's frame, metres.
    #[new]
    #[pyo3(signature = (robot, *, effector_link = None, effector_point = None))]
    fn new(
        py: Python<'_>,
        robot: std::path::PathBuf,
        effector_link: Option<String>,
        effector_point: Option<[f64; 3]>,
    ) -> PyResult<Self> {
        let source = robot.to_string_lossy().into_owned();
        if source == babble::experiment::config::PLANAR {
            return Err(robot_error(
                "the planar arm is made by a config (babble.Config(joints=..., segments_m=...)), \
                 not loaded as a robot; give a built-in robot's name or a URDF file",
            ));
        }
        if let Some(p) = effector_point
            && !p.iter().all(|v| v.is_finite())
        {
            return Err(robot_error(format!(
                "effector_point {p:?}: every coordinate must be finite"
            )));
        }
        let tree = py.detach(|| load(&source, effector_link.as_deref(), effector_point))?;
        Ok(Self { tree, source })
    }

    /// The joints a posture gives values for, in its order (the learner's order).
    #[getter]
    fn joints(&self) -> Vec<String> {
        self.tree.active().iter().map(|j| j.name.clone()).collect()
    }

    /// Each joint's kind: "revolute", "continuous" or "prismatic".
    #[getter]
    fn joint_kinds(&self) -> Vec<&'static str> {
        self.tree.active().iter().map(|j| j.kind.name()).collect()
    }

    /// (m, 2): each joint's [lower, upper] limit (radians, metres for prismatic joints), NaN
    /// where it has none.
    #[getter]
    fn limits<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let limits: Vec<Option<(f64, f64)>> = self.tree.active().iter().map(|j| j.limits).collect();
        limits_array(py, &limits)
    }

    /// m, the joints a posture gives values for.
    #[getter]
    fn n_joints(&self) -> usize {
        self.tree.joints()
    }

    /// The robot's name in its URDF.
    #[getter]
    fn name(&self) -> &str {
        self.tree.name()
    }

    #[getter]
    fn effector_link(&self) -> &str {
        self.tree.effector_link()
    }

    /// The effector point in the effector link's frame, metres.
    #[getter]
    fn effector_point<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.tree.effector_point_m())
    }

    /// f(q): the effector position (x, y, z) in metres in the root frame for every row of `q`
    /// (N, m) of joint values (radians, metres for prismatic joints): an (N, 3) array.
    fn fk<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let m = self.tree.joints();
        let postures = rows(
            q,
            "q",
            m,
            &format!("{m} joint values in the order of `.joints`"),
        )?;
        let values = postures.values;
        let tree = &self.tree;
        let x = py.detach(|| {
            let mut x = Vec::with_capacity(values.len() / m.max(1) * 3);
            for q in values.chunks_exact(m) {
                x.extend(tree.effector(q));
            }
            x
        });
        matrix(py, x, postures.count, 3, postures.single)
    }

    fn __repr__(&self) -> String {
        let prismatic = self
            .tree
            .active()
            .iter()
            .filter(|j| j.kind == JointKind::Prismatic)
            .count();
        let extra = if prismatic > 0 {
            format!(", {prismatic} prismatic")
        } else {
            String::new()
        };
        format!(
            "<babble.Robot {:?} from {:?}: {} joints{extra}, effector {}>",
            self.tree.name(),
            self.source,
            self.tree.joints(),
            self.tree.effector_link()
        )
    }
}
