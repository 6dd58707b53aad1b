//! Numerical tools more than one solver uses: Gauss–Legendre rules ([`gauss_legendre`]) and
//! Anderson acceleration of a fixed-point iteration ([`anderson`]). They know nothing of the
//! physics; each solver keeps its own map, grid and stopping rule.

pub mod anderson;
mod gauss;

pub use anderson::Anderson;
pub use gauss::gauss_legendre;
