//! Where the app's files go, as plain functions of what was typed and what is on disk:
//! default names that say what they hold, a typed folder or file path resolved to a
//! file, the next free numbered name (`gaitlab-window-2.png`, `-3`, ...), and one CSV
//! per run in compare mode (`<stem>-<run label slug>.csv`).

use std::path::{Path, PathBuf};

use crate::sim::Sample;

/// What the form asks for once a path is accepted (and replacing confirmed).
#[derive(Clone, Debug, PartialEq)]
pub struct PathRequest {
    /// What to do.
    pub action: FileAction,
    /// The file (in compare mode, the CSV base the runs' names derive from).
    pub path: PathBuf,
}

/// What the File menu, the shortcuts and the paths window can do with a file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FileAction {
    /// A screenshot of the whole window (PNG).
    WindowPng,
    /// A screenshot of the viewport alone (PNG).
    ViewportPng,
    /// The recorded run(s) as CSV.
    Csv,
    /// The current parameters as a preset (TOML).
    SavePreset,
    /// Load a preset (TOML).
    OpenPreset,
    /// Walk a measured gait: clinical joint angles over one cycle (CSV).
    ImportGait,
}

impl FileAction {
    /// Every action, in the order the paths window lists them.
    pub const ALL: [FileAction; 6] = [
        FileAction::WindowPng,
        FileAction::ViewportPng,
        FileAction::Csv,
        FileAction::SavePreset,
        FileAction::OpenPreset,
        FileAction::ImportGait,
    ];

    /// The label of its choice in the paths window.
    pub fn label(self) -> &'static str {
        match self {
            FileAction::WindowPng => "Window PNG",
            FileAction::ViewportPng => "Viewport PNG",
            FileAction::Csv => "CSV",
            FileAction::SavePreset => "Save preset",
            FileAction::OpenPreset => "Open preset",
            FileAction::ImportGait => "Import gait",
        }
    }

    /// The file extension, without the dot.
    pub fn extension(self) -> &'static str {
        match self {
            FileAction::WindowPng | FileAction::ViewportPng => "png",
            FileAction::Csv | FileAction::ImportGait => "csv",
            FileAction::SavePreset | FileAction::OpenPreset => "toml",
        }
    }

    /// True for the actions that write a file (all but opening a preset or a gait).
    pub fn writes(self) -> bool {
        !matches!(self, FileAction::OpenPreset | FileAction::ImportGait)
    }

    /// The start of its default file name.
    fn stem(self) -> &'static str {
        match self {
            FileAction::WindowPng => "gaitlab-window",
            FileAction::ViewportPng => "gaitlab-viewport",
            FileAction::Csv => "gaitlab-run",
            FileAction::SavePreset | FileAction::OpenPreset => "gaitlab-preset",
            FileAction::ImportGait => "gait",
        }
    }
}

/// What the default names and the files written depend on: the main run's label and
/// the compared runs' labels (empty without compare mode).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SaveContext {
    /// The main run's label (its controller), e.g. "CTC".
    pub main_label: String,
    /// The labels of the runs beside the main one.
    pub compared_labels: Vec<String>,
}

impl SaveContext {
    /// True when runs are compared beside the main one.
    pub fn comparing(&self) -> bool {
        !self.compared_labels.is_empty()
    }

    /// The default file name of `action`: its stem and what it shows, e.g.
    /// `gaitlab-run-ctc.csv`; in compare mode `gaitlab-window-compare.png` and the CSV
    /// base `gaitlab-run-compare.csv` (each run's label is added to its own file, so
    /// they never meet a single run's default names).
    pub fn default_name(&self, action: FileAction) -> String {
        let tag = match action {
            FileAction::WindowPng | FileAction::ViewportPng | FileAction::Csv
                if self.comparing() =>
            {
                "compare".to_string()
            }
            _ => slug(&self.main_label),
        };
        if tag.is_empty() || tag == "run" {
            format!("{}.{}", action.stem(), action.extension())
        } else {
            format!("{}-{tag}.{}", action.stem(), action.extension())
        }
    }

    /// The labels of every run exported, main first.
    pub fn run_labels(&self) -> Vec<String> {
        let mut v = vec![self.main_label.clone()];
        v.extend(self.compared_labels.iter().cloned());
        v
    }

    /// Every file `action` writes for the chosen `path`: `path` itself, or in compare
    /// mode one CSV per run ([`run_csv_paths`]); nothing for opening a preset.
    pub fn targets(&self, action: FileAction, path: &Path) -> Vec<PathBuf> {
        match action {
            FileAction::OpenPreset | FileAction::ImportGait => Vec::new(),
            FileAction::Csv if self.comparing() => run_csv_paths(path, &self.run_labels()),
            _ => vec![path.to_path_buf()],
        }
    }

    /// The targets of `action` at `path` that exist already.
    pub fn existing_targets(&self, action: FileAction, path: &Path) -> Vec<PathBuf> {
        self.targets(action, path)
            .into_iter()
            .filter(|p| p.exists())
            .collect()
    }

    /// `path`, or the first numbered variant of it none of whose targets exists and
    /// which `busy` does not claim (a screenshot still being saved).
    pub fn next_free(&self, action: FileAction, path: &Path, busy: &[PathBuf]) -> PathBuf {
        next_free_path_where(path, |p| {
            self.targets(action, p)
                .iter()
                .any(|t| t.exists() || busy.contains(t))
        })
    }
}

/// `text` as a file-name part: lower case ASCII letters and digits, every other run of
/// characters one `-` ("SMC boundary layer" → `smc-boundary-layer`); `run` if nothing
/// is left.
pub fn slug(text: &str) -> String {
    let mut out = String::new();
    for c in text.chars() {
        if c.is_ascii_alphanumeric() {
            out.push(c.to_ascii_lowercase());
        } else if !out.is_empty() && !out.ends_with('-') {
            out.push('-');
        }
    }
    let out = out.trim_end_matches('-');
    if out.is_empty() {
        "run".to_string()
    } else {
        out.to_string()
    }
}

/// The slugs of `labels`, made unique by numbering repeats (`smc`, `smc-2`).
pub fn unique_slugs(labels: &[String]) -> Vec<String> {
    let mut out: Vec<String> = Vec::with_capacity(labels.len());
    for label in labels {
        let base = slug(label);
        let mut candidate = base.clone();
        let mut n = 2;
        while out.contains(&candidate) {
            candidate = format!("{base}-{n}");
            n += 1;
        }
        out.push(candidate);
    }
    out
}

/// One CSV path per run: `<stem>-<run label slug>.<ext>` beside `path`
/// (`runs/out.csv` with CTC and "SMC boundary layer" → `runs/out-ctc.csv`,
/// `runs/out-smc-boundary-layer.csv`).
pub fn run_csv_paths(path: &Path, labels: &[String]) -> Vec<PathBuf> {
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().into_owned())
        .unwrap_or_else(|| "csv".into());
    unique_slugs(labels)
        .into_iter()
        .map(|s| path.with_file_name(format!("{stem}-{s}.{ext}")))
        .collect()
}

/// The file a typed path names: a folder (existing, or typed with a trailing `/`)
/// gets `default_name` appended; a name without an extension gets the default's; a
/// leading `~/` is the home folder. Refused: nothing typed, and a file in a folder
/// that does not exist.
pub fn resolve_export_path(
    typed: &str,
    default_name: &str,
) -> crate::app::error::AppResult<PathBuf> {
    let typed = typed.trim();
    if typed.is_empty() {
        return Err(crate::app::error::AppError::NoPath);
    }
    let mut path = expand_home(typed);
    if path.is_dir() || typed.ends_with('/') || typed.ends_with(std::path::MAIN_SEPARATOR) {
        path = path.join(default_name);
    } else if path.extension().is_none()
        && let Some(ext) = Path::new(default_name).extension()
    {
        path.set_extension(ext);
    }
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if !folder.is_dir() {
        return Err(crate::app::error::AppError::NoFolder(folder.to_path_buf()));
    }
    Ok(path)
}

/// `~/x` with the home folder (from `HOME`) in place of `~`.
fn expand_home(typed: &str) -> PathBuf {
    match (typed.strip_prefix("~/"), std::env::var_os("HOME")) {
        (Some(rest), Some(home)) => Path::new(&home).join(rest),
        _ => PathBuf::from(typed),
    }
}

/// The folder a typed path is in: itself if it is a folder, else its parent (`.` for a
/// bare name).
pub fn folder_of(typed: &str) -> PathBuf {
    let path = expand_home(typed.trim());
    if path.is_dir() {
        return path;
    }
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// `path` if no file is there, else the first of `<stem>-2`, `<stem>-3`, ... that is
/// free (a stem already ending in `-N` counts on from N).
pub fn next_free_path(path: &Path) -> PathBuf {
    next_free_path_where(path, |p| p.exists())
}

/// [`next_free_path`] with `taken` deciding what is free.
pub fn next_free_path_where(path: &Path, taken: impl Fn(&Path) -> bool) -> PathBuf {
    if !taken(path) {
        return path.to_path_buf();
    }
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let (base, from) = counter_base(&stem);
    let ext = path.extension().map(|e| e.to_string_lossy().into_owned());
    (from.max(1) + 1..)
        .map(|n| {
            let name = match &ext {
                Some(e) => format!("{base}-{n}.{e}"),
                None => format!("{base}-{n}"),
            };
            path.with_file_name(name)
        })
        .find(|p| !taken(p))
        .expect("some number is free")
}

/// True when `path` is `default_name` or a numbered variant of it
/// (`gaitlab-run-ctc-3.csv` for `gaitlab-run-ctc.csv`).
pub fn is_numbered_default(path: &Path, default_name: &str) -> bool {
    let stem_of = |p: &Path| {
        p.file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default()
    };
    let default = Path::new(default_name);
    let (stem, default_stem) = (stem_of(path), stem_of(default));
    path.extension() == default.extension()
        && (stem == default_stem || counter_base(&stem).0 == default_stem)
}

/// A stem's base and its counter: `gaitlab-window-3` → (`gaitlab-window`, 3);
/// `gaitlab-window` → (itself, 1). Counters have one to four digits.
fn counter_base(stem: &str) -> (&str, u32) {
    if let Some((base, digits)) = stem.rsplit_once('-')
        && !base.is_empty()
        && (1..=4).contains(&digits.len())
        && digits.bytes().all(|b| b.is_ascii_digit())
        && let Ok(n) = digits.parse::<u32>()
    {
        return (base, n);
    }
    (stem, 1)
}

/// Writes one CSV per run at `paths` (same columns as `gaitlab run --csv`, each
/// atomically; the estimate columns for a run whose estimates moved: an adaptive
/// one); returns each file with its number of rows.
pub fn write_run_csvs(
    paths: &[PathBuf],
    runs: &[Vec<Sample>],
) -> anyhow::Result<Vec<(PathBuf, usize)>> {
    anyhow::ensure!(paths.len() == runs.len(), "one path per run");
    let mut written = Vec::with_capacity(runs.len());
    for (path, samples) in paths.iter().zip(runs) {
        let adaptive = samples.iter().any(|s| s.estimate != samples[0].estimate);
        crate::export::write_run_csv(path, samples, adaptive)?;
        written.push((path.clone(), samples.len()));
    }
    Ok(written)
}

/// The status-bar note of a CSV export: the file and its rows, or with several runs
/// the folder and each file.
pub fn csv_note(written: &[(PathBuf, usize)]) -> String {
    match written {
        [(p, n)] => format!("wrote {n} rows to {}", p.display()),
        _ => {
            let folder = written
                .first()
                .and_then(|(p, _)| p.parent())
                .map(|p| p.display().to_string())
                .unwrap_or_default();
            let files: Vec<String> = written
                .iter()
                .map(|(p, n)| {
                    let name = p.file_name().unwrap_or_default().to_string_lossy();
                    format!("{name} ({n} rows)")
                })
                .collect();
            format!("wrote one CSV per run in {folder}: {}", files.join(", "))
        }
    }
}

#[cfg(test)]
#[path = "save_paths_tests.rs"]
mod tests;
