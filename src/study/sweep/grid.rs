//! The grid of a sweep: one or two axes over numeric fields of the base
//! configuration, the configuration of each cell, and its CSV row.

use crate::error::StudyError;
use std::fmt::Write as _;

use super::columns::{METRICS, Status};
use super::shard::{PartInfo, Shard};
use crate::config_keys::{FieldPath, resolve, to_table, with_fields};
use crate::csv_record;
use gaitlab_sim::{Config, ValidConfig};

pub use super::axis::{Axis, MAX_CELLS, MAX_POINTS, Which};

/// A sweep that cannot be set up, with the flag to blame (`--x`, `--y`).
pub type SweepError = crate::flag_error::FlagError;

/// A grid of configurations: the base one with one or two fields swept.
#[derive(Clone, Debug)]
pub struct Sweep {
    base: toml::Table,
    base_config: Config,
    /// The base validated, when it is valid: each cell's configuration is made from
    /// it ([`ValidConfig::with_config`]), sharing what the swept fields leave alone.
    base_valid: Option<ValidConfig>,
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
            let path = resolve(&table, base, &axis.key)
                .map_err(String::from)
                .map_err(err)?;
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
        let base_valid = base.validated().ok();
        if let Some(v) = &base_valid {
            // built once here, shared by every cell that keeps the gait and dt
            v.reference_table();
        }
        let sweep = Self {
            base_hash: fnv1a(base.to_toml_string().as_bytes()),
            base: table,
            base_config: base.clone(),
            base_valid,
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
            let config = sweep.config(cell).map_err(String::from).map_err(bad)?;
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

    /// The configuration of a cell (not yet validated): the base with the swept fields
    /// set.
    pub fn config(&self, cell: usize) -> Result<Config, StudyError> {
        self.config_text(cell).map_err(StudyError::Config)
    }

    fn config_text(&self, cell: usize) -> Result<Config, String> {
        let (x, y) = self.values(cell);
        let fields = std::iter::once((&self.x.1, x))
            .chain(self.y.as_ref().zip(y).map(|((_, path), y)| (path, y)));
        with_fields(&self.base_config, &self.base, fields)
            .map_err(|e| format!("at {}: {e}", self.describe(cell)))
    }

    /// The configuration of a cell, validated: what `config(cell)?.validated()` gives,
    /// made from the validated base where there is one, so that what the swept fields
    /// leave alone (the model, the gait, the plant, the reference table) is built once
    /// for the whole map.
    pub fn validated(&self, cell: usize) -> Result<ValidConfig, StudyError> {
        self.validated_text(cell).map_err(StudyError::Config)
    }

    fn validated_text(&self, cell: usize) -> Result<ValidConfig, String> {
        let config = self.config(cell)?;
        match &self.base_valid {
            Some(base) => base.with_config(config),
            None => config.validated(),
        }
        .map_err(|e| e.to_string())
    }

    /// The CSV header (no newline).
    pub fn header(&self) -> String {
        let keys = std::iter::once(self.x.0.key.as_str()).chain(self.y().map(|y| y.key.as_str()));
        let columns = std::iter::once("cell")
            .chain(keys)
            .chain(METRICS.iter().map(|(name, _, _)| *name))
            .chain(["status"]);
        csv_record::line(columns)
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
        let mut fields = vec![cell.to_string(), x.to_string()];
        fields.extend(y.map(|y| y.to_string()));
        match metrics {
            Some(m) => fields.extend(m.iter().map(f64::to_string)),
            None => fields.extend(METRICS.iter().map(|_| String::new())),
        }
        fields.push(status.label().to_string());
        csv_record::line(fields)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config_keys::numeric_keys;
    use gaitlab_sim::N;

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
}
