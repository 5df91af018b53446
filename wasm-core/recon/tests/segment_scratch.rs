mod segment_synth;
use recon::segment::*;
use segment_synth::*;
#[test]
fn scratch() {
    let (w, h) = (2048usize, 1536usize);
    let limb = Limb { cx: 1000.0, y_top: 100.0, y_end: 1300.0, r_top: 420.0, r_end: 300.0 };
    let p = render(w, h, &limb, &Look::side_lit(1.0, 1));
    let s = segment(&p.grey, ThresholdMode::Otsu, "t").unwrap();
    let t = std::time::Instant::now(); let _ = histogram(&p.grey.data); eprintln!("hist {:?}", t.elapsed());
    let t = std::time::Instant::now(); let l = largest_component(&s.mask); eprintln!("lc {:?}", t.elapsed());
    let t = std::time::Instant::now(); let _ = fill_holes(&l); eprintln!("fill {:?}", t.elapsed());
    let t = std::time::Instant::now(); let _ = signed_distance(&l); eprintln!("sd {:?}", t.elapsed());
}
