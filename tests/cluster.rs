//! The Slurm scripts in docs/cluster, run against a stand-in `sbatch` that runs each job at
//! once, as Slurm would: every task of an array with its `SLURM_ARRAY_*` variables, a job
//! that depends on another only if all of that one's tasks succeeded. (A real single-node
//! Slurm runs them the same way; docs/cluster/README.md says how it was checked.)

#![cfg(unix)]

mod common;

use std::os::unix::fs::PermissionsExt;
use std::path::Path;
use std::process::{Command, Output};

/// Runs the job a real `sbatch` would queue, then prints its ID (`--parsable`).
const FAKE_SBATCH: &str = r#"#!/usr/bin/env bash
set -euo pipefail
array="" output="" exports="" dependency=""
while [[ $1 == --* ]]; do
    case $1 in
    --array=*) array=${1#--array=} ;;
    --output=*) output=${1#--output=} ;;
    --export=*) exports=${1#--export=} ;;
    --dependency=*) dependency=${1#--dependency=} ;;
    --cpus-per-task=*) export SLURM_CPUS_PER_TASK=${1#--cpus-per-task=} ;;
    esac
    shift
done
script=$1
id=$(($(cat "$FAKE_SLURM/next" 2>/dev/null || echo 100) + 1))
echo "$id" >"$FAKE_SLURM/next"
IFS=, read -ra pairs <<<"$exports"
for pair in "${pairs[@]}"; do
    [[ $pair == ALL ]] || export "${pair?}"
done
if [[ -n $dependency ]]; then
    after=${dependency#afterok:}
    if [[ ! -e $FAKE_SLURM/ok-$after ]]; then
        echo "$id" >>"$FAKE_SLURM/cancelled"
        echo "$id"
        exit 0
    fi
fi
run() { # task, log
    if bash "$script" >"$2" 2>&1; then :; else echo "$id" >>"$FAKE_SLURM/failed"; fi
}
if [[ -n $array ]]; then
    export SLURM_ARRAY_JOB_ID=$id SLURM_ARRAY_TASK_COUNT=${array#1-}
    for ((task = 1; task <= SLURM_ARRAY_TASK_COUNT; task++)); do
        export SLURM_ARRAY_TASK_ID=$task
        run "$task" "${output//%a/$task}"
    done
else
    run 0 "$output"
fi
grep -qx "$id" "$FAKE_SLURM/failed" 2>/dev/null || touch "$FAKE_SLURM/ok-$id"
echo "$id"
"#;

fn submit(slurm: &Path, args: &[&str]) -> Output {
    let bin = slurm.join("bin");
    std::fs::create_dir_all(&bin).expect("bin");
    let sbatch = bin.join("sbatch");
    std::fs::write(&sbatch, FAKE_SBATCH).expect("sbatch");
    std::fs::set_permissions(&sbatch, std::fs::Permissions::from_mode(0o755)).expect("chmod");
    let path = format!(
        "{}:{}",
        bin.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    Command::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/docs/cluster/submit.sh"
    ))
    .args(args)
    .current_dir(slurm)
    .env("PATH", path)
    .env("FAKE_SLURM", slurm)
    .env("BABBLE", env!("CARGO_BIN_EXE_babble"))
    .output()
    .expect("submit.sh runs")
}

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

const SWEEP: &[&str] = &[
    "sweep",
    "--preset",
    "fig7-height",
    "--set",
    "epochs=200",
    "--set",
    "trials=2",
    "--set",
    "eval_every=50",
    // A value with a space: the jobs get the arguments as they were given.
    "--set",
    "home_rad=[0.0, 0.5]",
    "--param",
    "range_rad",
    "--values",
    "0.1,0.5",
];

#[test]
fn the_job_array_runs_every_shard_and_the_merge_writes_what_one_run_writes() {
    let tmp = tempfile::tempdir().expect("tmp");
    let mut args = vec!["3", "swept"];
    args.extend(SWEEP);
    let o = submit(tmp.path(), &args);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("3 tasks"), "{}", text(&o));
    let shards = tmp.path().join("swept.shards");
    for i in 1..=3 {
        assert!(
            shards.join(format!("shard-{i}/shard.json")).is_file(),
            "shard {i}: {}",
            std::fs::read_to_string(shards.join(format!("logs/shard-{i}.out"))).unwrap_or_default()
        );
    }
    let merged = tmp.path().join("swept");
    let log = std::fs::read_to_string(shards.join("logs/merge.out")).unwrap_or_default();
    assert!(merged.join("summary.json").is_file(), "merge: {log}");
    let single = tmp.path().join("single");
    let mut one: Vec<&str> = SWEEP.to_vec();
    let single_s = single.display().to_string();
    one.extend(["--out", &single_s]);
    let o = common::babble(&one);
    assert!(o.status.success(), "{}", common::stderr(&o));
    for name in ["sweep.csv", "config.toml"] {
        let a = std::fs::read(single.join(name)).expect("single");
        let b = std::fs::read(merged.join(name)).expect("merged");
        assert!(a == b, "{name} differs");
    }
    assert!(
        std::fs::read_to_string(merged.join("config.toml"))
            .expect("config")
            .contains("home_rad = [0.0, 0.5]")
    );
}

#[test]
fn figures_get_their_report_and_a_failed_shard_cancels_the_merge() {
    let tmp = tempfile::tempdir().expect("tmp");
    let o = submit(
        tmp.path(),
        &[
            "2", "figs", "figure", "fig2", "fig7a", "--quick", "--trials", "1",
        ],
    );
    assert!(o.status.success(), "{}", text(&o));
    let figs = tmp.path().join("figs");
    for name in ["fig2.png", "fig7a.png", "fig7a.csv", "report.md"] {
        assert!(figs.join(name).is_file(), "{name}");
    }
    // A shard that fails (an unknown key) leaves the merge cancelled and no output.
    let o = submit(
        tmp.path(),
        &[
            "2",
            "bad",
            "figure",
            "fig2",
            "--quick",
            "--set",
            "no_such_key=1",
        ],
    );
    assert!(o.status.success(), "{}", text(&o));
    let cancelled = std::fs::read_to_string(tmp.path().join("cancelled")).unwrap_or_default();
    assert_eq!(cancelled.lines().count(), 1, "{cancelled}");
    assert!(!tmp.path().join("bad").exists());
    let log = std::fs::read_to_string(tmp.path().join("bad.shards/logs/shard-1.out"))
        .expect("the shard's log");
    assert!(log.contains("no_such_key"), "{log}");
    // Bad use of the script itself.
    for bad in [
        &["0", "x", "figure", "all"][..],
        &["2", "x", "run", "--preset", "p"],
    ] {
        let o = submit(tmp.path(), bad);
        assert_eq!(o.status.code(), Some(2), "{bad:?}: {}", text(&o));
    }
}
