//! point (in progress).
