// Scratch: silhouette edge bias on a rendered cylinder.
use recon::camera::{Camera, Projection};
use recon::render::{self, Cylinder, RenderSettings, Solid};
use recon::segment::{self, ThresholdMode};
use recon::silhouette;
fn main() {
    let cam = Camera { width: 480, height: 800, projection: Projection::Pinhole { focal_px: 1400.0, distance_mm: 700.0 }, camera_height_mm: 150.0, axis_offset_mm: 0.0, axis_tilt_rad: 0.0 };
    for (ss, amb) in [(1usize, 0.15), (2, 0.15), (4, 0.15), (4, 0.6)] {
        let mut rs = RenderSettings::new(cam);
        rs.supersample = ss;
        rs.ambient = amb;
        let g = render::render_view(&Solid::Cylinder(Cylinder::new(50.0, 300.0)), &rs, 0);
        for mode in [ThresholdMode::Auto, ThresholdMode::Otsu] {
            let s = silhouette::from_grey(&g, mode, "x").unwrap();
            let (l, r) = s.row_extent(400).unwrap();
            let seg = segment::segment(&g, mode, "x").unwrap();
            let bin = seg.mask.data[400*480..401*480].iter().filter(|&&m| m != 0).count();
            println!("ss {ss} amb {amb} {:?}: width {:.3} px (true {:.3}), binary count {bin}, thr {:.1} low {:?}", mode, r - l, 2.0 * 1400.0 * 50.0 / (700.0f64 * 700.0 - 2500.0).sqrt(), seg.threshold, seg.low_threshold);
            let row: Vec<u8> = g.data[400*480 + 130..400*480+150].to_vec();
            if mode == ThresholdMode::Auto { println!("   grey {:?}", row); }
        }
    }
}
