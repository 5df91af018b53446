//! Filtered back-projection with scikit-image's semantics and scaling
//! (`skimage.transform.radon` / `iradon`, 0.26): same padding, same Fourier
//! filters, same interpolation rules, same `pi / (2 * n_angles)` factor, so a
//! slice here equals the one the thesis pipeline got from Python.
//!
//! Layouts are skimage's: an image is `size x size` row-major, a sinogram is
//! `n_det x n_angles` row-major (one row per detector, one column per angle).
//! The f64 functions are the reference ([`IradonPlan`] the same, prepared
//! once per geometry); [`FbpPlan`] is the fast f32 path for stacks of
//! slices sharing one geometry, and [`CallPlan`] what the library's
//! per-call `iradon` keeps (the fast loop in f64 where it applies).
//!
//! Measured on the thesis stack (232 slices, 309 detectors, 36 views over
//! 360 degrees, ramp, linear, circle), one thread of a shared 2-core machine:
//! scikit-image 0.26's iradon loop 5.8-8.6 s (about 25 ms of processor time
//! a call, `bench/skimage_fbp.py`); natively (`examples/fbp_stack.rs`,
//! `examples/iradon_calls.rs`) FbpPlan's stack 0.13 s four slices at a
//! time (0.39 s one by one), a per-call CallPlan 1.3 ms (the reference
//! 15 ms); as WebAssembly in Node 20 (`npm run bench`) the stack 0.24 s
//! (SIMD build; 0.44 s plain) and a call 1.7-1.8 ms. The back-projection is
//! the cost; the FFTs are a few per cent of it.

mod cache;
mod call;
mod exact;
mod filter;
mod forward;
mod iradon;
mod plan;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod simd;

pub use cache::{PlanBytes, PlanCache, PlanKey};
pub use call::CallPlan;
pub use exact::IradonPlan;
pub use filter::fourier_filter;
pub use forward::radon;
pub use iradon::iradon;
pub use plan::{FbpPlan, FbpPlanOf, Real, BATCH};

use crate::error::{ReconError, Result};

/// Frequency-domain filter applied to each projection before back-projection.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Filter {
    #[default]
    Ramp,
    SheppLogan,
    Cosine,
    Hamming,
    Hann,
    /// No filtering (skimage's `filter_name=None`): a plain back-projection.
    None,
}

impl Filter {
    /// Parses skimage's filter names (plus `shepp_logan`, which shells and
    /// URLs produce).
    pub fn parse(name: &str) -> Result<Filter> {
        match name.trim().to_ascii_lowercase().as_str() {
            "ramp" => Ok(Filter::Ramp),
            "shepp-logan" | "shepp_logan" => Ok(Filter::SheppLogan),
            "cosine" => Ok(Filter::Cosine),
            "hamming" => Ok(Filter::Hamming),
            "hann" => Ok(Filter::Hann),
            "none" => Ok(Filter::None),
            _ => Err(ReconError::parameter(
                "filter",
                format!("unknown filter \"{name}\"; use ramp, shepp-logan, cosine, hamming, hann or none"),
            )),
        }
    }
}

/// How filtered projections are sampled at each pixel's detector position.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Interpolation {
    /// `np.interp(..., left=0, right=0)`.
    #[default]
    Linear,
    /// `scipy.interpolate.interp1d(kind="nearest", fill_value=0)`: halves round down.
    Nearest,
    /// `scipy.interpolate.interp1d(kind="cubic", fill_value=0)`: the
    /// not-a-knot interpolating cubic spline of each filtered projection.
    Cubic,
}

impl Interpolation {
    pub fn parse(name: &str) -> Result<Interpolation> {
        match name.trim().to_ascii_lowercase().as_str() {
            "linear" => Ok(Interpolation::Linear),
            "nearest" => Ok(Interpolation::Nearest),
            "cubic" => Ok(Interpolation::Cubic),
            _ => Err(ReconError::parameter(
                "interpolation",
                format!("unknown interpolation \"{name}\"; use linear, nearest or cubic"),
            )),
        }
    }
}

/// `iradon`'s keyword arguments; `Default` is skimage's defaults.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IradonOptions {
    pub filter: Filter,
    pub interpolation: Interpolation,
    /// Assume the object lies inside the inscribed circle: the sinogram is
    /// padded to the square's diagonal and pixels outside the circle are zero.
    pub circle: bool,
    /// Side of the square output; `None` is `n_det` (circle) or
    /// `floor(n_det / sqrt 2)` (no circle), as skimage.
    pub output_size: Option<usize>,
}

impl Default for IradonOptions {
    fn default() -> Self {
        IradonOptions { filter: Filter::Ramp, interpolation: Interpolation::Linear, circle: true, output_size: None }
    }
}

/// Geometry shared by `iradon` and `FbpPlan`, derived exactly as skimage does.
#[derive(Clone, Debug)]
pub(crate) struct Geometry {
    pub n_det: usize,
    /// Detector rows after the circle padding (`img_shape` in skimage).
    pub n_rows: usize,
    /// Rows of zeros put before the sinogram by the circle padding.
    pub pad_before: usize,
    /// FFT length: max(64, next power of two >= 2 * n_rows).
    pub fft_len: usize,
    pub output_size: usize,
    pub angles_rad: Vec<f64>,
}

impl Geometry {
    pub fn new(n_det: usize, thetas_deg: &[f64], opts: &IradonOptions) -> Result<Geometry> {
        if n_det == 0 {
            return Err(ReconError::parameter("n_det", "the sinogram has no detector rows"));
        }
        if opts.interpolation == Interpolation::Cubic && n_det < 4 {
            // scipy's cubic spline needs four points too.
            return Err(ReconError::parameter(
                "interpolation",
                format!("cubic needs at least 4 detector rows, the sinogram has {n_det}"),
            ));
        }
        if thetas_deg.is_empty() {
            return Err(ReconError::parameter("thetas", "at least one projection angle is needed"));
        }
        if let Some(bad) = thetas_deg.iter().find(|t| !t.is_finite()) {
            return Err(ReconError::parameter("thetas", format!("angle {bad} is not a finite number")));
        }
        // Keeps every size below comfortably addressable in 32-bit WebAssembly.
        if n_det > 1 << 14 {
            return Err(ReconError::parameter(
                "n_det",
                format!("{n_det} detector rows is more than the 16384 supported"),
            ));
        }
        let output_size = match opts.output_size {
            Some(s) => s,
            None if opts.circle => n_det,
            None => ((n_det * n_det) as f64 / 2.0).sqrt().floor() as usize,
        };
        if output_size == 0 {
            return Err(ReconError::parameter("output_size", "the output image would be empty"));
        }
        if output_size > 1 << 14 {
            return Err(ReconError::parameter(
                "output_size",
                format!("{output_size} is more than the 16384 supported"),
            ));
        }
        let (n_rows, pad_before) = if opts.circle {
            let diagonal = (std::f64::consts::SQRT_2 * n_det as f64).ceil() as usize;
            (diagonal, diagonal / 2 - n_det / 2)
        } else {
            (n_det, 0)
        };
        let fft_len = (2 * n_rows).next_power_of_two().max(64);
        let angles_rad = thetas_deg.iter().map(|t| t.to_radians()).collect();
        Ok(Geometry { n_det, n_rows, pad_before, fft_len, output_size, angles_rad })
    }

    /// Per output row, the half-open range of columns reconstructed: with
    /// `circle`, the pixels the reference keeps (xpr^2 + ypr^2 <= radius^2
    /// in integers; it zeroes the rest), else the whole row.
    pub fn spans(&self, circle: bool) -> Vec<(usize, usize)> {
        let size = self.output_size;
        let radius = (size / 2) as isize;
        (0..size)
            .map(|i| {
                let x = i as isize - radius;
                let room = radius * radius - x * x;
                if !circle {
                    return (0, size);
                }
                if room < 0 {
                    return (0, 0);
                }
                // The integer square root of room, exactly.
                let mut w = (room as f64).sqrt() as isize;
                while w * w > room {
                    w -= 1;
                }
                while (w + 1) * (w + 1) <= room {
                    w += 1;
                }
                ((radius - w).max(0) as usize, ((radius + w + 1) as usize).min(size))
            })
            .collect()
    }

    /// An output buffer of `len` values must be `output_size^2`.
    pub fn check_output(&self, len: usize) -> Result<()> {
        let size = self.output_size;
        if size.checked_mul(size) != Some(len) {
            return Err(ReconError::parameter(
                "out",
                format!("the output buffer holds {len} values, not {size} x {size}"),
            ));
        }
        Ok(())
    }

    pub fn check_sinogram(&self, len: usize) -> Result<()> {
        let n_angles = self.angles_rad.len();
        if self.n_det.checked_mul(n_angles) != Some(len) {
            return Err(ReconError::parameter(
                "thetas",
                format!(
                    "{n_angles} angles do not match the sinogram: {len} values are not {} detector rows x {n_angles} projections",
                    self.n_det
                ),
            ));
        }
        Ok(())
    }
}
