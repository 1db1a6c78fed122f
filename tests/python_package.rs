//! The Python package's pytest suite (python/tests): the `babble` package as `pip install
//! ./python` installed it, with the `babble` program of this build beside it for the model
//! files `babble ik` reads. Run with `python3`, or the interpreter `BABBLE_PYTHON` names.

mod drivers;

use std::path::Path;
use std::process::Command;

const INSTALL: &str = "pip install ./python pytest pin example-robot-data";

fn python() -> String {
    std::env::var("BABBLE_PYTHON").unwrap_or_else(|_| "python3".to_string())
}

#[test]
fn the_python_suite_passes() {
    let python = python();
    let found = Command::new(&python)
        .args(["-c", "import babble, numpy, pytest"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !found {
        drivers::skip(&format!(
            "no {python} with the babble package and pytest ({INSTALL})"
        ));
        return;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let out = Command::new(&python)
        .args(["-m", "pytest", "-q", "-rs", "-p", "no:cacheprovider"])
        .arg("python/tests")
        .current_dir(root)
        .env("BABBLE_BIN", env!("CARGO_BIN_EXE_babble"))
        .output()
        .expect("run pytest");
    let report = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success(), "the Python suite failed:\n{report}");
    // What pytest skipped, on a passing run too (under CI the suite itself allows no skip).
    for line in report.lines().filter(|l| l.starts_with("SKIPPED")) {
        eprintln!("{line}");
    }
}
