//! `babble sweep`

use clap::Args;

use babble::experiment::output::final_error_line;
use babble::experiment::output_files::OutputKind;
use babble::experiment::shard::ShardSpec;
use babble::experiment::sweep::write_sweep;
use babble::experiment::sweep_shard::{SweepRequest, run_sweep_shard};
use babble::experiment::{Sweep, SweepSummary};

use super::args::{OutArgs, SourceArgs};
use super::progress::{epochs_bar, print_shard_written};
use super::stdout;

#[derive(Args)]
pub struct SweepArgs {
    #[command(flatten)]
    pub source: SourceArgs,
    /// Override a config key for every value (repeatable, applied in order).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// The config key to vary, e.g. `range_rad`.
    #[arg(long, value_name = "KEY")]
    pub param: String,
    /// Its values, comma-separated, each written as for `--set` (e.g. `0.05,0.1,0.2`, or TOML
    /// arrays for list-valued keys: `[0,0],[0.5,0.5]`).
    #[arg(long, value_name = "V1,V2,...", required = true)]
    pub values: Vec<String>,
    /// Run only the I-th of N balanced slices of the (value, trial) pairs and write them as a
    /// shard into --out; `babble merge` combines the N shards into the sweep's files.
    #[arg(long, value_name = "I/N", conflicts_with = "models")]
    pub shard: Option<String>,
    /// Also write each trial's model file, `model-value-I-trial-K.json` (I counts the values
    /// from 0, in the order given).
    #[arg(long)]
    pub models: bool,
    #[command(flatten)]
    pub output: OutArgs,
}

pub fn main(args: SweepArgs) -> anyhow::Result<()> {
    let table = args.source.table(&args.set)?;
    let values: Vec<String> = args.values.iter().flat_map(|v| split_values(v)).collect();
    let sweep = Sweep::new(&table, &args.param, &values)?;
    let shard: Option<ShardSpec> = args.shard.as_deref().map(str::parse).transpose()?;
    if let Some(spec) = shard {
        let out = args.output.claim(OutputKind::Shard)?;
        let request = SweepRequest::new(&table, &args.param, &values);
        let bar = epochs_bar(sweep.total_epochs().div_ceil(spec.count as u64));
        let secs = run_sweep_shard(&sweep, &request, spec, &out, &|n| bar.inc(n))?;
        bar.finish_and_clear();
        let what = format!(" of the sweep over {}", sweep.key);
        print_shard_written(spec, &what, &args.output.out, secs)?;
        return Ok(());
    }
    let out = args.output.claim(OutputKind::Sweep)?;
    // Online values count samples, batch ones epochs: the bar counts both as steps.
    let bar = epochs_bar(sweep.total_epochs());
    let start = std::time::Instant::now();
    let (runs, models) = match args.models {
        true => {
            let (runs, models) = sweep.run_keeping_models(&|n| bar.inc(n));
            (runs, Some(models))
        }
        false => (sweep.run(&|n| bar.inc(n)), None),
    };
    let wall_secs = start.elapsed().as_secs_f64();
    bar.finish_and_clear();
    let summary = write_sweep(&out, &sweep, &runs, models.as_deref(), wall_secs)?;
    stdout::print(&summary_text(&sweep.key, &summary))
}

/// What `babble sweep` prints when its files are written: a line per value, then the time.
pub fn summary_text(key: &str, summary: &SweepSummary) -> String {
    let mut text = String::new();
    for v in &summary.values {
        let errors = final_error_line(v.final_error_m);
        text += &format!(
            "{key} = {}: {errors}; {} of {} diverged\n",
            v.value, v.diverged, v.trials
        );
    }
    text + &format!("{:.1} s\n", summary.wall_secs)
}

/// `a,b,c` split at the commas outside brackets and quotes, so a value may be a TOML array.
fn split_values(list: &str) -> Vec<String> {
    let (mut values, mut current) = (Vec::new(), String::new());
    let (mut depth, mut quoted) = (0i32, false);
    for c in list.chars() {
        match c {
            '"' => quoted = !quoted,
            '[' if !quoted => depth += 1,
            ']' if !quoted => depth -= 1,
            ',' if !quoted && depth <= 0 => {
                values.push(std::mem::take(&mut current));
                continue;
            }
            _ => {}
        }
        current.push(c);
    }
    values.push(current);
    values
}

#[cfg(test)]
mod tests {
    use super::split_values;

    #[test]
    fn values_split_outside_arrays_and_strings() {
        assert_eq!(split_values("0.05,0.1"), ["0.05", "0.1"]);
        assert_eq!(split_values("[0, 0],[0.5,0.5]"), ["[0, 0]", "[0.5,0.5]"]);
        assert_eq!(split_values("\"a,b\",c"), ["\"a,b\"", "c"]);
        assert_eq!(split_values("x"), ["x"]);
    }
}
