//! Connected components (8-connected foreground) and hole filling
//! (4-connected background, the complement of 8-connected foreground, as
//! scipy's `binary_fill_holes` with its default structure).

use crate::grid::Mask;

/// Per-component facts gathered while labelling.
pub(crate) struct Component {
    pub size: usize,
    pub seeded: bool,
}

/// Labels the 8-connected components of `fg` (non-zero = foreground) into
/// `labels` (0 = background, k + 1 = component k) and reports each one's
/// size and whether it contains a pixel of `seed` (if given). One explicit
/// stack, no recursion, O(pixels).
pub(crate) fn label8(
    fg: &[u8],
    seed: Option<&[u8]>,
    width: usize,
    height: usize,
    labels: &mut Vec<u32>,
) -> Vec<Component> {
    let n = width * height;
    labels.clear();
    labels.resize(n, 0);
    let mut comps = Vec::new();
    let mut stack: Vec<u32> = Vec::new();
    for start in 0..n {
        if fg[start] == 0 || labels[start] != 0 {
            continue;
        }
        let label = comps.len() as u32 + 1;
        let mut size = 0usize;
        let mut seeded = false;
        labels[start] = label;
        stack.push(start as u32);
        while let Some(p) = stack.pop() {
            let p = p as usize;
            size += 1;
            if let Some(s) = seed {
                seeded |= s[p] != 0;
            }
            let (x, y) = (p % width, p / width);
            let x0 = x.saturating_sub(1);
            let x1 = (x + 1).min(width - 1);
            let y0 = y.saturating_sub(1);
            let y1 = (y + 1).min(height - 1);
            for yy in y0..=y1 {
                let row = yy * width;
                for xx in x0..=x1 {
                    let q = row + xx;
                    if fg[q] != 0 && labels[q] == 0 {
                        labels[q] = label;
                        stack.push(q as u32);
                    }
                }
            }
        }
        comps.push(Component { size, seeded });
    }
    comps
}

/// Keeps the component with label `keep` (1-based); empty if `keep` is 0.
pub(crate) fn select(labels: &[u32], keep: u32, width: usize, height: usize) -> Mask {
    let mut out = Mask::new(width, height);
    if keep != 0 {
        for (o, &l) in out.data.iter_mut().zip(labels) {
            *o = (l == keep) as u8;
        }
    }
    out
}

/// 1-based label of the largest component (first on ties) among those for
/// which `ok` holds; 0 if none.
pub(crate) fn largest_label(comps: &[Component], ok: impl Fn(&Component) -> bool) -> u32 {
    let mut best = 0u32;
    let mut best_size = 0usize;
    for (i, c) in comps.iter().enumerate() {
        if ok(c) && c.size > best_size {
            best_size = c.size;
            best = i as u32 + 1;
        }
    }
    best
}

/// The largest 8-connected component of `mask` (the first one in raster
/// order on ties); an empty mask stays empty.
pub fn largest_component(mask: &Mask) -> Mask {
    let (w, h) = (mask.width, mask.height);
    if w == 0 || h == 0 || mask.data.len() != w * h {
        return Mask::new(w, h);
    }
    let mut labels = Vec::new();
    let comps = label8(&mask.data, None, w, h, &mut labels);
    select(&labels, largest_label(&comps, |_| true), w, h)
}

/// Fills the holes of `mask`: background regions not 4-connected to the
/// image border become foreground.
pub fn fill_holes(mask: &Mask) -> Mask {
    let (w, h) = (mask.width, mask.height);
    if w == 0 || h == 0 || mask.data.len() != w * h {
        return mask.clone();
    }
    // reached[p] = 1: background connected to the border.
    let mut reached = vec![0u8; w * h];
    let mut stack: Vec<u32> = Vec::new();
    let push = |p: usize, reached: &mut Vec<u8>, stack: &mut Vec<u32>| {
        if mask.data[p] == 0 && reached[p] == 0 {
            reached[p] = 1;
            stack.push(p as u32);
        }
    };
    for x in 0..w {
        push(x, &mut reached, &mut stack);
        push((h - 1) * w + x, &mut reached, &mut stack);
    }
    for y in 0..h {
        push(y * w, &mut reached, &mut stack);
        push(y * w + w - 1, &mut reached, &mut stack);
    }
    while let Some(p) = stack.pop() {
        let p = p as usize;
        let (x, y) = (p % w, p / w);
        if x > 0 {
            push(p - 1, &mut reached, &mut stack);
        }
        if x + 1 < w {
            push(p + 1, &mut reached, &mut stack);
        }
        if y > 0 {
            push(p - w, &mut reached, &mut stack);
        }
        if y + 1 < h {
            push(p + w, &mut reached, &mut stack);
        }
    }
    let mut out = Mask::new(w, h);
    for (o, &r) in out.data.iter_mut().zip(&reached) {
        *o = (r == 0) as u8;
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
    (0..w).any(|x| d[x] != 0 || d[(h - 1) * w + x] != 0)
        || (0..h).any(|y| d[y * w] != 0 || d[y * w + w - 1] != 0)
}
