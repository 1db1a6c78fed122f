//! The window's keyboard: what each key does, read once per frame before any widget sees it
//! (so Space runs or pauses rather than pressing a focused button). Keys are ignored while
//! a text field has the keyboard. The 3-D camera's keys are in `camera_control`.

use egui::{Key, Modifiers};

/// What a key asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KeyAction {
    RunOrPause,
    Step,
    Reset,
    FullScreen,
}

/// Every key, its action and what the help says of it.
pub const KEYS: [(Key, KeyAction, &str); 4] = [
    (Key::Space, KeyAction::RunOrPause, "run / pause"),
    (Key::ArrowRight, KeyAction::Step, "one epoch, then pause"),
    (Key::R, KeyAction::Reset, "reset the learner"),
    (Key::F, KeyAction::FullScreen, "full screen on / off"),
];

/// The actions pressed this frame, taking their keys from the widgets.
pub fn pressed(ctx: &egui::Context) -> Vec<KeyAction> {
    if ctx.egui_wants_keyboard_input() {
        return Vec::new();
    }
    ctx.input_mut(|i| {
        KEYS.iter()
            .filter(|(key, _, _)| i.consume_key(Modifiers::NONE, *key))
            .map(|(_, action, _)| *action)
            .collect()
    })
}
