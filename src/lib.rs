//! babble: goal babbling (Rolf, Steil, Gienger 2010) made visible, reproducible and fast.
//!
//! Learn the inverse kinematics of the 2-DOF height task of Fig. 5 from scratch, then ask the
//! learned estimate g(x*) for the joint angles that reach a height, and check where they lead:
//!
//! ```
//! use babble::engine::{InverseEstimate, Learner};
//! use babble::experiment::ConfigSource;
//!
//! let config = ConfigSource::preset("fig7-height", &[]).load()?;
//! let mut learner = Learner::new(config.learner_params(), config.seed, 0);
//! let before_m = learner.error().mean_m;
//! learner.run(400);
//! let after_m = learner.error().mean_m;
//! assert!(before_m > 0.3 && after_m < 0.02, "{before_m} m, then {after_m} m");
//!
//! // g(x*) for the target height x* = 0.5 m, and the height f(g(x*)) the arm reaches there.
//! let target_m = [0.5];
//! let model = learner.model();
//! let mut q_rad = vec![0.0; model.joints()];
//! model.estimate(&target_m, &mut Vec::new(), &mut q_rad);
//! let params = learner.params();
//! let mut reached_m = [0.0];
//! params.robot.observe(params.observation, &q_rad, &mut reached_m);
//! assert!((reached_m[0] - target_m[0]).abs() < 0.02, "reached {reached_m:?}");
//! # Ok::<(), babble::experiment::ConfigError>(())
//! ```
//!
//! - [`engine`]: Algorithm 1 and its baselines, pure Rust with no GPU or UI dependency;
//! - [`experiment`]: configs, presets, parallel trials and sweeps, their CSV / JSON output;
//! - [`ik`]: model files of what was learned, g(x*) queries and refinement;
//! - [`ask_tell`]: learners driven by your own forward model, asking postures and told what
//!   they reached;
//! - `render`: the wgpu scene renderer, for the window and headless PNG frames;
//! - `app`: the interactive visualizer;
//! - `figures`: the paper's figures as PNG / SVG plots with their data, and the report.
//!
//! The last three need the default feature `app`; without it the library is the engine and the
//! experiments and the IK alone, with no GPU, window or plotting dependency. The feature
//! `render` alone brings `render` without the window, the command line or the figures.

#[cfg(feature = "app")]
pub mod app;
pub mod ask_tell;
pub mod engine;
pub mod experiment;
#[cfg(feature = "app")]
pub mod figures;
pub mod ik;
#[cfg(feature = "render")]
pub mod render;
