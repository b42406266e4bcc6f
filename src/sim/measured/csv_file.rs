//! The clinical gait file: CSV with a header, one row per sample of one gait cycle of
//! one leg ([`super::table::COLUMNS`]), optionally led by a comment line
//! `# cycle_s = 1.05`; and the same format written from any gait of the model.

use std::fmt::Write as _;

use thiserror::Error;

use super::table::{COLUMNS, GaitTable, check_cycle_s};

/// A gait file that cannot be used: where (1-based line, column) and why.
#[derive(Clone, Debug, PartialEq, Error)]
#[error("{}", describe(*line, column.as_deref(), message))]
pub struct GaitFileError {
    /// The 1-based line at fault, when one is.
    pub line: Option<usize>,
    /// The column at fault, when one is.
    pub column: Option<String>,
    /// What is wrong and what to change.
    pub message: String,
}

fn describe(line: Option<usize>, column: Option<&str>, message: &str) -> String {
    match (line, column) {
        (Some(l), Some(c)) => format!("line {l}, column {c}: {message}"),
        (Some(l), None) => format!("line {l}: {message}"),
        (None, Some(c)) => format!("column {c}: {message}"),
        (None, None) => message.to_string(),
    }
}

fn error(line: Option<usize>, column: Option<&str>, message: impl Into<String>) -> GaitFileError {
    GaitFileError {
        line,
        column: column.map(str::to_string),
        message: message.into(),
    }
}

/// Parses and checks a gait file's bytes. `cycle_s` given by the caller (the command
/// line's `--cycle-s`) wins over the file's `# cycle_s = …` line; one of them must be
/// there.
pub fn parse_gait_csv(bytes: &[u8], cycle_s: Option<f64>) -> Result<GaitTable, GaitFileError> {
    let text = gait_text(bytes)?;
    let mut file_cycle_s = None;
    let mut header: Option<(usize, Vec<&'static str>)> = None;
    let mut table = GaitTable::default();
    let mut row_lines = Vec::new();
    for (index, raw) in text.lines().enumerate() {
        let line = index + 1;
        let content = raw.trim();
        if content.is_empty() {
            continue;
        }
        if let Some(comment) = content.strip_prefix('#') {
            if let Some((key, value)) = comment.split_once('=')
                && key.trim() == "cycle_s"
            {
                let v = value.trim().parse::<f64>().map_err(|_| {
                    error(
                        Some(line),
                        None,
                        format!(
                            "cycle_s must be a number of seconds (got '{}')",
                            value.trim()
                        ),
                    )
                })?;
                file_cycle_s = Some((line, v));
            }
            continue;
        }
        let fields: Vec<&str> = content
            .split(',')
            .map(|f| f.trim().trim_matches('"'))
            .collect();
        let Some((header_line, columns)) = &header else {
            header = Some((line, read_header(line, &fields)?));
            continue;
        };
        if fields.len() != columns.len() {
            return Err(error(
                Some(line),
                None,
                format!(
                    "{} fields, but the header (line {header_line}) has {} columns",
                    fields.len(),
                    columns.len()
                ),
            ));
        }
        for (field, &name) in fields.iter().zip(columns) {
            let value = parse_number(field).map_err(|m| error(Some(line), Some(name), m))?;
            if let Some(column) = table.column_mut(name) {
                column.push(value);
            }
        }
        row_lines.push(line);
    }
    if header.is_none() {
        return Err(error(
            None,
            None,
            "no header line: the first line that is not a comment must name the columns (cycle_pct,hip_flexion_deg,knee_flexion_deg)",
        ));
    }
    let cycle_s = chosen_cycle_s(cycle_s, file_cycle_s)?;
    table.cycle_s = cycle_s;
    table.check().map_err(|d| {
        let line = d.row.and_then(|r| row_lines.get(r).copied());
        error(line, Some(d.column), d.message)
    })?;
    Ok(table)
}

/// A gait file's bytes as text: refused when empty, binary (a NUL byte) or not UTF-8,
/// with the line where.
fn gait_text(bytes: &[u8]) -> Result<&str, GaitFileError> {
    if bytes.iter().all(u8::is_ascii_whitespace) {
        return Err(error(
            None,
            None,
            "the file is empty: a gait file is a CSV with a header \
            (cycle_pct,hip_flexion_deg,knee_flexion_deg) and one row per sample",
        ));
    }
    let line_of = |offset: usize| 1 + bytes[..offset].iter().filter(|&&b| b == b'\n').count();
    if let Some(at) = bytes.iter().position(|&b| b == 0) {
        return Err(error(
            Some(line_of(at)),
            None,
            "this is a binary file (a NUL byte), not a CSV text file",
        ));
    }
    std::str::from_utf8(bytes).map_err(|e| {
        error(
            Some(line_of(e.valid_up_to())),
            None,
            "not UTF-8 text: a gait file is a CSV text file",
        )
    })
}

/// The cycle time: the caller's (`--cycle-s`) over the file's `# cycle_s` line (with
/// that line), checked; refused where neither gives one.
fn chosen_cycle_s(given: Option<f64>, in_file: Option<(usize, f64)>) -> Result<f64, GaitFileError> {
    match (given, in_file) {
        (Some(v), _) => {
            check_cycle_s(v).map_err(|m| error(None, Some("--cycle-s"), m))?;
            Ok(v)
        }
        (None, Some((line, v))) => {
            check_cycle_s(v).map_err(|m| error(Some(line), None, m))?;
            Ok(v)
        }
        (None, None) => Err(error(
            None,
            None,
            "no cycle time: give --cycle-s SECONDS, or put `# cycle_s = 1.05` on the file's first line",
        )),
    }
}

fn read_header(line: usize, fields: &[&str]) -> Result<Vec<&'static str>, GaitFileError> {
    let known = COLUMNS.map(|(name, _)| name).join(", ");
    let mut columns = Vec::new();
    for field in fields {
        let Some(&(name, _)) = COLUMNS.iter().find(|(name, _)| name == field) else {
            let what = if parse_number(field).is_ok() {
                "a number where the header should be: the first line that is not a comment must name the columns".to_string()
            } else {
                format!("unknown column '{field}'; the columns are: {known}")
            };
            return Err(error(Some(line), Some(field), what));
        };
        if columns.contains(&name) {
            return Err(error(Some(line), Some(name), "named twice in the header"));
        }
        columns.push(name);
    }
    for (name, required) in COLUMNS {
        if required && !columns.contains(&name) {
            return Err(error(
                Some(line),
                Some(name),
                format!(
                    "missing: the header must name cycle_pct, hip_flexion_deg and knee_flexion_deg (it names {})",
                    columns.join(", ")
                ),
            ));
        }
    }
    Ok(columns)
}

fn parse_number(field: &str) -> Result<f64, String> {
    if field.is_empty() {
        return Err("empty: every sample needs a number".into());
    }
    match field.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(v) => Err(format!("must be a finite number (got {v})")),
        Err(_) => Err(format!("not a number ('{field}')")),
    }
}

/// The file text of a table: `# cycle_s = …` (its cycle time), `comments` as `#` lines, the header and
/// the rows (six decimals).
pub fn write_gait_csv(table: &GaitTable, comments: &[String]) -> String {
    let mut out = format!("# cycle_s = {}\n", table.cycle_s);
    for c in comments {
        let _ = writeln!(out, "# {c}");
    }
    let columns: Vec<(&str, &Vec<f64>)> = COLUMNS
        .iter()
        .filter_map(|(name, _)| table.column(name).map(|c| (*name, c)))
        .filter(|(_, c)| !c.is_empty())
        .collect();
    let _ = writeln!(
        out,
        "{}",
        columns
            .iter()
            .map(|(n, _)| *n)
            .collect::<Vec<_>>()
            .join(",")
    );
    for i in 0..table.len() {
        let row: Vec<String> = columns.iter().map(|(_, c)| format_number(c[i])).collect();
        let _ = writeln!(out, "{}", row.join(","));
    }
    out
}

fn format_number(v: f64) -> String {
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A field is a finite number: a number that is not finite is refused where it is
    /// read, with its value (the table's own check says the same later, for tables
    /// made in code).
    #[test]
    fn a_field_is_a_finite_number() {
        assert_eq!(parse_number("12.5"), Ok(12.5));
        for (field, shown) in [("inf", "inf"), ("NaN", "NaN"), ("-inf", "-inf")] {
            assert_eq!(
                parse_number(field),
                Err(format!("must be a finite number (got {shown})"))
            );
        }
        assert_eq!(
            parse_number(""),
            Err("empty: every sample needs a number".into())
        );
        assert_eq!(parse_number("x1"), Err("not a number ('x1')".into()));
    }
}
