//! CSV as babble writes it: a field is quoted only when it holds a comma, a quote or a line
//! break (a sweep's value `[0, 0.5]`, a joint's name), so files of plain numbers and names read
//! as they always did. Numbers come formatted by the caller, the way each file prints them.

/// A CSV document built in memory, one row at a time.
pub struct CsvText {
    writer: csv::Writer<Vec<u8>>,
}

impl CsvText {
    /// A document whose first row is `header`.
    pub fn new(header: &[&str]) -> Self {
        let mut text = Self {
            // Flexible: a row's length is the caller's to keep, so writing never fails.
            writer: csv::WriterBuilder::new()
                .flexible(true)
                .from_writer(Vec::new()),
        };
        text.row(header);
        text
    }

    /// Appends one row of `fields`.
    pub fn row<I, T>(&mut self, fields: I)
    where
        I: IntoIterator<Item = T>,
        T: AsRef<[u8]>,
    {
        // A writer into memory with rows of any length has no error to report.
        self.writer
            .write_record(fields)
            .expect("CSV written to memory");
    }

    /// The document's text.
    pub fn finish(self) -> String {
        let bytes = self
            .writer
            .into_inner()
            .map_err(|e| e.into_error())
            .expect("CSV written to memory");
        // Every field came in as text, so the bytes are UTF-8.
        String::from_utf8(bytes).unwrap_or_else(|e| String::from_utf8_lossy(e.as_bytes()).into())
    }
}

/// The rows of CSV `text`, quoted fields unquoted; None at the first row that is not CSV.
pub fn csv_rows(text: &str) -> Option<Vec<csv::StringRecord>> {
    csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(text.as_bytes())
        .records()
        .collect::<Result<_, _>>()
        .ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_fields_that_need_it_are_quoted() {
        let mut csv = CsvText::new(&["value", "x"]);
        csv.row(["0.5", "1e-7"]);
        csv.row(["[0, 0.5]", "2"]);
        csv.row(["[\"x\", \"y\"]", "3"]);
        let text = csv.finish();
        assert_eq!(
            text,
            "value,x\n0.5,1e-7\n\"[0, 0.5]\",2\n\"[\"\"x\"\", \"\"y\"\"]\",3\n"
        );
        let rows = csv_rows(&text).unwrap_or_default();
        assert_eq!(rows.len(), 4);
        assert_eq!(&rows[2][0], "[0, 0.5]");
        assert_eq!(&rows[3][0], "[\"x\", \"y\"]");
        assert!(rows.iter().all(|r| r.len() == 2));
    }
}
