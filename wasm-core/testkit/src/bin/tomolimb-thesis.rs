//! tomolimb-thesis: the analyses of the 2017 thesis, reproduced for
//! `npm run validate -- --thesis` (bench/validate.mjs). Two subcommands, each
//! printing one JSON object on stdout:
//!
//! `psnr --stl FILE --scale-mm S [--margin-mm 5] [--yaw-deg 0] --model model.stl
//!       --levels-mm a,b,c [--grid-mm 0.5]`
//!   Peak signal-to-noise ratio of each reconstructed cross-section against
//!   the true one. The true section is cut from the prepared truth solid
//!   (`testkit::solid::prepare_limb`, exactly as tomolimb-render makes
//!   it), the reconstructed one from the output STL (`recon::measure::section`).
//!   Both outer contours are filled on the same mm grid (pixel centres,
//!   even-odd rule, binary 0/1, so MAX = 1): a square centred on the true
//!   section's box, 1.25 times its larger width. PSNR = 10 log10(1 / MSE),
//!   MSE = the fraction of grid pixels where the two disagree. No
//!   registration: both live in the turntable frame at view 0.
//!
//! `mhd --photos DIR [--every 1] [--width W] --densities 0.01,0.02,...
//!       [--seed 1] [--mm-per-px M]`
//!   Modified Hausdorff distance (Dubuisson and Jain 1994: the larger of the
//!   two mean nearest-point distances) between the boundary of each photo's
//!   silhouette and the boundary of the silhouette of the same photo with
//!   salt-and-pepper noise of the given density (as MATLAB's imnoise: each
//!   pixel with probability d becomes 0 or 255, even odds), for Otsu (the
//!   thesis) and Auto (tomolimb's default), both through `recon::segment`
//!   (threshold, largest component, holes filled). Photos are decoded to
//!   grey (BT.601) and, with --width, area-resized to that width first.
//!   Boundary points: mask pixels with a 4-neighbour outside the mask.
//!   Distances in px of the analysed image (and mm with --mm-per-px).

use recon::decode::{decode_grey, resize_area};
use recon::grid::{Grey, Mask, Mesh};
use recon::measure::section;
use recon::segment::{segment, ThresholdMode};
use std::collections::HashMap;
use std::process::ExitCode;
use testkit::solid::{prepare_limb, PrepareOptions};
use testkit::{Rng, Solid};

const USAGE: &str = "usage: tomolimb-thesis psnr --stl FILE --scale-mm S [--margin-mm 5] [--yaw-deg 0] --model model.stl --levels-mm a,b,c [--grid-mm 0.5]
       tomolimb-thesis mhd --photos DIR [--every 1] [--width W] --densities 0.01,0.02 [--seed 1] [--mm-per-px M]";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.is_empty() || args.iter().any(|a| a == "--help" || a == "-h") {
        println!("{USAGE}");
        return if args.is_empty() { ExitCode::from(2) } else { ExitCode::SUCCESS };
    }
    let flags = match parse_flags(&args[1..]) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("tomolimb-thesis: {e}");
            return ExitCode::from(2);
        }
    };
    let res = match args[0].as_str() {
        "psnr" => psnr(&flags),
        "mhd" => mhd(&flags),
        other => Err(format!("unknown subcommand '{other}' (psnr or mhd)")),
    };
    match res {
        Ok(json) => {
            println!("{json}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("tomolimb-thesis: {e}");
            ExitCode::from(3)
        }
    }
}

fn parse_flags(args: &[String]) -> Result<HashMap<String, String>, String> {
    let mut m = HashMap::new();
    let mut i = 0;
    while i < args.len() {
        let name = args[i].strip_prefix("--").ok_or_else(|| format!("unexpected argument '{}'", args[i]))?;
        let v = args.get(i + 1).ok_or_else(|| format!("--{name} needs a value"))?;
        m.insert(name.to_string(), v.clone());
        i += 2;
    }
    Ok(m)
}

fn get<'a>(m: &'a HashMap<String, String>, k: &str) -> Result<&'a str, String> {
    m.get(k).map(String::as_str).ok_or_else(|| format!("--{k} is required"))
}

fn num(m: &HashMap<String, String>, k: &str, default: Option<f64>) -> Result<f64, String> {
    match m.get(k) {
        Some(v) => v
            .trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| format!("--{k}: '{v}' is not a number")),
        None => default.ok_or_else(|| format!("--{k} is required")),
    }
}

fn list(m: &HashMap<String, String>, k: &str) -> Result<Vec<f64>, String> {
    get(m, k)?
        .split(',')
        .filter(|s| !s.trim().is_empty())
        .map(|s| s.trim().parse::<f64>().map_err(|_| format!("--{k}: '{s}' is not a number")))
        .collect()
}

fn read_stl(path: &str) -> Result<Mesh, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{path}: cannot be read ({e})"))?;
    recon::stl::read(&bytes, path).map_err(|e| e.to_string())
}

fn jnum(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.4}")
    } else {
        "null".into()
    }
}

// ---------------------------------------------------------------- PSNR

/// Even-odd fill of a closed polygon at the centres of an n x n grid with
/// origin (x0, z0) (the corner) and spacing h.
fn fill(poly: &[[f64; 2]], x0: f64, z0: f64, h: f64, n: usize) -> Vec<u8> {
    let mut img = vec![0u8; n * n];
    let mut xs: Vec<f64> = Vec::new();
    for r in 0..n {
        let z = z0 + (r as f64 + 0.5) * h;
        xs.clear();
        for i in 0..poly.len() {
            let a = poly[i];
            let b = poly[(i + 1) % poly.len()];
            if (a[1] <= z) != (b[1] <= z) {
                xs.push(a[0] + (z - a[1]) / (b[1] - a[1]) * (b[0] - a[0]));
            }
        }
        xs.sort_by(|a, b| a.total_cmp(b));
        for pair in xs.chunks_exact(2) {
            // Columns whose centres lie in [pair[0], pair[1]).
            let c0 = ((pair[0] - x0) / h - 0.5).ceil().max(0.0) as usize;
            let c1 = ((pair[1] - x0) / h - 0.5).ceil().clamp(0.0, n as f64) as usize;
            for c in c0..c1.min(n) {
                img[r * n + c] = 1;
            }
        }
    }
    img
}

fn psnr(m: &HashMap<String, String>) -> Result<String, String> {
    let truth_mesh = read_stl(get(m, "stl")?)?;
    let scale = num(m, "scale-mm", None)?;
    let opts = PrepareOptions { margin_mm: num(m, "margin-mm", Some(5.0))?, yaw_deg: num(m, "yaw-deg", Some(0.0))? };
    let solid = prepare_limb(&truth_mesh, scale, &opts).map_err(|e| e.to_string())?;
    let Solid::Mesh(ms) = solid else { return Err("the truth is not a mesh".into()) };
    let model = read_stl(get(m, "model")?)?;
    let levels = list(m, "levels-mm")?;
    let h = num(m, "grid-mm", Some(0.5))?;
    let mut rows = Vec::new();
    let mut sum = 0.0;
    let mut count = 0usize;
    for &y in &levels {
        let Some(t) = section(&ms.mesh, y) else { continue };
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in &t.outline {
            for a in 0..2 {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a]);
            }
        }
        let side = 1.25 * (hi[0] - lo[0]).max(hi[1] - lo[1]);
        let n = (side / h).ceil() as usize;
        let x0 = 0.5 * (lo[0] + hi[0]) - 0.5 * n as f64 * h;
        let z0 = 0.5 * (lo[1] + hi[1]) - 0.5 * n as f64 * h;
        let a = fill(&t.outline, x0, z0, h, n);
        let r = section(&model, y);
        let b = match &r {
            Some(s) => fill(&s.outline, x0, z0, h, n),
            None => vec![0u8; n * n],
        };
        let wrong = a.iter().zip(&b).filter(|(p, q)| p != q).count();
        let mse = wrong as f64 / (n * n) as f64;
        let db = if wrong == 0 { f64::INFINITY } else { 10.0 * (1.0 / mse).log10() };
        if db.is_finite() {
            sum += db;
            count += 1;
        }
        rows.push(format!(
            "{{\"height_mm\": {}, \"psnr_db\": {}, \"mse\": {}, \"grid\": {}, \"found\": {}}}",
            jnum(y),
            jnum(db),
            jnum(mse),
            n,
            r.is_some()
        ));
    }
    let mean = if count > 0 { sum / count as f64 } else { f64::NAN };
    Ok(format!("{{\"grid_mm\": {}, \"mean_psnr_db\": {}, \"levels\": [{}]}}", jnum(h), jnum(mean), rows.join(", ")))
}

// ---------------------------------------------------------------- MHD

fn boundary(mask: &Mask) -> Vec<(usize, usize)> {
    let (w, h) = (mask.width, mask.height);
    let at = |x: isize, y: isize| {
        x >= 0 && y >= 0 && (x as usize) < w && (y as usize) < h && mask.data[y as usize * w + x as usize] != 0
    };
    let mut pts = Vec::new();
    for y in 0..h {
        for x in 0..w {
            if mask.data[y * w + x] == 0 {
                continue;
            }
            let (xi, yi) = (x as isize, y as isize);
            if !at(xi - 1, yi) || !at(xi + 1, yi) || !at(xi, yi - 1) || !at(xi, yi + 1) {
                pts.push((x, y));
            }
        }
    }
    pts
}

/// 1-D squared distance transform (Felzenszwalb and Huttenlocher 2012);
/// "no point" is a large finite value, as in their code.
fn edt_1d(f: &[f64], d: &mut [f64], v: &mut [usize], z: &mut [f64]) {
    let n = f.len();
    let mut k = 0usize;
    v[0] = 0;
    z[0] = f64::NEG_INFINITY;
    z[1] = f64::INFINITY;
    for q in 1..n {
        let mut s;
        loop {
            let p = v[k];
            s = ((f[q] + (q * q) as f64) - (f[p] + (p * p) as f64)) / (2.0 * (q as f64 - p as f64));
            if s <= z[k] && k > 0 {
                k -= 1;
            } else {
                break;
            }
        }
        if s <= z[k] {
            v[0] = q;
            z[0] = f64::NEG_INFINITY;
            z[1] = f64::INFINITY;
            k = 0;
        } else {
            k += 1;
            v[k] = q;
            z[k] = s;
            z[k + 1] = f64::INFINITY;
        }
    }
    k = 0;
    for (q, dq) in d.iter_mut().enumerate().take(n) {
        while z[k + 1] < q as f64 {
            k += 1;
        }
        let p = v[k];
        *dq = (q as f64 - p as f64).powi(2) + f[p];
    }
}

/// Euclidean distance from every pixel to the nearest point of `pts`.
fn distance_map(pts: &[(usize, usize)], w: usize, h: usize) -> Vec<f64> {
    let mut g = vec![1e20; w * h];
    for &(x, y) in pts {
        g[y * w + x] = 0.0;
    }
    let n = w.max(h);
    let (mut f, mut d, mut v, mut z) = (vec![0.0; n], vec![0.0; n], vec![0usize; n], vec![0.0; n + 1]);
    for x in 0..w {
        for y in 0..h {
            f[y] = g[y * w + x];
        }
        edt_1d(&f[..h], &mut d[..h], &mut v[..h], &mut z[..h + 1]);
        for y in 0..h {
            g[y * w + x] = d[y];
        }
    }
    for y in 0..h {
        f[..w].copy_from_slice(&g[y * w..(y + 1) * w]);
        edt_1d(&f[..w], &mut d[..w], &mut v[..w], &mut z[..w + 1]);
        g[y * w..(y + 1) * w].copy_from_slice(&d[..w]);
    }
    g.iter_mut().for_each(|x| *x = x.sqrt());
    g
}

fn mean_nearest(a: &[(usize, usize)], dist_b: &[f64], w: usize) -> f64 {
    a.iter().map(|&(x, y)| dist_b[y * w + x]).sum::<f64>() / a.len().max(1) as f64
}

fn salt_pepper(g: &Grey, density: f64, rng: &mut Rng) -> Grey {
    let mut out = g.clone();
    for p in out.data.iter_mut() {
        let u = rng.uniform();
        if u < density {
            *p = if u < density / 2.0 { 0 } else { 255 };
        }
    }
    out
}

fn mhd(m: &HashMap<String, String>) -> Result<String, String> {
    let dir = get(m, "photos")?;
    let every = num(m, "every", Some(1.0))?.max(1.0) as usize;
    let width = m.get("width").map(|_| num(m, "width", None)).transpose()?.map(|w| w as usize);
    let densities = list(m, "densities")?;
    let seed = num(m, "seed", Some(1.0))? as u64;
    let mm_per_px = m.get("mm-per-px").map(|_| num(m, "mm-per-px", None)).transpose()?;
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map_err(|e| format!("{dir}: cannot be read ({e})"))?
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .filter(|n| n.ends_with(".jpg") || n.ends_with(".png"))
        .collect();
    names.sort();
    let names: Vec<String> = names.into_iter().step_by(every).collect();
    if names.is_empty() {
        return Err(format!("{dir}: no photos"));
    }
    let modes = [("otsu", ThresholdMode::Otsu), ("auto", ThresholdMode::Auto)];
    // sums[mode][density] = (sum of MHD, photos that segmented, failures)
    let mut sums = vec![vec![(0.0f64, 0usize, 0usize); densities.len()]; modes.len()];
    let mut analysed = (0, 0);
    for (k, name) in names.iter().enumerate() {
        let path = format!("{dir}/{name}");
        let bytes = std::fs::read(&path).map_err(|e| format!("{path}: cannot be read ({e})"))?;
        let (_, mut g) = decode_grey(&bytes, name, 1).map_err(|e| e.to_string())?;
        if let Some(w) = width {
            let h = ((g.height as f64 * w as f64 / g.width as f64).round() as usize).max(1);
            g = resize_area(&g, w, h);
        }
        analysed = (g.width, g.height);
        for (mi, &(_, mode)) in modes.iter().enumerate() {
            let clean = segment(&g, mode, name).map_err(|e| e.to_string())?;
            let a = boundary(&clean.mask);
            let da = distance_map(&a, g.width, g.height);
            for (di, &d) in densities.iter().enumerate() {
                // The same noise for both modes: seeded by photo and density.
                let mut rng = Rng::new(seed ^ ((k as u64) << 20) ^ ((di as u64) << 8) ^ 0x9e37_79b9);
                let noisy = salt_pepper(&g, d, &mut rng);
                match segment(&noisy, mode, name) {
                    Ok(s) => {
                        let b = boundary(&s.mask);
                        let db = distance_map(&b, g.width, g.height);
                        let v = mean_nearest(&a, &db, g.width).max(mean_nearest(&b, &da, g.width));
                        sums[mi][di].0 += v;
                        sums[mi][di].1 += 1;
                    }
                    Err(_) => sums[mi][di].2 += 1,
                }
            }
        }
    }
    let mut out = Vec::new();
    for (mi, (mname, _)) in modes.iter().enumerate() {
        let rows: Vec<String> = densities
            .iter()
            .enumerate()
            .map(|(di, &d)| {
                let (s, n, fail) = sums[mi][di];
                let px = if n > 0 { s / n as f64 } else { f64::NAN };
                format!(
                    "{{\"density\": {}, \"mhd_px\": {}, \"mhd_mm\": {}, \"photos\": {}, \"failed\": {}}}",
                    jnum(d),
                    jnum(px),
                    jnum(mm_per_px.map_or(f64::NAN, |m| px * m)),
                    n,
                    fail
                )
            })
            .collect();
        out.push(format!("\"{mname}\": [{}]", rows.join(", ")));
    }
    Ok(format!(
        "{{\"photos\": {}, \"width\": {}, \"height\": {}, {}}}",
        names.len(),
        analysed.0,
        analysed.1,
        out.join(", ")
    ))
}
