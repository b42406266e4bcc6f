//! The test files themselves: every suite that pins the simulation core is in the
//! binary that `cargo mutants` runs (`tests/mutants_suite.rs`), and the config and the
//! README name the same suites. A core suite added without it would leave its laws
//! out of the mutation score, silently.

use std::collections::BTreeSet;
use std::path::Path;

/// Suites that build without the GUI but are not in the mutation suite, with why.
const LEFT_OUT: [(&str, &str); 5] = [
    ("fuzz", "12,000 cases, about 15 s a mutant"),
    (
        "memory",
        "a peak-RSS check of long runs, about 10 s a mutant",
    ),
    (
        "sweep",
        "the batch grid of src/sweep/, outside src/sim, with child processes",
    ),
    (
        "tune",
        "the auto-tuner of src/tune/, outside src/sim, with child processes",
    ),
    ("suites", "this file: it tests the test files, not the core"),
];

fn read(path: &str) -> String {
    let full = Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
    std::fs::read_to_string(&full).unwrap_or_else(|e| panic!("{}: {e}", full.display()))
}

/// The suites of tests/ that build without the `gui` feature, by file stem.
fn suites_without_gui() -> BTreeSet<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests");
    let mut all = BTreeSet::new();
    let mut gui = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "rs") {
            continue;
        }
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        let text = std::fs::read_to_string(&path).unwrap();
        if text.contains("#![cfg(feature = \"gui\")]") {
            gui += 1;
        } else if stem != "mutants_suite" {
            all.insert(stem);
        }
    }
    // app, app_tools, e2e, render, report, shaders, sim_thread
    assert!(gui >= 7, "found {gui} GUI suites in {}", dir.display());
    all
}

/// The `#[path = "x.rs"] mod x;` pairs of tests/mutants_suite.rs, by stem.
fn gathered() -> BTreeSet<String> {
    let text = read("tests/mutants_suite.rs");
    let lines: Vec<&str> = text.lines().map(str::trim).collect();
    let mut stems = BTreeSet::new();
    for (i, line) in lines.iter().enumerate() {
        if let Some(rest) = line.strip_prefix("#[path = \"") {
            let stem = rest.strip_suffix(".rs\"]").expect("#[path = \"x.rs\"]");
            assert_eq!(lines[i + 1], format!("mod {stem};"), "line {}", i + 2);
            assert!(stems.insert(stem.to_owned()), "{stem} gathered twice");
        }
    }
    stems
}

#[test]
fn the_mutation_suite_gathers_every_core_suite() {
    let gathered = gathered();
    let left_out: BTreeSet<String> = LEFT_OUT.iter().map(|(s, _)| s.to_string()).collect();
    let expected: BTreeSet<String> = suites_without_gui()
        .difference(&left_out)
        .cloned()
        .collect();
    assert_eq!(
        gathered, expected,
        "tests/mutants_suite.rs must gather every suite without the GUI except {left_out:?}"
    );
    for stem in &left_out {
        assert!(
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join(format!("tests/{stem}.rs"))
                .exists(),
            "LEFT_OUT names tests/{stem}.rs, which does not exist"
        );
    }
    assert!(gathered.len() >= 13, "{gathered:?}");
}

#[test]
fn the_config_and_the_readme_name_the_gathered_suites() {
    let gathered = gathered();
    let config = read(".cargo/mutants.toml");
    let start = config.find("which gathers").expect("the suites' comment");
    let end = start + config[start..].find("into one binary").unwrap();
    let named: BTreeSet<String> = config[start + "which gathers".len()..end]
        .split(|c: char| !(c.is_alphanumeric() || c == '_'))
        .filter(|w| !w.is_empty() && *w != "and")
        .map(str::to_owned)
        .collect();
    assert_eq!(named, gathered, ".cargo/mutants.toml's comment");

    let readme = read("README.md");
    let count = format!("gathers the {} core suites", gathered.len());
    assert!(readme.contains(&count), "README.md should say \"{count}\"");
}
