//! Shards: part K of N of a sweep, the comment line that names it, the CSV text of a
//! sweep or a part, and the merge of the parts into the unsharded CSV.

use crate::error::StudyError;
use std::fmt::Write as _;

use super::axis::{Axis, MAX_CELLS};
use crate::csv_record;

/// Part K of N (K from 1): the cells with `cell % N == K − 1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// 1 to `n`.
    pub k: usize,
    /// Number of parts.
    pub n: usize,
}

impl Shard {
    /// The whole sweep.
    pub const ALL: Self = Self { k: 1, n: 1 };

    /// Parses `K/N`, 1 ≤ K ≤ N ≤ [`MAX_CELLS`].
    pub fn parse(s: &str) -> Result<Self, StudyError> {
        Self::parse_text(s).map_err(|m| StudyError::spec("shard", m))
    }

    fn parse_text(s: &str) -> Result<Self, String> {
        let form =
            format!("must be K/N with 1 <= K <= N <= {MAX_CELLS} (part K of N, counted from 1)");
        let (k, n) = s.split_once('/').ok_or_else(|| form.clone())?;
        match (k.trim().parse::<usize>(), n.trim().parse::<usize>()) {
            (Ok(k), Ok(n)) if 1 <= k && k <= n && n <= MAX_CELLS => Ok(Self { k, n }),
            _ => Err(format!("{form}; got '{s}'")),
        }
    }

    /// Whether `cell` is in this part.
    pub fn holds(self, cell: usize) -> bool {
        cell % self.n == self.k - 1
    }

    /// The cells of this part among `cells`, in order.
    pub fn cells(self, cells: usize) -> impl Iterator<Item = usize> {
        (self.k - 1..cells).step_by(self.n)
    }
}

/// The comment line at the top of a shard's CSV:
/// `# gaitlab sweep part K/N; cells C; x SPEC; y SPEC; config HASH` (`y -` without
/// --y; HASH fingerprints the base configuration, its --steps applied).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PartInfo {
    /// Which part.
    pub shard: Shard,
    /// Cells of the whole sweep.
    pub cells: usize,
    /// The x axis, `KEY=FROM:TO:N`.
    pub x: String,
    /// The y axis.
    pub y: Option<String>,
    /// The base configuration's fingerprint.
    pub config: String,
}

const PART_PREFIX: &str = "# gaitlab sweep part ";
/// The first line of an interrupted sweep's CSV.
pub const INTERRUPTED_PREFIX: &str = "# interrupted";

impl PartInfo {
    /// The comment line (no newline).
    pub fn line(&self) -> String {
        format!(
            "{PART_PREFIX}{}/{}; cells {}; x {}; y {}; config {}",
            self.shard.k,
            self.shard.n,
            self.cells,
            self.x,
            self.y.as_deref().unwrap_or("-"),
            self.config
        )
    }

    /// Parses [`PartInfo::line`].
    pub fn parse(line: &str) -> Option<Self> {
        let rest = line.strip_prefix(PART_PREFIX)?;
        let fields: Vec<&str> = rest.split("; ").collect();
        let [shard, cells, x, y, config] = fields[..] else {
            return None;
        };
        Some(Self {
            shard: Shard::parse(shard).ok()?,
            cells: cells.strip_prefix("cells ")?.parse().ok()?,
            x: x.strip_prefix("x ")?.to_string(),
            y: match y.strip_prefix("y ")? {
                "-" => None,
                y => Some(y.to_string()),
            },
            config: config.strip_prefix("config ")?.to_string(),
        })
    }

    /// The axes the line names.
    pub fn axes(&self) -> Result<(Axis, Option<Axis>), StudyError> {
        self.axes_text()
            .map_err(|m| StudyError::spec("map line", m))
    }

    fn axes_text(&self) -> Result<(Axis, Option<Axis>), String> {
        Ok((
            Axis::parse(&self.x)?,
            self.y.as_deref().map(Axis::parse).transpose()?,
        ))
    }
}

/// The CSV of a sweep (or of a part of it): header, then the given rows (in cell
/// order), one per line; a part's comment line first, and for an interrupted run
/// a line saying so before everything.
pub fn csv_text(
    header: &str,
    rows: &[String],
    part: Option<&PartInfo>,
    interrupted: Option<&str>,
) -> String {
    let mut s = String::with_capacity(rows.iter().map(|r| r.len() + 1).sum::<usize>() + 512);
    if let Some(why) = interrupted {
        let _ = writeln!(s, "{INTERRUPTED_PREFIX}: {why}");
    }
    if let Some(p) = part {
        let _ = writeln!(s, "{}", p.line());
    }
    s.push_str(header);
    s.push('\n');
    for r in rows {
        s.push_str(r);
        s.push('\n');
    }
    s
}

/// The parts of a sharded sweep joined: exactly the unsharded CSV. `parts` are (name,
/// text). Refuses parts of different sweeps, a missing or repeated part or cell, an
/// interrupted part, and rows in the wrong part.
pub fn merge(parts: &[(String, String)]) -> Result<Merged, StudyError> {
    merge_text(parts).map_err(StudyError::Merge)
}

fn merge_text(parts: &[(String, String)]) -> Result<Merged, String> {
    let mut first: Option<(PartInfo, String)> = None;
    let mut rows: Vec<Option<&str>> = Vec::new();
    let mut seen_parts = Vec::new();
    for (name, text) in parts {
        let mut lines = text.lines();
        let info_line = lines.next().unwrap_or("");
        if info_line.starts_with(INTERRUPTED_PREFIX) {
            return Err(format!(
                "{name} is from an interrupted sweep ({}); run that part again",
                info_line.trim_start_matches('#').trim()
            ));
        }
        let info = PartInfo::parse(info_line).ok_or_else(|| {
            format!("{name} is not a part of a sharded sweep: its first line is not '{PART_PREFIX}K/N; ...' (write parts with gaitlab sweep --shard K/N)")
        })?;
        let header = lines
            .next()
            .ok_or_else(|| format!("{name} has no header"))?
            .to_string();
        match &first {
            None => {
                rows = vec![None; info.cells];
                seen_parts = vec![None; info.shard.n];
                first = Some((info.clone(), header.clone()));
            }
            Some((f, h)) => {
                let same = PartInfo {
                    shard: f.shard,
                    ..info.clone()
                };
                if &same != f || info.shard.n != f.shard.n {
                    return Err(format!(
                        "{name} is a part of another sweep: '{}' does not match '{}' of {}",
                        info.line(),
                        f.line(),
                        parts[0].0
                    ));
                }
                if &header != h {
                    return Err(format!(
                        "{name}'s header differs from {}'s:\n  {header}\n  {h}",
                        parts[0].0
                    ));
                }
            }
        }
        let k = info.shard.k - 1;
        if let Some(other) = seen_parts[k].replace(name.clone()) {
            return Err(format!(
                "part {}/{} is given twice: {other} and {name}",
                info.shard.k, info.shard.n
            ));
        }
        let columns = csv_record::fields(&header)?.len();
        for (i, line) in lines.enumerate() {
            let at = || format!("{name} line {}", i + 3);
            let fields = csv_record::fields(line).map_err(|e| format!("{}: {e}", at()))?;
            let cell = fields
                .first()
                .and_then(|c| c.parse::<usize>().ok())
                .ok_or_else(|| format!("{}: no cell index", at()))?;
            if fields.len() != columns {
                return Err(format!("{}: not {columns} fields", at()));
            }
            if cell >= rows.len() || !info.shard.holds(cell) {
                return Err(format!(
                    "{}: cell {cell} does not belong to part {}/{}",
                    at(),
                    info.shard.k,
                    info.shard.n
                ));
            }
            if rows[cell].replace(line).is_some() {
                return Err(format!("{}: cell {cell} appears twice", at()));
            }
        }
    }
    let (info, header) = first.ok_or("no parts given")?;
    let missing: Vec<String> = seen_parts
        .iter()
        .enumerate()
        .filter(|(_, p)| p.is_none())
        .map(|(k, _)| format!("{}/{}", k + 1, info.shard.n))
        .collect();
    if !missing.is_empty() {
        return Err(format!("missing part(s): {}", missing.join(", ")));
    }
    if let Some(cell) = rows.iter().position(Option::is_none) {
        return Err(format!(
            "cell {cell} is in no part ({} of {} cells missing)",
            rows.iter().filter(|r| r.is_none()).count(),
            rows.len()
        ));
    }
    let rows: Vec<String> = rows
        .into_iter()
        .map(|r| r.unwrap_or_default().to_string())
        .collect();
    let (x, y) = info.axes()?;
    Ok(Merged { header, rows, x, y })
}

/// A whole sweep read back: its header, rows and axes.
#[derive(Clone, Debug)]
pub struct Merged {
    /// The header line.
    pub header: String,
    /// One row per cell, in cell order.
    pub rows: Vec<String>,
    /// The x axis.
    pub x: Axis,
    /// The y axis.
    pub y: Option<Axis>,
}

impl Merged {
    /// The CSV text of the whole sweep.
    pub fn csv(&self) -> String {
        csv_text(&self.header, &self.rows, None, None)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_cells() {
        let mut seen = vec![0; 10];
        for k in 1..=3 {
            for c in (Shard { k, n: 3 }).cells(10) {
                seen[c] += 1;
                assert!(Shard { k, n: 3 }.holds(c));
            }
        }
        assert_eq!(seen, vec![1; 10]);
        for bad in ["0/3", "4/3", "3", "a/b", "1/0"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
        let info = PartInfo {
            shard: Shard { k: 2, n: 3 },
            cells: 6,
            x: "controller.k=1:2:3".into(),
            y: None,
            config: "00ff".into(),
        };
        assert_eq!(PartInfo::parse(&info.line()), Some(info));
    }
}
