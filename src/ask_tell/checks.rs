//! The checks every told or given list of values passes before the learner uses it.

use super::error::AskTellError;

/// `values` as rows of `width`: the number of rows, when `values` has exactly `rows` of them
/// (or any whole number of rows when `rows` is None) and every value is finite.
pub(crate) fn rows(
    what: &'static str,
    values: &[f64],
    width: usize,
    rows: Option<usize>,
) -> Result<usize, AskTellError> {
    let expected = match rows {
        Some(rows) => rows * width,
        None if width > 0 && values.len() % width == 0 => values.len(),
        None => values.len().div_ceil(width.max(1)) * width,
    };
    if values.len() != expected {
        return Err(AskTellError::WrongLength {
            what,
            expected,
            got: values.len(),
        });
    }
    finite(what, values)?;
    Ok(values.len() / width.max(1))
}

/// Every value finite.
pub(crate) fn finite(what: &'static str, values: &[f64]) -> Result<(), AskTellError> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(AskTellError::NotFinite {
            what,
            index,
            value: values[index],
        }),
        None => Ok(()),
    }
}

/// rows · width, when it can be held.
pub(crate) fn capacity(
    what: &'static str,
    rows: usize,
    width: usize,
) -> Result<usize, AskTellError> {
    rows.checked_mul(width)
        .filter(|&len| len <= isize::MAX as usize / size_of::<f64>())
        .ok_or(AskTellError::TooLarge { what, rows, width })
}
