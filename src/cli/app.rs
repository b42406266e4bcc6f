//! `gaitlab app` (and no command): open the desktop app, optionally scripted (walk,
//! screenshot, export, exit) or benchmarked; logs go to stderr through `env_logger`.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;

use super::load_config;
use crate::lessons::Lesson;
use crate::sim::{Config, ControllerKind};

/// A control law as the command line names it (clap lists these on a bad name).
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Controller {
    /// Computed torque control.
    Ctc,
    /// Sliding mode control with sign(s).
    SmcSign,
    /// Sliding mode control with a boundary layer, sat(s/φ).
    SmcBoundaryLayer,
    /// Adaptive control (Slotine-Li): learns the links' parameters online.
    Adaptive,
}

impl From<Controller> for ControllerKind {
    fn from(c: Controller) -> Self {
        match c {
            Controller::Ctc => Self::Ctc,
            Controller::SmcSign => Self::SmcSign,
            Controller::SmcBoundaryLayer => Self::SmcBoundaryLayer,
            Controller::Adaptive => Self::Adaptive,
        }
    }
}

#[derive(clap::Args, Debug, Default)]
pub(crate) struct AppArgs {
    /// Start from a built-in preset instead of the last-used parameters.
    #[arg(long, conflicts_with = "config")]
    pub preset: Option<String>,
    /// Start from a TOML configuration file.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Open on lesson N (1 to the number of lessons) of Help > Lessons and start it.
    #[arg(long, conflicts_with_all = ["preset", "config"])]
    pub lesson: Option<usize>,
    /// Read the lessons from this folder (its *.toml files, in name order) instead of
    /// the built-in ones.
    #[arg(long)]
    pub lessons: Option<PathBuf>,
    /// Run these controllers beside the main one (comma-separated).
    #[arg(long = "compare", value_delimiter = ',', value_enum)]
    pub compare: Vec<Controller>,
    /// Draw compared bipeds in lanes instead of overlaid.
    #[arg(long)]
    pub lanes: bool,
    /// Scripted run (for tests): walk this many simulated seconds (> 0, at most 3600),
    /// then save and exit.
    #[arg(long, value_parser = super::parse_script_seconds)]
    pub script_seconds: Option<f64>,
    /// With --script-seconds: save a window screenshot here.
    #[arg(long)]
    pub screenshot: Option<PathBuf>,
    /// With --script-seconds: save a screenshot of the viewport alone here.
    #[arg(long)]
    pub viewport_screenshot: Option<PathBuf>,
    /// With --script-seconds: export the recorded run as CSV here.
    #[arg(long)]
    pub export_csv: Option<PathBuf>,
    /// Render this many frames (1 to 10000), print the median and 95th-percentile frame
    /// times, exit.
    #[arg(long, value_parser = super::parse_bench_frames)]
    pub bench_frames: Option<usize>,
    /// With --bench-frames N: after the N idle frames, N more with this tool kept
    /// running in the background (its window open, started again when it ends), and
    /// the busy frames against the idle ones.
    #[arg(long, requires = "bench_frames", value_enum)]
    pub bench_while: Option<BenchTool>,
    /// Open on these views (comma-separated): one plot per joint, presenter mode. For
    /// benchmarks of the heavier frames.
    #[arg(long, value_delimiter = ',', value_enum)]
    pub view: Vec<StartView>,
    /// The window's size at start, WIDTHxHEIGHT (800x500 to 7680x4320; default
    /// 1280x800).
    #[arg(long, value_parser = super::parse_window_size)]
    pub window_size: Option<[f32; 2]>,
    /// Run the simulation as fast as possible.
    #[arg(long)]
    pub max_speed: bool,
    /// Soak: walk this many simulated hours (0.0001 to 100) at maximum speed with the
    /// two SMC runs beside the main one (or `--compare`), measuring resident memory,
    /// frame times and the hand-off between the threads; print the figures and exit (1 on a broken
    /// limit).
    #[arg(long, value_parser = parse_soak_hours)]
    pub soak_hours: Option<f64>,
    /// With --soak-hours: write the figures here as JSON.
    #[arg(long, requires = "soak_hours")]
    pub soak_report: Option<PathBuf>,
    /// With --soak-hours: also fail on frames slower than 3x the median.
    #[arg(long, requires = "soak_hours")]
    pub soak_strict_frames: bool,
    /// With --soak-hours: judge memory growth from this fraction of the run on (0.05 to
    /// 0.9, default 0.1).
    #[arg(long, requires = "soak_hours", value_parser = parse_fraction, default_value_t = 0.1)]
    pub soak_judge_from: f64,
    /// With --soak-hours: allowed resident-memory growth in MB (1 to 1000, default 5;
    /// a few-minute soak cannot tell the allocator settling from growth within 5 MB).
    #[arg(long, requires = "soak_hours", value_parser = parse_rss_limit, default_value_t = 5.0)]
    pub soak_rss_limit_mb: f64,
    /// With --soak-hours: the longest a publish (the "lock hold": an atomic
    /// pointer swap, in the simulation thread's CPU time) and the UI's load of a
    /// snapshot may take, in ms (0.1 to 1000, default 1; in a virtual machine the
    /// host's steal time counts as the thread's).
    #[arg(long, requires = "soak_hours", value_parser = parse_lock_limit, default_value_t = 1.0)]
    pub soak_lock_limit_ms: f64,
}

fn parse_lock_limit(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(f) if (0.1..=1000.0).contains(&f) => Ok(f),
        _ => Err("must be a number of ms from 0.1 to 1000".into()),
    }
}

fn parse_rss_limit(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(f) if (1.0..=1000.0).contains(&f) => Ok(f),
        _ => Err("must be a number of MB from 1 to 1000".into()),
    }
}

fn parse_fraction(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(f) if (0.05..=0.9).contains(&f) => Ok(f),
        _ => Err("must be a fraction of the run from 0.05 to 0.9".into()),
    }
}

fn parse_soak_hours(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(h) if h.is_finite() && (1e-4..=100.0).contains(&h) => Ok(h),
        _ => Err("must be a number of simulated hours from 0.0001 to 100".into()),
    }
}

/// The configuration the app starts from, when the flags give one, checked (a preset
/// name too, before any window opens).
pub(crate) fn configure(args: &AppArgs) -> Result<Option<Config>> {
    if let Some(name) = &args.preset {
        Config::preset(name)?;
    }
    lessons(args)?;
    match &args.config {
        Some(p) => Ok(Some(load_config(None, Some(p))?)),
        None => Ok(None),
    }
}

/// The lessons (`--lessons DIR` or the built-in ones) and the 0-based index of
/// `--lesson N`, checked.
/// The views `--view` opens on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum StartView {
    /// The plots' "one plot per joint" (fifteen small plots in place of three).
    OnePlotPerJoint,
    /// View > Presenter mode (UI scale 1.4, the high-contrast light theme).
    Presenter,
}

/// The tools `--bench-while` keeps running.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum BenchTool {
    /// Tools > Gain map: 32 x 32 cells of the window's default keys.
    GainMap,
    /// Tools > Auto-tune: the window's default search.
    AutoTune,
}

fn lessons(args: &AppArgs) -> Result<(Option<Vec<Lesson>>, Option<usize>)> {
    let lessons = match &args.lessons {
        Some(dir) => Some(crate::lessons::from_dir(dir)?),
        None => None,
    };
    let count = match &lessons {
        Some(l) => l.len(),
        None => crate::lessons::BUILTIN.len(),
    };
    let index = match args.lesson {
        Some(n) if (1..=count).contains(&n) => Some(n - 1),
        Some(n) => anyhow::bail!("--lesson {n}: there are {count} lessons, numbered from 1"),
        None => None,
    };
    Ok((lessons, index))
}

/// Runs the command: blocks until the window closes.
pub(crate) fn app(args: AppArgs) -> Result<ExitCode> {
    init_logging();
    let config = configure(&args)?;
    let (lessons, lesson) = lessons(&args)?;
    check_display(|name| std::env::var_os(name))?;
    crate::app::run_app(crate::app::AppOptions {
        preset: args.preset,
        config,
        compare: args.compare.into_iter().map(ControllerKind::from).collect(),
        lanes: args.lanes,
        lessons,
        lesson,
        script_seconds: args.script_seconds,
        screenshot: args.screenshot,
        viewport_screenshot: args.viewport_screenshot,
        csv: args.export_csv,
        bench_frames: args.bench_frames,
        views: args
            .view
            .iter()
            .map(|v| match v {
                StartView::OnePlotPerJoint => crate::app::StartView::OnePlotPerJoint,
                StartView::Presenter => crate::app::StartView::Presenter,
            })
            .collect(),
        window_size: args.window_size,
        bench_while: args.bench_while.map(|t| match t {
            BenchTool::GainMap => crate::app::automation::bench_while::BenchTool::GainMap,
            BenchTool::AutoTune => crate::app::automation::bench_while::BenchTool::AutoTune,
        }),
        max_speed: args.max_speed,
        soak: args
            .soak_hours
            .map(|hours| crate::app::automation::soak::SoakOptions {
                hours,
                report: args.soak_report,
                strict_frames: args.soak_strict_frames,
                judge_from: args.soak_judge_from,
                max_rss_growth_mb: args.soak_rss_limit_mb,
                max_lock_ms: args.soak_lock_limit_ms,
            }),
    })?;
    Ok(ExitCode::SUCCESS)
}

/// What a machine without a display gets, in gaitlab's words rather than the windowing
/// library's, with the way out and the commands that need no window.
pub(crate) const NO_DISPLAY: &str = "no display was found (DISPLAY, WAYLAND_DISPLAY and \
WAYLAND_SOCKET are all unset): the app needs a window. Start it from a desktop session, \
or on a headless machine under a virtual display: `xvfb-run -a gaitlab app` (Debian: \
apt-get install xvfb xauth). Without a display these work: `gaitlab run`, `compare`, \
`sweep`, `tune`, `feasible-step`, `render`, `reproduce` (see `gaitlab --help`)";

/// Refuses to open a window where no display server can be reached (Linux and the
/// other Unix desktops that use X11 or Wayland); `var` reads the environment.
pub(crate) fn check_display(var: impl Fn(&str) -> Option<std::ffi::OsString>) -> Result<()> {
    if cfg!(all(unix, not(target_os = "macos"))) {
        let set = |name: &str| var(name).is_some_and(|v| !v.is_empty());
        if !set("DISPLAY") && !set("WAYLAND_DISPLAY") && !set("WAYLAND_SOCKET") {
            anyhow::bail!(NO_DISPLAY);
        }
    }
    Ok(())
}

/// `[LEVEL] message` lines on stderr; RUST_LOG filters, `warn,gaitlab=info` without it.
fn init_logging() {
    use std::io::Write;
    let env = env_logger::Env::default().default_filter_or("warn,gaitlab=info");
    let _ = env_logger::Builder::from_env(env)
        .format(|buf, r| writeln!(buf, "[{}] {}", r.level(), r.args()))
        .try_init();
}
