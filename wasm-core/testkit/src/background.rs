//! What is behind the model: a wall or a cloth sweep of any colour, lit
//! unevenly from top to bottom, and for cloth a woven texture with soft
//! folds. The backdrop is far behind the table and neither it nor the
//! camera moves, so it is an image-space pattern, the same in every photo
//! of a set (seeded by the set's seed, not the view).
//!
//! Brightness at pixel row v of a photo H rows high:
//! `gradient(v) * (1 + cloth * (folds + weave))`, `gradient(v) = 1 +
//! gradient * (0.5 - v / H)` (lighter at the top for a positive gradient),
//! times `colour`. Folds are a few wandering sine ridges, mostly vertical
//! (cloth hangs), 4-32 % of the photo width apart, about +-15 % at cloth 1;
//! the weave is a plain over-under pattern of 3.3 px threads, each thread
//! a little lighter or darker than the next, about +-5 % at cloth 1. Each term is separable in u and v, so a
//! whole photo costs a few multiply-adds per pixel.

use super::Rng;
use std::f64::consts::TAU;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Backdrop {
    /// Linear RGB level (0..255) at the middle row of the photo.
    pub colour: [f64; 3],
    /// Relative brightness change from the top of the photo to the bottom
    /// (0.3: the top row 15 % brighter and the bottom row 15 % darker than
    /// the middle).
    pub gradient: f64,
    /// Cloth texture strength: 0 a plain wall, 1 a typical woven sweep.
    pub cloth: f64,
    /// A busy background, not plain: the share (0-1) of the backdrop
    /// covered by a shelf's books and boxes of other shades (the photo
    /// check's "background not plain"). The same in every photo of a set.
    pub clutter: f64,
}

impl Backdrop {
    /// A plain, evenly lit grey wall at `level`.
    pub fn flat(level: f64) -> Self {
        Backdrop { colour: [level; 3], gradient: 0.0, cloth: 0.0, clutter: 0.0 }
    }

    /// The backdrop of a `width` x `height` photo.
    pub fn image(&self, width: usize, height: usize, seed: u64) -> BackdropImage {
        let colour = self.colour.map(|c| c as f32);
        let plain = self.gradient == 0.0 && self.cloth == 0.0;
        if plain && self.clutter <= 0.0 {
            return BackdropImage { width, height, colour, brightness: None };
        }
        if plain {
            let mut brightness = vec![1f32; width * height];
            self.add_clutter(&mut brightness, width, height, seed);
            return BackdropImage { width, height, colour, brightness: Some(brightness) };
        }
        let mut rng = Rng::new(seed ^ 0x636C_6F74_685F_6261); // "cloth_ba"
        let (w, h) = (width as f64, height as f64);
        // Folds: sin(A(u) + B(v)) with A = kx u + phase, B = ky v + meander(v).
        let folds: Vec<(f64, f64, f64, f64, f64, f64, f64)> = (0..9)
            .map(|_| {
                let lambda = w * (0.04 + 0.28 * rng.uniform());
                let angle = (rng.uniform() - 0.5) * 0.5; // within ~15 degrees of horizontal
                let k = TAU / lambda;
                // Longer folds are deeper.
                let amp = 0.065 * (lambda / (0.3 * w)).sqrt();
                let meander = 0.6 + 1.2 * rng.uniform();
                let period = h * (0.6 + 1.2 * rng.uniform());
                (k * angle.cos(), k * angle.sin(), TAU * rng.uniform(), amp, meander, TAU / period, TAU * rng.uniform())
            })
            .collect();
        let pitch = 3.3;
        let thread = |i: i64, salt: u64| -> f64 {
            let mut r = Rng::new(seed ^ salt ^ (i as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
            2.0 * r.uniform() - 1.0
        };
        let cols: Vec<(Vec<f64>, Vec<f64>, f64, f64)> = (0..width)
            .map(|i| {
                let u = i as f64 + 0.5;
                let (sa, ca): (Vec<f64>, Vec<f64>) = folds.iter().map(|f| (f.0 * u + f.2).sin_cos()).unzip();
                (sa, ca, (TAU * u / pitch).sin(), thread((u / pitch).floor() as i64, 0x5741_5250))
            })
            .collect();
        let mut brightness = vec![0f32; width * height];
        for j in 0..height {
            let v = j as f64 + 0.5;
            let grad = 1.0 + self.gradient * (0.5 - v / h);
            let (sb, cb): (Vec<f64>, Vec<f64>) =
                folds.iter().map(|f| (f.1 * v + f.4 * (f.5 * v + f.6).sin()).sin_cos()).unzip();
            let sy = (TAU * v / pitch).sin();
            let row_thread = thread((v / pitch).floor() as i64, 0x5745_4654);
            let row = &mut brightness[j * width..(j + 1) * width];
            for (i, px) in row.iter_mut().enumerate() {
                let (sa, ca, sx, col_thread) = &cols[i];
                let mut fold = 0.0;
                for k in 0..folds.len() {
                    fold += folds[k].3 * (sa[k] * cb[k] + ca[k] * sb[k]);
                }
                let weave = 0.07 * (0.4 * sx * sy + 0.3 * col_thread + 0.3 * row_thread);
                *px = (grad * (1.0 + self.cloth * (fold + weave))).max(0.0) as f32;
            }
        }
        self.add_clutter(&mut brightness, width, height, seed);
        BackdropImage { width, height, colour, brightness: Some(brightness) }
    }

    /// Books on shelves: rows of upright blocks of random width and shade
    /// over `clutter` of the backdrop (a block's brightness 0.3 to 3 times
    /// the wall's).
    fn add_clutter(&self, brightness: &mut [f32], width: usize, height: usize, seed: u64) {
        if self.clutter <= 0.0 {
            return;
        }
        let mut rng = Rng::new(seed ^ 0x7368_656C_665F_626B); // "shelf_bk"
        let shelf = (height / 6).max(4);
        for top in (0..height).step_by(shelf) {
            let mut x = 0;
            while x < width {
                let w = ((0.01 + 0.04 * rng.uniform()) * width as f64).ceil() as usize;
                if rng.uniform() < self.clutter {
                    let f = (0.3 + 2.7 * rng.uniform()) as f32;
                    let h = ((0.5 + 0.45 * rng.uniform()) * shelf as f64) as usize;
                    for y in top + shelf - h.min(shelf)..(top + shelf).min(height) {
                        for b in &mut brightness[y * width + x..y * width + (x + w).min(width)] {
                            *b *= f;
                        }
                    }
                }
                x += w;
            }
        }
    }
}

/// A backdrop laid out for one photo size.
#[derive(Clone, Debug, PartialEq)]
pub struct BackdropImage {
    pub width: usize,
    pub height: usize,
    colour: [f32; 3],
    /// Relative brightness per pixel; None for a plain, evenly lit wall.
    brightness: Option<Vec<f32>>,
}

impl BackdropImage {
    /// Linear RGB at pixel (i, j).
    #[inline]
    pub fn at(&self, i: usize, j: usize) -> [f32; 3] {
        match &self.brightness {
            None => self.colour,
            Some(b) => {
                let f = b[j * self.width + i];
                self.colour.map(|c| c * f)
            }
        }
    }

    /// True when every pixel is the same (blurring it changes nothing).
    pub fn is_plain(&self) -> bool {
        self.brightness.is_none()
    }
}
