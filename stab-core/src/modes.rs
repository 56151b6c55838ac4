//! modes (in progress).
