//! `babble bench --online`: the online learner's samples per second for planar m = 20 and
//! m = 5, and beside them, where `python3` with numpy is found, those of the same loop in
//! plain numpy (`scripts/online-goal-babbling.py`), with each side's final error to show that
//! both learn.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::Context;
use babble::experiment::online_bench::{
    ONLINE_CASES, OnlineBenchResult, SAMPLES_PER_RUN, measure_online, online_params, peer_setup,
};

use super::stdout;

/// The numpy peer, carried in the binary so that it runs wherever babble does.
const NUMPY_PEER: &str = include_str!("../../scripts/online-goal-babbling.py");

/// Runs of each case on babble's side: seeds 1 to 3, as in the agreement figures.
const RUNS: u64 = 3;

/// The numpy peer's figures for one case, as the script prints them.
#[derive(serde::Deserialize, serde::Serialize)]
struct PeerResult {
    samples: u64,
    samples_per_sec: f64,
    start_error_m: f64,
    final_error_m: f64,
    prototypes: usize,
    numpy: String,
}

pub fn main(peer_samples: u64, json: bool) -> anyhow::Result<()> {
    let dir = std::env::temp_dir().join(format!("babble-bench-online-{}", std::process::id()));
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    let result = run_cases(&dir, peer_samples, json);
    let _ = std::fs::remove_dir_all(&dir);
    result
}

fn run_cases(dir: &Path, peer_samples: u64, json: bool) -> anyhow::Result<()> {
    let script = dir.join("online-goal-babbling.py");
    std::fs::write(&script, NUMPY_PEER)?;
    let python = find_numpy();
    if !json {
        stdout::line(format_args!(
            "single thread{}; babble: {RUNS} runs of {SAMPLES_PER_RUN} samples from scratch; \
             numpy peer: {}",
            super::bench_ik::cpu_model()
                .map(|c| format!(" on {c}"))
                .unwrap_or_default(),
            match &python {
                Some(_) => format!("1 run of {peer_samples} samples"),
                None => "not run (no python3 with numpy found)".to_string(),
            }
        ))?;
        stdout::line(format_args!(
            "{:<18} {:>14} {:>11} {:>7} {:>14} {:>11} {:>7} {:>9}",
            "case",
            "babble smp/s",
            "error cm",
            "protos",
            "numpy smp/s",
            "error cm",
            "protos",
            "ratio"
        ))?;
    }
    let mut rows = Vec::new();
    for case in ONLINE_CASES {
        let ours = measure_online(case, RUNS)?;
        let peer = match (&python, peer_setup(&online_params(case)?)) {
            (Some(python), Some(setup)) => {
                let setup_path = dir.join(format!("setup-m{}.json", case.joints));
                std::fs::write(&setup_path, serde_json::to_string(&setup)?)?;
                Some(run_peer(python, &script, &setup_path, peer_samples)?)
            }
            _ => None,
        };
        if !json {
            print_row(&ours, peer.as_ref())?;
        }
        rows.push(serde_json::json!({ "babble": ours, "numpy": peer }));
    }
    if json {
        let cpu = super::bench_ik::cpu_model();
        let out = serde_json::json!({ "cpu": cpu, "cases": rows });
        stdout::line(format_args!("{}", serde_json::to_string_pretty(&out)?))?;
    }
    Ok(())
}

fn print_row(ours: &OnlineBenchResult, peer: Option<&PeerResult>) -> anyhow::Result<()> {
    let peer_columns = match peer {
        Some(p) => format!(
            "{:>14.0} {:>11.2} {:>7} {:>8.0}x",
            p.samples_per_sec,
            p.final_error_m * 100.0,
            p.prototypes,
            ours.samples_per_sec / p.samples_per_sec
        ),
        None => format!("{:>14} {:>11} {:>7} {:>9}", "-", "-", "-", "-"),
    };
    stdout::line(format_args!(
        "{:<18} {:>14.0} {:>11.2} {:>7} {peer_columns}",
        ours.case,
        ours.samples_per_sec,
        ours.final_error_m * 100.0,
        ours.prototypes
    ))
}

/// `python3` if it runs and imports numpy.
fn find_numpy() -> Option<PathBuf> {
    let python = PathBuf::from("python3");
    let ok = Command::new(&python)
        .args(["-c", "import numpy"])
        .output()
        .is_ok_and(|o| o.status.success());
    ok.then_some(python)
}

fn run_peer(
    python: &Path,
    script: &Path,
    setup: &Path,
    samples: u64,
) -> anyhow::Result<PeerResult> {
    let output = Command::new(python)
        .arg(script)
        .arg("--setup")
        .arg(setup)
        .args(["--samples", &samples.to_string()])
        .output()
        .context("running the numpy peer")?;
    if !output.status.success() {
        anyhow::bail!(
            "the numpy peer failed: {}",
            String::from_utf8_lossy(&output.stderr).trim()
        );
    }
    let text = String::from_utf8_lossy(&output.stdout);
    serde_json::from_str(text.trim()).context("reading the numpy peer's figures")
}
