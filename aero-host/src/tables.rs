//! tables (in progress).
