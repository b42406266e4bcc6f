//! What a study refuses, by kind ([`StudyError`]): a key, a command-line spec, a
//! configuration, shards that do not merge, a CSV line. Its message is what the CLI
//! prints and the app shows beside the field (the same words as before it was typed).

/// A study's refusal, by what was refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum StudyError {
    /// A dotted key (`controller.lambda[3]`) that names no numeric field, with the
    /// closest valid keys.
    Key(String),
    /// A command-line spec that cannot be read: `spec` names it (`axis`, `bound`,
    /// `objective`, `budget`, `shard`).
    Spec {
        /// Which spec: `axis` (`KEY=FROM:TO:N`), `bound` (`KEY=LO:HI`), `objective`
        /// (`METRIC=WEIGHT,...`), `budget`, `shard` (`K/N`), `map line`.
        spec: &'static str,
        /// Why, and what to change.
        message: String,
    },
    /// A configuration the study's values do not make: it does not parse, or it is
    /// written back wrong.
    Config(String),
    /// Shards that do not merge into one map.
    Merge(String),
    /// A CSV line that cannot be read.
    Csv(String),
}

impl StudyError {
    /// A spec's refusal.
    pub fn spec(spec: &'static str, message: impl Into<String>) -> Self {
        Self::Spec {
            spec,
            message: message.into(),
        }
    }

    /// Why, and what to change: the words the CLI prints.
    pub fn message(&self) -> &str {
        match self {
            Self::Key(m) | Self::Config(m) | Self::Merge(m) | Self::Csv(m) => m,
            Self::Spec { message, .. } => message,
        }
    }
}

impl std::fmt::Display for StudyError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.message())
    }
}

impl std::error::Error for StudyError {}

impl From<StudyError> for String {
    fn from(e: StudyError) -> Self {
        e.message().to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_kind_says_its_message_and_nothing_else() {
        let cases = [
            StudyError::Key("unknown key 'kp'".into()),
            StudyError::spec("axis", "N must be 1 to 1000"),
            StudyError::Config("no such field".into()),
            StudyError::Merge("part 2 of 3 is missing".into()),
            StudyError::Csv("an unclosed quote".into()),
        ];
        let words = [
            "unknown key 'kp'",
            "N must be 1 to 1000",
            "no such field",
            "part 2 of 3 is missing",
            "an unclosed quote",
        ];
        for (e, w) in cases.iter().zip(words) {
            assert_eq!(e.to_string(), w);
            assert_eq!(e.message(), w);
            assert_eq!(String::from(e.clone()), w);
        }
        assert!(matches!(cases[1], StudyError::Spec { spec: "axis", .. }));
    }
}
