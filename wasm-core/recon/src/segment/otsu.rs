//! Otsu's threshold, bit-for-bit as scikit-image 0.26 `threshold_otsu`
//! computes it for an integer image.
//!
//! skimage histograms an integer image by bincount over [min, max] (bin
//! centres are the integer values), casts the counts to float32, and then:
//!
//! ```text
//! weight1 = cumsum(counts)                      # float32
//! weight2 = cumsum(counts[::-1])[::-1]          # float32
//! mean1 = cumsum(counts * centres) / weight1    # float64 (f32 * int64)
//! mean2 = (cumsum((counts * centres)[::-1]) / weight2[::-1])[::-1]
//! variance12 = weight1[:-1] * weight2[1:] * (mean1[:-1] - mean2[1:]) ** 2
//! threshold = centres[argmax(variance12)]      # first maximum
//! ```
//!
//! The float32 products and sums are reproduced exactly (the product
//! `weight1 * weight2` is rounded to float32 before it meets the float64
//! means), so near-ties on multi-megapixel images resolve as in skimage.
//! A constant image returns its value.

/// scikit-image's `threshold_otsu` on a uint8 image, exactly. Foreground is
/// `grey > t`. An empty slice returns 0.
pub fn otsu_threshold(grey: &[u8]) -> f64 {
    let Some(&first) = grey.first() else { return 0.0 };
    if grey.iter().all(|&v| v == first) {
        return first as f64;
    }
    otsu_threshold_counts(&histogram(grey))
}

/// The 256-bin histogram of a grey image.
pub fn histogram(grey: &[u8]) -> [u64; 256] {
    // Four partial histograms avoid store-to-load stalls on runs of equal values.
    let mut h = [[0u64; 256]; 4];
    let mut chunks = grey.chunks_exact(4);
    for c in &mut chunks {
        h[0][c[0] as usize] += 1;
        h[1][c[1] as usize] += 1;
        h[2][c[2] as usize] += 1;
        h[3][c[3] as usize] += 1;
    }
    for &v in chunks.remainder() {
        h[0][v as usize] += 1;
    }
    let mut out = [0u64; 256];
    for (i, o) in out.iter_mut().enumerate() {
        *o = h[0][i] + h[1][i] + h[2][i] + h[3][i];
    }
    out
}

/// `threshold_otsu` of the image whose histogram is `counts` (index = grey
/// level), exactly as skimage computes it from the image. An all-zero
/// histogram returns 0; a single occupied level returns that level.
pub fn otsu_threshold_counts(counts: &[u64; 256]) -> f64 {
    let Some(lo) = counts.iter().position(|&c| c > 0) else { return 0.0 };
    let hi = counts.iter().rposition(|&c| c > 0).unwrap_or(lo);
    if lo == hi {
        return lo as f64;
    }
    let n = hi - lo + 1;
    let c32: Vec<f32> = counts[lo..=hi].iter().map(|&c| c as f32).collect();
    // weight1 / mean1 numerators, forward.
    let mut w1 = vec![0f32; n];
    let mut m1 = vec![0f64; n];
    let (mut acc_w, mut acc_m) = (0f32, 0f64);
    for i in 0..n {
        acc_w += c32[i];
        acc_m += c32[i] as f64 * (lo + i) as f64;
        w1[i] = acc_w;
        m1[i] = acc_m / acc_w as f64;
    }
    // weight2 / mean2, backward.
    let mut w2 = vec![0f32; n];
    let mut m2 = vec![0f64; n];
    let (mut acc_w, mut acc_m) = (0f32, 0f64);
    for i in (0..n).rev() {
        acc_w += c32[i];
        acc_m += c32[i] as f64 * (lo + i) as f64;
        w2[i] = acc_w;
        m2[i] = acc_m / acc_w as f64;
    }
    let mut best = f64::NEG_INFINITY;
    let mut idx = 0usize;
    for i in 0..n - 1 {
        let d = m1[i] - m2[i + 1];
        let v = (w1[i] * w2[i + 1]) as f64 * (d * d);
        // np.argmax: first maximum; a NaN would win, but none can occur here
        // (both weights are positive after trimming to [min, max]).
        if v > best || (v.is_nan() && !best.is_nan()) {
            best = v;
            idx = i;
        }
    }
    (lo + idx) as f64
}

/// scikit-image's threshold_otsu on a float image: 256 bins over
/// [min, max], bin centres, argmax of the between-class variance.
pub fn otsu_float(values: &[f32]) -> f64 {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &v in values {
        lo = lo.min(v as f64);
        hi = hi.max(v as f64);
    }
    if !(hi > lo) {
        return lo;
    }
    const NB: usize = 256;
    let mut hist = [0f64; NB];
    let width = (hi - lo) / NB as f64;
    for &v in values {
        // numpy.histogram: the last bin is closed on the right.
        let b = (((v as f64 - lo) / width) as usize).min(NB - 1);
        hist[b] += 1.0;
    }
    let centres: Vec<f64> = (0..NB).map(|i| lo + width * (i as f64 + 0.5)).collect();
    let mut w1 = [0f64; NB];
    let mut m1 = [0f64; NB];
    let (mut cw, mut cm) = (0.0, 0.0);
    for i in 0..NB {
        cw += hist[i];
        cm += hist[i] * centres[i];
        w1[i] = cw;
        m1[i] = if cw > 0.0 { cm / cw } else { 0.0 };
    }
    let mut w2 = [0f64; NB];
    let mut m2 = [0f64; NB];
    let (mut cw, mut cm) = (0.0, 0.0);
    for i in (0..NB).rev() {
        cw += hist[i];
        cm += hist[i] * centres[i];
        w2[i] = cw;
        m2[i] = if cw > 0.0 { cm / cw } else { 0.0 };
    }
    let mut best = (f64::NEG_INFINITY, 0usize);
    for i in 0..NB - 1 {
        let v = w1[i] * w2[i + 1] * (m1[i] - m2[i + 1]).powi(2);
        if v > best.0 {
            best = (v, i);
        }
    }
    centres[best.1]
}
