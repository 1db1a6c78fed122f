//! What `frame::paint` laid out: where each view went and how the workspace was drawn, so that
//! the window hit-tests clicks and places labels against what is on screen.

use egui::Rect;

use super::plot::Plot;
use super::scene3d::Camera;

/// The views a frame drew, each where it went.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FrameLayout {
    pub header: Option<Rect>,
    pub workspace: Option<WorkspaceLayout>,
    pub joint_space: Option<Rect>,
    pub learning_curve: Option<Rect>,
    /// Where the views put their keys (legends, captions, colour bars).
    pub keys: Vec<Rect>,
    /// Each view's data as drawn: the bounding box of its marks (of its scene, in 3-D).
    pub data: Vec<Rect>,
}

/// How the workspace view was drawn into its rectangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WorkspaceLayout {
    /// The 2-D workspace: the data area fitting the arm and X*, and that area as zoomed and
    /// panned (the one drawn).
    Plane {
        rect: Rect,
        fitted: Plot,
        plot: Plot,
    },
    /// The 3-D workspace: the scene's area and the camera it was seen through.
    Scene {
        rect: Rect,
        scene: Rect,
        camera: Camera,
    },
}
