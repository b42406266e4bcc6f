//! A tiny document model rendered both as Markdown and as self-contained HTML (the
//! figures embedded as base64 data URIs), so the two never disagree.

use base64::Engine;

/// One block of the report.
#[derive(Clone, Debug)]
pub enum Block {
    /// Heading of level 1-3.
    Heading(u8, String),
    /// A paragraph (plain text; `**bold**` is kept in Markdown and made bold in HTML).
    Para(String),
    /// A bulleted list.
    List(Vec<String>),
    /// A figure: file name relative to the report, caption.
    Figure(String, String),
    /// A table: header and rows.
    Table(Vec<String>, Vec<Vec<String>>),
    /// Preformatted text with a language tag.
    Code(String, String),
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Wraps the pieces between `marker`s in `<tag>`.
fn toggle(s: &str, marker: &str, tag: &str) -> String {
    let mut out = String::new();
    let parts: Vec<&str> = s.split(marker).collect();
    if parts.len().is_multiple_of(2) {
        return s.to_string(); // unbalanced: leave it as it is
    }
    for (i, part) in parts.iter().enumerate() {
        if i % 2 == 1 {
            out.push_str(&format!("<{tag}>{part}</{tag}>"));
        } else {
            out.push_str(part);
        }
    }
    out
}

/// `code`, **bold** and *italic* of the Markdown subset used here.
fn inline_html(s: &str) -> String {
    let e = esc(s);
    let e = toggle(&e, "`", "code");
    let e = toggle(&e, "**", "strong");
    toggle(&e, "*", "em")
}

/// Markdown.
pub fn to_markdown(blocks: &[Block]) -> String {
    let mut md = String::new();
    for b in blocks {
        match b {
            Block::Heading(l, t) => {
                md.push_str(&format!("{} {t}\n\n", "#".repeat(*l as usize)));
            }
            Block::Para(t) => md.push_str(&format!("{t}\n\n")),
            Block::List(items) => {
                for i in items {
                    md.push_str(&format!("- {i}\n"));
                }
                md.push('\n');
            }
            Block::Figure(file, caption) => {
                md.push_str(&format!("![{caption}]({file})\n\n*{caption}*\n\n"));
            }
            Block::Table(head, rows) => {
                md.push_str(&format!("| {} |\n", head.join(" | ")));
                md.push_str(&format!("|{}\n", "---|".repeat(head.len())));
                for r in rows {
                    md.push_str(&format!("| {} |\n", r.join(" | ")));
                }
                md.push('\n');
            }
            Block::Code(lang, text) => md.push_str(&format!("```{lang}\n{text}\n```\n\n")),
        }
    }
    md
}

/// Self-contained HTML; `read` returns the bytes of a figure file.
pub fn to_html(
    title: &str,
    blocks: &[Block],
    read: &dyn Fn(&str) -> std::io::Result<Vec<u8>>,
) -> std::io::Result<String> {
    let mut h = String::new();
    h.push_str(&format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n\
         <style>\nbody{{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;line-height:1.5;color:#222}}\n\
         h1{{border-bottom:3px solid #333}}h2{{border-bottom:1px solid #aaa;margin-top:2em}}\n\
         table{{border-collapse:collapse;margin:1em 0}}th,td{{border:1px solid #999;padding:4px 10px;text-align:right}}\n\
         th{{background:#eee}}td:first-child,th:first-child{{text-align:left}}\n\
         figure{{margin:1.5em 0}}img{{max-width:100%;border:1px solid #ccc}}figcaption{{font-style:italic;color:#444}}\n\
         pre{{background:#f5f5f5;padding:.8em;overflow-x:auto}}\n.yes{{color:#070;font-weight:bold}}.no{{color:#a00;font-weight:bold}}\n\
         </style>\n</head>\n<body>\n",
        esc(title)
    ));
    for b in blocks {
        match b {
            Block::Heading(l, t) => h.push_str(&format!("<h{l}>{}</h{l}>\n", inline_html(t))),
            Block::Para(t) => h.push_str(&format!("<p>{}</p>\n", inline_html(t))),
            Block::List(items) => {
                h.push_str("<ul>\n");
                for i in items {
                    h.push_str(&format!("<li>{}</li>\n", inline_html(i)));
                }
                h.push_str("</ul>\n");
            }
            Block::Figure(file, caption) => {
                let data = base64::engine::general_purpose::STANDARD.encode(read(file)?);
                h.push_str(&format!(
                    "<figure><img src=\"data:image/png;base64,{data}\" alt=\"{}\"><figcaption>{}</figcaption></figure>\n",
                    esc(caption),
                    inline_html(caption)
                ));
            }
            Block::Table(head, rows) => {
                h.push_str("<table>\n<tr>");
                for c in head {
                    h.push_str(&format!("<th>{}</th>", inline_html(c)));
                }
                h.push_str("</tr>\n");
                for r in rows {
                    h.push_str("<tr>");
                    for c in r {
                        h.push_str(&format!("<td>{}</td>", inline_html(c)));
                    }
                    h.push_str("</tr>\n");
                }
                h.push_str("</table>\n");
            }
            Block::Code(_, text) => h.push_str(&format!("<pre>{}</pre>\n", esc(text))),
        }
    }
    h.push_str("</body>\n</html>\n");
    Ok(h)
}
