//! atmosphere (in progress).
