//! `sweep`: a gain map's CSV, whole or one part (`--shard K/N`), and the merge of parts,
//! the text `gaitlab sweep` and `gaitlab sweep merge` write.

use gaitlab_study::sweep::{self, Axis, Shard, Sweep};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

use crate::errors::config_error;
use crate::interrupt::detached;

/// The map a call names: the configuration as `run` takes it, the axes as the CLI's
/// `--x` / `--y` (`KEY=FROM:TO:N`).
fn plan(
    config: Option<&Bound<'_, PyAny>>,
    preset: Option<&str>,
    overrides: Option<&Bound<'_, PyDict>>,
    steps: Option<usize>,
    x: &str,
    y: Option<&str>,
) -> PyResult<Sweep> {
    let valid = crate::input::build(config, preset, overrides, steps)?;
    let axis = |flag: &str, spec: &str| {
        Axis::parse(spec).map_err(|e| config_error(format!("{flag}: {e}"), None, None))
    };
    let x = axis("x", x)?;
    let y = y.map(|y| axis("y", y)).transpose()?;
    Sweep::new(valid.config(), x, y).map_err(|e| config_error(e.to_string(), None, None))
}

/// The number of cells of the map (`x`, `y` as `sweep_csv` takes them).
#[pyfunction]
#[pyo3(signature = (config=None, *, preset=None, overrides=None, steps=None, x, y=None))]
pub fn sweep_cells(
    config: Option<&Bound<'_, PyAny>>,
    preset: Option<&str>,
    overrides: Option<&Bound<'_, PyDict>>,
    steps: Option<usize>,
    x: &str,
    y: Option<&str>,
) -> PyResult<usize> {
    Ok(plan(config, preset, overrides, steps, x, y)?.cells())
}

/// The map's CSV, the text `gaitlab sweep --csv` writes: every cell on every core, or
/// with `shard = (k, n)` part k of n (`--shard K/N`, its first line naming the part).
#[pyfunction]
#[pyo3(signature = (config=None, *, preset=None, overrides=None, steps=None, x, y=None, shard=None))]
#[expect(
    clippy::too_many_arguments,
    reason = "Python's keyword arguments, one each"
)]
pub fn sweep_csv(
    py: Python<'_>,
    config: Option<&Bound<'_, PyAny>>,
    preset: Option<&str>,
    overrides: Option<&Bound<'_, PyDict>>,
    steps: Option<usize>,
    x: &str,
    y: Option<&str>,
    shard: Option<(usize, usize)>,
) -> PyResult<String> {
    let map = plan(config, preset, overrides, steps, x, y)?;
    let part = match shard {
        Some((k, n)) => {
            let s = Shard::parse(&format!("{k}/{n}"))
                .map_err(|e| config_error(format!("shard: {e}"), None, None))?;
            if s.n > map.cells() {
                return Err(config_error(
                    format!(
                        "shard: {} parts of {} cells would leave some parts empty; use at most {} parts",
                        s.n,
                        map.cells(),
                        map.cells()
                    ),
                    None,
                    None,
                ));
            }
            Some(s)
        }
        None => None,
    };
    detached(py, |stop| {
        let cells: Vec<usize> = part.unwrap_or(Shard::ALL).cells(map.cells()).collect();
        let rows: Option<Vec<String>> = cells
            .par_iter()
            .map(|&cell| {
                sweep::run_cell(&map, cell, stop)
                    .map(|r| map.row(cell, r.metrics.as_ref(), r.status))
            })
            .collect();
        // None: stopped (Ctrl+C); the interrupt follows
        let rows = rows.unwrap_or_default();
        let info = part.map(|s| map.part_info(s));
        Ok(sweep::csv_text(&map.header(), &rows, info.as_ref(), None))
    })
}

/// The CSV of the whole map from the texts of its parts `(name, text)`, in any order,
/// as `gaitlab sweep merge` writes it.
#[pyfunction]
pub fn merge_parts(parts: Vec<(String, String)>) -> PyResult<String> {
    sweep::merge(&parts)
        .map(|m| m.csv())
        .map_err(|e| config_error(format!("sweep merge: {e}"), None, None))
}
