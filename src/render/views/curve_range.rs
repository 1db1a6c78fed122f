//! The learning curve's axes: one step range and one error range that cover every curve drawn
//! on them (this run's, the ghost's and, in compare mode, the other learner's), so that all
//! curves share one pair of axes, whichever learner the frame is of.

use super::curve_overlays::{ComparedCurve, CurveSteps, GhostCurve};
use super::error_axis::{self, ErrorScale};
use crate::engine::{PerformanceError, Snapshot};

/// Where the learning curve's axes end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveAxes {
    /// The step axis's end (it starts at 1: a log axis), in epochs or samples.
    pub x_max: f64,
    /// The error axis's range, in cm.
    pub error_cm: (f64, f64),
}

impl CurveAxes {
    /// The axes for `snap`'s curve with the `ghost` and `compared` curves drawn beside it, on
    /// an axis of samples when `on_samples`.
    pub fn of(
        snap: &Snapshot,
        ghost: Option<&GhostCurve>,
        compared: Option<&ComparedCurve>,
        on_samples: bool,
        scale: ErrorScale,
    ) -> Self {
        let own = CurveSteps::of(snap);
        let curves: Vec<(CurveSteps, &[(u64, PerformanceError)])> = [(own, &snap.history[..])]
            .into_iter()
            .chain(ghost.map(|g| (g.steps, &g.history[..])))
            .chain(compared.map(|c| (c.steps, &c.history[..])))
            .collect();
        let last_x = |(steps, points): &(CurveSteps, &[(u64, PerformanceError)])| {
            points
                .last()
                .and_then(|(t, _)| steps.x(*t, on_samples))
                .unwrap_or(0.0)
        };
        let now = own.x(snap.epoch, on_samples).unwrap_or(snap.epoch as f64);
        let last = curves.iter().map(last_x).fold(now, f64::max);
        let errors_cm = || {
            curves
                .iter()
                .flat_map(|(_, points)| points.iter())
                .filter(|(t, _)| *t >= 1)
                .map(|(_, e)| 100.0 * e.mean_m)
                .filter(|e| e.is_finite())
        };
        let error_cm = match scale {
            ErrorScale::Log => {
                let positive = || errors_cm().filter(|e| *e > 0.0);
                let low = positive().fold(f64::INFINITY, f64::min);
                let high = positive().fold(0.0, f64::max);
                match low.is_finite() {
                    true => error_axis::log_range_cm(low, high),
                    false => error_axis::log_range_cm(0.1, 1.0),
                }
            }
            ErrorScale::Linear => (0.0, 1.08 * errors_cm().fold(1.0, f64::max)),
        };
        Self {
            x_max: (last * 1.2).max(10.0),
            error_cm,
        }
    }
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use super::*;
    use crate::experiment::ConfigSource;
    use crate::experiment::record::RecordedTrial;

    fn run(sets: &[&str], epochs: u64) -> Snapshot {
        let config = ConfigSource::preset("fig7-height", sets)
            .load()
            .expect("preset");
        let mut trial = RecordedTrial::new(&config, 0);
        trial.advance_to(epochs);
        trial.snapshot()
    }

    fn beside(other: &Snapshot) -> ComparedCurve {
        ComparedCurve {
            this: "first".into(),
            other: "second".into(),
            history: Arc::from(other.history.as_slice()),
            steps: CurveSteps::of(other),
            this_is_compared: false,
        }
    }

    #[test]
    fn both_learners_curves_share_the_step_and_error_ranges() {
        let (goal, motor) = (run(&[], 40), run(&["strategy=motor", "variations=40"], 40));
        for scale in [ErrorScale::Log, ErrorScale::Linear] {
            let first = CurveAxes::of(&goal, None, Some(&beside(&motor)), false, scale);
            let second = CurveAxes::of(&motor, None, Some(&beside(&goal)), false, scale);
            assert_eq!(
                first, second,
                "the same axes whichever learner is drawn first"
            );
            for snap in [&goal, &motor] {
                for (t, e) in snap.history.iter().filter(|(t, _)| *t >= 1) {
                    let cm = 100.0 * e.mean_m;
                    assert!((*t as f64) <= first.x_max);
                    assert!(
                        first.error_cm.0 <= cm && cm <= first.error_cm.1,
                        "{cm} cm in {:?}",
                        first.error_cm
                    );
                }
            }
        }
    }

    #[test]
    fn a_longer_ghost_stretches_both_learners_axes_alike() {
        let (goal, motor, ghost) = (run(&[], 20), run(&["strategy=motor"], 20), run(&[], 200));
        let ghost = GhostCurve {
            label: "before compare".into(),
            history: Arc::from(ghost.history.as_slice()),
            steps: CurveSteps::of(&ghost),
        };
        let log = ErrorScale::Log;
        let with_ghost = CurveAxes::of(&goal, Some(&ghost), Some(&beside(&motor)), false, log);
        let alone = CurveAxes::of(&goal, None, Some(&beside(&motor)), false, log);
        assert!(with_ghost.x_max > alone.x_max, "the ghost's 200 epochs fit");
        assert_eq!(
            with_ghost,
            CurveAxes::of(&motor, Some(&ghost), Some(&beside(&goal)), false, log),
        );
    }
}
