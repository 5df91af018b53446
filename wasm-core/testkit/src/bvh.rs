//! A bounding volume hierarchy over a closed triangle mesh (binned SAH build,
//! flattened depth-first, nearest-child-first traversal). f64 throughout so
//! silhouettes are exact to far below a pixel.

use super::shapes::{cross, dot, normalize, sub, Hit};
use recon::grid::Mesh;

#[derive(Clone, Copy, Debug)]
struct Node {
    min: [f64; 3],
    max: [f64; 3],
    /// Leaf: first triangle index into `order`; inner: index of the right
    /// child (the left child follows the node).
    index: u32,
    /// Triangles in a leaf; 0 for an inner node.
    count: u32,
}

/// Precomputed triangle for Moller-Trumbore.
#[derive(Clone, Copy, Debug)]
struct Tri {
    v0: [f64; 3],
    e1: [f64; 3],
    e2: [f64; 3],
    n: [f64; 3],
}

#[derive(Clone, Debug)]
pub struct Bvh {
    nodes: Vec<Node>,
    tris: Vec<Tri>,
    /// Original triangle index of each sorted slot.
    order: Vec<u32>,
    pub min: [f64; 3],
    pub max: [f64; 3],
}

const LEAF: usize = 4;
const BINS: usize = 12;

impl Bvh {
    pub fn build(mesh: &Mesh) -> Bvh {
        let p = |i: u32| -> [f64; 3] {
            let q = mesh.positions.get(i as usize).copied().unwrap_or([0.0; 3]);
            [q[0] as f64, q[1] as f64, q[2] as f64]
        };
        let mut tris = Vec::with_capacity(mesh.triangles.len());
        let mut boxes = Vec::with_capacity(mesh.triangles.len());
        for t in &mesh.triangles {
            let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
            let e1 = sub(b, a);
            let e2 = sub(c, a);
            tris.push(Tri { v0: a, e1, e2, n: normalize(cross(e1, e2)) });
            let mut mn = a;
            let mut mx = a;
            for v in [b, c] {
                for k in 0..3 {
                    mn[k] = mn[k].min(v[k]);
                    mx[k] = mx[k].max(v[k]);
                }
            }
            boxes.push((mn, mx));
        }
        let mut order: Vec<u32> = (0..tris.len() as u32).collect();
        let mut nodes = Vec::with_capacity(2 * tris.len() / LEAF + 1);
        if !tris.is_empty() {
            build_rec(&boxes, &mut order, 0, tris.len(), &mut nodes);
        }
        let sorted: Vec<Tri> = order.iter().map(|&i| tris[i as usize]).collect();
        let (min, max) = nodes.first().map_or(([0.0; 3], [0.0; 3]), |n| (n.min, n.max));
        Bvh { nodes, tris: sorted, order, min, max }
    }

    /// Nearest hit of the ray (o, d) with d a unit vector; the normal is the
    /// triangle's (right-hand rule, outward for an outward mesh).
    pub fn intersect(&self, o: [f64; 3], d: [f64; 3]) -> Option<Hit> {
        self.intersect_slot(o, d).map(|(t, i)| Hit { t, normal: self.tris[i].n })
    }

    /// Nearest hit: distance and the index of the triangle in the mesh.
    pub fn intersect_id(&self, o: [f64; 3], d: [f64; 3]) -> Option<(f64, usize)> {
        self.intersect_slot(o, d).map(|(t, i)| (t, self.order[i] as usize))
    }

    /// Whether the ray (o, d) meets any triangle (a shadow ray: the first
    /// hit found ends the search).
    pub fn occluded(&self, o: [f64; 3], d: [f64; 3]) -> bool {
        if self.nodes.is_empty() {
            return false;
        }
        let inv = [1.0 / d[0], 1.0 / d[1], 1.0 / d[2]];
        let mut stack = [0u32; 128];
        let mut sp = 0usize;
        if slab(&self.nodes[0], o, inv, f64::INFINITY).is_none() {
            return false;
        }
        let mut node = 0usize;
        loop {
            let n = &self.nodes[node];
            if n.count > 0 {
                let first = n.index as usize;
                if self.tris[first..first + n.count as usize].iter().any(|t| tri_hit(t, o, d).is_some()) {
                    return true;
                }
            } else {
                let (l, r) = (node + 1, n.index as usize);
                let hl = slab(&self.nodes[l], o, inv, f64::INFINITY).is_some();
                let hr = slab(&self.nodes[r], o, inv, f64::INFINITY).is_some();
                match (hl, hr) {
                    (true, true) => {
                        if sp < stack.len() {
                            stack[sp] = r as u32;
                            sp += 1;
                        }
                        node = l;
                        continue;
                    }
                    (true, false) => {
                        node = l;
                        continue;
                    }
                    (false, true) => {
                        node = r;
                        continue;
                    }
                    (false, false) => {}
                }
            }
            if sp == 0 {
                return false;
            }
            sp -= 1;
            node = stack[sp] as usize;
        }
    }

    fn intersect_slot(&self, o: [f64; 3], d: [f64; 3]) -> Option<(f64, usize)> {
        if self.nodes.is_empty() {
            return None;
        }
        let inv = [1.0 / d[0], 1.0 / d[1], 1.0 / d[2]];
        let mut best_t = f64::INFINITY;
        let mut best: Option<usize> = None;
        let mut stack = [0u32; 128];
        let mut sp = 0usize;
        let mut node = 0usize;
        slab(&self.nodes[0], o, inv, best_t)?;
        loop {
            let n = &self.nodes[node];
            if n.count > 0 {
                let first = n.index as usize;
                for i in first..first + n.count as usize {
                    if let Some(t) = tri_hit(&self.tris[i], o, d) {
                        if t < best_t {
                            best_t = t;
                            best = Some(i);
                        }
                    }
                }
            } else {
                let l = node + 1;
                let r = n.index as usize;
                let tl = slab(&self.nodes[l], o, inv, best_t);
                let tr = slab(&self.nodes[r], o, inv, best_t);
                match (tl, tr) {
                    (Some(a), Some(b)) => {
                        let (near, far) = if a <= b { (l, r) } else { (r, l) };
                        if sp < stack.len() {
                            stack[sp] = far as u32;
                            sp += 1;
                        }
                        node = near;
                        continue;
                    }
                    (Some(_), None) => {
                        node = l;
                        continue;
                    }
                    (None, Some(_)) => {
                        node = r;
                        continue;
                    }
                    (None, None) => {}
                }
            }
            // Pop, skipping nodes now farther than the best hit.
            loop {
                if sp == 0 {
                    return best.map(|i| (best_t, i));
                }
                sp -= 1;
                let c = stack[sp] as usize;
                if slab(&self.nodes[c], o, inv, best_t).is_some() {
                    node = c;
                    break;
                }
            }
        }
    }

    pub fn triangle_count(&self) -> usize {
        self.tris.len()
    }
}

#[inline]
fn slab(n: &Node, o: [f64; 3], inv: [f64; 3], t_max: f64) -> Option<f64> {
    let mut t0 = 0.0f64;
    let mut t1 = t_max;
    for k in 0..3 {
        let a = (n.min[k] - o[k]) * inv[k];
        let b = (n.max[k] - o[k]) * inv[k];
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        // NaN (0 * inf) leaves the bounds unchanged.
        if lo > t0 {
            t0 = lo;
        }
        if hi < t1 {
            t1 = hi;
        }
    }
    if t0 <= t1 {
        Some(t0)
    } else {
        None
    }
}

#[inline]
fn tri_hit(t: &Tri, o: [f64; 3], d: [f64; 3]) -> Option<f64> {
    let p = cross(d, t.e2);
    let det = dot(t.e1, p);
    if det.abs() < 1e-18 {
        return None;
    }
    let inv = 1.0 / det;
    let s = sub(o, t.v0);
    let u = dot(s, p) * inv;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = cross(s, t.e1);
    let v = dot(d, q) * inv;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let tt = dot(t.e2, q) * inv;
    if tt > 1e-9 {
        Some(tt)
    } else {
        None
    }
}

fn build_rec(boxes: &[([f64; 3], [f64; 3])], order: &mut [u32], start: usize, end: usize, nodes: &mut Vec<Node>) {
    let me = nodes.len();
    let mut mn = [f64::INFINITY; 3];
    let mut mx = [f64::NEG_INFINITY; 3];
    let mut cmn = [f64::INFINITY; 3];
    let mut cmx = [f64::NEG_INFINITY; 3];
    for &i in &order[start..end] {
        let (a, b) = boxes[i as usize];
        for k in 0..3 {
            mn[k] = mn[k].min(a[k]);
            mx[k] = mx[k].max(b[k]);
            let c = 0.5 * (a[k] + b[k]);
            cmn[k] = cmn[k].min(c);
            cmx[k] = cmx[k].max(c);
        }
    }
    nodes.push(Node { min: mn, max: mx, index: start as u32, count: (end - start) as u32 });
    let n = end - start;
    if n <= LEAF {
        return;
    }
    // Binned SAH over the centroid bounds.
    let mut best = (f64::INFINITY, 0usize, 0usize); // cost, axis, split bin
    for axis in 0..3 {
        let ext = cmx[axis] - cmn[axis];
        if ext <= 0.0 {
            continue;
        }
        let mut cnt = [0usize; BINS];
        let mut bmn = [[f64::INFINITY; 3]; BINS];
        let mut bmx = [[f64::NEG_INFINITY; 3]; BINS];
        for &i in &order[start..end] {
            let (a, b) = boxes[i as usize];
            let c = 0.5 * (a[axis] + b[axis]);
            let bi = (((c - cmn[axis]) / ext * BINS as f64) as usize).min(BINS - 1);
            cnt[bi] += 1;
            for k in 0..3 {
                bmn[bi][k] = bmn[bi][k].min(a[k]);
                bmx[bi][k] = bmx[bi][k].max(b[k]);
            }
        }
        // Sweep.
        let area = |a: [f64; 3], b: [f64; 3]| -> f64 {
            if a[0] > b[0] {
                return 0.0;
            }
            let e = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            e[0] * e[1] + e[1] * e[2] + e[2] * e[0]
        };
        let mut left_area = [0.0; BINS];
        let mut left_cnt = [0usize; BINS];
        let (mut amn, mut amx, mut ac) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3], 0usize);
        for b in 0..BINS {
            for k in 0..3 {
                amn[k] = amn[k].min(bmn[b][k]);
                amx[k] = amx[k].max(bmx[b][k]);
            }
            ac += cnt[b];
            left_area[b] = area(amn, amx);
            left_cnt[b] = ac;
        }
        let (mut amn, mut amx, mut ac) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3], 0usize);
        for b in (1..BINS).rev() {
            for k in 0..3 {
                amn[k] = amn[k].min(bmn[b][k]);
                amx[k] = amx[k].max(bmx[b][k]);
            }
            ac += cnt[b];
            let cost = left_area[b - 1] * left_cnt[b - 1] as f64 + area(amn, amx) * ac as f64;
            if left_cnt[b - 1] > 0 && ac > 0 && cost < best.0 {
                best = (cost, axis, b);
            }
        }
    }
    let mid = if best.0.is_finite() {
        let axis = best.1;
        let ext = cmx[axis] - cmn[axis];
        let split = best.2;
        let slice = &mut order[start..end];
        let mut i = 0;
        let mut j = slice.len();
        while i < j {
            let (a, b) = boxes[slice[i] as usize];
            let c = 0.5 * (a[axis] + b[axis]);
            let bi = (((c - cmn[axis]) / ext * BINS as f64) as usize).min(BINS - 1);
            if bi < split {
                i += 1;
            } else {
                j -= 1;
                slice.swap(i, j);
            }
        }
        start + i
    } else {
        // All centroids coincide: split in the middle.
        start + n / 2
    };
    if mid == start || mid == end {
        return;
    }
    nodes[me].count = 0;
    build_rec(boxes, order, start, mid, nodes);
    nodes[me].index = nodes.len() as u32;
    build_rec(boxes, order, mid, end, nodes);
}
