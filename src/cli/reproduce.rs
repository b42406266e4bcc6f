//! `gaitlab reproduce`: run the paper's cases and write the figures, CSVs and report.

use std::path::Path;
use std::process::ExitCode;

use anyhow::Result;

/// Runs the command, printing progress to stderr and the files written to stdout.
pub(crate) fn reproduce(out: &Path) -> Result<ExitCode> {
    let r = crate::report::reproduce(out, &|f, what| eprintln!("[{:3.0}%] {what}", f * 100.0))?;
    println!("wrote {} files into {}:", r.files.len(), out.display());
    for f in &r.files {
        println!("  {}", f.display());
    }
    println!(
        "claim (SMC RMS error below CTC's on every joint under disturbance): {}",
        if r.claim_holds {
            "holds"
        } else {
            "does not hold"
        }
    );
    println!("open {}", out.join("report.html").display());
    Ok(ExitCode::SUCCESS)
}
