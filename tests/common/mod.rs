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

/// Runs babble with `args` and its standard output on /dev/full, which takes nothing: the
/// command's results have nowhere to go.
#[cfg(target_os = "linux")]
#[allow(dead_code)] // not every test crate needs a full standard output
pub fn babble_to_full_stdout(args: &[&std::ffi::OsStr]) -> Output {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full");
    Command::new(env!("CARGO_BIN_EXE_babble"))
        .args(args)
        .stdout(full)
        .output()
        .expect("babble runs")
}

/// The names of the files in `dir`, sorted.
#[allow(dead_code)] // not every test crate lists a directory
pub fn file_names(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("ls")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}
