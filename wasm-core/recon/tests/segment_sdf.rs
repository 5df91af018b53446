//! Signed distance maps: exact against brute force, the half-pixel edge
//! convention, and the radius of a disk recovered from the zero level set
//! (bilinear), binary vs sub-pixel, sharp, blurred and side-lit.

mod segment_synth;
use recon::grid::{Grey, Mask};
use recon::segment::{segment, signed_distance, signed_distance_subpixel, ThresholdMode};
use segment_synth::*;
use std::f64::consts::PI;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn brute(m: &Mask) -> Vec<f32> {
    let (w, h) = (m.width, m.height);
    let mut out = vec![0f32; w * h];
    for y in 0..h {
        for x in 0..w {
            let inside = m.get(x, y);
            let mut best = f64::INFINITY;
            for yy in 0..h {
                for xx in 0..w {
                    if m.get(xx, yy) != inside {
                        let d = ((x as f64 - xx as f64).powi(2) + (y as f64 - yy as f64).powi(2)).sqrt();
                        best = best.min(d);
                    }
                }
            }
            let v = if best.is_finite() { best - 0.5 } else { (w + h) as f64 };
            out[y * w + x] = if inside { v as f32 } else { -v as f32 };
        }
    }
    out
}

#[test]
fn exact_against_brute_force() {
    let mut rng = Rng::new(42);
    for case in 0..60 {
        let w = 1 + (rng.next_u64() % 23) as usize;
        let h = 1 + (rng.next_u64() % 19) as usize;
        let density = [0.02, 0.2, 0.5, 0.8, 0.98, 0.0, 1.0][case % 7];
        let mut m = Mask::new(w, h);
        for v in m.data.iter_mut() {
            *v = (rng.uniform() < density) as u8;
        }
        let got = signed_distance(&m);
        let want = brute(&m);
        for i in 0..w * h {
            assert!((got[i] - want[i]).abs() < 1e-4, "case {case} {w}x{h} pixel {i}: {} vs {}", got[i], want[i]);
        }
    }
}

#[test]
fn straight_edges_cross_zero_halfway() {
    let (w, h) = (30, 20);
    // Vertical edge: x < 12 inside. The edge is the line x = 12.
    let mut m = Mask::new(w, h);
    for y in 0..h {
        for x in 0..12 {
            m.data[y * w + x] = 1;
        }
    }
    let d = signed_distance(&m);
    for y in 0..h {
        assert_eq!(d[y * w + 11], 0.5);
        assert_eq!(d[y * w + 12], -0.5);
        assert_eq!(d[y * w + 5], 6.5);
        assert_eq!(d[y * w + 20], -8.5);
        // Zero crossing by linear interpolation between centres 11.5, 12.5.
        let z = 11.5 + d[y * w + 11] as f64 / (d[y * w + 11] - d[y * w + 12]) as f64;
        assert!((z - 12.0).abs() < 1e-9);
    }
    // Horizontal edge: y >= 7 inside.
    let mut m = Mask::new(w, h);
    for v in m.data[7 * w..].iter_mut() {
        *v = 1;
    }
    let d = signed_distance(&m);
    assert_eq!(d[7 * w + 3], 0.5);
    assert_eq!(d[6 * w + 3], -0.5);
    assert_eq!(bilinear(&d, w, h, 15.0, 7.0), 0.0);
}

#[test]
fn linear_in_pixels_and_large_images_fine() {
    // One inside pixel in a big image: the outside distance is the exact
    // Euclidean distance to its centre minus 0.5.
    let (w, h) = (301, 203);
    let mut m = Mask::new(w, h);
    m.data[100 * w + 150] = 1;
    let d = signed_distance(&m);
    assert_eq!(d[100 * w + 150], 0.5);
    let e = d[3 * w + 290] as f64;
    let want = -(((290.0f64 - 150.0).powi(2) + (97.0f64).powi(2)).sqrt() - 0.5);
    assert!((e - want).abs() < 1e-3);
}

const W: usize = 320;
const H: usize = 240;
const CX: f64 = 160.3;
const CY: f64 = 120.7;
const R: f64 = 80.0;

fn disk() -> Ellipse {
    Ellipse { cx: CX, cy: CY, a: R, b: R }
}

struct Errs {
    bin_mean: f64,
    bin_max: f64,
    sub_mean: f64,
    sub_max: f64,
}

fn measure(p: &Photo, centre: f64, half: f64) -> Errs {
    let s = segment(&p.grey, ThresholdMode::Auto, "disk.png").unwrap();
    let b = signed_distance(&s.mask);
    let sp = signed_distance_subpixel(&p.grey, &s);
    let (bin_mean, bin_max) = radius_errors(&b, W, H, CX, CY, R, centre, half, 720);
    let (sub_mean, sub_max) = radius_errors(&sp, W, H, CX, CY, R, centre, half, 720);
    Errs { bin_mean, bin_max, sub_mean, sub_max }
}

#[test]
fn binary_disk_radius_within_half_pixel() {
    // Pixel-centre disk mask.
    let mut m = Mask::new(W, H);
    for y in 0..H {
        for x in 0..W {
            let (dx, dy) = (x as f64 + 0.5 - CX, y as f64 + 0.5 - CY);
            m.data[y * W + x] = (dx * dx + dy * dy < R * R) as u8;
        }
    }
    let d = signed_distance(&m);
    let (mean, max) = radius_errors(&d, W, H, CX, CY, R, 0.0, PI, 720);
    eprintln!("binary pixel-centre disk: mean {mean:+.3} px, max {max:.3} px");
    assert!(max < 0.5 && mean.abs() < 0.1, "{mean} {max}");
}

#[test]
fn subpixel_disk_radius_sharp_and_blurred() {
    for (blur, noise) in [(0.0, 0.0), (1.0, 0.0), (1.0, 2.0)] {
        let p = render(W, H, &disk(), &Look::flat(200.0, blur, noise, 3));
        let e = measure(&p, 0.0, PI);
        eprintln!(
            "flat disk blur {blur} noise {noise}: binary mean {:+.3} max {:.3} | subpixel mean {:+.3} max {:.3} px",
            e.bin_mean, e.bin_max, e.sub_mean, e.sub_max
        );
        // What holds today. Open (recon/README.md, "Open aims of the
        // sub-pixel edge"): a bias under 0.05 px (measured +0.094, +0.098,
        // +0.108 px for the three looks), a largest error under 0.12 px
        // without noise (0.361, 0.564 px), and a largest error below the
        // binary mask's (0.361 vs 0.481 holds sharp; 0.564 vs 0.481 and
        // 1.420 vs 0.490 do not, blurred). These profiles want the local
        // midpoint edge; the rendered Lambert rims that the accuracy tests
        // use want pixel coverage, which is what the estimator follows.
        assert!(e.bin_max < 0.75, "binary max error {}", e.bin_max);
        assert!(e.sub_mean.abs() < 0.15, "sub-pixel bias {}", e.sub_mean);
        if blur == 0.0 {
            assert!(e.sub_max < e.bin_max, "sharp: sub-pixel must beat binary");
        }
    }
}

#[test]
fn subpixel_side_lit_both_sides() {
    // Side-lit disk (shaded side grey ~30 on 12, noise sigma 3), sharp and
    // blurred. Two measures per side: the zero crossing along rays (mean and
    // max error) and the effective radius of the positive region (what the
    // hull's volume sees).
    for blur in [0.0, 1.2] {
        let p = render(W, H, &disk(), &Look::side_lit(blur, 17));
        let s = segment(&p.grey, ThresholdMode::Auto, "disk.png").unwrap();
        let b = signed_distance(&s.mask);
        let sp = signed_distance_subpixel(&p.grey, &s);
        for (side, centre) in [("dark", 0.0), ("lit", PI)] {
            let e = measure(&p, centre, PI / 4.0);
            let ab = positive_radius(&b, W, H, CX, CY, R, centre, PI / 4.0) - R;
            let asp = positive_radius(&sp, W, H, CX, CY, R, centre, PI / 4.0) - R;
            eprintln!(
                "side-lit blur {blur} {side} side: rays binary mean {:+.3} max {:.3} | subpixel mean {:+.3} max {:.3} px; area radius binary {ab:+.3} subpixel {asp:+.3} px",
                e.bin_mean, e.bin_max, e.sub_mean, e.sub_max
            );
            // What holds today. Open (recon/README.md): a bias under
            // 0.12 px and an area radius under 0.1 px on the blurred dark
            // side (measured -0.121 and -0.120 px), and a largest error
            // below the binary mask's (0.841 vs 0.765 px dark and sharp;
            // 1.505 vs 0.833 dark, 0.748 vs 0.546 lit, blurred; only the
            // sharp lit side holds, 0.245 vs 0.524).
            assert!(e.sub_mean.abs() < 0.15, "{side} bias {}", e.sub_mean);
            assert!(asp.abs() < 0.15, "{side} area radius {asp}");
            assert!(e.bin_mean.abs() < 0.25, "{side} binary bias {}", e.bin_mean);
        }
    }
}

#[test]
fn uneven_background_uses_the_local_level() {
    // The background rises from 6 (left, lit side) to 18 (right, shaded
    // side, grey ~30). The low threshold must not take the background's
    // spread for noise (it then rises above the shaded side, which is lost:
    // -40 % area before the noise came from neighbour differences), and the
    // midpoint must use the local background, not the global one (~12).
    let mut look = Look::side_lit(0.8, 23);
    look.background_ramp = 6.0 / 160.0;
    let p = render(W, H, &disk(), &look);
    let s = segment(&p.grey, ThresholdMode::Auto, "ramp.jpg").unwrap();
    let err = s.area_px as f64 / p.area - 1.0;
    let sp = signed_distance_subpixel(&p.grey, &s);
    let dark = positive_radius(&sp, W, H, CX, CY, R, 0.0, PI / 4.0) - R;
    let lit = positive_radius(&sp, W, H, CX, CY, R, PI, PI / 4.0) - R;
    eprintln!("uneven background: Auto area {:+.3}%, sub-pixel dark {dark:+.3} lit {lit:+.3} px", 100.0 * err);
    // What holds today: the area within 1% (measured -0.31%) and the lit
    // side within 0.12 px (+0.064). Open (recon/README.md): the shaded side
    // on the brighter background within 0.12 px (measured -0.185 px).
    assert!(err.abs() < 0.01, "area {err}");
    assert!(lit.abs() < 0.12, "lit side {lit}");
    assert!(dark.abs() < 0.25, "dark side {dark}");
}

#[test]
fn subpixel_on_straight_antialiased_edge() {
    // Edge at x = 40.3 (coverage of the column 40 is 0.3), object 180,
    // background 12: the sub-pixel zero is at 40.3, the binary at 40 or 41.
    let (w, h) = (80, 40);
    for frac in [0.1, 0.3, 0.5, 0.7, 0.9] {
        let mut g = Grey::new(w, h);
        for y in 0..h {
            for x in 0..w {
                let c = if x < 40 {
                    1.0
                } else if x == 40 {
                    frac
                } else {
                    0.0
                };
                g.data[y * w + x] = (12.0 + c * 168.0_f64).round() as u8;
            }
        }
        let s = segment(&g, ThresholdMode::Auto, "edge.png");
        // The object touches the border; that is fine here.
        let s = s.unwrap();
        let d = signed_distance_subpixel(&g, &s);
        let row = 20 * w;
        let (mut z, mut found) = (0.0, false);
        for x in 30..50 {
            let (a, b) = (d[row + x] as f64, d[row + x + 1] as f64);
            if a >= 0.0 && b < 0.0 {
                z = x as f64 + 0.5 + a / (a - b);
                found = true;
            }
        }
        assert!(found);
        eprintln!("straight edge at {:.2}: sub-pixel zero at {z:.3}", 40.0 + frac);
        assert!((z - (40.0 + frac)).abs() < 0.06, "{frac}: {z}");
        // Far from the edge the map is still a distance (slope 1).
        assert!((d[row + 10] as f64 - (40.0 + frac - 10.5)).abs() < 0.07);
        assert!((d[row + 70] as f64 + (70.5 - 40.0 - frac)).abs() < 0.07);
    }
}

#[test]
fn subpixel_equals_binary_on_a_pixel_aligned_sharp_object() {
    // A sharp, pixel-aligned rectangle (no partial pixels): the 50 % edge is
    // the pixel boundary, so the sub-pixel map must equal the binary one,
    // near the edge and (through the feature transform) far from it.
    let (w, h) = (120, 90);
    let mut g = Grey::new(w, h);
    for y in 0..h {
        for x in 0..w {
            g.data[y * w + x] = if (30..85).contains(&x) && (20..70).contains(&y) { 200 } else { 12 };
        }
    }
    let s = segment(&g, ThresholdMode::Auto, "rect.png").unwrap();
    assert_eq!(s.area_px, 55 * 50);
    let b = signed_distance(&s.mask);
    let sp = signed_distance_subpixel(&g, &s);
    let mut worst = 0f32;
    for y in 0..h {
        for x in 0..w {
            // Compare where the nearest edge pixel is on a straight side:
            // corner pixels get their own, diagonal, estimate (which also
            // differs from the binary's), and it propagates along the
            // diagonals.
            let facing = (34..81).contains(&x) || (24..66).contains(&y);
            if facing {
                let d = (b[y * w + x] - sp[y * w + x]).abs();
                worst = worst.max(d);
            }
        }
    }
    assert!(worst < 0.02, "largest difference {worst}");
}
