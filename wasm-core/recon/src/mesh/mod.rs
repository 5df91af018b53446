//! Iso-surface meshing: the closed, outward, base-capped surface of a field,
//! optional volume-preserving smoothing, and connectivity checks.

mod topology;

pub use topology::{check_closed, largest_component};
