//! Text and lines for a room: the steps the key `B` goes through, as egui's zoom factor (it
//! scales every text and line the window draws, panel and views alike).

/// The scales `B` steps through, the last one back to the first.
pub const ROOM_SCALES: [f32; 4] = [1.0, 1.25, 1.5, 1.75];

/// The panel's share of the window's width at most, so that larger text keeps the layout
/// (the views keep most of the window at every scale).
pub const PANEL_SHARE_MAX: f32 = 0.3;

/// The step after `zoom`: the next larger one, or the first after the largest.
pub fn next(zoom: f32) -> f32 {
    ROOM_SCALES
        .into_iter()
        .find(|s| *s > zoom + 1e-3)
        .unwrap_or(ROOM_SCALES[0])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_steps_grow_then_go_back_to_the_start() {
        assert_eq!(next(1.0), 1.25);
        assert_eq!(next(1.3), 1.5);
        assert_eq!(next(1.75), 1.0);
        assert_eq!(next(2.5), 1.0);
    }
}
