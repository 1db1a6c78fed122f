//! The window's views as a room sees them: the error axis, ghosts only of comparable runs,
//! the projector scale, and the small things (driven through egui_kittest).

use std::time::{Duration, Instant};

use babble::app::learner_thread::Published;
use babble::app::pace::Speed;
use babble::app::{BabbleApp, WindowOptions};
use babble::experiment::ConfigSource;
use babble::render::views::error_axis::ErrorScale;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

fn window(preset: &str, sets: &[&str]) -> Harness<'static, BabbleApp> {
    window_sized(preset, sets, [1280.0, 800.0])
}

/// A window `size` points large (tall enough, the whole panel is on screen for the pointer).
fn window_sized(preset: &str, sets: &[&str], size: [f32; 2]) -> Harness<'static, BabbleApp> {
    let config = ConfigSource::preset(preset, sets).load().expect("preset");
    let options = WindowOptions {
        speed: Speed::Max,
        ..Default::default()
    };
    let app = BabbleApp::new(config, options, |_| {});
    Harness::builder()
        .with_size(size)
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app)
}

/// Steps the UI until `done` holds for what the learner published, or gives up after 10 s.
fn wait_for(harness: &mut Harness<'_, BabbleApp>, done: impl Fn(&Published) -> bool) -> Published {
    let start = Instant::now();
    loop {
        harness.step();
        let latest = harness.state().latest();
        if done(&latest) || start.elapsed() > Duration::from_secs(10) {
            return latest;
        }
        std::thread::sleep(Duration::from_millis(10));
    }
}

/// A few frames, with time for the learner to take any settings they sent.
fn a_few_frames(harness: &mut Harness<'_, BabbleApp>) {
    for _ in 0..5 {
        harness.step();
        std::thread::sleep(Duration::from_millis(20));
    }
    harness.step();
}

#[test]
fn the_error_axis_is_logarithmic_at_first_and_the_panel_makes_it_linear() {
    let mut harness = window("fig7-height", &[]);
    a_few_frames(&mut harness);
    let scale = |h: &Harness<'_, BabbleApp>| h.state().frame_options().error_scale;
    assert_eq!(scale(&harness), ErrorScale::Log, "log by default");
    harness.get_by_label("log error axis (off: linear)").click();
    harness.step();
    assert_eq!(scale(&harness), ErrorScale::Linear);
}

#[test]
fn after_a_new_task_the_old_runs_curve_is_not_drawn_on_the_new_axes() {
    let mut harness = window_sized("fig7-height", &[], [1280.0, 1600.0]);
    wait_for(&mut harness, |p| p.snapshot.epoch > 20);
    harness
        .get_by_role_and_label(egui::accesskit::Role::ComboBox, "task")
        .click();
    harness.step();
    harness.step();
    harness.get_by_label("position").click();
    // The popup closes over the next frames; until then it takes the next click.
    for _ in 0..3 {
        harness.step();
    }
    harness.get_by_label("Restart with them").click_accesskit();
    wait_for(&mut harness, |p| {
        p.config.task == babble::engine::Task::Position && p.snapshot.epoch > 2
    });
    a_few_frames(&mut harness);
    let options = harness.state().frame_options();
    assert!(
        options.ghost_curve.is_none(),
        "the height run's curve is drawn under the position task's"
    );
}

/// The size on screen, pixels, of the views' tick labels.
fn tick_px(harness: &Harness<'_, BabbleApp>) -> f32 {
    babble::render::plot::TICK_PT * harness.ctx.pixels_per_point()
}

#[test]
fn ticks_are_readable_at_first_and_b_scales_text_for_a_room() {
    let mut harness = window("fig7-height", &[]);
    a_few_frames(&mut harness);
    assert!(tick_px(&harness) >= 12.0, "{} px", tick_px(&harness));
    let before = tick_px(&harness);
    harness.key_press(egui::Key::B);
    a_few_frames(&mut harness);
    assert!(
        tick_px(&harness) >= 1.2 * before,
        "B took the ticks from {before} to {} px",
        tick_px(&harness)
    );
    // The panel keeps its share of the window.
    let panel = harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "scale (B)")
        .rect();
    assert!(panel.right() <= 0.35 * harness.ctx.content_rect().width() + 1.0);
    // The last step goes back to where it started.
    for _ in 0..3 {
        harness.key_press(egui::Key::B);
        harness.step();
    }
    a_few_frames(&mut harness);
    assert_eq!(tick_px(&harness), before);
}

#[test]
fn an_exports_confirmation_shows_next_to_its_button() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut harness = window_sized("fig7-height", &[], [1280.0, 1600.0]);
    a_few_frames(&mut harness);
    harness
        .get_by_label("export folder")
        .set_text_value_accesskit(dir.path().to_str().expect("utf-8"));
    harness.step();
    harness.get_by_label("Curves (CSV)").click_accesskit();
    harness.step();
    harness.step();
    let button = harness.get_by_label("Curves (CSV)").rect();
    let said = harness.get_by_label_contains("saved").rect();
    assert!(
        said.top() >= button.bottom() && said.top() - button.bottom() < 40.0,
        "the confirmation at {said:?}, the button at {button:?}"
    );
}

#[test]
fn the_key_help_lists_the_mouse_gestures_and_the_room_scale() {
    let mut harness = window("fig7-height", &[]);
    a_few_frames(&mut harness);
    harness.key_press(egui::Key::H);
    a_few_frames(&mut harness);
    // All of it on a 1280×800 screen.
    let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1280.0, 800.0));
    for (gesture, what) in babble::app::mouse_help::GESTURES {
        assert!(harness.query_by_label(gesture).is_some(), "{gesture}");
        let row = harness.get_by_label(what).rect();
        assert!(screen.contains_rect(row), "{what} at {row:?}");
    }
    let last_key = harness.get_by_label("close this list; clear a probed target");
    assert!(
        screen.contains_rect(last_key.rect()),
        "{:?}",
        last_key.rect()
    );
    assert!(
        harness
            .query_by_label_contains("text and lines for a room")
            .is_some()
    );
}

/// Clicks "Restart with them" once the prompt is up, and waits for the learner to take the
/// new config.
fn restart_with_it(harness: &mut Harness<'_, BabbleApp>, done: impl Fn(&Published) -> bool) {
    for _ in 0..3 {
        harness.step();
    }
    harness.get_by_label("Restart with them").click_accesskit();
    wait_for(harness, |p| done(p) && p.snapshot.epoch > 2);
    a_few_frames(harness);
}

#[test]
fn the_panel_opens_a_robot_file_and_chooses_a_built_in_robot() {
    let mut harness = window_sized("fig7-height", &[], [1280.0, 1600.0]);
    wait_for(&mut harness, |p| p.snapshot.epoch > 5);
    harness
        .get_by_label("robot file")
        .set_text_value_accesskit("tests/robots/arm4.urdf");
    harness.step();
    harness.get_by_label("Open").click_accesskit();
    restart_with_it(&mut harness, |p| p.config.loaded_robot.is_some());
    let latest = harness.state().latest();
    assert!(
        latest.config.robot.ends_with("arm4.urdf"),
        "{}",
        latest.config.robot
    );
    // The robot's own task, as `babble gui --set robot=...` gives it.
    assert_eq!(latest.config.task, babble::engine::Task::Position);
    assert!(
        harness.state().frame_options().ghost_curve.is_none(),
        "another robot's run is no ghost"
    );

    harness
        .get_by_role_and_label(egui::accesskit::Role::ComboBox, "robot")
        .click();
    harness.step();
    harness.step();
    harness.get_by_label("humanoid15").click();
    restart_with_it(&mut harness, |p| p.config.robot == "humanoid15");
    let latest = harness.state().latest();
    assert_eq!(latest.snapshot.params.robot.joints(), 15);

    harness
        .get_by_role_and_label(egui::accesskit::Role::ComboBox, "robot")
        .click();
    harness.step();
    harness.step();
    harness.get_by_label("planar").click();
    restart_with_it(&mut harness, |p| p.config.loaded_robot.is_none());
    assert_eq!(
        harness.state().latest().config.task,
        babble::engine::Task::Height
    );
}

#[test]
fn a_robot_file_that_does_not_load_is_said_why_and_changes_nothing() {
    let mut harness = window_sized("fig7-height", &[], [1280.0, 1600.0]);
    a_few_frames(&mut harness);
    harness
        .get_by_label("robot file")
        .set_text_value_accesskit("tests/robots/no-such.urdf");
    harness.step();
    harness.get_by_label("Open").click_accesskit();
    a_few_frames(&mut harness);
    assert!(harness.query_by_label_contains("Not applied").is_some());
    assert!(harness.query_by_label("Restart with them").is_none());
    assert_eq!(harness.state().latest().config.robot, "planar");
}
