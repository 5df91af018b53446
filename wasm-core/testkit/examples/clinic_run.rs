// Run the core natively on a rendered photo folder the way the command line
// does (two-pass segmentation, calibration, hull), and compare with its
// truth.json. For working on the algorithms without the JavaScript side:
//   cargo run --release -p testkit --example clinic_run -- DIR [key=value ...]
// keys: distance_mm, camera_height_mm, focal_px, pitch_deg, k1, step_deg,
// turntable_diameter_mm (JSON numbers), direction (ccw|cw|auto).
// Environment: DUMP=dir writes the learned background, the disc edges and,
// for the views in DUMP_VIEWS (default 0,9), the mask, the difference image
// and the signed distance (128 + 16 px); OUTLINES=file the level outlines;
// SILS_FROM=dir carves the silhouettes of the same set rendered on black
// with this set's calibration (segmentation errors apart from calibration
// errors); SILS_CMP=dir lists, per view, the rows whose edges differ from
// the black set's by more than 3 px.
use recon::decode::{self, PhotoInfo};
use recon::pipeline;
use recon::prepare::{prepare, prepare_on};
use recon::segment::background::{learn, thumb_factor};
use recon::segment::ThresholdMode;
use recon::settings::{RawSettings, Settings};
use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1);
    let dir = args.next().expect("photo folder");
    let truth: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(format!("{dir}/truth.json")).expect("truth.json")).expect("json");
    let files: Vec<String> =
        truth["files"].as_array().expect("files").iter().map(|f| f.as_str().unwrap().to_string()).collect();
    let cal = &truth["calibration"];
    let mut raw = serde_json::json!({
        "distance_mm": cal["distance_mm"].as_f64().unwrap().round(),
        "camera_height_mm": cal["camera_height_mm"].as_f64().unwrap().round(),
        "levels_mm": truth["levels"].as_array().unwrap().iter().map(|l| l["height_mm"].clone()).collect::<Vec<_>>(),
    });
    for kv in args {
        let (k, v) = kv.split_once('=').expect("key=value");
        raw[k] = serde_json::from_str(v).unwrap_or(serde_json::Value::String(v.to_string()));
    }
    let raw: RawSettings = serde_json::from_value(raw).expect("settings");
    let settings = Settings::from_raw(raw).expect("settings");
    let bytes: Vec<Vec<u8>> = files.iter().map(|f| std::fs::read(format!("{dir}/{f}")).expect("photo")).collect();
    let info: PhotoInfo = decode::probe(&bytes[0], &files[0]).expect("probe");
    let plan = decode::plan_decode(&info, &settings).expect("plan");
    let t = Instant::now();
    let first: Vec<_> =
        bytes.iter().zip(&files).map(|(b, n)| prepare(b, n, &plan, ThresholdMode::Auto).expect("prepare")).collect();
    let thumbs: Vec<_> = first.iter().map(|p| p.thumbnail.clone().unwrap()).collect();
    let fac = thumb_factor(first[0].grey.width);
    let model = learn(&thumbs, fac, &files).expect("learn");
    eprintln!(
        "pass 1 + learn {:.1} s; dark {} contrast {:.1} texture {:.2} noise {:.2}",
        t.elapsed().as_secs_f64(),
        model.meta.dark,
        model.meta.model_contrast,
        model.meta.texture,
        model.meta.noise
    );
    eprintln!("shadow zone from row {:?}, turntable colour {:?}", model.meta.shadow_from_row, model.meta.turntable_rgb);
    let mut scene = recon::pipeline::Scene::default();
    if let Some(edges) = recon::calibrate::turntable::find_edges(&model) {
        eprintln!("disc edges: {} upper, {} lower, {} side", edges.upper.len(), edges.lower.len(), edges.side.len());
        let f = recon::decode::focal_full_px(&info, &settings).0.unwrap() / plan.scale(info.width, info.height);
        let cam = recon::camera::Camera::new(
            first[0].grey.width,
            first[0].grey.height,
            recon::camera::Projection::Pinhole { focal_px: f, distance_mm: settings.distance_mm.unwrap() },
            settings.camera_height_mm.unwrap(),
        );
        use recon::calibrate::turntable::Scale;
        let r = settings.turntable_diameter_mm.map(|d| d / 2.0);
        let scale = match (r, std::env::var("FIT").as_deref()) {
            (Some(r), Ok("focal")) => Scale::Focal { radius_mm: r },
            (Some(r), _) => Scale::Distance { radius_mm: r },
            (None, _) => Scale::Radius,
        };
        let t = Instant::now();
        let fit = recon::calibrate::turntable::fit(
            &edges,
            &cam,
            scale,
            settings.turntable_thickness_mm,
            settings.k1.is_none(),
        );
        eprintln!("disc fit (thumbnail edges) {:.0} ms: {fit:?}", t.elapsed().as_secs_f64() * 1e3);
        let per: Vec<_> = bytes
            .iter()
            .zip(&files)
            .enumerate()
            .map(|(k, (b, n))| {
                let (_, ycc) = recon::decode::decode_planned_ycc(b, n, &plan).unwrap();
                let p = prepare_on(b, n, &plan, &model, k, None).unwrap();
                let mask = p.silhouette.as_ref().ok().map(|s| s.full_mask());
                recon::calibrate::turntable::refine_in_photo(&edges, &ycc.to_rgb(), mask.as_ref())
            })
            .collect();
        let fine = recon::calibrate::turntable::combine(&edges, &per);
        if std::env::var("NOSCENE").is_err() {
            scene.turntable = Some(fine.clone());
        }
        {
            let tc = &truth["calibration"];
            let f_true = tc["focal_px"].as_f64().unwrap() / plan.scale(info.width, info.height);
            let mut c = recon::camera::Camera::new(
                cam.width,
                cam.height,
                recon::camera::Projection::Pinhole {
                    focal_px: f_true,
                    distance_mm: tc["distance_mm"].as_f64().unwrap(),
                },
                tc["camera_height_mm"].as_f64().unwrap(),
            );
            c.pitch_rad = tc["pitch_rad"].as_f64().unwrap();
            c.roll_rad = tc["roll_rad"].as_f64().unwrap();
            c.k1 = tc["k1"].as_f64().unwrap();
            let d = recon::calibrate::turntable::distances(
                &fine,
                &c,
                truth["render"]["disc"]["radius_mm"].as_f64().unwrap(),
                truth["render"]["disc"]["thickness_mm"].as_f64().unwrap(),
            );
            let nu = fine.upper.len();
            let nl = fine.lower.len();
            let mean = |v: &[f64]| {
                let mut v = v.to_vec();
                v.sort_by(|a, b| a.total_cmp(b));
                v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
            };
            eprintln!(
                "truth camera {c:?}; first upper {:?} d {:.2}; first lower {:?} d {:.2}",
                fine.upper.first(),
                d.first().copied().unwrap_or(f64::NAN),
                fine.lower.first(),
                d.get(nu).copied().unwrap_or(f64::NAN)
            );
            eprintln!(
                "at the truth: upper {:.2} lower {:.2} side {:.2} px (median distance)",
                mean(&d[..nu]),
                mean(&d[nu..nu + nl]),
                mean(&d[nu + nl..])
            );
            if let Ok(dir) = std::env::var("DUMP") {
                std::fs::write(format!("{dir}/fine.json"), serde_json::to_string(&fine).unwrap()).unwrap();
            }
        }
        let fit = recon::calibrate::turntable::fit(
            &fine,
            &cam,
            scale,
            settings.turntable_thickness_mm,
            settings.k1.is_none(),
        );
        eprintln!(
            "disc fit (photo edges: {} upper {} lower {} side): {fit:?}",
            fine.upper.len(),
            fine.lower.len(),
            fine.side.len()
        );
        if let Ok(dir) = std::env::var("DUMP") {
            let bimg: Vec<u8> = model.rgb.iter().map(|v| v.round().clamp(0.0, 255.0) as u8).collect();
            image::save_buffer(
                format!("{dir}/rs-B.png"),
                &bimg,
                model.meta.width as u32,
                model.meta.height as u32,
                image::ExtendedColorType::Rgb8,
            )
            .unwrap();
            let json = serde_json::to_string(&edges).unwrap();
            std::fs::write(format!("{dir}/edges.json"), json).unwrap();
        }
    }
    // SILS_FROM=dir: the silhouettes of the same set rendered on black (grey
    // segmentation), the calibration from this set: splits segmentation
    // errors from calibration errors.
    let sils: Vec<_> = if let Ok(black) = std::env::var("SILS_FROM") {
        files
            .iter()
            .map(|f| {
                let b = std::fs::read(format!("{black}/{f}")).expect("black photo");
                prepare(&b, f, &plan, ThresholdMode::Auto).expect("prepare").silhouette.expect("silhouette")
            })
            .collect()
    } else if model.meta.dark {
        first.into_iter().map(|p| p.silhouette.expect("silhouette")).collect()
    } else {
        bytes
            .iter()
            .zip(&files)
            .enumerate()
            .map(|(k, (b, n))| {
                prepare_on(b, n, &plan, &model, k, None).expect("prepare").silhouette.expect("silhouette")
            })
            .collect()
    };
    eprintln!(
        "segmented {:.1} s; view 0 threshold {} low {:?}",
        t.elapsed().as_secs_f64(),
        sils[0].threshold,
        sils[0].low_threshold
    );
    if std::env::var("SLACK").is_ok() {
        for (k, s) in sils.iter().enumerate() {
            let mut runs = Vec::new();
            for side in 0..2 {
                let mut r = 0;
                while r < s.slack_px.len() / 2 {
                    if s.slack_px[2 * r + side] == 0 {
                        r += 1;
                        continue;
                    }
                    let a = r;
                    let mut m = 0;
                    while r < s.slack_px.len() / 2 && s.slack_px[2 * r + side] != 0 {
                        m = m.max(s.slack_px[2 * r + side]);
                        r += 1;
                    }
                    runs.push(format!("{}{}-{}:{}", if side == 0 { 'L' } else { 'R' }, s.y0 + a, s.y0 + r - 1, m));
                }
            }
            eprintln!("slack view {k:2}: {}", runs.join(" "));
        }
    }
    if let Ok(out) = std::env::var("DUMP") {
        let views: Vec<usize> = std::env::var("DUMP_VIEWS")
            .map(|v| v.split(',').filter_map(|k| k.parse().ok()).collect())
            .unwrap_or(vec![0, 9]);
        for k in views {
            let s = &sils[k];
            let mut sd = vec![0u8; s.width * s.height];
            for r in 0..s.h {
                for c in 0..s.w {
                    sd[(s.y0 + r) * s.width + s.x0 + c] = (128.0 + 16.0 * s.sdf[r * s.w + c]).clamp(1.0, 255.0) as u8;
                }
            }
            image::save_buffer(
                format!("{out}/sdf{k}.png"),
                &sd,
                s.width as u32,
                s.height as u32,
                image::ExtendedColorType::L8,
            )
            .unwrap();
            if let Some(c) = &s.carve {
                let mut cd = vec![0u8; s.width * s.height];
                for r in 0..s.h {
                    for col in 0..s.w {
                        cd[(s.y0 + r) * s.width + s.x0 + col] =
                            (128.0 + 16.0 * c[r * s.w + col]).clamp(1.0, 255.0) as u8;
                    }
                }
                image::save_buffer(
                    format!("{out}/carve{k}.png"),
                    &cd,
                    s.width as u32,
                    s.height as u32,
                    image::ExtendedColorType::L8,
                )
                .unwrap();
            }
            let m = s.full_mask();
            let img: Vec<u8> = m.data.iter().map(|v| v * 255).collect();
            image::save_buffer(
                format!("{out}/mask{k}.png"),
                &img,
                m.width as u32,
                m.height as u32,
                image::ExtendedColorType::L8,
            )
            .unwrap();
            if !model.meta.dark {
                let p = prepare_on(&bytes[k], &files[k], &plan, &model, k, None).unwrap();
                image::save_buffer(
                    format!("{out}/diff{k}.png"),
                    &p.grey.data,
                    p.grey.width as u32,
                    p.grey.height as u32,
                    image::ExtendedColorType::L8,
                )
                .unwrap();
            }
        }
    }
    // SILS_CMP=dir: each silhouette against the same view rendered on black.
    if let Ok(black) = std::env::var("SILS_CMP") {
        for (k, f) in files.iter().enumerate() {
            let b = std::fs::read(format!("{black}/{f}")).expect("black photo");
            let r = prepare(&b, f, &plan, ThresholdMode::Auto).expect("prepare").silhouette.expect("silhouette");
            let s = &sils[k];
            let (top, bot) = r.row_range();
            let (stop, sbot) = s.row_range();
            let mut bad = Vec::new();
            for y in top.min(stop)..=bot.max(sbot) {
                match (s.row_extent(y), r.row_extent(y)) {
                    (Some(p), Some(q)) => {
                        let (dl, dr) = (q.0 - p.0, p.1 - q.1);
                        if dl.abs() > 3.0 || dr.abs() > 3.0 {
                            bad.push(format!("{y}:{dl:+.0}/{dr:+.0}"));
                        }
                    }
                    (None, Some(_)) => bad.push(format!("{y}:missing")),
                    (Some(_), None) => bad.push(format!("{y}:extra")),
                    _ => {}
                }
            }
            let n = bad.len();
            bad.truncate(12);
            eprintln!("view {k:2}: rows {top}-{bot} (clinic {stop}-{sbot}); {n} rows off >3 px: {}", bad.join(" "));
        }
    }
    let mut tc: Vec<f32> = sils.iter().filter_map(|s| s.top_contrast).collect();
    tc.sort_by(|a, b| a.total_cmp(b));
    eprintln!("top contrast: min {:?} median {:?} of {}", tc.first(), tc.get(tc.len() / 2), tc.len());
    let out = pipeline::reconstruct_with(&sils, &info, &plan, &settings, &scene, &|| 0.0).expect("reconstruct");
    let r = &out.report;
    if let Ok(path) = std::env::var("OUTLINES") {
        std::fs::write(path, serde_json::to_string(&out.outlines).unwrap()).unwrap();
    }
    let pct = |a: f64, b: f64| 100.0 * (a / b - 1.0);
    println!(
        "volume {:+.2}%  height {:+.2}%",
        pct(r.volume_ml, truth["volume_ml"].as_f64().unwrap()),
        pct(r.height_mm, truth["height_mm"].as_f64().unwrap())
    );
    let tip = truth["height_mm"].as_f64().unwrap() - 10.0;
    for l in truth["levels"].as_array().unwrap() {
        let y = l["height_mm"].as_f64().unwrap();
        if y > tip {
            continue;
        }
        match r.measurements.levels.iter().find(|m| (m.height_mm - y).abs() < 1e-6) {
            Some(m) => println!(
                "  {y:5.0} mm: circ {:+.2}%  area {:+.2}%",
                pct(m.circumference_mm, l["circumference_mm"].as_f64().unwrap()),
                pct(m.area_mm2, l["area_mm2"].as_f64().unwrap())
            ),
            None => println!("  {y:5.0} mm: not measured"),
        }
    }
    let c = &r.camera;
    println!(
        "camera: pitch {:.2} ({}, true {}), roll {:.2}, height {:.1} (true {}), focal {:?} {} (true {}), k1 {}",
        c.pitch_deg,
        c.pitch_source,
        cal["pitch_deg"],
        c.roll_deg,
        c.camera_height_mm,
        cal["camera_height_mm"],
        c.focal_px,
        c.focal_source,
        cal["focal_px"],
        c.k1
    );
    println!(
        "turn: step {:.2} ({}), direction {} ({}); angles source {}",
        r.step_deg, r.step_source, r.direction, r.direction_source, r.view_angles_source
    );
    println!(
        "axis: column {:.2}, tilt {:.3} deg, offset {:.2} mm, residual {:.2} px; voxel {:.3} mm",
        r.axis.column, r.axis.tilt_deg, r.axis.offset_mm, r.axis.residual_px, r.voxel_mm
    );
    for w in &r.warnings {
        println!("warning: {w}");
    }
}
