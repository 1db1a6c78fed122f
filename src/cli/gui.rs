//! `babble gui` (and `babble` alone): the interactive visualizer.

use std::path::PathBuf;

use clap::Args;

use babble::app::frame_clock::DEFAULT_FRAMES_PER_SEC;
use babble::app::model_start::session_of_model;
use babble::app::pace::{Speed, speed_help};
use babble::app::raster_threads::{MESA_RASTER_THREADS_VAR, raster_threads};
use babble::app::{self, AutoExit, ExitAfter, WindowOptions};
use babble::engine::text_file::read_text_file;
use babble::experiment::ConfigSource;
use babble::experiment::config::parse_override;
use babble::experiment::session::{FILE_LIMIT_BYTES, Session};
use babble::ik::IkModel;

use super::args::{UsageError, print_note, unreachable_note};

#[derive(Args)]
pub struct GuiArgs {
    /// A built-in preset (default: fig7-height, the 2-DOF height task of Fig. 5; with
    /// `--set robot=...`, none: the robot's own task).
    #[arg(long, value_name = "NAME", conflicts_with = "config")]
    pub preset: Option<String>,
    /// A TOML config file.
    #[arg(long, value_name = "FILE", conflicts_with = "session")]
    pub config: Option<PathBuf>,
    /// A session saved by the window (Export: Session): its config, and its learner going on
    /// exactly where it was.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["preset", "set"])]
    pub session: Option<PathBuf>,
    /// A model file (Export model, `babble run`'s model.json): the window opens on the config
    /// it was learned with, its model restored, paused, in Reach mode.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["preset", "config", "session", "set"])]
    pub model: Option<PathBuf>,
    /// Override a config key (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Open in compare mode: a second learner, same seed and in step, whose config is the
    /// first's with this key set too (repeatable: `--compare strategy=motor --compare
    /// variations=40`).
    #[arg(long = "compare", value_name = "KEY=VALUE", conflicts_with_all = ["session", "model"])]
    pub compare: Vec<String>,
    /// Save a screenshot of the window here (PNG), and beside it PATH.json saying what it
    /// shows (epoch, stage, speed, error_m, paused), once `--exit-after-epochs` or
    /// `--exit-after-seconds` is reached; then exit with status 0.
    #[arg(long, value_name = "PATH", requires = "exit_after")]
    pub screenshot: Option<PathBuf>,
    /// Pause the learner at exactly epoch N (sample N with `learning = "online"`), then save
    /// the screenshot and exit.
    #[arg(long, value_name = "N", requires = "screenshot", group = "exit_after")]
    pub exit_after_epochs: Option<u64>,
    /// Save the screenshot after S seconds of wall time from the window's start, whatever the
    /// epoch, and exit.
    #[arg(long, value_name = "S", requires = "screenshot", group = "exit_after", value_parser = seconds, allow_hyphen_values = true)]
    pub exit_after_seconds: Option<f64>,
    #[arg(long, value_name = "SPEED", allow_hyphen_values = true, help = format!("How fast the learner goes at the start: {} [default: normal]", speed_help()))]
    pub speed: Option<Speed>,
    /// Frames drawn (and snapshots taken) per second while learning; raise it for a faster
    /// display, or to see how many frames the window can draw (`BABBLE_STATS=1`).
    #[arg(long, value_name = "N", default_value_t = DEFAULT_FPS, value_parser = clap::value_parser!(u32).range(1..=1000))]
    pub fps: u32,
}

const DEFAULT_FPS: u32 = DEFAULT_FRAMES_PER_SEC as u32;

/// What `babble` with no subcommand runs: as `babble gui` with no options.
impl Default for GuiArgs {
    fn default() -> Self {
        Self {
            preset: None,
            config: None,
            session: None,
            model: None,
            set: Vec::new(),
            compare: Vec::new(),
            screenshot: None,
            exit_after_epochs: None,
            exit_after_seconds: None,
            speed: None,
            fps: DEFAULT_FPS,
        }
    }
}

pub fn main(args: GuiArgs) -> anyhow::Result<()> {
    let from_model = args.model.is_some();
    let session = match (&args.session, &args.model) {
        (_, Some(model)) => Some(load_model(model)?),
        (Some(session), None) => Some(load_session(session)?),
        (None, None) => None,
    };
    if let (Some(s), Some(n)) = (&session, args.exit_after_epochs) {
        // The learner only goes forward: it could never pause there.
        let at = s.state.epoch;
        if n < at {
            return Err(UsageError(format!(
                "--exit-after-epochs {n} is before the session's epoch {at}"
            ))
            .into());
        }
    }
    let mut compared = None;
    let config = match &session {
        Some(s) => s.config.clone(),
        None => {
            // The default demo is the planar arm's; a robot of the user's starts from the
            // defaults, its own task chosen for it.
            let sets_robot = args
                .set
                .iter()
                .any(|s| parse_override(s).is_ok_and(|(key, _)| key == "robot"));
            let preset = match (&args.preset, &args.config) {
                (None, None) if !sets_robot => Some("fig7-height".to_string()),
                (p, _) => p.clone(),
            };
            let source = ConfigSource {
                preset,
                file: args.config.clone(),
                overrides: args.set.clone(),
            };
            let (config, note) = source.load_with_note()?;
            print_note(note);
            print_note(unreachable_note(&config, config.reachable_share()));
            compared = compared_config(source, &args.compare)?;
            config
        }
    };
    if let Some(path) = &args.screenshot {
        // The screenshot is encoded as PNG, so its name must say so.
        let png = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("png"));
        if !png {
            return Err(UsageError(format!(
                "--screenshot {}: screenshots are PNG images; give a path ending in .png",
                path.display()
            ))
            .into());
        }
        babble::experiment::output::check_writable_target(path)
            .map_err(|e| UsageError(e.to_string()))?;
    }
    let after = match (args.exit_after_epochs, args.exit_after_seconds) {
        (Some(n), _) => Some(ExitAfter::Epochs(n)),
        (None, Some(s)) => Some(ExitAfter::Seconds(s)),
        (None, None) => None,
    };
    let auto = AutoExit {
        screenshot: args.screenshot.clone(),
        after,
    };
    leave_a_core_to_the_learner();
    let options = WindowOptions {
        auto,
        frames_per_sec: f64::from(args.fps),
        speed: args.speed.unwrap_or_default(),
        session,
        // A model opens to be looked at, unless asked to run to an epoch.
        paused: from_model && args.exit_after_epochs.is_none(),
        reach: from_model,
        compare: compared,
    };
    app::run(config, options)?;
    Ok(())
}

/// The second learner's config for `--compare`: the first's keys with `compare`'s set after
/// them; None without `--compare`.
fn compared_config(
    mut first: ConfigSource,
    compare: &[String],
) -> anyhow::Result<Option<babble::experiment::Config>> {
    if compare.is_empty() {
        return Ok(None);
    }
    first.overrides.extend(compare.iter().cloned());
    let config = first
        .load()
        .map_err(|e| UsageError(format!("--compare: {e}")))?;
    Ok(Some(config))
}

/// A session file, checked through to the learner it restores; a bad one is a usage error.
fn load_session(path: &std::path::Path) -> Result<Session, UsageError> {
    let origin = path.display().to_string();
    let text = read_text_file(path, FILE_LIMIT_BYTES, "session")
        .map_err(|e| UsageError(format!("--session: {e}")))?;
    let session =
        Session::from_toml(&text, &origin).map_err(|e| UsageError(format!("--session: {e}")))?;
    session
        .trial(&origin)
        .map_err(|e| UsageError(format!("--session: {e}")))?;
    Ok(session)
}

/// A model file, as a session of the learner holding its model; a bad one is refused by name.
fn load_model(path: &std::path::Path) -> anyhow::Result<Session> {
    let model = IkModel::load(path)?;
    let origin = path.display().to_string();
    Ok(session_of_model(&model, &origin).map_err(|e| UsageError(format!("--model: {e}")))?)
}

/// Limits a software rasterizer's threads so the learner keeps its core (see
/// `app::raster_threads`), unless the user has chosen a number.
fn leave_a_core_to_the_learner() {
    if std::env::var_os(MESA_RASTER_THREADS_VAR).is_some() {
        return;
    }
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    // SAFETY: no other thread exists yet (arguments and the config are read on this one; the
    // window and the learner start after this), so nothing reads the environment meanwhile.
    unsafe {
        std::env::set_var(
            MESA_RASTER_THREADS_VAR,
            raster_threads(cores, 1).to_string(),
        );
    }
}

/// Seconds for `--exit-after-seconds`: finite, from 0 to a day.
fn seconds(s: &str) -> Result<f64, String> {
    const DAY_S: f64 = 86_400.0;
    match s.parse::<f64>() {
        Ok(v) if (0.0..=DAY_S).contains(&v) => Ok(v),
        _ => Err(format!("give seconds from 0 to {DAY_S}")),
    }
}
