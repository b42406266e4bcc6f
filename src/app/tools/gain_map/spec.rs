//! The Gain map's form: the axes, steps and metric ([`MapSpec`]), checked into a
//! sweep.

use crate::app::error::{AppError, AppResult};
use crate::sim::Config;
use crate::sweep::{self, Axis, Sweep};

/// Most cells of a map in the app (a 100 × 100 grid): a bigger one is not readable
/// on a screen; `gaitlab sweep` runs up to [`sweep::MAX_CELLS`].
pub const MAX_MAP_CELLS: usize = 10_000;
/// Most steps a cell may walk in the app.
pub const MAX_MAP_STEPS: usize = 10_000;

/// One axis of the form: a key and `FROM:TO:N`.
#[derive(Clone, Debug, PartialEq)]
pub struct AxisSpec {
    /// The key, e.g. `controller.k`.
    pub key: String,
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Points.
    pub n: usize,
}

impl AxisSpec {
    /// `key` from a quarter to twice its value on `base` (its first element for an
    /// array; 0 to 1 where the value is 0 or the key unknown), 8 points.
    pub fn around(base: &Config, key: &str) -> Self {
        let table = crate::config_keys::to_table(base);
        let v = crate::config_keys::resolve(&table, base, key)
            .map(|p| p.values(&table))
            .ok()
            .and_then(|v| v.first().copied())
            .unwrap_or(0.0);
        let (from, to) = if v != 0.0 {
            (v / 4.0, v * 2.0)
        } else {
            (0.0, 1.0)
        };
        Self {
            key: key.into(),
            from,
            to,
            n: 8,
        }
    }

    fn axis(&self) -> Axis {
        Axis {
            key: self.key.clone(),
            from: self.from,
            to: self.to,
            n: self.n,
        }
    }
}

/// What the Gain map window asks for.
#[derive(Clone, Debug, PartialEq)]
pub struct MapSpec {
    /// The x axis.
    pub x: AxisSpec,
    /// Whether the y axis is swept (a 2-D map).
    pub use_y: bool,
    /// The y axis.
    pub y: AxisSpec,
    /// Steps each cell walks.
    pub steps: usize,
    /// The metric the map is coloured by (a [`METRICS`] name).
    pub metric: String,
}

impl Default for MapSpec {
    fn default() -> Self {
        Self {
            x: AxisSpec {
                key: "controller.k".into(),
                from: 5.0,
                to: 40.0,
                n: 8,
            },
            use_y: true,
            y: AxisSpec {
                key: "controller.phi".into(),
                from: 0.2,
                to: 3.0,
                n: 8,
            },
            steps: 1,
            metric: sweep::DEFAULT_METRIC.into(),
        }
    }
}

impl MapSpec {
    /// The default form on `base`: two gains its law reads
    /// ([`crate::sim::ControllerKind::gains`]), so that the map is not flat: K_p × K_d
    /// for CTC, k × λ for SMC with sign(), k × φ with the boundary layer (the
    /// [`Default`] form, the paper's case 2), K_D × Γ for the adaptive law.
    pub fn new(base: &Config) -> Self {
        use crate::sim::ControllerKind;
        let (x, y) = match base.controller.kind {
            ControllerKind::Ctc => ("controller.kp", "controller.kd"),
            ControllerKind::SmcSign => ("controller.k", "controller.lambda"),
            ControllerKind::SmcBoundaryLayer => return Self::default(),
            ControllerKind::Adaptive => ("controller.damping", "controller.adaptation_gain"),
        };
        Self {
            x: AxisSpec::around(base, x),
            y: AxisSpec::around(base, y),
            ..Self::default()
        }
    }

    /// Why a swept key changes nothing on `base` (a gain its law does not read), one
    /// line per such key.
    pub fn unused_keys(&self, base: &Config) -> Vec<String> {
        let y = self.use_y.then_some(&self.y.key);
        [Some(&self.x.key), y]
            .into_iter()
            .flatten()
            .filter_map(|k| crate::config_keys::unused_gain(base, k))
            .collect()
    }

    /// The grid on `base` (its steps replaced by [`MapSpec::steps`]), checked by
    /// [`Sweep::new`] (keys, whole-number fields, corner cells valid, at most
    /// [`sweep::MAX_POINTS`] points an axis) and refused above [`MAX_MAP_CELLS`].
    pub fn sweep(&self, base: &Config) -> AppResult<Sweep> {
        if !(1..=MAX_MAP_STEPS).contains(&self.steps) {
            return Err(AppError::field(
                "steps per cell",
                format!("must be from 1 to {MAX_MAP_STEPS}"),
            ));
        }
        for (name, a) in [("x", &self.x), ("y", &self.y)] {
            if name == "y" && !self.use_y {
                continue;
            }
            if !(1..=sweep::MAX_POINTS).contains(&a.n) {
                return Err(AppError::field(
                    format!("{name} axis"),
                    format!("N must be from 1 to {}", sweep::MAX_POINTS),
                ));
            }
            if !a.from.is_finite() || !a.to.is_finite() {
                return Err(AppError::field(
                    format!("{name} axis"),
                    "FROM and TO must be finite numbers",
                ));
            }
        }
        let cells = self.x.n * if self.use_y { self.y.n } else { 1 };
        if cells > MAX_MAP_CELLS {
            return Err(AppError::field(
                "map",
                format!(
                    "{cells} cells are too many for the app (at most {MAX_MAP_CELLS}); run bigger maps with gaitlab sweep"
                ),
            ));
        }
        if sweep::metric_unit(&self.metric).is_none() {
            return Err(AppError::field(
                "metric",
                format!("unknown metric '{}'", self.metric),
            ));
        }
        let mut base = base.clone();
        base.simulation.steps = self.steps;
        Sweep::new(&base, self.x.axis(), self.use_y.then(|| self.y.axis())).map_err(|e| {
            let axis = match e.flag {
                "--x" => "x axis",
                "--y" => "y axis",
                _ => "x and y axes",
            };
            AppError::field(axis, e.message)
        })
    }
}
