//! What a learner learned, handed over: model files (`babble-ik/1`, docs/model-format.md),
//! g(x*) for one target or many, where the robot arrives there, and refinement by damped least
//! squares on the robot's kinematics.
//!
//! Learn a planar arm's position task, save its model, load it again and ask it for a posture:
//!
//! ```
//! use babble::engine::Learner;
//! use babble::experiment::ConfigSource;
//! use babble::ik::{IkModel, RefineOptions};
//!
//! let config = ConfigSource::preset("fig7-height", &[]).load()?;
//! let mut learner = Learner::new(config.learner_params(), config.seed, 0);
//! learner.run(400);
//! let dir = tempfile::tempdir()?;
//! let path = dir.path().join("arm.json");
//! IkModel::from_learned(&config, learner.model(), 0, learner.epoch())?.save(&path)?;
//!
//! let model = IkModel::load(&path)?;
//! assert_eq!(model.joint_names(), ["q1", "q2"]);
//! let target_m = [0.5];
//! let mut q_rad = vec![0.0; model.joints()];
//! model.solve(&target_m, &mut q_rad);
//! let mut reached_m = [0.0];
//! model.reached(&q_rad, &mut reached_m);
//! assert!((reached_m[0] - 0.5).abs() < 0.02, "g(x*) reaches {reached_m:?}");
//!
//! // Damped-least-squares steps from g(x*) take it to within 0.1 mm.
//! let refined = model.refine(&target_m, &mut q_rad, &RefineOptions::default());
//! assert!(refined.converged && refined.error_m < 1e-4, "{refined:?}");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! - `model_file`: the file's fields, as serde reads and writes them;
//! - `read_model`: reading one without trusting it; `robot_of_file`: its robot rebuilt;
//! - `from_learned`: the file of a learner's model; `ik_model`: [`IkModel`], the loaded model;
//! - `refine`: [`refine`], damped least squares within the joint limits.

mod digest;
pub mod error;
mod from_learned;
pub mod ik_model;
pub mod model_file;
mod read_model;
pub mod refine;
mod robot_of_file;

pub use digest::sha256_hex;
pub use error::ModelError;
pub use ik_model::{IkModel, SolveScratch};
pub use model_file::{MODEL_FILE_LIMIT_BYTES, MODEL_FORMAT, MODEL_PROTOTYPES_LIMIT, ModelFile};
pub use refine::{RefineOptions, Refined, refine};
