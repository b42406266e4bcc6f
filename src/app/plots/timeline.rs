//! The timeline: pause, then drag a time cursor over the last two minutes of the run
//! (every 10 ms of the main run and of each compared one); the biped, the HUD and a
//! cursor on every plot follow. Replay at any speed; Left/Right move 10 ms,
//! Shift+Left/Right one walking step, Home/End to the ends.

use std::collections::VecDeque;

use crate::sim::Sample;

/// Seconds of the run the timeline keeps.
pub const TIMELINE_S: f64 = 120.0;
/// The timeline keeps a sample every this many seconds.
pub const TIMELINE_EVERY_S: f64 = 0.01;
/// A key press moves the cursor this far, s.
pub const KEY_STEP_S: f64 = 0.01;
/// Replay speeds offered, × real time.
pub const REPLAY_SPEEDS: [f64; 6] = [0.1, 0.25, 0.5, 1.0, 2.0, 5.0];

/// Samples every [`TIMELINE_EVERY_S`] of the last [`TIMELINE_S`]: at most 12,001, so
/// the memory does not grow with the run.
#[derive(Clone, Debug, Default)]
pub struct TimelineBuffer {
    samples: VecDeque<Sample>,
}

impl TimelineBuffer {
    /// Most samples held.
    pub const CAPACITY: usize = (TIMELINE_S / TIMELINE_EVERY_S) as usize + 1;

    /// Takes `s` if it is at least [`TIMELINE_EVERY_S`] after the last one kept (or
    /// the first), dropping what is older than [`TIMELINE_S`].
    pub fn push(&mut self, s: &Sample) {
        if let Some(last) = self.samples.back() {
            if s.t_s < last.t_s {
                // time went back: a new run
                self.samples.clear();
            } else if s.t_s - last.t_s < TIMELINE_EVERY_S - 1e-9 {
                return;
            }
        }
        self.samples.push_back(*s);
        let oldest = s.t_s - TIMELINE_S - 1e-9;
        while self.samples.front().is_some_and(|f| f.t_s < oldest)
            || self.samples.len() > Self::CAPACITY
        {
            self.samples.pop_front();
        }
    }

    /// The samples held, oldest first.
    pub fn iter(&self) -> impl Iterator<Item = &Sample> {
        self.samples.iter()
    }

    /// Empties it (on reset).
    pub fn clear(&mut self) {
        self.samples.clear();
    }

    /// Samples held.
    pub fn len(&self) -> usize {
        self.samples.len()
    }

    /// Whether it is empty.
    pub fn is_empty(&self) -> bool {
        self.samples.is_empty()
    }

    /// The first and last times held.
    pub fn range(&self) -> Option<(f64, f64)> {
        Some((self.samples.front()?.t_s, self.samples.back()?.t_s))
    }

    /// The sample nearest to `t_s` (ties to the earlier).
    pub fn nearest(&self, t_s: f64) -> Option<&Sample> {
        let i = self.samples.partition_point(|s| s.t_s < t_s);
        let after = self.samples.get(i);
        let before = i.checked_sub(1).and_then(|k| self.samples.get(k));
        match (before, after) {
            (Some(b), Some(a)) => Some(if t_s - b.t_s <= a.t_s - t_s { b } else { a }),
            (b, a) => b.or(a),
        }
    }

    /// The samples a plot window of `window_s` shows around a cursor at `t_s`: three
    /// quarters before it, one after, shifted to stay inside what is held.
    pub fn around(&self, t_s: f64, window_s: f64) -> Vec<Sample> {
        let Some((first, last)) = self.range() else {
            return Vec::new();
        };
        let mut from = t_s - 0.75 * window_s;
        let mut to = from + window_s;
        if to > last {
            from -= to - last;
            to = last;
        }
        if from < first {
            to += first - from;
            from = first;
        }
        self.samples
            .iter()
            .filter(|s| s.t_s >= from - 1e-9 && s.t_s <= to + 1e-9)
            .copied()
            .collect()
    }
}

/// Where the timeline's cursor is.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Timeline {
    /// The time shown, when scrubbing; `None` follows the run live.
    pub cursor: Option<f64>,
    /// Replaying from the cursor.
    pub replay: bool,
    /// Replay speed, × real time.
    pub replay_speed: f64,
    /// The clock at the last replayed frame, s (None: the next frame starts the clock).
    replay_clock: Option<f64>,
}

/// The most wall time one replayed frame may cover, s: after a stall (a hidden window,
/// a busy machine) the replay goes on from where it was instead of jumping ahead.
pub const MAX_REPLAY_FRAME_S: f64 = 1.0;

/// What a key or the timeline row asks of the app besides moving the cursor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TimelineRequest {
    /// Go live and play.
    Live,
    /// Advance the paused simulation by this many seconds (Right at the live end).
    Advance(f64),
}

impl Timeline {
    /// A live timeline at 1× replay.
    pub fn new() -> Self {
        Self {
            cursor: None,
            replay: false,
            replay_speed: 1.0,
            replay_clock: None,
        }
    }

    /// Moves the cursor by `dt_s` within `range` (from the live end when live); past
    /// the end it goes live, and a move forward from live asks to advance the run.
    pub fn step(&mut self, dt_s: f64, range: Option<(f64, f64)>) -> Option<TimelineRequest> {
        let (first, last) = range?;
        match self.cursor {
            None if dt_s > 0.0 => Some(TimelineRequest::Advance(dt_s)),
            None => {
                self.cursor = Some((last + dt_s).max(first));
                None
            }
            Some(t) => {
                let next = t + dt_s;
                self.cursor = if next >= last - 1e-9 {
                    None
                } else {
                    Some(next.max(first))
                };
                None
            }
        }
    }

    /// To the first sample held.
    pub fn to_start(&mut self, range: Option<(f64, f64)>) {
        if let Some((first, _)) = range {
            self.cursor = Some(first);
        }
    }

    /// Back to live.
    pub fn to_end(&mut self) {
        self.cursor = None;
        self.replay = false;
    }

    /// Replay at the clock `now_s` (s, any origin: egui's input time): moves the cursor
    /// by the wall time since the last frame (at most [`MAX_REPLAY_FRAME_S`]) × speed,
    /// so that the replay keeps its rate whatever the frame rate; at the end it goes
    /// live and stops.
    pub fn advance_replay(&mut self, now_s: f64, range: Option<(f64, f64)>) {
        if !self.replay {
            self.replay_clock = None;
            return;
        }
        let frame_s = self
            .replay_clock
            .map_or(0.0, |then| (now_s - then).clamp(0.0, MAX_REPLAY_FRAME_S));
        self.replay_clock = Some(now_s);
        let Some((first, last)) = range else {
            return;
        };
        let t = self.cursor.unwrap_or(first) + frame_s * self.replay_speed;
        if t >= last {
            self.to_end();
        } else {
            self.cursor = Some(t.max(first));
        }
    }
}

/// The time the viewport shows and what it is: the cursor's while scrubbing or
/// replaying (issue 36.8: the status bar kept the live t), else the live one.
pub fn shown_time(live_s: f64, timeline: &Timeline) -> (f64, &'static str) {
    match timeline.cursor {
        Some(t) if timeline.replay => (t, "replay"),
        Some(t) => (t, "scrubbed"),
        None => (live_s, "live"),
    }
}

/// The timeline row: with the run paused, a slider over what is held (the time and
/// step shown), replay and its speed, and Live; while playing, how to start.
/// Returns a request to go live.
pub fn timeline_ui(
    ui: &mut egui::Ui,
    timeline: &mut Timeline,
    range: Option<(f64, f64)>,
    playing: bool,
) -> Option<TimelineRequest> {
    let mut request = None;
    // wrapped: on a narrow panel (UI scale 2.0 on a 1024x640 window leaves it 276
    // points) the hint and the buttons take a second line rather than widen the panel
    // past its edge, and every plot under them with it
    ui.horizontal_wrapped(|ui| {
        ui.label("Timeline");
        let Some((first, last)) = range else {
            ui.weak("nothing recorded yet");
            return;
        };
        if playing && timeline.cursor.is_none() {
            ui.weak(format!(
                "live · {:.1} s held · pause (Space) to scrub the last {:.0} s",
                last - first,
                TIMELINE_S
            ));
            return;
        }
        let mut t = timeline.cursor.unwrap_or(last);
        // the rest of the row (time, Replay, speed, Live) takes about 340 points, and the
        // row wraps where even a 90-point slider leaves too little (presenter mode at
        // 1024x640 has room for 90)
        let width = (ui.available_width() - 370.0).max(90.0);
        ui.spacing_mut().slider_width = width;
        let r = ui
            .add(
                // three decimals shown, none rounded: a slider that rounds its value
                // reports a change each frame the replayed cursor is not on a
                // millisecond (0.1 + 0.1 + 0.1), which stopped the replay at 0.3 s
                egui::Slider::new(&mut t, first..=last.max(first + 1e-6))
                    .suffix(" s")
                    .custom_formatter(|v, _| format!("{v:.3}"))
                    .clamping(egui::SliderClamping::Always),
            )
            .on_hover_text(
                "Drag to scrub: the biped, the HUD and the plots follow. Left/Right 10 ms, \
                 Shift+Left/Right one step, Home/End",
            );
        if r.changed() {
            timeline.cursor = if t >= last - 1e-9 { None } else { Some(t) };
            timeline.replay = false;
        }
        let label = if timeline.replay {
            "Stop replay"
        } else {
            "Replay"
        };
        // as wide as its longer label, so that the row keeps its layout when it
        // changes (a wider "Stop replay" pushed Live to a new row and the plots jumped:
        // issue 36.8)
        let widest = ui
            .painter()
            .layout_no_wrap(
                "Stop replay".into(),
                egui::TextStyle::Button.resolve(ui.style()),
                egui::Color32::WHITE,
            )
            .size()
            .x
            + 2.0 * ui.spacing().button_padding.x;
        if ui
            .add(egui::Button::new(label).min_size(egui::vec2(widest, 0.0)))
            .on_hover_text("Play the recorded run back from the cursor")
            .clicked()
        {
            timeline.replay = !timeline.replay;
            if timeline.replay && timeline.cursor.is_none() {
                timeline.cursor = Some(first);
            }
        }
        egui::ComboBox::from_label("speed")
            .width(64.0)
            .selected_text(format!("{}×", timeline.replay_speed))
            .show_ui(ui, |ui| {
                for s in REPLAY_SPEEDS {
                    ui.selectable_value(&mut timeline.replay_speed, s, format!("{s}×"));
                }
            })
            .response
            .on_hover_text(
                "How fast Replay plays the recorded run, × real time (0.25× slows a step down \
                 for a class)",
            );
        if ui
            .button("Live")
            .on_hover_text("Back to the running simulation, and play")
            .clicked()
        {
            timeline.to_end();
            request = Some(TimelineRequest::Live);
        }
    });
    request
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(t: f64) -> Sample {
        crate::app::test_sample(t)
    }

    /// Every 10 ms of the last 120 s, no more, whatever the run's length.
    #[test]
    fn the_buffer_keeps_every_10_ms_of_the_last_two_minutes() {
        let mut b = TimelineBuffer::default();
        let base = sample(0.0);
        for i in 0..=300_000 {
            let mut s = base;
            s.t_s = i as f64 * 1e-3;
            b.push(&s);
            assert!(b.len() <= TimelineBuffer::CAPACITY);
        }
        let (first, last) = b.range().unwrap();
        assert!((last - 300.0).abs() < 1e-9);
        assert!((last - first - TIMELINE_S).abs() < 0.011, "{first}..{last}");
        assert!((b.len() as f64 - TIMELINE_S / TIMELINE_EVERY_S).abs() <= 1.0);
        let n = b.nearest(250.004).unwrap().t_s;
        assert!((n - 250.0).abs() < 1e-9, "{n}");
        assert!((b.nearest(-1.0).unwrap().t_s - first).abs() < 1e-12);
        // a window of 5 s around 250 s: 3.75 s before, 1.25 s after
        let w = b.around(250.0, 5.0);
        assert!(
            (w[0].t_s - 246.25).abs() < 0.011 && (w.last().unwrap().t_s - 251.25).abs() < 0.011
        );
        // near the end it shifts to end at the last sample
        let w = b.around(299.9, 5.0);
        assert!((w.last().unwrap().t_s - 300.0).abs() < 1e-9 && (w[0].t_s - 295.0).abs() < 0.011);
        // a new run (time going back) starts over
        b.push(&sample(0.0));
        assert_eq!(b.len(), 1);
    }

    /// Keys move the cursor 10 ms or a step within what is held; forward from live
    /// asks to advance the run; past the end goes live; replay runs to the end.
    #[test]
    fn the_cursor_moves_within_the_record_and_goes_live_at_its_end() {
        let range = Some((10.0, 20.0));
        let mut t = Timeline::new();
        assert_eq!(
            t.step(KEY_STEP_S, range),
            Some(TimelineRequest::Advance(0.01))
        );
        assert_eq!(t.cursor, None);
        assert_eq!(t.step(-KEY_STEP_S, range), None);
        assert!((t.cursor.unwrap() - 19.99).abs() < 1e-12);
        t.step(-1.0, range);
        assert!((t.cursor.unwrap() - 18.99).abs() < 1e-12);
        t.step(-100.0, range);
        assert_eq!(t.cursor, Some(10.0));
        t.step(5.0, range);
        assert_eq!(t.cursor, Some(15.0));
        t.step(5.0, range);
        assert_eq!(t.cursor, None, "the end is live");
        t.to_start(range);
        assert_eq!(t.cursor, Some(10.0));
        t.replay = true;
        t.replay_speed = 2.0;
        t.advance_replay(100.0, range);
        assert_eq!(t.cursor, Some(10.0), "the first frame starts the clock");
        t.advance_replay(100.5, range);
        assert_eq!(t.cursor, Some(11.0));
        t.advance_replay(110.5, range);
        assert_eq!(
            t.cursor,
            Some(13.0),
            "a stall covers at most MAX_REPLAY_FRAME_S"
        );
        for k in 1..=4 {
            t.advance_replay(110.5 + k as f64, range);
        }
        assert_eq!(
            (t.cursor, t.replay),
            (None, false),
            "at the end it goes live"
        );
        assert_eq!(t.step(1.0, None), None);
    }

    /// Replay keeps its rate whatever the frame rate: with a fake clock at 1 and at 60
    /// frames per second, at 1× and 4×, the cursor is where the wall time says after
    /// 5 s of frames, and the replay is still on.
    #[test]
    fn replay_keeps_its_rate_at_any_frame_rate() {
        for fps in [1.0, 60.0] {
            for speed in [1.0, 4.0] {
                let range = Some((0.0, 120.0));
                let mut t = Timeline::new();
                t.replay = true;
                t.replay_speed = speed;
                t.cursor = Some(2.0);
                let frames = (5.0 * fps) as usize;
                for k in 0..=frames {
                    t.advance_replay(1000.0 + k as f64 / fps, range);
                }
                let want = 2.0 + 5.0 * speed;
                assert!(t.replay, "{fps} fps {speed}x");
                assert!(
                    (t.cursor.unwrap() - want).abs() < 1e-9,
                    "{fps} fps {speed}x: {:?}",
                    t.cursor
                );
            }
        }
        // stopped, the clock restarts: no jump when replay starts again later
        let mut t = Timeline::new();
        t.cursor = Some(1.0);
        t.replay = true;
        t.advance_replay(0.0, Some((0.0, 10.0)));
        t.replay = false;
        t.advance_replay(5.0, Some((0.0, 10.0)));
        t.replay = true;
        t.advance_replay(50.0, Some((0.0, 10.0)));
        assert_eq!(t.cursor, Some(1.0));
    }

    /// The timeline row leaves a replayed cursor as it is (a slider that rounded it to
    /// its three decimals reported a change, and the change stopped the replay), frame
    /// after frame, at cursors that are not on a millisecond.
    #[test]
    fn the_timeline_row_does_not_stop_a_replay() {
        let mut harness = egui_kittest::Harness::new_ui_state(
            |ui, t: &mut Timeline| {
                timeline_ui(ui, t, Some((0.0, 30.0)), false);
            },
            Timeline::new(),
        );
        let mut cursor = 0.0;
        for _ in 0..20 {
            cursor += 0.1;
            harness.state_mut().replay = true;
            harness.state_mut().cursor = Some(cursor);
            harness.run();
            assert!(harness.state().replay, "replay stopped at {cursor}");
            assert_eq!(harness.state().cursor, Some(cursor));
        }
    }
}
