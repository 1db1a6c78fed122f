//! Online learning in a workspace view, sample by sample: the local linear map's prototypes
//! as circles of its radius, the movement's straight target line from where it started to
//! its goal, the target x*_t on it, the arm at the commanded posture q_t and, as a ghost, at
//! g(x*_t), the posture the map alone commands (the exploration walk's push is the gap
//! between the two, drawn as a line between their effectors), the effector's recent trail,
//! and on the way home the joint-space line's postures and a "returning home" note.
//!
//! One painter serves both workspace views through [`Canvas`]: the plane view draws the
//! prototypes to scale, the 3-D view as small rings at their centres.

use super::legend::{Entry, Swatch};
use crate::engine::Snapshot;
use crate::engine::learn::online::online_marks::{MovementMarks, OnlineMarks};
use crate::render::style::{self, Rgba, with_alpha};

/// Prototypes past this many are drawn fainter, so a full map stays readable.
const CROWDED_PROTOTYPES: usize = 60;

/// Where a workspace view draws, in metres.
pub trait Canvas {
    fn line(&mut self, a: [f64; 3], b: [f64; 3], width_pt: f32, colour: Rgba);
    fn disc(&mut self, at: [f64; 3], radius_pt: f32, colour: Rgba);
    fn ring(&mut self, at: [f64; 3], radius_pt: f32, width_pt: f32, colour: Rgba);
    /// A circle of `radius_m` about `at`: to scale in a plane, a small ring in 3-D.
    fn circle(&mut self, at: [f64; 3], radius_m: f64, width_pt: f32, colour: Rgba);
    /// The robot's links at posture `q`, as an outline.
    fn robot(&mut self, q: &[f64], width_pt: f32, colour: Rgba);
    /// The robot at the posture it executes, as the view draws its arm.
    fn arm(&mut self, q: &[f64]);
}

/// Where the view places observed coordinates: `coords` on the observed axes, the rest from
/// `beside` (the home effector, or the height task's target bar).
pub fn place(snap: &Snapshot, coords: &[f64], beside: [f64; 3]) -> [f64; 3] {
    let mut p = beside;
    for (&axis, v) in snap.params.observation.axes().iter().zip(coords) {
        p[axis] = *v;
    }
    p
}

/// Paints `marks` of `snap`; targets and prototypes are placed beside `beside`.
pub fn paint(canvas: &mut dyn Canvas, snap: &Snapshot, marks: &OnlineMarks, beside: [f64; 3]) {
    let robot = &snap.params.robot;
    prototypes(canvas, snap, beside);
    let at = |coords: &[f64]| place(snap, coords, beside);
    match &marks.movement {
        MovementMarks::ToGoal { from, goal, .. } => {
            canvas.line(at(from), at(goal), 2.0, with_alpha(style::CURVE, 0.7));
            canvas.ring(at(goal), 8.0, 2.5, style::CURVE);
            canvas.disc(at(from), 3.0, with_alpha(style::CURVE, 0.7));
        }
        MovementMarks::Home { from, done } => {
            // The straight joint-space line home, as a few of its postures.
            let steps = marks.movement_steps.max(1);
            for k in (0..=4).map(|k| k as f64 / 4.0) {
                let q: Vec<f64> = from
                    .iter()
                    .zip(&snap.params.home)
                    .map(|(a, b)| a + k * (b - a))
                    .collect();
                let shown = k <= *done as f64 / steps as f64;
                let alpha = if shown { 0.5 } else { 0.2 };
                canvas.robot(&q, 1.5, with_alpha(style::HOME_LINE, alpha));
            }
        }
    }
    trail(canvas, &marks.trail);
    if !marks.went_home {
        canvas.robot(&marks.unperturbed, 3.0, style::UNPERTURBED);
    }
    canvas.arm(&marks.commanded);
    let tip = robot.effector(&marks.commanded);
    if !marks.went_home {
        let ghost_tip = robot.effector(&marks.unperturbed);
        canvas.line(ghost_tip, tip, 2.0, style::PUSH);
        canvas.disc(ghost_tip, 3.0, style::UNPERTURBED);
        canvas.disc(at(&marks.target), 4.5, style::CURVE);
    }
    canvas.disc(tip, 5.0, style::REACHED_POINT);
    // x_t as the learner observed it, beside x*_t where the view places targets (on the
    // height task's bar; on the effector itself when every coordinate is observed).
    canvas.ring(at(&marks.reached), 4.0, 1.5, style::REACHED_POINT);
}

/// The map's prototypes: each centre with a circle of the map's radius around it.
fn prototypes(canvas: &mut dyn Canvas, snap: &Snapshot, beside: [f64; 3]) {
    let Some(map) = snap.model.llm() else {
        return;
    };
    let n = map.inputs().max(1);
    let count = map.prototypes();
    let alpha = if count > CROWDED_PROTOTYPES {
        0.35
    } else {
        0.6
    };
    for centre in map.centres().chunks_exact(n) {
        let p = place(snap, centre, beside);
        canvas.circle(p, map.radius_m(), 1.0, with_alpha(style::PROTOTYPE, alpha));
        canvas.disc(p, 1.8, style::PROTOTYPE);
    }
}

/// The effector's latest positions, fading with age.
fn trail(canvas: &mut dyn Canvas, points: &[[f64; 3]]) {
    let count = points.len().max(1) as f32;
    for (k, pair) in points.windows(2).enumerate() {
        let alpha = 0.15 + 0.85 * (k + 1) as f32 / count;
        canvas.line(
            pair[0],
            pair[1],
            2.0,
            with_alpha(style::REACHED_POINT, alpha),
        );
    }
}

/// What the online marks mean, for a view that calls its robot `robot` and draws the
/// prototypes' circles `to_scale` (or as rings at their centres).
pub fn legend_entries(
    snap: &Snapshot,
    marks: &OnlineMarks,
    robot: &str,
    to_scale: bool,
) -> Vec<Entry> {
    let mut entries = vec![Entry::new(
        Swatch::Line(style::ARM, 5.0),
        format!("{robot} at q_t, the command this sample"),
    )];
    if marks.homing() {
        entries.push(Entry::new(
            Swatch::Line(with_alpha(style::HOME_LINE, 0.5), 1.5),
            "returning home: the straight joint-space line",
        ));
    } else {
        entries.extend([
            Entry::new(
                Swatch::Line(style::UNPERTURBED, 3.0),
                "g(x*_t): what the map alone commands",
            ),
            Entry::new(
                Swatch::Line(style::PUSH, 2.0),
                "the exploration walk's push, A·x* + b",
            ),
            Entry::new(
                Swatch::Line(with_alpha(style::CURVE, 0.7), 2.0),
                "target line to the goal (ring); x*_t on it",
            ),
        ]);
    }
    entries.push(Entry::new(
        Swatch::Fan(style::REACHED_POINT),
        "x_t reached (the ring: as observed), and its recent trail",
    ));
    if let Some(map) = snap.model.llm() {
        entries.push(Entry::new(
            Swatch::Ring(style::PROTOTYPE),
            format!(
                "{} prototypes, radius {} cm{}",
                map.prototypes(),
                (map.radius_m() * 1000.0).round() / 10.0,
                if to_scale {
                    ""
                } else {
                    " (rings at their centres)"
                }
            ),
        ));
    }
    entries.push(Entry::new(Swatch::Line(style::HOME, 5.0), "home posture"));
    entries
}

/// The line a view writes over its top while the learner goes home, and the movement's
/// progress otherwise.
pub fn status(marks: &OnlineMarks) -> String {
    let (what, done) = match &marks.movement {
        MovementMarks::ToGoal { done, .. } => ("to a goal", *done),
        MovementMarks::Home { done, .. } => ("returning home", *done),
    };
    format!("{what} · step {done} of {}", marks.movement_steps)
}
