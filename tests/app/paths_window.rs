//! The paths window: a typed file path, overwriting, and compare mode's CSV per run.

use super::*;

/// The paths window's form with what it accepted.
type FormState = (
    gaitlab::app::windows::paths::PathsForm,
    gaitlab::app::files::save_paths::SaveContext,
    Vec<gaitlab::app::windows::paths::PathRequest>,
);

fn paths_form_harness(state: FormState) -> Harness<'static, FormState> {
    Harness::new_ui_state(
        |ui, (form, ctx, accepted): &mut FormState| {
            if let Some(r) = gaitlab::app::windows::paths::paths_form_ui(ui, form, ctx) {
                accepted.push(r);
            }
        },
        state,
    )
}

/// Without a file dialog: the path field holds a free default name, a folder gets it
/// appended, an existing file is replaced only after "Overwrite", and a missing
/// folder is refused in words.
#[test]
fn the_paths_window_takes_a_file_path_and_asks_before_overwriting() {
    use gaitlab::app::files::save_paths::{FileAction, SaveContext};
    use gaitlab::app::windows::paths::{PathRequest, PathsForm};
    let dir = tempfile::tempdir().unwrap();
    let ctx = SaveContext {
        main_label: "CTC".into(),
        compared_labels: vec![],
    };
    let csv = dir.path().join("gaitlab-run-ctc.csv");
    let form = PathsForm::new(FileAction::Csv, dir.path(), &ctx);
    assert_eq!(form.path, csv.display().to_string());
    let mut harness = paths_form_harness((form, ctx.clone(), Vec::new()));
    harness.run();
    harness.get_by_label("Save").click();
    harness.run();
    let want = PathRequest {
        action: FileAction::Csv,
        path: csv.clone(),
    };
    assert_eq!(
        harness.state().2,
        std::slice::from_ref(&want),
        "a free path: saved at once"
    );
    // the file is there now: Save asks, Cancel keeps it, Overwrite replaces it
    std::fs::write(&csv, b"old").unwrap();
    harness.get_by_label("Save").click();
    harness.run();
    assert_eq!(harness.state().2.len(), 1, "not replaced without asking");
    assert!(harness.query_by_label_contains("already exists").is_some());
    harness.get_by_label("Cancel").click();
    harness.run();
    assert_eq!(harness.state().2.len(), 1);
    assert!(harness.query_by_label_contains("already exists").is_none());
    assert!(harness.query_by_label("Overwrite").is_none());
    harness.get_by_label("Save").click();
    harness.run();
    // editing the path withdraws the question
    let field = harness.get_by_label("Path");
    field.focus();
    harness.run();
    harness.get_by_label("Path").type_text("x");
    harness.run();
    assert!(
        harness.query_by_label("Overwrite").is_none(),
        "an edit withdraws it"
    );
    harness.state_mut().0.path = csv.display().to_string();
    harness.run();
    harness.get_by_label("Save").click();
    harness.run();
    harness.get_by_label("Overwrite").click();
    harness.run();
    assert_eq!(harness.state().2, [want.clone(), want]);
    // another choice: its default name in the same folder
    harness.get_by_label("Window PNG").click();
    harness.run();
    let png = dir.path().join("gaitlab-window-ctc.png");
    assert_eq!(harness.state().0.path, png.display().to_string());
    // a folder typed: the default name is appended
    harness.state_mut().0.path = dir.path().display().to_string();
    harness.run();
    harness.get_by_label("Save").click();
    harness.run();
    assert_eq!(
        harness.state().2.last().unwrap(),
        &PathRequest {
            action: FileAction::WindowPng,
            path: png
        }
    );
    // a folder that is not there: refused, in words
    harness.state_mut().0.path = dir.path().join("nope/a.png").display().to_string();
    harness.run();
    harness.get_by_label("Save").click();
    harness.run();
    assert_eq!(harness.state().2.len(), 3);
    assert!(harness.query_by_label_contains("does not exist").is_some());
    // opening again: the default name moves past the file written
    let again = PathsForm::new(FileAction::Csv, dir.path(), &ctx);
    assert_eq!(
        again.path,
        dir.path()
            .join("gaitlab-run-ctc-2.csv")
            .display()
            .to_string()
    );
}

/// Compare mode: the CSV export writes one file per run, `<stem>-<run>.csv`, each with
/// that run's rows in `gaitlab run --csv`'s columns; the window asks before replacing
/// any of them.
#[test]
fn compare_mode_exports_one_csv_per_run() {
    use gaitlab::app::files::save_paths::{self, FileAction, SaveContext};
    use gaitlab::app::windows::paths::PathsForm;
    let mut config = Config::default();
    config.simulation.steps = 1;
    let handle = SimHandle::spawn(config.clone(), false, || {}).unwrap();
    let mut smc = config.controller;
    smc.kind = ControllerKind::SmcBoundaryLayer;
    handle.send(SimCommand::SetComparisons(vec![Comparison::law(
        "SMC boundary layer",
        smc,
    )]));
    wait_until("the comparison track", Duration::from_secs(5), || {
        handle.read_since(u64::MAX).0.tracks.len() == 1
    });
    handle.send(SimCommand::SetSpeed(Speed::AsFastAsPossible));
    handle.send(SimCommand::Play(true));
    wait_until("the end of the run", Duration::from_secs(30), || {
        matches!(handle.read_since(u64::MAX).0.status, RunStatus::Finished)
    });
    let (shared, _) = handle.read_since(u64::MAX);
    let ctx = SaveContext {
        main_label: shared.applied.controller.kind.label().into(),
        compared_labels: shared.tracks.iter().map(|t| t.label.clone()).collect(),
    };
    let dir = tempfile::tempdir().unwrap();
    let base = dir.path().join(ctx.default_name(FileAction::Csv));
    let paths = ctx.targets(FileAction::Csv, &base);
    assert_eq!(
        paths,
        [
            dir.path().join("gaitlab-run-compare-ctc.csv"),
            dir.path()
                .join("gaitlab-run-compare-smc-boundary-layer.csv")
        ]
    );
    let main = handle.recorded();
    let track = handle.read_tracks_since(&[0]).remove(0);
    assert!(main.len() > 100 && track.len() > 100);
    // the runs differ (else a swapped file would pass)
    assert_ne!(main.last().unwrap().tau, track.last().unwrap().tau);
    let written = save_paths::write_run_csvs(&paths, &[main.clone(), track.clone()]).unwrap();
    assert_eq!(
        written,
        [
            (paths[0].clone(), main.len()),
            (paths[1].clone(), track.len())
        ]
    );
    for (path, samples) in paths.iter().zip([&main, &track]) {
        let text = std::fs::read_to_string(path).unwrap();
        let mut lines = text.lines();
        assert_eq!(
            lines.next().unwrap(),
            gaitlab::export::csv_header().join(",")
        );
        let rows: Vec<&str> = lines.collect();
        assert_eq!(rows.len(), samples.len(), "{}", path.display());
        assert_eq!(rows[0], gaitlab::export::csv_row(&samples[0]).join(","));
        assert_eq!(
            *rows.last().unwrap(),
            gaitlab::export::csv_row(samples.last().unwrap()).join(",")
        );
    }
    // a second export: the base moves past both files, and the window asks
    assert_eq!(
        ctx.next_free(FileAction::Csv, &base, &[]),
        dir.path().join("gaitlab-run-compare-2.csv")
    );
    let form = PathsForm {
        path: base.display().to_string(),
        ..PathsForm::new(FileAction::Csv, dir.path(), &ctx)
    };
    let mut harness = paths_form_harness((form, ctx, Vec::new()));
    harness.run();
    assert!(harness.query_by_label_contains("one CSV per run").is_some());
    harness.get_by_label("Save").click();
    harness.run();
    assert!(harness.state().2.is_empty());
    assert!(
        harness
            .query_by_label_contains("gaitlab-run-compare-smc-boundary-layer.csv")
            .is_some()
    );
}
