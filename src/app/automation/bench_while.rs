//! `--bench-frames N --bench-while gain-map|auto-tune` (issue 23): the frame while a
//! tool works in the background. First N frames with the tool's window closed; then
//! the window opens and its job (a 32 × 32 gain map, or the Auto-tune window's default
//! search) runs once to its end, and N frames are counted with the window open on the
//! finished job; then the job is started again each time it ends, through N more
//! frames. The busy frames are compared with both idle sets: with the window open
//! (what the work costs) and closed (what the window costs too: under a software
//! rasterizer, a window's area is drawn over what lies under it).

use crate::app::tools::background_job::JobState;
use crate::app::tools::gain_map::MapJob;
use crate::app::tools::tune::TuneJob;

use crate::app::GaitlabApp;
use crate::app::error::AppResult;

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
    /// The state of the tool's job, if it has one.
    fn tool_job(&mut self, tool: BenchTool) -> Option<JobState> {
        match tool {
            BenchTool::GainMap => self.windows.gain_map.job.as_ref().map(|j| j.state()),
            BenchTool::AutoTune => self
                .windows
                .tune
                .state_mut()
                .and_then(|t| t.job.as_ref().map(|j| j.state())),
        }
    }

    /// Opens the tool's window and starts its job on the current configuration.
    fn start_tool(&mut self, ctx: &egui::Context, tool: BenchTool) -> AppResult<()> {
        let config = self.link.config.clone();
        let notify = {
            let ctx = ctx.clone();
            move || ctx.request_repaint()
        };
        match tool {
            BenchTool::GainMap => {
                let map = &mut self.windows.gain_map;
                map.open = true;
                map.follow_law(&config);
                map.spec.use_y = true;
                map.spec.x.n = BENCH_MAP_POINTS;
                map.spec.y.n = BENCH_MAP_POINTS;
                let sweep = map.spec.sweep(&config)?;
                map.job = Some(MapJob::start(sweep, notify)?);
            }
            BenchTool::AutoTune => {
                self.windows.tune.show(&config);
                if let Some(tune) = self.windows.tune.state_mut() {
                    let tuning = tune.spec.tuning(&config)?;
                    tune.job = Some(TuneJob::start(tuning, notify)?);
                }
            }
        }
        Ok(())
    }

    /// Starts the tool's job unless one is running. Returns whether it started one.
    pub(in crate::app) fn keep_tool_busy(
        &mut self,
        ctx: &egui::Context,
        tool: BenchTool,
    ) -> AppResult<bool> {
        if self.tool_job(tool) == Some(JobState::Running) {
            return Ok(false);
        }
        self.start_tool(ctx, tool)?;
        Ok(true)
    }

    /// Starts the tool's job once, with its window open. Returns whether it has ended.
    pub(in crate::app) fn tool_done_once(
        &mut self,
        ctx: &egui::Context,
        tool: BenchTool,
    ) -> AppResult<bool> {
        match self.tool_job(tool) {
            None => self.start_tool(ctx, tool).map(|()| false),
            Some(state) => Ok(state != JobState::Running),
        }
    }
}

/// The lines that compare the busy frames with the idle ones (times in seconds):
/// against the frames with the tool's window open on its finished job (what the job's
/// work costs the window), and against those with it closed (what the window and the
/// work cost together).
pub fn compare_lines(
    tool: BenchTool,
    runs: usize,
    closed: &[f64],
    open: &[f64],
    busy: &[f64],
) -> Vec<String> {
    use crate::app::automation::median_p95;
    let ms = |v: &[f64]| v.iter().map(|t| t * 1000.0).collect::<Vec<f64>>();
    let (closed_median, _) = median_p95(&mut ms(closed));
    let (open_median, _) = median_p95(&mut ms(open));
    let busy_ms = ms(busy);
    let (busy_median, busy_p95) = median_p95(&mut busy_ms.clone());
    let slowest = busy_ms.iter().copied().fold(0.0, f64::max);
    let over = |idle: f64| busy_ms.iter().filter(|&&t| t > 3.0 * idle).count();
    vec![
        format!(
            "while {} runs ({runs} started): frames: {}  median {busy_median:.2} ms  p95 {busy_p95:.2} ms  max {slowest:.2} ms",
            tool.describe(),
            busy.len()
        ),
        format!(
            "the work: busy median {:.2}x the open window's idle median {open_median:.2} ms (goal 1.2x); slowest frame {:.2}x (goal 3x); {} frames over 3x",
            busy_median / open_median,
            slowest / open_median,
            over(open_median)
        ),
        format!(
            "the window: open and idle {:.2}x the closed window's median {closed_median:.2} ms; busy {:.2}x it; slowest frame {:.2}x; {} frames over 3x",
            open_median / closed_median,
            busy_median / closed_median,
            slowest / closed_median,
            over(closed_median)
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_comparison_reads_the_ratios() {
        let closed = [0.08, 0.08, 0.08];
        let open = [0.1, 0.1, 0.1];
        let busy = [0.1, 0.12, 0.35, 0.11];
        let lines = compare_lines(BenchTool::GainMap, 2, &closed, &open, &busy);
        assert_eq!(
            lines[0],
            "while a 32 x 32 gain map runs (2 started): frames: 4  median 120.00 ms  p95 350.00 ms  max 350.00 ms"
        );
        assert!(
            lines[1]
                .starts_with("the work: busy median 1.20x the open window's idle median 100.00 ms"),
            "{}",
            lines[1]
        );
        assert!(
            lines[1].ends_with("slowest frame 3.50x (goal 3x); 1 frames over 3x"),
            "{}",
            lines[1]
        );
        assert_eq!(
            lines[2],
            "the window: open and idle 1.25x the closed window's median 80.00 ms; busy 1.50x it; slowest frame 4.38x; 1 frames over 3x"
        );
    }
}
