//! Horizontal sections of a mesh: the plane y = level cut into closed loops.

use super::polygon::{contains as inside_poly, signed_area};
use super::{p64, tape};
use crate::grid::Mesh;
use std::collections::HashMap;

/// One horizontal section. Lengths in mm, areas in mm^2, the outline in the
/// (x, z) plane.
#[derive(Clone, Debug, PartialEq)]
pub struct Section {
    pub height_mm: f64,
    pub circumference_mm: f64,
    /// What a tape pulled round it reads: the perimeter of the outer
    /// contour's convex hull.
    pub tape_circumference_mm: f64,
    pub area_mm2: f64,
    /// Extent along x of the outer contour.
    pub width_a_mm: f64,
    /// Extent along z of the outer contour.
    pub width_b_mm: f64,
    /// The outer contour as (x, z) points, not repeating the first.
    pub outline: Vec<[f64; 2]>,
}

/// Cut by the plane y = level. Vertices exactly on the plane count as below
/// it (symbolic perturbation), so every crossed triangle gives exactly one
/// segment between two crossed edges, and segments meet at shared edges. The
/// outer contour is the loop of largest |area|; the area is that of the outer
/// contour minus the holes inside it (plus islands inside holes).
pub fn section(mesh: &Mesh, level_mm: f64) -> Option<Section> {
    let loops = loops(mesh, level_mm);
    let areas: Vec<f64> = loops.iter().map(|l| signed_area(l)).collect();
    let outer = (0..loops.len()).max_by(|&a, &b| areas[a].abs().total_cmp(&areas[b].abs()))?;
    let o = &loops[outer];
    if areas[outer] == 0.0 {
        return None;
    }
    let mut area = areas[outer].abs();
    for (i, l) in loops.iter().enumerate() {
        if i == outer || areas[i] == 0.0 || !inside(&l[0], o) {
            continue;
        }
        // Nesting depth below the outer contour decides hole (-) or island (+).
        let depth = loops
            .iter()
            .enumerate()
            .filter(|&(j, m)| j != i && j != outer && areas[j] != 0.0 && inside(&l[0], m))
            .count();
        area += if depth % 2 == 0 { -areas[i].abs() } else { areas[i].abs() };
    }
    let perim: f64 = (0..o.len()).map(|i| dist(&o[i], &o[(i + 1) % o.len()])).sum();
    let ext = |a: usize| {
        let (lo, hi) = o.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| (lo.min(p[a]), hi.max(p[a])));
        hi - lo
    };
    Some(Section {
        height_mm: level_mm,
        circumference_mm: perim,
        tape_circumference_mm: tape::tape_length(o),
        area_mm2: area,
        width_a_mm: ext(0),
        width_b_mm: ext(1),
        outline: o.clone(),
    })
}

/// Chain the triangle/plane segments into loops of (x, z) points. Open chains
/// (from open meshes) are returned too and treated as closed polygons.
pub(crate) fn loops(mesh: &Mesh, level: f64) -> Vec<Vec<[f64; 2]>> {
    let mut ids: HashMap<(u32, u32), usize> = HashMap::new();
    let mut pts: Vec<[f64; 2]> = Vec::new();
    let mut segs: Vec<[usize; 2]> = Vec::new();
    let mut point = |a: u32, b: u32, pa: [f64; 3], pb: [f64; 3]| -> usize {
        let key = (a.min(b), a.max(b));
        *ids.entry(key).or_insert_with(|| {
            // Interpolate from the lower-index end so both triangles agree.
            let (p, q) = if a < b { (pa, pb) } else { (pb, pa) };
            let (dp, dq) = (p[1] - level, q[1] - level);
            let t = dp / (dp - dq);
            pts.push([p[0] + t * (q[0] - p[0]), p[2] + t * (q[2] - p[2])]);
            pts.len() - 1
        })
    };
    for t in &mesh.triangles {
        let p = t.map(|i| p64(mesh, i));
        let above = p.map(|q| q[1] > level);
        let mut ends = Vec::with_capacity(2);
        for k in 0..3 {
            let j = (k + 1) % 3;
            if above[k] != above[j] {
                ends.push(point(t[k], t[j], p[k], p[j]));
            }
        }
        if let [a, b] = ends[..] {
            segs.push([a, b]);
        }
    }
    let mut at: Vec<Vec<usize>> = vec![Vec::new(); pts.len()];
    for (s, seg) in segs.iter().enumerate() {
        at[seg[0]].push(s);
        at[seg[1]].push(s);
    }
    let mut used = vec![false; segs.len()];
    let mut out = Vec::new();
    for s0 in 0..segs.len() {
        if used[s0] {
            continue;
        }
        used[s0] = true;
        let start = segs[s0][0];
        let mut chain = vec![pts[start]];
        let mut cur = segs[s0][1];
        while cur != start {
            chain.push(pts[cur]);
            let Some(&s) = at[cur].iter().find(|&&s| !used[s]) else { break };
            used[s] = true;
            cur = if segs[s][0] == cur { segs[s][1] } else { segs[s][0] };
        }
        if chain.len() >= 3 {
            out.push(chain);
        }
    }
    out
}

fn dist(a: &[f64; 2], b: &[f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

fn inside(p: &[f64; 2], poly: &[[f64; 2]]) -> bool {
    inside_poly(poly, *p)
}
