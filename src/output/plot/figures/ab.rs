//! The paper's figure "A and B as functions of g" (`fig:A B plot`), from an [`AbFigure`].

use crate::ab::{AbFigure, AbPoint};
use crate::output::plot::{LegendPos, LineChart, Series, Style, VLine};

/// The paper's figure "A and B as functions of g" (`fig:A B plot`): the branch (solid) up to the
/// fold, the series at the paper's order (dashed) and at a high order (crosses, drawn only inside
/// its radius of convergence, where it means something), the fold marked.
///
/// Long (~90 lines) because it spells out its seven series and two marker lines in drawing
/// order, which fixes the SVG; helpers would only rename them.
pub fn ab_figure(fig: &AbFigure) -> LineChart {
    let pick = |pts: &[AbPoint], f: fn(&AbPoint) -> f64| {
        pts.iter().map(|p| (p.g, f(p))).collect::<Vec<_>>()
    };
    let radius = fig.radius.unwrap_or(f64::INFINITY);
    let within = |pts: &[AbPoint]| {
        pts.iter()
            .copied()
            .filter(|p| p.g <= radius)
            .collect::<Vec<_>>()
    };
    // Every 12th sample as a marker: the high-order series lies on the roots inside its radius,
    // so a line would hide under theirs.
    let high: Vec<_> = within(&fig.series_high).into_iter().step_by(12).collect();
    let fold = fig.fold;
    let mut series = vec![
        Series {
            label: "A(g), roots".into(),
            points: pick(&fig.branch, |p| p.a),
            style: Style::Solid,
            color: 1,
        },
        Series {
            label: "B(g), roots".into(),
            points: pick(&fig.branch, |p| p.b),
            style: Style::Solid,
            color: 2,
        },
        Series {
            label: format!("series, order {}", fig.low_order),
            points: pick(&fig.series_low, |p| p.a),
            style: Style::Dashed,
            color: 0,
        },
        Series {
            label: format!("series, order {} (g < radius)", fig.high_order),
            points: pick(&high, |p| p.a),
            style: Style::Crosses,
            color: 3,
        },
        Series {
            label: "fold".into(),
            points: vec![(fold.g, fold.a), (fold.g, fold.b)],
            style: Style::Circles,
            color: 0,
        },
    ];
    // The B halves of the series share the A halves' style and legend entry.
    series.insert(
        3,
        Series {
            label: String::new(),
            points: pick(&fig.series_low, |p| p.b),
            style: Style::Dashed,
            color: 0,
        },
    );
    series.insert(
        5,
        Series {
            label: String::new(),
            points: pick(&high, |p| p.b),
            style: Style::Crosses,
            color: 3,
        },
    );
    let mut vlines = vec![VLine {
        x: fold.g,
        label: format!(" fold g = {:.4}", fold.g),
    }];
    if radius < fold.g {
        vlines.push(VLine {
            x: radius,
            label: format!(" radius {:.3}", radius),
        });
    }
    LineChart {
        title: "A and B as functions of g".into(),
        x_label: "g".into(),
        y_label: "A(g), B(g)".into(),
        x_range: (0.0, 1.0),
        y_range: (-0.45, 1.05),
        series,
        vlines,
        error_bars: vec![],
        legend: LegendPos::UpperLeft,
        x_log: false,
        y_log: false,
    }
}
