//! Real limbs: an OpenLimbTT skin (open proximal end, oblique cut) closed
//! into a solid that stands on the turntable.
//!
//! [`prepare_limb`]: keep the largest connected part (the skin), scale, turn
//! z-up into y-up, find the long axis (principal axis of the area-weighted
//! surface), cut with a plane perpendicular to it `margin_mm` inside the
//! highest point of the open rim (so the plane crosses the closed tube all
//! round), triangulate the cut polygon(s) as a cap (ear clipping), and move
//! the result so the cap is y = 0, the limb points up (+y) and the cap's
//! area centroid is on the turntable axis (x = z = 0).
//!
//! Orientation: the STL's frame is first mapped (x, y, z) -> (x, z, -y)
//! (z up becomes y up, STL -y faces the camera in view 0), then tilted by
//! the smallest rotation taking the long axis to +y, then turned by
//! `yaw_deg` about +y (counter-clockwise seen from above).

use super::shapes::{cross, dot, normalize, sub};
use super::{MeshSolid, Solid};
use recon::error::{ReconError, Result};
use recon::grid::Mesh;
use std::collections::HashMap;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrepareOptions {
    /// Distance of the cap plane inside (distal of) the highest point of the
    /// open rim, measured along the long axis, mm.
    pub margin_mm: f64,
    /// Turn about the vertical after standing the limb up, degrees.
    pub yaw_deg: f64,
}

impl Default for PrepareOptions {
    fn default() -> Self {
        PrepareOptions { margin_mm: 5.0, yaw_deg: 0.0 }
    }
}

/// What [`prepare_limb_report`] did, for logs and truth files.
#[derive(Clone, Debug)]
pub struct Prepared {
    pub solid: Solid,
    /// Long axis in the y-up STL frame (unit, pointing to the distal tip).
    pub axis: [f64; 3],
    /// Length of the open rim along the axis (how oblique the cut is), mm.
    pub rim_span_mm: f64,
    /// Number of cap polygons (1 for a tube).
    pub cap_loops: usize,
    /// Triangles removed below the plane.
    pub removed_triangles: usize,
    /// Triangles of the input whose winding was flipped to agree with
    /// their neighbours.
    pub reoriented_triangles: usize,
    /// Vertices merged into a neighbour closer than 1% of the median edge.
    pub welded_vertices: usize,
    /// Small holes (other than the open end) closed with a fan.
    pub filled_holes: usize,
}

pub fn prepare_limb(mesh: &Mesh, scale: f64, options: &PrepareOptions) -> Result<Solid> {
    prepare_limb_report(mesh, scale, options).map(|p| p.solid)
}

pub fn prepare_limb_report(mesh: &Mesh, scale: f64, options: &PrepareOptions) -> Result<Prepared> {
    if !(scale.is_finite() && scale > 0.0) {
        return Err(ReconError::parameter("scale", "must be a number greater than zero"));
    }
    if !(options.margin_mm.is_finite() && options.margin_mm >= 0.0) {
        return Err(ReconError::parameter("margin", "must be zero or more millimetres"));
    }
    let skin = recon::mesh::largest_component(mesh);
    if skin.triangles.len() < 4 {
        return Err(ReconError::input("mesh", "has too few triangles to be a limb"));
    }
    let nv = skin.positions.len();
    for t in &skin.triangles {
        if t.iter().any(|&i| i as usize >= nv) {
            return Err(ReconError::input("mesh", "has a triangle with a vertex index out of range"));
        }
    }
    // Scale and turn z-up into y-up.
    let pos: Vec<[f64; 3]> =
        skin.positions.iter().map(|p| [p[0] as f64 * scale, p[2] as f64 * scale, -(p[1] as f64) * scale]).collect();
    // Weld near-coincident vertices (some OpenLimb virtual patients have
    // cracks of ~0.01 mm near the tip), then make the winding consistent.
    let (pos, welded_tris, welded) = weld(&pos, &skin.triangles);
    let (tris, reoriented) = orient_consistently(&welded_tris)?;
    // Fill every hole except the open proximal end (the longest boundary).
    let (pos, tris, filled) = fill_small_holes(pos, tris)?;
    let tris = &tris;

    // Area-weighted centroid and covariance of the surface.
    let mut area_sum = 0.0;
    let mut c = [0.0; 3];
    for t in tris {
        let (a, b, d) = (pos[t[0] as usize], pos[t[1] as usize], pos[t[2] as usize]);
        let ar = 0.5 * norm(cross(sub(b, a), sub(d, a)));
        area_sum += ar;
        for k in 0..3 {
            c[k] += ar * (a[k] + b[k] + d[k]) / 3.0;
        }
    }
    if !(area_sum > 0.0) {
        return Err(ReconError::input("mesh", "has no surface area"));
    }
    c.iter_mut().for_each(|v| *v /= area_sum);
    let mut cov = [[0.0; 3]; 3];
    for t in tris {
        let (a, b, d) = (pos[t[0] as usize], pos[t[1] as usize], pos[t[2] as usize]);
        let ar = 0.5 * norm(cross(sub(b, a), sub(d, a)));
        // Second moment of a triangle: A/12 * (s s^T + sum_i p_i p_i^T), s = sum_i p_i.
        let p = [sub(a, c), sub(b, c), sub(d, c)];
        for r in 0..3 {
            for q in 0..3 {
                let s: f64 = (0..3).map(|i| p[i][r]).sum::<f64>() * (0..3).map(|i| p[i][q]).sum::<f64>();
                let diag: f64 = (0..3).map(|i| p[i][r] * p[i][q]).sum();
                cov[r][q] += ar / 12.0 * (s + diag);
            }
        }
    }
    let mut axis = principal_axis(cov);

    // Open rim: edges used by one triangle only.
    let mut uses: HashMap<(u32, u32), u32> = HashMap::with_capacity(tris.len() * 3);
    for t in tris {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            *uses.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    let rim: Vec<u32> = uses.iter().filter(|(_, &n)| n == 1).map(|(e, _)| e.0).collect();
    if rim.is_empty() {
        return Err(ReconError::input("mesh", "has no open end to stand on (it is already closed)"));
    }
    let mut rc = [0.0; 3];
    for &i in &rim {
        for k in 0..3 {
            rc[k] += pos[i as usize][k] / rim.len() as f64;
        }
    }
    if dot(sub(c, rc), axis) < 0.0 {
        axis = [-axis[0], -axis[1], -axis[2]];
    }
    let s: Vec<f64> = pos.iter().map(|p| dot(sub(*p, c), axis)).collect();
    let (rmin, rmax) = rim
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &i| (lo.min(s[i as usize]), hi.max(s[i as usize])));
    let smax = s.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let mut plane = rmax + options.margin_mm;
    if plane >= smax {
        return Err(ReconError::parameter("margin", "puts the cap plane above the tip of the limb"));
    }
    // Keep every vertex clear of the plane so no edge lies in it.
    for _ in 0..100 {
        if s.iter().all(|&v| (v - plane).abs() > 1e-6) {
            break;
        }
        plane += 1e-5;
    }
    let dist: Vec<f64> = s.iter().map(|&v| v - plane).collect();

    // Clip, sharing each cut point between the two triangles of its edge.
    let mut out_pos: Vec<[f64; 3]> = pos.clone();
    let mut cut: HashMap<(u32, u32), u32> = HashMap::new();
    let mut cut_point = |i: u32, j: u32, out_pos: &mut Vec<[f64; 3]>| -> u32 {
        let key = (i.min(j), i.max(j));
        *cut.entry(key).or_insert_with(|| {
            let (a, b) = (key.0 as usize, key.1 as usize);
            let f = dist[a] / (dist[a] - dist[b]);
            let p = [
                pos[a][0] + f * (pos[b][0] - pos[a][0]),
                pos[a][1] + f * (pos[b][1] - pos[a][1]),
                pos[a][2] + f * (pos[b][2] - pos[a][2]),
            ];
            out_pos.push(p);
            (out_pos.len() - 1) as u32
        })
    };
    let mut out_tris: Vec<[u32; 3]> = Vec::with_capacity(tris.len());
    // Cap edges (start -> end), the reverse of the kept triangles' cut edges.
    let mut cap_next: HashMap<u32, u32> = HashMap::new();
    let mut removed = 0usize;
    let mut bad_cap = false;
    for t in tris {
        let inside = [dist[t[0] as usize] > 0.0, dist[t[1] as usize] > 0.0, dist[t[2] as usize] > 0.0];
        let n_in = inside.iter().filter(|&&b| b).count();
        match n_in {
            3 => out_tris.push(*t),
            0 => removed += 1,
            _ => {
                // Rotate so the odd one out is first.
                let lone_in = n_in == 1;
                let r = (0..3).find(|&k| inside[k] == lone_in).unwrap_or(0);
                let (a, b, d) = (t[r], t[(r + 1) % 3], t[(r + 2) % 3]);
                let pab = cut_point(a, b, &mut out_pos);
                let pda = cut_point(d, a, &mut out_pos);
                if lone_in {
                    out_tris.push([a, pab, pda]);
                    // Kept edge pab -> pda; cap runs pda -> pab.
                    bad_cap |= cap_next.insert(pda, pab).is_some();
                } else {
                    // a is outside, b and d inside: quad (pab, b, d, pda).
                    out_tris.push([pab, b, d]);
                    out_tris.push([pab, d, pda]);
                    // Kept edge pda -> pab; cap runs pab -> pda.
                    bad_cap |= cap_next.insert(pab, pda).is_some();
                }
            }
        }
    }
    if bad_cap || cap_next.is_empty() {
        return Err(ReconError::input("mesh", "could not be cut cleanly near its open end (the surface folds there)"));
    }
    // Chain the cap edges into loops.
    let mut loops: Vec<Vec<u32>> = Vec::new();
    let mut seen: HashMap<u32, ()> = HashMap::new();
    let mut starts: Vec<u32> = cap_next.keys().copied().collect();
    starts.sort_unstable();
    for &st in &starts {
        if seen.contains_key(&st) {
            continue;
        }
        let mut lp = vec![st];
        seen.insert(st, ());
        let mut cur = st;
        loop {
            let Some(&nx) = cap_next.get(&cur) else {
                return Err(ReconError::input(
                    "mesh",
                    "has a cut outline that does not close (the skin has a hole near its open end)",
                ));
            };
            if nx == st {
                break;
            }
            if seen.insert(nx, ()).is_some() {
                return Err(ReconError::input("mesh", "has a cut outline that crosses itself"));
            }
            lp.push(nx);
            cur = nx;
        }
        loops.push(lp);
    }
    // Plane basis with eu x ev = -axis (the cap's outward normal).
    let helper = if axis[0].abs() < 0.9 { [1.0, 0.0, 0.0] } else { [0.0, 1.0, 0.0] };
    let down = [-axis[0], -axis[1], -axis[2]];
    let eu = normalize(cross(helper, down));
    let ev = cross(down, eu);
    let mut cap_area = 0.0;
    let mut cap_c = [0.0; 3];
    for lp in &loops {
        let pts: Vec<[f64; 2]> = lp
            .iter()
            .map(|&i| {
                let p = out_pos[i as usize];
                [dot(p, eu), dot(p, ev)]
            })
            .collect();
        let ears = ear_clip(&pts).ok_or_else(|| {
            ReconError::input("mesh", "has a cut outline that winds the wrong way (a hole in the cap)")
        })?;
        for [i, j, k] in ears {
            let (a, b, d) = (lp[i], lp[j], lp[k]);
            out_tris.push([a, b, d]);
            let (pa, pb, pd) = (out_pos[a as usize], out_pos[b as usize], out_pos[d as usize]);
            let ar = 0.5 * norm(cross(sub(pb, pa), sub(pd, pa)));
            cap_area += ar;
            for q in 0..3 {
                cap_c[q] += ar * (pa[q] + pb[q] + pd[q]) / 3.0;
            }
        }
    }
    if !(cap_area > 0.0) {
        return Err(ReconError::input("mesh", "has an empty cut outline"));
    }
    cap_c.iter_mut().for_each(|v| *v /= cap_area);

    // Rotation taking axis to +y (Rodrigues, smallest angle), then yaw.
    let rot = rotation_to_y(axis);
    let (sy, cy) = options.yaw_deg.to_radians().sin_cos();
    let transform = |p: [f64; 3]| -> [f64; 3] {
        let q = sub(p, cap_c);
        let r = [dot(rot[0], q), dot(rot[1], q), dot(rot[2], q)];
        [r[0] * cy + r[2] * sy, r[1], -r[0] * sy + r[2] * cy]
    };
    // Compact: keep only vertices used by triangles.
    let mut remap = vec![u32::MAX; out_pos.len()];
    let mut positions: Vec<[f32; 3]> = Vec::new();
    let cut_start = pos.len();
    for t in out_tris.iter_mut() {
        for v in t.iter_mut() {
            let i = *v as usize;
            if remap[i] == u32::MAX {
                let mut p = transform(out_pos[i]);
                if i >= cut_start {
                    p[1] = 0.0;
                }
                remap[i] = positions.len() as u32;
                positions.push([p[0] as f32, p[1] as f32, p[2] as f32]);
            }
            *v = remap[i];
        }
    }
    let mut solid_mesh = Mesh { positions, triangles: out_tris };
    if recon::measure::volume_mm3(&solid_mesh) < 0.0 {
        // The whole skin was wound inwards: turn it outwards.
        for t in solid_mesh.triangles.iter_mut() {
            t.swap(1, 2);
        }
    }
    recon::mesh::check_closed(&solid_mesh)
        .map_err(|why| ReconError::input("mesh", format!("is not closed after capping ({why})")))?;
    Ok(Prepared {
        solid: Solid::Mesh(MeshSolid::new(solid_mesh)),
        axis,
        rim_span_mm: rmax - rmin,
        cap_loops: loops.len(),
        removed_triangles: removed,
        reoriented_triangles: reoriented,
        welded_vertices: welded,
        filled_holes: filled,
    })
}

/// Merge vertices closer than 1% of the median edge length; drop triangles
/// that collapse. Returns (positions, triangles, number merged).
fn weld(pos: &[[f64; 3]], tris: &[[u32; 3]]) -> (Vec<[f64; 3]>, Vec<[u32; 3]>, usize) {
    let mut edges: Vec<f64> =
        tris.iter().filter_map(|t| Some(norm(sub(*pos.get(t[0] as usize)?, *pos.get(t[1] as usize)?)))).collect();
    if edges.is_empty() {
        return (pos.to_vec(), tris.to_vec(), 0);
    }
    let mid = edges.len() / 2;
    edges.select_nth_unstable_by(mid, f64::total_cmp);
    let tol = 0.01 * edges[mid];
    if !(tol > 0.0) {
        return (pos.to_vec(), tris.to_vec(), 0);
    }
    let cell = |p: [f64; 3]| [(p[0] / tol).floor() as i64, (p[1] / tol).floor() as i64, (p[2] / tol).floor() as i64];
    let mut grid: HashMap<[i64; 3], Vec<u32>> = HashMap::with_capacity(pos.len());
    let mut remap = vec![0u32; pos.len()];
    let mut out: Vec<[f64; 3]> = Vec::with_capacity(pos.len());
    let mut merged = 0;
    for (i, &p) in pos.iter().enumerate() {
        let c = cell(p);
        let mut found = None;
        'search: for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    if let Some(list) = grid.get(&[c[0] + dx, c[1] + dy, c[2] + dz]) {
                        for &j in list {
                            if norm(sub(out[j as usize], p)) <= tol {
                                found = Some(j);
                                break 'search;
                            }
                        }
                    }
                }
            }
        }
        remap[i] = match found {
            Some(j) => {
                merged += 1;
                j
            }
            None => {
                out.push(p);
                let j = (out.len() - 1) as u32;
                grid.entry(c).or_default().push(j);
                j
            }
        };
    }
    let t2: Vec<[u32; 3]> = tris
        .iter()
        .filter_map(|t| {
            let r = [*remap.get(t[0] as usize)?, *remap.get(t[1] as usize)?, *remap.get(t[2] as usize)?];
            (r[0] != r[1] && r[1] != r[2] && r[2] != r[0]).then_some(r)
        })
        .collect();
    (out, t2, merged)
}

/// Positions, triangles and the number of holes filled.
type FilledMesh = (Vec<[f64; 3]>, Vec<[u32; 3]>, usize);

/// Close every boundary except the longest (the open end): simple loops
/// get a fan around their centroid; tangled ones (a vertex with several open
/// edges) first lose the triangles around them, up to a few rings.
/// Returns (positions, triangles, holes filled).
fn fill_small_holes(mut pos: Vec<[f64; 3]>, mut tris: Vec<[u32; 3]>) -> Result<FilledMesh> {
    let mut filled = 0;
    for _round in 0..8 {
        let mut uses: HashMap<(u32, u32), u32> = HashMap::with_capacity(tris.len() * 3);
        for t in &tris {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                *uses.entry((a.min(b), a.max(b))).or_insert(0) += 1;
            }
        }
        // Directed open edges (as the surface runs them).
        let open: Vec<(u32, u32)> = tris
            .iter()
            .flat_map(|t| (0..3).map(move |k| (t[k], t[(k + 1) % 3])))
            .filter(|(a, b)| uses.get(&((*a).min(*b), (*a).max(*b))) == Some(&1))
            .collect();
        if open.is_empty() {
            return Err(ReconError::input("mesh", "has no open end to stand on (it is already closed)"));
        }
        // Boundary components (union-find over open edges).
        let mut parent: HashMap<u32, u32> = HashMap::new();
        fn find(p: &mut HashMap<u32, u32>, x: u32) -> u32 {
            let mut r = x;
            while let Some(&q) = p.get(&r) {
                if q == r {
                    break;
                }
                r = q;
            }
            p.insert(x, r);
            r
        }
        for &(a, b) in &open {
            parent.entry(a).or_insert(a);
            parent.entry(b).or_insert(b);
            let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
            if ra != rb {
                parent.insert(ra, rb);
            }
        }
        let mut comps: HashMap<u32, Vec<(u32, u32)>> = HashMap::new();
        for &(a, b) in &open {
            let r = find(&mut parent, a);
            comps.entry(r).or_default().push((a, b));
        }
        let length = |es: &Vec<(u32, u32)>| -> f64 {
            es.iter().map(|&(a, b)| norm(sub(pos[a as usize], pos[b as usize]))).sum()
        };
        let mut keys: Vec<u32> = comps.keys().copied().collect();
        keys.sort_unstable();
        let Some(&rim) = keys.iter().max_by(|&&a, &&b| length(&comps[&a]).total_cmp(&length(&comps[&b]))) else {
            break;
        };
        if keys.len() == 1 {
            return Ok((pos, tris, filled));
        }
        let mut remove: HashMap<u32, ()> = HashMap::new();
        let mut new_tris = Vec::new();
        for k in keys.iter().filter(|&&k| k != rim) {
            let es = &comps[k];
            let mut next: HashMap<u32, u32> = HashMap::new();
            let simple = es.iter().all(|&(a, b)| next.insert(a, b).is_none());
            // One loop through every vertex of the component?
            let is_loop = simple && {
                let st = es[0].0;
                let mut cur = st;
                let mut n = 0;
                loop {
                    match next.get(&cur) {
                        Some(&nx) => {
                            cur = nx;
                            n += 1;
                        }
                        None => break false,
                    }
                    if cur == st {
                        break n == es.len();
                    }
                    if n > es.len() {
                        break false;
                    }
                }
            };
            if is_loop {
                let mut c = [0.0; 3];
                for &(a, _) in es {
                    for q in 0..3 {
                        c[q] += pos[a as usize][q] / es.len() as f64;
                    }
                }
                pos.push(c);
                let ci = (pos.len() - 1) as u32;
                for &(a, b) in es {
                    // The surface runs a -> b along the hole; the patch runs b -> a.
                    new_tris.push([b, a, ci]);
                }
                filled += 1;
            } else {
                for &(a, b) in es {
                    remove.insert(a, ());
                    remove.insert(b, ());
                }
            }
        }
        if !remove.is_empty() {
            tris.retain(|t| !t.iter().any(|v| remove.contains_key(v)));
        }
        tris.extend(new_tris);
    }
    Err(ReconError::input("mesh", "has holes that could not be closed (besides its open end)"))
}

fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

/// Rows of the rotation matrix taking unit `a` to +y by the smallest angle.
fn rotation_to_y(a: [f64; 3]) -> [[f64; 3]; 3] {
    let y = [0.0, 1.0, 0.0];
    let v = cross(a, y);
    let c = dot(a, y);
    if c < -0.999_999 {
        return [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]];
    }
    let k = 1.0 / (1.0 + c);
    let vx = [[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]];
    let mut r = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let vv: f64 = (0..3).map(|m| vx[i][m] * vx[m][j]).sum();
            r[i][j] = if i == j { 1.0 } else { 0.0 } + vx[i][j] + k * vv;
        }
    }
    r
}

/// Eigenvector of the largest eigenvalue of a symmetric 3x3 (Jacobi).
fn principal_axis(m: [[f64; 3]; 3]) -> [f64; 3] {
    let mut a = m;
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _ in 0..50 {
        for (p, q) in [(0usize, 1usize), (0, 2), (1, 2)] {
            if a[p][q].abs() < 1e-300 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let sign = if theta >= 0.0 { 1.0 } else { -1.0 };
            let t = sign / (theta.abs() + (theta * theta + 1.0).sqrt());
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            for k in 0..3 {
                let (akp, akq) = (a[k][p], a[k][q]);
                a[k][p] = c * akp - s * akq;
                a[k][q] = s * akp + c * akq;
            }
            for k in 0..3 {
                let (apk, aqk) = (a[p][k], a[q][k]);
                a[p][k] = c * apk - s * aqk;
                a[q][k] = s * apk + c * aqk;
            }
            for k in 0..3 {
                let (vkp, vkq) = (v[k][p], v[k][q]);
                v[k][p] = c * vkp - s * vkq;
                v[k][q] = s * vkp + c * vkq;
            }
        }
    }
    let i = (0..3).max_by(|&x, &y| a[x][x].total_cmp(&a[y][y])).unwrap_or(0);
    normalize([v[0][i], v[1][i], v[2][i]])
}

/// Ear clipping of a simple polygon that must wind counter-clockwise.
/// Returns index triples (counter-clockwise), or None if it winds clockwise.
fn ear_clip(p: &[[f64; 2]]) -> Option<Vec<[usize; 3]>> {
    let n = p.len();
    if n < 3 {
        return Some(Vec::new());
    }
    let area2: f64 = (0..n)
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % n]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum();
    if area2 <= 0.0 {
        return None;
    }
    let orient = |a: [f64; 2], b: [f64; 2], c: [f64; 2]| (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    let mut idx: Vec<usize> = (0..n).collect();
    let mut out = Vec::with_capacity(n - 2);
    let mut guard = 0usize;
    let mut i = 0usize;
    while idx.len() > 3 {
        let m = idx.len();
        let (ia, ib, ic) = (idx[(i + m - 1) % m], idx[i % m], idx[(i + 1) % m]);
        let (a, b, c) = (p[ia], p[ib], p[ic]);
        let mut ear = orient(a, b, c) > 0.0;
        if ear {
            for &j in &idx {
                if j == ia || j == ib || j == ic {
                    continue;
                }
                let q = p[j];
                if orient(a, b, q) >= 0.0 && orient(b, c, q) >= 0.0 && orient(c, a, q) >= 0.0 {
                    ear = false;
                    break;
                }
            }
        }
        if ear || guard > 2 * m {
            // After a full fruitless sweep (degenerate input) clip anyway.
            out.push([ia, ib, ic]);
            idx.remove(i % m);
            guard = 0;
            i = i.saturating_sub(1);
        } else {
            i = (i + 1) % m;
            guard += 1;
        }
    }
    out.push([idx[0], idx[1], idx[2]]);
    Some(out)
}

/// Flip triangles so that every manifold edge is traversed once in each
/// direction (breadth-first from the first triangle of each connected
/// patch). Errors on edges shared by more than two triangles.
fn orient_consistently(tris: &[[u32; 3]]) -> Result<(Vec<[u32; 3]>, usize)> {
    let mut edge_tris: HashMap<(u32, u32), Vec<usize>> = HashMap::with_capacity(tris.len() * 3);
    for (f, t) in tris.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            edge_tris.entry((a.min(b), a.max(b))).or_default().push(f);
        }
    }
    if edge_tris.values().any(|v| v.len() > 2) {
        return Err(ReconError::input("mesh", "has edges shared by more than two triangles (not a surface)"));
    }
    let has_dir = |t: &[u32; 3], a: u32, b: u32| (0..3).any(|k| t[k] == a && t[(k + 1) % 3] == b);
    let mut out = tris.to_vec();
    let mut done = vec![false; tris.len()];
    let mut flipped = 0usize;
    let mut queue = std::collections::VecDeque::new();
    for seed in 0..tris.len() {
        if done[seed] {
            continue;
        }
        done[seed] = true;
        queue.push_back(seed);
        while let Some(f) = queue.pop_front() {
            let t = out[f];
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                let Some(nb) = edge_tris.get(&(a.min(b), a.max(b))) else { continue };
                for &g in nb {
                    if g == f || done[g] {
                        continue;
                    }
                    // A consistent neighbour runs the shared edge b -> a.
                    if has_dir(&out[g], a, b) {
                        out[g].swap(1, 2);
                        flipped += 1;
                    }
                    done[g] = true;
                    queue.push_back(g);
                }
            }
        }
    }
    Ok((out, flipped))
}
