//! Plane polygons (a section's outline): area, centroid, and where a ray
//! from inside leaves it, for the AOP's spokes and the radial comparison.

/// Signed area (positive counter-clockwise), shoelace about the first point
/// so far-off coordinates keep their precision.
pub fn signed_area(l: &[[f64; 2]]) -> f64 {
    let n = l.len();
    if n < 3 {
        return 0.0;
    }
    let o = l[0];
    0.5 * (0..n)
        .map(|i| {
            let (p, q) = (l[i], l[(i + 1) % n]);
            (p[0] - o[0]) * (q[1] - o[1]) - (q[0] - o[0]) * (p[1] - o[1])
        })
        .sum::<f64>()
}

/// Area centroid (the first point when the area is zero).
pub fn centroid(l: &[[f64; 2]]) -> [f64; 2] {
    let n = l.len();
    let Some(&o) = l.first() else { return [0.0, 0.0] };
    let (mut a, mut cx, mut cz) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let (p, q) = (l[i], l[(i + 1) % n]);
        let (px, pz, qx, qz) = (p[0] - o[0], p[1] - o[1], q[0] - o[0], q[1] - o[1]);
        let w = px * qz - qx * pz;
        a += w;
        cx += (px + qx) * w;
        cz += (pz + qz) * w;
    }
    if a == 0.0 {
        return o;
    }
    [o[0] + cx / (3.0 * a), o[1] + cz / (3.0 * a)]
}

pub fn perimeter(l: &[[f64; 2]]) -> f64 {
    let n = l.len();
    if n < 2 {
        return 0.0;
    }
    (0..n).map(|i| (l[i][0] - l[(i + 1) % n][0]).hypot(l[i][1] - l[(i + 1) % n][1])).sum()
}

/// Distance from `o` along the unit direction `u` to the farthest crossing
/// of the closed polygon `l`: where a spoke from the axis leaves the
/// surface for the last time (a fold in the outline does not shorten it).
/// None when the ray misses the polygon.
pub fn ray_exit(l: &[[f64; 2]], o: [f64; 2], u: [f64; 2]) -> Option<f64> {
    let n = l.len();
    let mut best: Option<f64> = None;
    for i in 0..n {
        let (p, q) = (l[i], l[(i + 1) % n]);
        // o + t u = p + s (q - p), t >= 0, s in [0, 1).
        let e = [q[0] - p[0], q[1] - p[1]];
        let den = u[0] * e[1] - u[1] * e[0];
        if den == 0.0 {
            continue;
        }
        let w = [p[0] - o[0], p[1] - o[1]];
        let t = (w[0] * e[1] - w[1] * e[0]) / den;
        let s = (w[0] * u[1] - w[1] * u[0]) / den;
        // A ray through a vertex meets both its edges; with rounding it could
        // slip between them, so each edge reaches a little past its ends
        // (the farthest crossing is taken, so meeting one twice is harmless).
        if t >= 0.0 && (-1e-9..=1.0 + 1e-9).contains(&s) {
            best = Some(best.map_or(t, |b: f64| b.max(t)));
        }
    }
    best
}

/// Even-odd point in polygon.
pub fn contains(poly: &[[f64; 2]], p: [f64; 2]) -> bool {
    let mut c = false;
    let n = poly.len();
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + n - 1) % n]);
        if (a[1] > p[1]) != (b[1] > p[1]) && p[0] < a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]) {
            c = !c;
        }
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    #[test]
    fn a_square() {
        let sq = [[0.0, 0.0], [4.0, 0.0], [4.0, 2.0], [0.0, 2.0]];
        assert_eq!(signed_area(&sq), 8.0);
        assert_eq!(centroid(&sq), [2.0, 1.0]);
        assert_eq!(perimeter(&sq), 12.0);
        assert_eq!(ray_exit(&sq, [1.0, 1.0], [1.0, 0.0]), Some(3.0));
        assert_eq!(ray_exit(&sq, [1.0, 1.0], [0.0, -1.0]), Some(1.0));
        assert_eq!(ray_exit(&sq, [5.0, 1.0], [1.0, 0.0]), None);
        assert!(contains(&sq, [1.0, 1.0]) && !contains(&sq, [5.0, 1.0]));
        let rev: Vec<_> = sq.iter().rev().copied().collect();
        assert_eq!(signed_area(&rev), -8.0);
        assert_eq!(centroid(&rev), [2.0, 1.0]);
    }

    #[test]
    fn a_fold_gives_the_last_exit() {
        // A U shape opening up: a ray up the middle of the left arm crosses
        // the bottom only; one from the gap's floor crosses in and out.
        let u = [[0.0, 0.0], [3.0, 0.0], [3.0, 3.0], [2.0, 3.0], [2.0, 1.0], [1.0, 1.0], [1.0, 3.0], [0.0, 3.0]];
        let t = ray_exit(&u, [0.5, 0.5], [1.0, 0.0]).unwrap();
        assert!((t - 2.5).abs() < 1e-12);
        let t = ray_exit(&u, [0.5, 2.0], [1.0, 0.0]).unwrap();
        assert!((t - 2.5).abs() < 1e-12, "{t}");
    }
}
