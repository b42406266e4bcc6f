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
        .replace('"', "&quot;")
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

/// Self-contained HTML: the same Markdown as [`to_markdown`], with each figure's file
/// replaced by a data URI, rendered by pulldown-cmark (tables on); `read` returns the
/// bytes of a figure file.
pub fn to_html(
    title: &str,
    blocks: &[Block],
    read: &dyn Fn(&str) -> std::io::Result<Vec<u8>>,
) -> std::io::Result<String> {
    let mut embedded = Vec::with_capacity(blocks.len());
    for b in blocks {
        embedded.push(match b {
            Block::Figure(file, caption) => {
                let data = base64::engine::general_purpose::STANDARD.encode(read(file)?);
                Block::Figure(format!("data:image/png;base64,{data}"), caption.clone())
            }
            other => other.clone(),
        });
    }
    let md = to_markdown(&embedded);
    let parser = pulldown_cmark::Parser::new_ext(&md, pulldown_cmark::Options::ENABLE_TABLES);
    let mut body = String::with_capacity(md.len() + 4096);
    pulldown_cmark::html::push_html(&mut body, parser);
    Ok(format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n\
         <style>\nbody{{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;line-height:1.5;color:#222}}\n\
         h1{{border-bottom:3px solid #333}}h2{{border-bottom:1px solid #aaa;margin-top:2em}}\n\
         table{{border-collapse:collapse;margin:1em 0}}th,td{{border:1px solid #999;padding:4px 10px;text-align:right}}\n\
         th{{background:#eee}}td:first-child,th:first-child{{text-align:left}}\n\
         img{{max-width:100%;border:1px solid #ccc}}p>em:only-child{{color:#444}}\n\
         pre{{background:#f5f5f5;padding:.8em;overflow-x:auto}}\n\
         </style>\n</head>\n<body>\n{body}</body>\n</html>\n",
        esc(title)
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn html_renders_the_markdown_with_embedded_figures() {
        let blocks = vec![
            Block::Heading(2, "Case *1*".into()),
            Block::Para("**RMS** e < 1 & `q0`".into()),
            Block::Table(
                vec!["joint".into(), "e".into()],
                vec![vec!["ankle".into(), "0.1".into()]],
            ),
            Block::Figure("f.png".into(), "Fig. 8".into()),
        ];
        let html = to_html("t", &blocks, &|f| {
            assert_eq!(f, "f.png");
            Ok(vec![1, 2, 3])
        })
        .unwrap();
        assert!(html.contains("<h2>Case <em>1</em></h2>"), "{html}");
        assert!(
            html.contains("<strong>RMS</strong> e &lt; 1 &amp; <code>q0</code>"),
            "{html}"
        );
        assert!(
            html.contains("<th>joint</th>") && html.contains("<td>ankle</td>"),
            "{html}"
        );
        assert!(
            html.contains("src=\"data:image/png;base64,AQID\""),
            "{html}"
        );
        assert!(!html.contains("f.png"));
    }
}
