//! Closed meshes of known shape for the unit tests: tubes whose rings are
//! given by a function (bodies of revolution, elliptic and leaning ones,
//! prisms over any outline), capped at both ends.

use crate::grid::Mesh;
use crate::mesh::{closed_tube, Ring};

/// A closed tube of `rings` + 1 rings from y = 0 to y = `height`, `around`
/// points each, ring point (x, z) = `at(y, k)` for k in 0..around. An end
/// ring whose points all coincide becomes an apex; otherwise it is capped
/// by a fan to its mean point. Outward (flipped if the ring turns the other
/// way).
pub fn tube(rings: usize, around: usize, height: f64, at: &dyn Fn(f64, usize) -> [f64; 2]) -> Mesh {
    let heights: Vec<f64> = (0..=rings).map(|i| height * i as f64 / rings as f64).collect();
    tube_at(&heights, around, at)
}

/// `tube` with its rings at the given heights (increasing; the first and
/// last are the ends).
pub fn tube_at(heights: &[f64], around: usize, at: &dyn Fn(f64, usize) -> [f64; 2]) -> Mesh {
    let last = heights.len() - 1;
    let mut caps = [[0.0f32; 3]; 2];
    let rings = heights
        .iter()
        .enumerate()
        .map(|(i, &y)| {
            let pts: Vec<[f64; 2]> = (0..around).map(|k| at(y, k)).collect();
            let same = pts.iter().all(|p| (p[0] - pts[0][0]).abs() < 1e-12 && (p[1] - pts[0][1]).abs() < 1e-12);
            let end = i == 0 || i == last;
            if end {
                let mean = |c: usize| (pts.iter().map(|p| p[c]).sum::<f64>() / around as f64) as f32;
                caps[(i == last) as usize] = [mean(0), y as f32, mean(1)];
            }
            if same && end {
                Ring::Apex([pts[0][0] as f32, y as f32, pts[0][1] as f32])
            } else {
                Ring::Points(pts.iter().map(|p| [p[0] as f32, y as f32, p[1] as f32]).collect())
            }
        })
        .collect();
    let mut m = closed_tube(rings, around, caps);
    if crate::measure::volume_mm3(&m) < 0.0 {
        for t in &mut m.triangles {
            t.swap(1, 2);
        }
    }
    m
}

/// A body of revolution about the y axis with radius `r(y)`.
pub fn revolution(rings: usize, around: usize, height: f64, r: &dyn Fn(f64) -> f64) -> Mesh {
    tube(rings, around, height, &|y, k| {
        let t = std::f64::consts::TAU * k as f64 / around as f64;
        [r(y) * t.cos(), r(y) * t.sin()]
    })
}

/// A prism of the closed outline `(x, z)` points, from y = 0 to `height`.
pub fn prism(outline: &[[f64; 2]], height: f64) -> Mesh {
    tube(1, outline.len(), height, &|_, k| outline[k])
}
