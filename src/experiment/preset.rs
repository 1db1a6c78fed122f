//! Built-in presets, shipped as TOML in `assets/presets/` and compiled into the binary.

use super::error::{ConfigError, one_line};
use super::suggest::did_you_mean;

/// (name, TOML text). The first comment line of each file is its description.
const PRESETS: &[(&str, &str)] = &[
    (
        "fig7-height",
        include_str!("../../assets/presets/fig7-height.toml"),
    ),
    (
        "fig8-position",
        include_str!("../../assets/presets/fig8-position.toml"),
    ),
    (
        "fig12-noise",
        include_str!("../../assets/presets/fig12-noise.toml"),
    ),
    (
        "fig10-humanoid",
        include_str!("../../assets/presets/fig10-humanoid.toml"),
    ),
    ("ur5", include_str!("../../assets/presets/ur5.toml")),
    ("panda", include_str!("../../assets/presets/panda.toml")),
];

pub struct Preset {
    pub name: &'static str,
    pub toml: &'static str,
}

impl Preset {
    pub fn description(&self) -> &'static str {
        self.toml
            .lines()
            .find_map(|l| l.strip_prefix('#'))
            .map(str::trim)
            .unwrap_or("")
    }
}

pub fn all() -> impl Iterator<Item = Preset> {
    PRESETS.iter().map(|&(name, toml)| Preset { name, toml })
}

pub fn find(name: &str) -> Result<Preset, ConfigError> {
    all()
        .find(|p| p.name == name)
        .ok_or_else(|| ConfigError::UnknownPreset {
            name: one_line(name),
            available: all().map(|p| p.name).collect::<Vec<_>>().join(", "),
            hint: did_you_mean(name, all().map(|p| p.name)),
        })
}
