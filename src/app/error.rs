//! What goes wrong in the app, typed: a tool window's field that cannot be used, a
//! configuration the simulation refuses, a job that is already running or cannot
//! start, a path that cannot be written, a background job that failed. The status bar
//! and the windows print it ([`std::fmt::Display`]).

use std::path::PathBuf;

use crate::sim::ParamError;

/// An app action refused or failed, with what to change.
#[derive(Debug, thiserror::Error)]
pub enum AppError {
    /// A field of a tool window (gain map, auto-tune, animation export) holds a value
    /// that cannot be used: the field as the window names it, and why.
    #[error("{field}: {message}")]
    Field {
        /// The field as the window labels it, e.g. `steps per cell`, `x axis`.
        field: String,
        /// What is wrong and what to change.
        message: String,
    },
    /// A configuration the simulation refuses.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// A job of this kind is already running.
    #[error("{what} is already being generated")]
    Busy {
        /// The job, e.g. `a report`.
        what: &'static str,
    },
    /// The job's thread could not be started.
    #[error("cannot start the {what} thread: {source}")]
    Thread {
        /// The job, e.g. `gain map`.
        what: String,
        /// The system's reason.
        source: std::io::Error,
    },
    /// No path was typed.
    #[error("type a file path or a folder")]
    NoPath,
    /// The folder of a typed path does not exist.
    #[error("the folder {} does not exist", .0.display())]
    NoFolder(PathBuf),
    /// A background job (the report, the animation) failed: its chain of causes.
    #[error("{0}")]
    Failed(String),
}

impl AppError {
    /// A field of a tool window that cannot be used.
    pub fn field(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self::Field {
            field: field.into(),
            message: message.into(),
        }
    }

    /// A background job's failure, with every cause of `error` (`{:#}`).
    pub fn failed(error: &anyhow::Error) -> Self {
        Self::Failed(format!("{error:#}"))
    }
}

/// What the app's actions return.
pub type AppResult<T> = std::result::Result<T, AppError>;
