//! Table production beyond the sweep engine: how each case converged
//! ([`verdict`]) and whether the table built from the cases is physically
//! sane ([`quality`]).

pub mod quality;
pub mod verdict;
