//! README's tables that commands generate (`babble keys --markdown`, `babble limits`), read
//! back for the tests that hold README to them.

/// The first Markdown table under README's `### {heading}`, one `\n`-ended line per row.
pub fn readme_table(heading: &str) -> String {
    let readme = include_str!("../../README.md");
    let section = readme
        .split_once(&format!("### {heading}\n"))
        .map(|(_, rest)| rest)
        .unwrap_or_else(|| panic!("README has no {heading} section"));
    section
        .lines()
        .skip_while(|line| !line.starts_with('|'))
        .take_while(|line| line.starts_with('|'))
        .map(|line| format!("{line}\n"))
        .collect()
}
