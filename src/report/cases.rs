//! The paper's cases, each run one step and four from its preset; each run's CSV and
//! JSON summary written under `csv/`.

use std::path::{Path, PathBuf};

use anyhow::{Result, bail};

use crate::export::{self, Summary};
use crate::sim::{self, Config, RunOutput};

/// One of the paper's cases.
#[derive(Clone, Copy, Debug)]
pub struct Case {
    /// Short id used in file names.
    pub id: &'static str,
    /// The preset it runs.
    pub preset: &'static str,
    /// Title.
    pub title: &'static str,
    /// The paper's stick-diagram figure, if any.
    pub stick_figure: &'static str,
}

/// The cases: Case 1, and Case 2 with each controller.
pub const CASES: [Case; 4] = [
    Case {
        id: "case1",
        preset: "case1",
        title: "Case 1: CTC, no disturbance",
        stick_figure: "Fig. 7",
    },
    Case {
        id: "case2-ctc",
        preset: "case2-ctc",
        title: "Case 2: CTC under the disturbance of eq. (50)",
        stick_figure: "Fig. 15",
    },
    Case {
        id: "case2-smc",
        preset: "case2-smc",
        title: "Case 2: SMC with boundary layer under the disturbance",
        stick_figure: "Fig. 17",
    },
    Case {
        id: "case2-smc-sign",
        preset: "case2-smc-sign",
        title: "Case 2: SMC with sign() under the disturbance",
        stick_figure: "not in the paper",
    },
];

/// Step counts of every case.
pub const STEP_COUNTS: [usize; 2] = [1, 4];

/// One run of one case.
pub struct CaseRun {
    /// The case.
    pub case: Case,
    /// Steps walked.
    pub steps: usize,
    /// The configuration.
    pub config: Config,
    /// What the run produced.
    pub output: RunOutput,
    /// Its summary (also written as JSON).
    pub summary: Summary,
}

/// A run's file stem, e.g. `case2-smc-4step`.
pub fn file_stem(case: &Case, steps: usize) -> String {
    format!("{}-{}step", case.id, steps)
}

/// The run of case `id` with `steps` steps.
pub fn find<'r>(runs: &'r [CaseRun], id: &str, steps: usize) -> &'r CaseRun {
    runs.iter()
        .find(|r| r.case.id == id && r.steps == steps)
        .expect("every case was run")
}

/// Runs every case with each of [`STEP_COUNTS`], writes each run's CSV and summary
/// under `out/csv` (their relative paths pushed to `files`); `progress(k, what)` is
/// called before the k-th run.
pub fn run_all(
    out: &Path,
    files: &mut Vec<PathBuf>,
    progress: &dyn Fn(usize, &str),
) -> Result<Vec<CaseRun>> {
    let mut runs = Vec::new();
    for case in CASES {
        for steps in STEP_COUNTS {
            progress(
                runs.len(),
                &format!("simulating {} ({steps} step)", case.title),
            );
            let mut config = Config::preset(case.preset)?;
            config.simulation.steps = steps;
            let output = sim::run(&config)?;
            if let Some(e) = &output.error {
                bail!("{} ({steps} steps) did not complete: {e}", case.id);
            }
            let summary = Summary::new(&config, &output);
            let stem = file_stem(&case, steps);
            let csv = PathBuf::from("csv").join(format!("{stem}.csv"));
            export::write_csv(&out.join(&csv), &output.samples)?;
            let json = PathBuf::from("csv").join(format!("{stem}.summary.json"));
            export::write_atomically(&out.join(&json), summary.to_json().as_bytes())?;
            files.push(csv);
            files.push(json);
            runs.push(CaseRun {
                case,
                steps,
                config,
                output,
                summary,
            });
        }
    }
    Ok(runs)
}
