//! STL read/write: round trip, ASCII, and plain errors on bad files.

use recon::grid::Mesh;
use recon::mesh::{check_closed, largest_component};
use recon::stl;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// A closed, outward unit-ish cube (12 triangles), optionally offset.
fn cube(s: f32, o: f32) -> Mesh {
    let mut positions = Vec::new();
    for i in 0..8 {
        positions.push([o + s * (i & 1) as f32, o + s * ((i >> 1) & 1) as f32, o + s * ((i >> 2) & 1) as f32]);
    }
    // Quads counter-clockwise seen from outside.
    let quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
    let mut triangles = Vec::new();
    for q in quads {
        triangles.push([q[0], q[1], q[2]]);
        triangles.push([q[0], q[2], q[3]]);
    }
    Mesh { positions, triangles }
}

#[test]
fn cube_fixture_is_closed_and_outward() {
    let m = cube(10.0, 0.0);
    check_closed(&m).unwrap();
    assert!((recon::measure::volume_mm3(&m) - 1000.0).abs() < 1e-9);
}

#[test]
fn binary_round_trip_keeps_triangles_and_closedness() {
    let m = cube(10.0, -5.0);
    // A header starting with "solid" must still be read as binary.
    let bytes = stl::write_binary(&m, "solid tomolimb test");
    assert_eq!(bytes.len(), 84 + 50 * 12);
    let r = stl::read(&bytes, "cube.stl").unwrap();
    assert_eq!(r.triangles.len(), 12);
    assert_eq!(r.positions.len(), 8, "identical vertices are welded");
    check_closed(&r).unwrap();
    for (t, u) in m.triangles.iter().zip(&r.triangles) {
        for k in 0..3 {
            assert_eq!(m.positions[t[k] as usize], r.positions[u[k] as usize]);
        }
    }
    // Stored normals are unit and outward: the first facet of the cube faces -z.
    let n: Vec<f32> = (0..3).map(|c| f32::from_le_bytes(bytes[84 + 4 * c..88 + 4 * c].try_into().unwrap())).collect();
    assert_eq!(n, vec![0.0, 0.0, -1.0]);
}

#[test]
fn binary_file_whose_header_says_solid_is_binary() {
    let mut bytes = stl::write_binary(&cube(1.0, 0.0), "");
    bytes[..6].copy_from_slice(b"solid ");
    assert_eq!(stl::read(&bytes, "x.stl").unwrap().triangles.len(), 12);
}

#[test]
fn ascii_parse() {
    let text = "solid t\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n      vertex 0 1 0\n    endloop\n  endfacet\n  facet normal 0 0 1\n    outer loop\n      vertex 1 0 0\n      vertex 1 1 0\n      vertex 0 1 0\n    endloop\n  endfacet\nendsolid t\n";
    let m = stl::read(text.as_bytes(), "a.stl").unwrap();
    assert_eq!(m.triangles.len(), 2);
    assert_eq!(m.positions.len(), 4);
    assert!(check_closed(&m).is_err(), "a square sheet has boundary edges");
}

#[test]
fn bad_files_give_plain_errors() {
    let good = stl::write_binary(&cube(1.0, 0.0), "x");
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("trunc.stl", good[..good.len() - 7].to_vec(), "truncated"),
        ("garbage.stl", (0..1000u32).map(|i| (i * 7919 % 251) as u8).collect(), "is not an STL file"),
        ("short.stl", b"hello".to_vec(), "is not an STL file"),
        ("empty.stl", Vec::new(), "is not an STL file"),
        ("zero.stl", stl::write_binary(&Mesh::default(), "x"), "zero triangles"),
        ("ascii0.stl", b"solid x\nendsolid x\n".to_vec(), "zero triangles"),
        ("bad.stl", b"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zz\n".to_vec(), "line 4"),
        (
            "two.stl",
            b"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n".to_vec(),
            "2 vertices",
        ),
    ];
    for (name, bytes, want) in cases {
        let e = stl::read(&bytes, name).expect_err(name).to_string();
        assert!(e.starts_with(name) && e.contains(want), "{name}: {e}");
    }
    let mut nan = good.clone();
    nan[84 + 12..84 + 16].copy_from_slice(&f32::NAN.to_le_bytes());
    let e = stl::read(&nan, "nan.stl").unwrap_err().to_string();
    assert!(e.contains("nan.stl") && e.contains("NaN"), "{e}");
}

#[test]
fn largest_component_picks_the_part_with_most_triangles() {
    let mut m = cube(10.0, 0.0);
    for (off, extra) in [(20.0, true), (40.0, false)] {
        let b = cube(1.0, off);
        let base = m.positions.len() as u32;
        m.positions.extend(b.positions);
        m.triangles.extend(b.triangles.iter().map(|t| t.map(|v| v + base)));
        if extra {
            m.triangles.push([base, base + 1, base + 2]); // 13 triangles beat 12
        }
    }
    let l = largest_component(&m);
    assert_eq!((l.triangles.len(), l.positions.len()), (13, 8));
    assert!(l.positions.iter().all(|p| p[0] >= 20.0 && p[0] <= 21.0));
}
