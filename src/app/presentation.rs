//! How the window is arranged: presentation mode (no panel, no timeline), one view filling the
//! frame (keys 1, 2, 3), and the list of keys and mouse gestures (H) over it.

use crate::render::View;

use super::camera_control;
use super::keys;
use super::mouse_help;

#[derive(Default)]
pub struct Presentation {
    /// No panel and no timeline.
    pub presenting: bool,
    /// One view filling the frame, or all three.
    pub maximised: Option<View>,
    /// The list of keys is open.
    pub help_open: bool,
}

impl Presentation {
    /// Maximises `view`, or shows all three again if it already is.
    pub fn toggle_maximised(&mut self, view: View) {
        self.maximised = (self.maximised != Some(view)).then_some(view);
    }

    /// The list of keys, over the frame, while open.
    pub fn help(&mut self, ctx: &egui::Context) {
        egui::Window::new("Keys")
            // Above the frame's own top layer (its text and axes), so nothing shows through.
            .order(egui::Order::Tooltip)
            .open(&mut self.help_open)
            .collapsible(false)
            .resizable(false)
            .anchor(egui::Align2::CENTER_CENTER, [0.0, 0.0])
            .show(ctx, |ui| {
                // Keys and gestures side by side, so the list fits a 1280×800 screen.
                ui.horizontal_top(|ui| {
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
                    ui.separator();
                    egui::Grid::new("mouse").striped(true).show(ui, |ui| {
                        ui.label(egui::RichText::new("Mouse").strong());
                        ui.end_row();
                        for (gesture, what) in mouse_help::GESTURES {
                            ui.label(egui::RichText::new(gesture).strong());
                            ui.label(what);
                            ui.end_row();
                        }
                    });
                });
            });
    }
}
