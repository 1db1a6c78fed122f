//! The `babble` binary as a user runs it: outputs, exit statuses, messages.

mod common;
mod drivers;
mod waiting;

use std::path::Path;
use std::process::Command;

use common::{babble, file_names, stderr};
use waiting::wait_at_most;

#[test]
fn presets_lists_the_built_in_presets() {
    let o = babble(&["presets"]);
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    for name in ["fig7-height", "fig8-position", "fig12-noise"] {
        assert!(text.contains(name), "{text}");
    }
}

#[test]
fn run_writes_config_curves_and_summary() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("run");
    let o = babble(&[
        "run",
        "--preset",
        "fig7-height",
        "--trials",
        "3",
        "--epochs",
        "400",
        "--set",
        "eval_every=100",
        "--out",
        out.to_str().expect("utf-8 path"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let line = String::from_utf8_lossy(&o.stdout);
    assert!(
        line.contains("3 trials") && line.contains("final error"),
        "{line}"
    );

    let config: toml::Table = std::fs::read_to_string(out.join("config.toml"))
        .expect("config")
        .parse()
        .expect("toml");
    assert_eq!(config["trials"].as_integer(), Some(3));
    assert_eq!(config["epochs"].as_integer(), Some(400));
    assert!(
        config["home_rad"].as_array().is_some(),
        "resolved defaults are written out"
    );

    let csv = std::fs::read_to_string(out.join("curves.csv")).expect("curves");
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("trial,epoch,samples,error_mean_m,error_rms_m")
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().expect("number")).collect())
        .collect();
    assert_eq!(
        rows.len(),
        3 * 5,
        "epochs 0, 100, 200, 300, 400 for each trial"
    );
    for r in &rows {
        assert!(r[4] >= r[3] && r[3] >= 0.0, "RMS ≥ mean ≥ 0");
        assert_eq!(
            r[2],
            r[1] * 20.0 * 26.0,
            "samples: 20 paths of 26 per epoch"
        );
    }
    assert!(rows[4][3] < rows[0][3], "the error falls");

    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary"))
            .expect("json");
    for key in [
        "trials",
        "epochs",
        "diverged",
        "final_error_m",
        "wall_secs",
        "epochs_per_sec",
    ] {
        assert!(summary.get(key).is_some(), "summary has `{key}`");
    }
    assert_eq!(summary["trials"], 3);
    let e = &summary["final_error_m"];
    assert!(e["min"].as_f64() <= e["mean"].as_f64() && e["mean"].as_f64() <= e["max"].as_f64());
    assert_eq!(
        file_names(&out),
        [
            "config.toml",
            "curves.csv",
            "model-trial-0.json",
            "model-trial-1.json",
            "model-trial-2.json",
            "summary.json"
        ],
        "each trial's model, and no temporary files"
    );
}

fn assert_rejected(args: &[&str], out: &Path, expect: &[&str]) {
    let mut all: Vec<&str> = args.to_vec();
    let out_str = out.to_str().expect("utf-8 path");
    all.extend(["--out", out_str]);
    let o = babble(&all);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
    let message = stderr(&o);
    assert_eq!(message.trim_end().lines().count(), 1, "one line: {message}");
    for e in expect {
        assert!(
            message.contains(e),
            "{args:?}: `{message}` should mention `{e}`"
        );
    }
    assert!(!out.exists(), "{args:?} left {} behind", out.display());
}

#[test]
fn bad_input_is_one_line_status_2_and_no_output() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("never");
    let p = ["run", "--preset", "fig7-height"];
    let with = |extra: &[&'static str]| [&p[..], extra].concat();
    assert_rejected(
        &with(&["--set", "ragne_rad=0.2"]),
        &out,
        &["ragne_rad", "range_rad"],
    );
    assert_rejected(
        &with(&["--set", "range_rad=-1"]),
        &out,
        &["range_rad", "≥ 0"],
    );
    assert_rejected(
        &with(&["--set", "range_rad=nan"]),
        &out,
        &["range_rad", "NaN"],
    );
    assert_rejected(&with(&["--set", "variations=0"]), &out, &["variations"]);
    assert_rejected(
        &with(&[
            "--set",
            "strategy=motor",
            "--set",
            "joint_limits_rad=[-1e308, 1e308]",
        ]),
        &out,
        &["joint_limits_rad", "finite span"],
    );
    // Products of keys each within range, refused before allocating (this one asks for
    // 10⁹ samples an epoch, about 33 GB).
    let started = std::time::Instant::now();
    assert_rejected(
        &with(&["--set", "variations=10000", "--set", "path_steps=100000"]),
        &out,
        &["samples per epoch", "1000010000", "lower variations"],
    );
    assert_rejected(
        &with(&["--set", "epochs=1000000000", "--set", "eval_every=1"]),
        &out,
        &["eval_every", "curve points", "raise eval_every"],
    );
    assert!(
        started.elapsed() < std::time::Duration::from_secs(10),
        "refused at once"
    );
    assert_rejected(
        &with(&["--set", "targets_x=[-1e308, 1e308, 5]"]),
        &out,
        &["targets_x", "finite span"],
    );
    assert_rejected(&with(&["--set", "degree=0"]), &out, &["degree"]);
    assert_rejected(&with(&["--set", "joints=0"]), &out, &["joints"]);
    assert_rejected(
        &with(&["--set", "home_rad=[1, 2, 3]"]),
        &out,
        &["home_rad", "one value per joint (2)"],
    );
    assert_rejected(
        &with(&["--set", "task=walking"]),
        &out,
        &["task", "height, position"],
    );
    assert_rejected(
        &with(&["--trials", "many"]),
        &out,
        &["trials", "whole number"],
    );
    assert_rejected(
        &["run", "--preset", "fig99"],
        &out,
        &["fig99", "fig7-height"],
    );
    assert_rejected(
        &["run", "--config", "/nonexistent/x.toml"],
        &out,
        &["cannot read", "/nonexistent/x.toml"],
    );
    let bad = dir.path().join("bad.toml");
    std::fs::write(&bad, "joints = \"two\"\n").expect("write");
    assert_rejected(
        &["run", "--config", bad.to_str().expect("utf-8")],
        &out,
        &["joints", "whole number"],
    );
}

#[cfg(unix)]
#[test]
fn config_files_must_be_small_regular_files() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("never");
    let config = |path: &Path| ["run", "--config", path.to_str().expect("utf-8")].map(String::from);
    let rejected = |path: &Path, expect: &[&str]| {
        let args = config(path);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        assert_rejected(&args, &out, expect);
    };
    rejected(
        Path::new("/dev/zero"),
        &["/dev/zero", "character device", "regular file"],
    );
    rejected(dir.path(), &["directory", "regular file"]);
    let big = dir.path().join("big.toml");
    std::fs::write(&big, format!("# {}\nepochs = 3\n", "x".repeat(2 << 20))).expect("write");
    rejected(&big, &["big.toml", "larger than 1048576 bytes"]);
    // A FIFO nobody writes to: refused at once instead of blocking on the read.
    let fifo = dir.path().join("fifo.toml");
    let made = Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .expect("mkfifo runs");
    assert!(made.success(), "mkfifo");
    let mut child = Command::new(env!("CARGO_BIN_EXE_babble"))
        .args(config(&fifo))
        .args(["--out", out.to_str().expect("utf-8")])
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("babble runs");
    let status = wait_at_most(
        &mut child,
        std::time::Duration::from_secs(30),
        "babble blocked on a FIFO given as --config",
    );
    assert_eq!(status.code(), Some(2));
    assert!(!out.exists());
}

#[cfg(unix)]
#[test]
fn outputs_never_replace_devices_or_links() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("figures");
    let out_str = out.to_str().expect("utf-8");
    // Refused before any work, with status 2: the device stays a device.
    let o = babble(&[
        "figure",
        "fig2",
        "--quick",
        "--out",
        out_str,
        "--report",
        "/dev/null",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("/dev/null") && stderr(&o).contains("not a regular file"));
    assert!(!out.exists(), "nothing was made");
    {
        use std::os::unix::fs::FileTypeExt;
        let kind = std::fs::metadata("/dev/null")
            .expect("/dev/null")
            .file_type();
        assert!(kind.is_char_device());
    }
    // A run whose curves.csv is a symbolic link: the link and its target are left alone.
    let run = dir.path().join("run");
    std::fs::create_dir(&run).expect("mkdir");
    let target = dir.path().join("elsewhere.csv");
    std::fs::write(&target, "theirs").expect("write");
    std::os::unix::fs::symlink(&target, run.join("curves.csv")).expect("symlink");
    let o = babble(&[
        "run",
        "--preset",
        "fig7-height",
        "--set",
        "epochs=5",
        "--set",
        "trials=1",
        "--out",
        run.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(2), "refused before running");
    assert!(
        stderr(&o).contains("curves.csv") && stderr(&o).contains("symbolic link"),
        "{}",
        stderr(&o)
    );
    assert_eq!(std::fs::read_to_string(&target).expect("read"), "theirs");
    assert!(
        std::fs::symlink_metadata(run.join("curves.csv"))
            .expect("link")
            .file_type()
            .is_symlink()
    );
}

/// A list-valued key swept with TOML arrays as its values.
#[test]
fn sweep_takes_arrays_for_list_valued_keys() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("sweep");
    let o = babble(&[
        "sweep",
        "--preset",
        "fig7-height",
        "--set",
        "epochs=3",
        "--set",
        "trials=1",
        "--param",
        "home_rad",
        "--values",
        "[0, 0],[0.5, 0.5]",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(out.join("sweep.csv")).expect("sweep.csv");
    assert!(
        csv.contains("[0, 0]") && csv.contains("[0.5, 0.5]"),
        "{csv}"
    );
}

/// Screenshots are PNG: another extension is refused before any window opens.
#[test]
fn screenshots_must_be_named_png() {
    let dir = tempfile::tempdir().expect("tempdir");
    let shot = dir.path().join("shot.jpg");
    let o = babble(&[
        "gui",
        "--exit-after-epochs",
        "1",
        "--screenshot",
        shot.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("shot.jpg") && stderr(&o).contains(".png"),
        "{}",
        stderr(&o)
    );
    assert!(!shot.exists());
}

/// `--out` is checked before the trials run (with the preset's own 20 trials × 10 000 epochs,
/// a late check would cost minutes): a file in the way, or a link where a result goes.
#[cfg(unix)]
#[test]
fn out_is_checked_before_any_work() {
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("a-file");
    std::fs::write(&file, "x").expect("write");
    let under_file = file.join("run");
    for command in [
        vec!["run", "--preset", "fig7-height"],
        vec![
            "sweep",
            "--preset",
            "fig7-height",
            "--param",
            "range_rad",
            "--values",
            "0.1,0.2",
        ],
    ] {
        let mut args = command.clone();
        args.extend(["--out", under_file.to_str().expect("utf-8")]);
        let started = std::time::Instant::now();
        let o = babble(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains("is not a directory"), "{}", stderr(&o));
        assert!(
            started.elapsed() < std::time::Duration::from_secs(20),
            "checked first"
        );
    }
    let out = dir.path().join("sweep");
    std::fs::create_dir(&out).expect("mkdir");
    std::os::unix::fs::symlink(&file, out.join("sweep.csv")).expect("symlink");
    let o = babble(&[
        "sweep",
        "--preset",
        "fig7-height",
        "--param",
        "range_rad",
        "--values",
        "0.1",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("sweep.csv") && stderr(&o).contains("symbolic link"));
    assert_eq!(
        std::fs::read_dir(&out).expect("ls").count(),
        1,
        "nothing written"
    );
}

#[test]
fn bench_runs_exactly_the_epochs_asked_of_the_cases_named() {
    let o = babble(&["bench", "--json", "--epochs", "7", "--case", "m=50"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    let results = json["learner"].as_array().expect("learner results");
    let names: Vec<&str> = results.iter().filter_map(|r| r["case"].as_str()).collect();
    assert_eq!(
        names,
        ["position m=50 gradient", "position m=50 least-squares"]
    );
    assert!(results.iter().all(|r| r["epochs"] == 7), "{results:?}");
    // The width of the sines and cross terms on this CPU, which the figures depend on.
    let lanes = babble::engine::avx512::Avx512::lanes_here();
    assert_eq!(json["lanes"].as_u64(), Some(lanes as u64));
    assert!(json.get("sine_lanes").is_none(), "the width's old key");
    let o = babble(&["bench", "--case", "m=7"]);
    assert_eq!(o.status.code(), Some(2));
    let err = stderr(&o);
    assert!(
        err.contains("names no case") && err.contains("humanoid15 gradient"),
        "{err}"
    );
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
}

#[test]
fn bench_reports_every_case_as_json() {
    let o = babble(&["bench", "--json", "--seconds", "0.05"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    let results = json["learner"].as_array().expect("learner results");
    assert_eq!(results.len(), 8);
    for r in results {
        assert!(r["epochs_per_sec"].as_f64().is_some_and(|v| v > 0.0));
        assert!(r["samples_per_sec"].as_f64() > r["epochs_per_sec"].as_f64());
    }
    let names: Vec<&str> = results.iter().filter_map(|r| r["case"].as_str()).collect();
    assert!(names.contains(&"position m=50 least-squares"), "{names:?}");
    assert!(names.contains(&"humanoid15 gradient"), "{names:?}");
    let humanoid = results
        .iter()
        .find(|r| r["case"] == "humanoid15 least-squares")
        .expect("humanoid case");
    assert_eq!(
        humanoid["samples_per_epoch"].as_u64(),
        Some(25 * 492),
        "V·(T + 1)"
    );
}

/// An arm of two subnormal segments: its views' axes span less than f64 can step through, so
/// they get no ticks instead of a panic.
#[test]
fn render_survives_a_degenerate_arm() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("frames");
    let o = babble(&[
        "render",
        "--preset",
        "fig7-height",
        "--set",
        "segments_m=[5e-324, 5e-324]",
        "--epochs",
        "2",
        "--size",
        "320x200",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    if drivers::no_adapter_for(&o) {
        return;
    }
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(out.join("final.png").exists());
}

/// A million samples an epoch and a million targets: more than a frame can show or a GPU buffer
/// can hold (wgpu panicked past about a million primitives). The views draw every k-th sample
/// and a sub-lattice of X*, say so on the frame, and the render succeeds.
#[test]
fn render_thins_what_no_frame_can_show() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("frames");
    let o = babble(&[
        "render",
        "--preset",
        "fig8-position",
        "--set",
        "variations=10000",
        "--set",
        "targets_x=[-0.4, 0.4, 1000]",
        "--set",
        "targets_y=[0.3, 0.7, 1000]",
        "--epochs",
        "1",
        "--size",
        "640x360",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    if drivers::no_adapter_for(&o) {
        return;
    }
    assert!(o.status.success(), "{}", stderr(&o));
    let frame = image::open(out.join("final.png")).expect("png").to_rgba8();
    assert_eq!(frame.dimensions(), (640, 360));
}

/// Without XDG_RUNTIME_DIR the graphics stack would print its own `error:` line on a run that
/// succeeds; babble gives it a private directory instead.
#[test]
fn render_without_a_runtime_dir_prints_no_foreign_error() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("frames");
    let o = Command::new(env!("CARGO_BIN_EXE_babble"))
        .args([
            "render",
            "--preset",
            "fig7-height",
            "--epochs",
            "1",
            "--size",
            "64x64",
            "--out",
        ])
        .arg(&out)
        .env_remove("XDG_RUNTIME_DIR")
        .output()
        .expect("babble runs");
    if drivers::no_adapter_for(&o) {
        return;
    }
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        !stderr(&o).contains("XDG_RUNTIME_DIR"),
        "stderr: {}",
        stderr(&o)
    );
}

/// A learner that diverges at epoch 1 (effector noise that overflows): the render says so,
/// stops, names its frames by the epochs they show and exits with status 1.
#[test]
fn a_diverged_render_says_so_and_names_frames_by_their_epoch() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("frames");
    let o = babble(&[
        "render",
        "--preset",
        "fig7-height",
        "--set",
        "noise_effector_m=1e300",
        "--epochs",
        "50",
        "--every",
        "10",
        "--size",
        "64x64",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    if drivers::no_adapter_for(&o) {
        return;
    }
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("diverged at epoch 1"), "{}", stderr(&o));
    let names = file_names(&out);
    assert_eq!(names, ["final.png", "frame_000000.png", "frame_000001.png"]);
}

/// WGPU_BACKEND naming no backend is a mistake in the environment, not missing drivers.
#[test]
fn render_with_an_unknown_wgpu_backend_names_it() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("frames");
    let o = Command::new(env!("CARGO_BIN_EXE_babble"))
        .args([
            "render",
            "--preset",
            "fig7-height",
            "--epochs",
            "1",
            "--out",
        ])
        .arg(&out)
        .env("WGPU_BACKEND", "nonsense")
        .output()
        .expect("babble runs");
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("WGPU_BACKEND=nonsense"),
        "{}",
        stderr(&o)
    );
    assert!(!stderr(&o).contains("install"), "{}", stderr(&o));
    assert!(!out.exists());
}

#[test]
fn render_writes_numbered_frames_and_final() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("frames");
    let o = babble(&[
        "render",
        "--preset",
        "fig7-height",
        "--epochs",
        "20",
        "--every",
        "10",
        "--size",
        "320x200",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    if drivers::no_adapter_for(&o) {
        return;
    }
    assert!(o.status.success(), "{}", stderr(&o));
    let names = file_names(&out);
    assert_eq!(
        names,
        [
            "final.png",
            "frame_000000.png",
            "frame_000010.png",
            "frame_000020.png"
        ]
    );
    let last = image::open(out.join("frame_000020.png"))
        .expect("png")
        .to_rgba8();
    let fin = image::open(out.join("final.png")).expect("png").to_rgba8();
    assert_eq!(last.dimensions(), (320, 200));
    assert_eq!(last, fin, "final.png is the last frame");
    let first = image::open(out.join("frame_000000.png"))
        .expect("png")
        .to_rgba8();
    assert_ne!(first, last, "the frames change as the learner learns");
}

/// `--gif` writes the frames as one looping animation, by default at the history's
/// log-spaced epochs; `--view` draws one view under the header.
#[test]
fn render_gif_animates_the_frames_at_log_spaced_epochs() {
    use image::AnimationDecoder;
    let dir = tempfile::tempdir().expect("tempdir");
    let (out, gif) = (dir.path().join("frames"), dir.path().join("learning.gif"));
    let args = |view: &'static str| -> Vec<String> {
        [
            "render",
            "--preset",
            "fig7-height",
            "--epochs",
            "30",
            "--size",
            "160x100",
            "--view",
            view,
            "--fps",
            "20",
            "--force",
            "--out",
            out.to_str().expect("utf-8"),
            "--gif",
            gif.to_str().expect("utf-8"),
        ]
        .map(String::from)
        .to_vec()
    };
    let run = |view| babble(&args(view).iter().map(String::as_str).collect::<Vec<_>>());
    let o = run("workspace");
    if drivers::no_adapter_for(&o) {
        return;
    }
    assert!(o.status.success(), "{}", stderr(&o));
    // Epochs 0 to 10, the nine of 20 a decade below 30 (12, 13, 15, 16, 18, 20, 23, 26, 29),
    // and the last, 30.
    let frames = std::fs::read_dir(&out)
        .expect("ls")
        .filter(|e| {
            let name = e.as_ref().expect("entry").file_name();
            name.to_string_lossy().starts_with("frame_")
        })
        .count();
    assert_eq!(frames, 21, "{}", String::from_utf8_lossy(&o.stdout));
    let file = std::io::BufReader::new(std::fs::File::open(&gif).expect("gif"));
    let decoded = image::codecs::gif::GifDecoder::new(file)
        .expect("a GIF")
        .into_frames()
        .collect_frames()
        .expect("frames");
    assert_eq!(decoded.len(), frames, "one GIF frame per PNG frame");
    assert_eq!(decoded[0].delay().numer_denom_ms(), (50, 1), "20 frames/s");
    assert_eq!(decoded[0].buffer().dimensions(), (160, 100));
    assert_ne!(decoded[0].buffer(), decoded[frames - 1].buffer());
    // Every view under the header is another picture; the whole frame another still.
    let last = |path: &Path| image::open(path).expect("png").to_rgba8();
    let workspace = last(&out.join("final.png"));
    assert!(run("learning-curve").status.success());
    assert_ne!(last(&out.join("final.png")), workspace);
}

/// A GIF path babble would not write, or a frame rate a GIF cannot hold, is refused before
/// any work, and nothing is written.
#[test]
fn render_gif_refuses_a_bad_path_or_rate_with_one_line_and_status_2() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("never");
    let existing = dir.path().join("old.gif");
    std::fs::write(&existing, "kept").expect("write");
    let base = ["render", "--preset", "fig7-height", "--epochs", "5"];
    let with = |extra: &[&'static str]| [&base[..], extra].concat();
    let existing_arg: &'static str = existing.to_str().expect("utf-8").to_string().leak();
    for (extra, expect) in [
        (vec!["--gif", "frames.png"], "must end in .gif"),
        (vec!["--gif", "/no/such/dir/a.gif"], "does not exist"),
        (vec!["--gif", existing_arg], "--force replaces it"),
        (vec!["--gif", "a.gif", "--fps", "0"], "from 1 to 50"),
        (vec!["--gif", "a.gif", "--fps", "60"], "from 1 to 50"),
    ] {
        assert_rejected(&with(&extra), &out, &[expect]);
    }
    assert_eq!(std::fs::read_to_string(&existing).expect("read"), "kept");
    assert!(!Path::new("a.gif").exists());
}

#[test]
fn render_rejects_bad_sizes_with_status_2() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("never");
    for size in ["0x720", "100000x100", "wide", "1280x"] {
        assert_rejected(
            &[
                "render",
                "--preset",
                "fig7-height",
                "--epochs",
                "5",
                "--size",
                size,
            ],
            &out,
            &["--size"],
        );
    }
}

#[test]
fn render_without_any_adapter_says_what_to_install_and_exits_3() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("never");
    let o = Command::new(env!("CARGO_BIN_EXE_babble"))
        .args([
            "render",
            "--preset",
            "fig7-height",
            "--epochs",
            "5",
            "--adapter",
            "vulkan",
            "--out",
        ])
        .arg(&out)
        .env("VK_ICD_FILENAMES", "/nonexistent/icd.json")
        .env("VK_DRIVER_FILES", "/nonexistent/icd.json")
        .output()
        .expect("babble runs");
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    let message = stderr(&o);
    let line = message
        .lines()
        .find(|l| l.starts_with("error:"))
        .expect("an error line");
    assert!(line.contains("mesa-vulkan-drivers"), "{line}");
    assert!(!out.exists());
}

#[test]
fn gui_without_a_display_points_to_render_and_exits_3() {
    let o = Command::new(env!("CARGO_BIN_EXE_babble"))
        .arg("gui")
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .expect("babble runs");
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    let message = stderr(&o);
    let errors: Vec<&str> = message
        .lines()
        .filter(|l| l.starts_with("error:"))
        .collect();
    assert_eq!(errors.len(), 1, "one line: {message}");
    assert!(errors[0].contains("babble render"), "{}", errors[0]);
    // A display that is set but cannot be reached is no display either (:4242, far from the
    // :99 up that xvfb-run takes first).
    let o = Command::new(env!("CARGO_BIN_EXE_babble"))
        .arg("gui")
        .env("DISPLAY", ":4242")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .expect("babble runs");
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    assert!(stderr(&o).contains("no display"), "{}", stderr(&o));
}

#[test]
fn gui_refuses_a_bad_speed_or_exit_with_one_line_and_status_2() {
    for (args, says) in [
        (&["--speed", "quick"][..], "give slow, normal, fast, max"),
        (&["--speed", "0"][..], "from 1 to 1000000"),
        (&["--speed", "-5"][..], "from 1 to 1000000"),
        (
            &["--screenshot", "s.png", "--exit-after-seconds", "-1"][..],
            "seconds from 0 to",
        ),
        (
            &[
                "--screenshot",
                "s.png",
                "--exit-after-seconds",
                "1",
                "--exit-after-epochs",
                "2",
            ][..],
            "cannot be used with",
        ),
        (&["--exit-after-seconds", "1"][..], "--screenshot"),
        // A config file is not a session; a session takes no preset.
        (
            &["--session", "assets/presets/fig7-height.toml"][..],
            "not a babble session",
        ),
        (&["--session", "no-such.toml"][..], "no-such.toml"),
        (
            &["--session", "s.toml", "--preset", "fig7-height"][..],
            "cannot be used with",
        ),
        // The second learner's keys meet the config's rules; a session runs alone.
        (&["--compare", "variations=0"][..], "--compare"),
        (
            &["--session", "s.toml", "--compare", "strategy=motor"][..],
            "cannot be used with",
        ),
    ] {
        let o = Command::new(env!("CARGO_BIN_EXE_babble"))
            .arg("gui")
            .args(args)
            .env_remove("DISPLAY")
            .env_remove("WAYLAND_DISPLAY")
            .output()
            .expect("babble runs");
        let message = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {message}");
        let errors: Vec<&str> = message
            .lines()
            .filter(|l| l.starts_with("error:"))
            .collect();
        assert_eq!(errors.len(), 1, "{args:?}: {message}");
        // clap names a missing argument on the line after its error line.
        assert!(message.contains(says), "{args:?}: {message}");
    }
}

/// `--set engine=reference` reruns a command on the plain reference epoch: the same curve
/// within rounding (`tests/engine_reference.rs` states the tolerances), the key written into
/// the run's config so the run can be repeated; the default engine is left out of it.
#[test]
fn a_run_on_the_reference_engine_gives_the_same_curve() {
    let dir = tempfile::tempdir().expect("tempdir");
    let curve = |engine: &str| -> (Vec<Vec<f64>>, toml::Table) {
        let out = dir.path().join(engine);
        let o = babble(&[
            "run",
            "--preset",
            "fig8-position",
            "--trials",
            "1",
            "--epochs",
            "300",
            "--set",
            "eval_every=100",
            "--set",
            &format!("engine={engine}"),
            "--out",
            out.to_str().expect("utf-8 path"),
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let csv = std::fs::read_to_string(out.join("curves.csv")).expect("curves");
        let rows = csv
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(|v| v.parse().expect("number")).collect())
            .collect();
        let config = std::fs::read_to_string(out.join("config.toml"))
            .expect("config")
            .parse()
            .expect("toml");
        (rows, config)
    };
    let (lanes, lanes_config) = curve("lanes");
    let (reference, reference_config) = curve("reference");
    assert_eq!(lanes.len(), 4, "epochs 0, 100, 200 and 300");
    assert_eq!(lanes.len(), reference.len());
    for (a, b) in lanes.iter().zip(&reference) {
        assert_eq!(a[1], b[1], "the same epochs");
        assert!((a[3] - b[3]).abs() <= 1e-9 * b[3], "{a:?} against {b:?}");
    }
    assert!(lanes[3][3] < lanes[0][3], "the curve falls");
    assert_eq!(reference_config["engine"].as_str(), Some("reference"));
    assert!(!lanes_config.contains_key("engine"));
    let refused = dir.path().join("refused");
    let o = babble(&[
        "run",
        "--preset",
        "fig7-height",
        "--set",
        "engine=scalar",
        "--out",
        refused.to_str().expect("utf-8 path"),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("lanes, reference"), "{}", stderr(&o));
    assert!(!refused.exists(), "nothing is written for a refused key");
}

#[test]
fn keys_lists_every_key_with_its_type_range_and_default() {
    let o = babble(&["keys"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout);
    for stated in [
        "joints: whole number; 1 to 1000",
        "degree: whole number; 1 to 20",
        "variations: whole number; 1 to 10000",
        "epochs: whole number; 1 to 1000000000",
        "targets_y: [min, max, count] (m); finite min < max; count 2 to 10000",
        "solver: choice; gradient, least-squares",
        "default: 10000 (height), 100000 (position)",
    ] {
        assert!(text.contains(stated), "`{stated}` missing:\n{text}");
    }
    let o = babble(&["keys", "--markdown"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let table = String::from_utf8_lossy(&o.stdout);
    assert!(table.lines().count() > 30 && table.lines().all(|l| l.starts_with('|')));
    let page =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/config.md"))
            .expect("docs/config.md");
    assert!(
        page.contains(table.as_ref()),
        "docs/config.md's table is not `babble keys --markdown`"
    );
}

/// README's table of the window's keys is the list the window shows under H: its keys, the 3-D
/// camera's and egui's zoom, so a changed key cannot leave the table stale.
#[test]
fn the_readme_lists_the_windows_keys_as_the_window_does() {
    use babble::app::{camera_control, keys};
    let mut table = String::from("| key | what it does (as H lists it) |\n|---|---|\n");
    for (key, _, what) in keys::KEYS {
        table.push_str(&format!("| {} | {what} |\n", keys::label(key)));
    }
    for (key, angle) in camera_control::VIEW_KEYS {
        table.push_str(&format!(
            "| {} | 3-D camera: {} |\n",
            key.name(),
            angle.name()
        ));
    }
    table.push_str("| Ctrl + / Ctrl − | larger / smaller text and lines (Ctrl 0: as it was) |\n");
    let readme = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md"))
        .expect("README.md");
    assert!(
        readme.contains(&table),
        "README.md's keys table is not the window's list; it should be:\n{table}"
    );
}

#[test]
fn render_help_states_the_size_limits() {
    let o = babble(&["render", "--help"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let help = String::from_utf8_lossy(&o.stdout);
    assert!(help.contains("each side from 16 to 8192"), "{help}");
}

#[test]
fn mistyped_names_get_the_closest_valid_ones() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("never");
    let run = ["run", "--preset", "fig7-height"];
    assert_rejected(
        &[&run[..], &["--set", "ragne_rad=0.2"]].concat(),
        &out,
        &[
            "unknown key `ragne_rad`",
            "allowed keys:",
            "did you mean `range_rad`?",
        ],
    );
    let file = dir.path().join("typo.toml");
    std::fs::write(&file, "task = \"height\"\nvariatons = 10\n").expect("write");
    assert_rejected(
        &["run", "--config", file.to_str().expect("utf-8")],
        &out,
        &["unknown key `variatons`", "did you mean `variations`?"],
    );
    assert_rejected(
        &["run", "--preset", "fig8-positon"],
        &out,
        &[
            "unknown preset `fig8-positon`",
            "fig7-height",
            "did you mean `fig8-position`?",
        ],
    );
    assert_rejected(
        &[
            "sweep",
            "--preset",
            "fig7-height",
            "--param",
            "ragne_rad",
            "--values",
            "0.1",
        ],
        &out,
        &["unknown key `ragne_rad`", "did you mean `range_rad`?"],
    );
    assert_rejected(
        &["figure", "fig7x"],
        &out,
        &[
            "unknown figure `fig7x`",
            "conventions",
            "did you mean `fig7a`, `fig7b` or `fig7c`?",
        ],
    );
    // Nothing is offered when no valid name is close.
    let o = babble(&[
        "run",
        "--preset",
        "fig99",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!stderr(&o).contains("did you mean"), "{}", stderr(&o));
}

/// `--camera` takes a named view or AZ,EL,DIST for a 3-D robot; anything else, and any camera
/// for the planar arm (drawn in 2-D), is refused with status 2 and one line saying what it takes.
#[test]
fn render_camera_takes_named_views_and_angles_for_3d_robots_only() {
    let dir = tempfile::tempdir().expect("tempdir");
    let run = |preset: &str, camera: &str, name: &str| {
        let out = dir.path().join(name);
        let o = babble(&[
            "render",
            "--preset",
            preset,
            "--epochs",
            "1",
            "--size",
            "320x200",
            "--camera",
            camera,
            "--out",
            out.to_str().expect("utf-8"),
        ]);
        (o, out)
    };
    for bad in ["left", "30,20", "30,95,1", "30,20,-1"] {
        let (o, out) = run("fig10-humanoid", bad, "bad");
        assert_eq!(o.status.code(), Some(2), "{bad}: {}", stderr(&o));
        let err = stderr(&o);
        assert!(
            err.contains("--camera") && err.contains("AZIMUTH,ELEVATION,DISTANCE"),
            "{err}"
        );
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(!out.exists(), "nothing written for {bad}");
    }
    let (o, _) = run("fig7-height", "front", "planar");
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("3-D robots"), "{}", stderr(&o));
    let (front, front_dir) = run("fig10-humanoid", "front", "front");
    if drivers::no_adapter_for(&front) {
        return;
    }
    assert!(front.status.success(), "{}", stderr(&front));
    let (angled, angled_dir) = run("fig10-humanoid", "-60,30,2.5", "angled");
    assert!(angled.status.success(), "{}", stderr(&angled));
    let a = image::open(front_dir.join("final.png"))
        .expect("png")
        .to_rgba8();
    let b = image::open(angled_dir.join("final.png"))
        .expect("png")
        .to_rgba8();
    assert_ne!(a, b, "another camera draws another frame");
}

/// The keys that choose a tree robot's effector and joints mean nothing to the planar arm: set
/// there, each is refused with one line naming what they describe, and nothing is written.
#[test]
fn tree_robot_keys_are_refused_on_the_planar_arm() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("run");
    for set in [
        "effector_link=\"tip\"",
        "effector_point=[0.1, 0, 0]",
        "active_joints=[\"j1\"]",
        "frozen_joints={ j1 = 0.5 }",
        "normalise_joints=false",
    ] {
        let o = babble(&[
            "run",
            "--preset",
            "fig7-height",
            "--epochs",
            "10",
            "--set",
            set,
            "--out",
            out.to_str().expect("utf-8"),
        ]);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{set}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{set}: {err}");
        let key = set.split('=').next().expect("a key");
        assert!(
            err.contains(&format!("key `{key}`"))
                && err.contains("describe a tree robot")
                && err.contains("the planar arm does not have them"),
            "{set}: {err}"
        );
        assert!(!out.exists(), "{set}: nothing is written");
    }
}

/// A full stdout after the results are written: one line on stderr and a failing status, not
/// a panic; the results stay, complete.
#[cfg(target_os = "linux")]
#[test]
fn run_reports_a_full_stdout_without_panicking() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("run");
    let args = ["run", "--preset", "fig7-height", "--epochs", "20", "--out"];
    common::assert_fails_on_full_stdout(&args, &out);
    assert_eq!(file_names(&out), run_files(20), "the results are complete");
}

/// A robot file runs with no preset or config, and on a preset written for the planar arm its
/// arm's keys give way with a note instead of refusing the robot.
#[test]
fn a_robot_file_runs_alone_or_on_a_preset_for_another_robot() {
    let dir = tempfile::tempdir().expect("tempdir");
    let alone = dir.path().join("alone");
    let o = babble(&[
        "run",
        "--set",
        "robot=tests/robots/arm4.urdf",
        "--epochs",
        "20",
        "--trials",
        "1",
        "--out",
        alone.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        !stderr(&o).contains("note:"),
        "nothing gave way: {}",
        stderr(&o)
    );
    let config = std::fs::read_to_string(alone.join("config.toml")).expect("config.toml");
    assert!(config.contains("arm4.urdf"), "{config}");
    let on_preset = dir.path().join("on-preset");
    let o = babble(&[
        "run",
        "--preset",
        "fig8-position",
        "--set",
        "robot=tests/robots/arm4.urdf",
        "--epochs",
        "20",
        "--trials",
        "1",
        "--out",
        on_preset.to_str().expect("utf-8"),
    ]);
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    let notes: Vec<&str> = err.lines().filter(|l| l.starts_with("note:")).collect();
    assert_eq!(notes.len(), 1, "{err}");
    assert!(
        notes[0].contains("preset `fig8-position`") && notes[0].contains("joints"),
        "{err}"
    );
    let config = std::fs::read_to_string(on_preset.join("config.toml")).expect("config.toml");
    assert!(
        config.contains("waypoints = 15"),
        "the preset's other keys stay: {config}"
    );
}

/// `robot task` prints a config that runs as it is, says how much of X* is reachable, and a
/// run on an X* partly out of reach says so in one note.
#[test]
fn robot_task_prints_a_runnable_task_and_runs_warn_of_unreachable_targets() {
    let o = babble(&["robot", "task", "tests/robots/arm4.urdf"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(text.contains("125 targets, 100 % reachable"), "{text}");
    let table: toml::Table = text.parse().expect("the task is TOML");
    for key in [
        "robot",
        "effector_link",
        "home_rad",
        "targets_x",
        "range_rad",
    ] {
        assert!(table.contains_key(key), "{key}: {text}");
    }
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("task.toml");
    std::fs::write(&file, &text).expect("write");
    let out = dir.path().join("run");
    let o = babble(&[
        "run",
        "--config",
        file.to_str().expect("utf-8"),
        "--epochs",
        "10",
        "--trials",
        "1",
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        !stderr(&o).contains("out of the robot's reach"),
        "{}",
        stderr(&o)
    );
    let far = dir.path().join("far");
    let o = babble(&[
        "run",
        "--config",
        file.to_str().expect("utf-8"),
        "--set",
        "targets_x=[0.3, 3.0, 5]",
        "--epochs",
        "10",
        "--trials",
        "1",
        "--out",
        far.to_str().expect("utf-8"),
    ]);
    let err = stderr(&o);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains("of the 125 targets of X* are out of the robot's reach from home"),
        "{err}"
    );
    let out_text = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(out_text.contains("% of X* reachable)"), "{out_text}");
    let share = |dir: &Path| -> Option<f64> {
        let text = std::fs::read_to_string(dir.join("summary.json")).expect("summary.json");
        let summary: serde_json::Value = serde_json::from_str(&text).expect("JSON");
        summary["reachable_share"].as_f64()
    };
    assert_eq!(share(&out), Some(1.0), "the suggested X* is reached");
    let partly = share(&far).expect("a tree robot's summary gives the share");
    assert!(partly > 0.0 && partly < 1.0, "{partly}");
}

/// A written config names its robot file by an absolute path, so it runs again from another
/// directory; a robot file a config names lies beside the config.
#[test]
fn a_written_config_runs_again_from_another_directory() {
    let dir = tempfile::tempdir().expect("tempdir");
    let first = dir.path().join("first");
    let o = babble(&[
        "run",
        "--set",
        "robot=tests/robots/arm4.urdf",
        "--epochs",
        "20",
        "--trials",
        "1",
        "--out",
        first.to_str().expect("utf-8"),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let robot_of = |run: &Path| {
        let text = std::fs::read_to_string(run.join("config.toml")).expect("config.toml");
        let table: toml::Table = text.parse().expect("TOML");
        table
            .get("robot")
            .and_then(|r| r.as_str())
            .map(str::to_string)
    };
    let arm4 = std::path::absolute("tests/robots/arm4.urdf").expect("absolute");
    let named = robot_of(&first).expect("a robot");
    assert_eq!(Path::new(&named), arm4);
    let elsewhere = dir.path().join("elsewhere");
    std::fs::create_dir(&elsewhere).expect("mkdir");
    let run_in = |cwd: &Path, config: &str, out: &str| {
        Command::new(env!("CARGO_BIN_EXE_babble"))
            .current_dir(cwd)
            .args(["run", "--config", config, "--epochs", "20", "--out", out])
            .output()
            .expect("babble runs")
    };
    let first_config = first.join("config.toml");
    let o = run_in(&elsewhere, first_config.to_str().expect("utf-8"), "second");
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(robot_of(&elsewhere.join("second")), Some(named));
    let beside = dir.path().join("configs");
    std::fs::create_dir(&beside).expect("mkdir");
    std::fs::copy(&arm4, beside.join("arm.urdf")).expect("copy");
    std::fs::write(
        beside.join("arm.toml"),
        "robot = \"arm.urdf\"\ntrials = 1\n",
    )
    .expect("write");
    let o = run_in(dir.path(), "configs/arm.toml", "third");
    assert!(o.status.success(), "{}", stderr(&o));
    let third = robot_of(&dir.path().join("third")).expect("a robot");
    assert_eq!(
        Path::new(&third),
        std::path::absolute(beside.join("arm.urdf")).expect("absolute")
    );
}

/// What a run of `trials` trials writes, sorted by name.
#[cfg(target_os = "linux")]
fn run_files(trials: usize) -> Vec<String> {
    let mut names: Vec<String> = ["config.toml", "curves.csv", "summary.json"]
        .map(String::from)
        .into_iter()
        .chain((0..trials).map(|k| format!("model-trial-{k}.json")))
        .collect();
    names.sort();
    names
}
