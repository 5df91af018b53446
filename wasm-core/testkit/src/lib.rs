//! Turntable photo renderer: photos of a known solid, with the exact truth.
//!
//! Used by the analytic accuracy tests, the validation benchmark and the
//! bundled sample. Every ray comes from [`Camera::ray`] and every bounding box
//! is projected with [`Camera::project`], so the renderer and the
//! reconstruction share one camera and turntable model (`camera.rs`).
//!
//! - Solids ([`Solid`]) live in the turntable frame at view 0: y up, base on
//!   y = 0, axis x = z = 0. Analytic cylinders, frustums and ellipsoids are
//!   ray-cast exactly; closed meshes through a BVH ([`bvh`]).
//! - [`render_view`] draws one photo: Lambert shading from a light fixed to
//!   the camera (not to the turntable) plus ambient, a black background, an
//!   invisible (black) turntable, optional supersampling of edge pixels
//!   (partial pixel coverage like a real lens), optional Gaussian blur, then
//!   seeded Gaussian sensor noise. Deterministic for a given seed and view.
//! - [`encode`] writes JPEG (with an EXIF APP1: FocalLengthIn35mmFilm and
//!   Orientation) and PNG.
//! - [`solid::prepare_limb`] closes an OpenLimbTT skin into a standing solid;
//!   [`truth::truth`] measures the exact answer.

// `!(x > 0.0)` is used on purpose: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod bvh;
pub mod encode;
pub mod raster;
pub mod shapes;
pub mod solid;
pub mod truth;

use recon::camera::{Camera, Direction, ViewPose};
use recon::error::{ReconError, Result};
use recon::grid::{Grey, Mesh};
pub use shapes::{Cylinder, Ellipsoid, Frustum, Hit};

/// A closed triangle mesh ready to ray-cast.
#[derive(Clone, Debug)]
pub struct MeshSolid {
    pub mesh: Mesh,
    pub bvh: bvh::Bvh,
    /// Unit shading normal at each corner of each triangle (area-weighted
    /// over neighbours within 60 degrees: smooth skin, sharp cap rim).
    pub corner_normals: Vec<[[f64; 3]; 3]>,
    /// Shade with normals interpolated across triangles (a smooth limb, no
    /// facets); false: flat triangle normals. Silhouettes are the same.
    pub smooth: bool,
}

impl MeshSolid {
    pub fn new(mesh: Mesh) -> Self {
        let bvh = bvh::Bvh::build(&mesh);
        // Per-corner normals: area-weighted over the triangles around the
        // vertex that lie within 60 degrees of this one, so creases (the cap
        // rim) stay sharp.
        let nv = mesh.positions.len();
        let face: Vec<[f64; 3]> = mesh
            .triangles
            .iter()
            .map(|t| {
                let (a, b, c) = (self_p(&mesh, t[0]), self_p(&mesh, t[1]), self_p(&mesh, t[2]));
                shapes::cross(shapes::sub(b, a), shapes::sub(c, a))
            })
            .collect();
        let mut start = vec![0usize; nv + 1];
        for t in &mesh.triangles {
            for &i in t {
                if (i as usize) < nv {
                    start[i as usize + 1] += 1;
                }
            }
        }
        for i in 0..nv {
            start[i + 1] += start[i];
        }
        let mut fill = start.clone();
        let mut around = vec![0u32; start[nv]];
        for (f, t) in mesh.triangles.iter().enumerate() {
            for &i in t {
                if (i as usize) < nv {
                    around[fill[i as usize]] = f as u32;
                    fill[i as usize] += 1;
                }
            }
        }
        let cos_crease = 0.5;
        let corner_normals = mesh
            .triangles
            .iter()
            .enumerate()
            .map(|(f, t)| {
                let nf = shapes::normalize(face[f]);
                t.map(|i| {
                    let i = i as usize;
                    if i >= nv {
                        return nf;
                    }
                    let mut acc = [0.0; 3];
                    for &g in &around[start[i]..start[i + 1]] {
                        let ng = face[g as usize];
                        if shapes::dot(shapes::normalize(ng), nf) >= cos_crease {
                            for k in 0..3 {
                                acc[k] += ng[k];
                            }
                        }
                    }
                    let n = shapes::normalize(acc);
                    if shapes::dot(n, n) > 0.5 {
                        n
                    } else {
                        nf
                    }
                })
            })
            .collect();
        MeshSolid { mesh, bvh, corner_normals, smooth: true }
    }

    /// Shading normal where the ray (o, d) meets triangle `tri`, turned
    /// towards the ray's origin by the triangle's own facing.
    pub fn shading_normal(&self, tri: usize, o: [f64; 3], d: [f64; 3]) -> [f64; 3] {
        let Some(t) = self.mesh.triangles.get(tri) else { return [0.0, 1.0, 0.0] };
        let (a, b, c) = (self_p(&self.mesh, t[0]), self_p(&self.mesh, t[1]), self_p(&self.mesh, t[2]));
        let (e1, e2) = (shapes::sub(b, a), shapes::sub(c, a));
        let face = shapes::normalize(shapes::cross(e1, e2));
        let sign = if shapes::dot(face, d) > 0.0 { -1.0 } else { 1.0 };
        if !self.smooth {
            return [sign * face[0], sign * face[1], sign * face[2]];
        }
        // Barycentric coordinates of the hit (Moller-Trumbore), clamped.
        let p = shapes::cross(d, e2);
        let det = shapes::dot(e1, p);
        let (mut u, mut v) = (1.0 / 3.0, 1.0 / 3.0);
        if det.abs() > 1e-18 {
            let sv = shapes::sub(o, a);
            u = (shapes::dot(sv, p) / det).clamp(0.0, 1.0);
            let q = shapes::cross(sv, e1);
            v = (shapes::dot(d, q) / det).clamp(0.0, 1.0 - u);
        }
        let w = 1.0 - u - v;
        let [n0, n1, n2] = self.corner_normals.get(tri).copied().unwrap_or([face; 3]);
        let n = shapes::normalize([
            w * n0[0] + u * n1[0] + v * n2[0],
            w * n0[1] + u * n1[1] + v * n2[1],
            w * n0[2] + u * n1[2] + v * n2[2],
        ]);
        if !(shapes::dot(n, n) > 0.5) {
            return [sign * face[0], sign * face[1], sign * face[2]];
        }
        [sign * n[0], sign * n[1], sign * n[2]]
    }
}

fn self_p(m: &Mesh, i: u32) -> [f64; 3] {
    let q = m.positions.get(i as usize).copied().unwrap_or([0.0; 3]);
    [q[0] as f64, q[1] as f64, q[2] as f64]
}

/// A solid standing on the turntable, in the turntable frame at view 0.
#[derive(Clone, Debug)]
pub enum Solid {
    Cylinder(Cylinder),
    Frustum(Frustum),
    Ellipsoid(Ellipsoid),
    Mesh(MeshSolid),
}

impl Solid {
    /// Nearest hit of the ray (origin, unit direction), turntable frame.
    /// Analytic solids: the exact outward normal. Meshes: the shading normal
    /// (see [`MeshSolid::shading_normal`]), already facing the ray origin.
    pub fn intersect(&self, o: [f64; 3], d: [f64; 3]) -> Option<Hit> {
        match self {
            Solid::Cylinder(c) => c.as_frustum().intersect(o, d),
            Solid::Frustum(f) => f.intersect(o, d),
            Solid::Ellipsoid(e) => e.intersect(o, d),
            Solid::Mesh(m) => m.bvh.intersect_id(o, d).map(|(t, id)| Hit { t, normal: m.shading_normal(id, o, d) }),
        }
    }

    /// Axis-aligned bounding box (min, max) in the turntable frame.
    pub fn bounds(&self) -> ([f64; 3], [f64; 3]) {
        match self {
            Solid::Cylinder(c) => {
                let [x, z] = c.centre_xz;
                ([x - c.radius, 0.0, z - c.radius], [x + c.radius, c.height, z + c.radius])
            }
            Solid::Frustum(f) => {
                let r = f.r_bottom.max(f.r_top);
                let [x, z] = f.centre_xz;
                ([x - r, 0.0, z - r], [x + r, f.height, z + r])
            }
            Solid::Ellipsoid(e) => {
                let [x, z] = e.centre_xz;
                ([x - e.rx, 0.0, z - e.rz], [x + e.rx, 2.0 * e.ry, z + e.rz])
            }
            Solid::Mesh(m) => (m.bvh.min, m.bvh.max),
        }
    }

    /// Check the dimensions of an analytic solid (all must be finite and > 0).
    pub fn validate(&self) -> Result<()> {
        let bad = |name: &str| Err(ReconError::parameter(name, "must be a finite number greater than zero"));
        let pos = |v: f64| v.is_finite() && v > 0.0;
        match self {
            Solid::Cylinder(c) => {
                if !pos(c.radius) {
                    return bad("cylinder radius");
                }
                if !pos(c.height) {
                    return bad("cylinder height");
                }
            }
            Solid::Frustum(f) => {
                if !(f.r_bottom.is_finite() && f.r_bottom >= 0.0 && f.r_top.is_finite() && f.r_top >= 0.0)
                    || f.r_bottom + f.r_top <= 0.0
                {
                    return Err(ReconError::parameter("frustum radii", "must be zero or more, and not both zero"));
                }
                if !pos(f.height) {
                    return bad("frustum height");
                }
            }
            Solid::Ellipsoid(e) => {
                if !(pos(e.rx) && pos(e.ry) && pos(e.rz)) {
                    return bad("ellipsoid semi-axes");
                }
            }
            Solid::Mesh(m) => {
                if m.mesh.triangles.is_empty() {
                    return Err(ReconError::input("mesh", "has no triangles"));
                }
            }
        }
        Ok(())
    }
}

/// A directional light fixed to the camera: unit vector towards the light,
/// world frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub towards: [f64; 3],
}

impl Light {
    /// From near the camera, a little above it.
    pub fn front() -> Self {
        Light { towards: shapes::normalize([0.0, 0.25, 1.0]) }
    }
    /// From the side (+x for `sign` > 0, -x otherwise), a little in front and
    /// above, so the far side of the limb is in shade (ambient only).
    pub fn side(sign: f64) -> Self {
        Light { towards: shapes::normalize([sign.signum(), 0.3, 0.35]) }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderSettings {
    pub camera: Camera,
    pub views: usize,
    pub direction: Direction,
    pub light: Light,
    /// Fraction of the albedo lit by ambient light (0..1); the rest is Lambert.
    pub ambient: f64,
    /// Surface reflectance 0..1 (255 * albedo is the brightest grey).
    pub albedo: f64,
    /// Grey level of the black background and turntable.
    pub background: f64,
    /// Samples per pixel side on silhouette edges (1 = none).
    pub supersample: usize,
    /// Lens blur, Gaussian sigma in pixels (0 = none).
    pub blur_sigma_px: f64,
    /// Sensor noise, Gaussian sigma in grey levels (0 = none).
    pub noise_sigma: f64,
    pub seed: u64,
    /// Worker threads (0 = all cores).
    pub threads: usize,
    /// Meshes: find the surface at pixel centres with the visibility
    /// rasteriser (same answer as one ray per pixel, up to rounding, and ~10x
    /// faster); silhouette pixels are always supersampled with rays. False:
    /// one ray per pixel everywhere.
    pub raster: bool,
}

impl RenderSettings {
    /// Clinic-like defaults around a camera: 36 views ccw, front light,
    /// albedo 0.8, ambient 0.15 (shade ~31 over a background of 12), 4x4
    /// edge supersampling, no blur, no noise.
    pub fn new(camera: Camera) -> Self {
        RenderSettings {
            camera,
            views: 36,
            direction: Direction::Ccw,
            light: Light::front(),
            ambient: 0.15,
            albedo: 0.8,
            background: 12.0,
            supersample: 4,
            blur_sigma_px: 0.0,
            noise_sigma: 0.0,
            seed: 1,
            threads: 0,
            raster: true,
        }
    }

    pub fn validate(&self) -> Result<()> {
        let c = &self.camera;
        if c.width == 0 || c.height == 0 || c.width.saturating_mul(c.height) > 100_000_000 {
            return Err(ReconError::parameter("image size", "must be between 1 and 100 megapixels"));
        }
        match c.projection {
            recon::camera::Projection::Pinhole { focal_px, distance_mm } => {
                if !(focal_px.is_finite() && focal_px > 0.0) {
                    return Err(ReconError::parameter("focal length", "must be greater than zero"));
                }
                if !(distance_mm.is_finite() && distance_mm > 0.0) {
                    return Err(ReconError::parameter("camera distance", "must be greater than zero"));
                }
            }
            recon::camera::Projection::Orthographic { mm_per_px } => {
                if !(mm_per_px.is_finite() && mm_per_px > 0.0) {
                    return Err(ReconError::parameter("mm per pixel", "must be greater than zero"));
                }
            }
        }
        if self.views == 0 || self.views > 3600 {
            return Err(ReconError::parameter("views", "must be between 1 and 3600"));
        }
        if !(0.0..=1.0).contains(&self.ambient) {
            return Err(ReconError::parameter("ambient", "must be between 0 and 1"));
        }
        if !(0.0..=1.0).contains(&self.albedo) {
            return Err(ReconError::parameter("albedo", "must be between 0 and 1"));
        }
        if self.supersample == 0 || self.supersample > 16 {
            return Err(ReconError::parameter("supersample", "must be between 1 and 16"));
        }
        if !(self.blur_sigma_px.is_finite() && self.blur_sigma_px >= 0.0 && self.blur_sigma_px <= 50.0) {
            return Err(ReconError::parameter("blur", "must be between 0 and 50 pixels"));
        }
        if !(self.noise_sigma.is_finite() && self.noise_sigma >= 0.0 && self.noise_sigma <= 100.0) {
            return Err(ReconError::parameter("noise", "must be between 0 and 100 grey levels"));
        }
        Ok(())
    }

    pub fn pose(&self, view: usize) -> ViewPose {
        ViewPose::new(view, self.views, self.direction)
    }
}

/// The pixel rectangle [x0, x1) x [y0, y1) that can contain the solid in a
/// view (projected bounding box, padded by 2 px, clipped to the image).
pub fn projected_box(solid: &Solid, camera: &Camera, pose: &ViewPose) -> (usize, usize, usize, usize) {
    let (mn, mx) = solid.bounds();
    let (mut u0, mut u1, mut v0, mut v1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..8 {
        let p = [
            if i & 1 == 0 { mn[0] } else { mx[0] },
            if i & 2 == 0 { mn[1] } else { mx[1] },
            if i & 4 == 0 { mn[2] } else { mx[2] },
        ];
        let q = camera.project(p, pose);
        if !(q.depth > 0.0) || !q.u.is_finite() || !q.v.is_finite() {
            return (0, camera.width, 0, camera.height);
        }
        u0 = u0.min(q.u);
        u1 = u1.max(q.u);
        v0 = v0.min(q.v);
        v1 = v1.max(q.v);
    }
    let clip = |x: f64, n: usize| -> usize { x.max(0.0).min(n as f64) as usize };
    (
        clip((u0 - 2.0).floor(), camera.width),
        clip((u1 + 3.0).ceil(), camera.width),
        clip((v0 - 2.0).floor(), camera.height),
        clip((v1 + 3.0).ceil(), camera.height),
    )
}

/// Render one view as linear grey levels (before noise and quantisation).
pub fn render_view_f32(solid: &Solid, s: &RenderSettings, view: usize) -> Vec<f32> {
    let cam = &s.camera;
    let (w, h) = (cam.width, cam.height);
    let pose = s.pose(view);
    // Light in the turntable frame of this view (the light is fixed to the camera).
    let l = {
        let d = s.light.towards;
        let (sn, cs) = cam.axis_tilt_rad.sin_cos();
        pose.unrotate([d[0] * cs + d[1] * sn, -d[0] * sn + d[1] * cs, d[2]])
    };
    let bg = s.background as f32;
    let mut img = vec![bg; w * h];
    let (x0, x1, y0, y1) = projected_box(solid, cam, &pose);
    if x0 >= x1 || y0 >= y1 {
        return img;
    }
    let bw = x1 - x0;
    let bh = y1 - y0;
    let threads = if s.threads == 0 { std::thread::available_parallelism().map_or(1, |n| n.get()) } else { s.threads }
        .clamp(1, 64);

    let is_mesh = matches!(solid, Solid::Mesh(_));
    let shade = |u: f64, v: f64| -> Option<f32> {
        let (o, d) = cam.ray(u, v, &pose);
        solid.intersect(o, d).map(|hit| {
            let mut n = hit.normal;
            // Mesh shading normals already face the camera (by their triangle).
            if !is_mesh && shapes::dot(n, d) > 0.0 {
                n = [-n[0], -n[1], -n[2]];
            }
            let lam = shapes::dot(n, l).max(0.0);
            (255.0 * s.albedo * (s.ambient + (1.0 - s.ambient) * lam)) as f32
        })
    };

    // Pass 1: pixel centres. NaN marks background.
    let mut centre = vec![f32::NAN; bw * bh];
    let rows_per = bh.div_ceil(threads * 4).max(1);
    let visible = match (solid, s.raster) {
        (Solid::Mesh(m), true) => raster::visible_triangles(m, cam, &pose, (x0, y0, bw, bh), threads),
        _ => None,
    };
    let lambert = |n: [f64; 3]| -> f32 {
        let lam = shapes::dot(n, l).max(0.0);
        (255.0 * s.albedo * (s.ambient + (1.0 - s.ambient) * lam)) as f32
    };
    let chunks: Vec<_> = centre.chunks_mut(rows_per * bw).enumerate().collect();
    let next = std::sync::Mutex::new(chunks.into_iter());
    std::thread::scope(|sc| {
        for _ in 0..threads {
            sc.spawn(|| loop {
                let job = match next.lock() {
                    Ok(mut it) => it.next(),
                    Err(_) => None,
                };
                let Some((ci, chunk)) = job else { break };
                for (k, px) in chunk.iter_mut().enumerate() {
                    let jj = ci * rows_per + k / bw;
                    let ii = k % bw;
                    let (u, v) = ((x0 + ii) as f64 + 0.5, (y0 + jj) as f64 + 0.5);
                    *px = match (&visible, solid) {
                        (Some(ids), Solid::Mesh(m)) => {
                            let id = ids[jj * bw + ii];
                            if id == u32::MAX {
                                f32::NAN
                            } else {
                                let (o, d) = cam.ray(u, v, &pose);
                                lambert(m.shading_normal(id as usize, o, d))
                            }
                        }
                        _ => shade(u, v).unwrap_or(f32::NAN),
                    };
                }
            });
        }
    });

    // Pass 2: supersample pixels on a silhouette edge (any 8-neighbour
    // differs in hit / miss), and write the result.
    let ss = s.supersample;
    let centre_ref = &centre;
    let is_hit = |i: isize, j: isize| -> bool {
        if i < 0 || j < 0 || i >= bw as isize || j >= bh as isize {
            return false;
        }
        !centre_ref[j as usize * bw + i as usize].is_nan()
    };
    let mut out = vec![bg; bw * bh];
    let chunks: Vec<_> = out.chunks_mut(rows_per * bw).enumerate().collect();
    let next = std::sync::Mutex::new(chunks.into_iter());
    std::thread::scope(|sc| {
        for _ in 0..threads {
            sc.spawn(|| loop {
                let job = match next.lock() {
                    Ok(mut it) => it.next(),
                    Err(_) => None,
                };
                let Some((ci, chunk)) = job else { break };
                for (k, px) in chunk.iter_mut().enumerate() {
                    let jj = ci * rows_per + k / bw;
                    let ii = k % bw;
                    let c = centre_ref[jj * bw + ii];
                    let here = !c.is_nan();
                    let mut edge = false;
                    if ss > 1 {
                        'n: for dj in -1..=1isize {
                            for di in -1..=1isize {
                                if is_hit(ii as isize + di, jj as isize + dj) != here {
                                    edge = true;
                                    break 'n;
                                }
                            }
                        }
                    }
                    if edge {
                        let (i, j) = ((x0 + ii) as f64, (y0 + jj) as f64);
                        let mut sum = 0.0f64;
                        for b in 0..ss {
                            for a in 0..ss {
                                let u = i + (a as f64 + 0.5) / ss as f64;
                                let v = j + (b as f64 + 0.5) / ss as f64;
                                sum += shade(u, v).unwrap_or(bg) as f64;
                            }
                        }
                        *px = (sum / (ss * ss) as f64) as f32;
                    } else if here {
                        *px = c;
                    }
                }
            });
        }
    });
    for jj in 0..bh {
        let row = (y0 + jj) * w;
        img[row + x0..row + x1].copy_from_slice(&out[jj * bw..(jj + 1) * bw]);
    }
    if s.blur_sigma_px > 0.0 {
        // Outside the box the photo is flat background, which blurring leaves
        // unchanged: blur only the box grown by the kernel radius (edges
        // clamp, like the whole-image blur).
        let r = (3.0 * s.blur_sigma_px).ceil() as usize + 1;
        let (bx0, bx1) = (x0.saturating_sub(r), (x1 + r).min(w));
        let (by0, by1) = (y0.saturating_sub(r), (y1 + r).min(h));
        let (rw, rh) = (bx1 - bx0, by1 - by0);
        let mut sub = vec![0.0f32; rw * rh];
        for j in 0..rh {
            sub[j * rw..(j + 1) * rw].copy_from_slice(&img[(by0 + j) * w + bx0..(by0 + j) * w + bx1]);
        }
        gaussian_blur(&mut sub, rw, rh, s.blur_sigma_px);
        for j in 0..rh {
            img[(by0 + j) * w + bx0..(by0 + j) * w + bx1].copy_from_slice(&sub[j * rw..(j + 1) * rw]);
        }
    }
    img
}

/// Render one photo (grey, 8 bit): shading, blur, then seeded sensor noise.
/// The noise of row j depends only on (seed, view, j), so the photo is the
/// same whatever the thread count.
pub fn render_view(solid: &Solid, s: &RenderSettings, view: usize) -> Grey {
    let img = render_view_f32(solid, s, view);
    let data = finish(&img, s, view, None);
    Grey { width: s.camera.width, height: s.camera.height, data }
}

/// An 8-bit RGB photo, row-major, `data[(y * width + x) * 3 + c]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Rgb {
    pub width: usize,
    pub height: usize,
    pub data: Vec<u8>,
}

/// Surface colours for colour photos (channel reflectance relative to the
/// albedo; the background stays neutral black).
pub mod tint {
    pub const PLASTER: [f64; 3] = [1.0, 0.97, 0.90];
    pub const SKIN: [f64; 3] = [1.0, 0.80, 0.68];
}

/// Render one colour photo: the grey rendering's surface tinted per channel
/// (`tint`, 0..1 each) over a neutral background, with independent seeded
/// noise per channel. Its BT.601 grey is the grey photo scaled by the luma
/// of the tint, plus noise.
pub fn render_view_rgb(solid: &Solid, s: &RenderSettings, view: usize, tint: [f64; 3]) -> Rgb {
    let img = render_view_f32(solid, s, view);
    let t = [tint[0] as f32, tint[1] as f32, tint[2] as f32];
    let data = finish(&img, s, view, Some(t));
    Rgb { width: s.camera.width, height: s.camera.height, data }
}

/// Tint (optional), noise and quantise, in parallel over row bands.
fn finish(img: &[f32], s: &RenderSettings, view: usize, tint: Option<[f32; 3]>) -> Vec<u8> {
    let (w, h) = (s.camera.width, s.camera.height);
    let ch = if tint.is_some() { 3 } else { 1 };
    let tint = tint.unwrap_or([1.0; 3]);
    let mut data = vec![0u8; w * h * ch];
    let table = gauss_table();
    let sigma = s.noise_sigma as f32;
    let bg = s.background as f32;
    let threads = if s.threads == 0 { std::thread::available_parallelism().map_or(1, |n| n.get()) } else { s.threads }
        .clamp(1, 64);
    let rows_per = h.div_ceil(threads).max(1);
    std::thread::scope(|sc| {
        for (ci, chunk) in data.chunks_mut(rows_per * w * ch).enumerate() {
            sc.spawn(move || {
                for (k, row) in chunk.chunks_mut(w * ch).enumerate() {
                    let j = ci * rows_per + k;
                    let src = &img[j * w..(j + 1) * w];
                    let mut rng = Rng::new(
                        s.seed
                            ^ (view as u64 + 1).wrapping_mul(0x9E37_79B9_7F4A_7C15)
                            ^ (j as u64 + 1).wrapping_mul(0xC2B2_AE3D_27D4_EB4F),
                    );
                    let mut bits = 0u64;
                    for (q, px) in row.iter_mut().enumerate() {
                        let (i, c) = (q / ch, q % ch);
                        let v = if ch == 1 { src[i] } else { bg + (src[i] - bg) * tint[c] };
                        let n = if sigma > 0.0 {
                            if q % 4 == 0 {
                                bits = rng.next_u64();
                            }
                            let n = table[(bits & 0xFFFF) as usize];
                            bits >>= 16;
                            sigma * n
                        } else {
                            0.0
                        };
                        *px = (v + n).round().clamp(0.0, 255.0) as u8;
                    }
                }
            });
        }
    });
    data
}

/// Standard normal quantiles at (i + 0.5) / 65536: a 16-bit random index
/// gives a Gaussian sample (tails cut at 4.3 sigma), much faster than
/// Box-Muller for 12-megapixel photos.
fn gauss_table() -> &'static [f32] {
    static TABLE: std::sync::OnceLock<Vec<f32>> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| (0..65536).map(|i| inverse_normal_cdf((i as f64 + 0.5) / 65536.0) as f32).collect())
}

/// Acklam's rational approximation (relative error < 1.2e-9).
pub fn inverse_normal_cdf(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969683028665376e+01,
        2.209460984245205e+02,
        -2.759285104469687e+02,
        1.383_577_518_672_69e2,
        -3.066479806614716e+01,
        2.506628277459239e+00,
    ];
    const B: [f64; 5] = [
        -5.447609879822406e+01,
        1.615858368580409e+02,
        -1.556989798598866e+02,
        6.680131188771972e+01,
        -1.328068155288572e+01,
    ];
    const C: [f64; 6] = [
        -7.784894002430293e-03,
        -3.223964580411365e-01,
        -2.400758277161838e+00,
        -2.549732539343734e+00,
        4.374664141464968e+00,
        2.938163982698783e+00,
    ];
    const D: [f64; 4] = [7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00, 3.754408661907416e+00];
    let p_low = 0.02425;

    if p < p_low {
        let q = (-2.0 * p.ln()).sqrt();
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    } else if p <= 1.0 - p_low {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    } else {
        let q = (-2.0 * (1.0 - p).ln()).sqrt();
        -(((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    }
}

/// Separable Gaussian blur, edges clamped.
pub fn gaussian_blur(img: &mut [f32], w: usize, h: usize, sigma: f64) {
    let r = (3.0 * sigma).ceil() as isize;
    let mut k: Vec<f32> = (-r..=r).map(|x| (-(x * x) as f64 / (2.0 * sigma * sigma)).exp() as f32).collect();
    let sum: f32 = k.iter().sum();
    k.iter_mut().for_each(|v| *v /= sum);
    let mut tmp = vec![0.0f32; w * h];
    for y in 0..h {
        for x in 0..w {
            let mut acc = 0.0;
            for (t, kv) in k.iter().enumerate() {
                let xx = (x as isize + t as isize - r).clamp(0, w as isize - 1) as usize;
                acc += kv * img[y * w + xx];
            }
            tmp[y * w + x] = acc;
        }
    }
    for y in 0..h {
        for x in 0..w {
            let mut acc = 0.0;
            for (t, kv) in k.iter().enumerate() {
                let yy = (y as isize + t as isize - r).clamp(0, h as isize - 1) as usize;
                acc += kv * tmp[yy * w + x];
            }
            img[y * w + x] = acc;
        }
    }
}

/// SplitMix64 with Box-Muller: small, deterministic, platform independent.
#[derive(Clone, Debug)]
pub struct Rng {
    state: u64,
    spare: Option<f64>,
}

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng { state: seed ^ 0xD1B5_4A32_D192_ED03, spare: None }
    }
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in (0, 1].
    pub fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 1.0) / (1u64 << 53) as f64
    }
    pub fn gauss(&mut self) -> f64 {
        if let Some(v) = self.spare.take() {
            return v;
        }
        let r = (-2.0 * self.uniform().ln()).sqrt();
        let a = std::f64::consts::TAU * self.uniform();
        self.spare = Some(r * a.sin());
        r * a.cos()
    }
}
