//! What an online learner shows at one sample, copied out for drawing: the movement under way
//! (the straight target line to a goal, or the joint-space line home), the latest sample's
//! target x*_t, what was commanded q_t and reached x_t, the posture g(x*_t) the map alone
//! would have commanded (the exploration walk's push is the difference), and where the
//! effector went in the last few samples.

/// How many of the latest reached points the trail keeps.
pub const TRAIL_SAMPLES: usize = 40;

/// The movement under way after the latest sample.
#[derive(Clone, Debug, PartialEq)]
pub enum MovementMarks {
    /// Targets on the straight line from `from` to `goal` (n values each), `done` of S made.
    ToGoal {
        /// Where the line starts.
        from: Vec<f64>,
        /// Where it ends.
        goal: Vec<f64>,
        /// Steps made.
        done: usize,
    },
    /// Postures on the straight joint-space line from `from` (m values) to home, `done` of S
    /// made.
    Home {
        /// Where the line starts.
        from: Vec<f64>,
        /// Steps made.
        done: usize,
    },
}

/// An online learner's marks at one sample.
#[derive(Clone, Debug, PartialEq)]
pub struct OnlineMarks {
    /// The movement under way.
    pub movement: MovementMarks,
    /// S, the samples of one movement.
    pub movement_steps: usize,
    /// x*_t, n values (the home effector before the first sample, and the reached point
    /// on the way home, which has no targets).
    pub target: Vec<f64>,
    /// x_t as observed, n values.
    pub reached: Vec<f64>,
    /// q_t as commanded: g(x*_t) pushed by the walk, limits applied (m values).
    pub commanded: Vec<f64>,
    /// g(x*_t), limits applied: the command without the walk's push (m values); q_t on the
    /// way home.
    pub unperturbed: Vec<f64>,
    /// Where the effector went in the latest samples (all three coordinates, observed or
    /// not), oldest first, at most [`TRAIL_SAMPLES`].
    pub trail: Vec<[f64; 3]>,
    /// Whether the latest sample was one of a movement home.
    pub went_home: bool,
}

impl OnlineMarks {
    /// Whether the learner is on its way home (or about to start back).
    pub fn homing(&self) -> bool {
        matches!(self.movement, MovementMarks::Home { .. })
    }

    /// The goal of the movement under way, if it goes to one.
    pub fn goal(&self) -> Option<&[f64]> {
        match &self.movement {
            MovementMarks::ToGoal { goal, .. } => Some(goal),
            MovementMarks::Home { .. } => None,
        }
    }
}
