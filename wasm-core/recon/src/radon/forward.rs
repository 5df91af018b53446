//! skimage's `radon`: rotate the (padded) image about its centre with
//! bilinear interpolation and zero fill, then sum each column.

use crate::error::{ReconError, Result};

/// Radon transform of a `size x size` row-major image at `thetas_deg`.
/// Returns the sinogram (`n_det x n_angles` row-major) and `n_det`: `size`
/// with `circle` (the image is assumed zero outside the inscribed circle),
/// else the side of the zero-padded square that holds the image's diagonal.
pub fn radon(image: &[f64], size: usize, thetas_deg: &[f64], circle: bool) -> Result<(Vec<f64>, usize)> {
    if size == 0 {
        return Err(ReconError::parameter("size", "the image is empty"));
    }
    if size > 1 << 14 {
        return Err(ReconError::parameter("size", format!("{size} pixels is more than the 16384 supported")));
    }
    if image.len() != size * size {
        return Err(ReconError::parameter("image", format!("{} values are not {size} x {size}", image.len())));
    }
    if thetas_deg.is_empty() {
        return Err(ReconError::parameter("thetas", "at least one projection angle is needed"));
    }
    if let Some(bad) = thetas_deg.iter().find(|t| !t.is_finite()) {
        return Err(ReconError::parameter("thetas", format!("angle {bad} is not a finite number")));
    }
    let (padded, n) = if circle { (image.to_vec(), size) } else { pad_to_diagonal(image, size) };
    let n_angles = thetas_deg.len();
    let center = (n / 2) as f64;
    let mut sino = vec![0.0; n * n_angles];
    let mut column = vec![0.0; n];
    for (a, theta) in thetas_deg.iter().enumerate() {
        let (s, c) = theta.to_radians().sin_cos();
        // skimage's inverse map: output (row y, col x) samples the input at
        // col = c x + s y + tx, row = -s x + c y + ty.
        let tx = -center * (c + s - 1.0);
        let ty = -center * (c - s - 1.0);
        column.fill(0.0);
        for y in 0..n {
            let yf = y as f64;
            for (x, acc) in column.iter_mut().enumerate() {
                let xf = x as f64;
                let col = c * xf + s * yf + tx;
                let row = -s * xf + c * yf + ty;
                *acc += bilinear(&padded, n, row, col);
            }
        }
        for (x, v) in column.iter().enumerate() {
            sino[x * n_angles + a] = *v;
        }
    }
    Ok((sino, n))
}

/// Zero-pads to `ceil(sqrt2 * size)` with skimage's centring.
fn pad_to_diagonal(image: &[f64], size: usize) -> (Vec<f64>, usize) {
    let pad = (std::f64::consts::SQRT_2 * size as f64 - size as f64).ceil() as usize;
    let n = size + pad;
    let before = n / 2 - size / 2;
    let mut out = vec![0.0; n * n];
    for (r, row) in image.chunks_exact(size).enumerate() {
        let start = (r + before) * n + before;
        out[start..start + size].copy_from_slice(row);
    }
    (out, n)
}

/// skimage's `bilinear_interpolation` with mode 'constant', cval 0.
#[inline]
fn bilinear(img: &[f64], n: usize, r: f64, c: f64) -> f64 {
    let (r0, c0) = (r.floor(), c.floor());
    let nf = n as f64;
    // Entirely outside: all four neighbours are zero.
    if r0 < -1.0 || c0 < -1.0 || r0 >= nf || c0 >= nf {
        return 0.0;
    }
    let (dr, dc) = (r - r0, c - c0);
    let (r0, c0) = (r0 as isize, c0 as isize);
    let (r1, c1) = (r.ceil() as isize, c.ceil() as isize);
    let px = |rr: isize, cc: isize| -> f64 {
        if rr < 0 || cc < 0 || rr >= n as isize || cc >= n as isize {
            0.0
        } else {
            img[rr as usize * n + cc as usize]
        }
    };
    let top = (1.0 - dc) * px(r0, c0) + dc * px(r0, c1);
    let bottom = (1.0 - dc) * px(r1, c0) + dc * px(r1, c1);
    (1.0 - dr) * top + dr * bottom
}
