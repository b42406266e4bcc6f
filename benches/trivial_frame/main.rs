//! The trivial eframe frame gaitlab's frame is measured against (issue 23): a side
//! panel of labels, one egui_plot line of 2,000 points, five thick painter lines,
//! redrawn continuously, in a 1280x800 window with the wgpu renderer and no
//! dithering, as gaitlab's. After N frames it prints the median and 95th percentile
//! of the frame-to-frame time and of its own `ui`'s time, in gaitlab's format, and
//! closes.
//!
//! `cargo run --example trivial_frame -- 300 [WIDTHxHEIGHT]` (under Xvfb with Mesa's lavapipe for the
//! classroom case), beside `gaitlab app --bench-frames 300`.

use std::time::Instant;

struct Trivial {
    frames: usize,
    last: Option<Instant>,
    times: Vec<f64>,
    own: Vec<f64>,
    points: Vec<[f64; 2]>,
}

fn median_p95(v: &mut [f64]) -> (f64, f64) {
    v.sort_by(f64::total_cmp);
    let q = |p: f64| v[((v.len() as f64 - 1.0) * p).round() as usize];
    (q(0.5), q(0.95))
}

impl eframe::App for Trivial {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let started = Instant::now();
        let ctx = ui.ctx().clone();
        if let Some(last) = self.last {
            self.times
                .push(started.duration_since(last).as_secs_f64() * 1000.0);
        }
        self.last = Some(started);
        egui::Panel::left("labels").show(ui, |ui| {
            for i in 0..30 {
                ui.label(format!("label {i}: {:.3}", (i as f64 * 0.37).sin()));
            }
        });
        egui::Panel::bottom("plot")
            .default_size(320.0)
            .show(ui, |ui| {
                egui_plot::Plot::new("line").show(ui, |p| {
                    p.line(egui_plot::Line::new(
                        "line",
                        egui_plot::PlotPoints::new(self.points.clone()),
                    ));
                });
            });
        egui::CentralPanel::default().show(ui, |ui| {
            let r = ui.max_rect();
            let painter = ui.painter();
            for k in 0..5 {
                let y = r.top() + (k as f32 + 1.0) * r.height() / 6.0;
                painter.line_segment(
                    [
                        egui::pos2(r.left() + 20.0, y),
                        egui::pos2(r.right() - 20.0, y - 40.0),
                    ],
                    egui::Stroke::new(8.0, egui::Color32::from_rgb(230, 159, 0)),
                );
            }
        });
        self.own.push(started.elapsed().as_secs_f64() * 1000.0);
        if self.times.len() == self.frames {
            let (m, p) = median_p95(&mut self.times);
            println!(
                "trivial frame: frames: {}  median {m:.2} ms  p95 {p:.2} ms",
                self.times.len()
            );
            let (m, p) = median_p95(&mut self.own);
            println!("trivial frame's own ui: median {m:.2} ms  p95 {p:.2} ms");
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
        ctx.request_repaint();
    }
}

fn main() -> Result<(), eframe::Error> {
    let frames = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(300usize);
    // the window's size, WIDTHxHEIGHT (gaitlab's --window-size), 1280x800 unless told
    let size = std::env::args()
        .nth(2)
        .and_then(|a| {
            let (w, h) = a.split_once('x')?;
            Some([w.parse::<f32>().ok()?, h.parse::<f32>().ok()?])
        })
        .unwrap_or([1280.0, 800.0]);
    let points = (0..2000)
        .map(|i| {
            let t = i as f64 / 100.0;
            [t, (t * 3.0).sin()]
        })
        .collect();
    let native = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default().with_inner_size(size),
        renderer: eframe::Renderer::Wgpu,
        dithering: false,
        ..Default::default()
    };
    eframe::run_native(
        "trivial frame",
        native,
        Box::new(move |_| {
            Ok(Box::new(Trivial {
                frames,
                last: None,
                times: Vec::new(),
                own: Vec::new(),
                points,
            }))
        }),
    )
}
