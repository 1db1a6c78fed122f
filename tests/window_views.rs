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
    let config = ConfigSource::preset(preset, sets).load().expect("preset");
    let options = WindowOptions {
        speed: Speed::Max,
        ..Default::default()
    };
    let app = BabbleApp::new(config, options, |_| {});
    Harness::builder()
        .with_size([1280.0, 800.0])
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
