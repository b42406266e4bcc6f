//! Help > User guide: the guide (docs/src, the book `mdbook build docs` makes) built
//! into the app, its pages shown in the dock beside the viewport (issue 36, usability
//! 5: a newcomer had only the F1 summary). Every page of the book's SUMMARY.md is here
//! (tested), read by a small reader of the Markdown the guide uses: headings,
//! paragraphs, lists, tables, code blocks; images as their captions.

/// One page: its title in the book's contents, its file, its Markdown.
pub struct GuidePage {
    /// The title in SUMMARY.md.
    pub title: &'static str,
    /// The file under docs/src.
    pub file: &'static str,
    /// Its Markdown.
    pub text: &'static str,
}

macro_rules! page {
    ($title:literal, $file:literal) => {
        GuidePage {
            title: $title,
            file: $file,
            text: include_str!(concat!("../../../docs/src/", $file)),
        }
    };
}

/// The guide's pages, in the book's order.
pub const PAGES: &[GuidePage] = &[
    page!("Introduction", "introduction.md"),
    page!("Getting started", "getting-started.md"),
    page!("Tuning a controller", "tuning.md"),
    page!("Teaching a class", "teaching.md"),
    page!("The robustness lab", "robustness.md"),
    page!("The controller on a computer", "hardware.md"),
    page!("Could a real foot hold it?", "feasibility.md"),
    page!("The real ground: impacts and a foot", "ground.md"),
    page!("A person's gait", "measured-gait.md"),
    page!("Reproducing the paper", "reproducing.md"),
    page!("Headless and batch work", "headless.md"),
    page!("Python and notebooks", "python.md"),
    page!("Presets and the preset format", "reference/presets.md"),
    page!("Every preset key", "reference/keys.md"),
    page!("CSV columns", "reference/csv.md"),
    page!("Bad input and failures", "reference/errors.md"),
    page!("Limits", "reference/limits.md"),
    page!("How it works", "how-it-works.md"),
    page!("The controllers", "controllers.md"),
    page!("Adaptive control (Slotine-Li)", "adaptive.md"),
    page!("The simulation loop", "simulation.md"),
    page!("The code", "architecture.md"),
    page!("Verification", "verification.md"),
    page!("Performance", "performance.md"),
];
