// Prints per-stage times for one photo natively: decode, segment, silhouette.
use recon::decode::{self, DecodePlan};
use recon::segment::{self, ThresholdMode};
use recon::silhouette;
use std::time::Instant;
fn main() {
    let path = std::env::args().nth(1).expect("photo path");
    let factor: usize = std::env::args().nth(2).map(|s| s.parse().unwrap()).unwrap_or(1);
    let bytes = std::fs::read(&path).unwrap();
    let t = Instant::now();
    let (_, g) = decode::decode_planned(&bytes, "p", &DecodePlan { factor, exact_width: None }).unwrap();
    let t1 = t.elapsed();
    let seg = segment::segment(&g, ThresholdMode::Auto, "p").unwrap();
    let t2 = t.elapsed();
    let s = silhouette::from_segmentation(&g, &seg, "p").unwrap();
    let t3 = t.elapsed();
    println!("{}x{}: decode {:?}, segment {:?}, silhouette {:?} (crop {}x{})", g.width, g.height, t1, t2 - t1, t3 - t2, s.w, s.h);
}
