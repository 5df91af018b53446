//! A closed tube from rings of points: the shape of an AOP file (one ring
//! per slice) and the unit tests' analytic shapes. Rings of `n` points are
//! joined ring to ring by quads; an end ring is either a single apex or is
//! capped by a fan to a centre point.

use crate::grid::Mesh;

/// One ring, bottom to top. Rings of points turn counter-clockwise about
/// the up axis (+y) so that the quads face outwards.
pub enum Ring {
    /// `n` points.
    Points(Vec<[f32; 3]>),
    /// A single point: only the first or last ring, where the shape closes
    /// to a tip.
    Apex([f32; 3]),
}

/// The closed mesh through `rings` of `n` points each; an end ring of
/// points is capped by a fan to `caps[0]` (bottom) or `caps[1]` (top).
pub fn closed_tube(rings: Vec<Ring>, n: usize, caps: [[f32; 3]; 2]) -> Mesh {
    let mut m = Mesh::default();
    let last = rings.len().saturating_sub(1);
    // Per ring: its first vertex, and whether it is an apex.
    let mut starts: Vec<(u32, bool)> = Vec::with_capacity(rings.len());
    for ring in rings {
        starts.push((m.positions.len() as u32, matches!(ring, Ring::Apex(_))));
        match ring {
            Ring::Apex(p) => m.positions.push(p),
            Ring::Points(pts) => m.positions.extend(pts),
        }
    }
    let n32 = n as u32;
    let at = |k: usize, j: u32| if starts[k].1 { starts[k].0 } else { starts[k].0 + j % n32 };
    for k in 0..last {
        for j in 0..n32 {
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
        if starts[k].1 {
            continue;
        }
        let centre = m.positions.len() as u32;
        m.positions.push(caps[top as usize]);
        for j in 0..n32 {
            let (a, b) = (at(k, j), at(k, j + 1));
            // The sides run the bottom ring j -> j+1 and the top ring j+1 -> j.
            m.triangles.push(if top { [centre, a, b] } else { [centre, b, a] });
        }
    }
    m
}
