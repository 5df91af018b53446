//! Soft shadows of the model on the turntable disc. The key light is a disc
//! of directions (its angular size); a point of the disc sees the fraction
//! of it that the model does not hide, found with shadow rays.
//!
//! Cost is kept to the points that can be in shadow: a point whose cone of
//! light directions cannot meet the solid's bounding box is lit with no ray
//! at all; elsewhere 9 probe rays (the centre and a ring) decide the
//! umbra and the fully lit part, and only the penumbra, where they
//! disagree, gets the full 48 samples. The sample pattern is turned by an
//! angle hashed from the pixel (noise instead of banding), so the result is
//! the same whatever the thread count.

use super::shapes::{cross, dot, normalize};
use super::{Rng, Solid};

const RING: usize = 8;
const FULL: usize = 48;
/// Shadow rays start this far off the surface (mm), so they do not hit it.
const LIFT_MM: f64 = 1e-4;

pub struct Shadows<'a> {
    solid: &'a Solid,
    /// Towards the light centre, turntable frame of the view (unit).
    towards: [f64; 3],
    e1: [f64; 3],
    e2: [f64; 3],
    /// tan of the light's angular radius.
    tan_half: f64,
    bmin: [f64; 3],
    bmax: [f64; 3],
    seed: u64,
    /// Unit-disc sample pattern (sunflower: even density, no rows).
    full: Vec<[f64; 2]>,
}

impl<'a> Shadows<'a> {
    /// `towards` is the unit direction to the light in the turntable frame
    /// of the view, `size_rad` the light's angular diameter.
    pub fn new(solid: &'a Solid, towards: [f64; 3], size_rad: f64, seed: u64) -> Self {
        let t = normalize(towards);
        let helper = if t[1].abs() < 0.9 { [0.0, 1.0, 0.0] } else { [1.0, 0.0, 0.0] };
        let e1 = normalize(cross(t, helper));
        let e2 = cross(t, e1);
        let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
        let full = (0..FULL)
            .map(|i| {
                let r = ((i as f64 + 0.5) / FULL as f64).sqrt();
                let a = i as f64 * golden;
                [r * a.cos(), r * a.sin()]
            })
            .collect();
        let (bmin, bmax) = solid.bounds();
        Shadows { solid, towards: t, e1, e2, tan_half: (0.5 * size_rad.max(0.0)).tan(), bmin, bmax, seed, full }
    }

    /// Fraction of the light seen from point `p` with outward normal `n`
    /// (turntable frame), 0..1. `pixel` only turns the sample pattern.
    pub fn visibility(&self, p: [f64; 3], n: [f64; 3], pixel: (usize, usize)) -> f64 {
        let o = [p[0] + LIFT_MM * n[0], p[1] + LIFT_MM * n[1], p[2] + LIFT_MM * n[2]];
        if !self.cone_meets_box(o) {
            return 1.0;
        }
        if self.tan_half == 0.0 {
            return if self.solid.occludes(o, self.towards) { 0.0 } else { 1.0 };
        }
        let mut rng = Rng::new(
            self.seed
                ^ (pixel.0 as u64 + 1).wrapping_mul(0x9E37_79B9_7F4A_7C15)
                ^ (pixel.1 as u64 + 1).wrapping_mul(0xC2B2_AE3D_27D4_EB4F),
        );
        let (sa, ca) = (std::f64::consts::TAU * rng.uniform()).sin_cos();
        let lit = |x: f64, y: f64| -> bool {
            let (x, y) = (ca * x - sa * y, sa * x + ca * y);
            let k = self.tan_half;
            let d = normalize([
                self.towards[0] + k * (x * self.e1[0] + y * self.e2[0]),
                self.towards[1] + k * (x * self.e1[1] + y * self.e2[1]),
                self.towards[2] + k * (x * self.e1[2] + y * self.e2[2]),
            ]);
            !self.solid.occludes(o, d)
        };
        let mut probe_lit = usize::from(lit(0.0, 0.0));
        for i in 0..RING {
            let a = std::f64::consts::TAU * i as f64 / RING as f64;
            probe_lit += usize::from(lit(0.75 * a.cos(), 0.75 * a.sin()));
        }
        if probe_lit == RING + 1 {
            return 1.0;
        }
        if probe_lit == 0 {
            return 0.0;
        }
        let n_lit = self.full.iter().filter(|s| lit(s[0], s[1])).count();
        n_lit as f64 / FULL as f64
    }

    /// Whether any direction of the light's cone from `o` can meet the
    /// solid's bounding box: the central ray against the box grown by the
    /// cone's radius at the box's farthest corner.
    fn cone_meets_box(&self, o: [f64; 3]) -> bool {
        let mut far2 = 0.0f64;
        for i in 0..8 {
            let c = [
                if i & 1 == 0 { self.bmin[0] } else { self.bmax[0] },
                if i & 2 == 0 { self.bmin[1] } else { self.bmax[1] },
                if i & 4 == 0 { self.bmin[2] } else { self.bmax[2] },
            ];
            let w = [c[0] - o[0], c[1] - o[1], c[2] - o[2]];
            far2 = far2.max(dot(w, w));
        }
        let grow = far2.sqrt() * self.tan_half * 1.001 + 1e-6;
        let (mut t0, mut t1) = (0.0f64, f64::INFINITY);
        for k in 0..3 {
            let (lo, hi) = (self.bmin[k] - grow, self.bmax[k] + grow);
            let dk = self.towards[k];
            if dk.abs() < 1e-300 {
                if o[k] < lo || o[k] > hi {
                    return false;
                }
                continue;
            }
            let (a, b) = ((lo - o[k]) / dk, (hi - o[k]) / dk);
            let (a, b) = if a <= b { (a, b) } else { (b, a) };
            t0 = t0.max(a);
            t1 = t1.min(b);
        }
        t0 <= t1
    }
}
