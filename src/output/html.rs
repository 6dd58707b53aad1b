//! The report as one self-contained HTML page: the report's markdown rendered by pulldown-cmark
//! (the CommonMark reader mdBook and rustdoc use; tables included), every local figure it shows
//! inlined as a `data:` URI so the page works offline and alone, each heading given the id GitHub
//! would give it (so the markdown's own contents list and anchors work in the page), and one
//! stylesheet in the page's head. Links to data files stay relative: they are the files beside
//! the page.

use crate::error::{Error, Result};
use pulldown_cmark::{CowStr, Event, Options, Parser, Tag, TagEnd};
use std::path::Path;

/// The page's stylesheet: readable widths, ruled tables with right-aligned numbers, figures
/// scaled to the column.
const STYLE: &str = "body{font-family:system-ui,-apple-system,'DejaVu Sans',sans-serif;\
max-width:72rem;margin:0 auto;padding:1rem 2rem;line-height:1.45;color:#1b1b1b}\
h1{border-bottom:2px solid #444}h2{border-bottom:1px solid #bbb;margin-top:2.5rem}\
table{border-collapse:collapse;margin:0.6rem 0 1.2rem;font-size:0.92rem}\
th,td{border:1px solid #ccc;padding:0.25rem 0.6rem}th{background:#f0f0f0}\
tr:nth-child(even) td{background:#fafafa}td{font-variant-numeric:tabular-nums}\
img{max-width:100%;height:auto;display:block;margin:0.8rem 0;background:#fff}\
code{background:#f3f3f3;padding:0 0.2rem}a{color:#0b5394}";

/// One HTML document from `markdown`, with `title`, reading the figures it shows from `dir` (the
/// directory the markdown's relative image paths are relative to).
///
/// # Errors
/// [`Error::Io`] naming a figure that cannot be read.
pub fn page(title: &str, markdown: &str, dir: &Path) -> Result<String> {
    let events = with_heading_ids(Parser::new_ext(markdown, Options::ENABLE_TABLES).collect());
    let events = inline_images(events, dir)?;
    let mut body = String::new();
    pulldown_cmark::html::push_html(&mut body, events.into_iter());
    Ok(format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n{body}</body>\n</html>\n",
        escape(title)
    ))
}

/// `<`, `>`, `&` and `"` escaped for HTML text and attributes.
fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// GitHub's heading anchor: lowercase, keep letters, numbers, `_`, `-` and spaces, spaces to
/// `-`. The report's markdown links its scenes by it.
pub fn slug(text: &str) -> String {
    text.to_lowercase()
        .chars()
        .filter(|&c| c.is_alphanumeric() || c == '_' || c == '-' || c == ' ')
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// Every heading gets the id [`slug`] makes of its text ("-1", "-2" for repeats).
fn with_heading_ids(mut events: Vec<Event<'_>>) -> Vec<Event<'_>> {
    let mut seen = std::collections::HashMap::new();
    let mut i = 0;
    while i < events.len() {
        if let Event::Start(Tag::Heading { .. }) = events[i] {
            let mut text = String::new();
            for e in &events[i + 1..] {
                match e {
                    Event::End(TagEnd::Heading(_)) => break,
                    Event::Text(t) | Event::Code(t) => text.push_str(t),
                    _ => {}
                }
            }
            let s = slug(&text);
            let n: &mut usize = seen.entry(s.clone()).or_default();
            let id = if *n == 0 { s } else { format!("{s}-{n}") };
            *n += 1;
            if let Event::Start(Tag::Heading { id: slot, .. }) = &mut events[i] {
                *slot = Some(CowStr::from(id));
            }
        }
        i += 1;
    }
    events
}

/// Every image with a relative path replaced by an `<img>` whose source is the file itself, as
/// a base64 `data:` URI; its alt text is the image's text.
fn inline_images<'a>(events: Vec<Event<'a>>, dir: &Path) -> Result<Vec<Event<'a>>> {
    let mut out = Vec::with_capacity(events.len());
    let mut it = events.into_iter();
    while let Some(e) = it.next() {
        let Event::Start(Tag::Image { dest_url, .. }) = &e else {
            out.push(e);
            continue;
        };
        if dest_url.contains("://") || dest_url.starts_with("data:") {
            out.push(e);
            continue;
        }
        let path = dir.join(dest_url.as_ref());
        let mime = match path.extension().and_then(|x| x.to_str()) {
            Some("svg") => "image/svg+xml",
            Some("png") => "image/png",
            _ => "application/octet-stream",
        };
        let bytes = std::fs::read(&path).map_err(|source| Error::Io {
            path: path.display().to_string(),
            source,
        })?;
        let mut alt = String::new();
        for inner in it.by_ref() {
            match inner {
                Event::End(TagEnd::Image) => break,
                Event::Text(t) | Event::Code(t) => alt.push_str(&t),
                _ => {}
            }
        }
        out.push(Event::InlineHtml(CowStr::from(format!(
            "<img src=\"data:{mime};base64,{}\" alt=\"{}\">",
            base64(&bytes),
            escape(&alt)
        ))));
    }
    Ok(out)
}

/// Standard base64 with padding (RFC 4648 §4).
pub fn base64(bytes: &[u8]) -> String {
    const ABC: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(ABC[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_matches_the_rfc_4648_test_vectors() {
        for (plain, coded) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(plain.as_bytes()), coded, "{plain:?}");
        }
    }

    #[test]
    fn a_page_inlines_its_figures_ids_its_headings_and_keeps_data_links() {
        let dir = std::env::temp_dir().join(format!("fvk-html-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"4\" height=\"3\"></svg>";
        std::fs::write(dir.join("f.svg"), svg).unwrap();
        let md = "# Report\n\n- [the scene](#the-scene)\n\n## The scene\n\n![f.svg](f.svg)\n\n\
                  | g | x |\n|---|---:|\n| 0.1 | 2 |\n\nData: [d.csv](d.csv).\n\n## The scene\n";
        let html = page("A <report>", md, &dir).unwrap();
        std::fs::remove_dir_all(&dir).ok();
        assert!(html.contains(&format!(
            "src=\"data:image/svg+xml;base64,{}\"",
            base64(svg.as_bytes())
        )));
        assert!(html.contains("alt=\"f.svg\""));
        assert!(html.contains("<h2 id=\"the-scene\">") && html.contains("<h2 id=\"the-scene-1\">"));
        assert!(html.contains("<a href=\"#the-scene\">"));
        assert!(html.contains("<table>") && html.contains("text-align: right"));
        assert!(html.contains("<a href=\"d.csv\">d.csv</a>"));
        assert!(html.contains("<title>A &lt;report&gt;</title>"));
        assert!(
            !html.contains("src=\"f.svg\""),
            "no figure is left as a file link"
        );
    }

    #[test]
    fn a_missing_figure_is_an_error_naming_it() {
        let e = page("r", "![x](nothing-here.svg)", Path::new("/nonexistent-dir")).unwrap_err();
        assert!(e.to_string().contains("nothing-here.svg"), "{e}");
    }
}
