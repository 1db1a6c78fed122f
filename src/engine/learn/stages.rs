//! The three learning stages of II-E, read off a performance-error curve.
//!
#![doc = include_str!("stage_rule.md")]

use crate::engine::learn::metrics::PerformanceError;

/// The rule in words (Markdown), as this module's documentation states it: the window shows
/// it beside the stage.
pub const STAGE_RULE: &str = include_str!("stage_rule.md");

/// Tuning can start only once the error is at most this fraction of e₀: the expansion's rapid
/// decrease comes first (II-E), and a slowdown above it is a pause within expansion.
pub const TUNING_BELOW_START: f64 = 0.25;

/// One of the three learning stages of II-E.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// The estimate stays near the home posture while it aligns with the directions of
    /// movement; the error barely moves.
    Orientation,
    /// The estimate unfolds and the performance error drops rapidly.
    Expansion,
    /// The estimate finds the nonlinearities for the extreme targets; the error decreases
    /// slowly until it converges.
    Tuning,
}

impl Stage {
    /// The stage's name in lower case, such as "orientation".
    pub fn name(self) -> &'static str {
        match self {
            Stage::Orientation => "orientation",
            Stage::Expansion => "expansion",
            Stage::Tuning => "tuning",
        }
    }
}

/// Where the stages begin: the epoch at which expansion starts and the one at which tuning
/// starts, each None if not reached yet.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct StageBounds {
    /// The first epoch of expansion, if it has begun.
    pub expansion_from: Option<u64>,
    /// The first epoch of tuning, if it has been seen.
    pub tuning_from: Option<u64>,
}

impl StageBounds {
    /// The stage bounds of an error curve, (epoch, error) oldest first: expansion from the first
    /// error at most 90% of e₀, tuning from the first one after it at most ¼·e₀ that has not
    /// halved one doubling of epochs later.
    pub fn detect(history: &[(u64, PerformanceError)]) -> Self {
        let Some(&(_, first)) = history.first() else {
            return Self::default();
        };
        let e0 = first.mean_m;
        let expansion_from = history
            .iter()
            .find(|(_, e)| e.mean_m <= 0.9 * e0)
            .map(|(t, _)| *t);
        let tuning_from = expansion_from.and_then(|start| {
            history
                .iter()
                .filter(|(t, e)| *t >= start && e.mean_m <= TUNING_BELOW_START * e0)
                .find_map(|&(t, e)| {
                    let later = history.iter().find(|(u, _)| *u >= 2 * t.max(1))?;
                    (later.1.mean_m > 0.5 * e.mean_m).then_some(t)
                })
        });
        Self {
            expansion_from,
            tuning_from,
        }
    }

    /// The stage the learner is in at `epoch`.
    pub fn stage_at(&self, epoch: u64) -> Stage {
        match (self.expansion_from, self.tuning_from) {
            (_, Some(t)) if epoch >= t => Stage::Tuning,
            (Some(e), _) if epoch >= e => Stage::Expansion,
            _ => Stage::Orientation,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn curve(errors: &[(u64, f64)]) -> Vec<(u64, PerformanceError)> {
        errors
            .iter()
            .map(|&(t, e)| {
                (
                    t,
                    PerformanceError {
                        mean_m: e,
                        rms_m: e,
                    },
                )
            })
            .collect()
    }

    #[test]
    fn a_sigmoid_drop_has_three_stages() {
        let c = curve(&[
            (0, 0.5),
            (10, 0.49),
            (50, 0.47),
            (100, 0.3),
            (200, 0.1),
            (500, 0.06),
            (2000, 0.04),
        ]);
        let s = StageBounds::detect(&c);
        // Expansion from the first error ≤ 0.45; at 100 the error still falls to 0.1 by 200,
        // at 200 (0.1) it is 0.05 by 500, no longer halving: tuning.
        assert_eq!(
            s,
            StageBounds {
                expansion_from: Some(100),
                tuning_from: Some(200)
            }
        );
        assert_eq!(s.stage_at(50), Stage::Orientation);
        assert_eq!(s.stage_at(150), Stage::Expansion);
        assert_eq!(s.stage_at(600), Stage::Tuning);
    }

    #[test]
    fn a_flat_curve_is_still_orienting() {
        let s = StageBounds::detect(&curve(&[(0, 0.5), (100, 0.48), (200, 0.46)]));
        assert_eq!(s, StageBounds::default());
        assert_eq!(s.stage_at(200), Stage::Orientation);
        assert_eq!(StageBounds::detect(&[]), StageBounds::default());
    }

    /// A slowdown at 40% of e₀ is still expansion; the one at 20% starts tuning. (Under a rule
    /// of half of e₀, tuning would start at epoch 20.)
    #[test]
    fn tuning_waits_for_a_quarter_of_the_starting_error() {
        let s = StageBounds::detect(&curve(&[
            (0, 0.5),
            (10, 0.44),
            (20, 0.2),
            (40, 0.15),
            (80, 0.1),
            (160, 0.06),
        ]));
        assert_eq!(
            s,
            StageBounds {
                expansion_from: Some(10),
                tuning_from: Some(80)
            }
        );
    }

    #[test]
    fn no_tuning_before_the_error_is_below_a_quarter() {
        let s = StageBounds::detect(&curve(&[(0, 0.5), (30, 0.44), (50, 0.41)]));
        assert_eq!(
            s,
            StageBounds {
                expansion_from: Some(30),
                tuning_from: None
            }
        );
    }
}
