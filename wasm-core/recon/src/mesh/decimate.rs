//! Quadric-error edge collapse (Garland-Heckbert). Marching tetrahedra makes
//! about three times the triangles of marching cubes, many of them slivers;
//! collapsing edges whose removal moves the surface by less than a small
//! fraction of a voxel brings the count down without measurable change.
//! Collapses keep the mesh a closed manifold (link condition, no normal
//! flips), and base-plane vertices only merge with each other, in the plane.

use crate::grid::Mesh;
use glam::{DMat3, DVec3};

/// Area-weighted plane quadric: the sum of w (n.p + d)^2 over planes, as
/// p.(A p) + 2 b.p + c with A = sum w n n^T, b = sum w d n, c = sum w d^2.
#[derive(Clone, Copy)]
struct Quadric {
    a: DMat3,
    b: DVec3,
    c: f64,
    w: f64,
}

impl Default for Quadric {
    fn default() -> Self {
        Quadric { a: DMat3::ZERO, b: DVec3::ZERO, c: 0.0, w: 0.0 }
    }
}

impl Quadric {
    fn plane(n: DVec3, d: f64, w: f64) -> Self {
        let nnt = DMat3::from_cols(n * n.x, n * n.y, n * n.z);
        Quadric { a: nnt * w, b: n * d * w, c: d * d * w, w }
    }
    fn add(&self, o: &Quadric) -> Quadric {
        Quadric { a: self.a + o.a, b: self.b + o.b, c: self.c + o.c, w: self.w + o.w }
    }
    /// Mean squared distance to the planes, per unit weight: p.(A p) +
    /// 2 b.p + c, expanded term by term rather than written with glam's
    /// products. The cost is compared with thresholds, so the order of the
    /// sum decides ties: `p.dot(a * p)` rounds differently, and on a test
    /// limb it kept 16 more of 150 000 triangles.
    fn eval(&self, p: DVec3) -> f64 {
        let (m, q) = (&self.a, &self.b);
        let (x, y, z) = (p.x, p.y, p.z);
        let e = m.x_axis.x * x * x
            + 2.0 * m.y_axis.x * x * y
            + 2.0 * m.z_axis.x * x * z
            + 2.0 * q.x * x
            + m.y_axis.y * y * y
            + 2.0 * m.z_axis.y * y * z
            + 2.0 * q.y * y
            + m.z_axis.z * z * z
            + 2.0 * q.z * z
            + self.c;
        e.max(0.0) / self.w.max(1e-300)
    }
    /// The minimiser (A p = -b), if the system is well conditioned.
    fn optimum(&self) -> Option<DVec3> {
        let det = self.a.determinant();
        let scale = (self.a.x_axis.x + self.a.y_axis.y + self.a.z_axis.z).powi(3);
        if det.abs() <= 1e-6 * scale || det.is_nan() {
            return None;
        }
        Some(self.a.inverse() * -self.b)
    }
}

/// Twice the area vector of triangle (a, b, c): its normal by the right-hand rule.
fn area_normal(a: DVec3, b: DVec3, c: DVec3) -> DVec3 {
    (b - a).cross(c - a)
}

struct State {
    p: Vec<DVec3>,
    tris: Vec<[u32; 3]>,
    alive: Vec<bool>,
    vt: Vec<Vec<u32>>,
    q: Vec<Quadric>,
    cap: Vec<bool>,
    base_y: f64,
    max_len2: f64,
    na: Vec<u32>,
    nb: Vec<u32>,
    /// Per-vertex stamps: set membership without sorting.
    mark: Vec<u32>,
    stamp: u32,
}

/// Surface movement allowed, in voxels (RMS distance to the merged planes).
const TOL: f64 = 0.02;
/// Longest edge a collapse may create, in voxels.
const MAX_EDGE: f64 = 1.5;
const MAX_VALENCE: usize = 10;

/// Collapse edges while the surface moves by less than TOL voxels.
/// Returns None if nothing could be done safely.
pub(super) fn decimate(mesh: &Mesh, on_cap: &[bool], base_y: f64, spacing: f64) -> Option<(Mesh, Vec<bool>)> {
    let nv = mesh.positions.len();
    let mut s = State {
        p: mesh.positions.iter().map(|&q| DVec3::from(q.map(f64::from))).collect(),
        tris: mesh.triangles.clone(),
        alive: vec![true; mesh.triangles.len()],
        vt: vec![Vec::new(); nv],
        q: vec![Quadric::default(); nv],
        cap: (0..nv).map(|i| on_cap.get(i).copied().unwrap_or(false)).collect(),
        base_y,
        max_len2: (MAX_EDGE * spacing).powi(2),
        na: Vec::new(),
        nb: Vec::new(),
        mark: vec![0; nv],
        stamp: 0,
    };
    for (i, t) in s.tris.iter().enumerate() {
        let [a, b, c] = t.map(|v| s.p[v as usize]);
        let n = area_normal(a, b, c);
        let len = n.length();
        if len == 0.0 {
            continue;
        }
        let u = n / len;
        let pq = Quadric::plane(u, -u.dot(a), 0.5 * len);
        for &v in t {
            s.q[v as usize] = s.q[v as usize].add(&pq);
            s.vt[v as usize].push(i as u32);
        }
    }
    let tol2 = (TOL * spacing).powi(2);
    // Sweeps with a rising threshold instead of a global priority queue: the
    // cheapest collapses still go first, at a fraction of the cost.
    let mut collapsed = 0usize;
    for thr in [tol2 / 4.0, tol2] {
        for t in 0..s.tris.len() {
            for k in 0..3 {
                if !s.alive[t] {
                    break;
                }
                let (a, b) = (s.tris[t][k], s.tris[t][(k + 1) % 3]);
                if a > b {
                    continue; // each edge once (its other triangle has it as a < b)
                }
                let Some((cost, p)) = candidate(&s, a, b) else { continue };
                if cost <= thr && collapse(&mut s, a, b, p) {
                    collapsed += 1;
                }
            }
        }
    }
    if collapsed == 0 {
        return None;
    }
    // Compact.
    let mut remap = vec![u32::MAX; nv];
    let mut out = Mesh::default();
    let mut cap = Vec::new();
    for (t, _) in s.tris.iter().zip(&s.alive).filter(|(_, &a)| a) {
        let mut nt = [0u32; 3];
        for (k, &v) in t.iter().enumerate() {
            if remap[v as usize] == u32::MAX {
                remap[v as usize] = out.positions.len() as u32;
                out.positions.push(s.p[v as usize].as_vec3().to_array());
                cap.push(s.cap[v as usize]);
            }
            nt[k] = remap[v as usize];
        }
        out.triangles.push(nt);
    }
    Some((out, cap))
}

/// Cost and position of collapsing edge (a, b) into a.
fn candidate(s: &State, a: u32, b: u32) -> Option<(f64, DVec3)> {
    let (ca, cb) = (s.cap[a as usize], s.cap[b as usize]);
    if ca != cb {
        return None; // keeps the rim and cap exactly in the base plane
    }
    let q = s.q[a as usize].add(&s.q[b as usize]);
    let (pa, pb) = (s.p[a as usize], s.p[b as usize]);
    let mid = (pa + pb) / 2.0;
    let el2 = pa.distance_squared(pb);
    let mut best: Option<(f64, DVec3)> = None;
    let mut consider = |mut p: DVec3| {
        // Cap vertices stay in the base plane; nothing goes below it.
        if ca || p.y < s.base_y {
            p.y = s.base_y;
        }
        let c = q.eval(p);
        if best.is_none_or(|(bc, _)| c < bc) {
            best = Some((c, p));
        }
    };
    if let Some(o) = q.optimum() {
        // A far-away optimum means a badly conditioned quadric.
        if o.distance_squared(mid) <= el2 {
            consider(o);
        }
    }
    consider(pa);
    consider(pb);
    consider(mid);
    best
}

/// The distinct neighbours of v, each stamped with a fresh stamp (returned).
fn neighbours(s: &mut State, v: u32, n: &mut Vec<u32>) -> u32 {
    s.stamp += 1;
    let st = s.stamp;
    n.clear();
    for &t in &s.vt[v as usize] {
        if !s.alive[t as usize] {
            continue;
        }
        for w in s.tris[t as usize] {
            if w != v && s.mark[w as usize] != st {
                s.mark[w as usize] = st;
                n.push(w);
            }
        }
    }
    st
}

fn collapse(s: &mut State, a: u32, b: u32, p: DVec3) -> bool {
    let (mut na, mut nb) = (std::mem::take(&mut s.na), std::mem::take(&mut s.nb));
    let sa = neighbours(s, a, &mut na);
    let sb = neighbours(s, b, &mut nb);
    // b is never its own neighbour, so its stamp still tells whether it neighbours a;
    // vertices neighbouring both now carry b's stamp.
    let linked = s.mark[b as usize] == sa;
    let common = na.iter().filter(|&&w| s.mark[w as usize] == sb).count();
    let ok = linked && collapse_ok(s, a, b, p, &na, &nb, common);
    (s.na, s.nb) = (na, nb);
    if !ok {
        return false;
    }
    apply(s, a, b, p);
    true
}

#[allow(clippy::too_many_arguments)]
fn collapse_ok(s: &State, a: u32, b: u32, p: DVec3, na: &[u32], nb: &[u32], common: usize) -> bool {
    // Link condition: a and b share exactly the two vertices opposite the edge.
    if common != 2 || na.len() < 4 || nb.len() < 4 {
        return false;
    }
    // Bounded valence and edge length keep triangles compact, so sections
    // and widths stay as fine as the voxel grid (and the work per step small).
    if na.len() + nb.len() - 4 > MAX_VALENCE {
        return false;
    }
    let far = |w: &u32| *w != a && *w != b && s.p[*w as usize].distance_squared(p) > s.max_len2;
    if na.iter().chain(nb.iter()).any(far) {
        return false;
    }
    // No triangle may flip or collapse.
    for &v in &[a, b] {
        for &t in &s.vt[v as usize] {
            let tri = s.tris[t as usize];
            if !s.alive[t as usize] || (tri.contains(&a) && tri.contains(&b)) {
                continue;
            }
            let old = tri.map(|w| s.p[w as usize]);
            let new = tri.map(|w| if w == v { p } else { s.p[w as usize] });
            let n0 = area_normal(old[0], old[1], old[2]);
            let n1 = area_normal(new[0], new[1], new[2]);
            if n0.dot(n1) <= 0.3 * n0.length() * n1.length() {
                return false;
            }
        }
    }
    true
}

fn apply(s: &mut State, a: u32, b: u32, p: DVec3) {
    let moved = std::mem::take(&mut s.vt[b as usize]);
    for t in moved {
        let tu = t as usize;
        if !s.alive[tu] {
            continue;
        }
        if s.tris[tu].contains(&a) {
            s.alive[tu] = false;
        } else {
            for w in s.tris[tu].iter_mut() {
                if *w == b {
                    *w = a;
                }
            }
            s.vt[a as usize].push(t);
        }
    }
    s.vt[a as usize].retain(|&t| s.alive[t as usize]);
    s.p[a as usize] = p;
    s.q[a as usize] = s.q[a as usize].add(&s.q[b as usize]);
}
