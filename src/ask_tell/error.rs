//! What goes wrong when a learner is driven by ask and tell: a robot described wrongly, an
//! answer of the wrong size or with values that are not numbers, an answer to nothing asked.

/// An ask/tell learner's refusal; the learner is left as it was.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum AskTellError {
    /// A list of values has the wrong length.
    #[error("{what} has {got} values, expected {expected}")]
    WrongLength {
        /// What the values are.
        what: &'static str,
        /// The length expected.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// A value is NaN or infinite where a number is needed.
    #[error("{what} has the value {value} at index {index}, expected a finite number")]
    NotFinite {
        /// What the values are.
        what: &'static str,
        /// Where in the list.
        index: usize,
        /// The value given.
        value: f64,
    },
    /// A joint's limits are NaN, reversed, or (for normalised joints) not finite and apart.
    #[error("joint {joint}: limits [{lower}, {upper}] {problem}")]
    JointLimits {
        /// The joint, counted from 0.
        joint: usize,
        /// Its lower limit.
        lower: f64,
        /// Its upper limit.
        upper: f64,
        /// What is wrong with them.
        problem: &'static str,
    },
    /// The robot has no joints.
    #[error("the robot has no joints")]
    NoJoints,
    /// Too many values to hold.
    #[error("{what}: {rows} rows of {width} values are too many")]
    TooLarge {
        /// What the values are.
        what: &'static str,
        /// The rows asked for.
        rows: usize,
        /// The values per row.
        width: usize,
    },
    /// A tell with no ask before it.
    #[error("nothing was asked that this tells: ask for {expected} first")]
    NotAsked {
        /// What a tell of this kind answers.
        expected: &'static str,
    },
    /// An ask while the previous one still waits for its tell.
    #[error("still asked, not yet told: {pending}; tell before asking again")]
    StillAsked {
        /// What was asked and not yet told.
        pending: &'static str,
    },
    /// The online learner has no model before its home posture was observed.
    #[error("the learner has no model yet: ask for the home posture and tell what it reached")]
    NotStarted,
    /// The model became non-finite; the learner learns no more.
    #[error("the model diverged (became non-finite) at epoch {epoch}")]
    Diverged {
        /// The epoch, counted from 1, whose update made the model non-finite.
        epoch: u64,
    },
    /// A saved state that does not fit this learner's setup.
    #[error("the state's model has {got} parameters, this setup's has {expected}")]
    StateMismatch {
        /// The parameters of this setup's model.
        expected: usize,
        /// The parameters in the state.
        got: usize,
    },
}
