//! The colour decode at a plan's factor both ways: decoded whole and
//! box-reduced, and at a fraction in the DCT domain (then box-reduced by
//! what is left). Prints the time a photo of each and how far their planes
//! are apart (largest and mean absolute difference, grey levels).
//! With `--write DIR` first, the whole decode's grey of each photo is
//! written to DIR as NAME.pgm (the reference bench/browser-decode.mjs
//! compares the browser's decoder with).
//!   cargo run --release -p recon --example decode_compare -- [--write DIR] FACTOR PHOTO...
use recon::decode::{self, Dct, DecodePlan};
use std::time::Instant;

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let write = if args.first().map(String::as_str) == Some("--write") {
        let dir = args.get(1).cloned().expect("--write DIR");
        args.drain(..2);
        std::fs::create_dir_all(&dir).expect("create DIR");
        Some(dir)
    } else {
        None
    };
    let factor: usize = args.first().and_then(|f| f.parse().ok()).expect("usage: decode_compare FACTOR PHOTO...");
    let plan = DecodePlan { factor, exact_width: None };
    let (mut t_whole, mut t_scaled, mut max, mut sum, mut n) = (0.0, 0.0, [0u8; 3], [0f64; 3], 0usize);
    for path in &args[1..] {
        let bytes = std::fs::read(path).expect("read");
        let t = Instant::now();
        let (_, whole) = decode::decode_planned_ycc_by(&bytes, path, &plan, Dct::Whole).expect("whole");
        t_whole += t.elapsed().as_secs_f64();
        if let Some(dir) = &write {
            let stem = std::path::Path::new(path).file_stem().and_then(|s| s.to_str()).unwrap_or("photo");
            let mut pgm = format!("P5\n{} {}\n255\n", whole.y.width, whole.y.height).into_bytes();
            pgm.extend_from_slice(&whole.y.data);
            std::fs::write(format!("{dir}/{stem}.pgm"), pgm).expect("write");
        }
        let t = Instant::now();
        let (_, scaled) = decode::decode_planned_ycc_by(&bytes, path, &plan, Dct::Scaled).expect("scaled");
        t_scaled += t.elapsed().as_secs_f64();
        for (c, (a, b)) in
            [(&whole.y, &scaled.y), (&whole.cb, &scaled.cb), (&whole.cr, &scaled.cr)].into_iter().enumerate()
        {
            for (x, y) in a.data.iter().zip(&b.data) {
                let d = x.abs_diff(*y);
                max[c] = max[c].max(d);
                sum[c] += d as f64;
            }
        }
        n += whole.y.data.len();
    }
    let k = (args.len() - 1) as f64;
    println!(
        "factor {factor}, {} photos: whole+box {:.1} ms a photo, scaled {:.1} ms; |difference| Y largest {} mean {:.3}, Cb {} {:.3}, Cr {} {:.3}",
        args.len() - 1,
        1e3 * t_whole / k,
        1e3 * t_scaled / k,
        max[0],
        sum[0] / n as f64,
        max[1],
        sum[1] / n as f64,
        max[2],
        sum[2] / n as f64
    );
}
