//! # fvk-sce
//!
//! Numerics for the self-consistent expansion (SCE) of the overdamped dynamic Föppl–von Kármán
//! equation for a thin sheet under conserved random forcing ("Structure of fluctuating thin
//! sheets under random forcing"). The paper's equations map onto this crate as follows:
//!
//! | paper label | what it is | where |
//! |---|---|---|
//! | `eq:A,B 1`, `eq:A,B 2` | the (A, B) system of the two-point approximation | [`ab::residual`], [`ab::Branch`] |
//! | `fig:A B plot`, "roughly 0.912" | the physical branch and its fold | [`ab::Branch::upper_fold`] |
//! | `eq:A power series`, `eq:B power series` | Taylor series of A(g), B(g) | [`ab::AbSeries`] |
//! | `eq:A alone` | the small-q constant | [`ab::a_alone`] |
//! | g = 2π/(12(1−ν²))·√(αh⁵E/D) | the coupling from material constants | [`coupling::Material`] |
//!
//! Data flows one way: parameters → solver → result struct → [`output`] (table, JSON, SVG).
//! Solvers never print.
//!
//! ```
//! let branch = fvk_sce::ab::Branch::new().unwrap();
//! let p = branch.solve(0.1).unwrap();
//! // The paper's series: A ≈ 0.137 + 0.336g + 0.243g², B ≈ −0.265 + 0.360g − 0.395g².
//! assert!((p.a - 0.1736).abs() < 1e-3 && (p.b + 0.2329).abs() < 1e-3);
//! assert!((branch.upper_fold().g - 0.912).abs() < 1e-3);
//! ```
#![warn(missing_docs)]

pub mod ab;
pub mod analysis;
pub mod continuum;
pub mod coupling;
pub mod error;
pub mod fit;
pub mod langevin;
pub mod lattice;
pub mod modes;
pub mod output;
pub mod report;
pub mod theory;
pub mod validity;
pub mod zero_d;

pub use error::{Error, Result};
