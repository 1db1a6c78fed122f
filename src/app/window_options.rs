//! How the window runs: its automatic screenshot and exit, its frame rate, the learner's speed,
//! a saved session to go on from and a second learner to compare with.

use std::path::PathBuf;

use crate::experiment::Config;
use crate::experiment::session::Session;

use super::frame_clock::DEFAULT_FRAMES_PER_SEC;
use super::pace::Speed;

/// How the window runs.
#[derive(Clone, Debug)]
pub struct WindowOptions {
    pub auto: AutoExit,
    /// Frames drawn, and snapshots published, per second while the learner runs.
    pub frames_per_sec: f64,
    /// How fast the learner starts.
    pub speed: Speed,
    /// A saved session to go on from (its config is the one the window gets).
    pub session: Option<Session>,
    /// The learner starts paused.
    pub paused: bool,
    /// The window opens in reach mode.
    pub reach: bool,
    /// The window opens in compare mode, the second learner with this config.
    pub compare: Option<Config>,
}

impl Default for WindowOptions {
    fn default() -> Self {
        Self {
            auto: AutoExit::default(),
            frames_per_sec: DEFAULT_FRAMES_PER_SEC,
            speed: Speed::default(),
            session: None,
            paused: false,
            reach: false,
            compare: None,
        }
    }
}

/// What `--screenshot` with `--exit-after-epochs` or `--exit-after-seconds` asks for.
#[derive(Clone, Debug, Default)]
pub struct AutoExit {
    pub screenshot: Option<PathBuf>,
    pub after: Option<ExitAfter>,
}

/// When the window saves its screenshot and quits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ExitAfter {
    /// Once the learner is paused at exactly this epoch.
    Epochs(u64),
    /// After this many seconds of wall time from the window's start, whatever the epoch.
    Seconds(f64),
}

impl AutoExit {
    /// The epoch the learner must pause at, if the window quits at one.
    pub fn pause_at(&self) -> Option<u64> {
        match self.after {
            Some(ExitAfter::Epochs(n)) => Some(n),
            _ => None,
        }
    }
}
