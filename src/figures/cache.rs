//! A sweep figure's earlier runs read back from its files in the output directory, when its
//! `ID.toml` equals the configs it would run. Those files are babble's own, but whatever is
//! there is read with bounds: only regular files, and none larger than a figure writes. A
//! file that is not, like one that does not match, makes the cache stale: the figure runs
//! again and replaces it.

use std::path::Path;

use crate::engine::text_file::read_text_file;
use crate::experiment::sweep::parse_sweep_csv;
use crate::experiment::{Sweep, SweepRun, SweepSummary};

/// The largest `ID.csv` or `ID.json` read back: a figure's data are a few MB at most.
pub const FIGURE_CACHE_LIMIT_BYTES: u64 = 64 << 20;

/// The text of `dir/name` if it is a regular file of at most `limit_bytes`.
fn cached(dir: &Path, name: &str, limit_bytes: u64) -> Option<String> {
    read_text_file(&dir.join(name), limit_bytes, "figure data").ok()
}

/// The runs of an earlier identical sweep in `dir`, and the time it took.
pub(super) fn reuse(
    dir: &Path,
    id: &str,
    toml: &str,
    sweep: &Sweep,
) -> Option<(Vec<SweepRun>, f64)> {
    // A longer file is not these configs.
    let old_toml = cached(dir, &format!("{id}.toml"), toml.len() as u64)?;
    if old_toml != toml {
        return None;
    }
    let csv = cached(dir, &format!("{id}.csv"), FIGURE_CACHE_LIMIT_BYTES)?;
    let runs = parse_sweep_csv(&csv, sweep)?;
    let json = cached(dir, &format!("{id}.json"), FIGURE_CACHE_LIMIT_BYTES)?;
    let summary: serde_json::Value = serde_json::from_str(&json).ok()?;
    let wall_secs = summary["wall_secs"].as_f64()?;
    // The summary was written from the same runs as the CSV, and both print floats exactly:
    // a CSV cut short or edited since gives other trials, divergences or final errors.
    let recomputed = serde_json::to_value(SweepSummary::new(&sweep.key, &runs, wall_secs)).ok()?;
    (recomputed == summary).then_some((runs, wall_secs))
}

#[cfg(test)]
mod tests {
    use std::sync::mpsc;
    use std::time::Duration;

    use super::*;
    use crate::experiment::sweep::sweep_csv;

    fn sweep() -> Sweep {
        let base: toml::Table = "task = \"height\"\nepochs = 100\ntrials = 2\neval_every = 50"
            .parse()
            .expect("toml");
        Sweep::new(&base, "range_rad", &["0.1".to_string()]).expect("sweep")
    }

    /// `dir` holding the files of figure `id` as `babble figure` writes them for `sweep`.
    fn write_cache(dir: &Path, id: &str, sweep: &Sweep) -> Vec<SweepRun> {
        let (runs, wall_secs) = sweep.run_timed(&|_| {});
        let summary = SweepSummary::new(&sweep.key, &runs, wall_secs);
        let files = [
            ("toml", sweep.to_toml()),
            ("csv", sweep_csv(&runs, true)),
            (
                "json",
                serde_json::to_string_pretty(&summary).expect("json"),
            ),
        ];
        for (ext, text) in files {
            std::fs::write(dir.join(format!("{id}.{ext}")), text).expect("write");
        }
        runs
    }

    /// `reuse` in a thread of its own, so a read that never ends fails the test.
    fn reuse_within_a_minute(dir: &Path, id: &str, sweep: &Sweep) -> Option<Vec<SweepRun>> {
        let (dir, id, sweep) = (dir.to_path_buf(), id.to_string(), sweep.clone());
        let (send, receive) = mpsc::channel();
        std::thread::spawn(move || {
            let reused = reuse(&dir, &id, &sweep.to_toml(), &sweep).map(|(runs, _)| runs);
            let _ = send.send(reused);
        });
        match receive.recv_timeout(Duration::from_secs(60)) {
            Ok(reused) => reused,
            Err(_) => panic!("reading the cache did not end"),
        }
    }

    #[test]
    fn a_matching_cache_is_reused() {
        let dir = tempfile::tempdir().expect("tempdir");
        let sweep = sweep();
        let runs = write_cache(dir.path(), "fig", &sweep);
        let reused = reuse_within_a_minute(dir.path(), "fig", &sweep).expect("reused");
        assert_eq!(reused.len(), runs.len());
        assert_eq!(reused[0].mean_curve_m(), runs[0].mean_curve_m());
    }

    #[cfg(unix)]
    #[test]
    fn an_oversize_or_irregular_csv_is_stale_and_never_read() {
        let dir = tempfile::tempdir().expect("tempdir");
        let sweep = sweep();
        write_cache(dir.path(), "fig", &sweep);
        let csv = dir.path().join("fig.csv");
        // Past the limit, and sparse: nothing of it is read.
        let file = std::fs::File::options()
            .write(true)
            .open(&csv)
            .expect("open");
        file.set_len(FIGURE_CACHE_LIMIT_BYTES + 1).expect("grow");
        assert!(reuse_within_a_minute(dir.path(), "fig", &sweep).is_none());
        // A FIFO nobody writes to would block a read forever.
        std::fs::remove_file(&csv).expect("remove");
        let made = std::process::Command::new("mkfifo")
            .arg(&csv)
            .status()
            .expect("mkfifo runs");
        assert!(made.success(), "mkfifo");
        assert!(reuse_within_a_minute(dir.path(), "fig", &sweep).is_none());
        // A longer ID.toml is not read past the length of the configs.
        write_cache(dir.path(), "big", &sweep);
        let toml = dir.path().join("big.toml");
        let longer = format!("{}# and more\n", sweep.to_toml());
        std::fs::write(&toml, longer).expect("write");
        assert!(reuse_within_a_minute(dir.path(), "big", &sweep).is_none());
    }
}
