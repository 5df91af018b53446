//! Signed Euclidean distance maps of silhouettes: positive inside, negative
//! outside, zero on the boundary, in pixels.
//!
//! Exact squared EDT by Felzenszwalb & Huttenlocher (2012): a linear
//! two-scan distance along columns, then the lower envelope of parabolas
//! along rows, tracking the nearest site (feature transform). O(pixels), a
//! few reused row buffers.
//!
//! Binary map: an inside pixel at distance d from the nearest outside pixel
//! centre gets d - 0.5, an outside one -(d - 0.5): for a straight edge the
//! zero lies halfway between the last inside and the first outside centre.
//!
//! Sub-pixel map: every boundary pixel s (8-adjacent to the other class)
//! gets its own signed distance sigma(s) to the 50 %-coverage edge, measured
//! on the grey levels (see `boundary_sigma`); every other pixel p gets
//! |p - s| + sigma(s) (inside) or -|p - s| + sigma(s) (outside) from its
//! nearest boundary site s of the other class, as in the anti-aliased EDT of
//! Gustavson & Strand (2011), where the binary map uses sigma = -+0.5.

use super::hysteresis::{bbox, crop, local_levels, smooth16, Rect, MIN_LOCAL_CONTRAST, WORK_MARGIN};
use super::Segmentation;
use crate::grid::{Grey, Mask};

const NONE: u32 = u32::MAX;

/// Reusable buffers for one transform.
struct Edt {
    w: usize,
    h: usize,
    /// Column pass: distance (rows) to the nearest site in the column.
    col: Vec<u32>,
    /// Column pass: row of that site.
    col_site: Vec<u32>,
    f: Vec<i64>,
    v: Vec<usize>,
    z: Vec<f64>,
}

impl Edt {
    fn new(w: usize, h: usize, features: bool) -> Self {
        Edt {
            w,
            h,
            col: vec![0; w * h],
            col_site: if features { vec![0; w * h] } else { Vec::new() },
            f: vec![0; w],
            v: vec![0; w],
            z: vec![0.0; w + 1],
        }
    }

    /// Runs the transform with sites where `site(mask_value)` holds and calls
    /// `emit(pixel, squared distance, nearest site index)` for every pixel
    /// that is not a site and has a site somewhere.
    fn run<const FEATURES: bool>(&mut self, mask: &[u8], site_value: bool, mut emit: impl FnMut(usize, i64, usize)) {
        let (w, h) = (self.w, self.h);
        let is_site = |v: u8| (v != 0) == site_value;
        // Column pass, forward then backward, row by row (cache friendly,
        // branch-free so it vectorises; NONE saturates).
        for y in 0..h {
            let (before, rest) = self.col.split_at_mut(y * w);
            let cur = &mut rest[..w];
            let mrow = &mask[y * w..(y + 1) * w];
            if y == 0 {
                for (c, &m) in cur.iter_mut().zip(mrow) {
                    *c = if is_site(m) { 0 } else { NONE };
                }
            } else {
                let prev = &before[(y - 1) * w..];
                for ((c, &m), &p) in cur.iter_mut().zip(mrow).zip(prev) {
                    *c = if is_site(m) { 0 } else { p.saturating_add(1) };
                }
            }
            if FEATURES {
                let (sb, sr) = self.col_site.split_at_mut(y * w);
                let scur = &mut sr[..w];
                if y == 0 {
                    scur.fill(0);
                } else {
                    let sprev = &sb[(y - 1) * w..];
                    for ((sc, &m), &sp) in scur.iter_mut().zip(mrow).zip(sprev) {
                        *sc = if is_site(m) { y as u32 } else { sp };
                    }
                }
            }
        }
        for y in (0..h.saturating_sub(1)).rev() {
            let (head, tail) = self.col.split_at_mut((y + 1) * w);
            let cur = &mut head[y * w..];
            let below = &tail[..w];
            if FEATURES {
                let (sh, st) = self.col_site.split_at_mut((y + 1) * w);
                let scur = &mut sh[y * w..];
                let sbelow = &st[..w];
                for (((c, &b), sc), &sb) in cur.iter_mut().zip(below).zip(scur.iter_mut()).zip(sbelow) {
                    let nb = b.saturating_add(1);
                    if nb < *c {
                        *c = nb;
                        *sc = sb;
                    }
                }
            } else {
                for (c, &b) in cur.iter_mut().zip(below) {
                    *c = (*c).min(b.saturating_add(1));
                }
            }
        }
        // Row pass: lower envelope of parabolas f(q) + (x - q)^2.
        for y in 0..h {
            let row = y * w;
            let mut k: usize = 0;
            let mut any = false;
            for q in 0..w {
                let c = self.col[row + q];
                if c == NONE {
                    continue;
                }
                let fq = (c as i64) * (c as i64);
                self.f[q] = fq;
                if !any {
                    any = true;
                    k = 0;
                    self.v[0] = q;
                    self.z[0] = f64::NEG_INFINITY;
                    self.z[1] = f64::INFINITY;
                    continue;
                }
                let qi = q as i64;
                let mut s;
                loop {
                    let p = self.v[k] as i64;
                    s = ((fq + qi * qi) - (self.f[p as usize] + p * p)) as f64 / (2 * (qi - p)) as f64;
                    if s <= self.z[k] {
                        // z[0] = -inf, so k > 0 here.
                        k -= 1;
                    } else {
                        break;
                    }
                }
                k += 1;
                self.v[k] = q;
                self.z[k] = s;
                self.z[k + 1] = f64::INFINITY;
            }
            if !any {
                continue;
            }
            let mut k = 0usize;
            for x in 0..w {
                while self.z[k + 1] < x as f64 {
                    k += 1;
                }
                let i = row + x;
                if is_site(mask[i]) {
                    continue;
                }
                let q = self.v[k];
                let dx = x as i64 - q as i64;
                let d2 = dx * dx + self.f[q];
                let site = if FEATURES { self.col_site[row + q] as usize * w + q } else { 0 };
                emit(i, d2, site);
            }
        }
    }
}

/// Value given where the other class does not exist at all (an empty or
/// full mask): farther than anything in the image.
fn far(w: usize, h: usize) -> f32 {
    (w + h) as f32
}

fn valid(mask: &Mask) -> bool {
    mask.width > 0 && mask.height > 0 && mask.data.len() == mask.width * mask.height
}

/// Signed Euclidean distance in pixels, positive inside, negative outside:
/// inside pixel next to a straight edge +0.5, outside -0.5. Exact EDT,
/// O(pixels). Where the other class is absent, +-(width + height).
pub fn signed_distance(mask: &Mask) -> Vec<f32> {
    if !valid(mask) {
        return vec![0.0; mask.data.len()];
    }
    let (w, h) = (mask.width, mask.height);
    let big = far(w, h);
    let mut out: Vec<f32> = mask.data.iter().map(|&v| if v != 0 { big } else { -big }).collect();
    // Inside pixels: distance to the nearest outside pixel, computed in the
    // mask's bounding box plus a 1 px ring (the nearest outside pixel of any
    // inside pixel is in it: clamping a farther one to the ring only brings
    // it closer).
    if let Some(r) = bbox(mask, 1) {
        let sub = crop(&mask.data, w, r);
        let cw = r.width();
        let mut edt = Edt::new(cw, r.height(), false);
        edt.run::<false>(&sub, false, |c, d2, _| out[(r.y0 + c / cw) * w + r.x0 + c % cw] = (d2 as f32).sqrt() - 0.5);
    }
    // Outside pixels: distance to the nearest inside pixel.
    let mut edt = Edt::new(w, h, false);
    edt.run::<false>(&mask.data, true, |i, d2, _| out[i] = 0.5 - (d2 as f32).sqrt());
    out
}

/// Maximum |sigma| at a boundary pixel: the edge is searched within
/// SEARCH px along the profile. The grown region of a bright, blurred edge
/// reaches 2-3 px into the blur's tail, so the edge can be that far in.
const SEARCH: i64 = 5;

/// The image axis closest to the grey gradient at (x, y) of the smoothed
/// image: a unit step (ux, uy) pointing to brighter (inward) and the cosine
/// between that axis and the gradient. `None` on a flat patch.
fn gradient_axis(g16: &[u16], w: usize, h: usize, x: i64, y: i64) -> Option<(i64, i64, f32)> {
    let at = |xx: i64, yy: i64| -> i32 {
        let xx = xx.clamp(0, w as i64 - 1) as usize;
        let yy = yy.clamp(0, h as i64 - 1) as usize;
        g16[yy * w + xx] as i32
    };
    // Sobel gradient.
    let gx = (at(x + 1, y - 1) + 2 * at(x + 1, y) + at(x + 1, y + 1))
        - (at(x - 1, y - 1) + 2 * at(x - 1, y) + at(x - 1, y + 1));
    let gy = (at(x - 1, y + 1) + 2 * at(x, y + 1) + at(x + 1, y + 1))
        - (at(x - 1, y - 1) + 2 * at(x, y - 1) + at(x + 1, y - 1));
    if gx == 0 && gy == 0 {
        return None;
    }
    let (fx, fy) = (gx as f32, gy as f32);
    let norm = (fx * fx + fy * fy).sqrt();
    Some(if gx.abs() >= gy.abs() {
        (gx.signum() as i64, 0i64, fx.abs() / norm)
    } else {
        (0i64, gy.signum() as i64, fy.abs() / norm)
    })
}

/// Signed distance from the centre of boundary pixel `i` to the 50 %
/// Signed distance from the centre of boundary pixel `i` to the 50 %
/// coverage edge (positive if the edge lies outward of it, i.e. the centre
/// is inside), measured on the smoothed grey profile through `i` along the
/// image axis closest to the grey gradient. `None` if no edge is found.
fn boundary_sigma(g16: &[u16], w: usize, h: usize, i: usize, mid16: f32, inside: bool) -> Option<f32> {
    let (x, y) = ((i % w) as i64, (i / w) as i64);
    let at = |xx: i64, yy: i64| -> i32 {
        let xx = xx.clamp(0, w as i64 - 1) as usize;
        let yy = yy.clamp(0, h as i64 - 1) as usize;
        g16[yy * w + xx] as i32
    };
    let (ux, uy, cosang) = gradient_axis(g16, w, h, x, y)?;
    // Nominal edge position along u: 0.5 px outward (-u) of an inside pixel,
    // 0.5 px inward of an outside one.
    let nominal = if inside { -0.5 } else { 0.5 };
    let mut best: Option<f32> = None;
    for k in -SEARCH..SEARCH {
        let (ax, ay) = (x + k * ux, y + k * uy);
        let (bx, by) = (ax + ux, ay + uy);
        if ax < 0 || ay < 0 || bx < 0 || by < 0 || ax >= w as i64 || bx >= w as i64 || ay >= h as i64 || by >= h as i64
        {
            continue;
        }
        let a = at(ax, ay) as f32;
        let b = at(bx, by) as f32;
        if a <= mid16 && b > mid16 {
            let t = k as f32 + (mid16 - a) / (b - a);
            if best.is_none_or(|bt| (t - nominal).abs() < (bt - nominal).abs()) {
                best = Some(t);
            }
        }
    }
    // The edge at t along u (inward): the centre is inside by -t * cos.
    best.map(|t| -t * cosang)
}

/// Signed distance from the centre of boundary pixel `i` to a blurred
/// edge: where the smoothed grey rises fastest along the image axis
/// closest to the gradient (a parabola through the largest step and its
/// neighbours). For a blurred step that is the 50 % point whatever the
/// object's brightness; the midpoint between background and a local object
/// level is not, because that level, read a few pixels in, is dimmer than
/// the edge on a bright lit rim (edge placed outwards) and brighter on a
/// dark Lambert rim (inwards). On a dark rim that brightens inwards the
/// steepest rise lies a fraction of the blur inside the edge.
fn peak_sigma(g16: &[u16], w: usize, h: usize, i: usize) -> Option<f32> {
    let (x, y) = ((i % w) as i64, (i / w) as i64);
    let (ux, uy, cosang) = gradient_axis(g16, w, h, x, y)?;
    let at = |k: i64| -> Option<f32> {
        let (xx, yy) = (x + k * ux, y + k * uy);
        (xx >= 0 && yy >= 0 && xx < w as i64 && yy < h as i64).then(|| g16[yy as usize * w + xx as usize] as f32)
    };
    // d[j] = a(k0 + j + 1) - a(k0 + j), the slope at k0 + j + 0.5.
    // A fixed array: this runs for every boundary pixel of every photo.
    let k0 = -SEARCH;
    let mut d = [f32::NEG_INFINITY; 2 * SEARCH as usize + 1];
    for (j, dj) in d.iter_mut().enumerate() {
        let k = k0 + j as i64;
        if let (Some(a), Some(b)) = (at(k), at(k + 1)) {
            *dj = b - a;
        }
    }
    let (j, &m) = d.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1))?;
    if !(m > 0.0) || j == 0 || j + 1 == d.len() {
        return None;
    }
    let (l, r) = (d[j - 1], d[j + 1]);
    let den = l - 2.0 * m + r;
    let off = if den < 0.0 { (0.5 * (l - r) / den).clamp(-0.5, 0.5) } else { 0.0 };
    let t = k0 as f32 + j as f32 + 0.5 + off;
    Some(-t * cosang)
}

/// Signed distance (px) from pixel `i` to the edge, from pixel coverage:
/// along the image axis closest to the grey gradient, the edge lies where
/// the summed coverage of the pixels crossing it says. Coverage is
/// (grey - background) / (object grey at the edge), the object grey being
/// extrapolated from the first two inside pixels: under frontal light the
/// brightness falls steeply towards the silhouette (the surface turns away),
/// so a level read deeper inside puts the edge too far in.
#[allow(clippy::too_many_arguments)]
fn coverage_sigma(
    g16: &[u16],
    grey: &[u8],
    mask: &[u8],
    w: usize,
    h: usize,
    i: usize,
    bg: f32,
    noise: f32,
) -> Option<f32> {
    let (x, y) = ((i % w) as i64, (i / w) as i64);
    let (ux, uy, cosang) = gradient_axis(g16, w, h, x, y)?;
    let inb = |k: i64| -> Option<usize> {
        let (xx, yy) = (x + k * ux, y + k * uy);
        (xx >= 0 && yy >= 0 && xx < w as i64 && yy < h as i64).then(|| yy as usize * w + xx as usize)
    };
    let is_in = |k: i64| inb(k).is_some_and(|j| mask[j] != 0);
    let g = |k: i64| -> Option<f32> { inb(k).map(|j| grey[j] as f32) };
    // p: the outermost pixel with object signal, just outside or at the
    // mask's edge; q = p + 1 must be inside.
    let signal = (3.0 * noise).max(2.0);
    let mut p = None;
    for k in -SEARCH..SEARCH {
        if g(k)? - bg > signal && is_in(k + 1) {
            p = Some(k);
            break;
        }
    }
    let p = p?;
    let gq = g(p + 1)?;
    let gq2 = g(p + 2).unwrap_or(gq);
    // Object grey at the edge: the next pixel in, stepped half a pixel back
    // along the shading ramp.
    let edge_level = gq - 0.5 * (gq2 - gq).max(0.0);
    let span = edge_level - bg;
    if span < MIN_LOCAL_CONTRAST {
        return None;
    }
    // Only for sharp edges: a ramp of partial pixels means blur.
    if g(p - 1).is_none_or(|v| v - bg > (0.05 * span).max(signal)) {
        return None;
    }
    // And the partial pixel must be followed by a jump, not a ramp (blur).
    let g0 = g(p)?;
    if gq - g0 < 2.0 * (gq2 - gq).max(0.0) {
        return None;
    }
    let alpha = ((g0 - bg) / span).clamp(0.0, 1.0);
    // Edge position along u, relative to this pixel's centre.
    let e = p as f32 + 0.5 - alpha;
    Some(-e * cosang)
}

/// Sub-pixel signed distance: as [`signed_distance`], but every boundary
/// pixel's distance to the edge is measured where the smoothed grey crosses
/// the local midpoint between the background level and the local object
/// level (50 % pixel coverage), and propagated to the rest of the image by
/// the feature transform. Falls back to the binary value where the local
/// contrast is too low or no crossing is found.
pub fn signed_distance_subpixel(grey: &Grey, seg: &Segmentation) -> Vec<f32> {
    // Start from the whole grown region when there is one (see `rim`).
    let mask =
        seg.rim.as_ref().filter(|r| r.width == seg.mask.width && r.height == seg.mask.height).unwrap_or(&seg.mask);
    if !valid(mask) || grey.width != mask.width || grey.height != mask.height || grey.data.len() != mask.data.len() {
        return signed_distance(mask);
    }
    let (w, h) = (mask.width, mask.height);
    let big = far(w, h);
    let m = &mask.data;
    let mut out: Vec<f32> = m.iter().map(|&v| if v != 0 { big } else { -big }).collect();
    let mut is_boundary = vec![0u8; w * h];
    // Boundary pixels get their own sigma; the rest is filled below. All of
    // them, and everything the local levels read, lie in the mask's
    // bounding box plus a margin (the whole image if the mask is empty).
    let r = bbox(mask, WORK_MARGIN).unwrap_or(Rect { x0: 0, y0: 0, x1: w, y1: h });
    let (cw, ch) = (r.width(), r.height());
    let sub_grey = Grey { width: cw, height: ch, data: crop(&grey.data, w, r) };
    let sub_mask = Mask { width: cw, height: ch, data: crop(m, w, r) };
    let g16 = smooth16(&sub_grey);
    let lv = local_levels(&g16, &sub_mask);
    let global16 = (seg.background * 16.0) as f32;
    let sm = &sub_mask.data;
    for (k, (&c, &obj)) in lv.band.iter().zip(&lv.object16).enumerate() {
        let c = c as usize;
        let bg16 = lv.background_or(k, global16);
        let (x, y) = (c % cw, c / cw);
        let inside = sm[c] != 0;
        let mut boundary = false;
        'n: for yy in y.saturating_sub(1)..=(y + 1).min(ch - 1) {
            for xx in x.saturating_sub(1)..=(x + 1).min(cw - 1) {
                if (sm[yy * cw + xx] != 0) != inside {
                    boundary = true;
                    break 'n;
                }
            }
        }
        if !boundary {
            continue;
        }
        let i = (r.y0 + y) * w + r.x0 + x;
        is_boundary[i] = 1;
        let nominal = if inside { 0.5 } else { -0.5 };
        let sigma = if obj - bg16 >= MIN_LOCAL_CONTRAST * 16.0 {
            // A sharp edge (one partial pixel, then the object) is placed by
            // that pixel's coverage; a blurred one where the grey rises
            // fastest, else at the local midpoint.
            coverage_sigma(&g16, &sub_grey.data, sm, cw, ch, c, bg16 / 16.0, seg.noise as f32)
                .or_else(|| peak_sigma(&g16, cw, ch, c))
                .or_else(|| boundary_sigma(&g16, cw, ch, c, 0.5 * (obj + bg16), inside))
                .map(|s| s.clamp(-(SEARCH as f32) + 0.5, SEARCH as f32 - 0.5))
                .unwrap_or(nominal)
        } else {
            nominal
        };
        out[i] = sigma;
    }
    // Sites are always boundary pixels (the nearest pixel of the other class
    // is 8-adjacent to this class), so their sigma is already in `out`.
    // Inside pixels: in the bounding box plus a 1 px ring, as in
    // `signed_distance`.
    if let Some(r) = bbox(mask, 1) {
        let sub = crop(m, w, r);
        let cw = r.width();
        let full = |c: usize| (r.y0 + c / cw) * w + r.x0 + c % cw;
        let mut edt = Edt::new(cw, r.height(), true);
        edt.run::<true>(&sub, false, |c, d2, s| {
            let i = full(c);
            if is_boundary[i] == 0 {
                out[i] = (d2 as f32).sqrt() + out[full(s)];
            }
        });
    }
    let mut edt = Edt::new(w, h, true);
    edt.run::<true>(m, true, |i, d2, s| {
        if is_boundary[i] == 0 {
            out[i] = -(d2 as f32).sqrt() + out[s];
        }
    });
    not_inside_mask(&mut out, &seg.mask);
    out
}

/// How far the sub-pixel edge may lie inside the final mask's edge, px.
/// On a faint edge (a skin-coloured model against a beige cloth, ten grey
/// levels apart) the grey profile can cross its midpoint several pixels
/// in, and the feature transform carries that into a notch as deep as the
/// search in one photo, which the hull keeps. The mask is cut at the local
/// midpoint, at or inside the true edge, so the edge is not let further in
/// than a pixel and a half. (Outwards it is left alone: under a window's
/// light the dim rim reaches well beyond the cut.)
const EDGE_IN_PX: f32 = 1.5;

/// Bounds the sub-pixel map from below by the binary map of `mask` less
/// EDGE_IN_PX. Both are 1-Lipschitz, so the result is too (the hull's
/// pruning relies on it).
fn not_inside_mask(out: &mut [f32], mask: &Mask) {
    if !valid(mask) || mask.data.len() != out.len() {
        return;
    }
    let bin = signed_distance(mask);
    for (v, b) in out.iter_mut().zip(&bin) {
        *v = v.max(b - EDGE_IN_PX);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A notch the grey levels put into the sub-pixel map (a faint edge
    /// crossing its midpoint pixels inside) is lifted to EDGE_IN_PX inside
    /// the mask's own edge; what lies outwards of that is kept as it is.
    #[test]
    fn the_edge_is_not_let_further_in_than_the_bound() {
        let (w, h) = (40, 30);
        let mut mask = Mask::new(w, h);
        for y in 5..25 {
            for x in 10..30 {
                mask.data[y * w + x] = 1;
            }
        }
        let bin = signed_distance(&mask);
        let mut out = bin.clone();
        // A notch 6 px deep on the left edge, rows 12-16; the right edge
        // let 3 px out.
        for y in 12..17 {
            for x in 10..16 {
                out[y * w + x] = -1.0 - (x - 10) as f32 * 0.1;
            }
            for x in 27..33 {
                out[y * w + x] = bin[y * w + x] + 3.0;
            }
        }
        let before = out.clone();
        not_inside_mask(&mut out, &mask);
        for i in 0..w * h {
            assert!(out[i] >= bin[i] - EDGE_IN_PX - 1e-6, "pixel {i}: {} below {}", out[i], bin[i]);
            if before[i] >= bin[i] - EDGE_IN_PX {
                assert_eq!(out[i], before[i], "pixel {i} changed though within the bound");
            }
        }
        // The notch's pixels now read as inside but for the first column.
        assert!(out[14 * w + 12] > 0.0 && out[14 * w + 15] > 0.0);
        // A mask of another size leaves the map alone.
        let mut other = before.clone();
        not_inside_mask(&mut other, &Mask::new(3, 3));
        assert_eq!(other, before);
    }
}
