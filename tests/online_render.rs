//! `babble render --set learning=online`: each frame shows online learning's marks where the
//! snapshot puts them, the local linear map's prototypes with their circles, the movement's
//! straight target line and its goal ring, and the reached point.

mod common;

use babble::engine::Snapshot;
use babble::engine::learn::online::online_marks::MovementMarks;
use babble::experiment::ConfigSource;
use babble::experiment::stepped_trial::SteppedTrial;
use babble::render::FrameOptions;
use babble::render::frame;
use babble::render::frame_layout::{FrameLayout, WorkspaceLayout};
use babble::render::style;
use common::{babble, stderr};
use image::RgbaImage;

const SIZE: (u32, u32) = (960, 540);
const ONLINE: &[&str] = &["learning=online"];

/// The last frame of a render of `sets` learning for `steps` steps, written at the end only.
fn render(out: &std::path::Path, sets: &[&str], steps: u64) -> RgbaImage {
    let steps = steps.to_string();
    let size = format!("{}x{}", SIZE.0, SIZE.1);
    let mut args = vec!["render", "--preset", "fig8-position", "--epochs", &steps];
    args.extend(["--every", &steps, "--size", &size]);
    args.extend(["--out", out.to_str().expect("utf-8")]);
    for set in sets {
        args.extend(["--set", set]);
    }
    let o = babble(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    image::open(out.join("final.png"))
        .expect("final.png")
        .to_rgba8()
}

/// The online snapshot the render draws last, at the first of `candidates` where a goal
/// movement is well under way (so its line is long enough to look along).
fn mid_movement() -> (u64, Snapshot) {
    let config = ConfigSource::preset("fig8-position", ONLINE)
        .load()
        .expect("preset");
    for samples in (1500..3000).step_by(7) {
        let mut trial = SteppedTrial::new(&config, 0);
        trial.advance_to(samples);
        trial.record_now();
        let snap = trial.snapshot();
        let marks = snap.online.as_ref().expect("online marks");
        if let MovementMarks::ToGoal { from, goal, done } = &marks.movement {
            let length_m = ((from[0] - goal[0]).powi(2) + (from[1] - goal[1]).powi(2)).sqrt();
            if (5..20).contains(done) && length_m > 0.3 && !marks.went_home {
                return (samples, snap);
            }
        }
    }
    panic!("no goal movement under way in 1500 samples");
}

fn byte(v: f32) -> u8 {
    (v * 255.0).round() as u8
}

/// Pixels within `radius` of `at` within `tolerance` of `rgb`.
fn count_near(
    image: &RgbaImage,
    at: egui::Pos2,
    radius: f32,
    rgb: [f32; 4],
    tolerance: u8,
) -> usize {
    let want = [byte(rgb[0]), byte(rgb[1]), byte(rgb[2])];
    let mut n = 0;
    for y in (at.y - radius).max(0.0) as u32..((at.y + radius) as u32).min(image.height()) {
        for x in (at.x - radius).max(0.0) as u32..((at.x + radius) as u32).min(image.width()) {
            let p = image.get_pixel(x, y).0;
            if (0..3).all(|c| p[c].abs_diff(want[c]) <= tolerance) {
                n += 1;
            }
        }
    }
    n
}

/// Whether any pixel within 1.5 of `at` passes `test`.
fn any_near(image: &RgbaImage, at: egui::Pos2, test: impl Fn([u8; 3]) -> bool) -> bool {
    (-1..=1).any(|dy| {
        (-1..=1).any(|dx| {
            let (x, y) = (at.x as i64 + dx, at.y as i64 + dy);
            x >= 0 && y >= 0 && (x as u32) < image.width() && (y as u32) < image.height() && {
                let p = image.get_pixel(x as u32, y as u32).0;
                test([p[0], p[1], p[2]])
            }
        })
    })
}

/// The prototypes' circles are sky blue, the target line orange, over white and grey.
fn bluish(p: [u8; 3]) -> bool {
    p[2] > p[0].saturating_add(25) && p[1] > p[0]
}

fn orange(p: [u8; 3]) -> bool {
    p[0] > p[2].saturating_add(60) && p[0] > p[1].saturating_add(30)
}

#[test]
fn an_online_frame_shows_the_maps_prototypes_the_target_line_and_the_reached_point() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (samples, snap) = mid_movement();
    let online = render(&dir.path().join("online"), ONLINE, samples);

    let screen =
        egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(SIZE.0 as f32, SIZE.1 as f32));
    let plot = workspace_plot(&frame::laid_out(
        screen,
        &snap,
        &FrameOptions::default(),
        None,
    ));
    let to = |x: &[f64]| plot.to_screen(x[0], x[1]);
    let marks = snap.online.as_ref().expect("marks");
    let map = snap.model.llm().expect("a local linear map");
    assert!(map.prototypes() > 5, "{} prototypes", map.prototypes());

    // Each prototype: its centre's disc, and its circle of the map's radius.
    let radius_px = (plot.to_screen(map.radius_m(), 0.0).x - plot.to_screen(0.0, 0.0).x).abs();
    let (mut centres, mut on_circles, mut circle_points) = (0, 0, 0);
    for centre in map.centres().chunks_exact(2) {
        let at = to(centre);
        centres += usize::from(count_near(&online, at, 2.5, style::PROTOTYPE, 30) >= 3);
        for k in 0..16 {
            let angle = k as f32 * std::f32::consts::TAU / 16.0;
            let p = at + radius_px * egui::vec2(angle.cos(), angle.sin());
            circle_points += 1;
            on_circles += usize::from(any_near(&online, p, bluish));
        }
    }
    assert!(
        centres * 10 >= map.prototypes() * 7,
        "{centres} of {} prototype centres drawn",
        map.prototypes()
    );
    assert!(
        on_circles * 10 >= circle_points * 6,
        "{on_circles} of {circle_points} points on the prototypes' circles are tinted"
    );

    // The target line from where the movement started to its goal, and the goal's ring.
    let MovementMarks::ToGoal { from, goal, .. } = &marks.movement else {
        panic!("a goal movement");
    };
    let (a, b) = (to(from), to(goal));
    let along: Vec<bool> = (2..=18)
        .map(|k| any_near(&online, a + (b - a) * (k as f32 / 20.0), orange))
        .collect();
    let orange_points = along.iter().filter(|o| **o).count();
    assert!(
        orange_points >= 12,
        "{orange_points} of 17 points on the target line are orange"
    );
    let ring = count_near(&online, b, 10.0, style::CURVE, 40);
    assert!(ring > 20, "the goal's ring at {b:?}: {ring} pixels");

    // x_t, the effector where q_t put it.
    let tip = snap.params.robot.effector(&marks.commanded);
    let reached = count_near(&online, to(&tip[..2]), 4.0, style::REACHED_POINT, 40);
    assert!(
        reached > 15,
        "the reached point at {tip:?}: {reached} pixels"
    );
}

/// Without --every an online render writes the samples the window's history keeps: the first
/// movement sample by sample, then ever fewer as the map grows.
#[test]
fn an_online_render_by_default_writes_log_spaced_samples() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("frames");
    let o = babble(&[
        "render",
        "--preset",
        "fig7-height",
        "--set",
        "learning=online",
        "--epochs",
        "200",
        "--size",
        "320x180",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("sample 200"), "{stdout}");
    let frames: Vec<String> = common::file_names(&out)
        .into_iter()
        .filter(|f| f.starts_with("frame_"))
        .collect();
    for early in 0..=10 {
        assert!(
            frames.contains(&format!("frame_{early:06}.png")),
            "{frames:?}"
        );
    }
    assert!(frames.contains(&"frame_000200.png".to_string()));
    assert!(frames.len() < 40, "{} frames", frames.len());
}

/// The 2-D workspace's plot as the frame drew it.
fn workspace_plot(layout: &FrameLayout) -> babble::render::plot::Plot {
    match layout.workspace {
        Some(WorkspaceLayout::Plane { plot, .. }) => plot,
        other => panic!("a planar arm's workspace is a plane: {other:?}"),
    }
}
