//! babble: goal babbling (Rolf, Steil, Gienger 2010) made visible, reproducible and fast.
//!
//! - [`engine`]: Algorithm 1 and its baselines, pure Rust with no GPU or UI dependency;
//! - [`experiment`]: configs, presets, parallel trials and their CSV / JSON output.

pub mod app;
pub mod engine;
pub mod experiment;
pub mod render;
