//! Running the `babble` binary as a user would, shared by the command-line tests.

use std::path::Path;
use std::process::{Command, Output};

pub fn babble(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_babble"))
        .args(args)
        .output()
        .expect("babble runs")
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Runs `babble ARGS OUT` with its standard output on `/dev/full`, where a command's results
/// have nowhere to go, and checks it fails as it should: status 1 and one line on stderr
/// naming standard output, not a panic. What it wrote into OUT is the caller's to check.
#[cfg(target_os = "linux")]
#[allow(dead_code)] // not every test crate needs a full standard output
pub fn assert_fails_on_full_stdout(args: &[&str], out: &Path) {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full");
    let o = Command::new(env!("CARGO_BIN_EXE_babble"))
        .args(args)
        .arg(out)
        .stdout(full)
        .output()
        .expect("babble runs");
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains("standard output"), "{err}");
}

/// The names of the files in `dir`, sorted, but for the list of them babble keeps there.
#[allow(dead_code)] // not every test crate lists a directory
pub fn file_names(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("ls")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|name| name != babble::experiment::output_manifest::OUTPUT_MANIFEST)
        .collect();
    names.sort();
    names
}
