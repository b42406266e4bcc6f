//! The physical bounds of the model's parameters. Far beyond any person or exoskeleton (a hundred times Table II and
//! more), they keep every product of the equations of motion finite in double
//! precision, so that a valid configuration never feeds NaN or inf to a run.

/// Heaviest link (and torso payload), kg.
pub const MAX_MASS_KG: f64 = 1e4;
/// Longest link, m.
pub const MAX_LENGTH_M: f64 = 10.0;
/// Largest link inertia about its centre of mass, kg·m².
pub const MAX_INERTIA_KGM2: f64 = 1e4;
/// Strongest gravity, m/s² (about 100 g).
pub const MAX_GRAVITY_MPS2: f64 = 1e3;
