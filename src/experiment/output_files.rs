//! The files each command writes into its `--out` directory, by name: which names a command
//! may write (the directory's manifest, `output_manifest`, says which files it did write).

use super::figure_catalog;

/// The files `write_run` writes, in the order it writes them: `summary.json` last, so a run
/// directory holding it is complete.
pub const RUN_FILES: [&str; 3] = ["config.toml", "curves.csv", "summary.json"];

/// The model file `babble run` writes for trial `trial` (see `babble::ik`), before
/// `summary.json`.
pub fn trial_model_file(trial: usize) -> String {
    format!("{MODEL_PREFIX}{trial}{MODEL_SUFFIX}")
}

const MODEL_PREFIX: &str = "model-trial-";
const MODEL_SUFFIX: &str = ".json";

/// `model-trial-K.json`, K a trial's number.
pub fn is_trial_model_file(name: &str) -> bool {
    name.strip_prefix(MODEL_PREFIX)
        .and_then(|rest| rest.strip_suffix(MODEL_SUFFIX))
        .is_some_and(|k| !k.is_empty() && k.bytes().all(|b| b.is_ascii_digit()))
}

/// The model file `babble sweep --models` writes for trial `trial` of the `value`-th value
/// (counting from 0, in the order of `--values`).
pub fn sweep_model_file(value: usize, trial: usize) -> String {
    format!("{SWEEP_MODEL_PREFIX}{value}-trial-{trial}{MODEL_SUFFIX}")
}

const SWEEP_MODEL_PREFIX: &str = "model-value-";

/// `model-value-I-trial-K.json`.
pub fn is_sweep_model_file(name: &str) -> bool {
    let digits = |k: &str| !k.is_empty() && k.bytes().all(|b| b.is_ascii_digit());
    name.strip_prefix(SWEEP_MODEL_PREFIX)
        .and_then(|rest| rest.strip_suffix(MODEL_SUFFIX))
        .and_then(|rest| rest.split_once("-trial-"))
        .is_some_and(|(value, trial)| digits(value) && digits(trial))
}

/// The files `babble sweep` writes into `--out`, in the order it writes them: `summary.json`
/// last, so a sweep directory holding it is complete.
pub const SWEEP_FILES: [&str; 3] = ["sweep.csv", "config.toml", "summary.json"];

/// A shard's trials.
pub const TRIALS_FILE: &str = "trials.json";
/// The file that says a directory holds a finished shard: what it ran.
pub const MANIFEST_FILE: &str = "shard.json";
/// The files every shard writes, in order: the manifest last, so a directory holding it is a
/// complete shard.
pub const SHARD_FILES: [&str; 2] = [TRIALS_FILE, MANIFEST_FILE];
/// What a whole figure's shard adds beside its files: the figure's part of the report.
pub const REPORT_PART_SUFFIX: &str = ".report.json";

/// A command that writes into `--out`, and the files it writes there.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OutputKind {
    Run,
    Sweep,
    Render,
    Figure,
    /// One shard of a sweep or of figures (`--shard I/N`).
    Shard,
}

impl OutputKind {
    pub const ALL: [OutputKind; 5] = [
        Self::Run,
        Self::Sweep,
        Self::Render,
        Self::Figure,
        Self::Shard,
    ];

    /// The command's name in an output directory's manifest (`output_manifest`).
    pub fn key(self) -> &'static str {
        match self {
            Self::Run => "run",
            Self::Sweep => "sweep",
            Self::Render => "render",
            Self::Figure => "figure",
            Self::Shard => "shard",
        }
    }

    /// The command a manifest's key names.
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.key() == key)
    }

    pub fn command(self) -> &'static str {
        match self {
            Self::Run => "babble run",
            Self::Sweep => "babble sweep",
            Self::Render => "babble render",
            Self::Figure => "babble figure",
            Self::Shard => "babble sweep/figure --shard",
        }
    }

    /// Whether this command writes a file called `name` into its output directory.
    pub fn writes(self, name: &str) -> bool {
        match self {
            Self::Run => RUN_FILES.contains(&name) || is_trial_model_file(name),
            Self::Sweep => SWEEP_FILES.contains(&name) || is_sweep_model_file(name),
            Self::Render => is_frame_file(name),
            Self::Figure => is_figure_file(name),
            Self::Shard => {
                SHARD_FILES.contains(&name)
                    || is_figure_file(name)
                    || name
                        .strip_suffix(REPORT_PART_SUFFIX)
                        .is_some_and(|id| figure_catalog::find(id).is_some())
            }
        }
    }
}

/// `final.png` or `frame_NNNNNN.png` (six digits or more: the epoch).
fn is_frame_file(name: &str) -> bool {
    name == "final.png"
        || name
            .strip_prefix("frame_")
            .and_then(|rest| rest.strip_suffix(".png"))
            .is_some_and(|epoch| epoch.len() >= 6 && epoch.bytes().all(|b| b.is_ascii_digit()))
}

/// `ID.png`, `ID.svg`, `ID.csv`, `ID.json` or `ID.toml` for a figure ID.
pub(super) fn is_figure_file(name: &str) -> bool {
    name.rsplit_once('.').is_some_and(|(id, ext)| {
        FIGURE_EXTENSIONS.contains(&ext) && figure_catalog::find(id).is_some()
    })
}

/// What `babble figure` writes for each figure.
pub const FIGURE_EXTENSIONS: [&str; 5] = ["csv", "json", "toml", "png", "svg"];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn commands_know_their_files() {
        assert!(OutputKind::Run.writes("curves.csv"));
        assert!(!OutputKind::Sweep.writes("curves.csv"));
        assert!(OutputKind::Run.writes(&trial_model_file(12)));
        assert!(!OutputKind::Run.writes("model-trial-.json"));
        assert!(!OutputKind::Run.writes("model-trial-1a.json"));
        assert!(OutputKind::Sweep.writes(&sweep_model_file(2, 10)));
        assert!(!OutputKind::Sweep.writes(&trial_model_file(2)));
        assert!(!OutputKind::Sweep.writes("model-value-1-trial-.json"));
        assert!(OutputKind::Render.writes("frame_000100.png"));
        assert!(OutputKind::Render.writes("frame_1000000.png"));
        assert!(!OutputKind::Render.writes("frame_12.png"));
        assert!(!OutputKind::Render.writes("frame_00010a.png"));
        assert!(OutputKind::Figure.writes("fig7a.png"));
        assert!(!OutputKind::Figure.writes("fig7z.png"));
        assert!(!OutputKind::Figure.writes("fig7a.md"));
    }
}
