//! The status bar: time, step, run state, real-time factor, frame rate, dt, the
//! controller, a pending-change note and the last message.

use egui::{Color32, RichText};

use super::GaitlabApp;
use crate::app::sim_link::thread::RunStatus;

impl GaitlabApp {
    pub(super) fn status_bar(&mut self, ui: &mut egui::Ui, fps: f64) {
        // wraps on a narrow window rather than cutting the message off
        ui.horizontal_wrapped(|ui| {
            if let Some(l) = &self.link.latest {
                let s = l.latest;
                let status = match &l.status {
                    RunStatus::Playing => "playing".to_string(),
                    RunStatus::Paused => "paused".to_string(),
                    RunStatus::Finished => "finished".to_string(),
                    RunStatus::Failed(_) => "stopped".to_string(),
                };
                // the time shown: the cursor's while scrubbing or replaying
                let (t, what) =
                    crate::app::plots::timeline::shown_time(s.map_or(0.0, |s| s.t_s), &self.timeline);
                let t_text = if what == "live" {
                    format!("t = {t:8.3} s")
                } else {
                    format!("t = {t:8.3} s ({what})")
                };
                ui.monospace(format!(
                    "{t_text}   step {:>3}   {:<8}   real-time ×{:6.2}   {:5.1} fps   dt {} ms {}   {}",
                    s.map(|s| s.step + 1).unwrap_or(1),
                    status,
                    l.real_time_factor,
                    fps,
                    l.dt_s * 1000.0,
                    l.applied.simulation.integrator.label(),
                    l.applied.controller.label(),
                ));
                // what waits in amber, what the simulation refused in red
                for change in &l.pending {
                    let color = if change.is_refusal() {
                        Color32::from_rgb(235, 80, 80)
                    } else {
                        Color32::from_rgb(230, 180, 60)
                    };
                    ui.label(RichText::new(change.to_string()).color(color));
                }
            }
            if let Some(m) = &self.message
                && m.since.elapsed().as_secs() < 12
            {
                let text = &m.text;
                let color = if m.is_error() {
                    Color32::from_rgb(235, 80, 80)
                } else {
                    Color32::from_rgb(120, 200, 120)
                };
                ui.label(RichText::new(text).color(color));
            }
        });
    }
}
