//! Run history: each reset or parameter change closes the current run (its
//! configuration, metrics and a decimated trace) into a list; any two entries can be
//! held against each other (an A/B overlay, their parameter diff and metric deltas),
//! restored or re-run, and the list saved to and loaded from a folder (a preset TOML
//! and a CSV per run, plus `index.csv`), so an afternoon of tuning can be handed on.

use std::collections::VecDeque;
use std::path::Path;

use anyhow::{Context, Result, bail};

use crate::sim::{Config, MetricsAccumulator, N, Sample};

/// Entries kept (the oldest is dropped beyond).
pub const MAX_ENTRIES: usize = 50;
/// The trace keeps a point every this many seconds.
pub const TRACE_EVERY_S: f64 = 0.02;
/// Most trace points per entry (120 s at 20 ms).
pub const TRACE_MAX: usize = 6000;
/// Runs shorter than this are not kept (a slider drag makes many).
pub const MIN_DURATION_S: f64 = 0.5;

/// An entry's metrics: name, unit.
pub const METRICS: [(&str, &str); 11] = [
    ("rms_e0", "deg"),
    ("rms_e1", "deg"),
    ("rms_e2", "deg"),
    ("rms_e3", "deg"),
    ("rms_e4", "deg"),
    ("rms_e", "deg"),
    ("max_abs_e", "deg"),
    ("rms_tau", "N·m"),
    ("chatter", "N·m/s"),
    ("peak_power", "W"),
    ("energy", "J"),
];

/// One point of an entry's trace.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TracePoint {
    /// Time since the entry's start, s.
    pub t_s: f64,
    /// Tracking error per joint, rad.
    pub error: [f64; N],
    /// Torque per joint, N·m.
    pub tau: [f64; N],
}

/// The run being recorded: since the last reset or parameter change.
#[derive(Clone, Debug)]
pub struct Segment {
    /// The configuration the simulation applied.
    pub config: Config,
    /// Its metrics so far (what the live table shows).
    pub metrics: MetricsAccumulator,
    /// The compared runs' metrics so far.
    pub tracks: Vec<MetricsAccumulator>,
    trace: Vec<TracePoint>,
    first_t_s: Option<f64>,
    last_t_s: f64,
}

impl Segment {
    /// An empty segment of `config` with `tracks` compared runs.
    pub fn new(config: Config, tracks: usize) -> Self {
        Self {
            config,
            metrics: MetricsAccumulator::live(),
            tracks: vec![MetricsAccumulator::live(); tracks],
            trace: Vec::new(),
            first_t_s: None,
            last_t_s: f64::NEG_INFINITY,
        }
    }

    /// Adds a sample of the main run.
    pub fn add(&mut self, s: &Sample) {
        self.metrics.add(s);
        let t0 = *self.first_t_s.get_or_insert(s.t_s);
        if s.t_s - self.last_t_s >= TRACE_EVERY_S - 1e-9 && self.trace.len() < TRACE_MAX {
            self.trace.push(TracePoint {
                t_s: s.t_s - t0,
                error: s.error,
                tau: s.tau,
            });
            self.last_t_s = s.t_s;
        }
    }

    /// Seconds recorded.
    pub fn duration_s(&self) -> f64 {
        self.trace.last().map_or(0.0, |p| p.t_s)
    }

    /// The entry this segment makes, if it is long enough to keep.
    pub fn close(self, id: u64) -> Option<Entry> {
        if self.duration_s() < MIN_DURATION_S {
            return None;
        }
        let m = &self.metrics;
        let rms = m.rms_error_rad().map(f64::to_degrees);
        let mut metrics = [0.0; METRICS.len()];
        metrics[..N].copy_from_slice(&rms);
        metrics[N] = rms.iter().sum();
        metrics[N + 1] = m
            .max_abs_error_rad()
            .iter()
            .fold(0.0f64, |a, b| a.max(*b))
            .to_degrees();
        metrics[N + 2] = m.rms_torque_total_nm();
        metrics[N + 3] = m.chattering_total_nm_per_s();
        metrics[N + 4] = m.peak_power_w();
        metrics[N + 5] = m.energy_j();
        Some(Entry {
            id,
            label: label_for(&self.config),
            duration_s: self.duration_s(),
            config: self.config,
            metrics,
            trace: self.trace,
        })
    }
}

/// A closed run.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    /// Its number, from 1.
    pub id: u64,
    /// What it was: controller and gains.
    pub label: String,
    /// The configuration.
    pub config: Config,
    /// Seconds it ran.
    pub duration_s: f64,
    /// [`METRICS`] values.
    pub metrics: [f64; METRICS.len()],
    /// Decimated trace.
    pub trace: Vec<TracePoint>,
}

/// `SMC boundary layer · k 20 · λ 10 · φ 1 · dist 10 N·m`: the controller and what
/// one tunes, short.
pub fn label_for(c: &Config) -> String {
    use crate::sim::ControllerKind as K;
    let g = &c.controller;
    let same = |v: &[f64; N]| v.iter().all(|x| *x == v[0]);
    let show = |name: &str, v: &[f64; N]| {
        if same(v) {
            format!("{name} {}", v[0])
        } else {
            format!("{name} {:?}", v)
        }
    };
    let mut parts = vec![g.kind.label().to_string()];
    match g.kind {
        K::Ctc => {
            parts.push(show("Kp", &g.kp));
            parts.push(show("Kd", &g.kd));
        }
        K::SmcSign => {
            parts.push(show("k", &g.k));
            parts.push(show("λ", &g.lambda));
        }
        K::SmcBoundaryLayer => {
            parts.push(show("k", &g.k));
            parts.push(show("λ", &g.lambda));
            parts.push(show("φ", &g.phi));
        }
        K::Adaptive => {
            parts.push(show("Λ", &g.lambda));
            parts.push(show("K_D", &g.damping));
            parts.push(format!("γ {}", g.adaptation_gain[0]));
        }
    }
    if c.disturbance.enabled {
        parts.push(format!("dist {} N·m", c.disturbance.amplitude_nm));
    }
    if c.plant.payload_kg != 0.0 {
        parts.push(format!("pack {} kg", c.plant.payload_kg));
    }
    parts.join(" · ")
}

/// The closed runs, newest last.
#[derive(Clone, Debug, Default)]
pub struct History {
    entries: VecDeque<Entry>,
    next_id: u64,
}

impl History {
    /// The next entry's number.
    pub fn next_id(&mut self) -> u64 {
        self.next_id += 1;
        self.next_id
    }

    /// Keeps `entry`, dropping the oldest beyond [`MAX_ENTRIES`].
    pub fn push(&mut self, entry: Entry) {
        self.next_id = self.next_id.max(entry.id);
        self.entries.push_back(entry);
        while self.entries.len() > MAX_ENTRIES {
            self.entries.pop_front();
        }
    }

    /// The entries, oldest first.
    pub fn entries(&self) -> impl DoubleEndedIterator<Item = &Entry> {
        self.entries.iter()
    }

    /// Number of entries.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Whether it is empty.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// The entry numbered `id`.
    pub fn get(&self, id: u64) -> Option<&Entry> {
        self.entries.iter().find(|e| e.id == id)
    }

    /// Forgets every entry.
    pub fn clear(&mut self) {
        self.entries.clear();
    }
}

/// The preset keys whose values differ between `a` and `b`: key, a's value, b's.
pub fn config_diff(a: &Config, b: &Config) -> Vec<(String, String, String)> {
    let (fa, fb) = (flatten(a), flatten(b));
    let mut out = Vec::new();
    for (k, va) in &fa {
        let vb = fb.iter().find(|(kb, _)| kb == k).map(|(_, v)| v.clone());
        if vb.as_ref() != Some(va) {
            out.push((k.clone(), va.clone(), vb.unwrap_or_else(|| "-".into())));
        }
    }
    out
}

/// Every leaf of the configuration as `table.key` = value text, in file order.
fn flatten(c: &Config) -> Vec<(String, String)> {
    let table: toml::Table = toml::from_str(&c.to_toml_string()).expect("a Config serializes");
    crate::config_keys::leaves(&table)
        .into_iter()
        .map(|(k, v)| (k, v.to_string()))
        .collect()
}

const INDEX: &str = "index.csv";

/// Writes the entries into `dir` (created if missing): `run-<id>.toml` (the preset),
/// `run-<id>.csv` (the trace: t, e0..e4 in rad, tau0..tau4 in N·m) and `index.csv`
/// (id, label, duration, the metrics), each atomically.
pub fn save_dir<'a>(dir: &Path, entries: impl IntoIterator<Item = &'a Entry>) -> Result<usize> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let mut index = csv::Writer::from_writer(Vec::new());
    let mut header = vec!["id".to_string(), "label".into(), "duration_s".into()];
    header.extend(METRICS.iter().map(|(n, _)| n.to_string()));
    index.write_record(&header)?;
    let mut n = 0;
    for e in entries {
        let stem = format!("run-{}", e.id);
        let mut toml = format!("# gaitlab run history #{}: {}\n", e.id, e.label);
        toml.push_str(&e.config.to_toml_string());
        crate::export::write_atomically(&dir.join(format!("{stem}.toml")), toml.as_bytes())?;
        let mut trace = csv::Writer::from_writer(Vec::new());
        let mut h = vec!["t".to_string()];
        h.extend((0..N).map(|i| format!("e{i}")));
        h.extend((0..N).map(|i| format!("tau{i}")));
        trace.write_record(&h)?;
        for p in &e.trace {
            let mut row = vec![p.t_s.to_string()];
            row.extend(p.error.iter().map(|x| x.to_string()));
            row.extend(p.tau.iter().map(|x| x.to_string()));
            trace.write_record(&row)?;
        }
        let bytes = trace.into_inner().map_err(|e| anyhow::anyhow!("{e}"))?;
        crate::export::write_atomically(&dir.join(format!("{stem}.csv")), &bytes)?;
        let mut row = vec![e.id.to_string(), e.label.clone(), e.duration_s.to_string()];
        row.extend(e.metrics.iter().map(|x| x.to_string()));
        index.write_record(&row)?;
        n += 1;
    }
    let bytes = index.into_inner().map_err(|e| anyhow::anyhow!("{e}"))?;
    crate::export::write_atomically(&dir.join(INDEX), &bytes)?;
    Ok(n)
}

/// Reads a folder [`save_dir`] wrote (the configurations are validated like any
/// preset file).
pub fn load_dir(dir: &Path) -> Result<Vec<Entry>> {
    let index_path = dir.join(INDEX);
    let index = std::fs::read(&index_path).with_context(|| {
        format!(
            "reading {} (is this a saved history?)",
            index_path.display()
        )
    })?;
    let mut reader = csv::Reader::from_reader(index.as_slice());
    let mut out = Vec::new();
    for (row, rec) in reader.records().enumerate() {
        let rec = rec.with_context(|| format!("{}: row {}", index_path.display(), row + 2))?;
        if rec.len() != 3 + METRICS.len() {
            bail!(
                "{}: row {} has {} columns, expected {}",
                index_path.display(),
                row + 2,
                rec.len(),
                3 + METRICS.len()
            );
        }
        let num = |i: usize| -> Result<f64> {
            rec[i].parse::<f64>().with_context(|| {
                format!(
                    "{}: row {}, column {}",
                    index_path.display(),
                    row + 2,
                    i + 1
                )
            })
        };
        let id: u64 = rec[0]
            .parse()
            .with_context(|| format!("{}: row {}: id", index_path.display(), row + 2))?;
        let stem = format!("run-{id}");
        let toml_path = dir.join(format!("{stem}.toml"));
        let src = std::fs::read(&toml_path)
            .with_context(|| format!("reading {}", toml_path.display()))?;
        let config = Config::from_toml_bytes(&src)
            .map_err(|e| anyhow::anyhow!("{}: {e}", toml_path.display()))?;
        let csv_path = dir.join(format!("{stem}.csv"));
        let bytes =
            std::fs::read(&csv_path).with_context(|| format!("reading {}", csv_path.display()))?;
        let mut trace = Vec::new();
        for (k, r) in csv::Reader::from_reader(bytes.as_slice())
            .records()
            .enumerate()
        {
            let r = r.with_context(|| format!("{}: row {}", csv_path.display(), k + 2))?;
            let v: Vec<f64> = r
                .iter()
                .map(|x| x.parse::<f64>())
                .collect::<Result<_, _>>()
                .with_context(|| format!("{}: row {}", csv_path.display(), k + 2))?;
            if v.len() != 1 + 2 * N || trace.len() >= TRACE_MAX {
                bail!("{}: row {}: not a history trace", csv_path.display(), k + 2);
            }
            trace.push(TracePoint {
                t_s: v[0],
                error: std::array::from_fn(|i| v[1 + i]),
                tau: std::array::from_fn(|i| v[1 + N + i]),
            });
        }
        let mut metrics = [0.0; METRICS.len()];
        for (i, m) in metrics.iter_mut().enumerate() {
            *m = num(3 + i)?;
        }
        out.push(Entry {
            id,
            label: rec[1].to_string(),
            config,
            duration_s: num(2)?,
            metrics,
            trace,
        });
        if out.len() > MAX_ENTRIES {
            bail!("{}: more than {MAX_ENTRIES} runs", index_path.display());
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn segment_of(config: Config, seconds: f64) -> Segment {
        let out = crate::sim::run(&Config {
            simulation: crate::sim::SimParams {
                steps: seconds.ceil() as usize,
                ..config.simulation
            },
            ..config.clone()
        })
        .unwrap();
        let mut seg = Segment::new(config.clone(), 0);
        for s in out.samples.iter().filter(|s| s.t_s <= seconds + 1e-9) {
            seg.add(s);
        }
        seg
    }

    /// A closed run holds the metrics a batch run of the same samples gives, a trace
    /// every 20 ms, and its label; a too-short one is not kept.
    #[test]
    fn a_closed_run_holds_its_metrics_and_trace() {
        let c = Config::preset("case2-smc").unwrap();
        let seg = segment_of(c.clone(), 1.0);
        let e = seg.clone().close(7).unwrap();
        let batch = crate::sim::run(&c).unwrap().metrics();
        for i in 0..N {
            assert!((e.metrics[i] - batch.rms_error_rad[i].to_degrees()).abs() < 1e-12);
        }
        assert!((e.metrics[N] - e.metrics[..N].iter().sum::<f64>()).abs() < 1e-12);
        assert_eq!(e.trace.len(), 51);
        assert!((e.duration_s - 1.0).abs() < 1e-9);
        assert_eq!(
            e.label,
            "SMC boundary layer · k 20 · λ 10 · φ 1 · dist 10 N·m"
        );
        assert!(segment_of(c, 0.3).close(8).is_none());
        let mut h = History::default();
        for _ in 0..MAX_ENTRIES + 3 {
            let id = h.next_id();
            h.push(Entry { id, ..e.clone() });
        }
        assert_eq!(h.len(), MAX_ENTRIES);
        assert_eq!(h.entries().next().unwrap().id, 4);
    }

    /// The diff names exactly the keys that differ, with both values.
    #[test]
    fn the_diff_names_the_keys_that_differ() {
        let a = Config::preset("case2-smc").unwrap();
        let mut b = a.clone();
        b.controller.phi[3] = 2.5;
        b.disturbance.amplitude_nm = 12.0;
        let d = config_diff(&a, &b);
        assert_eq!(d.len(), 2, "{d:?}");
        assert_eq!(d[0].0, "controller.phi");
        assert!(d[0].2.contains("2.5"));
        assert_eq!(
            d[1],
            (
                "disturbance.amplitude_nm".into(),
                "10.0".into(),
                "12.0".into()
            )
        );
        assert!(config_diff(&a, &a).is_empty());
    }

    /// Saved and loaded, the entries come back equal; a broken folder is refused with
    /// the file and the row.
    #[test]
    fn a_saved_history_loads_back_equal() {
        let dir = tempfile::tempdir().unwrap();
        let a = segment_of(Config::preset("case2-smc").unwrap(), 1.0)
            .close(1)
            .unwrap();
        let b = segment_of(Config::preset("case1").unwrap(), 0.6)
            .close(2)
            .unwrap();
        assert_eq!(save_dir(dir.path(), [&a, &b]).unwrap(), 2);
        let back = load_dir(dir.path()).unwrap();
        assert_eq!(back, vec![a, b]);
        std::fs::write(dir.path().join("run-2.csv"), "t,e0\n0.0,x\n").unwrap();
        let e = format!("{:#}", load_dir(dir.path()).unwrap_err());
        assert!(e.contains("run-2.csv") && e.contains("row 2"), "{e}");
        let e = format!("{:#}", load_dir(&dir.path().join("nothing")).unwrap_err());
        assert!(e.contains("index.csv"), "{e}");
    }
}
