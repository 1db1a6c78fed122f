//! Learning: Algorithm 1 and its parts, defined plainly. [`mod@reference`] is the definition of an
//! epoch; the lanes (`engine/lanes/`) compute the same, faster. [`learning_loop`],
//! [`exploration`] and `model/learned_model.rs` ([`LearnedModel`](crate::engine::LearnedModel))
//! are where another way of learning, of exploring, or another kind of inverse model plugs in.

pub mod engine_kind;
pub(crate) mod epoch_setup;
pub mod exploration;
pub(crate) mod exploration_range;
pub(crate) mod joint_use;
pub(crate) mod learner;
pub mod learning_loop;
pub(crate) mod metrics;
pub(crate) mod model;
pub(crate) mod noise;
pub mod online;
pub mod reference;
pub(crate) mod samples;
pub(crate) mod snapshot;
pub(crate) mod stages;
pub(crate) mod strategy;
pub(crate) mod targets;
pub(crate) mod variation;
pub(crate) mod weights;
