//! Golden images of every view and the full frame at fixed seeds and epochs, drawn on this
//! machine's adapter (CI: Vulkan lavapipe) and compared with `tests/snapshots/*.png`.
//!
//! `BABBLE_UPDATE_SNAPSHOTS=1 cargo test --test golden` rewrites the references; look at them
//! before committing. A failing comparison leaves `NAME-actual.png` and `NAME-difference.png`
//! beside the reference.

mod drivers;

use std::path::PathBuf;
use std::sync::Mutex;

use babble::engine::{EpochSamples, Snapshot};
use babble::experiment::ConfigSource;
use babble::experiment::record::RecordedTrial;
use babble::render::compare::{compare, difference_image, failure_paths};
use babble::render::scene3d::{CameraAngle, CameraChoice};
use babble::render::{AdapterChoice, FrameOptions, FrameRenderer, Gpu, JointView, View};
use image::RgbaImage;

/// Adapter creation is slow on software rasterizers: one renderer per size for the whole file.
static RENDERERS: Mutex<Vec<FrameRenderer>> = Mutex::new(Vec::new());

fn render(snap: &Snapshot, opts: &FrameOptions, view: View, size: (u32, u32)) -> RgbaImage {
    with_renderer(size, |r| r.render(snap, opts, view))
}

/// What the window's frame area shows: every view, or one `maximised` under the header.
fn render_arranged(snap: &Snapshot, opts: &FrameOptions, maximised: Option<View>) -> RgbaImage {
    with_renderer(FRAME, |r| r.render_arranged(snap, opts, maximised))
}

fn with_renderer<E: std::fmt::Debug>(
    size: (u32, u32),
    draw: impl FnOnce(&mut FrameRenderer) -> Result<RgbaImage, E>,
) -> RgbaImage {
    let mut renderers = RENDERERS.lock().unwrap_or_else(|e| e.into_inner());
    let index = match renderers.iter().position(|r| r.size() == size) {
        Some(i) => i,
        None => {
            let gpu = Gpu::headless(AdapterChoice::Auto).unwrap_or_else(|e| panic!("{e}"));
            renderers.push(FrameRenderer::new(gpu, size.0, size.1));
            renderers.len() - 1
        }
    };
    draw(&mut renderers[index]).expect("render")
}

fn snapshot(preset: &str, sets: &[&str], epochs: u64) -> Snapshot {
    let config = ConfigSource {
        preset: Some(preset.into()),
        file: None,
        overrides: sets.iter().map(|s| s.to_string()).collect(),
    }
    .load()
    .expect("config");
    let mut trial = RecordedTrial::new(&config, 0);
    trial.advance_to(epochs);
    trial.record_now();
    trial.snapshot()
}

fn height_150() -> Snapshot {
    snapshot("fig7-height", &[], 150)
}

/// Fig. 9's setting, learned quickly with the exact solver so the test stays fast.
fn position_m10() -> Snapshot {
    snapshot("fig8-position", &["joints=10", "solver=least-squares"], 300)
}

/// Fig. 10's humanoid, learned quickly with the exact solver.
fn humanoid() -> Snapshot {
    snapshot("fig10-humanoid", &["solver=least-squares"], 200)
}

/// `snap` with joint `joint`'s home value moved by `by`.
fn moved_home(snap: &Snapshot, joint: usize, by: f64) -> Snapshot {
    let mut moved = snap.clone();
    moved.params.home[joint] += by;
    moved
}

/// `snap` with joint `joint`'s estimate g_joint moved by `by` everywhere (its constant term).
fn moved_estimate(snap: &Snapshot, joint: usize, by: f64) -> Snapshot {
    let mut moved = snap.clone();
    let model = moved.model.polynomial_mut().expect("a polynomial");
    let p = model.features().len();
    model.weights_mut()[joint * p] += by;
    moved
}

/// `snap` without the epoch's samples.
fn without_samples(snap: &Snapshot) -> Snapshot {
    let mut bare = snap.clone();
    bare.samples = EpochSamples {
        inputs: snap.samples.inputs,
        joints: snap.samples.joints,
        ..Default::default()
    };
    bare
}

fn reference_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/snapshots")
        .join(format!("{name}.png"))
}

/// Compares with the reference; Err with a description when they differ.
fn check(name: &str, actual: &RgbaImage) -> Result<(), String> {
    let path = reference_path(name);
    if std::env::var_os("BABBLE_UPDATE_SNAPSHOTS").is_some() {
        actual.save(&path).map_err(|e| e.to_string())?;
        return Ok(());
    }
    let expected = image::open(&path)
        .map_err(|e| format!("{}: {e}", path.display()))?
        .to_rgba8();
    let result = compare(&expected, actual)?;
    if result.matches() {
        return Ok(());
    }
    let (actual_path, diff_path) = failure_paths(&path);
    actual.save(&actual_path).map_err(|e| e.to_string())?;
    difference_image(&expected, actual)
        .save(&diff_path)
        .map_err(|e| e.to_string())?;
    Err(format!(
        "{name}: {} pixels ({:.4}%) differ, largest channel difference {}; see {}",
        result.differing_pixels,
        100.0 * result.differing_share,
        result.largest_channel_difference,
        diff_path.display()
    ))
}

fn assert_matches(name: &str, actual: &RgbaImage) {
    if let Err(e) = check(name, actual) {
        panic!("{e}");
    }
}

/// The comparison must notice what `without` leaves out.
fn assert_caught(name: &str, actual: &RgbaImage) {
    if std::env::var_os("BABBLE_UPDATE_SNAPSHOTS").is_some() {
        return;
    }
    let expected = image::open(reference_path(name))
        .expect("reference")
        .to_rgba8();
    let result = compare(&expected, actual).expect("same size");
    assert!(
        !result.matches(),
        "{name}: a frame with something missing passed ({result:?})"
    );
}

const VIEW: (u32, u32) = (640, 480);
const FRAME: (u32, u32) = (1280, 720);

#[test]
fn height_workspace() {
    if drivers::no_adapter() {
        return;
    }
    let snap = height_150();
    assert_matches(
        "height-workspace",
        &render(&snap, &FrameOptions::default(), View::Workspace, VIEW),
    );
    let no_arm = FrameOptions {
        show_arm: false,
        ..Default::default()
    };
    assert_caught(
        "height-workspace",
        &render(&snap, &no_arm, View::Workspace, VIEW),
    );
}

#[test]
fn height_joint_space() {
    if drivers::no_adapter() {
        return;
    }
    let snap = height_150();
    assert_matches(
        "height-joint-space",
        &render(&snap, &FrameOptions::default(), View::JointSpace, VIEW),
    );
    let no_field = FrameOptions {
        show_field: false,
        ..Default::default()
    };
    assert_caught(
        "height-joint-space",
        &render(&snap, &no_field, View::JointSpace, VIEW),
    );
}

#[test]
fn height_learning_curve() {
    if drivers::no_adapter() {
        return;
    }
    let snap = height_150();
    assert_matches(
        "height-learning-curve",
        &render(&snap, &FrameOptions::default(), View::LearningCurve, VIEW),
    );
    let later = snapshot("fig7-height", &[], 400);
    assert_caught(
        "height-learning-curve",
        &render(&later, &FrameOptions::default(), View::LearningCurve, VIEW),
    );
}

#[test]
fn height_frame() {
    if drivers::no_adapter() {
        return;
    }
    let snap = height_150();
    assert_matches(
        "height-frame",
        &render(&snap, &FrameOptions::default(), View::Frame, FRAME),
    );
    for missing in [
        FrameOptions {
            show_arm: false,
            ..Default::default()
        },
        FrameOptions {
            show_field: false,
            ..Default::default()
        },
        FrameOptions {
            show_reached: false,
            ..Default::default()
        },
    ] {
        assert_caught("height-frame", &render(&snap, &missing, View::Frame, FRAME));
    }
}

#[test]
fn position_workspace_m10() {
    if drivers::no_adapter() {
        return;
    }
    let snap = position_m10();
    assert_matches(
        "position-m10-workspace",
        &render(&snap, &FrameOptions::default(), View::Workspace, VIEW),
    );
    let no_reached = FrameOptions {
        show_reached: false,
        ..Default::default()
    };
    assert_caught(
        "position-m10-workspace",
        &render(&snap, &no_reached, View::Workspace, VIEW),
    );
    let no_arm = FrameOptions {
        show_arm: false,
        ..Default::default()
    };
    assert_caught(
        "position-m10-workspace",
        &render(&snap, &no_arm, View::Workspace, VIEW),
    );
}

#[test]
fn position_frame_m10() {
    if drivers::no_adapter() {
        return;
    }
    let snap = position_m10();
    assert_matches(
        "position-m10-frame",
        &render(&snap, &FrameOptions::default(), View::Frame, FRAME),
    );
    let no_reached = FrameOptions {
        show_reached: false,
        ..Default::default()
    };
    assert_caught(
        "position-m10-frame",
        &render(&snap, &no_reached, View::Frame, FRAME),
    );
}

#[test]
fn humanoid_joint_usage() {
    if drivers::no_adapter() {
        return;
    }
    let snap = humanoid();
    // The default for 15 joints.
    let usage = FrameOptions::default();
    assert_matches(
        "humanoid-joint-usage",
        &render(&snap, &usage, View::JointSpace, VIEW),
    );
    // R_SHOULDER_P's bar, NECK_Y's home tick, every whisker.
    for changed in [
        moved_estimate(&snap, 5, 0.3),
        moved_home(&snap, 4, 0.3),
        without_samples(&snap),
    ] {
        assert_caught(
            "humanoid-joint-usage",
            &render(&changed, &usage, View::JointSpace, VIEW),
        );
    }
}

#[test]
fn humanoid_joint_pair() {
    if drivers::no_adapter() {
        return;
    }
    let snap = humanoid();
    // R_SHOULDER_P against R_ELBOW_P, in a box fitted to them.
    let pair = FrameOptions {
        joint_view: JointView::Pair([5, 8]),
        ..Default::default()
    };
    assert_matches(
        "humanoid-joint-pair",
        &render(&snap, &pair, View::JointSpace, VIEW),
    );
    assert_caught(
        "humanoid-joint-pair",
        &render(&without_samples(&snap), &pair, View::JointSpace, VIEW),
    );
    let other = FrameOptions {
        joint_view: JointView::Pair([5, 6]),
        ..Default::default()
    };
    assert_caught(
        "humanoid-joint-pair",
        &render(&snap, &other, View::JointSpace, VIEW),
    );
}

#[test]
fn position_joint_usage_m10() {
    if drivers::no_adapter() {
        return;
    }
    let snap = position_m10();
    let usage = FrameOptions::default();
    assert_matches(
        "position-m10-joint-usage",
        &render(&snap, &usage, View::JointSpace, VIEW),
    );
    // q4's bar, q7's home tick, every whisker.
    for changed in [
        moved_estimate(&snap, 3, 0.3),
        moved_home(&snap, 6, 0.4),
        without_samples(&snap),
    ] {
        assert_caught(
            "position-m10-joint-usage",
            &render(&changed, &usage, View::JointSpace, VIEW),
        );
    }
}

/// The humanoid of Fig. 10 after 40 epochs, expanding: the reached lattice is smaller
/// than X* and inside it.
fn humanoid_40() -> Snapshot {
    snapshot("fig10-humanoid", &[], 40)
}

fn with_camera(angle: CameraAngle) -> FrameOptions {
    FrameOptions {
        camera: CameraChoice::Framed(angle),
        ..Default::default()
    }
}

#[test]
fn humanoid_workspace_3d_front_and_oblique() {
    if drivers::no_adapter() {
        return;
    }
    let snap = humanoid_40();
    let front = with_camera(CameraAngle::FRONT);
    assert_matches(
        "humanoid-workspace-front",
        &render(&snap, &front, View::Workspace, VIEW),
    );
    let oblique = FrameOptions::default();
    assert_matches(
        "humanoid-workspace-oblique",
        &render(&snap, &oblique, View::Workspace, VIEW),
    );
    for (name, base) in [
        ("humanoid-workspace-front", &front),
        ("humanoid-workspace-oblique", &oblique),
    ] {
        let without_robot = FrameOptions {
            show_arm: false,
            ..base.clone()
        };
        assert_caught(name, &render(&snap, &without_robot, View::Workspace, VIEW));
        let without_reached = FrameOptions {
            show_reached: false,
            ..base.clone()
        };
        assert_caught(
            name,
            &render(&snap, &without_reached, View::Workspace, VIEW),
        );
    }
    // The camera moved by a few degrees, or closer.
    let turned = with_camera(CameraAngle {
        azimuth_deg: CameraAngle::FRONT.azimuth_deg + 8.0,
        ..CameraAngle::FRONT
    });
    assert_caught(
        "humanoid-workspace-front",
        &render(&snap, &turned, View::Workspace, VIEW),
    );
    let view =
        egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(VIEW.0 as f32, VIEW.1 as f32));
    let mut closer = babble::render::views::workspace3d::camera_for(&snap, &oblique, view);
    closer.zoom(1.15);
    let closer = FrameOptions {
        camera: CameraChoice::Fixed(closer),
        ..Default::default()
    };
    assert_caught(
        "humanoid-workspace-oblique",
        &render(&snap, &closer, View::Workspace, VIEW),
    );
}

#[test]
fn humanoid_frame_3d() {
    if drivers::no_adapter() {
        return;
    }
    let snap = humanoid_40();
    assert_matches(
        "humanoid-frame",
        &render(&snap, &FrameOptions::default(), View::Frame, FRAME),
    );
    let without_robot = FrameOptions {
        show_arm: false,
        ..Default::default()
    };
    assert_caught(
        "humanoid-frame",
        &render(&snap, &without_robot, View::Frame, FRAME),
    );
}

fn with_legend() -> FrameOptions {
    FrameOptions {
        show_legend: true,
        ..Default::default()
    }
}

/// The window's default: each view's legend and the field's colour bar.
#[test]
fn height_frame_with_legends() {
    if drivers::no_adapter() {
        return;
    }
    let snap = height_150();
    assert_matches(
        "height-frame-legend",
        &render(&snap, &with_legend(), View::Frame, FRAME),
    );
    assert_caught(
        "height-frame-legend",
        &render(&snap, &FrameOptions::default(), View::Frame, FRAME),
    );
}

/// Presentation mode (keys P and 1): the header over the 3-D workspace alone, with its legend.
#[test]
fn presentation_of_the_humanoid_workspace() {
    if drivers::no_adapter() {
        return;
    }
    let snap = humanoid_40();
    let name = "presentation-humanoid-workspace";
    assert_matches(
        name,
        &render_arranged(&snap, &with_legend(), Some(View::Workspace)),
    );
    assert_caught(name, &render_arranged(&snap, &with_legend(), None));
    assert_caught(
        name,
        &render_arranged(&snap, &FrameOptions::default(), Some(View::Workspace)),
    );
}
