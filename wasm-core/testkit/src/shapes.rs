//! Exact ray casting of the analytic solids, in the turntable frame at view 0.
//!
//! Every solid stands on the turntable plane y = 0 with its axis vertical,
//! through (x, z) = `centre_xz` (default the turntable axis, x = z = 0).

/// A ray hit: distance along the (unit) ray and the outward unit normal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    pub t: f64,
    pub normal: [f64; 3],
}

/// Upright circular cylinder, base on y = 0, top at y = `height`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cylinder {
    pub radius: f64,
    pub height: f64,
    pub centre_xz: [f64; 2],
}

/// Upright truncated cone: radius `r_bottom` at y = 0, `r_top` at y = `height`
/// (`r_top` may be 0: a cone).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Frustum {
    pub r_bottom: f64,
    pub r_top: f64,
    pub height: f64,
    pub centre_xz: [f64; 2],
}

/// Whole ellipsoid standing on its lowest point: semi-axes `rx`, `ry`
/// (vertical), `rz`; centre at (cx, ry, cz), so it touches y = 0 at one point
/// and its height is 2 ry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ellipsoid {
    pub rx: f64,
    pub ry: f64,
    pub rz: f64,
    pub centre_xz: [f64; 2],
}

impl Cylinder {
    pub fn new(radius: f64, height: f64) -> Self {
        Cylinder { radius, height, centre_xz: [0.0, 0.0] }
    }
    pub fn as_frustum(&self) -> Frustum {
        Frustum { r_bottom: self.radius, r_top: self.radius, height: self.height, centre_xz: self.centre_xz }
    }
}

impl Frustum {
    pub fn new(r_bottom: f64, r_top: f64, height: f64) -> Self {
        Frustum { r_bottom, r_top, height, centre_xz: [0.0, 0.0] }
    }
    /// Radius at height y (0 <= y <= height).
    pub fn radius_at(&self, y: f64) -> f64 {
        self.r_bottom + (self.r_top - self.r_bottom) * y / self.height
    }

    pub fn intersect(&self, o: [f64; 3], d: [f64; 3]) -> Option<Hit> {
        let h = self.height;
        let k = (self.r_top - self.r_bottom) / h;
        let ox = o[0] - self.centre_xz[0];
        let oz = o[2] - self.centre_xz[1];
        let mut best: Option<Hit> = None;
        let consider = |t: f64, n: [f64; 3], best: &mut Option<Hit>| {
            if t > 1e-9 && best.is_none_or(|b| t < b.t) {
                *best = Some(Hit { t, normal: n });
            }
        };
        // Side: x^2 + z^2 = (a0 + t a1)^2.
        let a0 = self.r_bottom + k * o[1];
        let a1 = k * d[1];
        let qa = d[0] * d[0] + d[2] * d[2] - a1 * a1;
        let qb = 2.0 * (ox * d[0] + oz * d[2] - a0 * a1);
        let qc = ox * ox + oz * oz - a0 * a0;
        let mut roots = [f64::NAN; 2];
        if qa.abs() > 1e-15 {
            let disc = qb * qb - 4.0 * qa * qc;
            if disc >= 0.0 {
                let sq = disc.sqrt();
                // Numerically stable pair.
                let q = -0.5 * (qb + qb.signum() * sq);
                roots = [q / qa, if q != 0.0 { qc / q } else { f64::NAN }];
            }
        } else if qb.abs() > 1e-15 {
            roots[0] = -qc / qb;
        }
        for &t in &roots {
            if !t.is_finite() {
                continue;
            }
            let y = o[1] + t * d[1];
            let r = a0 + t * a1;
            if (0.0..=h).contains(&y) && r >= 0.0 {
                let x = ox + t * d[0];
                let z = oz + t * d[2];
                let n = normalize([x, -r * k, z]);
                consider(t, n, &mut best);
            }
        }
        // Caps.
        if d[1].abs() > 1e-15 {
            for (y, r, ny) in [(0.0, self.r_bottom, -1.0), (h, self.r_top, 1.0)] {
                let t = (y - o[1]) / d[1];
                let x = ox + t * d[0];
                let z = oz + t * d[2];
                if r > 0.0 && x * x + z * z <= r * r {
                    consider(t, [0.0, ny, 0.0], &mut best);
                }
            }
        }
        best
    }
}

impl Ellipsoid {
    pub fn new(rx: f64, ry: f64, rz: f64) -> Self {
        Ellipsoid { rx, ry, rz, centre_xz: [0.0, 0.0] }
    }
    pub fn intersect(&self, o: [f64; 3], d: [f64; 3]) -> Option<Hit> {
        let c = [self.centre_xz[0], self.ry, self.centre_xz[1]];
        let r = [self.rx, self.ry, self.rz];
        let oo = [(o[0] - c[0]) / r[0], (o[1] - c[1]) / r[1], (o[2] - c[2]) / r[2]];
        let dd = [d[0] / r[0], d[1] / r[1], d[2] / r[2]];
        let qa = dot(dd, dd);
        let qb = 2.0 * dot(oo, dd);
        let qc = dot(oo, oo) - 1.0;
        let disc = qb * qb - 4.0 * qa * qc;
        if disc < 0.0 {
            return None;
        }
        let sq = disc.sqrt();
        let q = -0.5 * (qb + qb.signum() * sq);
        let (mut t0, mut t1) = (q / qa, if q != 0.0 { qc / q } else { f64::NAN });
        if t1 < t0 {
            std::mem::swap(&mut t0, &mut t1);
        }
        let t = if t0 > 1e-9 {
            t0
        } else if t1 > 1e-9 {
            t1
        } else {
            return None;
        };
        let p = [o[0] + t * d[0] - c[0], o[1] + t * d[1] - c[1], o[2] + t * d[2] - c[2]];
        let n = normalize([p[0] / (r[0] * r[0]), p[1] / (r[1] * r[1]), p[2] / (r[2] * r[2])]);
        Some(Hit { t, normal: n })
    }
}

#[inline]
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline]
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

#[inline]
pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[inline]
pub(crate) fn normalize(a: [f64; 3]) -> [f64; 3] {
    let n = dot(a, a).sqrt();
    if n > 0.0 {
        [a[0] / n, a[1] / n, a[2] / n]
    } else {
        a
    }
}
