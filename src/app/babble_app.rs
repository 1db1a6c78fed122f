//! The window: controls on the left, the frame (the same views as headless frames) in the
//! middle, drawn from the newest snapshot every frame without waiting for the learner.

use std::sync::Arc;
use std::time::Duration;

use crate::engine::Snapshot;
use crate::engine::learn::stages::StageBounds;
use crate::experiment::Config;
use crate::experiment::session::Session;
use crate::experiment::stepped_trial::SteppedTrial;
use crate::render::frame_layout::{FrameLayout, WorkspaceLayout};
use crate::render::plot::Plot;
use crate::render::scene3d::{Camera, CameraChoice};
use crate::render::views::workspace3d;
use crate::render::{FrameOptions, View, compare_frame, frame};

use super::auto_exit::AutoScreenshot;
use super::camera_control;
use super::compare_choice::CompareChoice;
use super::compared_view::ComparedView;
use super::config_difference::Naming;
use super::curve_notes::CurveNotes;
use super::export_panel::{ExportPanel, OnScreen};
use super::frame_pacing::FramePacing;
use super::history::{self, History};
use super::keys::{self, KeyAction};
use super::learner_thread::{Command, ComparedPublished, LearnerThread, Published, Speed, Start};
use super::presentation::Presentation;
use super::probe::Probe;
use super::rate_report::RateReport;
use super::reach::ReachMode;
use super::room_scale;
use super::screenshots::Screenshots;
use super::settings::Settings;
use super::slow_motion_control::SlowMotionControl;
use super::status_strip;
use super::timeline::{REPLAY_STEP, Timeline};
use super::view_controls;
use super::window_options::WindowOptions;
use super::workspace_2d_input::Workspace2dInput;
use super::workspace_3d_input;

/// Set (to anything) to draw the controls every frame instead of keeping their pixels between
/// frames: what the kept region is compared with, in tests and in `docs/frame-rate.md`.
pub const REDRAW_CONTROLS_ENV: &str = "BABBLE_REDRAW_CONTROLS";

/// What the last frame drew.
#[derive(Default)]
struct LastFrame {
    /// Frames drawn so far: each frame's number differs from the one before.
    number: u64,
    /// The epoch of the snapshot it drew.
    epoch: u64,
    /// Where it put each view, and how it drew the workspace.
    layout: Option<FrameLayout>,
    /// The moment it showed (and the compared learner's), for exports.
    on_screen: Option<OnScreen>,
}

pub struct BabbleApp {
    learner: LearnerThread,
    pacing: FramePacing,
    /// The speed the learner was last given.
    speed: Speed,
    settings: Settings,
    /// The previous run's curve and this run's setting changes, for the learning curve.
    curve_notes: CurveNotes,
    /// Which kept moment the views show (or live).
    timeline: Timeline,
    compare: CompareChoice,
    /// The two learners' names in compare mode, by what differs.
    compared_names: Naming,
    slow_motion: SlowMotionControl,
    presentation: Presentation,
    options: FrameOptions,
    probe: Probe,
    reach: ReachMode,
    input_2d: Workspace2dInput,
    last_frame: LastFrame,
    screenshots: Screenshots,
    auto_screenshot: AutoScreenshot,
    exports: ExportPanel,
    /// What the panel says last happened (a file saved, why something failed).
    message: Option<String>,
    /// What the current `BABBLE_STATS` window has counted.
    rates: RateReport,
    /// The painter keeps the controls' pixels between frames (see `REDRAW_CONTROLS_ENV`).
    keep_controls: bool,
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
            paused,
            reach,
            compare,
        } = options;
        let pacing = FramePacing::new(frames_per_sec, repaint);
        let start = Start {
            running: !paused,
            speed,
            publish_hz: frames_per_sec,
            pause_at: auto.pause_at(),
        };
        // A session's learner and its saved moments, as the panel's Load brings them.
        let (trial, saved) = session
            .and_then(|s| {
                let trial = s.trial("the session").ok()?;
                let saved = s.moment_snapshots(trial.steps(), history::SESSION_MOMENTS);
                Some((trial, saved))
            })
            .unwrap_or_else(|| (SteppedTrial::new(&config, 0), Vec::new()));
        let learner =
            LearnerThread::spawn_from(config.clone(), trial, saved, start, pacing.at_next_tick());
        let compare = match compare {
            Some(second) => CompareChoice::starting_with(second, &learner),
            None => CompareChoice::default(),
        };
        Self {
            learner,
            pacing,
            speed,
            settings: Settings::new(config),
            curve_notes: CurveNotes::default(),
            timeline: Timeline::default(),
            compare,
            compared_names: Naming::default(),
            slow_motion: SlowMotionControl::default(),
            presentation: Presentation::default(),
            // The window teaches: it says what its marks mean until asked not to.
            options: FrameOptions {
                show_legend: true,
                ..FrameOptions::default()
            },
            probe: Probe::default(),
            reach: ReachMode::starting(reach),
            input_2d: Workspace2dInput::default(),
            last_frame: LastFrame::default(),
            screenshots: Screenshots::default(),
            auto_screenshot: AutoScreenshot::new(auto),
            exports: ExportPanel::default(),
            message: None,
            rates: RateReport::starting_at(0, 0),
            keep_controls: std::env::var_os(REDRAW_CONTROLS_ENV).is_none(),
        }
    }

    /// The learner, for tests that check what it received.
    pub fn latest(&self) -> Published {
        self.learner.latest()
    }

    /// The settings the panel shows (and will apply), for tests that check what it kept.
    pub fn draft(&self) -> &Config {
        &self.settings.draft
    }

    /// Slow motion's step and its number of steps (the paths, then the update), if shown.
    pub fn slow_motion_step(&self) -> Option<(usize, usize)> {
        self.slow_motion.step()
    }

    /// The epoch in slow motion, the moments before and after it, if shown, for tests.
    pub fn slow_motion_moments(&self) -> Option<(Arc<Snapshot>, Arc<Snapshot>)> {
        let (before, after) = self.slow_motion.moments()?;
        Some((Arc::clone(before), Arc::clone(after)))
    }

    /// Where the 2-D workspace's data is, as the last frame drew it and its input zoomed and
    /// panned it, for tests that point into it.
    pub fn workspace_plot_2d(&self) -> Option<Plot> {
        match self.last_frame.layout.as_ref()?.workspace? {
            WorkspaceLayout::Plane { fitted, .. } => {
                Some(self.options.workspace_view.apply(&fitted))
            }
            WorkspaceLayout::Scene { .. } => None,
        }
    }

    /// Where the last frame put each view, for tests.
    pub fn frame_layout(&self) -> Option<FrameLayout> {
        self.last_frame.layout.clone()
    }

    /// Where the 3-D workspace's scene is and the camera it was seen through, as the last
    /// frame drew it, for tests that point into it.
    pub fn workspace_scene_3d(&self) -> Option<(egui::Rect, Camera)> {
        match self.last_frame.layout.as_ref()?.workspace? {
            WorkspaceLayout::Scene { scene, camera, .. } => Some((scene, camera)),
            WorkspaceLayout::Plane { .. } => None,
        }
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
    pub fn compare_prompt(&self) -> Option<&Config> {
        self.compare.prompt()
    }

    /// Sends `command` to the learner thread, which applies it to both learners in compare
    /// mode (settings with the compared one's change).
    pub fn send(&self, command: Command) {
        self.learner.send(command);
    }

    /// The epoch of the kept moment the views show, or None when they follow the learner.
    pub fn shown_epoch(&self) -> Option<u64> {
        self.timeline.shown_epoch()
    }

    /// Presentation mode and the view maximised, for tests.
    pub fn presentation(&self) -> (bool, Option<View>) {
        (self.presentation.presenting, self.presentation.maximised)
    }

    /// Whether the list of keys is open, for tests.
    pub fn help_open(&self) -> bool {
        self.presentation.help_open
    }

    /// The epoch of the snapshot the last frame drew, for tests.
    pub fn drawn_epoch(&self) -> u64 {
        self.last_frame.epoch
    }

    /// The learner's kept moments, for tests.
    pub fn history(&self) -> History {
        self.learner.history()
    }

    /// The reach target, while reach mode is on, for tests.
    pub fn reach_target(&self) -> Option<&[f64]> {
        self.reach.target()
    }

    /// The window's 3-D camera, for tests.
    pub fn camera(&self) -> CameraChoice {
        self.options.camera
    }

    /// The whole window's contents.
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        let minimised = ui.ctx().input(|i| i.viewport().minimized == Some(true));
        self.pacing.set_hidden(minimised);
        if minimised {
            // Nothing is seen: draw nothing and ask for no frames; the learner goes on, and
            // the window's restore brings the next frame.
            return;
        }
        self.pacing.tick();
        let published = self
            .auto_screenshot
            .take_held()
            .unwrap_or_else(|| self.learner.latest());
        self.keys(ui.ctx(), &published);
        if published.running {
            // Keep drawing at the clock's rate while learning; new snapshots land in between.
            self.pacing.at_next_frame();
        }
        self.rates.report(self.last_frame.number, &published);
        if let Some(shot) = self.screenshots.save_captured() {
            self.message = Some(shot.message());
            if shot.quit {
                self.auto_screenshot.finish(ui.ctx(), shot);
            }
        }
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
        if !self.presentation.presenting {
            egui::Panel::left("controls")
                .frame(egui::Frame::NONE.inner_margin(8))
                .resizable(true)
                .default_size(300.0)
                .max_size(room_scale::PANEL_SHARE_MAX * ui.ctx().content_rect().width())
                .show(ui, |ui| {
                    let reset = status_strip::show(
                        ui,
                        &published,
                        &stages,
                        &self.learner,
                        &mut self.speed,
                        &mut self.slow_motion,
                        &mut self.timeline,
                    );
                    if reset {
                        self.reset();
                    }
                    ui.separator();
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        // The controls change on input, not as the learner runs: the painter
                        // keeps their pixels between frames instead of rasterizing them again.
                        if self.keep_controls {
                            egui_wgpu::retained::retain_region(ui.ctx(), ui.clip_rect());
                        }
                        self.controls(ui, &published);
                    });
                });
        }
        // No panel fills: large areas drawn by egui's textured shader are what software
        // rasterizers spend most on (a filled side panel alone halves the frame rate on
        // lavapipe). Both panels show the window's clear colour (`clear_color`).
        if !self.presentation.presenting {
            egui::Panel::bottom("timeline")
                .frame(egui::Frame::NONE.inner_margin(4))
                .show(ui, |ui| {
                    self.timeline
                        .show(ui, &history, &published.snapshot, &stages);
                });
        }
        self.presentation.help(ui.ctx());
        if let Some(why) = self
            .slow_motion
            .follow(&published, &self.learner, &mut self.timeline)
        {
            self.message = Some(why);
        }
        let shown = self
            .timeline
            .snapshot(&history)
            .unwrap_or_else(|| Arc::clone(&published.snapshot));
        // Slow motion shows its epoch; otherwise nothing of it stays in the frame.
        let shown = self.slow_motion.shown(shown, &mut self.options);
        let compared = ComparedView::of(
            &published,
            &shown,
            self.timeline.shown_epoch(),
            || self.learner.compared_history(),
            &mut self.compared_names,
        );
        if self.timeline.replaying() || self.slow_motion.computing() {
            self.pacing.after(REPLAY_STEP);
        }
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| self.frame_view(ui, &shown, compared.as_ref()));
        let compared = compared.map(|c| (c.second_name, c.snapshot));
        self.last_frame.on_screen = Some((shown, compared));
        self.auto_screenshot
            .check(ui.ctx(), &published, &mut self.screenshots);
    }

    fn keys(&mut self, ctx: &egui::Context, published: &Published) {
        for action in keys::pressed(ctx) {
            match action {
                KeyAction::RunOrPause if published.running => self.send(Command::Pause),
                KeyAction::RunOrPause => self.send(Command::Run),
                KeyAction::Step => self.send(Command::Step),
                KeyAction::Reset => self.reset(),
                KeyAction::FullScreen => {
                    let on = ctx.input(|i| i.viewport().fullscreen.unwrap_or(false));
                    ctx.send_viewport_cmd(egui::ViewportCommand::Fullscreen(!on));
                }
                KeyAction::Presentation => {
                    self.presentation.presenting = !self.presentation.presenting;
                }
                KeyAction::Maximise(view) => self.presentation.toggle_maximised(view),
                KeyAction::Legend => self.options.show_legend = !self.options.show_legend,
                KeyAction::SlowMotion => self.slow_motion.start(&self.learner, &mut self.timeline),
                KeyAction::SlowNext => self.slow_motion.next(),
                KeyAction::SlowPrevious => self.slow_motion.previous(),
                KeyAction::Help => self.presentation.help_open = !self.presentation.help_open,
                KeyAction::RoomScale => {
                    let zoom = room_scale::next(ctx.zoom_factor());
                    ctx.set_zoom_factor(zoom);
                }
                KeyAction::Reach => {
                    self.reach.toggle(self.options.target.as_deref());
                    self.probe.clear(&mut self.options);
                }
                KeyAction::ReachDepth(steps) => {
                    if let (true, Some(WorkspaceLayout::Scene { camera, .. })) = (
                        self.reach.on,
                        self.last_frame.layout.as_ref().and_then(|l| l.workspace),
                    ) {
                        self.reach
                            .step_depth(&published.snapshot, &camera, f64::from(steps));
                    }
                }
                KeyAction::Dismiss => {
                    self.presentation.help_open = false;
                    self.slow_motion.leave();
                    self.probe.clear(&mut self.options);
                }
            }
        }
    }

    /// The panel under the status strip: how the frame looks, the settings, compare mode and
    /// exports.
    fn controls(&mut self, ui: &mut egui::Ui, published: &Published) {
        let snap = &published.snapshot;
        view_controls::show(ui, &mut self.options, snap);
        let shown = self.last_frame.on_screen.as_ref().map_or(snap, |(s, _)| s);
        ui.separator();
        ui.heading("Reach");
        let was_on = self.reach.on;
        self.reach.panel(ui, shown, &self.options);
        if self.reach.on && !was_on {
            let probed = self.options.target.clone();
            self.reach.on = false;
            self.reach.toggle(probed.as_deref());
            self.probe.clear(&mut self.options);
        }
        if let Some(why) = self
            .settings
            .preset_menu(ui, &self.learner, &mut self.curve_notes)
        {
            self.message = Some(why);
        }
        if workspace3d::is_3d(snap) {
            camera_control::panel(ui, &mut self.options.camera);
        }

        ui.separator();
        ui.heading("Compare");
        self.compare
            .show(ui, published, &self.learner, &mut self.curve_notes);

        ui.separator();
        if self.compare.editing_second() {
            self.compare.edit_second(ui);
        } else if let Some(why) = self.settings.edit(ui, &self.learner, &mut self.curve_notes) {
            self.message = Some(why);
        }

        ui.separator();
        ui.heading("Export");
        let loaded = self.exports.show(
            ui,
            published,
            self.last_frame.on_screen.as_ref(),
            &self.learner,
            &mut self.screenshots,
            &mut self.message,
        );
        if let Some(session) = loaded {
            self.resume(session, published);
        }
    }

    /// Goes on from a loaded session; the run so far stays as the ghost.
    fn resume(&mut self, session: Session, published: &Published) {
        self.curve_notes
            .restarted(&published.snapshot, "before loading the session".into());
        self.settings.resumed_with(&session.config);
        self.slow_motion.leave();
        self.send(Command::Resume(Box::new(session)));
    }

    /// A fresh learner with the current settings; the run so far stays as the curve's ghost.
    fn reset(&mut self) {
        self.curve_notes
            .restarted(&self.learner.latest().snapshot, "before the reset".into());
        self.send(Command::Reset);
    }

    /// The frame, and the workspace's input: the 3-D camera and probe take it over the scene
    /// the last frame drew, before this one is drawn; the 2-D zoom, pan, pose and probe over
    /// the plot this frame drew.
    fn frame_view(
        &mut self,
        ui: &mut egui::Ui,
        snap: &Arc<Snapshot>,
        compared: Option<&ComparedView>,
    ) {
        let rect = ui.max_rect();
        if rect.width() < 64.0 || rect.height() < 64.0 {
            return; // minimised or squeezed: nothing worth drawing
        }
        self.last_frame.number += 1;
        self.last_frame.epoch = snap.epoch;
        if !ui.input(|i| i.pointer.any_down()) {
            self.curve_notes.released();
        }
        self.curve_notes.apply_to(&mut self.options, snap);
        self.options.compared_curve = None;
        let maximised = self.presentation.maximised;
        let number = self.last_frame.number;
        let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
        let last_workspace = self.last_frame.layout.as_ref().and_then(|l| l.workspace);
        if workspace3d::is_3d(snap)
            && let Some(WorkspaceLayout::Scene { scene, camera, .. }) = last_workspace
        {
            if self.reach.on {
                if !self.reach.handle_3d(&response, scene, &camera, snap) {
                    camera_control::handle(ui, &response, scene, &mut self.options.camera, camera);
                }
            } else {
                workspace_3d_input::handle(
                    ui,
                    &response,
                    scene,
                    camera,
                    snap,
                    &mut self.options,
                    &mut self.probe,
                );
            }
        }
        self.reach.apply(snap, &mut self.options);
        let layout = match compared {
            Some(c) => {
                let pair = c.frame();
                compare_frame::paint(
                    ui.ctx(),
                    rect,
                    snap,
                    &self.options,
                    &pair,
                    maximised,
                    number,
                )
            }
            None => frame::paint_arranged(ui.ctx(), rect, snap, &self.options, maximised, number),
        };
        let workspace = layout.workspace;
        self.last_frame.layout = Some(layout);
        match workspace {
            Some(WorkspaceLayout::Scene { scene, camera, .. }) => {
                self.probe.show_3d(ui, scene, &camera, snap);
            }
            Some(WorkspaceLayout::Plane { fitted, .. }) => {
                self.input_2d.zoom_and_pan(
                    ui,
                    &response,
                    &fitted,
                    snap,
                    &mut self.options,
                    self.reach.on,
                );
                let plot = self.options.workspace_view.apply(&fitted);
                self.input_2d.pose_or_probe(
                    &response,
                    &plot,
                    snap,
                    &mut self.options,
                    &mut self.probe,
                    &mut self.reach,
                    &mut self.settings.draft,
                );
                self.probe.show_2d(ui.ctx(), &plot, snap, &mut self.options);
            }
            None => {}
        }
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
