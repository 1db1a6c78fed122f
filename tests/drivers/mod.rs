//! What a test needs from the machine beyond Rust (a Vulkan or GL driver, an X server), and what
//! it does when that is missing: under `CI` (set and not `false` or `0`) the test fails with what
//! to install; elsewhere it is skipped with that line on stderr, so `cargo test` passes on a
//! desktop with a display or a GPU and says what the remaining tests need.

#![allow(dead_code)] // each test file uses the part it needs

use std::io::Write;
use std::process::{Command, Output};
use std::sync::OnceLock;

/// The X server the window tests start when the machine has no display of its own.
pub const INSTALL_X_SERVER: &str = "apt-get install xvfb xauth";

pub fn on_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| !v.is_empty() && v != "false" && v != "0")
}

/// Ends a test that cannot run here: panics under CI, else says why and returns true.
pub fn skip(why: &str) -> bool {
    assert!(!on_ci(), "under CI nothing is skipped: {why}");
    // Past the test harness's capture (which takes `eprintln!`), so it shows on a passing run.
    let _ = writeln!(std::io::stderr(), "skipped: {why}");
    true
}

/// True (after `skip`) when this machine has no adapter babble can draw with (the error says
/// what to install).
pub fn no_adapter() -> bool {
    static MISSING: OnceLock<Option<String>> = OnceLock::new();
    let missing = MISSING.get_or_init(|| {
        babble::render::Gpu::headless(babble::render::AdapterChoice::Auto)
            .err()
            .map(|e| e.to_string())
    });
    match missing {
        Some(why) => skip(&format!("no adapter to draw with ({why})")),
        None => false,
    }
}

/// True (after `skip`) when `babble render` or `bench --render` exited 3: no adapter.
pub fn no_adapter_for(o: &Output) -> bool {
    o.status.code() == Some(3)
        && skip(&format!(
            "no adapter to draw with ({})",
            String::from_utf8_lossy(&o.stderr).trim()
        ))
}

/// Where a window test's window opens.
pub enum Screen {
    /// An X server of the test's own, 1280×800, started by `xvfb-run`.
    OwnServer,
    /// The display this session already has, whatever its size.
    Desktop,
}

/// How to run `program` in a window: under `xvfb-run` on a server of its own (1280×800) when it
/// is installed, else on the display this session has. None (after `skip`) with neither.
pub fn windowed(program: &str) -> Option<(Command, Screen)> {
    let has_xvfb = Command::new("xvfb-run").arg("--help").output().is_ok();
    if has_xvfb {
        let mut command = Command::new("xvfb-run");
        command.args(["-a", "-s", "-screen 0 1280x800x24", program]);
        return Some((command, Screen::OwnServer));
    }
    let has_display = ["DISPLAY", "WAYLAND_DISPLAY"]
        .iter()
        .any(|v| std::env::var_os(v).is_some_and(|d| !d.is_empty()));
    if has_display {
        return Some((Command::new(program), Screen::Desktop));
    }
    skip(&format!(
        "no display and no xvfb-run to start one ({INSTALL_X_SERVER})"
    ));
    None
}
