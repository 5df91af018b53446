//! What a tape measure reads round a section: a tape pulled tight bridges
//! every concavity, so it lies on the section's convex hull and reads its
//! perimeter (the outline's perimeter follows the concavities in).

/// Convex hull of points in the plane (Andrew's monotone chain), counter-
/// clockwise, without collinear points. Fewer than three distinct points
/// give what there is.
pub fn convex_hull(points: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut p: Vec<[f64; 2]> = points.iter().copied().filter(|q| q[0].is_finite() && q[1].is_finite()).collect();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    // Lower chain left to right, upper chain right to left; the last point
    // of each is the first of the other.
    let chain = |pts: &mut dyn Iterator<Item = [f64; 2]>| {
        let mut c: Vec<[f64; 2]> = Vec::new();
        for q in pts {
            while c.len() >= 2 && cross(c[c.len() - 2], c[c.len() - 1], q) <= 0.0 {
                c.pop();
            }
            c.push(q);
        }
        c.pop();
        c
    };
    let mut hull = chain(&mut p.iter().copied());
    hull.extend(chain(&mut p.iter().rev().copied()));
    hull
}

/// Perimeter of the convex hull: the tape circumference.
pub fn tape_length(points: &[[f64; 2]]) -> f64 {
    let h = convex_hull(points);
    match h.len() {
        0 | 1 => 0.0,
        2 => 2.0 * dist(h[0], h[1]),
        n => (0..n).map(|i| dist(h[i], h[(i + 1) % n])).sum(),
    }
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{PI, TAU};
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    fn circle(c: [f64; 2], r: f64, n: usize) -> Vec<[f64; 2]> {
        (0..n).map(|k| TAU * k as f64 / n as f64).map(|t| [c[0] + r * t.cos(), c[1] + r * t.sin()]).collect()
    }

    #[test]
    fn a_square_and_its_inside_points() {
        let mut p = vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0], [1.0, 1.0], [1.0, 0.0], [0.5, 1.5]];
        p.extend_from_slice(&[[2.0, 2.0], [0.0, 0.0]]);
        let h = convex_hull(&p);
        assert_eq!(h.len(), 4, "{h:?}");
        assert!((tape_length(&p) - 8.0).abs() < 1e-12);
    }

    #[test]
    fn degenerate_inputs() {
        assert_eq!(tape_length(&[]), 0.0);
        assert_eq!(tape_length(&[[1.0, 1.0]]), 0.0);
        assert!((tape_length(&[[0.0, 0.0], [3.0, 4.0], [1.5, 2.0]]) - 10.0).abs() < 1e-12);
        assert_eq!(tape_length(&[[f64::NAN, 0.0]]), 0.0);
    }

    /// Points along an arc of radius r about c from angle t0 to t1.
    fn arc(c: [f64; 2], r: f64, t0: f64, t1: f64, n: usize) -> Vec<[f64; 2]> {
        (0..n).map(|k| t0 + (t1 - t0) * k as f64 / n as f64).map(|t| [c[0] + r * t.cos(), c[1] + r * t.sin()]).collect()
    }

    /// The section of a prism over `outline`, half-way up.
    fn cut(outline: &[[f64; 2]]) -> crate::measure::Section {
        crate::measure::section(&crate::test_shapes::prism(outline, 40.0), 20.0).expect("a section")
    }

    #[test]
    fn a_limb_like_section_with_a_concave_side() {
        // A disc (R 50) with a bite (a disc of radius 30 centred 60 away)
        // out of one side: the outline follows the bite in, a tape spans it
        // with the chord between the two corners.
        let (r, rho, c) = (50.0f64, 30.0f64, 60.0f64);
        let x = (r * r - rho * rho + c * c) / (2.0 * c);
        let z = (r * r - x * x).sqrt();
        let alpha = z.atan2(x);
        let beta = z.atan2(c - x);
        let mut outline = arc([0.0, 0.0], r, alpha, TAU - alpha, 6000);
        outline.extend(arc([c, 0.0], rho, PI + beta, PI - beta, 3000));
        let s = cut(&outline);
        let outline_exact = r * (TAU - 2.0 * alpha) + rho * 2.0 * beta;
        let tape_exact = r * (TAU - 2.0 * alpha) + 2.0 * r * alpha.sin();
        assert!((s.circumference_mm - outline_exact).abs() < 1e-3, "outline {} vs {outline_exact}", s.circumference_mm);
        assert!(
            (s.tape_circumference_mm - tape_exact).abs() < 1e-3,
            "tape {} vs {tape_exact}",
            s.tape_circumference_mm
        );
        // The bite is 9 mm longer round than its chord.
        assert!(s.tape_circumference_mm < s.circumference_mm - 5.0);
    }

    #[test]
    fn a_union_of_two_discs() {
        // Discs of radius 40 and 30, centres 50 apart, overlapping: the
        // outline dips in at the two cusps, the tape runs along the discs'
        // common tangents.
        let (r1, r2, d) = (40.0f64, 30.0f64, 50.0f64);
        let x = (r1 * r1 - r2 * r2 + d * d) / (2.0 * d);
        let z = (r1 * r1 - x * x).sqrt();
        let a1 = z.atan2(x);
        let g2 = z.atan2(d - x);
        let mut outline = arc([0.0, 0.0], r1, a1, TAU - a1, 6000);
        outline.extend(arc([d, 0.0], r2, PI + g2, TAU + PI - g2, 6000));
        let s = cut(&outline);
        let outline_exact = r1 * (TAU - 2.0 * a1) + r2 * (TAU - 2.0 * g2);
        let phi = ((r1 - r2) / d).asin();
        let tape_exact = 2.0 * (d * d - (r1 - r2).powi(2)).sqrt() + r1 * (PI + 2.0 * phi) + r2 * (PI - 2.0 * phi);
        assert!((s.circumference_mm - outline_exact).abs() < 1e-3, "outline {} vs {outline_exact}", s.circumference_mm);
        assert!(
            (s.tape_circumference_mm - tape_exact).abs() < 1e-3,
            "tape {} vs {tape_exact}",
            s.tape_circumference_mm
        );
        // The area is the union's (the lens counted once).
        let lens = r1 * r1 * a1 - x * z + r2 * r2 * g2 - (d - x) * z;
        let union = PI * (r1 * r1 + r2 * r2) - lens;
        assert!((s.area_mm2 / union - 1.0).abs() < 1e-5, "area {} vs {union}", s.area_mm2);
    }

    #[test]
    fn two_circles_are_belted_by_their_tangents() {
        // Radii 30 and 20, centres 25 apart: hull = two arcs and two
        // external tangents of length sqrt(d^2 - (r1 - r2)^2).
        let (r1, r2, d) = (30.0, 20.0, 25.0f64);
        let mut p = circle([0.0, 0.0], r1, 20000);
        p.extend(circle([d, 0.0], r2, 20000));
        let phi = ((r1 - r2) / d).asin();
        let exact = 2.0 * (d * d - (r1 - r2).powi(2)).sqrt() + r1 * (PI + 2.0 * phi) + r2 * (PI - 2.0 * phi);
        assert!((tape_length(&p) - exact).abs() < 1e-5 * exact, "{} vs {exact}", tape_length(&p));
    }
}
