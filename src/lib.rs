//! babble: goal babbling (Rolf, Steil, Gienger 2010) made visible, reproducible and fast.
//!
//! - [`engine`]: Algorithm 1 and its baselines, pure Rust with no GPU or UI dependency;
//! - [`experiment`]: configs, presets, parallel trials and sweeps, their CSV / JSON output;
//! - `render`: the wgpu scene renderer, for the window and headless PNG frames;
//! - `app`: the interactive visualizer;
//! - `figures`: the paper's figures as PNG / SVG plots with their data, and the report.
//!
//! The last three need the default feature `app`; without it the library is the engine and the
//! experiments alone, with no GPU, window or plotting dependency.

#[cfg(feature = "app")]
pub mod app;
pub mod engine;
pub mod experiment;
#[cfg(feature = "app")]
pub mod figures;
#[cfg(feature = "app")]
pub mod render;
