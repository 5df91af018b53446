//! The turntable disc, seen as an ellipse in every photo: the camera's pose
//! and, with the disc's diameter (measured once, kept in a rig profile),
//! the scale, without the tape distance.
//!
//! The disc does not change from view to view (it turns, but it is round),
//! so it is part of the learned background (`segment::background`). There,
//! away from the model, it is the region that differs from the smooth wall
//! behind; its upper boundary is the far half of the top rim (y = 0, seen
//! against the wall) and its lower boundary the near half of the bottom rim
//! (y = -thickness). A lens `h` above the table and `d` from its axis,
//! pitched and rolled, turns a circle of radius R into a known curve; the
//! pose whose curves pass through the boundary points, by robust least
//! squares, is the camera's. The disc's size in the image fixes d / f, the
//! one ratio the silhouettes cannot: with the focal length from EXIF (up to
//! 2% off) the distance comes out off by the same 2%, but the model's size,
//! which depends on d / f alone to first order, comes out right, and a
//! typed distance then corrects the focal length instead.

use crate::camera::{Camera, Projection, ViewPose};
use crate::segment::background::{dist, BackgroundModel};
use serde::{Deserialize, Serialize};
use ts_rs::TS;

/// Boundary points of the disc in the working image (photo camera, px).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, TS)]
pub struct DiscEdges {
    /// The far half of the top rim, against the wall.
    pub upper: Vec<[f64; 2]>,
    /// Steps of colour on the near half: the top's rim against the disc's
    /// side, and the side's bottom against what is below.
    pub lower: Vec<[f64; 2]>,
    /// The left and right ends of the disc, against the wall (what fixes
    /// its width, and so the scale).
    pub side: Vec<[f64; 2]>,
    /// The lowest step of each column: the disc's bottom against what is
    /// below it.
    #[serde(default)]
    pub bottom: Vec<[f64; 2]>,
}

impl DiscEdges {
    /// All points: upper, lower, side, bottom.
    pub fn points(&self) -> impl Iterator<Item = &[f64; 2]> {
        self.upper.iter().chain(&self.lower).chain(&self.side).chain(&self.bottom)
    }
}

/// Search half-width along the column when an edge is refined in a photo,
/// working px.
const REFINE_REACH: usize = 14;

/// The edges found in the learned background (thumbnail resolution),
/// located again in one photo at working resolution: along the column
/// through each, the strongest step of colour within REFINE_REACH px,
/// placed by a parabola through the gradient. Points covered by the model
/// in this photo (`mask`, the working image's silhouette) or without a
/// clear step are None. The medians over all photos are the edges the fit
/// uses: the disc is the same in every photo, so its edges average.
pub fn refine_in_photo(
    edges: &DiscEdges,
    rgb: &crate::grid::Rgb,
    mask: Option<&crate::grid::Mask>,
) -> Vec<Option<[f64; 2]>> {
    let (w, h) = (rgb.width, rgb.height);
    let px = |x: usize, y: usize| -> [f32; 3] {
        let i = (y * w + x) * 3;
        [rgb.data[i] as f32, rgb.data[i + 1] as f32, rgb.data[i + 2] as f32]
    };
    let d3 = |a: [f32; 3], b: [f32; 3]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
    let sides = edges.upper.len() + edges.lower.len();
    let bottoms = sides + edges.side.len();
    edges
        .points()
        .enumerate()
        .map(|(i, e)| {
            if i >= sides && i < bottoms {
                return refine_row(e, rgb, mask);
            }
            let x = e[0].floor();
            if x < 0.0 || x >= w as f64 {
                return None;
            }
            let x = x as usize;
            let y0 = e[1].round() as isize;
            let lo = (y0 - REFINE_REACH as isize).max(2) as usize;
            let hi = ((y0 + REFINE_REACH as isize) as usize).min(h.saturating_sub(3));
            if lo >= hi {
                return None;
            }
            // Too near the model in this photo: its edge, not the disc's.
            if let Some(m) = mask {
                if (lo.saturating_sub(3)..(hi + 3).min(h)).any(|y| m.get(x, y)) {
                    return None;
                }
            }
            if i < edges.upper.len() {
                return first_crossing(x, lo, hi, &px);
            }
            let grad = |y: usize| d3(px(x, y - 1), px(x, y + 1));
            let (mut best, mut by) = (0f32, 0usize);
            for y in lo..=hi {
                let g = grad(y);
                if g > best {
                    best = g;
                    by = y;
                }
            }
            if best < LOWER_STEP || by <= lo || by >= hi {
                return None;
            }
            let (a, b, c) = (grad(by - 1), best, grad(by + 1));
            let den = a - 2.0 * b + c;
            let off = if den < -1e-6 { (0.5 * (a - c) / den).clamp(-0.5, 0.5) } else { 0.0 };
            Some([x as f64 + 0.5, by as f64 + 0.5 + off as f64])
        })
        .collect()
}

/// The far rim along a column, coming down from the wall: where the colour
/// first crosses halfway from the wall's (the median of the first rows) to
/// the disc's (the median of the last). Marks on the disc's top near its
/// rim make stronger steps than the rim itself; the first crossing from
/// outside is the rim.
fn first_crossing(x: usize, lo: usize, hi: usize, px: &dyn Fn(usize, usize) -> [f32; 3]) -> Option<[f64; 2]> {
    let med = |ys: std::ops::Range<usize>| -> [f32; 3] {
        let mut out = [0f32; 3];
        for (c, o) in out.iter_mut().enumerate() {
            let mut v: Vec<f64> = ys.clone().map(|y| px(x, y)[c] as f64).collect();
            *o = crate::axis::median(&mut v) as f32;
        }
        out
    };
    let wall = med(lo..lo + 4);
    let disc = med(hi - 3..hi + 1);
    let dir = [disc[0] - wall[0], disc[1] - wall[1], disc[2] - wall[2]];
    let len2 = dir.iter().map(|d| d * d).sum::<f32>();
    if len2.sqrt() < LOWER_STEP {
        return None;
    }
    // Coverage of the disc along the column: the colour projected on the
    // wall-to-disc direction, 0 at the wall and 1 at the disc.
    let cov = |y: usize| {
        let p = px(x, y);
        ((p[0] - wall[0]) * dir[0] + (p[1] - wall[1]) * dir[1] + (p[2] - wall[2]) * dir[2]) / len2
    };
    for y in lo..hi {
        let (a, b) = (cov(y), cov(y + 1));
        if a < 0.5 && b >= 0.5 {
            let t = (0.5 - a) / (b - a).max(1e-6);
            // Pixel centres at y + 0.5.
            return Some([x as f64 + 0.5, y as f64 + 0.5 + t as f64]);
        }
    }
    None
}

/// A side point refined along its row, as `refine_in_photo` does along
/// columns.
fn refine_row(e: &[f64; 2], rgb: &crate::grid::Rgb, mask: Option<&crate::grid::Mask>) -> Option<[f64; 2]> {
    let (w, h) = (rgb.width, rgb.height);
    let y = e[1].floor();
    if y < 0.0 || y >= h as f64 {
        return None;
    }
    let y = y as usize;
    let px = |x: usize| -> [f32; 3] {
        let i = (y * w + x) * 3;
        [rgb.data[i] as f32, rgb.data[i + 1] as f32, rgb.data[i + 2] as f32]
    };
    let d3 = |a: [f32; 3], b: [f32; 3]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
    let x0 = e[0].round() as isize;
    let lo = (x0 - REFINE_REACH as isize).max(2) as usize;
    let hi = ((x0 + REFINE_REACH as isize).max(0) as usize).min(w.saturating_sub(3));
    if lo >= hi {
        return None;
    }
    if let Some(m) = mask {
        if (lo.saturating_sub(3)..(hi + 3).min(w)).any(|x| m.get(x, y)) {
            return None;
        }
    }
    let grad = |x: usize| d3(px(x - 1), px(x + 1));
    let (mut best, mut bx) = (0f32, 0usize);
    for x in lo..=hi {
        let g = grad(x);
        if g > best {
            best = g;
            bx = x;
        }
    }
    if best < LOWER_STEP || bx <= lo || bx >= hi {
        return None;
    }
    let (a, b, c) = (grad(bx - 1), best, grad(bx + 1));
    let den = a - 2.0 * b + c;
    let off = if den < -1e-6 { (0.5 * (a - c) / den).clamp(-0.5, 0.5) } else { 0.0 };
    Some([bx as f64 + 0.5 + off as f64, y as f64 + 0.5])
}

/// The edges again, each at the median of where the photos placed it (None
/// where fewer than three did), upper and lower as before.
pub fn combine(edges: &DiscEdges, per_photo: &[Vec<Option<[f64; 2]>>]) -> DiscEdges {
    let (n_up, n_low, n_side) = (edges.upper.len(), edges.lower.len(), edges.side.len());
    let mut out = DiscEdges::default();
    for (i, e) in edges.points().enumerate() {
        let side = i >= n_up + n_low && i < n_up + n_low + n_side;
        let bottom = i >= n_up + n_low + n_side;
        // The refined coordinate: v for upper and lower points, u for sides.
        let k = if side { 0 } else { 1 };
        let mut v: Vec<f64> = per_photo.iter().filter_map(|p| p.get(i).copied().flatten()).map(|q| q[k]).collect();
        if v.len() < 3 {
            continue;
        }
        let m = crate::axis::median(&mut v);
        let pt = if side { [m, e[1].floor() + 0.5] } else { [e[0].floor() + 0.5, m] };
        if i < n_up {
            out.upper.push(pt);
        } else if bottom {
            out.bottom.push(pt);
        } else if !side {
            out.lower.push(pt);
        } else {
            out.side.push(pt);
        }
    }
    out
}

/// Colour distance from the wall above which a background pixel is the disc.
const DISC_CONTRAST: f32 = 14.0;
/// Background pixels this close to the model (thumbnail px) are left out:
/// there the background is filled in, not seen.
const MODEL_CLEARANCE: usize = 3;
/// Colour step (distance between the rows either side) that makes a lower
/// edge of the disc.
const LOWER_STEP: f32 = 12.0;
/// Fewest boundary points for a fit.
const MIN_POINTS: usize = 40;

/// The wall: a smooth colour over the image (a cubic in u and v per
/// channel), fitted robustly to the background outside the model, so the
/// disc and anything else in front of the wall stand out of it.
fn wall_model(model: &BackgroundModel) -> Option<Vec<f32>> {
    let (w, h) = (model.meta.width, model.meta.height);
    let terms =
        |u: f64, v: f64| -> [f64; 10] { [1.0, u, v, u * u, u * v, v * v, u * u * u, u * u * v, u * v * v, v * v * v] };
    let at = |p: usize| ((p % w) as f64 / w as f64 - 0.5, (p / w) as f64 / h as f64 - 0.5);
    let pixels: Vec<usize> = (0..w * h).filter(|&p| model.model[p] == 0).step_by(2).collect();
    if pixels.len() < 100 {
        return None;
    }
    let mut weights = vec![1.0f64; pixels.len()];
    let mut coef = [[0.0f64; 10]; 3];
    for _ in 0..6 {
        for (c, cf) in coef.iter_mut().enumerate() {
            let mut a = [[0.0f64; 10]; 10];
            let mut b = [0.0f64; 10];
            for (i, &p) in pixels.iter().enumerate() {
                let (u, v) = at(p);
                let t = terms(u, v);
                let y = model.rgb[p * 3 + c] as f64;
                for r in 0..10 {
                    b[r] += weights[i] * t[r] * y;
                    for s in 0..10 {
                        a[r][s] += weights[i] * t[r] * t[s];
                    }
                }
            }
            *cf = solve(a, b)?;
        }
        // Tukey weights on the colour residual: the disc (and whatever else
        // is not wall) drops out.
        let res: Vec<f64> = pixels
            .iter()
            .map(|&p| {
                let (u, v) = at(p);
                let t = terms(u, v);
                (0..3)
                    .map(|c| {
                        let pred: f64 = (0..10).map(|r| coef[c][r] * t[r]).sum();
                        (model.rgb[p * 3 + c] as f64 - pred).powi(2)
                    })
                    .sum::<f64>()
                    .sqrt()
            })
            .collect();
        let mut sorted = res.clone();
        sorted.sort_by(|a, b| a.total_cmp(b));
        let scale = (1.4826 * sorted[sorted.len() / 2]).max(1.0);
        for (wgt, r) in weights.iter_mut().zip(&res) {
            let z = r / (4.0 * scale);
            *wgt = if z.abs() >= 1.0 { 0.0 } else { (1.0 - z * z).powi(2) };
        }
    }
    let mut out = vec![0f32; w * h * 3];
    for p in 0..w * h {
        let (u, v) = at(p);
        let t = terms(u, v);
        for c in 0..3 {
            out[p * 3 + c] = (0..10).map(|r| coef[c][r] * t[r]).sum::<f64>() as f32;
        }
    }
    Some(out)
}

/// Gaussian elimination with partial pivoting on a small dense system.
fn solve<const N: usize>(mut a: [[f64; N]; N], mut b: [f64; N]) -> Option<[f64; N]> {
    for col in 0..N {
        let piv = (col..N).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[piv][col].abs() < 1e-12 {
            return None;
        }
        a.swap(col, piv);
        b.swap(col, piv);
        for r in col + 1..N {
            let f = a[r][col] / a[col][col];
            for c in col..N {
                a[r][c] -= f * a[col][c];
            }
            b[r] -= f * b[col];
        }
    }
    let mut x = [0.0; N];
    for r in (0..N).rev() {
        let mut s = b[r];
        for c in r + 1..N {
            s -= a[r][c] * x[c];
        }
        x[r] = s / a[r][r];
    }
    Some(x)
}

/// The disc in the learned background, and what finding it took.
struct Region {
    /// Colour distance of the background from the wall behind it.
    diff: Vec<f32>,
    /// Within MODEL_CLEARANCE of where the model stands.
    near_model: Vec<bool>,
    /// The disc: the largest region next to the model's base that stands
    /// out of the wall.
    disc: Vec<bool>,
    /// The first row of the zone the disc is looked for in.
    zone_top: usize,
}

fn disc_region(model: &BackgroundModel) -> Option<Region> {
    let (w, h) = (model.meta.width, model.meta.height);
    let wall = wall_model(model)?;
    let diff: Vec<f32> = (0..w * h)
        .map(|p| (0..3).map(|c| (model.rgb[p * 3 + c] - wall[p * 3 + c]).powi(2)).sum::<f32>().sqrt())
        .collect();
    // Clearance around the model (a square dilation).
    let mut near_model = vec![false; w * h];
    for p in 0..w * h {
        if model.model[p] == 0 {
            continue;
        }
        let (x, y) = (p % w, p / w);
        for yy in y.saturating_sub(MODEL_CLEARANCE)..=(y + MODEL_CLEARANCE).min(h - 1) {
            for xx in x.saturating_sub(MODEL_CLEARANCE)..=(x + MODEL_CLEARANCE).min(w - 1) {
                near_model[yy * w + xx] = true;
            }
        }
    }
    // The model's lowest rows: the disc lies around them.
    let model_rows: Vec<usize> = (0..w * h).filter(|&p| model.model[p] != 0).map(|p| p / w).collect();
    let bottom = *model_rows.iter().max()?;
    let top = *model_rows.iter().min()?;
    let zone_top = bottom - (bottom - top) / 3;
    let disc: Vec<bool> =
        (0..w * h).map(|p| model.model[p] == 0 && diff[p] > DISC_CONTRAST && p / w >= zone_top).collect();
    // The disc is the largest such region next to the model's base.
    let mut disc = largest_touching(&disc, &near_model, w, h)?;
    // A coloured turntable is also its own colour, lit or in shade: in front
    // of a cloth whose folds stand out of the wall model as much as the disc
    // does, the region would run up the folds (and the rim be looked for
    // there). Holes (the marks on the rim) are the disc's.
    if let Some(top) = front_colour(model, &disc) {
        let like: Vec<bool> = (0..w * h)
            .map(|p| {
                let c = &model.rgb[p * 3..p * 3 + 3];
                disc[p] && (dist(c, &top) <= DISC_LIKE * dist(&top, &[0.0; 3]) || shade_of(c, &top))
            })
            .collect();
        let like = crate::segment::background::fill_holes(&like, w, h);
        let like: Vec<bool> = (0..w * h).map(|p| like[p] && disc[p]).collect();
        if let Some(d) = largest_touching(&like, &near_model, w, h) {
            disc = d;
        }
    }
    Some(Region { diff, near_model, disc, zone_top })
}

/// A turntable colour within this share of its brightness is the turntable's.
const DISC_LIKE: f32 = 0.3;

/// `c` is `top` in shade: the same chromaticity, darker (the disc's side).
fn shade_of(c: &[f32], top: &[f32; 3]) -> bool {
    crate::segment::background::shadow_distance(c, top).is_some()
}

/// The turntable's top colour, when it is saturated enough to tell the
/// turntable by its colour: the median, per channel, of the few rows just in
/// front of the model's base (which no view hides) that lie in `disc`.
fn front_colour(model: &BackgroundModel, disc: &[bool]) -> Option<[f32; 3]> {
    let (w, h) = (model.meta.width, model.meta.height);
    let bottom = (0..w * h).filter(|&p| model.model[p] != 0).map(|p| p / w).max()?;
    let cols: Vec<usize> = (0..w).filter(|&x| model.model[bottom * w + x] != 0).collect();
    let (c0, c1) = (*cols.first()?, *cols.last()?);
    let q = (c1 - c0) / 4;
    let mut colour = [0f32; 3];
    for (c, out) in colour.iter_mut().enumerate() {
        let mut v: Vec<f64> = Vec::new();
        for y in bottom + 2..(bottom + 5).min(h) {
            for x in c0 + q..=c1 - q {
                let p = y * w + x;
                if disc[p] {
                    v.push(model.rgb[p * 3 + c] as f64);
                }
            }
        }
        if v.len() < 3 {
            return None;
        }
        *out = crate::axis::median(&mut v) as f32;
    }
    crate::segment::background::saturated(&colour).then_some(colour)
}

/// The first thumbnail row of the turntable's zone (the model's lowest third
/// and below) when a coloured turntable is in view, where the model's shadow
/// falls, and the turntable's top colour (see `front_colour`).
pub(crate) fn shadow_zone(model: &BackgroundModel) -> Option<(usize, [f32; 3])> {
    let r = disc_region(model)?;
    Some((r.zone_top, front_colour(model, &r.disc)?))
}

/// The disc's boundary in the learned background: its upper and lower
/// edges away from the model, located to a fraction of a thumbnail pixel
/// (where the colour crosses halfway between disc and wall), in working
/// pixels. None when nothing disc-like stands out of the wall below the
/// model.
pub fn find_edges(model: &BackgroundModel) -> Option<DiscEdges> {
    let (w, h) = (model.meta.width, model.meta.height);
    let Region { diff, near_model, disc, .. } = disc_region(model)?;
    let factor = model.meta.factor.max(1) as f64;
    let mut edges = DiscEdges::default();
    let col = |x: usize, y: usize| &model.rgb[(y * w + x) * 3..(y * w + x) * 3 + 3];
    let cdist = |a: &[f32], b: &[f32]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
    for x in 0..w {
        let Some(first) = (0..h).find(|&y| disc[y * w + x]) else { continue };
        let Some(last) = (0..h).rev().find(|&y| disc[y * w + x]) else { continue };
        // Upper edge: where the colour crosses halfway between the disc's
        // (two px in) and the wall's (three px out), along the column.
        if first >= 3 && !near_model[first * w + x] && !near_model[(first - 1) * w + x] {
            let at = |k: isize| diff[(first as isize - k) as usize * w + x];
            let half = 0.5 * (at(-2) + at(3));
            for k in -2..3isize {
                let (a, b) = (at(k), at(k + 1));
                if (a - half) * (b - half) <= 0.0 && (a - b).abs() > 1e-3 {
                    let v = first as f64 + 0.5 - (k as f64 + ((a - half) / (a - b)) as f64);
                    edges.upper.push([(x as f64 + 0.5) * factor, v * factor]);
                    break;
                }
            }
        }
        // Lower edges: the strong steps of colour down the column below the
        // upper edge (the top's near rim against the disc's side, the side
        // against what is below); the fit takes each for whichever rim it
        // lies on. A parabola through the step's gradient places it.
        let grad = |y: usize| cdist(col(x, y - 1), col(x, y + 1));
        let mut steps = Vec::new();
        for y in (first + 3).max(1)..(last + 4).min(h - 1) {
            if near_model[y * w + x] {
                continue;
            }
            let g = grad(y);
            if g < LOWER_STEP || y < 2 || y + 2 >= h || g < grad(y - 1) || g < grad(y + 1) {
                continue;
            }
            let (a, c) = (grad(y - 1), grad(y + 1));
            let den = a - 2.0 * g + c;
            let off = if den < -1e-6 { (0.5 * (a - c) / den).clamp(-0.5, 0.5) } else { 0.0 };
            steps.push([(x as f64 + 0.5) * factor, (y as f64 + 0.5 + off as f64) * factor]);
        }
        // The lowest step is the disc's bottom when it lies at the disc
        // region's lower boundary; the others are the top's near rim (and
        // marks).
        if let Some(&lowest) = steps.last() {
            if (lowest[1] / factor - (last as f64 + 1.0)).abs() <= 2.0 {
                steps.pop();
                edges.bottom.push(lowest);
            }
        }
        edges.lower.extend(steps);
    }
    // Side points: the leftmost and rightmost disc pixel of each row, where
    // the boundary runs steeply (the ends of the ellipse and the disc's
    // side), placed halfway along the row.
    for y in 0..h {
        let row: Vec<usize> = (0..w).filter(|&x| disc[y * w + x]).collect();
        let (Some(&l), Some(&r)) = (row.first(), row.last()) else { continue };
        for (x_in, dir) in [(l, -1isize), (r, 1)] {
            let x_out = x_in as isize + dir;
            if x_out < 0 || x_out as usize >= w || near_model[y * w + x_in] || near_model[y * w + x_out as usize] {
                continue;
            }
            // Only where the boundary is steep: the columns beside have no
            // disc above or below within two rows.
            let steep = (y.saturating_sub(2)..=(y + 2).min(h - 1)).all(|yy| !disc[yy * w + x_out as usize]);
            if !steep {
                continue;
            }
            let at = |k: isize| -> Option<f32> {
                let x = x_in as isize + dir * k;
                (x >= 0 && (x as usize) < w).then(|| diff[y * w + x as usize])
            };
            let (Some(inner), Some(outer)) = (at(-2), at(3)) else { continue };
            let half = 0.5 * (inner + outer);
            for k in -2..3isize {
                let (Some(a), Some(b)) = (at(k), at(k + 1)) else { continue };
                if (a - half) * (b - half) <= 0.0 && (a - b).abs() > 1e-3 {
                    let u = x_in as f64 + 0.5 + dir as f64 * (k as f64 + ((a - half) / (a - b)) as f64);
                    edges.side.push([u * factor, (y as f64 + 0.5) * factor]);
                    break;
                }
            }
        }
    }
    (edges.upper.len() + edges.lower.len() + edges.side.len() >= MIN_POINTS).then_some(edges)
}

/// The largest 4-connected region of `mask` that touches `near`.
fn largest_touching(mask: &[bool], near: &[bool], w: usize, h: usize) -> Option<Vec<bool>> {
    let mut label = vec![0u32; w * h];
    let mut best: Option<(usize, u32)> = None;
    let mut next = 0u32;
    for start in 0..w * h {
        if !mask[start] || label[start] != 0 {
            continue;
        }
        next += 1;
        label[start] = next;
        let mut stack = vec![start];
        let (mut size, mut touches) = (0usize, false);
        while let Some(p) = stack.pop() {
            size += 1;
            touches |= near[p];
            let (x, y) = (p % w, p / w);
            let mut push = |q: usize| {
                if mask[q] && label[q] == 0 {
                    label[q] = next;
                    stack.push(q);
                }
            };
            if x > 0 {
                push(p - 1);
            }
            if x + 1 < w {
                push(p + 1);
            }
            if y > 0 {
                push(p - w);
            }
            if y + 1 < h {
                push(p + w);
            }
        }
        if touches && best.is_none_or(|b| size > b.0) {
            best = Some((size, next));
        }
    }
    let (_, id) = best?;
    Some(label.iter().map(|&l| l == id).collect())
}

/// The camera's pose as the disc gives it.
#[derive(Clone, Debug, PartialEq)]
pub struct DiscFit {
    pub pitch_rad: f64,
    pub roll_rad: f64,
    pub camera_height_mm: f64,
    /// Lens to axis, mm (fitted, or as given).
    pub distance_mm: f64,
    /// Focal length, working px (fitted, or as given).
    pub focal_px: f64,
    /// The disc's radius, mm (as given, or fitted).
    pub radius_mm: f64,
    /// World x of the disc's centre (the turntable axis at its top), mm.
    pub centre_x_mm: f64,
    pub thickness_mm: f64,
    /// Robust residual of the boundary points, px, and how many were kept.
    pub residual_px: f64,
    pub points: usize,
    /// One standard error of pitch and roll (rad), and of the fitted scale
    /// as a fraction (of the distance, focal length or radius).
    pub pitch_sigma_rad: f64,
    pub roll_sigma_rad: f64,
    pub scale_sigma: f64,
    /// The lens's radial distortion as used (fitted when it was free).
    pub k1: f64,
    /// One standard error of k1 when it was fitted, else 0.
    pub k1_sigma: f64,
}

/// A fitted k1 beyond this is not a phone's lens but a fit gone astray.
const MAX_K1: f64 = 0.3;

/// A rim (radius `r`, height `y`, turntable frame at view 0) through
/// `camera` as a dense polyline: its far half (away from the camera) or
/// its near half.
fn rim(camera: &Camera, r: f64, y: f64, far: bool) -> Vec<(f64, f64)> {
    let frame = camera.frame();
    let pose = ViewPose::from_angle(0.0);
    let n = 720;
    (0..=n)
        .filter_map(|k| {
            let a = k as f64 * std::f64::consts::TAU / n as f64;
            let (s, c) = a.sin_cos();
            // Far half: table z < 0, away from the camera.
            if (s < 0.0) != far && s != 0.0 {
                return None;
            }
            let q = frame.project([r * c, y, r * s], &pose);
            (q.depth > 0.0).then_some((q.u, q.v))
        })
        .collect()
}

/// Distance from a point to a polyline (nearest segment).
fn to_polyline(p: [f64; 2], line: &[(f64, f64)]) -> f64 {
    let mut best = f64::INFINITY;
    for s in line.windows(2) {
        let (a, b) = (s[0], s[1]);
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let l2 = dx * dx + dy * dy;
        let t = if l2 > 0.0 { (((p[0] - a.0) * dx + (p[1] - a.1) * dy) / l2).clamp(0.0, 1.0) } else { 0.0 };
        let (x, y) = (a.0 + t * dx - p[0], a.1 + t * dy - p[1]);
        best = best.min(x * x + y * y);
    }
    best.sqrt()
}

/// What is free in the fit besides the pose: the disc's size in the image
/// fixes focal length x radius / distance, so of the three one is fitted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scale {
    /// Radius known, focal length as given: the distance is fitted.
    Distance { radius_mm: f64 },
    /// Radius and distance known: the focal length is fitted (EXIF's is up
    /// to 2% off; a tape distance is good to a few tenths of a percent).
    Focal { radius_mm: f64 },
    /// Radius unknown: it is fitted (for the record, and for the pose).
    Radius,
}

/// Parameters, in order: pitch, roll, height, scale (see [`Scale`]),
/// centre x, thickness, and the lens's radial distortion k1.
const NP: usize = 7;

fn camera_with(base: &Camera, p: &[f64; NP], scale: Scale) -> Option<(Camera, f64)> {
    let Projection::Pinhole { focal_px, distance_mm } = base.projection else { return None };
    let mut c = *base;
    c.pitch_rad = p[0];
    c.roll_rad = p[1];
    c.camera_height_mm = p[2];
    c.axis_offset_mm = p[4];
    c.axis_tilt_rad = 0.0;
    c.k1 = p[6];
    let radius = match scale {
        Scale::Distance { radius_mm } => {
            c.projection = Projection::Pinhole { focal_px, distance_mm: p[3] };
            radius_mm
        }
        Scale::Focal { radius_mm } => {
            c.projection = Projection::Pinhole { focal_px: p[3], distance_mm };
            radius_mm
        }
        Scale::Radius => p[3],
    };
    Some((c, radius))
}

/// The disc's outline in the image: the top rim, the bottom rim, and the
/// two segments that join their extremes (the side of a cylinder).
struct Outline {
    top_far: Vec<(f64, f64)>,
    top_near: Vec<(f64, f64)>,
    bottom_near: Vec<(f64, f64)>,
    sides: [[(f64, f64); 2]; 2],
}

fn outline(cam: &Camera, radius: f64, thickness: f64) -> Outline {
    let top_far = rim(cam, radius, 0.0, true);
    let top_near = rim(cam, radius, 0.0, false);
    let bottom_near = rim(cam, radius, -thickness.max(0.0), false);
    let all_top: Vec<(f64, f64)> = top_far.iter().chain(&top_near).copied().collect();
    let extreme = |pts: &[(f64, f64)], left: bool| {
        pts.iter().copied().fold((f64::NAN, f64::NAN), |b, p| {
            if b.0.is_nan() || (left && p.0 < b.0) || (!left && p.0 > b.0) {
                p
            } else {
                b
            }
        })
    };
    let sides = [
        [extreme(&all_top, true), extreme(&bottom_near, true)],
        [extreme(&all_top, false), extreme(&bottom_near, false)],
    ];
    Outline { top_far, top_near, bottom_near, sides }
}

fn residuals(edges: &DiscEdges, base: &Camera, scale: Scale, p: &[f64; NP]) -> Vec<f64> {
    residuals_by(edges, base, scale, p, false)
}

/// `strict`: each point only to the part of the outline its label names
/// (far rim for upper, near rims for lower), which a start far from the
/// answer cannot confuse; otherwise to the nearest part.
fn residuals_by(edges: &DiscEdges, base: &Camera, scale: Scale, p: &[f64; NP], strict: bool) -> Vec<f64> {
    let Some((cam, radius)) = camera_with(base, p, scale) else { return Vec::new() };
    let o = outline(&cam, radius, p[5]);
    let mut out = Vec::with_capacity(edges.points().count());
    // Each point to the nearest part of the outline: which part a point
    // lies on is clear from where it is (the labels only say how it was
    // found), and at the ends of the ellipse the parts meet.
    let sides = |e: [f64; 2]| o.sides.iter().map(|s| to_polyline(e, s)).fold(f64::INFINITY, f64::min);
    if strict {
        for &e in &edges.upper {
            out.push(to_polyline(e, &o.top_far));
        }
        for &e in &edges.lower {
            out.push(to_polyline(e, &o.top_near));
        }
        for &e in &edges.side {
            out.push(sides(e));
        }
        for &e in &edges.bottom {
            out.push(to_polyline(e, &o.bottom_near));
        }
        return out;
    }
    for &e in &edges.upper {
        out.push(to_polyline(e, &o.top_far).min(sides(e)));
    }
    for &e in &edges.bottom {
        out.push(to_polyline(e, &o.bottom_near).min(sides(e)));
    }
    for &e in edges.lower.iter().chain(&edges.side) {
        out.push(
            to_polyline(e, &o.top_near)
                .min(to_polyline(e, &o.bottom_near))
                .min(to_polyline(e, &o.top_far))
                .min(sides(e)),
        );
    }
    out
}

/// Fit the camera's pose to the disc's edges. `camera` is the photo camera
/// as given (focal length and distance; pitch, roll, height and the axis's
/// x are the start). None when the fit does not settle on something a
/// tripod could be.
///
/// `free_k1`: the lens's distortion is unknown and fitted too, from the
/// start `camera.k1`. The disc spans much of the frame's width, and barrel
/// distortion bends its rims: a phone's k1 of -0.04 moves the rims' ends by
/// a pixel or so against their middle, which the pose alone cannot follow;
/// untold, it shifts the scale by about half a percent and the outline's
/// far parts by more.
pub fn fit(
    edges: &DiscEdges,
    camera: &Camera,
    scale_by: Scale,
    thickness: Option<f64>,
    free_k1: bool,
) -> Option<DiscFit> {
    // First each point to the part its label names, then each to the
    // nearest part (at the ends of the ellipse the labels blur); the lens
    // only once the pose has settled.
    let first = fit_stage(edges, camera, scale_by, None, true, thickness, false)?;
    let second = fit_stage(edges, camera, scale_by, Some(first), false, thickness, false)?;
    if !free_k1 {
        return Some(second);
    }
    // The lens is kept only when the rims tell it to a hundredth (a k1 the
    // points cannot pin would trade with the pose) and the fit got closer.
    match fit_stage(edges, camera, scale_by, Some(second.clone()), false, thickness, true) {
        Some(f) if f.k1_sigma < MAX_K1_SIGMA && f.residual_px <= second.residual_px => Some(f),
        _ => Some(second),
    }
}

/// The largest standard error of a fitted k1 that is kept.
const MAX_K1_SIGMA: f64 = 0.01;

/// `thickness`: the disc's, when known (a rig profile): kept fixed. When a
/// black disc shows no edge between its top and its side, only the bottom
/// rim is seen at the front, and a free thickness trades with the pitch.
fn fit_stage(
    edges: &DiscEdges,
    camera: &Camera,
    scale_by: Scale,
    from: Option<DiscFit>,
    strict: bool,
    thickness: Option<f64>,
    free_k1: bool,
) -> Option<DiscFit> {
    let Projection::Pinhole { distance_mm, focal_px } = camera.projection else { return None };
    let start = match scale_by {
        Scale::Distance { .. } => distance_mm,
        Scale::Focal { .. } => focal_px,
        Scale::Radius => {
            let (lo, hi) =
                edges.points().fold((f64::INFINITY, f64::NEG_INFINITY), |a, e| (a.0.min(e[0]), a.1.max(e[0])));
            0.5 * (hi - lo) * distance_mm / focal_px
        }
    };
    let mut p =
        [camera.pitch_rad, camera.roll_rad, camera.camera_height_mm, start, camera.axis_offset_mm, 10.0, camera.k1];
    if let Some(f) = &from {
        let s = match scale_by {
            Scale::Distance { .. } => f.distance_mm,
            Scale::Focal { .. } => f.focal_px,
            Scale::Radius => f.radius_mm,
        };
        p = [f.pitch_rad, f.roll_rad, f.camera_height_mm, s, f.centre_x_mm, f.thickness_mm, f.k1];
    }
    if let Some(t) = thickness {
        p[5] = t;
    }
    let free = |k: usize| match k {
        5 => thickness.is_none(),
        6 => free_k1,
        _ => true,
    };
    let residuals = |e: &DiscEdges, c: &Camera, sc: Scale, q: &[f64; NP]| residuals_by(e, c, sc, q, strict);
    let steps = [1e-4, 1e-4, 0.05, start * 1e-4, 0.05, 0.05, 1e-4];
    let mut lambda = 1e-3;
    let robust = |r: &[f64]| {
        let mut v = r.to_vec();
        v.sort_by(|a, b| a.total_cmp(b));
        (1.4826 * v.get(v.len() / 2).copied().unwrap_or(1.0)).max(0.05)
    };
    let cost = |p: &[f64; NP], scale: f64| -> f64 {
        residuals(edges, camera, scale_by, p)
            .iter()
            .map(|r| {
                let z = r / (3.0 * scale);
                if z.abs() >= 1.0 {
                    1.0
                } else {
                    1.0 - (1.0 - z * z).powi(3)
                }
            })
            .sum()
    };
    let mut scale = 1.0;
    let mut cov = [[0.0; NP]; NP];
    for _iter in 0..60 {
        let r0 = residuals(edges, camera, scale_by, &p);
        if r0.len() < MIN_POINTS {
            return None;
        }
        // The robust scale, no smaller than what the start allows (a start
        // far off has large residuals everywhere).
        scale = robust(&r0);
        let jac: Vec<Vec<f64>> = (0..NP)
            .map(|k| {
                if !free(k) {
                    return vec![0.0; r0.len()];
                }
                let mut q = p;
                q[k] += steps[k];
                let r1 = residuals(edges, camera, scale_by, &q);
                r0.iter().zip(&r1).map(|(a, b)| (b - a) / steps[k]).collect()
            })
            .collect();
        let mut a = [[0.0; NP]; NP];
        let mut g = [0.0; NP];
        for i in 0..r0.len() {
            let z = r0[i] / (3.0 * scale);
            let w = if z.abs() >= 1.0 { 0.0 } else { (1.0 - z * z).powi(2) };
            for x in 0..NP {
                g[x] += w * jac[x][i] * r0[i];
                for y in 0..NP {
                    a[x][y] += w * jac[x][i] * jac[y][i];
                }
            }
        }
        let c0 = cost(&p, scale);
        let mut improved = false;
        for _ in 0..10 {
            let mut damped = a;
            for d in 0..NP {
                damped[d][d] = damped[d][d] * (1.0 + lambda) + 1e-12 + if free(d) { 0.0 } else { 1.0 };
            }
            let Some(delta) = solve(damped, g.map(|v| -v)) else { break };
            let mut q = p;
            for k in 0..NP {
                if free(k) {
                    q[k] += delta[k];
                }
            }
            if cost(&q, scale) < c0 - 1e-9 {
                p = q;
                lambda = (lambda * 0.3).max(1e-8);
                improved = true;
                break;
            }
            lambda *= 10.0;
        }
        let mut a_reg = a;
        for d in [5, 6] {
            if !free(d) {
                a_reg[d][d] += 1.0;
            }
        }
        if let Some(inv) = invert(a_reg) {
            cov = inv;
        }
        if !improved {
            break;
        }
    }
    let r = residuals(edges, camera, scale_by, &p);
    let kept = r.iter().filter(|v| **v < 3.0 * scale).count();
    let (cam, radius) = camera_with(camera, &p, scale_by)?;
    let Projection::Pinhole { focal_px: f, distance_mm: d } = cam.projection else { return None };
    if kept < MIN_POINTS
        || !(p[0].abs() < 0.35
            && p[1].abs() < 0.2
            && p[2] > 0.0
            && d > radius
            && radius > 0.0
            && p[5] >= 0.0
            && p[6].abs() < MAX_K1)
    {
        return None;
    }
    // Boundary points of neighbouring columns share their errors: count a
    // fifth as many.
    let s2 = scale * scale * 5.0;
    Some(DiscFit {
        pitch_rad: p[0],
        roll_rad: p[1],
        camera_height_mm: p[2],
        distance_mm: d,
        focal_px: f,
        radius_mm: radius,
        centre_x_mm: p[4],
        thickness_mm: p[5],
        residual_px: scale,
        points: kept,
        pitch_sigma_rad: (cov[0][0] * s2).max(0.0).sqrt(),
        roll_sigma_rad: (cov[1][1] * s2).max(0.0).sqrt(),
        scale_sigma: (cov[3][3] * s2).max(0.0).sqrt() / p[3].abs().max(1e-9),
        k1: p[6],
        k1_sigma: if free_k1 { (cov[6][6] * s2).max(0.0).sqrt() } else { 0.0 },
    })
}

fn invert(a: [[f64; NP]; NP]) -> Option<[[f64; NP]; NP]> {
    let mut out = [[0.0; NP]; NP];
    for c in 0..NP {
        let mut e = [0.0; NP];
        e[c] = 1.0;
        let x = solve(a, e)?;
        for r in 0..NP {
            out[r][c] = x[r];
        }
    }
    Some(out)
}

/// The boundary points' distances to the outline of a disc of `radius` and
/// `thickness` through `camera` (diagnostics and tests).
pub fn distances(edges: &DiscEdges, camera: &Camera, radius: f64, thickness: f64) -> Vec<f64> {
    let p = [
        camera.pitch_rad,
        camera.roll_rad,
        camera.camera_height_mm,
        radius,
        camera.axis_offset_mm,
        thickness,
        camera.k1,
    ];
    residuals(edges, camera, Scale::Radius, &p)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::segment::background::BackgroundMeta;

    /// A learned background: a beige cloth with strong vertical folds, a
    /// wooden disc (an ellipse, its side in shade) under a model standing in
    /// the middle. The folds stand out of a smooth wall model as much as the
    /// disc does; the disc region must still stay on the disc.
    fn cloth_and_wooden_disc() -> BackgroundModel {
        let (w, h) = (120usize, 90usize);
        let (cx, cy, a, b) = (60.0f32, 66.0f32, 40.0f32, 8.0f32);
        let mut rgb = vec![0f32; w * h * 3];
        let mut model = vec![0u8; w * h];
        for y in 0..h {
            for x in 0..w {
                let p = y * w + x;
                let fold = if (x / 6) % 2 == 0 { 1.0 } else { 0.72 };
                let mut c = [170.0 * fold, 150.0 * fold, 120.0 * fold];
                let (u, v) = ((x as f32 - cx) / a, (y as f32 - cy) / b);
                if u * u + v * v <= 1.0 {
                    c = [115.0, 80.0, 46.0];
                } else if u.abs() <= 1.0 && y as f32 > cy && (y as f32 - cy) <= b * (1.0 - u * u).sqrt() + 4.0 {
                    c = [115.0 * 0.55, 80.0 * 0.55, 46.0 * 0.55];
                }
                rgb[p * 3..p * 3 + 3].copy_from_slice(&c);
                if (50..=70).contains(&x) && (15..=66).contains(&y) {
                    model[p] = 1;
                }
            }
        }
        let meta = BackgroundMeta {
            width: w,
            height: h,
            factor: 7,
            gains: vec![[1.0; 3]],
            dark: false,
            noise: 0.6,
            model_contrast: 40.0,
            texture: 2.0,
            shadow_from_row: None,
            turntable_rgb: None,
            marks: Vec::new(),
        };
        BackgroundModel { meta, rgb, model }
    }

    #[test]
    fn a_wooden_disc_before_a_folded_cloth_is_found_by_its_colour() {
        let m = cloth_and_wooden_disc();
        let r = disc_region(&m).expect("a disc");
        let w = m.meta.width;
        let stray = (0..r.disc.len()).filter(|&p| r.disc[p] && p / w < 56).count();
        assert_eq!(stray, 0, "the disc region runs up the cloth's folds");
        let found = r.disc.iter().filter(|&&d| d).count();
        assert!(found > 400, "only {found} disc pixels");
        let (_, colour) = shadow_zone(&m).expect("a coloured turntable");
        assert!((colour[0] - 115.0).abs() < 1.0 && (colour[2] - 46.0).abs() < 1.0, "{colour:?}");
    }

    #[test]
    fn a_grey_disc_gives_no_shadow_zone() {
        let mut m = cloth_and_wooden_disc();
        for px in m.rgb.chunks_mut(3) {
            if (px[0] - 115.0).abs() < 1.0 {
                px.copy_from_slice(&[200.0, 200.0, 198.0]);
            }
        }
        assert!(disc_region(&m).is_some());
        assert!(shadow_zone(&m).is_none());
    }

    /// A phone 650 mm from the axis, 6 degrees down, rolled, with barrel
    /// distortion, looking at a 300 mm disc 15 mm thick.
    fn truth() -> Camera {
        let mut c = Camera::new(2000, 1500, Projection::Pinhole { focal_px: 1294.3, distance_mm: 650.0 }, 163.0);
        c.pitch_rad = 6f64.to_radians();
        c.roll_rad = (-1f64).to_radians();
        c.k1 = -0.04;
        c
    }

    /// The disc's outline as the edge finder reports it: the far top rim,
    /// the near top and bottom rims, every 8 px, and the two sides.
    fn edges(c: &Camera) -> DiscEdges {
        let o = outline(c, 150.0, 15.0);
        let every = |v: &[(f64, f64)]| v.iter().step_by(8).map(|p| [p.0, p.1]).collect::<Vec<_>>();
        let mut side = Vec::new();
        for s in &o.sides {
            for t in [0.25, 0.5, 0.75] {
                side.push([s[0].0 + t * (s[1].0 - s[0].0), s[0].1 + t * (s[1].1 - s[0].1)]);
            }
        }
        DiscEdges { upper: every(&o.top_far), lower: every(&o.top_near), side, bottom: every(&o.bottom_near) }
    }

    fn start() -> Camera {
        // The tape's distance, EXIF's focal length 1.8% short, a level
        // start a few degrees off, no distortion.
        let mut c = truth();
        c.projection = Projection::Pinhole { focal_px: 1271.2, distance_mm: 650.0 };
        c.pitch_rad = 3f64.to_radians();
        c.roll_rad = 0.0;
        c.camera_height_mm = 160.0;
        c.k1 = 0.0;
        c
    }

    #[test]
    fn the_disc_gives_the_pose_the_focal_length_and_the_lens() {
        let e = edges(&truth());
        let f = fit(&e, &start(), Scale::Focal { radius_mm: 150.0 }, Some(15.0), true).expect("a fit");
        assert!((f.pitch_rad.to_degrees() - 6.0).abs() < 0.02, "pitch {}", f.pitch_rad.to_degrees());
        assert!((f.roll_rad.to_degrees() + 1.0).abs() < 0.02, "roll {}", f.roll_rad.to_degrees());
        assert!((f.camera_height_mm - 163.0).abs() < 0.3, "height {}", f.camera_height_mm);
        assert!((f.focal_px / 1294.3 - 1.0).abs() < 0.002, "focal {}", f.focal_px);
        // The lens trades with the pose along a shallow valley: the rims
        // alone give the barrel's sign and most of its size.
        assert!((f.k1 + 0.04).abs() < 0.02, "k1 {} +- {}", f.k1, f.k1_sigma);
    }

    #[test]
    fn without_the_lens_free_the_scale_absorbs_the_distortion() {
        let e = edges(&truth());
        let f = fit(&e, &start(), Scale::Focal { radius_mm: 150.0 }, Some(15.0), false).expect("a fit");
        assert_eq!(f.k1, 0.0);
        assert_eq!(f.k1_sigma, 0.0);
        // What the free lens buys: the same rims, k1 held at zero, fit
        // worse and give a focal length further off.
        let free = fit(&e, &start(), Scale::Focal { radius_mm: 150.0 }, Some(15.0), true).expect("a fit");
        assert!(free.residual_px < f.residual_px);
        assert!((free.focal_px / 1294.3 - 1.0).abs() < (f.focal_px / 1294.3 - 1.0).abs());
    }

    #[test]
    fn edges_that_are_not_a_disc_fit_badly_or_not_at_all() {
        let mut e = edges(&truth());
        // A cloth's folds: every far-rim point 0-40 px off, at random.
        let mut s = 12345u64;
        for p in e.upper.iter_mut().chain(&mut e.lower) {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            p[1] += ((s >> 33) % 40) as f64;
        }
        if let Some(f) = fit(&e, &start(), Scale::Focal { radius_mm: 150.0 }, Some(15.0), true) {
            assert!(f.residual_px > 1.5, "residual {}", f.residual_px);
        }
    }
}
