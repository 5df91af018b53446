//! A pitched, rolled camera with lens distortion: silhouettes land where
//! the shared camera model (`recon::camera`) puts them, and the visibility
//! rasteriser still gives the answer of one ray per pixel.

use recon::camera::{Camera, Projection, ViewPose};
use testkit::fixtures;
use testkit::{render_view_f32, Cylinder, Light, MeshSolid, RenderSettings, Solid};

const W: usize = 320;
const H: usize = 240;

fn camera(height: f64, pitch_deg: f64, roll_deg: f64, k1: f64) -> Camera {
    Camera {
        pitch_rad: pitch_deg.to_radians(),
        roll_rad: roll_deg.to_radians(),
        k1,
        axis_offset_mm: 3.0,
        ..Camera::new(W, H, Projection::Pinhole { focal_px: 400.0, distance_mm: 750.0 }, height)
    }
}

/// Flat shading (ambient only), so coverage = (grey - bg) / (fg - bg).
fn flat(camera: Camera) -> RenderSettings {
    let mut s = RenderSettings::new(camera);
    s.ambient = 1.0;
    s.views = 8;
    s
}

fn coverage(solid: &Solid, s: &RenderSettings, view: usize) -> Vec<f64> {
    let fg = 255.0 * s.albedo;
    render_view_f32(solid, s, view).iter().map(|&g| (g as f64 - s.background) / (fg - s.background)).collect()
}

/// Left and right silhouette edges of row j from the coverage either side
/// of column `mid` (inside the solid in that row).
fn row_edges(cov: &[f64], j: usize, mid: usize) -> (f64, f64) {
    let row = &cov[j * W..(j + 1) * W];
    let left: f64 = row[..mid].iter().sum();
    let right: f64 = row[mid..].iter().sum();
    (mid as f64 - left, mid as f64 + right)
}

/// Where the two generators of the cylinder tangent to the view from the
/// lens cross image row v, by the camera's own forward model: each
/// generator's image (a curve under distortion) is walked by bisection on
/// its height.
fn predicted_edges(c: &Cylinder, cam: &Camera, pose: &ViewPose, v: f64) -> Option<(f64, f64)> {
    let (o, _) = cam.ray(cam.cx(), cam.cy(), pose);
    let (px, pz) = (o[0] - c.centre_xz[0], o[2] - c.centre_xz[1]);
    let d = (px * px + pz * pz).sqrt();
    let alpha = (c.radius / d).acos();
    let base = pz.atan2(px);
    let mut us = Vec::new();
    for a in [base + alpha, base - alpha] {
        let (x, z) = (c.centre_xz[0] + c.radius * a.cos(), c.centre_xz[1] + c.radius * a.sin());
        let at = |y: f64| cam.project([x, y, z], pose);
        let (mut lo, mut hi) = (0.0, c.height);
        // v decreases going up the generator.
        if !(at(lo).v >= v && at(hi).v <= v) {
            return None;
        }
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if at(mid).v > v {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        us.push(at(0.5 * (lo + hi)).u);
    }
    Some((us[0].min(us[1]), us[0].max(us[1])))
}

/// Worst silhouette edge error (px) over the rows between 15 % and 85 % of
/// the cylinder's height, and the number of rows.
fn worst_edge_error(cam: Camera, view: usize, centre_xz: [f64; 2]) -> (f64, usize, Vec<(f64, f64)>) {
    let s = flat(cam);
    let cyl = Cylinder { radius: 45.0, height: 220.0, centre_xz };
    let solid = Solid::Cylinder(cyl);
    let pose = s.pose(view);
    let cov = coverage(&solid, &s, view);
    let [cx, cz] = centre_xz;
    let top = cam.project([cx, 0.85 * cyl.height, cz], &pose).v.ceil() as usize;
    let bottom = cam.project([cx, 0.15 * cyl.height, cz], &pose).v.floor() as usize;
    let (mut worst, mut rows, mut edges) = (0.0f64, 0, Vec::new());
    for j in top..bottom {
        let Some((ul, ur)) = predicted_edges(&cyl, &cam, &pose, j as f64 + 0.5) else { continue };
        let (ml, mr) = row_edges(&cov, j, ((ul + ur) / 2.0) as usize);
        worst = worst.max((ml - ul).abs()).max((mr - ur).abs());
        rows += 1;
        edges.push((ul, ur));
    }
    (worst, rows, edges)
}

#[test]
fn a_pitched_camera_puts_the_base_near_edge_and_the_top_far_edge_where_the_camera_projects_them() {
    // Camera above the top, looking down 8 degrees: the outline's lowest
    // point is the near point of the base rim, its highest the far point of
    // the top rim, both in the column of the axis.
    let cam = Camera { axis_offset_mm: 0.0, ..camera(260.0, 8.0, 0.0, 0.0) };
    let s = flat(cam);
    let cyl = Cylinder::new(50.0, 200.0);
    let solid = Solid::Cylinder(cyl);
    let pose = s.pose(0);
    let cov = coverage(&solid, &s, 0);
    let near = cam.project([0.0, 0.0, cyl.radius], &pose);
    let far = cam.project([0.0, cyl.height, -cyl.radius], &pose);
    let level = Camera { pitch_rad: 0.0, ..cam };
    assert!((level.project([0.0, 0.0, cyl.radius], &pose).v - near.v).abs() > 30.0, "the pitch matters");
    let col = near.u as usize;
    let mid = cam.project([0.0, 100.0, 0.0], &pose).v as usize;
    let bottom = mid as f64 + (mid..H).map(|j| cov[j * W + col]).sum::<f64>();
    let top = mid as f64 - (0..mid).map(|j| cov[j * W + col]).sum::<f64>();
    assert!((bottom - near.v).abs() < 0.15, "base near edge at {bottom} px, the camera says {}", near.v);
    assert!((top - far.v).abs() < 0.15, "top far edge at {top} px, the camera says {}", far.v);
}

#[test]
fn silhouette_edges_of_a_pitched_and_rolled_camera_follow_the_projected_generators() {
    for (pitch, roll, view) in [(6.0, 0.0, 0), (4.0, 2.0, 3), (10.0, -1.5, 5)] {
        let (worst, rows, _) = worst_edge_error(camera(250.0, pitch, roll, 0.0), view, [6.0, -4.0]);
        assert!(rows > 60, "pitch {pitch}, roll {roll}: {rows} rows");
        assert!(worst < 0.3, "pitch {pitch}, roll {roll}: worst edge error {worst} px");
    }
}

#[test]
fn lens_distortion_moves_edges_by_exactly_the_cameras_forward_model() {
    // Strong barrel distortion and a solid off to the side (view 0: the
    // pose keeps it there), so the shift is large.
    let k1 = -0.25;
    let (worst, rows, bent) = worst_edge_error(camera(120.0, 3.0, 1.0, k1), 0, [190.0, 0.0]);
    assert!(rows > 60 && worst < 0.3, "worst edge error {worst} px over {rows} rows");
    // The edges did move: against the same camera without distortion.
    let (_, _, straight) = worst_edge_error(camera(120.0, 3.0, 1.0, 0.0), 0, [190.0, 0.0]);
    let shift = bent.iter().zip(&straight).map(|(a, b)| (a.0 - b.0).abs().max((a.1 - b.1).abs())).fold(0.0, f64::max);
    assert!(shift > 1.0, "distortion moved the edges by only {shift} px");
}

#[test]
fn the_rasteriser_under_pitch_roll_and_distortion_gives_the_photo_of_one_ray_per_pixel() {
    // Two frustums, one partly in front of the other, so depth order matters.
    let mut a = fixtures::frustum_mesh(40.0, 25.0, 180.0, 96, 0.0, 0.0);
    let b = fixtures::frustum_mesh(30.0, 30.0, 120.0, 64, 45.0, 30.0);
    let off = a.positions.len() as u32;
    a.positions.extend(b.positions);
    a.triangles.extend(b.triangles.iter().map(|t| [t[0] + off, t[1] + off, t[2] + off]));
    let solid = Solid::Mesh(MeshSolid::new(a));
    let ortho = Camera { projection: Projection::Orthographic { mm_per_px: 1.1 }, ..camera(260.0, 12.0, 2.0, 0.0) };
    for cam in [camera(220.0, 7.0, 1.5, 0.0), camera(220.0, 7.0, 1.5, -0.1), camera(90.0, 0.0, 0.0, 0.08), ortho] {
        let mut s = RenderSettings::new(cam);
        s.light = Light::side(-1.0);
        for view in [0, 3] {
            s.raster = true;
            let fast = render_view_f32(&solid, &s, view);
            s.raster = false;
            let slow = render_view_f32(&solid, &s, view);
            let differ = fast.iter().zip(&slow).filter(|(x, y)| (*x - *y).abs() > 1e-3).count();
            let on = slow.iter().filter(|&&v| v > 13.0).count();
            assert!(on > 2000, "view {view}: the solid is in the photo");
            assert!(differ <= on / 2000, "k1 {}, view {view}: {differ} of {on} pixels differ", cam.k1);
        }
    }
}
