//! `babble bench`

use std::time::Duration;

use clap::Args;

use babble::experiment::bench::{CASES, measure};

#[derive(Args)]
pub struct BenchArgs {
    /// Print the results as JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Seconds to measure each case for.
    #[arg(long, default_value_t = 2.0, value_parser = parse_seconds)]
    pub seconds: f64,
}

fn parse_seconds(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 && v <= 600.0 => Ok(v),
        _ => Err(format!(
            "expected a number of seconds in (0, 600], got `{s}`"
        )),
    }
}

pub fn main(args: BenchArgs) -> anyhow::Result<()> {
    let budget = Duration::from_secs_f64(args.seconds);
    let mut results = Vec::new();
    if !args.json {
        println!("single thread, {:.1} s per case", args.seconds);
        println!(
            "{:<30} {:>12} {:>14} {:>10}",
            "case", "epochs/s", "samples/s", "samples/ep"
        );
    }
    for case in CASES {
        let r = measure(case, budget)?;
        if !args.json {
            println!(
                "{:<30} {:>12.0} {:>14.0} {:>10}",
                r.case, r.epochs_per_sec, r.samples_per_sec, r.samples_per_epoch
            );
        }
        results.push(r);
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(&results)?);
    }
    Ok(())
}
