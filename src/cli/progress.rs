//! What long subcommands print while they work and once their shard is written.

use babble::experiment::shard::ShardSpec;

use super::stdout;

/// A progress bar over `epochs`.
pub fn epochs_bar(epochs: u64) -> indicatif::ProgressBar {
    indicatif::ProgressBar::new(epochs).with_style(
        indicatif::ProgressStyle::with_template(
            "{bar:40} {percent:>3}% {human_pos}/{human_len} epochs, {eta} left",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    )
}

/// What a `--shard` run prints once its shard is written.
pub fn print_shard_written(
    spec: ShardSpec,
    what: &str,
    out: &std::path::Path,
    secs: f64,
) -> anyhow::Result<()> {
    stdout::line(format_args!(
        "shard {spec}{what} in {} ({secs:.1} s); merge the {} shards with `babble merge DIR... \
         --out DIR`",
        out.display(),
        spec.count
    ))
}
