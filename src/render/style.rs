//! Colours and sizes shared by the views. The palette is Okabe–Ito (distinguishable with every
//! common colour-vision deficiency) on white, with viridis for the field, so frames read on a
//! projector and for colour-blind viewers.

use egui::Color32;

/// The clear colour, which plots show: nothing is filled under them.
pub const BACKGROUND: Rgba = rgb(255, 255, 255);
/// Around the plots; drawn as strips that leave the plots' pixels alone.
pub const PANEL: Rgba = rgb(248, 248, 248);
pub const TEXT: Color32 = Color32::from_rgb(30, 30, 30);
pub const AXIS: Color32 = Color32::from_rgb(90, 90, 90);

/// sRGB with alpha, as the primitives pipeline takes it.
pub type Rgba = [f32; 4];

pub const fn rgb(r: u8, g: u8, b: u8) -> Rgba {
    [r as f32 / 255.0, g as f32 / 255.0, b as f32 / 255.0, 1.0]
}

pub const fn with_alpha(c: Rgba, a: f32) -> Rgba {
    [c[0], c[1], c[2], a]
}

/// The arm: Okabe–Ito blue.
pub const ARM: Rgba = rgb(0, 114, 178);
pub const JOINT: Rgba = rgb(30, 30, 30);
pub const HOME: Rgba = with_alpha(rgb(120, 120, 120), 0.35);
/// Samples: Okabe–Ito bluish green, the paper's green crosses.
pub const SAMPLE: Rgba = rgb(0, 158, 115);
pub const TARGET_GRID: Rgba = rgb(170, 170, 170);
pub const REACHED_GRID: Rgba = rgb(0, 0, 0);
pub const ESTIMATE: Rgba = rgb(0, 0, 0);
pub const CURVE: Rgba = rgb(213, 94, 0);
pub const CURRENT_EPOCH: Rgba = with_alpha(rgb(0, 0, 0), 0.6);
/// The run before the last restart, under the learning curve.
pub const GHOST_CURVE: Rgba = with_alpha(rgb(120, 120, 120), 0.7);
/// The estimate before an epoch's update, in slow motion: wide and pale under the new one.
pub const ESTIMATE_BEFORE: Rgba = with_alpha(rgb(120, 120, 120), 0.55);
/// Slow motion's paths, one colour each in turn (Okabe–Ito, without its yellow, which a white
/// background swallows).
pub const PATHS: [Rgba; 6] = [
    rgb(230, 159, 0),
    rgb(86, 180, 233),
    rgb(0, 158, 115),
    rgb(0, 114, 178),
    rgb(213, 94, 0),
    rgb(204, 121, 167),
];
/// Compare mode: the other learner's curve (Okabe–Ito reddish purple).
pub const COMPARED_CURVE: Rgba = rgb(204, 121, 167);
/// Where a setting changed, on the learning curve: fainter than the current epoch's line.
pub const SETTING_CHANGE: Rgba = with_alpha(rgb(0, 114, 178), 0.5);
pub const FLOOR_GRID: Rgba = rgb(222, 222, 222);
/// The x, y and z axes of the 3-D workspace: vermillion, bluish green, blue.
pub const AXES: [Rgba; 3] = [rgb(213, 94, 0), rgb(0, 158, 115), rgb(0, 114, 178)];
/// Joint usage: joints that move the effector in the arm's blue, the others in Okabe–Ito
/// vermillion, as in Fig. 11's joint panel; the 3-D workspace's joint spheres of the others too.
pub const MOVES_EFFECTOR: Rgba = ARM;
pub const LEAVES_EFFECTOR: Rgba = rgb(213, 94, 0);
/// A joint's limits behind its usage bar.
pub const LIMITS_TRACK: Rgba = rgb(215, 215, 215);

/// Online learning: the map's prototypes (Okabe–Ito sky blue, deepened), the arm at g(x*_t)
/// without the walk's push (the arm's blue, pale), the push itself (reddish purple), the
/// reached point and its trail (bluish green, as samples), the postures of the way home.
pub const PROTOTYPE: Rgba = rgb(40, 140, 200);
pub const UNPERTURBED: Rgba = with_alpha(ARM, 0.3);
pub const PUSH: Rgba = rgb(204, 121, 167);
pub const REACHED_POINT: Rgba = SAMPLE;
pub const HOME_LINE: Rgba = rgb(90, 90, 90);

/// `c` at opacity `alpha` over the background, as one opaque colour: background boxes are
/// drawn without blending.
pub const fn over_background(c: Rgba, alpha: f32) -> Rgba {
    let b = BACKGROUND;
    [
        alpha * c[0] + (1.0 - alpha) * b[0],
        alpha * c[1] + (1.0 - alpha) * b[1],
        alpha * c[2] + (1.0 - alpha) * b[2],
        1.0,
    ]
}

/// Stage shading: orientation, expansion, tuning (Okabe–Ito yellow, sky blue, bluish green, faint).
pub const STAGES: [Rgba; 3] = [
    over_background(rgb(240, 228, 66), 0.25),
    over_background(rgb(86, 180, 233), 0.2),
    over_background(rgb(0, 158, 115), 0.2),
];

pub fn font(size: f32) -> egui::FontId {
    egui::FontId::proportional(size)
}

/// Drawn under dark lines on the field so they stay visible on every colour.
pub const WHITE_HALO: Rgba = with_alpha(rgb(255, 255, 255), 0.8);
