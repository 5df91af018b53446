//! The `hull` method: the visual hull as the zero level set of a field.
//!
//! Each view's silhouette signed-distance map (pixels, positive inside) is
//! back-projected through the camera model and converted to millimetres at
//! the voxel's depth; the field keeps the minimum over views. That minimum is
//! the morphological counterpart of the sum in filtered back-projection: a
//! point is inside only if every photo sees it inside. Because the maps are
//! distances, the zero crossing between grid nodes is located to sub-voxel
//! precision.
//!
//! Only nodes within a narrow band of the surface need exact values: the
//! field is clamped to +-band, and blocks of nodes whose centre value is
//! further than band + L * radius from zero (L bounds the field's gradient)
//! are filled without visiting their nodes.

use crate::camera::{Camera, Projection, Turn, ViewPose};
use crate::error::{ReconError, Result};
use crate::grid::Field;
use crate::messages;
use crate::msg;
use crate::silhouette::Silhouette;

#[derive(Clone, Copy, Debug)]
pub struct HullOptions {
    pub voxel_mm: f64,
    /// Carve with the outlines' slack where they have bites
    /// (`faint_edges`): the model's shape. Off where hulls are compared by
    /// their volume to choose a turn (slack would blur the choice).
    pub slack: bool,
}

/// Region of the turntable frame that can hold the object, from the photos.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// Largest distance of the object from the axis, mm.
    pub radius_mm: f64,
    /// Highest point the photos allow, mm above the turntable.
    pub top_mm: f64,
}

/// The camera of one view with everything the inner loop needs.
struct ViewGeom {
    pose: ViewPose,
    tilt_c: f64,
    tilt_s: f64,
    offset: f64,
    persp: bool,
    f: f64,
    d: f64,
    scale: f64,
    h: f64,
    cx: f64,
    cy: f64,
}

impl ViewGeom {
    fn new(camera: &Camera, pose: ViewPose) -> Self {
        let (persp, f, d, scale) = match camera.projection {
            Projection::Pinhole { focal_px, distance_mm } => (true, focal_px, distance_mm, 0.0),
            Projection::Orthographic { mm_per_px } => (false, 1.0, 0.0, mm_per_px),
        };
        let (s, c) = camera.axis_tilt_rad.sin_cos();
        ViewGeom {
            pose,
            tilt_c: c,
            tilt_s: s,
            offset: camera.axis_offset_mm,
            persp,
            f,
            d,
            scale,
            h: camera.camera_height_mm,
            cx: camera.cx(),
            cy: camera.cy(),
        }
    }

    /// (u, v, mm per px at the point's depth).
    #[inline(always)]
    fn project(&self, p: [f64; 3]) -> (f64, f64, f64) {
        let x = p[0] * self.pose.cos + p[2] * self.pose.sin;
        let z = -p[0] * self.pose.sin + p[2] * self.pose.cos;
        let wx = x * self.tilt_c - p[1] * self.tilt_s + self.offset;
        let wy = x * self.tilt_s + p[1] * self.tilt_c;
        if self.persp {
            let depth = self.d - z;
            let k = self.f / depth;
            (self.cx + wx * k, self.cy - (wy - self.h) * k, depth / self.f)
        } else {
            (self.cx + wx / self.scale, self.cy - (wy - self.h) / self.scale, self.scale)
        }
    }
}

/// Views in bit-reversed order (0, N/2, N/4, 3N/4, ...): spread-out views
/// carve away outside points soonest, so the early exit triggers sooner.
fn spread_order(n: usize) -> Vec<usize> {
    let mut order: Vec<usize> = Vec::with_capacity(n);
    let mut seen = vec![false; n];
    let mut step = n;
    while order.len() < n {
        let mut k = 0;
        while k < n {
            if !seen[k] {
                seen[k] = true;
                order.push(k);
            }
            k += step.max(1);
        }
        if step == 1 {
            break;
        }
        step = step.div_ceil(2);
    }
    order
}

pub struct Carver<'a> {
    sils: &'a [Silhouette],
    slack: bool,
    views: Vec<ViewGeom>,
    order: Vec<usize>,
    band: f64,
}

impl<'a> Carver<'a> {
    pub fn new(sils: &'a [Silhouette], camera: &Camera, turn: &Turn, band_mm: f64) -> Self {
        // The inner loop projects through a level, distortion-free camera;
        // photos from any other camera are rectified first (`rectify`).
        debug_assert!(camera.is_level(), "the hull is carved from rectified silhouettes");
        let n = sils.len();
        let views = (0..n).map(|k| ViewGeom::new(camera, turn.pose(k))).collect();
        Carver { sils, slack: true, views, order: spread_order(n), band: band_mm }
    }

    /// Carve along the outlines as found, their slack ignored.
    pub fn without_slack(self) -> Self {
        Carver { slack: false, ..self }
    }

    /// Field value at a point: min over views of the signed distance in mm,
    /// stopping as soon as it drops below `stop`.
    #[inline]
    pub fn value(&self, p: [f64; 3], stop: f64) -> f64 {
        let mut m = f64::INFINITY;
        for &k in &self.order {
            let g = &self.views[k];
            let (u, v, mmpp) = g.project(p);
            let s = &self.sils[k];
            let val = if self.slack { s.sample_carve(u, v) } else { s.sample(u, v) } * mmpp;
            if val < m {
                m = val;
                if m < stop {
                    break;
                }
            }
        }
        m
    }

    /// Evaluate the clamped field on a grid.
    pub fn fill(&self, field: &mut Field) {
        let band = self.band;
        let sp = field.spacing;
        const B: usize = 16;
        const SMALL: usize = 4;
        let (nx, ny, nz) = (field.nx, field.ny, field.nz);
        let depth_ref = self.views.first().map(|g| if g.persp { g.d } else { 1.0e6 }).unwrap_or(1.0e6);
        // Gradient bound: ~1 from the distance map, plus the depth term,
        // which grows with the distance itself.
        let lip = |fc: f64| 1.25 + fc.abs() / depth_ref.max(100.0);
        let block = |field: &mut Field, i0: usize, j0: usize, k0: usize, size: usize, rec: bool| -> bool {
            let i1 = (i0 + size).min(nx);
            let j1 = (j0 + size).min(ny);
            let k1 = (k0 + size).min(nz);
            let c = [
                field.origin[0] + sp * (i0 + i1 - 1) as f64 / 2.0,
                field.origin[1] + sp * (j0 + j1 - 1) as f64 / 2.0,
                field.origin[2] + sp * (k0 + k1 - 1) as f64 / 2.0,
            ];
            let half = 0.5 * sp * (((i1 - i0 - 1).pow(2) + (j1 - j0 - 1).pow(2) + (k1 - k0 - 1).pow(2)) as f64).sqrt();
            let fc = self.value(c, -(band + 4.0 * half + 1.0) * 4.0);
            let reach = lip(fc) * half;
            let fillv = if fc - reach >= band {
                Some(band)
            } else if fc + reach <= -band {
                Some(-band)
            } else {
                None
            };
            if let Some(v) = fillv {
                for k in k0..k1 {
                    for j in j0..j1 {
                        let row = field.index(i0, j, k);
                        field.data[row..row + (i1 - i0)].iter_mut().for_each(|x| *x = v as f32);
                    }
                }
                return true;
            }
            if rec {
                return false;
            }
            for k in k0..k1 {
                for j in j0..j1 {
                    for i in i0..i1 {
                        let p = field.position(i, j, k);
                        let v = self.value(p, -band).clamp(-band, band);
                        let idx = field.index(i, j, k);
                        field.data[idx] = v as f32;
                    }
                }
            }
            true
        };
        for k0 in (0..nz).step_by(B) {
            for j0 in (0..ny).step_by(B) {
                for i0 in (0..nx).step_by(B) {
                    if block(field, i0, j0, k0, B, true) {
                        continue;
                    }
                    for kk in (k0..(k0 + B).min(nz)).step_by(SMALL) {
                        for jj in (j0..(j0 + B).min(ny)).step_by(SMALL) {
                            for ii in (i0..(i0 + B).min(nx)).step_by(SMALL) {
                                block(field, ii, jj, kk, SMALL, false);
                            }
                        }
                    }
                }
            }
        }
    }
}

/// Where the object can be, from the silhouettes and the axis line.
pub fn bounds(sils: &[Silhouette], camera: &Camera) -> Result<Bounds> {
    let cy = camera.cy();
    let slope = camera.axis_tilt_rad.tan();
    // Axis column at the principal row, back from the camera's offset.
    let scale_axis = camera.mm_per_px_at_axis();
    let col = camera.cx() + (camera.axis_offset_mm - camera.camera_height_mm * slope) / scale_axis;
    let mut e_max: f64 = 0.0;
    let mut top_row = f64::INFINITY;
    for s in sils {
        for y in s.y0..s.y0 + s.h {
            if let Some((l, r)) = s.row_extent(y) {
                let a = col + slope * (y as f64 + 0.5 - cy);
                e_max = e_max.max((a - l).abs()).max((r - a).abs());
                top_row = top_row.min(y as f64);
            }
        }
    }
    if !top_row.is_finite() {
        return Err(ReconError::reconstruction(messages::NO_SILHOUETTE.plain()));
    }
    let (radius, top) = match camera.projection {
        Projection::Pinhole { focal_px, distance_mm } => {
            if e_max >= focal_px * 0.9 {
                return Err(ReconError::reconstruction(messages::FILLS_VIEW.plain()));
            }
            let r = e_max * distance_mm / (focal_px - e_max);
            let up = cy - top_row;
            let depth = if up > 0.0 { distance_mm + r } else { distance_mm - r };
            (r, camera.camera_height_mm + up * depth / focal_px)
        }
        Projection::Orthographic { mm_per_px } => {
            (e_max * mm_per_px, camera.camera_height_mm + (cy - top_row) * mm_per_px)
        }
    };
    if let Projection::Pinhole { distance_mm, .. } = camera.projection {
        if radius >= distance_mm * 0.8 {
            return Err(ReconError::reconstruction(messages::TOO_CLOSE.plain()));
        }
    }
    if top <= 0.0 {
        return Err(ReconError::reconstruction(messages::BELOW_TURNTABLE.plain()));
    }
    Ok(Bounds { radius_mm: radius, top_mm: top })
}

/// Carve the visual hull on a grid of `voxel_mm`, nodes straddling y = 0 so
/// the base can be capped exactly there.
pub fn carve(sils: &[Silhouette], camera: &Camera, turn: &Turn, opts: &HullOptions) -> Result<Field> {
    let vox = opts.voxel_mm;
    if !(vox > 0.0) {
        return Err(ReconError::parameter("voxel_mm", "must be a positive number of millimetres"));
    }
    let b = bounds(sils, camera)?;
    let r = b.radius_mm + 2.0 * vox;
    let n_xz = (2.0 * r / vox).ceil() as usize + 1;
    let ny = ((b.top_mm + 2.0 * vox) / vox).ceil() as usize + 2;
    let nodes = n_xz.saturating_mul(n_xz).saturating_mul(ny);
    if nodes > 120_000_000 {
        return Err(ReconError::parameter("voxel_mm", msg!(messages::VOXEL_TOO_FINE, voxel_mm = vox, nodes = nodes)));
    }
    let half = (n_xz - 1) as f64 * vox / 2.0;
    let origin = [-half, -0.5 * vox, -half];
    let band = 3.0 * vox;
    let mut field = Field::new(n_xz, ny, n_xz, origin, vox, -band as f32);
    let carver = Carver::new(sils, camera, turn, band);
    if opts.slack { carver } else { carver.without_slack() }.fill(&mut field);
    Ok(field)
}

/// Volume (mm^3) of {field > 0, y > 0} with each node counted by how far
/// inside it is (a linear ramp one voxel wide): smooth in the camera's
/// parameters, so a scan over them has a clean maximum.
pub fn soft_volume(field: &Field) -> f64 {
    soft_volume_above(field, 0.0)
}

/// `soft_volume` of the part above `y_min` mm: comparisons of camera
/// parameters leave out the region near the turntable, where a shadow or
/// the turntable itself, fixed to the camera while the model turns, makes
/// the views agree better when they are taken to turn less.
pub fn soft_volume_above(field: &Field, y_min: f64) -> f64 {
    let cell = field.spacing.powi(3);
    let inv = 1.0 / field.spacing as f32;
    let mut v = 0.0f64;
    for k in 0..field.nz {
        for j in 0..field.ny {
            if field.origin[1] + field.spacing * j as f64 <= y_min.max(0.0) {
                continue;
            }
            let row = field.index(0, j, k);
            v += field.data[row..row + field.nx].iter().map(|&f| (0.5 + f * inv).clamp(0.0, 1.0) as f64).sum::<f64>();
        }
    }
    v * cell
}

/// Volume (mm^3) of {field > 0, y > 0}, counting nodes: a coarse measure for
/// comparing directions.
pub fn node_volume(field: &Field) -> f64 {
    let cell = field.spacing.powi(3);
    let mut n = 0usize;
    for k in 0..field.nz {
        for j in 0..field.ny {
            if field.origin[1] + field.spacing * j as f64 <= 0.0 {
                continue;
            }
            let row = field.index(0, j, k);
            n += field.data[row..row + field.nx].iter().filter(|&&v| v > 0.0).count();
        }
    }
    n as f64 * cell
}

/// Pick the voxel size: fine enough for sub-percent circumferences, coarse
/// enough to stay within the time budget on a modest laptop.
pub fn default_voxel(camera: &Camera, b: &Bounds) -> f64 {
    let mmpp = camera.mm_per_px_at_axis();
    // Aim for ~2.5 million nodes: sub-voxel surfaces make 1-1.5 mm voxels
    // accurate to a fraction of a percent on limb-sized objects.
    let vol = (2.0 * b.radius_mm).powi(2) * b.top_mm.max(1.0);
    let by_budget = (vol / 2.5e6).cbrt();
    by_budget.max(mmpp * 1.5).clamp(0.5, 2.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg_attr(not(target_arch = "wasm32"), test)]
    #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
    fn spread_order_visits_every_view_once() {
        for n in [1, 2, 7, 24, 36, 37, 72] {
            let mut o = spread_order(n);
            assert_eq!(o[0], 0);
            o.sort();
            assert_eq!(o, (0..n).collect::<Vec<_>>(), "n = {n}");
        }
        assert_eq!(&spread_order(8)[..4], &[0, 4, 2, 6]);
    }
}
