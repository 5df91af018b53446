//! An AOP file's shape as a closed mesh: a ring of vertices per slice
//! joined slice to slice, both ends capped (a fan to the end slice's
//! centroid, or its point when all its radii are 0), in tomolimb's y-up
//! frame with the distal end at the bottom (see mod.rs).

use super::Aop;
use crate::grid::Mesh;
use crate::measure::polygon;
use crate::mesh::{closed_tube, Ring};

pub fn to_mesh(aop: &Aop) -> Mesh {
    let n = aop.spokes_ccw().len();
    let last = aop.slices() - 1;
    // (x, y, h) -> (x, h, -y) is a rotation: the rings stay counter-
    // clockwise about the axis pointing up.
    let up = |p: [f64; 2], h: f32| [p[0] as f32, h, -p[1] as f32];
    let rings = (0..aop.slices())
        .map(|k| {
            let h = aop.slice_heights_mm[k] as f32;
            let point = (k == 0 || k == last) && (0..aop.spokes()).all(|j| aop.radius(k, j) == 0.0);
            if point {
                Ring::Apex([0.0, h, 0.0])
            } else {
                Ring::Points(aop.slice_outline(k).iter().map(|&p| up(p, h)).collect())
            }
        })
        .collect();
    let cap = |k: usize| up(polygon::centroid(&aop.slice_outline(k)), aop.slice_heights_mm[k] as f32);
    closed_tube(rings, n, [cap(0), cap(last)])
}
