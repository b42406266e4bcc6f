//! Memory does not grow with a run's length: a long run streamed to a CSV file and a
//! summary peaks at the same resident size as a short one. (Its own test binary, one
//! test, so that no other test shares the process's peak.)
#![expect(
    clippy::unwrap_used,
    reason = "a test's helpers unwrap what the test must have; a failure is the test failing"
)]

mod common;

use std::path::Path;

fn peak_rss_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

fn stream(steps: usize, dir: &Path) -> u64 {
    let mut config = gaitlab::sim::Config::preset("case2-smc").unwrap();
    config.simulation.steps = steps;
    let valid = config.validated().unwrap();
    let csv = dir.join(format!("run{steps}.csv"));
    let (stats, end) = gaitlab::export::run_to_files(&valid, Some(&csv), false).unwrap();
    assert!(end.error.is_none());
    assert_eq!(stats.metrics.samples(), steps * 1000 + 1);
    let summary = gaitlab::export::Summary::from_stats(&config, &stats, None, end.dt_s);
    assert_eq!(summary.step_ends.len(), steps);
    std::fs::metadata(&csv).unwrap().len()
}

#[test]
fn a_long_streamed_run_takes_no_more_memory_than_a_short_one() {
    let Some(_) = peak_rss_kb() else {
        common::skip(
            "memory::a_long_streamed_run_takes_no_more_memory_than_a_short_one",
            common::Need::Other,
            "no VmHWM in /proc/self/status (not Linux, or /proc not mounted)",
            "run it on Linux with /proc mounted",
        );
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let short = stream(5, dir.path());
    let after_short = peak_rss_kb().unwrap();
    // 60x longer: 300,000 samples, 130 MB if they were kept (432 B each)
    let long = stream(300, dir.path());
    let after_long = peak_rss_kb().unwrap();
    assert!(long > 50 * short, "the CSV holds the whole run ({long} B)");
    let growth_mb = (after_long.saturating_sub(after_short)) as f64 / 1024.0;
    println!("peak RSS {after_short} kB after 5 steps, {after_long} kB after 300 steps");
    assert!(
        growth_mb < 8.0,
        "peak RSS grew {growth_mb:.1} MB for a 60x longer run"
    );
}
