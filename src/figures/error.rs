//! What can go wrong making a figure.

use crate::experiment::ConfigError;

#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    #[error("unknown figure `{id}`; available: {available}")]
    UnknownFigure { id: String, available: String },
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// A file could not be written; the error names it.
    #[error(transparent)]
    Output(std::io::Error),
    #[error(transparent)]
    Merge(#[from] crate::experiment::shard::MergeError),
    #[error("drawing the figure: {0}")]
    Draw(String),
}
