//! The window copies the 3-D view's finished picture into the frame between render passes
//! (the painter's picture copy) instead of drawing it with a shader: what it shows must be what
//! the shader shows, and the picture must be there. Real windows under `xvfb-run`, paused at
//! the same epoch, so that both show the same scene.

mod drivers;
mod waiting;
mod window_shots;

use std::path::Path;
use std::process::Command;

use babble::render::scene3d::DRAW_PICTURES_ENV;
use window_shots::{SCREEN, pixels, run_and_read};

/// Inside the 3-D workspace of a 1280×800 window: right of the panel, under its legend, left
/// of the joint-usage view, above the timeline.
const SCENE: (u32, u32, u32, u32) = (395, 190, 820, 760);

/// The 3-D workspace of the humanoid's window paused at epoch 3; `draw`: its picture drawn
/// by the shader.
fn scene(dir: &Path, name: &str, draw: bool) -> Vec<[u8; 4]> {
    let shot = dir.join(format!("{name}.png"));
    let mut command = Command::new("xvfb-run");
    command
        .args(["-a", "-s", SCREEN])
        .arg(env!("CARGO_BIN_EXE_babble"))
        .args([
            "gui",
            "--preset",
            "fig10-humanoid",
            "--exit-after-epochs",
            "3",
        ])
        .arg("--screenshot")
        .arg(&shot);
    pixels(
        &run_and_read(command, &shot, DRAW_PICTURES_ENV, draw),
        SCENE,
    )
}

#[test]
fn copied_pictures_show_what_the_shader_draws() {
    match drivers::windowed(env!("CARGO_BIN_EXE_babble")) {
        Some((_, drivers::Screen::OwnServer)) => {}
        Some((_, drivers::Screen::Desktop)) => {
            drivers::skip("no xvfb-run: the copied pictures are checked at a known window size");
            return;
        }
        None => return,
    }
    let dir = tempfile::tempdir().expect("tempdir");
    let copied = scene(dir.path(), "copied", false);
    let drawn = scene(dir.path(), "drawn", true);
    // The robot's blue tubes and joints, which only the picture holds.
    let robot = copied
        .iter()
        .filter(|p| p[2] > 120 && p[0] < 60 && p[1] < 150)
        .count();
    assert!(
        robot > 3000,
        "the copied picture shows the robot: {robot} of its blue pixels"
    );
    let unlike = copied.iter().zip(&drawn).filter(|(a, b)| a != b).count();
    assert_eq!(
        unlike, 0,
        "the copied picture is the pixels the shader draws"
    );
}
