//! Unit tests of `save_paths`.

use super::*;

fn ctx(main: &str, compared: &[&str]) -> SaveContext {
    SaveContext {
        main_label: main.into(),
        compared_labels: compared.iter().map(|s| s.to_string()).collect(),
    }
}

#[test]
fn slugs_are_lower_case_words_joined_by_dashes() {
    assert_eq!(slug("SMC boundary layer"), "smc-boundary-layer");
    assert_eq!(slug("SMC, sign()"), "smc-sign");
    assert_eq!(slug("  CTC  "), "ctc");
    assert_eq!(slug("—"), "run");
    assert_eq!(
        unique_slugs(&["SMC".into(), "smc".into(), "SMC".into()]),
        ["smc", "smc-2", "smc-3"]
    );
}

#[test]
fn default_names_say_what_they_hold() {
    let one = ctx("CTC", &[]);
    assert_eq!(one.default_name(FileAction::Csv), "gaitlab-run-ctc.csv");
    assert_eq!(
        one.default_name(FileAction::WindowPng),
        "gaitlab-window-ctc.png"
    );
    assert_eq!(
        one.default_name(FileAction::SavePreset),
        "gaitlab-preset-ctc.toml"
    );
    let two = ctx("CTC", &["SMC boundary layer"]);
    assert_eq!(two.default_name(FileAction::Csv), "gaitlab-run-compare.csv");
    assert_eq!(
        two.default_name(FileAction::ViewportPng),
        "gaitlab-viewport-compare.png"
    );
    assert_eq!(
        ctx("", &[]).default_name(FileAction::Csv),
        "gaitlab-run.csv"
    );
}

#[test]
fn a_typed_folder_gets_the_default_name_and_a_file_path_is_kept() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().display().to_string();
    assert_eq!(
        resolve_export_path(&d, "gaitlab-run.csv").unwrap(),
        dir.path().join("gaitlab-run.csv")
    );
    assert_eq!(
        resolve_export_path(&format!("  {d}/  "), "a.png").unwrap(),
        dir.path().join("a.png")
    );
    assert_eq!(
        resolve_export_path(&format!("{d}/mine.csv"), "gaitlab-run.csv").unwrap(),
        dir.path().join("mine.csv")
    );
    // no extension: the default's
    assert_eq!(
        resolve_export_path(&format!("{d}/mine"), "gaitlab-run.csv").unwrap(),
        dir.path().join("mine.csv")
    );
    assert_eq!(
        resolve_export_path("bare.csv", "x.csv").unwrap(),
        PathBuf::from("bare.csv")
    );
    let missing = resolve_export_path(&format!("{d}/nope/mine.csv"), "x.csv").unwrap_err();
    assert!(
        matches!(&missing, crate::app::error::AppError::NoFolder(f) if f.ends_with("nope")),
        "{missing}"
    );
    assert!(missing.to_string().contains("does not exist"), "{missing}");
    assert!(matches!(
        resolve_export_path("   ", "x.csv"),
        Err(crate::app::error::AppError::NoPath)
    ));
}

#[test]
fn the_folder_of_a_typed_path() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().display().to_string();
    assert_eq!(folder_of(&d), dir.path());
    assert_eq!(folder_of(&format!("{d}/x.csv")), dir.path());
    assert_eq!(folder_of("x.csv"), PathBuf::from("."));
}

#[test]
fn next_free_numbers_on_and_never_returns_a_taken_path() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("gaitlab-window.png");
    assert_eq!(next_free_path(&p), p, "free: itself");
    std::fs::write(&p, b"1").unwrap();
    let second = next_free_path(&p);
    assert_eq!(second, dir.path().join("gaitlab-window-2.png"));
    std::fs::write(&second, b"2").unwrap();
    // from either the first or the numbered one, the third
    assert_eq!(next_free_path(&p), dir.path().join("gaitlab-window-3.png"));
    assert_eq!(
        next_free_path(&second),
        dir.path().join("gaitlab-window-3.png")
    );
    // a gap is not refilled from a later number
    let fifth = dir.path().join("gaitlab-window-5.png");
    std::fs::write(&fifth, b"5").unwrap();
    assert_eq!(
        next_free_path(&fifth),
        dir.path().join("gaitlab-window-6.png")
    );
    // a year is not a counter
    let year = dir.path().join("walk-20250101.csv");
    std::fs::write(&year, b"y").unwrap();
    assert_eq!(
        next_free_path(&year),
        dir.path().join("walk-20250101-2.csv")
    );
}

#[test]
fn numbered_defaults_are_told_from_chosen_names() {
    let d = "gaitlab-run-ctc.csv";
    assert!(is_numbered_default(Path::new("/x/gaitlab-run-ctc.csv"), d));
    assert!(is_numbered_default(
        Path::new("/x/gaitlab-run-ctc-12.csv"),
        d
    ));
    assert!(!is_numbered_default(Path::new("/x/gaitlab-run-ctc.png"), d));
    assert!(!is_numbered_default(Path::new("/x/gaitlab-run-smc.csv"), d));
    assert!(!is_numbered_default(Path::new("/x/mine.csv"), d));
    assert!(!is_numbered_default(Path::new("/x/gaitlab-run.csv"), d));
}

#[test]
fn compare_mode_writes_one_csv_per_run_and_numbers_them_together() {
    let dir = tempfile::tempdir().unwrap();
    let c = ctx("CTC", &["SMC boundary layer", "CTC"]);
    let base = dir.path().join("gaitlab-run.csv");
    let targets = c.targets(FileAction::Csv, &base);
    assert_eq!(
        targets,
        [
            dir.path().join("gaitlab-run-ctc.csv"),
            dir.path().join("gaitlab-run-smc-boundary-layer.csv"),
            dir.path().join("gaitlab-run-ctc-2.csv"),
        ]
    );
    assert_eq!(c.next_free(FileAction::Csv, &base, &[]), base);
    // one run's file existing is enough to move the whole set on
    std::fs::write(&targets[1], b"x").unwrap();
    assert_eq!(
        c.existing_targets(FileAction::Csv, &base),
        [targets[1].clone()]
    );
    assert_eq!(
        c.next_free(FileAction::Csv, &base, &[]),
        dir.path().join("gaitlab-run-2.csv")
    );
    // a screenshot being saved claims its path
    let shot = dir.path().join("w.png");
    assert_eq!(
        c.next_free(FileAction::WindowPng, &shot, std::slice::from_ref(&shot)),
        dir.path().join("w-2.png")
    );
    assert!(c.targets(FileAction::OpenPreset, &base).is_empty());
}

#[test]
fn the_csv_note_names_every_file() {
    let one = csv_note(&[(PathBuf::from("/d/a.csv"), 5)]);
    assert_eq!(one, "wrote 5 rows to /d/a.csv");
    let two = csv_note(&[
        (PathBuf::from("/d/a-ctc.csv"), 5),
        (PathBuf::from("/d/a-smc.csv"), 4),
    ]);
    assert_eq!(
        two,
        "wrote one CSV per run in /d: a-ctc.csv (5 rows), a-smc.csv (4 rows)"
    );
}
