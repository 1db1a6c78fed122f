//! Running the `babble` binary as a user would, shared by the command-line tests.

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
