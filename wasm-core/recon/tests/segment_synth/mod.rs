//! Synthetic turntable photos for the segmentation tests: an anti-aliased
//! (supersampled) object lit from one side with Lambert shading, on a dark
//! background, optionally blurred, with Gaussian sensor noise. The truth is
//! the supersampled coverage, so areas and radii are known exactly.
#![allow(dead_code)]

use recon::grid::Grey;

pub struct Rng(u64);
impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed ^ 0x9E37_79B9_7F4A_7C15)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn gauss(&mut self) -> f64 {
        let u1 = self.uniform().max(1e-300);
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
}

/// A shape in continuous pixel coordinates (pixel (i, j) covers
/// [i, i+1) x [j, j+1)). `normal` gives the surface normal (camera looks
/// along -z, so +z faces the camera) of the point seen at (x, y) inside.
pub trait Shape {
    fn inside(&self, x: f64, y: f64) -> bool;
    /// A lower bound of the distance to the outline is above 1.5 px.
    fn far_from_edge(&self, x: f64, y: f64) -> bool;
    fn normal(&self, x: f64, y: f64) -> [f64; 3];
}

/// Ellipse with semi-axes a (x) and b (y), seen as an ellipsoid.
pub struct Ellipse {
    pub cx: f64,
    pub cy: f64,
    pub a: f64,
    pub b: f64,
}
impl Shape for Ellipse {
    fn inside(&self, x: f64, y: f64) -> bool {
        let (u, v) = ((x - self.cx) / self.a, (y - self.cy) / self.b);
        u * u + v * v < 1.0
    }
    fn far_from_edge(&self, x: f64, y: f64) -> bool {
        let (u, v) = ((x - self.cx) / self.a, (y - self.cy) / self.b);
        ((u * u + v * v).sqrt() - 1.0).abs() * self.a.min(self.b) > 1.5
    }
    fn normal(&self, x: f64, y: f64) -> [f64; 3] {
        let (u, v) = ((x - self.cx) / self.a, (y - self.cy) / self.b);
        let z = (1.0 - u * u - v * v).max(0.0).sqrt();
        [u, v, z]
    }
}

/// A residual-limb-like silhouette: a tapered tube, axis vertical, radius
/// from r_top at y_top to r_end at y_end, closed by a half-disk at y_end.
/// Each row's cross-section is a circle (normal in the x-z plane).
pub struct Limb {
    pub cx: f64,
    pub y_top: f64,
    pub y_end: f64,
    pub r_top: f64,
    pub r_end: f64,
}
impl Limb {
    /// Signed distance-like value (negative inside) and the local radius.
    fn local(&self, x: f64, y: f64) -> (f64, f64, f64) {
        let dx = x - self.cx;
        if y <= self.y_end {
            let t = ((y - self.y_top) / (self.y_end - self.y_top)).clamp(0.0, 1.0);
            let r = self.r_top + (self.r_end - self.r_top) * t;
            let top = self.y_top - y; // positive above the top
            (dx.abs() - r, top, r)
        } else {
            let d = (dx * dx + (y - self.y_end).powi(2)).sqrt();
            (d - self.r_end, f64::NEG_INFINITY, self.r_end)
        }
    }
}
impl Shape for Limb {
    fn inside(&self, x: f64, y: f64) -> bool {
        let (d, top, _) = self.local(x, y);
        d < 0.0 && top < 0.0
    }
    fn far_from_edge(&self, x: f64, y: f64) -> bool {
        let (d, top, _) = self.local(x, y);
        // The taper is gentle, so |d| is within a few % of the distance.
        d.abs() > 2.0 && (top.abs() > 2.0 || d > 2.0)
    }
    fn normal(&self, x: f64, y: f64) -> [f64; 3] {
        let dx = x - self.cx;
        if y <= self.y_end {
            let (_, _, r) = self.local(x, y);
            let u = (dx / r).clamp(-1.0, 1.0);
            [u, 0.0, (1.0 - u * u).sqrt()]
        } else {
            let (u, v) = (dx / self.r_end, (y - self.y_end) / self.r_end);
            [u, v, (1.0 - u * u - v * v).max(0.0).sqrt()]
        }
    }
}

/// Lighting and camera noise.
pub struct Look {
    pub background: f64,
    pub albedo: f64,
    pub ambient: f64,
    /// Light direction angle from the camera axis towards -x (light from
    /// the left), degrees: 90 is grazing.
    pub light_deg: f64,
    pub blur_sigma: f64,
    pub noise_sigma: f64,
    pub seed: u64,
    /// Background gradient, grey levels per px along +x from the image
    /// centre (uneven black cloth, vignetting).
    pub background_ramp: f64,
}
impl Look {
    /// The brief's side-lit case: background 12, shaded side ~30, lit side
    /// ~190, sensor noise sigma 3.
    pub fn side_lit(blur_sigma: f64, seed: u64) -> Self {
        Look {
            background: 12.0,
            albedo: 200.0,
            ambient: 0.15,
            light_deg: 70.0,
            blur_sigma,
            noise_sigma: 3.0,
            seed,
            background_ramp: 0.0,
        }
    }
    pub fn flat(level: f64, blur_sigma: f64, noise_sigma: f64, seed: u64) -> Self {
        Look {
            background: 12.0,
            albedo: level,
            ambient: 1.0,
            light_deg: 0.0,
            blur_sigma,
            noise_sigma,
            seed,
            background_ramp: 0.0,
        }
    }
    pub fn object_grey(&self, n: [f64; 3]) -> f64 {
        let a = self.light_deg.to_radians();
        let l = [-a.sin(), 0.0, a.cos()];
        let d = (n[0] * l[0] + n[1] * l[1] + n[2] * l[2]).max(0.0);
        self.albedo * (self.ambient + (1.0 - self.ambient) * d).min(1.0)
    }
}

pub struct Photo {
    pub grey: Grey,
    /// Exact coverage of each pixel (before blur).
    pub coverage: Vec<f64>,
    /// Sum of coverage: the true area in px^2.
    pub area: f64,
}

/// Renders with 8x8 supersampling near the outline.
pub fn render(w: usize, h: usize, shape: &dyn Shape, look: &Look) -> Photo {
    const S: usize = 8;
    let mut img = vec![0f64; w * h];
    let mut coverage = vec![0f64; w * h];
    for j in 0..h {
        for i in 0..w {
            let (xc, yc) = (i as f64 + 0.5, j as f64 + 0.5);
            let (cov, obj) = if shape.far_from_edge(xc, yc) {
                if shape.inside(xc, yc) {
                    (1.0, look.object_grey(shape.normal(xc, yc)))
                } else {
                    (0.0, 0.0)
                }
            } else {
                let (mut c, mut o) = (0usize, 0f64);
                for sj in 0..S {
                    for si in 0..S {
                        let x = i as f64 + (si as f64 + 0.5) / S as f64;
                        let y = j as f64 + (sj as f64 + 0.5) / S as f64;
                        if shape.inside(x, y) {
                            c += 1;
                            o += look.object_grey(shape.normal(x, y));
                        }
                    }
                }
                let cov = c as f64 / (S * S) as f64;
                (cov, if c > 0 { o / c as f64 } else { 0.0 })
            };
            coverage[j * w + i] = cov;
            let bg = look.background + look.background_ramp * (i as f64 + 0.5 - w as f64 / 2.0);
            img[j * w + i] = cov * obj + (1.0 - cov) * bg;
        }
    }
    if look.blur_sigma > 0.0 {
        img = gaussian_blur(&img, w, h, look.blur_sigma);
    }
    let mut rng = Rng::new(look.seed);
    let data = img.iter().map(|&v| (v + look.noise_sigma * rng.gauss()).round().clamp(0.0, 255.0) as u8).collect();
    let area = coverage.iter().sum();
    Photo { grey: Grey { width: w, height: h, data }, coverage, area }
}

pub fn gaussian_blur(img: &[f64], w: usize, h: usize, sigma: f64) -> Vec<f64> {
    let r = (3.5 * sigma).ceil() as i64;
    let k: Vec<f64> = (-r..=r).map(|d| (-(d * d) as f64 / (2.0 * sigma * sigma)).exp()).collect();
    let s: f64 = k.iter().sum();
    let k: Vec<f64> = k.iter().map(|v| v / s).collect();
    // Rows, then columns: the same pass with the pixel and line steps swapped.
    let rows = blur_pass(img, w, h, 1, w, &k);
    blur_pass(&rows, h, w, w, 1, &k)
}

/// Blurs each of `lines` lines of `len` samples (`step` apart, lines
/// `stride` apart) with the centred kernel `k`, edges clamped.
fn blur_pass(src: &[f64], len: usize, lines: usize, step: usize, stride: usize, k: &[f64]) -> Vec<f64> {
    let r = k.len() / 2;
    let mut out = vec![0f64; src.len()];
    for l in 0..lines {
        for i in 0..len {
            let acc: f64 = k
                .iter()
                .enumerate()
                .map(|(t, kv)| kv * src[l * stride + (i + t).saturating_sub(r).min(len - 1) * step])
                .sum();
            out[l * stride + i * step] = acc;
        }
    }
    out
}

/// Bilinear sample of a per-pixel field (values at pixel centres) at a
/// continuous point.
pub fn bilinear(f: &[f32], w: usize, h: usize, x: f64, y: f64) -> f64 {
    let (fx, fy) = (x - 0.5, y - 0.5);
    let (x0, y0) = (fx.floor().clamp(0.0, w as f64 - 2.0), fy.floor().clamp(0.0, h as f64 - 2.0));
    let (tx, ty) = (fx - x0, fy - y0);
    let (x0, y0) = (x0 as usize, y0 as usize);
    let v = |xx: usize, yy: usize| f[yy * w + xx] as f64;
    (1.0 - ty) * ((1.0 - tx) * v(x0, y0) + tx * v(x0 + 1, y0))
        + ty * ((1.0 - tx) * v(x0, y0 + 1) + tx * v(x0 + 1, y0 + 1))
}

/// Radius of the zero level set of `sdf` along the ray from (cx, cy) at
/// angle `theta` (radians, 0 = +x), searched outward from r0 - 5 to r0 + 5.
pub fn zero_radius(sdf: &[f32], w: usize, h: usize, cx: f64, cy: f64, theta: f64, r0: f64) -> f64 {
    let at = |r: f64| bilinear(sdf, w, h, cx + r * theta.cos(), cy + r * theta.sin());
    let step = 0.02;
    let mut r = r0 - 5.0;
    let mut prev = at(r);
    while r < r0 + 5.0 {
        let next = at(r + step);
        if prev >= 0.0 && next < 0.0 {
            return r + step * prev / (prev - next);
        }
        prev = next;
        r += step;
    }
    f64::NAN
}

/// Radius errors of the zero level set of `sdf` against a disk of radius
/// `r` at (cx, cy), over `n` rays in the sector |theta - centre| <= half.
#[allow(clippy::too_many_arguments)] // a test helper; the names document the call sites
pub fn radius_errors(
    sdf: &[f32],
    w: usize,
    h: usize,
    cx: f64,
    cy: f64,
    r: f64,
    centre: f64,
    half: f64,
    n: usize,
) -> (f64, f64) {
    let (mut sum, mut max) = (0.0, 0.0f64);
    for k in 0..n {
        let th = centre - half + 2.0 * half * (k as f64 + 0.5) / n as f64;
        let e = zero_radius(sdf, w, h, cx, cy, th, r) - r;
        sum += e;
        max = max.max(e.abs());
    }
    (sum / n as f64, max)
}

/// Effective radius of the region {sdf > 0} (bilinear, 16x16 samples per
/// pixel) within the sector |theta - centre| <= half of a disk centred at
/// (cx, cy) with nominal radius r: the volume-relevant boundary position.
#[allow(clippy::too_many_arguments)] // a test helper; the names document the call sites
pub fn positive_radius(sdf: &[f32], w: usize, h: usize, cx: f64, cy: f64, r: f64, centre: f64, half: f64) -> f64 {
    use std::f64::consts::PI;
    let s = 11usize;
    let (ri, ro) = (r - 6.0, r + 6.0);
    let mut inside = 0usize;
    let n = (2.0 * ro * s as f64) as usize;
    for j in 0..n {
        let y = cy - ro + (j as f64 + 0.5) / s as f64;
        for i in 0..n {
            let x = cx - ro + (i as f64 + 0.5) / s as f64;
            let (dx, dy) = (x - cx, y - cy);
            let d = (dx * dx + dy * dy).sqrt();
            if d <= ri || d >= ro {
                continue;
            }
            let mut a = dy.atan2(dx) - centre;
            while a > PI {
                a -= 2.0 * PI;
            }
            while a < -PI {
                a += 2.0 * PI;
            }
            if a.abs() <= half && bilinear(sdf, w, h, x, y) > 0.0 {
                inside += 1;
            }
        }
    }
    let area = inside as f64 / (s * s) as f64 + half * ri * ri;
    (area / half).sqrt()
}
