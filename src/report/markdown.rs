//! report.md: a contents list, then one section per scene: what it shows (at most three
//! sentences), its figures, its numbers as tables, links to its data and its wall time; a failed
//! scene says why. index.html is this markdown rendered ([`crate::output::html`]).

use super::ReportSummary;

/// The markdown of the whole report.
pub fn report_md(s: &ReportSummary) -> String {
    let mut md = String::from(
        "# fvk-sce report\n\nEvery figure of the paper and ours, computed by `fvk-sce report`",
    );
    md.push_str(if s.quick {
        " --quick (small simulations). "
    } else {
        ". "
    });
    md.push_str(
        "Each scene's numbers are in its tables, every number in [summary.json](summary.json); \
         the guide (docs/guide/) says how each was measured.\n\nContents:\n\n",
    );
    for sc in &s.scenes {
        md.push_str(&format!(
            "- [{}](#{}){}\n",
            sc.name,
            crate::output::html::slug(&sc.name),
            if sc.error.is_some() { " (failed)" } else { "" }
        ));
    }
    md.push('\n');
    for sc in &s.scenes {
        md.push_str(&format!("## {}\n\n", sc.name));
        if let Some(e) = &sc.error {
            md.push_str(&format!("**This scene failed:** {e}\n\n"));
            continue;
        }
        md.push_str(sc.text.trim());
        md.push_str("\n\n");
        for f in sc.files.iter().filter(|f| f.ends_with(".svg")) {
            md.push_str(&format!("![{f}]({f})\n\n"));
        }
        for t in &sc.tables {
            md.push_str(&format!("**{}**\n\n{}\n", t.caption, t.table.markdown()));
        }
        let data: Vec<&String> = sc.files.iter().filter(|f| !f.ends_with(".svg")).collect();
        if !data.is_empty() {
            md.push_str(&format!(
                "Data: {}.\n\n",
                data.iter()
                    .map(|f| format!("[{f}]({f})"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
        md.push_str(&format!(
            "_{:.2} s{}_\n\n",
            sc.seconds,
            if sc.cached {
                ", simulations from the cache"
            } else {
                ""
            }
        ));
    }
    md
}

/// Sentences in `text`: each `.`, `!` or `?` that ends it or is followed by whitespace (the
/// scenes' texts use no abbreviations, so this counts what a reader counts).
pub fn sentences(text: &str) -> usize {
    let c: Vec<char> = text.trim_end().chars().collect();
    (0..c.len())
        .filter(|&i| {
            matches!(c[i], '.' | '!' | '?') && c.get(i + 1).is_none_or(|n| n.is_whitespace())
        })
        .count()
}

/// The longest paragraph of running text in `md`, in characters: blocks between blank lines,
/// except tables, headings, figures and code blocks (the report's have no blank lines); a list
/// counts item by item.
pub fn longest_paragraph(md: &str) -> usize {
    let mut longest = 0;
    for block in md.split("\n\n") {
        let b = block.trim();
        if ["|", "#", "![", "```"].iter().any(|p| b.starts_with(p)) {
            continue;
        }
        let items: Vec<&str> = if b.starts_with("- ") {
            b.split("\n- ").collect()
        } else {
            vec![b]
        };
        for it in items {
            longest = longest.max(it.chars().count());
        }
    }
    longest
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sentences_end_at_a_stop_before_a_space_not_inside_numbers() {
        assert_eq!(sentences("dt = 1.5e-5 and 0.1. Then |n| ≥ 2! Why? No."), 4);
        assert_eq!(sentences("One sentence without a stop"), 0);
    }

    #[test]
    fn the_longest_paragraph_skips_tables_headings_figures_and_splits_lists() {
        let long = "x".repeat(700);
        let md = format!(
            "# T\n\nshort text.\n\n| a |\n|---|\n| {long} |\n\n![f](f.svg)\n\n- item\n- {}\n",
            "y".repeat(50)
        );
        assert_eq!(longest_paragraph(&md), 50);
        assert_eq!(longest_paragraph(&format!("{md}\n\n{long}")), 700);
    }
}
