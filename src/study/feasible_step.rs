//! The longest step a real foot can hold: a study of many runs of one configuration,
//! each at another step length, its gait made periodic and judged sample by sample by
//! [`gaitlab_sim::feasibility`] (`gaitlab feasible`, the report's figure).

use serde::Serialize;

use gaitlab_sim::run::{RunStats, run_streaming};
use gaitlab_sim::{Config, FeasibilitySummary, ParamError};

/// The gait of `config` with step length `step_length_m`, made periodic (x_hip =
/// L_SL / 4, the condition for the relabeled gait to repeat) and started on itself
/// (the initial state is q_d(0), q̇_d(0)), so that under CTC on the model the motion
/// is the gait's own and what the foot needs is the gait's, not a start-up transient's.
pub fn periodic_gait_config(config: &Config, step_length_m: f64) -> Result<Config, ParamError> {
    let mut c = config.clone();
    c.gait.step_length_m = step_length_m;
    c.gait.hip_half_travel_m = step_length_m / 4.0;
    let model = c.model.build()?;
    let r = c.gait.build(&model)?.reference(0.0);
    c.simulation.initial_q_deg = r.q.map(f64::to_degrees);
    c.simulation.initial_q_dot_radps = r.q_dot;
    Ok(c)
}

/// Feasibility of a whole run of `config`: `None` when it cannot run or stops early.
pub fn run_feasibility(config: &Config) -> Option<FeasibilitySummary> {
    let valid = config.validated().ok()?;
    let mut stats = RunStats::judging(config.feasibility);
    let end = run_streaming(&valid, &mut stats).ok()?;
    end.error.is_none().then_some(stats.feasibility)
}

/// What [`longest_feasible_step`] found.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StepSearch {
    /// The longest step length found feasible, m (`None`: none on the grid).
    pub longest_m: Option<f64>,
    /// Each step length tried, with its fraction of infeasible samples (1 where the
    /// gait cannot be built or the run stops), in the order tried.
    pub tried: Vec<(f64, f64)>,
}

/// Refuses a search range that is not 0 < from < to, a grid or resolution that is not
/// positive, a resolution under 1e-6 m or coarser than the grid, or more than 10,000
/// grid points.
pub fn check_search(
    from_m: f64,
    to_m: f64,
    grid_m: f64,
    resolution_m: f64,
) -> Result<(), ParamError> {
    let positive = |v: f64| v.is_finite() && v > 0.0;
    if !(positive(from_m) && positive(to_m) && from_m < to_m) {
        return Err(ParamError::unusable(
            "step_length_m",
            format!("the range must be 0 < from < to (got {from_m} to {to_m})"),
        ));
    }
    if !(positive(grid_m) && resolution_m >= 1e-6 && resolution_m <= grid_m)
        || (to_m - from_m) / grid_m > 10_000.0
    {
        return Err(ParamError::unusable(
            "step_length_m",
            format!(
                "the grid must be positive with at most 10,000 points, and the resolution from 1e-6 m (a micron) to the grid (got grid {grid_m}, resolution {resolution_m})"
            ),
        ));
    }
    Ok(())
}

/// Searches step lengths from `from_m` to `to_m` on a grid of `grid_m`, under the
/// controller of `config` and its foot, for the longest whose gait (made periodic and
/// started on itself, [`periodic_gait_config`]) needs no glue: the foot pushes, does
/// not slip and keeps the centre of pressure under the sole on every sample. The
/// longest feasible grid point is refined by bisection towards the next one, to
/// `resolution_m`.
pub fn longest_feasible_step(
    config: &Config,
    from_m: f64,
    to_m: f64,
    grid_m: f64,
    resolution_m: f64,
) -> Result<StepSearch, ParamError> {
    check_search(from_m, to_m, grid_m, resolution_m)?;
    let mut tried = Vec::new();
    let mut judge = |l: f64| -> bool {
        let infeasible = periodic_gait_config(config, l)
            .ok()
            .and_then(|c| run_feasibility(&c))
            .map_or(1.0, |f| f.fractions()[3]);
        tried.push((l, infeasible));
        infeasible == 0.0
    };
    let points = ((to_m - from_m) / grid_m + 1e-9).floor() as usize;
    let mut best = None;
    for k in 0..=points {
        let l = from_m + k as f64 * grid_m;
        if judge(l) {
            best = Some(l);
        }
    }
    if let Some(lo) = best {
        // (at the range's end hi = lo, and there is nothing to refine)
        let (mut lo, mut hi) = (lo, (lo + grid_m).min(to_m));
        while hi - lo > resolution_m {
            let mid = 0.5 * (lo + hi);
            if judge(mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        best = Some(lo);
    }
    Ok(StepSearch {
        longest_m: best,
        tried,
    })
}
