//! The window: controls on the left, the frame (the same views as headless frames) in the
//! middle, drawn from the newest snapshot every frame without waiting for the learner.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use crate::engine::pose_towards;
use crate::engine::stages::{self, StageBounds};
use crate::engine::{Snapshot, Task};
use crate::experiment::output::write_atomic;
use crate::experiment::record::RecordedTrial;
use crate::experiment::restart::needs_new_learner;
use crate::experiment::session::{self, Session};
use crate::experiment::{Config, preset};
use crate::render::encoder::encode_png;
use crate::render::scene3d::CameraChoice;
use crate::render::views::learning_curve::ComparedCurve;
use crate::render::views::{workspace, workspace3d};
use crate::render::{FrameOptions, View, frame};

use super::camera_control;
use super::compare::Variant;
use super::controls;
use super::curve_notes::{self, CurveNotes};
use super::draft;
use super::exports;
use super::frame_clock::{DEFAULT_FRAMES_PER_SEC, FrameClock};
use super::joint_view_picker;
use super::keys::{self, KeyAction};
use super::learner_thread::{Command, ComparedPublished, LearnerThread, Published, Speed, Start};
use super::slow_motion::SlowMotion;
use super::speed_picker;
use super::timeline::{REPLAY_STEP, Timeline};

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
}

impl Default for WindowOptions {
    fn default() -> Self {
        Self {
            auto: AutoExit::default(),
            frames_per_sec: DEFAULT_FRAMES_PER_SEC,
            speed: Speed::default(),
            session: None,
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

/// On the way to one epoch in slow motion.
enum SlowPending {
    None,
    /// Waiting for the learner to pause.
    Pausing,
    /// Waiting for the epoch after this one.
    Stepping(Arc<Snapshot>),
}

/// What a drag in the 2-D workspace does, decided where it starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Drag2d {
    /// From the home posture's tip: pose it.
    Pose,
    Pan,
}

/// How near the home posture's tip a drag must start to pose it, in points.
const TIP_GRAB_PT: f32 = 16.0;
/// The wheel's zoom: e to the power of this per point scrolled.
const ZOOM_PER_SCROLL_PT: f32 = 0.004;

/// The moment a frame shows, and the compared learner's at the same epoch.
type OnScreen = (Arc<Snapshot>, Option<(Variant, Arc<Snapshot>)>);

pub struct BabbleApp {
    learner: LearnerThread,
    /// What the compared learner differs in (the picker's choice).
    compare_variant: Variant,
    /// Compare mode asked for, waiting for the user to agree that both learners restart.
    compare_prompt: Option<Variant>,
    /// Asks the window for a frame after the given delay.
    repaint: Arc<dyn Fn(Duration) + Send + Sync>,
    clock: Arc<FrameClock>,
    draft: Config,
    applied: Config,
    speed: Speed,
    /// When the window started: `--exit-after-seconds` counts from here.
    started: Instant,
    /// Minimised: the learner's publications ask for no frames, and none are drawn.
    hidden: Arc<AtomicBool>,
    /// What the next frame draws instead of the newest publication: the one a requested
    /// screenshot must show (egui captures the frame after the one that asks).
    held: Option<Published>,
    /// Which kept moment the views show (or live).
    timeline: Timeline,
    /// The epoch of the snapshot the last frame drew.
    drawn_epoch: u64,
    /// The previous run's curve and this run's setting changes, for the learning curve.
    curve_notes: CurveNotes,
    /// Presentation: no panel and no timeline.
    presenting: bool,
    /// One view filling the frame (keys 1, 2, 3), or all three.
    maximised: Option<View>,
    /// The list of keys (H) is open.
    help_open: bool,
    options: FrameOptions,
    probe: Option<[f64; 2]>,
    /// The target lattice point clicked in the 3-D workspace.
    probe_3d: Option<Vec<f64>>,
    frame: u64,
    auto: AutoExit,
    /// What the automatic screenshot shows, for its `PATH.json`.
    shot_facts: Option<ShotFacts>,
    screenshot_requested: bool,
    /// Where the next screenshot goes, and whether to quit after saving it.
    pending_screenshot: Option<(PathBuf, bool)>,
    /// Filled by egui's screenshot callback after the frame is presented.
    screenshot_slot: Arc<Mutex<Option<Arc<egui::ColorImage>>>>,
    message: Option<String>,
    /// One epoch in slow motion, when shown.
    slow_motion: Option<SlowMotion>,
    /// Slow motion asked for: the learner pausing, or stepping from this snapshot.
    slow_pending: SlowPending,
    /// What the current drag in the 2-D workspace does.
    drag_2d: Option<Drag2d>,
    /// Where the last frame drew the 2-D workspace's data.
    workspace_plot_2d: Option<crate::render::plot::Plot>,
    /// The session file to load, as typed.
    session_file: String,
    /// Where exports go, as typed.
    export_folder: String,
    /// What the last frame showed (and the compared learner's moment), for exports.
    on_screen: Option<OnScreen>,
    /// Why the panel's last edit was undone (it broke a rule of the config).
    refused: Option<String>,
    /// What the current `BABBLE_STATS` window has counted.
    rates: RateWindow,
}

impl BabbleApp {
    /// `repaint(delay)` asks the window for a frame after `delay`.
    pub fn new(
        config: Config,
        options: WindowOptions,
        repaint: impl Fn(Duration) + Send + Sync + 'static,
    ) -> Self {
        let WindowOptions {
            auto,
            frames_per_sec,
            speed,
            session,
        } = options;
        let repaint: Arc<dyn Fn(Duration) + Send + Sync> = Arc::new(repaint);
        let clock = Arc::new(FrameClock::new(frames_per_sec));
        let hidden = Arc::new(AtomicBool::new(false));
        let pause_at = match auto.after {
            Some(ExitAfter::Epochs(n)) => Some(n),
            _ => None,
        };
        let start = Start {
            running: true,
            speed,
            publish_hz: frames_per_sec,
            pause_at,
        };
        let trial = session
            .and_then(|s| s.trial("the session").ok())
            .unwrap_or_else(|| RecordedTrial::new(&config, 0));
        let learner = LearnerThread::spawn_from(
            config.clone(),
            trial,
            start,
            at_next_tick(&repaint, &clock, &hidden),
        );
        Self {
            learner,
            compare_variant: Variant::Motor,
            compare_prompt: None,
            repaint,
            clock,
            draft: config.clone(),
            applied: config,
            speed,
            started: Instant::now(),
            hidden,
            held: None,
            timeline: Timeline::default(),
            drawn_epoch: 0,
            curve_notes: CurveNotes::default(),
            presenting: false,
            maximised: None,
            help_open: false,
            // The window teaches: it says what its marks mean until asked not to.
            options: FrameOptions {
                show_legend: true,
                ..FrameOptions::default()
            },
            probe: None,
            probe_3d: None,
            frame: 0,
            auto,
            shot_facts: None,
            screenshot_requested: false,
            pending_screenshot: None,
            screenshot_slot: Arc::new(Mutex::new(None)),
            message: None,
            slow_motion: None,
            slow_pending: SlowPending::None,
            drag_2d: None,
            workspace_plot_2d: None,
            session_file: String::new(),
            export_folder: ".".into(),
            on_screen: None,
            refused: None,
            rates: RateWindow::starting_at(0, 0),
        }
    }

    /// The learner, for tests that check what it received.
    pub fn latest(&self) -> Published {
        self.learner.latest()
    }

    /// The settings the panel shows (and will apply), for tests that check what it kept.
    pub fn draft(&self) -> &Config {
        &self.draft
    }

    /// Slow motion's step and its number of steps (the paths, then the update), if shown.
    pub fn slow_motion_step(&self) -> Option<(usize, usize)> {
        self.slow_motion.as_ref().map(|s| (s.step(), s.steps()))
    }

    /// Where the last frame drew the 2-D workspace's data, for tests that point into it.
    pub fn workspace_plot_2d(&self) -> Option<crate::render::plot::Plot> {
        self.workspace_plot_2d
    }

    /// What the frame is drawn with, for tests that check what a control chose.
    pub fn frame_options(&self) -> &FrameOptions {
        &self.options
    }

    /// The compared learner's newest publication, in compare mode (published with the main
    /// learner's, at the same epoch).
    pub fn compared(&self) -> Option<ComparedPublished> {
        self.learner.latest().compared
    }

    /// Whether compare mode waits for the user to agree to restart both learners.
    pub fn compare_prompt(&self) -> Option<Variant> {
        self.compare_prompt
    }

    /// Sends `command` to the learner thread, which applies it to both learners in compare
    /// mode (settings with the compared one's change).
    pub fn send(&self, command: Command) {
        self.learner.send(command);
    }

    /// Pauses, then learns one epoch to show in slow motion.
    fn start_slow_motion(&mut self) {
        self.slow_motion = None;
        self.timeline.go_live();
        self.send(Command::Pause);
        self.slow_pending = SlowPending::Pausing;
    }

    /// Moves a slow-motion request on as the learner answers; leaves slow motion when the
    /// learner runs again or restarts.
    fn follow_slow_motion(&mut self, published: &Published) {
        let snap = &published.snapshot;
        match std::mem::replace(&mut self.slow_pending, SlowPending::None) {
            SlowPending::None => {}
            SlowPending::Pausing if published.running => self.slow_pending = SlowPending::Pausing,
            SlowPending::Pausing => {
                self.send(Command::Step);
                self.slow_pending = SlowPending::Stepping(Arc::clone(snap));
            }
            SlowPending::Stepping(before) if snap.epoch == before.epoch => {
                self.slow_pending = SlowPending::Stepping(before);
            }
            SlowPending::Stepping(before) => {
                self.slow_motion = SlowMotion::new(before, Arc::clone(snap));
                if self.slow_motion.is_none() {
                    self.message = Some(
                        "slow motion shows an epoch's paths; motor babbling draws none".into(),
                    );
                }
            }
        }
        let left = self
            .slow_motion
            .as_ref()
            .is_some_and(|s| published.running || snap.epoch != s.epoch());
        if left {
            self.slow_motion = None;
        }
    }

    /// The status strip's slow-motion row.
    fn slow_motion_controls(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            let Some(slow) = &mut self.slow_motion else {
                if ui
                    .button("Slow motion")
                    .on_hover_text("S: pause, learn one epoch and show it path by path")
                    .clicked()
                {
                    self.start_slow_motion();
                }
                return;
            };
            if ui.button("previous").on_hover_text(",").clicked() {
                slow.previous();
            }
            if ui.button("next").on_hover_text(".").clicked() {
                slow.next();
            }
            let at = if slow.step() + 1 == slow.steps() {
                "the update".to_string()
            } else {
                format!("path {} of {}", slow.step() + 1, slow.steps() - 1)
            };
            ui.label(at);
            if ui.button("leave").on_hover_text("Esc").clicked() {
                self.slow_motion = None;
            }
        });
    }

    /// Compare mode's controls: turning it on, or changing what differs while on, restarts
    /// both learners, so it asks first; turning it off leaves this learner as it is.
    fn compare_controls(&mut self, ui: &mut egui::Ui, published: &Published) {
        let comparing = published.compared.as_ref().map(|c| c.variant);
        let was_on = comparing.is_some() || self.compare_prompt.is_some();
        let mut on = was_on;
        ui.checkbox(
            &mut on,
            "run a second learner beside this one (same seed, in step)",
        );
        egui::ComboBox::from_label("differs in")
            .selected_text(self.compare_variant.label())
            .show_ui(ui, |ui| {
                for v in Variant::ALL {
                    ui.selectable_value(&mut self.compare_variant, v, v.label());
                }
            });
        if on != was_on {
            self.compare_prompt = on.then_some(self.compare_variant);
            if !on && comparing.is_some() {
                self.send(Command::Compare(None));
            }
        } else if self.compare_prompt.is_some() || (on && comparing != Some(self.compare_variant)) {
            // The prompt follows the picker; a new difference while comparing asks again.
            self.compare_prompt = Some(self.compare_variant);
        }
        let Some(variant) = self.compare_prompt else {
            return;
        };
        let asked_now = !was_on;
        let question = ui.label(format!(
            "Both learners start again at epoch 0, side by side and in step: this one and one \
             with {}. The run so far stays as the curve's ghost.",
            variant.label()
        ));
        let answers = ui.horizontal(|ui| {
            if ui.button("Start both").clicked() {
                self.curve_notes.restarted(
                    &published.snapshot,
                    format!("before compare ({})", variant.label()),
                );
                self.send(Command::Compare(Some(variant)));
                self.compare_prompt = None;
            }
            if ui.button("Cancel").clicked() {
                self.compare_prompt = None;
                self.compare_variant = comparing.unwrap_or(self.compare_variant);
            }
        });
        if asked_now {
            // The question may open below the panel's fold: bring it and its answers into view.
            question
                .union(answers.response)
                .scroll_to_me(Some(egui::Align::BOTTOM));
        }
    }

    /// The whole window's contents.
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        let minimised = ui.ctx().input(|i| i.viewport().minimized == Some(true));
        self.hidden.store(minimised, Ordering::Relaxed);
        if minimised {
            // Nothing is seen: draw nothing and ask for no frames; the learner goes on, and
            // the window's restore brings the next frame.
            return;
        }
        self.clock.tick();
        let published = self.held.take().unwrap_or_else(|| self.learner.latest());
        self.keys(ui.ctx(), &published);
        if published.running {
            // Keep drawing at the clock's rate while learning; new snapshots land in between.
            (self.repaint)(self.clock.until_next());
        }
        self.report_rates(&published);
        self.handle_screenshots(ui.ctx());
        let history = self.learner.history();
        // Read once a frame for the panel's stage and the timeline's jumps.
        let stages = StageBounds::detect(&published.snapshot.history);
        if self
            .timeline
            .shown_epoch()
            .is_some_and(|e| published.snapshot.epoch < e)
        {
            // The learner restarted: the moment shown no longer exists.
            self.timeline.go_live();
        }
        if !self.presenting {
            egui::Panel::left("controls")
                .frame(egui::Frame::NONE.inner_margin(8))
                .resizable(true)
                .default_size(300.0)
                .show(ui, |ui| {
                    self.status_strip(ui, &published, &stages);
                    ui.separator();
                    egui::ScrollArea::vertical().show(ui, |ui| self.controls(ui, &published));
                });
        }
        // No panel fills: large areas drawn by egui's textured shader are what software
        // rasterizers spend most on (a filled side panel alone halves the frame rate on
        // lavapipe). Both panels show the window's clear colour (`clear_color`).
        if !self.presenting {
            egui::Panel::bottom("timeline")
                .frame(egui::Frame::NONE.inner_margin(4))
                .show(ui, |ui| {
                    self.timeline
                        .show(ui, &history, &published.snapshot, &stages);
                });
        }
        self.help(ui.ctx());
        self.follow_slow_motion(&published);
        let shown = self
            .timeline
            .snapshot(&history)
            .unwrap_or_else(|| Arc::clone(&published.snapshot));
        // Slow motion shows its epoch; otherwise nothing of it stays in the frame.
        let shown = match &self.slow_motion {
            Some(slow) => slow.shown(&mut self.options),
            None => {
                self.options.sample_colour = None;
                self.options.note = None;
                self.options.estimate_before = None;
                shown
            }
        };
        // The compared learner at the moment shown: the same epoch, from its own history.
        let compared = published.compared.as_ref().map(|c| {
            let at = match self.timeline.shown_epoch() {
                Some(epoch) => self
                    .learner
                    .compared_history()
                    .kept()
                    .iter()
                    .rev()
                    .find(|s| s.epoch <= epoch)
                    .cloned(),
                None => None,
            };
            (c.variant, at.unwrap_or_else(|| Arc::clone(&c.snapshot)))
        });
        if self.timeline.replaying() {
            (self.repaint)(REPLAY_STEP);
        }
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| self.frame_view(ui, &shown, compared.as_ref()));
        self.on_screen = Some((shown, compared));
        self.auto_exit(ui.ctx(), &published);
    }

    fn keys(&mut self, ctx: &egui::Context, published: &Published) {
        for action in keys::pressed(ctx) {
            match action {
                KeyAction::RunOrPause if published.running => self.send(Command::Pause),
                KeyAction::RunOrPause => self.send(Command::Run),
                KeyAction::Step => self.send(Command::Step),
                KeyAction::Reset => self.reset("before the reset".into()),
                KeyAction::FullScreen => {
                    let on = ctx.input(|i| i.viewport().fullscreen.unwrap_or(false));
                    ctx.send_viewport_cmd(egui::ViewportCommand::Fullscreen(!on));
                }
                KeyAction::Presentation => self.presenting = !self.presenting,
                KeyAction::Maximise(view) => {
                    self.maximised = (self.maximised != Some(view)).then_some(view);
                }
                KeyAction::Legend => self.options.show_legend = !self.options.show_legend,
                KeyAction::SlowMotion => self.start_slow_motion(),
                KeyAction::SlowNext => {
                    if let Some(s) = &mut self.slow_motion {
                        s.next();
                    }
                }
                KeyAction::SlowPrevious => {
                    if let Some(s) = &mut self.slow_motion {
                        s.previous();
                    }
                }
                KeyAction::Help => self.help_open = !self.help_open,
                KeyAction::Dismiss => {
                    self.help_open = false;
                    self.slow_motion = None;
                    self.clear_probe();
                }
            }
        }
    }

    /// With `BABBLE_STATS` set, prints frames/s, epochs/s and resident memory to stderr every
    /// 10 s: how the window's speed is measured.
    fn report_rates(&mut self, published: &Published) {
        if std::env::var_os("BABBLE_STATS").is_none() {
            return;
        }
        let elapsed = self.rates.since.elapsed().as_secs_f64();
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
            (self.frame - self.rates.frames) as f64 / elapsed,
            published.snapshot.epoch.saturating_sub(self.rates.epoch) as f64 / elapsed,
            published.snapshot.epoch
        );
        self.rates = RateWindow::starting_at(self.frame, published.snapshot.epoch);
    }

    /// Run / Pause / Step / Reset, the learner's state and its speed: at the panel's top,
    /// never scrolled away.
    fn status_strip(&mut self, ui: &mut egui::Ui, published: &Published, stages: &StageBounds) {
        ui.heading("babble");
        ui.horizontal(|ui| {
            if published.running {
                if ui.button("Pause").on_hover_text("Space").clicked() {
                    self.send(Command::Pause);
                }
            } else if ui.button("Run").on_hover_text("Space").clicked() {
                self.send(Command::Run);
            }
            if ui
                .button("Step")
                .on_hover_text("Right arrow: one epoch, then pause")
                .clicked()
            {
                self.send(Command::Step);
            }
            if ui
                .button("Reset")
                .on_hover_text("R: a fresh learner with these settings")
                .clicked()
            {
                self.reset("before the reset".into());
            }
        });
        self.slow_motion_controls(ui);
        let snap = &published.snapshot;
        ui.label(if published.running {
            format!(
                "epoch {} · {:.0} epochs/s",
                snap.epoch, published.epochs_per_sec
            )
        } else {
            format!("epoch {} · paused", snap.epoch)
        });
        let stage = stages.stage_at(snap.epoch);
        ui.label(format!(
            "error {:.2} cm · stage: {}",
            100.0 * snap.error.mean_m,
            stage.name()
        ))
        .on_hover_text(stages::RULE.replace("**", ""));
        if let Some(epoch) = snap.diverged_at {
            ui.colored_label(
                egui::Color32::RED,
                format!("Diverged at epoch {epoch}: the model is no longer finite."),
            );
            if ui.button("Reset the learner").clicked() {
                self.reset("before the reset".into());
            }
        }
        if let Some(panic) = &published.panic {
            ui.colored_label(egui::Color32::RED, format!("The learner stopped: {panic}"));
            if ui.button("Reset the learner").clicked() {
                self.reset("before the reset".into());
            }
        }
        if speed_picker::show(ui, &mut self.speed) {
            self.send(Command::Speed(self.speed));
        }
    }

    /// The list of keys (H), over the frame.
    fn help(&mut self, ctx: &egui::Context) {
        egui::Window::new("Keys")
            // Above the frame's own top layer (its text and axes), so nothing shows through.
            .order(egui::Order::Tooltip)
            .open(&mut self.help_open)
            .collapsible(false)
            .resizable(false)
            .anchor(egui::Align2::CENTER_CENTER, [0.0, 0.0])
            .show(ctx, |ui| {
                egui::Grid::new("keys").striped(true).show(ui, |ui| {
                    for (key, _, what) in keys::KEYS {
                        ui.label(egui::RichText::new(keys::label(key)).strong());
                        ui.label(what);
                        ui.end_row();
                    }
                    for (key, angle) in camera_control::VIEW_KEYS {
                        ui.label(egui::RichText::new(key.name()).strong());
                        ui.label(format!("3-D camera: {}", angle.name()));
                        ui.end_row();
                    }
                    ui.label(egui::RichText::new("Ctrl + / Ctrl −").strong());
                    ui.label("larger / smaller text and lines (Ctrl 0: as it was)");
                    ui.end_row();
                });
            });
    }

    fn controls(&mut self, ui: &mut egui::Ui, published: &Published) {
        let snap = &published.snapshot;
        let mut scale = ui.ctx().zoom_factor();
        let scaled = ui
            .add(
                egui::Slider::new(&mut scale, 0.5..=3.0)
                    .text("text and line scale")
                    .custom_formatter(|v, _| format!("{:.0}%", 100.0 * v)),
            )
            .on_hover_text("Ctrl + and Ctrl − do the same; Ctrl 0 goes back to 100%");
        if scaled.changed() {
            ui.ctx().set_zoom_factor(scale);
        }
        ui.checkbox(
            &mut self.options.show_legend,
            "legends (L): what each mark means",
        );
        ui.label("keys: H lists them; P presents; 1 2 3 one view");
        joint_view_picker::show(
            ui,
            &mut self.options.joint_view,
            &snap.params.robot.joint_names(),
        );
        egui::ComboBox::from_label("preset")
            .selected_text("load…")
            .show_ui(ui, |ui| {
                for p in preset::all() {
                    if ui
                        .selectable_label(false, p.name)
                        .on_hover_text(p.description())
                        .clicked()
                    {
                        match crate::experiment::ConfigSource::preset(p.name, &[]).load() {
                            Ok(c) => {
                                self.refused = None;
                                self.draft = c.clone();
                                self.note_change(&c);
                                self.applied = c.clone();
                                self.send(Command::Apply(Box::new(c)));
                            }
                            Err(e) => self.message = Some(e.to_string()),
                        }
                    }
                }
            });

        if workspace3d::is_3d(snap) {
            camera_control::panel(ui, &mut self.options.camera);
        }

        ui.separator();
        let before = self.draft.clone();
        // An edit the config's rules refuse is undone, and the panel says why.
        let edited = controls::show(ui, &mut self.draft).and_then(|()| {
            if self.draft == before {
                Ok(())
            } else {
                draft::check(&self.draft)
            }
        });
        match edited {
            Ok(()) if self.draft != before => self.refused = None,
            Ok(()) => {}
            Err(why) => {
                self.draft = before;
                self.refused = Some(why.to_string());
            }
        }
        if let Some(why) = &self.refused {
            ui.colored_label(egui::Color32::RED, format!("Not applied: {why}"));
        }
        if self.draft != self.applied {
            if needs_new_learner(&self.applied, &self.draft) {
                ui.colored_label(
                    egui::Color32::from_rgb(180, 90, 0),
                    "These changes restart the learner.",
                );
                ui.horizontal(|ui| {
                    if ui.button("Restart with them").clicked() {
                        self.apply_draft();
                    }
                    if ui.button("Discard").clicked() {
                        self.draft = self.applied.clone();
                        self.refused = None;
                    }
                });
            } else {
                self.apply_draft();
            }
        }

        ui.separator();
        ui.heading("Compare");
        self.compare_controls(ui, published);

        ui.separator();
        ui.heading("Export");
        self.export_controls(ui, published);
    }

    /// Screenshot, curves and config into the chosen folder, named by the epoch on screen and
    /// never over an existing file; the config also to the clipboard.
    fn export_controls(&mut self, ui: &mut egui::Ui, published: &Published) {
        ui.horizontal(|ui| {
            let label = ui.label("export folder");
            ui.text_edit_singleline(&mut self.export_folder)
                .labelled_by(label.id)
                .on_hover_text(
                    "Exports go here, named by the epoch on screen; none replaces a file",
                );
        });
        let (shown, compared) = match &self.on_screen {
            Some((snap, compared)) => (Arc::clone(snap), compared.clone()),
            None => (Arc::clone(&published.snapshot), None),
        };
        let dir = PathBuf::from(&self.export_folder);
        ui.horizontal(|ui| {
            let screenshot = ui.button("Screenshot (PNG)").clicked();
            let curves = ui.button("Curves (CSV)").clicked();
            let config = ui.button("Config (TOML)").clicked();
            let session = ui
                .button("Session")
                .on_hover_text(
                    "The config, the model, where its random stream is and the learning \
                     curve, as the learner is now: loaded, it goes on exactly as it would have",
                )
                .clicked();
            if (screenshot || curves || config || session)
                && let Err(e) = exports::check_folder(&dir)
            {
                self.message = Some(e);
                return;
            }
            if screenshot {
                let path = exports::free_path(&dir, "screenshot", shown.epoch, "png");
                self.request_screenshot(ui.ctx(), path, false);
            }
            if curves {
                let mut runs = vec![("this", &*shown)];
                let label = compared.as_ref().map(|(v, _)| v.label());
                if let (Some((_, other)), Some(label)) = (&compared, label) {
                    runs.push((label, &**other));
                }
                let path = exports::free_path(&dir, "curves", shown.epoch, "csv");
                self.message = Some(saved(&path, exports::curves_csv(&runs).as_bytes()));
            }
            if config {
                let path = exports::free_path(&dir, "config", shown.epoch, "toml");
                self.message = Some(saved(&path, published.config.to_toml().as_bytes()));
            }
            if session {
                let live = &published.snapshot;
                let session = Session {
                    config: published.config.clone(),
                    state: (*published.state).clone(),
                    curve: live.history.clone(),
                    moments: Vec::new(),
                }
                .with_moments(self.learner.history().kept());
                let path = exports::free_path(&dir, "session", live.epoch, "toml");
                self.message = Some(saved(&path, session.to_toml().as_bytes()));
            }
        });
        ui.horizontal(|ui| {
            let label = ui.label("session file");
            ui.text_edit_singleline(&mut self.session_file)
                .labelled_by(label.id);
            if ui.button("Load").clicked() {
                self.load_session(published);
            }
        });
        if ui
            .button("Copy config")
            .on_hover_text("The config as TOML, as `babble run --config` takes it")
            .clicked()
        {
            ui.ctx().copy_text(published.config.to_toml());
            self.message = Some("copied the config (TOML) to the clipboard".into());
        }
        if let Some(m) = &self.message {
            ui.label(m);
        }
    }

    /// Goes on from the session file named in the panel; the run so far stays as the ghost.
    fn load_session(&mut self, published: &Published) {
        let path = PathBuf::from(&self.session_file);
        let origin = path.display().to_string();
        let loaded =
            crate::engine::text_file::read_text_file(&path, session::FILE_LIMIT_BYTES, "session")
                .map_err(|e| e.to_string())
                .and_then(|text| Session::from_toml(&text, &origin).map_err(|e| e.to_string()))
                .and_then(|s| s.trial(&origin).map(|_| s).map_err(|e| e.to_string()));
        match loaded {
            Ok(session) => {
                self.curve_notes
                    .restarted(&published.snapshot, "before loading the session".into());
                self.applied = session.config.clone();
                self.draft = session.config.clone();
                self.slow_motion = None;
                self.send(Command::Resume(Box::new(session)));
                self.message = Some(format!("loaded {origin}"));
            }
            Err(e) => self.message = Some(e),
        }
    }

    /// A fresh learner with the current settings; the run so far stays as the curve's ghost.
    fn reset(&mut self, why: String) {
        self.curve_notes
            .restarted(&self.learner.latest().snapshot, why);
        self.send(Command::Reset);
    }

    /// Notes on the curve what applying `next` does: a restart (the run so far becomes the
    /// ghost) or a change at this epoch.
    fn note_change(&mut self, next: &Config) {
        let latest = self.learner.latest().snapshot;
        if needs_new_learner(&self.applied, next) {
            let keys = curve_notes::changed_keys(&self.applied, next);
            let why = format!("before {}", curve_notes::describe(&keys));
            self.curve_notes.restarted(&latest, why);
        } else {
            self.curve_notes.changed(latest.epoch, &self.applied, next);
        }
    }

    fn apply_draft(&mut self) {
        match self.draft.validate() {
            Ok(()) => {
                let next = self.draft.clone();
                self.note_change(&next);
                self.applied = next.clone();
                self.send(Command::Apply(Box::new(next)));
            }
            Err(e) => self.message = Some(e.to_string()),
        }
    }

    fn frame_view(
        &mut self,
        ui: &mut egui::Ui,
        snap: &Arc<Snapshot>,
        compared: Option<&(Variant, Arc<Snapshot>)>,
    ) {
        let rect = ui.max_rect();
        if rect.width() < 64.0 || rect.height() < 64.0 {
            return; // minimised or squeezed: nothing worth drawing
        }
        self.frame += 1;
        self.drawn_epoch = snap.epoch;
        self.curve_notes.apply_to(&mut self.options);
        self.options.compared_curve = None;
        let rect = match compared {
            Some((variant, other)) => {
                // Two frames stacked: this learner on top, the compared one below, each
                // learning curve with the other's on the same axes.
                let (top, bottom) = rect.split_top_bottom_at_fraction(0.5);
                let (this, theirs) = (
                    "this learner".to_string(),
                    format!("compared: {}", variant.label()),
                );
                let mut below = self.options.clone();
                below.ghost_curve = None;
                below.compared_curve = Some(ComparedCurve {
                    this: theirs.clone(),
                    other: this.clone(),
                    history: Arc::from(snap.history.as_slice()),
                    this_is_compared: true,
                });
                frame::paint_arranged(ui.ctx(), bottom, other, &below, self.maximised, self.frame);
                self.options.compared_curve = Some(ComparedCurve {
                    this,
                    other: theirs,
                    history: Arc::from(other.history.as_slice()),
                    this_is_compared: false,
                });
                top
            }
            None => rect,
        };
        let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
        // Where the workspace is, if it is shown.
        let workspace = match self.maximised {
            None => Some(frame::layout(rect).workspace),
            Some(View::Workspace) => Some(frame::maximised_body(rect)),
            Some(_) => None,
        };
        if workspace3d::is_3d(snap) {
            if let Some(view) = workspace {
                self.workspace_3d(ui, &response, view, snap);
            }
            self.paint_arranged(ui.ctx(), rect, snap);
            if let Some(view) = workspace {
                self.probe_3d(ui, view, snap);
            }
            return;
        }
        self.paint_arranged(ui.ctx(), rect, snap);
        let Some(workspace) = workspace else {
            return;
        };
        let fitted = workspace::fitted_plot(workspace, snap);
        self.zoom_and_pan_2d(ui, &response, &fitted, snap);
        let plot = workspace::plot_for(workspace, snap, &self.options.workspace_view);
        self.workspace_plot_2d = Some(plot);
        if let Some(pointer) = response
            .interact_pointer_pos()
            .filter(|p| plot.rect.contains(*p))
        {
            let [x, y] = plot.from_screen(pointer);
            if response.dragged() {
                if self.drag_2d == Some(Drag2d::Pose) {
                    self.nudge_home(snap, [x, y]);
                }
            } else if response.clicked() {
                // A second click on the probed point clears it.
                let again = self.probe.is_some_and(|[px, py]| {
                    plot.to_screen(px, py).distance(pointer) < PROBE_AGAIN_PT
                });
                if again {
                    self.clear_probe();
                } else {
                    self.probe = Some([x, y]);
                }
            }
        }
        if let Some(p) = self.probe {
            let [ha, va] = workspace::view_axes(snap);
            let mut point = workspace::lift(snap, &[]);
            point[ha] = p[0];
            point[va] = p[1];
            let axes = snap.params.observation.axes();
            let target: Vec<f64> = if snap.params.task == Task::Height {
                vec![p[1]]
            } else {
                axes.iter().map(|&a| point[a]).collect()
            };
            // Above every view and legend.
            let painter = ui
                .ctx()
                .layer_painter(egui::LayerId::new(
                    egui::Order::Tooltip,
                    egui::Id::unique("babble-probe"),
                ))
                .with_clip_rect(plot.rect);
            probe_label(&painter, plot.to_screen(p[0], p[1]), snap, &target);
            self.options.target = Some(target);
        }
    }

    /// All three views, or the one maximised under the header.
    fn paint_arranged(&self, ctx: &egui::Context, rect: egui::Rect, snap: &Snapshot) {
        frame::paint_arranged(ctx, rect, snap, &self.options, self.maximised, self.frame);
    }

    /// The 2-D workspace's zoom (the wheel, about the pointer) and pan (a drag that does not
    /// start on the home posture's tip, or a right- or shift-drag); a double-click fits the
    /// arm and X* again. A drag from the tip poses the home posture instead.
    fn zoom_and_pan_2d(
        &mut self,
        ui: &egui::Ui,
        response: &egui::Response,
        fitted: &crate::render::plot::Plot,
        snap: &Snapshot,
    ) {
        let view = &mut self.options.workspace_view;
        let plot = view.apply(fitted);
        let hovered = response.hover_pos().filter(|p| plot.rect.contains(*p));
        if let Some(pointer) = hovered {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                let at = plot.from_screen(pointer);
                view.zoom_about(fitted, at, f64::from(scroll * ZOOM_PER_SCROLL_PT).exp());
            }
        }
        if response.double_clicked() {
            *view = Default::default();
        }
        if response.drag_started()
            && let Some(start) = response.interact_pointer_pos()
        {
            let [ha, va] = workspace::view_axes(snap);
            let tip = snap.params.robot.effector(&snap.params.home);
            let on_tip = plot.to_screen(tip[ha], tip[va]).distance(start) < TIP_GRAB_PT;
            let panning = response.dragged_by(egui::PointerButton::Secondary)
                || ui.input(|i| i.modifiers.shift);
            self.drag_2d = Some(if on_tip && !panning && snap.params.robot.is_planar() {
                Drag2d::Pose
            } else {
                Drag2d::Pan
            });
        }
        if response.dragged() && self.drag_2d == Some(Drag2d::Pan) {
            view.pan_by(fitted, response.drag_delta());
        }
        if response.drag_stopped() {
            self.drag_2d = None;
        }
    }

    /// The 3-D workspace's input: the camera (`camera_control`), and a click on a target
    /// lattice point probes it.
    fn workspace_3d(
        &mut self,
        ui: &egui::Ui,
        response: &egui::Response,
        view: egui::Rect,
        snap: &Snapshot,
    ) {
        let scene = workspace3d::scene_rect(view);
        let current = workspace3d::camera_for(snap, &self.options, view);
        camera_control::handle(ui, response, scene, &mut self.options.camera, current);
        if response.clicked()
            && let Some(pointer) = response
                .interact_pointer_pos()
                .filter(|p| scene.contains(*p))
        {
            let near = workspace3d::target_near(snap, &self.options, view, pointer, 12.0);
            if near.is_some() && near == self.probe_3d {
                // A second click on the probed point clears it.
                self.clear_probe();
            } else {
                self.probe_3d = near;
                self.options.target = self.probe_3d.clone();
            }
        }
    }

    /// The probed target's label: g(x*) is drawn reaching for it, and its error is written.
    fn probe_3d(&self, ui: &egui::Ui, view: egui::Rect, snap: &Snapshot) {
        let Some(target) = &self.probe_3d else {
            return;
        };
        let scene = workspace3d::scene_rect(view);
        let camera = workspace3d::camera_for(snap, &self.options, view);
        if let Some(at) = camera.project(workspace::lift(snap, target), scene) {
            probe_label(&ui.painter_at(scene), at, snap, target);
        }
    }

    /// The epoch of the kept moment the views show, or None when they follow the learner.
    pub fn shown_epoch(&self) -> Option<u64> {
        self.timeline.shown_epoch()
    }

    /// Presentation mode and the view maximised, for tests.
    pub fn presentation(&self) -> (bool, Option<View>) {
        (self.presenting, self.maximised)
    }

    /// Whether the list of keys is open, for tests.
    pub fn help_open(&self) -> bool {
        self.help_open
    }

    /// The epoch of the snapshot the last frame drew, for tests.
    pub fn drawn_epoch(&self) -> u64 {
        self.drawn_epoch
    }

    /// The learner's kept moments, for tests.
    pub fn history(&self) -> super::history::History {
        self.learner.history()
    }

    /// No probed target: the views go back to their default one.
    fn clear_probe(&mut self) {
        self.probe = None;
        self.probe_3d = None;
        self.options.target = None;
    }

    /// The window's 3-D camera, for tests.
    pub fn camera(&self) -> CameraChoice {
        self.options.camera
    }

    /// Moves the home posture's effector towards the pointer (in the view's plane). Only a way
    /// to pose the robot; the learner never sees f.
    fn nudge_home(&mut self, snap: &Snapshot, goal: [f64; 2]) {
        let Some(home) = self.draft.home_rad.clone() else {
            return;
        };
        let robot = self.draft.robot();
        let space = robot.as_tree().map(|t| t.space.clone());
        let mut q = match &space {
            Some(space) => space.to_learner(&home),
            None => home,
        };
        let [ha, va] = workspace::view_axes(snap);
        let mut target = [0.0; 3];
        target[ha] = goal[0];
        target[va] = goal[1];
        pose_towards(&robot, &mut q, target, &[ha, va], 5);
        self.draft.home_rad = Some(match &space {
            Some(space) => space.to_physical(&q),
            None => q,
        });
    }

    fn request_screenshot(&mut self, ctx: &egui::Context, path: PathBuf, quit: bool) {
        self.pending_screenshot = Some((path, quit));
        let slot = Arc::clone(&self.screenshot_slot);
        let wake = ctx.clone();
        ctx.request_screenshot(move |image| {
            if let Ok(mut s) = slot.lock() {
                *s = Some(image);
            }
            wake.request_repaint();
        });
    }

    fn handle_screenshots(&mut self, ctx: &egui::Context) {
        let Some(image) = self.screenshot_slot.lock().ok().and_then(|mut s| s.take()) else {
            return;
        };
        let Some((path, quit)) = self.pending_screenshot.take() else {
            return;
        };
        let [w, h] = image.size;
        let rgba: Vec<u8> = image.pixels.iter().flat_map(|c| c.to_array()).collect();
        // Write errors name the path themselves; the others get it here.
        let unsaved = |why: String| format!("could not save {}: {why}", path.display());
        let saved = image::RgbaImage::from_raw(w as u32, h as u32, rgba)
            .ok_or_else(|| unsaved("bad screenshot size".to_string()))
            .and_then(|img| encode_png(&img).map_err(|e| unsaved(e.to_string())))
            .and_then(|bytes| write_atomic(&path, &bytes).map_err(|e| e.to_string()));
        self.message = Some(match &saved {
            Ok(()) => format!("saved {}", path.display()),
            Err(e) => e.clone(),
        });
        if quit {
            let facts = self.shot_facts.take();
            let with_facts = saved.and_then(|()| match facts {
                Some(facts) => write_facts(&path, &facts),
                None => Ok(()),
            });
            if let Err(e) = with_facts {
                eprintln!("error: {e}");
                std::process::exit(1);
            }
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
    }

    /// `--screenshot` with `--exit-after-epochs N` (the learner pauses at exactly N) or
    /// `--exit-after-seconds S`: saves the window as it shows that moment, with `PATH.json`
    /// saying what it shows, and quits. A learner that can no longer reach epoch N (it
    /// diverged or failed) ends the window with status 1 and a line saying why, rather than
    /// waiting forever.
    fn auto_exit(&mut self, ctx: &egui::Context, published: &Published) {
        let snap = &published.snapshot;
        let (Some(path), Some(after)) = (self.auto.screenshot.clone(), self.auto.after) else {
            return;
        };
        if self.screenshot_requested {
            ctx.request_repaint();
            return;
        }
        let due = match after {
            ExitAfter::Epochs(n) => {
                let stuck = match (&published.panic, snap.diverged_at) {
                    (Some(panic), _) => Some(format!(
                        "the learner failed at epoch {}: {panic}",
                        snap.epoch
                    )),
                    (None, Some(at)) if snap.epoch < n => Some(format!(
                        "the learner diverged at epoch {at} (its model became non-finite)"
                    )),
                    _ => None,
                };
                if let Some(why) = stuck {
                    eprintln!(
                        "error: {why}, before --exit-after-epochs {n}; no screenshot saved to {}",
                        path.display()
                    );
                    std::process::exit(1);
                }
                snap.epoch == n && !published.running
            }
            ExitAfter::Seconds(s) => self.started.elapsed().as_secs_f64() >= s,
        };
        if due {
            self.screenshot_requested = true;
            // The next frame, the one captured, draws this same moment.
            self.held = Some(published.clone());
            self.shot_facts = Some(ShotFacts::of(published));
            self.request_screenshot(ctx, path, true);
        }
        ctx.request_repaint();
    }
}

/// What `PATH.json` says beside an automatic screenshot.
#[derive(Clone, Debug, serde::Serialize)]
struct ShotFacts {
    epoch: u64,
    stage: &'static str,
    speed: String,
    error_m: f64,
    paused: bool,
}

impl ShotFacts {
    fn of(published: &Published) -> Self {
        let snap = &published.snapshot;
        let stage = StageBounds::detect(&snap.history).stage_at(snap.epoch);
        Self {
            epoch: snap.epoch,
            stage: stage.name(),
            speed: published.speed.to_string(),
            error_m: snap.error.mean_m,
            paused: !published.running,
        }
    }
}

/// The automatic screenshot's facts, as `PATH.json` beside it.
fn write_facts(png: &std::path::Path, facts: &ShotFacts) -> Result<(), String> {
    let mut name = png.as_os_str().to_owned();
    name.push(".json");
    let path = PathBuf::from(name);
    let json = serde_json::to_string_pretty(facts).map_err(|e| e.to_string())?;
    write_atomic(&path, format!("{json}\n").as_bytes()).map_err(|e| e.to_string())
}

/// One `BABBLE_STATS` measuring window.
struct RateWindow {
    since: std::time::Instant,
    frames: u64,
    epoch: u64,
}

impl RateWindow {
    fn starting_at(frames: u64, epoch: u64) -> Self {
        Self {
            since: std::time::Instant::now(),
            frames,
            epoch,
        }
    }
}

/// A click this close (in points) to the probed point clears it.
const PROBE_AGAIN_PT: f32 = 8.0;

/// A learner's repaint request: a frame at the window's next tick, not at once. While the
/// window is minimised it asks for none.
fn at_next_tick(
    repaint: &Arc<dyn Fn(Duration) + Send + Sync>,
    clock: &Arc<FrameClock>,
    hidden: &Arc<AtomicBool>,
) -> impl Fn() + Send + 'static {
    let (repaint, clock, hidden) = (Arc::clone(repaint), Arc::clone(clock), Arc::clone(hidden));
    move || {
        if !hidden.load(Ordering::Relaxed) {
            repaint(clock.until_next())
        }
    }
}

/// A ring at a probed target and a label with its error ‖f(g(x*)) − x*‖.
fn probe_label(painter: &egui::Painter, at: egui::Pos2, snap: &Snapshot, target: &[f64]) {
    let axes = snap.params.observation.axes();
    let reached = snap.params.robot.effector(&snap.posture(target));
    let error_m = axes
        .iter()
        .zip(target)
        .map(|(&a, t)| (reached[a] - t).powi(2))
        .sum::<f64>()
        .sqrt();
    painter.circle_stroke(
        at,
        6.0,
        egui::Stroke::new(2.0, egui::Color32::from_rgb(204, 121, 167)),
    );
    let mut text = format!(
        "x* = {} · error {:.1} cm",
        fmt_target(target),
        100.0 * error_m
    );
    let outside = !snap.params.targets.contains(target);
    if outside {
        text.push_str("\noutside X*: the learner never practised reaching here");
    }
    let font = egui::FontId::proportional(13.0);
    let colour = if outside {
        egui::Color32::from_rgb(170, 60, 0)
    } else {
        egui::Color32::BLACK
    };
    let galley = painter.layout_no_wrap(text, font, colour);
    // Kept inside the view, on a pale box so it reads over any mark.
    let clip = painter.clip_rect();
    let mut min = at + egui::vec2(10.0, -10.0 - galley.size().y);
    min.x = min
        .x
        .min(clip.right() - galley.size().x - 4.0)
        .max(clip.left() + 4.0);
    min.y = min.y.max(clip.top() + 4.0);
    let frame = egui::Rect::from_min_size(min, galley.size()).expand(3.0);
    painter.rect_filled(
        frame,
        3.0,
        egui::Color32::from_rgba_unmultiplied(255, 255, 255, 230),
    );
    painter.galley(min, galley, colour);
}

fn fmt_target(t: &[f64]) -> String {
    t.iter()
        .map(|v| format!("{v:.2}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Writes `contents` to `path`, saying where or why not (the error names the path).
fn saved(path: &std::path::Path, contents: &[u8]) -> String {
    match write_atomic(path, contents) {
        Ok(()) => format!("saved {}", path.display()),
        Err(e) => e.to_string(),
    }
}

impl eframe::App for BabbleApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        BabbleApp::ui(self, ui);
    }

    /// The frame's background, as headless frames are cleared to it.
    fn clear_color(&self, _visuals: &egui::Visuals) -> [f32; 4] {
        let [r, g, b, a] = crate::render::style::BACKGROUND;
        [r, g, b, a]
    }
}
