//! `gaitlab lessons [N] [--dir DIR] [--toml]`: list the lessons of Help > Lessons, or
//! print one (its text, or with `--toml` the configuration it starts from, for
//! `gaitlab run --config`). A folder of edited lessons is checked the same way the app
//! reads it.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;

use crate::lessons::{self, Lesson};

#[derive(clap::Args, Debug)]
pub(crate) struct LessonsArgs {
    /// The lesson to print (from 1); without it, the list.
    pub number: Option<usize>,
    /// Read the lessons from this folder (its *.toml files, in name order).
    #[arg(long)]
    pub dir: Option<PathBuf>,
    /// With N: print the configuration the lesson starts from, as a preset file.
    #[arg(long, requires = "number")]
    pub toml: bool,
}

/// The lessons and the 0-based index asked for, checked.
pub(crate) fn configure(args: &LessonsArgs) -> Result<(Vec<Lesson>, Option<usize>)> {
    let all = match &args.dir {
        Some(dir) => lessons::from_dir(dir)?,
        None => lessons::builtin()?,
    };
    let index = match args.number {
        Some(n) if (1..=all.len()).contains(&n) => Some(n - 1),
        Some(n) => anyhow::bail!(
            "lesson {n}: there are {} lessons, numbered from 1",
            all.len()
        ),
        None => None,
    };
    Ok((all, index))
}

pub(crate) fn lessons(args: LessonsArgs) -> Result<ExitCode> {
    let (all, index) = configure(&args)?;
    match index {
        None => {
            for (i, l) in all.iter().enumerate() {
                println!("{:>2}. {}  (preset {})", i + 1, l.title, l.preset);
            }
            println!("`gaitlab lessons N` prints one; `gaitlab app --lesson N` opens on it.");
        }
        Some(i) if args.toml => print!("{}", all[i].config()?.to_toml_string()),
        Some(i) => {
            let l = &all[i];
            println!("Lesson {} of {}: {}\n", i + 1, all.len(), l.title);
            println!("{}\n", l.text.trim());
            println!("Watch: {}\n", l.watch.trim());
            println!("Then try: {}", l.try_next.trim());
        }
    }
    Ok(ExitCode::SUCCESS)
}
