//! The goal-babbling engine: pure Rust, no GPU, no UI. Equation numbers refer to Rolf, Steil,
//! Gienger, "Goal Babbling Permits Direct Learning of Inverse Kinematics", IEEE TAMD 2010.

pub mod avx512;
pub mod chacha_words;
pub mod conditioning;
pub mod cross_sums_x8;
pub mod epoch;
pub mod features;
pub mod goal_lanes;
pub mod inverse;
pub(crate) mod joint_use;
pub mod lane_sums;
pub mod learn;
pub mod learner;
pub mod metrics;
pub mod noise;
pub mod read_ahead;
pub(crate) mod robot;
pub mod snapshot;
pub mod solver;
pub mod stages;
pub mod standard_normals;
pub mod strategy;
pub mod tail_rows;
pub mod targets;
pub mod text_file;
pub mod variation;
pub mod variation_lanes;
pub mod weights;

pub use conditioning::InputConditioning;
pub use epoch::{EpochSamples, SampleKind};
pub use features::PolynomialFeatures;
pub use inverse::InverseModel;
pub use joint_use::{JointUse, joint_uses};
pub use learn::engine_kind::EngineKind;
pub use learner::{Learner, LearnerParams, StepOutcome};
pub use metrics::PerformanceError;
pub use noise::SensoryNoise;
pub use snapshot::Snapshot;
pub use solver::{GradientScale, SolverKind};
pub use strategy::Strategy;
pub use targets::{GridAxis, TargetSet};
pub use variation::VariationAmplitude;

// The robot models (`robot/`): what the learner drives and observes.
pub use robot::arm::{Arm, JointLimits};
pub use robot::joint_space::JointSpace;
pub use robot::kinematics::{Robot, TreeRobot};
pub use robot::posing::pose_towards;
pub use robot::task::{Observation, Task};
pub use robot::tree::joints::{ActiveJoint, JointKind};
pub use robot::tree::kinematic_tree::KinematicTree;
pub use robot::urdf::{self, RobotSpec, UrdfError};
