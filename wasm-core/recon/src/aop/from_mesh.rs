//! Our model as an AOP file: the cylinder axis a straight line fitted
//! through the centroids of its sections, slices perpendicular to it every
//! 3 (or 5) mm from the distal end, and on each slice the distance from the
//! axis to the surface along every spoke (where it leaves the surface for
//! the last time). The file cannot say "no surface here": a spoke that
//! misses it is an error, not a zero. The ends are trimmed as ampscan
//! trims them: the first slice is the first, coming from the distal tip,
//! that all spokes meet; the last stops short of the base on the turntable
//! (the cap, not skin).

use super::{regular_angles, Aop};
use crate::error::{ReconError, Result};
use crate::grid::Mesh;
use crate::measure::{self, polygon};
use crate::settings::{DistalEnd, Side};
use glam::DVec3;

/// What to write.
#[derive(Clone, Debug)]
pub struct ExportOptions {
    pub spokes: usize,
    pub slice_mm: f64,
    pub side: Side,
    pub distal: DistalEnd,
    /// The reference landmark and its height above the turntable: said in
    /// the comments (landmarks are written in a way readers disagree on).
    pub reference: Option<(String, f64)>,
}

/// The AOP's frame in the model's: a model point p is at
/// (x·(p - origin), axis·(p - origin) - start, z·(p - origin)) in the AOP
/// mesh frame (mod.rs), so its height is the distance along the axis from
/// the first slice.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frame {
    pub origin: DVec3,
    pub x: DVec3,
    /// Along the axis, from the distal end towards the proximal.
    pub axis: DVec3,
    pub z: DVec3,
    /// Where along the axis the first slice is.
    pub start: f64,
}

impl Frame {
    pub fn apply(&self, p: DVec3) -> DVec3 {
        let d = p - self.origin;
        DVec3::new(self.x.dot(d), self.axis.dot(d) - self.start, self.z.dot(d))
    }
    pub fn transform(&self, mesh: &Mesh) -> Mesh {
        Mesh {
            positions: mesh
                .positions
                .iter()
                .map(|&p| self.apply(DVec3::from(p.map(f64::from))).as_vec3().to_array())
                .collect(),
            triangles: mesh.triangles.clone(),
        }
    }
}

pub struct Export {
    pub aop: Aop,
    pub frame: Frame,
    /// The axis' lean from the turntable's vertical, degrees.
    pub tilt_deg: f64,
    /// How far the first slice is from the distal tip, and the last from
    /// the proximal end, along the axis.
    pub trimmed_distal_mm: f64,
    pub trimmed_proximal_mm: f64,
}

fn unit(a: DVec3) -> DVec3 {
    a / a.length()
}

/// Centroids (x, z) of the sections every 5 mm between a tenth and nine
/// tenths of the height, and the line x = a + b y, z = c + d y through
/// them by least squares: (a, b, c, d).
fn fit_axis(mesh: &Mesh, height: f64) -> Option<[f64; 4]> {
    let mut pts = Vec::new();
    let mut y = 0.1 * height;
    while y <= 0.9 * height {
        if let Some(s) = measure::section(mesh, y) {
            let c = polygon::centroid(&s.outline);
            pts.push([y, c[0], c[1]]);
        }
        y += 5.0;
    }
    if pts.len() < 2 {
        return None;
    }
    let n = pts.len() as f64;
    let my = pts.iter().map(|p| p[0]).sum::<f64>() / n;
    let syy: f64 = pts.iter().map(|p| (p[0] - my).powi(2)).sum();
    if syy <= 0.0 {
        return None;
    }
    let line = |i: usize| {
        let m = pts.iter().map(|p| p[i]).sum::<f64>() / n;
        let b = pts.iter().map(|p| (p[0] - my) * (p[i] - m)).sum::<f64>() / syy;
        (m - b * my, b)
    };
    let ((a, b), (c, d)) = (line(1), line(2));
    Some([a, b, c, d])
}

enum Slice {
    Radii(Vec<f64>),
    /// No section, or it reaches the base on the turntable: past the end.
    End,
    /// The axis is outside the section, or a spoke misses it: the angle.
    Miss(f64),
}

/// Write `mesh` (closed, standing on y = 0, as reconstructed) as an AOP.
pub fn from_mesh(mesh: &Mesh, opts: &ExportOptions) -> Result<Export> {
    let fail = |why: String| ReconError::reconstruction(crate::msg!(crate::messages::AOP_CANNOT_WRITE, why = why));
    let height = measure::height_mm(mesh, 0.0);
    let [a, b, c, d] = fit_axis(mesh, height).ok_or_else(|| fail("it is too small to fit an axis".into()))?;
    // The fitted line's direction, per unit of height.
    let rise = DVec3::new(b, 1.0, d);
    let up = unit(rise);
    let axis = match opts.distal {
        DistalEnd::Top => -up,
        DistalEnd::Bottom => up,
    };
    // The model's x with its part along the axis taken out.
    let x = unit(DVec3::X - axis * axis.x);
    let z = x.cross(axis);
    let origin = DVec3::new(a, 0.0, c);
    let mut frame = Frame { origin, x, axis, z, start: 0.0 };
    let local = frame.transform(mesh);
    let (t_min, t_max) = local
        .positions
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| (lo.min(p[1] as f64), hi.max(p[1] as f64)));
    let angles = regular_angles(opts.spokes);
    let dirs: Vec<[f64; 2]> = angles
        .iter()
        .map(|&a| {
            let t = (270.0 - a).to_radians();
            // (x, y) in the slice is (x, -z) here.
            [t.cos(), -t.sin()]
        })
        .collect();
    // Model height of a point of the slice at t: to keep off the base cap.
    let model_y = |p: [f64; 2], t: f64| origin.y + p[0] * x.y + t * axis.y + p[1] * z.y;
    const CLEAR_OF_BASE_MM: f64 = 0.5;
    let slice = |t: f64| -> Slice {
        let loops = measure::section_loops(&local, t);
        let Some(outer) =
            loops.iter().max_by(|p, q| polygon::signed_area(p).abs().total_cmp(&polygon::signed_area(q).abs()))
        else {
            return Slice::End;
        };
        if outer.iter().any(|&p| model_y(p, t) < CLEAR_OF_BASE_MM) {
            return Slice::End;
        }
        if !polygon::contains(outer, [0.0, 0.0]) {
            return Slice::Miss(angles[0]);
        }
        let mut radii = Vec::with_capacity(dirs.len());
        for (k, &u) in dirs.iter().enumerate() {
            match polygon::ray_exit(outer, [0.0, 0.0], u) {
                Some(r) => radii.push(r),
                None => return Slice::Miss(angles[k]),
            }
        }
        Slice::Radii(radii)
    };
    let length = t_max - t_min;
    // The first slice every spoke meets, coming from the distal tip.
    let mut t0 = t_min + 0.25;
    let first = loop {
        if t0 > t_min + 0.3 * length {
            return Err(fail("no slice near the distal end is met by every spoke from the axis".into()));
        }
        if let Slice::Radii(r) = slice(t0) {
            break r;
        }
        t0 += 0.25;
    };
    let mut heights = vec![0.0];
    let mut radii = first;
    let mut k = 1.0;
    loop {
        let t = t0 + k * opts.slice_mm;
        match slice(t) {
            Slice::Radii(r) => {
                heights.push(k * opts.slice_mm);
                radii.extend(r);
            }
            Slice::End => break,
            // Near the proximal end a cut can lean off the axis: end there.
            Slice::Miss(_) if t > t_max - 0.05 * length => break,
            Slice::Miss(angle) => {
                return Err(fail(format!(
                    "the spoke at {angle} degrees misses the surface {:.0} mm from the distal end (the model bends too far from a straight axis)",
                    k * opts.slice_mm
                )))
            }
        }
        k += 1.0;
    }
    if heights.len() < 2 {
        return Err(fail("it is shorter than two slices".into()));
    }
    frame.start = t0;
    let last = t0 + heights[heights.len() - 1];
    let tilt_deg = up.y.clamp(-1.0, 1.0).acos().to_degrees();
    let (trimmed_distal_mm, trimmed_proximal_mm) = (t0 - t_min, t_max - last);
    let spacing = 360.0 / opts.spokes as f64;
    let side = super::side_word(opts.side);
    let mut comments = vec![
        "AAOP1".to_string(),
        format!("tomolimb {}: a residual limb model measured from turntable photos", env!("CARGO_PKG_VERSION")),
        format!(
            "millimetres; height 0 is the distal end ({trimmed_distal_mm:.1} mm from the distal tip along the axis), heights grow towards the proximal end; the last slice is {trimmed_proximal_mm:.1} mm short of the proximal end"
        ),
        format!(
            "cylinder axis: a straight line fitted through the centroids of the sections every 5 mm, {tilt_deg:.2} degrees from the turntable's vertical"
        ),
        format!(
            "{} spokes; radius j at 270 - (j+1)*{spacing} degrees counter-clockwise from x, seen from the proximal end; x is left-right in the first photo",
            opts.spokes
        ),
        format!("{} slices {} mm apart; side {side}; no landmarks", heights.len(), opts.slice_mm),
    ];
    if let Some((name, y)) = &opts.reference {
        // Where the axis crosses the reference's plane, along the axis.
        let h = y * axis.dot(rise) - t0;
        comments.push(format!(
            "reference {name}: {y:.1} mm above the turntable, about {h:.1} mm from the distal end along the axis"
        ));
    }
    let aop = Aop {
        comments,
        side: opts.side,
        landmarks: Vec::new(),
        spoke_angles_deg: angles,
        spoke_spacing_deg: Some(spacing),
        slice_heights_mm: heights,
        radii,
    };
    Ok(Export { aop, frame, tilt_deg, trimmed_distal_mm, trimmed_proximal_mm })
}
