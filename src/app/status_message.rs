//! What the status bar says: a message of a kind (information, an error, or the refusal
//! of an edit), since when, and whether a refusal has been logged.
//!
//! An edit's refusal is logged to stderr only once it has stood for
//! [`REFUSAL_LOG_AFTER`]: typing 0.01 into φ passes through 0, whose refusal is gone a
//! keystroke later and is no refusal to log (issue 36.7).

use std::time::{Duration, Instant};

/// How long an edit's refusal stands before it is logged.
pub const REFUSAL_LOG_AFTER: Duration = Duration::from_millis(1500);

/// What kind of message the status bar shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MessageKind {
    /// Something done (a file written, a preset loaded).
    Information,
    /// Something that failed.
    Error,
    /// An edit the panels did not apply; `logged` once it has stood long enough to log.
    Refusal {
        /// Whether it went to the log.
        logged: bool,
    },
}

/// The status bar's message.
#[derive(Clone, Debug, PartialEq)]
pub struct StatusMessage {
    /// What it says.
    pub text: String,
    /// Its kind.
    pub kind: MessageKind,
    /// When it was first said.
    pub since: Instant,
}

impl StatusMessage {
    /// A message said now.
    pub fn new(text: String, kind: MessageKind) -> Self {
        Self {
            text,
            kind,
            since: Instant::now(),
        }
    }

    /// Whether it is shown in the colour of a failure.
    pub fn is_error(&self) -> bool {
        !matches!(self.kind, MessageKind::Information)
    }

    /// Whether it is an edit's refusal.
    pub fn is_refusal(&self) -> bool {
        matches!(self.kind, MessageKind::Refusal { .. })
    }

    /// The text to log now, once: a refusal that has stood for [`REFUSAL_LOG_AFTER`]
    /// at `now`.
    pub fn take_log(&mut self, now: Instant) -> Option<&str> {
        match self.kind {
            MessageKind::Refusal { logged: false }
                if now.duration_since(self.since) >= REFUSAL_LOG_AFTER =>
            {
                self.kind = MessageKind::Refusal { logged: true };
                Some(&self.text)
            }
            _ => None,
        }
    }
}

/// The message after a refusal `text`: the one standing when it already says the same
/// (its time kept, so that a refusal re-sent by every frame of an edit still comes to
/// be logged), else the new refusal.
pub fn refusal(current: Option<StatusMessage>, text: String) -> StatusMessage {
    match current {
        Some(m) if m.is_refusal() && m.text == text => m,
        _ => StatusMessage::new(text, MessageKind::Refusal { logged: false }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A refusal fixed within the delay is never logged; one that stands is logged once.
    #[test]
    fn a_passing_refusal_is_not_logged_and_a_standing_one_is_once() {
        let t0 = Instant::now();
        let mut m = refusal(
            None,
            "not applied: controller.phi[0]: must be > 0 (got 0)".into(),
        );
        m.since = t0;
        assert_eq!(m.take_log(t0 + Duration::from_millis(200)), None);
        // the same refusal said again keeps its time
        let mut again = refusal(Some(m.clone()), m.text.clone());
        assert_eq!(again.since, t0);
        assert!(again.take_log(t0 + REFUSAL_LOG_AFTER).is_some());
        assert_eq!(again.take_log(t0 + 2 * REFUSAL_LOG_AFTER), None, "once");
        // another refusal starts its own clock
        let other = refusal(
            Some(again),
            "not applied: controller.k[0]: must be >= 0".into(),
        );
        assert!(other.since > t0);
        assert_eq!(other.kind, MessageKind::Refusal { logged: false });
        // information and errors are logged when said, not here
        let mut info = StatusMessage::new("loaded case1".into(), MessageKind::Information);
        info.since = t0;
        assert_eq!(info.take_log(t0 + 10 * REFUSAL_LOG_AFTER), None);
        assert!(!info.is_error() && other.is_error() && other.is_refusal());
    }
}
