//! A measured human gait as the model's reference (the paper's Section III: "the human
//! gait data contains the ideal joint trajectories for this type of study").
//!
//! - [`table`]: the samples (one leg's clinical sagittal angles over one cycle), as a
//!   preset's `[gait.table]` holds them, and their checks;
//! - [`csv_file`]: the clinical CSV file, read with line-and-column errors, and written
//!   from any gait of the model;
//! - [`spline`]: the periodic cubic spline that makes the samples a C² reference;
//! - [`segments`]: clinical angles → segment angles σ → θ → q, and back;
//! - [`walk`]: q_d(t), q̇_d(t), q̈_d(t) of a table (one step is half a cycle);
//! - [`check`]: what the gait asks of a biped pinned at its ankle.

pub mod check;
pub mod csv_file;
pub mod segments;
pub mod spline;
pub mod table;
pub mod walk;

pub use check::GaitCheck;
pub use csv_file::{GaitFileError, clinical_table, parse_gait_csv, write_gait_csv};
pub use table::GaitTable;
pub use walk::MeasuredGait;

use crate::config::Config;
use crate::error::ParamError;
use crate::gait::GaitSource;

/// `base` walking the measured gait `table`: `gait.source = "table"`, the samples in
/// `gait.table` (T_c = half its cycle time), and the walk starting on its gait
/// ([`start_on_gait`]). The other gait fields are kept (they are read again when
/// `source` goes back to `"polynomial"`).
pub fn walking_table(base: &Config, table: &GaitTable) -> Result<Config, ParamError> {
    let mut config = base.clone();
    config.gait.source = GaitSource::Table;
    config.gait.table = Some(table.clone());
    start_on_gait(&mut config)?;
    Ok(config)
}

/// Sets the initial state to the start of the configuration's gait:
/// `simulation.initial_q_deg` = q_d(0), `initial_q_dot_radps` = q̇_d(0).
pub fn start_on_gait(config: &mut Config) -> Result<(), ParamError> {
    let model = config.model.build()?;
    let gait = config.gait.build(&model)?;
    let start = gait.reference(0.0);
    config.simulation.initial_q_deg = start.q.map(f64::to_degrees);
    config.simulation.initial_q_dot_radps = start.q_dot;
    config.validate()
}

/// The measured gaits shipped in `assets/gaits/`, by name (each with its citation and
/// license beside it there).
pub const GAITS: [(&str, &str); 1] = [(
    "schwartz2008-free",
    include_str!("../../assets/gaits/schwartz2008-free.csv"),
)];

/// A shipped gait by name, parsed (it carries its cycle time).
pub fn builtin_gait(name: &str) -> Option<Result<GaitTable, GaitFileError>> {
    let (_, text) = GAITS.iter().find(|(n, _)| *n == name)?;
    let mut table = parse_gait_csv(text.as_bytes(), None);
    if let Ok(t) = &mut table {
        t.source = format!("{name} (assets/gaits)");
    }
    Some(table)
}
