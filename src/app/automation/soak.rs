//! The soak (`gaitlab app --soak-hours H`): the app at maximum speed with comparison
//! runs, for H simulated hours, sampling its resident memory and frame times; the
//! hand-off between the threads is timed on both sides
//! ([`crate::app::sim_link::sample_ring::HandoffStats`]: there is no lock, the simulation publishes
//! by an atomic pointer swap and the UI loads the latest snapshot).
//! At the end it prints (and with `--soak-report` writes as JSON) the figures and the
//! verdict, and closes: the process then exits with 1 if a limit was broken.
//!
//! Limits: resident memory may grow by at most [`MAX_RSS_GROWTH_MB`] between 10% and
//! 100% of the run (medians over a tenth of the run at each end); a publish may take
//! at most [`MAX_LOCK_MS`] of the simulation thread's CPU time (on a shared machine the
//! operating system may deschedule a thread anywhere; the wall-time figure is reported
//! beside it, with how many passed 1 ms); the UI's load of a snapshot may take at most
//! [`MAX_LOCK_MS`] (wall time: what a person would feel). Frames slower than 3× the median are
//! counted and reported; they fail the soak only with `--soak-strict-frames`, because
//! a software rasterizer on a shared 2-core machine stalls for reasons of its own
//! (the build notes: never assert frame rates).

use std::path::PathBuf;
use std::sync::OnceLock;
use std::time::Instant;

use serde::Serialize;

use crate::app::GaitlabApp;
use crate::app::sim_link::thread::RunStatus;

/// Allowed resident-memory growth between 10% and 100% of the run, MB.
pub const MAX_RSS_GROWTH_MB: f64 = 5.0;
/// Longest allowed publish (simulation side, the "lock hold") and load (UI
/// side, its "wait"), ms.
pub const MAX_LOCK_MS: f64 = 1.0;

/// Why the soak failed, for the process's exit code.
pub static SOAK_FAILURE: OnceLock<String> = OnceLock::new();

/// How a soak is asked for.
#[derive(Clone, Debug, Default)]
pub struct SoakOptions {
    /// Simulated hours to walk.
    pub hours: f64,
    /// Write the report here as JSON.
    pub report: Option<PathBuf>,
    /// Fail on frames slower than 3× the median too.
    pub strict_frames: bool,
    /// Allowed resident-memory growth, MB ([`MAX_RSS_GROWTH_MB`] unless set).
    pub max_rss_growth_mb: f64,
    /// Allowed publish work and UI load, ms ([`MAX_LOCK_MS`] unless set).
    pub max_lock_ms: f64,
    /// Judge memory growth from this fraction of the run on (default 0.1; a short soak
    /// needs a later start: the buffers and the allocator settle in the first few
    /// simulated minutes).
    pub judge_from: f64,
}

/// A soak in progress.
#[derive(Debug)]
pub struct Soak {
    options: SoakOptions,
    started: Instant,
    last_sample: Option<Instant>,
    /// (simulated s, wall s, resident kB).
    rss: Vec<(f64, f64, u64)>,
    /// Frame durations after warm-up, s.
    frames: Vec<f64>,
    warmed_up: bool,
    done: bool,
}

/// The soak's figures.
#[derive(Clone, Debug, Serialize)]
pub struct SoakReport {
    /// Simulated hours walked.
    pub simulated_hours: f64,
    /// Wall seconds.
    pub wall_s: f64,
    /// Runs stepped in lock step (main + comparisons).
    pub runs: usize,
    /// The fraction of the run from which memory growth is judged.
    pub judged_from: f64,
    /// Resident memory around `judged_from` (10% by default: the median over the next
    /// tenth of the run) and at the end (the median over the last tenth), MB.
    pub rss_at_10pct_mb: f64,
    /// See `rss_at_10pct_mb`.
    pub rss_at_end_mb: f64,
    /// Their difference, MB.
    pub rss_growth_mb: f64,
    /// Frames measured (after warm-up).
    pub frames: usize,
    /// Median frame time, ms.
    pub frame_median_ms: f64,
    /// Slowest frame, ms.
    pub frame_max_ms: f64,
    /// Frames slower than 3× the median.
    pub frames_over_3x_median: usize,
    /// Longest publish (one pointer swap) by the simulation thread, ms of wall time
    /// (includes any time the operating system gave its core to other threads).
    pub sim_publish_max_ms: f64,
    /// Longest publish in the simulation thread's own CPU time, ms.
    pub sim_publish_cpu_max_ms: f64,
    /// Longest UI load of a snapshot (lock-free), ms: the UI's wait.
    pub ui_load_max_ms: f64,
    /// Longest UI read (the load and the pointer copies from the snapshot), ms.
    pub ui_read_max_ms: f64,
    /// UI reads after warm-up.
    pub ui_reads: u64,
    /// Publishes by the simulation thread after warm-up.
    pub sim_publishes: u64,
    /// Of which longer than 1 ms of wall time.
    pub sim_publishes_over_1ms: u64,
    /// Resident-memory samples: simulated s, wall s, kB.
    pub rss_samples: Vec<(f64, f64, u64)>,
    /// Broken limits (empty: passed).
    pub failures: Vec<String>,
}

/// Resident memory of this process, kB (Linux).
pub fn rss_kb() -> Option<u64> {
    let statm = std::fs::read_to_string("/proc/self/statm").ok()?;
    let pages: u64 = statm.split_whitespace().nth(1)?.parse().ok()?;
    Some(pages * 4)
}

impl Soak {
    /// A soak starting now.
    pub fn new(options: SoakOptions) -> Self {
        Self {
            options,
            started: Instant::now(),
            last_sample: None,
            rss: Vec::new(),
            frames: Vec::new(),
            warmed_up: false,
            done: false,
        }
    }

    fn report(
        &self,
        runs: usize,
        handoff: &crate::app::sim_link::sample_ring::HandoffStats,
        t_end: f64,
    ) -> SoakReport {
        use std::sync::atomic::Ordering::Relaxed;
        let target = self.options.hours * 3600.0;
        // medians over a tenth of the run at each end of the judged span: a transient
        // spike (a frame's scratch memory) does not decide, a steady growth does
        let median_in = |lo: f64, hi: f64| -> Option<u64> {
            let mut v: Vec<u64> = self
                .rss
                .iter()
                .filter(|r| r.0 >= lo * target && r.0 <= hi * target)
                .map(|r| r.2)
                .collect();
            v.sort_unstable();
            v.get(v.len() / 2).copied()
        };
        let from = self.options.judge_from;
        let at_10 = median_in(from, from + 0.1)
            .or(self.rss.first().map(|r| r.2))
            .unwrap_or(0);
        let at_end = median_in(0.9, f64::INFINITY)
            .or(self.rss.last().map(|r| r.2))
            .unwrap_or(0);
        let mut f: Vec<f64> = self.frames.iter().map(|s| s * 1e3).collect();
        f.sort_by(f64::total_cmp);
        let median = f.get(f.len() / 2).copied().unwrap_or(0.0);
        let over = f.iter().filter(|&&v| v > 3.0 * median).count();
        let growth = (at_end as f64 - at_10 as f64) / 1024.0;
        let mut failures = Vec::new();
        if t_end + 1e-6 < target {
            failures.push(format!(
                "the run stopped at {:.3} h of {} h",
                t_end / 3600.0,
                self.options.hours
            ));
        }
        let limit = self.options.max_rss_growth_mb;
        if growth > limit {
            failures.push(format!(
                "resident memory grew {growth:.2} MB (limit {limit} MB)"
            ));
        }
        let publish_cpu = handoff.publish_cpu_ms();
        let ui_wait = handoff.load_ms();
        let limit_ms = self.options.max_lock_ms;
        if publish_cpu > limit_ms {
            failures.push(format!(
                "a publish took {publish_cpu:.3} ms of the simulation's CPU time (limit {limit_ms} ms)"
            ));
        }
        if ui_wait > limit_ms {
            failures.push(format!(
                "the UI took {ui_wait:.3} ms to load a snapshot (limit {limit_ms} ms)"
            ));
        }
        if self.options.strict_frames && over > 0 {
            failures.push(format!("{over} frames slower than 3x the median"));
        }
        SoakReport {
            simulated_hours: t_end / 3600.0,
            wall_s: self.started.elapsed().as_secs_f64(),
            runs,
            judged_from: self.options.judge_from,
            rss_at_10pct_mb: at_10 as f64 / 1024.0,
            rss_at_end_mb: at_end as f64 / 1024.0,
            rss_growth_mb: growth,
            frames: f.len(),
            frame_median_ms: median,
            frame_max_ms: f.last().copied().unwrap_or(0.0),
            frames_over_3x_median: over,
            sim_publish_max_ms: handoff.publish_ms(),
            sim_publish_cpu_max_ms: publish_cpu,
            ui_load_max_ms: ui_wait,
            ui_read_max_ms: handoff.read_ms(),
            ui_reads: handoff.reads.load(Relaxed),
            sim_publishes: handoff.publishes.load(Relaxed),
            sim_publishes_over_1ms: handoff.publishes_over_1ms.load(Relaxed),
            rss_samples: self.rss.clone(),
            failures,
        }
    }
}

impl SoakReport {
    /// Human-readable lines.
    pub fn lines(&self) -> Vec<String> {
        vec![
            format!(
                "soak: {:.3} simulated hours in {:.1} s wall, {} runs in lock step ({:.0}x real time)",
                self.simulated_hours,
                self.wall_s,
                self.runs,
                self.simulated_hours * 3600.0 / self.wall_s.max(1e-9)
            ),
            format!(
                "resident memory: {:.1} MB at {:.0}% of the run, {:.1} MB at the end: growth {:+.2} MB",
                self.rss_at_10pct_mb,
                self.judged_from * 100.0,
                self.rss_at_end_mb,
                self.rss_growth_mb
            ),
            format!(
                "frames: {} after warm-up, median {:.1} ms, slowest {:.1} ms ({:.1}x the median), {} slower than 3x the median",
                self.frames,
                self.frame_median_ms,
                self.frame_max_ms,
                self.frame_max_ms / self.frame_median_ms.max(1e-9),
                self.frames_over_3x_median
            ),
            format!(
                "hand-off (no lock: an atomic pointer swap): longest publish {:.4} ms of the simulation's CPU time, {:.4} ms of wall time ({} of {} publishes over 1 ms); longest UI load {:.4} ms, UI read {:.3} ms over {} reads",
                self.sim_publish_cpu_max_ms,
                self.sim_publish_max_ms,
                self.sim_publishes_over_1ms,
                self.sim_publishes,
                self.ui_load_max_ms,
                self.ui_read_max_ms,
                self.ui_reads
            ),
            if self.failures.is_empty() {
                "soak passed".to_string()
            } else {
                format!("soak FAILED: {}", self.failures.join("; "))
            },
        ]
    }
}

impl GaitlabApp {
    /// One frame of the soak: sample, and at the end report and close.
    pub(in crate::app) fn run_soak(&mut self, ctx: &egui::Context) {
        let Some(soak) = self.automation.soak.as_mut() else {
            return;
        };
        ctx.request_repaint();
        if soak.done {
            return;
        }
        let latest = self.link.latest.as_ref();
        let t = latest.and_then(|l| l.latest).map(|s| s.t_s).unwrap_or(0.0);
        let stopped =
            latest.is_some_and(|l| matches!(l.status, RunStatus::Failed(_) | RunStatus::Finished));
        let target = soak.options.hours * 3600.0;
        // warm-up: the first 5% of the run (start-up, first allocations) is not judged
        if !soak.warmed_up && t >= 0.05 * target {
            soak.warmed_up = true;
            self.link.sim.handoff.reset();
        }
        if soak.warmed_up
            && let Some(&dt) = self.automation.frame_times.last()
        {
            soak.frames.push(dt);
        }
        let now = Instant::now();
        if soak
            .last_sample
            .is_none_or(|s| now.duration_since(s).as_secs_f64() >= 0.25)
        {
            soak.last_sample = Some(now);
            if let Some(kb) = rss_kb() {
                soak.rss
                    .push((t, now.duration_since(soak.started).as_secs_f64(), kb));
            }
        }
        if t >= target || stopped {
            soak.done = true;
            if let Some(kb) = rss_kb() {
                soak.rss
                    .push((t, now.duration_since(soak.started).as_secs_f64(), kb));
            }
            let runs = 1 + latest.map(|l| l.tracks.len()).unwrap_or(0);
            let report = soak.report(runs, &self.link.sim.handoff, t);
            for line in report.lines() {
                println!("{line}");
            }
            if let Some(path) = &soak.options.report {
                let json = serde_json::to_string_pretty(&report).unwrap_or_default();
                if let Err(e) = crate::export::write_atomically(path, json.as_bytes()) {
                    eprintln!("error: cannot write the soak report: {e:#}");
                }
            }
            if !report.failures.is_empty() {
                let _ = SOAK_FAILURE.set(report.failures.join("; "));
            }
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::app::sim_link::sample_ring::HandoffStats;
    use std::sync::atomic::Ordering::Relaxed;

    fn soak(hours: f64, rss: Vec<(f64, f64, u64)>, frames: Vec<f64>) -> Soak {
        let mut s = Soak::new(SoakOptions {
            hours,
            report: None,
            strict_frames: false,
            judge_from: 0.1,
            max_rss_growth_mb: MAX_RSS_GROWTH_MB,
            max_lock_ms: MAX_LOCK_MS,
        });
        s.rss = rss;
        s.frames = frames;
        s
    }

    #[test]
    fn the_verdict_judges_growth_after_10_percent_and_the_lock() {
        let lock = HandoffStats::default();
        // memory fills its buffers early, then stays flat: passes
        let rss = vec![
            (0.0, 0.0, 100_000),
            (400.0, 1.0, 300_000),
            (3600.0, 9.0, 302_000),
        ];
        let r = soak(1.0, rss.clone(), vec![0.05; 100]).report(3, &lock, 3600.0);
        assert!(r.failures.is_empty(), "{:?}", r.failures);
        assert!((r.rss_growth_mb - 2000.0 / 1024.0).abs() < 1e-9);
        // a transient spike near the end does not decide
        let mut spiky = rss.clone();
        spiky.insert(2, (3300.0, 8.0, 400_000));
        spiky.insert(3, (3500.0, 8.5, 302_000));
        let r = soak(1.0, spiky, vec![0.05; 100]).report(3, &lock, 3600.0);
        assert!(r.failures.is_empty(), "{:?}", r.failures);
        // growth after 10% fails, a long hold fails, a short run fails
        let leaky = vec![
            (0.0, 0.0, 100_000),
            (400.0, 1.0, 300_000),
            (3600.0, 9.0, 310_000),
        ];
        lock.publish_cpu_ns.store(2_000_000, Relaxed);
        let r = soak(1.0, leaky, vec![0.05; 100]).report(3, &lock, 1800.0);
        assert_eq!(r.failures.len(), 3, "{:?}", r.failures);
        // slow frames are counted, and fail only when strict
        lock.reset();
        let mut frames = vec![0.05; 100];
        frames.push(0.2);
        let r = soak(1.0, rss.clone(), frames.clone()).report(3, &lock, 3600.0);
        assert_eq!(r.frames_over_3x_median, 1);
        assert!(r.failures.is_empty());
        let mut strict = soak(1.0, rss, frames);
        strict.options.strict_frames = true;
        assert_eq!(strict.report(3, &lock, 3600.0).failures.len(), 1);
    }
}
