//! `babble render --reach X,Y[,Z]`: every frame marks the target x*, the posture g(x*) and
//! where it arrived, as the window's Reach mode does; a target that is not one of the task's is
//! refused in one line with status 2, before anything is written.

mod common;

use babble::experiment::ConfigSource;
use babble::experiment::record::RecordedTrial;
use babble::render::FrameOptions;
use babble::render::frame;
use babble::render::frame_layout::{FrameLayout, WorkspaceLayout};
use babble::render::views::reach_marks::{self, Reach, ReachRequest};
use common::{babble, stderr};
use image::RgbaImage;

const SIZE: (u32, u32) = (960, 540);
const EPOCHS: u64 = 300;

fn render(out: &std::path::Path, reach: Option<&str>) -> RgbaImage {
    render_with(out, reach, &[])
}

fn render_with(out: &std::path::Path, reach: Option<&str>, more: &[&str]) -> RgbaImage {
    let epochs = EPOCHS.to_string();
    let size = format!("{}x{}", SIZE.0, SIZE.1);
    let mut args = vec!["render", "--preset", "fig8-position", "--epochs", &epochs];
    args.extend(["--size", &size, "--out", out.to_str().expect("utf-8")]);
    if let Some(target) = reach {
        args.extend(["--reach", target]);
    }
    args.extend(more);
    let o = babble(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    image::open(out.join("final.png"))
        .expect("final.png")
        .to_rgba8()
}

/// Pixels within `radius` of `at` that are within `tolerance` of `rgb`.
fn count_near(
    image: &RgbaImage,
    at: egui::Pos2,
    radius: f32,
    rgb: [f32; 4],
    tolerance: u8,
) -> usize {
    let byte = |v: f32| (v * 255.0).round() as u8;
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

/// The target's ringed cross and the arrived point are where the reach puts them: at x* and
/// at f(g(x*)) as the model of the last epoch computes them, and absent without --reach.
#[test]
fn render_reach_marks_the_target_and_the_arrived_point() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (x, y) = (0.1, 0.45);
    let plain = render(&dir.path().join("plain"), None);
    let reached = render(&dir.path().join("reach"), Some(&format!("{x},{y}")));

    // Where the frame puts x* and the arrival: the same snapshot, the same layout.
    let config = ConfigSource::preset("fig8-position", &[])
        .load()
        .expect("preset");
    let mut trial = RecordedTrial::new(&config, 0);
    trial.advance_to(EPOCHS);
    let snap = trial.snapshot();
    let reach = Reach::of(
        &snap,
        &ReachRequest {
            target: vec![x, y],
            refine: false,
        },
    );
    let screen =
        egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(SIZE.0 as f32, SIZE.1 as f32));
    let plot = workspace_plot(&frame::laid_out(
        screen,
        &snap,
        &FrameOptions::default(),
        None,
    ));
    let goal = plot.to_screen(reach.goal_m[0], reach.goal_m[1]);
    let arrived = plot.to_screen(reach.commanded.arrived_m[0], reach.commanded.arrived_m[1]);
    assert!(
        reach.commanded.error_m > 0.01,
        "far enough apart to tell the marks apart: {} m",
        reach.commanded.error_m
    );

    let target_with = count_near(&reached, goal, 11.0, reach_marks::TARGET, 40);
    let target_without = count_near(&plain, goal, 11.0, reach_marks::TARGET, 40);
    assert!(
        target_with > 60 && target_without < 5,
        "x*'s vermillion ring and cross at {goal:?}: {target_with} pixels with --reach, \
         {target_without} without"
    );
    let dark_with = count_near(&reached, arrived, 4.0, reach_marks::ARRIVED, 60);
    let dark_without = count_near(&plain, arrived, 4.0, reach_marks::ARRIVED, 60);
    assert!(
        dark_with > 25 && dark_with > dark_without + 10,
        "the arrived point's black disc at {arrived:?}: {dark_with} pixels with --reach, \
         {dark_without} without"
    );
}

#[test]
fn a_bad_reach_target_is_refused_in_one_line_naming_what_is_allowed() {
    let dir = tempfile::tempdir().expect("tempdir");
    for (preset, target, why, allowed) in [
        (
            "fig8-position",
            "0.1",
            "1 number given, but this task observes 2 (x, y)",
            "--reach takes 2 finite numbers in metres, x,y",
        ),
        (
            "fig8-position",
            "0.1,NaN",
            "`NaN` is not a finite number",
            "--reach takes 2 finite numbers in metres, x,y",
        ),
        (
            "fig7-height",
            "up",
            "`up` is not a number",
            "--reach takes 1 finite number in metres, y",
        ),
        (
            "fig10-humanoid",
            "0.1,0.2",
            "2 numbers given, but this task observes 3 (x, y, z)",
            "--reach takes 3 finite numbers in metres, x,y,z",
        ),
    ] {
        let out = dir.path().join(format!("{preset}-{target}"));
        let o = babble(&[
            "render",
            "--preset",
            preset,
            "--epochs",
            "5",
            "--reach",
            target,
            "--out",
            out.to_str().expect("utf-8"),
        ]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{preset} {target}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
        assert!(err.contains(why) && err.contains(allowed), "{err}");
        assert!(!out.exists(), "nothing written for {target}");
    }
}

#[test]
fn a_model_file_that_cannot_be_read_is_refused_in_one_line() {
    let dir = tempfile::tempdir().expect("tempdir");
    let missing = dir.path().join("missing.json");
    let not_a_model = dir.path().join("empty.json");
    std::fs::write(&not_a_model, "{}").expect("write");
    for (path, why) in [
        (&missing, "cannot read"),
        (&not_a_model, "not a model file"),
    ] {
        let o = babble(&["gui", "--model", path.to_str().expect("utf-8")]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
        assert!(
            err.contains(why) && err.contains(&*path.to_string_lossy()),
            "{err}"
        );
    }
}

/// `--refine` adds the refined posture in reddish purple, which no other mark of a frame uses.
#[test]
fn render_reach_refine_draws_the_refined_posture() {
    let dir = tempfile::tempdir().expect("tempdir");
    let target = Some("0.1,0.45");
    let plain = render(&dir.path().join("plain"), target);
    let refined = render_with(&dir.path().join("refined"), target, &["--refine"]);
    let everywhere = egui::pos2(SIZE.0 as f32 / 2.0, SIZE.1 as f32 / 2.0);
    let radius = SIZE.0 as f32;
    let with = count_near(&refined, everywhere, radius, reach_marks::REFINED, 12);
    let without = count_near(&plain, everywhere, radius, reach_marks::REFINED, 12);
    assert!(
        with > 100 && without < 10,
        "the refined posture's pixels: {with} with --refine, {without} without"
    );
}

/// The 2-D workspace's plot as the frame drew it.
fn workspace_plot(layout: &FrameLayout) -> babble::render::plot::Plot {
    match layout.workspace {
        Some(WorkspaceLayout::Plane { plot, .. }) => plot,
        other => panic!("a planar arm's workspace is a plane: {other:?}"),
    }
}
