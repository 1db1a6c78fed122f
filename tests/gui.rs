//! The window's controls, driven through egui_kittest (no display, no GPU needed: the harness
//! runs the UI logic; the learner thread is real).

use std::time::{Duration, Instant};

use babble::app::learner_thread::Published;
use babble::app::{AutoExit, BabbleApp};
use babble::experiment::ConfigSource;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

fn app() -> BabbleApp {
    let config = ConfigSource {
        preset: Some("fig7-height".into()),
        ..Default::default()
    }
    .load()
    .expect("preset");
    BabbleApp::new(config, AutoExit::default(), || {})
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

#[test]
fn moving_the_r_slider_reaches_the_learner() {
    let mut harness = Harness::new_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app());
    harness.step();
    harness
        .get_by_role_and_label(Role::Slider, "R (rad)")
        .set_value_accesskit(0.55);
    let latest = wait_for(&mut harness, |p| (p.config.range_rad - 0.55).abs() < 1e-9);
    assert!(
        (latest.config.range_rad - 0.55).abs() < 1e-9,
        "the learner has R = {}",
        latest.config.range_rad
    );
    assert!(
        (latest.snapshot.params.range_rad - 0.55).abs() < 1e-9,
        "and learns with it"
    );
}

#[test]
fn pause_then_step_advances_exactly_one_epoch() {
    let mut harness = Harness::new_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app());
    harness.step();
    harness.get_by_label("Pause").click();
    let paused = wait_for(&mut harness, |p| !p.running);
    assert!(!paused.running, "pause takes effect");
    // Nothing moves while paused.
    std::thread::sleep(Duration::from_millis(200));
    let before = wait_for(&mut harness, |_| true).snapshot.epoch;
    std::thread::sleep(Duration::from_millis(200));
    assert_eq!(wait_for(&mut harness, |_| true).snapshot.epoch, before);
    harness.get_by_label("Step").click();
    let stepped = wait_for(&mut harness, |p| p.snapshot.epoch > before);
    assert_eq!(stepped.snapshot.epoch, before + 1);
    std::thread::sleep(Duration::from_millis(300));
    assert_eq!(
        wait_for(&mut harness, |_| true).snapshot.epoch,
        before + 1,
        "exactly one"
    );
}
