//! The key reference, the app without a display, completions, the manual and --help.

use super::*;

/// The user guide's key reference is what `gaitlab preset --keys --markdown` prints
/// (regenerate it with that command when a key changes), and the plain list names
/// every key with its default.
#[test]
fn the_guides_key_reference_is_generated_from_the_code() {
    let out = gaitlab(&["preset", "--keys", "--markdown"]);
    assert!(out.status.success());
    let page = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/docs/src/reference/keys.md"
    ))
    .unwrap();
    assert!(
        String::from_utf8_lossy(&out.stdout) == page,
        "docs/src/reference/keys.md is stale: gaitlab preset --keys --markdown > docs/src/reference/keys.md"
    );
    let plain = gaitlab(&["preset", "--keys"]);
    let text = String::from_utf8_lossy(&plain.stdout);
    assert!(
        text.contains("controller.kp = 100 (each of 5) [1/s²]"),
        "{text}"
    );
    assert!(
        text.contains("controller.adaptation_gain = 2 (each of 15)"),
        "{text}"
    );
    assert!(text.contains("gait.step_period_s = 1 [s]"), "{text}");
    // a name and --keys together are refused
    assert_eq!(
        gaitlab(&["preset", "case1", "--keys"]).status.code(),
        Some(2)
    );
}

/// Without a display the app says so in its own words, names the way out and the
/// commands that need no window, and exits 1, before any window is tried; with the
/// bare command (the app is the default) too.
#[cfg(feature = "gui")]
#[test]
fn the_app_without_a_display_says_what_to_do() {
    for args in [&["app"][..], &[][..], &["app", "--preset", "case2-smc"][..]] {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_gaitlab"))
            .args(args)
            .env_remove("DISPLAY")
            .env_remove("WAYLAND_DISPLAY")
            .env_remove("WAYLAND_SOCKET")
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains("no display was found")
                && err.contains("xvfb-run")
                && err.contains("gaitlab run"),
            "{args:?}: {err}"
        );
        assert!(!err.contains("WAYLAND_SOCKET nor"), "winit's words: {err}");
    }
}

/// The shell completions and the manual page are generated from the flags: every
/// command is in them.
#[test]
fn completions_and_the_manual_page_name_every_command() {
    let bash = gaitlab(&["completions", "bash"]);
    assert!(bash.status.success());
    let bash = String::from_utf8_lossy(&bash.stdout);
    assert!(bash.contains("_gaitlab()"), "{bash}");
    for command in [
        "run",
        "compare",
        "sweep",
        "tune",
        "preset",
        "lessons",
        "completions",
    ] {
        assert!(bash.contains(command), "bash completion lacks {command}");
    }
    let fish = gaitlab(&["completions", "fish"]);
    assert!(String::from_utf8_lossy(&fish.stdout).contains("complete -c gaitlab"));
    assert_eq!(gaitlab(&["completions", "tcsh"]).status.code(), Some(2));
    let man = gaitlab(&["man"]);
    assert!(man.status.success());
    let man = String::from_utf8_lossy(&man.stdout);
    assert!(
        man.starts_with(".ie") || man.contains(".TH gaitlab"),
        "{}",
        &man[..200.min(man.len())]
    );
    for command in ["run", "sweep", "tune", "feasible\\-step"] {
        assert!(man.contains(command), "the manual lacks {command}");
    }
}

/// Every command's --help says what it is for and gives an example.
#[test]
fn every_commands_help_has_an_example() {
    let mut commands = vec![
        "run",
        "model",
        "compare",
        "feasible-step",
        "sweep",
        "tune",
        "lessons",
        "preset",
        "completions",
        "man",
    ];
    if cfg!(feature = "gui") {
        commands.extend(["app", "render", "reproduce"]);
    }
    for c in commands {
        let out = gaitlab(&[c, "--help"]);
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{c}");
        assert!(
            text.contains("Example"),
            "{c} --help has no example:\n{text}"
        );
        assert!(
            text.contains(&format!("gaitlab {c}")),
            "{c}'s example does not run it"
        );
    }
}

/// Facts the guide states about the code, held to the code (issue 36.11): how many
/// lessons there are, which controllers `app --compare` takes, the UI scale's range.
#[test]
fn the_guides_facts_are_the_codes() {
    let read = |page: &str| {
        std::fs::read_to_string(format!("{}/docs/src/{page}", env!("CARGO_MANIFEST_DIR"))).unwrap()
    };
    let words = [
        "zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten",
        "eleven", "twelve", "thirteen",
    ];
    let n = gaitlab::lessons::BUILTIN.len();
    let teaching = read("teaching.md");
    assert!(
        teaching.contains(&format!("{} guided lessons", words[n]))
            && teaching.contains(&format!("{} pages a teacher walks", words[n])),
        "teaching.md must say {} lessons",
        words[n]
    );
    for k in 1..=n {
        assert!(
            teaching.contains(&format!("\n{k}. ")),
            "teaching.md lists lesson {k}"
        );
    }
    let limits = read("reference/limits.md");
    let row = limits
        .lines()
        .find(|l| l.starts_with("| `app --compare`"))
        .expect("the app --compare row");
    for kind in gaitlab::sim::ControllerKind::ALL {
        let name = serde_json::to_string(&kind).unwrap().replace('"', "`");
        assert!(row.contains(&name), "{row} lacks {name}");
    }
    #[cfg(feature = "gui")]
    {
        let scales = gaitlab::app::panels::UI_SCALE_RANGE;
        let range = format!("{} to {}", scales.start(), scales.end());
        assert!(
            limits.contains(&format!("the UI scale is {range}")),
            "limits.md: {range}"
        );
        assert!(
            teaching.contains(&format!("({range},")),
            "teaching.md: {range}"
        );
    }
}
