//! The camera and turntable model shared by reconstruction and rendering.
//!
//! Conventions (DESIGN.md): right-handed, y up, millimetres; the turntable
//! top is y = 0 and its axis is x = z = 0 in the *turntable frame*. The
//! camera is a pinhole at (0, camera_height, distance) in the *world frame*,
//! looking towards -z: level by default, pitched down by `pitch_rad`
//! (rotation about x) and rolled by `roll_rad` (about the optical axis),
//! with radial lens distortion `k1`, `k2` on normalised image coordinates
//! (barrel when negative) and its principal point at `principal` (the image
//! centre for a photo).
//!
//! Image coordinates are continuous pixels: u to the right, v down; pixel
//! (i, j) covers [i, i+1) x [j, j+1), so its centre is (i + 0.5, j + 0.5) and
//! the image centre is (width / 2, height / 2).
//!
//! View k is taken after the object turned by theta_k (k * 360 / N degrees
//! on a perfect table, see [`Turn`]); counter-clockwise seen from above is a
//! positive rotation about +y. A real turntable is rarely exactly on the
//! optical axis: its base sits at world x = `axis_offset_mm`, and it may lean
//! by `axis_tilt_rad` in the image plane (a rotation about the world z axis
//! through the base). Turntable frame to world:
//! `world = T(offset) * Rz(tilt) * Ry(theta_k) * p`.
//!
//! The camera frame: `right`, `up` and `back` are unit world vectors (the
//! camera looks along `-back`). Level: (1,0,0), (0,1,0), (0,0,1). Pitch phi
//! turns the view down: back = (0, sin phi, cos phi), up = (0, cos phi,
//! -sin phi). Roll rho then turns right and up about the optical axis:
//! right' = cos rho right + sin rho up, up' = -sin rho right + cos rho up, so
//! with a positive roll a world-vertical line leans with its top to the
//! right in the image.

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// Pinhole: focal length in pixels, horizontal distance from the lens to
    /// the turntable axis in mm.
    Pinhole { focal_px: f64, distance_mm: f64 },
    /// Parallel projection (the thesis model): constant scale.
    Orthographic { mm_per_px: f64 },
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    Ccw,
    Cw,
}

impl Direction {
    pub fn sign(self) -> f64 {
        match self {
            Direction::Ccw => 1.0,
            Direction::Cw => -1.0,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Direction::Ccw => "ccw",
            Direction::Cw => "cw",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Image size in pixels.
    pub width: usize,
    pub height: usize,
    pub projection: Projection,
    /// Height of the lens above the turntable plane, mm.
    pub camera_height_mm: f64,
    /// World x of the turntable axis where it meets the turntable plane, mm.
    pub axis_offset_mm: f64,
    /// Lean of the turntable axis in the image plane, radians (positive leans
    /// its top towards -x, i.e. to the left in the image).
    pub axis_tilt_rad: f64,
    /// Downward pitch of the optical axis, radians (0: level).
    pub pitch_rad: f64,
    /// Roll about the optical axis, radians (positive: verticals lean with
    /// their tops to the right in the image).
    pub roll_rad: f64,
    /// Radial distortion: a normalised point at radius r is imaged at
    /// r (1 + k1 r^2 + k2 r^4). Barrel when k1 < 0.
    pub k1: f64,
    pub k2: f64,
    /// Principal point (px).
    pub principal: [f64; 2],
}

/// A point seen by the camera: image position and depth along the optical
/// axis (mm; infinite for the orthographic camera).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projected {
    pub u: f64,
    pub v: f64,
    pub depth: f64,
}

/// Rotation of the object for one view, precomputed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewPose {
    pub cos: f64,
    pub sin: f64,
}

impl ViewPose {
    /// View `view` of `views` evenly spaced over one turn.
    pub fn new(view: usize, views: usize, direction: Direction) -> Self {
        ViewPose::from_angle(direction.sign() * view as f64 * std::f64::consts::TAU / views.max(1) as f64)
    }
    /// The object turned by `theta` radians (counter-clockwise from above).
    pub fn from_angle(theta: f64) -> Self {
        ViewPose { cos: theta.cos(), sin: theta.sin() }
    }
    /// Ry(theta) applied to a turntable-frame point.
    #[inline]
    pub fn rotate(&self, p: [f64; 3]) -> [f64; 3] {
        [p[0] * self.cos + p[2] * self.sin, p[1], -p[0] * self.sin + p[2] * self.cos]
    }
    /// Inverse rotation.
    #[inline]
    pub fn unrotate(&self, p: [f64; 3]) -> [f64; 3] {
        [p[0] * self.cos - p[2] * self.sin, p[1], p[0] * self.sin + p[2] * self.cos]
    }
}

/// The turn angle of every view, radians, counter-clockwise seen from above
/// positive (so a clockwise set has decreasing angles). A perfect table
/// turns by 360/N degrees per view; a hand-turned one by a degree or two
/// more or less, which calibration estimates.
#[derive(Clone, Debug, PartialEq)]
pub struct Turn {
    pub angles_rad: Vec<f64>,
}

impl Turn {
    /// N views evenly spaced over one full turn.
    pub fn uniform(views: usize, direction: Direction) -> Self {
        Turn::with_step(views, std::f64::consts::TAU / views.max(1) as f64, direction)
    }
    /// N views `step_rad` apart (a set that turns more or less than once).
    pub fn with_step(views: usize, step_rad: f64, direction: Direction) -> Self {
        Turn { angles_rad: (0..views).map(|k| direction.sign() * step_rad * k as f64).collect() }
    }
    pub fn len(&self) -> usize {
        self.angles_rad.len()
    }
    pub fn is_empty(&self) -> bool {
        self.angles_rad.is_empty()
    }
    /// The pose of view k (identity beyond the last view).
    pub fn pose(&self, k: usize) -> ViewPose {
        ViewPose::from_angle(self.angles_rad.get(k).copied().unwrap_or(0.0))
    }
    /// The direction the angles run (ccw when they increase on the whole).
    pub fn direction(&self) -> Direction {
        match (self.angles_rad.first(), self.angles_rad.last()) {
            (Some(a), Some(b)) if b < a => Direction::Cw,
            _ => Direction::Ccw,
        }
    }
    /// Angles in degrees, for reports.
    pub fn degrees(&self) -> Vec<f64> {
        self.angles_rad.iter().map(|a| a.to_degrees()).collect()
    }
}

/// The camera's axes and constants, computed once for hot loops (the
/// renderer casts millions of rays; [`Camera::frame`] does the trigonometry).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    pub right: [f64; 3],
    pub up: [f64; 3],
    pub back: [f64; 3],
    /// Lens centre, world frame (orthographic: the point the principal ray
    /// passes through at the turntable axis's depth).
    pub centre: [f64; 3],
    pub projection: Projection,
    pub principal: [f64; 2],
    pub k1: f64,
    pub k2: f64,
    pub tilt_sin: f64,
    pub tilt_cos: f64,
    pub axis_offset_mm: f64,
    /// True when pitch, roll and distortion are all zero (the fast path).
    pub level: bool,
}

#[inline]
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Forward radial distortion factor at squared radius r2.
#[inline]
fn distortion(k1: f64, k2: f64, r2: f64) -> f64 {
    1.0 + r2 * (k1 + k2 * r2)
}

/// Undistort a normalised image point: the (x, y) whose distorted image is
/// (xd, yd). Newton on the radius; mild distortion converges in a few steps.
fn undistort(k1: f64, k2: f64, xd: f64, yd: f64) -> (f64, f64) {
    if k1 == 0.0 && k2 == 0.0 {
        return (xd, yd);
    }
    let rd = (xd * xd + yd * yd).sqrt();
    if rd < 1e-15 {
        return (xd, yd);
    }
    let mut r = rd;
    for _ in 0..20 {
        let r2 = r * r;
        let f = r * distortion(k1, k2, r2) - rd;
        let df = 1.0 + 3.0 * k1 * r2 + 5.0 * k2 * r2 * r2;
        if df.abs() < 1e-12 {
            break;
        }
        let step = f / df;
        r -= step;
        if step.abs() < 1e-14 {
            break;
        }
    }
    let s = r / rd;
    (xd * s, yd * s)
}

impl Frame {
    /// Turntable frame (already rotated for the view) to world frame.
    #[inline]
    pub fn table_to_world(&self, p: [f64; 3]) -> [f64; 3] {
        let (s, c) = (self.tilt_sin, self.tilt_cos);
        [p[0] * c - p[1] * s + self.axis_offset_mm, p[0] * s + p[1] * c, p[2]]
    }

    /// World frame to turntable frame (not un-rotated for the view).
    #[inline]
    pub fn world_to_table(&self, w: [f64; 3]) -> [f64; 3] {
        let (s, c) = (self.tilt_sin, self.tilt_cos);
        let x = w[0] - self.axis_offset_mm;
        [x * c + w[1] * s, -x * s + w[1] * c, w[2]]
    }

    /// Project a world point.
    #[inline]
    pub fn project_world(&self, w: [f64; 3]) -> Projected {
        let q = [w[0] - self.centre[0], w[1] - self.centre[1], w[2] - self.centre[2]];
        let (xc, yc, zc) =
            if self.level { (q[0], q[1], q[2]) } else { (dot(self.right, q), dot(self.up, q), dot(self.back, q)) };
        match self.projection {
            Projection::Pinhole { focal_px, .. } => {
                let depth = -zc;
                let (mut xn, mut yn) = (xc / depth, yc / depth);
                if self.k1 != 0.0 || self.k2 != 0.0 {
                    let s = distortion(self.k1, self.k2, xn * xn + yn * yn);
                    xn *= s;
                    yn *= s;
                }
                Projected { u: self.principal[0] + focal_px * xn, v: self.principal[1] - focal_px * yn, depth }
            }
            Projection::Orthographic { mm_per_px } => Projected {
                u: self.principal[0] + xc / mm_per_px,
                v: self.principal[1] - yc / mm_per_px,
                depth: f64::INFINITY,
            },
        }
    }

    /// Project a point given in the turntable frame at view 0, seen in the
    /// view whose pose is `pose`.
    #[inline]
    pub fn project(&self, p: [f64; 3], pose: &ViewPose) -> Projected {
        self.project_world(self.table_to_world(pose.rotate(p)))
    }

    /// Camera-frame direction (x right, y up, z back) to world.
    #[inline]
    fn dir_to_world(&self, x: f64, y: f64, z: f64) -> [f64; 3] {
        if self.level {
            return [x, y, z];
        }
        let (r, u, b) = (self.right, self.up, self.back);
        [x * r[0] + y * u[0] + z * b[0], x * r[1] + y * u[1] + z * b[1], x * r[2] + y * u[2] + z * b[2]]
    }

    /// The ray through image point (u, v), in the world frame: (origin, unit
    /// direction). For the orthographic camera the origin lies 10 m behind
    /// the principal plane.
    #[inline]
    pub fn ray_world(&self, u: f64, v: f64) -> ([f64; 3], [f64; 3]) {
        match self.projection {
            Projection::Pinhole { focal_px, .. } => {
                let (xn, yn) = undistort(
                    self.k1,
                    self.k2,
                    (u - self.principal[0]) / focal_px,
                    -(v - self.principal[1]) / focal_px,
                );
                let n = (xn * xn + yn * yn + 1.0).sqrt();
                (self.centre, self.dir_to_world(xn / n, yn / n, -1.0 / n))
            }
            Projection::Orthographic { mm_per_px } => {
                let x = (u - self.principal[0]) * mm_per_px;
                let y = -(v - self.principal[1]) * mm_per_px;
                let off = self.dir_to_world(x, y, 10_000.0);
                (
                    [self.centre[0] + off[0], self.centre[1] + off[1], self.centre[2] + off[2]],
                    self.dir_to_world(0.0, 0.0, -1.0),
                )
            }
        }
    }

    /// The ray through (u, v) in the turntable frame at view 0 for `pose`.
    #[inline]
    pub fn ray(&self, u: f64, v: f64, pose: &ViewPose) -> ([f64; 3], [f64; 3]) {
        let (o, d) = self.ray_world(u, v);
        let o_t = pose.unrotate(self.world_to_table(o));
        // Directions: rotate without the translation.
        let (s, c) = (self.tilt_sin, self.tilt_cos);
        let d_t = [d[0] * c + d[1] * s, -d[0] * s + d[1] * c, d[2]];
        (o_t, pose.unrotate(d_t))
    }
}

impl Camera {
    /// A level, distortion-free camera with its principal point at the image
    /// centre and the turntable axis on the optical axis.
    pub fn new(width: usize, height: usize, projection: Projection, camera_height_mm: f64) -> Self {
        Camera {
            width,
            height,
            projection,
            camera_height_mm,
            axis_offset_mm: 0.0,
            axis_tilt_rad: 0.0,
            pitch_rad: 0.0,
            roll_rad: 0.0,
            k1: 0.0,
            k2: 0.0,
            principal: [width as f64 / 2.0, height as f64 / 2.0],
        }
    }

    #[inline]
    pub fn cx(&self) -> f64 {
        self.principal[0]
    }
    #[inline]
    pub fn cy(&self) -> f64 {
        self.principal[1]
    }

    /// True when the camera is level and distortion-free (what the
    /// reconstruction works with after `rectify`).
    pub fn is_level(&self) -> bool {
        self.pitch_rad == 0.0 && self.roll_rad == 0.0 && self.k1 == 0.0 && self.k2 == 0.0
    }

    /// Focal length in pixels (None for orthographic).
    pub fn focal_px(&self) -> Option<f64> {
        match self.projection {
            Projection::Pinhole { focal_px, .. } => Some(focal_px),
            Projection::Orthographic { .. } => None,
        }
    }

    /// Distance from the lens to the axis, mm (None for orthographic).
    pub fn distance_mm(&self) -> Option<f64> {
        match self.projection {
            Projection::Pinhole { distance_mm, .. } => Some(distance_mm),
            Projection::Orthographic { .. } => None,
        }
    }

    /// Millimetres per pixel at a depth (for pinhole) or everywhere (ortho).
    #[inline]
    pub fn mm_per_px_at(&self, depth: f64) -> f64 {
        match self.projection {
            Projection::Pinhole { focal_px, .. } => depth / focal_px,
            Projection::Orthographic { mm_per_px } => mm_per_px,
        }
    }

    /// Millimetres per pixel at the turntable axis.
    pub fn mm_per_px_at_axis(&self) -> f64 {
        match self.projection {
            Projection::Pinhole { focal_px, distance_mm } => distance_mm / focal_px,
            Projection::Orthographic { mm_per_px } => mm_per_px,
        }
    }

    /// The camera's axes and constants for hot loops.
    pub fn frame(&self) -> Frame {
        let (sp, cp) = self.pitch_rad.sin_cos();
        let (sr, cr) = self.roll_rad.sin_cos();
        let up0 = [0.0, cp, -sp];
        let right = [cr, sr * up0[1], sr * up0[2]];
        let up = [-sr, cr * up0[1], cr * up0[2]];
        let back = [0.0, sp, cp];
        let (ts, tc) = self.axis_tilt_rad.sin_cos();
        let centre = match self.projection {
            Projection::Pinhole { distance_mm, .. } => [0.0, self.camera_height_mm, distance_mm],
            Projection::Orthographic { .. } => [0.0, self.camera_height_mm, 0.0],
        };
        Frame {
            right,
            up,
            back,
            centre,
            projection: self.projection,
            principal: self.principal,
            k1: self.k1,
            k2: self.k2,
            tilt_sin: ts,
            tilt_cos: tc,
            axis_offset_mm: self.axis_offset_mm,
            level: self.pitch_rad == 0.0 && self.roll_rad == 0.0,
        }
    }

    /// Turntable frame (already rotated for the view) to world frame.
    #[inline]
    pub fn table_to_world(&self, p: [f64; 3]) -> [f64; 3] {
        self.frame().table_to_world(p)
    }

    /// World frame to turntable frame (not un-rotated for the view).
    #[inline]
    pub fn world_to_table(&self, w: [f64; 3]) -> [f64; 3] {
        self.frame().world_to_table(w)
    }

    /// Project a world point.
    #[inline]
    pub fn project_world(&self, w: [f64; 3]) -> Projected {
        self.frame().project_world(w)
    }

    /// Project a point given in the turntable frame at view 0, seen in the
    /// view whose pose is `pose`.
    #[inline]
    pub fn project(&self, p: [f64; 3], pose: &ViewPose) -> Projected {
        self.frame().project(p, pose)
    }

    /// The ray through image point (u, v), in the world frame.
    pub fn ray_world(&self, u: f64, v: f64) -> ([f64; 3], [f64; 3]) {
        self.frame().ray_world(u, v)
    }

    /// The ray through (u, v) in the turntable frame at view 0 for `pose`.
    pub fn ray(&self, u: f64, v: f64, pose: &ViewPose) -> ([f64; 3], [f64; 3]) {
        self.frame().ray(u, v, pose)
    }

    /// The level, distortion-free camera at the same lens position with the
    /// same focal length whose image holds everything this camera sees
    /// (principal point moved so nothing falls off the top or the left).
    /// `rectify` maps this camera's silhouettes into it; for a camera that
    /// is already level it is the camera itself.
    pub fn level_equivalent(&self) -> Camera {
        if self.is_level() {
            return *self;
        }
        let mut level = Camera { pitch_rad: 0.0, roll_rad: 0.0, k1: 0.0, k2: 0.0, principal: [0.0, 0.0], ..*self };
        // Map the border of this image into the level image plane.
        let (mut u0, mut u1, mut v0, mut v1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
        let (w, h) = (self.width as f64, self.height as f64);
        let steps = 32;
        let me = self.frame();
        let lv = level.frame();
        for i in 0..=steps {
            let t = i as f64 / steps as f64;
            for (u, v) in [(t * w, 0.0), (t * w, h), (0.0, t * h), (w, t * h)] {
                if let Some((a, b)) = reproject(&me, &lv, u, v) {
                    u0 = u0.min(a);
                    u1 = u1.max(a);
                    v0 = v0.min(b);
                    v1 = v1.max(b);
                }
            }
        }
        if !(u0.is_finite() && v0.is_finite() && u1 > u0 && v1 > v0) {
            return Camera { principal: self.principal, ..level };
        }
        level.width = (u1 - u0).ceil().max(1.0) as usize;
        level.height = (v1 - v0).ceil().max(1.0) as usize;
        level.principal = [-u0.floor(), -v0.floor()];
        level
    }
}

/// Where the ray through pixel (u, v) of the camera `from` meets the image
/// of the camera `to`, both with the same lens centre (a pure rotation, so
/// the depth of the scene does not matter). None behind `to`.
pub fn reproject(from: &Frame, to: &Frame, u: f64, v: f64) -> Option<(f64, f64)> {
    let (o, d) = from.ray_world(u, v);
    // A point far along the ray; both cameras share the centre, so the
    // direction alone decides (pinhole). Orthographic: the ray's point at
    // the axis depth.
    let far = match from.projection {
        Projection::Pinhole { distance_mm, .. } => distance_mm.max(1.0) * 1.0e3,
        Projection::Orthographic { .. } => 10_000.0,
    };
    let p = [o[0] + far * d[0], o[1] + far * d[1], o[2] + far * d[2]];
    let q = to.project_world(p);
    (q.depth > 0.0 && q.u.is_finite() && q.v.is_finite()).then_some((q.u, q.v))
}

/// Focal length in pixels from EXIF FocalLengthIn35mmFilm (CIPA DC-008: the
/// 35 mm equivalent is defined on the 43.27 mm diagonal of a 36 x 24 mm frame).
pub fn focal_px_from_35mm(focal_35mm: f64, width_px: usize, height_px: usize) -> f64 {
    let diag = ((width_px * width_px + height_px * height_px) as f64).sqrt();
    focal_35mm / CIPA_DIAGONAL_MM * diag
}

/// The diagonal of a 36 x 24 mm frame, mm (CIPA DC-008's 35 mm equivalent).
pub const CIPA_DIAGONAL_MM: f64 = 43.266_615_305_567_87;

#[cfg(test)]
mod tests {
    use super::*;

    fn cam() -> Camera {
        Camera {
            axis_offset_mm: 5.0,
            axis_tilt_rad: 0.01,
            ..Camera::new(640, 480, Projection::Pinhole { focal_px: 800.0, distance_mm: 700.0 }, 150.0)
        }
    }

    fn posed() -> Camera {
        Camera { pitch_rad: 6f64.to_radians(), roll_rad: 1.5f64.to_radians(), k1: -0.08, k2: 0.01, ..cam() }
    }

    fn ray_distance(c: &Camera, p: [f64; 3], pose: &ViewPose) -> f64 {
        let q = c.project(p, pose);
        let (o, d) = c.ray(q.u, q.v, pose);
        let w = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        let t = w[0] * d[0] + w[1] * d[1] + w[2] * d[2];
        let r = [w[0] - t * d[0], w[1] - t * d[1], w[2] - t * d[2]];
        (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt()
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn ray_passes_through_the_projected_point() {
        let pose = ViewPose::new(7, 36, Direction::Ccw);
        for c in [cam(), posed()] {
            let dist = ray_distance(&c, [30.0, 80.0, -20.0], &pose);
            assert!(dist < 1e-8, "{dist}");
        }
        let ortho = Camera { projection: Projection::Orthographic { mm_per_px: 0.4 }, ..posed() };
        let dist = ray_distance(&Camera { k1: 0.0, k2: 0.0, ..ortho }, [30.0, 80.0, -20.0], &pose);
        assert!(dist < 1e-8, "{dist}");
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn ccw_seen_from_above_moves_front_point_to_the_right() {
        // A point at +x (right) turning counter-clockwise seen from above
        // goes towards -z (away from the camera).
        let pose = ViewPose::new(1, 4, Direction::Ccw);
        let p = pose.rotate([1.0, 0.0, 0.0]);
        assert!((p[2] + 1.0).abs() < 1e-12 && p[0].abs() < 1e-12);
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn axis_line_in_image_has_the_tilt_slope() {
        let c = cam();
        let a = c.project_world(c.table_to_world([0.0, 0.0, 0.0]));
        let b = c.project_world(c.table_to_world([0.0, 300.0, 0.0]));
        let slope = (b.u - a.u) / (b.v - a.v);
        assert!((slope - c.axis_tilt_rad.tan()).abs() < 1e-12);
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn pitch_moves_the_scene_up_and_roll_leans_verticals_right() {
        let level = Camera::new(640, 480, Projection::Pinhole { focal_px: 800.0, distance_mm: 700.0 }, 150.0);
        let down = Camera { pitch_rad: 5f64.to_radians(), ..level };
        let p = level.project_world([0.0, 150.0, 0.0]);
        let q = down.project_world([0.0, 150.0, 0.0]);
        // A point level with the lens is at the principal point of a level
        // camera and f tan(phi) above it when the camera looks down.
        assert!((p.v - 240.0).abs() < 1e-9);
        assert!((q.v - (240.0 - 800.0 * 5f64.to_radians().tan())).abs() < 1e-9, "{}", q.v);
        let rolled = Camera { roll_rad: 2f64.to_radians(), ..level };
        let a = rolled.project_world([0.0, 0.0, 0.0]);
        let b = rolled.project_world([0.0, 300.0, 0.0]);
        assert!(b.u > a.u && b.v < a.v);
        let lean = ((b.u - a.u) / (a.v - b.v)).atan().to_degrees();
        assert!((lean - 2.0).abs() < 0.05, "{lean}");
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn barrel_distortion_pulls_points_in_and_undistort_inverts_it() {
        let straight = cam();
        let barrel = Camera { k1: -0.1, ..straight };
        let w = [120.0, 40.0, 0.0];
        let a = straight.project_world(w);
        let b = barrel.project_world(w);
        assert!((b.u - 320.0).abs() < (a.u - 320.0).abs());
        for (xd, yd) in [(0.3, -0.2), (0.0, 0.45), (-0.5, 0.1)] {
            let (x, y) = undistort(-0.1, 0.02, xd, yd);
            let s = distortion(-0.1, 0.02, x * x + y * y);
            assert!((x * s - xd).abs() < 1e-12 && (y * s - yd).abs() < 1e-12);
        }
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn the_level_equivalent_sees_every_point_where_its_ray_goes() {
        let c = posed();
        let l = c.level_equivalent();
        assert!(l.is_level());
        // Every pixel of the posed camera lands inside the level image.
        let (cf, lf) = (c.frame(), l.frame());
        for (u, v) in [(0.0, 0.0), (640.0, 0.0), (0.0, 480.0), (640.0, 480.0), (320.0, 240.0)] {
            let (a, b) = reproject(&cf, &lf, u, v).expect("in front");
            assert!(a >= -1.0 && a <= l.width as f64 + 1.0 && b >= -1.0 && b <= l.height as f64 + 1.0, "{a} {b}");
        }
        // A world point projects consistently: through the posed camera and
        // reprojection, or straight into the level one.
        let w = [40.0, 20.0, 30.0];
        let p = c.project_world(w);
        let (a, b) = reproject(&cf, &lf, p.u, p.v).expect("in front");
        let q = l.project_world(w);
        assert!((a - q.u).abs() < 1e-6 && (b - q.v).abs() < 1e-6, "{a} {b} vs {} {}", q.u, q.v);
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn turns_even_and_stepped() {
        let t = Turn::uniform(4, Direction::Cw);
        assert_eq!(t.direction(), Direction::Cw);
        assert!((t.angles_rad[1] + std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        let s = Turn::with_step(16, 23.5f64.to_radians(), Direction::Ccw);
        assert!((s.degrees()[15] - 352.5).abs() < 1e-9);
        let p = s.pose(3);
        assert!((p.cos - (3.0 * 23.5f64).to_radians().cos()).abs() < 1e-12);
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn cipa_focal_length() {
        // A 36 x 24 mm frame at 3600 x 2400 px: 100 px per mm, 50 mm -> 5000 px.
        let f = focal_px_from_35mm(50.0, 3600, 2400);
        assert!((f - 5000.0).abs() < 1e-6, "{f}");
    }
}
