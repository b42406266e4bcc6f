//! The user guide's window ([`GuideWindow`], docked) and its Markdown reader
//! ([`markdown_ui`]): the guide's pages ([`crate::app::windows::guide_pages::PAGES`]) in the app.

use egui::RichText;

use crate::app::windows::guide_pages::PAGES;
use crate::app::windows::window::{AppWindow, WindowContext};

/// Help > User guide: the page shown, and whether it is open.
#[derive(Default)]
pub(in crate::app) struct GuideWindow {
    open: bool,
    page: usize,
}

impl GuideWindow {
    /// Opens it on the page of `file` (under docs/src), or where it was.
    pub(in crate::app) fn show(&mut self, file: Option<&str>) {
        self.open = true;
        if let Some(i) = file.and_then(|f| PAGES.iter().position(|p| p.file == f)) {
            self.page = i;
        }
    }
}

impl AppWindow for GuideWindow {
    fn title(&self) -> &str {
        "User guide"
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

    fn dock_ui(&mut self, ui: &mut egui::Ui, _app: &mut WindowContext<'_>) {
        guide_ui(ui, &mut self.page);
    }
}

/// The page chooser, Previous and Next, and page `page` of the guide.
pub fn guide_ui(ui: &mut egui::Ui, page: &mut usize) {
    *page = (*page).min(PAGES.len() - 1);
    ui.horizontal_wrapped(|ui| {
        if ui
            .add_enabled(*page > 0, egui::Button::new("< Previous"))
            .clicked()
        {
            *page -= 1;
        }
        egui::ComboBox::from_label("page")
            .selected_text(PAGES[*page].title)
            .height(400.0)
            .show_ui(ui, |ui| {
                for (i, p) in PAGES.iter().enumerate() {
                    ui.selectable_value(page, i, p.title);
                }
            });
        if ui
            .add_enabled(*page + 1 < PAGES.len(), egui::Button::new("Next >"))
            .clicked()
        {
            *page += 1;
        }
    });
    ui.weak(format!(
        "docs/src/{} · the whole guide as a book: mdbook build docs",
        PAGES[*page].file
    ));
    ui.separator();
    markdown_ui(ui, PAGES[*page].text);
}

/// One block of a page, as [`blocks`] reads it.
#[derive(Clone, Debug, PartialEq)]
pub enum Block {
    /// A heading of this level (1 to 6) and text.
    Heading(usize, String),
    /// A paragraph, its lines joined.
    Paragraph(String),
    /// A list item (bulleted or numbered), its depth from 0.
    Item(usize, String),
    /// A line of a code block.
    Code(String),
    /// A table's row, its cells.
    Row(Vec<String>),
    /// An image, by its caption.
    Figure(String),
}

/// The blocks of `markdown`, the subset the guide is written in: ATX headings,
/// paragraphs, `-`, `*` and `1.` lists (indented by two spaces a level), fenced code,
/// pipe tables, images; inline markup ([`plain`]) removed.
pub fn blocks(markdown: &str) -> Vec<Block> {
    let mut out = Vec::new();
    let mut paragraph: Vec<String> = Vec::new();
    let mut code = false;
    let flush = |paragraph: &mut Vec<String>, out: &mut Vec<Block>| {
        if !paragraph.is_empty() {
            out.push(Block::Paragraph(plain(&paragraph.join(" "))));
            paragraph.clear();
        }
    };
    for line in markdown.lines() {
        let trimmed = line.trim_start();
        if trimmed.starts_with("```") {
            flush(&mut paragraph, &mut out);
            code = !code;
            continue;
        }
        if code {
            // mdBook's include of a file the app does not carry: name it
            let line = match trimmed
                .strip_prefix("{{#include ")
                .and_then(|r| r.strip_suffix("}}"))
            {
                Some(file) => format!("# (the file {}: in the book, in full)", file.trim()),
                None => line.to_string(),
            };
            out.push(Block::Code(line));
            continue;
        }
        if trimmed.is_empty() || trimmed.starts_with("<!--") {
            flush(&mut paragraph, &mut out);
            continue;
        }
        let level = trimmed.chars().take_while(|&c| c == '#').count();
        if (1..=6).contains(&level) && trimmed[level..].starts_with(' ') {
            flush(&mut paragraph, &mut out);
            out.push(Block::Heading(level, plain(trimmed[level..].trim())));
        } else if let Some(rest) = trimmed.strip_prefix("![") {
            flush(&mut paragraph, &mut out);
            let caption = rest.split("](").next().unwrap_or(rest);
            out.push(Block::Figure(plain(caption)));
        } else if trimmed.starts_with('|') {
            flush(&mut paragraph, &mut out);
            let cells: Vec<String> = trimmed
                .trim_matches('|')
                .split('|')
                .map(|c| plain(c.trim()))
                .collect();
            let rule = cells
                .iter()
                .all(|c| !c.is_empty() && c.chars().all(|ch| matches!(ch, '-' | ':')));
            if !rule {
                out.push(Block::Row(cells));
            }
        } else if let Some(item) = list_item(trimmed) {
            flush(&mut paragraph, &mut out);
            let depth = (line.len() - trimmed.len()) / 2;
            out.push(Block::Item(depth, plain(item)));
        } else if matches!(out.last(), Some(Block::Item(..)))
            && paragraph.is_empty()
            && line.starts_with("  ")
        {
            // a list item's continuation line
            if let Some(Block::Item(_, text)) = out.last_mut() {
                text.push(' ');
                text.push_str(&plain(trimmed));
            }
        } else {
            paragraph.push(trimmed.to_string());
        }
    }
    flush(&mut paragraph, &mut out);
    out
}

/// The text of a list item's line (`- a`, `* a`, `12. a`), or `None`.
fn list_item(line: &str) -> Option<&str> {
    if let Some(rest) = line.strip_prefix("- ").or_else(|| line.strip_prefix("* ")) {
        return Some(rest);
    }
    let digits = line.chars().take_while(char::is_ascii_digit).count();
    (digits > 0)
        .then(|| line[digits..].strip_prefix(". "))
        .flatten()
}

/// `text` without its inline markup: links as their text, images as their caption,
/// `**`, `__`, backticks and a `*` of emphasis removed (a code span keeps its text, a
/// `*` between spaces stays).
pub fn plain(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(open) = rest.find('[') {
        out.push_str(&rest[..open]);
        let after = &rest[open + 1..];
        match after.find("](").and_then(|close| {
            after[close + 2..]
                .find(')')
                .map(|end| (close, close + 2 + end))
        }) {
            Some((close, end)) => {
                if out.ends_with('!') {
                    out.pop();
                }
                out.push_str(&after[..close]);
                rest = &after[end + 1..];
            }
            None => {
                out.push('[');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    let out = out.replace("**", "").replace("__", "").replace('`', "");
    // a `*` of emphasis touches a word; one between spaces is a product
    let chars: Vec<char> = out.chars().collect();
    chars
        .iter()
        .enumerate()
        .filter(|&(i, &c)| {
            let spaced = |j: Option<usize>| {
                j.and_then(|j| chars.get(j))
                    .is_none_or(|c| c.is_whitespace())
            };
            c != '*' || (spaced(i.checked_sub(1)) && spaced(Some(i + 1)))
        })
        .map(|(_, &c)| c)
        .collect()
}

/// Draws `markdown` as [`blocks`], wrapped to the width it has.
pub fn markdown_ui(ui: &mut egui::Ui, markdown: &str) {
    let wrapped = |ui: &mut egui::Ui, text: RichText| {
        ui.add(egui::Label::new(text).wrap());
    };
    for block in blocks(markdown) {
        match block {
            Block::Heading(level, text) => {
                ui.add_space(if level <= 2 { 8.0 } else { 4.0 });
                let size = [22.0, 19.0, 16.0, 15.0, 14.0, 14.0][level - 1];
                wrapped(ui, RichText::new(text).strong().size(size));
            }
            Block::Paragraph(text) => {
                wrapped(ui, RichText::new(text));
                ui.add_space(4.0);
            }
            Block::Item(depth, text) => {
                ui.horizontal_top(|ui| {
                    ui.add_space(12.0 * depth as f32);
                    ui.label("•");
                    wrapped(ui, RichText::new(text));
                });
            }
            Block::Code(line) => wrapped(ui, RichText::new(line).monospace()),
            Block::Row(cells) => {
                wrapped(ui, RichText::new(cells.join("  ·  ")).monospace());
            }
            Block::Figure(caption) => {
                wrapped(
                    ui,
                    RichText::new(format!("[figure: {caption}]"))
                        .weak()
                        .italics(),
                );
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every page of the book's contents is in the app, in its order, and no other.
    #[test]
    fn the_guide_in_the_app_is_the_books() {
        let summary = include_str!("../../../docs/src/SUMMARY.md");
        let listed: Vec<&str> = summary
            .split("](")
            .skip(1)
            .filter_map(|s| s.split(')').next())
            .collect();
        let embedded: Vec<&str> = PAGES.iter().map(|p| p.file).collect();
        assert_eq!(embedded, listed);
        for p in PAGES {
            assert!(
                summary.contains(&format!("[{}]({})", p.title, p.file)),
                "{}",
                p.file
            );
            assert!(p.text.starts_with("# "), "{} has a title", p.file);
        }
    }

    #[test]
    fn an_included_file_is_named_not_shown_as_a_directive() {
        let b = blocks("```python\n{{#include ../notebooks/tuning.py}}\nx = 1\n```\n");
        assert_eq!(
            b,
            vec![
                Block::Code("# (the file ../notebooks/tuning.py: in the book, in full)".into()),
                Block::Code("x = 1".into()),
            ]
        );
    }

    #[test]
    fn the_markdown_reads_as_blocks() {
        let md = "# Title\n\nA [link](x.md) and **bold** `code`,\nwrapped.\n\n\
                  - one\n  more\n  - two\n1. three\n\n```toml\nk = 1\n```\n\
                  | a | b |\n|---|:-:|\n| 1 | 2 |\n\n![A figure](images/f.png)\n";
        assert_eq!(
            blocks(md),
            vec![
                Block::Heading(1, "Title".into()),
                Block::Paragraph("A link and bold code, wrapped.".into()),
                Block::Item(0, "one more".into()),
                Block::Item(1, "two".into()),
                Block::Item(0, "three".into()),
                Block::Code("k = 1".into()),
                Block::Row(vec!["a".into(), "b".into()]),
                Block::Row(vec!["1".into(), "2".into()]),
                Block::Figure("A figure".into()),
            ]
        );
        assert_eq!(plain("see [the keys](reference/keys.md)."), "see the keys.");
        assert_eq!(plain("a [b] c"), "a [b] c");
        assert_eq!(plain("![x](y.png)"), "x");
        assert_eq!(plain("*Modeling*, a * b"), "Modeling, a * b");
    }

    /// Each page drawn in a dock-wide column (the app's fonts behind egui's: the guide
    /// has θ, τ and the paper's other symbols) stays in the column: no line of it
    /// widens the dock.
    #[test]
    fn every_page_stays_in_a_narrow_column() {
        for (i, p) in PAGES.iter().enumerate() {
            let fonts = std::cell::Cell::new(false);
            let width = std::cell::Cell::new(0.0f32);
            let mut harness = egui_kittest::Harness::builder()
                .with_size(egui::vec2(300.0, 600.0))
                .build_ui(|ui| {
                    if !fonts.replace(true) {
                        ui.ctx().set_fonts(crate::app::style::fonts::definitions());
                        return;
                    }
                    let mut page = i;
                    let r = egui::ScrollArea::vertical()
                        .show(ui, |ui| {
                            ui.set_max_width(280.0);
                            guide_ui(ui, &mut page);
                            ui.min_rect()
                        })
                        .inner;
                    width.set(r.width());
                });
            harness.run();
            assert!(width.get() <= 281.0, "{}: {} wide", p.file, width.get());
            assert!(width.get() > 100.0, "{}: drawn", p.file);
        }
    }
}
