//! The docs' tables that commands generate (`babble keys --markdown`, `babble limits`), read
//! back for the tests that hold the docs to them.

/// The first Markdown table under the heading `# {heading}` (at any level) of `page`, one
/// `\n`-ended line per row.
pub fn doc_table(page: &str, heading: &str) -> String {
    let section = page
        .split_once(&format!("# {heading}\n"))
        .map(|(_, rest)| rest)
        .unwrap_or_else(|| panic!("the page has no {heading} section"));
    section
        .lines()
        .skip_while(|line| !line.starts_with('|'))
        .take_while(|line| line.starts_with('|'))
        .map(|line| format!("{line}\n"))
        .collect()
}
