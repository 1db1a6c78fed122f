//! The window learning online, driven through egui_kittest: a step is one sample and the frame
//! gets its movement's marks; the panel switches learning and shows the online keys; compare
//! mode keeps an online learner and a batch one on one axis of samples; a saved online learner
//! opens where it was and goes on as it would have.

use std::time::{Duration, Instant};

use babble::app::compare::Variant;
use babble::app::learner_thread::{Command, Published, Speed};
use babble::app::{BabbleApp, WindowOptions};
use babble::engine::learn::online::online_marks::MovementMarks;
use babble::experiment::learning::Learning;
use babble::experiment::session::Session;
use babble::experiment::stepped_trial::{SteppedTrial, TrialState};
use babble::experiment::{Config, ConfigSource};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

fn load(preset: &str, sets: &[&str]) -> Config {
    ConfigSource::preset(preset, sets).load().expect("valid")
}

fn window(config: Config, options: WindowOptions) -> Harness<'static, BabbleApp> {
    let app = BabbleApp::new(config, options, |_| {});
    // Tall enough that the whole panel is on screen, so the pointer reaches every control.
    Harness::builder()
        .with_size([1280.0, 1600.0])
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app)
}

fn paused() -> WindowOptions {
    WindowOptions {
        paused: true,
        ..WindowOptions::default()
    }
}

/// Steps the UI until `done` holds for what the learner published, or gives up after 20 s.
fn wait_for(harness: &mut Harness<'_, BabbleApp>, done: impl Fn(&Published) -> bool) -> Published {
    let start = Instant::now();
    loop {
        harness.step();
        let latest = harness.state().latest();
        if done(&latest) || start.elapsed() > Duration::from_secs(20) {
            return latest;
        }
        std::thread::sleep(Duration::from_millis(10));
    }
}

#[test]
fn a_step_learns_one_sample_and_the_frame_gets_its_movement() {
    let config = load("fig8-position", &["learning=online"]);
    let mut harness = window(config, paused());
    harness.step();
    for _ in 0..3 {
        harness.state().send(Command::Step);
    }
    let p = wait_for(&mut harness, |p| p.snapshot.epoch == 3);
    assert_eq!(p.snapshot.epoch, 3, "three steps, three samples");
    assert_eq!(p.snapshot.samples_per_step, 1);
    let marks = p.snapshot.online.as_ref().expect("online marks");
    assert!(
        matches!(marks.movement, MovementMarks::ToGoal { done: 3, .. }),
        "{:?}",
        marks.movement
    );
    assert_eq!(marks.trail.len(), 3, "the trail of the samples so far");
    assert!(matches!(&*p.state, TrialState::Online(s) if s.samples == 3));
    // The status strip says where the movement is, in samples (drawn from that publication).
    harness.step();
    assert!(harness.query_by_label("sample 3 · paused").is_some());
    assert!(
        harness
            .query_by_label_contains("to a goal · step 3 of 25")
            .is_some()
    );
}

#[test]
fn running_online_grows_the_map_and_its_curve_counts_samples() {
    let config = load("fig8-position", &["learning=online"]);
    let options = WindowOptions {
        speed: Speed::Max,
        ..WindowOptions::default()
    };
    let mut harness = window(config, options);
    let p = wait_for(&mut harness, |p| p.snapshot.epoch > 3000);
    let snap = &p.snapshot;
    let map = snap.model.llm().expect("a local linear map");
    assert!(map.prototypes() > 5, "{} prototypes", map.prototypes());
    let samples: Vec<u64> = snap.history.iter().map(|(t, _)| *t).collect();
    assert_eq!(
        &samples[..4],
        &[0, 1, 2, 3],
        "evaluated sample by sample at first"
    );
    assert!(
        samples.len() < 400,
        "then ever more sparsely: {}",
        samples.len()
    );
    let first = snap.history[0].1.mean_m;
    let last = snap.history.last().expect("points").1.mean_m;
    assert!(last < 0.8 * first, "it learns: {first} m to {last} m");
}

#[test]
fn the_panel_switches_learning_and_shows_the_online_keys() {
    let mut harness = window(load("fig7-height", &[]), paused());
    harness.step();
    assert!(harness.query_by_label("σ exploration walk").is_none());
    harness
        .get_by_role_and_label(Role::ComboBox, "learning")
        .click();
    harness.step();
    harness.step();
    harness.get_by_label("online (sample by sample)").click();
    for _ in 0..3 {
        harness.step();
    }
    harness.get_by_label("Restart with them").click();
    let p = wait_for(&mut harness, |p| p.config.learning == Learning::Online);
    assert_eq!(p.config.learning, Learning::Online);
    assert!(p.snapshot.online.is_some() && p.snapshot.epoch == 0);
    for label in [
        "σ exploration walk",
        "map radius (m)",
        "S samples a movement",
        "chance of going home",
    ] {
        assert!(
            harness
                .query_by_role_and_label(Role::Slider, label)
                .is_some(),
            "{label}"
        );
    }
    assert!(harness.query_by_label("V").is_none(), "batch's V is gone");
    // A slider of an online key restarts the learner with it.
    harness
        .get_by_role_and_label(Role::Slider, "S samples a movement")
        .set_value_accesskit(10.0);
    for _ in 0..3 {
        harness.step();
    }
    harness.get_by_label("Restart with them").click();
    let p = wait_for(&mut harness, |p| p.config.movement_steps == Some(10));
    assert_eq!(
        p.snapshot.online.as_ref().map(|m| m.movement_steps),
        Some(10)
    );
}

#[test]
fn compare_keeps_online_and_batch_learning_on_one_axis_of_samples() {
    let config = load("fig7-height", &["learning=online"]);
    let options = WindowOptions {
        speed: Speed::Max,
        ..WindowOptions::default()
    };
    let second = Variant::OtherLearning.apply(&config);
    let mut harness = window(config, options);
    harness.step();
    harness
        .state()
        .send(Command::Compare(Some(Box::new(second))));
    let p = wait_for(&mut harness, |p| {
        p.compared.as_ref().is_some_and(|c| c.snapshot.epoch >= 3)
    });
    let c = p.compared.as_ref().expect("comparing");
    assert_eq!(c.config.learning, Learning::Batch);
    assert_eq!(p.config.learning, Learning::Online);
    let epoch_samples = c.snapshot.samples_per_step;
    assert_eq!(epoch_samples, c.config.epoch_samples());
    let samples = p.snapshot.epoch;
    assert!(
        c.snapshot.epoch * epoch_samples <= samples
            && samples < (c.snapshot.epoch + 1) * epoch_samples,
        "batch epoch {} of {epoch_samples} samples beside online sample {samples}",
        c.snapshot.epoch
    );
}

#[test]
fn an_online_session_opens_where_it_was_and_goes_on_as_it_would_have() {
    let config = load("fig8-position", &["learning=online"]);
    let mut saved = SteppedTrial::new(&config, 0);
    saved.advance_to(700);
    let mut through = SteppedTrial::new(&config, 0);
    through.advance_to(705);
    let session =
        Session::from_toml(&Session::of(&config, &saved).to_toml(), "s.toml").expect("a session");
    let options = WindowOptions {
        session: Some(session),
        ..paused()
    };
    let mut harness = window(config, options);
    harness.step();
    let p = harness.state().latest();
    assert_eq!(p.snapshot.epoch, 700);
    assert!(p.snapshot.online.is_some());
    for _ in 0..5 {
        harness.state().send(Command::Step);
    }
    let p = wait_for(&mut harness, |p| p.snapshot.epoch == 705);
    assert_eq!(
        *p.state,
        through.state(),
        "the very learner that never stopped"
    );
}

/// Opened from a session at sample 700 at a steady 10 samples/s, the learner goes on from
/// there at once rather than waiting for its schedule to count up to 700 (70 s).
#[test]
fn a_session_goes_on_at_its_speed_from_where_it_was() {
    let config = load("fig8-position", &["learning=online"]);
    let mut saved = SteppedTrial::new(&config, 0);
    saved.advance_to(700);
    let options = WindowOptions {
        session: Some(Session::of(&config, &saved)),
        speed: Speed::EpochsPerSec(10.0),
        ..WindowOptions::default()
    };
    let mut harness = window(config, options);
    let p = wait_for(&mut harness, |p| p.snapshot.epoch >= 703);
    assert!(p.snapshot.epoch >= 703, "at sample {}", p.snapshot.epoch);
}

/// An online run's model file opens in the window as an online learner holding that map, at
/// the samples it was saved at (`babble gui --model`).
#[test]
fn an_online_model_file_opens_as_an_online_learner() {
    use babble::app::model_start::session_of_model;
    use babble::ik::IkModel;

    let config = load(
        "fig8-position",
        &["learning=online", "learning_rate=0.5", "samples=3000"],
    );
    let (_, learned) = babble::experiment::run_trial_keeping_model(&config, 0, &|_| {});
    let model = IkModel::from_learned(&config, &learned, 0, 3000).expect("a model file");
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("online.json");
    model.save(&path).expect("saved");
    let loaded = IkModel::load(&path).expect("loads");
    let session = session_of_model(&loaded, "the model").expect("an online learner holds it");
    assert_eq!(session.config.learning, Learning::Online);
    assert_eq!(session.state.epoch, 3000, "at the samples it was saved at");
    assert_eq!(session.state.parameters, learned.parameters().into_owned());
    assert!(session.online.is_some(), "the learner's motion, from home");
    let mut window = window(
        session.config.clone(),
        WindowOptions {
            session: Some(session),
            paused: true,
            ..WindowOptions::default()
        },
    );
    for _ in 0..3 {
        window.step();
    }
    let latest = window.state().latest();
    assert_eq!(latest.snapshot.epoch, 3000);
    assert_eq!(
        latest.snapshot.model, learned,
        "the window holds the file's map"
    );
}
