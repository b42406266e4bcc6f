//! Writing what a run produced: CSV rows, a JSON summary, atomically.

use std::io::Write;
use std::path::Path;

use anyhow::{Context, Result};
use serde::Serialize;

use crate::sim::metrics::Metrics;
use crate::sim::model::N;
use crate::sim::{Config, ControllerKind};
use crate::sim::{RunOutput, RunStats, Sample, SampleSink, SimError, StepEnd};

/// The folder a file at `path` lives in ("." for a bare name).
fn parent_dir(path: &Path) -> &Path {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    }
}

/// A temporary file beside `path`, renamed over it by [`AtomicFile::commit`]; dropped
/// uncommitted, it is removed. So a failed or interrupted write never leaves a
/// half-written file nor clobbers the old one (`tempfile::NamedTempFile::persist`):
/// `path` holds the old file or the new one, never a torn one.
///
/// The temporary file is hidden, `.NAME.tmp-XXXXXX` beside `NAME`. A process killed
/// outright (SIGKILL, a power cut) cannot remove it, so one may remain then, whole or
/// partial, beside an intact `NAME`; it is safe to delete. Every error names `path`.
pub struct AtomicFile {
    path: std::path::PathBuf,
    // (declared before `tmp`: closed before the temporary file is removed)
    file: std::io::BufWriter<std::fs::File>,
    // removed when dropped uncommitted
    tmp: tempfile::TempPath,
}

impl AtomicFile {
    /// Starts writing `path`.
    pub fn create(path: &Path) -> Result<Self> {
        if path.is_dir() {
            anyhow::bail!("cannot write {}: it is a folder", path.display());
        }
        if path.file_name().is_none() {
            anyhow::bail!("cannot write {}: it names no file", path.display());
        }
        let dir = parent_dir(path);
        let mut builder = tempfile::Builder::new();
        // the permissions a plain write would give: the replaced file's, or 0666 less
        // the umask for a new one (a temporary file alone would be 0600)
        #[cfg(unix)]
        builder.permissions(std::fs::metadata(path).map_or_else(
            |_| std::os::unix::fs::PermissionsExt::from_mode(0o666),
            |m| m.permissions(),
        ));
        let tmp = builder
            .prefix(&format!(
                ".{}.tmp-",
                path.file_name().unwrap_or_default().to_string_lossy()
            ))
            .tempfile_in(dir)
            .map_err(|e| {
                // the system's reason, without tempfile's "at path <the temporary name>"
                // (a file that was never made)
                let mut why = e.to_string();
                if let Some(at) = why.find(" at path \"") {
                    why.truncate(at);
                }
                anyhow::anyhow!(
                    "cannot write {}: cannot create a file in {}: {why}",
                    path.display(),
                    dir.display()
                )
            })?;
        // the file and its path apart, so that write errors are the system's own
        // (naming `path` in their context), not the temporary file's
        let (file, tmp) = tmp.into_parts();
        Ok(Self {
            path: path.to_path_buf(),
            file: std::io::BufWriter::with_capacity(1 << 16, file),
            tmp,
        })
    }

    /// Flushes, syncs and renames the file over `path`.
    pub fn commit(self) -> Result<()> {
        let Self { path, file, tmp } = self;
        let file = file
            .into_inner()
            .map_err(|e| e.into_error())
            .with_context(|| format!("cannot write {}", path.display()))?;
        file.sync_all()
            .with_context(|| format!("cannot write {}", path.display()))?;
        drop(file);
        tmp.persist(&path)
            .map_err(|e| e.error)
            .with_context(|| format!("cannot move the new file to {}", path.display()))?;
        // the rename itself survives a power cut once the folder is synced (best effort:
        // not every file system can sync a folder)
        if let Ok(dir) = std::fs::File::open(parent_dir(&path)) {
            let _ = dir.sync_all();
        }
        Ok(())
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.file.write(buf)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.file.flush()
    }
}

/// Writes `bytes` to `path` atomically (see [`AtomicFile`]).
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut f = AtomicFile::create(path)?;
    f.write_all(bytes)
        .with_context(|| format!("cannot write {}", path.display()))?;
    f.commit()
}

/// The CSV header: `t, step, q0..q4, qdes0..qdes4, qdot0..qdot4, e0..e4, tau0..tau4,
/// dist0..dist4, s0..s4, hip_x, hip_y, swing_x, swing_y, stance_x`.
pub fn csv_header() -> Vec<String> {
    let mut h = vec!["t".to_string(), "step".to_string()];
    for prefix in ["q", "qdes", "qdot", "e", "tau", "dist", "s"] {
        h.extend((0..N).map(|i| format!("{prefix}{i}")));
    }
    h.extend(
        ["hip_x", "hip_y", "swing_x", "swing_y", "stance_x"]
            .iter()
            .map(|s| s.to_string()),
    );
    h
}

/// The values of one CSV row, in [`csv_header`] order (then the effort columns).
fn row_values(
    s: &Sample,
    effort: bool,
    feasibility: bool,
    estimates: bool,
    mut put: impl FnMut(f64),
) {
    put(s.t_s);
    for v in [
        &s.q,
        &s.q_des,
        &s.q_dot,
        &s.error,
        &s.tau,
        &s.disturbance,
        &s.sliding_surface,
    ] {
        v.iter().for_each(|&x| put(x));
    }
    for x in [
        s.hip_world[0],
        s.hip_world[1],
        s.swing_tip_world[0],
        s.swing_tip_world[1],
        s.stance_x_m,
    ] {
        put(x);
    }
    if effort {
        (0..N).for_each(|i| put(s.tau[i] * s.q_dot[i]));
        (0..N).for_each(|i| put(s.saturated[i] as u8 as f64));
        (0..N).for_each(|i| put(s.friction[i]));
    }
    if feasibility {
        let g = s.ground_reaction();
        for x in [g.force_n[0], g.force_n[1], g.friction_ratio(), g.cop_x_m] {
            put(x);
        }
    }
    if estimates {
        s.estimate.iter().for_each(|&x| put(x));
    }
}

/// Extra columns of an adaptive run: the estimate p̂ of each link parameter,
/// `phat_stance_shank_mass` (kg), `phat_stance_shank_first_moment` (kg·m),
/// `phat_stance_shank_inertia` (kg·m², about the link's lower end), … for the five
/// links in θ order, by the legs' current roles ([`crate::sim::regressor`]).
pub fn estimate_header() -> Vec<String> {
    (0..crate::sim::regressor::NUM_PARAMS)
        .map(|m| format!("phat_{}", crate::sim::regressor::parameter_name(m)))
        .collect()
}

/// One CSV row of a sample, full double precision (shortest round-trip form).
pub fn csv_row(s: &Sample) -> Vec<String> {
    let mut r = Vec::with_capacity(2 + 8 * N);
    row_values(s, false, false, false, |x| r.push(x.to_string()));
    r.insert(1, s.step.to_string());
    r
}

/// Writes CSV rows as samples arrive, through the `csv` crate's writer (numbers in
/// Rust's shortest round-trip form, formatted into one reused record): the run's sink for
/// `--csv`. Rows are exactly those of [`csv_bytes_with`].
pub struct CsvSink<W: Write> {
    out: csv::Writer<W>,
    effort: bool,
    feasibility: bool,
    estimates: bool,
    field: String,
    record: csv::ByteRecord,
}

impl<W: Write> CsvSink<W> {
    /// Writes the header to `out`.
    pub fn new(out: W, effort: bool) -> std::io::Result<Self> {
        Self::with_columns(out, effort, false)
    }

    /// Writes the header to `out`: the [`csv_header`] columns, then the
    /// [`effort_header`] ones when `effort`, then the [`FEASIBILITY_HEADER`] ones when
    /// `feasibility`.
    pub fn with_columns(out: W, effort: bool, feasibility: bool) -> std::io::Result<Self> {
        Self::with_all_columns(out, effort, feasibility, false)
    }

    /// [`Self::with_columns`], then the [`estimate_header`] ones when `estimates` (an
    /// adaptive run).
    pub fn with_all_columns(
        out: W,
        effort: bool,
        feasibility: bool,
        estimates: bool,
    ) -> std::io::Result<Self> {
        let mut header = csv_header();
        if effort {
            header.extend(effort_header());
        }
        if feasibility {
            header.extend(FEASIBILITY_HEADER.iter().map(|s| s.to_string()));
        }
        if estimates {
            header.extend(estimate_header());
        }
        // every field is a column name or a number: none needs quotes, so the writer
        // need not look for what would
        let mut out = csv::WriterBuilder::new()
            .quote_style(csv::QuoteStyle::Never)
            .from_writer(out);
        out.write_record(&header)?;
        Ok(Self {
            out,
            effort,
            feasibility,
            estimates,
            field: String::with_capacity(32),
            record: csv::ByteRecord::new(),
        })
    }

    /// The writer, flushed.
    pub fn finish(mut self) -> std::io::Result<W> {
        self.out.flush()?;
        self.out.into_inner().map_err(|e| e.into_error())
    }
}

impl<W: Write> SampleSink for CsvSink<W> {
    fn on_sample(&mut self, s: &Sample) -> std::io::Result<()> {
        use std::fmt::Write as _;
        let (record, field) = (&mut self.record, &mut self.field);
        record.clear();
        let mut k = 0;
        row_values(s, self.effort, self.feasibility, self.estimates, |x| {
            field.clear();
            let _ = write!(field, "{x}");
            record.push_field(field.as_bytes());
            if k == 0 {
                field.clear();
                let _ = write!(field, "{}", s.step);
                record.push_field(field.as_bytes());
            }
            k += 1;
        });
        Ok(self.out.write_byte_record(record)?)
    }
}

/// The whole CSV as bytes.
pub fn csv_bytes(samples: &[Sample]) -> Result<Vec<u8>> {
    csv_bytes_with(samples, false)
}

/// Extra columns of `--feasibility` ([`crate::sim::feasibility`]): the ground's force on
/// the stance foot (N, x forward, y up), |F_x| / F_y (inf where the foot does not push),
/// and the centre of pressure (m from the stance ankle, positive forward).
pub const FEASIBILITY_HEADER: [&str; 4] = ["grf_x", "grf_y", "friction_ratio", "cop_x"];

/// Extra columns of `--effort`: power τᵢ q̇ᵢ (W), saturation flags (0/1), friction (N·m).
pub fn effort_header() -> Vec<String> {
    let mut h = Vec::new();
    for prefix in ["pow", "sat", "fric"] {
        h.extend((0..N).map(|i| format!("{prefix}{i}")));
    }
    h
}

/// The CSV as bytes; with `effort`, the [`effort_header`] columns follow `stance_x`.
pub fn csv_bytes_with(samples: &[Sample], effort: bool) -> Result<Vec<u8>> {
    let mut sink = CsvSink::new(Vec::new(), effort)?;
    for s in samples {
        sink.on_sample(s)?;
    }
    Ok(sink.finish()?)
}

/// Writes the CSV of a run to `path`, atomically.
pub fn write_csv(path: &Path, samples: &[Sample]) -> Result<()> {
    write_csv_with(path, samples, false)
}

/// Writes the CSV of a run to `path`, atomically, with the estimate columns of an
/// adaptive run when `estimates` ([`estimate_header`]).
pub fn write_run_csv(path: &Path, samples: &[Sample], estimates: bool) -> Result<()> {
    let mut sink = CsvSink::with_all_columns(Vec::new(), false, false, estimates)?;
    for s in samples {
        sink.on_sample(s)?;
    }
    write_atomically(path, &sink.finish()?)
        .with_context(|| format!("writing CSV {}", path.display()))
}

/// Writes the CSV, with the effort columns when `effort`.
pub fn write_csv_with(path: &Path, samples: &[Sample], effort: bool) -> Result<()> {
    write_atomically(path, &csv_bytes_with(samples, effort)?)
        .with_context(|| format!("writing CSV {}", path.display()))
}

/// The JSON summary of a run.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    /// "completed", or the reason the run stopped.
    pub outcome: String,
    /// True when every requested step was walked.
    pub completed: bool,
    /// RK4 step used, s.
    pub dt_s: f64,
    /// Steps requested.
    pub steps: usize,
    /// Simulated time covered, s.
    pub duration_s: f64,
    /// Per-joint metrics (tracking and effort) over every sample.
    pub metrics: Metrics,
    /// The state at the end of each completed step.
    pub step_ends: Vec<StepEnd>,
    /// Total mechanical energy at the first and last samples, J.
    pub energy_start_j: f64,
    /// See `energy_start_j`.
    pub energy_end_j: f64,
    /// World x of the hip at the first and last samples, m.
    pub hip_x_start_m: f64,
    /// See `hip_x_start_m`.
    pub hip_x_end_m: f64,
    /// Joint order of every per-joint array.
    pub joints: [&'static str; N],
    /// Whether a real foot would hold the run (with `--feasibility`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub feasibility: Option<FeasibilityReport>,
    /// What the measured gait asks of the pinned-foot model (runs of a measured gait
    /// only; [`crate::sim::gait_check`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gait: Option<crate::sim::gait_check::GaitCheck>,
    /// What the adaptive law learnt: initial, final and true value of every estimate
    /// (adaptive runs only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub adaptive: Option<crate::sim::estimates::EstimateReport>,
    /// The parameters used.
    pub config: Config,
}

/// The feasibility part of a summary: how often, and how badly, a flat foot on that
/// ground would lift, slip or tip ([`crate::sim::feasibility`]).
#[derive(Clone, Debug, Serialize)]
pub struct FeasibilityReport {
    /// Fraction of the samples in which the foot would lift (F_y ≤ 0).
    pub lift_fraction: f64,
    /// ... slip (|F_x| > μ F_y).
    pub slip_fraction: f64,
    /// ... tip (the CoP outside the sole).
    pub tip_fraction: f64,
    /// ... do any of the three.
    pub infeasible_fraction: f64,
    /// The counts and the worst cases with their times.
    #[serde(flatten)]
    pub summary: crate::sim::FeasibilitySummary,
    /// The foot and ground judged against.
    pub params: crate::sim::FeasibilityParams,
}

impl FeasibilityReport {
    /// The report of accumulated statistics.
    pub fn from_stats(stats: &RunStats) -> Self {
        let [
            lift_fraction,
            slip_fraction,
            tip_fraction,
            infeasible_fraction,
        ] = stats.feasibility.fractions();
        Self {
            lift_fraction,
            slip_fraction,
            tip_fraction,
            infeasible_fraction,
            summary: stats.feasibility,
            params: stats.feasibility_params,
        }
    }
}

impl Summary {
    /// Builds the summary of a run kept in memory.
    pub fn new(config: &Config, out: &RunOutput) -> Self {
        let mut stats = RunStats::default();
        for s in &out.samples {
            let _ = stats.on_sample(s);
        }
        stats.step_ends = out.step_ends.clone();
        Self::from_stats(config, &stats, out.error.as_ref(), out.dt_s)
    }

    /// Builds the summary of a streamed run from its statistics.
    pub fn from_stats(
        config: &Config,
        stats: &RunStats,
        error: Option<&SimError>,
        dt_s: f64,
    ) -> Self {
        let (first, last) = (stats.first.as_ref(), stats.last.as_ref());
        Self {
            outcome: error
                .map(|e| e.to_string())
                .unwrap_or_else(|| "completed".into()),
            completed: error.is_none(),
            dt_s,
            steps: config.simulation.steps,
            duration_s: last.map(|s| s.t_s).unwrap_or(0.0),
            metrics: stats.metrics.metrics(),
            step_ends: stats.step_ends.clone(),
            energy_start_j: first.map(|s| s.energy_j).unwrap_or(f64::NAN),
            energy_end_j: last.map(|s| s.energy_j).unwrap_or(f64::NAN),
            hip_x_start_m: first.map(|s| s.hip_world[0]).unwrap_or(f64::NAN),
            hip_x_end_m: last.map(|s| s.hip_world[0]).unwrap_or(f64::NAN),
            joints: crate::sim::JOINT_NAMES,
            feasibility: None,
            gait: crate::sim::gait_check::GaitCheck::of_measured(config),
            adaptive: match (first, last) {
                (Some(a), Some(b)) if config.controller.kind == ControllerKind::Adaptive => {
                    crate::sim::estimates::EstimateReport::new(config, a, b).ok()
                }
                _ => None,
            },
            config: config.clone(),
        }
    }

    /// Pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a summary always serializes")
    }
}

/// Runs a validated configuration, streaming its CSV to `csv` (atomically, if given)
/// while the summary's statistics accumulate: memory stays constant whatever the
/// run's length. Returns the statistics and how the run ended.
pub fn run_to_files(
    valid: &crate::sim::ValidConfig,
    csv: Option<&Path>,
    effort: bool,
) -> Result<(RunStats, crate::sim::RunEnd)> {
    run_to_files_with(valid, csv, effort, false)
}

/// [`run_to_files`], with the feasibility columns in the CSV when `feasibility`.
pub fn run_to_files_with(
    valid: &crate::sim::ValidConfig,
    csv: Option<&Path>,
    effort: bool,
    feasibility: bool,
) -> Result<(RunStats, crate::sim::RunEnd)> {
    let mut stats = RunStats::judging(valid.config().feasibility);
    match csv {
        Some(path) => {
            let file = AtomicFile::create(path)?;
            let mut sink = (
                CsvSink::with_all_columns(
                    file,
                    effort,
                    feasibility,
                    valid.config().controller.kind == ControllerKind::Adaptive,
                )?,
                &mut stats,
            );
            let end = crate::sim::run_streaming(valid, &mut sink)
                .with_context(|| format!("writing CSV {}", path.display()))?;
            let (csv_sink, _) = sink;
            csv_sink
                .finish()
                .with_context(|| format!("writing CSV {}", path.display()))?
                .commit()
                .with_context(|| format!("writing CSV {}", path.display()))?;
            Ok((stats, end))
        }
        None => {
            let end = crate::sim::run_streaming(valid, &mut stats)?;
            Ok((stats, end))
        }
    }
}
