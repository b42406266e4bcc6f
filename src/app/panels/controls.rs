//! The left panel: run controls, gains, comparisons, disturbance, plant, gait, model
//! and presets. The parameter editors themselves live in [`crate::app::panels`].

use crate::app::sim_link::messages::Comparison;
use crate::app::status_message::MessageKind;
use egui::RichText;

use crate::sim::gait::GaitSource;
use crate::sim::{Config, ControllerKind};

use crate::app::sim_link::thread::{SimCommand, Speed};
use crate::app::style::colors::RUN_COLOR_COUNT;
use crate::app::{GaitlabApp, panels};

impl GaitlabApp {
    pub(in crate::app) fn controls(&mut self, ui: &mut egui::Ui) {
        let mut changed = false;
        egui::CollapsingHeader::new(RichText::new("Run").strong())
            .default_open(true)
            .show(ui, |ui| changed |= self.run_ui(ui));
        egui::CollapsingHeader::new(RichText::new("Controller and gains").strong())
            .default_open(true)
            .show(ui, |ui| {
                changed |=
                    panels::gains_ui(ui, &mut self.link.config, &mut self.settings.same_gains);
                ui.small("Gains, controller and disturbance apply at once.");
            });
        egui::CollapsingHeader::new(RichText::new("Compare").strong())
            .default_open(false)
            .show(ui, |ui| self.compare_ui(ui));
        egui::CollapsingHeader::new(RichText::new("Disturbance (eq. 50)").strong())
            .default_open(true)
            .show(ui, |ui| {
                changed |= panels::disturbance_ui(ui, &mut self.link.config);
            });
        egui::CollapsingHeader::new(RichText::new("Plant and actuators").strong())
            .default_open(false)
            .show(ui, |ui| {
                ui.small("What the real biped has that the controller's model does not. Plant: from the next step; limits: at once.");
                changed |= panels::plant_ui(ui, &mut self.link.config);
            });
        egui::CollapsingHeader::new(RichText::new("Hardware: the controller on a computer").strong())
            .id_salt("hardware")
            .default_open(false)
            .show(ui, |ui| {
                ui.small("A sample rate, a delay, sensors and a motor lag: what the paper's continuous laws leave out. Changes restart the run.");
                changed |= panels::hardware_ui(ui, &mut self.link.config);
            });
        let open_gait = std::mem::take(&mut self.gait_panel.open_next_frame);
        let leg_a_pct = self.leg_a_cycle_pct();
        egui::CollapsingHeader::new(RichText::new("Gait").strong())
            .default_open(false)
            .open(open_gait.then_some(true))
            .show(ui, |ui| {
                let period = self.link.config.gait.period_s();
                let switched = panels::gait_source_ui(ui, &mut self.link.config.gait);
                if self.link.config.gait.source == GaitSource::Table {
                    changed |= panels::measured_gait_ui(
                        ui,
                        &mut self.link.config,
                        &mut self.gait_panel.view,
                        leg_a_pct,
                    );
                } else {
                    ui.small("Section III; applies from the next step.");
                    changed |= panels::gait_ui(
                        ui,
                        &mut self.link.config.gait,
                        &self.link.config.model,
                        &mut self.settings.periodic_gait,
                        self.link.gait_error.as_deref(),
                        Some(&self.link.last_sent.gait),
                    );
                }
                // another gait or another step time: walked from its start
                if switched || self.link.config.gait.period_s() != period {
                    let mut config = self.link.config.clone();
                    match config.start_on_gait() {
                        Ok(()) => self.load_config(config, "the gait, from its start"),
                        Err(e) => self.say(format!("not applied: {e}"), MessageKind::Error),
                    }
                    changed = false;
                }
            });
        egui::CollapsingHeader::new(RichText::new("Ground").strong())
            .default_open(false)
            .show(ui, |ui| {
                let keeps_rates = self.link.config.gait.source == GaitSource::Table;
                changed |= panels::ground_ui(ui, &mut self.link.config, keeps_rates);
            });
        egui::CollapsingHeader::new(RichText::new("Model (Table II)").strong())
            .default_open(false)
            .show(ui, |ui| {
                ui.small("Applies from the next step.");
                changed |= panels::model_ui(
                    ui,
                    &mut self.link.config.model,
                    self.link.model_error.as_deref(),
                );
            });
        egui::CollapsingHeader::new(RichText::new("Presets").strong())
            .default_open(true)
            .show(ui, |ui| self.presets_ui(ui));
        if changed {
            self.send_config_if_valid();
        }
    }

    /// Where leg A is in its gait cycle now, %: its step's share of the cycle's half it
    /// is in (0-50 % in stance, 50-100 % in swing).
    fn leg_a_cycle_pct(&self) -> Option<f64> {
        let l = self.link.latest.as_ref()?;
        let s = l.latest.as_ref()?;
        let tc = l.applied.gait.period_s();
        let into_step = (s.t_s - s.step as f64 * tc).clamp(0.0, tc);
        let half = 50.0 * into_step / tc;
        Some(if s.stance_leg == 0 { half } else { half + 50.0 })
    }

    /// Play, step, reset, speed, steps and dt; true when the parameters changed.
    fn run_ui(&mut self, ui: &mut egui::Ui) -> bool {
        self.run_buttons(ui);
        self.speed_row(ui);
        let mut changed = self.length_row(ui);
        changed |= self.integration_rows(ui);
        changed
    }

    /// Play or Pause, Step, Reset.
    fn run_buttons(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            let label = if self.playing { "Pause" } else { "Play" };
            if ui.button(label).on_hover_text("Space").clicked() {
                self.set_playing(!self.playing);
            }
            if ui
                .button("Step")
                .on_hover_text("One RK4 step (Right arrow)")
                .clicked()
            {
                self.single_step();
            }
            if ui
                .button("Reset")
                .on_hover_text("Back to the initial state (R)")
                .clicked()
            {
                self.link.sim.send(SimCommand::Reset);
            }
        });
    }

    /// The speed slider and "max".
    fn speed_row(&mut self, ui: &mut egui::Ui) {
        // wrapped rows: in a narrow panel (presenter mode at 1024x640) they break
        // instead of widening the panel past its 30% of the window
        ui.horizontal_wrapped(|ui| {
            let mut speed_changed = ui
                .add_enabled(
                    !self.settings.max_speed,
                    egui::Slider::new(&mut self.settings.speed, 0.05..=10.0)
                        .logarithmic(true)
                        .text("speed ×"),
                )
                .on_hover_text("Simulated time per wall time: 0.05× slow motion to 10×")
                .changed();
            speed_changed |= ui
                .checkbox(&mut self.settings.max_speed, "max")
                .on_hover_text("As fast as possible")
                .changed();
            if speed_changed {
                self.link
                    .sim
                    .send(SimCommand::SetSpeed(if self.settings.max_speed {
                        Speed::AsFastAsPossible
                    } else {
                        Speed::Factor(self.settings.speed)
                    }));
            }
        });
    }

    /// Endless, Pause at step change and the steps; true when the parameters changed.
    fn length_row(&mut self, ui: &mut egui::Ui) -> bool {
        let mut changed = false;
        ui.horizontal_wrapped(|ui| {
            changed |= ui.checkbox(&mut self.settings.endless, "Endless").changed();
            if ui
                .checkbox(&mut self.settings.pause_at_step, "Pause at step change")
                .on_hover_text(
                    "Pause right after each relabeling (eq. 13): the legs have swapped roles \
                     and the velocities were reset",
                )
                .changed()
            {
                self.link
                    .sim
                    .send(SimCommand::PauseAtStepChange(self.settings.pause_at_step));
            }
            if !self.settings.endless {
                let mut steps = self.link.config.simulation.steps.min(10_000) as u32;
                if ui
                    .add(
                        egui::DragValue::new(&mut steps)
                            .range(1..=10_000)
                            .suffix(" steps"),
                    )
                    .on_hover_text("Steps to walk")
                    .changed()
                {
                    self.link.config.simulation.steps = steps as usize;
                    changed = true;
                }
            }
        });
        changed
    }

    /// dt and the integrator (on reset); true when they changed.
    fn integration_rows(&mut self, ui: &mut egui::Ui) -> bool {
        let mut changed = false;
        let mut dt_ms = self.link.config.simulation.dt_s * 1000.0;
        if panels::number(
            ui,
            "dt",
            &mut dt_ms,
            0.1..=10.0,
            "ms",
            "Integrator time step; applies on reset (default 1 ms)",
        ) {
            self.link.config.simulation.dt_s = dt_ms / 1000.0;
            changed = true;
        }
        ui.horizontal(|ui| {
            ui.label("integrator");
            let current = self.link.config.simulation.integrator;
            egui::ComboBox::from_id_salt("integrator")
                .selected_text(current.label())
                .show_ui(ui, |ui| {
                    for kind in crate::sim::Integrator::ALL {
                        if ui
                            .selectable_label(current == kind, kind.label())
                            .on_hover_text(format!(
                                "order {}, {} evaluation(s) of the closed loop per step",
                                kind.order(),
                                kind.stages()
                            ))
                            .clicked()
                            && current != kind
                        {
                            self.link.config.simulation.integrator = kind;
                            changed = true;
                        }
                    }
                })
                .response
                .on_hover_text("Integration scheme; applies on reset (default RK4)");
        });
        changed
    }

    /// Controllers beside the main one.
    fn compare_ui(&mut self, ui: &mut egui::Ui) {
        ui.small("Run other controllers beside this one, in lock step, on the same gait, disturbance and plant.");
        ui.horizontal_wrapped(|ui| {
            for kind in ControllerKind::ALL {
                if ui
                    .button(format!("+ {}", kind.label()))
                    .on_hover_text("Add this law (with the gains above) to the comparison")
                    .clicked()
                    && self.link.comparisons.len() < RUN_COLOR_COUNT - 1
                {
                    let mut c = self.link.config.controller;
                    c.kind = kind;
                    let mut list = self.link.comparisons.clone();
                    list.push(Comparison::law(kind.label(), c));
                    self.set_comparisons(list);
                }
            }
        });
        ui.horizontal(|ui| {
            if ui
                .button("CTC vs SMC")
                .on_hover_text("Main: CTC; beside it: SMC with boundary layer")
                .clicked()
            {
                self.link.config.controller.kind = ControllerKind::Ctc;
                self.send_config_if_valid();
                let mut smc = self.link.config.controller;
                smc.kind = ControllerKind::SmcBoundaryLayer;
                self.set_comparisons(vec![Comparison::law("SMC boundary layer", smc)]);
            }
            if ui
                .button("CTC vs SMC vs Adaptive")
                .on_hover_text(
                    "Main: CTC; beside it: SMC with boundary layer and the adaptive law \
                     (Slotine-Li), which learns what the model does not know",
                )
                .clicked()
            {
                self.link.config.controller.kind = ControllerKind::Ctc;
                self.send_config_if_valid();
                self.set_comparisons(Comparison::laws(three_laws(&self.link.config.controller)));
            }
            if ui
                .button("continuous vs 1 kHz vs 250 Hz")
                .on_hover_text(
                    "Main: this law as the paper runs it (continuous, exact state); beside it \
                     the same law and gains on a 1 kHz and a 250 Hz clock",
                )
                .clicked()
            {
                self.compare_rates();
            }
            if !self.link.comparisons.is_empty() && ui.button("Clear").clicked() {
                self.set_comparisons(Vec::new());
            }
            ui.checkbox(&mut self.settings.lanes, "lanes")
                .on_hover_text("One lane per biped instead of overlaying them");
        });
    }

    /// The presets and a preset file.
    fn presets_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            for (name, _) in crate::sim::config::PRESETS {
                if ui
                    .button(name)
                    .on_hover_text("Load this preset and reset")
                    .clicked()
                {
                    match Config::preset(name) {
                        Ok(c) => self.load_config(c, name),
                        Err(e) => self.say(e.to_string(), MessageKind::Error),
                    }
                }
            }
        });
        ui.horizontal(|ui| {
            if ui.button("Open…").clicked() {
                self.menu_open_preset(false);
            }
            if ui.button("Save…").clicked() {
                self.menu_file(
                    ui.ctx(),
                    crate::app::files::save_paths::FileAction::SavePreset,
                );
            }
        });
    }
}

impl GaitlabApp {
    /// The main law continuous (the clock, its sensors and the lag off), and the same
    /// law and gains at 1 kHz and 250 Hz beside it.
    fn compare_rates(&mut self) {
        let c = &mut self.link.config;
        c.controller.rate_hz = 0.0;
        c.controller.delay_s = 0.0;
        c.sensors = crate::sim::SensorParams::default();
        c.actuators.bandwidth_hz = 0.0;
        self.send_config_if_valid();
        let list = clock_comparisons(&self.link.config.controller, &[1000.0, 250.0]);
        self.set_comparisons(Comparison::laws(list));
    }
}

/// The law of `controller` on each clock of `rates_hz`, labelled by its law and rate.
pub(in crate::app) fn clock_comparisons(
    controller: &crate::sim::ControllerParams,
    rates_hz: &[f64],
) -> Vec<(String, crate::sim::ControllerParams)> {
    rates_hz
        .iter()
        .map(|&rate_hz| {
            let mut c = *controller;
            c.rate_hz = rate_hz;
            if rate_hz == 0.0 {
                c.delay_s = 0.0;
            }
            let label = if rate_hz > 0.0 {
                c.label()
            } else {
                format!("{} continuous", c.kind.label())
            };
            (label, c)
        })
        .collect()
}

/// SMC with boundary layer and the adaptive law beside a main CTC run, with the gains
/// of `controller`.
pub(in crate::app) fn three_laws(
    controller: &crate::sim::ControllerParams,
) -> Vec<(String, crate::sim::ControllerParams)> {
    [ControllerKind::SmcBoundaryLayer, ControllerKind::Adaptive]
        .into_iter()
        .map(|kind| {
            let mut c = *controller;
            c.kind = kind;
            (kind.label().to_string(), c)
        })
        .collect()
}
