//! How online goal babbling chooses its next goal among X*'s points: uniformly, or by
//! competence, preferring the goals it reached worst when it last went there.

use crate::engine::learn::metrics::distance;
use rand::{Rng, RngExt};
use serde::Serialize;

/// The rule for choosing goals.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum GoalSelection {
    /// Every goal alike.
    #[default]
    Random,
    /// A goal with probability proportional to its error: ‖x − x*‖ when the robot last
    /// arrived there, at first the distance from the home effector (the error of the map
    /// that starts at home).
    Error,
}

/// The rule and what it remembers of each goal.
#[derive(Clone, Debug, PartialEq)]
pub struct GoalChooser {
    rule: GoalSelection,
    /// The error last seen at each goal, metres (empty for `Random`).
    errors_m: Vec<f64>,
    /// The goal of the current movement.
    current: usize,
}

impl GoalChooser {
    /// For `goals` (n values each) seen from the home effector `home_x`.
    pub fn new(rule: GoalSelection, goals: &[f64], home_x: &[f64]) -> Self {
        let errors_m = match rule {
            GoalSelection::Random => Vec::new(),
            GoalSelection::Error => goals
                .chunks(home_x.len().max(1))
                .map(|goal| distance(goal, home_x))
                .collect(),
        };
        Self {
            rule,
            errors_m,
            current: 0,
        }
    }

    /// The index of the next goal among `count`. `Random` draws exactly as a uniform index
    /// does, so its numbers are those of a learner without a rule.
    pub fn choose(&mut self, count: usize, rng: &mut impl Rng) -> usize {
        let total: f64 = self.errors_m.iter().sum();
        self.current = match self.rule {
            GoalSelection::Error if total > 0.0 && total.is_finite() => {
                let mut left = rng.random::<f64>() * total;
                let last = self.errors_m.len() - 1;
                self.errors_m
                    .iter()
                    .position(|e| {
                        left -= e;
                        left < 0.0
                    })
                    .unwrap_or(last)
            }
            _ => rng.random_range(0..count),
        };
        self.current
    }

    /// Makes goal `k` the current movement's.
    pub fn going_to(&mut self, k: usize) {
        self.current = k;
    }

    /// What it remembers: the error last seen at each goal (empty for `Random`) and the
    /// current movement's goal.
    pub fn memory(&self) -> (&[f64], usize) {
        (&self.errors_m, self.current)
    }

    /// Remembers `errors_m` and goal `current` instead; false, changing nothing, if the errors
    /// are not one per goal it keeps.
    pub fn restore(&mut self, errors_m: &[f64], current: usize) -> bool {
        if errors_m.len() != self.errors_m.len() {
            return false;
        }
        self.errors_m.copy_from_slice(errors_m);
        self.current = current;
        true
    }

    /// Notes where a goal movement ended: `x` for the goal `goal`.
    pub fn arrived(&mut self, x: &[f64], goal: &[f64]) {
        if let Some(error) = self.errors_m.get_mut(self.current) {
            *error = distance(x, goal);
        }
    }
}
