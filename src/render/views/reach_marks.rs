//! Reaching for one chosen target x*: the posture g(x*) the estimate commands (joint limits
//! applied), where its effector arrives, f(g(x*)), and how far that is from x* in millimetres;
//! if asked, also the posture refined from g(x*) by damped least squares on the true
//! kinematics. The window's Reach mode and `babble render --reach` draw these marks alike.

use egui::{Painter, Pos2};

use super::legend::{Entry, Swatch};
use super::reach_refine::refine_posture;
use crate::engine::Snapshot;
use crate::render::primitives::Primitives;
use crate::render::scene3d::Scene3d;
use crate::render::style::{self, Rgba};

/// The target marker: Okabe–Ito vermillion, as the plain target ring.
pub const TARGET: Rgba = style::CURVE;
/// The refined posture: Okabe–Ito reddish purple.
pub const REFINED: Rgba = style::rgb(204, 121, 167);
/// Where an effector arrived, and the line from it to x*.
pub const ARRIVED: Rgba = style::rgb(0, 0, 0);

/// A target to reach for, as the window or `render --reach` chose it.
#[derive(Clone, Debug, PartialEq)]
pub struct ReachRequest {
    /// x*, the task's n observed coordinates.
    pub target: Vec<f64>,
    /// Also refine g(x*) by damped least squares and draw that posture.
    pub refine: bool,
}

/// Where one posture takes the effector.
#[derive(Clone, Debug, PartialEq)]
pub struct Arrival {
    /// The posture, in the learner's units.
    pub posture: Vec<f64>,
    /// The effector's place, metres.
    pub arrived_m: [f64; 3],
    /// ‖f(q) − x*‖ over the observed coordinates, metres.
    pub error_m: f64,
}

/// Everything the reach marks show for one target.
#[derive(Clone, Debug, PartialEq)]
pub struct Reach {
    pub target: Vec<f64>,
    /// x* as a point: the commanded effector's place with its observed coordinates set to x*.
    pub goal_m: [f64; 3],
    /// g(x*), as commanded.
    pub commanded: Arrival,
    /// The refined posture, if asked for and the refinement ran.
    pub refined: Option<Arrival>,
    /// Whether x* lies in X*, where the learner practised.
    pub in_targets: bool,
    /// The observed coordinates' names.
    names: Vec<&'static str>,
}

impl Reach {
    /// The reach for `request` with the model in `snap`.
    pub fn of(snap: &Snapshot, request: &ReachRequest) -> Self {
        let target = &request.target;
        let commanded = arrival(snap, target, snap.posture(target));
        let mut goal_m = commanded.arrived_m;
        for (&axis, v) in snap.params.observation.axes().iter().zip(target) {
            goal_m[axis] = *v;
        }
        let refined = request
            .refine
            .then(|| {
                let mut q = commanded.posture.clone();
                refine_posture(snap, target, &mut q).then(|| arrival(snap, target, q))
            })
            .flatten();
        Self {
            target: target.clone(),
            goal_m,
            commanded,
            refined,
            in_targets: snap.params.targets.contains(target),
            names: snap.params.observation.names(),
        }
    }

    /// The label beside x*: where it is, and how far each posture lands from it.
    pub fn label(&self) -> String {
        let mut text = format!(
            "x* = {} m\ng(x*) arrives {} away",
            coordinates(&self.names, &self.target),
            mm_text(self.commanded.error_m)
        );
        if let Some(refined) = &self.refined {
            text.push_str(&format!("\nrefined: {} away", mm_text(refined.error_m)));
        }
        if !self.in_targets {
            text.push_str("\noutside X*: never practised here");
        }
        text
    }
}

fn arrival(snap: &Snapshot, target: &[f64], posture: Vec<f64>) -> Arrival {
    let robot = &snap.params.robot;
    let observation = snap.params.observation;
    let mut x = vec![0.0; observation.dims()];
    robot.observe(observation, &posture, &mut x);
    let error_m = x
        .iter()
        .zip(target)
        .map(|(a, b)| (a - b).powi(2))
        .sum::<f64>()
        .sqrt();
    Arrival {
        arrived_m: robot.effector(&posture),
        posture,
        error_m,
    }
}

/// A distance in millimetres, as the marks write it.
pub fn mm_text(m: f64) -> String {
    let mm = 1000.0 * m;
    if mm < 0.01 {
        "under 0.01 mm".into()
    } else if mm < 10.0 {
        format!("{mm:.2} mm")
    } else {
        format!("{mm:.1} mm")
    }
}

fn coordinates(names: &[&str], t: &[f64]) -> String {
    names
        .iter()
        .zip(t)
        .map(|(name, v)| format!("{name} {v:.3}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The marks in a 2-D view (`to` maps a point to the screen): the refined posture, the line
/// from each arrived point to x*, the arrived points, and x* as a ringed cross. The commanded
/// posture itself is the view's arm.
pub fn paint_2d(
    prims: &mut Primitives,
    reach: &Reach,
    to: &impl Fn([f64; 3]) -> Pos2,
    links: &impl Fn(&mut Primitives, &[f64], f32, Rgba),
) {
    let goal = to(reach.goal_m);
    if let Some(refined) = &reach.refined {
        links(prims, &refined.posture, 3.5, REFINED);
        prims.line(to(refined.arrived_m), goal, 1.5, REFINED);
        prims.disc(to(refined.arrived_m), 4.5, REFINED);
    }
    let arrived = to(reach.commanded.arrived_m);
    prims.line(arrived, goal, 1.5, ARRIVED);
    prims.disc(arrived, 4.5, ARRIVED);
    prims.ring(goal, 9.0, 2.5, TARGET);
    prims.cross(goal, 6.0, 2.0, TARGET);
}

/// The refined posture in the 3-D scene.
pub fn paint_3d(scene: &mut Scene3d, reach: &Reach, robot: &crate::engine::Robot) {
    if let Some(refined) = &reach.refined {
        for (a, b) in robot.skeleton(&refined.posture) {
            scene.line(a, b, 4.0, REFINED);
        }
    }
}

/// The arrived points, their lines to x* and x* itself over a 3-D scene (`project` puts a
/// point on the screen), drawn on `fg` so that no link or lattice hides them.
pub fn paint_over_3d(fg: &Painter, reach: &Reach, project: &impl Fn([f64; 3]) -> Option<Pos2>) {
    use super::legend::colour;
    let Some(goal) = project(reach.goal_m) else {
        return;
    };
    let arrivals = reach
        .refined
        .iter()
        .map(|r| (r, REFINED))
        .chain([(&reach.commanded, ARRIVED)]);
    for (arrival, rgba) in arrivals {
        if let Some(at) = project(arrival.arrived_m) {
            fg.line_segment([at, goal], egui::Stroke::new(1.5, colour(rgba)));
            fg.circle_filled(at, 4.5, colour(rgba));
        }
    }
    let target = colour(TARGET);
    fg.circle_stroke(goal, 9.0, egui::Stroke::new(2.5, target));
    for d in [egui::vec2(6.0, 0.0), egui::vec2(0.0, 6.0)] {
        fg.line_segment([goal - d, goal + d], egui::Stroke::new(2.0, target));
    }
}

/// The label at x*, drawn near `at` on `fg` on a pale box: above right of it, moved in to stay
/// inside the clip rectangle.
pub fn paint_label(fg: &Painter, at: Pos2, reach: &Reach) {
    let colour = if reach.in_targets {
        style::TEXT
    } else {
        egui::Color32::from_rgb(170, 60, 0)
    };
    let galley = fg.layout_no_wrap(reach.label(), style::font(12.0), colour);
    let size = galley.size();
    let clip = fg.clip_rect();
    let (gap, w, h) = (12.0, size.x, size.y);
    let mut min = at + egui::vec2(gap, -gap - h);
    min.x = min.x.min(clip.right() - w - 4.0).max(clip.left() + 4.0);
    min.y = min.y.min(clip.bottom() - h - 4.0).max(clip.top() + 4.0);
    let place = egui::Rect::from_min_size(min, size);
    fg.rect_filled(
        place.expand(3.0),
        3.0,
        egui::Color32::from_rgba_unmultiplied(255, 255, 255, 230),
    );
    fg.galley(place.min, galley, colour);
}

/// What the reach marks mean, for either workspace's legend; `robot` names the arm or robot.
pub fn legend_entries(reach: &Reach, robot: &str) -> Vec<Entry> {
    let mut entries = vec![
        Entry::new(
            Swatch::Line(style::ARM, 5.0),
            format!("{robot} at g(x*), as commanded (limits applied)"),
        ),
        Entry::new(Swatch::Ring(TARGET), "x*: the reach target"),
        Entry::new(
            Swatch::Fan(ARRIVED),
            "where g(x*) arrived, f(g(x*)); the label gives its error",
        ),
    ];
    if reach.refined.is_some() {
        entries.push(Entry::new(
            Swatch::Line(REFINED, 3.5),
            "refined: damped least squares from g(x*)",
        ));
    }
    entries
}
