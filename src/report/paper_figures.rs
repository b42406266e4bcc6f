//! The paper's figures, drawn from the runs of [`super::cases`]: the stick diagrams
//! (gaitlab's own renderer, Fig. 7, 15, 17), Case 1's tracking and torques (Fig. 8-13),
//! Case 2's disturbance and errors (Fig. 14, 16, 18), CTC against SMC per joint, and
//! whether a real foot could hold each gait (the centre of pressure against the sole,
//! and the longest step that stands). Each writes its PNGs under `figures/` and
//! returns their relative paths, in the order the handout shows them.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};

use crate::export;
use crate::render::headless::{Headless, png_bytes};
use crate::render::{Palette, stick};
use crate::sim::{self, Config, JOINT_NAMES, N, Sample};

use super::cases::{CASES, Case, CaseRun, STEP_COUNTS, file_stem, find};
use super::figures::{self, Panel, Series};

/// Colours of q0..q4 in the figures (also used by the tests).
pub const JOINT_RGB: [[u8; 3]; N] = [
    [214, 39, 40],
    [44, 160, 44],
    [31, 119, 180],
    [255, 127, 14],
    [148, 103, 189],
];
/// Colour of desired curves.
pub const DESIRED_RGB: [u8; 3] = [40, 40, 40];
/// Colour of CTC curves in comparisons.
pub const CTC_RGB: [u8; 3] = [214, 39, 40];
/// Colour of SMC (boundary layer) curves in comparisons.
pub const SMC_RGB: [u8; 3] = [31, 119, 180];

/// Seconds between poses in the stick diagrams.
pub const STICK_EVERY_S: f64 = 0.1;

fn joint_series(samples: &[Sample], value: impl Fn(&Sample, usize) -> f64) -> Vec<Series> {
    (0..N)
        .map(|i| Series {
            name: format!("q{i} {}", JOINT_NAMES[i]),
            color: JOINT_RGB[i],
            points: samples.iter().map(|s| (s.t_s, value(s, i))).collect(),
            thick: false,
        })
        .collect()
}

/// The error of joint i in degrees over a run, as one curve.
fn error_series(name: &str, color: [u8; 3], samples: &[Sample], i: usize) -> Series {
    Series {
        name: name.into(),
        color,
        points: samples
            .iter()
            .map(|s| (s.t_s, s.error[i].to_degrees()))
            .collect(),
        thick: false,
    }
}

fn fig(name: &str) -> PathBuf {
    PathBuf::from("figures").join(name)
}

/// One stick diagram: its case, steps, file and the postures drawn.
pub struct StickFigure {
    /// The case drawn.
    pub case: Case,
    /// Steps walked.
    pub steps: usize,
    /// The PNG, relative to the output folder.
    pub file: PathBuf,
    /// Postures drawn.
    pub poses: usize,
}

/// Every case's stick diagram, one step and four.
pub fn stick_diagrams(out: &Path, runs: &[CaseRun]) -> Result<Vec<StickFigure>> {
    let run = |id: &str, steps: usize| find(runs, id, steps);
    // stick diagrams, rendered by gaitlab's own renderer
    let mut gpu = Headless::new().context("the stick diagrams need a GPU adapter")?;
    let mut stick_files = Vec::new();
    for case in CASES {
        for steps in STEP_COUNTS {
            let r = run(case.id, steps);
            let (w, h) = if steps == 1 { (1200, 700) } else { (1800, 520) };
            let (scene, poses) = stick::stick_diagram_scene(
                &r.output.samples,
                STICK_EVERY_S,
                [w as f64, h as f64],
                &Palette::LIGHT,
            )?;
            let img = gpu.render(&scene, w, h)?;
            let name = fig(&format!("stick-{}.png", file_stem(&case, steps)));
            export::write_atomically(&out.join(&name), &png_bytes(&img)?)?;
            stick_files.push(StickFigure {
                case,
                steps,
                file: name,
                poses,
            });
        }
    }

    Ok(stick_files)
}

/// Case 1: the tracking of each joint (Fig. 8-12) and the torques and errors (Fig. 13).
pub fn case1_figures(out: &Path, runs: &[CaseRun]) -> Result<(Vec<PathBuf>, PathBuf)> {
    // Fig. 8-12: tracking of each relative angle, Case 1
    let c1 = find(runs, "case1", 1);
    let mut tracking_figs = Vec::new();
    for i in 0..N {
        let name = fig(&format!("fig{:02}-tracking-q{i}-case1.png", 8 + i));
        figures::draw(
            &out.join(&name),
            &format!(
                "Fig. {}: tracking of q{i} ({}), Case 1",
                8 + i,
                JOINT_NAMES[i]
            ),
            &[Panel {
                title: "desired q_d and actual q".into(),
                x_label: "time t [s]".into(),
                y_label: format!("q{i} [deg]"),
                series: vec![
                    Series {
                        name: "desired q_d".into(),
                        color: DESIRED_RGB,
                        points: c1
                            .output
                            .samples
                            .iter()
                            .map(|s| (s.t_s, s.q_des[i].to_degrees()))
                            .collect(),
                        thick: true,
                    },
                    Series {
                        name: "actual q".into(),
                        color: JOINT_RGB[i],
                        points: c1
                            .output
                            .samples
                            .iter()
                            .map(|s| (s.t_s, s.q[i].to_degrees()))
                            .collect(),
                        thick: false,
                    },
                ],
            }],
            520,
        )?;
        tracking_figs.push(name);
    }
    // Fig. 13: torques and errors, Case 1
    let fig13 = fig("fig13-torque-error-case1.png");
    figures::draw(
        &out.join(&fig13),
        "Fig. 13: joint torque and joint-angle error, Case 1",
        &[
            Panel {
                title: "joint torque τ".into(),
                x_label: "time t [s]".into(),
                y_label: "τ [N·m]".into(),
                series: joint_series(&c1.output.samples, |s, i| s.tau[i]),
            },
            Panel {
                title: "joint-angle error e = q − q_d".into(),
                x_label: "time t [s]".into(),
                y_label: "e [deg]".into(),
                series: joint_series(&c1.output.samples, |s, i| s.error[i].to_degrees()),
            },
        ],
        480,
    )?;

    Ok((tracking_figs, fig13))
}

/// Case 2: the disturbance (Fig. 14) and each controller's errors under it (Fig. 16,
/// 18, and SMC with sign(), not in the paper).
pub fn case2_figures(
    out: &Path,
    runs: &[CaseRun],
) -> Result<(PathBuf, Vec<(PathBuf, &'static str)>)> {
    // Fig. 14: the disturbance; Fig. 16, 18: errors under disturbance
    let ctc = find(runs, "case2-ctc", 1);
    let smc = find(runs, "case2-smc", 1);
    let sign = find(runs, "case2-smc-sign", 1);
    let fig14 = fig("fig14-disturbance-case2.png");
    figures::draw(
        &out.join(&fig14),
        "Fig. 14: disturbance torque τ_dist = 10 sin(6πt) sgn(q̇), Case 2 (CTC run)",
        &[Panel {
            title: "disturbance torque per joint".into(),
            x_label: "time t [s]".into(),
            y_label: "τ_dist [N·m]".into(),
            series: joint_series(&ctc.output.samples, |s, i| s.disturbance[i]),
        }],
        560,
    )?;
    let mut error_figs = Vec::new();
    for (r, name, title) in [
        (
            ctc,
            "fig16-errors-case2-ctc.png",
            "Fig. 16: joint-angle error, CTC, Case 2",
        ),
        (
            smc,
            "fig18-errors-case2-smc.png",
            "Fig. 18: joint-angle error, SMC (boundary layer), Case 2",
        ),
        (
            sign,
            "errors-case2-smc-sign.png",
            "Joint-angle error, SMC with sign(), Case 2",
        ),
    ] {
        let name = fig(name);
        figures::draw(
            &out.join(&name),
            title,
            &[Panel {
                title: "e = q − q_d".into(),
                x_label: "time t [s]".into(),
                y_label: "e [deg]".into(),
                series: joint_series(&r.output.samples, |s, i| s.error[i].to_degrees()),
            }],
            560,
        )?;
        error_figs.push((name, title));
    }

    Ok((fig14, error_figs))
}

/// CTC against SMC, per joint, one step and four.
pub fn comparison_figures(out: &Path, runs: &[CaseRun]) -> Result<Vec<PathBuf>> {
    // CTC against SMC per joint, one and four steps
    let mut compare_figs = Vec::new();
    for steps in STEP_COUNTS {
        let (a, b) = (
            find(runs, "case2-ctc", steps),
            find(runs, "case2-smc", steps),
        );
        let panels: Vec<Panel> = (0..N)
            .map(|i| Panel {
                title: format!("q{i} {}", JOINT_NAMES[i]),
                x_label: "time t [s]".into(),
                y_label: "e [deg]".into(),
                series: vec![
                    error_series("CTC", CTC_RGB, &a.output.samples, i),
                    error_series("SMC boundary layer", SMC_RGB, &b.output.samples, i),
                ],
            })
            .collect();
        let name = fig(&format!("compare-ctc-smc-errors-{steps}step.png"));
        figures::draw(
            &out.join(&name),
            &format!(
                "CTC against SMC under the disturbance, per joint ({steps} step{})",
                if steps > 1 { "s" } else { "" }
            ),
            &panels,
            330,
        )?;
        compare_figs.push(name);
    }

    Ok(compare_figs)
}

/// Whether a real foot could hold each case's step.
pub struct Feasibility {
    /// A row per case: min F_y, max friction ratio, CoP range, lift/slip/tip/any %.
    pub rows: Vec<Vec<String>>,
    /// The centre of pressure of each case against the sole.
    pub cop_figure: PathBuf,
    /// The longest step that stands under CTC, if any.
    pub longest_step_m: Option<f64>,
}

/// Each case's ground reaction judged against a real foot, its CoP drawn against the
/// sole, and the longest step that stands.
pub fn feasibility(out: &Path, runs: &[CaseRun]) -> Result<Feasibility> {
    let c1 = find(runs, "case1", 1);
    // could a real foot hold it: the CoP against the sole, each case; the longest step
    let foot = sim::FeasibilityParams::default();
    let mut feasibility_rows = Vec::new();
    let mut cop_series = Vec::new();
    for (case, rgb) in CASES
        .iter()
        .zip([DESIRED_RGB, CTC_RGB, SMC_RGB, JOINT_RGB[3]])
    {
        let r = find(runs, case.id, 1);
        let mut f = sim::FeasibilitySummary::default();
        for s in &r.output.samples {
            f.add(&s.ground_reaction(), s.t_s, &r.config.feasibility);
        }
        let [lift, slip, tip, any] = f.fractions();
        feasibility_rows.push(vec![
            case.title.to_string(),
            format!("{:.1}", f.min_grf_y_n.value),
            format!("{:.3}", f.max_friction_ratio.value),
            format!("{:.3} to {:.3}", f.cop_min_m, f.cop_max_m),
            format!("{:.1}", lift * 100.0),
            format!("{:.1}", slip * 100.0),
            format!("{:.1}", tip * 100.0),
            format!("{:.1}", any * 100.0),
        ]);
        cop_series.push(Series {
            name: case.id.into(),
            color: rgb,
            points: r
                .output
                .samples
                .iter()
                .map(|s| (s.t_s, s.cop_x_m))
                .collect(),
            thick: false,
        });
    }
    let (t0, t1) = (0.0, c1.output.samples.last().map_or(1.0, |s| s.t_s));
    for (name, y) in [("heel", -foot.heel_m), ("toe", foot.toe_m)] {
        cop_series.push(Series {
            name: format!("sole: {name} ({y} m)"),
            color: [120, 120, 120],
            points: vec![(t0, y), (t1, y)],
            thick: true,
        });
    }
    let cop_fig = fig("feasibility-cop-against-the-sole.png");
    figures::draw(
        &out.join(&cop_fig),
        "Centre of pressure a flat foot needs, against the sole (one step)",
        &[Panel {
            title: "x_cop = −τ_ankle / F_y, m from the stance ankle".into(),
            x_label: "time t [s]".into(),
            y_label: "x_cop [m]".into(),
            series: cop_series,
        }],
        520,
    )?;
    let mut search_config = Config::preset("case1")?;
    search_config.simulation.steps = 2;
    let longest = gaitlab_study::feasible_step::longest_feasible_step(
        &search_config,
        0.02,
        1.2,
        0.01,
        0.0005,
    )?
    .longest_m;

    Ok(Feasibility {
        rows: feasibility_rows,
        cop_figure: cop_fig,
        longest_step_m: longest,
    })
}
