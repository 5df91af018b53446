//! Connectivity checks and clean-up on indexed meshes.

use crate::grid::Mesh;
use std::collections::HashMap; // largest_component

/// Ok if every undirected edge is used by exactly two triangles, once in each
/// direction (closed, consistently oriented two-manifold edges), and no
/// triangle repeats an index. Err describes the first problems found.
pub fn check_closed(mesh: &Mesh) -> Result<(), String> {
    let nv = mesh.positions.len() as u32;
    // Sorted directed edges (a << 32 | b): cheaper than hashing a million.
    let mut directed: Vec<u64> = Vec::with_capacity(mesh.triangles.len() * 3);
    for (i, t) in mesh.triangles.iter().enumerate() {
        if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
            return Err(format!("triangle {i} repeats a vertex index {t:?}"));
        }
        if t.iter().any(|&v| v >= nv) {
            return Err(format!("triangle {i} indexes past the {nv} vertices"));
        }
        for k in 0..3 {
            directed.push((t[k] as u64) << 32 | t[(k + 1) % 3] as u64);
        }
    }
    directed.sort_unstable();
    let (mut boundary, mut doubled, mut flipped) = (0usize, 0usize, 0usize);
    for (i, &e) in directed.iter().enumerate() {
        let back = directed.binary_search(&((e & 0xffff_ffff) << 32 | e >> 32)).is_ok();
        let repeated = i > 0 && directed[i - 1] == e;
        if repeated {
            doubled += 1;
            flipped += !back as usize;
        } else if !back {
            boundary += 1;
        }
    }
    if boundary + doubled == 0 {
        return Ok(());
    }
    Err(format!(
        "{boundary} boundary edges, {doubled} directed edges used more than once ({flipped} of them with no opposite: inconsistent orientation)"
    ))
}

/// The connected part (through shared vertices) with the most triangles.
pub fn largest_component(mesh: &Mesh) -> Mesh {
    let nv = mesh.positions.len();
    let mut parent: Vec<u32> = (0..nv as u32).collect();
    fn find(p: &mut [u32], mut x: u32) -> u32 {
        while p[x as usize] != x {
            let up = p[p[x as usize] as usize];
            p[x as usize] = up; // path halving
            x = up;
        }
        x
    }
    let valid = |t: &[u32; 3]| t.iter().all(|&v| (v as usize) < nv);
    for t in mesh.triangles.iter().filter(|t| valid(t)) {
        let r0 = find(&mut parent, t[0]);
        for &v in &t[1..] {
            let r = find(&mut parent, v);
            if r != r0 {
                parent[r as usize] = r0;
            }
        }
    }
    let mut count: HashMap<u32, usize> = HashMap::new();
    for t in mesh.triangles.iter().filter(|t| valid(t)) {
        *count.entry(find(&mut parent, t[0])).or_insert(0) += 1;
    }
    // Ties go to the smallest root so the result is deterministic.
    let Some(best) = count.iter().max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0))).map(|(&r, _)| r) else {
        return Mesh::default();
    };
    let mut remap = vec![u32::MAX; nv];
    let mut out = Mesh::default();
    for t in mesh.triangles.iter().filter(|t| valid(t)) {
        if find(&mut parent, t[0]) != best {
            continue;
        }
        let mut nt = [0u32; 3];
        for (k, &v) in t.iter().enumerate() {
            if remap[v as usize] == u32::MAX {
                remap[v as usize] = out.positions.len() as u32;
                out.positions.push(mesh.positions[v as usize]);
            }
            nt[k] = remap[v as usize];
        }
        out.triangles.push(nt);
    }
    out
}
