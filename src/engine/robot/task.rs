//! What the learner is asked to do with a robot: the kind of task, and which coordinates of the
//! effector point x = f(q) it observes.

use serde::{Deserialize, Serialize};

/// Names of the effector's coordinates, in the order of its index.
pub(crate) const AXIS_NAMES: [&str; 3] = ["x", "y", "z"];

/// What the learner is asked to do: reach heights along a line (n = 1) or points of a target
/// lattice (n = 1 to 3, the coordinates chosen by an `Observation`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Task {
    /// The effector's height (the paper's Fig. 1 and III-B): y of a planar arm, z in 3-D.
    Height,
    /// The effector's position on the observed coordinates (III-C, IV-D).
    Position,
}

impl Task {
    /// The task's name as configs write it: "height" or "position".
    pub fn name(self) -> &'static str {
        match self {
            Task::Height => "height",
            Task::Position => "position",
        }
    }
}

/// Which coordinates of the effector point x = f(q) consists of, in order (n = 1, 2 or 3).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Observation {
    axes: [usize; 3],
    len: usize,
}

impl Observation {
    /// The planar height task: y only.
    pub const PLANAR_HEIGHT: Self = Self {
        axes: [1, 0, 0],
        len: 1,
    };
    /// The planar position task: x and y.
    pub const PLANAR_POSITION: Self = Self {
        axes: [0, 1, 0],
        len: 2,
    };
    /// The height of a 3-D robot: z.
    pub const SPATIAL_HEIGHT: Self = Self {
        axes: [2, 0, 0],
        len: 1,
    };
    /// The 3-D position: x, y and z.
    pub const SPATIAL: Self = Self {
        axes: [0, 1, 2],
        len: 3,
    };

    /// 1 to 3 distinct coordinates out of x, y, z (0, 1, 2); None otherwise.
    pub fn new(axes: &[usize]) -> Option<Self> {
        let distinct = axes
            .iter()
            .enumerate()
            .all(|(i, a)| *a < 3 && !axes[..i].contains(a));
        if axes.is_empty() || axes.len() > 3 || !distinct {
            return None;
        }
        let mut out = [0; 3];
        out[..axes.len()].copy_from_slice(axes);
        Some(Self {
            axes: out,
            len: axes.len(),
        })
    }

    /// Parses names such as ["x", "z"].
    pub fn from_names(names: &[String]) -> Option<Self> {
        let axes: Option<Vec<usize>> = names
            .iter()
            .map(|n| AXIS_NAMES.iter().position(|a| a == n))
            .collect();
        Self::new(&axes?)
    }

    /// n, the dimension of x.
    pub fn dims(&self) -> usize {
        self.len
    }

    /// Indices (0 = x, 1 = y, 2 = z) of the observed coordinates.
    pub fn axes(&self) -> &[usize] {
        &self.axes[..self.len]
    }

    /// The names ("x", "y", "z") of the observed coordinates, in order.
    pub fn names(&self) -> Vec<&'static str> {
        self.axes().iter().map(|&a| AXIS_NAMES[a]).collect()
    }

    /// Picks the observed coordinates of a 3-D point.
    pub fn pick(&self, point: [f64; 3], out: &mut [f64]) {
        for (o, &a) in out.iter_mut().zip(self.axes()) {
            *o = point[a];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn observations_are_distinct_axes() {
        assert_eq!(Observation::new(&[1]), Some(Observation::PLANAR_HEIGHT));
        assert_eq!(Observation::new(&[0, 1, 2]), Some(Observation::SPATIAL));
        assert_eq!(Observation::new(&[0, 0]), None);
        assert_eq!(Observation::new(&[3]), None);
        assert_eq!(Observation::new(&[]), None);
        let xz = Observation::from_names(&["x".into(), "z".into()]).expect("valid");
        assert_eq!(xz.axes(), &[0, 2]);
        assert_eq!(xz.names(), vec!["x", "z"]);
        let mut out = [0.0; 2];
        xz.pick([1.0, 2.0, 3.0], &mut out);
        assert_eq!(out, [1.0, 3.0]);
    }
}
