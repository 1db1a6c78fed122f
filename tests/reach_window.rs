//! The window's Reach mode, driven through egui_kittest: on a trained model, a click or a drag
//! in the workspace places x* and the robot drawn at g(x*) arrives there; in 3-D, Page Up and
//! Page Down move x* in depth; T turns the mode on and off; an exported model file opens on
//! the same model, in reach mode.

use std::time::Duration;

use babble::app::learner_thread::Command;
use babble::app::model_start::session_of_model;
use babble::app::{BabbleApp, WindowOptions};
use babble::engine::Snapshot;
use babble::experiment::ConfigSource;
use babble::experiment::record::RecordedTrial;
use babble::experiment::session::Session;
use babble::ik::IkModel;
use babble::render::views::reach_marks::Reach;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

/// A window on `preset` trained for `epochs`, opened paused (in reach mode if `reach`).
fn trained_window(preset: &str, epochs: u64, reach: bool) -> Harness<'static, BabbleApp> {
    let config = ConfigSource::preset(preset, &[]).load().expect("preset");
    let mut trial = RecordedTrial::new(&config, 0);
    trial.advance_to(epochs);
    trial.record_now();
    let options = WindowOptions {
        session: Some(Session::of(&config, &trial)),
        paused: true,
        reach,
        ..WindowOptions::default()
    };
    let app = BabbleApp::new(config, options, |_| {});
    let mut harness = Harness::builder()
        .with_size([1280.0, 800.0])
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    for _ in 0..4 {
        harness.step();
        std::thread::sleep(Duration::from_millis(20));
    }
    harness
}

/// What the frame draws for the reach target: g(x*), where it arrived, the error.
fn drawn_reach(harness: &Harness<'_, BabbleApp>) -> (Snapshot, Reach) {
    let snap = (*harness.state().latest().snapshot).clone();
    let request = harness
        .state()
        .frame_options()
        .reach
        .clone()
        .expect("reach mode draws a reach");
    let reach = Reach::of(&snap, &request);
    (snap, reach)
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<f64>()
        .sqrt()
}

#[test]
fn on_a_trained_model_a_click_or_drag_moves_the_drawn_arm_to_the_target() {
    let mut harness = trained_window("fig8-position", 20_000, true);
    let latest = harness.state().latest();
    assert!(!latest.running, "a model to look at opens paused");
    assert_eq!(latest.snapshot.epoch, 20_000);
    let bounds = latest.snapshot.params.targets.bounds();
    let inside = |share: [f64; 2]| -> Vec<f64> {
        (0..2)
            .map(|k| bounds[k].0 + share[k] * (bounds[k].1 - bounds[k].0))
            .collect()
    };
    let (first, second) = (inside([0.3, 0.35]), inside([0.75, 0.7]));
    let plot = harness
        .state()
        .workspace_plot_2d()
        .expect("a 2-D workspace");
    let screen = |t: &[f64]| plot.to_screen(t[0], t[1]);
    // One point on screen, in metres: how near a placed target is to the point asked for.
    let m_per_pt = 1.0 / f64::from(plot.to_screen(1.0, 0.0).x - plot.to_screen(0.0, 0.0).x);

    harness.hover_at(screen(&first));
    harness.drag_at(screen(&first));
    harness.step();
    harness.drop_at(screen(&first));
    harness.step();
    harness.step();
    let placed = harness
        .state()
        .reach_target()
        .expect("in reach mode")
        .to_vec();
    assert!(
        distance(&placed, &first) < 1.5 * m_per_pt,
        "a click places x* under the pointer: {placed:?}, asked {first:?}"
    );
    let (_, at_first) = drawn_reach(&harness);
    assert_eq!(at_first.target, placed, "and the frame reaches for it");
    assert!(
        at_first.commanded.error_m < 0.03,
        "the trained arm arrives within 3 cm: {} m",
        at_first.commanded.error_m
    );

    // A drag carries x*, and the arm follows it.
    let (from, to) = (screen(&first), screen(&second));
    harness.hover_at(from);
    harness.drag_at(from);
    harness.step();
    for k in 1..=5 {
        harness.hover_at(from + (to - from) * (k as f32 / 5.0));
        harness.step();
    }
    harness.drop_at(to);
    harness.step();
    harness.step();
    let dragged = harness
        .state()
        .reach_target()
        .expect("in reach mode")
        .to_vec();
    assert!(
        distance(&dragged, &second) < 1.5 * m_per_pt,
        "the drag left x* where it ended: {dragged:?}, asked {second:?}"
    );
    let (_, at_second) = drawn_reach(&harness);
    assert!(at_second.commanded.error_m < 0.03, "{at_second:?}");
    let moved = distance(
        &at_second.commanded.arrived_m[..2],
        &at_first.commanded.arrived_m[..2],
    );
    let asked = distance(&second, &first);
    assert!(
        (moved - asked).abs() < 0.05,
        "the effector moved {moved} m with a target moved {asked} m"
    );
    assert_ne!(at_second.commanded.posture, at_first.commanded.posture);
    assert!(
        harness.query_by_label_contains("g(x*) arrives").is_some(),
        "the panel says how far the arm is from x*"
    );
    eprintln!(
        "reach: {:.3} mm at {first:?}, {:.3} mm at {second:?}",
        1000.0 * at_first.commanded.error_m,
        1000.0 * at_second.commanded.error_m
    );

    // T leaves reach mode; the frame draws no reach.
    harness.key_press(egui::Key::T);
    harness.step();
    harness.step();
    assert!(harness.state().reach_target().is_none());
    assert!(harness.state().frame_options().reach.is_none());
}

#[test]
fn t_starts_reaching_and_page_keys_move_the_target_in_depth_in_3d() {
    let mut harness = trained_window("fig10-humanoid", 10, false);
    assert!(harness.state().frame_options().reach.is_none());
    harness.key_press(egui::Key::T);
    for _ in 0..3 {
        harness.step();
    }
    let start = harness
        .state()
        .reach_target()
        .expect("T turns it on")
        .to_vec();
    assert_eq!(start.len(), 3);
    harness.key_press(egui::Key::PageUp);
    harness.step();
    harness.step();
    let away = harness.state().reach_target().expect("on").to_vec();
    let step = distance(&away, &start);
    assert!(step > 1e-3, "Page Up moved x*: {start:?} → {away:?}");
    harness.key_press(egui::Key::PageDown);
    harness.step();
    harness.step();
    let back = harness.state().reach_target().expect("on").to_vec();
    assert!(
        distance(&back, &start) < 1e-3 * step.max(1e-3) + 1e-9,
        "Page Down brought it back: {start:?} → {back:?}"
    );
}

/// Export model writes a model file that `babble gui --model` opens on: the same config, the
/// model restored (g(x*) as the file solves it), paused, in reach mode.
#[test]
fn an_exported_model_opens_in_reach_mode_with_the_same_postures() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut harness = trained_window("fig8-position", 2_000, false);
    harness
        .get_by_label("export folder")
        .set_text_value_accesskit(dir.path().to_str().expect("utf-8"));
    harness.step();
    harness.get_by_label("Export model").click_accesskit();
    harness.step();
    let path = dir.path().join("babble-model-epoch-2000.json");
    assert!(
        harness.query_by_label_contains("saved").is_some() && path.exists(),
        "Export model saved {}",
        path.display()
    );
    let exported = harness.state().latest();

    let model = IkModel::load(&path).expect("the exported model loads");
    let session = session_of_model(&model, "the model").expect("a learner holds it");
    assert_eq!(session.config, exported.config);
    let options = WindowOptions {
        session: Some(session),
        paused: true,
        reach: true,
        ..WindowOptions::default()
    };
    let app = BabbleApp::new(exported.config.clone(), options, |_| {});
    let mut opened = Harness::builder()
        .with_size([1280.0, 800.0])
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    for _ in 0..3 {
        opened.step();
    }
    let latest = opened.state().latest();
    assert!(!latest.running);
    assert_eq!(latest.snapshot.epoch, 2_000);
    assert_eq!(latest.snapshot.model, exported.snapshot.model);
    let (snap, reach) = drawn_reach(&opened);
    // The posture drawn is the file's g(x*), in its physical units.
    let mut q = vec![0.0; model.joints()];
    model.solve(&reach.target, &mut q);
    let drawn = snap.posture(&reach.target);
    assert!(
        distance(&q, &drawn) < 1e-9,
        "the window draws the file's g(x*): {q:?} vs {drawn:?}"
    );
}

/// Ticking refine draws the posture damped least squares reach from g(x*), nearer x*.
#[test]
fn the_refine_box_adds_a_refined_posture_that_lands_on_the_target() {
    let mut harness = trained_window("fig8-position", 2_000, true);
    let (_, plain) = drawn_reach(&harness);
    assert!(plain.refined.is_none(), "not refined unless asked");
    harness
        .get_by_label("refine: damped least squares from g(x*)")
        .click_accesskit();
    harness.step();
    harness.step();
    let (_, reach) = drawn_reach(&harness);
    let refined = reach.refined.as_ref().expect("refine ticked");
    assert!(
        refined.error_m < 1e-4 && refined.error_m < reach.commanded.error_m,
        "refined {} m, g(x*) {} m",
        refined.error_m,
        reach.commanded.error_m
    );
    assert!(
        harness.query_by_label_contains("; refined").is_some(),
        "the panel gives the refined error too"
    );
}

/// While the learner runs, the reach follows the model: the same x*, reached better later.
#[test]
fn the_reach_follows_the_model_as_it_learns() {
    let config = ConfigSource::preset("fig7-height", &[])
        .load()
        .expect("preset");
    let options = WindowOptions {
        speed: babble::app::pace::Speed::Max,
        paused: true,
        reach: true,
        ..WindowOptions::default()
    };
    let app = BabbleApp::new(config, options, |_| {});
    let mut harness = Harness::builder()
        .with_size([1280.0, 800.0])
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    harness.step();
    let (early, at_start) = drawn_reach(&harness);
    assert_eq!(early.epoch, 0, "paused at the start");
    harness.state().send(Command::Run);
    let started = std::time::Instant::now();
    while harness.state().latest().snapshot.epoch < 3_000 && started.elapsed().as_secs() < 60 {
        harness.step();
        std::thread::sleep(Duration::from_millis(20));
    }
    let (late, later) = drawn_reach(&harness);
    assert!(late.epoch >= 3_000, "the learner ran: epoch {}", late.epoch);
    assert_eq!(later.target, at_start.target, "the same target");
    assert!(
        later.commanded.error_m < 0.02 && later.commanded.error_m < at_start.commanded.error_m,
        "epoch {}: {} m, epoch {}: {} m",
        early.epoch,
        at_start.commanded.error_m,
        late.epoch,
        later.commanded.error_m
    );
}

/// In 3-D a drag that starts on x* carries it across the screen, and the camera stays.
#[test]
fn a_drag_from_the_target_moves_it_in_3d_and_leaves_the_camera() {
    let mut harness = trained_window("fig10-humanoid", 10, true);
    let camera_before = harness.state().camera();
    let (scene, camera) = harness
        .state()
        .workspace_scene_3d()
        .expect("a 3-D workspace");
    let (_, reach) = drawn_reach(&harness);
    let from = camera.project(reach.goal_m, scene).expect("x* in view");
    let to = from + egui::vec2(40.0, -30.0);
    harness.hover_at(from);
    harness.drag_at(from);
    harness.step();
    for k in 1..=4 {
        harness.hover_at(from + (to - from) * (k as f32 / 4.0));
        harness.step();
    }
    harness.drop_at(to);
    harness.step();
    harness.step();
    let (_, moved) = drawn_reach(&harness);
    let now = camera.project(moved.goal_m, scene).expect("x* in view");
    assert!(
        (now - to).length() < 2.0,
        "x* follows the pointer: drawn at {now:?}, dragged to {to:?}"
    );
    assert_eq!(harness.state().camera(), camera_before, "the camera stayed");
}
