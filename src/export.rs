//! Writing what a run produced: CSV rows ([`csv_rows`]), a JSON summary
//! ([`summary`]), each file atomically ([`atomic`]).

pub mod atomic;
pub mod csv_rows;
pub mod summary;

pub use atomic::{AtomicFile, write_atomically};
pub use csv_rows::*;
pub use summary::*;
