//! Times FbpPlan on the thesis stack: 232 binary sinograms of 309 detectors
//! x 36 views over 360 degrees, ramp, linear, circle. Same synthetic data as
//! bench/skimage_fbp.py. Prints JSON: {"seconds": ..., "slices": ...}.
//!
//!     cargo run --release -p recon --example fbp_stack

use recon::radon::{FbpPlan, IradonOptions};
use std::time::Instant;

const SLICES: usize = 232;
const N_DET: usize = 309;
const VIEWS: usize = 36;

/// Silhouette row of an off-axis cylinder whose radius changes with height,
/// like a limb: detector d is 1 where the disk's shadow covers it.
fn sinogram(z: usize) -> Vec<f32> {
    let r = 40.0 + 60.0 * (z as f64 / SLICES as f64);
    let (cx, cy) = (18.0, -11.0);
    let mut s = vec![0.0f32; N_DET * VIEWS];
    for k in 0..VIEWS {
        let th = (k as f64 * 10.0).to_radians();
        let p = cx * th.cos() + cy * th.sin() + (N_DET / 2) as f64;
        for d in 0..N_DET {
            if (d as f64 - p).abs() <= r {
                s[d * VIEWS + k] = 1.0;
            }
        }
    }
    s
}

fn main() -> recon::Result<()> {
    let thetas: Vec<f64> = (0..VIEWS).map(|k| k as f64 * 360.0 / VIEWS as f64).collect();
    let sinos: Vec<Vec<f32>> = (0..SLICES).map(sinogram).collect();
    let mut best = f64::INFINITY;
    let mut checksum = 0.0f64;
    for _ in 0..3 {
        let start = Instant::now();
        let mut plan = FbpPlan::new(N_DET, &thetas, &IradonOptions::default())?;
        let size = plan.output_size();
        let mut out = vec![0.0f32; size * size];
        checksum = 0.0;
        for s in &sinos {
            plan.reconstruct(s, &mut out)?;
            checksum += out[(size / 2) * size + size / 2] as f64;
        }
        best = best.min(start.elapsed().as_secs_f64());
    }
    // The same stack through reconstruct_stack (BATCH slices at a time).
    let flat: Vec<f32> = sinos.concat();
    let mut stack_best = f64::INFINITY;
    let mut stack_checksum = 0.0f64;
    for _ in 0..3 {
        let start = Instant::now();
        let mut plan = FbpPlan::new(N_DET, &thetas, &IradonOptions::default())?;
        let size = plan.output_size();
        let mut out = vec![0.0f32; SLICES * size * size];
        plan.reconstruct_stack(&flat, &mut out)?;
        stack_checksum = (0..SLICES).map(|z| out[z * size * size + (size / 2) * size + size / 2] as f64).sum();
        stack_best = stack_best.min(start.elapsed().as_secs_f64());
    }
    println!("{{\"seconds\": {best:.4}, \"stack_seconds\": {stack_best:.4}, \"slices\": {SLICES}, \"n_det\": {N_DET}, \"views\": {VIEWS}, \"checksum\": {checksum:.6}, \"stack_checksum\": {stack_checksum:.6}}}");
    Ok(())
}
