//! Turntable photo renderer: photos of a known solid, with the exact truth.
//!
//! Used by the analytic accuracy tests, the validation benchmark and the
//! bundled sample. Every ray comes from the shared camera's [`Frame::ray`]
//! and every bounding box and mesh vertex is projected with
//! [`Frame::project`] (`recon/src/camera.rs`: pitch, roll, lens distortion,
//! axis offset and tilt, per-view turn angles), so the renderer and the
//! reconstruction cannot disagree about the camera.
//!
//! - Solids ([`Solid`]) live in the turntable frame at view 0: y up, base on
//!   y = 0, axis x = z = 0. Analytic cylinders, frustums and ellipsoids are
//!   ray-cast exactly; closed meshes through a BVH ([`bvh`]).
//! - [`render`] draws the scene of one view: the model with Lambert shading
//!   from a light fixed in the world ([`light`]) plus ambient, optionally
//!   the turntable disc under it ([`disc`]) with the model's soft shadow
//!   ([`shadow`]), in front of a flat grey background or a coloured wall or
//!   cloth ([`background`]); edge pixels supersampled (partial coverage
//!   like a real lens), optional Gaussian blur.
//! - [`photo`] turns the scene into the photo: vignetting ([`vignette`]),
//!   per-photo exposure and white balance ([`exposure`]), seeded Gaussian
//!   sensor noise, 8 bit grey or RGB. Deterministic for a given seed and
//!   view, whatever the thread count.
//! - [`turn`] makes hand-turned tables: per-view angle errors, other steps.
//! - [`encode`] writes JPEG and PNG with EXIF (FocalLengthIn35mmFilm and
//!   Orientation).
//! - [`solid::prepare_limb`] closes an OpenLimbTT skin into a standing solid;
//!   [`truth::truth`] measures the exact answer; [`openlimb`] finds the
//!   shapes.

// `!(x > 0.0)` is used on purpose: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod background;
pub mod bvh;
pub mod disc;
pub mod encode;
pub mod exposure;
pub mod fixtures;
pub mod light;
pub mod openlimb;
pub mod photo;
pub mod raster;
pub mod render;
pub mod shadow;
pub mod shapes;
pub mod solid;
pub mod truth;
pub mod truth_file;
pub mod turn;
pub mod vignette;

pub use background::Backdrop;
pub use disc::Disc;
pub use exposure::{Exposure, PhotoGains};
pub use light::Light;
pub use photo::{render_photo, render_view, render_view_rgb, Image};
use recon::camera::{Camera, Direction, Frame, Turn, ViewPose};
use recon::error::{ReconError, Result};
use recon::grid::Mesh;
pub use render::{render_scene, render_view_f32, Linear};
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

impl MeshSolid {
    /// Distance along the ray (o, d) to the plane of triangle `tri` (where
    /// the visibility rasteriser says the ray meets it).
    pub fn hit_t(&self, tri: usize, o: [f64; 3], d: [f64; 3]) -> f64 {
        let Some(t) = self.mesh.triangles.get(tri) else { return f64::INFINITY };
        let (a, b, c) = (self_p(&self.mesh, t[0]), self_p(&self.mesh, t[1]), self_p(&self.mesh, t[2]));
        let n = shapes::cross(shapes::sub(b, a), shapes::sub(c, a));
        let den = shapes::dot(n, d);
        if den == 0.0 {
            return f64::INFINITY;
        }
        shapes::dot(n, shapes::sub(a, o)) / den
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

    /// Whether the ray (origin, unit direction) meets the solid at all (a
    /// shadow ray: meshes stop at the first triangle found).
    pub fn occludes(&self, o: [f64; 3], d: [f64; 3]) -> bool {
        match self {
            Solid::Mesh(m) => m.bvh.occluded(o, d),
            other => other.intersect(o, d).is_some(),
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

#[derive(Clone, Debug, PartialEq)]
pub struct RenderSettings {
    pub camera: Camera,
    pub views: usize,
    pub direction: Direction,
    /// The exact turn of every view (a hand-turned table, a step other than
    /// 360/N: see [`turn`]); None: `views` evenly over one turn in
    /// `direction`, as a motorised table.
    pub turn: Option<Turn>,
    pub light: Light,
    /// Fraction of the albedo lit by ambient light (0..1); the rest is Lambert.
    pub ambient: f64,
    /// Surface reflectance 0..1 (255 * albedo is the brightest grey).
    pub albedo: f64,
    /// The model's colour: reflectance per channel relative to `albedo`
    /// (`tint::PLASTER`, `tint::SKIN`; [1, 1, 1] is grey).
    pub model_colour: [f64; 3],
    /// Grey level of the flat background when there is no `backdrop`.
    pub background: f64,
    /// A wall or cloth of any colour, gradient and texture; None: flat grey
    /// at `background`, as before.
    pub backdrop: Option<Backdrop>,
    /// The turntable disc under the model; None: the table is not drawn.
    pub disc: Option<Disc>,
    /// Shadows of the model on the disc (soft, from the light's size).
    pub shadows: bool,
    /// Corner darkening of the lens (0.25: the corners lose 25 %); 0: none.
    pub vignette: f64,
    /// Per-photo auto exposure and white balance.
    pub exposure: Exposure,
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
    /// edge supersampling, no blur, no noise; no disc, no backdrop, no
    /// vignetting, constant exposure (the kind photos of before issue 8).
    pub fn new(camera: Camera) -> Self {
        RenderSettings {
            camera,
            views: 36,
            direction: Direction::Ccw,
            turn: None,
            light: Light::front(),
            ambient: 0.15,
            albedo: 0.8,
            model_colour: [1.0; 3],
            background: 12.0,
            backdrop: None,
            disc: None,
            shadows: false,
            vignette: 0.0,
            exposure: Exposure::NONE,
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
        let within = |v: f64, lo: f64, hi: f64| v.is_finite() && v >= lo && v <= hi;
        if !within(c.pitch_rad.to_degrees(), -30.0, 30.0) {
            return Err(ReconError::parameter("pitch", "must be between -30 and 30 degrees"));
        }
        if !within(c.roll_rad.to_degrees(), -10.0, 10.0) {
            return Err(ReconError::parameter("roll", "must be between -10 and 10 degrees"));
        }
        if !within(c.k1, -0.5, 0.5) || !within(c.k2, -0.5, 0.5) {
            return Err(ReconError::parameter("lens distortion", "k1 and k2 must be between -0.5 and 0.5"));
        }
        if !distortion_is_one_to_one(c) {
            return Err(ReconError::parameter(
                "lens distortion",
                "this distortion folds the photo over itself before its corners (too strong for this focal length)",
            ));
        }
        if self.views == 0 || self.views > 3600 {
            return Err(ReconError::parameter("views", "must be between 1 and 3600"));
        }
        if let Some(t) = &self.turn {
            if t.len() != self.views {
                return Err(ReconError::parameter(
                    "turn angles",
                    format!("give one angle per view ({} angles for {} views)", t.len(), self.views),
                ));
            }
            if t.angles_rad.iter().any(|a| !a.is_finite()) {
                return Err(ReconError::parameter("turn angles", "must be numbers of degrees"));
            }
        }
        if !(0.0..=1.0).contains(&self.ambient) {
            return Err(ReconError::parameter("ambient", "must be between 0 and 1"));
        }
        if !(0.0..=1.0).contains(&self.albedo) {
            return Err(ReconError::parameter("albedo", "must be between 0 and 1"));
        }
        if !self.model_colour.iter().all(|&v| within(v, 0.0, 1.0)) {
            return Err(ReconError::parameter("model colour", "each channel must be between 0 and 1"));
        }
        let l = self.light.towards;
        if !(l.iter().all(|v| v.is_finite()) && (shapes::dot(l, l) - 1.0).abs() < 1e-6) {
            return Err(ReconError::parameter("light", "must be a unit direction"));
        }
        if !within(self.light.size_rad.to_degrees(), 0.0, 60.0) {
            return Err(ReconError::parameter("light size", "must be between 0 and 60 degrees"));
        }
        if let Some(b) = &self.backdrop {
            if !b.colour.iter().all(|&v| within(v, 0.0, 255.0)) {
                return Err(ReconError::parameter("background colour", "each channel must be between 0 and 255"));
            }
            if !within(b.gradient, -1.0, 1.0) {
                return Err(ReconError::parameter("background gradient", "must be between -1 and 1"));
            }
            if !within(b.cloth, 0.0, 3.0) {
                return Err(ReconError::parameter("cloth", "must be between 0 and 3"));
            }
        }
        if let Some(d) = &self.disc {
            if !within(d.radius_mm, 1.0, 5000.0) {
                return Err(ReconError::parameter("disc radius", "must be between 1 and 5000 mm"));
            }
            if !within(d.thickness_mm, 0.1, 500.0) {
                return Err(ReconError::parameter("disc thickness", "must be between 0.1 and 500 mm"));
            }
            if !d.colour.iter().all(|&v| within(v, 0.0, 1.0)) {
                return Err(ReconError::parameter("disc colour", "each channel must be between 0 and 1"));
            }
            let per_turn = 360.0 / d.marks_deg;
            if d.marks_deg != 0.0 && !(within(d.marks_deg, 1.0, 360.0) && (per_turn - per_turn.round()).abs() < 1e-9) {
                return Err(ReconError::parameter(
                    "disc marks",
                    "must be 0 or a whole fraction of 360 degrees (5, 10, 15, ...)",
                ));
            }
        }
        if !within(self.vignette, 0.0, 0.9) {
            return Err(ReconError::parameter("vignette", "must be between 0 and 0.9"));
        }
        if !within(self.exposure.gain, 0.0, 0.5) {
            return Err(ReconError::parameter("exposure", "must be between 0 and 0.5 (a relative gain change)"));
        }
        if !within(self.exposure.white_balance, 0.0, 0.3) {
            return Err(ReconError::parameter("white balance", "must be between 0 and 0.3 (a relative gain change)"));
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

    /// The pose of a view: the exact `turn` angle when given, otherwise
    /// `ViewPose::new` (even steps over one turn).
    pub fn pose(&self, view: usize) -> ViewPose {
        match &self.turn {
            Some(t) => t.pose(view),
            None => ViewPose::new(view, self.views, self.direction),
        }
    }

    /// The turn angle of every view, radians (what [`pose`](Self::pose) uses).
    pub fn angles_rad(&self) -> Vec<f64> {
        match &self.turn {
            Some(t) => t.angles_rad.clone(),
            // The very expression of `ViewPose::new`.
            None => (0..self.views)
                .map(|k| self.direction.sign() * k as f64 * std::f64::consts::TAU / self.views.max(1) as f64)
                .collect(),
        }
    }

    /// The gains of photo `view` (auto exposure and white balance).
    pub fn photo_gains(&self, view: usize) -> PhotoGains {
        self.exposure.photo(self.seed, view)
    }

    /// A scene with nothing but the model over a flat grey background (the
    /// photos of before issue 8): a model colour then tints the model's
    /// shading above the background level, exactly as it always did.
    pub fn is_plain_scene(&self) -> bool {
        self.backdrop.is_none() && self.disc.is_none()
    }

    /// Whether the scene itself has colour (so it is rendered in RGB).
    pub fn scene_has_colour(&self) -> bool {
        if self.is_plain_scene() {
            return false;
        }
        !neutral(self.model_colour)
            || self.backdrop.is_some_and(|b| !neutral(b.colour))
            || self.disc.is_some_and(|d| d.has_colour())
    }

    /// Whether the photos are RGB (anything coloured, or a white balance
    /// that changes); otherwise grey, as before.
    pub fn photo_has_colour(&self) -> bool {
        !neutral(self.model_colour) || self.scene_has_colour() || self.exposure.white_balance > 0.0
    }
}

fn neutral(c: [f64; 3]) -> bool {
    c[0] == c[1] && c[1] == c[2]
}

/// Radial distortion must be one-to-one out to the photo's corners, or a
/// pixel would have no single ray.
fn distortion_is_one_to_one(c: &Camera) -> bool {
    let Some(f) = c.focal_px() else { return true };
    if c.k1 == 0.0 && c.k2 == 0.0 {
        return true;
    }
    let (w, h) = (c.width as f64, c.height as f64);
    let corner = [(0.0, 0.0), (w, 0.0), (0.0, h), (w, h)]
        .iter()
        .map(|(u, v)| ((u - c.principal[0]).powi(2) + (v - c.principal[1]).powi(2)).sqrt() / f)
        .fold(0.0f64, f64::max);
    // Walk the undistorted radius out until its image passes the corner,
    // with the image radius growing all the way.
    let mut r = 0.0f64;
    let step = (corner / 2000.0).max(1e-6);
    while r < 10.0 {
        let r2 = r * r;
        if 1.0 + 3.0 * c.k1 * r2 + 5.0 * c.k2 * r2 * r2 <= 0.05 {
            return false;
        }
        if r * (1.0 + c.k1 * r2 + c.k2 * r2 * r2) >= corner {
            return true;
        }
        r += step;
    }
    false
}

/// The pixel rectangle [x0, x1) x [y0, y1) that can contain the solid in a
/// view (projected bounding box, padded by 2 px, clipped to the image).
pub fn projected_box(solid: &Solid, camera: &Camera, pose: &ViewPose) -> (usize, usize, usize, usize) {
    let (mn, mx) = solid.bounds();
    box_of_bounds(mn, mx, &camera.frame(), camera.width, camera.height, pose)
}

/// The pixel rectangle that can contain an axis-aligned box (turntable
/// frame) in a view: its corners projected (a pinhole maps the box into the
/// hull of their images); under lens distortion straight edges bow, so
/// points along every edge, padded by 2 px and clipped to the image. The
/// whole image when a corner is behind the camera.
pub fn box_of_bounds(
    mn: [f64; 3],
    mx: [f64; 3],
    frame: &Frame,
    width: usize,
    height: usize,
    pose: &ViewPose,
) -> (usize, usize, usize, usize) {
    let (mut u0, mut u1, mut v0, mut v1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    let corner = |i: usize| {
        [
            if i & 1 == 0 { mn[0] } else { mx[0] },
            if i & 2 == 0 { mn[1] } else { mx[1] },
            if i & 4 == 0 { mn[2] } else { mx[2] },
        ]
    };
    let distorted = frame.k1 != 0.0 || frame.k2 != 0.0;
    let mut points: Vec<[f64; 3]> = (0..8).map(corner).collect();
    if distorted {
        // The 12 edges join corners that differ in one bit.
        for a in 0..8 {
            for bit in [1, 2, 4] {
                if a & bit == 0 {
                    let (p, q) = (corner(a), corner(a | bit));
                    for s in 1..16 {
                        let t = s as f64 / 16.0;
                        points.push([p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2])]);
                    }
                }
            }
        }
    }
    for p in points {
        let q = frame.project(p, pose);
        if !(q.depth > 0.0) || !q.u.is_finite() || !q.v.is_finite() {
            return (0, width, 0, height);
        }
        u0 = u0.min(q.u);
        u1 = u1.max(q.u);
        v0 = v0.min(q.v);
        v1 = v1.max(q.v);
    }
    let clip = |x: f64, n: usize| -> usize { x.max(0.0).min(n as f64) as usize };
    (
        clip((u0 - 2.0).floor(), width),
        clip((u1 + 3.0).ceil(), width),
        clip((v0 - 2.0).floor(), height),
        clip((v1 + 3.0).ceil(), height),
    )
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

/// Standard normal quantiles at (i + 0.5) / 65536: a 16-bit random index
/// gives a Gaussian sample (tails cut at 4.3 sigma), much faster than
/// Box-Muller for 12-megapixel photos.
pub(crate) fn gauss_table() -> &'static [f32] {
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
    blur_pass(img, &mut tmp, w, h, &k, true);
    blur_pass(&tmp, img, w, h, &k, false);
}

/// One pass of the separable blur, along the rows (`along_x`) or the
/// columns; the kernel is centred, its length odd.
fn blur_pass(src: &[f32], dst: &mut [f32], w: usize, h: usize, k: &[f32], along_x: bool) {
    let r = k.len() / 2;
    let (len, step) = if along_x { (w, 1) } else { (h, w) };
    for y in 0..h {
        for x in 0..w {
            let (at, line0) = if along_x { (x, y * w) } else { (y, x) };
            let mut acc = 0.0;
            for (t, kv) in k.iter().enumerate() {
                let i = (at + t).saturating_sub(r).min(len - 1);
                acc += kv * src[line0 + i * step];
            }
            dst[y * w + x] = acc;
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
