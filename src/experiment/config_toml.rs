//! A resolved config written out as TOML, to load back equal.

use super::config::Config;
use super::learning::Learning;
use crate::engine::{InputConditioning, Weighting};

impl Config {
    /// The fully resolved config as TOML, every key written out, so that it loads back equal.
    ///
    /// A planar arm's config leaves out the keys of tree robots (`robot`, `normalise_joints`,
    /// `targets_z`) and `observe` and `input_conditioning` where they hold their defaults, so
    /// it reads as it did before robots were keys and earlier results stay comparable by their
    /// config. A tree robot's leaves out `joints`, which its robot sets. Either leaves out
    /// `engine`, `weighting` and `learning` where they hold their defaults, for the same reason.
    pub fn to_toml(&self) -> String {
        let mut table = match toml::Table::try_from(self) {
            Ok(table) => table,
            Err(e) => return format!("# could not write the config: {e}\n"),
        };
        if self.engine.is_lanes() {
            table.remove("engine");
        }
        if self.weighting == Weighting::PAPER {
            table.remove("weighting");
        }
        if self.learning == Learning::Batch {
            table.remove("learning");
        }
        if self.loaded_robot.is_some() {
            table.remove("joints");
        } else {
            let defaults = Self::defaults(self.task);
            table.remove("robot");
            if self.normalise_joints == defaults.normalise_joints {
                table.remove("normalise_joints");
            }
            if self.targets_z == defaults.targets_z {
                table.remove("targets_z");
            }
            let planar_default = Self {
                observe: None,
                ..self.clone()
            };
            if self.observation().ok() == planar_default.observation().ok() {
                table.remove("observe");
            }
            if self.input_conditioning.unwrap_or_default() == InputConditioning::Raw {
                table.remove("input_conditioning");
            }
        }
        toml::to_string(&table).unwrap_or_else(|e| format!("# could not write the config: {e}\n"))
    }
}
