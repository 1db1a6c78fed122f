//! The frame rate of a window that draws nothing: what `babble gui`'s frame rate is measured
//! against (`scripts/frame-rate-ratio.sh`, docs/frame-rate.md).
//!
//! ```sh
//! cargo run --release --example empty_window [-- SECONDS]
//! ```
//!
//! The window is opened as `babble gui` opens its own (src/app/mod.rs): the same eframe
//! options (wgpu renderer, vsync and present mode left at eframe's defaults, 1280×800 inner
//! size, light visuals) and the same clear colour. It repaints continuously and lays out what
//! babble lays out around its frame, empty: the control panel on the left (unfilled, 300 wide,
//! resizable) and the timeline's panel at the bottom (unfilled), over an unfilled central panel;
//! so it draws the clear colour and the panel's separator line only. It prints the adapter it
//! drew with, then every 10 s the line `BABBLE_STATS=1` makes babble print (`stats: F frames/s,
//! 0 epochs/s, ...`) to stderr, and closes after SECONDS (or `EMPTY_WINDOW_SECONDS`; default
//! 21, two reports). With `EMPTY_WINDOW_FPS=N` it paces itself at N frames/s, as `babble gui
//! --fps N` paces babble.

use std::time::{Duration, Instant};

use babble::app::rate_report::RateReport;

const DEFAULT_SECONDS: f64 = 21.0;

struct EmptyWindow {
    started: Instant,
    seconds: f64,
    frames: u64,
    rates: RateReport,
    /// The frame clock `EMPTY_WINDOW_FPS` sets, as `babble gui --fps` sets babble's; none:
    /// as fast as it can.
    frame_interval: Option<Duration>,
}

impl eframe::App for EmptyWindow {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.rates.report_at_epoch(self.frames, 0);
        if self.started.elapsed().as_secs_f64() >= self.seconds {
            ui.ctx().send_viewport_cmd(egui::ViewportCommand::Close);
        }
        egui::Panel::left("controls")
            .frame(egui::Frame::NONE.inner_margin(8))
            .resizable(true)
            .default_size(300.0)
            .show(ui, |_| {});
        egui::Panel::bottom("timeline")
            .frame(egui::Frame::NONE.inner_margin(4))
            .show(ui, |_| {});
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |_| {});
        self.frames += 1;
        match self.frame_interval {
            Some(interval) => ui.ctx().request_repaint_after(interval),
            None => ui.ctx().request_repaint(),
        }
    }

    fn clear_color(&self, _visuals: &egui::Visuals) -> [f32; 4] {
        let [r, g, b, a] = babble::render::style::BACKGROUND;
        [r, g, b, a]
    }
}

fn seconds() -> Result<f64, String> {
    let given = std::env::args()
        .nth(1)
        .or_else(|| std::env::var("EMPTY_WINDOW_SECONDS").ok());
    match given {
        None => Ok(DEFAULT_SECONDS),
        Some(s) => match s.trim().parse::<f64>() {
            Ok(v) if v.is_finite() && v >= 0.0 => Ok(v),
            _ => Err(format!(
                "seconds {s:?}: give a number of seconds, 0 or more"
            )),
        },
    }
}

/// `EMPTY_WINDOW_FPS`: frames per second to pace at, if given.
fn frame_interval() -> Result<Option<Duration>, String> {
    let Ok(s) = std::env::var("EMPTY_WINDOW_FPS") else {
        return Ok(None);
    };
    match s.trim().parse::<f64>() {
        Ok(fps) if fps.is_finite() && (1.0..=10_000.0).contains(&fps) => {
            Ok(Some(Duration::from_secs_f64(1.0 / fps)))
        }
        _ => Err(format!(
            "EMPTY_WINDOW_FPS {s:?}: give frames per second from 1 to 10000"
        )),
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let seconds = seconds()?;
    let frame_interval = frame_interval()?;
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_inner_size([1280.0, 800.0])
            .with_title("empty window"),
        renderer: eframe::Renderer::Wgpu,
        ..Default::default()
    };
    eframe::run_native(
        "empty window",
        options,
        Box::new(move |cc| {
            if let Some(state) = &cc.wgpu_render_state {
                let info = state.adapter.get_info();
                eprintln!(
                    "adapter: {} ({:?}, {})",
                    info.name, info.backend, info.driver_info
                );
            }
            cc.egui_ctx.set_visuals(egui::Visuals::light());
            Ok(Box::new(EmptyWindow {
                started: Instant::now(),
                seconds,
                frames: 0,
                rates: RateReport::starting_at(0, 0),
                frame_interval,
            }))
        }),
    )?;
    Ok(())
}
