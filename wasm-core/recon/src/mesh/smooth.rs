//! Taubin lambda/mu smoothing: removes the voxel zigzag without the shrinkage
//! of plain Laplacian smoothing. Base-plane vertices keep their y, and the
//! remaining volume drift is undone by a scaling in x and z (which keeps
//! heights and the flat cap), so measured volume is not biased.

use crate::grid::Mesh;
use crate::measure::volume_mm3;
use glam::DVec3;

const LAMBDA: f64 = 0.5;
const MU: f64 = -0.53;

pub(super) fn taubin(mesh: &mut Mesh, on_cap: &[bool], iterations: usize) {
    if iterations == 0 || mesh.triangles.is_empty() {
        return;
    }
    let nv = mesh.positions.len();
    let (start, nbr) = neighbours(mesh);
    let v0 = volume_mm3(mesh);
    let mut p: Vec<DVec3> = mesh.positions.iter().map(|&q| DVec3::from(q.map(f64::from))).collect();
    let mut next = p.clone();
    for _ in 0..iterations {
        for factor in [LAMBDA, MU] {
            for i in 0..nv {
                let ns = &nbr[start[i]..start[i + 1]];
                if ns.is_empty() {
                    continue;
                }
                let mean = ns.iter().fold(DVec3::ZERO, |m, &j| m + p[j as usize]) * (1.0 / ns.len() as f64);
                let moved = p[i] + factor * (mean - p[i]);
                next[i] = if on_cap.get(i).copied().unwrap_or(false) {
                    DVec3::new(moved.x, p[i].y, moved.z) // stays in the base plane
                } else {
                    moved
                };
            }
            std::mem::swap(&mut p, &mut next);
            next.copy_from_slice(&p);
        }
    }
    for (q, r) in mesh.positions.iter_mut().zip(&p) {
        *q = r.as_vec3().to_array();
    }
    restore_volume(mesh, v0);
}

/// Scale x and z about the mean vertex axis so the volume is v0 again.
pub(super) fn restore_volume(mesh: &mut Mesh, v0: f64) {
    let v1 = volume_mm3(mesh);
    if !(v0 > 0.0 && v1 > 0.0) {
        return;
    }
    let s = (v0 / v1).sqrt();
    let n = mesh.positions.len() as f64;
    let (cx, cz) = mesh.positions.iter().fold((0.0, 0.0), |(x, z), p| (x + p[0] as f64, z + p[2] as f64));
    let (cx, cz) = (cx / n, cz / n);
    for p in &mut mesh.positions {
        p[0] = (cx + s * (p[0] as f64 - cx)) as f32;
        p[2] = (cz + s * (p[2] as f64 - cz)) as f32;
    }
}

/// Compressed vertex adjacency (unique neighbours through triangle edges).
fn neighbours(mesh: &Mesh) -> (Vec<usize>, Vec<u32>) {
    let nv = mesh.positions.len();
    let mut pairs: Vec<(u32, u32)> = Vec::with_capacity(mesh.triangles.len() * 6);
    for t in &mesh.triangles {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            if (a as usize) < nv && (b as usize) < nv {
                pairs.push((a, b));
                pairs.push((b, a));
            }
        }
    }
    pairs.sort_unstable();
    pairs.dedup();
    let mut start = vec![0usize; nv + 1];
    for &(a, _) in &pairs {
        start[a as usize + 1] += 1;
    }
    for i in 0..nv {
        start[i + 1] += start[i];
    }
    (start, pairs.into_iter().map(|(_, b)| b).collect())
}
