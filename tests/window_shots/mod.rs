//! Screenshots of real windows under `xvfb-run` on a 1280×800 screen, for the tests that compare
//! what two ways of drawing the same thing show.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Duration;

use image::RgbaImage;

use super::waiting::wait_at_most;

/// The screen `xvfb-run` gives each window.
pub const SCREEN: &str = "-screen 0 1280x800x24";

/// Runs `command` (an `xvfb-run` of `babble gui ... --screenshot shot`) with `env` set to "1"
/// when `set` and removed otherwise, and reads the screenshot it saved.
pub fn run_and_read(mut command: Command, shot: &Path, env: &str, set: bool) -> RgbaImage {
    command.stdout(Stdio::null()).stderr(Stdio::null());
    if set {
        command.env(env, "1");
    } else {
        command.env_remove(env);
    }
    let mut child = command.spawn().expect("xvfb-run starts");
    let status = wait_at_most(
        &mut child,
        Duration::from_secs(120),
        "the window did not exit",
    );
    let name = shot.display();
    assert!(status.success(), "{name}: babble gui exited with {status}");
    let image = image::open(shot).expect("screenshot").to_rgba8();
    assert_eq!(image.dimensions(), (1280, 800), "{name}");
    image
}

/// The pixels of `image` in the box from (x0, y0) to (x1, y1), row by row.
pub fn pixels(image: &RgbaImage, (x0, y0, x1, y1): (u32, u32, u32, u32)) -> Vec<[u8; 4]> {
    (y0..y1)
        .flat_map(|y| (x0..x1).map(move |x| image.get_pixel(x, y).0))
        .collect()
}
