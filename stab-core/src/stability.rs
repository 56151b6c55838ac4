//! stability (in progress).
