//! The run's CSV: its columns, its rows (the `csv` crate writes them), and the sinks
//! that stream a run into a file.

use std::io::Write;
use std::path::Path;

use anyhow::{Context, Result};

use super::write_atomically;
use crate::sim::model::N;
use crate::sim::{Sample, SampleSink};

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
fn row_values(s: &Sample, columns: Columns, mut put: impl FnMut(f64)) {
    let Columns {
        effort,
        feasibility,
        estimates,
        hardware,
        foot,
    } = columns;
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
        if foot {
            put(f64::from(u8::from(
                s.sole != crate::sim::foot::SoleContact::Holds,
            )));
        }
    }
    if estimates {
        s.estimate.iter().for_each(|&x| put(x));
    }
    if hardware {
        match &s.hardware {
            Some(h) => {
                for v in [&h.q_meas, &h.q_dot_est, &h.tau_cmd] {
                    v.iter().for_each(|&x| put(x));
                }
            }
            None => (0..3 * N).for_each(|_| put(f64::NAN)),
        }
    }
}

/// Which optional column groups a CSV has, after the [`csv_header`] ones and in this
/// order.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Columns {
    /// The [`effort_header`] columns (`--effort`).
    pub effort: bool,
    /// The [`FEASIBILITY_HEADER`] columns (`--feasibility`).
    pub feasibility: bool,
    /// The [`estimate_header`] columns (an adaptive run).
    pub estimates: bool,
    /// The [`hardware_header`] columns (a sampled controller's run).
    pub hardware: bool,
    /// With `feasibility`, the `foot_limited` column (1 where the sole limited the
    /// ankle torque: a run with `ground.contact = "foot"`).
    pub foot: bool,
}

impl Columns {
    /// The columns of a run of `config`: the estimates of an adaptive law, the hardware
    /// of a sampled one, `foot_limited` on a foot; `effort` and `feasibility` as asked
    /// (`--effort`, `--feasibility`).
    pub fn for_run(config: &crate::sim::Config, effort: bool, feasibility: bool) -> Self {
        Self {
            effort,
            feasibility,
            estimates: config.controller.kind == crate::sim::ControllerKind::Adaptive,
            hardware: config.controller.is_sampled(),
            foot: config.ground.contact == crate::sim::ground::Contact::Foot,
        }
    }

    /// The names of the columns, in the CSV's order: [`csv_header`], then each group
    /// asked for.
    pub fn header(self) -> Vec<String> {
        let mut header = csv_header();
        if self.effort {
            header.extend(effort_header());
        }
        if self.feasibility {
            header.extend(FEASIBILITY_HEADER.iter().map(|s| s.to_string()));
            if self.foot {
                header.push("foot_limited".into());
            }
        }
        if self.estimates {
            header.extend(estimate_header());
        }
        if self.hardware {
            header.extend(hardware_header());
        }
        header
    }
}

/// A run's columns in memory, one `Vec<f64>` per CSV column in [`Columns::header`]
/// order (`step` as a float, exactly): the values the CSV's rows hold, bit for bit
/// (the CSV writes each in its shortest round-trip form). Keeps one sample in `every`
/// (the first, then every `every`-th).
#[derive(Clone, Debug)]
pub struct ColumnSink {
    columns: Columns,
    values: Vec<Vec<f64>>,
    every: usize,
    seen: usize,
}

impl ColumnSink {
    /// An empty sink for these columns, keeping one sample in `every` (1: all; 0 is
    /// taken as 1).
    pub fn new(columns: Columns, every: usize) -> Self {
        Self {
            columns,
            values: vec![Vec::new(); columns.header().len()],
            every: every.max(1),
            seen: 0,
        }
    }

    /// The column names and their values.
    pub fn into_columns(self) -> (Vec<String>, Vec<Vec<f64>>) {
        (self.columns.header(), self.values)
    }
}

impl SampleSink for ColumnSink {
    fn on_sample(&mut self, s: &Sample) -> std::io::Result<()> {
        let keep = self.seen.is_multiple_of(self.every);
        self.seen += 1;
        if keep {
            let (values, mut k) = (&mut self.values, 0);
            row_values(s, self.columns, |x| {
                values[k].push(x);
                k += 1;
                if k == 1 {
                    values[k].push(s.step as f64);
                    k += 1;
                }
            });
        }
        Ok(())
    }
}

/// Extra columns of a sampled controller's run ([`crate::sim::sampled`]):
/// `q_meas0..4` (the measured angles of the latest control instant, rad),
/// `qdot_est0..4` (the rates the law read there, rad/s) and `tau_cmd0..4` (the law's
/// held command acting now, before the torque limit, N·m); `tau0..4` stays the torque
/// the joints get.
pub fn hardware_header() -> Vec<String> {
    let mut h = Vec::new();
    for prefix in ["q_meas", "qdot_est", "tau_cmd"] {
        h.extend((0..N).map(|i| format!("{prefix}{i}")));
    }
    h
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
    row_values(s, Columns::default(), |x| r.push(x.to_string()));
    r.insert(1, s.step.to_string());
    r
}

/// Writes CSV rows as samples arrive, through the `csv` crate's writer (numbers in
/// Rust's shortest round-trip form, formatted into one reused record): the run's sink for
/// `--csv`. Rows are exactly those of [`csv_bytes_with`].
pub struct CsvSink<W: Write> {
    out: csv::Writer<W>,
    columns: Columns,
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

    /// [`Self::with_all_columns`], then the [`hardware_header`] ones when
    /// `columns.hardware` (a sampled controller's run).
    pub fn with(out: W, columns: Columns) -> std::io::Result<Self> {
        let header = columns.header();
        // every field is a column name or a number: none needs quotes, so the writer
        // need not look for what would
        let mut out = csv::WriterBuilder::new()
            .quote_style(csv::QuoteStyle::Never)
            .from_writer(out);
        out.write_record(&header)?;
        Ok(Self {
            out,
            columns,
            field: String::with_capacity(32),
            record: csv::ByteRecord::new(),
        })
    }

    /// [`Self::with_columns`], then the [`estimate_header`] ones when `estimates` (an
    /// adaptive run).
    pub fn with_all_columns(
        out: W,
        effort: bool,
        feasibility: bool,
        estimates: bool,
    ) -> std::io::Result<Self> {
        Self::with(
            out,
            Columns {
                effort,
                feasibility,
                estimates,
                hardware: false,
                foot: false,
            },
        )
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
        row_values(s, self.columns, |x| {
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
    let columns = Columns {
        estimates,
        hardware: samples.first().is_some_and(|s| s.hardware.is_some()),
        ..Columns::default()
    };
    let mut sink = CsvSink::with(Vec::new(), columns)?;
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
