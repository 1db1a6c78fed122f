//! `babble keys`: every config key with its type, the values it allows, its default and what it
//! means, as the loader enforces them (`experiment::keys`).

use clap::Args;

use babble::experiment::key_spec::KeySpec;
use babble::experiment::keys::SPECS;
use babble::experiment::robot_keys::built_in_names;

use super::stdout;

#[derive(Args)]
pub struct KeysArgs {
    /// Print the keys as a Markdown table (docs/config.md's).
    #[arg(long)]
    pub markdown: bool,
}

pub fn main(args: KeysArgs) -> anyhow::Result<()> {
    let text = if args.markdown { markdown() } else { listing() };
    stdout::print(&text)
}

/// Where the meaning is wrapped in the terminal listing.
const WIDTH_COLUMNS: usize = 96;
const INDENT: &str = "    ";

/// Per key: `name: type; allowed`, then its default and its meaning, indented.
pub fn listing() -> String {
    let robots = built_in_names();
    let mut text = String::from(
        "Config keys (in --config files and presets, --set KEY=VALUE, sweep --param KEY):\n",
    );
    for spec in SPECS {
        text.push('\n');
        text.push_str(&format!(
            "{}: {}; {}\n",
            spec.name,
            spec.type_name(),
            spec.allowed(&robots)
        ));
        let default = format!("default: {}", spec.default.describe(&|v| v.to_string()));
        for line in wrap(&default).into_iter().chain(wrap(spec.meaning)) {
            text.push_str(INDENT);
            text.push_str(&line);
            text.push('\n');
        }
    }
    text
}

/// docs/config.md's table: one row per key.
pub fn markdown() -> String {
    let robots = built_in_names();
    let mut text =
        String::from("| key | type | allowed | default | meaning |\n|---|---|---|---|---|\n");
    for spec in SPECS {
        text.push_str(&row(spec, &robots));
    }
    text
}

fn row(spec: &KeySpec, robots: &[&str]) -> String {
    format!(
        "| `{}` | {} | {} | {} | {} |\n",
        spec.name,
        spec.type_name(),
        spec.allowed(robots),
        spec.default.describe(&|v| format!("`{v}`")),
        spec.meaning
    )
}

/// `text` in lines of at most `WIDTH_COLUMNS` less the indent (a longer word stands alone).
fn wrap(text: &str) -> Vec<String> {
    let width = WIDTH_COLUMNS - INDENT.len();
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    /// docs/config.md's "Config keys" table is this command's Markdown, so it cannot drift
    /// from the keys the loader enforces. After changing a key, paste `babble keys --markdown`
    /// there.
    #[test]
    fn the_docs_table_is_the_generated_one() {
        assert_eq!(
            crate::cli::doc_table::doc_table(include_str!("../../docs/config.md"), "Config keys"),
            markdown(),
            "docs/config.md's config-keys table differs from `babble keys --markdown`"
        );
    }

    #[test]
    fn every_key_is_listed_with_its_range_and_default() {
        let text = listing();
        for spec in SPECS {
            assert!(
                text.contains(&format!("\n{}: ", spec.name)),
                "{} missing:\n{text}",
                spec.name
            );
        }
        for stated in [
            "joints: whole number; 1 to 1000",
            "degree: whole number; 1 to 20",
            "variations: whole number; 1 to 10000",
            "epochs: whole number; 1 to 1000000000",
            "targets_x: [min, max, count] (m); finite min < max; count 2 to 10000",
            "strategy: choice; goal, motor, direct",
            "robot: text; planar, humanoid15, ur5, panda or a path to a .urdf file",
            "default: 2 (height), 3 (position); tree robots:",
        ] {
            assert!(text.contains(stated), "`{stated}` missing:\n{text}");
        }
        assert!(
            text.lines().all(|l| l.chars().count() <= WIDTH_COLUMNS),
            "{text}"
        );
    }

    #[test]
    fn wrapping_keeps_every_word_in_order() {
        let text = "word ".repeat(60);
        let lines = wrap(&text);
        assert!(lines.len() > 1);
        assert!(
            lines
                .iter()
                .all(|l| l.chars().count() <= WIDTH_COLUMNS - INDENT.len())
        );
        assert_eq!(lines.join(" "), text.trim_end());
    }
}
