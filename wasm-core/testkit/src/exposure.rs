//! Phone auto exposure and auto white balance: every photo of a set comes
//! out a little brighter or darker and a little warmer or cooler than the
//! one before, whatever the scene did. A seeded gain per photo on the whole
//! image, and red and blue gains relative to green (what white balance
//! changes), applied to the linear photo before sensor noise.

use super::Rng;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exposure {
    /// Largest relative change of the overall gain (0.1: each photo within
    /// +-10 %).
    pub gain: f64,
    /// Largest relative change of the red and of the blue gain (0.03: +-3 %).
    pub white_balance: f64,
    /// The exposure of every photo (1: as lit; 0.2 under-exposed, 2.5
    /// burnt out: the photo check's too dark and burnt out).
    pub level: f64,
}

/// The gains of one photo.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhotoGains {
    /// Overall gain (1: unchanged).
    pub exposure: f64,
    /// Red, green, blue white-balance gains (green is always 1).
    pub white_balance: [f64; 3],
}

impl PhotoGains {
    pub const ONE: PhotoGains = PhotoGains { exposure: 1.0, white_balance: [1.0; 3] };

    /// What multiplies each channel of the linear photo.
    pub fn channels(&self) -> [f64; 3] {
        self.white_balance.map(|w| self.exposure * w)
    }

    /// What multiplies a grey photo (its BT.601 grey is the luma of the
    /// gained colour photo).
    pub fn grey(&self) -> f64 {
        let [r, g, b] = self.white_balance;
        if r == 1.0 && g == 1.0 && b == 1.0 {
            self.exposure
        } else {
            self.exposure * (0.299 * r + 0.587 * g + 0.114 * b)
        }
    }

    pub fn is_one(&self) -> bool {
        *self == PhotoGains::ONE
    }
}

impl Exposure {
    pub const NONE: Exposure = Exposure { gain: 0.0, white_balance: 0.0, level: 1.0 };

    /// The gains of photo `view` (seeded by the set's seed and the view, so
    /// independent of the thread count and of the other photos).
    pub fn photo(&self, seed: u64, view: usize) -> PhotoGains {
        if self.gain == 0.0 && self.white_balance == 0.0 {
            return PhotoGains { exposure: self.level, ..PhotoGains::ONE };
        }
        let mut rng = Rng::new(seed ^ 0x6578_706F_7375_7265 ^ (view as u64 + 1).wrapping_mul(0xA24B_AED4_963E_E407));
        let mut centred = |max: f64| 1.0 + max * (2.0 * rng.uniform() - 1.0);
        let exposure = self.level * centred(self.gain);
        let red = centred(self.white_balance);
        let blue = centred(self.white_balance);
        PhotoGains { exposure, white_balance: [red, 1.0, blue] }
    }
}
