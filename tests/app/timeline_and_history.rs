//! The timeline row (scrub, replay, live) and the run history (A against B).

use super::*;

/// The timeline row: while the run plays it says how to scrub; paused, its slider sets
/// the cursor (the end of the record is live), Replay starts from the cursor, and Live
/// asks to go back to the running simulation.
#[test]
fn the_timeline_row_scrubs_replays_and_goes_live() {
    use gaitlab::app::plots::timeline::{Timeline, TimelineRequest, timeline_ui};
    let mut harness = Harness::new_ui_state(
        |ui, state: &mut (Timeline, bool, Option<TimelineRequest>)| {
            let (t, playing, req) = state;
            if let Some(r) = timeline_ui(ui, t, Some((10.0, 70.0)), *playing) {
                *req = Some(r);
            }
        },
        (Timeline::new(), true, None),
    );
    harness.set_size(egui::vec2(1000.0, 60.0));
    harness.run();
    assert!(
        harness
            .query_by_label_contains("pause (Space) to scrub")
            .is_some()
    );
    harness.state_mut().1 = false;
    harness.run();
    harness
        .get(egui_kittest::kittest::By::new().role(egui::accesskit::Role::Slider))
        .set_value_accesskit(25.5);
    harness.run();
    assert_eq!(harness.state().0.cursor, Some(25.5));
    harness.get_by_label("Replay").click();
    harness.run();
    assert!(harness.state().0.replay);
    assert_eq!(
        harness.state().0.cursor,
        Some(25.5),
        "replay starts at the cursor"
    );
    // Replay and Stop replay take the same room: Live keeps its place
    let live_at = |h: &Harness<'_, (Timeline, bool, Option<TimelineRequest>)>| {
        h.get_by_label("Live").rect().min
    };
    let replaying = live_at(&harness);
    assert!(harness.query_by_label("Stop replay").is_some());
    harness.state_mut().0.replay = false;
    harness.run();
    assert_eq!(live_at(&harness), replaying, "Live stays where it was");
    // the time shown is the cursor's, and says so
    use gaitlab::app::plots::timeline::shown_time;
    assert_eq!(shown_time(70.0, &harness.state().0), (25.5, "scrubbed"));
    harness.state_mut().0.replay = true;
    assert_eq!(shown_time(70.0, &harness.state().0), (25.5, "replay"));
    assert_eq!(shown_time(70.0, &Timeline::new()), (70.0, "live"));
    harness.get_by_label("Live").click();
    harness.run();
    assert_eq!(harness.state().0.cursor, None);
    assert!(!harness.state().0.replay);
    assert_eq!(harness.state().2, Some(TimelineRequest::Live));
}

/// The run history: closed runs are listed newest first, picking A and B shows their
/// parameter diff and metric deltas, and Restore / Re-run name the entry.
#[test]
fn the_history_holds_two_runs_against_each_other() {
    use gaitlab::app::recording::history::{History, Segment};
    use gaitlab::app::windows::history::{HistoryAction, HistoryView, history_ui};
    let mut history = History::default();
    for phi in [1.0, 3.0] {
        let mut c = Config::preset("case2-smc").unwrap();
        c.controller.phi = [phi; 5];
        let out = sim::run(&c).unwrap();
        let mut seg = Segment::new(c, 0);
        for s in &out.samples {
            seg.add(s);
        }
        let id = history.next_id();
        history.push(seg.close(id).unwrap());
    }
    let entries: Vec<_> = history.entries().cloned().collect();
    let mut harness = Harness::new_ui_state(
        move |ui, state: &mut (HistoryView, Option<HistoryAction>)| {
            if let Some(a) = history_ui(ui, &history, &mut state.0) {
                state.1 = Some(a);
            }
        },
        (HistoryView::default(), None),
    );
    harness.set_size(egui::vec2(900.0, 900.0));
    harness.run();
    assert!(harness.query_by_label_contains("Pick A and B").is_some());
    harness.get_by_label("hold #1 as A").click();
    harness.get_by_label("hold #2 as B").click();
    harness.run();
    assert_eq!(
        (harness.state().0.a, harness.state().0.b),
        (Some(1), Some(2))
    );
    assert!(
        harness.query_by_label("controller.phi").is_some(),
        "the diff"
    );
    assert!(
        harness
            .query_by_label("[1.0, 1.0, 1.0, 1.0, 1.0]")
            .is_some()
    );
    // the metric deltas: B's RMS error against A's, as the entries hold them
    let d = entries[1].metrics[5] - entries[0].metrics[5];
    assert!(d > 0.0, "a thicker layer tracks worse");
    assert!(harness.query_by_label(&format!("{d:+.4}")).is_some());
    harness.get_by_label("Restore #1").click();
    harness.run();
    assert_eq!(harness.state().1, Some(HistoryAction::Restore(1)));
    harness.get_by_label("Re-run #2").click();
    harness.run();
    assert_eq!(harness.state().1, Some(HistoryAction::Rerun(2)));
}
