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
//! - what the gait asks of a biped pinned at its ankle: [`crate::gait_check`];
//! - a configuration walking a table: [`crate::Config::walking_table`].

pub mod csv_file;
pub mod segments;
pub mod spline;
pub mod table;
pub mod walk;

pub use csv_file::{GaitFileError, parse_gait_csv, write_gait_csv};
pub use table::GaitTable;
pub use walk::MeasuredGait;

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
