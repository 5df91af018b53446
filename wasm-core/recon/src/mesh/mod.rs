//! Iso-surface meshing: the closed, outward, base-capped surface of a field,
//! optional volume-preserving smoothing, and connectivity checks.

mod extract;
mod smooth;
mod topology;

pub use topology::{check_closed, largest_component};

use crate::grid::{Field, Mesh};

/// Taubin smoothing passes after extraction; 0 = off.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Smoothing {
    pub iterations: usize,
}

/// Closed surface of {field > 0} intersected with the half-space y >= base_y:
/// watertight, consistently outward, the base a flat cap exactly in the plane
/// y = base_y. Nodes outside the grid count as outside, so the result is
/// closed even if the object touches the grid border. Field values of exactly
/// 0 (and NaN) count as outside.
pub fn mesh_solid(field: &Field, base_y: f64, smoothing: &Smoothing) -> crate::Result<Mesh> {
    let mut x = extract::extract(field, base_y)?;
    smooth::taubin(&mut x.mesh, &x.on_cap, smoothing.iterations);
    Ok(x.mesh)
}
