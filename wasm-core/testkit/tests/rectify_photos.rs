//! Photos from a pitched, rolled, distorting camera, rectified, agree with
//! what the level camera at the same lens position photographs itself: the
//! map between the two is a rotation of the rays, so every later stage can
//! work on level images.

use recon::camera::{Camera, Projection};
use recon::rectify::rectify;
use recon::segment::ThresholdMode;
use recon::silhouette;
use testkit::{self as render, Frustum, RenderSettings, Solid};

#[test]
fn a_rectified_photo_matches_the_level_cameras_own() {
    let photo = Camera {
        pitch_rad: 7f64.to_radians(),
        roll_rad: 1.0f64.to_radians(),
        k1: -0.04,
        axis_offset_mm: 4.0,
        ..Camera::new(480, 1000, Projection::Pinhole { focal_px: 1400.0, distance_mm: 700.0 }, 131.4)
    };
    let level = photo.level_equivalent();
    assert!(level.is_level() && level.width >= 480 && level.height >= 1000);
    let solid = Solid::Frustum(Frustum::new(55.0, 30.0, 250.0));
    let (mut a, mut b) = (RenderSettings::new(photo), RenderSettings::new(level));
    a.views = 24;
    b.views = 24;
    for k in [0, 5] {
        let pa = silhouette::from_grey(&render::render_view(&solid, &a, k), ThresholdMode::Auto, "a").expect("a");
        let pb = silhouette::from_grey(&render::render_view(&solid, &b, k), ThresholdMode::Auto, "b").expect("b");
        let ra = rectify(&pa, &photo, &level);
        let mut diffs = Vec::new();
        for y in 0..level.height {
            if let (Some(x), Some(z)) = (ra.row_extent(y), pb.row_extent(y)) {
                diffs.push((x.0 - z.0).abs());
                diffs.push((x.1 - z.1).abs());
            }
        }
        diffs.sort_by(|p, q| p.total_cmp(q));
        let (med, p95) = (diffs[diffs.len() / 2], diffs[diffs.len() * 95 / 100]);
        eprintln!("view {k}: {} edges, median {med:.3} px, 95% {p95:.3} px", diffs.len());
        assert!(diffs.len() > 900, "{} edges", diffs.len());
        assert!(med < 0.1 && p95 < 0.25, "view {k}: median {med}, 95% {p95}");
    }
}
