//! An epoch's samples as rows: what the learner observed, the weights it gave them, and the
//! target path they followed.

/// Where a sample came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SampleKind {
    /// Along the target path (goal, direct) or drawn at random (motor).
    Explored,
    /// The home posture sample of eq. (12).
    Home,
}

/// The samples of one epoch: observed x (n per row), observed q (m per row), weights, kinds,
/// and the epoch's target path (n per target; empty for motor babbling).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EpochSamples {
    /// n, the number of observed effector coordinates per row.
    pub inputs: usize,
    /// m, the number of joint values per row.
    pub joints: usize,
    /// x*_t, the epoch's target path, n values per target in metres; empty for motor
    /// babbling.
    pub targets: Vec<f64>,
    /// x_t^v, the observed effector positions, n per row in metres, sensory noise included.
    pub observed: Vec<f64>,
    /// q_t^v, the observed joint values, m per row in learner units: the executed posture,
    /// joint limits applied, sensory noise included.
    pub commands: Vec<f64>,
    /// w_t^v, the weight of each row (eq. 11; 1 for the home posture and the baselines).
    pub weights: Vec<f64>,
    /// Where each row came from.
    pub kinds: Vec<SampleKind>,
}

impl EpochSamples {
    /// The number of rows.
    pub fn len(&self) -> usize {
        self.weights.len()
    }

    /// Whether there are no rows, as before the first epoch or in a learner keeping none.
    pub fn is_empty(&self) -> bool {
        self.weights.is_empty()
    }

    /// Sets up `rows` rows (contents unspecified until written).
    pub(crate) fn reset(&mut self, inputs: usize, joints: usize, rows: usize) {
        self.inputs = inputs;
        self.joints = joints;
        self.targets.clear();
        self.observed.resize(rows * inputs, 0.0);
        self.commands.resize(rows * joints, 0.0);
        self.weights.resize(rows, 0.0);
        self.kinds.resize(rows, SampleKind::Explored);
    }
}
