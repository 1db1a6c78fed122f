//! The real binary in a real window: `babble gui --screenshot PATH --exit-after-epochs N` must
//! exit 0 after saving a screenshot that shows the arm and the joint-space field. Runs on an X
//! server of its own under `xvfb-run` when that is installed, else on this session's display
//! (see `drivers`).

mod drivers;
mod waiting;

use std::process::Stdio;
use std::time::Duration;

use image::RgbaImage;
use waiting::wait_at_most;

fn count(image: &RgbaImage, region: (u32, u32, u32, u32), rgb: [u8; 3], tolerance: u8) -> usize {
    let (x0, y0, x1, y1) = region;
    let mut n = 0;
    for y in y0..y1.min(image.height()) {
        for x in x0..x1.min(image.width()) {
            let p = image.get_pixel(x, y).0;
            if (0..3).all(|c| p[c].abs_diff(rgb[c]) <= tolerance) {
                n += 1;
            }
        }
    }
    n
}

/// The arm's blue and the field's purple and yellow, somewhere right of the control panel, on
/// a screenshot of any size.
fn assert_desktop_screenshot_shows_the_arm_and_the_field(image: &RgbaImage) {
    let (w, h) = image.dimensions();
    let frame = (w / 4, 0, w, h);
    let arm = count(image, frame, [0, 114, 178], 12);
    let field_low = count(image, frame, [68, 1, 84], 30);
    let field_high = count(image, frame, [253, 231, 37], 40);
    assert!(
        arm > 400 && field_low > 500 && field_high > 500,
        "the arm and the field are drawn: {arm}, {field_low}, {field_high} pixels"
    );
}

/// One X server at a time: two `xvfb-run -a` started together can pick the same display.
static ONE_SERVER: std::sync::Mutex<()> = std::sync::Mutex::new(());

#[test]
fn gui_screenshot_under_xvfb_shows_the_arm_and_the_field() {
    let _server = ONE_SERVER.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tempfile::tempdir().expect("tempdir");
    let shot = dir.path().join("window.png");
    let Some((command, screen)) = drivers::windowed(env!("CARGO_BIN_EXE_babble")) else {
        return;
    };
    let status = run_gui(
        command,
        &["--exit-after-epochs", "300", "--speed", "max"],
        &shot,
    );
    assert!(status.success(), "babble gui exited with {status}");
    let facts = facts_beside(&shot);
    assert_eq!(facts["epoch"], 300, "exactly the epoch asked for: {facts}");
    assert_eq!(facts["paused"], true, "{facts}");
    assert_eq!(facts["speed"], "max", "{facts}");
    let image = image::open(&shot).expect("screenshot").to_rgba8();
    if let drivers::Screen::Desktop = screen {
        // A desktop's window manager and scale decide the layout: only what is drawn is checked.
        assert_desktop_screenshot_shows_the_arm_and_the_field(&image);
        return;
    }
    assert_eq!(image.dimensions(), (1280, 800));
    let mut colours: Vec<[u8; 4]> = image.pixels().map(|p| p.0).collect();
    colours.sort_unstable();
    colours.dedup();
    assert!(colours.len() > 200, "not blank: {} colours", colours.len());
    // The frame fills the window right of the 300-pixel control panel: the workspace on the
    // left half of it, the joint space top right.
    let workspace = (300, 40, 790, 800);
    let joint_space = (790, 40, 1280, 490);
    let arm = count(&image, workspace, [0, 114, 178], 12);
    assert!(arm > 400, "the arm (Okabe–Ito blue) is drawn: {arm} pixels");
    let field_low = count(&image, joint_space, [68, 1, 84], 30);
    let field_high = count(&image, joint_space, [253, 231, 37], 40);
    assert!(
        field_low > 500 && field_high > 500,
        "the field's purple and yellow: {field_low}, {field_high}"
    );
}

/// `--exit-after-epochs` with a learner that diverges at epoch 1 (effector noise that
/// overflows): the window ends with status 1 and says why instead of waiting forever.
#[test]
fn gui_exits_with_a_reason_when_the_learner_cannot_reach_the_epoch() {
    let _server = ONE_SERVER.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tempfile::tempdir().expect("tempdir");
    let shot = dir.path().join("never.png");
    let Some((command, _)) = drivers::windowed(env!("CARGO_BIN_EXE_babble")) else {
        return;
    };
    let args = [
        "--set",
        "noise_effector_m=1e300",
        "--exit-after-epochs",
        "100",
    ];
    let (status, stderr) = run_gui_reading_stderr(
        command,
        &args,
        &shot,
        "the window did not exit although its learner diverged",
    );
    assert_eq!(status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("diverged at epoch 1"), "{stderr}");
    assert!(!shot.exists());
}

/// Runs `babble gui ARGS --screenshot SHOT` through `command` (a window of its own) and waits
/// for it to exit.
fn run_gui(
    command: std::process::Command,
    args: &[&str],
    shot: &std::path::Path,
) -> std::process::ExitStatus {
    run_gui_reading_stderr(command, args, shot, "the window did not exit").0
}

/// `run_gui`, and what the window wrote to stderr; fails with `hang` if it never exits.
fn run_gui_reading_stderr(
    mut command: std::process::Command,
    args: &[&str],
    shot: &std::path::Path,
    hang: &str,
) -> (std::process::ExitStatus, String) {
    let mut child = command
        .arg("gui")
        .args(args)
        .arg("--screenshot")
        .arg(shot)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the window starts");
    let status = wait_at_most(&mut child, Duration::from_secs(120), hang);
    let mut stderr = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().expect("stderr"), &mut stderr)
        .expect("read stderr");
    (status, stderr)
}

/// The `PATH.json` written beside an automatic screenshot.
fn facts_beside(shot: &std::path::Path) -> serde_json::Value {
    let mut name = shot.as_os_str().to_owned();
    name.push(".json");
    let text = std::fs::read_to_string(&name).expect("PATH.json beside the screenshot");
    serde_json::from_str(&text).expect("JSON")
}

/// `--exit-after-seconds` with no `--speed`: the window learns at its default pace for that
/// long, saves what it shows and says so in `PATH.json`.
#[test]
fn gui_exit_after_seconds_saves_the_paced_window_and_what_it_shows() {
    let _server = ONE_SERVER.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tempfile::tempdir().expect("tempdir");
    let shot = dir.path().join("paced.png");
    let Some((command, _)) = drivers::windowed(env!("CARGO_BIN_EXE_babble")) else {
        return;
    };
    let status = run_gui(command, &["--exit-after-seconds", "3"], &shot);
    assert!(status.success(), "babble gui exited with {status}");
    assert!(image::open(&shot).is_ok(), "the screenshot is a PNG");
    let facts = facts_beside(&shot);
    assert_eq!(facts["speed"], "normal", "the default pace: {facts}");
    assert_eq!(facts["paused"], false, "{facts}");
    let epoch = facts["epoch"].as_u64().expect("epoch");
    // The learner's schedule starts with the window and is never overtaken: about 30 epochs
    // are due after 3 s (flat out it would be tens of thousands). 10 s of slack for a slow
    // frame still bounds it at about 200.
    let due = babble::app::pace::NORMAL.epochs_after(3.0 + 10.0);
    assert!(epoch > 0 && (epoch as f64) < due, "epoch {epoch}: {facts}");
    assert!(
        facts["error_m"].as_f64().is_some_and(|e| e > 0.0),
        "{facts}"
    );
    let stage = facts["stage"].as_str().expect("stage");
    assert!(
        ["orientation", "expansion", "tuning"].contains(&stage),
        "{facts}"
    );
}

/// `babble gui --set robot=FILE` opens the window on that robot and the task chosen for it,
/// not on the default demo's planar height task.
#[test]
fn gui_opens_a_robot_file_on_its_own_task() {
    let _server = ONE_SERVER.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tempfile::tempdir().expect("tempdir");
    let shot = dir.path().join("arm4.png");
    let Some((command, _)) = drivers::windowed(env!("CARGO_BIN_EXE_babble")) else {
        return;
    };
    let args = [
        "--set",
        "robot=tests/robots/arm4.urdf",
        "--exit-after-epochs",
        "20",
    ];
    let status = run_gui(command, &args, &shot);
    assert!(status.success(), "babble gui exited with {status}");
    let facts = facts_beside(&shot);
    assert!(
        facts["robot"].as_str().is_some_and(|r| r.contains("arm4")),
        "{facts}"
    );
    assert_eq!(facts["task"], "position", "{facts}");
    assert_eq!(facts["epoch"], 20, "{facts}");
}

/// `babble gui --session FILE` goes on from a saved learner: started at its epoch 40 and told
/// to stop at 60, the window shows epoch 60 of the same learner.
#[test]
fn gui_session_goes_on_from_the_saved_epoch() {
    use babble::experiment::ConfigSource;
    use babble::experiment::record::RecordedTrial;
    use babble::experiment::session::Session;
    let _server = ONE_SERVER.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tempfile::tempdir().expect("tempdir");
    let (file, shot) = (dir.path().join("s.toml"), dir.path().join("resumed.png"));
    let config = ConfigSource::preset("fig7-height", &[])
        .load()
        .expect("preset");
    let mut saved = RecordedTrial::new(&config, 0);
    saved.advance_to(40);
    std::fs::write(&file, Session::of(&config, &saved).to_toml()).expect("write");
    let Some((command, _)) = drivers::windowed(env!("CARGO_BIN_EXE_babble")) else {
        return;
    };
    let session = file.to_str().expect("utf-8");
    let args = [
        "--session",
        session,
        "--exit-after-epochs",
        "60",
        "--speed",
        "max",
    ];
    let status = run_gui(command, &args, &shot);
    assert!(status.success(), "babble gui exited with {status}");
    let facts = facts_beside(&shot);
    assert_eq!(facts["epoch"], 60, "{facts}");
    let mut through = RecordedTrial::new(&config, 0);
    through.advance_to(60);
    let error = facts["error_m"].as_f64().expect("error_m");
    assert_eq!(
        error,
        through.learner().error().mean_m,
        "the same learner, at epoch 60: {facts}"
    );
}

/// Writes a session of fig7-height's learner at `epoch` to `file`.
fn session_at(file: &std::path::Path, epoch: u64) {
    use babble::experiment::ConfigSource;
    use babble::experiment::record::RecordedTrial;
    use babble::experiment::session::Session;
    let config = ConfigSource::preset("fig7-height", &[])
        .load()
        .expect("preset");
    let mut saved = RecordedTrial::new(&config, 0);
    saved.advance_to(epoch);
    std::fs::write(file, Session::of(&config, &saved).to_toml()).expect("write");
}

/// `--exit-after-epochs N` before a session's epoch can never be reached: refused at the start
/// with one line and status 2, rather than a window that waits forever.
#[test]
fn gui_refuses_an_exit_epoch_before_the_sessions() {
    let _server = ONE_SERVER.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tempfile::tempdir().expect("tempdir");
    let (file, shot) = (dir.path().join("s.toml"), dir.path().join("never.png"));
    session_at(&file, 40);
    let Some((mut command, _)) = drivers::windowed(env!("CARGO_BIN_EXE_babble")) else {
        return;
    };
    let mut child = command
        .arg("gui")
        .arg("--session")
        .arg(&file)
        .args(["--exit-after-epochs", "20", "--screenshot"])
        .arg(&shot)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the window starts");
    let status = wait_at_most(
        &mut child,
        Duration::from_secs(60),
        "the window waited for an epoch its session is past",
    );
    let mut stderr = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().expect("stderr"), &mut stderr)
        .expect("read stderr");
    assert_eq!(status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("--exit-after-epochs 20 is before the session's epoch 40"),
        "{stderr}"
    );
    assert!(!shot.exists());
}

/// `--exit-after-epochs N` at a session's own epoch: the learner stays there and the window
/// saves that moment at once.
#[test]
fn gui_exit_at_the_sessions_own_epoch_saves_it_at_once() {
    let _server = ONE_SERVER.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tempfile::tempdir().expect("tempdir");
    let (file, shot) = (dir.path().join("s.toml"), dir.path().join("at-once.png"));
    session_at(&file, 40);
    let Some((command, _)) = drivers::windowed(env!("CARGO_BIN_EXE_babble")) else {
        return;
    };
    let session = file.to_str().expect("utf-8");
    let args = ["--session", session, "--exit-after-epochs", "40"];
    let status = run_gui(command, &args, &shot);
    assert!(status.success(), "babble gui exited with {status}");
    let facts = facts_beside(&shot);
    assert_eq!(facts["epoch"], 40, "{facts}");
    assert_eq!(facts["paused"], true, "{facts}");
}

/// Waiting to exit, a timed window draws at its own clock's pace, not as fast as it can: with
/// `--fps 10` its second `BABBLE_STATS` line (frames from 10 s to 20 s, past the start-up's
/// extra frames) says at most 10 frames/s, and a margin.
#[test]
fn gui_waiting_to_exit_keeps_its_frame_clock() {
    let _server = ONE_SERVER.lock().unwrap_or_else(|e| e.into_inner());
    let dir = tempfile::tempdir().expect("tempdir");
    let shot = dir.path().join("clocked.png");
    let Some((mut command, _)) = drivers::windowed(env!("CARGO_BIN_EXE_babble")) else {
        return;
    };
    command.env("BABBLE_STATS", "1");
    let args = ["--fps", "10", "--speed", "1", "--exit-after-seconds", "21"];
    let (status, stderr) = run_gui_reading_stderr(command, &args, &shot, "the window did not exit");
    assert!(
        status.success(),
        "babble gui exited with {status}: {stderr}"
    );
    let frames_per_s: f64 = stderr
        .lines()
        .filter_map(|l| {
            l.strip_prefix("stats: ")?
                .split(" frames/s")
                .next()?
                .parse()
                .ok()
        })
        .nth(1)
        .unwrap_or_else(|| panic!("two stats lines: {stderr}"));
    assert!(
        frames_per_s > 0.0 && frames_per_s <= 11.0,
        "{frames_per_s} frames/s at --fps 10: {stderr}"
    );
}
