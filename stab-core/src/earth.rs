//! earth (in progress).
