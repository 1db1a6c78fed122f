//! What the mouse does in the views, as the key help (`H`) lists it beside the keys.

/// Every gesture, where it works and what it does.
pub const GESTURES: [(&str, &str); 9] = [
    ("wheel", "zoom the workspace (2-D: about the pointer)"),
    ("drag", "2-D: pan; 3-D: orbit the camera"),
    ("right- or shift-drag", "pan the workspace (2-D and 3-D)"),
    ("double-click", "fit the workspace to the arm and X* again"),
    (
        "drag the home tip",
        "2-D planar arm: pose the home posture (the grey ghost)",
    ),
    (
        "click",
        "probe a target: what the robot reaches for it (again: clear)",
    ),
    (
        "click / drag in reach mode",
        "place the target the robot reaches for",
    ),
    (
        "drag the timeline",
        "show an earlier moment; the learner goes on",
    ),
    (
        "hover a control",
        "what it means, its range and its default",
    ),
];
