//! The JPEG decoded at 1/2, 1/4 or 1/8 in the DCT domain (what the
//! pipeline does when the plan's factor is a multiple of it) against the
//! JPEG decoded whole and box-reduced (the reference), on a rendered
//! colour photo stored rotated (EXIF orientation 6) with a size that is no
//! multiple of 8: the same size and orientation, and grey and colour planes
//! within a stated tolerance. A reduced transform keeps each block's low
//! frequencies, about its average: a few grey levels apart at sharp edges
//! and noise (11 at most here), under one level on average (jpeg-decoder's
//! 1/8 transform, the block's DC alone, runs half a level dark: -0.53 here;
//! 1/2 and 1/4 within 0.2).

use recon::camera::{focal_px_from_35mm, Camera, Projection};
use recon::decode::{self, Dct, DecodePlan};
use recon::grid::Grey;
use testkit::encode::{encode_jpeg, encode_jpeg_photo, ExifInfo, Photo};
use testkit::{render_view_rgb, Frustum, RenderSettings, Solid};

/// Upright size: neither side a multiple of 8 (partial blocks at the edges).
const W: usize = 803;
const H: usize = 605;
/// Largest difference of one pixel, grey levels, and of the mean over the image.
const MAX_ABS: u8 = 24;
const MEAN_ABS: f64 = 1.0;

fn photo() -> testkit::Rgb {
    let cam =
        Camera::new(W, H, Projection::Pinhole { focal_px: focal_px_from_35mm(28.0, W, H), distance_mm: 750.0 }, 120.0);
    let mut s = RenderSettings::new(cam);
    s.noise_sigma = 2.0;
    s.background = 40.0;
    let solid = Solid::Frustum(Frustum { r_bottom: 55.0, r_top: 30.0, height: 230.0, centre_xz: [30.0, 0.0] });
    render_view_rgb(&solid, &s, 3, [1.0, 0.75, 0.6])
}

/// (largest, mean) absolute difference of two planes of one size, and the
/// mean signed difference (a - b).
fn diff(a: &Grey, b: &Grey) -> (u8, f64, f64) {
    assert_eq!((a.width, a.height), (b.width, b.height));
    let d = a.data.iter().zip(&b.data).map(|(&x, &y)| x.abs_diff(y));
    let max = d.clone().max().unwrap_or(0);
    let n = a.data.len() as f64;
    let signed = a.data.iter().zip(&b.data).map(|(&x, &y)| x as f64 - y as f64).sum::<f64>() / n;
    (max, d.map(f64::from).sum::<f64>() / n, signed)
}

#[test]
fn scaled_decode_agrees_with_whole_decode_and_box_reduction() {
    let rgb = photo();
    let info = ExifInfo { orientation: 6, focal_35mm: Some(28) };
    let bytes = encode_jpeg_photo(Photo::Rgb(&rgb), 90, &info).expect("encode");
    for factor in [2, 3, 4, 6, 8, 16] {
        let plan = DecodePlan { factor, exact_width: None };
        let (i1, scaled) = decode::decode_planned_ycc_by(&bytes, "view.jpg", &plan, Dct::Scaled).expect("scaled");
        let (i2, whole) = decode::decode_planned_ycc_by(&bytes, "view.jpg", &plan, Dct::Whole).expect("whole");
        assert_eq!(i1, i2);
        // Upright: the stored photo was turned, the decoded one is not.
        assert_eq!((scaled.y.width, scaled.y.height), (W.div_ceil(factor), H.div_ceil(factor)), "factor {factor}");
        for (plane, a, b) in [("Y", &scaled.y, &whole.y), ("Cb", &scaled.cb, &whole.cb), ("Cr", &scaled.cr, &whole.cr)]
        {
            let (max, mean, bias) = diff(a, b);
            eprintln!("factor {factor} {plane}: largest difference {max}, mean {mean:.3}, mean signed {bias:+.3}");
            assert!(max <= MAX_ABS && mean <= MEAN_ABS, "factor {factor} {plane}: largest {max}, mean {mean:.3}");
            if factor % 2 != 0 {
                assert_eq!(a, b, "factor {factor}: no DCT scale applies, the same decode");
            }
        }
        // The grey decode is the colour decode's luma, both ways.
        let (_, grey) = decode::decode_planned(&bytes, "view.jpg", &plan).expect("grey");
        assert_eq!(grey, scaled.y, "factor {factor}");
    }
}

#[test]
fn scaled_grey_jpeg_and_damage() {
    let rgb = photo();
    let grey =
        Grey { width: W, height: H, data: rgb.data.chunks_exact(3).map(|p| decode::bt601(p[0], p[1], p[2])).collect() };
    let bytes = encode_jpeg(&grey, 90, &ExifInfo { orientation: 1, focal_35mm: None }).expect("encode");
    let plan = DecodePlan { factor: 4, exact_width: None };
    let (_, scaled) = decode::decode_planned_ycc_by(&bytes, "grey.jpg", &plan, Dct::Scaled).expect("scaled");
    let (_, whole) = decode::decode_planned_ycc_by(&bytes, "grey.jpg", &plan, Dct::Whole).expect("whole");
    let (max, mean, bias) = diff(&scaled.y, &whole.y);
    eprintln!("grey JPEG, factor 4: largest difference {max}, mean {mean:.3}, mean signed {bias:+.3}");
    assert!(max <= MAX_ABS && mean <= MEAN_ABS, "grey: largest {max}, mean {mean:.3}");
    assert!(scaled.cb.data.iter().chain(&scaled.cr.data).all(|&v| v == 128));
    // A truncated file is an error naming it on the scaled path too.
    let err = decode::decode_planned_ycc(&bytes[..bytes.len() * 2 / 3], "cut.jpg", &plan).expect_err("truncated");
    assert!(err.to_string().starts_with("cut.jpg: "), "{err}");
}
