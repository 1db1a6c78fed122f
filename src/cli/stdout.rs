//! What the subcommands print as their results. A standard output that will not take them (a
//! full disk, a closed file) is an error on one line and a failing status, not a panic.

use std::fmt::Arguments;
use std::io::Write;

use anyhow::Context;

/// Writes `text` and a newline to standard output: `line(format_args!(...))?`.
pub fn line(text: Arguments) -> anyhow::Result<()> {
    print(&format!("{text}\n"))
}

/// Writes `text` to standard output as it is, and flushes it so a failure shows here.
pub fn print(text: &str) -> anyhow::Result<()> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .context("writing to standard output")
}
