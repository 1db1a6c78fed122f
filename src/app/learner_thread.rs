//! The learner thread: steps epochs continuously and publishes snapshots for the UI.
//!
//! UI → learner: commands on a channel, applied at the next epoch boundary.
//! Learner → UI: the newest snapshot behind a mutex that is held only to swap an `Arc`, never
//! across an epoch or a frame; the learner asks the UI for a repaint after publishing.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::mpsc::{Receiver, RecvTimeoutError, Sender, channel};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::engine::Snapshot;
use crate::experiment::Config;
use crate::experiment::record::RecordedTrial;
use crate::experiment::restart::needs_new_learner;

/// How fast to learn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Speed {
    /// A fixed rate, from 1 epoch per second upwards.
    EpochsPerSec(f64),
    /// As fast as possible, publishing at the rate given to [`LearnerThread::spawn`].
    Max,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// New settings: applied live unless `needs_new_learner` says the learner restarts.
    Apply(Box<Config>),
    Run,
    Pause,
    /// Exactly one epoch, then paused.
    Step,
    /// A fresh learner with the current settings.
    Reset,
    Speed(Speed),
    /// Pause once the learner reaches this epoch (exactly, whatever the speed).
    PauseAt(u64),
}

/// What the learner last published.
#[derive(Clone, Debug)]
pub struct Published {
    pub snapshot: Arc<Snapshot>,
    pub config: Config,
    pub running: bool,
    pub epochs_per_sec: f64,
    /// Set when the learner panicked; it then waits for a reset.
    pub panic: Option<String>,
}

pub struct LearnerThread {
    commands: Sender<Command>,
    shared: Arc<Mutex<Published>>,
    handle: Option<JoinHandle<()>>,
}

impl LearnerThread {
    /// Starts a learner for `config`, running at `speed`; flat out it publishes `publish_hz`
    /// times a second (the window's frame rate). `repaint` is called after each publish.
    pub fn spawn(
        config: Config,
        running: bool,
        speed: Speed,
        publish_hz: f64,
        repaint: impl Fn() + Send + 'static,
    ) -> Self {
        let trial = RecordedTrial::new(&config, 0);
        let shared = Arc::new(Mutex::new(Published {
            snapshot: Arc::new(trial.snapshot()),
            config: config.clone(),
            running,
            epochs_per_sec: 0.0,
            panic: None,
        }));
        let (commands, receiver) = channel();
        let state = State {
            config,
            trial,
            running,
            speed,
            epochs_per_sec: 0.0,
            rate_window: (Instant::now(), 0),
            next_publish: Instant::now(),
            publish_period: Duration::from_secs_f64(1.0 / publish_hz.max(1.0)),
            pause_at: None,
        };
        let thread_shared = Arc::clone(&shared);
        let handle = std::thread::Builder::new()
            .name("babble-learner".into())
            .spawn(move || run(state, receiver, thread_shared, repaint))
            .ok();
        Self {
            commands,
            shared,
            handle,
        }
    }

    pub fn send(&self, command: Command) {
        // A send fails only once the thread is gone, which `latest().panic` reports.
        let _ = self.commands.send(command);
    }

    /// The newest publication (a cheap clone: the snapshot is shared).
    pub fn latest(&self) -> Published {
        match self.shared.lock() {
            Ok(p) => p.clone(),
            Err(poisoned) => poisoned.into_inner().clone(),
        }
    }
}

impl Drop for LearnerThread {
    fn drop(&mut self) {
        // Closing the channel ends the thread at its next epoch boundary.
        let (dead, _) = channel();
        self.commands = dead;
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
    }
}

struct State {
    config: Config,
    trial: RecordedTrial,
    running: bool,
    speed: Speed,
    epochs_per_sec: f64,
    rate_window: (Instant, u64),
    pause_at: Option<u64>,
    /// Flat out: when to publish next, on a fixed schedule, so the window gets new snapshots
    /// at an even rate rather than drifting below it by an epoch each time.
    next_publish: Instant,
    publish_period: Duration,
}

fn run(
    mut state: State,
    commands: Receiver<Command>,
    shared: Arc<Mutex<Published>>,
    repaint: impl Fn(),
) {
    let mut panicked = false;
    loop {
        // Paused or broken: wait for a command without spinning.
        if !state.running || panicked {
            match commands.recv_timeout(Duration::from_millis(250)) {
                Ok(c) => {
                    if matches!(c, Command::Reset) {
                        panicked = false;
                    }
                    if panicked {
                        continue;
                    }
                    let outcome = catch_unwind(AssertUnwindSafe(|| apply(&mut state, c)));
                    panicked = finish(outcome, &mut state, &shared, &repaint);
                }
                Err(RecvTimeoutError::Timeout) => {}
                Err(RecvTimeoutError::Disconnected) => return,
            }
            continue;
        }
        loop {
            match commands.try_recv() {
                Ok(c) => {
                    let outcome = catch_unwind(AssertUnwindSafe(|| apply(&mut state, c)));
                    if finish(outcome, &mut state, &shared, &repaint) {
                        panicked = true;
                    }
                }
                Err(std::sync::mpsc::TryRecvError::Empty) => break,
                Err(std::sync::mpsc::TryRecvError::Disconnected) => return,
            }
        }
        if panicked || !state.running {
            continue;
        }
        let started = Instant::now();
        let outcome = catch_unwind(AssertUnwindSafe(|| learn_a_while(&mut state)));
        panicked = finish(outcome, &mut state, &shared, &repaint);
        if let Speed::EpochsPerSec(rate) = state.speed {
            let period = Duration::from_secs_f64(1.0 / rate.clamp(1.0, 1e6));
            let wait = period.saturating_sub(started.elapsed());
            // Sleep in the channel so a command still arrives at once.
            match commands.recv_timeout(wait) {
                Ok(c) => {
                    let outcome = catch_unwind(AssertUnwindSafe(|| apply(&mut state, c)));
                    panicked |= finish(outcome, &mut state, &shared, &repaint);
                }
                Err(RecvTimeoutError::Timeout) => {}
                Err(RecvTimeoutError::Disconnected) => return,
            }
        }
    }
}

/// Publishes after a step or command; records a panic. Returns whether it panicked.
fn finish(
    outcome: std::thread::Result<()>,
    state: &mut State,
    shared: &Mutex<Published>,
    repaint: &impl Fn(),
) -> bool {
    let panic = outcome.err().map(|e| {
        e.downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| e.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "the learner stopped unexpectedly".to_string())
    });
    if panic.is_some() {
        state.running = false;
    }
    let snapshot = Arc::new(state.trial.snapshot());
    let published = Published {
        snapshot,
        config: state.config.clone(),
        running: state.running,
        epochs_per_sec: state.epochs_per_sec,
        panic: panic.clone(),
    };
    // Held only for the swap.
    if let Ok(mut p) = shared.lock() {
        *p = published;
    }
    repaint();
    panic.is_some()
}

fn apply(state: &mut State, command: Command) {
    match command {
        Command::Apply(config) => {
            let config = *config;
            // `retune` follows the same rule, so it refuses nothing the rule lets through.
            let kept = !needs_new_learner(&state.config, &config) && state.trial.retune(&config);
            state.config = config;
            if !kept {
                state.trial = RecordedTrial::new(&state.config, 0);
            }
        }
        Command::Run => state.running = true,
        Command::Pause => state.running = false,
        Command::Step => {
            state.running = false;
            let next = state.trial.epoch() + 1;
            state.trial.advance_to(next);
        }
        Command::Reset => state.trial = RecordedTrial::new(&state.config, 0),
        Command::Speed(speed) => state.speed = speed,
        Command::PauseAt(epoch) => {
            state.pause_at = Some(epoch);
            if state.trial.epoch() >= epoch {
                state.running = false;
            }
        }
    }
}

/// One epoch at a fixed rate; flat out, epochs until the next publishing time.
fn learn_a_while(state: &mut State) {
    let period = state.publish_period;
    let now = Instant::now();
    if state.next_publish + period < now {
        // Back from a pause, a command or a stall: start the schedule afresh.
        state.next_publish = now + period;
    }
    loop {
        let next = state.trial.epoch() + 1;
        state.trial.advance_to(next);
        if state.trial.learner().diverged_at().is_some()
            || state.pause_at == Some(state.trial.epoch())
        {
            state.running = false;
            break;
        }
        if matches!(state.speed, Speed::EpochsPerSec(_)) || Instant::now() >= state.next_publish {
            break;
        }
    }
    if state.speed == Speed::Max {
        state.next_publish += period;
    }
    let (since, epochs) = state.rate_window;
    let elapsed = since.elapsed().as_secs_f64();
    if elapsed >= 0.5 {
        state.epochs_per_sec = (state.trial.epoch().saturating_sub(epochs)) as f64 / elapsed;
        state.rate_window = (Instant::now(), state.trial.epoch());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::ConfigSource;

    fn load(preset: &str, sets: &[&str]) -> Config {
        ConfigSource::preset(preset, sets).load().expect("valid")
    }

    /// Steps a paused learner on `base` to epoch 3, applies `next`, and says whether the
    /// learner restarted (back at epoch 0) rather than keeping its model.
    fn thread_restarts(base: &Config, next: &Config) -> bool {
        let thread = LearnerThread::spawn(base.clone(), false, Speed::Max, 60.0, || {});
        for _ in 0..3 {
            thread.send(Command::Step);
        }
        thread.send(Command::Apply(Box::new(next.clone())));
        let start = Instant::now();
        loop {
            let published = thread.latest();
            if published.config == *next {
                assert!(published.panic.is_none(), "{:?}", published.panic);
                return match published.snapshot.epoch {
                    0 => true,
                    3 => false,
                    other => panic!("the learner is at epoch {other}"),
                };
            }
            assert!(
                start.elapsed() < Duration::from_secs(20),
                "the learner never applied the config"
            );
            std::thread::sleep(Duration::from_millis(5));
        }
    }

    #[test]
    fn the_panels_restart_warning_is_what_the_learner_thread_does() {
        const CONDITIONED: &[&str] = &["input_conditioning=targets"];
        // (preset, its base keys, the keys changed, whether a new learner is needed)
        let cases: &[(&str, &[&str], &[&str], bool)] = &[
            ("fig7-height", &[], &["task=position"], true),
            ("fig7-height", &[], &["joints=3"], true),
            ("fig7-height", &[], &["degree=4"], true),
            ("fig7-height", &[], &["seed=2"], true),
            ("fig7-height", &[], &["segments_m=[0.6, 0.4]"], true),
            ("fig7-height", &[], &["joint_limits_rad=[-2.0, 2.0]"], true),
            ("fig10-humanoid", &[], &["normalise_joints=false"], true),
            ("fig7-height", &[], &["observe=[\"x\"]"], true),
            ("fig7-height", &[], CONDITIONED, true),
            (
                "fig7-height",
                CONDITIONED,
                &["targets_y=[-0.5, 0.5, 11]"],
                true,
            ),
            (
                "fig8-position",
                &[],
                &["joints=4", "home_rad=[0.1, 0.2, 0.3, 0.4]"],
                true,
            ),
            ("fig7-height", &[], &["targets_y=[-0.5, 0.5, 11]"], false),
            ("fig7-height", &[], &["home_rad=[0.1, 0.2]"], false),
            ("fig7-height", &[], &["range_rad=0.5"], false),
            ("fig7-height", &[], &["variations=7"], false),
            ("fig7-height", &[], &["learning_rate=0.05"], false),
            ("fig7-height", &[], &["strategy=motor"], false),
            ("fig7-height", &[], &["solver=least-squares"], false),
            ("fig7-height", &[], &["noise_effector_m=0.01"], false),
            ("fig7-height", &[], &["noise_joint_rad=0.01"], false),
            ("fig7-height", &[], &["variation_amplitude=peak"], false),
            ("fig7-height", &[], &["gradient_scale=samples"], false),
            ("fig7-height", &[], &["path_steps=40"], false),
            (
                "fig7-height",
                &[],
                &["epochs=50", "trials=2", "eval_every=5"],
                false,
            ),
            ("fig8-position", &[], &["waypoints=9", "steps=3"], false),
        ];
        for (preset, base_sets, changes, expected) in cases {
            let base = load(preset, base_sets);
            let next = load(preset, &[*base_sets, *changes].concat());
            assert_ne!(base, next, "{changes:?} changes the config");
            assert_eq!(
                needs_new_learner(&base, &next),
                *expected,
                "the panel's warning for {changes:?}"
            );
            assert_eq!(
                thread_restarts(&base, &next),
                *expected,
                "what the learner thread does for {changes:?}"
            );
        }
        let (planar, humanoid) = (load("fig8-position", &[]), load("fig10-humanoid", &[]));
        assert!(needs_new_learner(&planar, &humanoid));
        assert!(thread_restarts(&planar, &humanoid), "another robot");
    }
}
