//! The window's keyboard: what each key does, read once per frame before any widget sees it
//! (so Space runs or pauses rather than pressing a focused button). Keys are ignored while
//! a text field has the keyboard. The 3-D camera's keys are in `camera_control`; Ctrl + and
//! Ctrl − (egui's own) scale text and lines.

use egui::{Key, Modifiers};

use crate::render::View;

/// What a key asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum KeyAction {
    RunOrPause,
    Step,
    Reset,
    FullScreen,
    /// Hide the panel and the timeline, or show them again.
    Presentation,
    /// One view fills the frame; the same key again shows all three.
    Maximise(View),
    /// Each view's legend, and the field's colour bar, on or off.
    Legend,
    /// One epoch path by path: live, pause and learn the next; on a moment the timeline went
    /// back to, the epoch after it.
    SlowMotion,
    SlowNext,
    SlowPrevious,
    Help,
    /// Close the list of keys, and clear a probed target.
    Dismiss,
    /// Reach mode on or off: the robot reaches for a target the user places.
    Reach,
    /// Reach mode in 3-D: the target one step away from the camera (-1: towards it).
    ReachDepth(i8),
    /// Text and lines one step larger for a room (after the largest, back to 100%).
    RoomScale,
}

/// Every key, its action and what the help says of it.
pub const KEYS: [(Key, KeyAction, &str); 18] = [
    (Key::Space, KeyAction::RunOrPause, "run / pause"),
    (Key::ArrowRight, KeyAction::Step, "one epoch, then pause"),
    (Key::R, KeyAction::Reset, "reset the learner"),
    (Key::F, KeyAction::FullScreen, "full screen on / off"),
    (
        Key::P,
        KeyAction::Presentation,
        "presentation: hide the panel and the timeline",
    ),
    (
        Key::Num1,
        KeyAction::Maximise(View::Workspace),
        "the workspace alone (again: all views)",
    ),
    (
        Key::Num2,
        KeyAction::Maximise(View::JointSpace),
        "the joint space alone (again: all views)",
    ),
    (
        Key::Num3,
        KeyAction::Maximise(View::LearningCurve),
        "the learning curve alone (again: all views)",
    ),
    (
        Key::L,
        KeyAction::Legend,
        "legends on / off: what each mark means",
    ),
    (
        Key::S,
        KeyAction::SlowMotion,
        "slow motion of one epoch; on a kept moment, the epoch after it",
    ),
    (
        Key::Period,
        KeyAction::SlowNext,
        "slow motion: the next path",
    ),
    (
        Key::Comma,
        KeyAction::SlowPrevious,
        "slow motion: the path before",
    ),
    (
        Key::T,
        KeyAction::Reach,
        "reach mode: place a target, the robot reaches for it",
    ),
    (
        Key::PageUp,
        KeyAction::ReachDepth(1),
        "reach mode, 3-D: the target away from the camera",
    ),
    (
        Key::PageDown,
        KeyAction::ReachDepth(-1),
        "reach mode, 3-D: the target towards the camera",
    ),
    (
        Key::B,
        KeyAction::RoomScale,
        "text and lines for a room: 100, 125, 150, 175%, then back",
    ),
    (Key::H, KeyAction::Help, "this list of keys"),
    (
        Key::Escape,
        KeyAction::Dismiss,
        "close this list; clear a probed target",
    ),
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

/// How the help names a key (in words: the panel's font has no arrow glyphs).
pub fn label(key: Key) -> &'static str {
    match key {
        Key::ArrowRight => "Right arrow",
        Key::Period => ".",
        Key::Comma => ",",
        Key::PageUp => "Page Up",
        Key::PageDown => "Page Down",
        other => other.name(),
    }
}
