//! The line chart as data ([`LineChart`]: series, styles, ranges, legend) and its drawing with
//! plotters' SVG backend (no system fonts needed). It knows nothing of physics.

use crate::error::{Error, Result};
use plotters::coord::types::RangedCoordf64;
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

/// The palette, colour-blind safe, index 0 black.
pub(super) const PALETTE: [RGBColor; 6] = [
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

/// A plotters failure as [`Error::Plot`].
pub(super) fn plot_err(path: &str, e: impl std::fmt::Display) -> Error {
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
        let axes = self.axes();
        let ((x0, x1), (y0, y1)) = (axes.x, axes.y);
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, ("sans-serif", 22))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(64)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        let (lx, ly) = (self.x_log, self.y_log);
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
        for s in &self.series {
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .map(|&p| axes.map(p))
                .filter(|p| axes.inside(p))
                .collect();
            draw_series(&mut chart, s, pts)?;
        }
        for (color, bars) in &self.error_bars {
            draw_error_bars(&mut chart, &axes, PALETTE[color % PALETTE.len()], bars)?;
        }
        for v in &self.vlines {
            draw_vline(&mut chart, &axes, v)?;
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

    /// The drawn ranges. Log axes are drawn as linear axes in log10 units with 10^k tick
    /// labels: one code path for both, and ticks land on whole decades.
    fn axes(&self) -> Axes {
        let a = Axes {
            x_log: self.x_log,
            y_log: self.y_log,
            x: (0.0, 0.0),
            y: (0.0, 0.0),
        };
        Axes {
            x: (a.tx(self.x_range.0), a.tx(self.x_range.1)),
            y: (a.ty(self.y_range.0), a.ty(self.y_range.1)),
            ..a
        }
    }
}

/// The drawn coordinate system of a [`LineChart`]: ranges in drawn units (log10 on log axes).
struct Axes {
    x_log: bool,
    y_log: bool,
    x: (f64, f64),
    y: (f64, f64),
}

impl Axes {
    fn tx(&self, x: f64) -> f64 {
        if self.x_log {
            x.log10()
        } else {
            x
        }
    }
    fn ty(&self, y: f64) -> f64 {
        if self.y_log {
            y.log10()
        } else {
            y
        }
    }
    /// A data point in drawn units.
    fn map(&self, (x, y): (f64, f64)) -> (f64, f64) {
        (self.tx(x), self.ty(y))
    }
    /// Whether a drawn point is finite and inside the ranges.
    fn inside(&self, &(x, y): &(f64, f64)) -> bool {
        x.is_finite()
            && y.is_finite()
            && x >= self.x.0
            && x <= self.x.1
            && y >= self.y.0
            && y <= self.y.1
    }
}

type Chart<'a, 'b, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;
type DrawResult<DB> =
    std::result::Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// One series in its style, with its legend entry when it has a label.
fn draw_series<DB: DrawingBackend>(
    chart: &mut Chart<'_, '_, DB>,
    s: &Series,
    pts: Vec<(f64, f64)>,
) -> DrawResult<DB> {
    let color = PALETTE[s.color % PALETTE.len()];
    let stroke = color.stroke_width(2);
    let labelled = !s.label.is_empty();
    match s.style {
        Style::Solid => {
            let anno = chart.draw_series(LineSeries::new(pts, stroke))?;
            if labelled {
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
            if labelled {
                anno.label(&s.label).legend(move |(x, y)| {
                    DashedPathElement::new([(x, y), (x + 24, y)], size, gap, stroke)
                });
            }
        }
        Style::LineCircles => {
            chart.draw_series(LineSeries::new(pts.clone(), color.stroke_width(1)))?;
            let anno =
                chart.draw_series(pts.into_iter().map(|p| Circle::new(p, 4, color.filled())))?;
            if labelled {
                anno.label(&s.label)
                    .legend(move |(x, y)| Circle::new((x + 12, y), 4, color.filled()));
            }
        }
        Style::Circles => {
            let anno =
                chart.draw_series(pts.into_iter().map(|p| Circle::new(p, 4, color.filled())))?;
            if labelled {
                anno.label(&s.label)
                    .legend(move |(x, y)| Circle::new((x + 12, y), 4, color.filled()));
            }
        }
        Style::Crosses => {
            let anno = chart.draw_series(pts.into_iter().map(|p| Cross::new(p, 5, stroke)))?;
            if labelled {
                anno.label(&s.label)
                    .legend(move |(x, y)| Cross::new((x + 12, y), 5, stroke));
            }
        }
    }
    Ok(())
}

/// Vertical error bars y ± σ in colour `c`, clipped to the y range; bars reaching y ≤ 0 are
/// dropped (they have no log form).
fn draw_error_bars<DB: DrawingBackend>(
    chart: &mut Chart<'_, '_, DB>,
    axes: &Axes,
    c: RGBColor,
    bars: &[ErrorBar],
) -> DrawResult<DB> {
    let ((x0, x1), (y0, y1)) = (axes.x, axes.y);
    let pts: Vec<(f64, f64, f64)> = bars
        .iter()
        .filter(|&&(x, y, e)| x.is_finite() && y.is_finite() && e.is_finite() && y - e > 0.0)
        .map(|&(x, y, e)| (axes.tx(x), axes.ty(y - e), axes.ty(y + e)))
        .filter(|&(x, lo, hi)| x >= x0 && x <= x1 && hi >= y0 && lo <= y1)
        .collect();
    chart.draw_series(pts.into_iter().map(|(x, lo, hi)| {
        PathElement::new([(x, lo.max(y0)), (x, hi.min(y1))], c.stroke_width(1))
    }))?;
    Ok(())
}

/// A dashed grey vertical line with its label near the bottom.
fn draw_vline<DB: DrawingBackend>(
    chart: &mut Chart<'_, '_, DB>,
    axes: &Axes,
    v: &VLine,
) -> DrawResult<DB> {
    let ((x0, x1), (y0, y1)) = (axes.x, axes.y);
    let x = axes.tx(v.x);
    let grey = RGBColor(110, 110, 110).stroke_width(1);
    chart.draw_series(DashedLineSeries::new([(x, y0), (x, y1)], 4, 4, grey))?;
    // Labels of lines in the right fifth go on their left so they are not clipped.
    let right = x > x0 + 0.8 * (x1 - x0);
    let lx = if right { x - 0.16 * (x1 - x0) } else { x };
    chart.draw_series(std::iter::once(Text::new(
        v.label.clone(),
        (lx, y0 + 0.04 * (y1 - y0)),
        ("sans-serif", 14).into_font().color(&RGBColor(80, 80, 80)),
    )))?;
    Ok(())
}
