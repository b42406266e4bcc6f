//! Talking to the simulation thread: pulling what it published into each run's
//! samples, and sending it edited parameters, play/pause and comparisons.

use crate::app::sim_link::messages::Comparison;
use crate::app::status_message::MessageKind;
use crate::sim::Config;

use crate::app::recording::run_samples::RunSamples;
use crate::app::sim_link::ENDLESS_STEPS;
use crate::app::sim_link::sample_ring::Pending;
use crate::app::sim_link::thread::SimCommand;
use crate::app::{GaitlabApp, panels};

impl GaitlabApp {
    /// Pulls what the simulation published since the last frame.
    pub(in crate::app) fn sync_from_sim(&mut self) {
        // never waits: the latest snapshot is loaded without a lock
        let read = self
            .link
            .sim
            .read_all(self.link.cursor, &self.link.track_cursors);
        let shared = read.shared;
        let tracks_changed = self.recording.tracks.len() != shared.tracks.len();
        if shared.generation != self.link.generation || tracks_changed {
            // a reset or new comparisons: start over from the first sample next frame
            self.link.generation = shared.generation;
            self.recording.main.clear();
            self.link.cursor = 0;
            self.link.track_cursors = vec![0; shared.tracks.len()];
            self.recording.tracks = (0..shared.tracks.len())
                .map(|_| RunSamples::default())
                .collect();
            self.close_segment(shared.applied.clone(), shared.tracks.len());
            self.timeline.to_end();
            self.link.latest = Some(shared);
            return;
        }
        if shared.applied != self.runs.segment.config {
            // a parameter change closes the run into the history
            self.close_segment(shared.applied.clone(), shared.tracks.len());
        }
        for (k, new_t) in read.tracks.into_iter().enumerate() {
            if let (Some(cursor), Some(run), Some(t)) = (
                self.link.track_cursors.get_mut(k),
                self.recording.tracks.get_mut(k),
                shared.tracks.get(k),
            ) {
                *cursor = (*cursor).max(t.first_seq) + new_t.len() as u64;
                if let Some(acc) = self.runs.segment.tracks.get_mut(k) {
                    for s in new_t.iter() {
                        acc.add(s);
                    }
                }
                run.take(new_t);
            }
        }
        self.link.cursor = self.link.cursor.max(shared.first_seq) + read.main.len() as u64;
        self.absorb(read.main);
        self.link.latest = Some(shared);
    }

    fn absorb(&mut self, new: Pending) {
        for s in new.iter() {
            self.runs.segment.add(s);
        }
        self.recording.main.take(new);
    }

    /// Validates the edited parameters and sends them if they changed and are valid.
    pub(in crate::app) fn send_config_if_valid(&mut self) {
        let mut c = self.link.config.clone();
        c.simulation.steps = if self.settings.endless {
            ENDLESS_STEPS
        } else {
            self.link.config.simulation.steps.max(1)
        };
        self.link.config.simulation.steps = c.simulation.steps;
        let check = panels::check_edit(&c);
        self.link.model_error = check.model_error.clone();
        self.link.gait_error = check.gait_error.clone();
        match after_edit(
            self.message.as_ref().map(|m| m.text.as_str()),
            check.other_error.as_deref(),
        ) {
            AfterEdit::Say(text) => self.refuse(text),
            AfterEdit::Clear => self.message = None,
            AfterEdit::Keep => {}
        }
        if !check.ok() {
            return;
        }
        if c != self.link.last_sent {
            self.link
                .sim
                .send(SimCommand::SetConfig(Box::new(c.clone())));
            self.link.last_sent = c;
        }
    }

    /// Takes `config` as the edited parameters, applies it and resets the run.
    pub(in crate::app) fn load_config(&mut self, config: Config, what: &str) {
        // a measured gait shows its curves: the Gait panel opens
        self.gait_panel.open_next_frame |= config.gait.measured_source();
        self.link.config = config;
        self.send_config_if_valid();
        self.link.sim.send(SimCommand::Reset);
        self.say(format!("loaded {what}"), MessageKind::Information);
    }

    /// Closes the run being recorded into the history (if long enough to keep) and
    /// starts recording `config`.
    pub(in crate::app) fn close_segment(&mut self, config: Config, tracks: usize) {
        let done = std::mem::replace(
            &mut self.runs.segment,
            crate::app::recording::history::Segment::new(config, tracks),
        );
        let id = self.runs.history.next_id();
        if let Some(entry) = done.close(id) {
            self.runs.history.push(entry);
        }
    }

    pub(in crate::app) fn set_playing(&mut self, on: bool) {
        self.playing = on;
        self.link.sim.send(SimCommand::Play(on));
    }

    /// Pauses and advances one RK4 step.
    pub(in crate::app) fn single_step(&mut self) {
        self.playing = false;
        self.link.sim.send(SimCommand::Step);
    }

    /// Sets the controllers that run beside the main one (resets every run).
    pub fn set_comparisons(&mut self, list: Vec<Comparison>) {
        self.link.comparisons = list.clone();
        self.link.sim.send(SimCommand::SetComparisons(list));
    }
}

/// What an edit does to the status bar.
#[derive(Debug, PartialEq)]
pub(in crate::app) enum AfterEdit {
    /// Say why the edit was refused.
    Say(String),
    /// Take away a refusal left by an earlier edit: the value refused while it was
    /// typed (0 on the way to 0.01) is fixed.
    Clear,
    /// Leave the message as it is (not a refusal).
    Keep,
}

/// The status bar after an edit, given its `current` message and the edit's
/// `refusal`, if any.
pub(in crate::app) fn after_edit(current: Option<&str>, refusal: Option<&str>) -> AfterEdit {
    const REFUSED: &str = "not applied: ";
    match refusal {
        Some(e) => AfterEdit::Say(format!("{REFUSED}{e}")),
        None if current.is_some_and(|m| m.starts_with(REFUSED)) => AfterEdit::Clear,
        None => AfterEdit::Keep,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Typing 0.01 passes through 0: the refusal of the 0 goes when 0.01 is applied,
    /// and a message that is not a refusal stays.
    #[test]
    fn a_valid_edit_clears_the_refusal_of_the_one_before() {
        let refusal = "controller.phi[0]: must be > 0 (got 0)";
        let said = match after_edit(None, Some(refusal)) {
            AfterEdit::Say(t) => t,
            other => panic!("{other:?}"),
        };
        assert_eq!(said, format!("not applied: {refusal}"));
        assert_eq!(after_edit(Some(&said), None), AfterEdit::Clear);
        assert_eq!(after_edit(Some("loaded case1"), None), AfterEdit::Keep);
        assert_eq!(after_edit(None, None), AfterEdit::Keep);
    }
}
