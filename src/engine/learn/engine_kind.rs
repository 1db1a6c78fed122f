//! Which code computes an epoch: the fast lanes or the plain reference that defines them.

use serde::{Deserialize, Serialize};

/// The code an epoch runs on. Both compute the same algorithm and read the random stream the
/// same way; they differ only in rounding (the lanes' sines, fused multiply-adds and summation
/// order), within the tolerances `tests/engine_reference.rs` states.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EngineKind {
    /// Four or eight samples per SIMD lane: the fast path, and the default.
    #[default]
    Lanes,
    /// [`crate::engine::learn::reference`]: one sample at a time, one short function per step
    /// of Algorithm 1, the definition the lanes are tested against.
    Reference,
}

impl EngineKind {
    /// The engine's name as configs write it: "lanes" or "reference".
    pub fn name(self) -> &'static str {
        match self {
            EngineKind::Lanes => "lanes",
            EngineKind::Reference => "reference",
        }
    }

    /// Whether epochs run on the lanes.
    pub fn is_lanes(&self) -> bool {
        *self == EngineKind::Lanes
    }
}
