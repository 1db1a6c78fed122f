//! The window's exports: into a folder the user chooses, named by what they hold and the epoch
//! on screen, and never over an existing file (a second export of the same epoch gets `-2`).

use std::path::{Path, PathBuf};

use crate::engine::Snapshot;
use crate::experiment::csv_text::CsvText;

/// A name in `dir` no file has yet: `babble-KIND-epoch-EPOCH.EXT`, else with `-2`, `-3`, ….
pub fn free_path(dir: &Path, kind: &str, epoch: u64, ext: &str) -> PathBuf {
    let base = format!("babble-{kind}-epoch-{epoch}");
    let first = dir.join(format!("{base}.{ext}"));
    if !taken(&first) {
        return first;
    }
    (2u64..)
        .map(|k| dir.join(format!("{base}-{k}.{ext}")))
        .find(|p| !taken(p))
        .unwrap_or(first)
}

/// Anything at `path`, a dangling link included.
fn taken(path: &Path) -> bool {
    std::fs::symlink_metadata(path).is_ok()
}

/// Why `dir` cannot take exports, if it cannot.
pub fn check_folder(dir: &Path) -> Result<(), String> {
    if dir.is_dir() {
        Ok(())
    } else {
        Err(format!(
            "the export folder {} does not exist; choose an existing folder",
            dir.display()
        ))
    }
}

/// The learning curves shown, one row per evaluation: `learner,epoch,error_mean_m,error_rms_m`,
/// `learner` naming the run ("this", or what the compared learner differs in). With an online
/// run among them, whose `epoch` counts samples as `babble run`'s curves do, a last column
/// `samples` puts every run on that axis (a batch epoch counting its samples).
pub fn curves_csv(runs: &[(&str, &Snapshot)]) -> String {
    let online = runs.iter().any(|(_, snap)| snap.is_online());
    let mut columns = vec!["learner", "epoch", "error_mean_m", "error_rms_m"];
    if online {
        columns.push("samples");
    }
    let mut csv = CsvText::new(&columns);
    for (name, snap) in runs {
        for (epoch, e) in &snap.history {
            let mut row = vec![
                name.to_string(),
                epoch.to_string(),
                e.mean_m.to_string(),
                e.rms_m.to_string(),
            ];
            if online {
                row.push(epoch.saturating_mul(snap.samples_per_step).to_string());
            }
            csv.row(row);
        }
    }
    csv.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_taken_name_gets_the_next_number_and_nothing_is_overwritten() {
        let dir = tempfile::tempdir().expect("tempdir");
        let first = free_path(dir.path(), "curve", 42, "csv");
        assert_eq!(first, dir.path().join("babble-curve-epoch-42.csv"));
        std::fs::write(&first, "old").expect("write");
        let second = free_path(dir.path(), "curve", 42, "csv");
        assert_eq!(second, dir.path().join("babble-curve-epoch-42-2.csv"));
        std::fs::write(&second, "old").expect("write");
        assert_eq!(
            free_path(dir.path(), "curve", 42, "csv"),
            dir.path().join("babble-curve-epoch-42-3.csv")
        );
        assert_eq!(
            free_path(dir.path(), "curve", 43, "csv"),
            dir.path().join("babble-curve-epoch-43.csv")
        );
    }

    #[test]
    fn a_missing_folder_is_refused_by_name() {
        let dir = tempfile::tempdir().expect("tempdir");
        assert!(check_folder(dir.path()).is_ok());
        let missing = dir.path().join("nowhere");
        let e = check_folder(&missing).expect_err("missing");
        assert!(e.contains("nowhere") && e.contains("does not exist"), "{e}");
    }

    #[test]
    fn both_curves_are_written_with_their_learners_names() {
        let config = crate::experiment::ConfigSource::preset("fig7-height", &[])
            .load()
            .expect("preset");
        let mut trial = crate::experiment::record::RecordedTrial::new(&config, 0);
        trial.advance_to(3);
        trial.record_now();
        let snap = trial.snapshot();
        let csv = curves_csv(&[("this", &snap), ("R × 2, compared", &snap)]);
        let rows: Vec<&str> = csv.lines().collect();
        assert_eq!(rows[0], "learner,epoch,error_mean_m,error_rms_m");
        let n = snap.history.len();
        assert!(n >= 2);
        assert_eq!(rows.len(), 1 + 2 * n);
        assert!(rows[1].starts_with("this,0,"));
        assert!(rows[1 + n].starts_with("\"R × 2, compared\",0,"));
        let online_config =
            crate::experiment::ConfigSource::preset("fig7-height", &["learning=online"])
                .load()
                .expect("preset");
        let mut online = crate::experiment::stepped_trial::SteppedTrial::new(&online_config, 0);
        online.advance_to(1200);
        let online = online.snapshot();
        let csv = curves_csv(&[("this", &online), ("batch", &snap)]);
        let rows: Vec<&str> = csv.lines().collect();
        assert_eq!(rows[0], "learner,epoch,error_mean_m,error_rms_m,samples");
        let last = rows.last().expect("rows");
        let epochs = snap.history.last().expect("points").0;
        let samples = epochs * config.epoch_samples();
        assert!(
            last.starts_with(&format!("batch,{epochs},")) && last.ends_with(&format!(",{samples}")),
            "{last}"
        );
    }
}
