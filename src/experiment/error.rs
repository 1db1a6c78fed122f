//! What can be wrong with a configuration, worded for the person who wrote it.

use crate::engine::text_file::TextFileError;

#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    #[error("unknown key `{key}`; allowed keys: {allowed}")]
    UnknownKey { key: String, allowed: String },
    #[error("key `{key}`: expected {expected}, got {got}")]
    WrongType {
        key: String,
        expected: &'static str,
        got: String,
    },
    #[error("key `{key}`: {problem}")]
    OutOfRange { key: String, problem: String },
    #[error("--set `{0}`: expected KEY=VALUE")]
    BadOverride(String),
    #[error("unknown preset `{name}`; available: {available}")]
    UnknownPreset { name: String, available: String },
    #[error(transparent)]
    Unreadable(#[from] TextFileError),
    #[error("{origin} is not valid TOML: {message}")]
    Syntax { origin: String, message: String },
}

impl ConfigError {
    pub(crate) fn range(key: &str, problem: impl Into<String>) -> Self {
        ConfigError::OutOfRange {
            key: key.to_string(),
            problem: problem.into(),
        }
    }
}
