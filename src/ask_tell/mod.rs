//! Your own forward model in the loop: learners that ask for the postures they want to try and
//! are told what the robot reached, so the robot can be anything that executes a posture and
//! reports where its effector went (a simulator, a real robot, a camera).
//!
//! The learner needs only the robot's joints ([`Joints`]: their limits and the home posture),
//! and the config's learning keys, X* among them; it never computes f(q). Batch goal babbling
//! ([`BatchAskTell`]) asks for a whole epoch's postures at once, its paths being open-loop, and
//! learns the epoch as the reference epoch defines it; online goal babbling
//! ([`OnlineAskTell`]) asks for one posture at a time. With a built-in robot's forward
//! kinematics answering, both learn the models `babble` learns with `engine = "reference"`
//! (batch) and online, bit for bit.
//!
//! Postures are in the robot's units (radians, metres for a prismatic joint), reached points
//! are the config's observed effector coordinates in metres; both are rows, row-major: m
//! values per posture, n per point. A wrong length, a value that is not finite, a tell with no
//! ask or a second ask before the tell is refused with an [`AskTellError`], leaving the
//! learner as it was.
//!
//! Learn the height task of Fig. 5 on a two-link arm whose forward kinematics is a closure:
//!
//! ```
//! use babble::ask_tell::{BatchAskTell, Joints};
//! use babble::experiment::ConfigSource;
//!
//! let config = ConfigSource::preset("fig7-height", &[]).load()?;
//! // Two links of 1 m; the learner observes the effector's height.
//! let height_m = |q: &[f64]| q[0].sin() + (q[0] + q[1]).sin();
//! let joints = Joints::unlimited(vec![0.0, 0.0]);
//! let mut learner = BatchAskTell::new(&config, &joints, config.seed, 0)?;
//! for _ in 0..400 {
//!     let postures = learner.ask()?;
//!     let reached: Vec<f64> = postures.chunks(2).map(height_m).collect();
//!     learner.tell(&reached)?;
//! }
//! let postures = learner.ask_evaluation()?;
//! let reached: Vec<f64> = postures.chunks(2).map(height_m).collect();
//! let error = learner.tell_evaluation(&reached)?;
//! assert!(error.mean_m < 0.02, "{error:?}");
//!
//! // g(x*) for x* = 0.5 m, in radians.
//! let q_rad = learner.estimate(&[0.5])?;
//! assert!((height_m(&q_rad) - 0.5).abs() < 0.02);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod batch;
mod checks;
mod error;
mod evaluation;
mod joints;
mod online;
#[cfg(test)]
mod same_bits_tests;

pub use crate::engine::{LearnedModel, LearnerState, PerformanceError};
pub use batch::BatchAskTell;
pub use error::AskTellError;
pub use joints::Joints;
pub use online::OnlineAskTell;
