//! segment() on synthetic side-lit photos (oracles with tolerances): Auto
//! keeps the shaded side, Otsu demonstrably loses it, noise is not kept,
//! cleaning works, errors name the photo.

mod segment_synth;
use recon::grid::{Grey, Mask};
use recon::segment::{fill_holes, largest_component, segment, Segmentation, ThresholdMode};
use segment_synth::*;
use std::f64::consts::PI;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

const W: usize = 320;
const H: usize = 240;
const CX: f64 = 160.3;
const CY: f64 = 120.7;
const R: f64 = 80.0;

fn disk() -> Ellipse {
    Ellipse { cx: CX, cy: CY, a: R, b: R }
}

/// Effective radius of the mask in the sector |theta - centre| <= half
/// (pixel centres counted; sector area = half * r^2).
fn sector_radius(m: &Mask, cx: f64, cy: f64, centre: f64, half: f64) -> f64 {
    let mut n = 0usize;
    for y in 0..m.height {
        for x in 0..m.width {
            if !m.get(x, y) {
                continue;
            }
            let (dx, dy) = (x as f64 + 0.5 - cx, y as f64 + 0.5 - cy);
            let mut d = dy.atan2(dx) - centre;
            while d > PI {
                d -= 2.0 * PI;
            }
            while d < -PI {
                d += 2.0 * PI;
            }
            if d.abs() <= half {
                n += 1;
            }
        }
    }
    (n as f64 / half).sqrt()
}

/// The ideal 50 %-coverage mask of a photo (its sector radii carry the same
/// pixel-counting discretisation as any mask, about +-0.2 px here).
fn ideal(p: &Photo) -> Mask {
    let mut m = Mask::new(p.grey.width, p.grey.height);
    for (o, &c) in m.data.iter_mut().zip(&p.coverage) {
        *o = (c > 0.5) as u8;
    }
    m
}

fn seg(p: &Photo, mode: ThresholdMode) -> Segmentation {
    segment(&p.grey, mode, "synthetic.jpg").expect("segments")
}

#[test]
fn auto_keeps_the_shaded_side_otsu_loses_it() {
    for blur in [0.0, 1.2] {
        let p = render(W, H, &disk(), &Look::side_lit(blur, 7));
        // The shaded edge really is only a little brighter than the background.
        let dark_edge = p.grey.get((CX + R - 4.0) as usize, CY as usize);
        assert!((20..=45).contains(&dark_edge), "shaded edge grey {dark_edge}");

        let auto = seg(&p, ThresholdMode::Auto);
        let otsu = seg(&p, ThresholdMode::Otsu);
        let area_err = auto.area_px as f64 / p.area - 1.0;
        let r_eff = (auto.area_px as f64 / PI).sqrt();
        let r_dark = sector_radius(&auto.mask, CX, CY, 0.0, PI / 4.0);
        let r_lit = sector_radius(&auto.mask, CX, CY, PI, PI / 4.0);
        let otsu_area = otsu.area_px as f64 / p.area - 1.0;
        let otsu_dark = sector_radius(&otsu.mask, CX, CY, 0.0, PI / 4.0);
        eprintln!(
            "blur {blur}: Auto area {:+.3}% r_eff {:+.3} px dark {:+.3} lit {:+.3} (t {} low {:.1} bg {:.2} noise {:.2}); Otsu area {:+.1}% dark side radius {:+.1} px",
            100.0 * area_err, r_eff - R, r_dark - R, r_lit - R, auto.threshold, auto.low_threshold.unwrap(),
            auto.background, auto.noise, 100.0 * otsu_area, otsu_dark - R
        );
        assert!(area_err.abs() < 0.01, "Auto area error {area_err}");
        assert!((r_eff - R).abs() < 0.25, "Auto radius {r_eff}");
        // Per side, against the ideal mask's sector radius (same pixel
        // counting): the edge is where the coverage is 50 %.
        let id = ideal(&p);
        let i_dark = sector_radius(&id, CX, CY, 0.0, PI / 4.0);
        let i_lit = sector_radius(&id, CX, CY, PI, PI / 4.0);
        assert!((r_dark - i_dark).abs() < 0.15, "Auto dark-side radius {r_dark} vs ideal {i_dark}");
        assert!((r_lit - i_lit).abs() < 0.15, "Auto lit-side radius {r_lit} vs ideal {i_lit}");
        assert!((r_dark - R).abs() < 0.3 && (r_lit - R).abs() < 0.3);
        assert!(!auto.touches_edge);
        assert!((auto.background - 12.0).abs() < 0.5 && (auto.noise - 3.0).abs() < 1.0);
        // Plain Otsu cuts the shaded side away.
        assert!(otsu_area < -0.10, "Otsu area error {otsu_area}");
        assert!(otsu_dark < R - 10.0, "Otsu dark side radius {otsu_dark}");
        assert_eq!(otsu.threshold, recon::segment::otsu_threshold(&p.grey.data));
    }
}

#[test]
fn auto_area_on_ellipse_and_limb() {
    let e = Ellipse { cx: 150.2, cy: 118.9, a: 95.0, b: 62.0 };
    let limb = Limb { cx: 161.0, y_top: 12.0, y_end: 180.0, r_top: 70.0, r_end: 48.0 };
    let shapes: [(&str, &dyn Shape); 2] = [("ellipse", &e), ("limb", &limb)];
    for (name, shape) in shapes {
        for (blur, seed) in [(0.0, 3u64), (1.0, 4), (1.6, 5)] {
            let p = render(W, H, shape, &Look::side_lit(blur, seed));
            let auto = seg(&p, ThresholdMode::Auto);
            let otsu = seg(&p, ThresholdMode::Otsu);
            let err = auto.area_px as f64 / p.area - 1.0;
            let oerr = otsu.area_px as f64 / p.area - 1.0;
            eprintln!("{name} blur {blur}: Auto area {:+.3}%, Otsu {:+.1}%", 100.0 * err, 100.0 * oerr);
            assert!(err.abs() < 0.01, "{name} blur {blur}: area error {err}");
            assert!(oerr < -0.05, "{name} blur {blur}: Otsu should lose the shaded side ({oerr})");
        }
    }
}

#[test]
fn noise_speckle_dust_and_ringing_are_not_kept() {
    let mut p = render(W, H, &disk(), &Look::side_lit(0.8, 11));
    let (w, h) = (W, H);
    // A bright dust spot and a dim speckle away from the object.
    for (x0, y0, v) in [(20usize, 20usize, 230u8), (290, 210, 40)] {
        for y in y0..y0 + 4 {
            for x in x0..x0 + 4 {
                p.grey.data[y * w + x] = v;
            }
        }
    }
    // JPEG-like ringing: +-8 grey levels oscillating in the 4 px outside the
    // bright (lit) edge.
    for y in 0..h {
        for x in 0..w {
            let (dx, dy) = (x as f64 + 0.5 - CX, y as f64 + 0.5 - CY);
            let d = (dx * dx + dy * dy).sqrt() - R;
            if dx < -20.0 && d > 0.8 && d < 4.5 {
                let v = p.grey.data[y * w + x] as f64 + 8.0 * (PI * d).cos();
                p.grey.data[y * w + x] = v.round().clamp(0.0, 255.0) as u8;
            }
        }
    }
    let auto = seg(&p, ThresholdMode::Auto);
    // Nothing kept far from the disk.
    for y in 0..h {
        for x in 0..w {
            if auto.mask.get(x, y) {
                let (dx, dy) = (x as f64 + 0.5 - CX, y as f64 + 0.5 - CY);
                assert!((dx * dx + dy * dy).sqrt() < R + 2.0, "kept ({x}, {y})");
            }
        }
    }
    let r_lit = sector_radius(&auto.mask, CX, CY, PI, PI / 4.0);
    assert!((r_lit - R).abs() < 0.3, "ringing moved the lit edge: {r_lit}");
    let err = auto.area_px as f64 / p.area - 1.0;
    assert!(err.abs() < 0.01, "area {err}");
}

#[test]
fn no_object_and_touching_edge() {
    // All dark, with noise.
    let p = render(W, H, &Ellipse { cx: -100.0, cy: -100.0, a: 1.0, b: 1.0 }, &Look::flat(12.0, 0.0, 3.0, 1));
    for mode in [ThresholdMode::Auto, ThresholdMode::Otsu, ThresholdMode::Fixed(60)] {
        let e = segment(&p.grey, mode, "IMG_0001.jpg").unwrap_err().to_string();
        assert!(e.starts_with("IMG_0001.jpg: no object found against the background"), "{e}");
    }
    // Pure black and constant images.
    let black = Grey::new(64, 48);
    assert!(segment(&black, ThresholdMode::Auto, "b.png").unwrap_err().to_string().contains("no object found"));
    let mut grey = Grey::new(64, 48);
    grey.data.fill(128);
    assert!(segment(&grey, ThresholdMode::Auto, "c.png").is_err());
    // A tiny object (< 0.1 % of the image).
    let tiny = render(W, H, &Ellipse { cx: 100.0, cy: 100.0, a: 3.0, b: 3.0 }, &Look::flat(200.0, 0.0, 2.0, 2));
    assert!(segment(&tiny.grey, ThresholdMode::Auto, "t.jpg").unwrap_err().to_string().contains("no object"));
    // Empty image.
    assert!(segment(&Grey::new(0, 0), ThresholdMode::Auto, "e.jpg").is_err());

    // An object cut by the bottom edge.
    let limb = Limb { cx: 160.0, y_top: 60.0, y_end: 300.0, r_top: 60.0, r_end: 50.0 };
    let p = render(W, H, &limb, &Look::side_lit(0.0, 9));
    for mode in [ThresholdMode::Auto, ThresholdMode::Otsu, ThresholdMode::Fixed(50)] {
        assert!(seg(&p, mode).touches_edge);
    }
    assert!(!seg(&render(W, H, &disk(), &Look::side_lit(0.0, 9)), ThresholdMode::Auto).touches_edge);
}

#[test]
fn fixed_and_otsu_modes() {
    let p = render(W, H, &disk(), &Look::flat(150.0, 0.0, 2.0, 5));
    let f = seg(&p, ThresholdMode::Fixed(81));
    assert_eq!(f.threshold, 81.0);
    assert_eq!(f.low_threshold, None);
    let err = f.area_px as f64 / p.area - 1.0;
    assert!(err.abs() < 0.01, "{err}");
    let o = seg(&p, ThresholdMode::Otsu);
    assert!((o.area_px as f64 / p.area - 1.0).abs() < 0.01);
    // Fixed mode on the side-lit disk with a threshold just above the
    // background keeps the shaded side too.
    let p = render(W, H, &disk(), &Look::side_lit(0.0, 6));
    let f = seg(&p, ThresholdMode::Fixed(22));
    assert!((f.area_px as f64 / p.area - 1.0).abs() < 0.02);
}

#[test]
fn parse_threshold_mode() {
    assert_eq!(ThresholdMode::parse("otsu").unwrap(), ThresholdMode::Otsu);
    assert_eq!(ThresholdMode::parse("auto").unwrap(), ThresholdMode::Auto);
    assert_eq!(ThresholdMode::parse("0").unwrap(), ThresholdMode::Fixed(0));
    assert_eq!(ThresholdMode::parse("255").unwrap(), ThresholdMode::Fixed(255));
    assert_eq!(ThresholdMode::default(), ThresholdMode::Auto);
    for bad in ["256", "-1", "", "otsux", "12.5"] {
        let e = ThresholdMode::parse(bad).unwrap_err();
        assert!(e.is_usage());
        assert!(e.to_string().starts_with("threshold: "), "{e}");
    }
}

fn mask_from(rows: &[&str]) -> Mask {
    let (w, h) = (rows[0].len(), rows.len());
    let mut m = Mask::new(w, h);
    for (y, r) in rows.iter().enumerate() {
        for (x, c) in r.bytes().enumerate() {
            m.data[y * w + x] = (c == b'#') as u8;
        }
    }
    m
}

#[test]
fn largest_component_and_fill_holes() {
    let m = mask_from(&["##.......", "##..###..", "...#...#.", "...#.#.#.", "...#...#.", "....###..", "#........"]);
    // The ring (8-connected through its corners) is the largest component.
    let l = largest_component(&m);
    assert_eq!(l.count(), 12);
    assert!(!l.get(0, 0) && !l.get(0, 6) && l.get(3, 2) && !l.get(5, 3));
    // Its inside is a hole (the dot inside is a separate component and is
    // dropped by largest_component, then the whole hole is filled).
    let f = fill_holes(&l);
    assert_eq!(f.count(), 12 + 9);
    assert!(f.get(5, 3) && f.get(4, 3));
    // A background region that reaches the border is not a hole; a diagonal
    // gap does not open a hole (background is 4-connected).
    let c = mask_from(&["#####", "#...#", "#....", "#####"]);
    assert_eq!(fill_holes(&c), c);
    let d = mask_from(&[".....", ".###.", ".#.#.", "..##.", "....."]);
    assert!(fill_holes(&d).get(2, 2));
    assert_eq!(largest_component(&Mask::new(4, 3)), Mask::new(4, 3));
    // segment() output has no holes even if the object has a dark spot.
    let mut p = render(W, H, &disk(), &Look::flat(150.0, 0.0, 2.0, 8));
    for y in 110..125 {
        for x in 150..165 {
            p.grey.data[y * W + x] = 12;
        }
    }
    let s = seg(&p, ThresholdMode::Auto);
    assert!(s.mask.get(155, 115));
    assert!((s.area_px as f64 / p.area - 1.0).abs() < 0.01);
}

/// Round trip through a real JPEG encoder (quality 75): block artefacts and
/// ringing around the bright edge must not be taken as object, and the
/// shaded side must survive.
fn jpeg_round_trip(g: &Grey, quality: u8) -> Grey {
    use image::ImageDecoder;
    let mut buf = Vec::new();
    image::codecs::jpeg::JpegEncoder::new_with_quality(&mut buf, quality)
        .encode(&g.data, g.width as u32, g.height as u32, image::ExtendedColorType::L8)
        .unwrap();
    let dec = image::codecs::jpeg::JpegDecoder::new(std::io::Cursor::new(&buf)).unwrap();
    let mut data = vec![0u8; dec.total_bytes() as usize];
    dec.read_image(&mut data).unwrap();
    Grey { width: g.width, height: g.height, data }
}

#[test]
fn auto_survives_jpeg() {
    for (blur, q) in [(0.0, 75u8), (1.0, 60)] {
        let p = render(W, H, &disk(), &Look::side_lit(blur, 21));
        let g = jpeg_round_trip(&p.grey, q);
        let s = segment(&g, ThresholdMode::Auto, "IMG.jpg").unwrap();
        let err = s.area_px as f64 / p.area - 1.0;
        let r_dark = sector_radius(&s.mask, CX, CY, 0.0, PI / 4.0);
        let r_lit = sector_radius(&s.mask, CX, CY, PI, PI / 4.0);
        eprintln!(
            "JPEG q{q} blur {blur}: Auto area {:+.3}% dark {:+.3} lit {:+.3} px (low {:.1}, noise {:.2})",
            100.0 * err,
            r_dark - R,
            r_lit - R,
            s.low_threshold.unwrap(),
            s.noise
        );
        assert!(err.abs() < 0.01, "area {err}");
        assert!((r_dark - R).abs() < 0.4 && (r_lit - R).abs() < 0.4);
        for y in 0..H {
            for x in 0..W {
                if s.mask.get(x, y) {
                    let (dx, dy) = (x as f64 + 0.5 - CX, y as f64 + 0.5 - CY);
                    assert!((dx * dx + dy * dy).sqrt() < R + 2.0, "kept ({x}, {y})");
                }
            }
        }
    }
}

#[test]
fn auto_at_the_dim_end_of_the_brief() {
    // Shaded side grey 25 on 12 with noise sigma 4, sharp and blurred.
    for blur in [0.0, 1.2] {
        let mut look = Look::side_lit(blur, 5);
        look.noise_sigma = 4.0;
        look.ambient = 0.125;
        let p = render(W, H, &disk(), &look);
        let s = seg(&p, ThresholdMode::Auto);
        let err = s.area_px as f64 / p.area - 1.0;
        let id = ideal(&p);
        let r_dark = sector_radius(&s.mask, CX, CY, 0.0, PI / 4.0);
        let i_dark = sector_radius(&id, CX, CY, 0.0, PI / 4.0);
        eprintln!(
            "dim shaded side blur {blur}: area {:+.3}%, dark radius vs ideal {:+.3} px",
            100.0 * err,
            r_dark - i_dark
        );
        assert!(err.abs() < 0.01, "{err}");
        assert!((r_dark - i_dark).abs() < 0.2, "{r_dark} vs {i_dark}");
    }
}
