//! Helpers shared by the integration tests. Each test binary uses some of them.
#![allow(
    dead_code,
    reason = "each test binary uses some of the helpers (an expect would be unfulfilled in those that use them all)"
)]

use std::io::Write;
use std::process::{Command, Output};
use std::time::{Duration, Instant};

/// Polls `f` every 5 ms until it holds; panics after `timeout`.
pub fn wait_until(what: &str, timeout: Duration, mut f: impl FnMut() -> bool) {
    let start = Instant::now();
    while !f() {
        assert!(start.elapsed() < timeout, "timed out waiting for {what}");
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// Writes one line to the terminal even under cargo's output capture: the test
/// harness captures `print!`/`eprint!`, not writes to the `stderr` handle itself.
pub fn say(line: &str) {
    let _ = writeln!(std::io::stderr(), "{line}");
}

/// What a test that cannot run here needs.
#[derive(Clone, Copy, Debug)]
pub enum Need {
    /// A wgpu adapter (`GAITLAB_REQUIRE_GPU=1` makes its absence a failure).
    Gpu,
    /// An X display through `xvfb-run` (`GAITLAB_REQUIRE_DISPLAY=1` likewise).
    Display,
    /// Anything else (never required).
    Other,
}

impl Need {
    fn require_var(self) -> Option<&'static str> {
        match self {
            Need::Gpu => Some("GAITLAB_REQUIRE_GPU"),
            Need::Display => Some("GAITLAB_REQUIRE_DISPLAY"),
            Need::Other => None,
        }
    }
}

/// How to install what Mesa's software GPU and Xvfb need on Debian (as `.ci/run` does).
pub const DEBIAN_GPU: &str = "apt-get install mesa-vulkan-drivers libegl1 libxkbcommon-x11-0";
/// See [`DEBIAN_GPU`].
pub const DEBIAN_DISPLAY: &str =
    "apt-get install xvfb xauth mesa-vulkan-drivers libegl1 libxcursor1 libxi6 libxkbcommon-x11-0";

/// A test that cannot run here: writes `SKIPPED: <test>: <why>; <how to enable it>` to
/// the terminal (not to the captured output), or fails when the need is required
/// (`GAITLAB_REQUIRE_GPU=1` / `GAITLAB_REQUIRE_DISPLAY=1`, as CI sets).
pub fn skip(test: &str, need: Need, why: &str, how: &str) {
    if let Some(var) = need.require_var()
        && std::env::var(var).as_deref() == Ok("1")
    {
        panic!("{var}=1 but {test} cannot run: {why}; {how}");
    }
    say(&format!("SKIPPED: {test}: {why}; {how}"));
}

/// Runs `gaitlab ARGS` and presses Ctrl+C: once it has made its first file in `dir`
/// (made just before its handler is set), it is left to work for `after`, then sent
/// SIGINT. Returns what it printed and its exit status.
#[cfg(unix)]
pub fn gaitlab_interrupted(
    args: &[&str],
    dir: &std::path::Path,
    after: Duration,
) -> std::process::Output {
    let child = std::process::Command::new(env!("CARGO_BIN_EXE_gaitlab"))
        .args(args)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("gaitlab starts");
    wait_until("its first file", Duration::from_secs(60), || {
        std::fs::read_dir(dir).is_ok_and(|mut d| d.next().is_some())
    });
    std::thread::sleep(after);
    // SAFETY: a signal to our own child.
    unsafe { libc::kill(child.id() as i32, libc::SIGINT) };
    child.wait_with_output().expect("gaitlab ends")
}

/// Runs the `gaitlab` binary with `args` and waits for it: the one helper every CLI
/// test runs it through.
pub fn gaitlab(args: &[&str]) -> Output {
    gaitlab_env(args, &[])
}

/// [`gaitlab`] with `env` set.
pub fn gaitlab_env(args: &[&str], env: &[(&str, &str)]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gaitlab"))
        .args(args)
        .envs(env.iter().copied())
        .output()
        .expect("gaitlab runs")
}
