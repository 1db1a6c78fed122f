//! The window keeps its controls' pixels between frames (the painter's kept region): what it
//! shows must be what drawing them afresh shows, and a change among them must be drawn. Real
//! windows under `xvfb-run`, with `xdotool` pressing `L`, which unticks the legends box among
//! the controls.

mod drivers;
mod waiting;
mod window_shots;

use std::path::Path;
use std::process::Command;

use babble::app::REDRAW_CONTROLS_ENV;
use image::RgbaImage;
use window_shots::{SCREEN, pixels, run_and_read};

/// The controls' scroll area on a 1280×800 window: below the status strip, left of the
/// panel's edge, above the timeline.
const CONTROLS: (u32, u32, u32, u32) = (0, 160, 360, 740);

/// How long each window runs before it saves itself: time to open, take the key and draw.
const SECONDS: &str = "10";

/// A screenshot of the window after `SECONDS`, `key` pressed once it has been open two
/// seconds; `redraw`: with the controls drawn every frame instead of kept.
fn screenshot(dir: &Path, name: &str, key: Option<&str>, redraw: bool) -> RgbaImage {
    let shot = dir.join(format!("{name}.png"));
    let press = key.map_or(String::new(), |k| {
        format!("id=$(xdotool search --sync --name '^babble$' | head -n 1); sleep 2; xdotool windowfocus \"$id\" key --window \"$id\" {k}; ")
    });
    let script = format!(
        "\"$0\" gui --exit-after-seconds {SECONDS} --screenshot \"$1\" & pid=$!; {press}wait $pid"
    );
    let mut command = Command::new("xvfb-run");
    command
        .args(["-a", "-s", SCREEN, "sh", "-c", &script])
        .arg(env!("CARGO_BIN_EXE_babble"))
        .arg(&shot);
    run_and_read(command, &shot, REDRAW_CONTROLS_ENV, redraw)
}

fn controls(image: &RgbaImage) -> Vec<[u8; 4]> {
    pixels(image, CONTROLS)
}

#[test]
fn kept_controls_show_what_redrawing_shows_and_follow_a_change() {
    match drivers::windowed(env!("CARGO_BIN_EXE_babble")) {
        Some((_, drivers::Screen::OwnServer)) => {}
        // Keys typed into a desktop's windows would land in the user's.
        Some((_, drivers::Screen::Desktop)) => {
            drivers::skip("no xvfb-run: the kept controls are checked on an X server of their own");
            return;
        }
        None => return,
    }
    if Command::new("xdotool").arg("version").output().is_err() {
        drivers::skip("no xdotool to press a key in the window (apt-get install xdotool)");
        return;
    }
    let dir = tempfile::tempdir().expect("tempdir");
    let kept = screenshot(dir.path(), "kept", None, false);
    let kept_after_key = screenshot(dir.path(), "kept-after-l", Some("l"), false);
    let redrawn_after_key = screenshot(dir.path(), "redrawn-after-l", Some("l"), true);
    let (before, after, redrawn) = (
        controls(&kept),
        controls(&kept_after_key),
        controls(&redrawn_after_key),
    );
    let differing = before.iter().zip(&after).filter(|(a, b)| a != b).count();
    assert!(
        differing > 20,
        "the legends box, unticked by L, is drawn among the kept controls: {differing} pixels \
         changed"
    );
    let unlike = after.iter().zip(&redrawn).filter(|(a, b)| a != b).count();
    assert_eq!(
        unlike, 0,
        "the kept controls are the pixels drawing them afresh gives"
    );
}
