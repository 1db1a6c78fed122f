//! The interactive visualizer: eframe drives winit, egui and egui-wgpu on the main (render)
//! thread; a learner thread steps goal babbling and hands snapshots over (`learner_thread`).

pub mod auto_exit;
pub mod babble_app;
pub mod camera_control;
pub mod compare;
pub mod compare_choice;
pub mod compared_learner;
pub mod compared_view;
pub mod config_difference;
pub mod controls;
pub mod curve_notes;
pub mod draft;
pub mod export_panel;
pub mod exports;
pub mod frame_clock;
pub mod frame_pacing;
pub mod history;
pub mod joint_view_picker;
pub mod key_help;
pub mod keys;
pub mod learner_thread;
pub mod model_start;
pub mod mouse_help;
pub mod online_controls;
pub mod pace;
pub mod presentation;
pub mod probe;
pub mod raster_threads;
pub mod rate_report;
pub mod reach;
pub mod robot_picker;
pub mod room_scale;
pub mod screenshots;
pub mod seed_field;
pub mod settings;
pub mod slow_motion;
pub mod slow_motion_control;
pub mod slow_motion_epoch;
pub mod span_slider;
pub mod speed_picker;
pub mod status_strip;
pub mod timeline;
pub mod view_controls;
pub mod window_options;
pub mod workspace_2d_input;
pub mod workspace_3d_input;

use crate::experiment::Config;
use crate::render::headless::install_resources;

pub use babble_app::{BabbleApp, REDRAW_CONTROLS_ENV};
pub use window_options::{AutoExit, ExitAfter, WindowOptions};

#[derive(Debug, thiserror::Error)]
pub enum AppError {
    #[error(
        "no display to open a window on ({0}); for frames without a display use `babble render`"
    )]
    NoDisplay(String),
    #[error(
        "the window found no GPU or software adapter ({0}); install Mesa's drivers (Debian: \
         apt-get install mesa-vulkan-drivers libvulkan1 libegl1 libgl1-mesa-dri)"
    )]
    NoAdapter(String),
    #[error("the window could not start: {0}")]
    Window(String),
}

/// Opens the window and runs until it is closed.
pub fn run(config: Config, window: WindowOptions) -> Result<(), AppError> {
    if std::env::var_os("DISPLAY").is_none() && std::env::var_os("WAYLAND_DISPLAY").is_none() {
        return Err(AppError::NoDisplay(
            "neither DISPLAY nor WAYLAND_DISPLAY is set".into(),
        ));
    }
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_inner_size([1280.0, 800.0])
            .with_title("babble"),
        renderer: eframe::Renderer::Wgpu,
        ..Default::default()
    };
    eframe::run_native(
        "babble",
        options,
        Box::new(move |cc| {
            let render_state = cc
                .wgpu_render_state
                .as_ref()
                .ok_or("the wgpu renderer did not start")?;
            install_resources(
                &mut render_state.renderer.write(),
                &render_state.device,
                render_state.target_format,
                crate::render::scene3d::msaa_samples(
                    &render_state.adapter,
                    render_state.target_format,
                ),
            );
            cc.egui_ctx.set_visuals(egui::Visuals::light());
            let ctx = cc.egui_ctx.clone();
            Ok(Box::new(BabbleApp::new(config, window, move |delay| {
                ctx.request_repaint_after(delay)
            })))
        }),
    )
    .map_err(|e| {
        let text = e.to_string();
        match e {
            // The event loop fails to start only when no display server can be reached.
            eframe::Error::WinitEventLoop(_) => AppError::NoDisplay(text),
            eframe::Error::Wgpu(_) => AppError::NoAdapter(text),
            _ if text.to_lowercase().contains("display") => AppError::NoDisplay(text),
            _ => AppError::Window(text),
        }
    })
}
