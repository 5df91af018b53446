//! Per-call iradon on the thesis geometry: the reference (everything built
//! per call) against a kept IradonPlan (bit for bit) and the library's kept
//! CallPlan (the f64 fast loop), interleaved so load affects all three.
//!
//!     cargo run --release -p recon --example iradon_calls
use recon::radon::{iradon, CallPlan, IradonOptions, IradonPlan};
use std::time::Instant;

fn main() -> recon::Result<()> {
    let (n, views) = (309usize, 36usize);
    let thetas: Vec<f64> = (0..views).map(|k| k as f64 * 10.0).collect();
    let sino: Vec<f64> = (0..n * views)
        .map(|i| {
            let (d, k) = ((i / views) as f64, (i % views) as f64);
            let p = 18.0 * (k * 10f64).to_radians().cos() - 11.0 * (k * 10f64).to_radians().sin() + 154.0;
            ((d - p).abs() <= 70.0) as u8 as f64
        })
        .collect();
    let o = IradonOptions::default();
    let mut plan = IradonPlan::new(n, &thetas, &o)?;
    let mut call = CallPlan::new(n, &thetas, &o)?;
    let mut out = vec![0.0; n * n];
    let (mut a, mut b, mut c) = (f64::INFINITY, f64::INFINITY, f64::INFINITY);
    for _ in 0..20 {
        let t = Instant::now();
        let _ = iradon(&sino, n, &thetas, &o)?;
        a = a.min(t.elapsed().as_secs_f64());
        let t = Instant::now();
        plan.reconstruct(&sino, &mut out)?;
        b = b.min(t.elapsed().as_secs_f64());
        let t = Instant::now();
        call.reconstruct(&sino, &mut out)?;
        c = c.min(t.elapsed().as_secs_f64());
    }
    println!(
        "reference {:.2} ms, kept IradonPlan {:.2} ms, kept CallPlan (fast: {}) {:.2} ms (best of 20)",
        a * 1e3,
        b * 1e3,
        call.is_fast(),
        c * 1e3
    );
    Ok(())
}
