// Scratch: silhouette edge bias on a rendered cylinder, photographed at
// 0.25 mm/px and reduced 2x as the pipeline does.
use recon::camera::{Camera, Projection};
use recon::segment::ThresholdMode;
use recon::silhouette;
use testkit::{self as render, Cylinder, RenderSettings, Solid};
fn main() {
    let cam = Camera::new(960, 1600, Projection::Pinhole { focal_px: 2800.0, distance_mm: 700.0 }, 150.0);
    let truth = 2.0 * 1400.0 * 50.0 / (700.0f64 * 700.0 - 2500.0).sqrt();
    for (blur, amb, noise) in [
        (0.0, 0.15, 0.0),
        (0.7, 0.15, 0.0),
        (1.0, 0.15, 2.0),
        (1.5, 0.15, 0.0),
        (1.5, 0.15, 3.0),
        (3.0, 0.15, 3.0),
        (1.5, 0.6, 3.0),
    ] {
        let mut rs = RenderSettings::new(cam);
        rs.supersample = 4;
        rs.ambient = amb;
        rs.blur_sigma_px = blur;
        rs.noise_sigma = noise;
        let g = render::render_view(&Solid::Cylinder(Cylinder::new(50.0, 300.0)), &rs, 0);
        let png =
            render::encode::encode_png(&g, &render::encode::ExifInfo { orientation: 1, focal_35mm: None }).unwrap();
        let (_, g2) = recon::decode::decode_grey(&png, "x", 2).unwrap();
        let s = silhouette::from_grey(&g2, ThresholdMode::Auto, "x").unwrap();
        let mut tot = 0.0;
        let mut n = 0.0;
        for y in 300..500 {
            let (l, r) = s.row_extent(y).unwrap();
            tot += r - l;
            n += 1.0;
        }
        println!("blur {blur} amb {amb} noise {noise}: width {:+.3} px vs truth", tot / n - truth);
    }
}
