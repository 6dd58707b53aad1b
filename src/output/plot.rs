//! SVG figures with plotters (SVG backend only, so no system fonts are needed). A [`LineChart`]
//! describes a figure as data; [`LineChart::render`] draws it. Figure builders such as
//! [`ab_figure`] turn result structs into charts.

use crate::ab::AbFigure;
use crate::error::{Error, Result};
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use std::path::Path;

/// How a series is drawn. Styles differ in more than colour so that figures survive
/// black-and-white printing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// Solid line.
    Solid,
    /// Dashed line.
    Dashed,
    /// Dotted line.
    Dotted,
    /// Circle markers, no line.
    Circles,
    /// Cross markers, no line.
    Crosses,
    /// Solid line through circle markers (a work-precision curve).
    LineCircles,
}

/// One error bar: (x, y, σ).
pub type ErrorBar = (f64, f64, f64);

/// Legend placement.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LegendPos {
    /// Upper left corner.
    UpperLeft,
    /// Upper right corner.
    UpperRight,
    /// Right edge, vertically centred.
    MiddleRight,
    /// Lower right corner.
    LowerRight,
}

/// One series of a chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// (x, y) points; non-finite points are skipped.
    pub points: Vec<(f64, f64)>,
    /// Line or marker style.
    pub style: Style,
    /// Index into the palette.
    pub color: usize,
}

/// A vertical marker line with a label (a fold, a radius of convergence).
#[derive(Debug, Clone, PartialEq)]
pub struct VLine {
    /// x position.
    pub x: f64,
    /// Label drawn beside the line.
    pub label: String,
}

/// A line chart on linear axes.
#[derive(Debug, Clone, PartialEq)]
pub struct LineChart {
    /// Title above the plot.
    pub title: String,
    /// x axis label.
    pub x_label: String,
    /// y axis label.
    pub y_label: String,
    /// x range.
    pub x_range: (f64, f64),
    /// y range.
    pub y_range: (f64, f64),
    /// Series in drawing order.
    pub series: Vec<Series>,
    /// Vertical marker lines.
    pub vlines: Vec<VLine>,
    /// Vertical error bars, drawn as y ± σ in a palette colour.
    pub error_bars: Vec<(usize, Vec<ErrorBar>)>,
    /// Where the legend goes.
    pub legend: LegendPos,
    /// Logarithmic x axis (ranges and points are given in data units).
    pub x_log: bool,
    /// Logarithmic y axis.
    pub y_log: bool,
}

const PALETTE: [RGBColor; 6] = [
    RGBColor(0, 0, 0),
    RGBColor(0, 90, 181),
    RGBColor(220, 50, 32),
    RGBColor(0, 140, 70),
    RGBColor(120, 60, 160),
    RGBColor(200, 120, 0),
];

/// A tick label on a log axis drawn in log10 units: "1e-12" on whole decades.
fn decade(v: f64) -> String {
    if (v - v.round()).abs() < 1e-9 {
        format!("1e{}", v.round() as i64)
    } else {
        String::new()
    }
}

/// A tick label: up to 4 significant decimals, no "-0".
fn tick(v: f64) -> String {
    let v = if v.abs() < 1e-12 { 0.0 } else { v };
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s.is_empty() || s == "-" {
        "0".into()
    } else {
        s.to_string()
    }
}

fn plot_err(path: &str, e: impl std::fmt::Display) -> Error {
    Error::Plot {
        path: path.to_string(),
        message: e.to_string(),
    }
}

impl LineChart {
    /// Draw the chart as an SVG document (800×560 px).
    ///
    /// # Errors
    /// [`Error::Plot`] if plotters fails.
    pub fn render(&self) -> Result<String> {
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (800, 560)).into_drawing_area();
            self.draw(&root).map_err(|e| plot_err("<svg>", e))?;
            root.present().map_err(|e| plot_err("<svg>", e))?;
        }
        Ok(svg)
    }

    /// Render and write to `path`.
    ///
    /// # Errors
    /// [`Error::Plot`] or [`Error::Io`].
    pub fn write(&self, path: &Path) -> Result<()> {
        let svg = self.render()?;
        crate::output::write_file(path, &svg)
    }

    /// Draw several charts as panels of one SVG, `cols` per row, each 560×420 px.
    ///
    /// # Errors
    /// [`Error::Plot`] if plotters fails.
    pub fn render_panels(panels: &[LineChart], cols: usize) -> Result<String> {
        let cols = cols.max(1);
        let rows = panels.len().div_ceil(cols).max(1);
        let mut svg = String::new();
        {
            let size = (560 * cols as u32, 420 * rows as u32);
            let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
            root.fill(&WHITE).map_err(|e| plot_err("<svg>", e))?;
            let areas = root.split_evenly((rows, cols));
            for (chart, area) in panels.iter().zip(areas.iter()) {
                chart.draw(area).map_err(|e| plot_err("<svg>", e))?;
            }
            root.present().map_err(|e| plot_err("<svg>", e))?;
        }
        Ok(svg)
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, plotters::coord::Shift>,
    ) -> std::result::Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        root.fill(&WHITE)?;
        // Log axes are drawn as linear axes in log10 units with 10^k tick labels: one code path
        // for both, and ticks land on whole decades.
        let (lx, ly) = (self.x_log, self.y_log);
        let tx = move |x: f64| if lx { x.log10() } else { x };
        let ty = move |y: f64| if ly { y.log10() } else { y };
        let (x0, x1) = (tx(self.x_range.0), tx(self.x_range.1));
        let (y0, y1) = (ty(self.y_range.0), ty(self.y_range.1));
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, ("sans-serif", 22))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(64)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart
            .configure_mesh()
            .x_desc(&self.x_label)
            .y_desc(&self.y_label)
            .axis_desc_style(("sans-serif", 18))
            .label_style(("sans-serif", 14))
            .light_line_style(RGBColor(235, 235, 235))
            // Avoid "-0.0" at zero and keep ticks short.
            .x_label_formatter(&|v| if lx { decade(*v) } else { tick(*v) })
            .y_label_formatter(&|v| if ly { decade(*v) } else { tick(*v) })
            .draw()?;
        let inside = |&(x, y): &(f64, f64)| {
            x.is_finite() && y.is_finite() && x >= x0 && x <= x1 && y >= y0 && y <= y1
        };
        for s in &self.series {
            let color = PALETTE[s.color % PALETTE.len()];
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .map(|&(x, y)| (tx(x), ty(y)))
                .filter(inside)
                .collect();
            let stroke = color.stroke_width(2);
            match s.style {
                Style::Solid => {
                    let anno = chart.draw_series(LineSeries::new(pts, stroke))?;
                    if !s.label.is_empty() {
                        anno.label(&s.label)
                            .legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], stroke));
                    }
                }
                Style::Dashed | Style::Dotted => {
                    let (size, gap) = if s.style == Style::Dashed {
                        (8, 6)
                    } else {
                        (2, 5)
                    };
                    let anno = chart.draw_series(DashedLineSeries::new(pts, size, gap, stroke))?;
                    if !s.label.is_empty() {
                        anno.label(&s.label).legend(move |(x, y)| {
                            DashedPathElement::new([(x, y), (x + 24, y)], size, gap, stroke)
                        });
                    }
                }
                Style::LineCircles => {
                    chart.draw_series(LineSeries::new(pts.clone(), color.stroke_width(1)))?;
                    let anno = chart
                        .draw_series(pts.into_iter().map(|p| Circle::new(p, 4, color.filled())))?;
                    if !s.label.is_empty() {
                        anno.label(&s.label)
                            .legend(move |(x, y)| Circle::new((x + 12, y), 4, color.filled()));
                    }
                }
                Style::Circles => {
                    let anno = chart
                        .draw_series(pts.into_iter().map(|p| Circle::new(p, 4, color.filled())))?;
                    if !s.label.is_empty() {
                        anno.label(&s.label)
                            .legend(move |(x, y)| Circle::new((x + 12, y), 4, color.filled()));
                    }
                }
                Style::Crosses => {
                    let anno =
                        chart.draw_series(pts.into_iter().map(|p| Cross::new(p, 5, stroke)))?;
                    if !s.label.is_empty() {
                        anno.label(&s.label)
                            .legend(move |(x, y)| Cross::new((x + 12, y), 5, stroke));
                    }
                }
            }
        }
        for (color, bars) in &self.error_bars {
            let c = PALETTE[color % PALETTE.len()];
            let pts: Vec<(f64, f64, f64)> = bars
                .iter()
                .filter(|&&(x, y, e)| {
                    x.is_finite() && y.is_finite() && e.is_finite() && y - e > 0.0
                })
                .map(|&(x, y, e)| (tx(x), ty(y - e), ty(y + e)))
                .filter(|&(x, lo, hi)| x >= x0 && x <= x1 && hi >= y0 && lo <= y1)
                .collect();
            chart.draw_series(pts.into_iter().map(|(x, lo, hi)| {
                PathElement::new([(x, lo.max(y0)), (x, hi.min(y1))], c.stroke_width(1))
            }))?;
        }
        for v in &self.vlines {
            let v = VLine {
                x: tx(v.x),
                label: v.label.clone(),
            };
            let grey = RGBColor(110, 110, 110).stroke_width(1);
            chart.draw_series(DashedLineSeries::new([(v.x, y0), (v.x, y1)], 4, 4, grey))?;
            // Labels of lines in the right fifth go on their left so they are not clipped.
            let right = v.x > x0 + 0.8 * (x1 - x0);
            let lx = if right { v.x - 0.16 * (x1 - x0) } else { v.x };
            chart.draw_series(std::iter::once(Text::new(
                v.label.clone(),
                (lx, y0 + 0.04 * (y1 - y0)),
                ("sans-serif", 14).into_font().color(&RGBColor(80, 80, 80)),
            )))?;
        }
        chart
            .configure_series_labels()
            .position(match self.legend {
                LegendPos::UpperLeft => SeriesLabelPosition::UpperLeft,
                LegendPos::UpperRight => SeriesLabelPosition::UpperRight,
                LegendPos::MiddleRight => SeriesLabelPosition::MiddleRight,
                LegendPos::LowerRight => SeriesLabelPosition::LowerRight,
            })
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .label_font(("sans-serif", 15))
            .draw()?;
        Ok(())
    }
}

/// The paper's figure "A and B as functions of g" (`fig:A B plot`): the branch (solid) up to the
/// fold, the series at the paper's order (dashed) and at a high order (crosses, drawn only inside
/// its radius of convergence, where it means something), the fold marked.
pub fn ab_figure(fig: &AbFigure) -> LineChart {
    let pick = |pts: &[crate::ab::AbPoint], f: fn(&crate::ab::AbPoint) -> f64| {
        pts.iter().map(|p| (p.g, f(p))).collect::<Vec<_>>()
    };
    let radius = fig.radius.unwrap_or(f64::INFINITY);
    let within = |pts: &[crate::ab::AbPoint]| {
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

/// The paper's figure "Comparison between numerical solutions of equation (ODE) and the theory"
/// (`fig:ODE Sol`): Γ(q) from the paper's downward shooting (lines) and `eq:ODE sol` with (A, B)
/// from the order-4 series (markers), for several g.
pub fn ode_figure(fig: &crate::continuum::OdeFigure) -> LineChart {
    let mut series = Vec::new();
    let styles = [Style::Solid, Style::Dashed, Style::Solid, Style::Dashed];
    for (k, c) in fig.curves.iter().enumerate() {
        series.push(Series {
            label: format!("ODE (shooting), g = {}", c.g),
            points: c
                .q
                .iter()
                .copied()
                .zip(c.numerical.iter().copied())
                .collect(),
            style: styles[k % styles.len()],
            color: 1 + k,
        });
        series.push(Series {
            label: String::new(),
            points: c
                .q
                .iter()
                .copied()
                .zip(c.theory.iter().copied())
                .step_by(fig.marker_stride.max(1))
                .collect(),
            style: if k % 2 == 0 {
                Style::Circles
            } else {
                Style::Crosses
            },
            color: 1 + k,
        });
    }
    series.push(Series {
        label: format!("eq:ODE sol, series order {} (markers)", fig.series_order),
        points: vec![],
        style: Style::Circles,
        color: 0,
    });
    let y_max = fig
        .curves
        .iter()
        .flat_map(|c| c.numerical.iter().chain(&c.theory))
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max);
    LineChart {
        title: "Numerical solutions of eq. (ODE) and the theory".into(),
        x_label: "q / Λ".into(),
        y_label: "Γ(q)".into(),
        x_range: (0.0, 1.0),
        y_range: (0.0, 1.05 * y_max),
        series,
        vlines: vec![],
        error_bars: vec![],
        legend: LegendPos::UpperLeft,
        x_log: false,
        y_log: false,
    }
}

/// Relative error of the paper's approximations against the exact Γ(q), one log-log panel per
/// g (from [`crate::continuum::Comparison`] results).
pub fn continuum_error_panels(cs: &[crate::continuum::Comparison]) -> Vec<LineChart> {
    cs.iter()
        .map(|c| {
            let pick = |f: &dyn Fn(&crate::continuum::ComparisonPoint) -> Option<f64>| {
                c.points
                    .iter()
                    .filter_map(|p| {
                        let e = f(p)?;
                        Some((p.q, e.max(1e-17)))
                    })
                    .collect::<Vec<_>>()
            };
            let err = |v: f64,
                       p: &crate::continuum::ComparisonPoint,
                       ex: &crate::continuum::ExactGamma| {
                let x = p.q / c.cutoff;
                ((v / (x * x * x * x)) / ex.u(p.q) - 1.0).abs()
            };
            let ex = crate::continuum::ExactGamma::new(c.g, c.cutoff);
            let mut series = vec![];
            let tp = pick(&|p| p.two_point.map(|v| err(v, p, &ex)));
            if !tp.is_empty() {
                series.push(Series {
                    label: "two-point, (A, B) roots".into(),
                    points: tp,
                    style: Style::Solid,
                    color: 1,
                });
            }
            series.push(Series {
                label: format!("two-point, (A, B) series order {}", c.series_order),
                points: pick(&|p| Some(err(p.two_point_series, p, &ex))),
                style: Style::Dashed,
                color: 2,
            });
            series.push(Series {
                label: "small-q form, A alone".into(),
                points: pick(&|p| Some(err(p.small_q, p, &ex))),
                style: Style::Dotted,
                color: 3,
            });
            if c.points.iter().any(|p| p.shoot_log.is_some()) {
                series.push(Series {
                    label: "shoot-log (numerical)".into(),
                    points: pick(&|p| p.shoot_log.map(|v| err(v, p, &ex)))
                        .into_iter()
                        .step_by(8)
                        .collect(),
                    style: Style::Crosses,
                    color: 0,
                });
            }
            let q0 = c.points.first().map_or(1e-6, |p| p.q);
            LineChart {
                title: format!("error against the exact Γ(q), g = {}", c.g),
                x_label: "q / Λ".into(),
                y_label: "relative error".into(),
                x_range: (q0, c.cutoff),
                y_range: (1e-16, 1.0),
                series,
                vlines: vec![],
                error_bars: vec![],
                legend: LegendPos::MiddleRight,
                x_log: true,
                y_log: true,
            }
        })
        .collect()
}

/// Colour for t ∈ [0, 1] on a blue–white–red diverging scale (dark–light–dark in grey; the
/// colour bar tells the sides apart).
fn diverging(t: f64) -> RGBColor {
    let t = t.clamp(0.0, 1.0);
    let (blue, white, red) = (
        (33.0, 102.0, 172.0),
        (247.0, 247.0, 247.0),
        (178.0, 24.0, 43.0),
    );
    let lerp = |a: (f64, f64, f64), b: (f64, f64, f64), s: f64| {
        RGBColor(
            (a.0 + (b.0 - a.0) * s) as u8,
            (a.1 + (b.1 - a.1) * s) as u8,
            (a.2 + (b.2 - a.2) * s) as u8,
        )
    };
    if t < 0.5 {
        lerp(blue, white, t / 0.5)
    } else {
        lerp(white, red, (t - 0.5) / 0.5)
    }
}

/// Heat map of Γ_n / (continuum) over the mode set, on a log colour scale centred at 1.
///
/// # Errors
/// [`Error::Plot`].
pub fn lattice_heatmap(r: &crate::lattice::LatticeReport) -> Result<String> {
    let ex = crate::continuum::ExactGamma::new(r.g, 1.0);
    let n = r.n as i64;
    let mut cells = Vec::new();
    let mut lmax: f64 = 1e-3;
    for nx in -n..=n {
        for ny in -n..=n {
            let gm = r.gamma[(nx + n) as usize][(ny + n) as usize];
            if gm <= 0.0 {
                continue;
            }
            let m = ((nx * nx + ny * ny) as f64).sqrt();
            let ratio = gm / (r.n_max.powi(4) * ex.gamma(m / r.n_max));
            lmax = lmax.max(ratio.ln().abs());
            cells.push((nx, ny, ratio));
        }
    }
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (720, 620)).into_drawing_area();
        let e = |x| plot_err("<heatmap>", x);
        root.fill(&WHITE).map_err(e)?;
        let (main, bar) = root.split_horizontally(600);
        let lim = n as f64 + 0.5;
        let mut chart = ChartBuilder::on(&main)
            .caption(
                format!("Γ_n / continuum, {:?} N = {}, g = {}", r.modes, r.n, r.g),
                ("sans-serif", 20),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(48)
            .build_cartesian_2d(-lim..lim, -lim..lim)
            .map_err(e)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("n_x")
            .y_desc("n_y")
            .axis_desc_style(("sans-serif", 16))
            .draw()
            .map_err(e)?;
        chart
            .draw_series(cells.iter().map(|&(x, y, v)| {
                let t = 0.5 + 0.5 * v.ln() / lmax;
                Rectangle::new(
                    [
                        (x as f64 - 0.5, y as f64 - 0.5),
                        (x as f64 + 0.5, y as f64 + 0.5),
                    ],
                    diverging(t).filled(),
                )
            }))
            .map_err(e)?;
        let mut cb = ChartBuilder::on(&bar)
            .margin_top(50)
            .margin_bottom(50)
            .margin_right(40)
            .y_label_area_size(50)
            .caption("ratio", ("sans-serif", 14))
            .build_cartesian_2d(0.0..1.0, -lmax..lmax)
            .map_err(e)?;
        cb.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_labels(7)
            .label_style(("sans-serif", 13))
            .y_label_formatter(&|v| format!("{:.2}", v.exp()))
            .draw()
            .map_err(e)?;
        let steps = 100;
        cb.draw_series((0..steps).map(|i| {
            let y0 = -lmax + 2.0 * lmax * i as f64 / steps as f64;
            let y1 = y0 + 2.0 * lmax / steps as f64;
            Rectangle::new(
                [(0.0, y0), (1.0, y1)],
                diverging(i as f64 / steps as f64).filled(),
            )
        }))
        .map_err(e)?;
        root.present().map_err(e)?;
    }
    Ok(svg)
}

/// S_n along the paper's rays (markers), the continuum's S (line) and each ray's fit (dashed),
/// log-log.
pub fn lattice_rays(r: &crate::lattice::LatticeReport) -> LineChart {
    let ex = crate::continuum::ExactGamma::new(r.g, 1.0);
    let styles = [
        Style::Circles,
        Style::Crosses,
        Style::Circles,
        Style::Crosses,
    ];
    let mut series = Vec::new();
    let mut lo = f64::INFINITY;
    let mut hi: f64 = 0.0;
    for (k, ray) in r.angles.iter().enumerate() {
        series.push(Series {
            label: format!("lattice SCE, {}°", ray.degrees),
            points: ray.n.iter().copied().zip(ray.s.iter().copied()).collect(),
            style: styles[k % 4],
            color: 1 + k,
        });
        if let Some(f) = ray.fit {
            series.push(Series {
                label: String::new(),
                points: ray
                    .n
                    .iter()
                    .map(|&m| (m, crate::lattice::compare::s_form(f.a, f.b, m, r.n_max)))
                    .collect(),
                style: Style::Dashed,
                color: 1 + k,
            });
        }
        for &s in &ray.s {
            lo = lo.min(s);
            hi = hi.max(s);
        }
    }
    let cont: Vec<(f64, f64)> = (0..=200)
        .map(|i| {
            let m = (r.n_max.ln() * i as f64 / 200.0).exp();
            (m, m * m / (2.0 * r.n_max.powi(4) * ex.gamma(m / r.n_max)))
        })
        .collect();
    series.push(Series {
        label: "continuum (exact), S = n²/(2 n_max⁴ Γ(n/n_max))".into(),
        points: cont,
        style: Style::Solid,
        color: 0,
    });
    series.push(Series {
        label: "fits of eq:S_n per ray (dashed)".into(),
        points: vec![],
        style: Style::Dashed,
        color: 0,
    });
    LineChart {
        title: format!("S_n along rays, {:?} N = {}, g = {}", r.modes, r.n, r.g),
        x_label: "|n|".into(),
        y_label: "S_n".into(),
        x_range: (0.9, r.n_max * 1.1),
        y_range: (lo * 0.5, hi * 2.0),
        series,
        vlines: vec![],
        error_bars: vec![],
        legend: LegendPos::UpperRight,
        x_log: true,
        y_log: true,
    }
}

/// "A(θ), B(θ) against g": the fitted constants of each ray against g, with the branch's A(g),
/// B(g) and, for B, the paper's f(θ)·B(g) with its footnote's f.
pub fn lattice_ab_panels(s: &crate::lattice::AbScan) -> Vec<LineChart> {
    let paper_f = [-0.40, 1.35, 2.75, 3.40];
    let styles = [
        Style::Circles,
        Style::Crosses,
        Style::Circles,
        Style::Crosses,
    ];
    let mut panels = Vec::new();
    for (which, name) in [(0, "A"), (1, "B")] {
        let mut series = Vec::new();
        let data = if which == 0 { &s.a } else { &s.b };
        for (k, d) in s.degrees.iter().enumerate() {
            series.push(Series {
                label: format!("lattice fit, {d}°"),
                points: s.g.iter().copied().zip(data[k].iter().copied()).collect(),
                style: styles[k % 4],
                color: 1 + k,
            });
            if which == 1 {
                series.push(Series {
                    label: String::new(),
                    points: s
                        .g
                        .iter()
                        .zip(&s.b_theory)
                        .map(|(&g, &b)| (g, paper_f[k] * b))
                        .collect(),
                    style: Style::Dotted,
                    color: 1 + k,
                });
            }
        }
        let th = if which == 0 { &s.a_theory } else { &s.b_theory };
        series.push(Series {
            label: format!("{name}(g), branch roots"),
            points: s.g.iter().copied().zip(th.iter().copied()).collect(),
            style: Style::Solid,
            color: 0,
        });
        if which == 1 {
            series.push(Series {
                label: "paper's f(θ)·B(g) (dotted)".into(),
                points: vec![],
                style: Style::Dotted,
                color: 0,
            });
        }
        let vals: Vec<f64> = data
            .iter()
            .flatten()
            .chain(th.iter())
            .copied()
            .filter(|v| v.is_finite())
            .collect();
        let (mut lo, mut hi) = vals
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
                (l.min(v), h.max(v))
            });
        let pad = 0.1 * (hi - lo).max(1e-3);
        lo -= pad;
        hi += pad;
        panels.push(LineChart {
            title: format!(
                "{name}(θ) fitted on the lattice SCE, {:?} N = {}",
                s.modes, s.n
            ),
            x_label: "g".into(),
            y_label: name.into(),
            x_range: (0.0, s.g.iter().copied().fold(0.0, f64::max) * 1.05),
            y_range: (lo, hi),
            series,
            vlines: vec![],
            error_bars: vec![],
            legend: LegendPos::UpperLeft,
            x_log: false,
            y_log: false,
        });
    }
    panels
}

/// The paper's figure "Numerical results for the structure factor" (`fig:S_n Experimental`):
/// one log-log panel per simulation, S_n on the four rays with error bars, the fit of `eq:S_n`
/// on each ray (dashed) and an n⁻² guide (dotted).
pub fn sim_structure_panels(results: &[crate::langevin::sim::SimResult]) -> Vec<LineChart> {
    let styles = [
        Style::Crosses,
        Style::Circles,
        Style::Crosses,
        Style::Circles,
    ];
    results
        .iter()
        .map(|r| {
            let ms = crate::modes::ModeSet {
                kind: r.modes,
                n: r.n,
            };
            let nm = ms.n_max();
            let mut series = Vec::new();
            let mut bars = Vec::new();
            let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
            for (k, ray) in r.angles.iter().enumerate() {
                series.push(Series {
                    label: format!("{}°", ray.degrees),
                    points: ray.n.iter().copied().zip(ray.s.iter().copied()).collect(),
                    style: styles[k % 4],
                    color: 1 + k,
                });
                bars.push((
                    1 + k,
                    (0..ray.n.len())
                        .map(|i| (ray.n[i], ray.s[i], ray.s_err[i]))
                        .collect(),
                ));
                if let Some(f) = ray.fit {
                    series.push(Series {
                        label: String::new(),
                        points: ray
                            .n
                            .iter()
                            .map(|&m| (m, crate::lattice::compare::s_form(f.a, f.b, m, nm)))
                            .collect(),
                        style: Style::Dashed,
                        color: 1 + k,
                    });
                }
                for &v in ray.s.iter().filter(|v| **v > 0.0) {
                    lo = lo.min(v);
                    hi = hi.max(v);
                }
            }
            let s1 = r
                .angles
                .first()
                .and_then(|a| a.s.first().copied())
                .unwrap_or(1.0);
            // The guide runs through the data's first point; the y range must hold its far end
            // too, or the two-point line is dropped.
            lo = lo.min(s1 / (nm * nm));
            series.push(Series {
                label: "∝ n⁻²".into(),
                points: vec![(1.0, s1), (nm, s1 / (nm * nm))],
                style: Style::Dotted,
                color: 0,
            });
            series.push(Series {
                label: "fits of eq:S_n (dashed)".into(),
                points: vec![],
                style: Style::Dashed,
                color: 0,
            });
            LineChart {
                title: format!(
                    "S_n from simulation, g = {} ({:?} N = {})",
                    r.g, r.modes, r.n
                ),
                x_label: "|n|".into(),
                y_label: "S_n".into(),
                x_range: (0.9, nm * 1.1),
                y_range: (lo * 0.5, hi * 2.0),
                series,
                vlines: vec![],
                error_bars: bars,
                legend: LegendPos::UpperRight,
                x_log: true,
                y_log: true,
            }
        })
        .collect()
}

/// "Comparisons between the theoretical values of A(g) and B(g) and the fitted values"
/// (`fig:A B comparisons`): A and B fitted per ray on the simulations (markers), the branch's
/// A(g), B(g) (solid) and the square-box SCE's own fits per ray (dotted), against g.
pub fn sim_ab_panels(
    results: &[crate::langevin::sim::SimResult],
    sce: Option<&crate::lattice::AbScan>,
) -> Vec<LineChart> {
    let styles = [
        Style::Crosses,
        Style::Circles,
        Style::Crosses,
        Style::Circles,
    ];
    let branch = crate::ab::Branch::new().ok();
    let mut gs: Vec<f64> = results.iter().map(|r| r.g).collect();
    gs.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    let g_max = gs.last().copied().unwrap_or(1.0).max(0.1);
    (0..2)
        .map(|which| {
            let name = if which == 0 { "A" } else { "B" };
            let mut series = Vec::new();
            let mut vals = Vec::new();
            for (k, deg) in crate::lattice::PAPER_ANGLES.iter().enumerate() {
                let pts: Vec<(f64, f64)> = results
                    .iter()
                    .filter_map(|r| {
                        let f = r.angles.get(k)?.fit?;
                        Some((r.g, if which == 0 { f.a } else { f.b }))
                    })
                    .collect();
                vals.extend(pts.iter().map(|p| p.1));
                series.push(Series {
                    label: format!("simulation fit, {deg}°"),
                    points: pts,
                    style: styles[k % 4],
                    color: 1 + k,
                });
                if let Some(s) = sce {
                    let data = if which == 0 { &s.a[k] } else { &s.b[k] };
                    let pts: Vec<(f64, f64)> =
                        s.g.iter().copied().zip(data.iter().copied()).collect();
                    vals.extend(pts.iter().map(|p| p.1));
                    series.push(Series {
                        label: String::new(),
                        points: pts,
                        style: Style::Dotted,
                        color: 1 + k,
                    });
                }
            }
            if let Some(b) = &branch {
                let pts: Vec<(f64, f64)> = (0..=100)
                    .map(|i| g_max.min(b.upper_fold().g) * i as f64 / 100.0)
                    .filter_map(|g| {
                        b.solve(g)
                            .ok()
                            .map(|p| (g, if which == 0 { p.a } else { p.b }))
                    })
                    .collect();
                vals.extend(pts.iter().map(|p| p.1));
                series.push(Series {
                    label: format!("{name}(g), branch roots"),
                    points: pts,
                    style: Style::Solid,
                    color: 0,
                });
            }
            if sce.is_some() {
                series.push(Series {
                    label: "square-box SCE, fitted per ray (dotted)".into(),
                    points: vec![],
                    style: Style::Dotted,
                    color: 0,
                });
            }
            let (mut lo, mut hi) = vals
                .iter()
                .filter(|v| v.is_finite())
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
                    (l.min(v), h.max(v))
                });
            if !lo.is_finite() {
                (lo, hi) = (-1.0, 1.0);
            }
            let pad = 0.1 * (hi - lo).max(1e-3);
            LineChart {
                title: format!("{name}(g): simulation fits and theory"),
                x_label: "g".into(),
                y_label: name.into(),
                x_range: (0.0, g_max * 1.05),
                y_range: (lo - pad, hi + pad),
                series,
                vlines: vec![],
                error_bars: vec![],
                legend: LegendPos::UpperLeft,
                x_log: false,
                y_log: false,
            }
        })
        .collect()
}
