//! With `BABBLE_STATS` set, the window prints frames/s, epochs/s and resident memory to stderr
//! every 10 s: how its speed is measured.

use std::time::Instant;

use super::learner_thread::Published;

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

    /// Prints the rates once 10 s have passed, and starts the next window; `frames` is the
    /// number of frames drawn so far.
    pub fn report(&mut self, frames: u64, published: &Published) {
        if std::env::var_os("BABBLE_STATS").is_none() {
            return;
        }
        let elapsed = self.since.elapsed().as_secs_f64();
        if elapsed < 10.0 {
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
            "stats: {:.1} frames/s, {:.0} epochs/s, epoch {}, rss {rss_kib}",
            (frames - self.frames) as f64 / elapsed,
            published.snapshot.epoch.saturating_sub(self.epoch) as f64 / elapsed,
            published.snapshot.epoch
        );
        *self = Self::starting_at(frames, published.snapshot.epoch);
    }
}
