//! A real limb: the OpenLimbTT mean skin closed into a standing solid. Skips
//! (with a note) when the shared data folder is absent, fails under CI=true
//! (`testkit::openlimb`).

use std::path::PathBuf;
use testkit::solid::{prepare_limb_report, PrepareOptions};
use testkit::truth::truth;
use testkit::{render_view, RenderSettings, Solid};

fn data(name: &str) -> Option<PathBuf> {
    testkit::openlimb::mesh_file(name)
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
    let cam = recon::camera::Camera::new(
        320,
        240,
        recon::camera::Projection::Pinhole { focal_px: 600.0, distance_mm: 750.0 },
        h / 2.0,
    );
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
    let cam = recon::camera::Camera::new(w, h, recon::camera::Projection::Orthographic { mm_per_px: mpp }, 130.0);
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

#[test]
fn openlimb_mean_skin_loads_as_an_open_mesh() {
    // recon's STL reader and connectivity checks on a real scan's file.
    let Some(path) = data("Mean_Skin_Shape.stl") else { return };
    let all = recon::stl::read(&std::fs::read(&path).unwrap(), "Mean_Skin_Shape.stl").unwrap();
    let skin = recon::mesh::largest_component(&all);
    println!(
        "OpenLimb mean skin: {} of {} triangles, {} vertices",
        skin.triangles.len(),
        all.triangles.len(),
        skin.positions.len()
    );
    assert!(skin.triangles.len() > 1000);
    assert!(skin.positions.iter().all(|p| p.iter().all(|x| x.is_finite())));
    let e = recon::mesh::check_closed(&skin).expect_err("the proximal end is open");
    assert!(e.contains("boundary edges"), "{e}");
    // Sections work on the open mesh too (mid-height of its y range).
    let (lo, hi) = skin.positions.iter().fold((f32::MAX, f32::MIN), |(l, h), p| (l.min(p[1]), h.max(p[1])));
    let s = recon::measure::section(&skin, (lo as f64 + hi as f64) / 2.0).expect("a mid-height section");
    println!("  mid section: circumference {:.3}, area {:.3} (normalised units)", s.circumference_mm, s.area_mm2);
    assert!(s.circumference_mm > 0.0 && s.area_mm2 > 0.0);
}
