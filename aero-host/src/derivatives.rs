//! derivatives (in progress).
