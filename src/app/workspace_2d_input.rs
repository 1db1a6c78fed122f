//! The 2-D workspace's input: the wheel zooms about the pointer, a drag pans (or, started on
//! the home posture's tip, poses it), a double-click fits the arm and X* again, and a click
//! probes a target (`probe`); in reach mode a click or a plain drag places the reach target.

use crate::engine::Snapshot;
use crate::engine::pose_towards;
use crate::experiment::Config;
use crate::render::FrameOptions;
use crate::render::plot::Plot;
use crate::render::views::workspace;

use super::probe::Probe;
use super::reach::ReachMode;

/// How near the home posture's tip a drag must start to pose it, in points.
const TIP_GRAB_PT: f32 = 16.0;
/// The wheel's zoom: e to the power of this per point scrolled.
const ZOOM_PER_SCROLL_PT: f32 = 0.004;

/// What a drag in the 2-D workspace does, decided where it starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Drag2d {
    /// From the home posture's tip: pose it.
    Pose,
    /// In reach mode: move the reach target.
    Reach,
    Pan,
}

#[derive(Default)]
pub struct Workspace2dInput {
    /// What the current drag does.
    drag: Option<Drag2d>,
}

impl Workspace2dInput {
    /// A drag that poses the home posture in `draft`, or a click that probes a target, on the
    /// data area `plot` (as zoomed and panned after `zoom_and_pan`); in reach mode a click or
    /// a drag places the reach target instead.
    #[allow(clippy::too_many_arguments)]
    pub fn pose_or_probe(
        &self,
        response: &egui::Response,
        plot: &Plot,
        snap: &Snapshot,
        options: &mut FrameOptions,
        probe: &mut Probe,
        reach: &mut ReachMode,
        draft: &mut Config,
    ) {
        let Some(pointer) = response
            .interact_pointer_pos()
            .filter(|p| plot.rect.contains(*p))
        else {
            return;
        };
        if response.dragged() {
            match self.drag {
                Some(Drag2d::Pose) => nudge_home(draft, snap, plot.from_screen(pointer)),
                Some(Drag2d::Reach) => reach.place_2d(snap, plot.from_screen(pointer)),
                _ => {}
            }
        } else if response.clicked() && reach.on {
            reach.place_2d(snap, plot.from_screen(pointer));
        } else if response.clicked() {
            probe.click_2d(plot, pointer, options);
        }
    }

    /// The zoom (the wheel, about the pointer) and pan (a drag that does not start on the home
    /// posture's tip, or a right- or shift-drag) of the workspace drawn in `fitted` (its data
    /// area before zoom and pan); a double-click fits the arm and X* again. While `reaching`
    /// (reach mode) a plain drag moves the reach target instead.
    pub fn zoom_and_pan(
        &mut self,
        ui: &egui::Ui,
        response: &egui::Response,
        fitted: &Plot,
        snap: &Snapshot,
        options: &mut FrameOptions,
        reaching: bool,
    ) {
        let view = &mut options.workspace_view;
        let plot = view.apply(fitted);
        let hovered = response.hover_pos().filter(|p| plot.rect.contains(*p));
        if let Some(pointer) = hovered {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                let at = plot.from_screen(pointer);
                view.zoom_about(fitted, at, f64::from(scroll * ZOOM_PER_SCROLL_PT).exp());
            }
        }
        if response.double_clicked() {
            *view = Default::default();
        }
        if response.drag_started()
            && let Some(start) = response.interact_pointer_pos()
        {
            let [ha, va] = workspace::view_axes(snap);
            let tip = snap.params.robot.effector(&snap.params.home);
            let on_tip = plot.to_screen(tip[ha], tip[va]).distance(start) < TIP_GRAB_PT;
            let panning = response.dragged_by(egui::PointerButton::Secondary)
                || ui.input(|i| i.modifiers.shift);
            self.drag = Some(if panning {
                Drag2d::Pan
            } else if reaching {
                Drag2d::Reach
            } else if on_tip && snap.params.robot.is_planar() {
                Drag2d::Pose
            } else {
                Drag2d::Pan
            });
        }
        if response.dragged() && self.drag == Some(Drag2d::Pan) {
            view.pan_by(fitted, response.drag_delta());
        }
        if response.drag_stopped() {
            self.drag = None;
        }
    }
}

/// Moves the home posture's effector towards `goal` (in the view's plane). Only a way to pose
/// the robot; the learner never sees f.
fn nudge_home(draft: &mut Config, snap: &Snapshot, goal: [f64; 2]) {
    let Some(home) = draft.home_rad.clone() else {
        return;
    };
    let robot = draft.robot();
    let space = robot.as_tree().map(|t| t.space.clone());
    let mut q = match &space {
        Some(space) => space.to_learner(&home),
        None => home,
    };
    let [ha, va] = workspace::view_axes(snap);
    let mut target = [0.0; 3];
    target[ha] = goal[0];
    target[va] = goal[1];
    pose_towards(&robot, &mut q, target, &[ha, va], 5);
    draft.home_rad = Some(match &space {
        Some(space) => space.to_physical(&q),
        None => q,
    });
}
