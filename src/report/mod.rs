//! `gaitlab reproduce`: the paper's cases run from the presets ([`cases`]), their
//! figures (the paper's Fig. 7-18, drawn by gaitlab: [`paper_figures`]) and a lab
//! handout (`report.md`, `report.html`: [`handout`], written by [`document`]).
//!
//! Every number in the report's tables is read from the run's
//! [`Summary`](crate::export::Summary), which is also written next to the CSV: there
//! is no second computation that could drift.

pub mod axes;
pub mod cases;
pub mod convergence;
pub mod document;
pub mod figures;
pub mod handout;
pub mod paper_figures;
pub mod sweep_map;

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};

use crate::export;
use crate::sim::N;

pub use cases::{CASES, Case, CaseRun, STEP_COUNTS};
pub use handout::metrics_table;
pub use paper_figures::{CTC_RGB, DESIRED_RGB, JOINT_RGB, SMC_RGB, STICK_EVERY_S};

/// What `reproduce` wrote.
pub struct Reproduction {
    /// Every file written, relative paths under the output folder.
    pub files: Vec<PathBuf>,
    /// The runs.
    pub runs: Vec<CaseRun>,
    /// RMS error per joint under disturbance (one step): CTC, SMC boundary layer.
    pub claim_rms: ([f64; N], [f64; N]),
    /// Whether SMC's RMS error is below CTC's on every joint.
    pub claim_holds: bool,
    /// Poses drawn in each one-step stick diagram.
    pub stick_poses: usize,
}

/// Runs every case and writes the figures, the CSVs, the summaries and the report
/// into `out`. `progress(fraction, what)` is called as it goes.
pub fn reproduce(out: &Path, progress: &dyn Fn(f32, &str)) -> Result<Reproduction> {
    std::fs::create_dir_all(out.join("csv"))
        .with_context(|| format!("cannot create {}", out.display()))?;
    std::fs::create_dir_all(out.join("figures"))?;
    let mut files = Vec::new();
    let runs_n = CASES.len() * STEP_COUNTS.len();
    let total = runs_n as f32 + 7.0;
    let runs = cases::run_all(out, &mut files, &|k, what| progress(k as f32 / total, what))?;
    let stage = |k: usize, what: &str| progress((runs_n + k) as f32 / total, what);

    stage(0, "rendering stick diagrams");
    let sticks = paper_figures::stick_diagrams(out, &runs)?;
    stage(1, "plotting Case 1");
    let (tracking, fig13) = paper_figures::case1_figures(out, &runs)?;
    stage(2, "plotting Case 2");
    let (fig14, errors) = paper_figures::case2_figures(out, &runs)?;
    stage(3, "plotting the comparison");
    let compare = paper_figures::comparison_figures(out, &runs)?;
    stage(4, "judging feasibility");
    let feasibility = paper_figures::feasibility(out, &runs)?;
    let figures = handout::Figures {
        sticks,
        tracking,
        fig13,
        fig14,
        errors,
        compare,
        feasibility,
    };
    // in the order they were written
    files.extend(figures.sticks.iter().map(|s| s.file.clone()));
    files.extend(figures.tracking.iter().cloned());
    files.push(figures.fig13.clone());
    files.push(figures.fig14.clone());
    files.extend(figures.errors.iter().map(|(f, _)| f.clone()));
    files.extend(figures.compare.iter().cloned());
    files.push(figures.feasibility.cop_figure.clone());

    let claim = handout::Claim::judge(
        cases::find(&runs, "case2-ctc", 1),
        cases::find(&runs, "case2-smc", 1),
    );
    stage(5, "writing the report");
    let blocks = handout::blocks(&runs, &figures, &claim);
    let md = document::to_markdown(&blocks);
    export::write_atomically(&out.join("report.md"), md.as_bytes())?;
    files.push(PathBuf::from("report.md"));
    let html = document::to_html("gaitlab: the paper's results", &blocks, &|f| {
        std::fs::read(out.join(f))
    })?;
    export::write_atomically(&out.join("report.html"), html.as_bytes())?;
    files.push(PathBuf::from("report.html"));
    progress(1.0, "done");
    let stick_poses = figures
        .sticks
        .iter()
        .rfind(|s| s.steps == 1)
        .map_or(0, |s| s.poses);
    Ok(Reproduction {
        files,
        claim_rms: (claim.ctc_rms, claim.smc_rms),
        claim_holds: claim.holds,
        runs,
        stick_poses,
    })
}
