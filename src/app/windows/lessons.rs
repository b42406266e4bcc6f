//! Help > Lessons (L): the guided sequence of `assets/lessons/`, one page at a time.
//! "Start this lesson" loads its configuration, picks its third plot and walks from
//! the start; Previous / Next turn the page without touching the run.

use crate::app::status_message::MessageKind;
use crate::lessons::Lesson;

use crate::app::windows::window::{AppRequest, AppWindow, WindowContext};

/// What the lesson page asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LessonAction {
    /// Load lesson `index` (0-based) and walk.
    Start(usize),
    /// Read the lessons of the folder typed.
    OpenFolder,
    /// Back to the built-in lessons.
    BuiltIn,
}

/// One lesson's page: "Lesson k of n", the title, the text, what to watch and what to
/// try, and the buttons. `index` is the page shown (0-based), moved by Previous and
/// Next.
pub fn lesson_ui(ui: &mut egui::Ui, lessons: &[Lesson], index: &mut usize) -> Option<LessonAction> {
    let Some(last) = lessons.len().checked_sub(1) else {
        ui.label("No lessons.");
        return None;
    };
    *index = (*index).min(last);
    let mut action = None;
    ui.horizontal(|ui| {
        if ui
            .add_enabled(*index > 0, egui::Button::new("< Previous"))
            .clicked()
        {
            *index -= 1;
        }
        ui.label(format!("Lesson {} of {}", *index + 1, lessons.len()));
        if ui
            .add_enabled(*index < last, egui::Button::new("Next >"))
            .clicked()
        {
            *index += 1;
        }
    });
    let lesson = &lessons[*index];
    ui.separator();
    ui.heading(&lesson.title);
    ui.label(lesson.text.trim());
    ui.add_space(6.0);
    ui.label(egui::RichText::new("Watch").strong());
    ui.label(lesson.watch.trim());
    ui.add_space(6.0);
    ui.label(egui::RichText::new("Then try").strong());
    ui.label(lesson.try_next.trim());
    ui.add_space(6.0);
    let mut starts = format!("starts from the preset {}", lesson.preset);
    if !lesson.set.is_empty() {
        starts.push_str(" with ");
        starts.push_str(&set_summary(&lesson.set));
    }
    ui.small(starts);
    if ui
        .button("Start this lesson")
        .on_hover_text("Loads the lesson's parameters and walks from the start")
        .clicked()
    {
        action = Some(LessonAction::Start(*index));
    }
    action
}

/// `plant.payload_kg = 20, plant.payload_height_m = 0.5`: the lesson's changes to its
/// preset, as dotted keys.
pub fn set_summary(set: &toml::Table) -> String {
    crate::config_keys::leaves(set)
        .iter()
        .map(|(key, v)| format!("{key} = {v}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The row under the lessons: a folder of lesson files to open instead of the built-in
/// ones (a teacher's own), or back to the built-in ones. Returns what was clicked.
pub fn lesson_folder_ui(ui: &mut egui::Ui, folder: &mut String) -> Option<LessonAction> {
    let mut action = None;
    ui.separator();
    ui.horizontal(|ui| {
        let label = ui.label("Lesson folder");
        // as wide as the dock leaves beside the buttons, not wider
        let width = (ui.available_width() - 130.0).clamp(80.0, 220.0);
        ui.add(egui::TextEdit::singleline(folder).desired_width(width))
            .labelled_by(label.id)
            .on_hover_text(
                "A folder of lesson files (*.toml, read in name order): see assets/lessons",
            );
        if ui.button("Open").clicked() {
            action = Some(LessonAction::OpenFolder);
        }
        if ui.button("Built-in").clicked() {
            action = Some(LessonAction::BuiltIn);
        }
    });
    action
}

/// Help > Lessons (L): the lessons, the page shown, the folder typed under them, and
/// whether the window is open.
pub(in crate::app) struct LessonsWindow {
    open: bool,
    lessons: Vec<Lesson>,
    index: usize,
    /// The folder typed under the lessons.
    folder: String,
}

impl LessonsWindow {
    /// The window on `lessons`, open when `open`.
    pub(in crate::app) fn new(lessons: Vec<Lesson>, open: bool) -> Self {
        Self {
            open,
            lessons,
            index: 0,
            folder: "assets/lessons".into(),
        }
    }

    /// Loads lesson `i` (0-based): asks for its configuration (for `endless` runs,
    /// endless, unless the lesson sets `simulation.steps`: then its steps, Endless
    /// unticked, so that the lesson applies whole), its third plot, and a walk.
    pub(in crate::app) fn start(&mut self, i: usize, endless: bool, out: &mut Vec<AppRequest>) {
        let Some(lesson) = self.lessons.get(i) else {
            return;
        };
        let title = lesson.title.clone();
        let third_plot = lesson.third_plot;
        let compare = lesson.compare.clone();
        let rates = lesson.compare_rates_hz.clone();
        let sets_steps = lesson
            .set
            .get("simulation")
            .and_then(toml::Value::as_table)
            .is_some_and(|t| t.contains_key("steps"));
        match lesson.config() {
            Ok(mut config) => {
                if sets_steps {
                    out.push(AppRequest::Endless(false));
                } else if endless {
                    config.simulation.steps = crate::app::sim_link::ENDLESS_STEPS;
                }
                if let Some(k) = third_plot {
                    out.push(AppRequest::ThirdPlot(k));
                }
                self.index = i;
                out.push(AppRequest::LoadConfig(
                    Box::new(config),
                    format!("lesson {}: {title}", i + 1),
                ));
                // the runs it compares, or none left from another lesson
                out.push(if rates.is_empty() {
                    AppRequest::Compare(compare)
                } else {
                    AppRequest::CompareClocks(rates)
                });
                out.push(AppRequest::Play);
            }
            Err(e) => out.push(AppRequest::Say {
                text: format!("cannot start lesson {}: {e}", i + 1),
                kind: MessageKind::Error,
            }),
        }
    }
}

impl AppWindow for LessonsWindow {
    fn title(&self) -> &str {
        "Lessons"
    }

    fn is_open(&self) -> bool {
        self.open
    }

    fn set_open(&mut self, open: bool) {
        self.open = open;
    }

    /// Docked: drawn by [`AppWindow::dock_ui`].
    fn ui(&mut self, _ctx: &egui::Context, _app: &mut WindowContext<'_>) {}

    fn docked(&self) -> bool {
        true
    }

    /// The lesson's page and the folder row, in the dock at the right, clear of the
    /// left panel the lessons talk about and of the biped.
    fn dock_ui(&mut self, ui: &mut egui::Ui, app: &mut WindowContext<'_>) {
        let mut action = lesson_ui(ui, &self.lessons, &mut self.index);
        if let Some(a) = lesson_folder_ui(ui, &mut self.folder) {
            action = Some(a);
        }
        match action {
            Some(LessonAction::Start(i)) => self.start(i, app.settings.endless, &mut app.requests),
            Some(LessonAction::OpenFolder) => {
                let dir = std::path::PathBuf::from(self.folder.trim());
                match crate::lessons::from_dir(&dir) {
                    Ok(l) => {
                        let n = l.len();
                        self.lessons = l;
                        self.index = 0;
                        app.say(
                            format!("{n} lessons from {}", dir.display()),
                            MessageKind::Information,
                        );
                    }
                    Err(e) => app.say(format!("cannot open the lessons: {e}"), MessageKind::Error),
                }
            }
            Some(LessonAction::BuiltIn) => match crate::lessons::builtin() {
                Ok(l) => {
                    self.lessons = l;
                    self.index = 0;
                    app.say("the built-in lessons", MessageKind::Information);
                }
                Err(e) => app.say(format!("{e}"), MessageKind::Error),
            },
            None => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A lesson that sets its steps (lesson 8: 20) unticks Endless and walks them; one
    /// that does not keeps an endless walk endless.
    #[test]
    fn a_lesson_that_sets_its_steps_applies_them_whole() {
        let mut window = LessonsWindow::new(crate::lessons::builtin().unwrap(), true);
        let mut out = Vec::new();
        window.start(7, true, &mut out);
        assert!(matches!(out[0], AppRequest::Endless(false)), "{:?}", out[0]);
        let steps = out.iter().find_map(|r| match r {
            AppRequest::LoadConfig(c, _) => Some(c.simulation.steps),
            _ => None,
        });
        assert_eq!(steps, Some(20));
        let mut out = Vec::new();
        window.start(0, true, &mut out);
        assert!(!out.iter().any(|r| matches!(r, AppRequest::Endless(_))));
        let steps = out.iter().find_map(|r| match r {
            AppRequest::LoadConfig(c, _) => Some(c.simulation.steps),
            _ => None,
        });
        assert_eq!(steps, Some(crate::app::sim_link::ENDLESS_STEPS));
    }
}
