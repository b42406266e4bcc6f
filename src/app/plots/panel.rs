//! The plots panel: the timeline above the plots of the main run and the compared
//! ones.

use crate::app::plots::timeline;
use crate::app::style::colors;
use crate::app::*;

impl GaitlabApp {
    /// The timeline and the plots of the main run and the compared ones, scrolling as
    /// one where the panel is short ([`plots::panel_scroll`]).
    pub(in crate::app) fn plots_panel(
        &mut self,
        ui: &mut egui::Ui,
    ) -> Option<plots::PlotFileRequest> {
        plots::panel_scroll(ui, |ui| self.plots_panel_contents(ui))
    }

    fn plots_panel_contents(&mut self, ui: &mut egui::Ui) -> Option<plots::PlotFileRequest> {
        if timeline::timeline_ui(
            ui,
            &mut self.timeline,
            self.recording.main.timeline().range(),
            self.playing,
        ) == Some(timeline::TimelineRequest::Live)
        {
            self.set_playing(true);
        }
        let mut others: Vec<plots::TrackView<'_>> = Vec::new();
        if let Some(l) = &self.link.latest {
            for (k, (t, b)) in l.tracks.iter().zip(&self.recording.tracks).enumerate() {
                others.push(plots::TrackView {
                    label: t.label.clone(),
                    buffer: b.recent(),
                    running: self
                        .runs
                        .segment
                        .tracks
                        .get(k)
                        .cloned()
                        .unwrap_or_else(|| t.running.clone()),
                    failed: t.failed.clone(),
                    color: colors::run_color(k + 1, self.settings.dark),
                });
            }
        }
        let main_label = self
            .link
            .latest
            .as_ref()
            .map(|l| self.main_run_label(&l.applied))
            .unwrap_or_default();
        let main = self.link.latest.as_ref().map(|l| plots::TrackView {
            label: main_label,
            buffer: self.recording.main.recent(),
            running: self.runs.segment.metrics.clone(),
            failed: match &l.status {
                RunStatus::Failed(m) => Some(m.clone()),
                _ => None,
            },
            color: colors::run_color(0, self.settings.dark),
        });
        self.plot_context
            .update(&self.link.config, self.timeline.cursor);
        let Some(t) = self.timeline.cursor else {
            return plots::plots_ui(
                ui,
                self.recording.main.recent(),
                main.as_ref(),
                &others,
                &mut self.settings,
                &self.plot_context,
            );
        };
        // scrubbing: the plots show the window around the cursor, from the timeline
        let window = self.settings.plot_window_s;
        let around = |b: &timeline::TimelineBuffer| {
            let mut p = PlotBuffer::default();
            p.extend(b.around(t, window));
            p
        };
        let main_buf = around(self.recording.main.timeline());
        let track_bufs: Vec<PlotBuffer> = self
            .recording
            .tracks
            .iter()
            .map(|r| around(r.timeline()))
            .collect();
        let main = main.map(|m| plots::TrackView {
            buffer: &main_buf,
            ..m
        });
        let others: Vec<plots::TrackView<'_>> = others
            .into_iter()
            .zip(&track_bufs)
            .map(|(o, b)| plots::TrackView { buffer: b, ..o })
            .collect();
        plots::plots_ui(
            ui,
            &main_buf,
            main.as_ref(),
            &others,
            &mut self.settings,
            &self.plot_context,
        )
    }
}
