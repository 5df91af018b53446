//! The turntable disc under the model: a cylinder of `radius_mm` whose top
//! face is the turntable plane y = 0 (the model stands on it, so truth does
//! not change) and `thickness_mm` deep, centred on the turntable axis and
//! turning with the table (it lives in the turntable frame, so an offset or
//! tilted axis carries it along). Optional angle marks: a tick on the top
//! face at the rim and down the side band every `marks_deg` (black, or
//! white on a dark disc), and a wider, longer red one at 0 degrees, which
//! faces the camera (+z) in view 0. Lit like the model (Lambert plus
//! ambient, the same light).

/// A mark on the disc.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mark {
    None,
    Tick,
    Zero,
}

/// Which face of the disc a ray met.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Face {
    Top,
    Side,
    Bottom,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiscHit {
    pub t: f64,
    pub face: Face,
    /// The hit point, turntable frame at view 0.
    pub point: [f64; 3],
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Disc {
    pub radius_mm: f64,
    pub thickness_mm: f64,
    /// Reflectance per channel, 0..1 (255 * colour is the brightest it gets).
    pub colour: [f64; 3],
    /// A tick every this many degrees (must divide 360); 0: no marks.
    pub marks_deg: f64,
}

/// Tick width and length on the top face, mm (the 0 mark is twice both).
pub const TICK_WIDTH_MM: f64 = 2.0;
pub const TICK_LENGTH_MM: f64 = 10.0;
/// Reflectance of the ticks (a black marker; white paint on a dark disc)
/// and of the 0 mark (red tape).
pub const TICK_COLOUR: [f64; 3] = [0.06, 0.06, 0.06];
pub const TICK_COLOUR_ON_DARK: [f64; 3] = [0.85, 0.85, 0.85];
pub const ZERO_COLOUR: [f64; 3] = [0.70, 0.07, 0.05];

/// Common turntable colours (reflectance).
pub mod colour {
    pub const WHITE: [f64; 3] = [0.85, 0.85, 0.83];
    pub const BLACK: [f64; 3] = [0.08, 0.08, 0.08];
    pub const WOOD: [f64; 3] = [0.55, 0.38, 0.22];
    pub const GREY: [f64; 3] = [0.45, 0.45, 0.45];
}

impl Disc {
    /// A white plastic lazy Susan of `radius_mm`, 15 mm thick, no marks.
    pub fn new(radius_mm: f64) -> Self {
        Disc { radius_mm, thickness_mm: 15.0, colour: colour::WHITE, marks_deg: 0.0 }
    }

    /// Bounding box (min, max), turntable frame.
    pub fn bounds(&self) -> ([f64; 3], [f64; 3]) {
        let r = self.radius_mm;
        ([-r, -self.thickness_mm, -r], [r, 0.0, r])
    }

    /// Nearest hit of the ray (origin, unit direction) in the turntable frame.
    pub fn intersect(&self, o: [f64; 3], d: [f64; 3]) -> Option<DiscHit> {
        let (r, depth) = (self.radius_mm, self.thickness_mm);
        let mut best: Option<DiscHit> = None;
        let mut consider = |t: f64, face: Face, point: [f64; 3]| {
            if t > 1e-9 && best.is_none_or(|b| t < b.t) {
                best = Some(DiscHit { t, face, point });
            }
        };
        if d[1].abs() > 1e-15 {
            for (y, face) in [(0.0, Face::Top), (-depth, Face::Bottom)] {
                let t = (y - o[1]) / d[1];
                let (x, z) = (o[0] + t * d[0], o[2] + t * d[2]);
                if x * x + z * z <= r * r {
                    consider(t, face, [x, y, z]);
                }
            }
        }
        let qa = d[0] * d[0] + d[2] * d[2];
        if qa > 1e-15 {
            let qb = 2.0 * (o[0] * d[0] + o[2] * d[2]);
            let qc = o[0] * o[0] + o[2] * o[2] - r * r;
            let disc = qb * qb - 4.0 * qa * qc;
            if disc >= 0.0 {
                let sq = disc.sqrt();
                let q = -0.5 * (qb + qb.signum() * sq);
                for t in [q / qa, if q != 0.0 { qc / q } else { f64::NAN }] {
                    let y = o[1] + t * d[1];
                    if t.is_finite() && (-depth..=0.0).contains(&y) {
                        consider(t, Face::Side, [o[0] + t * d[0], y, o[2] + t * d[2]]);
                    }
                }
            }
        }
        best
    }

    /// Outward unit normal of a face at a point on it.
    pub fn normal(&self, face: Face, p: [f64; 3]) -> [f64; 3] {
        match face {
            Face::Top => [0.0, 1.0, 0.0],
            Face::Bottom => [0.0, -1.0, 0.0],
            Face::Side => {
                let n = (p[0] * p[0] + p[2] * p[2]).sqrt().max(1e-12);
                [p[0] / n, 0.0, p[2] / n]
            }
        }
    }

    /// The mark (if any) at a point of a face. Angles run counter-clockwise
    /// seen from above from +z (the front in view 0).
    pub fn mark(&self, face: Face, p: [f64; 3]) -> Mark {
        if !(self.marks_deg > 0.0) || face == Face::Bottom {
            return Mark::None;
        }
        let step = self.marks_deg.to_radians();
        // Ry(phi) takes +z to (sin phi, 0, cos phi): atan2(x, z) is the angle.
        let phi = p[0].atan2(p[2]);
        let k = (phi / step).round();
        let delta = phi - k * step;
        let per_turn = (360.0 / self.marks_deg).round() as i64;
        let zero = (k as i64).rem_euclid(per_turn.max(1)) == 0;
        let scale = if zero { 2.0 } else { 1.0 };
        let (half_width, length) = (0.5 * TICK_WIDTH_MM * scale, TICK_LENGTH_MM * scale);
        let on = match face {
            Face::Side => (self.radius_mm * delta).abs() <= half_width,
            Face::Top => {
                let r = (p[0] * p[0] + p[2] * p[2]).sqrt();
                r >= self.radius_mm - length && (r * delta.sin()).abs() <= half_width && delta.cos() > 0.0
            }
            Face::Bottom => false,
        };
        match (on, zero) {
            (false, _) => Mark::None,
            (true, true) => Mark::Zero,
            (true, false) => Mark::Tick,
        }
    }

    /// Reflectance at a point of a face (marks included).
    pub fn reflectance(&self, mark: Mark) -> [f64; 3] {
        match mark {
            Mark::None => self.colour,
            Mark::Tick => self.tick_colour(),
            Mark::Zero => ZERO_COLOUR,
        }
    }

    /// The ticks' reflectance: black, or white on a dark disc (BT.601 luma
    /// under 0.3), so they show.
    pub fn tick_colour(&self) -> [f64; 3] {
        let [r, g, b] = self.colour;
        if 0.299 * r + 0.587 * g + 0.114 * b < 0.3 {
            TICK_COLOUR_ON_DARK
        } else {
            TICK_COLOUR
        }
    }

    /// True when the disc adds colour to a photo (a tinted disc or the red 0 mark).
    pub fn has_colour(&self) -> bool {
        let [r, g, b] = self.colour;
        !(r == g && g == b) || self.marks_deg > 0.0
    }
}
