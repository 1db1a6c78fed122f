//! The 3-D workspace's input: the camera (`camera_control`), and a click on a target lattice
//! point probes it (`probe`).

use crate::engine::Snapshot;
use crate::render::FrameOptions;
use crate::render::scene3d::Camera;
use crate::render::views::workspace3d;

use super::camera_control;
use super::probe::Probe;

/// A click this near a target lattice point (in points) probes it.
const PICK_PT: f32 = 12.0;

/// Applies this frame's input over `scene`, the area the last frame drew the scene in through
/// `camera`: what the user saw when they moved.
pub fn handle(
    ui: &egui::Ui,
    response: &egui::Response,
    scene: egui::Rect,
    camera: Camera,
    snap: &Snapshot,
    options: &mut FrameOptions,
    probe: &mut Probe,
) {
    camera_control::handle(ui, response, scene, &mut options.camera, camera);
    if response.clicked()
        && let Some(pointer) = response
            .interact_pointer_pos()
            .filter(|p| scene.contains(*p))
    {
        let near = workspace3d::target_near(snap, scene, &camera, pointer, PICK_PT);
        probe.click_3d(near, options);
    }
}
