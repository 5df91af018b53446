//! Render speed of a 12 megapixel photo of the OpenLimbTT mean limb, at
//! three mesh resolutions and two supersampling levels, for `npm run bench`
//! (figures, not pass/fail).
//!
//!     cargo run --release -p testkit --example render_speed

use testkit::solid::PrepareOptions;
use testkit::truth::truth;
use testkit::{render_view, RenderSettings, Solid};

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

fn main() {
    let Some(path) = testkit::openlimb::mesh_file("Mean_Skin_Shape.stl") else {
        eprintln!("render_speed: the OpenLimbTT mean limb is needed");
        std::process::exit(1);
    };
    let mesh = recon::stl::read(&std::fs::read(&path).unwrap(), "limb").unwrap();
    let Solid::Mesh(m) = testkit::solid::prepare_limb(&mesh, 381.0, &PrepareOptions::default()).unwrap() else {
        unreachable!("prepare_limb makes a mesh solid")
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
        let cam = recon::camera::Camera::new(
            4000,
            3000,
            recon::camera::Projection::Pinhole { focal_px: 750.0 / 0.1, distance_mm: 750.0 },
            t.height_mm / 2.0,
        );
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
