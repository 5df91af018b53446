// Scratch: learn the background of a photo folder and write the difference
// images of a few views as PNGs.
use recon::decode::{self, DecodePlan};
use recon::segment::background::{difference, learn, thumb_factor, thumbnail};
use std::time::Instant;
fn main() {
    let dir = std::env::args().nth(1).unwrap();
    let out = std::env::args().nth(2).unwrap_or("/tmp/proto".into());
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "jpg"))
        .collect();
    files.sort();
    let plan = DecodePlan { factor: 1, exact_width: None };
    let t = Instant::now();
    let mut thumbs = Vec::new();
    let mut fac = 1;
    for f in &files {
        let (_, rgb) = decode::decode_planned_ycc(&std::fs::read(f).unwrap(), "x", &plan).unwrap();
        fac = thumb_factor(rgb.y.width);
        thumbs.push(thumbnail(&rgb));
    }
    println!("decode+thumb {:.0} ms", t.elapsed().as_secs_f64() * 1e3);
    let names: Vec<String> = files.iter().map(|f| f.display().to_string()).collect();
    let t = Instant::now();
    let m = learn(&thumbs, fac, &names).unwrap();
    println!(
        "learn {:.0} ms: {:?} (gains of view 0..2 {:?})",
        t.elapsed().as_secs_f64() * 1e3,
        (m.meta.dark, m.meta.noise, m.meta.model_contrast, m.meta.texture),
        &m.meta.gains[..2]
    );
    let tw = m.meta.width;
    let th = m.meta.height;
    let bimg: Vec<u8> = m.rgb.iter().map(|v| v.round().clamp(0.0, 255.0) as u8).collect();
    image::save_buffer(format!("{out}/rs-B.png"), &bimg, tw as u32, th as u32, image::ExtendedColorType::Rgb8).unwrap();
    let mimg: Vec<u8> = m.model.iter().map(|v| v * 255).collect();
    image::save_buffer(format!("{out}/rs-model.png"), &mimg, tw as u32, th as u32, image::ExtendedColorType::L8)
        .unwrap();
    for k in [0usize, 9] {
        let (_, ycc) = decode::decode_planned_ycc(&std::fs::read(&files[k]).unwrap(), "x", &plan).unwrap();
        let rgb = ycc.to_rgb();
        let t = Instant::now();
        let d = difference(&rgb, &m, k).unwrap();
        println!("difference {:.0} ms", t.elapsed().as_secs_f64() * 1e3);
        image::save_buffer(
            format!("{out}/rs-D{k}.png"),
            &d.data,
            d.width as u32,
            d.height as u32,
            image::ExtendedColorType::L8,
        )
        .unwrap();
    }
}
