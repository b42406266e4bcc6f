//! `gaitlab`: the headless command line.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand};
use nalgebra::{Matrix5, Vector5};
use serde::Serialize;

use gaitlab::export::{self, Summary};
use gaitlab::sim::{self, Config, JOINT_NAMES, N, coords};

/// A lab for the walking of a five-link lower-limb exoskeleton (Kumar & Hote).
#[derive(Parser, Debug)]
#[command(name = "gaitlab", version, about)]
struct Cli {
    /// Without a command: open the app (with the `gui` feature) or print Case 1's table.
    #[command(subcommand)]
    command: Option<Command>,
    /// Without a command: render this many frames in the app, print the median and
    /// 95th-percentile frame times, and exit.
    #[cfg(feature = "gui")]
    #[arg(long)]
    bench_frames: Option<usize>,
    /// Without a command: run the app's simulation as fast as possible.
    #[cfg(feature = "gui")]
    #[arg(long)]
    max_speed: bool,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Simulate a configuration and print per-joint metrics.
    Run(RunArgs),
    /// Print D, C, G (absolute angles) and D_q, C_q, G_q (relative) at one state, as JSON.
    Model(ModelArgs),
    /// Run several configurations side by side (in lock step) and compare them.
    Compare(CompareArgs),
    /// Print a built-in preset (TOML) to copy and edit; without a name, list them.
    Preset {
        /// case1, case2-ctc, case2-smc or case2-smc-sign.
        name: Option<String>,
    },
    /// Open the desktop app (the default with no command).
    #[cfg(feature = "gui")]
    App(AppArgs),
    /// Render a frame, or a stick diagram, offscreen to a PNG (no window).
    #[cfg(feature = "gui")]
    Render(RenderArgs),
    /// Run the paper's cases and write figures, CSVs and a report (report.md, report.html).
    #[cfg(feature = "gui")]
    Reproduce {
        /// Output folder (created if missing).
        #[arg(long)]
        out: PathBuf,
    },
}

#[cfg(feature = "gui")]
#[derive(clap::Args, Debug, Default)]
struct AppArgs {
    /// Start from a built-in preset instead of the last-used parameters.
    #[arg(long, conflicts_with = "config")]
    preset: Option<String>,
    /// Start from a TOML configuration file.
    #[arg(long)]
    config: Option<PathBuf>,
    /// Run these controllers beside the main one (ctc, smc-sign, smc-boundary-layer).
    #[arg(long = "compare", value_delimiter = ',')]
    compare: Vec<String>,
    /// Draw compared bipeds in lanes instead of overlaid.
    #[arg(long)]
    lanes: bool,
    /// Scripted run (for tests): walk this many simulated seconds, then save and exit.
    #[arg(long)]
    script_seconds: Option<f64>,
    /// With --script-seconds: save a window screenshot here.
    #[arg(long)]
    screenshot: Option<PathBuf>,
    /// With --script-seconds: save a screenshot of the viewport alone here.
    #[arg(long)]
    viewport_screenshot: Option<PathBuf>,
    /// With --script-seconds: export the recorded run as CSV here.
    #[arg(long)]
    export_csv: Option<PathBuf>,
    /// Render this many frames, print the median and 95th-percentile frame times, exit.
    #[arg(long)]
    bench_frames: Option<usize>,
    /// Run the simulation as fast as possible.
    #[arg(long)]
    max_speed: bool,
}

#[cfg(feature = "gui")]
#[derive(clap::Args, Debug)]
struct RenderArgs {
    /// A built-in preset.
    #[arg(long, conflicts_with = "config")]
    preset: Option<String>,
    /// A TOML configuration file.
    #[arg(long)]
    config: Option<PathBuf>,
    /// Time of the frame, s.
    #[arg(long, default_value_t = 0.5)]
    time: f64,
    /// Draw a stick diagram of the whole run instead of one frame.
    #[arg(long)]
    stick_diagram: bool,
    /// Stick diagram: a posture every this many seconds.
    #[arg(long, default_value_t = 0.1)]
    every: f64,
    /// Steps to simulate (default: the configuration's).
    #[arg(long)]
    steps: Option<usize>,
    /// Output PNG.
    #[arg(long)]
    png: PathBuf,
    /// Width in pixels.
    #[arg(long, default_value_t = 1280)]
    width: u32,
    /// Height in pixels.
    #[arg(long, default_value_t = 720)]
    height: u32,
    /// Light theme.
    #[arg(long)]
    light: bool,
}

#[derive(clap::Args, Debug)]
struct RunArgs {
    /// A built-in preset: case1, case2-ctc, case2-smc, case2-smc-sign.
    #[arg(long, conflicts_with = "config")]
    preset: Option<String>,
    /// A TOML configuration file (see `gaitlab preset case1`).
    #[arg(long)]
    config: Option<PathBuf>,
    /// Number of steps to walk (overrides the configuration).
    #[arg(long)]
    steps: Option<usize>,
    /// RK4 time step in seconds (overrides the configuration).
    #[arg(long)]
    dt: Option<f64>,
    /// Write one row per time step to this CSV file.
    #[arg(long)]
    csv: Option<PathBuf>,
    /// Write the metrics and the parameters used to this JSON file.
    #[arg(long)]
    summary: Option<PathBuf>,
    /// Add effort columns to the CSV: pow0..4 (τ q̇, W), sat0..4 (at the limit), fric0..4.
    #[arg(long)]
    effort: bool,
}

#[derive(clap::Args, Debug)]
struct CompareArgs {
    /// A built-in preset to compare (repeat the flag for more).
    #[arg(long = "preset")]
    presets: Vec<String>,
    /// A TOML configuration to compare (repeat the flag for more).
    #[arg(long = "config")]
    configs: Vec<PathBuf>,
    /// Steps to walk (overrides every configuration).
    #[arg(long)]
    steps: Option<usize>,
    /// Write every run's summary into one JSON file.
    #[arg(long)]
    summary: Option<PathBuf>,
    /// Write each run's CSV into this folder (LABEL.csv).
    #[arg(long)]
    csv_dir: Option<PathBuf>,
    /// Add the effort columns to the CSVs (see `run --effort`).
    #[arg(long)]
    effort: bool,
}

#[derive(clap::Args, Debug)]
struct ModelArgs {
    /// Absolute angles θ1..θ5 in rad, comma-separated (use --theta=-0.1,... for negatives).
    #[arg(
        long,
        value_delimiter = ',',
        num_args = 1,
        allow_hyphen_values = true,
        required = true
    )]
    theta: Vec<f64>,
    /// Absolute rates θ̇1..θ̇5 in rad/s (default zero).
    #[arg(
        long = "theta-dot",
        value_delimiter = ',',
        num_args = 1,
        allow_hyphen_values = true
    )]
    theta_dot: Option<Vec<f64>>,
    /// Torques τ_θ1..τ_θ5 in N·m; when given, θ̈ is printed too.
    #[arg(
        long = "tau-theta",
        value_delimiter = ',',
        num_args = 1,
        allow_hyphen_values = true
    )]
    tau_theta: Option<Vec<f64>>,
    /// A TOML configuration whose [model] to use (default Table II).
    #[arg(long)]
    config: Option<PathBuf>,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Some(Command::Run(args)) => run(args),
        Some(Command::Model(args)) => model(args),
        Some(Command::Preset { name }) => preset(name),
        Some(Command::Compare(args)) => compare(args),
        #[cfg(feature = "gui")]
        Some(Command::App(args)) => app(args),
        #[cfg(feature = "gui")]
        Some(Command::Render(args)) => render(args),
        #[cfg(feature = "gui")]
        Some(Command::Reproduce { out }) => reproduce(&out),
        #[cfg(feature = "gui")]
        None => app(AppArgs {
            bench_frames: cli.bench_frames,
            max_speed: cli.max_speed,
            ..AppArgs::default()
        }),
        #[cfg(not(feature = "gui"))]
        None => run(RunArgs {
            preset: Some("case1".into()),
            config: None,
            steps: None,
            dt: None,
            csv: None,
            summary: None,
            effort: false,
        }),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

fn load_config(preset: Option<&str>, path: Option<&PathBuf>) -> Result<Config> {
    match (preset, path) {
        (Some(name), _) => Ok(Config::preset(name)?),
        (None, Some(path)) => {
            let src = std::fs::read_to_string(path)
                .with_context(|| format!("cannot read {}", path.display()))?;
            Config::from_toml_str(&src).with_context(|| format!("in {}", path.display()))
        }
        (None, None) => Ok(Config::preset("case1")?),
    }
}

fn run(args: RunArgs) -> Result<ExitCode> {
    let mut config = load_config(args.preset.as_deref(), args.config.as_ref())?;
    if let Some(steps) = args.steps {
        config.simulation.steps = steps;
    }
    if let Some(dt) = args.dt {
        config.simulation.dt_s = dt;
    }
    config.validate().context("invalid parameters")?;
    let out = sim::run(&config)?;
    let summary = Summary::new(&config, &out);
    if let Some(path) = &args.csv {
        export::write_csv_with(path, &out.samples, args.effort)?;
    }
    if let Some(path) = &args.summary {
        export::write_atomically(path, summary.to_json().as_bytes())
            .with_context(|| format!("writing summary {}", path.display()))?;
    }
    print_table(&config, &summary);
    if let Some(e) = &out.error {
        eprintln!("error: {e}");
        return Ok(ExitCode::from(2));
    }
    Ok(ExitCode::SUCCESS)
}

fn print_table(config: &Config, s: &Summary) {
    println!(
        "{} | disturbance {} | {} step(s), dt = {} s, {} samples, t = {:.3} s | {}",
        config.controller.kind.label(),
        if config.disturbance.enabled {
            "on"
        } else {
            "off"
        },
        s.steps,
        s.dt_s,
        s.metrics.samples,
        s.duration_s,
        s.outcome
    );
    println!(
        "{:<12} {:>12} {:>12} {:>14} {:>12}",
        "joint", "max|e| deg", "RMS e deg", "max|tau| N·m", "final e deg"
    );
    let m = &s.metrics;
    for i in 0..N {
        println!(
            "{:<12} {:>12.4} {:>12.4} {:>14.2} {:>12.4}",
            JOINT_NAMES[i],
            m.max_abs_error_rad[i].to_degrees(),
            m.rms_error_rad[i].to_degrees(),
            m.max_abs_torque_nm[i],
            m.final_error_rad[i].to_degrees()
        );
    }
    println!(
        "hip x: {:.4} -> {:.4} m (walked {:.4} m)",
        s.hip_x_start_m,
        s.hip_x_end_m,
        s.hip_x_end_m - s.hip_x_start_m
    );
}

fn five(name: &str, v: Option<&Vec<f64>>) -> Result<[f64; N]> {
    match v {
        None => Ok([0.0; N]),
        Some(v) if v.len() == N && v.iter().all(|x| x.is_finite()) => {
            Ok([v[0], v[1], v[2], v[3], v[4]])
        }
        Some(v) => bail!(
            "--{name} needs {N} finite comma-separated numbers, got {}",
            v.len()
        ),
    }
}

#[derive(Serialize)]
#[allow(non_snake_case)]
struct ModelReport {
    D: Vec<Vec<f64>>,
    C: Vec<Vec<f64>>,
    G: Vec<f64>,
    Dq: Vec<Vec<f64>>,
    Cq: Vec<Vec<f64>>,
    Gq: Vec<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    theta_ddot: Option<Vec<f64>>,
}

fn rows(m: &Matrix5<f64>) -> Vec<Vec<f64>> {
    (0..N)
        .map(|i| (0..N).map(|j| m[(i, j)]).collect())
        .collect()
}

fn vec5(v: &Vector5<f64>) -> Vec<f64> {
    v.iter().copied().collect()
}

fn model(args: ModelArgs) -> Result<ExitCode> {
    let theta = five("theta", Some(&args.theta))?;
    let theta_dot = five("theta-dot", args.theta_dot.as_ref())?;
    let config = match &args.config {
        Some(p) => load_config(None, Some(p))?,
        None => Config::default(),
    };
    let model = config.model.build().context("invalid model")?;
    let abs = model.dynamics_theta(&theta, &theta_dot);
    let rel = coords::to_relative(&abs);
    let theta_ddot = match &args.tau_theta {
        Some(_) => {
            let tau = five("tau-theta", args.tau_theta.as_ref())?;
            Some(
                model
                    .forward_dynamics_theta(&theta, &theta_dot, &tau)?
                    .to_vec(),
            )
        }
        None => None,
    };
    let report = ModelReport {
        D: rows(&abs.mass_matrix),
        C: rows(&abs.coriolis_matrix),
        G: vec5(&abs.gravity),
        Dq: rows(&rel.mass_matrix),
        Cq: rows(&rel.coriolis_matrix),
        Gq: vec5(&rel.gravity),
        theta_ddot,
    };
    println!("{}", serde_json::to_string(&report)?);
    Ok(ExitCode::SUCCESS)
}

fn preset(name: Option<String>) -> Result<ExitCode> {
    match name {
        None => {
            for (name, _) in sim::config::PRESETS {
                println!("{name}");
            }
        }
        Some(name) => {
            let src = sim::config::preset_source(&name)
                .ok_or_else(|| sim::ConfigError::UnknownPreset(name.clone()))?;
            print!("{src}");
        }
    }
    Ok(ExitCode::SUCCESS)
}

#[cfg(feature = "gui")]
fn app(args: AppArgs) -> Result<ExitCode> {
    if std::env::var_os("RUST_LOG").is_none() {
        // SAFETY: single-threaded at this point, before any thread is spawned.
        unsafe { std::env::set_var("RUST_LOG", "warn,gaitlab=info") };
    }
    let _ = env_logger_init();
    let config = match &args.config {
        Some(p) => Some(load_config(None, Some(p))?),
        None => None,
    };
    let mut compare = Vec::new();
    for k in &args.compare {
        let kind: sim::ControllerKind =
            serde_json::from_value(serde_json::Value::String(k.clone())).map_err(|_| {
                anyhow::anyhow!("--compare {k}: use ctc, smc-sign or smc-boundary-layer")
            })?;
        compare.push(kind);
    }
    gaitlab::app::run_app(gaitlab::app::AppOptions {
        preset: args.preset,
        config,
        compare,
        lanes: args.lanes,
        script_seconds: args.script_seconds,
        screenshot: args.screenshot,
        viewport_screenshot: args.viewport_screenshot,
        csv: args.export_csv,
        bench_frames: args.bench_frames,
        max_speed: args.max_speed,
    })?;
    Ok(ExitCode::SUCCESS)
}

#[cfg(feature = "gui")]
fn env_logger_init() -> Result<()> {
    struct Stderr;
    impl log::Log for Stderr {
        fn enabled(&self, m: &log::Metadata) -> bool {
            m.level() <= log::Level::Warn
                || (m.target().starts_with("gaitlab") && m.level() <= log::Level::Info)
        }
        fn log(&self, r: &log::Record) {
            if self.enabled(r.metadata()) {
                eprintln!("[{}] {}", r.level(), r.args());
            }
        }
        fn flush(&self) {}
    }
    static LOGGER: Stderr = Stderr;
    log::set_logger(&LOGGER).map_err(|e| anyhow::anyhow!("{e}"))?;
    log::set_max_level(log::LevelFilter::Info);
    Ok(())
}

#[cfg(feature = "gui")]
fn render(args: RenderArgs) -> Result<ExitCode> {
    use gaitlab::render::{Palette, headless::Headless, stick};
    let mut config = load_config(args.preset.as_deref(), args.config.as_ref())?;
    if let Some(steps) = args.steps {
        config.simulation.steps = steps;
    }
    if !args.stick_diagram {
        let needed = (args.time / config.gait.step_period_s).floor() as usize + 1;
        config.simulation.steps = config.simulation.steps.max(needed);
    }
    config.validate().context("invalid parameters")?;
    let palette = if args.light {
        Palette::LIGHT
    } else {
        Palette::DARK
    };
    let size = [args.width as f64, args.height as f64];
    let (scene, note) = if args.stick_diagram {
        let model = config.model.build()?;
        let out = sim::run(&config)?;
        if let Some(e) = &out.error {
            eprintln!("warning: {e}");
        }
        let (scene, poses) =
            stick::stick_diagram_scene(&model, &out.samples, args.every, size, &palette)?;
        (scene, format!("stick diagram, {poses} poses"))
    } else {
        (
            stick::frame_at_time(&config, args.time, size, &palette)?,
            format!("frame at t = {} s", args.time),
        )
    };
    let mut gpu = Headless::new()?;
    let img = gpu.render(&scene, args.width, args.height)?;
    let bytes = gaitlab::render::headless::png_bytes(&img)?;
    export::write_atomically(&args.png, &bytes)
        .with_context(|| format!("writing {}", args.png.display()))?;
    println!(
        "{}: {} ({}x{}, {})",
        args.png.display(),
        note,
        args.width,
        args.height,
        gpu.adapter_info
    );
    Ok(ExitCode::SUCCESS)
}

#[cfg(feature = "gui")]
fn reproduce(out: &std::path::Path) -> Result<ExitCode> {
    let r = gaitlab::report::reproduce(out, &|f, what| eprintln!("[{:3.0}%] {what}", f * 100.0))?;
    println!("wrote {} files into {}:", r.files.len(), out.display());
    for f in &r.files {
        println!("  {}", f.display());
    }
    println!(
        "claim (SMC RMS error below CTC's on every joint under disturbance): {}",
        if r.claim_holds {
            "holds"
        } else {
            "does not hold"
        }
    );
    println!("open {}", out.join("report.html").display());
    Ok(ExitCode::SUCCESS)
}

#[derive(Serialize)]
struct CompareReport {
    labels: Vec<String>,
    runs: Vec<Summary>,
}

fn compare(args: CompareArgs) -> Result<ExitCode> {
    let mut labelled: Vec<(String, Config)> = Vec::new();
    for p in &args.presets {
        labelled.push((p.clone(), load_config(Some(p), None)?));
    }
    for c in &args.configs {
        let label = c
            .file_stem()
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_else(|| c.display().to_string());
        labelled.push((label, load_config(None, Some(c))?));
    }
    if labelled.len() < 2 {
        bail!("give at least two configurations (--preset NAME or --config FILE, repeated)");
    }
    for (_, c) in labelled.iter_mut() {
        if let Some(steps) = args.steps {
            c.simulation.steps = steps;
        }
        c.validate().context("invalid parameters")?;
    }
    let configs: Vec<Config> = labelled.iter().map(|(_, c)| *c).collect();
    let outs = sim::compare::run_in_lock_step(&configs)?;
    let summaries: Vec<Summary> = configs
        .iter()
        .zip(&outs)
        .map(|(c, o)| Summary::new(c, o))
        .collect();
    if let Some(dir) = &args.csv_dir {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        for ((label, _), o) in labelled.iter().zip(&outs) {
            export::write_csv_with(&dir.join(format!("{label}.csv")), &o.samples, args.effort)?;
        }
    }
    println!(
        "{:<20} {:<20} {:>9} {:>9} {:>9} {:>9} {:>9} {:>11} {:>11}  outcome",
        "run",
        "controller",
        "RMS e0°",
        "RMS e1°",
        "RMS e2°",
        "RMS e3°",
        "RMS e4°",
        "RMS τ N·m",
        "chatter N·m/s"
    );
    for ((label, c), s) in labelled.iter().zip(&summaries) {
        let m = &s.metrics;
        println!(
            "{:<20} {:<20} {:>9.4} {:>9.4} {:>9.4} {:>9.4} {:>9.4} {:>11.2} {:>11.0}  {}",
            label,
            c.controller.kind.label(),
            m.rms_error_rad[0].to_degrees(),
            m.rms_error_rad[1].to_degrees(),
            m.rms_error_rad[2].to_degrees(),
            m.rms_error_rad[3].to_degrees(),
            m.rms_error_rad[4].to_degrees(),
            m.effort.rms_torque_total_nm,
            m.effort.chattering_total_nm_per_s,
            s.outcome
        );
    }
    if let Some(path) = &args.summary {
        let report = CompareReport {
            labels: labelled.iter().map(|(l, _)| l.clone()).collect(),
            runs: summaries,
        };
        export::write_atomically(path, serde_json::to_string_pretty(&report)?.as_bytes())
            .with_context(|| format!("writing summary {}", path.display()))?;
    }
    Ok(ExitCode::SUCCESS)
}
