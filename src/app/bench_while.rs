//! `--bench-frames N --bench-while gain-map|auto-tune` (issue 23): the frame while a
//! tool works in the background. The first N frames are idle; then the tool's window
//! opens and its job starts (a 32 × 32 gain map, or the Auto-tune window's default
//! search), started again each time it ends so that it runs through the next N frames;
//! then both sets of frames are printed, with the busy median against the idle one
//! and the slowest busy frame against the idle median.

use crate::app::background_job::JobState;
use crate::app::gain_map::MapJob;
use crate::app::tune_window::TuneJob;

use super::{AppResult, GaitlabApp};

/// The tool a frame benchmark keeps busy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BenchTool {
    /// Tools > Gain map, 32 × 32 cells of the window's default keys.
    GainMap,
    /// Tools > Auto-tune, the window's default search.
    AutoTune,
}

impl BenchTool {
    /// What runs, for the printed lines.
    pub fn describe(self) -> &'static str {
        match self {
            Self::GainMap => "a 32 x 32 gain map",
            Self::AutoTune => "an auto-tune",
        }
    }
}

/// The points of each axis of the benchmarked gain map.
pub const BENCH_MAP_POINTS: usize = 32;

impl GaitlabApp {
    /// Starts the tool's job with its window open, unless one is running. Returns
    /// whether it started one.
    pub(super) fn keep_tool_busy(
        &mut self,
        ctx: &egui::Context,
        tool: BenchTool,
    ) -> AppResult<bool> {
        let config = self.link.config.clone();
        let notify = {
            let ctx = ctx.clone();
            move || ctx.request_repaint()
        };
        match tool {
            BenchTool::GainMap => {
                let map = &mut self.windows.gain_map;
                map.open = true;
                if map
                    .job
                    .as_ref()
                    .is_some_and(|j| j.state() == JobState::Running)
                {
                    return Ok(false);
                }
                map.follow_law(&config);
                map.spec.use_y = true;
                map.spec.x.n = BENCH_MAP_POINTS;
                map.spec.y.n = BENCH_MAP_POINTS;
                let sweep = map.spec.sweep(&config)?;
                map.job = Some(MapJob::start(sweep, notify)?);
            }
            BenchTool::AutoTune => {
                self.windows.tune.show(&config);
                let Some(tune) = self.windows.tune.state_mut() else {
                    return Ok(false);
                };
                if tune
                    .job
                    .as_ref()
                    .is_some_and(|j| j.state() == JobState::Running)
                {
                    return Ok(false);
                }
                let tuning = tune.spec.tuning(&config)?;
                tune.job = Some(TuneJob::start(tuning, notify)?);
            }
        }
        Ok(true)
    }
}

/// The lines that compare the busy frames with the idle ones (times in seconds).
pub fn compare_lines(tool: BenchTool, runs: usize, idle: &[f64], busy: &[f64]) -> Vec<String> {
    use super::automation::median_p95;
    let ms = |v: &[f64]| v.iter().map(|t| t * 1000.0).collect::<Vec<f64>>();
    let (idle_median, _) = median_p95(&mut ms(idle));
    let busy_ms = ms(busy);
    let (busy_median, busy_p95) = median_p95(&mut busy_ms.clone());
    let slowest = busy_ms.iter().copied().fold(0.0, f64::max);
    let over = busy_ms.iter().filter(|&&t| t > 3.0 * idle_median).count();
    vec![
        format!(
            "while {} runs ({runs} started): frames: {}  median {busy_median:.2} ms  p95 {busy_p95:.2} ms  max {slowest:.2} ms",
            tool.describe(),
            busy.len()
        ),
        format!(
            "busy against idle: median {:.2}x the idle median {idle_median:.2} ms (goal 1.2x); slowest frame {:.2}x (goal 3x); {over} frames over 3x",
            busy_median / idle_median,
            slowest / idle_median
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_comparison_reads_the_ratios() {
        let idle = [0.1, 0.1, 0.1];
        let busy = [0.1, 0.12, 0.35, 0.11];
        let lines = compare_lines(BenchTool::GainMap, 2, &idle, &busy);
        assert_eq!(
            lines[0],
            "while a 32 x 32 gain map runs (2 started): frames: 4  median 120.00 ms  p95 350.00 ms  max 350.00 ms"
        );
        assert!(
            lines[1].starts_with("busy against idle: median 1.20x the idle median 100.00 ms"),
            "{}",
            lines[1]
        );
        assert!(
            lines[1].ends_with("slowest frame 3.50x (goal 3x); 1 frames over 3x"),
            "{}",
            lines[1]
        );
    }
}
