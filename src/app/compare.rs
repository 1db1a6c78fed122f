//! Compare mode's quick choices: the second learner's config as the first's with one setting
//! changed, same seed (for example goal against motor babbling, or batch against online
//! learning on one axis of samples). The panel's controls change any other key.

use super::draft::with_learning;
use crate::engine::{SolverKind, Strategy};
use crate::experiment::Config;
use crate::experiment::learning::Learning;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variant {
    Motor,
    Direct,
    HalfRange,
    DoubleRange,
    LeastSquares,
    /// Batch learning beside online learning, or online beside batch.
    OtherLearning,
}

impl Variant {
    pub const ALL: [Variant; 6] = [
        Variant::Motor,
        Variant::Direct,
        Variant::HalfRange,
        Variant::DoubleRange,
        Variant::LeastSquares,
        Variant::OtherLearning,
    ];

    /// The variants that change something a learner of `learning` reads: online learning
    /// reads none of batch learning's exploration keys.
    pub fn offered(learning: Learning) -> &'static [Variant] {
        match learning {
            Learning::Batch => &Self::ALL,
            Learning::Online => &[Variant::OtherLearning],
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            Variant::Motor => "motor babbling",
            Variant::Direct => "plain goal-directed",
            Variant::HalfRange => "R ÷ 2",
            Variant::DoubleRange => "R × 2",
            Variant::LeastSquares => "least-squares solver",
            Variant::OtherLearning => "the other learning (batch or online)",
        }
    }

    /// The second learner's config: the first one's with this change, same seed.
    pub fn apply(self, base: &Config) -> Config {
        let mut c = base.clone();
        match self {
            Variant::Motor => c.strategy = Strategy::Motor,
            Variant::Direct => c.strategy = Strategy::Direct,
            Variant::HalfRange => *c.range_mut() = base.range().0 / 2.0,
            Variant::DoubleRange => *c.range_mut() = base.range().0 * 2.0,
            Variant::LeastSquares => c.solver = SolverKind::LeastSquares,
            Variant::OtherLearning => {
                let other = match base.learning {
                    Learning::Batch => Learning::Online,
                    Learning::Online => Learning::Batch,
                };
                // Every valid config has both forms; were one refused, the two learners
                // would be alike, which the compared curve shows.
                c = with_learning(base, other).unwrap_or(c);
            }
        }
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::ConfigSource;

    #[test]
    fn variants_change_one_thing_and_keep_the_seed() {
        let base = ConfigSource {
            preset: Some("fig7-height".into()),
            ..Default::default()
        }
        .load()
        .expect("preset");
        for v in Variant::ALL {
            let c = v.apply(&base);
            assert_eq!(c.seed, base.seed);
            assert_ne!(c, base, "{v:?} changes something");
            assert!(c.validate().is_ok());
        }
        assert_eq!(Variant::HalfRange.apply(&base).range().0, 0.1);
        let online = Variant::OtherLearning.apply(&base);
        assert_eq!(online.learning, Learning::Online);
        assert_eq!(Variant::OtherLearning.apply(&online), base);
    }
}
