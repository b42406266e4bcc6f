//! The law for a command line, and the fuzz test of command lines made of the CLI's words.

use super::*;

/// Files a command line may name: good, broken, not UTF-8, invalid, missing, a folder.
fn fixtures() -> &'static [String] {
    static FILES: OnceLock<Vec<String>> = OnceLock::new();
    FILES.get_or_init(|| {
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fuzz-fixtures");
        std::fs::create_dir_all(dir.join("folder.toml")).unwrap();
        let files: [(&str, &[u8]); 7] = [
            ("good.toml", PRESETS[2].1.as_bytes()),
            ("broken.toml", b"[gait\nstep_length_m = 1\n"),
            ("latin1.toml", b"# r\xe9glages\n[gait]\n"),
            ("invalid.toml", b"[gait]\nhip_height_m = 2.0\n"),
            ("wrong-type.toml", b"[simulation]\nsteps = \"two\"\n"),
            ("short-step.toml", b"[gait]\nstep_period_s = 0.0001\n"),
            ("empty.toml", b""),
        ];
        let mut out = Vec::new();
        for (name, bytes) in files {
            std::fs::write(dir.join(name), bytes).unwrap();
            out.push(dir.join(name).display().to_string());
        }
        out.push(dir.join("missing.toml").display().to_string());
        out.push(dir.join("folder.toml").display().to_string());
        out
    })
}

const COMMANDS: [&str; 13] = [
    "run",
    "tune",
    "lessons",
    "sweep",
    "feasible-step",
    "model",
    "compare",
    "preset",
    "app",
    "render",
    "reproduce",
    "help",
    "rnu",
];

const FLAGS: [&str; 53] = [
    "--params",
    "--bounds",
    "--objective",
    "--budget",
    "--seed",
    "--lesson",
    "--lessons",
    "--toml",
    "--x",
    "--y",
    "--metric",
    "--shard",
    "--feasibility",
    "--from",
    "--to",
    "--grid",
    "--resolution",
    "--soak-hours",
    "--preset",
    "--config",
    "--steps",
    "--dt",
    "--csv",
    "--summary",
    "--effort",
    "--theta",
    "--theta-dot",
    "--tau-theta",
    "--csv-dir",
    "--time",
    "--stick-diagram",
    "--every",
    "--png",
    "--width",
    "--height",
    "--light",
    "--compare",
    "--lanes",
    "--script-seconds",
    "--screenshot",
    "--viewport-screenshot",
    "--export-csv",
    "--bench-frames",
    "--max-speed",
    "--out",
    "--help",
    "--version",
    "-h",
    "-V",
    "--bogus",
    "-x",
    "--",
    "-",
];

const VALUES: [&str; 60] = [
    "controller.k,controller.lambda",
    "controller.k=1:100",
    "controller.k=5:5",
    "rms_e=1,chatter=0.001",
    "rms_e=-1",
    "controller.k=1:30:3",
    "controller.lamda=1:2:3",
    "controller.lambda[4]=-1:2:1000",
    "disturbance.enabled=0:1:2",
    "2/3",
    "rms_e",
    "0",
    "1",
    "2",
    "-1",
    "-0",
    "1.5",
    "1e-6",
    "9e-7",
    "0.001",
    "0.1",
    "0.11",
    "1e308",
    "-1e308",
    "1e-308",
    "nan",
    "NaN",
    "inf",
    "-inf",
    "1000000",
    "1000001",
    "18446744073709551616",
    "99999999999999999999999",
    "3600",
    "3601",
    "16",
    "8192",
    "8193",
    "10000",
    "10001",
    "0x10",
    "",
    " 1",
    "é",
    "-0.1,0.2,0.05,-0.3,0.4",
    "1,2,3",
    "nan,0,0,0,0",
    "1,2,3,4,5,6",
    ",",
    "1,,2",
    "case1",
    "case2-ctc",
    "case2-smc",
    "case2-smc-sign",
    "case3",
    "ctc",
    "smc-sign,smc-boundary-layer",
    "pid",
    "out.csv",
    "/nonexistent/dir/out.png",
];

/// Each command's own flags.
fn flags_of(command: Option<&str>) -> Vec<&'static str> {
    match command {
        Some("run") => vec![
            "--preset",
            "--config",
            "--steps",
            "--dt",
            "--csv",
            "--summary",
            "--effort",
            "--feasibility",
        ],
        Some("feasible-step") => vec![
            "--preset",
            "--config",
            "--steps",
            "--from",
            "--to",
            "--grid",
            "--resolution",
            "--out",
        ],
        Some("model") => vec!["--theta", "--theta-dot", "--tau-theta", "--config"],
        Some("compare") => vec![
            "--preset",
            "--config",
            "--steps",
            "--summary",
            "--csv-dir",
            "--effort",
        ],
        Some("app") => vec![
            "--preset",
            "--config",
            "--compare",
            "--lanes",
            "--script-seconds",
            "--screenshot",
            "--viewport-screenshot",
            "--export-csv",
            "--bench-frames",
            "--max-speed",
            "--lesson",
            "--lessons",
        ],
        Some("render") => vec![
            "--preset",
            "--config",
            "--time",
            "--stick-diagram",
            "--every",
            "--steps",
            "--png",
            "--width",
            "--height",
            "--light",
        ],
        Some("sweep") => vec![
            "--preset", "--config", "--x", "--y", "--steps", "--metric", "--csv", "--png",
            "--width", "--height", "--shard",
        ],
        Some("tune") => vec![
            "--preset",
            "--config",
            "--params",
            "--bounds",
            "--objective",
            "--budget",
            "--seed",
            "--steps",
            "--out",
            "--csv",
            "--png",
        ],
        Some("reproduce") => vec!["--out"],
        Some("lessons") => vec!["--dir", "--toml"],
        None => vec!["--bench-frames", "--max-speed"],
        _ => FLAGS.to_vec(),
    }
}

/// A few arguments for `command`: mostly one of its flags and a value, sometimes
/// `--flag=value`, any flag, a value alone, or a file.
fn words(command: Option<&'static str>) -> BoxedStrategy<Vec<String>> {
    let own = flags_of(command);
    let flag = move || {
        prop_oneof![
            5 => prop::sample::select(own.clone()),
            1 => prop::sample::select(FLAGS.to_vec()),
        ]
        .prop_map(String::from)
    };
    let value = || prop::sample::select(VALUES.to_vec()).prop_map(String::from);
    let file = || prop::sample::select(fixtures().to_vec());
    prop_oneof![
        6 => (flag(), value()).prop_map(|(f, v)| vec![f, v]),
        2 => (
            prop::sample::select(vec!["--config", "--preset"]),
            prop_oneof![file(), value()]
        )
            .prop_map(|(f, v)| vec![f.to_string(), v]),
        2 => (flag(), value()).prop_map(|(f, v)| vec![format!("{f}={v}")]),
        2 => flag().prop_map(|f| vec![f]),
        1 => value().prop_map(|v| vec![v]),
        1 => file().prop_map(|v| vec![v]),
    ]
    .boxed()
}

/// The law for one command line.
fn cli_law(args: &[String]) -> Result<Outcome, String> {
    use clap::error::{ContextKind, ErrorKind};
    match Cli::try_parse_from(args) {
        Err(e) => {
            let msg = e.to_string();
            match e.kind() {
                ErrorKind::DisplayHelp
                | ErrorKind::DisplayVersion
                | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => Ok("help or version"),
                _ if e.exit_code() != 2 => Err(format!("exit code {}: {msg}", e.exit_code())),
                _ => {
                    let names = [
                        ContextKind::InvalidArg,
                        ContextKind::InvalidSubcommand,
                        ContextKind::InvalidValue,
                    ]
                    .iter()
                    .any(|k| e.get(*k).is_some());
                    if names {
                        Ok("refused by clap, naming the flag")
                    } else {
                        Err(format!(
                            "a refusal that names no flag ({:?}): {msg}",
                            e.kind()
                        ))
                    }
                }
            }
        }
        Ok(cli) => match cli.check() {
            Ok(()) => Ok("accepted"),
            Err(e) => {
                let msg = format!("{e:#}");
                // the flag, or the value given to it (a file, a preset)
                let named = args.iter().skip(2).any(|a| {
                    let (flag, value) = a.split_once('=').unwrap_or((a, ""));
                    (flag.starts_with("--") && msg.contains(flag))
                        || (!a.starts_with('-') && !a.is_empty() && msg.contains(a.as_str()))
                        || (!value.is_empty() && msg.contains(value))
                });
                let key = msg.contains("line ") || msg.contains("not in the file");
                let preset = msg.contains("no preset named");
                let count = msg.contains("at least two configurations");
                if named || key || preset || count {
                    Ok("refused by the command's checks")
                } else {
                    Err(format!(
                        "a refusal that names no flag, file, key or preset: {msg}"
                    ))
                }
            }
        },
    }
}

/// Argument vectors of the CLI's words, parsed in-process (no process is spawned).
#[test]
fn command_lines() {
    let strategy = prop::option::weighted(0.9, prop::sample::select(COMMANDS.to_vec()))
        .prop_flat_map(|command| (Just(command), prop::collection::vec(words(command), 0..5)))
        .prop_map(|(command, rest)| {
            let mut args = vec!["gaitlab".to_string()];
            args.extend(command.map(String::from));
            args.extend(rest.into_iter().flatten());
            args
        });
    fuzz("command lines", CLI_CASES, strategy, |args| {
        let shown = args.clone();
        guarded(move || format!("{shown:?}"), move || cli_law(&args))
    });
}
