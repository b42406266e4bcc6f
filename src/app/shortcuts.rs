//! Keyboard shortcuts: Ctrl+S screenshot, Ctrl+E CSV; when no text field has the
//! keyboard, Space play/pause, Right one step, R reset.

use egui::{Key, KeyboardShortcut, Modifiers};

use super::GaitlabApp;
use super::files::ShotKind;
use super::sim_thread::SimCommand;

impl GaitlabApp {
    pub(super) fn shortcuts(&mut self, ctx: &egui::Context) {
        let save = KeyboardShortcut::new(Modifiers::COMMAND, Key::S);
        let csv = KeyboardShortcut::new(Modifiers::COMMAND, Key::E);
        if ctx.input_mut(|i| i.consume_shortcut(&save)) {
            self.menu_screenshot(ctx, ShotKind::Window);
        }
        if ctx.input_mut(|i| i.consume_shortcut(&csv)) {
            self.menu_csv();
        }
        if ctx.egui_wants_keyboard_input() {
            return;
        }
        let (space, right, r, l) = ctx.input(|i| {
            (
                i.key_pressed(Key::Space),
                i.key_pressed(Key::ArrowRight),
                i.key_pressed(Key::R) && i.modifiers.is_none(),
                i.key_pressed(Key::L) && i.modifiers.is_none(),
            )
        });
        if l {
            self.show_lessons = !self.show_lessons;
        }
        if space {
            self.set_playing(!self.playing);
        }
        if right {
            self.single_step();
        }
        if r {
            self.sim.send(SimCommand::Reset);
        }
    }
}
