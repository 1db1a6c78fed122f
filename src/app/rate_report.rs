//! With `BABBLE_STATS` set, the window prints frames/s, epochs/s and resident memory to stderr
//! every 10 s: how its speed is measured. `examples/empty_window.rs` prints the same line, so
//! `scripts/frame-rate-ratio.sh` reads both windows alike.

use std::time::Instant;

use super::learner_thread::Published;

/// How long each measuring window lasts.
pub const REPORT_EVERY_S: f64 = 10.0;

/// One measuring window: since when, and the frame and epoch it started at.
pub struct RateReport {
    since: Instant,
    frames: u64,
    epoch: u64,
}

impl RateReport {
    pub fn starting_at(frames: u64, epoch: u64) -> Self {
        Self {
            since: Instant::now(),
            frames,
            epoch,
        }
    }

    /// With `BABBLE_STATS` set, prints the rates once 10 s have passed, and starts the next
    /// window; `frames` is the number of frames drawn so far.
    pub fn report(&mut self, frames: u64, published: &Published) {
        if std::env::var_os("BABBLE_STATS").is_none() {
            return;
        }
        self.report_at_epoch(frames, published.snapshot.epoch);
    }

    /// Prints the rates once 10 s have passed, and starts the next window; `frames` is the
    /// number of frames drawn so far and `epoch` the learner's.
    pub fn report_at_epoch(&mut self, frames: u64, epoch: u64) {
        let elapsed = self.since.elapsed().as_secs_f64();
        if elapsed < REPORT_EVERY_S {
            return;
        }
        let rss_kib = std::fs::read_to_string("/proc/self/status")
            .ok()
            .and_then(|s| {
                s.lines()
                    .find_map(|l| l.strip_prefix("VmRSS:").map(|v| v.trim().to_string()))
            })
            .unwrap_or_default();
        // Both rates over the whole window, not the learner's last half second.
        eprintln!(
            "stats: {:.1} frames/s, {:.0} epochs/s, epoch {epoch}, rss {rss_kib}",
            frames.saturating_sub(self.frames) as f64 / elapsed,
            epoch.saturating_sub(self.epoch) as f64 / elapsed,
        );
        *self = Self::starting_at(frames, epoch);
    }
}
