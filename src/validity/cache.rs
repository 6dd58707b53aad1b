//! What the sweep keeps in its cache beside the simulations (which are
//! [`crate::report::cache`]'s).
