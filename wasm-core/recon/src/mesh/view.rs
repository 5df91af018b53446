//! A lighter copy of a mesh for drawing (the thesis method's near-binary
//! field meshes to millions of triangles): vertices merged on a grid of
//! cubic cells (vertex clustering), the cell grown until the count fits.
//! Only for the 3D view; the STL and every measurement keep the full mesh.

use crate::grid::Mesh;
use glam::Vec3;
use std::borrow::Cow;
use std::collections::HashMap;

/// `mesh` itself when it has at most `max_triangles`, else its vertices
/// merged per grid cell (at their mean) and the triangles that collapsed
/// or repeat dropped, the cell grown by steps until at most `max_triangles`
/// remain.
pub fn for_view(mesh: &Mesh, max_triangles: usize) -> Cow<'_, Mesh> {
    let n = mesh.triangles.len();
    if n <= max_triangles || mesh.positions.is_empty() {
        return Cow::Borrowed(mesh);
    }
    let (lo, hi) = mesh.positions.iter().fold(([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]), |(lo, hi), p| {
        (std::array::from_fn(|k| lo[k].min(p[k])), std::array::from_fn(|k| hi[k].max(p[k])))
    });
    // Mean edge length: the cell starts at the size where the count
    // roughly fits (triangles scale with the inverse square of the cell).
    let edge = mesh
        .triangles
        .iter()
        .step_by((n / 4096).max(1))
        .map(|t| dist(mesh.positions[t[0] as usize], mesh.positions[t[1] as usize]))
        .sum::<f64>()
        / n.div_ceil((n / 4096).max(1)) as f64;
    let extent = (0..3).map(|k| (hi[k] - lo[k]) as f64).fold(0.0, f64::max).max(1e-6);
    let mut cell = (edge * (n as f64 / max_triangles as f64).sqrt() * 1.2).max(extent / 4096.0);
    loop {
        let out = cluster(mesh, lo, cell);
        if out.triangles.len() <= max_triangles || cell > extent {
            return Cow::Owned(out);
        }
        cell *= 1.25;
    }
}

fn dist(a: [f32; 3], b: [f32; 3]) -> f64 {
    (Vec3::from(a) - Vec3::from(b)).as_dvec3().length()
}

fn cluster(mesh: &Mesh, lo: [f32; 3], cell: f64) -> Mesh {
    let mut ids: HashMap<[i32; 3], u32> = HashMap::new();
    let mut sums: Vec<[f64; 4]> = Vec::new();
    let remap: Vec<u32> = mesh
        .positions
        .iter()
        .map(|p| {
            let key: [i32; 3] = std::array::from_fn(|k| ((p[k] - lo[k]) as f64 / cell) as i32);
            let id = *ids.entry(key).or_insert_with(|| {
                sums.push([0.0; 4]);
                (sums.len() - 1) as u32
            });
            let s = &mut sums[id as usize];
            for k in 0..3 {
                s[k] += p[k] as f64;
            }
            s[3] += 1.0;
            id
        })
        .collect();
    let positions = sums.iter().map(|s| std::array::from_fn(|k| (s[k] / s[3]) as f32)).collect();
    let mut seen = std::collections::HashSet::new();
    let mut triangles = Vec::new();
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| remap[i as usize]);
        if a == b || b == c || a == c {
            continue;
        }
        // The same three cells in the same turn once (opposite turns are two sides of a sheet: kept).
        let r = if a < b && a < c {
            [a, b, c]
        } else if b < c {
            [b, c, a]
        } else {
            [c, a, b]
        };
        if seen.insert(r) {
            triangles.push([a, b, c]);
        }
    }
    Mesh { positions, triangles }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A closed, finely tessellated sphere (a UV sphere) of radius 50.
    fn sphere(rings: usize) -> Mesh {
        let segs = 2 * rings;
        let mut positions = vec![[0.0, 50.0, 0.0], [0.0, -50.0, 0.0]];
        for i in 1..rings {
            let th = std::f32::consts::PI * i as f32 / rings as f32;
            for j in 0..segs {
                let ph = 2.0 * std::f32::consts::PI * j as f32 / segs as f32;
                positions.push([50.0 * th.sin() * ph.cos(), 50.0 * th.cos(), 50.0 * th.sin() * ph.sin()]);
            }
        }
        let v = |i: usize, j: usize| (2 + (i - 1) * segs + j % segs) as u32;
        let mut triangles = Vec::new();
        for j in 0..segs {
            triangles.push([0, v(1, j + 1), v(1, j)]);
            triangles.push([1, v(rings - 1, j), v(rings - 1, j + 1)]);
            for i in 1..rings - 1 {
                triangles.push([v(i, j), v(i, j + 1), v(i + 1, j)]);
                triangles.push([v(i, j + 1), v(i + 1, j + 1), v(i + 1, j)]);
            }
        }
        Mesh { positions, triangles }
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn small_meshes_are_kept_and_big_ones_fit_the_budget() {
        let m = sphere(200); // 159,200 triangles
        assert!(matches!(for_view(&m, 200_000), Cow::Borrowed(_)));
        let v = for_view(&m, 20_000);
        assert!(v.triangles.len() <= 20_000 && v.triangles.len() > 2_000, "{} triangles", v.triangles.len());
        // Still the sphere: every vertex near radius 50, the volume within a few percent.
        for p in &v.positions {
            let r = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
            assert!((r - 50.0).abs() < 2.0, "r {r}");
        }
        let vol = crate::measure::volume_mm3(&v);
        let want = 4.0 / 3.0 * std::f64::consts::PI * 50f64.powi(3);
        assert!((vol / want - 1.0).abs() < 0.03, "volume {vol} vs {want}");
        for t in &v.triangles {
            assert!(t.iter().all(|&i| (i as usize) < v.positions.len()));
        }
    }
}
