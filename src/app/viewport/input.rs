//! What the viewport is given each frame, from the latest published state: the figure
//! input (postures, paths, trail, companions), the HUD lines and the run labels.

use crate::sim::ground::HeelStrike;
use anyhow::Result;

use crate::render::stick::world_pose;
use crate::render::{Companion, FigureInput};
use crate::sim::{BipedModel, GaitParams, JOINT_NAMES, ModelParams, N};

use crate::app::GaitlabApp;
use crate::app::layout::LANE_M;
use crate::app::sim_link::thread::RunStatus;
use crate::app::style::colors::run_color;

/// The desired swing-tip path of a whole step (stance frame) and what it was built for.
pub(in crate::app) type SwingPathCache = ((GaitParams, ModelParams), Vec<[f64; 2]>);

impl GaitlabApp {
    /// The desired swing-tip path of a whole step in the stance frame, rebuilt only
    /// when the gait or the model changes (building a gait checks it along the path).
    fn desired_swing_path_local(&mut self) -> Vec<[f64; 2]> {
        let Some(applied) = self.link.latest.as_ref().map(|l| l.applied.clone()) else {
            return Vec::new();
        };
        let key = (applied.gait.clone(), applied.model);
        if let Some((k, path)) = &self.recording.swing_path_cache
            && *k == key
        {
            return path.clone();
        }
        let path: Vec<[f64; 2]> = applied
            .model
            .build()
            .ok()
            .and_then(|m| applied.gait.build(&m).ok())
            .map(|g| {
                let tc = g.period();
                (0..=100)
                    .map(|i| g.cartesian(tc * i as f64 / 100.0).1[0])
                    .collect()
            })
            .unwrap_or_default();
        self.recording.swing_path_cache = Some((key, path.clone()));
        path
    }

    /// The sample the view shows: the timeline's at its cursor while scrubbing, else
    /// the latest.
    pub(in crate::app) fn shown_sample(&self) -> Option<crate::sim::Sample> {
        match self.timeline.cursor {
            Some(t) => self.recording.main.timeline().nearest(t).copied(),
            None => self.link.latest.as_ref().and_then(|l| l.latest),
        }
    }

    /// What the stick figure shows of the shown sample.
    pub(in crate::app) fn figure_input(&mut self) -> FigureInput {
        let local_path = self.desired_swing_path_local();
        let Some(latest) = self.shown_sample() else {
            return FigureInput::default();
        };
        let Ok(model) = self.latest_model() else {
            return FigureInput::default();
        };
        let desired_swing_path = local_path
            .iter()
            .map(|p| [p[0] + latest.stance_x_m, p[1]])
            .collect();
        FigureInput {
            desired_swing_path,
            actual_swing_path: match self.timeline.cursor {
                // scrubbing: the swing tip's path so far in the shown step
                Some(t) => self
                    .recording
                    .main
                    .timeline()
                    .around(t, crate::app::plots::timeline::TIMELINE_S)
                    .iter()
                    .filter(|s| s.step == latest.step && s.t_s <= t + 1e-9)
                    .map(|s| s.swing_tip_world)
                    .collect(),
                None => self
                    .recording
                    .main
                    .recent()
                    .current_step()
                    .map(|s| s.swing_tip_world)
                    .collect(),
            },
            hip_path: self
                .recording
                .main
                .recent()
                .iter()
                .map(|s| s.hip_world)
                .collect(),
            // the trail up to the shown sample: it grows as a replay plays
            trail: if self.settings.overlays.trail {
                self.recording
                    .main
                    .trail(self.settings.trail_every_ms / 1000.0, latest.t_s)
            } else {
                Vec::new()
            },
            companions: self.companions(),
            ground: Some(crate::render::figure::ground_overlay(
                &latest,
                &self.link.config.feasibility,
            )),
            ..crate::render::stick::figure_of(&model, &latest)
        }
    }

    /// The main run's name beside its comparisons: its law and, beside a run on
    /// another gait, its own gait ("a person's gait · SMC boundary layer").
    pub(in crate::app) fn main_run_label(&self, applied: &crate::sim::Config) -> String {
        let own_gaits = self.link.comparisons.iter().any(|c| c.gait.is_some());
        if own_gaits && applied.gait.measured_source() {
            format!("a person's gait · {}", applied.controller.label())
        } else {
            applied.controller.label()
        }
    }

    fn companions(&self) -> Vec<Companion> {
        let Some(l) = &self.link.latest else {
            return Vec::new();
        };
        let main_hip_x = self.shown_sample().map(|s| s.hip_world[0]);
        l.tracks
            .iter()
            .enumerate()
            .filter_map(|(k, t)| {
                let s = match self.timeline.cursor {
                    Some(at) => *self.recording.tracks.get(k)?.timeline().nearest(at)?,
                    None => t.latest?,
                };
                // in lanes, a run on its own gait walks at its own pace: its lane follows
                // it, its hip under the main run's (its ruler says its own distance)
                let own_gait = self
                    .link
                    .comparisons
                    .get(k)
                    .is_some_and(|c| c.gait.is_some());
                let lane_shift_m = match main_hip_x {
                    Some(x) if self.settings.lanes && own_gait => x - s.hip_world[0],
                    _ => 0.0,
                };
                Some(Companion {
                    pose: world_pose(&s, false),
                    tint: run_color(k + 1, self.settings.dark),
                    lane_offset_m: if self.settings.lanes {
                        (k + 1) as f64 * LANE_M
                    } else {
                        0.0
                    },
                    lane_shift_m,
                    alpha: if self.settings.lanes { 1.0 } else { 0.6 },
                })
            })
            .collect()
    }

    /// The model the simulation runs (the edited one before the first publication).
    fn latest_model(&self) -> Result<BipedModel> {
        let model = self
            .link
            .latest
            .as_ref()
            .map(|l| l.applied.model)
            .unwrap_or(self.link.config.model);
        Ok(model.build()?)
    }

    /// The viewport's HUD lines (time, step, joint errors) and the failure warning.
    pub(in crate::app) fn hud(&self) -> (Vec<String>, Option<String>) {
        match &self.link.latest {
            Some(l) => {
                let timeline = match (self.timeline.cursor, self.timeline.replay) {
                    (None, _) => HudMode::Live,
                    (Some(_), false) => HudMode::Timeline,
                    (Some(_), true) => HudMode::Replay,
                };
                // a narrow viewport (presenter mode at 1024x640: 445 points) gets the
                // short lines, so that the HUD keeps clear of the figure
                let width = self.layout.viewport_rect.width();
                let compact = width > 0.0 && width < COMPACT_HUD_BELOW;
                let hud = hud_lines(
                    self.shown_sample().as_ref(),
                    &HudGait {
                        step_period_s: l.applied.gait.period_s(),
                        heel_strike: l
                            .applied
                            .ground
                            .heel_strike_for(l.applied.gait.measured_source()),
                    },
                    timeline,
                    compact,
                );
                let warning = match &l.status {
                    RunStatus::Failed(m) => Some(m.clone()),
                    _ => None,
                };
                (hud, warning)
            }
            None => (Vec::new(), None),
        }
    }

    /// Labels above the compared bipeds (main first); none when running alone.
    pub(in crate::app) fn run_labels(&self) -> Vec<(String, [f32; 4])> {
        self.link
            .latest
            .as_ref()
            .map(|l| {
                let mut v = Vec::new();
                if !l.tracks.is_empty() {
                    v.push((
                        self.main_run_label(&l.applied),
                        run_color(0, self.settings.dark),
                    ));
                    for (k, t) in l.tracks.iter().enumerate() {
                        v.push((t.label.clone(), run_color(k + 1, self.settings.dark)));
                    }
                }
                v
            })
            .unwrap_or_default()
    }
}

/// Below this viewport width, in points, the HUD's lines are the short ones: the long
/// ones (up to 42 characters of 13-point monospace, about 330 points) reach the
/// middle of a viewport narrower than twice that, where the biped stands (1024x640,
/// and presenter mode at 1280x800).
pub const COMPACT_HUD_BELOW: f32 = 720.0;

/// The most characters of a compact HUD line below the first (the first, with the
/// timeline's or the replay's mark, is as long as it is); the viewport keeps room for
/// them so that the figure stands still while the lines change.
pub const HUD_COMPACT_CHARS: usize = 22;
/// The same for the long lines (the relabeling's is 42).
pub const HUD_LONG_CHARS: usize = 42;

/// What the figure shows: the running simulation, or the timeline's cursor.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HudMode {
    /// The running simulation.
    Live,
    /// A paused instant of the record.
    Timeline,
    /// The record played back.
    Replay,
}

/// What the HUD needs of the gait walked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HudGait {
    /// T_c, s.
    pub step_period_s: f64,
    /// What heel strike does to the rates: reset, carried (a measured gait) or an
    /// impact (`ground.heel_strike`).
    pub heel_strike: HeelStrike,
}

/// A joint error in degrees for the HUD, 7 characters: three decimals, and below
/// 0.0005° (where they would read 0.000 or −0.000) two significant digits
/// ([`crate::app::style::number_text::signed`], the rule of every readout).
pub fn hud_error_deg(v: f64) -> String {
    format!("{:>7}", crate::app::style::number_text::signed(v, 3))
}

/// The HUD's lines for `sample` (none before the first): the time and step, the
/// phase (and, for 0.3 s after each step change, what the relabeling of eq. 13 did),
/// and each joint's error. `compact` drops the joints' names and shortens the
/// phase, for a narrow viewport; the numbers are the same.
pub fn hud_lines(
    sample: Option<&crate::sim::Sample>,
    gait: &HudGait,
    mode: HudMode,
    compact: bool,
) -> Vec<String> {
    let step_period_s = gait.step_period_s;
    let mut hud = vec![format!(
        "t {:.3} s  step {}",
        sample.map_or(0.0, |s| s.t_s),
        sample.map_or(1, |s| s.step + 1)
    )];
    match mode {
        HudMode::Live => {}
        HudMode::Timeline => hud[0].push_str("  · timeline"),
        HudMode::Replay => hud[0].push_str("  · replay"),
    }
    let Some(s) = sample else {
        return hud;
    };
    let leg = ["A", "B"][s.stance_leg.min(1)];
    hud.push(if compact {
        format!("stance leg {leg}")
    } else {
        format!("single support · stance leg {leg}")
    });
    let into_step = s.t_s - s.step as f64 * step_period_s;
    if s.step > 0 && into_step < 0.3 {
        hud.push(if compact {
            "relabeled (eq. 13)".into()
        } else {
            match gait.heel_strike {
                HeelStrike::Carry => "relabeled (eq. 13): legs swap, speed kept".into(),
                HeelStrike::Reset => "relabeled (eq. 13): legs swap, speed reset".into(),
                HeelStrike::Impact => "relabeled (eq. 13) after a foot impact".into(),
            }
        });
    }
    for i in 0..N {
        let e = format!("e{i} {}°", hud_error_deg(s.error[i].to_degrees()));
        hud.push(if compact {
            e
        } else {
            format!("{e}  {}", JOINT_NAMES[i])
        });
    }
    hud
}

#[cfg(test)]
mod tests {
    use super::*;

    const PAPER: HudGait = HudGait {
        step_period_s: 1.0,
        heel_strike: HeelStrike::Reset,
    };

    /// An error too small for three decimals reads in two significant digits, never
    /// −0.000 (issue 21.1).
    #[test]
    fn tiny_errors_are_read_not_rounded_away() {
        assert_eq!(hud_error_deg(0.0), "  0.000");
        assert_eq!(hud_error_deg(-0.0), "  0.000");
        assert_eq!(hud_error_deg(-1e-4), "-1.0e-4");
        assert_eq!(hud_error_deg(3.2e-6), "+3.2e-6");
        assert_eq!(hud_error_deg(0.705), " +0.705");
        assert_eq!(hud_error_deg(-12.5), "-12.500");
        for v in [1e-9, -1e-9, 4.9e-4, -4.9e-4, 5e-4, -5e-4] {
            let t = hud_error_deg(v);
            assert_eq!(t.chars().count(), 7, "{t}");
            assert!(
                t.trim_start().parse::<f64>().unwrap() != 0.0,
                "{v} reads {t}"
            );
        }
        // a measured gait keeps its rates at the switch, and says so
        let mut s = crate::app::test_sample(3.1);
        s.step = 3;
        let measured = HudGait {
            step_period_s: 1.0,
            heel_strike: HeelStrike::Carry,
        };
        assert_eq!(
            hud_lines(Some(&s), &measured, HudMode::Live, false)[2],
            "relabeled (eq. 13): legs swap, speed kept"
        );
        // and a rigid foot's impact says so
        let impact = HudGait {
            step_period_s: 1.0,
            heel_strike: HeelStrike::Impact,
        };
        assert_eq!(
            hud_lines(Some(&s), &impact, HudMode::Live, false)[2],
            "relabeled (eq. 13) after a foot impact"
        );
    }

    /// Wherever the HUD's long lines are used, the widest stays in the viewport's
    /// right half (the biped stands in the middle), 10 points from its edge.
    #[test]
    fn the_long_hud_stays_right_of_the_biped() {
        let mut s = crate::app::test_sample(3.1);
        s.step = 3;
        s.error = [-0.00123; N];
        let long = hud_lines(Some(&s), &PAPER, HudMode::Replay, false);
        let ctx = egui::Context::default();
        let mut out = ctx.run_ui(Default::default(), |ui| {
            let widest = long
                .iter()
                .map(|l| {
                    ui.painter()
                        .layout_no_wrap(
                            l.clone(),
                            egui::FontId::monospace(13.0),
                            egui::Color32::WHITE,
                        )
                        .size()
                        .x
                })
                .fold(0.0f32, f32::max);
            assert!(widest > 250.0, "{widest}");
            assert!(
                10.0 + widest < COMPACT_HUD_BELOW / 2.0,
                "{widest} points of HUD in half of {COMPACT_HUD_BELOW}"
            );
        });
        out.textures_delta.clear();
    }

    /// The HUD says the time, step, stance leg and each error; the compact lines say
    /// the same numbers in at most 22 characters, and the relabeling flashes for the
    /// first 0.3 s of each step after the first.
    #[test]
    fn the_hud_says_the_same_numbers_long_or_short() {
        let mut s = crate::app::test_sample(3.1);
        s.step = 3;
        s.stance_leg = 1;
        s.error = [0.001, -0.002, 0.003, -0.004, 0.0123];
        let long = hud_lines(Some(&s), &PAPER, HudMode::Timeline, false);
        let short = hud_lines(Some(&s), &PAPER, HudMode::Timeline, true);
        assert_eq!(long[0], "t 3.100 s  step 4  · timeline");
        assert_eq!(long[1], "single support · stance leg B");
        assert_eq!(short[1], "stance leg B");
        assert_eq!(long[2], "relabeled (eq. 13): legs swap, speed reset");
        assert_eq!(short[2], "relabeled (eq. 13)");
        assert_eq!(long[7], "e4  +0.705°  swing knee");
        assert_eq!(short[7], "e4  +0.705°");
        assert_eq!(long.len(), 8);
        assert_eq!(short.len(), 8);
        for (l, c) in long.iter().zip(&short) {
            assert!(
                l.starts_with(c.as_str()) || c.starts_with("stance") || c.starts_with("relabeled")
            );
        }
        assert!(
            short[1..]
                .iter()
                .all(|l| l.chars().count() <= HUD_COMPACT_CHARS),
            "{short:?}"
        );
        assert!(
            long.iter().all(|l| l.chars().count() <= HUD_LONG_CHARS),
            "{long:?}"
        );
        // past 0.3 s into the step, or in the first step, no flash
        s.t_s = 3.31;
        assert_eq!(hud_lines(Some(&s), &PAPER, HudMode::Live, true).len(), 7);
        s.step = 0;
        s.t_s = 0.1;
        assert_eq!(
            hud_lines(Some(&s), &PAPER, HudMode::Replay, true)[0],
            "t 0.100 s  step 1  · replay"
        );
        assert_eq!(hud_lines(Some(&s), &PAPER, HudMode::Live, true).len(), 7);
        assert_eq!(
            hud_lines(None, &PAPER, HudMode::Live, false),
            ["t 0.000 s  step 1"]
        );
    }
}
