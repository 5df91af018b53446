//! Marching tetrahedra over the Freudenthal split of each cube (6 tetrahedra
//! around the main diagonal). The split is translation-invariant, so
//! neighbouring cubes share face diagonals and the surface is watertight and
//! manifold by construction; vertices are shared by edge.
//!
//! The grid is worked on in slabs between consecutive y layers. Below the
//! first layer sits either the base plane (a layer interpolated at exactly
//! y = base_y, whose inside part is emitted as the flat cap) or an outside pad;
//! x, z and the top are padded with outside nodes so the object may touch the
//! grid border and still come out closed.

use crate::grid::{Field, Mesh};
use crate::{ReconError, Result};
use glam::{DVec3, Vec3};

/// Keeps vertices off the edge ends so neighbouring edge vertices never
/// coincide (no zero-area triangles when a node value is exactly 0).
const END_GAP: f64 = 1e-3;

/// Where a working layer's values come from.
#[derive(Clone, Copy)]
enum Src {
    Pad,
    Real(usize),
    /// (1 - t) * layer j + t * layer j+1
    Lerp(usize, f64),
}

pub(super) struct Extracted {
    pub mesh: Mesh,
    /// Vertex lies in the base plane (cap or rim): smoothing must keep its y.
    pub on_cap: Vec<bool>,
}

pub(super) fn extract(field: &Field, base_y: f64) -> Result<Extracted> {
    let (nx, ny, nz, h) = (field.nx, field.ny, field.nz, field.spacing);
    if nx == 0 || ny == 0 || nz == 0 || field.data.len() != nx * ny * nz {
        return Err(ReconError::parameter(
            "field",
            format!("has {} values for a {nx} x {ny} x {nz} grid", field.data.len()),
        ));
    }
    if !(h.is_finite() && h > 0.0) || field.origin.iter().any(|o| !o.is_finite()) {
        return Err(ReconError::parameter("field", "needs a finite positive spacing and a finite origin"));
    }
    if !base_y.is_finite() {
        return Err(ReconError::parameter("base_y", "must be a finite height in mm"));
    }
    let y0 = field.origin[1];
    let ytop = y0 + h * (ny - 1) as f64;
    // Working layers bottom to top; `capped` when the first is the base plane.
    let mut layers: Vec<(f64, Src)> = Vec::with_capacity(ny + 2);
    let capped = base_y >= y0 - 1e-9 * h;
    if capped {
        if base_y > ytop + 1e-9 * h {
            return Err(empty());
        }
        let u = ((base_y - y0) / h).max(0.0);
        let j = (u.floor() as usize).min(ny - 1);
        let t = u - j as f64;
        let (first, src) = if t < 1e-9 || j + 1 >= ny {
            (j + 1, Src::Real(j))
        } else if t > 1.0 - 1e-9 {
            (j + 2, Src::Real(j + 1))
        } else {
            (j + 1, Src::Lerp(j, t))
        };
        layers.push((base_y, src));
        layers.extend((first..ny).map(|j| (y0 + h * j as f64, Src::Real(j))));
    } else {
        layers.push(((y0 - h).max(base_y), Src::Pad));
        layers.extend((0..ny).map(|j| (y0 + h * j as f64, Src::Real(j))));
    }
    layers.push((ytop + h, Src::Pad));

    let mut x = Extractor::new(field, capped);
    let mut below = x.layer_values(layers[0].1);
    if capped {
        x.cap(&below, layers[0].0);
    }
    for w in 0..layers.len() - 1 {
        let above = x.layer_values(layers[w + 1].1);
        x.slab(&below, &above, layers[w].0, layers[w + 1].0, w == 0 && capped);
        x.next_slab();
        below = above;
    }
    if x.mesh.triangles.is_empty() {
        return Err(empty());
    }
    Ok(Extracted { mesh: x.mesh, on_cap: x.on_cap })
}

fn empty() -> ReconError {
    ReconError::reconstruction(crate::messages::EMPTY_MODEL.plain())
}

/// Edge directions as (dx, dy, dz) bits; index = dx | dy << 1 | dz << 2.
const NONE: u32 = u32::MAX;

struct Extractor<'a> {
    f: &'a Field,
    /// Padded layer size: one outside node each side in x and z.
    nxp: usize,
    nzp: usize,
    mesh: Mesh,
    on_cap: Vec<bool>,
    /// Vertex ids for edges starting at a node, by direction bits 1..=7.
    /// Horizontal edges (no y bit) live in `bottom`/`top`, the others in `cross`.
    bottom: Vec<[u32; 3]>,
    top: Vec<[u32; 3]>,
    cross: Vec<[u32; 4]>,
    /// Base-layer nodes inside the solid become cap vertices.
    cap_nodes: Vec<u32>,
}

impl<'a> Extractor<'a> {
    fn new(f: &'a Field, capped: bool) -> Self {
        let (nxp, nzp) = (f.nx + 2, f.nz + 2);
        let n = nxp * nzp;
        Extractor {
            f,
            nxp,
            nzp,
            mesh: Mesh::default(),
            on_cap: Vec::new(),
            bottom: vec![[NONE; 3]; n],
            top: vec![[NONE; 3]; n],
            cross: vec![[NONE; 4]; n],
            cap_nodes: if capped { vec![NONE; n] } else { Vec::new() },
        }
    }

    /// Values of one padded layer; non-finite values count as outside.
    fn layer_values(&self, src: Src) -> Vec<f32> {
        let (f, nxp) = (self.f, self.nxp);
        let pad = -(f.spacing as f32);
        let mut v = vec![pad; nxp * self.nzp];
        let at = |j: usize, ix: usize, iz: usize| f.data[(iz * f.ny + j) * f.nx + ix];
        for iz in 0..f.nz {
            for ix in 0..f.nx {
                let val = match src {
                    Src::Pad => pad,
                    Src::Real(j) => at(j, ix, iz),
                    Src::Lerp(j, t) => ((1.0 - t) * at(j, ix, iz) as f64 + t * at(j + 1, ix, iz) as f64) as f32,
                };
                v[(iz + 1) * nxp + ix + 1] = if val.is_finite() { val } else { pad };
            }
        }
        v
    }

    fn pos(&self, n: usize, y: f64) -> DVec3 {
        let (ix, iz) = (n % self.nxp, n / self.nxp);
        let h = self.f.spacing;
        DVec3::new(self.f.origin[0] + h * (ix as f64 - 1.0), y, self.f.origin[2] + h * (iz as f64 - 1.0))
    }

    fn push(&mut self, p: DVec3, cap: bool) -> u32 {
        self.mesh.positions.push(p.as_vec3().to_array());
        self.on_cap.push(cap);
        (self.mesh.positions.len() - 1) as u32
    }

    /// Vertex on the edge from (n0, layer l0) to (n1, layer l1), values v0, v1
    /// of opposite inside/outside state. `d` is the direction bits, n0 the
    /// lower node. Created once and shared through the edge tables.
    #[allow(clippy::too_many_arguments)]
    fn edge_vertex(
        &mut self,
        n0: usize,
        l0: usize,
        d: usize,
        v: (f32, f32),
        y: (f64, f64),
        n1: usize,
        base: bool,
    ) -> u32 {
        let slot = if d & 2 == 0 {
            let table = if l0 == 0 { &self.bottom } else { &self.top };
            table[n0][horiz_slot(d)]
        } else {
            self.cross[n0][cross_slot(d)]
        };
        if slot != NONE {
            return slot;
        }
        let (a, b) = (v.0 as f64, v.1 as f64);
        let s = (a / (a - b)).clamp(END_GAP, 1.0 - END_GAP);
        let (p0, p1) = (self.pos(n0, y.0), self.pos(n1, y.1));
        let mut p = p0 + s * (p1 - p0);
        // Edges within the base layer stay exactly in the plane.
        let in_plane = base && d & 2 == 0 && l0 == 0;
        if in_plane {
            p.y = y.0;
        }
        let id = self.push(p, in_plane);
        if d & 2 == 0 {
            let k = horiz_slot(d);
            if l0 == 0 {
                self.bottom[n0][k] = id
            } else {
                self.top[n0][k] = id
            }
        } else {
            self.cross[n0][cross_slot(d)] = id;
        }
        id
    }

    fn node(&self, ix: usize, iz: usize, c: usize) -> usize {
        (iz + (c >> 2 & 1)) * self.nxp + ix + (c & 1)
    }

    /// Vertex between cube corners `a` and `b` (bit sets, one a subset of the other).
    #[allow(clippy::too_many_arguments)]
    fn corner_edge(
        &mut self,
        ix: usize,
        iz: usize,
        a: usize,
        b: usize,
        val: &[f32; 8],
        y: (f64, f64),
        base: bool,
    ) -> u32 {
        let (lo, hi) = if a & b == a { (a, b) } else { (b, a) };
        let ly = |c: usize| if c & 2 == 0 { y.0 } else { y.1 };
        let (n0, n1) = (self.node(ix, iz, lo), self.node(ix, iz, hi));
        self.edge_vertex(n0, lo >> 1 & 1, lo ^ hi, (val[lo], val[hi]), (ly(lo), ly(hi)), n1, base)
    }

    /// The iso-surface in the slab between layers at heights yb < yt.
    fn slab(&mut self, below: &[f32], above: &[f32], yb: f64, yt: f64, base: bool) {
        // The six chains 0 -> a -> a|b -> 7 over axis bits x=1, y=2, z=4, with
        // the sign of the permutation (= orientation of the tetrahedron).
        const TETS: [([usize; 4], bool); 6] = [
            ([0, 1, 3, 7], true),
            ([0, 2, 6, 7], true),
            ([0, 4, 5, 7], true),
            ([0, 1, 5, 7], false),
            ([0, 2, 3, 7], false),
            ([0, 4, 6, 7], false),
        ];
        for iz in 0..self.nzp - 1 {
            for ix in 0..self.nxp - 1 {
                let mut val = [0f32; 8];
                let mut inside = 0u8;
                for (c, v) in val.iter_mut().enumerate() {
                    let n = self.node(ix, iz, c);
                    *v = if c & 2 == 0 { below[n] } else { above[n] };
                    inside |= ((*v > 0.0) as u8) << c;
                }
                if inside == 0 || inside == 0xff {
                    continue;
                }
                for (corners, even) in TETS {
                    self.tet(ix, iz, corners, even, &val, (yb, yt), base);
                }
            }
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn tet(
        &mut self,
        ix: usize,
        iz: usize,
        mut c: [usize; 4],
        mut even: bool,
        val: &[f32; 8],
        y: (f64, f64),
        base: bool,
    ) {
        let ins = |c: usize| val[c] > 0.0;
        // Inside corners first; each swap flips the orientation.
        for i in 0..4 {
            for j in 0..3 - i {
                if !ins(c[j]) && ins(c[j + 1]) {
                    c.swap(j, j + 1);
                    even = !even;
                }
            }
        }
        let k = c.iter().filter(|&&q| ins(q)).count();
        let e = |s: &mut Self, a: usize, b: usize| s.corner_edge(ix, iz, c[a], c[b], val, y, base);
        let tris: Vec<[u32; 3]> = match k {
            1 => vec![[e(self, 0, 1), e(self, 0, 2), e(self, 0, 3)]],
            3 => vec![[e(self, 0, 3), e(self, 1, 3), e(self, 2, 3)]],
            2 => {
                let q = [e(self, 0, 2), e(self, 0, 3), e(self, 1, 3), e(self, 1, 2)];
                // Split the quad along its shorter diagonal.
                let d2 = |s: &Self, i: u32, j: u32| {
                    let (p, r) = (s.mesh.positions[i as usize], s.mesh.positions[j as usize]);
                    (Vec3::from(p) - Vec3::from(r)).as_dvec3().length_squared()
                };
                if d2(self, q[0], q[2]) <= d2(self, q[1], q[3]) {
                    vec![[q[0], q[1], q[2]], [q[0], q[2], q[3]]]
                } else {
                    vec![[q[0], q[1], q[3]], [q[1], q[2], q[3]]]
                }
            }
            _ => return,
        };
        for t in tris {
            self.mesh.triangles.push(if even { t } else { [t[0], t[2], t[1]] });
        }
    }

    /// The flat cap: the inside part of the base layer, facing -y. Each square
    /// is split along the x+z diagonal, as the bottom faces of the tetrahedra.
    fn cap(&mut self, vals: &[f32], base_y: f64) {
        for iz in 0..self.nzp - 1 {
            for ix in 0..self.nxp - 1 {
                let mut val = [0f32; 8];
                for c in [0, 1, 4, 5] {
                    val[c] = vals[self.node(ix, iz, c)];
                }
                if [0, 1, 4, 5].iter().all(|&c| val[c] <= 0.0) {
                    continue;
                }
                // Both counter-clockwise seen from below (normal -y).
                for tri in [[0, 1, 5], [0, 5, 4]] {
                    let mut poly: Vec<u32> = Vec::with_capacity(4);
                    for i in 0..3 {
                        let (p, q) = (tri[i], tri[(i + 1) % 3]);
                        if val[p] > 0.0 {
                            poly.push(self.cap_node(self.node(ix, iz, p), base_y));
                        }
                        if (val[p] > 0.0) != (val[q] > 0.0) {
                            poly.push(self.corner_edge(ix, iz, p, q, &val, (base_y, base_y), true));
                        }
                    }
                    for i in 1..poly.len().saturating_sub(1) {
                        self.mesh.triangles.push([poly[0], poly[i], poly[i + 1]]);
                    }
                }
            }
        }
    }

    fn cap_node(&mut self, n: usize, base_y: f64) -> u32 {
        if self.cap_nodes[n] == NONE {
            let p = self.pos(n, base_y);
            self.cap_nodes[n] = self.push(p, true);
        }
        self.cap_nodes[n]
    }

    fn next_slab(&mut self) {
        std::mem::swap(&mut self.bottom, &mut self.top);
        self.top.fill([NONE; 3]);
        self.cross.fill([NONE; 4]);
    }
}

fn horiz_slot(d: usize) -> usize {
    match d {
        1 => 0,
        4 => 1,
        _ => 2, // 5: x+z
    }
}

fn cross_slot(d: usize) -> usize {
    match d {
        2 => 0,
        3 => 1,
        6 => 2,
        _ => 3, // 7
    }
}
