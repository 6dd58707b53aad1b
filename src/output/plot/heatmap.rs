//! A heat map of a positive ratio on the integer lattice, on a log colour scale centred at 1
//! with a colour bar: reads cells, draws SVG.

use super::chart::plot_err;
use crate::error::Result;
use plotters::prelude::*;

/// A ratio per lattice cell, drawn on [−N−½, N+½]².
#[derive(Debug, Clone, PartialEq)]
pub struct Heatmap {
    /// Title above the map.
    pub title: String,
    /// Half-width N of the lattice.
    pub n: usize,
    /// (n_x, n_y, ratio) of each cell drawn.
    pub cells: Vec<(i64, i64, f64)>,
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

impl Heatmap {
    /// Draw as an SVG document (720×620 px): the map and a colour bar labelled by the ratio.
    /// The colour scale spans ±max |ln ratio| (at least 1e-3).
    ///
    /// # Errors
    /// [`crate::Error::Plot`] if plotters fails.
    pub fn render(&self) -> Result<String> {
        let cells = &self.cells;
        let n = self.n as i64;
        let lmax = cells
            .iter()
            .fold(1e-3f64, |l, &(_, _, ratio)| l.max(ratio.ln().abs()));
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (720, 620)).into_drawing_area();
            let e = |x| plot_err("<heatmap>", x);
            root.fill(&WHITE).map_err(e)?;
            let (main, bar) = root.split_horizontally(600);
            let lim = n as f64 + 0.5;
            let mut chart = ChartBuilder::on(&main)
                .caption(&self.title, ("sans-serif", 20))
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
}
