//! `babble presets`

use babble::experiment::preset;

use super::stdout;

pub fn main() -> anyhow::Result<()> {
    for p in preset::all() {
        stdout::line(format_args!("{:<16} {}", p.name, p.description()))?;
    }
    Ok(())
}
