//! A real limb: the OpenLimbTT mean skin closed into a standing solid. Skips
//! (with a note) when the shared data folder is absent.

use std::path::PathBuf;
use testkit::solid::{prepare_limb_report, PrepareOptions};
use testkit::truth::truth;
use testkit::{render_view, RenderSettings, Solid};

fn data(name: &str) -> Option<PathBuf> {
    // shared/ lies beside the repository (as in CI).
    let p =
        PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/data/openlimb/version-2025-04")).join(name);
    if p.exists() {
        Some(p)
    } else {
        eprintln!("note: {} not found; skipping the OpenLimb test", p.display());
        None
    }
}

#[test]
fn prepared_mean_limb_is_a_closed_standing_solid_of_plausible_size() {
    let Some(path) = data("Mean_Skin_Shape.stl") else { return };
    let bytes = std::fs::read(&path).unwrap();
    let mesh = recon::stl::read(&bytes, "Mean_Skin_Shape.stl").unwrap();
    let prep = prepare_limb_report(&mesh, 381.0, &PrepareOptions::default()).unwrap();
    assert_eq!(prep.cap_loops, 1, "one cap polygon for a tube");
    assert!(prep.rim_span_mm > 1.0, "the OpenLimb cut is oblique");
    let Solid::Mesh(m) = &prep.solid else { panic!("a mesh solid") };
    recon::mesh::check_closed(&m.mesh).unwrap();
    // Stands on y = 0, points up, cap centred on the axis.
    let ymin = m.mesh.positions.iter().map(|p| p[1]).fold(f32::INFINITY, f32::min);
    assert!(ymin.abs() < 1e-4, "lowest point {ymin}");
    let cap: Vec<_> = m.mesh.positions.iter().filter(|p| p[1] == 0.0).collect();
    assert!(cap.len() > 20);
    let t = truth(&prep.solid, &[5.0, 50.0, 100.0, 150.0]).unwrap();
    assert!((0.5..3.0).contains(&(t.volume_ml / 1000.0)), "volume {} ml", t.volume_ml);
    assert!((150.0..400.0).contains(&t.height_mm), "height {} mm", t.height_mm);
    assert_eq!(t.levels.len(), 4);
    for l in &t.levels {
        assert!(l.circumference_mm > 100.0 && l.circumference_mm < 600.0, "{l:?}");
        // Area below that of the circle with the same circumference.
        assert!(l.area_mm2 <= l.circumference_mm.powi(2) / (4.0 * std::f64::consts::PI) * 1.0001, "{l:?}");
        assert!(l.width_a_mm > 40.0 && l.width_b_mm > 40.0, "{l:?}");
    }
    // The cap section (just above y = 0) is centred on the axis.
    let s = recon::measure::section(&m.mesh, 0.5).unwrap();
    let n = s.outline.len() as f64;
    let cx = s.outline.iter().map(|p| p[0]).sum::<f64>() / n;
    let cz = s.outline.iter().map(|p| p[1]).sum::<f64>() / n;
    assert!(cx.abs() < 5.0 && cz.abs() < 5.0, "cap centre ({cx}, {cz})");
    // The volume is consistent with integrating the section areas.
    let h = t.height_mm;
    let n = 400;
    let dy = h / n as f64;
    let ys: Vec<f64> = (0..n).map(|k| (k as f64 + 0.5) * dy).collect();
    let st = truth(&prep.solid, &ys).unwrap();
    let integral: f64 = st.levels.iter().map(|l| l.area_mm2 * dy).sum();
    assert!((integral - t.volume_mm3).abs() / t.volume_mm3 < 0.01, "{integral} vs {}", t.volume_mm3);

    // A small render shows the limb in the middle of a black background.
    let cam = recon::camera::Camera {
        width: 320,
        height: 240,
        projection: recon::camera::Projection::Pinhole { focal_px: 600.0, distance_mm: 750.0 },
        camera_height_mm: h / 2.0,
        axis_offset_mm: 0.0,
        axis_tilt_rad: 0.0,
        pitch_rad: 0.0,
        roll_rad: 0.0,
        k1: 0.0,
        k2: 0.0,
        principal: [320.0 / 2.0, 240.0 / 2.0],
    };
    let g = render_view(&prep.solid, &RenderSettings::new(cam), 0);
    assert_eq!(g.get(5, 5), 12);
    assert!(g.get(160, 120) > 100);
}

#[test]
fn full_size_mean_skin_matches_the_normalised_one_at_381_mm() {
    let (Some(a), Some(b)) = (data("Mean_Skin_Shape.stl"), data("Full Size Mean_Skin_Shape.stl")) else { return };
    let vol = |p: &PathBuf, scale: f64| {
        let mesh = recon::stl::read(&std::fs::read(p).unwrap(), "limb").unwrap();
        let s = testkit::solid::prepare_limb(&mesh, scale, &PrepareOptions::default()).unwrap();
        truth(&s, &[]).unwrap()
    };
    let (ta, tb) = (vol(&a, 381.0), vol(&b, 1.0));
    assert!((ta.volume_ml / tb.volume_ml - 1.0).abs() < 0.1, "{} vs {} ml", ta.volume_ml, tb.volume_ml);
    assert!((ta.height_mm / tb.height_mm - 1.0).abs() < 0.1, "{} vs {} mm", ta.height_mm, tb.height_mm);
}

/// Midpoint subdivision (each triangle into four), keeps the mesh closed.
fn subdivide(m: &recon::grid::Mesh) -> recon::grid::Mesh {
    let mut positions = m.positions.clone();
    let mut mid = std::collections::HashMap::new();
    let mut tris = Vec::with_capacity(m.triangles.len() * 4);
    for t in &m.triangles {
        let mut e = [0u32; 3];
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            e[k] = *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                let (p, q) = (positions[a as usize], positions[b as usize]);
                positions.push([(p[0] + q[0]) / 2.0, (p[1] + q[1]) / 2.0, (p[2] + q[2]) / 2.0]);
                (positions.len() - 1) as u32
            });
        }
        tris.push([t[0], e[0], e[2]]);
        tris.push([t[1], e[1], e[0]]);
        tris.push([t[2], e[2], e[1]]);
        tris.push([e[0], e[1], e[2]]);
    }
    recon::grid::Mesh { positions, triangles: tris }
}

/// Timing, not an oracle: `cargo test --release -p recon --test render_limb -- --ignored --nocapture`.
#[test]
#[ignore]
fn time_a_12_megapixel_photo_of_the_mean_limb() {
    let Some(path) = data("Mean_Skin_Shape.stl") else { return };
    let mesh = recon::stl::read(&std::fs::read(&path).unwrap(), "limb").unwrap();
    let Solid::Mesh(m) = testkit::solid::prepare_limb(&mesh, 381.0, &PrepareOptions::default()).unwrap() else {
        panic!()
    };
    let t = truth(&Solid::Mesh(m.clone()), &[]).unwrap();
    eprintln!("mean limb at 381 mm: height {:.2} mm, volume {:.2} ml", t.height_mm, t.volume_ml);
    let mut meshes = vec![m.mesh.clone()];
    meshes.push(subdivide(&meshes[0]));
    meshes.push(subdivide(&meshes[1]));
    for mm in meshes {
        let n = mm.triangles.len();
        let t0 = std::time::Instant::now();
        let solid = Solid::Mesh(testkit::MeshSolid::new(mm));
        let build = t0.elapsed().as_secs_f64();
        // 0.2 mm/px at the axis: the limb fills the frame height.
        let cam = recon::camera::Camera {
            width: 4000,
            height: 3000,
            projection: recon::camera::Projection::Pinhole { focal_px: 750.0 / 0.1, distance_mm: 750.0 },
            camera_height_mm: t.height_mm / 2.0,
            axis_offset_mm: 0.0,
            axis_tilt_rad: 0.0,
            pitch_rad: 0.0,
            roll_rad: 0.0,
            k1: 0.0,
            k2: 0.0,
            principal: [4000.0 / 2.0, 3000.0 / 2.0],
        };
        for ss in [1usize, 4] {
            {
                let threads = 2usize;
                let mut s = RenderSettings::new(cam);
                s.supersample = ss;
                s.threads = threads;
                s.noise_sigma = 3.0;
                let c0 = cpu_seconds();
                let t1 = std::time::Instant::now();
                let f = testkit::render_view_f32(&solid, &s, 1);
                let trace = t1.elapsed().as_secs_f64();
                let cpu_trace = cpu_seconds() - c0;
                drop(f);
                let t1 = std::time::Instant::now();
                let g = render_view(&solid, &s, 1);
                let secs = t1.elapsed().as_secs_f64();
                eprint!("(trace {trace:.3} s wall, {cpu_trace:.2} s CPU) ");
                let lit = g.data.iter().filter(|&&v| v > 20).count();
                eprintln!("{n} triangles (BVH {build:.3} s), supersample {ss}, {threads} threads: {secs:.3} s per 12 MP photo, {:.1}% of pixels on the limb", 100.0 * lit as f64 / g.data.len() as f64);
            }
        }
    }
}

/// CPU seconds used by this process so far (Linux; 0 elsewhere).
fn cpu_seconds() -> f64 {
    let Ok(stat) = std::fs::read_to_string("/proc/self/stat") else { return 0.0 };
    let Some(rest) = stat.rsplit(')').next() else { return 0.0 };
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks = |i: usize| f.get(i).and_then(|v| v.parse::<f64>().ok()).unwrap_or(0.0);
    (ticks(11) + ticks(12)) / 100.0
}

#[test]
fn virtual_patients_with_tip_defects_are_repaired_and_closed() {
    for name in ["102m.stl", "102p.stl", "1m20.stl", "1p20.stl"] {
        let Some(path) = data(name) else { return };
        let mesh = recon::stl::read(&std::fs::read(&path).unwrap(), name).unwrap();
        let prep = prepare_limb_report(&mesh, 381.0, &PrepareOptions::default()).unwrap();
        let Solid::Mesh(m) = &prep.solid else { panic!() };
        recon::mesh::check_closed(&m.mesh).unwrap_or_else(|e| panic!("{name}: {e}"));
        let t = truth(&prep.solid, &[]).unwrap();
        assert!((0.5..4.0).contains(&(t.volume_ml / 1000.0)), "{name}: {} ml", t.volume_ml);
        assert!((150.0..400.0).contains(&t.height_mm), "{name}: {} mm", t.height_mm);
        let ymin = m.mesh.positions.iter().map(|p| p[1]).fold(f32::INFINITY, f32::min);
        assert!(ymin.abs() < 1e-4, "{name}: lowest point {ymin}");
        eprintln!(
            "{name}: {:.1} ml, {:.1} mm, welded {}, reoriented {}, holes filled {}",
            t.volume_ml, t.height_mm, prep.welded_vertices, prep.reoriented_triangles, prep.filled_holes
        );
    }
}

#[test]
fn orthographic_silhouette_widths_of_the_limb_equal_the_truth_widths() {
    // With a level orthographic camera the image row at height y is the
    // section at y seen edge-on: its silhouette width is width_a in view 0
    // and width_b a quarter turn later (ccw).
    let Some(path) = data("Mean_Skin_Shape.stl") else { return };
    let mesh = recon::stl::read(&std::fs::read(&path).unwrap(), "limb").unwrap();
    let solid = testkit::solid::prepare_limb(&mesh, 381.0, &PrepareOptions::default()).unwrap();
    let (w, h, mpp) = (400usize, 600usize, 0.5);
    let cam = recon::camera::Camera {
        width: w,
        height: h,
        projection: recon::camera::Projection::Orthographic { mm_per_px: mpp },
        camera_height_mm: 130.0,
        axis_offset_mm: 0.0,
        axis_tilt_rad: 0.0,
        pitch_rad: 0.0,
        roll_rad: 0.0,
        k1: 0.0,
        k2: 0.0,
        principal: [w as f64 / 2.0, h as f64 / 2.0],
    };
    let mut s = RenderSettings::new(cam);
    s.views = 4;
    s.ambient = 1.0;
    s.supersample = 4;
    let fg = 255.0 * s.albedo;
    for (view, which) in [(0usize, 'a'), (1, 'b')] {
        let img = testkit::render_view_f32(&solid, &s, view);
        for j in [180usize, 300, 420] {
            let y = cam.camera_height_mm - (j as f64 + 0.5 - cam.cy()) * mpp;
            let t = truth(&solid, &[y]).unwrap();
            let l = t.levels[0];
            let expect = if which == 'a' { l.width_a_mm } else { l.width_b_mm };
            let px: f64 =
                img[j * w..(j + 1) * w].iter().map(|&g| (g as f64 - s.background) / (fg - s.background)).sum();
            let got = px * mpp;
            assert!(
                (got - expect).abs() < 0.25,
                "view {view}, y {y:.1}: silhouette {got:.3} mm vs width_{which} {expect:.3} mm"
            );
        }
    }
}
