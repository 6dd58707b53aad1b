//! The report as a person reads it: report.md gives each scene at most three sentences and no
//! paragraph over 600 characters, with its numbers in tables; index.html is one self-contained
//! page (every figure inlined, every contents link with its target, the data files linked beside
//! it). Rendered here for the scenes without simulations, which take about a second; the browser
//! check (tests/browser/check_report.py) loads such a page in Chromium.

use fvk_sce::report::markdown::{longest_paragraph, sentences};
use fvk_sce::report::{write_report, ReportOptions};

#[test]
fn the_report_is_tables_and_short_text_and_its_page_stands_alone() {
    let dir = std::env::temp_dir().join(format!("fvk-report-page-{}", std::process::id()));
    let only = [
        "ab",
        "structure-theory",
        "ode",
        "continuum-error",
        "lattice",
        "lattice-ab",
        "work-precision",
    ];
    let opts = ReportOptions {
        out: dir.clone(),
        only: Some(only.iter().map(|s| s.to_string()).collect()),
        quick: true,
    };
    let summary = write_report(&opts, &fvk_sce::langevin::sim::Quiet).unwrap();
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    std::fs::remove_dir_all(&dir).ok();

    assert!(
        longest_paragraph(&md) <= 600,
        "a paragraph of {} characters",
        longest_paragraph(&md)
    );
    let mut tables = 0;
    for s in &summary.scenes {
        assert!(s.error.is_none(), "{}: {:?}", s.name, s.error);
        assert!(
            sentences(&s.text) <= 3,
            "{}: {} sentences: {}",
            s.name,
            sentences(&s.text),
            s.text
        );
        for t in &s.tables {
            tables += 1;
            assert!(
                md.contains(&t.caption),
                "{}: table {:?} not in report.md",
                s.name,
                t.caption
            );
            assert!(
                t.table.rows.iter().all(|r| r.len() == t.table.header.len()),
                "{}",
                s.name
            );
        }
    }
    assert!(tables >= 6, "{tables} tables");

    // The page: every figure report.md shows is an inlined image, no file is fetched.
    let figures = md.matches("![").count();
    assert_eq!(
        html.matches("<img src=\"data:image/svg+xml;base64,")
            .count(),
        figures
    );
    assert_eq!(html.matches("<img ").count(), figures);
    assert!(
        !html.contains("<script") && !html.contains("<link"),
        "nothing to fetch"
    );
    // Its contents list: one link per scene, each to a heading of the page.
    for name in only {
        assert!(
            html.contains(&format!("<a href=\"#{name}\">")),
            "no contents link to {name}"
        );
        assert!(
            html.contains(&format!("<h2 id=\"{name}\">")),
            "no heading {name}"
        );
    }
    // The same tables as report.md, and each scene's data linked beside the page.
    assert_eq!(html.matches("<table>").count(), tables);
    for f in [
        "ab_table.csv",
        "ode.json",
        "lattice_ab.json",
        "work_precision.csv",
    ] {
        assert!(
            html.contains(&format!("<a href=\"{f}\">")),
            "{f} is not linked"
        );
    }
}
