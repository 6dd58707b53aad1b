//! Comparisons between solvers, and what finished runs mean physically, each producing a plain
//! result struct that the output layer draws and the report summarises: the lattice SCE's report
//! ([`lattice_report`]), the lattice against the continuum along rays ([`rays`]) and over every mode ([`lattice_vs_continuum`]), the paper's
//! approximations against the exact continuum ([`continuum_errors`]), a finished simulation read
//! against the SCE ([`simulation`], [`sim_vs_sce`]) and its time correlations ([`dynamics`]); the
//! thermal sheet's regimes and its exact check ([`thermal`]); a sampler's acceptance and
//! autocorrelation times ([`sampling`]); the validity map's cells and the map ([`validity_map`]);
//! a trend against N fitted as a line in 1/N or ln N with χ² and an extrapolation ([`trend`]).

/// A curve as (x, y) points.
pub type Curve = Vec<(f64, f64)>;

pub mod continuum_errors;
pub mod dynamic_closure;
pub mod dynamics;
pub mod dynamics_figures;
pub mod jackknife;
pub mod lattice_report;
pub mod lattice_vs_continuum;
pub mod ode_figure;
pub mod rays;
pub mod sampling;
pub mod sim_vs_sce;
pub mod simulation;
pub mod thermal;
pub mod trend;
pub mod validity;
pub mod validity_map;
