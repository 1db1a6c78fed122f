//! The fast path of an epoch: several samples per SIMD lane. Every kernel here computes what
//! [`crate::engine::learn::reference`] defines, and is tested against it.

pub(crate) mod chunk;
pub(crate) mod cross_sums_x8;
pub(crate) mod goal_lanes;
pub(crate) mod lane_sums;
pub(crate) mod lanes_epoch;
pub(crate) mod path_inputs;
pub(crate) mod step_weights;
pub(crate) mod tail_rows;
pub(crate) mod variation_lanes;
