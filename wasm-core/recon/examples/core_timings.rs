//! Native timings of the core's per-photo and per-model stages, for
//! `npm run bench` (figures, not pass/fail; tests never assert speed):
//! segmentation and signed distance maps of a 3 MP side-lit limb photo, and
//! meshing a limb-sized field.
//!
//!     cargo run --release -p recon --example core_timings

#[path = "../tests/segment_synth/mod.rs"]
mod segment_synth;

use recon::grid::Field;
use recon::mesh::{check_closed, mesh_solid, Smoothing};
use recon::segment::{segment, signed_distance, signed_distance_subpixel, ThresholdMode};
use segment_synth::{render, Limb, Look};
use std::time::Instant;

fn ms(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1e3
}

fn segmentation() {
    let (w, h) = (2048usize, 1536usize);
    let limb = Limb { cx: 1000.0, y_top: 100.0, y_end: 1300.0, r_top: 420.0, r_end: 300.0 };
    let p = render(w, h, &limb, &Look::side_lit(1.0, 1));
    let reps = 5;
    let mut sum = [0f64; 4];
    for _ in 0..reps {
        let t = Instant::now();
        let o = segment(&p.grey, ThresholdMode::Otsu, "t").expect("otsu");
        sum[0] += ms(t);
        let t = Instant::now();
        let s = segment(&p.grey, ThresholdMode::Auto, "t").expect("auto");
        sum[1] += ms(t);
        let t = Instant::now();
        let b = signed_distance(&s.mask);
        sum[2] += ms(t);
        let t = Instant::now();
        let sp = signed_distance_subpixel(&p.grey, &s);
        sum[3] += ms(t);
        std::hint::black_box((o, b, sp));
    }
    let r = reps as f64;
    println!(
        "segment, {w} x {h} ({:.1} MP) side-lit limb, mean of {reps}: Otsu {:.1} ms, Auto {:.1} ms, signed_distance {:.1} ms, signed_distance_subpixel {:.1} ms",
        (w * h) as f64 / 1e6,
        sum[0] / r,
        sum[1] / r,
        sum[2] / r,
        sum[3] / r
    );
}

fn meshing() {
    // A tapered cylinder with a rounded distal end, 150 x 450 x 150 mm at 1 mm.
    let limb = |p: [f64; 3]| {
        let r = 55.0 - 0.05 * p[1];
        let rr = (p[0] * p[0] + p[2] * p[2]).sqrt();
        if p[1] < 40.0 {
            r - (rr * rr + (40.0 - p[1]).powi(2)).sqrt()
        } else {
            (r - rr).min(420.0 - p[1])
        }
    };
    let (lo, hi, step) = ([-75.0, -10.0, -75.0], [75.0, 440.0, 75.0], 1.0);
    let n = |a: usize| ((hi[a] - lo[a]) / step) as usize + 1;
    let mut f = Field::new(n(0), n(1), n(2), lo, step, 0.0);
    for iz in 0..f.nz {
        for iy in 0..f.ny {
            for ix in 0..f.nx {
                let i = f.index(ix, iy, iz);
                f.data[i] = limb(f.position(ix, iy, iz)) as f32;
            }
        }
    }
    let t = Instant::now();
    let m = mesh_solid(&f, 0.0, &Smoothing::default()).expect("mesh");
    let plain = ms(t);
    let t = Instant::now();
    let s = mesh_solid(&f, 0.0, &Smoothing { iterations: 5 }).expect("mesh");
    let smoothed = ms(t);
    check_closed(&s).expect("closed");
    println!(
        "mesh, limb-sized field {} x {} x {}: {} triangles, {} vertices; mesh {plain:.0} ms, with 5 smoothing passes {smoothed:.0} ms",
        f.nx,
        f.ny,
        f.nz,
        m.triangles.len(),
        m.positions.len()
    );
}

fn main() {
    segmentation();
    meshing();
}
