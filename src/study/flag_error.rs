//! A refused command-line value, with the flag to blame: what a sweep or a tuning
//! says when it cannot be set up (the CLI prints it and exits 2; the app shows it
//! beside the field).

/// A value refused, with the flag it came from and what to change.
#[derive(Clone, Debug, PartialEq)]
pub struct FlagError {
    /// `--x`, `--params`, `--bounds`, ...
    pub flag: &'static str,
    /// Why, and what to change.
    pub message: String,
}

impl std::fmt::Display for FlagError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.flag, self.message)
    }
}

impl std::error::Error for FlagError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn it_reads_flag_colon_message() {
        let e = FlagError {
            flag: "--x",
            message: "no such field".into(),
        };
        assert_eq!(e.to_string(), "--x: no such field");
    }
}
