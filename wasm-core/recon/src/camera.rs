//! The camera and turntable model shared by reconstruction and rendering.
//!
//! Conventions (DESIGN.md): right-handed, y up, millimetres; the turntable
//! top is y = 0 and its axis is x = z = 0 in the *turntable frame*. The
//! camera is a level pinhole at (0, camera_height, distance) in the *world
//! frame*, looking towards -z, principal point at the image centre.
//!
//! Image coordinates are continuous pixels: u to the right, v down; pixel
//! (i, j) covers [i, i+1) x [j, j+1), so its centre is (i + 0.5, j + 0.5) and
//! the principal point is (width / 2, height / 2).
//!
//! View k is taken after the object turned by theta_k = k * 360 / N degrees;
//! counter-clockwise seen from above is a positive rotation about +y.
//! A real turntable is rarely exactly on the optical axis: its base sits at
//! world x = `axis_offset_mm`, and it may lean by `axis_tilt_rad` in the image
//! plane (a rotation about the world z axis through the base). Turntable frame
//! to world: `world = T(offset) * Rz(tilt) * Ry(+-theta_k) * p`.

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Projection {
    /// Level pinhole: focal length in pixels, distance from the lens to the
    /// turntable axis in mm.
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
    /// Height of the optical axis above the turntable plane, mm.
    pub camera_height_mm: f64,
    /// World x of the turntable axis where it meets the turntable plane, mm.
    pub axis_offset_mm: f64,
    /// Lean of the turntable axis in the image plane, radians (positive leans
    /// its top towards -x, i.e. to the left in the image).
    pub axis_tilt_rad: f64,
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
    pub fn new(view: usize, views: usize, direction: Direction) -> Self {
        let theta = direction.sign() * view as f64 * std::f64::consts::TAU / views as f64;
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

impl Camera {
    #[inline]
    pub fn cx(&self) -> f64 {
        self.width as f64 / 2.0
    }
    #[inline]
    pub fn cy(&self) -> f64 {
        self.height as f64 / 2.0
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

    /// Turntable frame (already rotated for the view) to world frame.
    #[inline]
    pub fn table_to_world(&self, p: [f64; 3]) -> [f64; 3] {
        let (s, c) = self.axis_tilt_rad.sin_cos();
        [p[0] * c - p[1] * s + self.axis_offset_mm, p[0] * s + p[1] * c, p[2]]
    }

    /// World frame to turntable frame (not un-rotated for the view).
    #[inline]
    pub fn world_to_table(&self, w: [f64; 3]) -> [f64; 3] {
        let (s, c) = self.axis_tilt_rad.sin_cos();
        let x = w[0] - self.axis_offset_mm;
        [x * c + w[1] * s, -x * s + w[1] * c, w[2]]
    }

    /// Project a world point.
    #[inline]
    pub fn project_world(&self, w: [f64; 3]) -> Projected {
        match self.projection {
            Projection::Pinhole { focal_px, distance_mm } => {
                let depth = distance_mm - w[2];
                Projected {
                    u: self.cx() + focal_px * w[0] / depth,
                    v: self.cy() - focal_px * (w[1] - self.camera_height_mm) / depth,
                    depth,
                }
            }
            Projection::Orthographic { mm_per_px } => Projected {
                u: self.cx() + w[0] / mm_per_px,
                v: self.cy() - (w[1] - self.camera_height_mm) / mm_per_px,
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

    /// The ray through image point (u, v), in the world frame:
    /// (origin, unit direction). For the orthographic camera the origin lies
    /// on the plane z = 10 m in front of the turntable.
    pub fn ray_world(&self, u: f64, v: f64) -> ([f64; 3], [f64; 3]) {
        match self.projection {
            Projection::Pinhole { focal_px, distance_mm } => {
                let dx = (u - self.cx()) / focal_px;
                let dy = -(v - self.cy()) / focal_px;
                let n = (dx * dx + dy * dy + 1.0).sqrt();
                ([0.0, self.camera_height_mm, distance_mm], [dx / n, dy / n, -1.0 / n])
            }
            Projection::Orthographic { mm_per_px } => (
                [(u - self.cx()) * mm_per_px, self.camera_height_mm - (v - self.cy()) * mm_per_px, 10_000.0],
                [0.0, 0.0, -1.0],
            ),
        }
    }

    /// The ray through (u, v) in the turntable frame at view 0 for `pose`.
    pub fn ray(&self, u: f64, v: f64, pose: &ViewPose) -> ([f64; 3], [f64; 3]) {
        let (o, d) = self.ray_world(u, v);
        let o_t = pose.unrotate(self.world_to_table(o));
        // Directions: rotate without the translation.
        let (s, c) = self.axis_tilt_rad.sin_cos();
        let d_t = [d[0] * c + d[1] * s, -d[0] * s + d[1] * c, d[2]];
        (o_t, pose.unrotate(d_t))
    }
}

/// Focal length in pixels from EXIF FocalLengthIn35mmFilm (CIPA DC-008: the
/// 35 mm equivalent is defined on the 43.27 mm diagonal of a 36 x 24 mm frame).
pub fn focal_px_from_35mm(focal_35mm: f64, width_px: usize, height_px: usize) -> f64 {
    let diag = ((width_px * width_px + height_px * height_px) as f64).sqrt();
    focal_35mm / 43.266_615_305_567_87 * diag
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cam() -> Camera {
        Camera {
            width: 640,
            height: 480,
            projection: Projection::Pinhole { focal_px: 800.0, distance_mm: 700.0 },
            camera_height_mm: 150.0,
            axis_offset_mm: 5.0,
            axis_tilt_rad: 0.01,
        }
    }

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn ray_passes_through_the_projected_point() {
        let c = cam();
        let pose = ViewPose::new(7, 36, Direction::Ccw);
        let p = [30.0, 80.0, -20.0];
        let q = c.project(p, &pose);
        let (o, d) = c.ray(q.u, q.v, &pose);
        // distance from p to the ray
        let w = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        let t = w[0] * d[0] + w[1] * d[1] + w[2] * d[2];
        let r = [w[0] - t * d[0], w[1] - t * d[1], w[2] - t * d[2]];
        let dist = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
        assert!(dist < 1e-9, "{dist}");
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
    fn cipa_focal_length() {
        // A 36 x 24 mm frame at 3600 x 2400 px: 100 px per mm, 50 mm -> 5000 px.
        let f = focal_px_from_35mm(50.0, 3600, 2400);
        assert!((f - 5000.0).abs() < 1e-6, "{f}");
    }
}
