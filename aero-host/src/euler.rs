//! euler (in progress).
