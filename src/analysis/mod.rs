//! Comparisons between solvers, and what finished runs mean physically: each produces a result
//! struct that the output layer only reads.

pub mod dynamics;
pub mod simulation;
