//! Connected components (8-connected foreground) and hole filling
//! (4-connected background, the complement of 8-connected foreground, as
//! scipy's `binary_fill_holes` with its default structure).
//!
//! Run-based: each row is split into runs, runs of consecutive rows that
//! touch are merged with union-find, so the cost is one byte scan of the
//! image plus work per run (silhouettes have a few runs per row).

use crate::grid::Mask;

/// A run of equal pixels `[x0, x1)` in row `y`.
#[derive(Clone, Copy)]
pub(crate) struct Run {
    pub y: u32,
    pub x0: u32,
    pub x1: u32,
}

/// Runs where `pred(pixel index)` holds, row by row, and the index of each
/// row's first run (`row_start[y]..row_start[y + 1]`).
fn runs_where(w: usize, h: usize, pred: impl Fn(usize) -> bool) -> (Vec<Run>, Vec<u32>) {
    let mut runs = Vec::new();
    let mut row_start = Vec::with_capacity(h + 1);
    for y in 0..h {
        row_start.push(runs.len() as u32);
        let base = y * w;
        let mut x = 0;
        while x < w {
            if pred(base + x) {
                let x0 = x;
                while x < w && pred(base + x) {
                    x += 1;
                }
                runs.push(Run { y: y as u32, x0: x0 as u32, x1: x as u32 });
            } else {
                x += 1;
            }
        }
    }
    row_start.push(runs.len() as u32);
    (runs, row_start)
}

fn find(parent: &mut [u32], mut a: u32) -> u32 {
    while parent[a as usize] != a {
        let p = parent[a as usize];
        parent[a as usize] = parent[p as usize];
        a = p;
    }
    a
}

fn union(parent: &mut [u32], a: u32, b: u32) {
    let (ra, rb) = (find(parent, a), find(parent, b));
    if ra != rb {
        // Keep the smaller index as root (first in raster order).
        let (lo, hi) = if ra < rb { (ra, rb) } else { (rb, ra) };
        parent[hi as usize] = lo;
    }
}

/// Labels runs into components; `diag` = 1 for 8-connectivity, 0 for 4.
/// Returns each run's root (the component's first run in raster order).
fn label_runs(runs: &[Run], row_start: &[u32], diag: u32) -> Vec<u32> {
    let mut parent: Vec<u32> = (0..runs.len() as u32).collect();
    for y in 1..row_start.len().saturating_sub(1) {
        let (mut i, ie) = (row_start[y - 1] as usize, row_start[y] as usize);
        let (mut j, je) = (row_start[y] as usize, row_start[y + 1] as usize);
        while i < ie && j < je {
            let (a, b) = (runs[i], runs[j]);
            if a.x1 + diag <= b.x0 {
                i += 1;
            } else if b.x1 + diag <= a.x0 {
                j += 1;
            } else {
                union(&mut parent, i as u32, j as u32);
                if a.x1 < b.x1 {
                    i += 1;
                } else {
                    j += 1;
                }
            }
        }
    }
    for k in 0..parent.len() as u32 {
        let r = find(&mut parent, k);
        parent[k as usize] = r;
    }
    parent
}

/// The largest 8-connected component of the pixels where `fg` holds, among
/// those for which `accept(run)` holds for at least one of its runs (all if
/// `accept` is `None`). Ties: the first in raster order.
pub(crate) fn largest_where(
    w: usize,
    h: usize,
    fg: impl Fn(usize) -> bool,
    accept: Option<&dyn Fn(&Run) -> bool>,
) -> Mask {
    let mut out = Mask::new(w, h);
    let (runs, row_start) = runs_where(w, h, fg);
    if runs.is_empty() {
        return out;
    }
    let root = label_runs(&runs, &row_start, 1);
    let mut size = vec![0usize; runs.len()];
    let mut ok = vec![accept.is_none(); runs.len()];
    for (k, r) in runs.iter().enumerate() {
        let c = root[k] as usize;
        size[c] += (r.x1 - r.x0) as usize;
        if let Some(acc) = accept {
            if !ok[c] && acc(r) {
                ok[c] = true;
            }
        }
    }
    let mut best: Option<usize> = None;
    for c in 0..runs.len() {
        if ok[c] && size[c] > 0 && best.is_none_or(|b| size[c] > size[b]) {
            best = Some(c);
        }
    }
    let Some(best) = best else { return out };
    for (k, r) in runs.iter().enumerate() {
        if root[k] as usize == best {
            let row = r.y as usize * w;
            out.data[row + r.x0 as usize..row + r.x1 as usize].fill(1);
        }
    }
    out
}

/// The largest 8-connected component of `mask` (the first one in raster
/// order on ties); an empty mask stays empty.
pub fn largest_component(mask: &Mask) -> Mask {
    let (w, h) = (mask.width, mask.height);
    if w == 0 || h == 0 || mask.data.len() != w * h {
        return Mask::new(w, h);
    }
    largest_where(w, h, |i| mask.data[i] != 0, None)
}

/// Fills the holes of `mask`: background regions not 4-connected to the
/// image border become foreground.
pub fn fill_holes(mask: &Mask) -> Mask {
    let (w, h) = (mask.width, mask.height);
    if w == 0 || h == 0 || mask.data.len() != w * h {
        return mask.clone();
    }
    let (runs, row_start) = runs_where(w, h, |i| mask.data[i] == 0);
    let root = label_runs(&runs, &row_start, 0);
    let mut open = vec![false; runs.len()];
    for (k, r) in runs.iter().enumerate() {
        if r.y == 0 || r.y as usize == h - 1 || r.x0 == 0 || r.x1 as usize == w {
            open[root[k] as usize] = true;
        }
    }
    let mut out = mask.clone();
    for v in out.data.iter_mut() {
        *v = (*v != 0) as u8;
    }
    for (k, r) in runs.iter().enumerate() {
        if !open[root[k] as usize] {
            let row = r.y as usize * w;
            out.data[row + r.x0 as usize..row + r.x1 as usize].fill(1);
        }
    }
    out
}

/// True if any foreground pixel lies on the image border.
pub(crate) fn touches_border(mask: &Mask) -> bool {
    let (w, h) = (mask.width, mask.height);
    if w == 0 || h == 0 {
        return false;
    }
    let d = &mask.data;
    (0..w).any(|x| d[x] != 0 || d[(h - 1) * w + x] != 0) || (0..h).any(|y| d[y * w] != 0 || d[y * w + w - 1] != 0)
}
