//! Visibility rasteriser for the pixel-centre pass of mesh solids: the
//! nearest triangle containing each pixel centre, found by projecting the
//! triangles with `Camera::project` instead of casting a ray per pixel.
//!
//! A planar triangle projects (pinhole or orthographic) onto the triangle of
//! its projected vertices, so "the centre lies inside the projected triangle"
//! is the same test as "the ray through the centre hits the triangle", up to
//! rounding; 1/depth (pinhole) or depth (orthographic) is affine in the image,
//! so the nearest triangle is exact too. Silhouette pixels are then
//! supersampled with real rays (see `render_view_f32`), so the edges stay
//! ray-cast. Returns None when a vertex is behind the camera (use rays).

use super::MeshSolid;
use recon::camera::{Camera, ViewPose};

/// Per pixel of the box [x0, x0 + bw) x [y0, y0 + bh): the index of the
/// nearest triangle covering its centre (u32::MAX for none).
pub fn visible_triangles(
    m: &MeshSolid,
    cam: &Camera,
    pose: &ViewPose,
    (x0, y0, bw, bh): (usize, usize, usize, usize),
    threads: usize,
) -> Option<Vec<u32>> {
    let ortho = cam.distance_mm().is_none();
    // Projected vertices: (u, v, key) with key larger = nearer.
    let mut proj = Vec::with_capacity(m.mesh.positions.len());
    for p in &m.mesh.positions {
        let w = cam.table_to_world(pose.rotate([p[0] as f64, p[1] as f64, p[2] as f64]));
        let q = cam.project_world(w);
        let key = if ortho {
            w[2]
        } else {
            if !(q.depth > 1e-6) {
                return None;
            }
            1.0 / q.depth
        };
        proj.push([q.u, q.v, key]);
    }
    let mut ids = vec![u32::MAX; bw * bh];
    let mut keys = vec![f64::NEG_INFINITY; bw * bh];
    let rows_per = bh.div_ceil(threads.max(1)).max(1);
    let proj = &proj;
    std::thread::scope(|sc| {
        for (band, (id_chunk, key_chunk)) in
            ids.chunks_mut(rows_per * bw).zip(keys.chunks_mut(rows_per * bw)).enumerate()
        {
            sc.spawn(move || {
                let jb0 = band * rows_per; // first row of the band (box coordinates)
                let jb1 = jb0 + id_chunk.len() / bw;
                for (ti, t) in m.mesh.triangles.iter().enumerate() {
                    let (Some(a), Some(b), Some(c)) =
                        (proj.get(t[0] as usize), proj.get(t[1] as usize), proj.get(t[2] as usize))
                    else {
                        continue;
                    };
                    let area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
                    if area == 0.0 || !area.is_finite() {
                        continue;
                    }
                    // Pixel centres (i + 0.5, j + 0.5) within the triangle's box.
                    let umin = a[0].min(b[0]).min(c[0]) - x0 as f64;
                    let umax = a[0].max(b[0]).max(c[0]) - x0 as f64;
                    let vmin = a[1].min(b[1]).min(c[1]) - y0 as f64;
                    let vmax = a[1].max(b[1]).max(c[1]) - y0 as f64;
                    let i0 = ((umin - 0.5).ceil().max(0.0)) as usize;
                    let i1 = ((umax - 0.5).floor().min(bw as f64 - 1.0)) as isize;
                    let j0 = ((vmin - 0.5).ceil().max(jb0 as f64)) as usize;
                    let j1 = ((vmax - 0.5).floor().min(jb1 as f64 - 1.0)) as isize;
                    if i1 < i0 as isize || j1 < j0 as isize {
                        continue;
                    }
                    let inv = 1.0 / area;
                    for j in j0..=j1 as usize {
                        let v = (y0 + j) as f64 + 0.5;
                        for i in i0..=i1 as usize {
                            let u = (x0 + i) as f64 + 0.5;
                            // Barycentric weights (signed areas / area).
                            let wa = ((b[0] - u) * (c[1] - v) - (b[1] - v) * (c[0] - u)) * inv;
                            let wb = ((c[0] - u) * (a[1] - v) - (c[1] - v) * (a[0] - u)) * inv;
                            let wc = 1.0 - wa - wb;
                            if wa < 0.0 || wb < 0.0 || wc < 0.0 {
                                continue;
                            }
                            let key = wa * a[2] + wb * b[2] + wc * c[2];
                            let k = (j - jb0) * bw + i;
                            if key > key_chunk[k] {
                                key_chunk[k] = key;
                                id_chunk[k] = ti as u32;
                            }
                        }
                    }
                }
            });
        }
    });
    Some(ids)
}
