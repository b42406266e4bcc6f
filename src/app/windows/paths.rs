//! The "Save and open by path" form, for machines without a file dialog: what to do,
//! a file path with a free default name filled in (a typed folder gets the default
//! name), and an explicit Overwrite / Cancel before replacing a file.

use std::path::PathBuf;

use std::collections::HashMap;

pub use crate::app::files::save_paths::PathRequest;
use crate::app::files::save_paths::{self, FileAction, SaveContext};
use crate::app::windows::window::{AppRequest, AppWindow, WindowContext};

/// The form's state.
#[derive(Clone, Debug, PartialEq)]
pub struct PathsForm {
    /// What the button does.
    pub action: FileAction,
    /// The path as typed.
    pub path: String,
    /// The resolved path and the files there that saving would replace, waiting for
    /// Overwrite or Cancel.
    pub confirm: Option<(PathBuf, Vec<PathBuf>)>,
    /// Why the last try was refused.
    pub error: Option<String>,
}

impl PathsForm {
    /// The form for `action`, with its free default path in `folder`.
    pub fn new(action: FileAction, folder: &std::path::Path, ctx: &SaveContext) -> Self {
        Self {
            action,
            path: default_path_text(action, folder, ctx),
            confirm: None,
            error: None,
        }
    }

    /// The form for `action` at `path`, already asking whether to replace `existing`.
    pub fn confirming(action: FileAction, path: PathBuf, existing: Vec<PathBuf>) -> Self {
        Self {
            action,
            path: path.display().to_string(),
            confirm: Some((path, existing)),
            error: None,
        }
    }
}

/// The text of `action`'s default path in `folder`: its default name, numbered past
/// the files already there (for opening a preset, the plain default name).
pub fn default_path_text(
    action: FileAction,
    folder: &std::path::Path,
    ctx: &SaveContext,
) -> String {
    let path = folder.join(ctx.default_name(action));
    let path = if action.writes() {
        ctx.next_free(action, &path, &[])
    } else {
        path
    };
    path.display().to_string()
}

/// Draws the form; returns the request once a path is accepted.
pub fn paths_form_ui(
    ui: &mut egui::Ui,
    form: &mut PathsForm,
    ctx: &SaveContext,
) -> Option<PathRequest> {
    ui.label("Without a file dialog: choose what to save or open, and type a file or a folder.");
    action_choice_ui(ui, form, ctx);
    let edited = ui
        .horizontal(|ui| {
            let label = ui.label("Path");
            ui.add(egui::TextEdit::singleline(&mut form.path).desired_width(420.0))
                .labelled_by(label.id)
                .changed()
        })
        .inner;
    if edited {
        form.confirm = None;
        form.error = None;
    }
    if form.action == FileAction::Csv && ctx.comparing() {
        ui.label("Compare mode: one CSV per run, the run's name added to the file name.");
    }
    if let Some((path, existing)) = form.confirm.clone() {
        return confirm_ui(ui, form, path, &existing);
    }
    let button = if form.action.writes() { "Save" } else { "Open" };
    let mut request = None;
    if ui.button(button).clicked() {
        request = submit(form, ctx);
    }
    if let Some(e) = &form.error {
        ui.colored_label(ui.visuals().error_fg_color, e);
    }
    request
}

/// The radio buttons choosing what to do; a new choice puts its default name in the
/// folder typed so far.
fn action_choice_ui(ui: &mut egui::Ui, form: &mut PathsForm, ctx: &SaveContext) {
    ui.horizontal_wrapped(|ui| {
        for action in FileAction::ALL {
            if ui
                .radio_value(&mut form.action, action, action.label())
                .changed()
            {
                let folder = save_paths::folder_of(&form.path);
                form.path = default_path_text(action, &folder, ctx);
                form.confirm = None;
                form.error = None;
            }
        }
    });
}

/// "Save": resolves the path; asks before replacing a file, else accepts it.
fn submit(form: &mut PathsForm, ctx: &SaveContext) -> Option<PathRequest> {
    let default_name = ctx.default_name(form.action);
    let path = match save_paths::resolve_export_path(&form.path, &default_name) {
        Ok(p) => p,
        Err(e) => {
            form.error = Some(e.to_string());
            return None;
        }
    };
    form.error = None;
    if !form.action.writes() {
        if !path.is_file() {
            form.error = Some(format!("there is no file {}", path.display()));
            return None;
        }
        return Some(PathRequest {
            action: form.action,
            path,
        });
    }
    let existing = ctx.existing_targets(form.action, &path);
    if !existing.is_empty() {
        form.path = path.display().to_string();
        form.confirm = Some((path, existing));
        return None;
    }
    Some(PathRequest {
        action: form.action,
        path,
    })
}

/// "X already exists": Overwrite accepts the path, Cancel goes back to editing it.
fn confirm_ui(
    ui: &mut egui::Ui,
    form: &mut PathsForm,
    path: PathBuf,
    existing: &[PathBuf],
) -> Option<PathRequest> {
    let names: Vec<String> = existing.iter().map(|p| p.display().to_string()).collect();
    let what = if names.len() == 1 {
        format!("{} already exists. Replace it?", names[0])
    } else {
        format!(
            "These files already exist: {}. Replace them?",
            names.join(", ")
        )
    };
    ui.colored_label(ui.visuals().warn_fg_color, what);
    let mut request = None;
    ui.horizontal(|ui| {
        if ui.button("Overwrite").clicked() {
            request = Some(PathRequest {
                action: form.action,
                path: path.clone(),
            });
            form.confirm = None;
        }
        if ui.button("Cancel").clicked() {
            form.confirm = None;
        }
    });
    request
}

/// File > Paths: the "Save and open by path" form when open, and the path each
/// action last wrote (Ctrl+S and Ctrl+E number on from it).
#[derive(Default)]
pub(in crate::app) struct PathsWindow {
    /// The form, when the window is open.
    pub form: Option<PathsForm>,
    /// The path each action last wrote.
    pub last_paths: HashMap<FileAction, PathBuf>,
}

impl AppWindow for PathsWindow {
    fn title(&self) -> &str {
        "Save and open by path"
    }

    fn is_open(&self) -> bool {
        self.form.is_some()
    }

    /// Closes the form (it is opened on an action, by [`PathsForm::new`]).
    fn set_open(&mut self, open: bool) {
        if !open {
            self.form = None;
        }
    }

    /// The "Save and open by path" window ([`paths_form_ui`]).
    fn ui(&mut self, ctx: &egui::Context, app: &mut WindowContext<'_>) {
        let Some(mut form) = self.form.take() else {
            return;
        };
        let mut open = true;
        let mut request = None;
        egui::Window::new(self.title())
            .constrain_to(app.area)
            .default_width(560.0)
            .open(&mut open)
            .resizable(true)
            .show(ctx, |ui| request = paths_form_ui(ui, &mut form, app.save));
        if open {
            self.form = Some(form);
        }
        // accepted: done, like a dialog (the status bar says how it went)
        if let Some(r) = request {
            self.form = None;
            app.requests.push(AppRequest::Perform(r));
        }
    }
}
