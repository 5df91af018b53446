//! An AOP file's shape as a closed mesh: a ring of vertices per slice
//! joined slice to slice, both ends capped (a fan to the end slice's
//! centroid, or its point when all its radii are 0), in tomolimb's y-up
//! frame with the distal end at the bottom (see mod.rs).

use super::Aop;
use crate::grid::Mesh;
use crate::measure::polygon;

pub fn to_mesh(aop: &Aop) -> Mesh {
    let order = aop.spokes_ccw();
    let n = order.len() as u32;
    let mut m = Mesh::default();
    let last = aop.slices() - 1;
    // Per slice: its first vertex, and whether it is a single point.
    let mut rings: Vec<(u32, bool)> = Vec::with_capacity(aop.slices());
    for k in 0..aop.slices() {
        let h = aop.slice_heights_mm[k] as f32;
        let ring = aop.slice_outline(k);
        let point = (k == 0 || k == last) && (0..aop.spokes()).all(|j| aop.radius(k, j) == 0.0);
        rings.push((m.positions.len() as u32, point));
        if point {
            m.positions.push([0.0, h, 0.0]);
        } else {
            m.positions.extend(ring.iter().map(|p| [p[0] as f32, h, -p[1] as f32]));
        }
    }
    let at = |k: usize, j: u32| if rings[k].1 { rings[k].0 } else { rings[k].0 + j % n };
    // (x, y, h) -> (x, h, -y) is a rotation: the rings stay counter-
    // clockwise about the axis pointing up, so these quads face outwards.
    for k in 0..last {
        for j in 0..n {
            let (a, b, c, d) = (at(k, j), at(k, j + 1), at(k + 1, j), at(k + 1, j + 1));
            if a != b {
                m.triangles.push([a, b, d]);
            }
            if c != d {
                m.triangles.push([a, d, c]);
            }
        }
    }
    for (k, top) in [(0, false), (last, true)] {
        if rings[k].1 {
            continue;
        }
        let c = polygon::centroid(&aop.slice_outline(k));
        let centre = m.positions.len() as u32;
        m.positions.push([c[0] as f32, aop.slice_heights_mm[k] as f32, -c[1] as f32]);
        for j in 0..n {
            let (a, b) = (at(k, j), at(k, j + 1));
            // The sides run the bottom ring j -> j+1 and the top ring j+1 -> j.
            m.triangles.push(if top { [centre, a, b] } else { [centre, b, a] });
        }
    }
    m
}
