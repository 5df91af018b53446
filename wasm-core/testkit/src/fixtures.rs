//! What many of the tests set up the same way: the silhouettes of every
//! rendered view, the photo facts of a PNG set, and a frustum as a mesh.
//! Test support only: a failure here is a broken test, so it panics.

use crate::{render_view, RenderSettings, Solid};
use recon::decode::{Format, PhotoInfo};
use recon::grid::Mesh;
use recon::segment::ThresholdMode;
use recon::silhouette::{self, Silhouette};

/// Every view of `solid` rendered with `rs` and segmented with the
/// automatic threshold, named `view_000.png` onwards.
pub fn silhouettes(solid: &Solid, rs: &RenderSettings) -> Vec<Silhouette> {
    (0..rs.views)
        .map(|k| {
            let g = render_view(solid, rs, k);
            silhouette::from_grey(&g, ThresholdMode::Auto, &format!("view_{k:03}.png")).expect("silhouette")
        })
        .collect()
}

/// The facts of a `width` x `height` PNG photo: no EXIF, upright.
pub fn png_info(width: usize, height: usize) -> PhotoInfo {
    PhotoInfo { format: Format::Png, width, height, orientation: 1, focal_35mm: None, camera: None }
}

/// A closed, outward frustum tessellated with `seg` sides: radius `r0` at
/// y = 0, `r1` at y = `h`, its axis through (x, z) = (`dx`, `dz`).
pub fn frustum_mesh(r0: f64, r1: f64, h: f64, seg: usize, dx: f32, dz: f32) -> Mesh {
    let mut positions = Vec::new();
    for &(y, r) in &[(0.0, r0), (h, r1)] {
        for k in 0..seg {
            let a = k as f64 * std::f64::consts::TAU / seg as f64;
            positions.push([(r * a.cos()) as f32 + dx, y as f32, (r * a.sin()) as f32 + dz]);
        }
    }
    positions.push([dx, 0.0, dz]);
    positions.push([dx, h as f32, dz]);
    let (cb, ct, s) = ((2 * seg) as u32, (2 * seg + 1) as u32, seg as u32);
    let mut triangles = Vec::new();
    for k in 0..s {
        let k1 = (k + 1) % s;
        // The side (counter-clockwise seen from outside), then both caps.
        triangles.extend([[k, s + k1, k1], [k, s + k, s + k1], [cb, k, k1], [ct, s + k1, s + k]]);
    }
    Mesh { positions, triangles }
}
