//! What can be wrong with a configuration, worded for the person who wrote it.

use super::suggest::did_you_mean;
use crate::engine::text_file::TextFileError;

#[derive(Debug, thiserror::Error)]
pub enum ConfigError {
    /// `hint` is empty or "; did you mean …?".
    #[error("unknown key `{key}`; allowed keys: {allowed}{hint}")]
    UnknownKey {
        key: String,
        allowed: String,
        hint: String,
    },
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
    /// `hint` is empty or "; did you mean …?".
    #[error("unknown preset `{name}`; available: {available}{hint}")]
    UnknownPreset {
        name: String,
        available: String,
        hint: String,
    },
    #[error(transparent)]
    Unreadable(#[from] TextFileError),
    #[error("{origin} is not valid TOML: {message}")]
    Syntax { origin: String, message: String },
}

impl ConfigError {
    /// `key` is none of `allowed`: the error lists them and names the closest.
    pub(crate) fn unknown_key(key: &str, allowed: &[&str]) -> Self {
        ConfigError::UnknownKey {
            key: one_line(key),
            allowed: allowed.join(", "),
            hint: did_you_mean(key, allowed.iter().copied()),
        }
    }

    pub(crate) fn range(key: &str, problem: impl Into<String>) -> Self {
        ConfigError::OutOfRange {
            key: one_line(key),
            problem: one_line(&problem.into()),
        }
    }
}

/// `text` with its control characters escaped (a newline as `\n`): keys, strings and paths from
/// a config may hold any, and an error is one line.
pub(crate) fn one_line(text: &str) -> String {
    let mut line = String::with_capacity(text.len());
    for c in text.chars() {
        if c.is_control() {
            line.extend(c.escape_default());
        } else {
            line.push(c);
        }
    }
    line
}
