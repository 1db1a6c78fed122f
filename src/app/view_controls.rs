//! The panel's controls of how the frame looks: text and line scale, legends, and what the
//! joint-space slot shows.

use crate::engine::Snapshot;
use crate::render::FrameOptions;
use crate::render::views::error_axis::ErrorScale;

use super::joint_view_picker;

pub fn show(ui: &mut egui::Ui, options: &mut FrameOptions, snap: &Snapshot) {
    let mut scale = ui.ctx().zoom_factor();
    let scaled = ui
        .add(
            egui::Slider::new(&mut scale, 0.5..=3.0)
                .text("scale (B)")
                .custom_formatter(|v, _| format!("{:.0}%", 100.0 * v)),
        )
        .on_hover_text(
            "For a room: B steps through 100, 125, 150 and 175%; Ctrl + and Ctrl − \
             step too; Ctrl 0 goes back to 100%",
        );
    if scaled.changed() {
        ui.ctx().set_zoom_factor(scale);
    }
    ui.checkbox(
        &mut options.show_legend,
        "legends (L): what each mark means",
    );
    let mut log_error = options.error_scale == ErrorScale::Log;
    if ui
        .checkbox(&mut log_error, "log error axis (off: linear)")
        .on_hover_text("A log axis shows the tuning stage's slow decrease; linear, the drop")
        .changed()
    {
        options.error_scale = match log_error {
            true => ErrorScale::Log,
            false => ErrorScale::Linear,
        };
    }
    ui.label("H lists the keys");
    joint_view_picker::show(
        ui,
        &mut options.joint_view,
        &snap.params.robot.joint_names(),
    );
}
