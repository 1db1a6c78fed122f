//! The targets `babble ik` is asked about: one on the command line, or the rows of a CSV file
//! whose header names the model's axes. Every value is checked before any answer is given.

use std::path::Path;

use babble::engine::text_file::read_text_file;

use super::args::UsageError;

/// The largest targets file read.
pub const TARGETS_FILE_LIMIT_BYTES: u64 = 64 << 20;

fn usage(message: String) -> anyhow::Error {
    UsageError(message).into()
}

/// `--target X,Y[,Z]` for a model whose targets have the coordinates `axes`.
pub fn one_target(text: &str, axes: &[&str]) -> anyhow::Result<Vec<f64>> {
    let values: Vec<&str> = text.split(',').map(str::trim).collect();
    if values.len() != axes.len() {
        return Err(usage(format!(
            "--target has {} value(s); this model's targets have {} ({}), comma-separated, in \
             metres",
            values.len(),
            axes.len(),
            axes.join(", ")
        )));
    }
    values
        .iter()
        .zip(axes)
        .map(|(v, axis)| {
            finite(v).ok_or_else(|| {
                usage(format!(
                    "--target: {axis} = {v:?} is not a finite number of metres"
                ))
            })
        })
        .collect()
}

fn finite(text: &str) -> Option<f64> {
    text.parse::<f64>().ok().filter(|x| x.is_finite())
}

/// The targets of a CSV file with a header row naming `axes` (other columns are ignored), n
/// values per row, flattened.
pub fn targets_file(path: &Path, axes: &[&str]) -> anyhow::Result<Vec<f64>> {
    let shown = path.display();
    let text = read_text_file(path, TARGETS_FILE_LIMIT_BYTES, "targets CSV")
        .map_err(|e| usage(e.to_string()))?;
    let mut reader = csv::ReaderBuilder::new()
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let header = reader
        .headers()
        .map_err(|e| usage(format!("{shown}: line 1: {e}")))?
        .clone();
    let columns: Vec<usize> = axes
        .iter()
        .map(|axis| {
            header.iter().position(|h| h == *axis).ok_or_else(|| {
                usage(format!(
                    "{shown}: the header (line 1) has no column {axis:?}; this model's targets \
                     need columns {}",
                    axes.join(", ")
                ))
            })
        })
        .collect::<anyhow::Result<_>>()?;
    let mut targets = Vec::new();
    for (row, record) in reader.records().enumerate() {
        let line = record
            .as_ref()
            .ok()
            .and_then(|r| r.position())
            .map_or(row as u64 + 2, |p| p.line());
        let record = record.map_err(|e| usage(format!("{shown}: line {line}: {e}")))?;
        for (&column, axis) in columns.iter().zip(axes) {
            let field = record.get(column).unwrap_or("");
            let value = finite(field).ok_or_else(|| {
                usage(format!(
                    "{shown}: line {line}: {axis} = {field:?} is not a finite number of metres"
                ))
            })?;
            targets.push(value);
        }
    }
    if targets.is_empty() {
        return Err(usage(format!("{shown}: no targets below the header")));
    }
    Ok(targets)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bad_row_is_named_by_its_line() {
        let dir = tempfile::tempdir().expect("tempdir");
        let path = dir.path().join("t.csv");
        std::fs::write(&path, "x,y,label\n0.1,0.2,a\n0.3,nan,b\n").expect("write");
        let e = targets_file(&path, &["x", "y"])
            .expect_err("refused")
            .to_string();
        assert!(e.contains("line 3") && e.contains("y = \"nan\""), "{e}");
        std::fs::write(&path, "y,x\n0.2,0.1\n").expect("write");
        assert_eq!(targets_file(&path, &["x", "y"]).expect("read"), [0.1, 0.2]);
        std::fs::write(&path, "x\n0.2\n").expect("write");
        let e = targets_file(&path, &["x", "y"])
            .expect_err("refused")
            .to_string();
        assert!(e.contains("no column \"y\""), "{e}");
        let e = one_target("0.1,0.2,0.3", &["x", "y"])
            .expect_err("refused")
            .to_string();
        assert!(e.contains("3 value(s)") && e.contains("x, y"), "{e}");
        assert!(one_target("0.1,inf", &["x", "y"]).is_err());
        assert_eq!(
            one_target("-0.1, 0.2", &["x", "y"]).expect("ok"),
            [-0.1, 0.2]
        );
    }
}
