//! Lens vignetting: the photo darkens towards its corners, model and
//! background alike. The profile is the natural cos^4 fall-off of a lens,
//! 1 / (1 + a rho^2)^2 with rho the distance from the principal point over
//! the half diagonal, with `a` chosen so the corners lose `strength`.

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vignette {
    a: f64,
    cx: f64,
    cy: f64,
    inv_r2: f64,
}

impl Vignette {
    /// None when `strength` is 0 (nothing to do).
    pub fn new(strength: f64, width: usize, height: usize, principal: [f64; 2]) -> Option<Self> {
        if !(strength > 0.0) {
            return None;
        }
        let half_diag2 = (width * width + height * height) as f64 / 4.0;
        Some(Vignette {
            a: 1.0 / (1.0 - strength).sqrt() - 1.0,
            cx: principal[0],
            cy: principal[1],
            inv_r2: 1.0 / half_diag2.max(1e-12),
        })
    }

    /// The factor at image point (u, v) (pixel centres are i + 0.5).
    #[inline]
    pub fn factor(&self, u: f64, v: f64) -> f64 {
        let rho2 = ((u - self.cx).powi(2) + (v - self.cy).powi(2)) * self.inv_r2;
        let q = 1.0 + self.a * rho2;
        1.0 / (q * q)
    }
}
