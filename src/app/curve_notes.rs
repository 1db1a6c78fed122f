//! What the window's learning curve remembers across changes: the run before the last restart
//! as a grey ghost (while the run shown is comparable with it), and the epochs at which a
//! setting changed in this run, with what changed.

use std::sync::Arc;

use crate::engine::{Observation, Snapshot, Task};
use crate::experiment::Config;
use crate::render::FrameOptions;
use crate::render::views::curve_overlays::{CurveMark, CurveSteps, GhostCurve};

/// Changes remembered in one run at most (the oldest go first).
pub const MAX_MARKS: usize = 50;
/// Keys written in one mark at most; more are counted.
const KEYS_WRITTEN: usize = 2;

#[derive(Clone, Debug, Default)]
pub struct CurveNotes {
    ghost: Option<(GhostCurve, Problem)>,
    marks: Vec<CurveMark>,
    /// While a slider is dragged: the settings before the drag began, so that the whole drag
    /// is one mark (its last value), not one per value passed.
    drag_from: Option<Config>,
}

/// What a run's errors measure: runs of the same task on the same robot, observing the same
/// coordinates, share an error axis; others do not, and one's curve would only squash the
/// other's.
#[derive(Clone, Debug, PartialEq)]
struct Problem {
    task: Task,
    observation: Observation,
    robot: String,
}

impl Problem {
    fn of(snap: &Snapshot) -> Self {
        Self {
            task: snap.params.task,
            observation: snap.params.observation,
            robot: snap.params.robot.name(),
        }
    }
}

impl CurveNotes {
    /// The learner restarted from `previous` (its last snapshot) because of `why`: that run
    /// becomes the ghost, and this run has no changes yet.
    pub fn restarted(&mut self, previous: &Snapshot, why: String) {
        if previous.history.len() > 1 {
            let ghost = GhostCurve {
                label: why,
                history: Arc::from(previous.history.as_slice()),
                steps: CurveSteps::of(previous),
            };
            self.ghost = Some((ghost, Problem::of(previous)));
        }
        self.marks.clear();
        self.drag_from = None;
    }

    /// Settings went from `before` to `after` at `epoch`, keeping the model; `held`: the
    /// pointer is still down (a drag goes on, and its next values join this mark).
    pub fn changed(&mut self, epoch: u64, before: &Config, after: &Config, held: bool) {
        let (from, epoch) = match (self.drag_from.take(), self.marks.pop()) {
            (Some(from), Some(mark)) => (from, mark.epoch),
            (_, mark) => {
                self.marks.extend(mark);
                (before.clone(), epoch)
            }
        };
        let keys = changed_keys(&from, after);
        if !keys.is_empty() {
            if self.marks.len() == MAX_MARKS {
                self.marks.remove(0);
            }
            self.marks.push(CurveMark {
                epoch,
                text: describe(&keys),
            });
        }
        self.drag_from = (held && !keys.is_empty()).then_some(from);
    }

    /// The pointer was let go: the next change is a mark of its own.
    pub fn released(&mut self) {
        self.drag_from = None;
    }

    /// Puts the ghost and the marks into the frame's options for `shown`; a ghost of another
    /// task, robot or observation is dropped.
    pub fn apply_to(&mut self, opts: &mut FrameOptions, shown: &Snapshot) {
        if self
            .ghost
            .as_ref()
            .is_some_and(|(_, problem)| *problem != Problem::of(shown))
        {
            self.ghost = None;
        }
        opts.ghost_curve = self.ghost.as_ref().map(|(ghost, _)| ghost.clone());
        opts.curve_marks.clone_from(&self.marks);
    }
}

/// `key = value` for every key whose value differs, in the config's key order.
pub fn changed_keys(before: &Config, after: &Config) -> Vec<String> {
    let (Ok(a), Ok(b)) = (toml::Table::try_from(before), toml::Table::try_from(after)) else {
        return Vec::new();
    };
    b.iter()
        .filter(|(k, v)| a.get(*k) != Some(*v))
        .map(|(k, v)| format!("{k} = {v}"))
        .chain(
            a.keys()
                .filter(|k| !b.contains_key(*k))
                .map(|k| format!("{k} unset")),
        )
        .collect()
}

/// The first keys, and how many more.
pub fn describe(keys: &[String]) -> String {
    let shown = keys[..keys.len().min(KEYS_WRITTEN)].join(", ");
    match keys.len().saturating_sub(KEYS_WRITTEN) {
        0 => shown,
        more => format!("{shown} and {more} more"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::ConfigSource;

    fn load(sets: &[&str]) -> Config {
        ConfigSource::preset("fig7-height", sets)
            .load()
            .expect("valid")
    }

    #[test]
    fn a_change_is_named_by_its_keys() {
        let base = load(&[]);
        assert!(changed_keys(&base, &base).is_empty());
        let keys = changed_keys(&base, &load(&["range_rad=0.5"]));
        assert_eq!(keys, ["range_rad = 0.5"]);
        let many = changed_keys(
            &base,
            &load(&["range_rad=0.5", "variations=7", "learning_rate=0.05"]),
        );
        assert_eq!(many.len(), 3);
        assert!(
            describe(&many).ends_with("and 1 more"),
            "{}",
            describe(&many)
        );
    }

    #[test]
    fn a_restart_keeps_the_run_before_as_a_ghost_and_clears_the_marks() {
        let config = load(&[]);
        let mut trial = crate::experiment::record::RecordedTrial::new(&config, 0);
        trial.advance_to(30);
        let mut notes = CurveNotes::default();
        notes.changed(12, &config, &load(&["variations=7"]), false);
        let mut opts = FrameOptions::default();
        notes.apply_to(&mut opts, &trial.snapshot());
        assert_eq!(opts.curve_marks.len(), 1);
        assert_eq!(opts.curve_marks[0].epoch, 12);
        assert_eq!(opts.curve_marks[0].text, "variations = 7");
        assert!(opts.ghost_curve.is_none());

        notes.restarted(&trial.snapshot(), "before the reset".into());
        notes.apply_to(&mut opts, &trial.snapshot());
        assert!(opts.curve_marks.is_empty());
        let ghost = opts.ghost_curve.expect("a ghost");
        assert_eq!(ghost.label, "before the reset");
        assert_eq!(&ghost.history[..], &trial.snapshot().history[..]);
    }

    #[test]
    fn the_ghost_of_another_task_robot_or_observation_is_dropped() {
        let config = load(&[]);
        let mut trial = crate::experiment::record::RecordedTrial::new(&config, 0);
        trial.advance_to(10);
        for other in [
            ConfigSource::preset("fig8-position", &[])
                .load()
                .expect("valid"),
            ConfigSource::preset("fig10-humanoid", &[])
                .load()
                .expect("valid"),
            load(&["observe=[\"x\"]"]),
        ] {
            let shown = crate::experiment::record::RecordedTrial::new(&other, 0).snapshot();
            let mut notes = CurveNotes::default();
            notes.restarted(&trial.snapshot(), "before the new task".into());
            let mut opts = FrameOptions::default();
            notes.apply_to(&mut opts, &shown);
            assert!(opts.ghost_curve.is_none(), "{:?}", other.task);
            // Nor does it come back once a comparable run is shown again.
            notes.apply_to(&mut opts, &trial.snapshot());
            assert!(opts.ghost_curve.is_none());
        }
    }

    #[test]
    fn a_drag_is_one_mark_of_its_last_value() {
        let base = load(&[]);
        let mut notes = CurveNotes::default();
        let mut before = base.clone();
        for (epoch, r) in [(10, "0.3"), (11, "0.4"), (12, "0.5")] {
            let after = load(&[&format!("range_rad={r}")]);
            notes.changed(epoch, &before, &after, true);
            before = after;
        }
        let mut opts = FrameOptions::default();
        let shown = crate::experiment::record::RecordedTrial::new(&base, 0).snapshot();
        notes.apply_to(&mut opts, &shown);
        assert_eq!(opts.curve_marks.len(), 1, "{:?}", opts.curve_marks);
        assert_eq!(opts.curve_marks[0].epoch, 10);
        assert_eq!(opts.curve_marks[0].text, "range_rad = 0.5");
        // Let go, the next change is a mark of its own.
        notes.released();
        notes.changed(20, &before, &load(&["range_rad=0.6"]), true);
        notes.apply_to(&mut opts, &shown);
        assert_eq!(opts.curve_marks.len(), 2);
        // A drag back to where it began leaves no mark.
        notes.released();
        let start = load(&["range_rad=0.6"]);
        notes.changed(30, &start, &load(&["range_rad=0.7"]), true);
        notes.changed(31, &load(&["range_rad=0.7"]), &start, true);
        notes.apply_to(&mut opts, &shown);
        assert_eq!(opts.curve_marks.len(), 2, "{:?}", opts.curve_marks);
    }
}
