//! Shards as a cluster runs them: N separate `babble … --shard I/N` processes, then
//! `babble merge`, give exactly the files one run writes (data byte for byte but for the
//! measured times, images pixel for pixel); merges of shards that do not belong together are
//! refused with one line, status 2, and nothing written.

mod common;
mod waiting;

use std::path::Path;

use common::{babble, file_names, stderr};

const SWEEP: &[&str] = &[
    "sweep",
    "--preset",
    "fig7-height",
    "--set",
    "epochs=300",
    "--set",
    "trials=3",
    "--set",
    "eval_every=50",
    "--param",
    "range_rad",
    "--values",
    "0.1,0.5",
];

/// A sweep figure, a figure of snapshots and the humanoid's reach, which runs as one trial.
const FIGURES: &[&str] = &[
    "figure", "fig7a", "fig2", "fig11", "--quick", "--trials", "1",
];

fn run_ok(args: &[&str]) {
    let out = babble(args);
    assert!(out.status.success(), "{args:?}: {}", stderr(&out));
}

fn with(base: &[&str], more: &[&str]) -> Vec<String> {
    base.iter().chain(more).map(|s| s.to_string()).collect()
}

fn run_with(base: &[&str], more: &[&str]) {
    let args = with(base, more);
    run_ok(&args.iter().map(String::as_str).collect::<Vec<_>>());
}

/// Runs `base` as `count` shards, each its own process, into `dir/partI`; returns their
/// directories.
fn run_shards(base: &[&str], dir: &Path, count: usize) -> Vec<String> {
    (1..=count)
        .map(|i| {
            let part = path(dir, &format!("part{i}"));
            run_with(base, &["--shard", &format!("{i}/{count}"), "--out", &part]);
            part
        })
        .collect()
}

fn path(dir: &Path, name: &str) -> String {
    dir.join(name).display().to_string()
}

fn read(dir: &Path, name: &str) -> String {
    std::fs::read_to_string(dir.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// The text without the lines (JSON) or columns (CSV) that hold measured times.
fn without_times(name: &str, text: &str) -> String {
    if name.ends_with(".csv") {
        let rows = csv_rows(text);
        let header = rows.first().cloned().unwrap_or_default();
        let keep: Vec<usize> = (0..header.len())
            .filter(|&i| header[i] != "elapsed_secs")
            .collect();
        rows.iter()
            .map(|f| {
                let kept: Vec<&str> = keep.iter().map(|&i| f[i].as_str()).collect();
                format!("{kept:?}")
            })
            .collect::<Vec<_>>()
            .join("\n")
    } else {
        text.lines()
            .filter(|l| !l.contains("wall_secs"))
            .collect::<Vec<_>>()
            .join("\n")
    }
}

/// Every file of `single` is in `merged` and equal: text byte for byte but for measured times,
/// PNGs pixel for pixel; and `merged` holds nothing else.
fn assert_same_output(single: &Path, merged: &Path) {
    assert_eq!(file_names(single), file_names(merged));
    for name in file_names(single) {
        if name.ends_with(".png") {
            let a = image::open(single.join(&name)).expect("png").to_rgba8();
            let b = image::open(merged.join(&name)).expect("png").to_rgba8();
            assert_eq!(a.dimensions(), b.dimensions(), "{name}");
            assert!(a.as_raw() == b.as_raw(), "{name}: pixels differ");
        } else if name.ends_with(".md") {
            continue;
        } else {
            let (a, b) = (read(single, &name), read(merged, &name));
            let data = [".csv", ".json"].iter().any(|e| name.ends_with(e));
            if data {
                assert_eq!(without_times(&name, &a), without_times(&name, &b), "{name}");
                // The comparison is not empty: the data are there.
                assert!(without_times(&name, &a).lines().count() > 1, "{name}");
            } else {
                assert_eq!(a, b, "{name}");
            }
        }
    }
}

#[test]
fn a_sweep_in_three_processes_merges_into_the_files_one_run_writes() {
    let tmp = tempfile::tempdir().expect("tmp");
    let single = tmp.path().join("single");
    run_with(SWEEP, &["--out", &single.display().to_string()]);
    let parts = run_shards(SWEEP, tmp.path(), 3);
    // Every trial ran in exactly one shard.
    let trials: usize = parts
        .iter()
        .map(|p| {
            let text = read(Path::new(p), "trials.json");
            let v: serde_json::Value = serde_json::from_str(&text).expect("json");
            v.as_array().expect("array").len()
        })
        .sum();
    assert_eq!(trials, 6);
    let merged = tmp.path().join("merged");
    let mut args = vec!["merge"];
    // Given in any order.
    args.extend([&parts[2], &parts[0], &parts[1]].map(String::as_str));
    let out = merged.display().to_string();
    args.extend(["--out", &out]);
    run_ok(&args);
    assert_same_output(&single, &merged);
    assert_eq!(read(&single, "sweep.csv"), read(&merged, "sweep.csv"));
}

/// The rows of CSV `text`, each as its fields.
fn csv_rows(text: &str) -> Vec<Vec<String>> {
    csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(text.as_bytes())
        .records()
        .map(|r| r.expect("CSV").iter().map(String::from).collect())
        .collect()
}

/// Sweeps over list values (docs/run.md's `--values '[0, 0],[0.5, 0.5]'`), whole and merged from
/// two processes: `sweep.csv` reads back with one field per column, each value whole in its
/// field, quoted as CSV quotes it.
#[test]
fn list_values_stay_one_field_of_sweep_csv_whole_and_merged() {
    let tmp = tempfile::tempdir().expect("tmp");
    let cases = [
        (
            "fig7-height",
            "home_rad",
            "[0, 0],[0.5, 0.5]",
            ["[0, 0]", "[0.5, 0.5]"],
        ),
        (
            "fig7-height",
            "observe",
            r#"["y"],["x"]"#,
            [r#"["y"]"#, r#"["x"]"#],
        ),
    ];
    for (preset, param, values, labels) in cases {
        let sweep = [
            "sweep",
            "--preset",
            preset,
            "--set",
            "epochs=100",
            "--set",
            "trials=2",
            "--set",
            "eval_every=50",
            "--param",
            param,
            "--values",
            values,
        ];
        let single = tmp.path().join(format!("{param}-single"));
        run_with(&sweep, &["--out", &single.display().to_string()]);
        let parts = run_shards(&sweep, &tmp.path().join(param), 2);
        let merged = tmp.path().join(format!("{param}-merged"));
        let out = merged.display().to_string();
        run_ok(&["merge", &parts[0], &parts[1], "--out", &out]);
        for dir in [&single, &merged] {
            let text = read(dir, "sweep.csv");
            let rows = csv_rows(&text);
            assert_eq!(
                rows[0].join(","),
                "value,trial,epoch,samples,error_mean_m,error_rms_m"
            );
            assert!(rows.iter().all(|r| r.len() == 6), "{param}:\n{text}");
            let mut seen: Vec<&str> = rows[1..].iter().map(|r| r[0].as_str()).collect();
            seen.dedup();
            assert_eq!(seen, labels, "{param}:\n{text}");
            // Written as CSV writes those fields: quoted where they must be, nowhere else.
            let mut again = csv::Writer::from_writer(Vec::new());
            for row in &rows {
                again.write_record(row).expect("write");
            }
            let again = String::from_utf8(again.into_inner().expect("flush")).expect("UTF-8");
            assert_eq!(text, again, "{param}");
        }
        assert_eq!(read(&single, "sweep.csv"), read(&merged, "sweep.csv"));
    }
}

#[test]
fn a_sweep_whose_trials_diverge_in_two_processes_merges_into_what_one_run_writes() {
    // Effector noise this large makes the model non-finite within the first epochs.
    let diverging: Vec<&str> = SWEEP
        .iter()
        .map(|a| match *a {
            "range_rad" => "noise_effector_m",
            "0.1,0.5" => "0,1e300",
            other => other,
        })
        .collect();
    let tmp = tempfile::tempdir().expect("tmp");
    let single = tmp.path().join("single");
    run_with(&diverging, &["--out", &single.display().to_string()]);
    assert!(read(&single, "summary.json").contains("\"diverged\": 3"));
    let parts = run_shards(&diverging, tmp.path(), 2);
    let merged = tmp.path().join("merged");
    let out = merged.display().to_string();
    run_ok(&["merge", &parts[0], &parts[1], "--out", &out]);
    assert_same_output(&single, &merged);
}

#[test]
fn figures_in_three_processes_merge_into_the_files_and_report_one_run_writes() {
    let tmp = tempfile::tempdir().expect("tmp");
    let single = tmp.path().join("single");
    let single_s = single.display().to_string();
    let report = path(&single, "report.md");
    run_with(FIGURES, &["--out", &single_s, "--report", &report]);
    let parts = run_shards(FIGURES, tmp.path(), 3);
    // The humanoid's trial runs whole in one shard, which draws the figure.
    let holding: Vec<&String> = parts
        .iter()
        .filter(|p| Path::new(p).join("fig11.png").is_file())
        .collect();
    assert_eq!(holding.len(), 1, "{parts:?}");
    // A report into a directory that does not exist is refused before anything is merged.
    let elsewhere = tmp.path().join("elsewhere");
    let nowhere = path(&tmp.path().join("no-such-dir"), "report.md");
    let mut args = vec!["merge"];
    args.extend(parts.iter().map(String::as_str));
    let elsewhere_s = elsewhere.display().to_string();
    args.extend(["--out", &elsewhere_s, "--report", &nowhere]);
    let o = babble(&args);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("does not exist"), "{}", stderr(&o));
    assert!(!elsewhere.exists(), "nothing merged");
    let merged = tmp.path().join("merged");
    let merged_s = merged.display().to_string();
    let merged_report = path(&merged, "report.md");
    let mut args = vec!["merge"];
    args.extend(parts.iter().map(String::as_str));
    args.extend(["--out", &merged_s, "--report", &merged_report]);
    run_ok(&args);
    assert_same_output(&single, &merged);
    // The reports differ only in the paths they name and the measured times.
    let strip = |text: String, dir: &str| -> Vec<String> {
        text.replace(dir, "DIR")
            .lines()
            .filter(|l| !l.starts_with("Experiment time") && !l.starts_with("| ["))
            .map(str::to_string)
            .collect()
    };
    let (a, b) = (
        strip(read(&single, "report.md"), &single_s),
        strip(read(&merged, "report.md"), &merged_s),
    );
    assert_eq!(a, b);
    assert!(a.iter().any(|l| l.starts_with("## fig11")), "{a:?}");
    // A figure of the merged directory is redrawn from its data, as from a single run's.
    let again = babble(&[
        "figure",
        "fig7a",
        "--quick",
        "--trials",
        "1",
        "--out",
        &merged_s,
        "--report",
        &merged_report,
    ]);
    assert!(again.status.success(), "{}", stderr(&again));
    assert!(
        String::from_utf8_lossy(&again.stdout).contains("redrawn from the same experiment's data"),
        "{}",
        String::from_utf8_lossy(&again.stdout)
    );
}

fn refused(args: &[&str], names: &str) {
    let out = babble(args);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
    let err = stderr(&out);
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains(names), "{err} should name {names}");
}

#[test]
fn shards_that_do_not_belong_together_are_refused_and_nothing_is_written() {
    let tmp = tempfile::tempdir().expect("tmp");
    let dir = |n: &str| path(tmp.path(), n);
    for i in 1..=2 {
        run_with(
            SWEEP,
            &[
                "--shard",
                &format!("{i}/2"),
                "--out",
                &dir(&format!("p{i}")),
            ],
        );
    }
    run_with(
        SWEEP,
        &["--set", "seed=9", "--shard", "2/2", "--out", &dir("seed9")],
    );
    run_with(SWEEP, &["--shard", "2/3", "--out", &dir("of3")]);
    let out = dir("merged");
    refused(
        &["merge", &dir("p1"), "--out", &out],
        "shard 2 of 2 missing",
    );
    refused(
        &["merge", &dir("p1"), &dir("p1"), &dir("p2"), "--out", &out],
        "given twice",
    );
    refused(
        &["merge", &dir("p1"), &dir("seed9"), "--out", &out],
        "configs, seeds or scale differ",
    );
    refused(
        &["merge", &dir("p1"), &dir("of3"), "--out", &out],
        "different experiments",
    );
    refused(
        &["merge", &dir("nothing"), "--out", &out],
        "no finished shard",
    );
    // Another babble version's shard.
    let manifest = Path::new(&dir("p2")).join("shard.json");
    let text = std::fs::read_to_string(&manifest).expect("manifest");
    let older = text.replace(
        &format!("\"babble\": \"{}\"", env!("CARGO_PKG_VERSION")),
        "\"babble\": \"0.0.1\"",
    );
    assert_ne!(older, text);
    std::fs::write(&manifest, older).expect("write");
    refused(
        &["merge", &dir("p1"), &dir("p2"), "--out", &out],
        "babble 0.0.1",
    );
    // A shard that holds other units than its slice.
    std::fs::write(&manifest, text.replace("range_rad=0.5#", "range_rad=0.1#")).expect("write");
    refused(
        &["merge", &dir("p1"), &dir("p2"), "--out", &out],
        "other units than its slice",
    );
    // A figures' shard beside a sweep's.
    run_with(
        &["figure", "fig2", "--quick"],
        &["--shard", "2/2", "--out", &dir("fig")],
    );
    refused(
        &["merge", &dir("p1"), &dir("fig"), "--out", &out],
        "different experiments",
    );
    assert!(!Path::new(&out).exists(), "a refused merge writes nothing");
    // A shard does not take a figure directory's files for its own.
    let figures = dir("figures");
    run_ok(&["figure", "fig2", "--quick", "--out", &figures]);
    refused(
        &[
            "figure", "fig2", "--quick", "--shard", "1/1", "--out", &figures,
        ],
        "an output of `babble figure`",
    );
    assert!(Path::new(&figures).join("fig2.png").is_file());

    // The shard itself is checked too.
    let bad = with(SWEEP, &["--shard", "3/2", "--out", &out]);
    refused(
        &bad.iter().map(String::as_str).collect::<Vec<_>>(),
        "expected I/N",
    );
    refused(
        &[
            "figure",
            "fig2",
            "--quick",
            "--shard",
            "1/2",
            "--report",
            &dir("r.md"),
            "--out",
            &out,
        ],
        "--report",
    );
    assert!(!Path::new(&out).exists());
}

/// Runs `babble merge` with at most 4 GiB of address space and 60 s, so a merge that
/// allocates by what a file claims fails here instead of taking the machine's memory.
#[cfg(unix)]
fn merge_bounded(dirs: &[&str], out: &str) -> std::process::Output {
    use std::process::{Command, Stdio};
    let mut child = Command::new("sh")
        .arg("-c")
        .arg("ulimit -v 4194304 && exec \"$0\" \"$@\"")
        .arg(env!("CARGO_BIN_EXE_babble"))
        .arg("merge")
        .args(dirs)
        .args(["--out", out])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("babble runs");
    waiting::wait_at_most(
        &mut child,
        std::time::Duration::from_secs(60),
        "babble merge",
    );
    child.wait_with_output().expect("output")
}

#[cfg(unix)]
fn refused_bounded(dirs: &[&str], out: &str, names: &[&str]) {
    let output = merge_bounded(dirs, out);
    let err = stderr(&output);
    assert_eq!(output.status.code(), Some(2), "{dirs:?}: {err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    for name in names {
        assert!(err.contains(name), "{err} should name {name}");
    }
    assert!(!Path::new(out).exists(), "a refused merge writes nothing");
}

/// Edits the JSON file `name` of shard directory `dir` in place.
fn edit_json(dir: &Path, name: &str, edit: impl FnOnce(&mut serde_json::Value)) {
    let path = dir.join(name);
    let mut value: serde_json::Value = serde_json::from_str(&read(dir, name)).expect("json");
    edit(&mut value);
    std::fs::write(&path, serde_json::to_vec(&value).expect("json")).expect("write");
}

/// A fresh copy of shard directory `from` as `to`.
fn copy_shard(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).expect("mkdir");
    for name in file_names(from) {
        std::fs::copy(from.join(&name), to.join(&name)).expect("copy");
    }
}

#[cfg(unix)]
#[test]
fn a_shard_count_or_index_out_of_range_is_refused_before_anything_is_sized_by_it() {
    let tmp = tempfile::tempdir().expect("tmp");
    let parts = run_shards(SWEEP, tmp.path(), 2);
    let (p1, p2) = (Path::new(&parts[0]), Path::new(&parts[1]));
    let out = path(tmp.path(), "merged");

    // The most shards `--shard I/N` accepts is the most a merge takes.
    let huge = tmp.path().join("huge");
    copy_shard(p1, &huge);
    edit_json(&huge, "shard.json", |m| {
        m["shard"]["count"] = serde_json::json!(u64::MAX);
    });
    let huge_s = huge.display().to_string();
    refused_bounded(
        &[&huge_s],
        &out,
        &[&huge.join("shard.json").display().to_string(), "≤ 100000"],
    );
    let over = with(SWEEP, &["--shard", "1/100001", "--out", &out]);
    refused(
        &over.iter().map(String::as_str).collect::<Vec<_>>(),
        "≤ 100000",
    );

    // An index above the count, with no units and no trials, would otherwise fit its slice.
    let extra = tmp.path().join("extra");
    copy_shard(p2, &extra);
    edit_json(&extra, "shard.json", |m| {
        m["shard"]["index"] = serde_json::json!(3);
        m["units"] = serde_json::json!([]);
    });
    std::fs::write(extra.join("trials.json"), "[]").expect("write");
    let extra_s = extra.display().to_string();
    refused_bounded(
        &[&parts[0], &parts[1], &extra_s],
        &out,
        &["shard 3/2", "1 ≤ I ≤ N"],
    );
    edit_json(&extra, "shard.json", |m| {
        m["shard"]["index"] = serde_json::json!(0);
    });
    refused_bounded(&[&parts[0], &parts[1], &extra_s], &out, &["shard 0/2"]);

    // Every shard has the same count.
    edit_json(p1, "shard.json", |m| {
        m["shard"]["count"] = serde_json::json!(3);
    });
    refused_bounded(&[&parts[0], &parts[1]], &out, &["the shard counts differ"]);
}

/// Runs sweep shards `1/2` and `2/2` into `dir`; returns their directories.
fn sweep_shards(dir: &Path) -> (std::path::PathBuf, std::path::PathBuf) {
    let parts = run_shards(SWEEP, dir, 2);
    (parts[0].clone().into(), parts[1].clone().into())
}

#[cfg(unix)]
#[test]
fn trial_records_that_are_not_the_shards_slice_are_refused_naming_the_file() {
    let tmp = tempfile::tempdir().expect("tmp");
    let (p1, p2) = sweep_shards(tmp.path());
    let out = path(tmp.path(), "merged");
    let edited = tmp.path().join("edited");
    let trials_json = edited.join("trials.json").display().to_string();
    let edited_s = edited.display().to_string();
    let p2_s = p2.display().to_string();
    // Each edit of shard 1's trials, and what the refusal names.
    type Edit = Box<dyn Fn(&mut serde_json::Value)>;
    let edits: Vec<(Edit, &str)> = vec![
        (
            Box::new(|t| {
                for record in t.as_array_mut().expect("array") {
                    for point in record["curve"].as_array_mut().expect("curve") {
                        let e = point[0].as_u64().expect("epoch");
                        point[0] = serde_json::json!(e * 1000 + 7);
                    }
                }
            }),
            "evaluation 1 at epoch 7",
        ),
        (
            Box::new(|t| {
                let curve = t[0]["curve"].as_array_mut().expect("curve");
                curve.pop();
            }),
            "stops at epoch 250",
        ),
        (
            Box::new(|t| {
                let curve = t[0]["curve"].as_array_mut().expect("curve");
                let last = curve.last().expect("point").clone();
                curve.push(last);
            }),
            "8 evaluations, more than the 7",
        ),
        (
            Box::new(|t| t[0]["diverged_at"] = serde_json::json!(40)),
            "diverged at epoch 40",
        ),
        (
            Box::new(|t| t[0]["trial"] = serde_json::json!(7)),
            "trial 7",
        ),
        (
            Box::new(|t| t[0]["point"] = serde_json::json!(1)),
            "range_rad=0.5#",
        ),
        (
            Box::new(|t| {
                let twin = t[0].clone();
                t.as_array_mut().expect("array").push(twin);
            }),
            "twice",
        ),
        (
            Box::new(|t| {
                t.as_array_mut().expect("array").pop();
            }),
            "lacks",
        ),
        (
            Box::new(|t| t[0]["curve"][1][1] = serde_json::json!(-0.5)),
            "negative",
        ),
        (
            Box::new(|t| t[0]["run"] = serde_json::json!("fig7a")),
            "fig7a",
        ),
    ];
    for (edit, names) in &edits {
        let _ = std::fs::remove_dir_all(&edited);
        copy_shard(&p1, &edited);
        edit_json(&edited, "trials.json", edit);
        refused_bounded(&[&edited_s, &p2_s], &out, &[&trials_json, names]);
    }
    // A trial moved from one shard's file to the other's, each still a trial of the sweep.
    let moved = tmp.path().join("moved");
    copy_shard(&p2, &moved);
    let _ = std::fs::remove_dir_all(&edited);
    copy_shard(&p1, &edited);
    let mut taken = serde_json::Value::Null;
    edit_json(&edited, "trials.json", |t| {
        taken = t.as_array_mut().expect("array").remove(0);
    });
    edit_json(&moved, "trials.json", |t| {
        t.as_array_mut().expect("array").push(taken);
    });
    let moved_s = moved.display().to_string();
    refused_bounded(&[&edited_s, &moved_s], &out, &["trials.json", "shard 1/2"]);
    // Unedited, they merge.
    let merged = merge_bounded(&[&p1.display().to_string(), &p2_s], &out);
    assert!(merged.status.success(), "{}", stderr(&merged));
}

#[cfg(unix)]
#[test]
fn a_figure_shard_with_rewritten_epochs_is_refused() {
    let tmp = tempfile::tempdir().expect("tmp");
    let part = tmp.path().join("part");
    run_with(
        &["figure", "fig7a", "--quick", "--trials", "1"],
        &["--shard", "1/1", "--out", &part.display().to_string()],
    );
    edit_json(&part, "trials.json", |t| {
        for record in t.as_array_mut().expect("array") {
            for point in record["curve"].as_array_mut().expect("curve") {
                let e = point[0].as_u64().expect("epoch");
                point[0] = serde_json::json!(e * 1000 + 7);
            }
        }
    });
    let out = path(tmp.path(), "merged");
    refused_bounded(
        &[&part.display().to_string()],
        &out,
        &[
            &part.join("trials.json").display().to_string(),
            "evaluation 1 at epoch 7",
        ],
    );
    // `babble figure` plans each figure once.
    edit_json(&part, "shard.json", |m| {
        m["request"]["ids"] = serde_json::json!(["fig7a", "fig7a"]);
    });
    refused_bounded(
        &[&part.display().to_string()],
        &out,
        &["figure `fig7a` twice"],
    );
}

/// A merge whose standard output will not take its summary (a full disk) says so on one line
/// with a failing status, as `run` does, and leaves the merged files it wrote complete.
#[cfg(target_os = "linux")]
#[test]
fn a_merge_to_a_full_stdout_fails_on_one_line_without_panicking() {
    let tmp = tempfile::tempdir().expect("tmp");
    let parts = run_shards(SWEEP, tmp.path(), 2);
    let merged = tmp.path().join("merged");
    let args = ["merge", &parts[0], &parts[1], "--out"];
    common::assert_fails_on_full_stdout(&args, &merged);
    assert!(file_names(&merged).contains(&"sweep.csv".to_string()));
}

/// A whole figure's files in a shard are read as babble reads every input: each one the shard
/// ran must be there, a regular file (not a link to elsewhere, a FIFO or a device) within a
/// size limit checked before reading; anything else is refused before `--out` is touched.
#[cfg(unix)]
#[test]
fn a_figure_shard_whose_files_are_links_fifos_huge_or_missing_is_refused() {
    let tmp = tempfile::tempdir().expect("tmp");
    let part = tmp.path().join("part");
    run_with(
        &["figure", "fig2", "--quick", "--trials", "1"],
        &["--shard", "1/1", "--out", &part.display().to_string()],
    );
    let secret = tmp.path().join("secret.csv");
    std::fs::write(&secret, "not the figure's\n").expect("write");
    let out = path(tmp.path(), "merged");
    let case = |name: &str, damage: &dyn Fn(&Path), names: &[&str]| {
        let copy = tmp.path().join(name);
        copy_shard(&part, &copy);
        damage(&copy);
        refused_bounded(&[&copy.display().to_string()], &out, names);
    };
    case(
        "linked",
        &|dir| {
            std::fs::remove_file(dir.join("fig2.csv")).expect("rm");
            std::os::unix::fs::symlink(&secret, dir.join("fig2.csv")).expect("symlink");
        },
        &["fig2.csv is a symbolic link", "regular files"],
    );
    case(
        "fifo",
        &|dir| {
            std::fs::remove_file(dir.join("fig2.svg")).expect("rm");
            let made = std::process::Command::new("mkfifo")
                .arg(dir.join("fig2.svg"))
                .status()
                .expect("mkfifo runs");
            assert!(made.success());
        },
        &["fig2.svg is a FIFO", "regular files"],
    );
    // Sparse: larger than the limit on its size alone, without filling the disk.
    case(
        "huge",
        &|dir| {
            let csv = std::fs::OpenOptions::new()
                .write(true)
                .open(dir.join("fig2.csv"))
                .expect("open");
            csv.set_len((64 << 20) + 1).expect("grow");
        },
        &["fig2.csv is too large", "at most 67108864 bytes"],
    );
    for name in ["fig2.svg", "fig2.csv", "fig2.toml", "fig2.png"] {
        case(
            &format!("without-{name}"),
            &|dir| std::fs::remove_file(dir.join(name)).expect("rm"),
            &[&format!("{name} is missing")],
        );
    }
    // The shard as written merges.
    run_ok(&["merge", &part.display().to_string(), "--out", &out]);
    assert!(Path::new(&out).join("fig2.csv").is_file());
}
