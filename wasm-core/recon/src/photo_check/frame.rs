//! The model cut by the frame (its silhouette reaches the left, right or top
//! edge), and the base not in view (it reaches the bottom edge: the base
//! line, where the model stands on the turntable, is below the frame and the
//! model's height and pose cannot be measured from it).

use super::{Flags, PhotoMeasures};
use crate::grid::Mask;

/// Silhouette pixels on an edge that make it cut (one can be noise).
const MIN_CUT_PX: usize = 2;

/// Whether the mask reaches the left, right, top and bottom edges.
pub(super) fn cut(mask: &Mask) -> [bool; 4] {
    let (w, h) = (mask.width, mask.height);
    if w == 0 || h == 0 {
        return [false; 4];
    }
    let at = |x: usize, y: usize| (mask.data[y * w + x] != 0) as usize;
    let left: usize = (0..h).map(|y| at(0, y)).sum();
    let right: usize = (0..h).map(|y| at(w - 1, y)).sum();
    let top: usize = (0..w).map(|x| at(x, 0)).sum();
    let bottom: usize = (0..w).map(|x| at(x, h - 1)).sum();
    [left, right, top, bottom].map(|c| c >= MIN_CUT_PX)
}

/// Per row, the first and last silhouette column (-1 for an empty row).
pub(super) fn extents(mask: &Mask) -> (Vec<f32>, Vec<f32>) {
    let w = mask.width;
    (0..mask.height)
        .map(|y| {
            let row = &mask.data[y * w..(y + 1) * w];
            match (row.iter().position(|&m| m != 0), row.iter().rposition(|&m| m != 0)) {
                (Some(a), Some(b)) => (a as f32, (b + 1) as f32),
                _ => (-1.0, -1.0),
            }
        })
        .unzip()
}

pub(super) fn check(photos: &[Option<PhotoMeasures>], flags: &mut Flags) {
    for (k, p) in photos.iter().enumerate() {
        let Some(p) = p else { continue };
        for (side, key) in p.cut.iter().zip(["cut_left", "cut_right", "cut_top", "base_not_in_view"]) {
            if *side {
                flags.add(k, key, &[]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::testing::scene;
    use super::*;

    #[test]
    fn a_model_inside_the_frame_is_not_cut() {
        let (_, m) = scene(200, 150, 100.0, 40.0, 20, 130, 200.0, 10.0, 0.0);
        assert_eq!(cut(&m), [false; 4]);
    }

    #[test]
    fn each_edge_it_reaches_is_named() {
        // Off to the left, from the top to below the bottom.
        let (_, m) = scene(200, 150, 20.0, 40.0, 0, 150, 200.0, 10.0, 0.0);
        assert_eq!(cut(&m), [true, false, true, true]);
        let (_, m) = scene(200, 150, 185.0, 40.0, 20, 130, 200.0, 10.0, 0.0);
        assert_eq!(cut(&m), [false, true, false, false]);
    }

    #[test]
    fn extents_are_the_first_and_last_columns() {
        let (_, m) = scene(200, 150, 100.0, 40.0, 20, 130, 200.0, 10.0, 0.0);
        let (l, r) = extents(&m);
        assert_eq!((l[10], r[10]), (-1.0, -1.0));
        assert_eq!((l[50], r[50]), (60.0, 140.0));
    }
}
