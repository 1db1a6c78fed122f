//! `--screenshot` with `--exit-after-epochs N` (the learner pauses at exactly N) or
//! `--exit-after-seconds S`: the window saves itself as it shows that moment, with `PATH.json`
//! saying what it shows, and quits. A learner that can no longer reach epoch N (it diverged or
//! failed) ends the window with status 1 and a line saying why, rather than waiting forever.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use crate::engine::learn::stages::StageBounds;
use crate::experiment::output::write_atomic;

use super::learner_thread::Published;
use super::screenshots::{SavedShot, Screenshots};
use super::window_options::{AutoExit, ExitAfter};

/// How often a window waiting to exit looks again when nothing else asks for a frame.
const WAITING_POLL: Duration = Duration::from_millis(100);

pub struct AutoScreenshot {
    asked: AutoExit,
    /// When the window started: `--exit-after-seconds` counts from here.
    started: Instant,
    requested: bool,
    /// What the screenshot shows, for its `PATH.json`.
    facts: Option<ShotFacts>,
    /// What the next frame draws instead of the newest publication: the one the screenshot
    /// must show (egui captures the frame after the one that asks).
    held: Option<Published>,
}

impl AutoScreenshot {
    pub fn new(asked: AutoExit) -> Self {
        Self {
            asked,
            started: Instant::now(),
            requested: false,
            facts: None,
            held: None,
        }
    }

    /// The moment the screenshot must show, once it is asked for (taken by the next frame).
    pub fn take_held(&mut self) -> Option<Published> {
        self.held.take()
    }

    /// Asks for the screenshot once it is due, and for frames until it is taken; until it is
    /// due, the window's clock keeps the pace.
    pub fn check(&mut self, ctx: &egui::Context, published: &Published, shots: &mut Screenshots) {
        let snap = &published.snapshot;
        let (Some(path), Some(after)) = (self.asked.screenshot.clone(), self.asked.after) else {
            return;
        };
        if self.requested {
            ctx.request_repaint();
            return;
        }
        let due = match after {
            ExitAfter::Epochs(n) => {
                let stuck = match (&published.panic, snap.diverged_at) {
                    (Some(panic), _) => Some(format!(
                        "the learner failed at epoch {}: {panic}, before",
                        snap.epoch
                    )),
                    (None, Some(at)) if snap.epoch < n => Some(format!(
                        "the learner diverged at epoch {at} (its model became non-finite), \
                         before"
                    )),
                    // Only a later session loaded meanwhile takes it there: N never comes.
                    (None, _) if snap.epoch > n => {
                        Some(format!("the learner is at epoch {}, past", snap.epoch))
                    }
                    _ => None,
                };
                if let Some(why) = stuck {
                    eprintln!(
                        "error: {why} --exit-after-epochs {n}; no screenshot saved to {}",
                        path.display()
                    );
                    std::process::exit(1);
                }
                snap.epoch == n && !published.running
            }
            ExitAfter::Seconds(s) => self.started.elapsed().as_secs_f64() >= s,
        };
        if due {
            self.requested = true;
            // The next frame, the one captured, draws this same moment.
            self.held = Some(published.clone());
            self.facts = Some(ShotFacts::of(published));
            shots.request(ctx, path, true);
            ctx.request_repaint();
            return;
        }
        // Until then the window draws at its own pace (a timed run is how its frame rate is
        // measured), with a frame when the time is up and one every `WAITING_POLL` in case
        // the learner, paused, publishes nothing more.
        let wait = match after {
            ExitAfter::Seconds(s) => {
                Duration::from_secs_f64((s - self.started.elapsed().as_secs_f64()).max(0.0))
            }
            ExitAfter::Epochs(_) => WAITING_POLL,
        };
        ctx.request_repaint_after(wait.min(WAITING_POLL));
    }

    /// The screenshot is saved: writes its facts beside it and closes the window, or ends the
    /// process with status 1 if either could not be written.
    pub fn finish(&mut self, ctx: &egui::Context, shot: SavedShot) {
        let facts = self.facts.take();
        let with_facts = shot.saved.and_then(|()| match facts {
            Some(facts) => write_facts(&shot.path, &facts),
            None => Ok(()),
        });
        if let Err(e) = with_facts {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
        ctx.send_viewport_cmd(egui::ViewportCommand::Close);
    }
}

/// What `PATH.json` says beside an automatic screenshot.
#[derive(Clone, Debug, serde::Serialize)]
struct ShotFacts {
    robot: String,
    task: &'static str,
    /// Online: samples.
    epoch: u64,
    /// The stage of batch learning, whose stages are defined by epoch.
    #[serde(skip_serializing_if = "Option::is_none")]
    stage: Option<&'static str>,
    speed: String,
    error_m: f64,
    paused: bool,
    /// "online" for an online learner.
    #[serde(skip_serializing_if = "Option::is_none")]
    learning: Option<&'static str>,
}

impl ShotFacts {
    fn of(published: &Published) -> Self {
        let snap = &published.snapshot;
        let stage = StageBounds::detect(&snap.history).stage_at(snap.epoch);
        Self {
            robot: snap.params.robot.name(),
            task: snap.params.task.name(),
            epoch: snap.epoch,
            stage: (!snap.is_online()).then(|| stage.name()),
            speed: published.speed.to_string(),
            error_m: snap.error.mean_m,
            paused: !published.running,
            learning: snap.is_online().then_some("online"),
        }
    }
}

/// The automatic screenshot's facts, as `PATH.json` beside it.
fn write_facts(png: &Path, facts: &ShotFacts) -> Result<(), String> {
    let mut name = png.as_os_str().to_owned();
    name.push(".json");
    let path = PathBuf::from(name);
    let json = serde_json::to_string_pretty(facts).map_err(|e| e.to_string())?;
    write_atomic(&path, format!("{json}\n").as_bytes()).map_err(|e| e.to_string())
}
