//! Iso-surface meshing: the closed, outward, base-capped surface of a field,
//! optional volume-preserving smoothing, and connectivity checks.
//!
//! mesh_solid = marching tetrahedra (extract.rs, watertight by construction)
//! -> optional Taubin smoothing (smooth.rs) -> quadric edge-collapse
//! decimation to about a third of the triangles (decimate.rs, kept only if
//! check_closed still passes) -> x/z rescale back to the extracted volume.
//! Base-plane vertices are tracked throughout so the cap stays exactly flat.

mod decimate;
mod extract;
mod smooth;
mod topology;
mod tube;
mod view;

pub use topology::{check_closed, largest_component};
pub use tube::{closed_tube, Ring};
pub use view::for_view;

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
    let x = extract::extract(field, base_y)?;
    let (mut mesh, on_cap) = (x.mesh, x.on_cap);
    let v0 = crate::measure::volume_mm3(&mesh);
    smooth::taubin(&mut mesh, &on_cap, smoothing.iterations);
    if let Some((mut d, _)) = decimate::decimate(&mesh, &on_cap, base_y, field.spacing) {
        smooth::restore_volume(&mut d, v0);
        // Decimation is only an economy: keep it only if provably still closed.
        if check_closed(&d).is_ok() {
            mesh = d;
        }
    }
    Ok(mesh)
}
