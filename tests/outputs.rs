//! Output directories as users meet them: one rule for what may be in `--out`, one command at
//! a time, interrupts and full disks that leave no temporary file and nothing that looks
//! complete but is not.

#![cfg(unix)]

mod common;
mod drivers;
mod waiting;

use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use common::{babble, file_names, stderr};
use waiting::wait_at_most;

const RUN_FILES: [&str; 3] = ["config.toml", "curves.csv", "summary.json"];

/// Everything a run of `trials` trials writes, sorted by name: its files and each trial's model.
fn run_output(trials: usize) -> Vec<String> {
    let mut names: Vec<String> = RUN_FILES
        .map(String::from)
        .into_iter()
        .chain((0..trials).map(|k| format!("model-trial-{k}.json")))
        .collect();
    names.sort();
    names
}

/// The trials of `fig7-height`, as `run_args` runs it.
const PRESET_TRIALS: usize = 20;

/// The files in `dir`, none if it does not exist.
fn names(dir: &Path) -> Vec<String> {
    if dir.exists() {
        file_names(dir)
    } else {
        Vec::new()
    }
}

fn temp_files(dir: &Path) -> Vec<String> {
    names(dir)
        .into_iter()
        .filter(|n| n.starts_with(".babble-"))
        .collect()
}

fn spawn(args: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_babble"))
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("babble starts")
}

fn signal(child: &Child, signal: i32) {
    // SAFETY: kill(2) with the pid of a child this test started and still owns.
    let sent = unsafe { libc::kill(child.id() as i32, signal) };
    assert_eq!(sent, 0, "signal sent");
}

/// Polls `ready` every 100 µs for at most `limit`.
fn poll_until(limit: Duration, ready: impl Fn() -> bool) -> bool {
    let start = Instant::now();
    while start.elapsed() < limit {
        if ready() {
            return true;
        }
        std::thread::sleep(Duration::from_micros(100));
    }
    false
}

fn run_args<'a>(out: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec!["run", "--preset", "fig7-height", "--out", out];
    args.extend_from_slice(extra);
    args
}

/// A short sweep of R into `out`.
fn sweep_args(out: &str) -> Vec<&str> {
    vec![
        "sweep",
        "--preset",
        "fig7-height",
        "--param",
        "range_rad",
        "--values",
        "0.1",
        "--set",
        "epochs=10",
        "--out",
        out,
    ]
}

#[test]
fn a_second_command_into_the_same_out_is_refused_while_the_first_runs() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("run");
    let out_str = out.to_str().expect("utf-8");
    let mut first = spawn(&run_args(
        out_str,
        &["--set", "epochs=100000000", "--set", "eval_every=100000"],
    ));
    assert!(
        poll_until(Duration::from_secs(30), || out.is_dir()),
        "the first run claims its directory"
    );
    for second in [
        run_args(out_str, &["--set", "epochs=10"]),
        sweep_args(out_str),
    ] {
        let o = babble(&second);
        assert_eq!(o.status.code(), Some(2), "{second:?}: {}", stderr(&o));
        assert!(
            stderr(&o).contains("another babble command is writing there"),
            "{}",
            stderr(&o)
        );
        assert_eq!(stderr(&o).trim_end().lines().count(), 1);
    }
    signal(&first, libc::SIGTERM);
    let status = wait_at_most(
        &mut first,
        Duration::from_secs(30),
        "the run ends on SIGTERM",
    );
    assert_eq!(status.signal(), Some(libc::SIGTERM), "ended by the signal");
    assert!(!out.exists(), "the directory it made, still empty, is gone");
}

/// An interrupt while a run writes its results: either every file is there and whole, or none
/// is, and no temporary file is left. The run's curves are large (40 000 rows of CSV), so the
/// signal, sent as soon as its first file appears, lands while the others are being written.
#[test]
fn an_interrupted_run_leaves_no_temporary_file_and_no_partial_output() {
    let mut interrupted = 0;
    for attempt in 0..3 {
        let dir = tempfile::tempdir().expect("tempdir");
        let out = dir.path().join("run");
        let out_str = out.to_str().expect("utf-8");
        let mut child = spawn(&run_args(
            out_str,
            &[
                "--set",
                "epochs=20000",
                "--set",
                "eval_every=1",
                "--trials",
                "2",
            ],
        ));
        let writing = || out.join("config.toml").exists() || !temp_files(&out).is_empty();
        assert!(
            poll_until(Duration::from_secs(120), writing),
            "attempt {attempt}: the run starts writing"
        );
        signal(&child, libc::SIGINT);
        let status = wait_at_most(
            &mut child,
            Duration::from_secs(60),
            "the run ends on SIGINT",
        );
        assert_eq!(temp_files(&out), Vec::<String>::new(), "no temporary file");
        if status.signal() == Some(libc::SIGINT) {
            interrupted += 1;
            assert!(
                !out.exists(),
                "interrupted, yet the directory it made remains"
            );
        } else {
            assert!(status.success(), "{status:?}");
            assert_eq!(names(&out), run_output(2), "finished: every file");
        }
    }
    assert!(interrupted > 0, "no attempt was interrupted while writing");
}

#[test]
fn an_interrupted_render_leaves_whole_frames_and_no_final_png() {
    if drivers::no_adapter() {
        return;
    }
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("frames");
    let out_str = out.to_str().expect("utf-8");
    let mut child = spawn(&[
        "render",
        "--preset",
        "fig7-height",
        "--epochs",
        "100000",
        "--every",
        "1",
        "--size",
        "320x200",
        "--out",
        out_str,
    ]);
    let frames = || {
        names(&out)
            .iter()
            .filter(|n| n.starts_with("frame_"))
            .count()
    };
    assert!(
        poll_until(Duration::from_secs(120), || frames() >= 3),
        "frames appear"
    );
    signal(&child, libc::SIGINT);
    let status = wait_at_most(
        &mut child,
        Duration::from_secs(60),
        "the render ends on SIGINT",
    );
    assert_eq!(status.signal(), Some(libc::SIGINT));
    assert_eq!(temp_files(&out), Vec::<String>::new(), "no temporary file");
    assert!(
        !out.join("final.png").exists(),
        "final.png marks a finished render"
    );
    for name in names(&out) {
        image::open(out.join(&name)).unwrap_or_else(|e| panic!("{name} is not whole: {e}"));
    }
}

#[test]
fn temporary_files_of_a_killed_run_are_removed_by_the_next() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("run");
    std::fs::create_dir(&out).expect("mkdir");
    std::fs::write(out.join(".babble-4242-0.tmp"), "half a CSV").expect("write");
    let o = babble(&run_args(
        out.to_str().expect("utf-8"),
        &["--set", "epochs=10"],
    ));
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(names(&out), run_output(PRESET_TRIALS));
}

/// The one overwrite rule: the same command replaces its earlier output whole; another
/// command's output or a foreign file is refused without `--force`; `--force` removes
/// babble's files and leaves the others alone.
#[test]
fn one_rule_for_what_may_be_in_out() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("out");
    let out_str = out.to_str().expect("utf-8");
    let o = babble(&run_args(out_str, &["--set", "epochs=10"]));
    assert!(o.status.success(), "{}", stderr(&o));
    let o = babble(&run_args(out_str, &["--set", "epochs=20"]));
    assert!(o.status.success(), "the same command again: {}", stderr(&o));
    let config = std::fs::read_to_string(out.join("config.toml")).expect("config");
    assert!(config.contains("epochs = 20"), "replaced: {config}");

    let sweep = |force: bool| {
        let mut args = sweep_args(out_str);
        if force {
            args.push("--force");
        }
        babble(&args)
    };
    let o = sweep(false);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("config.toml") || stderr(&o).contains("curves.csv"),
        "{}",
        stderr(&o)
    );
    assert!(stderr(&o).contains("babble run") && stderr(&o).contains("--force"));
    assert_eq!(
        names(&out),
        run_output(PRESET_TRIALS),
        "the run is untouched"
    );

    std::fs::write(out.join("notes.txt"), "mine").expect("write");
    let o = sweep(true);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        names(&out),
        ["config.toml", "notes.txt", "summary.json", "sweep.csv"],
        "the run's curves.csv is gone, the foreign file stays"
    );
    let o = sweep(false);
    assert_eq!(o.status.code(), Some(2), "a foreign file: {}", stderr(&o));
    assert!(stderr(&o).contains("notes.txt") && stderr(&o).contains("did not write"));
}

#[test]
fn a_render_replaces_every_frame_of_the_earlier_one() {
    if drivers::no_adapter() {
        return;
    }
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("frames");
    let out_str = out.to_str().expect("utf-8");
    let render = |epochs: &str, every: &str| {
        babble(&[
            "render",
            "--preset",
            "fig7-height",
            "--epochs",
            epochs,
            "--every",
            every,
            "--size",
            "160x100",
            "--out",
            out_str,
        ])
    };
    let o = render("20", "5");
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(names(&out).len(), 6, "{:?}", names(&out));
    let o = render("10", "10");
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(
        names(&out),
        ["final.png", "frame_000000.png", "frame_000010.png"],
        "no frame of the earlier render survives"
    );
}

/// A child whose files may grow to at most `bytes` (RLIMIT_FSIZE): a write past it fails as
/// it does on a full disk, with the file named.
fn with_file_size_limit(args: &[&str], bytes: u64) -> std::process::Output {
    let mut command = Command::new(env!("CARGO_BIN_EXE_babble"));
    command.args(args);
    // SAFETY: only async-signal-safe calls (signal, setrlimit) between fork and exec.
    unsafe {
        command.pre_exec(move || {
            libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
            let limit = libc::rlimit {
                rlim_cur: bytes,
                rlim_max: bytes,
            };
            if libc::setrlimit(libc::RLIMIT_FSIZE, &limit) == 0 {
                Ok(())
            } else {
                Err(std::io::Error::last_os_error())
            }
        });
    }
    command.output().expect("babble runs")
}

#[test]
fn a_write_that_fails_names_the_file_and_leaves_no_partial_output() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("run");
    let o = with_file_size_limit(
        &run_args(
            out.to_str().expect("utf-8"),
            &["--set", "epochs=3000", "--set", "eval_every=1"],
        ),
        64 * 1024,
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("curves.csv") && stderr(&o).contains("File too large"),
        "{}",
        stderr(&o)
    );
    assert!(!out.exists(), "no lone config.toml: {:?}", names(&out));

    if drivers::no_adapter() {
        return;
    }
    let frames = dir.path().join("frames");
    let o = with_file_size_limit(
        &[
            "render",
            "--preset",
            "fig7-height",
            "--epochs",
            "10",
            "--out",
            frames.to_str().expect("utf-8"),
        ],
        16 * 1024,
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    // Both frames (epochs 0 and 10) are too large; two writers encode them at once, and the
    // error names whichever failed first.
    let named_frame = ["frame_000000.png", "frame_000010.png"]
        .iter()
        .any(|frame| stderr(&o).contains(frame));
    assert!(
        named_frame && stderr(&o).contains("File too large"),
        "the frame and the cause, not only that the writers stopped: {}",
        stderr(&o)
    );
    assert_eq!(temp_files(&frames), Vec::<String>::new());
    assert!(!frames.join("final.png").exists());
}

/// A render's GIF written into its own `--out` is one of its files: the next render there
/// replaces it as it replaces the frames, while a user's GIF of that name needs `--force`.
#[test]
fn a_render_s_own_gif_in_its_directory_does_not_block_the_next() {
    if drivers::no_adapter() {
        return;
    }
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("frames");
    let out_str = out.to_str().expect("utf-8");
    let gif = out.join("anim.gif");
    let gif_str = gif.to_str().expect("utf-8");
    let render = |extra: &[&str]| {
        let mut args = vec![
            "render",
            "--preset",
            "fig7-height",
            "--epochs",
            "20",
            "--every",
            "10",
            "--size",
            "64x48",
            "--gif",
            gif_str,
            "--out",
            out_str,
        ];
        args.extend_from_slice(extra);
        babble(&args)
    };
    let o = render(&[]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(gif.exists());
    let o = render(&[]);
    assert!(o.status.success(), "its own GIF: {}", stderr(&o));
    assert_eq!(
        names(&out),
        [
            "anim.gif",
            "final.png",
            "frame_000000.png",
            "frame_000010.png",
            "frame_000020.png"
        ]
    );
    // The user's own GIF at that path is theirs: refused without --force.
    std::fs::write(&gif, "my animation").expect("write");
    let o = render(&[]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("anim.gif"), "{}", stderr(&o));
    assert_eq!(std::fs::read(&gif).ok(), Some(b"my animation".to_vec()));
}
