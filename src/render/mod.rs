//! Drawing with wgpu. Knows nothing about threads or the learner: it draws what it is given.

pub mod colormap;
pub mod field;
pub mod gpu;
pub mod target;

pub use gpu::{AdapterChoice, Gpu, GpuError};
