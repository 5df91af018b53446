//! Visibility rasteriser for the pixel-centre pass of mesh solids: the
//! nearest triangle containing each pixel centre, found by projecting the
//! triangles with the shared camera's `Frame::project_world` instead of
//! casting a ray per pixel.
//!
//! A planar triangle projects (pinhole or orthographic, pitched and rolled
//! or not) onto the triangle of its projected vertices, so "the centre lies
//! inside the projected triangle" is the same test as "the ray through the
//! centre hits the triangle", up to rounding; 1/depth (pinhole) or depth
//! (orthographic) is affine in the image, so the nearest triangle is exact
//! too. Lens distortion bends straight edges, so then the test runs in the
//! undistorted image plane: the vertices projected by the same camera
//! without distortion, each pixel centre carried there along its own ray
//! (`Frame::ray_world`), which keeps the test exact. Silhouette pixels are
//! then supersampled with real rays (see `render`), so the edges stay
//! ray-cast. Returns None when a vertex is behind the camera (use rays).

use super::MeshSolid;
use recon::camera::{Frame, Projection, ViewPose};

/// Per pixel of the box [x0, x0 + bw) x [y0, y0 + bh): the index of the
/// nearest triangle covering its centre (u32::MAX for none).
pub fn visible_triangles(
    m: &MeshSolid,
    frame: &Frame,
    pose: &ViewPose,
    (x0, y0, bw, bh): (usize, usize, usize, usize),
    threads: usize,
) -> Option<Vec<u32>> {
    let ortho = matches!(frame.projection, Projection::Orthographic { .. });
    let distorted = !ortho && (frame.k1 != 0.0 || frame.k2 != 0.0);
    let ideal = Frame { k1: 0.0, k2: 0.0, ..*frame };
    // Projected vertices: (u, v, key) with key larger = nearer, in the
    // undistorted image; and where they land in the photo (for the loops).
    let mut proj = Vec::with_capacity(m.mesh.positions.len());
    let mut seen = Vec::with_capacity(if distorted { m.mesh.positions.len() } else { 0 });
    for p in &m.mesh.positions {
        let w = frame.table_to_world(pose.rotate([p[0] as f64, p[1] as f64, p[2] as f64]));
        let q = ideal.project_world(w);
        let key = if ortho {
            // World z falls along every ray of a camera pitched less than
            // 90 degrees, so it orders depth (and is affine in the image).
            w[2]
        } else {
            if !(q.depth > 1e-6) {
                return None;
            }
            1.0 / q.depth
        };
        proj.push([q.u, q.v, key]);
        if distorted {
            let d = frame.project_world(w);
            seen.push([d.u, d.v]);
        }
    }
    // Distorted: each pixel centre's place in the undistorted image.
    let centres: Vec<[f64; 2]> = if distorted {
        let mut c = Vec::with_capacity(bw * bh);
        for j in 0..bh {
            for i in 0..bw {
                let (o, d) = frame.ray_world((x0 + i) as f64 + 0.5, (y0 + j) as f64 + 0.5);
                let q = ideal.project_world([o[0] + d[0], o[1] + d[1], o[2] + d[2]]);
                c.push([q.u, q.v]);
            }
        }
        c
    } else {
        Vec::new()
    };
    // Distortion bows long edges by a fraction of a pixel: loop a little wider.
    let margin = if distorted { 2.0 } else { 0.0 };
    let (seen, centres) = (&seen, &centres);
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
                    let (pa, pb, pc) = if distorted {
                        (seen[t[0] as usize], seen[t[1] as usize], seen[t[2] as usize])
                    } else {
                        ([a[0], a[1]], [b[0], b[1]], [c[0], c[1]])
                    };
                    let umin = pa[0].min(pb[0]).min(pc[0]) - margin - x0 as f64;
                    let umax = pa[0].max(pb[0]).max(pc[0]) + margin - x0 as f64;
                    let vmin = pa[1].min(pb[1]).min(pc[1]) - margin - y0 as f64;
                    let vmax = pa[1].max(pb[1]).max(pc[1]) + margin - y0 as f64;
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
                            let (u, v) = if distorted {
                                let q = centres[j * bw + i];
                                (q[0], q[1])
                            } else {
                                ((x0 + i) as f64 + 0.5, v)
                            };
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
