//! `tune`: the particle swarm of `gaitlab tune`, its convergence CSV and the tuned
//! preset, the texts the CLI writes.

use gaitlab_study::tune::{self as search, Bound as Range, Objective, Tuning};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::config_error;
use crate::interrupt::detached;

/// What a search gives Python: the convergence CSV, the tuned preset's TOML (None when
/// no evaluation was feasible), the best evaluation's index, objective and values.
type TuneResult = (String, Option<String>, Option<(usize, f64, Vec<f64>)>);

/// Searches `params` (dotted keys) within `bounds` (`KEY=LO:HI`, the CLI's `--bounds`)
/// for the lowest `objective` (`METRIC=WEIGHT,...`) in `budget` evaluations from `seed`,
/// as `gaitlab tune` does; `source` names the base in the preset's first line.
#[pyfunction]
#[pyo3(signature = (config=None, *, preset=None, overrides=None, steps=None, params, bounds=Vec::new(), objective=search::DEFAULT_OBJECTIVE.to_string(), budget=search::DEFAULT_BUDGET, seed=0, source=None))]
#[expect(
    clippy::too_many_arguments,
    reason = "Python's keyword arguments, one each"
)]
pub fn tune(
    py: Python<'_>,
    config: Option<&Bound<'_, PyAny>>,
    preset: Option<&str>,
    overrides: Option<&Bound<'_, PyDict>>,
    steps: Option<usize>,
    params: Vec<String>,
    bounds: Vec<String>,
    objective: String,
    budget: usize,
    seed: u64,
    source: Option<String>,
) -> PyResult<TuneResult> {
    let valid = crate::input::build(config, preset, overrides, steps)?;
    let spec = |flag: &str, e: gaitlab_study::error::StudyError| {
        config_error(format!("{flag}: {e}"), None, None)
    };
    let bounds = bounds
        .iter()
        .map(|b| Range::parse(b).map_err(|e| spec("bounds", e)))
        .collect::<PyResult<Vec<_>>>()?;
    let objective = Objective::parse(&objective).map_err(|e| spec("objective", e))?;
    let budget = search::parse_budget(&budget.to_string()).map_err(|e| spec("budget", e))?;
    let keys: Vec<String> = params.iter().map(|k| k.trim().to_string()).collect();
    let tuning = Tuning::new(valid.config(), &keys, &bounds, objective, budget, seed)
        .map_err(|e| config_error(e.to_string(), None, None))?;
    let source = source.unwrap_or_else(|| match preset {
        Some(name) => format!("preset {name}"),
        None if config.is_some() => "config from Python".into(),
        None => "preset case1".into(),
    });
    detached(py, |stop| {
        let outcome = tuning.run(stop, &|_| {});
        let csv = tuning.csv(&outcome);
        let best = outcome.best();
        let preset = best
            .map(|b| tuning.preset_text(b, &source))
            .transpose()
            .map_err(|e| crate::errors::internal(&e.to_string()))?;
        let best = best.map(|b| (b.index, b.objective, b.values.clone()));
        Ok((csv, preset, best))
    })
}
