//! Drawing with wgpu. Knows nothing about threads or the learner: it draws what it is given.
//!
//! Every view is laid out with egui (panels, axes, text) and its lines, markers and field are
//! drawn by our own pipelines through egui-wgpu paint callbacks, so one code path serves the
//! window and headless PNG frames.

pub mod colormap;
pub mod compare;
pub mod compare_frame;
pub mod encoder;
pub mod field;
pub mod frame;
pub mod frame_layout;
pub mod frame_options;
pub mod gpu;
pub mod headless;
#[cfg(test)]
mod keys_clear_tests;
pub mod pipeline;
pub mod plot;
pub mod primitives;
pub mod scene3d;
pub mod style;
pub mod target;
pub mod uniform;
pub mod views;

pub use frame::View;
pub use frame_options::{FrameOptions, JointPlot, JointView};
pub use gpu::{AdapterChoice, Gpu, GpuError};
pub use headless::FrameRenderer;
