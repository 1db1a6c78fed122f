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
    pub inputs: usize,
    pub joints: usize,
    pub targets: Vec<f64>,
    pub observed: Vec<f64>,
    pub commands: Vec<f64>,
    pub weights: Vec<f64>,
    pub kinds: Vec<SampleKind>,
}

impl EpochSamples {
    pub fn len(&self) -> usize {
        self.weights.len()
    }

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
