//! report.md: one section per scene with its paragraph, its figures, links to its data and
//! its wall time; a failed scene says why.

use super::ReportSummary;

/// The markdown of the whole report.
pub fn report_md(s: &ReportSummary) -> String {
    let mut md = String::from(
        "# fvk-sce report\n\nEvery figure of the paper and ours, computed by `fvk-sce report`",
    );
    md.push_str(if s.quick {
        " --quick (small simulations).\n\n"
    } else {
        ".\n\n"
    });
    for sc in &s.scenes {
        md.push_str(&format!("## {}\n\n", sc.name));
        if let Some(e) = &sc.error {
            md.push_str(&format!("**This scene failed:** {e}\n\n"));
            continue;
        }
        md.push_str(&sc.text);
        md.push_str("\n\n");
        for f in sc.files.iter().filter(|f| f.ends_with(".svg")) {
            md.push_str(&format!("![{f}]({f})\n\n"));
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
