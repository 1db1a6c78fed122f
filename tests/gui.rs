//! The window's controls, driven through egui_kittest (no display, no GPU needed: the harness
//! runs the UI logic; the learner thread is real).

use std::time::{Duration, Instant};

use babble::app::learner_thread::Published;
use babble::app::{BabbleApp, WindowOptions};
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
    BabbleApp::new(config, WindowOptions::default(), |_| {})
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

#[test]
fn compare_mode_runs_a_second_learner_with_the_same_seed() {
    let mut harness = Harness::new_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app());
    harness.step();
    assert!(harness.state().compared().is_none());
    harness
        .get_by_label("run a second learner beside this one (same seed)")
        .click_accesskit();
    harness.step();
    let start = Instant::now();
    let second = loop {
        harness.step();
        if let Some(p) = harness.state().compared().filter(|p| p.snapshot.epoch > 50) {
            break p;
        }
        assert!(
            start.elapsed() < Duration::from_secs(10),
            "the second learner runs"
        );
        std::thread::sleep(Duration::from_millis(10));
    };
    let first = harness.state().latest();
    assert_eq!(second.config.seed, first.config.seed);
    assert_eq!(
        second.config.strategy,
        babble::engine::Strategy::Motor,
        "default comparison: motor babbling"
    );
    assert_eq!(first.config.strategy, babble::engine::Strategy::Goal);
}
