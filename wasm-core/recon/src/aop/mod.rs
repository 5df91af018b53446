//! AOP (AAOP1, cylindrical): the shape file of O&P CAD/CAM systems and
//! central fabrication services: radii on spokes round a straight axis,
//! slice after slice. What the files show of the format (the samples in
//! shared/data/ampscan, from a CAD/CAM system and from ampscan):
//!
//! - plain text, one value a line; lines end in CR, LF or CRLF;
//! - `AAOP1`; comment lines up to `END COMMENTS`; `CYLINDRICAL`; the side
//!   (`LEFT`, `RIGHT` or `NONE`);
//! - the number of landmarks, and for each its name, its number of points
//!   and three lines per point (their meaning is not known: none are
//!   written);
//! - the number of spokes and their spacing in degrees (0: the angles
//!   follow, one a line);
//! - the number of slices and their spacing in mm (0: the heights follow,
//!   from 0);
//! - the radii in mm, slice after slice, spoke after spoke.
//!
//! Millimetres; height 0 is the distal end and heights grow towards the
//! knee. A file's spoke angle a is at 270 - a degrees counter-clockwise
//! from x, seen from above the proximal end; with a spacing D, radius j is
//! at a = (j + 1) D (ampscan's reading).
//!
//! In meshes here an AOP's frame is y-up like the rest of tomolimb: a
//! point (r cos t, r sin t) of the slice at height h is (r cos t, h,
//! -r sin t), so the distal end is at the bottom.

mod from_mesh;
mod read;
mod to_mesh;
mod write;

pub use from_mesh::{from_mesh, Export, ExportOptions, Frame};
pub use read::read;
pub use to_mesh::to_mesh;
pub use write::write;

use crate::settings::Side;

/// A named point set of the file, kept as read (three numbers a point).
#[derive(Clone, Debug, PartialEq)]
pub struct Landmark {
    pub name: String,
    pub points: Vec<[f64; 3]>,
}

/// An AOP file's content.
#[derive(Clone, Debug, PartialEq)]
pub struct Aop {
    /// The comment lines (after the first line, before END COMMENTS).
    pub comments: Vec<String>,
    pub side: Side,
    pub landmarks: Vec<Landmark>,
    /// The file's spoke angles, degrees: (j + 1) D for a spacing D.
    pub spoke_angles_deg: Vec<f64>,
    /// The spacing the file gave, when regular.
    pub spoke_spacing_deg: Option<f64>,
    /// Heights along the axis from the distal end, mm, increasing.
    pub slice_heights_mm: Vec<f64>,
    /// Radii, mm: slice k, spoke j at `radii[k * spokes + j]`.
    pub radii: Vec<f64>,
}

impl Aop {
    pub fn spokes(&self) -> usize {
        self.spoke_angles_deg.len()
    }
    pub fn slices(&self) -> usize {
        self.slice_heights_mm.len()
    }
    /// Spoke j's direction in the slice, radians counter-clockwise from x
    /// seen from the proximal end.
    pub fn spoke_angle_rad(&self, j: usize) -> f64 {
        (270.0 - self.spoke_angles_deg[j]).to_radians()
    }
    pub fn radius(&self, slice: usize, spoke: usize) -> f64 {
        self.radii[slice * self.spokes() + spoke]
    }
    /// Spoke indices in counter-clockwise order.
    pub fn spokes_ccw(&self) -> Vec<usize> {
        let mut order: Vec<usize> = (0..self.spokes()).collect();
        let key = |j: usize| self.spoke_angle_rad(j).rem_euclid(std::f64::consts::TAU);
        order.sort_by(|&a, &b| key(a).total_cmp(&key(b)));
        order
    }
    /// Slice k as a counter-clockwise polygon (x, y) in its plane.
    pub fn slice_outline(&self, k: usize) -> Vec<[f64; 2]> {
        self.spokes_ccw()
            .into_iter()
            .map(|j| {
                let (t, r) = (self.spoke_angle_rad(j), self.radius(k, j));
                [r * t.cos(), r * t.sin()]
            })
            .collect()
    }
}

/// The side as the file writes it.
pub fn side_word(side: Side) -> &'static str {
    match side {
        Side::Left => "LEFT",
        Side::Right => "RIGHT",
        Side::None => "NONE",
    }
}

/// Regular spoke angles for `n` spokes: (j + 1) 360 / n.
pub fn regular_angles(n: usize) -> Vec<f64> {
    let d = 360.0 / n as f64;
    (0..n).map(|j| (j + 1) as f64 * d).collect()
}

#[cfg(test)]
mod tests;
