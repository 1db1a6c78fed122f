//! Learning: Algorithm 1 and its parts, defined plainly. [`reference`] is the definition of an
//! epoch; the lanes (`engine/lanes/`) compute the same, faster.

pub mod engine_kind;
pub mod epoch_setup;
pub mod exploration;
pub mod joint_use;
pub mod learner;
pub mod learning_loop;
pub mod metrics;
pub mod model;
pub mod noise;
pub mod reference;
pub mod samples;
pub mod snapshot;
pub mod stages;
pub mod strategy;
pub mod targets;
pub mod variation;
pub mod weights;
