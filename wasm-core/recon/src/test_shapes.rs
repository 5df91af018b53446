//! Closed meshes of known shape for the unit tests: tubes whose rings are
//! given by a function (bodies of revolution, elliptic and leaning ones,
//! prisms over any outline), capped at both ends.

use crate::grid::Mesh;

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
    let rings = heights.len() - 1;
    let mut m = Mesh::default();
    let mut ring_start = Vec::new();
    let mut apex = Vec::new();
    for (i, &y) in heights.iter().enumerate() {
        let pts: Vec<[f64; 2]> = (0..around).map(|k| at(y, k)).collect();
        let same = pts.iter().all(|p| (p[0] - pts[0][0]).abs() < 1e-12 && (p[1] - pts[0][1]).abs() < 1e-12);
        ring_start.push(m.positions.len() as u32);
        apex.push(same && (i == 0 || i == rings));
        if same && (i == 0 || i == rings) {
            m.positions.push([pts[0][0] as f32, y as f32, pts[0][1] as f32]);
        } else {
            for p in pts {
                m.positions.push([p[0] as f32, y as f32, p[1] as f32]);
            }
        }
    }
    let n = around as u32;
    let idx = |i: usize, k: u32| if apex[i] { ring_start[i] } else { ring_start[i] + k % n };
    for i in 0..rings {
        for k in 0..n {
            let (a, b, c, d) = (idx(i, k), idx(i, k + 1), idx(i + 1, k), idx(i + 1, k + 1));
            if a != b {
                m.triangles.push([a, b, d]);
            }
            if c != d {
                m.triangles.push([a, d, c]);
            }
        }
    }
    for (i, top) in [(0usize, false), (rings, true)] {
        if apex[i] {
            continue;
        }
        let s = ring_start[i] as usize;
        let (mut cx, mut cz) = (0.0f64, 0.0f64);
        for p in &m.positions[s..s + around] {
            cx += p[0] as f64;
            cz += p[2] as f64;
        }
        let y = m.positions[s][1];
        let c = m.positions.len() as u32;
        m.positions.push([(cx / around as f64) as f32, y, (cz / around as f64) as f32]);
        for k in 0..n {
            let (a, b) = (idx(i, k), idx(i, k + 1));
            // The sides use ring 0's edges k -> k+1 and the top ring's k+1 -> k.
            m.triangles.push(if top { [c, a, b] } else { [c, b, a] });
        }
    }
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
