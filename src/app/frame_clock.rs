//! The window's frame clock: ticks a fixed number of times a second (60 unless `babble gui
//! --fps` says otherwise) on a fixed schedule.
//!
//! A display with vertical sync paces frames by itself; a virtual one (Xvfb) or a software
//! adapter with no vsync does not, and the window would then draw as fast as it can, taking the
//! cores the learner runs on to draw frames no display shows. While the learner runs, every
//! repaint is asked for at the next tick. A late frame is made up at once, so a slow frame now
//! and then does not lower the rate; one more than a period late starts the schedule afresh.

use std::sync::Mutex;
use std::time::{Duration, Instant};

/// A common display's refresh rate.
pub const DEFAULT_FRAMES_PER_SEC: f64 = 60.0;

/// The shortest delay asked of egui: a zero delay makes it paint two frames, not one.
const AT_ONCE: Duration = Duration::from_micros(1);

#[derive(Debug)]
pub struct FrameClock {
    period: Duration,
    next: Mutex<Instant>,
}

impl FrameClock {
    /// A clock ticking `frames_per_sec` (at least 1) times a second.
    pub fn new(frames_per_sec: f64) -> Self {
        Self {
            period: Duration::from_secs_f64(1.0 / frames_per_sec.max(1.0)),
            next: Mutex::new(Instant::now()),
        }
    }

    /// How long until the next tick (never zero: see `AT_ONCE`).
    pub fn until_next(&self) -> Duration {
        let next = self
            .next
            .lock()
            .map(|n| *n)
            .unwrap_or_else(|_| Instant::now());
        next.saturating_duration_since(Instant::now()).max(AT_ONCE)
    }

    /// Called as a frame starts: moves on to the tick after it.
    pub fn tick(&self) {
        let now = Instant::now();
        if let Ok(mut next) = self.next.lock() {
            *next = if *next + self.period < now {
                now + self.period
            } else {
                *next + self.period
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_keep_a_fixed_schedule_and_restart_after_a_stall() {
        let clock = FrameClock::new(DEFAULT_FRAMES_PER_SEC);
        let start = *clock.next.lock().unwrap();
        clock.tick();
        let first = *clock.next.lock().unwrap();
        // On time: exactly one period on, not one period from whenever the frame started.
        assert!(first >= start + clock.period);
        assert!(clock.until_next() <= clock.period);
        // Far behind (a stall): the schedule restarts from now instead of bursting frames.
        *clock.next.lock().unwrap() = Instant::now() - 5 * clock.period;
        clock.tick();
        assert!(clock.until_next() > clock.period / 2);
    }
}
