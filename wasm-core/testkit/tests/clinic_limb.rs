//! The clinic's numbers on a rendered limb: the OpenLimbTT mean skin,
//! standing on its proximal cut (distal end up, as the sample stands),
//! photographed by exact ray casting (36 views, a level pinhole camera at
//! 750 mm, about 0.5 mm per pixel at the axis) and reconstructed with a
//! reference level. Against the exact solid: the tape circumference (the
//! convex hull's perimeter) at every level, the length from the reference
//! to the distal end, the volume below the reference, and our AOP export
//! read back over the length it covers. Skips (with a note) when the shared
//! data folder is absent, fails under CI=true (`testkit::openlimb`).

use recon::aop::{self, ExportOptions};
use recon::camera::{Camera, Direction, Projection};
use recon::decode::DecodePlan;
use recon::measure;
use recon::pipeline;
use recon::settings::{DistalEnd, RawSettings, Settings, Side};
use testkit::fixtures;
use testkit::solid::{prepare_limb, PrepareOptions};
use testkit::{RenderSettings, Solid};

const W: usize = 400;
const H: usize = 560;
const F: f64 = 1500.0; // 750 mm / 1500 px = 0.5 mm per px at the axis
const D: f64 = 750.0;
/// The reference level (the MPT), mm above the turntable: near the
/// proximal cut, which the model stands on.
const REFERENCE: f64 = 30.0;

fn pct(got: f64, want: f64) -> f64 {
    100.0 * (got - want) / want
}

#[test]
fn tape_length_and_volumes_from_the_reference_and_the_aop_round_trip_on_a_rendered_limb() {
    let Some(path) = testkit::openlimb::mesh_file("Mean_Skin_Shape.stl") else { return };
    let mesh = recon::stl::read(&std::fs::read(&path).unwrap(), "Mean_Skin_Shape.stl").unwrap();
    let solid = prepare_limb(&mesh, 381.0, &PrepareOptions::default()).unwrap();
    let Solid::Mesh(m) = &solid else { panic!("a mesh solid") };
    let exact = &m.mesh;
    let height = measure::height_mm(exact, 0.0);
    let volume = measure::volume_mm3(exact);
    assert!(height < 0.5 * H as f64 - 10.0, "the limb ({height:.0} mm) must fit the photos");

    let cam_h = height / 2.0;
    let cam = Camera::new(W, H, Projection::Pinhole { focal_px: F, distance_mm: D }, cam_h);
    let mut rs = RenderSettings::new(cam);
    rs.views = 36;
    rs.direction = Direction::Ccw;
    let sils: Vec<_> = fixtures::silhouettes(&solid, &rs);
    let info = fixtures::png_info(W, H);
    let plan = DecodePlan { factor: 1, exact_width: None };
    let settings = Settings::from_raw(RawSettings {
        distance_mm: Some(D),
        camera_height_mm: Some(cam_h),
        focal_px: Some(F),
        direction: Some("ccw".into()),
        reference_mm: Some(REFERENCE),
        side: Some("left".into()),
        ..Default::default()
    })
    .expect("settings");
    let out = pipeline::reconstruct(&sils, &info, &plan, &settings, &|| 0.0).expect("reconstruct");
    let m = &out.report.measurements;

    // Which end is distal, from the shape alone; the length and the volume below the reference.
    assert_eq!((m.distal_end, m.distal_end_source), ("top", "from the shape"));
    let length = m.length_mm.unwrap();
    let e_len = pct(length, height - REFERENCE);
    let want_below = volume - measure::volume_below(exact, REFERENCE);
    let e_vol = pct(m.volume_below_reference_ml.unwrap() * 1000.0, want_below);
    eprintln!(
        "mean limb: height {height:.1} mm, MPT at {REFERENCE} mm: length {length:.1} mm ({e_len:+.2}%), volume below MPT {:.1} ml ({e_vol:+.2}%)",
        m.volume_below_reference_ml.unwrap()
    );
    assert!(e_len.abs() < 1.0 && e_vol.abs() < 1.0);
    assert!(m.levels.iter().filter(|l| l.percent_of_length.is_some()).count() == 9);

    // Every level below the tip's last 10 mm: the tape against the exact
    // solid's convex hull, and the outline against its outline.
    let (mut worst_tape, mut worst_outline, mut n) = (0.0f64, 0.0f64, 0);
    for l in m.levels.iter().filter(|l| l.height_mm <= height - 10.0) {
        let t = measure::section(exact, l.height_mm).expect("a section of the exact solid");
        let (et, eo) =
            (pct(l.tape_circumference_mm, t.tape_circumference_mm), pct(l.circumference_mm, t.circumference_mm));
        eprintln!(
            "  {:5.1} mm ({:5.1} below MPT): tape {:6.1} mm ({et:+.2}%), outline {:6.1} mm ({eo:+.2}%), exact tape - outline {:+.2} mm",
            l.height_mm,
            l.below_reference_mm.unwrap(),
            l.tape_circumference_mm,
            l.circumference_mm,
            t.tape_circumference_mm - t.circumference_mm
        );
        worst_tape = worst_tape.max(et.abs());
        worst_outline = worst_outline.max(eo.abs());
        n += 1;
    }
    eprintln!("  {n} levels: tape within {worst_tape:.2}%, outline within {worst_outline:.2}%");
    assert!(n >= 10);
    assert!(worst_tape < 1.0, "tape off by {worst_tape:.2}%");

    // The AOP of the model, read back: the exact solid's volume over the
    // length the file covers (between its first and last slice, in the
    // file's frame).
    let opts = ExportOptions {
        spokes: 72,
        slice_mm: 3.0,
        side: Side::Left,
        distal: DistalEnd::Top,
        reference: Some(("MPT".into(), REFERENCE)),
    };
    let ex = aop::from_mesh(&out.mesh, &opts).expect("an AOP of the model");
    let text = pipeline::aop_file(&out, &settings.measuring).expect("the file");
    assert_eq!(text, aop::write(&ex.aop));
    let back = aop::read(text.as_bytes(), "model.aop").unwrap();
    assert_eq!((back.spokes(), back.side), (72, Side::Left));
    let read_back = aop::to_mesh(&back);
    recon::mesh::check_closed(&read_back).unwrap();
    let local = ex.frame.transform(exact);
    let top = *back.slice_heights_mm.last().unwrap();
    let want = measure::volume_below(&local, top) - measure::volume_below(&local, 0.0);
    let got = measure::volume_mm3(&read_back);
    let e_aop = pct(got, want);
    eprintln!(
        "  AOP: {} slices over {top:.0} mm (axis {:.2} deg from vertical, {:.1} mm trimmed at the distal end, {:.1} at the proximal): {:.1} ml against the exact {:.1} ml ({e_aop:+.2}%)",
        back.slices(),
        ex.tilt_deg,
        ex.trimmed_distal_mm,
        ex.trimmed_proximal_mm,
        got / 1000.0,
        want / 1000.0
    );
    assert!(e_aop.abs() < 1.0, "AOP volume off by {e_aop:.2}%");
    // It covers the limb but for its ends.
    assert!(top > height - 15.0, "the AOP covers {top:.0} of {height:.0} mm");
}
