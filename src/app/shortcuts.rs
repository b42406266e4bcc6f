//! Keyboard shortcuts: Ctrl+S screenshot, Ctrl+E CSV (saved at once, no dialog, to
//! the last path used, numbered on: `gaitlab-window-2.png`, ...); when no text field has the
//! keyboard, Space play/pause, R reset, L lessons, and the timeline's keys (they
//! pause first): Left/Right 10 ms, Shift+Left/Right one walking step, Home/End.

use egui::{Key, KeyboardShortcut, Modifiers};

use super::GaitlabApp;
use crate::app::files::save_paths::FileAction;
use crate::app::sim_link::thread::SimCommand;
use crate::app::windows::window::AppWindow;

impl GaitlabApp {
    pub(super) fn shortcuts(&mut self, ctx: &egui::Context) {
        let save = KeyboardShortcut::new(Modifiers::COMMAND, Key::S);
        let csv = KeyboardShortcut::new(Modifiers::COMMAND, Key::E);
        if ctx.input_mut(|i| i.consume_shortcut(&save)) {
            self.quick_save(ctx, FileAction::WindowPng);
        }
        if ctx.input_mut(|i| i.consume_shortcut(&csv)) {
            self.quick_save(ctx, FileAction::Csv);
        }
        if ctx.egui_wants_keyboard_input() {
            return;
        }
        let (space, right, left, shift, home, end, r, l) = ctx.input(|i| {
            (
                i.key_pressed(Key::Space),
                i.key_pressed(Key::ArrowRight),
                i.key_pressed(Key::ArrowLeft),
                i.modifiers.shift,
                i.key_pressed(Key::Home),
                i.key_pressed(Key::End),
                i.key_pressed(Key::R) && i.modifiers.is_none(),
                i.key_pressed(Key::L) && i.modifiers.is_none(),
            )
        });
        if right || left || home || end {
            self.timeline_key(right, left, shift, home);
        }
        if l {
            let open = self.windows.lessons.is_open();
            self.windows.lessons.set_open(!open);
        }
        if ctx.input(|i| i.key_pressed(Key::H) && i.modifiers.is_none()) {
            let open = self.windows.history.is_open();
            self.windows.history.set_open(!open);
        }
        if space {
            self.timeline.to_end();
            self.set_playing(!self.playing);
        }
        if r {
            self.link.sim.send(SimCommand::Reset);
        }
    }

    /// A timeline key: the run pauses, and the cursor moves over what was recorded
    /// (10 ms, or one walking step with Shift; Home/End to the ends). Right at the
    /// live end advances the paused simulation 10 ms.
    fn timeline_key(&mut self, right: bool, left: bool, shift: bool, home: bool) {
        if self.playing {
            self.set_playing(false);
        }
        let range = self.recording.main.timeline().range();
        let step_s = self
            .link
            .latest
            .as_ref()
            .map_or(self.link.config.gait.period_s(), |l| {
                l.applied.gait.period_s()
            });
        let by = if shift {
            step_s
        } else {
            crate::app::plots::timeline::KEY_STEP_S
        };
        let request = if home {
            self.timeline.to_start(range);
            None
        } else if right {
            self.timeline.step(by, range)
        } else if left {
            self.timeline.step(-by, range)
        } else {
            self.timeline.to_end();
            None
        };
        if let Some(crate::app::plots::timeline::TimelineRequest::Advance(dt)) = request
            && !shift
        {
            let rk4 = self
                .link
                .latest
                .as_ref()
                .map_or(self.link.config.simulation.dt_s, |l| {
                    l.applied.simulation.dt_s
                });
            let n = (dt / rk4).round().clamp(1.0, 100.0) as usize;
            for _ in 0..n {
                self.link.sim.send(SimCommand::Step);
            }
        }
    }
}
