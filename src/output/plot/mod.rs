//! SVG figures with plotters (SVG backend only, so no system fonts are needed). A [`LineChart`]
//! describes a figure as data and [`LineChart::render`] draws it ([`chart`]); [`heatmap`] draws
//! a ratio on the lattice; the builders in [`figures`] (re-exported here) turn results into
//! charts. Nothing here computes physics: every curve arrives in its input.

pub mod chart;
pub mod figures;
pub mod heatmap;

pub use chart::{ErrorBar, LegendPos, LineChart, Series, Style, VLine};
pub use figures::ab::ab_figure;
pub use figures::continuum_error::continuum_error_panels;
pub use figures::dynamic_closure::{closure_band_panels, closure_decay_panels};
pub use figures::dynamics::{decay_panels, rate_panels};
pub use figures::lattice::{lattice_ab_panels, lattice_heatmap, lattice_rays};
pub use figures::ode::ode_figure;
pub use figures::screened::{screened_band_chart, screened_ray_panels};
pub use figures::screened_continuum::{screened_ab_panels, screened_continuum_panels};
pub use figures::simulation::{sim_ab_panels, sim_structure_panels};
pub use figures::structure_theory::structure_theory;
pub use figures::thermal::{thermal_closures, thermal_exponent, thermal_regimes};
pub use figures::validity::{collapse, excess_vs_g};
pub use figures::work_precision::{
    step_work_precision, work_precision, StepWorkPrecision, WorkPrecision,
};
