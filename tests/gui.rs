//! The window's controls, driven through egui_kittest (no display, no GPU needed: the harness
//! runs the UI logic; the learner thread is real).

use std::time::{Duration, Instant};

use babble::app::learner_thread::{Command, Published};
use babble::app::pace::{self, Speed};
use babble::app::{BabbleApp, WindowOptions};
use babble::engine::{Task, WeightFactor};
use babble::experiment::{Config, ConfigSource};
use babble::render::scene3d::{Camera, CameraAngle, CameraChoice};
use babble::render::{JointPlot, JointView, View};
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;

const COMPARE_CHECKBOX: &str = babble::app::compare_choice::TURN_ON;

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
    let latest = wait_for(&mut harness, |p| (p.config.range().0 - 0.55).abs() < 1e-9);
    assert!(
        (latest.config.range().0 - 0.55).abs() < 1e-9,
        "the learner has R = {}",
        latest.config.range().0
    );
    assert!(
        (latest.snapshot.params.range - 0.55).abs() < 1e-9,
        "and learns with it"
    );
}

/// Unticking a factor of eq. (11) reaches the learner at its next epoch, keeping its model.
#[test]
fn unticking_a_weight_factor_reaches_the_learner() {
    let mut harness = Harness::new_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app());
    harness.step();
    let before = wait_for(&mut harness, |p| p.snapshot.epoch > 0)
        .snapshot
        .epoch;
    harness
        .get_by_role_and_label(Role::CheckBox, "direction")
        .click();
    let latest = wait_for(&mut harness, |p| {
        !p.snapshot.params.weighting.has(WeightFactor::Direction)
    });
    let weighting = latest.snapshot.params.weighting;
    assert!(
        !weighting.has(WeightFactor::Direction) && weighting.has(WeightFactor::Efficiency),
        "the learner weighs by {weighting:?}"
    );
    assert!(latest.snapshot.epoch >= before, "the same learner goes on");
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
fn compare_asks_before_restarting_keeps_both_learners_in_step_and_off_keeps_this_one() {
    let (app, _) = app_at(Speed::EpochsPerSec(400.0));
    let mut harness = Harness::new_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    let checkbox = COMPARE_CHECKBOX;
    harness.step();
    assert!(harness.state().compared().is_none());
    let before = wait_for(&mut harness, |p| p.snapshot.epoch > 100)
        .snapshot
        .epoch;

    // Asked, not done: this learner goes on until the user agrees.
    harness.get_by_label(checkbox).click_accesskit();
    harness.step();
    assert_eq!(
        harness.state().compare_prompt().map(|c| c.strategy),
        Some(babble::engine::Strategy::Motor),
        "the first quick choice: motor babbling"
    );
    harness.get_by_label("Cancel").click_accesskit();
    harness.step();
    assert!(harness.state().compare_prompt().is_none());
    let after_cancel = harness.state().latest();
    assert!(after_cancel.compared.is_none());
    assert!(
        after_cancel.snapshot.epoch >= before,
        "Cancel resets nothing"
    );

    harness.get_by_label(checkbox).click_accesskit();
    harness.step();
    harness.get_by_label("Start both").click_accesskit();
    harness.step();
    let both = wait_for(&mut harness, |p| {
        p.compared.as_ref().is_some_and(|c| c.snapshot.epoch > 50)
    });
    let compared = both.compared.as_ref().expect("compared");
    assert_eq!(
        compared.snapshot.epoch, both.snapshot.epoch,
        "published together, at the same epoch"
    );
    assert_eq!(compared.config.seed, both.config.seed);
    assert_eq!(
        compared.config.strategy,
        babble::engine::Strategy::Motor,
        "default comparison: motor babbling"
    );
    assert_eq!(both.config.strategy, babble::engine::Strategy::Goal);
    for _ in 0..5 {
        let p = wait_for(&mut harness, |_| true);
        let c = p.compared.as_ref().expect("still comparing");
        assert_eq!(c.snapshot.epoch, p.snapshot.epoch, "in step");
    }
    // A live change reaches both, each with its own difference.
    let mut draft = harness.state().draft().clone();
    *draft.range_mut() = 0.3;
    harness.state_mut().send(Command::Apply(Box::new(draft)));
    let retuned = wait_for(&mut harness, |p| (p.config.range().0 - 0.3).abs() < 1e-12);
    let c = retuned.compared.as_ref().expect("comparing");
    assert!((c.config.range().0 - 0.3).abs() < 1e-12);
    assert_eq!(c.config.strategy, babble::engine::Strategy::Motor);
    harness.step();
    assert!(
        harness.state().compare_prompt().is_none(),
        "the panel's second settings follow the change too: nothing to start again"
    );

    // Off: the compared learner goes, this one carries on from where it was.
    let at = harness.state().latest().snapshot.epoch;
    harness.get_by_label(checkbox).click_accesskit();
    harness.step();
    let alone = wait_for(&mut harness, |p| p.compared.is_none());
    assert!(
        alone.snapshot.epoch >= at,
        "turning compare off resets nothing"
    );
}

/// The panel's settings edit the second learner once asked ("set: second"), with the same
/// controls; Start both restarts both learners with them, and the panel says what differs.
#[test]
fn the_second_learner_is_set_with_the_same_controls_and_both_start_again_with_it() {
    let (app, _) = app_at(Speed::EpochsPerSec(400.0));
    let mut harness = Harness::builder()
        .with_size([1280.0, 1600.0])
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    harness.step();
    harness.get_by_label(COMPARE_CHECKBOX).click_accesskit();
    harness.step();
    harness.get_by_label("Start both").click_accesskit();
    wait_for(&mut harness, |p| p.compared.is_some());
    harness.get_by_label("first").click();
    harness.step();
    harness.get_by_label("second").click();
    harness.step();
    harness
        .get_by_role_and_label(Role::Slider, "V")
        .set_value_accesskit(40.0);
    for _ in 0..3 {
        harness.step();
    }
    assert!(
        harness
            .query_by_label_contains("strategy: goal vs motor, variations: 20 vs 40")
            .is_some(),
        "the panel names what differs"
    );
    assert_eq!(
        harness.state().draft().variations,
        20,
        "the first is as it was"
    );
    harness.get_by_label("Start both").click_accesskit();
    let p = wait_for(&mut harness, |p| {
        p.compared
            .as_ref()
            .is_some_and(|c| c.config.variations == 40 && c.snapshot.epoch > 5)
    });
    let c = p.compared.as_ref().expect("comparing");
    assert_eq!(
        (c.config.variations, c.config.strategy),
        (40, babble::engine::Strategy::Motor)
    );
    assert_eq!((p.config.variations, p.config.seed), (20, c.config.seed));
    assert_eq!(
        c.snapshot.epoch, p.snapshot.epoch,
        "both started again, in step"
    );
}

/// At 1280×800, compare mode draws the two workspaces side by side over one learning curve
/// tall enough to read.
#[test]
fn compare_mode_gives_the_shared_curve_a_readable_height_at_1280_by_800() {
    let options = WindowOptions {
        compare: Some(load(&["strategy=motor"])),
        ..WindowOptions::default()
    };
    let app = BabbleApp::new(load(&[]), options, |_| {});
    let mut harness = Harness::builder()
        .with_size([1280.0, 800.0])
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    wait_for(&mut harness, |p| p.compared.is_some());
    a_few_frames(&mut harness);
    let layout = harness.state().frame_layout().expect("a frame");
    let curve = layout.learning_curve.expect("one learning curve");
    assert!(curve.height() >= 180.0, "{} px tall", curve.height());
    let workspace = match layout.workspace.expect("the first's workspace") {
        babble::render::frame_layout::WorkspaceLayout::Plane { rect, .. } => rect,
        other => panic!("a planar arm: {other:?}"),
    };
    assert!(
        workspace.bottom() <= curve.top(),
        "the workspaces over the curve"
    );
    assert!(
        workspace.width() < 0.55 * curve.width(),
        "two workspaces side by side, the curve across both"
    );
}

const RESTART_PROMPT: &str = "These changes restart the learner.";

fn load(sets: &[&str]) -> Config {
    ConfigSource::preset("fig7-height", sets)
        .load()
        .expect("valid")
}

fn harness_for(config: Config) -> Harness<'static, BabbleApp> {
    let app = BabbleApp::new(config, WindowOptions::default(), |_| {});
    // Tall enough that the whole panel is on screen, so the pointer reaches every control.
    Harness::builder()
        .with_size([1280.0, 1600.0])
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app)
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
fn values_outside_a_sliders_span_are_kept_and_said_to_be() {
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["variations=200", "range_rad=1.5"],
            &[
                "V = 200 lies outside the slider (1 to 100); kept as given",
                "R (rad) = 1.5 lies outside the slider (0 to 1); kept as given",
            ],
        ),
        (&["degree=15"], &[]),
        (&["joints=1"], &[]),
        (&["joints=1000"], &[]),
        (
            &[
                "learning_rate=3",
                "noise_joint_rad=0.5",
                "home_rad=[4.0, -4.0]",
            ],
            &[
                "learning rate = 3 lies outside",
                "joint noise (rad) = 0.5 lies outside",
                "q1 (rad) = 4 lies outside",
                "q2 (rad) = -4 lies outside",
            ],
        ),
        (
            &[
                "task=position",
                "waypoints=80",
                "steps=40",
                "noise_effector_m=0.2",
            ],
            &[
                "K waypoints = 80 lies outside",
                "L steps = 40 lies outside",
                "effector noise (m) = 0.2 lies outside",
            ],
        ),
    ];
    for (sets, notes) in cases {
        let config = load(sets);
        let mut harness = harness_for(config.clone());
        a_few_frames(&mut harness);
        assert_eq!(harness.state().draft(), &config, "the panel keeps {sets:?}");
        assert_eq!(
            harness.state().latest().config,
            config,
            "the learner runs with {sets:?}"
        );
        assert!(
            harness.query_by_label(RESTART_PROMPT).is_none(),
            "no restart asked for with {sets:?}"
        );
        for note in *notes {
            assert!(
                harness.query_by_label_contains(note).is_some(),
                "the panel says `{note}`"
            );
        }
        assert!(
            harness.query_by_label_contains("not shown").is_none(),
            "no joint is left without a slider with {sets:?}"
        );
    }
    // Every joint has its slider, in a list that scrolls; the first rows are on screen.
    let mut harness = harness_for(load(&["joints=1000"]));
    a_few_frames(&mut harness);
    assert!(harness.query_all_by_label("q1 (rad)").next().is_some());
}

#[test]
fn discard_dismisses_a_restart_prompt() {
    // P and V outside their sliders' spans: nothing may pull them back after Discard.
    let config = load(&["degree=15", "variations=200"]);
    let mut harness = harness_for(config.clone());
    a_few_frames(&mut harness);
    assert!(
        harness.query_by_label(RESTART_PROMPT).is_none(),
        "nothing asked"
    );
    harness
        .get_by_role_and_label(Role::Slider, "P (degree)")
        .set_value_accesskit(5.0);
    harness.step();
    assert_eq!(harness.state().draft().degree, 5);
    assert!(
        harness.query_by_label(RESTART_PROMPT).is_some(),
        "P restarts"
    );
    harness.get_by_label("Discard").click();
    a_few_frames(&mut harness);
    assert!(
        harness.query_by_label(RESTART_PROMPT).is_none(),
        "dismissed"
    );
    assert_eq!(harness.state().draft(), &config);
    assert_eq!(harness.state().latest().config, config);
}

#[test]
fn an_edit_the_config_refuses_is_undone_and_said_why() {
    let config = load(&[]);
    let mut harness = harness_for(config.clone());
    harness.step();
    harness
        .get_by_role_and_label(Role::Slider, "V")
        .set_value_accesskit(0.0);
    a_few_frames(&mut harness);
    assert_eq!(harness.state().draft(), &config);
    assert!(
        harness
            .query_by_label_contains("Not applied: key `variations`: must be between 1 and")
            .is_some()
    );
    assert_eq!(harness.state().latest().config.variations, 20);
}

#[test]
fn a_seed_above_2_to_the_53_is_shown_and_applied_exactly() {
    let config = load(&["seed=9223372036854775807"]);
    let mut harness = harness_for(config.clone());
    a_few_frames(&mut harness);
    assert_eq!(
        harness.get_by_label("seed").value().as_deref(),
        Some("9223372036854775807")
    );
    assert!(harness.query_by_label(RESTART_PROMPT).is_none());
    assert_eq!(harness.state().latest().config.seed, i64::MAX as u64);
    let seed = (1u64 << 53) + 1;
    harness
        .get_by_label("seed")
        .set_text_value_accesskit(&seed.to_string());
    harness.step();
    assert_eq!(harness.state().draft().seed, seed);
    harness.get_by_label("Restart with them").click_accesskit();
    let latest = wait_for(&mut harness, |p| p.config.seed == seed);
    assert_eq!(latest.config.seed, seed);
    assert_eq!(
        harness.get_by_label("seed").value().as_deref(),
        Some(seed.to_string().as_str())
    );
}

#[test]
fn a_new_task_keeps_the_keys_that_were_set() {
    let config = load(&[
        "path_steps=40",
        "eval_every=7",
        "waypoints=9",
        "variations=30",
    ]);
    let mut harness = harness_for(config);
    harness.step();
    harness
        .get_by_role_and_label(Role::ComboBox, "task")
        .click();
    harness.step();
    harness.step();
    harness.get_by_label("position").click();
    // The popup closes over the next frames; until then it takes the next click.
    for _ in 0..3 {
        harness.step();
    }
    assert!(harness.query_by_label(RESTART_PROMPT).is_some());
    harness.get_by_label("Restart with them").click();
    let latest = wait_for(&mut harness, |p| p.config.task == Task::Position);
    let c = latest.config;
    assert_eq!(c.task, Task::Position);
    assert_eq!(
        (c.path_steps, c.eval_every, c.waypoints, c.variations),
        (40, 7, 9, 30)
    );
    assert_eq!(c.home_rad.as_ref().map(Vec::len), Some(c.joints));
}

#[test]
fn the_joint_pair_picker_changes_the_projection() {
    let config = ConfigSource::preset("fig10-humanoid", &["solver=least-squares"])
        .load()
        .expect("valid");
    let mut harness = harness_for(config);
    a_few_frames(&mut harness);
    let view = |h: &Harness<'_, BabbleApp>| h.state().frame_options().joint_view;
    assert_eq!(view(&harness), JointView::Auto);
    assert_eq!(view(&harness).resolve(15), JointPlot::Usage, "usage first");

    harness.get_by_label("a pair of joints").click();
    harness.step();
    assert_eq!(view(&harness), JointView::Pair([0, 1]));
    let mut choose = |combo: &str, joint: &str| {
        harness.get_by_role_and_label(Role::ComboBox, combo).click();
        harness.step();
        harness.step();
        harness.get_by_label(joint).click();
        // The popup closes over the next frames; until then it takes the next click.
        for _ in 0..3 {
            harness.step();
        }
        harness.state().frame_options().joint_view
    };
    assert_eq!(
        choose("horizontal joint", "R_SHOULDER_P"),
        JointView::Pair([5, 1])
    );
    assert_eq!(
        choose("vertical joint", "R_ELBOW_P"),
        JointView::Pair([5, 8]),
        "another pair"
    );
    assert_eq!(
        choose("vertical joint", "R_SHOULDER_P"),
        JointView::Pair([8, 5]),
        "the horizontal joint picked for the vertical axis swaps them"
    );

    harness.get_by_label("joint usage").click();
    harness.step();
    assert_eq!(view(&harness), JointView::Auto);
}

/// The humanoid's window at its usual size: the workspace is the left half of the frame.
fn humanoid_window() -> Harness<'static, BabbleApp> {
    let config = ConfigSource::preset("fig10-humanoid", &[])
        .load()
        .expect("preset");
    let app = BabbleApp::new(config, WindowOptions::default(), |_| {});
    Harness::builder()
        .with_size([1280.0, 800.0])
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app)
}

/// Turns the wheel by `points` where the pointer is, and lets the frames that follow take it.
fn wheel(harness: &mut Harness<'_, BabbleApp>, points: f32) {
    harness.event(egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: egui::vec2(0.0, points),
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Unknown,
        modifiers: egui::Modifiers::NONE,
    });
    for _ in 0..20 {
        harness.step();
    }
}

/// A point inside the 3-D workspace: right of the panel, in the frame's left half.
const IN_WORKSPACE: egui::Pos2 = egui::pos2(560.0, 420.0);

fn fixed_camera(harness: &Harness<'_, BabbleApp>) -> Camera {
    match harness.state().camera() {
        CameraChoice::Fixed(camera) => camera,
        other => panic!("the camera still follows the framing: {other:?}"),
    }
}

#[test]
fn orbit_and_zoom_move_the_3d_camera_and_keys_pick_named_views() {
    let mut harness = humanoid_window();
    a_few_frames(&mut harness);
    assert_eq!(harness.state().camera(), CameraChoice::default());
    let framed = match CameraChoice::default() {
        CameraChoice::Framed(angle) => angle,
        CameraChoice::Fixed(_) => unreachable!("the default frames the scene"),
    };

    // Drag: orbit.
    harness.hover_at(IN_WORKSPACE);
    harness.drag_at(IN_WORKSPACE);
    harness.step();
    for k in 1..=4 {
        harness.hover_at(IN_WORKSPACE + egui::vec2(20.0 * k as f32, 10.0 * k as f32));
        harness.step();
    }
    harness.drop_at(IN_WORKSPACE + egui::vec2(80.0, 40.0));
    harness.step();
    let orbited = fixed_camera(&harness);
    assert!(
        orbited.azimuth_deg < framed.azimuth_deg - 10.0,
        "a drag to the right turns the camera: {orbited:?}"
    );
    assert!(
        orbited.elevation_deg > framed.elevation_deg + 5.0,
        "{orbited:?}"
    );

    // Wheel: zoom in, about the same point.
    harness.hover_at(IN_WORKSPACE);
    wheel(&mut harness, 200.0);
    let zoomed = fixed_camera(&harness);
    assert!(
        zoomed.distance_m < 0.9 * orbited.distance_m,
        "the wheel brings the camera closer: {} → {}",
        orbited.distance_m,
        zoomed.distance_m
    );
    assert_eq!(zoomed.target_m, orbited.target_m);
    assert_eq!(zoomed.azimuth_deg, orbited.azimuth_deg);

    // The camera belongs to the window: a restart of the learner keeps it.
    harness.get_by_label("Reset").click();
    a_few_frames(&mut harness);
    assert_eq!(fixed_camera(&harness), zoomed);

    // Keys: X looks along x (front), O back to the oblique framing.
    harness.remove_cursor();
    harness.key_press(egui::Key::X);
    harness.step();
    assert_eq!(
        harness.state().camera(),
        CameraChoice::Framed(CameraAngle::FRONT)
    );
    harness.key_press(egui::Key::O);
    harness.step();
    assert_eq!(harness.state().camera(), CameraChoice::default());
}

/// The window's learner with `speed`, started at `started` (for the schedule's bound).
fn app_at(speed: Speed) -> (BabbleApp, Instant) {
    let config = ConfigSource::preset("fig7-height", &[])
        .load()
        .expect("preset");
    let options = WindowOptions {
        speed,
        ..Default::default()
    };
    let started = Instant::now();
    (BabbleApp::new(config, options, |_| {}), started)
}

/// Steps the UI for `seconds`, then returns the epoch published and the seconds since
/// `started` measured just before reading it.
fn epoch_after(harness: &mut Harness<'_, BabbleApp>, started: Instant, seconds: f64) -> (u64, f64) {
    while started.elapsed().as_secs_f64() < seconds {
        harness.step();
        std::thread::sleep(Duration::from_millis(10));
    }
    let elapsed = started.elapsed().as_secs_f64();
    (harness.state().latest().snapshot.epoch, elapsed)
}

#[test]
fn the_window_opens_paced_and_epochs_follow_the_schedule() {
    // By default: normal pace. The learner never gets ahead of its schedule (checked against
    // the schedule at the time of reading, which is later than the publication).
    let (app, started) = app_at(WindowOptions::default().speed);
    assert_eq!(WindowOptions::default().speed, Speed::Paced(pace::NORMAL));
    let mut harness = Harness::new_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    let (epoch, elapsed) = epoch_after(&mut harness, started, 2.0);
    let due = pace::NORMAL.epochs_after(elapsed);
    assert!(
        epoch as f64 <= due,
        "epoch {epoch} ahead of the {due:.1} due"
    );
    assert!(
        epoch >= 5,
        "epoch {epoch} after {elapsed:.1} s at normal pace"
    );
    assert!(harness.state().latest().speed == Speed::Paced(pace::NORMAL));

    // A steady rate: about that many epochs a second.
    let (app, started) = app_at(Speed::EpochsPerSec(40.0));
    let mut harness = Harness::new_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    let (epoch, elapsed) = epoch_after(&mut harness, started, 1.5);
    assert!(epoch as f64 <= 40.0 * elapsed, "{epoch} in {elapsed:.2} s");
    assert!(epoch as f64 >= 20.0 * elapsed, "{epoch} in {elapsed:.2} s");

    // Choosing "fast" in the panel reaches the learner.
    harness
        .get_by_role_and_label(Role::ComboBox, "speed")
        .click();
    harness.step();
    harness.step();
    harness.get_by_label("fast").click();
    let latest = wait_for(&mut harness, |p| p.speed == Speed::Paced(pace::FAST));
    assert_eq!(latest.speed, Speed::Paced(pace::FAST));
}

#[test]
fn space_runs_and_pauses_the_right_arrow_steps_and_r_resets() {
    let (app, _) = app_at(Speed::Max);
    let mut harness = Harness::new_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    wait_for(&mut harness, |p| p.snapshot.epoch > 20);
    harness.key_press(egui::Key::Space);
    let paused = wait_for(&mut harness, |p| !p.running);
    assert!(!paused.running, "Space pauses");
    harness.step();
    assert!(
        harness.query_by_label_contains("paused").is_some(),
        "the panel says paused rather than an epochs/s"
    );
    let at = paused.snapshot.epoch;
    harness.key_press(egui::Key::ArrowRight);
    let stepped = wait_for(&mut harness, |p| p.snapshot.epoch > at);
    assert_eq!(stepped.snapshot.epoch, at + 1, "→ steps one epoch");
    assert!(!stepped.running);
    harness.key_press(egui::Key::Space);
    let running = wait_for(&mut harness, |p| p.running && p.snapshot.epoch > at + 5);
    assert!(running.running, "Space runs again");
    harness.key_press(egui::Key::R);
    let reset = wait_for(&mut harness, |p| p.snapshot.epoch < at);
    assert!(
        reset.snapshot.epoch < at,
        "R resets: epoch {}",
        reset.snapshot.epoch
    );
}

#[test]
fn a_minimised_window_asks_for_no_frames() {
    use std::sync::Arc;
    use std::sync::atomic::{AtomicUsize, Ordering};
    let config = ConfigSource::preset("fig7-height", &[])
        .load()
        .expect("preset");
    let asked = Arc::new(AtomicUsize::new(0));
    let counter = Arc::clone(&asked);
    let options = WindowOptions {
        speed: Speed::Max,
        ..Default::default()
    };
    let app = BabbleApp::new(config, options, move |_| {
        counter.fetch_add(1, Ordering::Relaxed);
    });
    let mut harness = Harness::new_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    let minimised = |harness: &mut Harness<'_, BabbleApp>, on: bool| {
        let input = harness.input_mut();
        input
            .viewports
            .entry(egui::ViewportId::ROOT)
            .or_default()
            .minimized = Some(on);
    };
    a_few_frames(&mut harness);
    assert!(
        asked.load(Ordering::Relaxed) > 0,
        "a running learner asks for frames"
    );
    minimised(&mut harness, true);
    harness.step();
    let before = asked.load(Ordering::Relaxed);
    std::thread::sleep(Duration::from_millis(500));
    harness.step();
    assert_eq!(
        asked.load(Ordering::Relaxed),
        before,
        "frames asked for while minimised"
    );
    assert!(harness.state().latest().running, "the learner goes on");
    minimised(&mut harness, false);
    a_few_frames(&mut harness);
    assert!(
        asked.load(Ordering::Relaxed) > before,
        "restored, it draws again"
    );
}

#[test]
fn the_timeline_shows_an_earlier_moment_jumps_to_a_stage_and_replays() {
    let (app, _) = app_at(Speed::Max);
    let mut harness = Harness::builder()
        .with_size([1280.0, 800.0])
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    let latest = wait_for(&mut harness, |p| p.snapshot.epoch > 2000);
    assert!(latest.snapshot.epoch > 2000, "the learner runs flat out");
    assert_eq!(harness.state().shown_epoch(), None, "live at first");
    let kept: Vec<u64> = harness
        .state()
        .history()
        .kept()
        .iter()
        .map(|s| s.epoch)
        .collect();
    assert_eq!(&kept[..4], &[0, 1, 2, 3]);

    // Drag the timeline back to its sixth kept moment: the frame draws epoch 5.
    harness
        .get_by_label_contains("(live)")
        .set_value_accesskit(5.0);
    harness.step();
    harness.step();
    assert_eq!(harness.state().shown_epoch(), Some(5));
    assert_eq!(
        harness.state().drawn_epoch(),
        5,
        "the views show that moment"
    );
    assert!(
        harness.state().latest().snapshot.epoch > 2000,
        "the learner goes on"
    );

    // Jump to where expansion began: the first kept moment at or after it.
    let from = babble::engine::StageBounds::detect(&harness.state().latest().snapshot.history)
        .expansion_from
        .expect("the height task expands within 2000 epochs");
    harness.get_by_label("expansion").click();
    harness.step();
    harness.step();
    let shown = harness.state().shown_epoch().expect("a kept moment");
    let first = *kept.iter().find(|&&e| e >= from).expect("kept");
    assert_eq!(shown, first, "expansion from epoch {from}");
    assert_eq!(harness.state().drawn_epoch(), first);

    // Replay from the start: epoch 0, then later moments.
    harness.get_by_label("replay").click();
    harness.step();
    harness.step();
    assert_eq!(harness.state().drawn_epoch(), 0);
    std::thread::sleep(babble::app::timeline::REPLAY_STEP * 3);
    for _ in 0..3 {
        harness.step();
    }
    assert!(harness.state().drawn_epoch() > 0, "the replay moves on");

    // Live again.
    harness.get_by_label("live").click();
    harness.step();
    harness.step();
    assert_eq!(harness.state().shown_epoch(), None);
    assert!(harness.state().drawn_epoch() > 2000);
}

#[test]
fn a_reset_leaves_the_run_as_a_ghost_curve_and_a_live_change_is_marked() {
    let (app, _) = app_at(Speed::Max);
    let mut harness = Harness::builder()
        .with_size([1280.0, 800.0])
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    wait_for(&mut harness, |p| p.snapshot.epoch > 200);
    assert!(harness.state().frame_options().ghost_curve.is_none());
    harness
        .get_by_role_and_label(Role::Slider, "R (rad)")
        .set_value_accesskit(0.55);
    a_few_frames(&mut harness);
    let marks = harness.state().frame_options().curve_marks.clone();
    assert_eq!(marks.len(), 1, "{marks:?}");
    assert_eq!(marks[0].text, "range_rad = 0.55");
    assert!(marks[0].epoch > 200);

    harness.get_by_label("Reset").click();
    a_few_frames(&mut harness);
    let options = harness.state().frame_options().clone();
    let ghost = options.ghost_curve.expect("the run before the reset");
    assert_eq!(ghost.label, "before the reset");
    assert!(
        ghost.history.last().is_some_and(|(t, _)| *t > 200),
        "the whole run"
    );
    assert!(
        options.curve_marks.is_empty(),
        "a new run has no changes yet"
    );
}

#[test]
fn presentation_keys_hide_the_panel_maximise_a_view_and_list_the_keys() {
    let (app, _) = app_at(Speed::Max);
    let mut harness = Harness::builder()
        .with_size([1280.0, 800.0])
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    a_few_frames(&mut harness);
    assert!(
        harness.query_by_label("Step").is_some(),
        "the panel is shown"
    );
    assert!(
        harness.query_by_label("replay").is_some(),
        "and the timeline"
    );

    harness.key_press(egui::Key::P);
    harness.step();
    assert_eq!(harness.state().presentation(), (true, None));
    assert!(
        harness.query_by_label("Step").is_none(),
        "P hides the panel"
    );
    assert!(
        harness.query_by_label("replay").is_none(),
        "and the timeline"
    );

    harness.key_press(egui::Key::Num2);
    harness.step();
    assert_eq!(
        harness.state().presentation(),
        (true, Some(View::JointSpace))
    );
    harness.key_press(egui::Key::Num1);
    harness.step();
    assert_eq!(
        harness.state().presentation(),
        (true, Some(View::Workspace))
    );
    harness.key_press(egui::Key::Num1);
    harness.step();
    assert_eq!(
        harness.state().presentation(),
        (true, None),
        "1 again: all views"
    );

    harness.key_press(egui::Key::H);
    harness.step();
    harness.step();
    assert!(harness.state().help_open());
    assert!(
        harness.query_by_label("this list of keys").is_some(),
        "the list shows each key's job"
    );
    harness.key_press(egui::Key::Escape);
    harness.step();
    harness.step();
    assert!(!harness.state().help_open(), "Esc closes it");

    harness.key_press(egui::Key::P);
    harness.step();
    assert!(
        harness.query_by_label("Step").is_some(),
        "P again brings the panel back"
    );

    // The panel's scale control sets egui's zoom, as Ctrl + / − do.
    harness
        .get_by_role_and_label(Role::Slider, "scale (B)")
        .set_value_accesskit(1.5);
    harness.step();
    harness.step();
    let zoom = harness.ctx.zoom_factor();
    assert!((zoom - 1.5).abs() < 1e-6, "zoom {zoom}");
}

/// Legends are on when the window opens; L and the panel's checkbox turn them off and on.
#[test]
fn the_legends_are_on_at_first_and_l_or_the_checkbox_toggles_them() {
    let (app, _) = app_at(Speed::Max);
    let mut harness = Harness::builder()
        .with_size([1280.0, 800.0])
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    a_few_frames(&mut harness);
    let shown = |h: &Harness<'_, BabbleApp>| h.state().frame_options().show_legend;
    assert!(shown(&harness), "on by default");
    harness.key_press(egui::Key::L);
    harness.step();
    assert!(!shown(&harness), "L turns them off");
    harness.key_press(egui::Key::L);
    harness.step();
    assert!(shown(&harness), "and on again");
    harness
        .get_by_label("legends (L): what each mark means")
        .click();
    harness.step();
    assert!(!shown(&harness), "so does the checkbox");
}

#[test]
fn a_probed_target_is_cleared_by_esc_or_a_second_click() {
    let (app, _) = app_at(Speed::Max);
    let mut harness = Harness::builder()
        .with_size([1280.0, 800.0])
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    a_few_frames(&mut harness);
    let target = |h: &Harness<'_, BabbleApp>| h.state().frame_options().target.clone();
    assert_eq!(target(&harness), None);
    // Inside the planar workspace's plot: right of the panel, in the frame's left half.
    let at = egui::pos2(560.0, 300.0);
    let click = |harness: &mut Harness<'_, BabbleApp>| {
        harness.hover_at(at);
        harness.drag_at(at);
        harness.step();
        harness.drop_at(at);
        harness.step();
        harness.step();
    };
    click(&mut harness);
    assert!(target(&harness).is_some(), "a click probes a target");
    harness.remove_cursor();
    harness.key_press(egui::Key::Escape);
    harness.step();
    harness.step();
    assert_eq!(target(&harness), None, "Esc clears it");
    click(&mut harness);
    assert!(target(&harness).is_some());
    click(&mut harness);
    assert_eq!(target(&harness), None, "a second click on it clears it");
}

/// A window tall enough for the whole panel, paused once past epoch `epochs` at 400 epochs/s,
/// and what it showed then.
fn paused_after(epochs: u64) -> (Harness<'static, BabbleApp>, Published) {
    let (app, _) = app_at(Speed::EpochsPerSec(400.0));
    let mut harness = Harness::builder()
        .with_size([1280.0, 1600.0])
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    wait_for(&mut harness, |p| p.snapshot.epoch > epochs);
    harness.get_by_label("Pause").click_accesskit();
    let paused = wait_for(&mut harness, |p| !p.running);
    (harness, paused)
}

/// Exports go into the chosen folder, named by the epoch on screen, never over a file; the
/// config written is one `babble run --config` takes, and Copy config puts it on the clipboard.
#[test]
fn exports_go_to_the_chosen_folder_under_names_that_never_overwrite() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (mut harness, paused) = paused_after(20);
    harness.step();
    let epoch = paused.snapshot.epoch;

    let missing = dir.path().join("nowhere");
    harness
        .get_by_label("export folder")
        .set_text_value_accesskit(missing.to_str().expect("utf-8"));
    harness.step();
    harness.get_by_label("Curves (CSV)").click_accesskit();
    harness.step();
    assert!(
        harness.query_by_label_contains("does not exist").is_some(),
        "a missing folder is said to be missing"
    );
    assert!(!missing.exists());

    harness
        .get_by_label("export folder")
        .set_text_value_accesskit(dir.path().to_str().expect("utf-8"));
    harness.step();
    for _ in 0..2 {
        harness.get_by_label("Curves (CSV)").click_accesskit();
        harness.step();
    }
    let first = dir.path().join(format!("babble-curves-epoch-{epoch}.csv"));
    let second = dir
        .path()
        .join(format!("babble-curves-epoch-{epoch}-2.csv"));
    let csv = std::fs::read_to_string(&first).expect("the first export");
    assert!(
        csv.starts_with("learner,epoch,error_mean_m,error_rms_m\nthis,0,"),
        "{csv}"
    );
    assert_eq!(std::fs::read_to_string(&second).expect("the second"), csv);

    harness.get_by_label("Config (TOML)").click_accesskit();
    harness.step();
    let written = dir.path().join(format!("babble-config-epoch-{epoch}.toml"));
    let config = ConfigSource {
        file: Some(written.clone()),
        ..Default::default()
    }
    .load()
    .expect("babble run --config takes it");
    assert_eq!(config, paused.config);

    harness.get_by_label("Copy config").click_accesskit();
    harness.step();
    let copied =
        harness.output().platform_output.commands.iter().any(
            |c| matches!(c, egui::OutputCommand::CopyText(t) if *t == paused.config.to_toml()),
        );
    assert!(copied, "the config went to the clipboard");
}

fn press(harness: &Harness<'_, BabbleApp>, at: egui::Pos2, pressed: bool) {
    harness.event(egui::Event::PointerButton {
        pos: at,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: egui::Modifiers::NONE,
    });
}

/// The 2-D workspace zooms with the wheel about the pointer, pans with a drag away from the
/// home posture's tip, fits again on a double-click, and a drag from the tip poses the home.
#[test]
fn the_2d_workspace_zooms_pans_fits_and_a_drag_from_the_tip_poses_the_home() {
    let (app, _) = app_at(Speed::EpochsPerSec(20.0));
    let mut harness = Harness::builder()
        .with_size([1280.0, 800.0])
        // Frames close enough together for two clicks to make a double-click.
        .with_step_dt(1.0 / 60.0)
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    a_few_frames(&mut harness);
    let view = |h: &Harness<'_, BabbleApp>| h.state().frame_options().workspace_view;
    let fitted = view(&harness);
    assert_eq!(fitted.zoom, 1.0);
    let plot = harness
        .state()
        .workspace_plot_2d()
        .expect("a 2-D workspace");
    let centre = plot.rect.center();

    harness.hover_at(centre);
    wheel(&mut harness, 200.0);
    let zoomed = view(&harness);
    assert!(zoomed.zoom > 1.5, "the wheel zooms in: {zoomed:?}");

    // A drag from an empty corner pans.
    let corner = plot.rect.left_top() + egui::vec2(30.0, 30.0);
    harness.hover_at(corner);
    harness.drag_at(corner);
    harness.step();
    for k in 1..=4 {
        harness.hover_at(corner + egui::vec2(15.0 * k as f32, 0.0));
        harness.step();
    }
    harness.drop_at(corner + egui::vec2(60.0, 0.0));
    harness.step();
    let panned = view(&harness);
    assert!(
        panned.pan_m[0] < zoomed.pan_m[0] - 0.01,
        "{zoomed:?} → {panned:?}"
    );
    assert_eq!(panned.zoom, zoomed.zoom);

    // A double-click fits the arm and X* again.
    harness.hover_at(centre);
    harness.step();
    for _ in 0..2 {
        press(&harness, centre, true);
        harness.step();
        press(&harness, centre, false);
        harness.step();
    }
    assert_eq!(view(&harness), fitted, "a double-click fits again");

    // A drag from the home posture's tip poses it, and moves nothing else.
    let home_before = harness.state().draft().home_rad.clone();
    let plot = harness
        .state()
        .workspace_plot_2d()
        .expect("a 2-D workspace");
    let snap = harness.state().latest().snapshot;
    let tip = snap.params.robot.effector(&snap.params.home);
    let at = plot.to_screen(tip[0], tip[1]);
    harness.hover_at(at);
    harness.drag_at(at);
    harness.step();
    for k in 1..=4 {
        harness.hover_at(at + egui::vec2(-10.0 * k as f32, -10.0 * k as f32));
        harness.step();
    }
    harness.drop_at(at + egui::vec2(-40.0, -40.0));
    harness.step();
    assert_ne!(
        harness.state().draft().home_rad,
        home_before,
        "the home posture moved"
    );
    assert_eq!(view(&harness), fitted, "and the view did not");
}

/// S pauses, learns one epoch and shows its paths one at a time, each in its own colour,
/// then the update with the estimate before it; . and , move through them, Esc leaves.
#[test]
fn slow_motion_shows_one_epoch_path_by_path_then_the_update() {
    use babble::render::style::PATHS;
    let (app, _) = app_at(Speed::EpochsPerSec(400.0));
    let mut harness = Harness::builder()
        .with_size([1280.0, 800.0])
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    wait_for(&mut harness, |p| p.snapshot.epoch > 30);
    harness.key_press(egui::Key::S);
    let start = Instant::now();
    while harness.state().slow_motion_step().is_none() {
        assert!(
            start.elapsed() < Duration::from_secs(10),
            "slow motion never began"
        );
        harness.step();
        std::thread::sleep(Duration::from_millis(5));
    }
    let latest = harness.state().latest();
    assert!(
        !latest.running,
        "the learner waits while the epoch is shown"
    );
    let v = latest.config.variations;
    assert_eq!(harness.state().slow_motion_step(), Some((0, v + 1)));
    harness.step();
    let colour = |h: &Harness<'_, BabbleApp>| h.state().frame_options().sample_colour;
    assert_eq!(
        colour(&harness),
        Some(PATHS[0]),
        "the first path in its colour"
    );
    harness.key_press(egui::Key::Period);
    harness.step();
    assert_eq!(harness.state().slow_motion_step(), Some((1, v + 1)));
    assert_eq!(colour(&harness), Some(PATHS[1]));
    for _ in 0..v {
        harness.key_press(egui::Key::Period);
        harness.step();
    }
    assert_eq!(
        harness.state().slow_motion_step(),
        Some((v, v + 1)),
        "then the update"
    );
    harness.step();
    assert!(harness.state().frame_options().estimate_before.is_some());
    assert_eq!(colour(&harness), None);
    harness.key_press(egui::Key::Comma);
    harness.step();
    assert_eq!(harness.state().slow_motion_step(), Some((v - 1, v + 1)));
    harness.key_press(egui::Key::Escape);
    harness.step();
    harness.step();
    assert_eq!(harness.state().slow_motion_step(), None);
    assert!(
        harness.state().frame_options().note.is_none(),
        "nothing of it stays"
    );
    assert_eq!(
        harness.state().latest().snapshot.epoch,
        latest.snapshot.epoch
    );
}

/// On a moment the timeline went back to, S shows the epoch after that moment, exactly as the
/// learner learned it, while the learner goes on; leaving returns to that moment.
#[test]
fn slow_motion_on_a_kept_moment_shows_the_epoch_after_it_as_it_was_learned() {
    use babble::experiment::stepped_trial::SteppedTrial;
    let (app, _) = app_at(Speed::Max);
    let mut harness = Harness::builder()
        .with_size([1280.0, 800.0])
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    wait_for(&mut harness, |p| p.snapshot.epoch > 2000);
    let kept: Vec<u64> = harness
        .state()
        .history()
        .kept()
        .iter()
        .map(|s| s.epoch)
        .collect();
    // A moment past the first ten whose next epoch the history did not keep.
    let index = (0..kept.len() - 1)
        .find(|&i| kept[i] > 100 && kept[i + 1] != kept[i] + 1)
        .expect("such a moment");
    let epoch = kept[index];
    harness
        .get_by_label_contains("(live)")
        .set_value_accesskit(index as f64);
    harness.step();
    harness.step();
    assert_eq!(harness.state().shown_epoch(), Some(epoch));

    harness.key_press(egui::Key::S);
    let start = Instant::now();
    while harness.state().slow_motion_step().is_none() {
        assert!(
            start.elapsed() < Duration::from_secs(20),
            "slow motion never began"
        );
        harness.step();
        std::thread::sleep(Duration::from_millis(5));
    }
    let (before, after) = harness.state().slow_motion_moments().expect("shown");
    assert_eq!((before.epoch, after.epoch), (epoch, epoch + 1));
    let config = harness.state().latest().config;
    let mut learner = SteppedTrial::new(&config, 0);
    learner.advance_to(epoch + 1);
    assert_eq!(
        *after,
        learner.snapshot(),
        "epoch {} as it was learned",
        epoch + 1
    );
    harness.step();
    harness.step();
    assert_eq!(harness.state().drawn_epoch(), epoch + 1);
    assert_eq!(
        harness.state().shown_epoch(),
        Some(epoch),
        "the moment stays"
    );
    harness.get_by_label_contains("in slow motion");
    // The timeline's longer label leaves its buttons and memory note on the screen.
    let memory = harness.get_by_label_contains("MiB").rect();
    assert!(memory.right() <= 1280.0, "{memory:?}");
    assert!(harness.state().latest().running, "the learner goes on");

    harness.key_press(egui::Key::Escape);
    harness.step();
    harness.step();
    assert_eq!(harness.state().slow_motion_step(), None);
    assert_eq!(harness.state().shown_epoch(), Some(epoch));
    assert_eq!(harness.state().drawn_epoch(), epoch, "back at the moment");
}

/// A loaded session's moments keep no random stream: S on one learns the run again from
/// epoch 0 on a thread of its own, saying how far it got, and shows the epoch after the moment
/// exactly as the learner learned it.
#[test]
fn slow_motion_on_a_loaded_sessions_moment_learns_the_run_again() {
    use babble::app::history::History;
    use babble::experiment::session::Session;
    use babble::experiment::stepped_trial::SteppedTrial;
    let config = ConfigSource::preset("fig7-height", &[])
        .load()
        .expect("preset");
    let mut trial = SteppedTrial::new(&config, 0);
    let mut kept = vec![std::sync::Arc::new(trial.snapshot())];
    for epoch in 1..=3000 {
        trial.advance_to(epoch);
        if History::keeps(epoch) {
            kept.push(std::sync::Arc::new(trial.snapshot()));
        }
    }
    let session = Session::of(&config, &trial).with_moments(&kept);
    let options = WindowOptions {
        session: Some(session),
        paused: true,
        ..Default::default()
    };
    let app = BabbleApp::new(config.clone(), options, |_| {});
    let mut harness = Harness::builder()
        .with_size([1280.0, 800.0])
        .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
    harness.step();
    let epochs: Vec<u64> = harness
        .state()
        .history()
        .kept()
        .iter()
        .map(|s| s.epoch)
        .collect();
    let index = epochs
        .iter()
        .position(|&e| e > 2000)
        .expect("a moment past epoch 2000");
    let epoch = epochs[index];
    harness
        .get_by_label_contains("(live)")
        .set_value_accesskit(index as f64);
    harness.step();
    assert_eq!(harness.state().shown_epoch(), Some(epoch));
    harness.key_press(egui::Key::S);
    harness.step();
    let start = Instant::now();
    let mut said = false;
    while harness.state().slow_motion_step().is_none() {
        said |= harness
            .query_by_label_contains(&format!("computing epoch {}", epoch + 1))
            .is_some();
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "slow motion never began"
        );
        harness.step();
        std::thread::sleep(Duration::from_millis(5));
    }
    assert!(said, "the strip said what it was computing");
    let (_, after) = harness.state().slow_motion_moments().expect("shown");
    let mut learner = SteppedTrial::new(&config, 0);
    learner.advance_to(epoch + 1);
    assert_eq!(
        *after,
        learner.snapshot(),
        "epoch {} as it was learned",
        epoch + 1
    );
    assert_eq!(
        harness.state().latest().snapshot.epoch,
        3000,
        "the learner stays"
    );
}

/// On a kept moment of motor babbling, or of online learning, S says why there is nothing to
/// show, as it does live.
#[test]
fn slow_motion_on_a_kept_moment_without_paths_says_why() {
    for (sets, why) in [
        ("strategy=motor", "motor babbling draws none"),
        ("learning=online", "online, Step already learns one sample"),
    ] {
        let config = ConfigSource::preset("fig7-height", &[sets])
            .load()
            .expect("preset");
        let app = BabbleApp::new(config, WindowOptions::default(), |_| {});
        let mut harness = Harness::builder()
            .with_size([1280.0, 800.0])
            .build_ui_state(|ui, app: &mut BabbleApp| app.ui(ui), app);
        wait_for(&mut harness, |p| p.snapshot.epoch > 20);
        harness
            .get_by_label_contains("(live)")
            .set_value_accesskit(5.0);
        harness.step();
        harness.key_press(egui::Key::S);
        harness.step();
        harness.step();
        assert_eq!(harness.state().slow_motion_step(), None, "{sets}");
        assert!(harness.query_by_label_contains(why).is_some(), "{sets}");
        assert!(harness.state().shown_epoch().is_some(), "the moment stays");
    }
}

/// Export: Session writes the learner as it is; Load goes on from it, at its epoch, with its
/// config, and the run before stays as the ghost.
#[test]
fn a_saved_session_loads_back_at_its_epoch_with_its_config() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (mut harness, saved) = paused_after(40);
    harness
        .get_by_label("export folder")
        .set_text_value_accesskit(dir.path().to_str().expect("utf-8"));
    harness.step();
    harness.get_by_label("Session").click_accesskit();
    harness.step();
    let file = dir.path().join(format!(
        "babble-session-epoch-{}.toml",
        saved.snapshot.epoch
    ));
    assert!(file.is_file(), "saved as {}", file.display());

    // Further on, then back.
    harness.get_by_label("Run").click_accesskit();
    wait_for(&mut harness, |p| {
        p.snapshot.epoch > saved.snapshot.epoch + 50
    });
    harness
        .get_by_label("session file")
        .set_text_value_accesskit(file.to_str().expect("utf-8"));
    harness.step();
    harness.get_by_label("Pause").click_accesskit();
    wait_for(&mut harness, |p| !p.running);
    harness.get_by_label("Load").click_accesskit();
    harness.step();
    let loaded = wait_for(&mut harness, |p| p.snapshot.epoch == saved.snapshot.epoch);
    assert_eq!(loaded.snapshot.epoch, saved.snapshot.epoch);
    assert_eq!(loaded.config, saved.config);
    assert_eq!(
        loaded.snapshot.model, saved.snapshot.model,
        "the same model"
    );
    assert_eq!(loaded.snapshot.history, saved.snapshot.history, "and curve");
    // The timeline scrubs back through the moments the history had kept.
    let epochs: Vec<u64> = harness
        .state()
        .history()
        .kept()
        .iter()
        .map(|s| s.epoch)
        .collect();
    assert_eq!(epochs.first(), Some(&0), "{epochs:?}");
    assert_eq!(epochs.last(), Some(&saved.snapshot.epoch), "{epochs:?}");
    assert!(epochs.len() > 10, "{epochs:?}");
    harness.step();
    assert!(
        harness.state().frame_options().ghost_curve.is_some(),
        "the run before loading stays as the ghost"
    );

    // A file that is no session is refused by name, and nothing changes.
    let plain = dir.path().join("plain.toml");
    std::fs::write(&plain, saved.config.to_toml()).expect("write");
    harness
        .get_by_label("session file")
        .set_text_value_accesskit(plain.to_str().expect("utf-8"));
    harness.step();
    harness.get_by_label("Load").click_accesskit();
    harness.step();
    assert!(
        harness
            .query_by_label_contains("not a babble session")
            .is_some()
    );
    assert_eq!(
        harness.state().latest().snapshot.epoch,
        saved.snapshot.epoch
    );
}

/// A session given at the start (`babble gui --session FILE`) brings its saved moments into
/// the history, as the window's own Load does: the timeline scrubs back before its epoch.
#[test]
fn a_session_given_at_the_start_brings_its_saved_moments() {
    use babble::app::history::History;
    use babble::experiment::record::RecordedTrial;
    use babble::experiment::session::Session;
    use std::sync::Arc;
    let config = load(&[]);
    let mut trial = RecordedTrial::new(&config, 0);
    let mut kept = vec![Arc::new(trial.snapshot())];
    for epoch in 1..=40 {
        trial.advance_to(epoch);
        if History::keeps(epoch) {
            kept.push(Arc::new(trial.snapshot()));
        }
    }
    let options = WindowOptions {
        session: Some(Session::of(&config, &trial).with_moments(&kept)),
        ..WindowOptions::default()
    };
    let app = BabbleApp::new(config, options, |_| {});
    let epochs: Vec<u64> = app.history().kept().iter().map(|s| s.epoch).collect();
    let before: Vec<u64> = epochs.iter().copied().filter(|&e| e < 40).collect();
    let saved: Vec<u64> = kept.iter().map(|s| s.epoch).filter(|&e| e < 40).collect();
    assert_eq!(
        before, saved,
        "the saved moments, then the learner's own: {epochs:?}"
    );
    assert!(epochs.contains(&40), "{epochs:?}");
}
