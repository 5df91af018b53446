//! One view of the scene as linear values: what reaches the sensor before
//! vignetting, exposure and noise ([`crate::photo`] does those).
//!
//! Per view: the pixel rectangle that can hold the model or the disc (their
//! bounding boxes projected by the shared camera) → pixel centres: one ray
//! each through `Frame::ray` (or, for meshes, the visibility rasteriser),
//! nearest of model and disc, else the backdrop → every pixel whose surface
//! differs from one of its 8 neighbours' (model, disc face, disc mark,
//! background) is supersampled `ss x ss` with rays → optional Gaussian blur.
//! Outside the rectangle the photo is the backdrop.
//!
//! A scene with no colour in it (grey model, no disc, grey backdrop) is one
//! plane, exactly the grey render of before; otherwise three (RGB).

use super::background::{Backdrop, BackdropImage};
use super::disc::{Disc, DiscHit, Face, Mark};
use super::shadow::Shadows;
use super::shapes::dot;
use super::{box_of_bounds, gaussian_blur, raster, RenderSettings, Solid};
use recon::camera::{Frame, ViewPose};

/// Linear image planes (1: grey, 3: RGB), row-major, values in grey levels.
#[derive(Clone, Debug, PartialEq)]
pub struct Linear {
    pub width: usize,
    pub height: usize,
    pub planes: Vec<Vec<f32>>,
}

impl Linear {
    /// BT.601 grey (the plane itself for a grey scene).
    pub fn grey(self) -> Vec<f32> {
        match <[Vec<f32>; 3]>::try_from(self.planes) {
            Ok([r, g, b]) => r.iter().zip(&g).zip(&b).map(|((r, g), b)| 0.299 * r + 0.587 * g + 0.114 * b).collect(),
            Err(mut planes) => planes.swap_remove(0),
        }
    }
}

/// Render one view as linear grey levels (before vignetting, exposure,
/// noise and quantisation): the BT.601 grey of a colour scene.
pub fn render_view_f32(solid: &Solid, s: &RenderSettings, view: usize) -> Vec<f32> {
    render_scene(solid, s, view).grey()
}

/// Surface ids for finding edges: 0 background, 1 model, then the disc's
/// faces and marks.
const BACKGROUND: u8 = 0;
const MODEL: u8 = 1;

fn disc_id(face: Face, mark: Mark) -> u8 {
    let f = match face {
        Face::Top => 0,
        Face::Side => 1,
        Face::Bottom => 2,
    };
    let m = match mark {
        Mark::None => 0,
        Mark::Tick => 1,
        Mark::Zero => 2,
    };
    2 + 3 * f + m
}

/// Everything one view needs, computed once.
struct View<'a> {
    solid: &'a Solid,
    s: &'a RenderSettings,
    frame: Frame,
    pose: ViewPose,
    /// Towards the light, turntable frame of this view (the light is fixed in
    /// the world; the table turns under it).
    light: [f64; 3],
    disc: Option<&'a Disc>,
    shadows: Option<Shadows<'a>>,
    model_rgb: [f32; 3],
    is_mesh: bool,
}

/// Shadow visibility per disc face, reused by the samples of one pixel.
type VisCache = [Option<f64>; 3];

impl View<'_> {
    #[inline]
    fn lambert(&self, n: [f64; 3]) -> f32 {
        let lam = dot(n, self.light).max(0.0);
        (255.0 * self.s.albedo * (self.s.ambient + (1.0 - self.s.ambient) * lam)) as f32
    }

    #[inline]
    fn model_value(&self, n: [f64; 3]) -> [f32; 3] {
        let g = self.lambert(n);
        [g * self.model_rgb[0], g * self.model_rgb[1], g * self.model_rgb[2]]
    }

    fn disc_value(&self, disc: &Disc, hit: &DiscHit, pixel: (usize, usize), cache: &mut VisCache) -> (u8, [f32; 3]) {
        let n = disc.normal(hit.face, hit.point);
        let lam = dot(n, self.light).max(0.0);
        let vis = match &self.shadows {
            Some(sh) if lam > 0.0 => {
                let slot = hit.face as usize;
                *cache[slot].get_or_insert_with(|| sh.visibility(hit.point, n, pixel))
            }
            _ => 1.0,
        };
        let mark = disc.mark(hit.face, hit.point);
        let f = self.s.ambient + (1.0 - self.s.ambient) * lam * vis;
        (disc_id(hit.face, mark), disc.reflectance(mark).map(|r| (255.0 * r * f) as f32))
    }

    /// What the ray through image point (u, v) sees: (surface id, value).
    fn sample(&self, u: f64, v: f64, bg: [f32; 3], pixel: (usize, usize), cache: &mut VisCache) -> (u8, [f32; 3]) {
        let (o, d) = self.frame.ray(u, v, &self.pose);
        let model = self.solid.intersect(o, d);
        let on_disc = self.disc.and_then(|c| c.intersect(o, d).map(|h| (c, h)));
        match (model, on_disc) {
            (Some(m), Some((c, h))) if h.t < m.t => self.disc_value(c, &h, pixel, cache),
            (Some(m), _) => {
                let mut n = m.normal;
                // Mesh shading normals already face the camera (by their triangle).
                if !self.is_mesh && dot(n, d) > 0.0 {
                    n = [-n[0], -n[1], -n[2]];
                }
                (MODEL, self.model_value(n))
            }
            (None, Some((c, h))) => self.disc_value(c, &h, pixel, cache),
            (None, None) => (BACKGROUND, bg),
        }
    }
}

/// Worker threads for a settings' `threads` (0: all cores).
pub(crate) fn thread_count(threads: usize) -> usize {
    if threads == 0 { std::thread::available_parallelism().map_or(1, |n| n.get()) } else { threads }.clamp(1, 64)
}

/// Union of two pixel rectangles (x0, x1, y0, y1); empty ones drop out.
fn union(a: (usize, usize, usize, usize), b: (usize, usize, usize, usize)) -> (usize, usize, usize, usize) {
    let empty = |r: (usize, usize, usize, usize)| r.0 >= r.1 || r.2 >= r.3;
    match (empty(a), empty(b)) {
        (true, _) => b,
        (_, true) => a,
        _ => (a.0.min(b.0), a.1.max(b.1), a.2.min(b.2), a.3.max(b.3)),
    }
}

/// Run `work(chunk index, chunk)` over `rows_per`-row chunks of `data` on
/// `threads` threads (each chunk is independent, so the result does not
/// depend on the thread count).
fn par_rows<T: Send>(
    data: &mut [T],
    row_len: usize,
    rows_per: usize,
    threads: usize,
    work: impl Fn(usize, &mut [T]) + Sync,
) {
    let chunks: Vec<_> = data.chunks_mut(rows_per * row_len).enumerate().collect();
    let next = std::sync::Mutex::new(chunks.into_iter());
    std::thread::scope(|sc| {
        for _ in 0..threads {
            sc.spawn(|| loop {
                let job = match next.lock() {
                    Ok(mut it) => it.next(),
                    Err(_) => None,
                };
                let Some((ci, chunk)) = job else { break };
                work(ci, chunk);
            });
        }
    });
}

/// Render the scene of one view (linear, before the camera's processing).
pub fn render_scene(solid: &Solid, s: &RenderSettings, view: usize) -> Linear {
    let cam = &s.camera;
    let frame = cam.frame();
    let (w, h) = (cam.width, cam.height);
    let pose = s.pose(view);
    // Light in the turntable frame of this view.
    let light = {
        let d = s.light.towards;
        let (sn, cs) = cam.axis_tilt_rad.sin_cos();
        pose.unrotate([d[0] * cs + d[1] * sn, -d[0] * sn + d[1] * cs, d[2]])
    };
    let nplanes = if s.scene_has_colour() { 3 } else { 1 };
    let backdrop: BackdropImage = s.backdrop.unwrap_or(Backdrop::flat(s.background)).image(w, h, s.seed);
    let mut planes: Vec<Vec<f32>> = (0..nplanes)
        .map(|c| {
            if backdrop.is_plain() {
                vec![backdrop.at(0, 0)[c]; w * h]
            } else {
                (0..w * h).map(|k| backdrop.at(k % w, k / w)[c]).collect()
            }
        })
        .collect();
    let model_box = {
        let (mn, mx) = solid.bounds();
        box_of_bounds(mn, mx, &frame, w, h, &pose)
    };
    let disc_box = match &s.disc {
        Some(d) => {
            let (mn, mx) = d.bounds();
            box_of_bounds(mn, mx, &frame, w, h, &pose)
        }
        None => (0, 0, 0, 0),
    };
    let (x0, x1, y0, y1) = union(model_box, disc_box);
    if x0 >= x1 || y0 >= y1 {
        return Linear { width: w, height: h, planes };
    }
    let (bw, bh) = (x1 - x0, y1 - y0);
    let threads = thread_count(s.threads);
    let vw = View {
        solid,
        s,
        frame,
        pose,
        light,
        disc: s.disc.as_ref(),
        shadows: if s.shadows && s.disc.is_some() {
            Some(Shadows::new(solid, light, s.light.size_rad, s.seed))
        } else {
            None
        },
        // A plain scene keeps the model grey: `photo` tints it as before.
        model_rgb: if s.is_plain_scene() { [1.0; 3] } else { s.model_colour.map(|c| c as f32) },
        is_mesh: matches!(solid, Solid::Mesh(_)),
    };
    let bg_at = |ii: usize, jj: usize| backdrop.at(x0 + ii, y0 + jj);

    // Pass 1: pixel centres.
    let rows_per = bh.div_ceil(threads * 4).max(1);
    let visible = match (solid, s.raster) {
        (Solid::Mesh(m), true) => raster::visible_triangles(m, &frame, &pose, (x0, y0, bw, bh), threads),
        _ => None,
    };
    let mut centre = vec![(BACKGROUND, [0f32; 3]); bw * bh];
    par_rows(&mut centre, bw, rows_per, threads, |ci, chunk| {
        for (k, px) in chunk.iter_mut().enumerate() {
            let jj = ci * rows_per + k / bw;
            let ii = k % bw;
            let (u, v) = ((x0 + ii) as f64 + 0.5, (y0 + jj) as f64 + 0.5);
            let pixel = (x0 + ii, y0 + jj);
            let mut cache = VisCache::default();
            *px = match (&visible, solid) {
                (Some(ids), Solid::Mesh(_)) if ids[jj * bw + ii] == u32::MAX && vw.disc.is_none() => {
                    (BACKGROUND, bg_at(ii, jj))
                }
                (Some(ids), Solid::Mesh(m)) => {
                    let id = ids[jj * bw + ii];
                    let (o, d) = vw.frame.ray(u, v, &vw.pose);
                    let on_disc = vw.disc.and_then(|c| c.intersect(o, d).map(|hit| (c, hit)));
                    match on_disc {
                        Some((c, hit)) if id == u32::MAX || hit.t < m.hit_t(id as usize, o, d) => {
                            vw.disc_value(c, &hit, pixel, &mut cache)
                        }
                        _ if id == u32::MAX => (BACKGROUND, bg_at(ii, jj)),
                        _ => (MODEL, vw.model_value(m.shading_normal(id as usize, o, d))),
                    }
                }
                _ => vw.sample(u, v, bg_at(ii, jj), pixel, &mut cache),
            };
        }
    });

    // Pass 2: supersample pixels on an edge (any 8-neighbour sees another
    // surface), and write the result.
    let ss = s.supersample;
    let centre_ref = &centre;
    let id_at = |i: isize, j: isize| -> u8 {
        if i < 0 || j < 0 || i >= bw as isize || j >= bh as isize {
            return BACKGROUND;
        }
        centre_ref[j as usize * bw + i as usize].0
    };
    let mut out = vec![[0f32; 3]; bw * bh];
    par_rows(&mut out, bw, rows_per, threads, |ci, chunk| {
        for (k, px) in chunk.iter_mut().enumerate() {
            let jj = ci * rows_per + k / bw;
            let ii = k % bw;
            let (here, value) = centre_ref[jj * bw + ii];
            let mut edge = false;
            if ss > 1 {
                'n: for dj in -1..=1isize {
                    for di in -1..=1isize {
                        if id_at(ii as isize + di, jj as isize + dj) != here {
                            edge = true;
                            break 'n;
                        }
                    }
                }
            }
            if !edge {
                *px = value;
                continue;
            }
            let (i, j) = ((x0 + ii) as f64, (y0 + jj) as f64);
            let bg = bg_at(ii, jj);
            let pixel = (x0 + ii, y0 + jj);
            let mut cache = VisCache::default();
            let mut sum = [0.0f64; 3];
            for b in 0..ss {
                for a in 0..ss {
                    let u = i + (a as f64 + 0.5) / ss as f64;
                    let v = j + (b as f64 + 0.5) / ss as f64;
                    let (_, x) = vw.sample(u, v, bg, pixel, &mut cache);
                    for c in 0..3 {
                        sum[c] += x[c] as f64;
                    }
                }
            }
            *px = sum.map(|t| (t / (ss * ss) as f64) as f32);
        }
    });
    for (c, plane) in planes.iter_mut().enumerate() {
        for jj in 0..bh {
            let row = (y0 + jj) * w;
            for (dst, src) in plane[row + x0..row + x1].iter_mut().zip(&out[jj * bw..(jj + 1) * bw]) {
                *dst = src[c];
            }
        }
    }
    if s.blur_sigma_px > 0.0 {
        for plane in planes.iter_mut() {
            blur(plane, w, h, s.blur_sigma_px, backdrop.is_plain().then_some((x0, x1, y0, y1)));
        }
    }
    Linear { width: w, height: h, planes }
}

/// Gaussian blur of a plane. Over a plain backdrop the photo outside the
/// rendered rectangle is flat, which blurring leaves unchanged: blur only
/// the rectangle grown by the kernel radius (edges clamp, like the
/// whole-image blur).
fn blur(img: &mut [f32], w: usize, h: usize, sigma: f64, only: Option<(usize, usize, usize, usize)>) {
    let Some((x0, x1, y0, y1)) = only else {
        gaussian_blur(img, w, h, sigma);
        return;
    };
    let r = (3.0 * sigma).ceil() as usize + 1;
    let (bx0, bx1) = (x0.saturating_sub(r), (x1 + r).min(w));
    let (by0, by1) = (y0.saturating_sub(r), (y1 + r).min(h));
    let (rw, rh) = (bx1 - bx0, by1 - by0);
    let mut sub = vec![0.0f32; rw * rh];
    for j in 0..rh {
        sub[j * rw..(j + 1) * rw].copy_from_slice(&img[(by0 + j) * w + bx0..(by0 + j) * w + bx1]);
    }
    gaussian_blur(&mut sub, rw, rh, sigma);
    for j in 0..rh {
        img[(by0 + j) * w + bx0..(by0 + j) * w + bx1].copy_from_slice(&sub[j * rw..(j + 1) * rw]);
    }
}
