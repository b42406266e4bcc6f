//! `gaitlab reproduce`: the paper's cases run from the presets, their figures (the
//! paper's Fig. 7-18, drawn by gaitlab) and a lab handout (`report.md`, `report.html`).
//!
//! Every number in the report's tables is read from the run's [`Summary`], which is
//! also written next to the CSV: there is no second computation that could drift.

pub mod convergence;
pub mod document;
pub mod figures;
pub mod sweep_map;

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};

use crate::export::{self, Summary};
use crate::render::headless::{Headless, png_bytes};
use crate::render::{Palette, stick};
use crate::sim::Sample;
use crate::sim::departures::DEPARTURES;
use crate::sim::{self, Config, JOINT_NAMES, N, RunOutput, config::preset_source};

use document::Block;
use figures::{Panel, Series};

/// One of the paper's cases.
#[derive(Clone, Copy, Debug)]
pub struct Case {
    /// Short id used in file names.
    pub id: &'static str,
    /// The preset it runs.
    pub preset: &'static str,
    /// Title.
    pub title: &'static str,
    /// The paper's stick-diagram figure, if any.
    pub stick_figure: &'static str,
}

/// The cases: Case 1, and Case 2 with each controller.
pub const CASES: [Case; 4] = [
    Case {
        id: "case1",
        preset: "case1",
        title: "Case 1: CTC, no disturbance",
        stick_figure: "Fig. 7",
    },
    Case {
        id: "case2-ctc",
        preset: "case2-ctc",
        title: "Case 2: CTC under the disturbance of eq. (50)",
        stick_figure: "Fig. 15",
    },
    Case {
        id: "case2-smc",
        preset: "case2-smc",
        title: "Case 2: SMC with boundary layer under the disturbance",
        stick_figure: "Fig. 17",
    },
    Case {
        id: "case2-smc-sign",
        preset: "case2-smc-sign",
        title: "Case 2: SMC with sign() under the disturbance",
        stick_figure: "not in the paper",
    },
];

/// Step counts of every case.
pub const STEP_COUNTS: [usize; 2] = [1, 4];

/// One run of one case.
pub struct CaseRun {
    /// The case.
    pub case: Case,
    /// Steps walked.
    pub steps: usize,
    /// The configuration.
    pub config: Config,
    /// What the run produced.
    pub output: RunOutput,
    /// Its summary (also written as JSON).
    pub summary: Summary,
}

/// What `reproduce` wrote.
pub struct Reproduction {
    /// Every file written, relative paths under the output folder.
    pub files: Vec<PathBuf>,
    /// The runs.
    pub runs: Vec<CaseRun>,
    /// RMS error per joint under disturbance (one step): CTC, SMC boundary layer.
    pub claim_rms: ([f64; N], [f64; N]),
    /// Whether SMC's RMS error is below CTC's on every joint.
    pub claim_holds: bool,
    /// Poses drawn in each one-step stick diagram.
    pub stick_poses: usize,
}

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

fn file_stem(case: &Case, steps: usize) -> String {
    format!("{}-{}step", case.id, steps)
}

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

fn deg(x: f64) -> String {
    format!("{:.4}", x.to_degrees())
}

/// The per-joint table of one run, straight from its summary.
pub fn metrics_table(summary: &Summary) -> (Vec<String>, Vec<Vec<String>>) {
    let m = &summary.metrics;
    let head = [
        "joint",
        "max abs e [deg]",
        "RMS e [deg]",
        "peak abs tau [N·m]",
        "final e [deg]",
    ]
    .map(String::from)
    .to_vec();
    let rows = (0..N)
        .map(|i| {
            vec![
                format!("q{i} {}", JOINT_NAMES[i]),
                deg(m.max_abs_error_rad[i]),
                deg(m.rms_error_rad[i]),
                format!("{:.2}", m.max_abs_torque_nm[i]),
                deg(m.final_error_rad[i]),
            ]
        })
        .collect();
    (head, rows)
}

/// Runs every case and writes the figures, the CSVs, the summaries and the report
/// into `out`. `progress(fraction, what)` is called as it goes.
pub fn reproduce(out: &Path, progress: &dyn Fn(f32, &str)) -> Result<Reproduction> {
    std::fs::create_dir_all(out.join("csv"))
        .with_context(|| format!("cannot create {}", out.display()))?;
    std::fs::create_dir_all(out.join("figures"))?;
    let mut files = Vec::new();
    let mut runs = Vec::new();
    let total = (CASES.len() * STEP_COUNTS.len()) as f32 + 7.0;
    let mut done = 0.0;
    for case in CASES {
        for steps in STEP_COUNTS {
            progress(
                done / total,
                &format!("simulating {} ({steps} step)", case.title),
            );
            let mut config = Config::preset(case.preset)?;
            config.simulation.steps = steps;
            let output = sim::run(&config)?;
            if let Some(e) = &output.error {
                bail!("{} ({steps} steps) did not complete: {e}", case.id);
            }
            let summary = Summary::new(&config, &output);
            let stem = file_stem(&case, steps);
            let csv = PathBuf::from("csv").join(format!("{stem}.csv"));
            export::write_csv(&out.join(&csv), &output.samples)?;
            let json = PathBuf::from("csv").join(format!("{stem}.summary.json"));
            export::write_atomically(&out.join(&json), summary.to_json().as_bytes())?;
            files.push(csv);
            files.push(json);
            runs.push(CaseRun {
                case,
                steps,
                config,
                output,
                summary,
            });
            done += 1.0;
        }
    }
    let run = |id: &str, steps: usize| -> &CaseRun {
        runs.iter()
            .find(|r| r.case.id == id && r.steps == steps)
            .expect("every case was run")
    };
    let mut blocks = Vec::new();
    let fig = |name: &str| PathBuf::from("figures").join(name);

    // stick diagrams, rendered by gaitlab's own renderer
    progress(done / total, "rendering stick diagrams");
    let mut gpu = Headless::new().context("the stick diagrams need a GPU adapter")?;
    let mut stick_poses = 0;
    let mut stick_files = Vec::new();
    for case in CASES {
        for steps in STEP_COUNTS {
            let r = run(case.id, steps);
            let model = r.config.model.build()?;
            let (w, h) = if steps == 1 { (1200, 700) } else { (1800, 520) };
            let (scene, poses) = stick::stick_diagram_scene(
                &model,
                &r.output.samples,
                STICK_EVERY_S,
                [w as f64, h as f64],
                &Palette::LIGHT,
            )?;
            if steps == 1 {
                stick_poses = poses;
            }
            let img = gpu.render(&scene, w, h)?;
            let name = fig(&format!("stick-{}.png", file_stem(&case, steps)));
            export::write_atomically(&out.join(&name), &png_bytes(&img)?)?;
            stick_files.push((case, steps, name.clone(), poses));
            files.push(name);
        }
    }
    done += 1.0;

    // Fig. 8-12: tracking of each relative angle, Case 1
    progress(done / total, "plotting Case 1");
    let c1 = run("case1", 1);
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
        tracking_figs.push(name.clone());
        files.push(name);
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
    files.push(fig13.clone());
    done += 1.0;

    // Fig. 14: the disturbance; Fig. 16, 18: errors under disturbance
    progress(done / total, "plotting Case 2");
    let ctc = run("case2-ctc", 1);
    let smc = run("case2-smc", 1);
    let sign = run("case2-smc-sign", 1);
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
    files.push(fig14.clone());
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
        error_figs.push((name.clone(), title));
        files.push(name);
    }
    done += 1.0;

    // CTC against SMC per joint, one and four steps
    progress(done / total, "plotting the comparison");
    let mut compare_figs = Vec::new();
    for steps in STEP_COUNTS {
        let (a, b) = (run("case2-ctc", steps), run("case2-smc", steps));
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
        compare_figs.push(name.clone());
        files.push(name);
    }
    done += 1.0;

    // could a real foot hold it: the CoP against the sole, each case; the longest step
    progress(done / total, "judging feasibility");
    let foot = sim::FeasibilityParams::default();
    let mut feasibility_rows = Vec::new();
    let mut cop_series = Vec::new();
    for (case, rgb) in CASES
        .iter()
        .zip([DESIRED_RGB, CTC_RGB, SMC_RGB, JOINT_RGB[3]])
    {
        let r = run(case.id, 1);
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
    files.push(cop_fig.clone());
    let mut search_config = Config::preset("case1")?;
    search_config.simulation.steps = 2;
    let longest =
        sim::feasibility::longest_feasible_step(&search_config, 0.02, 1.2, 0.01, 0.0005)?.longest_m;
    done += 1.0;

    // the paper's claim against gaitlab's evidence
    let ctc_rms = ctc.summary.metrics.rms_error_rad;
    let smc_rms = smc.summary.metrics.rms_error_rad;
    let claim_holds = (0..N).all(|i| smc_rms[i] < ctc_rms[i]);

    progress(done / total, "writing the report");
    let version = env!("CARGO_PKG_VERSION");
    blocks.push(Block::Heading(
        1,
        "Walking of a five-link exoskeleton: the paper's results, reproduced".into(),
    ));
    blocks.push(Block::Para(format!(
        "Generated by gaitlab {version} with `gaitlab reproduce` from its presets. The model, gait and \
         controllers are those of Kumar & Hote, *Modeling, Simulation and Control of Lower Limb \
         Exoskeleton for Walking on a Flat Surface*: a planar five-link biped pinned at the stance \
         foot, a polynomial gait with an erect torso, computed torque control (CTC) and sliding mode \
         control (SMC). Every run integrates the equations of motion with RK4 at dt = 1 ms; the \
         CSV of each run and its JSON summary are in `csv/`."
    )));
    blocks.push(Block::Heading(2, "The claim and the evidence".into()));
    blocks.push(Block::Para(
        "**The paper's claim** (Section V-B): under the disturbance of eq. (50), CTC cannot track the \
         desired trajectory while SMC rejects the disturbance."
            .into(),
    ));
    let claim_rows = (0..N)
        .map(|i| {
            vec![
                format!("q{i} {}", JOINT_NAMES[i]),
                deg(ctc_rms[i]),
                deg(smc_rms[i]),
                format!("{:.2}", smc_rms[i] / ctc_rms[i]),
                if smc_rms[i] < ctc_rms[i] { "yes" } else { "no" }.into(),
            ]
        })
        .collect();
    blocks.push(Block::Table(
        [
            "joint",
            "CTC RMS e [deg]",
            "SMC RMS e [deg]",
            "SMC / CTC",
            "SMC below CTC",
        ]
        .map(String::from)
        .to_vec(),
        claim_rows,
    ));
    blocks.push(Block::Para(format!(
        "**gaitlab's evidence** (one step, Case 2): SMC's RMS error is {} CTC's on every joint{}.",
        if claim_holds { "below" } else { "not below" },
        if claim_holds {
            ": the claim holds"
        } else {
            ": the claim does not hold here"
        }
    )));
    blocks.push(Block::Figure(
        compare_figs[0].display().to_string(),
        "CTC (red) against SMC with boundary layer (blue): joint-angle errors under the disturbance, one step".into(),
    ));
    blocks.push(Block::Heading(2, "Stick diagrams of a gait cycle".into()));
    blocks.push(Block::Para(format!(
        "A posture every {STICK_EVERY_S} s, leg A orange and leg B blue (they swap roles at each step); \
         the desired swing-tip path is dashed green, the actual one solid magenta."
    )));
    for (case, steps, name, poses) in &stick_files {
        if *steps == 1 {
            blocks.push(Block::Figure(
                name.display().to_string(),
                format!(
                    "{} ({}): one step, {poses} postures",
                    case.title, case.stick_figure
                ),
            ));
        }
    }
    blocks.push(Block::Para(
        "Four steps: the legs swap roles at each relabeling (eq. 13).".into(),
    ));
    for (case, steps, name, poses) in &stick_files {
        if *steps > 1 {
            blocks.push(Block::Figure(
                name.display().to_string(),
                format!("{}: {steps} steps, {poses} postures", case.title),
            ));
        }
    }
    blocks.push(Block::Heading(
        2,
        "Case 1: computed torque control without disturbance".into(),
    ));
    blocks.push(Block::Para(
        "K_p = 100, K_d = 20 on every joint (eq. 49). On the exact model the error obeys \
         ë + K_d ė + K_p e = 0: it decays as (e₀ + (ė₀ + 10e₀)t)e^(−10t). The paper's initial posture \
         differs from the gait's on the swing hip by 2.54°, which is the only error to decay."
            .into(),
    ));
    for (i, name) in tracking_figs.iter().enumerate() {
        blocks.push(Block::Figure(
            name.display().to_string(),
            format!(
                "Fig. {}: q{i} ({}), desired and actual, Case 1",
                8 + i,
                JOINT_NAMES[i]
            ),
        ));
    }
    blocks.push(Block::Figure(
        fig13.display().to_string(),
        "Fig. 13: joint torques and errors, Case 1".into(),
    ));
    blocks.push(Block::Heading(
        2,
        "Case 2: under the disturbance of eq. (50)".into(),
    ));
    blocks.push(Block::Figure(
        fig14.display().to_string(),
        "Fig. 14: the disturbance torque on each joint (CTC run)".into(),
    ));
    for (name, title) in &error_figs {
        blocks.push(Block::Figure(name.display().to_string(), (*title).into()));
    }
    blocks.push(Block::Figure(
        compare_figs[1].display().to_string(),
        "CTC (red) against SMC with boundary layer (blue), four steps".into(),
    ));
    blocks.push(Block::Heading(2, "Could a real foot hold it?".into()));
    blocks.push(Block::Para(format!(
        "The model pins the stance foot; a real foot can only push (F_y > 0), only within friction \
         (|F_x| ≤ μ F_y, μ = {}), and carries the ankle torque only while the centre of pressure \
         x_cop = −τ_ankle / F_y lies under the sole ({} m behind to {} m ahead of the ankle). \
         F = M a_com − M g comes from the integrated accelerations (see the README). Percentages \
         are of the run's samples.",
        foot.friction_coefficient, foot.heel_m, foot.toe_m
    )));
    blocks.push(Block::Table(
        [
            "case (one step)",
            "min F_y [N]",
            "max friction ratio",
            "CoP range [m]",
            "lift [%]",
            "slip [%]",
            "tip [%]",
            "infeasible [%]",
        ]
        .map(String::from)
        .to_vec(),
        feasibility_rows,
    ));
    blocks.push(Block::Figure(
        cop_fig.display().to_string(),
        "The centre of pressure of each case against the sole (grey): outside it, a real foot tips"
            .into(),
    ));
    blocks.push(Block::Para(match longest {
        Some(l) => format!(
            "**The longest step that stands** under CTC, made periodic (x_hip = L_SL/4) and started \
             on its gait, with the paper's T_c, H_F and hip height: L_SL = {l:.4} m (the paper's is \
             1.136 m). Found by `gaitlab feasible-step --preset case1` (step lengths 0.02 to 1.2 m, \
             a 0.01 m grid refined to 0.5 mm, two steps each)."
        ),
        None => "No step length from 0.02 to 1.2 m stands under CTC with this foot.".into(),
    }));
    blocks.push(Block::Heading(2, "Tables".into()));
    for r in &runs {
        blocks.push(Block::Heading(
            3,
            format!(
                "{}, {} step{}",
                r.case.title,
                r.steps,
                if r.steps > 1 { "s" } else { "" }
            ),
        ));
        let (head, rows) = metrics_table(&r.summary);
        blocks.push(Block::Table(head, rows));
        blocks.push(Block::Para(format!(
            "Run: `gaitlab run --preset {} --steps {}`; hip walked {:.4} m; summary `csv/{}.summary.json`.",
            r.case.preset,
            r.steps,
            r.summary.hip_x_end_m - r.summary.hip_x_start_m,
            file_stem(&r.case, r.steps)
        )));
    }
    blocks.push(Block::Heading(2, "Parameters used".into()));
    blocks.push(Block::Para(
        "Model: Table II (shank 3.02 kg, 0.37 m; thigh 6.50 kg, 0.52 m; torso 44.07 kg, 0.75 m; g = 9.8). \
         Gait: L_SL = 1.136045 m, T_c = 1 s, H_F = 0.05 m at T_F = 0.5 s, X_F = 0, x_hip = 0.284011 m, \
         H_hip = 0.835659 m. The preset files, with every other field at its default:"
            .into(),
    ));
    for case in CASES {
        blocks.push(Block::Heading(
            3,
            format!("assets/presets/{}.toml", case.preset),
        ));
        blocks.push(Block::Code(
            "toml".into(),
            preset_source(case.preset)
                .unwrap_or("")
                .trim_end()
                .to_string(),
        ));
    }
    blocks.push(Block::Heading(
        2,
        "Where gaitlab departs from the printed paper".into(),
    ));
    blocks.push(Block::List(
        DEPARTURES
            .iter()
            .map(|d| format!("**{}**: {} {}", d.equation, d.what, d.why))
            .collect(),
    ));
    let md = document::to_markdown(&blocks);
    export::write_atomically(&out.join("report.md"), md.as_bytes())?;
    files.push(PathBuf::from("report.md"));
    let html = document::to_html("gaitlab: the paper's results", &blocks, &|f| {
        std::fs::read(out.join(f))
    })?;
    export::write_atomically(&out.join("report.html"), html.as_bytes())?;
    files.push(PathBuf::from("report.html"));
    progress(1.0, "done");
    Ok(Reproduction {
        files,
        runs,
        claim_rms: (ctc_rms, smc_rms),
        claim_holds,
        stick_poses,
    })
}
