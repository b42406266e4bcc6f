//! Gain maps: one run per cell of a grid of one or two swept parameters, and the CSV
//! that holds the grid's metrics (`gaitlab sweep`).
//!
//! A parameter is named by its path in the preset file (`controller.k`,
//! `controller.lambda[3]`, `gait.step_length_m`): the configuration is serialized to a
//! TOML value, the field at that path is set (every element of an array without an
//! index, one element with `[i]`), and the value is deserialized back, so every
//! numeric field of [`Config`] can be swept without a list of them here.
//!
//! # The CSV
//!
//! One row per cell, in cell order: the cell index `cell` (y outer, x inner:
//! `cell = iy · nx + ix`), the swept values in columns named by their keys, then the
//! metrics of [`METRICS`] and `status`. Numbers are Rust's shortest round-trip form,
//! so the file is a deterministic function of the sweep.
//!
//! # Shards
//!
//! Shard `K/N` (K from 1) holds the cells with `cell % N == K − 1`. Its CSV is the
//! unsharded CSV's header and its own rows, in cell order, below one comment line
//! ([`PartInfo`]) that says which part of which sweep it is; [`merge`] checks the
//! parts agree and cover every cell once, drops the comment lines and interleaves the
//! rows verbatim by cell index, which gives the unsharded file byte for byte (each row
//! is the same function of its cell whichever process ran it).

use std::cell::Cell;
use std::fmt::Write as _;
use std::sync::atomic::{AtomicBool, Ordering};

use crate::config_keys::{FieldPath, resolve, set, to_table};
pub use crate::config_keys::{close_keys, numeric_keys};
use crate::sim::Config;
use crate::sim::metrics::{Metrics, MetricsAccumulator};
use crate::sim::{N, Sample, SampleSink, SimError, ValidConfig};

/// Most points on one axis.
pub const MAX_POINTS: usize = 1000;
/// Most cells of one sweep.
pub const MAX_CELLS: usize = 1_000_000;

/// The metric columns: name, unit, meaning. Each is computed from the run's
/// [`Metrics`] (the numbers of `gaitlab run --summary`) by [`cell_metrics`].
pub const METRICS: [(&str, &str, &str); 11] = [
    ("rms_e0", "rad", "RMS tracking error of q0"),
    ("rms_e1", "rad", "RMS tracking error of q1"),
    ("rms_e2", "rad", "RMS tracking error of q2"),
    ("rms_e3", "rad", "RMS tracking error of q3"),
    ("rms_e4", "rad", "RMS tracking error of q4"),
    (
        "rms_e",
        "rad",
        "sum over the joints of the RMS tracking error",
    ),
    (
        "max_abs_e",
        "rad",
        "largest |e| over the joints and the run",
    ),
    (
        "rms_tau",
        "N·m",
        "RMS of the torque vector, sqrt(mean of the sum over joints of tau^2)",
    ),
    (
        "chatter",
        "N·m/s",
        "sum over the joints of the torque's total variation per second",
    ),
    ("peak_power", "W", "peak |sum over the joints of tau q'|"),
    (
        "energy",
        "J",
        "actuator energy: sum over steps and joints of the integral of |tau q'|",
    ),
];

/// The metric a map is coloured by when none is asked for.
pub const DEFAULT_METRIC: &str = "rms_e";

/// The unit of a metric column, if it is one.
pub fn metric_unit(name: &str) -> Option<&'static str> {
    METRICS.iter().find(|m| m.0 == name).map(|m| m.1)
}

/// The metric columns' values of a run, in [`METRICS`] order. The sums run in joint
/// order (for `energy`: step by step, joints within a step), from 0.
pub fn cell_metrics(m: &Metrics) -> [f64; METRICS.len()] {
    let mut v = [0.0; METRICS.len()];
    v[..N].copy_from_slice(&m.rms_error_rad);
    v[N] = m.rms_error_rad.iter().fold(0.0, |a, b| a + b);
    v[N + 1] = m.max_abs_error_rad.iter().fold(0.0, |a: f64, &b| a.max(b));
    v[N + 2] = m.effort.rms_torque_total_nm;
    v[N + 3] = m.effort.chattering_total_nm_per_s;
    v[N + 4] = m.effort.peak_power_total_w;
    v[N + 5] = m
        .effort
        .energy_per_step_j
        .iter()
        .flatten()
        .fold(0.0, |a, b| a + b);
    v
}

/// How a cell's run ended: the `status` column.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// Every step walked.
    Ok,
    /// A state became NaN/inf or a joint too fast ([`SimError::Diverged`]).
    Diverged,
    /// The hip went below the ground ([`SimError::Fell`]).
    Fell,
    /// The inertia matrix lost positive definiteness ([`SimError::SingularInertia`]).
    SingularInertia,
    /// A failure right after a torque hit its limit ([`SimError::Saturated`]).
    Saturated,
    /// The cell's configuration does not validate (its metrics are empty).
    Invalid,
}

impl Status {
    /// The word in the CSV.
    pub fn label(self) -> &'static str {
        match self {
            Self::Ok => "ok",
            Self::Diverged => "diverged",
            Self::Fell => "fell",
            Self::SingularInertia => "singular-inertia",
            Self::Saturated => "saturated",
            Self::Invalid => "invalid",
        }
    }

    /// The status of a run that ended with `error`.
    pub fn of(error: Option<&SimError>) -> Self {
        match error {
            None => Self::Ok,
            Some(SimError::Diverged { .. }) => Self::Diverged,
            Some(SimError::Fell { .. }) => Self::Fell,
            Some(SimError::SingularInertia { .. }) => Self::SingularInertia,
            Some(SimError::Saturated { .. }) => Self::Saturated,
        }
    }
}

/// The metrics of a run, stopping early (and saying so) once `stop` is set.
struct StoppableSink<'a> {
    metrics: MetricsAccumulator,
    stop: &'a AtomicBool,
    cut: Cell<bool>,
}

impl SampleSink for StoppableSink<'_> {
    fn on_sample(&mut self, s: &Sample) -> std::io::Result<()> {
        self.metrics.add(s);
        Ok(())
    }
    fn done(&self) -> bool {
        // asked only while the run has steps left: a true here cuts it short
        let stop = self.stop.load(Ordering::Relaxed);
        if stop {
            self.cut.set(true);
        }
        stop
    }
}

/// Runs a configuration to its end (or its failure): the metrics of
/// `gaitlab run --summary`, from the same accumulator, and how it ended. None when
/// `stop` was set (Ctrl+C) before it ended.
pub fn run_until_stopped(valid: &ValidConfig, stop: &AtomicBool) -> Option<(Metrics, Status)> {
    let mut sink = StoppableSink {
        metrics: MetricsAccumulator::default(),
        stop,
        cut: Cell::new(false),
    };
    let end = crate::sim::run_streaming(valid, &mut sink).expect("the sink never fails");
    if sink.cut.get() {
        return None;
    }
    Some((sink.metrics.metrics(), Status::of(end.error.as_ref())))
}

/// How one cell of a sweep ended: its status and, unless its configuration did not
/// validate, its metrics ([`METRICS`] order).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CellResult {
    /// How the run ended.
    pub status: Status,
    /// The metrics; None for an `invalid` cell.
    pub metrics: Option<[f64; METRICS.len()]>,
}

/// Runs one cell of `sweep`; None when `stop` was set before it ended (a cell not yet
/// started when `stop` is set is not run).
pub fn run_cell(sweep: &Sweep, cell: usize, stop: &AtomicBool) -> Option<CellResult> {
    if stop.load(Ordering::Relaxed) {
        return None;
    }
    let valid = match sweep.config(cell).map(|c| c.validated()) {
        Ok(Ok(v)) => v,
        _ => {
            return Some(CellResult {
                status: Status::Invalid,
                metrics: None,
            });
        }
    };
    let (metrics, status) = run_until_stopped(&valid, stop)?;
    Some(CellResult {
        status,
        metrics: Some(cell_metrics(&metrics)),
    })
}

/// One axis: `KEY=FROM:TO:N`, N points from FROM to TO inclusive.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// The parameter's path, e.g. `controller.lambda[3]`.
    pub key: String,
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of points, 1 to [`MAX_POINTS`] (1: FROM alone).
    pub n: usize,
}

impl Axis {
    /// Parses `KEY=FROM:TO:N` (the key is checked against a configuration later, by
    /// [`Sweep::new`]).
    pub fn parse(s: &str) -> Result<Self, String> {
        let form = "must be KEY=FROM:TO:N, e.g. controller.k=0:40:32";
        let (key, range) = s.split_once('=').ok_or_else(|| form.to_string())?;
        let key = key.trim();
        if key.is_empty() {
            return Err(format!("{form} (the key is missing)"));
        }
        let parts: Vec<&str> = range.split(':').collect();
        let [from, to, n] = parts[..] else {
            return Err(format!("{form} (got '{range}' after the '=')"));
        };
        let number = |what: &str, t: &str| -> Result<f64, String> {
            match t.trim().parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(format!("{form}: {what} '{t}' is not a finite number")),
            }
        };
        let (from, to) = (number("FROM", from)?, number("TO", to)?);
        let n = match n.trim().parse::<usize>() {
            Ok(v) if (1..=MAX_POINTS).contains(&v) => v,
            _ => {
                return Err(format!(
                    "{form}: N '{n}' must be a whole number from 1 to {MAX_POINTS}"
                ));
            }
        };
        Ok(Self {
            key: key.to_string(),
            from,
            to,
            n,
        })
    }

    /// The i-th value: FROM·(1 − t) + TO·t with t = i / (N − 1), so both ends are exact.
    pub fn value(&self, i: usize) -> f64 {
        if self.n <= 1 {
            return self.from;
        }
        let t = i as f64 / (self.n - 1) as f64;
        self.from * (1.0 - t) + self.to * t
    }

    /// Every value, in order.
    pub fn values(&self) -> Vec<f64> {
        (0..self.n).map(|i| self.value(i)).collect()
    }

    /// `KEY=FROM:TO:N`, numbers in shortest round-trip form.
    pub fn spec(&self) -> String {
        format!("{}={}:{}:{}", self.key, self.from, self.to, self.n)
    }
}

/// Which flag an axis came from, for messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Which {
    /// `--x`.
    X,
    /// `--y`.
    Y,
}

impl Which {
    /// `--x` or `--y`.
    pub fn flag(self) -> &'static str {
        match self {
            Self::X => "--x",
            Self::Y => "--y",
        }
    }
}

/// A sweep that cannot be set up, with the flag to blame.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepError {
    /// `--x`, `--y`.
    pub flag: &'static str,
    /// Why.
    pub message: String,
}

impl std::fmt::Display for SweepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.flag, self.message)
    }
}

impl std::error::Error for SweepError {}

/// A grid of configurations: the base one with one or two fields swept.
#[derive(Clone, Debug)]
pub struct Sweep {
    base: toml::Table,
    base_hash: u64,
    x: (Axis, FieldPath),
    y: Option<(Axis, FieldPath)>,
}

/// FNV-1a, 64 bits: a fingerprint of the base configuration in shard files.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

impl Sweep {
    /// Checks the keys against `base` and the grid's size; the corner cells must
    /// validate (a cell inside that does not is run as `invalid`).
    pub fn new(base: &Config, x: Axis, y: Option<Axis>) -> Result<Self, SweepError> {
        let table = to_table(base);
        let field = |which: Which, axis: &Axis| -> Result<FieldPath, SweepError> {
            let err = |message| SweepError {
                flag: which.flag(),
                message,
            };
            let path = resolve(&table, base, &axis.key).map_err(err)?;
            if path.is_integer() {
                for v in axis.values() {
                    if v.fract() != 0.0 || !(0.0..=9.0e15).contains(&v) {
                        return Err(err(format!(
                            "{} is a whole number; {} gives {v} (make (TO − FROM)/(N − 1) whole)",
                            axis.key,
                            axis.spec()
                        )));
                    }
                }
            }
            Ok(path)
        };
        let xf = field(Which::X, &x)?;
        let yf = match &y {
            Some(axis) => {
                if axis.key == x.key {
                    return Err(SweepError {
                        flag: "--y",
                        message: format!("'{}' is swept by --x already", axis.key),
                    });
                }
                Some(field(Which::Y, axis)?)
            }
            None => None,
        };
        let cells = x.n * y.as_ref().map_or(1, |a| a.n);
        if cells > MAX_CELLS {
            return Err(SweepError {
                flag: if y.is_some() { "--y" } else { "--x" },
                message: format!("{cells} cells are too many (at most {MAX_CELLS})"),
            });
        }
        let sweep = Self {
            base_hash: fnv1a(base.to_toml_string().as_bytes()),
            base: table,
            x: (x, xf),
            y: y.zip(yf),
        };
        let (nx, ny) = sweep.shape();
        let both = if ny > 1 { "--x and --y" } else { "--x" };
        for (ix, iy, flag) in [
            (0, 0, "--x"),
            (nx - 1, 0, "--x"),
            (0, ny - 1, "--y"),
            (nx - 1, ny - 1, both),
        ] {
            let cell = iy * nx + ix;
            let bad = |message: String| SweepError { flag, message };
            let config = sweep.config(cell).map_err(bad)?;
            config.validated().map_err(|e| {
                bad(format!(
                    "the cell at {} is not a valid configuration: {e}",
                    sweep.describe(cell)
                ))
            })?;
        }
        Ok(sweep)
    }

    /// (nx, ny), ny = 1 without a y axis.
    pub fn shape(&self) -> (usize, usize) {
        (self.x.0.n, self.y.as_ref().map_or(1, |y| y.0.n))
    }

    /// Number of cells.
    pub fn cells(&self) -> usize {
        let (nx, ny) = self.shape();
        nx * ny
    }

    /// The x axis.
    pub fn x(&self) -> &Axis {
        &self.x.0
    }

    /// The y axis, if any.
    pub fn y(&self) -> Option<&Axis> {
        self.y.as_ref().map(|y| &y.0)
    }

    /// The swept values of a cell: (x, y).
    pub fn values(&self, cell: usize) -> (f64, Option<f64>) {
        let nx = self.x.0.n;
        (
            self.x.0.value(cell % nx),
            self.y.as_ref().map(|y| y.0.value(cell / nx)),
        )
    }

    /// `controller.k = 20, controller.lambda = 5`.
    pub fn describe(&self, cell: usize) -> String {
        let (x, y) = self.values(cell);
        let mut s = format!("{} = {x}", self.x.0.key);
        if let (Some(axis), Some(y)) = (self.y(), y) {
            let _ = write!(s, ", {} = {y}", axis.key);
        }
        s
    }

    /// The configuration of a cell (not yet validated).
    pub fn config(&self, cell: usize) -> Result<Config, String> {
        let (x, y) = self.values(cell);
        let mut t = self.base.clone();
        set(&mut t, &self.x.1, x);
        if let (Some((_, path)), Some(y)) = (&self.y, y) {
            set(&mut t, path, y);
        }
        crate::config_keys::from_table(t).map_err(|e| format!("at {}: {e}", self.describe(cell)))
    }

    /// The CSV header (no newline).
    pub fn header(&self) -> String {
        let mut h = format!("cell,{}", self.x.0.key);
        if let Some(y) = self.y() {
            let _ = write!(h, ",{}", y.key);
        }
        for (name, _, _) in METRICS {
            let _ = write!(h, ",{name}");
        }
        h.push_str(",status");
        h
    }

    /// A cell's CSV row (no newline); `metrics` is None for an invalid cell (empty
    /// metric fields).
    pub fn row(
        &self,
        cell: usize,
        metrics: Option<&[f64; METRICS.len()]>,
        status: Status,
    ) -> String {
        let (x, y) = self.values(cell);
        let mut r = format!("{cell},{x}");
        if let Some(y) = y {
            let _ = write!(r, ",{y}");
        }
        match metrics {
            Some(m) => m.iter().for_each(|v| {
                let _ = write!(r, ",{v}");
            }),
            None => METRICS.iter().for_each(|_| r.push(',')),
        }
        let _ = write!(r, ",{}", status.label());
        r
    }

    /// What a shard's comment line says (see [`PartInfo`]).
    pub fn part_info(&self, shard: Shard) -> PartInfo {
        PartInfo {
            shard,
            cells: self.cells(),
            x: self.x.0.spec(),
            y: self.y().map(Axis::spec),
            config: format!("{:016x}", self.base_hash),
        }
    }
}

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
    pub fn parse(s: &str) -> Result<Self, String> {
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
    pub fn axes(&self) -> Result<(Axis, Option<Axis>), String> {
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
pub fn merge(parts: &[(String, String)]) -> Result<Merged, String> {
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
        let columns = header.split(',').count();
        for (i, line) in lines.enumerate() {
            let at = || format!("{name} line {}", i + 3);
            let cell = line
                .split(',')
                .next()
                .and_then(|c| c.parse::<usize>().ok())
                .ok_or_else(|| format!("{}: no cell index", at()))?;
            if line.split(',').count() != columns {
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

/// The values a map draws: per cell, the metric where the status is `ok` and the
/// value finite, else None (drawn as failed).
pub fn metric_values(
    header: &str,
    rows: &[String],
    metric: &str,
) -> Result<Vec<Option<f64>>, String> {
    let columns: Vec<&str> = header.split(',').collect();
    let col = columns
        .iter()
        .position(|c| *c == metric)
        .ok_or_else(|| format!("no column '{metric}'"))?;
    let status = columns.len() - 1;
    Ok(rows
        .iter()
        .map(|r| {
            let f: Vec<&str> = r.split(',').collect();
            (f.get(status) == Some(&"ok"))
                .then(|| f.get(col).and_then(|v| v.parse::<f64>().ok()))
                .flatten()
                .filter(|v| v.is_finite())
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn smc() -> Config {
        Config::preset("case2-smc").unwrap()
    }

    #[test]
    fn axes_parse_and_space_linearly_with_exact_ends() {
        let a = Axis::parse("controller.k=0.1:0.7:7").unwrap();
        assert_eq!(a.values().first(), Some(&0.1));
        assert_eq!(a.values().last(), Some(&0.7));
        assert_eq!(a.spec(), "controller.k=0.1:0.7:7");
        assert_eq!(Axis::parse("a=3:9:1").unwrap().values(), vec![3.0]);
        for bad in [
            "k",
            "=1:2:3",
            "k=1:2",
            "k=1:2:0",
            "k=1:2:1001",
            "k=x:2:3",
            "k=1:inf:3",
        ] {
            assert!(Axis::parse(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn keys_set_one_element_or_all_and_unknown_keys_get_suggestions() {
        let base = smc();
        let s = Sweep::new(
            &base,
            Axis::parse("controller.k=5:15:3").unwrap(),
            Some(Axis::parse("controller.lambda[3]=2:4:2").unwrap()),
        )
        .unwrap();
        let c = s.config(5).unwrap();
        assert_eq!(c.controller.k, [15.0; N]);
        assert_eq!(c.controller.lambda, [10.0, 10.0, 10.0, 4.0, 10.0]);
        let e =
            Sweep::new(&base, Axis::parse("controller.lamda=1:2:2").unwrap(), None).unwrap_err();
        assert_eq!(e.flag, "--x");
        assert!(e.message.contains("controller.lambda"), "{}", e.message);
        let e = Sweep::new(
            &base,
            Axis::parse("disturbance.enabled=1:2:2").unwrap(),
            None,
        )
        .unwrap_err();
        assert!(e.message.contains("not a numeric"), "{}", e.message);
        let e = Sweep::new(&base, Axis::parse("controller.k[5]=1:2:2").unwrap(), None).unwrap_err();
        assert!(e.message.contains("[4]"), "{}", e.message);
        assert!(numeric_keys(&base).contains(&"plant.payload_kg".to_string()));
    }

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
