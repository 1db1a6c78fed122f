//! Why a model file can't be used.

use thiserror::Error;

use crate::engine::UrdfError;
use crate::engine::text_file::TextFileError;
use crate::experiment::ConfigError;

/// Why a model can't be read, written or built.
#[derive(Debug, Error)]
pub enum ModelError {
    /// The file can't be read (missing, not a regular file, too large, not UTF-8).
    #[error(transparent)]
    File(#[from] TextFileError),
    /// The text is not a model file's JSON, or lacks a field.
    #[error("{path}: not a model file: {reason}")]
    Json { path: String, reason: String },
    /// The file is a model file of another format or version.
    #[error("{path}: format {found:?} is not one this babble reads; it reads {expected:?}")]
    Format {
        path: String,
        found: String,
        expected: &'static str,
    },
    /// A field holds what the format does not allow.
    #[error("{path}: {field}: {reason}")]
    Field {
        path: String,
        field: String,
        reason: String,
    },
    /// The robot's file is not the one the model was learned on, or can't be found.
    #[error("{path}: {reason}")]
    Robot { path: String, reason: String },
    /// The robot's URDF can't be loaded as the model describes it.
    #[error("{path}: the model does not fit its robot: {source}")]
    Urdf { path: String, source: UrdfError },
    /// The model's config can't be read back.
    #[error("{path}: its config: {source}")]
    Config { path: String, source: ConfigError },
    /// The learner's model can't be saved.
    #[error("cannot save the model: {0}")]
    NotSavable(String),
    /// The learner's model is larger than a model file may be.
    #[error("cannot save the model: {0}")]
    TooLarge(String),
    /// Writing the file failed.
    #[error("{0}")]
    Write(#[from] std::io::Error),
}

impl ModelError {
    /// Whether the error is in what the user gave (a file, a field, a robot), not in writing.
    pub fn is_input(&self) -> bool {
        !matches!(self, ModelError::Write(_))
    }
}
