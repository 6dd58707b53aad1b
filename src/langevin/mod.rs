//! The Langevin equation itself (`eq:fvk fourier dmnless`), simulated pseudo-spectrally with
//! conserved noise: the cubic term ([`cubic`]), the random numbers ([`rng`]), and the integrators
//! and statistics ([`sim`]).

pub mod cubic;
pub mod rng;
pub mod sim;
