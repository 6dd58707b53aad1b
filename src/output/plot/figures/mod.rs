//! Figure builders: each turns result structs (and the curves analysis/ and the theory computed
//! for them) into a [`LineChart`](super::LineChart) or an SVG, one figure or family per file.

pub mod ab;
pub mod continuum_error;
pub mod dynamic_closure;
pub mod dynamics;
pub mod lattice;
pub mod ode;
pub mod screened;
pub mod screened_continuum;
pub mod simulation;
pub mod structure_theory;
pub mod thermal;
pub mod validity;
pub mod work_precision;
