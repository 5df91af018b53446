//! The AOP reader on files made elsewhere (shared/data/ampscan): a CAD/CAM
//! system's file with old-Mac line endings and landmarks, and two written
//! by ampscan from STL scans, whose slices must agree with the scans' own
//! sections. The data is looked for in `$TOMOLIMB_SHARED`, in `shared/`
//! beside the repository (as CI lays it out) and in `/work/shared` (which a
//! worktree elsewhere also sees); missing, it is a skip with a note, and a
//! failure under CI=true. Native only: the scans are 1.5 MB of third-party
//! data outside the repository, which WebAssembly has no files to read from
//! (the reader's own tests in src/aop run there).
#![cfg(not(target_arch = "wasm32"))]

use recon::aop;
use recon::grid::Mesh;
use recon::measure::{self, polygon};
use recon::settings::Side;
use std::path::PathBuf;

fn data(name: &str) -> Option<Vec<u8>> {
    let mut dirs: Vec<PathBuf> = std::env::var_os("TOMOLIMB_SHARED").map(PathBuf::from).into_iter().collect();
    // CARGO_MANIFEST_DIR is wasm-core/recon: the repository root is two up.
    dirs.push(PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared")));
    dirs.push(PathBuf::from("/work/shared"));
    let paths: Vec<PathBuf> = dirs.iter().map(|d| d.join("data/ampscan").join(name)).collect();
    if let Some(b) = paths.iter().find_map(|p| std::fs::read(p).ok()) {
        return Some(b);
    }
    let looked: Vec<String> = paths.iter().map(|p| p.display().to_string()).collect();
    if std::env::var("CI").is_ok_and(|v| v == "true") {
        panic!("{name} not found (looked in {}); CI must run the AOP sample tests", looked.join(", "));
    }
    eprintln!(
        "note: {name} not found (looked in {}); skipping (set TOMOLIMB_SHARED to the shared folder)",
        looked.join(", ")
    );
    None
}

#[test]
fn the_three_sample_files_read_with_their_counts_and_sides() {
    for (name, spokes, slices, side, landmarks) in [
        ("Example.AOP", 72, 68, Side::Right, 3),
        ("stl_file.aop", 72, 100, Side::None, 0),
        ("stl_file_2.aop", 72, 100, Side::None, 0),
    ] {
        let Some(bytes) = data(name) else { return };
        let a = aop::read(&bytes, name).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!((a.spokes(), a.slices(), a.side, a.landmarks.len()), (spokes, slices, side, landmarks), "{name}");
        assert_eq!(a.slice_heights_mm[0], 0.0, "{name}");
        let mesh = aop::to_mesh(&a);
        recon::mesh::check_closed(&mesh).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(measure::volume_mm3(&mesh) > 0.0);
        eprintln!(
            "{name}: {spokes} spokes, {slices} slices over {:.1} mm, side {side:?}, {landmarks} landmarks, {:.1} ml",
            a.slice_heights_mm[slices - 1],
            measure::volume_mm3(&mesh) / 1000.0
        );
    }
    let Some(bytes) = data("Example.AOP") else { return };
    let a = aop::read(&bytes, "Example.AOP").unwrap();
    let names: Vec<(&str, usize)> = a.landmarks.iter().map(|l| (l.name.as_str(), l.points.len())).collect();
    assert_eq!(names, [("TIB", 2), ("MPT", 1), ("TE", 1)]);
    assert_eq!(a.slice_heights_mm[1], 3.0);
    assert_eq!(a.comments, ["AAOP1", "Example AOP File"]);
}

/// The scan with z up turned into tomolimb's frame (y up), its lowest point
/// at y = 0.
fn y_up(m: &Mesh) -> Mesh {
    let zmin = m.positions.iter().map(|p| p[2]).fold(f32::INFINITY, f32::min);
    Mesh { positions: m.positions.iter().map(|p| [p[0], p[2] - zmin, -p[1]]).collect(), triangles: m.triangles.clone() }
}

/// ampscan's files count their heights from the writer's first section,
/// not from the scan's lowest point: writers derived from ampscan's
/// `save_aop` look for the lowest height that gives a section by stepping
/// up from the lowest z, and write every height relative to that start
/// (the "the writer trims the ends"). Both files here start one
/// slice spacing (2.57 mm) up: slice k holds the scan's section at the
/// height of slice k + 1 above the lowest z. Found by trying offsets: at one
/// spacing every slice agrees within 1%; at the heights as written, the
/// slices near 10% are up to 2.5% long in perimeter and 6% in area, where
/// the limb tapers fast (printed below for the record).
#[test]
fn ampscans_slices_agree_with_the_scans_sections() {
    for (aop_name, stl_name) in [("stl_file.aop", "stl_file.stl"), ("stl_file_2.aop", "stl_file_2.stl")] {
        let (Some(a), Some(s)) = (data(aop_name), data(stl_name)) else { return };
        let a = aop::read(&a, aop_name).unwrap();
        let scan = y_up(&recon::stl::read(&s, stl_name).unwrap());
        let length = a.slice_heights_mm[a.slices() - 1];
        let (mut worst_p, mut worst_a, mut n) = (0.0f64, 0.0f64, 0);
        for k in 0..a.slices() - 1 {
            let h = a.slice_heights_mm[k + 1];
            if h < 0.1 * length || h > 0.9 * length {
                continue;
            }
            let outline = a.slice_outline(k);
            let cut = measure::section(&scan, h).unwrap_or_else(|| panic!("{stl_name} has no section at {h} mm"));
            let dp = polygon::perimeter(&outline) / cut.circumference_mm - 1.0;
            let da = polygon::signed_area(&outline) / cut.area_mm2 - 1.0;
            worst_p = worst_p.max(dp.abs());
            worst_a = worst_a.max(da.abs());
            n += 1;
            assert!(dp.abs() < 0.02, "{aop_name} slice {k} at {h:.1} mm: perimeter {:+.2}%", 100.0 * dp);
            assert!(da.abs() < 0.03, "{aop_name} slice {k} at {h:.1} mm: area {:+.2}%", 100.0 * da);
        }
        assert!(n >= 70, "{n} slices compared");
        // For the record: the same comparison at the heights as written.
        let (mut same_p, mut same_a) = (0.0f64, 0.0f64);
        for k in 0..a.slices() {
            let h = a.slice_heights_mm[k];
            if h < 0.1 * length || h > 0.9 * length {
                continue;
            }
            let outline = a.slice_outline(k);
            if let Some(cut) = measure::section(&scan, h) {
                same_p = same_p.max((polygon::perimeter(&outline) / cut.circumference_mm - 1.0).abs());
                same_a = same_a.max((polygon::signed_area(&outline) / cut.area_mm2 - 1.0).abs());
            }
        }
        eprintln!(
            "{aop_name}: at the heights as written, perimeters within {:.2}%, areas within {:.2}%",
            100.0 * same_p,
            100.0 * same_a
        );
        eprintln!(
            "{aop_name} against {stl_name}: {n} slices from 10% to 90% of {length:.1} mm, each a slice up, perimeters within {:.2}%, areas within {:.2}%",
            100.0 * worst_p,
            100.0 * worst_a
        );
    }
}
