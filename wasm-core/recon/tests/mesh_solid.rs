//! Iso-surface meshing and measurements against analytic shapes: oracles
//! with tolerances. Signed-distance fields are positive inside.

use recon::grid::{Field, Mesh};
use recon::measure::{height_mm, section, volume_mm3};
use recon::mesh::{check_closed, mesh_solid, Smoothing};
use std::f64::consts::PI;

/// A field sampled on [lo, hi] with spacing h.
fn field(lo: [f64; 3], hi: [f64; 3], h: f64, f: impl Fn([f64; 3]) -> f64) -> Field {
    let n = |a: usize| ((hi[a] - lo[a]) / h).round() as usize + 1;
    let mut g = Field::new(n(0), n(1), n(2), lo, h, 0.0);
    for iz in 0..g.nz {
        for iy in 0..g.ny {
            for ix in 0..g.nx {
                let i = g.index(ix, iy, iz);
                g.data[i] = f(g.position(ix, iy, iz)) as f32;
            }
        }
    }
    g
}

fn rel(got: f64, want: f64) -> f64 {
    (got - want) / want
}

fn closed_outward(m: &Mesh) {
    check_closed(m).unwrap();
    assert!(volume_mm3(m) > 0.0);
}

const C: [f64; 3] = [0.3, 50.2, -0.4];
const R: f64 = 40.0;
fn sphere_sdf(p: [f64; 3]) -> f64 {
    R - ((p[0] - C[0]).powi(2) + (p[1] - C[1]).powi(2) + (p[2] - C[2]).powi(2)).sqrt()
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn sphere_volume_and_sections_on_1mm_and_2mm_grids() {
    for h in [1.0, 2.0] {
        let f = field([-45.0, 5.0, -45.0], [45.0, 95.0, 45.0], h, sphere_sdf);
        let m = mesh_solid(&f, -100.0, &Smoothing { iterations: 0 }).unwrap();
        closed_outward(&m);
        let ev = rel(volume_mm3(&m), 4.0 / 3.0 * PI * R.powi(3));
        println!(
            "sphere h={h}: {} triangles, {} vertices, volume error {:+.3}%",
            m.triangles.len(),
            m.positions.len(),
            100.0 * ev
        );
        assert!(ev.abs() < 0.005, "volume error {ev}");
        // Decimated (raw marching tetrahedra gives about 9 per mm^2 at 1 mm).
        let area = 4.0 * PI * R * R;
        assert!((m.triangles.len() as f64) < 3.0 * area / (h * h), "{} triangles", m.triangles.len());
        for dy in [-30.0, -15.0, 0.0, 10.0, 25.0, 35.0] {
            let r = (R * R - dy * dy).sqrt();
            let s = section(&m, C[1] + dy).unwrap();
            let (ec, ea) = (rel(s.circumference_mm, 2.0 * PI * r), rel(s.area_mm2, PI * r * r));
            println!("  dy={dy:+}: circumference {:+.3}%, area {:+.3}%", 100.0 * ec, 100.0 * ea);
            assert!(ec.abs() < 0.005 && ea.abs() < 0.01, "h={h} dy={dy}: {ec} {ea}");
        }
        assert!(section(&m, C[1] + R + 1.0).is_none() && section(&m, C[1] - R - 1.0).is_none());
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn capped_cylinder_is_flat_exact_in_height_and_volume() {
    let (r, top) = (30.0, 80.0);
    let cyl = |p: [f64; 3]| (r - (p[0] * p[0] + p[2] * p[2]).sqrt()).min(top - p[1]);
    // 1 mm grid with a node layer at y = 0; 2 mm grid with the base between layers.
    for (h, y0) in [(1.0, -5.0), (2.0, -5.0)] {
        let f = field([-34.0, y0, -34.0], [34.0, 91.0, 34.0], h, cyl);
        let m = mesh_solid(&f, 0.0, &Smoothing::default()).unwrap();
        closed_outward(&m);
        let ev = rel(volume_mm3(&m), PI * r * r * top);
        let on_base = m.positions.iter().filter(|p| p[1] == 0.0).count();
        assert!(on_base > 100);
        assert!(m.positions.iter().all(|p| p[1] >= 0.0), "nothing below the base plane");
        // Every downward-facing triangle is cap, exactly in the plane.
        for t in &m.triangles {
            let [a, b, c] = t.map(|i| m.positions[i as usize].map(|x| x as f64));
            let (u, v) = ([b[0] - a[0], b[1] - a[1], b[2] - a[2]], [c[0] - a[0], c[1] - a[1], c[2] - a[2]]);
            let n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            // (slivers have no reliable normal)
            if len > 0.02 * h * h && n[1] < -0.999 * len {
                assert!(a[1] == 0.0 && b[1] == 0.0 && c[1] == 0.0, "{a:?} {b:?} {c:?}");
            }
        }
        let ht = height_mm(&m, 0.0);
        println!("cylinder h={h}: {} triangles, volume error {:+.3}%, height {ht}", m.triangles.len(), 100.0 * ev);
        assert!(ev.abs() < 0.005);
        assert!((ht - top).abs() < 0.01);
        // Planes through vertices (the cap itself, a node layer) still chain.
        for level in [0.0, 40.0] {
            let s = section(&m, level).unwrap();
            assert!(rel(s.circumference_mm, 2.0 * PI * r).abs() < 0.005, "{level}: {}", s.circumference_mm);
            assert!(rel(s.area_mm2, PI * r * r).abs() < 0.01);
        }
    }
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn ellipsoid_widths() {
    let (a, b, c) = (50.0, 30.0, 40.0); // x, z, y semi-axes
    let cy = 45.0;
    // Not an exact distance, but a smooth field with the right zero set.
    let e = |p: [f64; 3]| 1.0 - ((p[0] / a).powi(2) + ((p[1] - cy) / c).powi(2) + (p[2] / b).powi(2)).sqrt();
    let f = field([-54.0, 0.0, -34.0], [54.0, 90.0, 34.0], 1.0, e);
    let m = mesh_solid(&f, 0.0, &Smoothing::default()).unwrap();
    closed_outward(&m);
    assert!(rel(volume_mm3(&m), 4.0 / 3.0 * PI * a * b * c).abs() < 0.005);
    let s = section(&m, cy + 0.5).unwrap();
    let k = (1.0 - (0.5f64 / c).powi(2)).sqrt();
    let (wa, wb) = (2.0 * a * k, 2.0 * b * k);
    let hh = ((a - b) / (a + b)).powi(2);
    let ramanujan = PI * (a + b) * k * (1.0 + 3.0 * hh / (10.0 + (4.0 - 3.0 * hh).sqrt()));
    println!(
        "ellipsoid widths {:.3}/{wa:.3}, {:.3}/{wb:.3}, circumference {:+.3}%",
        s.width_a_mm,
        s.width_b_mm,
        100.0 * rel(s.circumference_mm, ramanujan)
    );
    assert!(rel(s.width_a_mm, wa).abs() < 0.005 && rel(s.width_b_mm, wb).abs() < 0.005);
    assert!(rel(s.circumference_mm, ramanujan).abs() < 0.005);
    assert!(s.outline.iter().all(|p| p[0].abs() <= a + 0.01 && p[1].abs() <= b + 0.01));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn torus_section_has_a_hole() {
    let (big, small, cy) = (40.0, 12.0, 20.0);
    let t = |p: [f64; 3]| small - (((p[0] * p[0] + p[2] * p[2]).sqrt() - big).powi(2) + (p[1] - cy).powi(2)).sqrt();
    let f = field([-55.0, 5.0, -55.0], [55.0, 35.0, 55.0], 1.0, t);
    let m = mesh_solid(&f, 0.0, &Smoothing::default()).unwrap();
    closed_outward(&m);
    assert!(rel(volume_mm3(&m), 2.0 * PI * PI * big * small * small).abs() < 0.005);
    let s = section(&m, cy + 0.3).unwrap();
    let w = (small * small - 0.09f64).sqrt();
    let (ro, ri) = (big + w, big - w);
    println!(
        "torus: circumference {:+.3}%, area {:+.3}%",
        100.0 * rel(s.circumference_mm, 2.0 * PI * ro),
        100.0 * rel(s.area_mm2, PI * (ro * ro - ri * ri))
    );
    assert!(rel(s.circumference_mm, 2.0 * PI * ro).abs() < 0.005);
    assert!(rel(s.area_mm2, PI * (ro * ro - ri * ri)).abs() < 0.01);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn object_touching_the_grid_border_is_still_closed() {
    // Everything inside: the solid is the whole grid (plus a fraction of the pad).
    let f = field([-10.0, -3.0, -10.0], [10.0, 20.0, 10.0], 1.0, |p| 100.0 - p[0].abs());
    let m = mesh_solid(&f, 0.0, &Smoothing::default()).unwrap();
    closed_outward(&m);
    let v = volume_mm3(&m);
    assert!((8000.0..22.0 * 22.0 * 21.0).contains(&v), "{v}");
    // NaN and exact zeros are outside, and harmless.
    let mut g = field([-20.0, 0.0, -20.0], [20.0, 40.0, 20.0], 1.0, |p| {
        15.0 - (p[0].abs()).max(p[2].abs()).max((p[1] - 20.0).abs())
    });
    g.data[5] = f32::NAN;
    let m = mesh_solid(&g, 0.0, &Smoothing::default()).unwrap();
    closed_outward(&m);
    assert!(rel(volume_mm3(&m), 30f64.powi(3)).abs() < 0.005);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn empty_and_invalid_fields_are_errors() {
    let f = field([-5.0, 0.0, -5.0], [5.0, 10.0, 5.0], 1.0, |_| -1.0);
    assert!(mesh_solid(&f, 0.0, &Smoothing::default()).is_err());
    let g = field([-5.0, 0.0, -5.0], [5.0, 10.0, 5.0], 1.0, |_| 1.0);
    assert!(mesh_solid(&g, 50.0, &Smoothing::default()).is_err(), "base above the grid");
    let mut bad = g.clone();
    bad.data.pop();
    assert!(mesh_solid(&bad, 0.0, &Smoothing::default()).is_err());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn smoothing_keeps_volume_and_cap_and_improves_a_binary_sphere() {
    // A binary field puts every vertex at an edge midpoint: a voxel staircase.
    let f = field([-45.0, -1.0, -45.0], [45.0, 95.0, 45.0], 1.0, |p| sphere_sdf(p).signum());
    let raw = mesh_solid(&f, 20.0, &Smoothing { iterations: 0 }).unwrap();
    let sm = mesh_solid(&f, 20.0, &Smoothing { iterations: 10 }).unwrap();
    closed_outward(&sm);
    let dv = rel(volume_mm3(&sm), volume_mm3(&raw));
    assert!(dv.abs() < 0.001, "smoothing changed the volume by {dv}");
    assert!(sm.positions.iter().all(|p| p[1] == 20.0 || p[1] > 20.0009), "cap stays in its plane");
    for dy in [-15.0, 0.0, 20.0] {
        let r = (R * R - dy * dy).sqrt();
        let e0 = rel(section(&raw, C[1] + dy).unwrap().circumference_mm, 2.0 * PI * r);
        let e1 = rel(section(&sm, C[1] + dy).unwrap().circumference_mm, 2.0 * PI * r);
        println!("binary sphere dy={dy}: circumference error raw {:+.2}%, smoothed {:+.2}%", 100.0 * e0, 100.0 * e1);
        assert!(e1.abs() < 0.5 * e0.abs());
    }
    // On a good field, smoothing must not spoil accuracy.
    let g = field([-45.0, 5.0, -45.0], [45.0, 95.0, 45.0], 1.0, sphere_sdf);
    let m = mesh_solid(&g, -100.0, &Smoothing { iterations: 5 }).unwrap();
    assert!(rel(volume_mm3(&m), 4.0 / 3.0 * PI * R.powi(3)).abs() < 0.005);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn hollow_sphere_has_an_inner_wall_and_annular_sections() {
    let (ro, ri) = (40.0, 25.0);
    let shell = |p: [f64; 3]| {
        let d = ((p[0] - C[0]).powi(2) + (p[1] - C[1]).powi(2) + (p[2] - C[2]).powi(2)).sqrt();
        (ro - d).min(d - ri)
    };
    let f = field([-45.0, 5.0, -45.0], [45.0, 95.0, 45.0], 1.0, shell);
    let m = mesh_solid(&f, -100.0, &Smoothing::default()).unwrap();
    closed_outward(&m);
    assert!(rel(volume_mm3(&m), 4.0 / 3.0 * PI * (ro.powi(3) - ri.powi(3))).abs() < 0.005);
    for dy in [0.0, 15.0] {
        let (a, b) = (ro * ro - dy * dy, ri * ri - dy * dy);
        let s = section(&m, C[1] + dy).unwrap();
        assert!(rel(s.circumference_mm, 2.0 * PI * a.sqrt()).abs() < 0.005);
        assert!(rel(s.area_mm2, PI * (a - b)).abs() < 0.01, "dy={dy}: {}", s.area_mm2);
    }
    // A ball inside the cavity: its section is an island inside the hole.
    let nested = |p: [f64; 3]| {
        let d = ((p[0] - C[0]).powi(2) + (p[1] - C[1]).powi(2) + (p[2] - C[2]).powi(2)).sqrt();
        shell(p).max(10.0 - d)
    };
    let m = mesh_solid(&field([-45.0, 5.0, -45.0], [45.0, 95.0, 45.0], 1.0, nested), -100.0, &Smoothing::default())
        .unwrap();
    closed_outward(&m);
    let s = section(&m, C[1]).unwrap();
    assert!(rel(s.area_mm2, PI * (ro * ro - ri * ri + 100.0)).abs() < 0.01, "{}", s.area_mm2);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn smoothing_keeps_heights_within_a_tenth_of_a_voxel() {
    let (r, top) = (30.0, 80.0);
    let cyl = |p: [f64; 3]| (r - (p[0] * p[0] + p[2] * p[2]).sqrt()).min(top - p[1]);
    let f = field([-34.0, -5.0, -34.0], [34.0, 91.0, 34.0], 2.0, cyl);
    let g = field([-45.0, 5.0, -45.0], [45.0, 95.0, 45.0], 2.0, sphere_sdf);
    for it in [5, 20] {
        let m = mesh_solid(&f, 0.0, &Smoothing { iterations: it }).unwrap();
        let s = mesh_solid(&g, 0.0, &Smoothing { iterations: it }).unwrap();
        let (hc, hs) = (height_mm(&m, 0.0), height_mm(&s, 0.0));
        println!("smoothing {it}: cylinder height {hc:.3} (80), sphere top {hs:.3} ({:.3})", C[1] + R);
        // Taubin overshoots a little at the sharp rim of the flat top; a
        // rounded tip (the sphere, a limb) barely moves.
        assert!((hc - top).abs() < 0.1 * 2.0 && (hs - C[1] - R).abs() < 0.05 * 2.0);
    }
}
