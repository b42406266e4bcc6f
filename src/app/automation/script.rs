//! Runs without a person: the scripted run of the end-to-end test (walk, pause, save
//! the screenshots and the CSV, close) and the frame-time benchmark.

use std::time::Instant;

use crate::app::GaitlabApp;
use crate::app::files::ShotKind;
use crate::app::sim_link::thread::RunStatus;

/// Frame times kept (the oldest half is dropped beyond this): a benchmark's frames, and
/// as many again while `--bench-while` waits for its tool's first job to end (each of
/// its phases counts its own frames).
const MAX_FRAME_TIMES: usize = 2 * MAX_BENCH_FRAMES;

/// Most frames `--bench-frames` may render (the command line refuses more): the app's
/// own limit, which the command line takes (the app names nothing of the CLI's).
pub const MAX_BENCH_FRAMES: usize = 10_000;

impl GaitlabApp {
    /// Records the time since the previous frame.
    pub(in crate::app) fn record_frame_time(&mut self) {
        let now = Instant::now();
        if let Some(last) = self.automation.last_frame {
            self.automation
                .frame_times
                .push(now.duration_since(last).as_secs_f64());
            if self.automation.frame_times.len() > MAX_FRAME_TIMES {
                self.automation.frame_times.drain(..MAX_FRAME_TIMES / 2);
            }
        }
        self.automation.last_frame = Some(now);
    }

    /// Frames per second over the last 30 frames.
    pub(in crate::app) fn fps(&self) -> f64 {
        let recent: Vec<f64> = self
            .automation
            .frame_times
            .iter()
            .rev()
            .take(30)
            .copied()
            .collect();
        if recent.is_empty() {
            0.0
        } else {
            recent.len() as f64 / recent.iter().sum::<f64>()
        }
    }

    /// One frame of the scripted run (`--script-seconds`).
    pub(in crate::app) fn run_script(&mut self, ctx: &egui::Context) {
        let Some(target) = self.options.script_seconds else {
            return;
        };
        let t = self
            .link
            .latest
            .as_ref()
            .and_then(|l| l.latest)
            .map(|s| s.t_s)
            .unwrap_or(0.0);
        let failed = self
            .link
            .latest
            .as_ref()
            .is_some_and(|l| matches!(l.status, RunStatus::Failed(_) | RunStatus::Finished));
        match self.automation.script_stage {
            0 if t + 1e-9 >= target || failed => {
                self.set_playing(false);
                self.automation.script_stage = 1;
            }
            1 => {
                // one more frame so the paused state is on screen
                if let Some(path) = self.options.screenshot.clone() {
                    self.request_screenshot(ctx, ShotKind::Window, path);
                }
                self.automation.script_stage = 1;
                if self.options.viewport_screenshot.is_some() {
                    self.automation.script_stage = 4; // the viewport shot comes next
                }
                if let Some(path) = self.options.csv.clone() {
                    self.csv_to(&path);
                }
                if self.automation.script_stage == 1 {
                    self.automation.script_stage = 2;
                }
            }
            4 if self.pending_shots.is_empty() => {
                if let Some(path) = self.options.viewport_screenshot.clone() {
                    self.request_screenshot(ctx, ShotKind::Viewport, path);
                }
                self.automation.script_stage = 2;
            }
            2 if self.pending_shots.is_empty() => {
                self.automation.script_stage = 3;
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            }
            _ => {}
        }
        ctx.request_repaint();
    }

    /// One frame of the benchmark (`--bench-frames`): after enough frames, prints the
    /// frame times and the simulation's speed, and closes. With `--bench-while`, N
    /// frames with the tool's window closed, N with it open on its finished job, and N
    /// with the job kept running follow each other ([`crate::app::automation::bench_while`]).
    pub(in crate::app) fn run_bench(&mut self, ctx: &egui::Context) {
        let Some(n) = self.options.bench_frames else {
            return;
        };
        ctx.request_repaint();
        if self.automation.script_stage >= 3 {
            return;
        }
        if let Some(tool) = self.options.bench_while {
            if let Err(e) = self.bench_while(ctx, tool, n) {
                println!("{} could not run: {e}", tool.describe());
                self.finish_bench(ctx, None);
            }
            return;
        }
        if self.automation.frame_times.len() >= n {
            self.finish_bench(ctx, Some(n));
        }
    }

    /// One frame of `--bench-while`: the phase's work, and the next phase once the
    /// phase has its N frames.
    fn bench_while(
        &mut self,
        ctx: &egui::Context,
        tool: crate::app::automation::bench_while::BenchTool,
        n: usize,
    ) -> crate::app::error::AppResult<()> {
        use crate::app::automation::BenchPhase;
        let done = self.automation.frame_times.len();
        let phase = self.automation.bench_while.phase;
        let next = match phase {
            BenchPhase::Closed if done >= n => {
                println!("idle, the window closed:");
                Some(BenchPhase::Settling)
            }
            BenchPhase::Settling => self.tool_done_once(ctx, tool)?.then_some(BenchPhase::Open),
            BenchPhase::Open if done >= n => {
                println!("idle, the window open on its finished job:");
                Some(BenchPhase::Busy)
            }
            BenchPhase::Busy => {
                let started = self.keep_tool_busy(ctx, tool)?;
                self.automation.bench_while.runs += usize::from(started);
                if done >= n {
                    let w = &self.automation.bench_while;
                    let busy = &self.automation.frame_times[done - n..];
                    for line in crate::app::automation::bench_while::compare_lines(
                        tool, w.runs, &w.closed, &w.open, busy,
                    ) {
                        println!("{line}");
                    }
                    self.finish_bench(ctx, Some(n));
                }
                None
            }
            _ => None,
        };
        if let Some(next) = next {
            let times = &self.automation.frame_times;
            let last = times[times.len().saturating_sub(n)..].to_vec();
            match phase {
                BenchPhase::Closed => {
                    self.print_bench(n);
                    self.automation.bench_while.closed = last;
                }
                BenchPhase::Open => {
                    self.print_bench(n);
                    self.automation.bench_while.open = last;
                }
                _ => {}
            }
            // the next phase counts its own frames
            if next != BenchPhase::Settling {
                self.automation.frame_times.clear();
                self.automation.frame_parts.clear();
            }
            self.automation.bench_while.phase = next;
        }
        Ok(())
    }

    /// Prints the last `n` frames (none: nothing) and closes the window.
    fn finish_bench(&mut self, ctx: &egui::Context, n: Option<usize>) {
        self.automation.script_stage = 3;
        if let Some(n) = n {
            self.print_bench(n);
        }
        ctx.send_viewport_cmd(egui::ViewportCommand::Close);
    }

    /// Prints the last `n` frames' times and parts, and the simulation's speed.
    fn print_bench(&self, n: usize) {
        let times = &self.automation.frame_times;
        print_frame_stats(&times[times.len().saturating_sub(n)..]);
        let parts = &self.automation.frame_parts;
        print_part_stats(&parts[parts.len().saturating_sub(n)..]);
        if let Some(l) = &self.link.latest {
            println!(
                "simulation: real-time factor {:.1} (t = {:.2} s simulated)",
                l.real_time_factor,
                l.latest.map(|s| s.t_s).unwrap_or(0.0)
            );
        }
    }
}

/// Prints the median and 95th percentile of gaitlab's own work per frame, whole and
/// by part, and eframe's count of the frame's CPU time.
pub fn print_part_stats(
    parts: &[(
        [f64; crate::app::automation::FRAME_PARTS.len()],
        Option<f32>,
    )],
) {
    use crate::app::automation::{FRAME_PARTS, median_p95};
    if parts.is_empty() {
        return;
    }
    let column = |k: usize| -> Vec<f64> { parts.iter().map(|p| p.0[k] * 1000.0).collect() };
    let (all, all95) = median_p95(&mut column(FRAME_PARTS.len() - 1));
    let each: Vec<String> = (0..FRAME_PARTS.len() - 1)
        .map(|k| {
            let (m, p) = median_p95(&mut column(k));
            format!("{} {m:.2} (p95 {p:.2})", FRAME_PARTS[k])
        })
        .collect();
    println!(
        "gaitlab's own work per frame (its ui): median {all:.2} ms  p95 {all95:.2} ms; by part, ms: {}",
        each.join(", ")
    );
    let mut cpu: Vec<f64> = parts
        .iter()
        .filter_map(|p| p.1.map(|c| f64::from(c) * 1000.0))
        .collect();
    if !cpu.is_empty() {
        let (m, p) = median_p95(&mut cpu);
        println!(
            "eframe's CPU time per frame (ui + tessellation): median {m:.2} ms  p95 {p:.2} ms"
        );
    }
}

/// Prints median and 95th-percentile frame times.
pub fn print_frame_stats(times: &[f64]) {
    let mut v: Vec<f64> = times.iter().map(|t| t * 1000.0).collect();
    v.sort_by(|a, b| a.total_cmp(b));
    let q = |p: f64| v[((v.len() as f64 - 1.0) * p).round() as usize];
    println!(
        "frames: {}  median {:.2} ms  p95 {:.2} ms  (min {:.2}, max {:.2})",
        v.len(),
        q(0.5),
        q(0.95),
        v[0],
        v[v.len() - 1]
    );
}
