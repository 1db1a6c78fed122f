//! The 3-D workspace's camera in the window: drag to orbit, right- or shift-drag to pan, the
//! wheel (or a pinch) to zoom, a double-click to frame the scene again, and the keys X, Y, Z
//! to look along that axis (front, side, top), O for the oblique view. The camera belongs to the
//! window, not to the learner, so it stays where it is when the learner restarts.

use egui::{PointerButton, Rect, Response, Ui};

use crate::render::scene3d::{Camera, CameraAngle, CameraChoice};

/// The keys that pick a named view, and the view.
pub const VIEW_KEYS: [(egui::Key, CameraAngle); 4] = [
    (egui::Key::X, CameraAngle::FRONT),
    (egui::Key::Y, CameraAngle::SIDE),
    (egui::Key::Z, CameraAngle::TOP),
    (egui::Key::O, CameraAngle::OBLIQUE),
];

/// Applies this frame's input over `scene` (the 3-D view's area) to `choice`; `current` is the
/// camera the view was drawn with, where a first move starts from.
pub fn handle(
    ui: &Ui,
    response: &Response,
    scene: Rect,
    choice: &mut CameraChoice,
    current: Camera,
) {
    let typing = ui.ctx().egui_wants_keyboard_input();
    if !typing {
        for (key, angle) in VIEW_KEYS {
            if ui.input(|i| i.key_pressed(key)) {
                *choice = CameraChoice::Framed(angle);
            }
        }
    }
    let started_inside = ui.input(|i| i.pointer.press_origin().is_some_and(|p| scene.contains(p)));
    let hovering = ui.input(|i| i.pointer.hover_pos().is_some_and(|p| scene.contains(p)));
    if response.double_clicked() && started_inside {
        *choice = CameraChoice::default();
        return;
    }
    let mut camera = match choice {
        CameraChoice::Fixed(c) => *c,
        CameraChoice::Framed(_) => current,
    };
    let mut by_pointer = false;
    let delta = response.drag_delta();
    let shift = ui.input(|i| i.modifiers.shift);
    if started_inside && delta != egui::Vec2::ZERO {
        if response.dragged_by(PointerButton::Secondary)
            || (shift && response.dragged_by(PointerButton::Primary))
        {
            camera.pan(delta, scene.height());
            by_pointer = true;
        } else if response.dragged_by(PointerButton::Primary) {
            camera.orbit(delta);
            by_pointer = true;
        }
    }
    if hovering {
        let (scroll, pinch) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
        let factor = f64::from(pinch) * (f64::from(scroll) * 0.002).exp();
        if (factor - 1.0).abs() > 1e-6 {
            camera.zoom(factor);
            by_pointer = true;
        }
    }
    if by_pointer {
        // From here on the camera is the user's: it no longer follows the framing.
        *choice = CameraChoice::Fixed(camera);
    }
}

/// The panel's camera row: the named views as buttons, and how to move the camera.
pub fn panel(ui: &mut Ui, choice: &mut CameraChoice) {
    ui.horizontal_wrapped(|ui| {
        ui.label("camera");
        for (key, angle) in VIEW_KEYS {
            if ui
                .button(format!("{} ({})", angle.name(), key.name()))
                .on_hover_text(format!("press {} over the window", key.name()))
                .clicked()
            {
                *choice = CameraChoice::Framed(angle);
            }
        }
    });
    ui.label("drag: orbit · right- or shift-drag: pan · wheel: zoom · double-click: reset");
}
