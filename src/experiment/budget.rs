//! Limits on products of keys. Each key has its own range, but some multiply: `variations ×
//! path length` samples every epoch, the axis counts of X*, features × joints, evaluations
//! over a run. These budgets are checked before anything is allocated, so a config within
//! every key's range still cannot ask for tens of gigabytes.

use super::error::ConfigError;

/// Samples an epoch holds: V·(path length + 1). The paper's largest (the humanoid) is 12 300.
pub const MAX_SAMPLES_PER_EPOCH: u128 = 1_000_000;
/// Values in an epoch's rows, samples × (n + m), 8 bytes each: 400 MB.
pub const MAX_EPOCH_VALUES: u128 = 50_000_000;
/// Points of X*, the evaluation set (and of the target grid drawn).
pub const MAX_TARGET_POINTS: u128 = 1_000_000;
/// Model weights, features × joints.
pub const MAX_MODEL_WEIGHTS: u128 = 10_000_000;
/// Points of the learning curves, (epochs / eval_every + 2) × trials: about 24 bytes each.
pub const MAX_CURVE_POINTS: u128 = 10_000_000;

/// The sizes one config asks for.
pub struct Sizes {
    pub variations: u128,
    pub path_len: u128,
    pub inputs: u128,
    pub joints: u128,
    pub target_points: u128,
    pub features: u128,
    pub epochs: u128,
    pub eval_every: u128,
    pub trials: u128,
}

impl Sizes {
    /// Values in one epoch's rows: samples × (inputs + joints).
    pub fn epoch_values(&self) -> u128 {
        self.variations * (self.path_len + 1) * (self.inputs + self.joints)
    }

    /// Points of one config's learning curves, all its trials together.
    pub fn curve_points(&self) -> u128 {
        (self.epochs / self.eval_every + 2) * self.trials
    }

    /// An error naming the first product over its budget and the keys behind it.
    pub fn check(&self) -> Result<(), ConfigError> {
        let samples = self.variations * (self.path_len + 1);
        over(
            "variations",
            "variations × (path length + 1) samples per epoch",
            samples,
            MAX_SAMPLES_PER_EPOCH,
            "lower variations, waypoints × steps or path_steps",
        )?;
        over(
            "variations",
            "samples per epoch × (inputs + joints) values",
            samples * (self.inputs + self.joints),
            MAX_EPOCH_VALUES,
            "lower variations, the path length or joints",
        )?;
        over(
            "targets_x",
            "the points of the target set (the product of the axis counts)",
            self.target_points,
            MAX_TARGET_POINTS,
            "lower the counts of targets_x, targets_y, targets_z",
        )?;
        over(
            "degree",
            "features × joints model weights",
            self.features * self.joints,
            MAX_MODEL_WEIGHTS,
            "lower degree or joints",
        )?;
        over(
            "eval_every",
            "(epochs / eval_every + 2) × trials curve points",
            self.curve_points(),
            MAX_CURVE_POINTS,
            "raise eval_every or lower epochs or trials",
        )
    }
}

/// How many trials whose epochs hold `epoch_values` values each may run at once, so that
/// together they hold at most [`MAX_EPOCH_VALUES`] whatever the machine's thread count: the
/// budget bounds a command, not one trial. At least one.
pub fn trials_at_once(epoch_values: u128) -> usize {
    (MAX_EPOCH_VALUES / epoch_values.max(1)).clamp(1, usize::MAX as u128) as usize
}

/// A sweep's values run in one command and their curves are held together until written: an
/// error naming the budget when their points, summed, pass it.
pub fn check_sweep_curves(points: &[u128]) -> Result<(), ConfigError> {
    over(
        "eval_every",
        "the curve points of every value of the sweep together",
        points.iter().sum(),
        MAX_CURVE_POINTS,
        "raise eval_every or lower epochs, trials or the number of values",
    )
}

fn over(key: &str, what: &str, value: u128, limit: u128, advice: &str) -> Result<(), ConfigError> {
    if value <= limit {
        return Ok(());
    }
    Err(ConfigError::range(
        key,
        format!("{what} come to {value}, more than the {limit} allowed; {advice}"),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn humanoid() -> Sizes {
        Sizes {
            variations: 25,
            path_len: 491,
            inputs: 3,
            joints: 15,
            target_points: 125,
            features: 20,
            epochs: 100_000,
            eval_every: 500,
            trials: 5,
        }
    }

    #[test]
    fn a_command_s_trials_and_values_share_the_budgets() {
        let humanoid = humanoid();
        assert_eq!(humanoid.epoch_values(), 25 * 492 * 18);
        // The humanoid's epochs hold 221 400 values: 225 of them fit at once.
        assert_eq!(trials_at_once(humanoid.epoch_values()), 225);
        assert_eq!(trials_at_once(MAX_EPOCH_VALUES), 1);
        assert_eq!(trials_at_once(MAX_EPOCH_VALUES / 3), 3);
        assert_eq!(trials_at_once(0), MAX_EPOCH_VALUES as usize);
        let third = MAX_CURVE_POINTS / 3;
        assert!(check_sweep_curves(&[third, third, third]).is_ok());
        let e = check_sweep_curves(&[third, third, third, 2]).expect_err("over");
        assert!(
            e.to_string().contains("every value of the sweep together"),
            "{e}"
        );
    }

    #[test]
    fn the_paper_s_largest_setup_fits_and_each_product_is_caught() {
        assert!(humanoid().check().is_ok());
        let paths = Sizes {
            variations: 10_000,
            path_len: 100_000,
            ..humanoid()
        };
        let e = paths.check().expect_err("samples").to_string();
        assert!(e.contains("samples per epoch come to 1000010000"), "{e}");
        let grid = Sizes {
            target_points: 100_000_000,
            ..humanoid()
        };
        assert!(
            grid.check()
                .expect_err("grid")
                .to_string()
                .contains("target set")
        );
        let curve = Sizes {
            epochs: 1_000_000_000,
            eval_every: 1,
            trials: 1,
            ..humanoid()
        };
        assert!(
            curve
                .check()
                .expect_err("curve")
                .to_string()
                .contains("raise eval_every")
        );
        let wide = Sizes {
            variations: 2_000,
            path_len: 490,
            joints: 1000,
            ..humanoid()
        };
        assert!(
            wide.check()
                .expect_err("values")
                .to_string()
                .contains("(inputs + joints)")
        );
    }
}
