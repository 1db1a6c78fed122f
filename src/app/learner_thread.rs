//! The learner thread: steps its trial (epochs, or samples online) on its speed's schedule
//! (`pace`) and publishes snapshots for the UI, keeping log-spaced ones in its history
//! (`history`).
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
use crate::experiment::restart::needs_new_learner;
use crate::experiment::session::Session;
use crate::experiment::stepped_trial::{SteppedTrial, TrialState};

use super::compared_learner::ComparedLearner;
use super::history::{History, SESSION_MOMENTS};

pub use super::pace::Speed;

#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// New settings: applied live unless `needs_new_learner` says the learner restarts.
    Apply(Box<Config>),
    Run,
    Pause,
    /// Exactly one step (an epoch, or a sample online), then paused.
    Step,
    /// A fresh learner with the current settings.
    Reset,
    Speed(Speed),
    /// Compare mode on (a second learner of this config, and this one, both from epoch 0) or
    /// off (the compared learner goes; this one carries on).
    Compare(Option<Box<Config>>),
    /// Go on from a saved session (its config and learner), alone: compare mode ends.
    Resume(Box<Session>),
}

/// How a learner thread starts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Start {
    pub running: bool,
    pub speed: Speed,
    /// Snapshots published per second at most (the window's frame rate).
    pub publish_hz: f64,
    /// Pause on reaching this epoch; given at the start, so no epoch runs before it is known.
    pub pause_at: Option<u64>,
}

/// What the learner last published.
#[derive(Clone, Debug)]
pub struct Published {
    pub snapshot: Arc<Snapshot>,
    pub config: Config,
    pub running: bool,
    pub speed: Speed,
    pub epochs_per_sec: f64,
    /// Set when the learner panicked; it then waits for a reset.
    pub panic: Option<String>,
    /// In compare mode, the compared learner at the same epoch.
    pub compared: Option<ComparedPublished>,
    /// The learner's state at `snapshot`, for saving the session.
    pub state: Arc<TrialState>,
}

/// What the compared learner last published, with the main learner's publication.
#[derive(Clone, Debug)]
pub struct ComparedPublished {
    pub snapshot: Arc<Snapshot>,
    pub config: Config,
}

pub struct LearnerThread {
    commands: Sender<Command>,
    shared: Arc<Mutex<Published>>,
    history: Arc<Mutex<History>>,
    compared_history: Arc<Mutex<History>>,
    handle: Option<JoinHandle<()>>,
}

impl LearnerThread {
    /// Starts a learner for `config`; `repaint` is called after each publish.
    pub fn spawn(config: Config, start: Start, repaint: impl Fn() + Send + 'static) -> Self {
        let trial = SteppedTrial::new(&config, 0);
        Self::spawn_from(config, trial, Vec::new(), start, repaint)
    }

    /// Starts a learner thread on `trial` (of `config`), wherever it is, with `earlier` (a
    /// loaded session's saved moments) in its history before the trial's own.
    pub fn spawn_from(
        config: Config,
        trial: SteppedTrial,
        earlier: Vec<Snapshot>,
        start: Start,
        repaint: impl Fn() + Send + 'static,
    ) -> Self {
        // Already at the epoch to pause at (a session saved there): not one epoch past it.
        let running = start.running && start.pause_at != Some(trial.steps());
        let shared = Arc::new(Mutex::new(Published {
            snapshot: Arc::new(trial.snapshot()),
            config: config.clone(),
            running,
            speed: start.speed,
            epochs_per_sec: 0.0,
            panic: None,
            compared: None,
            state: Arc::new(trial.state()),
        }));
        let (commands, receiver) = channel();
        let now = Instant::now();
        let history = Arc::new(Mutex::new(History::default()));
        if let Ok(mut h) = history.lock() {
            h.restore(history_from(earlier, &trial));
        }
        let compared_history = Arc::new(Mutex::new(History::default()));
        let steps = trial.steps();
        let mut state = State {
            history: Arc::clone(&history),
            compared_history: Arc::clone(&compared_history),
            compared: None,
            config,
            trial,
            running,
            speed: start.speed,
            schedule_from: now,
            epochs_per_sec: 0.0,
            rate_window: (now, steps),
            next_publish: now,
            publish_period: Duration::from_secs_f64(1.0 / start.publish_hz.max(1.0)),
            unpublished: false,
            pause_at: start.pause_at,
        };
        // A session's learner goes on from its step at the speed's pace there, rather than
        // waiting for the schedule to reach it.
        state.rebase_schedule();
        let thread_shared = Arc::clone(&shared);
        let handle = std::thread::Builder::new()
            .name("babble-learner".into())
            .spawn(move || run(state, receiver, thread_shared, repaint))
            .ok();
        Self {
            commands,
            shared,
            history,
            compared_history,
            handle,
        }
    }

    pub fn send(&self, command: Command) {
        // A send fails only once the thread is gone, which `latest().panic` reports.
        let _ = self.commands.send(command);
    }

    /// The snapshots kept so far (cheap: they are shared).
    pub fn history(&self) -> History {
        match self.history.lock() {
            Ok(h) => h.clone(),
            Err(poisoned) => poisoned.into_inner().clone(),
        }
    }

    /// The compared learner's kept snapshots (empty unless comparing).
    pub fn compared_history(&self) -> History {
        match self.compared_history.lock() {
            Ok(h) => h.clone(),
            Err(poisoned) => poisoned.into_inner().clone(),
        }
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
    trial: SteppedTrial,
    /// Shared with the window's timeline.
    history: Arc<Mutex<History>>,
    /// Compare mode's learner, stepped epoch for epoch with this one.
    compared: Option<ComparedLearner>,
    compared_history: Arc<Mutex<History>>,
    running: bool,
    speed: Speed,
    /// When the speed's schedule would have been at epoch 0: moved whenever the learner
    /// resumes, restarts or changes speed, so the schedule goes on from the current epoch.
    schedule_from: Instant,
    epochs_per_sec: f64,
    rate_window: (Instant, u64),
    pause_at: Option<u64>,
    /// When to publish next, on a fixed schedule, so the window gets new snapshots at an even
    /// rate rather than drifting below it by an epoch each time.
    next_publish: Instant,
    publish_period: Duration,
    /// Epochs learned since the last publication.
    unpublished: bool,
}

impl State {
    /// A new learner: its history starts again.
    fn restart(&mut self) {
        self.trial = SteppedTrial::new(&self.config, 0);
        if let Ok(mut h) = self.history.lock() {
            h.clear();
            h.offer_trial(&self.trial);
        }
        if let Some(c) = &mut self.compared {
            c.restart();
        }
        self.rebase_schedule();
    }

    /// One step of this learner (an epoch, or a sample online) and the compared one's
    /// steps up to it.
    fn step(&mut self) {
        let next = self.trial.steps() + 1;
        self.trial.advance_to(next);
        self.remember();
        if let Some(c) = &mut self.compared {
            c.keep_up_with(&self.trial);
        }
    }

    /// Keeps the current epoch in the history if it is one it keeps.
    fn remember(&mut self) {
        let epoch = self.trial.steps();
        if History::keeps(epoch)
            && let Ok(mut h) = self.history.lock()
        {
            h.offer_trial(&self.trial);
        }
    }

    /// Puts the schedule where it is due at the current epoch, from now.
    fn rebase_schedule(&mut self) {
        let ahead = self.speed.seconds_to(self.trial.steps() as f64);
        let now = Instant::now();
        self.schedule_from = now
            .checked_sub(Duration::from_secs_f64(ahead))
            .unwrap_or(now);
    }

    /// When `epoch` is due on the schedule.
    fn due_time(&self, epoch: u64) -> Instant {
        let after = self.speed.seconds_to(epoch as f64);
        // Beyond about 30 years: never, in practice.
        let after = Duration::from_secs_f64(after.clamp(0.0, 1e9));
        self.schedule_from + after
    }

    /// Whether the schedule wants another epoch by `now`.
    fn behind(&self, now: Instant) -> bool {
        let due = self
            .speed
            .epochs_after((now - self.schedule_from).as_secs_f64());
        (self.trial.steps() as f64) < due.floor()
    }
}

/// What the learner does after a while of learning.
enum Next {
    /// Publish what was learned.
    Publish,
    /// Nothing is due yet: wait this long (for a command or the schedule).
    Wait(Duration),
}

fn run(
    mut state: State,
    commands: Receiver<Command>,
    shared: Arc<Mutex<Published>>,
    repaint: impl Fn(),
) {
    let mut panicked = false;
    let mut was_running = state.running;
    loop {
        // Paused or broken: wait for a command without spinning.
        if !state.running || panicked {
            was_running = false;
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
        if !was_running {
            // Resumed: the schedule goes on from here, rather than rushing to catch up.
            state.rebase_schedule();
            was_running = true;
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
        let outcome = catch_unwind(AssertUnwindSafe(|| learn_a_while(&mut state)));
        let wait = match outcome {
            Ok(Next::Wait(wait)) => wait,
            Ok(Next::Publish) => {
                panicked = finish(Ok(()), &mut state, &shared, &repaint);
                continue;
            }
            Err(e) => {
                panicked = finish(Err(e), &mut state, &shared, &repaint);
                continue;
            }
        };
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
    let compared = state.compared.as_ref().map(|c| ComparedPublished {
        snapshot: Arc::new(c.snapshot()),
        config: c.config.clone(),
    });
    let published = Published {
        snapshot,
        config: state.config.clone(),
        running: state.running,
        speed: state.speed,
        epochs_per_sec: state.epochs_per_sec,
        panic: panic.clone(),
        compared,
        state: Arc::new(state.trial.state()),
    };
    // Held only for the swap.
    if let Ok(mut p) = shared.lock() {
        *p = published;
    }
    state.unpublished = false;
    repaint();
    panic.is_some()
}

fn apply(state: &mut State, command: Command) {
    match command {
        Command::Apply(config) => {
            let config = *config;
            // `retune` follows the same rule, so it refuses nothing the rule lets through.
            let kept = !needs_new_learner(&state.config, &config) && state.trial.retune(&config);
            // Both learners restart if either must, so they stay in step.
            let compared_kept =
                (state.compared.as_mut()).is_none_or(|c| c.retune(&state.config, &config));
            state.config = config;
            if !(kept && compared_kept) {
                state.restart();
            }
        }
        Command::Run => state.running = true,
        Command::Pause => state.running = false,
        Command::Step => {
            state.running = false;
            state.step();
        }
        Command::Reset => state.restart(),
        Command::Speed(speed) => {
            state.speed = speed;
            state.rebase_schedule();
        }
        Command::Compare(Some(config)) => {
            let history = Arc::clone(&state.compared_history);
            state.compared = Some(ComparedLearner::new(*config, history));
            state.restart();
        }
        Command::Resume(session) => {
            // Checked by the window before it was sent; a session that fails here changes
            // nothing.
            if let Ok(trial) = session.trial("the session") {
                state.config = session.config.clone();
                state.trial = trial;
                state.compared = None;
                if let Ok(mut h) = state.compared_history.lock() {
                    h.clear();
                }
                let moments = history_from(
                    session.moment_snapshots(state.trial.steps(), SESSION_MOMENTS),
                    &state.trial,
                );
                if let Ok(mut h) = state.history.lock() {
                    h.restore(moments);
                }
                state.rebase_schedule();
            }
        }
        Command::Compare(None) => {
            state.compared = None;
            if let Ok(mut h) = state.compared_history.lock() {
                h.clear();
            }
        }
    }
}

/// A history going on from `trial`: the moments saved before its epoch, then its own.
fn history_from(mut saved: Vec<Snapshot>, trial: &SteppedTrial) -> Vec<Snapshot> {
    saved.retain(|m| m.epoch < trial.steps());
    saved.push(trial.snapshot());
    saved
}

/// Epochs as the schedule has them due, publishing at most once a publishing period.
fn learn_a_while(state: &mut State) -> Next {
    let period = state.publish_period;
    if state.next_publish + period < Instant::now() {
        // Back from a pause, a command or a stall: start the publishing schedule afresh.
        state.next_publish = Instant::now() + period;
    }
    loop {
        let now = Instant::now();
        if state.unpublished && now >= state.next_publish {
            state.next_publish += period;
            return Next::Publish;
        }
        if !state.behind(now) {
            let due = state.due_time(state.trial.steps() + 1);
            let wake = if state.unpublished {
                due.min(state.next_publish)
            } else {
                due
            };
            return Next::Wait(wake.saturating_duration_since(now));
        }
        state.step();
        state.unpublished = true;
        measure_rate(state);
        if state.trial.diverged_at().is_some() || state.pause_at == Some(state.trial.steps()) {
            state.running = false;
            return Next::Publish;
        }
    }
}

/// Epochs per second over the last half second or more.
fn measure_rate(state: &mut State) {
    let (since, epochs) = state.rate_window;
    let elapsed = since.elapsed().as_secs_f64();
    if elapsed >= 0.5 {
        state.epochs_per_sec = (state.trial.steps().saturating_sub(epochs)) as f64 / elapsed;
        state.rate_window = (Instant::now(), state.trial.steps());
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
        let start = Start {
            running: false,
            speed: Speed::Max,
            publish_hz: 60.0,
            pause_at: None,
        };
        let thread = LearnerThread::spawn(base.clone(), start, || {});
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
    fn a_learner_started_with_an_epoch_to_pause_at_stops_exactly_there() {
        let config = load("fig7-height", &[]);
        for run in 0..5 {
            let start = Start {
                running: true,
                speed: Speed::Max,
                publish_hz: 60.0,
                pause_at: Some(40 + run),
            };
            let thread = LearnerThread::spawn(config.clone(), start, || {});
            let begun = Instant::now();
            let published = loop {
                let p = thread.latest();
                if !p.running {
                    break p;
                }
                assert!(begun.elapsed() < Duration::from_secs(20), "never paused");
                std::thread::sleep(Duration::from_millis(2));
            };
            assert_eq!(published.snapshot.epoch, 40 + run);
            std::thread::sleep(Duration::from_millis(50));
            assert_eq!(thread.latest().snapshot.epoch, 40 + run, "and stays there");
        }
    }

    #[test]
    fn the_panels_restart_warning_is_what_the_learner_thread_does() {
        const CONDITIONED: &[&str] = &["input_conditioning=targets"];
        const ONLINE: &[&str] = &["learning=online"];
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
            ("fig7-height", &[], &["learning=online"], true),
            ("fig7-height", ONLINE, &["movement_steps=10"], true),
            ("fig7-height", ONLINE, &["exploration_sigma=0.2"], true),
            ("fig7-height", ONLINE, &["goal_selection=error"], true),
            ("fig7-height", ONLINE, &["learning_rate=0.3"], true),
            ("fig7-height", ONLINE, &["samples=2000"], false),
            ("fig7-height", ONLINE, &["variations=7"], false),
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
