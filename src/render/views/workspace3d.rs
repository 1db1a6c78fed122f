//! The workspace of a robot whose effector moves in 3-D (Figs. 10–11): the robot as shaded
//! tubes with joint spheres (joints that move the effector dark, the others orange), its root,
//! a floor grid and labelled axes, the home posture as a ghost, postures g(x*) overlaid at X*'s
//! corners and centre, the target lattice X* in grey and the reached one f(g(X*)) in black, and
//! the latest samples fading with weight; seen through an orbit camera.

use egui::{Pos2, Rect};

use super::drawn::{self, DrawnLattice};
use super::key_strip::Key;
use super::legend::{Entry, Swatch};
use super::online_marks::{self, Canvas};
use super::reach_marks::{self, Reach};
use super::view_context::ViewContext;
use super::workspace::{lift, samples_entry};
use super::{default_target, marker_targets, weight_shades};
use crate::engine::robot::task::AXIS_NAMES;
use crate::engine::{Robot, Snapshot, TargetSet};
use crate::render::frame_layout::WorkspaceLayout;
use crate::render::frame_options::FrameOptions;
use crate::render::scene3d::{Bounds3, Camera, Scene3d, Scene3dCallback};
use crate::render::style::{self, with_alpha};

/// Whether the workspace is drawn in 3-D: for every robot but the planar arm.
pub fn is_3d(snap: &Snapshot) -> bool {
    !snap.params.robot.is_planar()
}

/// The part of the view's rectangle the scene fills: below the title, inside a small margin.
pub fn scene_rect(rect: Rect) -> Rect {
    Rect::from_min_max(
        rect.min + egui::vec2(4.0, 26.0),
        rect.max - egui::vec2(4.0, 4.0),
    )
}

/// What the default camera frames: the home posture and X*.
pub fn scene_bounds(snap: &Snapshot) -> Bounds3 {
    let robot = &snap.params.robot;
    let skeleton = robot.skeleton(&snap.params.home);
    let bounds = snap.params.targets.bounds();
    let corners = (0..1usize << bounds.len()).map(|c| {
        let t: Vec<f64> = bounds
            .iter()
            .enumerate()
            .map(|(k, b)| if c >> k & 1 == 0 { b.0 } else { b.1 })
            .collect();
        lift(snap, &t)
    });
    let points = skeleton
        .iter()
        .flat_map(|(a, b)| [*a, *b])
        .chain(corners)
        .chain([[0.0; 3]]);
    Bounds3::around(points).unwrap_or(Bounds3 {
        min: [-0.5; 3],
        max: [0.5; 3],
    })
}

/// The camera `opts` asks for, for this snapshot in a view filling `rect`.
pub fn camera_for(snap: &Snapshot, opts: &FrameOptions, scene: Rect) -> Camera {
    camera_framing(&scene_bounds(snap), opts, scene)
}

fn camera_framing(bounds: &Bounds3, opts: &FrameOptions, scene: Rect) -> Camera {
    let aspect = f64::from(scene.width() / scene.height().max(1.0));
    opts.camera.camera(bounds, aspect)
}

/// The target lattice point drawn nearest to `pointer` within `within_pt`, if any, in a
/// `scene` seen through `camera`.
pub fn target_near(
    snap: &Snapshot,
    scene: Rect,
    camera: &Camera,
    pointer: Pos2,
    within_pt: f32,
) -> Option<Vec<f64>> {
    let n = snap.params.observation.dims();
    let candidates: Vec<Vec<f64>> = match &snap.params.targets {
        TargetSet::Lattice { .. } => DrawnLattice::of(&snap.params.targets)?
            .points
            .chunks_exact(n)
            .map(<[f64]>::to_vec)
            .collect(),
        TargetSet::Height { range, .. } => (0..=20)
            .map(|k| vec![range.min + (range.max - range.min) * k as f64 / 20.0])
            .collect(),
    };
    candidates
        .into_iter()
        .filter_map(|t| {
            let at = camera.project(lift(snap, &t), scene)?;
            Some((at.distance(pointer), t))
        })
        .filter(|(d, _)| *d <= within_pt)
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, t)| t)
}

/// Paints the 3-D workspace; returns where its scene went and the camera it was seen through.
pub fn paint(cx: ViewContext<'_>) -> WorkspaceLayout {
    let ViewContext {
        back,
        mid,
        fg,
        rect,
        snap,
        opts,
        frame,
        keys,
        ..
    } = cx;
    super::panel_title(fg, rect, "Workspace (3-D)");
    let reach = opts.reach.as_ref().map(|r| Reach::of(snap, r));
    let bounds = scene_bounds(snap);
    let floor_step_m = floor_step_m(&bounds);
    let stride = drawn::explored_samples_at_most(&snap.samples, drawn::MAX_DRAWN_SAMPLES_3D).0;
    let mut captions: Vec<String> = snap
        .online
        .as_ref()
        .filter(|_| reach.is_none())
        .map(online_marks::status)
        .into_iter()
        .collect();
    captions.push(format!("floor grid {}", length_text(floor_step_m)));
    captions.extend(drawn::note(
        stride,
        DrawnLattice::of(&snap.params.targets).as_ref(),
    ));
    let key = Key {
        entries: legend_entries(snap, opts, reach.as_ref()),
        captions: super::captions(opts, captions),
        ..Key::default()
    };
    let body = super::key(fg, rect, key, opts, keys);
    let scene_area = scene_rect(body);
    back.rect_around(rect, scene_area, style::PANEL);
    let camera = camera_framing(&bounds, opts, scene_area);
    let mut scene = Scene3d::default();
    // Marks blend in this order: the samples' cloud under the lattices it would hide.
    let floor = floor_and_axes(&mut scene, &bounds);
    samples(&mut scene, snap, opts);
    targets_and_reached(&mut scene, snap, opts);
    robots(&mut scene, snap, opts, &bounds, reach.as_ref());

    mid.add(egui_wgpu::Callback::new_paint_callback(
        scene_area,
        Scene3dCallback {
            scene,
            camera,
            rect: scene_area,
            // Views never share a top-left corner on one screen.
            view_id: ((scene_area.min.x.to_bits() as u64) << 32)
                | scene_area.min.y.to_bits() as u64,
            frame,
        },
    ));

    // Axis names at the axes' ends, and what the grid and the view leave out.
    for (k, name) in AXIS_NAMES.iter().enumerate() {
        let mut end = [0.0; 3];
        end[k] = floor.axis_m * 1.18;
        if let Some(at) = camera.project(end, scene_area) {
            fg.text(
                at,
                egui::Align2::CENTER_CENTER,
                *name,
                style::font(14.0),
                style::TEXT,
            );
        }
    }
    if let Some(reach) = &reach {
        let over = fg.with_clip_rect(scene_area);
        let project = |p: [f64; 3]| camera.project(p, scene_area);
        reach_marks::paint_over_3d(&over, reach, &project);
        if let Some(at) = project(reach.goal_m) {
            reach_marks::paint_label(&over, at, reach);
        }
    }
    WorkspaceLayout::Scene {
        rect,
        scene: scene_area,
        camera,
    }
}

/// What the marks of the 3-D workspace mean.
fn legend_entries(snap: &Snapshot, opts: &FrameOptions, reach: Option<&Reach>) -> Vec<Entry> {
    if let (Some(marks), None) = (&snap.online, reach) {
        let mut entries = online_marks::legend_entries(snap, marks, "robot", false);
        entries.extend(super::workspace::grid_entries(opts, "lattice"));
        return entries;
    }
    let mut entries = Vec::new();
    if let Some(reach) = reach {
        entries.extend(reach_marks::legend_entries(reach, "robot"));
    } else if opts.show_arm {
        entries.push(Entry::new(
            Swatch::Line(style::ARM, 5.0),
            "robot at g(x*), reaching for the ring",
        ));
        entries.push(Entry::new(Swatch::Ring(style::CURVE), "x*: the target"));
    }
    if opts.show_arm || reach.is_some() {
        entries.push(Entry::new(
            Swatch::Marker(style::JOINT),
            "joint that moves the effector",
        ));
        if joints(&snap.params.robot, &snap.params.home)
            .iter()
            .any(|(_, moves)| !moves)
        {
            entries.push(Entry::new(
                Swatch::Marker(style::LEAVES_EFFECTOR),
                "joint that does not",
            ));
        }
    }
    entries.push(Entry::new(
        Swatch::Line(with_alpha(style::ARM, 0.45), 2.0),
        "g(x*) at X*'s corners and centre",
    ));
    entries.push(Entry::new(Swatch::Line(style::HOME, 6.0), "home posture"));
    entries.extend(super::workspace::grid_entries(opts, "lattice"));
    entries.push(samples_entry(Swatch::Dots, opts));
    entries
}

/// The axes' length, for their labels.
struct Floor {
    axis_m: f64,
}

/// A grid on the floor under the scene (the lowest point drawn) and the x / y / z axes at the
/// root.
/// The floor's extent: a little more than the bounds' larger side.
fn floor_extent_m(bounds: &Bounds3) -> f64 {
    (bounds.max[0] - bounds.min[0])
        .max(bounds.max[1] - bounds.min[1])
        .max(0.1)
        * 1.3
}

/// The floor grid's spacing: about eight lines across the floor.
fn floor_step_m(bounds: &Bounds3) -> f64 {
    nice_step(floor_extent_m(bounds) / 8.0)
}

fn floor_and_axes(scene: &mut Scene3d, bounds: &Bounds3) -> Floor {
    let extent = floor_extent_m(bounds);
    let step_m = floor_step_m(bounds);
    let centre = bounds.centre();
    let z = bounds.min[2];
    let lines = (extent / step_m / 2.0).ceil() as i64;
    let snap_to = |v: f64| (v / step_m).round() * step_m;
    let (cx, cy) = (snap_to(centre[0]), snap_to(centre[1]));
    let half = lines as f64 * step_m;
    let grid = style::FLOOR_GRID;
    for k in -lines..=lines {
        let o = k as f64 * step_m;
        scene.line([cx + o, cy - half, z], [cx + o, cy + half, z], 1.0, grid);
        scene.line([cx - half, cy + o, z], [cx + half, cy + o, z], 1.0, grid);
    }
    let axis_m = 2.0 * step_m;
    for (k, colour) in style::AXES.iter().enumerate() {
        let mut end = [0.0; 3];
        end[k] = axis_m;
        scene.line([0.0; 3], end, 2.5, *colour);
    }
    Floor { axis_m }
}

/// 1, 2 or 5 times a power of ten, the nearest above `raw`.
fn nice_step(raw: f64) -> f64 {
    let power = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|k| k * power)
        .find(|s| *s >= raw * 0.999)
        .unwrap_or(10.0 * power)
}

fn length_text(m: f64) -> String {
    if m >= 1.0 {
        format!("{m} m")
    } else {
        format!("{} cm", (m * 1000.0).round() / 10.0)
    }
}

/// X* in grey, and where the estimate reaches for it in black (lines joining neighbours).
fn targets_and_reached(scene: &mut Scene3d, snap: &Snapshot, opts: &FrameOptions) {
    let robot = &snap.params.robot;
    match &snap.params.targets {
        TargetSet::Lattice { .. } => {
            let Some(drawn) = DrawnLattice::of(&snap.params.targets) else {
                return;
            };
            let n = snap.params.observation.dims();
            let edges = drawn.edges();
            let wanted: Vec<[f64; 3]> = drawn
                .points
                .chunks_exact(n)
                .map(|t| lift(snap, t))
                .collect();
            for &(a, b) in &edges {
                scene.line(wanted[a], wanted[b], 1.4, style::TARGET_GRID);
            }
            if opts.show_reached {
                let got: Vec<[f64; 3]> = drawn
                    .points
                    .chunks_exact(n)
                    .map(|t| robot.effector(&snap.posture(t)))
                    .collect();
                for &(a, b) in &edges {
                    scene.line(got[a], got[b], 1.6, style::REACHED_GRID);
                }
            }
        }
        TargetSet::Height { range, .. } => {
            scene.line(
                lift(snap, &[range.min]),
                lift(snap, &[range.max]),
                6.0,
                style::TARGET_GRID,
            );
            if opts.show_reached {
                for k in 0..=20 {
                    let t = range.min + (range.max - range.min) * k as f64 / 20.0;
                    let got = robot.effector(&snap.posture(&[t]));
                    scene.line(
                        lift(snap, &[t]),
                        got,
                        1.0,
                        with_alpha(style::REACHED_GRID, 0.5),
                    );
                    scene.disc(got, 2.5, style::REACHED_GRID);
                }
            }
        }
    }
}

/// The latest epoch's explored samples, where the effector went, fading with weight.
fn samples(scene: &mut Scene3d, snap: &Snapshot, opts: &FrameOptions) -> drawn::SampleStride {
    let s = &snap.samples;
    let axes = snap.params.observation.axes();
    let shades = weight_shades(snap);
    let (stride, drawn_samples) = drawn::explored_samples_at_most(s, drawn::MAX_DRAWN_SAMPLES_3D);
    for k in drawn_samples {
        // As observed when every coordinate is; else where the executed command put it.
        let p = if axes.len() == 3 {
            let x = &s.observed[k * s.inputs..(k + 1) * s.inputs];
            let mut p = [0.0; 3];
            for (&a, v) in axes.iter().zip(x) {
                p[a] = *v;
            }
            p
        } else {
            snap.params
                .robot
                .effector(&s.commands[k * s.joints..(k + 1) * s.joints])
        };
        // Fainter than in 2-D: thousands of them overlap in depth.
        let alpha = if opts.shade_weights {
            0.1 + 0.6 * shades[k]
        } else {
            0.7
        };
        scene.disc(p, 1.6, with_alpha(opts.samples_colour(), alpha));
    }
    stride
}

/// The overlaid postures, the home ghost and the robot reaching for the chosen target (with
/// the reach marks, when reaching).
fn robots(
    scene: &mut Scene3d,
    snap: &Snapshot,
    opts: &FrameOptions,
    bounds: &Bounds3,
    reach: Option<&Reach>,
) {
    let robot = &snap.params.robot;
    let link_m = 0.03 * bounds.radius().max(0.1);
    let online = snap.online.as_ref().filter(|_| reach.is_none());
    let overlaid = match online {
        Some(_) => Vec::new(),
        None => marker_targets(&snap.params.targets),
    };
    for target in overlaid {
        for (a, b) in robot.skeleton(&snap.posture(&target)) {
            scene.line(a, b, 2.0, with_alpha(style::ARM, 0.45));
        }
    }
    // The ghost as wide see-through lines: cheaper than tubes, and it is only an outline.
    for (a, b) in robot.skeleton(&snap.params.home) {
        scene.line(a, b, 7.0, style::HOME);
    }
    scene.sphere([0.0; 3], 2.2 * link_m, style::JOINT);
    if let Some(marks) = online {
        let beside = robot.effector(&snap.params.home);
        let mut canvas = SceneCanvas {
            scene: &mut *scene,
            robot,
            link_m,
        };
        online_marks::paint(&mut canvas, snap, marks, beside);
        return;
    }
    if !opts.show_arm && reach.is_none() {
        return;
    }
    let target = match reach {
        Some(r) => r.target.clone(),
        None => opts
            .target
            .clone()
            .unwrap_or_else(|| default_target(&snap.params.targets)),
    };
    let q = match reach {
        Some(r) => r.commanded.posture.clone(),
        None => snap.posture(&target),
    };
    for (a, b) in robot.skeleton(&q) {
        scene.tube(a, b, link_m, style::ARM);
    }
    for (at, moves) in joints(robot, &q) {
        let colour = if moves {
            style::JOINT
        } else {
            style::LEAVES_EFFECTOR
        };
        scene.sphere(at, 1.7 * link_m, colour);
    }
    scene.disc(robot.effector(&q), 4.0, style::ARM);
    match reach {
        Some(reach) => reach_marks::paint_3d(scene, reach, robot),
        None => scene.ring(lift(snap, &target), 7.0, 2.0, style::CURVE),
    }
}

/// The 3-D scene as the online marks' canvas: prototypes as small rings at their centres,
/// the commanded robot as tubes, the other postures as outlines.
struct SceneCanvas<'a> {
    scene: &'a mut Scene3d,
    robot: &'a Robot,
    link_m: f64,
}

impl Canvas for SceneCanvas<'_> {
    fn line(&mut self, a: [f64; 3], b: [f64; 3], width_pt: f32, colour: style::Rgba) {
        self.scene.line(a, b, width_pt, colour);
    }

    fn disc(&mut self, at: [f64; 3], radius_pt: f32, colour: style::Rgba) {
        self.scene.disc(at, radius_pt, colour);
    }

    fn ring(&mut self, at: [f64; 3], radius_pt: f32, width_pt: f32, colour: style::Rgba) {
        self.scene.ring(at, radius_pt, width_pt, colour);
    }

    fn circle(&mut self, at: [f64; 3], _radius_m: f64, width_pt: f32, colour: style::Rgba) {
        self.scene.ring(at, 4.0, width_pt, colour);
    }

    fn robot(&mut self, q: &[f64], width_pt: f32, colour: style::Rgba) {
        for (a, b) in self.robot.skeleton(q) {
            self.scene.line(a, b, width_pt, colour);
        }
    }

    fn arm(&mut self, q: &[f64]) {
        for (a, b) in self.robot.skeleton(q) {
            self.scene.tube(a, b, self.link_m, style::ARM);
        }
        for (at, moves) in joints(self.robot, q) {
            let colour = match moves {
                true => style::JOINT,
                false => style::LEAVES_EFFECTOR,
            };
            self.scene.sphere(at, 1.7 * self.link_m, colour);
        }
    }
}

/// Each joint's place at posture `q` and whether it moves the effector.
fn joints(robot: &Robot, q: &[f64]) -> Vec<([f64; 3], bool)> {
    match robot {
        Robot::Planar(arm) => arm
            .joint_positions(q)
            .iter()
            .take(arm.joints())
            .map(|p| ([p[0], p[1], 0.0], true))
            .collect(),
        Robot::Tree(t) => t
            .tree
            .joint_origins(&t.space.to_physical(q))
            .into_iter()
            .zip(t.tree.active())
            .map(|(at, joint)| (at, joint.moves_effector))
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_steps_are_round_lengths() {
        assert_eq!(nice_step(0.07), 0.1);
        assert_eq!(nice_step(0.1), 0.1);
        assert_eq!(nice_step(0.13), 0.2);
        assert_eq!(nice_step(0.3), 0.5);
        assert_eq!(length_text(0.1), "10 cm");
        assert_eq!(length_text(0.05), "5 cm");
        assert_eq!(length_text(2.0), "2 m");
    }
}
