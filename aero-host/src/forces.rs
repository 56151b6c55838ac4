//! forces (in progress).
