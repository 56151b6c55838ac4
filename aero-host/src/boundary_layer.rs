//! boundary_layer (in progress).
