// Prints per-stage times for one photo natively (decode, segment,
// silhouette) and the silhouette width on the middle row.
use recon::decode::{self, DecodePlan};
use recon::segment::{self, ThresholdMode};
use recon::silhouette;
use std::time::Instant;
fn main() {
    let path = std::env::args().nth(1).expect("photo path");
    let factor: usize = std::env::args().nth(2).and_then(|s| s.parse().ok()).unwrap_or(1);
    let bytes = std::fs::read(&path).expect("read");
    let t = Instant::now();
    let (_, g) = decode::decode_planned(&bytes, "p", &DecodePlan { factor, exact_width: None }).expect("decode");
    let t1 = t.elapsed();
    let seg = segment::segment(&g, ThresholdMode::Auto, "p").expect("segment");
    let t2 = t.elapsed();
    let s = silhouette::from_segmentation(&g, &seg, "p").expect("silhouette");
    let t3 = t.elapsed();
    println!(
        "{}x{}: decode {:?}, segment {:?}, silhouette {:?} (crop {}x{})",
        g.width,
        g.height,
        t1,
        t2 - t1,
        t3 - t2,
        s.w,
        s.h
    );
    println!(
        "background {:.1} noise {:.2} threshold {} low {:?}",
        seg.background, seg.noise, seg.threshold, seg.low_threshold
    );
    let y = g.height / 2;
    if let Some((l, r)) = s.row_extent(y) {
        println!("row {y}: edges {l:.3} .. {r:.3}, width {:.3} px", r - l);
        let li = l as usize;
        println!("grey near left edge: {:?}", &g.data[y * g.width + li - 4..y * g.width + li + 5]);
        let r = y - s.y0;
        let cx = li - 4 - s.x0;
        let sd: Vec<String> = s.sdf[r * s.w + cx..r * s.w + cx + 16].iter().map(|v| format!("{v:.2}")).collect();
        let m: Vec<u8> = s.mask[r * s.w + cx..r * s.w + cx + 9].to_vec();
        println!("sdf: {sd:?}\nmask: {m:?}");
        let raw = segment::signed_distance_subpixel(&g, &seg);
        let bin = segment::signed_distance(&seg.mask);
        let at =
            |v: &Vec<f32>| -> Vec<String> { (li - 4..li + 12).map(|x| format!("{:.2}", v[y * g.width + x])).collect() };
        println!("raw subpixel: {:?}\nbinary: {:?}", at(&raw), at(&bin));
    }
}
#[allow(dead_code)]
fn _unused() {}
