//! Reach mode: the user places a target x* and the views draw the robot at g(x*) reaching for
//! it, where its effector arrived and the error (`reach_marks`), with the model as it is at the
//! moment shown, so the posture follows the learner. In the 2-D workspace a click or a drag
//! places x*; in the 3-D one a drag that starts on x* moves it across the screen, a click
//! moves it under the pointer (in the plane through it facing the camera), and Page Up / Page
//! Down move it away from and towards the camera.

use crate::engine::Snapshot;
use crate::render::FrameOptions;
use crate::render::scene3d::Camera;
use crate::render::scene3d::camera::FIELD_OF_VIEW_DEG;
use crate::render::views::reach_marks::{Reach, ReachRequest, mm_text};
use crate::render::views::{default_target, workspace, workspace3d};

/// A drag that starts this close to x* (in points) moves it, in the 3-D workspace.
const GRAB_PT: f32 = 16.0;
/// A Page Up or Page Down moves x* this share of the scene's radius.
const DEPTH_STEP_SHARE: f64 = 0.03;

#[derive(Default)]
pub struct ReachMode {
    /// Reach mode is on: the views reach for `target`.
    pub on: bool,
    /// Also draw the posture refined from g(x*).
    pub refine: bool,
    target: Option<Vec<f64>>,
    /// A drag in the 3-D workspace is moving x*.
    dragging_3d: bool,
}

impl ReachMode {
    /// Reach mode on (`on`) or off at the start, at the task's default target.
    pub fn starting(on: bool) -> Self {
        Self {
            on,
            ..Self::default()
        }
    }

    /// Turns reach mode on (starting from `from`, a probed target, if it is one of the task's)
    /// or off.
    pub fn toggle(&mut self, from: Option<&[f64]>) {
        self.on = !self.on;
        if self.on && from.is_some() {
            self.target = from.map(<[f64]>::to_vec);
        }
    }

    /// x*, while reach mode is on.
    pub fn target(&self) -> Option<&[f64]> {
        self.target.as_deref().filter(|_| self.on)
    }

    /// What the frame draws: the request in `options.reach`, x* kept one of the task's (a new
    /// task gets its default target).
    pub fn apply(&mut self, snap: &Snapshot, options: &mut FrameOptions) {
        if !self.on {
            options.reach = None;
            return;
        }
        let n = snap.params.observation.dims();
        let target = match self.target.take() {
            Some(t) if t.len() == n && t.iter().all(|v| v.is_finite()) => t,
            _ => default_target(&snap.params.targets),
        };
        self.target = Some(target.clone());
        options.reach = Some(ReachRequest {
            target,
            refine: self.refine,
        });
    }

    /// Places x* at `point` of the 2-D workspace's plane.
    pub fn place_2d(&mut self, snap: &Snapshot, point: [f64; 2]) {
        let [ha, va] = workspace::view_axes(snap);
        let mut p = workspace::lift(snap, &[]);
        p[ha] = point[0];
        p[va] = point[1];
        self.target = Some(observed(snap, p));
    }

    /// The 3-D workspace's pointer in reach mode, over `scene` seen through `camera`; true
    /// while a drag moves x* (the camera then stays).
    pub fn handle_3d(
        &mut self,
        response: &egui::Response,
        scene: egui::Rect,
        camera: &Camera,
        snap: &Snapshot,
    ) -> bool {
        let Some(goal) = self.goal(snap) else {
            return false;
        };
        let at = camera.project(goal, scene);
        if response.drag_started() {
            // Where the button went down: the pointer may be well past it by now.
            let start = response
                .ctx
                .input(|i| i.pointer.press_origin())
                .or(response.interact_pointer_pos());
            self.dragging_3d = matches!((at, start), (Some(a), Some(s))
                if a.distance(s) <= GRAB_PT && scene.contains(s));
        }
        let mut moved = None;
        if self.dragging_3d && response.dragged() {
            moved = Some(response.drag_delta());
        } else if response.clicked()
            && let (Some(a), Some(pointer)) = (at, response.interact_pointer_pos())
            && scene.contains(pointer)
        {
            moved = Some(pointer - a);
        }
        if let Some(delta) = moved {
            let p = across_screen(camera, goal, delta, scene.height());
            self.target = Some(observed(snap, p));
        }
        let dragging = self.dragging_3d;
        if response.drag_stopped() {
            self.dragging_3d = false;
        }
        dragging
    }

    /// Moves x* `steps` steps away from the camera (negative: towards it).
    pub fn step_depth(&mut self, snap: &Snapshot, camera: &Camera, steps: f64) {
        let Some(goal) = self.goal(snap) else {
            return;
        };
        let step_m = DEPTH_STEP_SHARE * workspace3d::scene_bounds(snap).radius().max(0.1);
        let back = camera.backward();
        let p = [0, 1, 2].map(|k| goal[k] - steps * step_m * back[k]);
        self.target = Some(observed(snap, p));
    }

    /// Where x* is drawn, as a point.
    fn goal(&self, snap: &Snapshot) -> Option<[f64; 3]> {
        let target = self.target()?.to_vec();
        (target.len() == snap.params.observation.dims()).then(|| {
            Reach::of(
                snap,
                &ReachRequest {
                    target,
                    refine: false,
                },
            )
            .goal_m
        })
    }

    /// The panel's Reach controls and what the robot reaches now.
    pub fn panel(&mut self, ui: &mut egui::Ui, snap: &Snapshot, options: &FrameOptions) {
        ui.checkbox(&mut self.on, "reach mode (T): click or drag a target")
            .on_hover_text(
                "The robot is drawn at g(x*), the posture the model commands for the target \
                 x* (joint limits applied), with where it arrived and the error. In 3-D: drag \
                 the target, click to move it there, Page Up / Page Down move it away from / \
                 towards the camera.",
            );
        ui.add_enabled(
            self.on,
            egui::Checkbox::new(&mut self.refine, "refine: damped least squares from g(x*)"),
        )
        .on_hover_text(
            "Also draws the posture that damped least-squares steps on the true kinematics \
             reach from g(x*): what a little correction adds to the learned estimate",
        );
        if let Some(request) = &options.reach {
            let reach = Reach::of(snap, request);
            let mut text = format!("g(x*) arrives {} from x*", mm_text(reach.commanded.error_m));
            if let Some(refined) = &reach.refined {
                text.push_str(&format!("; refined {}", mm_text(refined.error_m)));
            }
            ui.label(text);
        }
    }
}

/// The task's observed coordinates of point `p`.
fn observed(snap: &Snapshot, p: [f64; 3]) -> Vec<f64> {
    snap.params
        .observation
        .axes()
        .iter()
        .map(|&a| p[a])
        .collect()
}

/// `p` moved by `delta` points on a screen `height_pt` tall, in the plane through it facing
/// the camera: as far as it seems to move on screen.
fn across_screen(camera: &Camera, p: [f64; 3], delta: egui::Vec2, height_pt: f32) -> [f64; 3] {
    let (right, up) = camera.right_up();
    let eye = camera.eye_m();
    let back = camera.backward();
    let depth_m = -(0..3).map(|k| (p[k] - eye[k]) * back[k]).sum::<f64>();
    let m_per_pt = 2.0 * depth_m.max(1e-6) * (0.5 * FIELD_OF_VIEW_DEG).to_radians().tan()
        / f64::from(height_pt.max(1.0));
    let (dx, dy) = (f64::from(delta.x), f64::from(delta.y));
    [0, 1, 2].map(|k| p[k] + (dx * right[k] - dy * up[k]) * m_per_pt)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::scene3d::CameraAngle;

    /// A point moved across the screen lands where the pointer went.
    #[test]
    fn a_point_moved_across_the_screen_follows_the_pointer() {
        let rect = egui::Rect::from_min_size(egui::pos2(0.0, 0.0), egui::vec2(400.0, 300.0));
        let bounds = crate::render::scene3d::Bounds3 {
            min: [-0.3; 3],
            max: [0.3; 3],
        };
        let camera = Camera::framing(CameraAngle::OBLIQUE, &bounds, 4.0 / 3.0);
        let p = [0.1, -0.05, 0.2];
        let from = camera.project(p, rect).expect("in view");
        let delta = egui::vec2(30.0, -20.0);
        let moved = across_screen(&camera, p, delta, rect.height());
        let to = camera.project(moved, rect).expect("in view");
        assert!((to - (from + delta)).length() < 0.5, "{from:?} {to:?}");
    }
}
