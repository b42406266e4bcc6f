//! CSV records of the studies' files (a sweep's rows, a tuning's convergence), written
//! and read by the `csv` crate: fields are quoted only where they need it (a sweep's
//! keys, numbers and statuses never do), numbers are Rust's shortest round-trip form.
//! A record is kept as its line (no newline), so that a merge of parts can interleave
//! them verbatim.

use crate::error::StudyError;

/// The line (no newline) of one record of `fields`.
pub fn line<I, T>(fields: I) -> String
where
    I: IntoIterator<Item = T>,
    T: AsRef<[u8]>,
{
    let mut writer = csv::WriterBuilder::new().from_writer(Vec::with_capacity(256));
    // (a Vec takes every byte: writing and taking it back cannot fail)
    let _ = writer.write_record(fields);
    let mut bytes = writer.into_inner().unwrap_or_default();
    if bytes.last() == Some(&b'\n') {
        bytes.pop();
    }
    String::from_utf8(bytes).unwrap_or_default()
}

/// The fields of one line (a record without its newline).
pub fn fields(line: &str) -> Result<Vec<String>, StudyError> {
    fields_text(line).map_err(StudyError::Csv)
}

fn fields_text(line: &str) -> Result<Vec<String>, String> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(line.as_bytes());
    match reader.records().next() {
        Some(Ok(record)) => Ok(record.iter().map(str::to_string).collect()),
        Some(Err(e)) => Err(e.to_string()),
        None => Ok(Vec::new()),
    }
}

/// A number as a field: shortest round-trip text, empty where it is not finite.
pub fn number(v: f64) -> String {
    if v.is_finite() {
        v.to_string()
    } else {
        String::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_round_trip_and_quote_only_what_needs_it() {
        let l = line(["cell", "controller.k", "0.1", "", "ok"]);
        assert_eq!(l, "cell,controller.k,0.1,,ok");
        assert_eq!(
            fields(&l).unwrap(),
            ["cell", "controller.k", "0.1", "", "ok"]
        );
        let odd = line(["a,b", "say \"hi\"", "x"]);
        assert_eq!(odd, "\"a,b\",\"say \"\"hi\"\"\",x");
        assert_eq!(fields(&odd).unwrap(), ["a,b", "say \"hi\"", "x"]);
        assert_eq!(number(0.1 + 0.2), "0.30000000000000004");
        assert_eq!(number(f64::INFINITY), "");
        assert_eq!(number(f64::NAN), "");
    }
}
