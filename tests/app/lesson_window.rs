//! The lesson window: its pages, starting a lesson, and a teacher's folder.

use super::*;

/// Help > Lessons: the page turns with Previous and Next (disabled at the ends), shows
/// the lesson's text, what to watch and what to try, and "Start this lesson" asks for
/// the lesson on the page, whose configuration is its preset with its changes.
#[test]
fn the_lesson_page_turns_and_starts_the_lesson_shown() {
    use gaitlab::app::windows::lessons::{LessonAction, lesson_ui};
    let all = gaitlab::lessons::builtin().unwrap();
    let n = all.len();
    let mut harness = Harness::new_ui_state(
        move |ui, state: &mut (usize, Option<LessonAction>)| {
            if let Some(a) = lesson_ui(ui, &all, &mut state.0) {
                state.1 = Some(a);
            }
        },
        (0, None),
    );
    harness.run();
    assert!(
        harness
            .query_by_label(&format!("Lesson 1 of {n}"))
            .is_some()
    );
    assert!(
        harness
            .query_by_label("Computed torque control (Case 1)")
            .is_some()
    );
    assert!(harness.query_by_label("Watch").is_some());
    assert!(harness.query_by_label("Then try").is_some());
    // Previous is disabled on the first page
    harness.get_by_label("< Previous").click();
    harness.run();
    assert_eq!(harness.state().0, 0);
    for _ in 0..4 {
        harness.get_by_label("Next >").click();
        harness.run();
    }
    assert_eq!(harness.state().0, 4);
    assert!(
        harness
            .query_by_label(&format!("Lesson 5 of {n}"))
            .is_some()
    );
    assert!(
        harness
            .query_by_label_contains("plant.payload_kg = 20")
            .is_some(),
        "the page says what the lesson changes"
    );
    assert_eq!(harness.state().1, None, "turning pages starts nothing");
    harness.get_by_label("Start this lesson").click();
    harness.run();
    assert_eq!(harness.state().1, Some(LessonAction::Start(4)));
    // Next stops at the last page
    for _ in 0..n {
        harness.get_by_label("Next >").click();
        harness.run();
    }
    assert_eq!(harness.state().0, n - 1);
}

/// The lesson window's folder row: Open and Built-in are asked for by name, with the
/// folder as typed (the app reads it with `lessons::from_dir`, tested in
/// tests/lessons.rs).
#[test]
fn the_lesson_folder_row_opens_a_teachers_folder() {
    use gaitlab::app::windows::lessons::{LessonAction, lesson_folder_ui};
    let mut harness = Harness::new_ui_state(
        |ui, state: &mut (String, Vec<LessonAction>)| {
            if let Some(a) = lesson_folder_ui(ui, &mut state.0) {
                state.1.push(a);
            }
        },
        ("assets/lessons".to_string(), Vec::new()),
    );
    harness.run();
    harness
        .get(egui_kittest::kittest::By::new().role(egui::accesskit::Role::TextInput))
        .set_text_value_accesskit("/home/teacher/lessons");
    harness.run();
    assert_eq!(harness.state().0, "/home/teacher/lessons");
    harness.get_by_label("Open").click();
    harness.run();
    harness.get_by_label("Built-in").click();
    harness.run();
    assert_eq!(
        harness.state().1,
        vec![LessonAction::OpenFolder, LessonAction::BuiltIn]
    );
}
