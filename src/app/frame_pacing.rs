//! When the window asks for frames: at its clock's ticks while the learner runs or publishes,
//! and none while it is minimised.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use super::frame_clock::FrameClock;

pub struct FramePacing {
    /// Asks the window for a frame after the given delay.
    repaint: Arc<dyn Fn(Duration) + Send + Sync>,
    clock: Arc<FrameClock>,
    /// Minimised: the learner's publications ask for no frames, and none are drawn.
    hidden: Arc<AtomicBool>,
}

impl FramePacing {
    /// `repaint(delay)` asks the window for a frame after `delay`.
    pub fn new(frames_per_sec: f64, repaint: impl Fn(Duration) + Send + Sync + 'static) -> Self {
        Self {
            repaint: Arc::new(repaint),
            clock: Arc::new(FrameClock::new(frames_per_sec)),
            hidden: Arc::new(AtomicBool::new(false)),
        }
    }

    /// A learner's repaint request: a frame at the window's next tick, not at once. While the
    /// window is minimised it asks for none.
    pub fn at_next_tick(&self) -> impl Fn() + Send + 'static {
        let (repaint, clock, hidden) = (
            Arc::clone(&self.repaint),
            Arc::clone(&self.clock),
            Arc::clone(&self.hidden),
        );
        move || {
            if !hidden.load(Ordering::Relaxed) {
                repaint(clock.until_next())
            }
        }
    }

    /// Says whether the window is minimised; the learner asks for no frames while it is.
    pub fn set_hidden(&self, minimised: bool) {
        self.hidden.store(minimised, Ordering::Relaxed);
    }

    /// A frame is being drawn: the clock's schedule moves on.
    pub fn tick(&self) {
        self.clock.tick();
    }

    /// Asks for a frame at the clock's next tick.
    pub fn at_next_frame(&self) {
        (self.repaint)(self.clock.until_next());
    }

    /// Asks for a frame after `delay`.
    pub fn after(&self, delay: Duration) {
        (self.repaint)(delay);
    }
}
