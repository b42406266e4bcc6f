//! End to end: the real binary in a real X window (Xvfb) with a software GPU opens,
//! walks two seconds of simulated time, saves a screenshot through the menu's code
//! path, exports the CSV, and exits.
//!
//! Needs `xvfb-run` and Mesa; without them it skips loudly, unless
//! GAITLAB_REQUIRE_DISPLAY=1 (set by CI), where it fails.
#![cfg(feature = "gui")]

mod common;

use std::process::Command;

use gaitlab::render::Palette;

/// Whether `xvfb-run` and a wgpu adapter are there; if not, says on the terminal that
/// `test` is skipped.
fn have_display_and_gpu(test: &str) -> bool {
    let test = format!("e2e::{test}");
    let found = Command::new("sh")
        .args(["-c", "command -v xvfb-run"])
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false);
    if !found {
        common::skip(
            &test,
            common::Need::Display,
            "xvfb-run not found",
            common::DEBIAN_DISPLAY,
        );
        return false;
    }
    if let Err(e) = gaitlab::render::headless::Headless::new() {
        common::skip(
            &test,
            common::Need::Gpu,
            &format!("no wgpu adapter for the window ({e:#})"),
            &format!("for Mesa's software GPU: {}", common::DEBIAN_GPU),
        );
        return false;
    }
    true
}

fn close(px: &image::Rgba<u8>, c: [f32; 4], tol: i32) -> bool {
    (0..3).all(|k| (px[k] as i32 - (c[k] * 255.0).round() as i32).abs() <= tol)
}

#[test]
fn the_app_walks_two_seconds_and_saves_a_screenshot_and_csv() {
    if !have_display_and_gpu("the_app_walks_two_seconds_and_saves_a_screenshot_and_csv") {
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("window.png");
    let csv = dir.path().join("run.csv");
    let vp = dir.path().join("viewport.png");
    let runtime = tempfile::tempdir().unwrap();
    let out = Command::new("xvfb-run")
        .args(["-a", "-s", "-screen 0 1280x800x24"])
        .arg(env!("CARGO_BIN_EXE_gaitlab"))
        .args(["app", "--preset", "case2-ctc", "--script-seconds", "2"])
        .arg("--screenshot")
        .arg(&png)
        .arg("--export-csv")
        .arg(&csv)
        .arg("--viewport-screenshot")
        .arg(&vp)
        .env("XDG_RUNTIME_DIR", runtime.path())
        .env("HOME", dir.path())
        .output()
        .expect("xvfb-run runs");
    let log = format!(
        "{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success(), "the app failed:\n{log}");
    // the screenshot: the window's size, the panels, the figure
    let img = image::open(&png)
        .unwrap_or_else(|e| panic!("no screenshot ({e}):\n{log}"))
        .to_rgba8();
    assert_eq!(img.dimensions(), (1280, 800), "{log}");
    let palette = Palette::DARK;
    let (w, h) = img.dimensions();
    let count = |x0: u32, x1: u32, y0: u32, y1: u32, c: [f32; 4]| {
        let mut n = 0;
        for y in y0..y1 {
            for x in x0..x1 {
                if close(img.get_pixel(x, y), c, 6) {
                    n += 1;
                }
            }
        }
        n
    };
    // the viewport (right of the 330 px control panel, above the plots) holds the
    // background, both legs and the torso
    let (vx0, vy0, vx1, vy1) = (360, 40, w - 20, h - 330);
    assert!(
        count(vx0, vx1, vy0, vy1, palette.background) > 100_000,
        "viewport background"
    );
    for (name, c) in [
        ("leg A", palette.legs[0]),
        ("leg B", palette.legs[1]),
        ("torso", palette.torso),
    ] {
        let n = count(vx0, vx1, vy0, vy1, c);
        assert!(n > 300, "{name}: {n} pixels");
    }
    // the control panel is not the viewport background
    assert!(
        count(0, 300, 100, 700, palette.background) < 1000,
        "control panel present"
    );
    // the viewport alone: smaller than the window, mostly background, with the figure
    let v = image::open(&vp)
        .unwrap_or_else(|e| panic!("no viewport shot ({e}):\n{log}"))
        .to_rgba8();
    let (vw, vh) = v.dimensions();
    assert!(
        vw > 600 && vw < 1280 && vh > 250 && vh < 800,
        "viewport {vw}x{vh}"
    );
    let bg = v
        .pixels()
        .filter(|p| close(p, palette.background, 6))
        .count();
    assert!(
        bg as f64 > 0.5 * (vw * vh) as f64,
        "viewport background {bg}"
    );
    assert!(v.pixels().filter(|p| close(p, palette.legs[0], 6)).count() > 300);
    // the CSV: header and at least 2 s of rows at dt = 1 ms
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert!(lines.next().unwrap().starts_with("t,step,q0"));
    let rows: Vec<&str> = lines.collect();
    assert!(rows.len() >= 2001, "{} rows", rows.len());
    let last_t: f64 = rows
        .last()
        .unwrap()
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((2.0..2.5).contains(&last_t), "last t = {last_t}");
    // disturbance was on (case2-ctc): the dist columns are not all zero
    let dist0 = 2 + 5 * 5;
    assert!(
        rows.iter()
            .any(|r| r.split(',').nth(dist0).unwrap().parse::<f64>().unwrap() != 0.0)
    );
}
