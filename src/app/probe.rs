//! A probed target: a click in the workspace picks x*; g(x*) is drawn reaching for it and a
//! label says how far f(g(x*)) lands from it. A second click on it, or Esc, clears it.

use crate::engine::{Snapshot, Task};
use crate::render::FrameOptions;
use crate::render::plot::Plot;
use crate::render::scene3d::Camera;
use crate::render::views::workspace;

/// A click this close (in points) to the probed point clears it.
const PROBE_AGAIN_PT: f32 = 8.0;

#[derive(Default)]
pub struct Probe {
    /// The point clicked in the 2-D workspace, in its plane's coordinates.
    point_2d: Option<[f64; 2]>,
    /// The target lattice point clicked in the 3-D workspace.
    target_3d: Option<Vec<f64>>,
}

impl Probe {
    /// No probed target: the views go back to their default one.
    pub fn clear(&mut self, options: &mut FrameOptions) {
        self.point_2d = None;
        self.target_3d = None;
        options.target = None;
    }

    /// A click at `pointer` on the 2-D workspace's `plot`: probes the point under it, or
    /// clears the probe if it was clicked again.
    pub fn click_2d(&mut self, plot: &Plot, pointer: egui::Pos2, options: &mut FrameOptions) {
        let again = self
            .point_2d
            .is_some_and(|[px, py]| plot.to_screen(px, py).distance(pointer) < PROBE_AGAIN_PT);
        if again {
            self.clear(options);
        } else {
            self.point_2d = Some(plot.from_screen(pointer));
        }
    }

    /// A click on the 3-D workspace near the target lattice point `near` (None: on none).
    pub fn click_3d(&mut self, near: Option<Vec<f64>>, options: &mut FrameOptions) {
        if near.is_some() && near == self.target_3d {
            // A second click on the probed point clears it.
            self.clear(options);
        } else {
            self.target_3d = near;
            options.target = self.target_3d.clone();
        }
    }

    /// The probed point's label over the 2-D workspace's `plot`; the views reach for it from
    /// the next frame on.
    pub fn show_2d(
        &self,
        ctx: &egui::Context,
        plot: &Plot,
        snap: &Snapshot,
        options: &mut FrameOptions,
    ) {
        let Some(p) = self.point_2d else {
            return;
        };
        let [ha, va] = workspace::view_axes(snap);
        let mut point = workspace::lift(snap, &[]);
        point[ha] = p[0];
        point[va] = p[1];
        let axes = snap.params.observation.axes();
        let target: Vec<f64> = if snap.params.task == Task::Height {
            vec![p[1]]
        } else {
            axes.iter().map(|&a| point[a]).collect()
        };
        // Above every view and legend.
        let painter = ctx
            .layer_painter(egui::LayerId::new(
                egui::Order::Tooltip,
                egui::Id::unique("babble-probe"),
            ))
            .with_clip_rect(plot.rect);
        label(&painter, plot.to_screen(p[0], p[1]), snap, &target);
        options.target = Some(target);
    }

    /// The probed target's label in the 3-D workspace's `scene`, seen through `camera`.
    pub fn show_3d(&self, ui: &egui::Ui, scene: egui::Rect, camera: &Camera, snap: &Snapshot) {
        let Some(target) = &self.target_3d else {
            return;
        };
        if let Some(at) = camera.project(workspace::lift(snap, target), scene) {
            label(&ui.painter_at(scene), at, snap, target);
        }
    }
}

/// A ring at a probed target and a label with its error ‖f(g(x*)) − x*‖.
fn label(painter: &egui::Painter, at: egui::Pos2, snap: &Snapshot, target: &[f64]) {
    let axes = snap.params.observation.axes();
    let reached = snap.params.robot.effector(&snap.posture(target));
    let error_m = axes
        .iter()
        .zip(target)
        .map(|(&a, t)| (reached[a] - t).powi(2))
        .sum::<f64>()
        .sqrt();
    painter.circle_stroke(
        at,
        6.0,
        egui::Stroke::new(2.0, egui::Color32::from_rgb(204, 121, 167)),
    );
    let mut text = format!(
        "x* = {} · error {:.1} cm",
        fmt_target(target),
        100.0 * error_m
    );
    let outside = !snap.params.targets.contains(target);
    if outside {
        text.push_str("\noutside X*: the learner never practised reaching here");
    }
    let font = egui::FontId::proportional(13.0);
    let colour = if outside {
        egui::Color32::from_rgb(170, 60, 0)
    } else {
        egui::Color32::BLACK
    };
    let galley = painter.layout_no_wrap(text, font, colour);
    // Kept inside the view, on a pale box so it reads over any mark.
    let clip = painter.clip_rect();
    let mut min = at + egui::vec2(10.0, -10.0 - galley.size().y);
    min.x = min
        .x
        .min(clip.right() - galley.size().x - 4.0)
        .max(clip.left() + 4.0);
    min.y = min.y.max(clip.top() + 4.0);
    let frame = egui::Rect::from_min_size(min, galley.size()).expand(3.0);
    painter.rect_filled(
        frame,
        3.0,
        egui::Color32::from_rgba_unmultiplied(255, 255, 255, 230),
    );
    painter.galley(min, galley, colour);
}

fn fmt_target(t: &[f64]) -> String {
    t.iter()
        .map(|v| format!("{v:.2}"))
        .collect::<Vec<_>>()
        .join(", ")
}
