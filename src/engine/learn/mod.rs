//! Learning: what an epoch of Algorithm 1 does, defined plainly.

pub mod engine_kind;
pub mod exploration;
pub mod learning_loop;
pub mod reference;
