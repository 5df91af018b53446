//! Oracles for the renderer on analytic solids: silhouettes against the
//! analytic projection (tangent lines of the cylinder through the camera
//! model), mirror symmetry of opposite views, truth formulas, the BVH against
//! brute force, determinism and shade levels. Small images throughout.

use recon::camera::{Camera, Direction, Projection, ViewPose};
use testkit::fixtures;
use testkit::truth::{ellipse_perimeter, truth};
use testkit::{render_view, render_view_f32, Cylinder, Ellipsoid, Frustum, Light, MeshSolid, RenderSettings, Solid};

const W: usize = 320;
const H: usize = 240;

fn pinhole(offset: f64, tilt_deg: f64) -> Camera {
    Camera {
        axis_offset_mm: offset,
        axis_tilt_rad: tilt_deg.to_radians(),
        ..Camera::new(W, H, Projection::Pinhole { focal_px: 260.0, distance_mm: 750.0 }, 120.0)
    }
}

/// Flat shading (ambient only), so coverage = (grey - bg) / (fg - bg).
fn flat(camera: Camera, ss: usize) -> RenderSettings {
    let mut s = RenderSettings::new(camera);
    s.ambient = 1.0;
    s.albedo = 0.8;
    s.supersample = ss;
    s.noise_sigma = 0.0;
    s.views = 8;
    s
}

fn coverage(solid: &Solid, s: &RenderSettings, view: usize) -> Vec<f64> {
    let img = render_view_f32(solid, s, view);
    let fg = 255.0 * s.albedo;
    img.iter().map(|&g| (g as f64 - s.background) / (fg - s.background)).collect()
}

/// Left and right silhouette edge of row j, from the coverage either side of
/// column `mid` (which must be inside the solid in that row).
fn row_edges(cov: &[f64], j: usize, mid: usize) -> (f64, f64) {
    let row = &cov[j * W..(j + 1) * W];
    let left: f64 = row[..mid].iter().sum();
    let right: f64 = row[mid..].iter().sum();
    (mid as f64 - left, mid as f64 + right)
}

/// Analytic image edges of the cylinder at image row v: the two generator
/// lines tangent to the cylinder as seen from the camera centre, projected.
fn analytic_edges(c: &Cylinder, cam: &Camera, pose: &ViewPose, v: f64) -> (f64, f64) {
    // Camera centre in the turntable frame (view 0 coordinates).
    let (o, _) = cam.ray(cam.cx(), cam.cy(), pose);
    let (px, pz) = (o[0] - c.centre_xz[0], o[2] - c.centre_xz[1]);
    let d = (px * px + pz * pz).sqrt();
    let r = c.radius;
    let alpha = (r / d).acos();
    let base = pz.atan2(px);
    let mut us = Vec::new();
    for a in [base + alpha, base - alpha] {
        let (x, z) = (c.centre_xz[0] + r * a.cos(), c.centre_xz[1] + r * a.sin());
        // The generator projects to a straight line: intersect it with row v.
        let p0 = cam.project([x, 0.0, z], pose);
        let p1 = cam.project([x, c.height, z], pose);
        let t = (v - p0.v) / (p1.v - p0.v);
        us.push(p0.u + t * (p1.u - p0.u));
    }
    (us[0].min(us[1]), us[0].max(us[1]))
}

#[test]
fn cylinder_silhouette_edges_match_the_analytic_projection_with_offset_and_tilt() {
    let cam = pinhole(5.0, 0.5);
    let s = flat(cam, 4);
    let cyl = Cylinder { radius: 50.0, height: 250.0, centre_xz: [8.0, -6.0] };
    let solid = Solid::Cylinder(cyl);
    for view in [0, 3] {
        let pose = s.pose(view);
        let cov = coverage(&solid, &s, view);
        let top = cam.project([0.0, 230.0, 0.0], &pose).v.ceil() as usize;
        let bottom = cam.project([0.0, 30.0, 0.0], &pose).v.floor() as usize;
        let mut worst = 0.0f64;
        for j in top..bottom {
            let v = j as f64 + 0.5;
            let (ul, ur) = analytic_edges(&cyl, &cam, &pose, v);
            let mid = ((ul + ur) / 2.0) as usize;
            let (ml, mr) = row_edges(&cov, j, mid);
            worst = worst.max((ml - ul).abs()).max((mr - ur).abs()).max(((mr - ml) - (ur - ul)).abs());
        }
        assert!(bottom - top > 50, "too few rows tested");
        assert!(worst < 0.5, "view {view}: worst edge error {worst} px");
        // 4x4 supersampled edges are quantised to 1/8 px per edge.
        assert!(worst < 0.3, "view {view}: worst edge error {worst} px");
    }
}

#[test]
fn cylinder_silhouette_height_matches_the_projected_rims() {
    for (offset, tilt) in [(5.0, 0.0), (-4.0, 0.5), (0.0, -1.0)] {
        let cam = pinhole(offset, tilt);
        let s = flat(cam, 4);
        let cyl = Cylinder { radius: 40.0, height: 200.0, centre_xz: [0.0, 0.0] };
        let solid = Solid::Cylinder(cyl);
        let pose = s.pose(0);
        let cov = coverage(&solid, &s, 0);
        // Extreme rows of the top and bottom rims, found numerically.
        let rim = |y: f64| -> Vec<(f64, f64)> {
            (0..200_000)
                .map(|k| {
                    let a = k as f64 * std::f64::consts::TAU / 200_000.0;
                    let p = cam.project([cyl.radius * a.cos(), y, cyl.radius * a.sin()], &pose);
                    (p.u, p.v)
                })
                .collect()
        };
        let top = rim(cyl.height).into_iter().min_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
        let bot = rim(0.0).into_iter().max_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
        // The outline is flat at its extremes: measure in the column through each.
        let vmid = cam.project([0.0, 100.0, 0.0], &pose).v as usize;
        let col = |u: f64| u as usize;
        let measured_top = vmid as f64 - (0..vmid).map(|j| cov[j * W + col(top.0)]).sum::<f64>();
        let measured_bot = vmid as f64 + (vmid..H).map(|j| cov[j * W + col(bot.0)]).sum::<f64>();
        let (et, eb) = ((measured_top - top.1).abs(), (measured_bot - bot.1).abs());
        assert!(
            et < 0.5 && eb < 0.5,
            "offset {offset}, tilt {tilt}: top {measured_top} vs {}, bottom {measured_bot} vs {}",
            top.1,
            bot.1
        );
        assert!(et < 0.2 && eb < 0.2, "offset {offset}, tilt {tilt}: errors {et}, {eb} px");
    }
}

#[test]
fn opposite_views_of_an_off_axis_solid_are_mirror_images_pinhole() {
    // Level camera on the axis: the mirror plane contains the camera, so the
    // mirror symmetry about the image centre column is exact in perspective.
    let cam = pinhole(0.0, 0.0);
    let s = flat(cam, 4);
    let solid = Solid::Frustum(Frustum { r_bottom: 45.0, r_top: 30.0, height: 220.0, centre_xz: [25.0, 0.0] });
    // Views 0 and 4 of 8: the solid is symmetric about z = 0 in both, the
    // condition for an exact mirror image under perspective.
    let a = coverage(&solid, &s, 0);
    let b = coverage(&solid, &s, 4);
    let cx = cam.cx();
    let mut worst = 0.0f64;
    let mut rows = 0;
    for j in 0..H {
        let ra: f64 = a[j * W..(j + 1) * W].iter().sum();
        if ra < 5.0 {
            continue;
        }
        rows += 1;
        let centroid = |c: &[f64]| -> f64 {
            let row = &c[j * W..(j + 1) * W];
            row.iter().enumerate().map(|(i, v)| (i as f64 + 0.5) * v).sum::<f64>() / row.iter().sum::<f64>()
        };
        let rb: f64 = b[j * W..(j + 1) * W].iter().sum();
        worst = worst.max((ra - rb).abs()).max((centroid(&a) - cx + (centroid(&b) - cx)).abs());
    }
    assert!(rows > 50);
    assert!(worst < 0.2, "mirror mismatch {worst} px");
}

#[test]
fn opposite_views_are_mirror_images_about_the_tilted_axis_orthographic() {
    let cam = Camera {
        axis_offset_mm: 6.0,
        axis_tilt_rad: 1.5f64.to_radians(),
        ..Camera::new(W, H, Projection::Orthographic { mm_per_px: 1.2 }, 110.0)
    };
    let s = flat(cam, 4);
    let solid = Solid::Ellipsoid(Ellipsoid { rx: 40.0, ry: 100.0, rz: 25.0, centre_xz: [20.0, 12.0] });
    let pose_a = s.pose(2);
    let pose_b = s.pose(6);
    // Coverage-weighted centroid and area of each view.
    let stats = |c: &[f64]| -> (f64, f64, f64) {
        let (mut m, mut su, mut sv) = (0.0, 0.0, 0.0);
        for j in 0..H {
            for i in 0..W {
                let w = c[j * W + i];
                m += w;
                su += w * (i as f64 + 0.5);
                sv += w * (j as f64 + 0.5);
            }
        }
        (m, su / m, sv / m)
    };
    let (ma, ua, va) = stats(&coverage(&solid, &s, 2));
    let (mb, ub, vb) = stats(&coverage(&solid, &s, 6));
    // Reflect A's centroid across the projected axis line.
    let p0 = cam.project([0.0, 0.0, 0.0], &pose_a);
    let p1 = cam.project([0.0, 200.0, 0.0], &pose_a);
    assert_eq!((p0.u, p0.v), (cam.project([0.0, 0.0, 0.0], &pose_b).u, cam.project([0.0, 0.0, 0.0], &pose_b).v));
    let (dx, dy) = (p1.u - p0.u, p1.v - p0.v);
    let n = (dx * dx + dy * dy).sqrt();
    let (ex, ey) = (dx / n, dy / n);
    let (wx, wy) = (ua - p0.u, va - p0.v);
    let along = wx * ex + wy * ey;
    let (rx, ry) = (p0.u + 2.0 * along * ex - wx, p0.v + 2.0 * along * ey - wy);
    assert!((ma - mb).abs() / ma < 1e-3, "areas {ma} vs {mb}");
    assert!((rx - ub).abs() < 0.05 && (ry - vb).abs() < 0.05, "reflected ({rx}, {ry}) vs ({ub}, {vb})");
    // And the solid really is off the axis (the test is not trivial).
    assert!((ua - ub).abs() > 10.0);
}

#[test]
fn truth_of_analytic_solids_equals_the_formulas() {
    use std::f64::consts::PI;
    let t =
        truth(&Solid::Cylinder(Cylinder::new(50.0, 300.0)), &[-5.0, 0.0, 10.0, 150.0, 299.0, 300.0, 400.0]).unwrap();
    assert_eq!(t.height_mm, 300.0);
    assert!((t.volume_mm3 - PI * 2500.0 * 300.0).abs() < 1e-6);
    assert!((t.volume_ml - t.volume_mm3 / 1000.0).abs() < 1e-12);
    assert_eq!(t.levels.len(), 3, "levels outside (0, height) are left out");
    for l in &t.levels {
        assert!((l.circumference_mm - 100.0 * PI).abs() < 1e-9);
        assert!((l.area_mm2 - 2500.0 * PI).abs() < 1e-9);
        assert_eq!((l.width_a_mm, l.width_b_mm), (100.0, 100.0));
    }
    // Frustum and ellipsoid: volume equals the integral of the section area
    // (Simpson on the truth's own levels), perimeters of circles are exact.
    let n = 2000;
    for solid in [Solid::Frustum(Frustum::new(60.0, 25.0, 280.0)), Solid::Ellipsoid(Ellipsoid::new(45.0, 120.0, 35.0))]
    {
        let h = truth(&solid, &[]).unwrap().height_mm;
        let ys: Vec<f64> = (0..=n).map(|k| h * k as f64 / n as f64).collect();
        let t = truth(&solid, &ys).unwrap();
        assert_eq!(t.levels.len(), n - 1);
        let mut area = vec![0.0];
        area.extend(t.levels.iter().map(|l| l.area_mm2));
        area.push(match solid {
            Solid::Frustum(f) => PI * f.r_top * f.r_top,
            _ => 0.0,
        });
        if let Solid::Frustum(f) = solid {
            area[0] = PI * f.r_bottom * f.r_bottom;
        }
        let dy = h / n as f64;
        let simpson: f64 = (0..n / 2).map(|k| dy / 3.0 * (area[2 * k] + 4.0 * area[2 * k + 1] + area[2 * k + 2])).sum();
        assert!((simpson - t.volume_mm3).abs() / t.volume_mm3 < 1e-6, "{simpson} vs {}", t.volume_mm3);
    }
    assert!((ellipse_perimeter(10.0, 10.0) - 20.0 * PI).abs() < 1e-9);
    // Ramanujan's second approximation is good to ~1e-10 relative here.
    let (a, b) = (45.0f64, 35.0f64);
    let hh = ((a - b) / (a + b)).powi(2);
    let ram = PI * (a + b) * (1.0 + 3.0 * hh / (10.0 + (4.0 - 3.0 * hh).sqrt()));
    assert!((ellipse_perimeter(a, b) - ram).abs() / ram < 1e-9);
    // Ellipsoid widths.
    let t = truth(&Solid::Ellipsoid(Ellipsoid::new(45.0, 120.0, 35.0)), &[120.0]).unwrap();
    assert!((t.levels[0].width_a_mm - 90.0).abs() < 1e-9 && (t.levels[0].width_b_mm - 70.0).abs() < 1e-9);
}

#[test]
fn bvh_hits_equal_brute_force_and_a_fine_mesh_renders_like_the_analytic_solid() {
    let mesh = fixtures::frustum_mesh(50.0, 35.0, 200.0, 720, 0.0, 0.0);
    assert!(recon::mesh::check_closed(&mesh).is_ok());
    let ms = MeshSolid::new(mesh.clone());
    // Brute force over all triangles for random rays from the camera.
    let cam = pinhole(3.0, 0.3);
    let pose = ViewPose::new(1, 7, Direction::Ccw);
    let mut rng = testkit::Rng::new(7);
    let mut hits = 0;
    for _ in 0..400 {
        let u = 140.0 + 40.0 * rng.uniform();
        let v = 40.0 + 180.0 * rng.uniform();
        let (o, d) = cam.ray(u, v, &pose);
        let fast = ms.bvh.intersect(o, d).map(|h| h.t);
        let mut slow: Option<f64> = None;
        for t in &mesh.triangles {
            let p = |i: u32| {
                let q = mesh.positions[i as usize];
                [q[0] as f64, q[1] as f64, q[2] as f64]
            };
            if let Some(tt) = moller(o, d, p(t[0]), p(t[1]), p(t[2])) {
                slow = Some(slow.map_or(tt, |s: f64| s.min(tt)));
            }
        }
        match (fast, slow) {
            (Some(a), Some(b)) => {
                hits += 1;
                assert!((a - b).abs() < 1e-9, "{a} vs {b}");
            }
            (None, None) => {}
            other => panic!("BVH and brute force disagree: {other:?}"),
        }
    }
    assert!(hits > 100);
    // Silhouette area of the mesh vs the analytic frustum (chord error of
    // 720 sides is ~1e-5 relative).
    let s = flat(cam, 4);
    let mesh_solid = Solid::Mesh(ms);
    let exact = Solid::Frustum(Frustum::new(50.0, 35.0, 200.0));
    let am: f64 = coverage(&mesh_solid, &s, 2).iter().sum();
    let ae: f64 = coverage(&exact, &s, 2).iter().sum();
    assert!((am - ae).abs() / ae < 1e-3, "mesh {am} vs analytic {ae}");
}

fn moller(o: [f64; 3], d: [f64; 3], a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> Option<f64> {
    let sub = |x: [f64; 3], y: [f64; 3]| [x[0] - y[0], x[1] - y[1], x[2] - y[2]];
    let cross =
        |x: [f64; 3], y: [f64; 3]| [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]];
    let dot = |x: [f64; 3], y: [f64; 3]| x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
    let (e1, e2) = (sub(b, a), sub(c, a));
    let p = cross(d, e2);
    let det = dot(e1, p);
    if det.abs() < 1e-18 {
        return None;
    }
    let s = sub(o, a);
    let u = dot(s, p) / det;
    let q = cross(s, e1);
    let v = dot(d, q) / det;
    let t = dot(e2, q) / det;
    (u >= 0.0 && v >= 0.0 && u + v <= 1.0 && t > 1e-9).then_some(t)
}

#[test]
fn a_seed_gives_identical_images_whatever_the_thread_count() {
    let mut s = RenderSettings::new(pinhole(2.0, 0.2));
    s.noise_sigma = 3.0;
    s.blur_sigma_px = 0.7;
    s.light = Light::side(1.0);
    s.seed = 42;
    let solid = Solid::Frustum(Frustum::new(50.0, 30.0, 220.0));
    s.threads = 1;
    let a = render_view(&solid, &s, 3);
    s.threads = 2;
    let b = render_view(&solid, &s, 3);
    assert_eq!(a, b);
    s.seed = 43;
    let c = render_view(&solid, &s, 3);
    assert_ne!(a, c);
    // Views get different noise from the same seed.
    s.seed = 42;
    let d = render_view(&solid, &s, 4);
    let diff = a.data.iter().zip(&d.data).take(W * 10).filter(|(x, y)| x != y).count();
    assert!(diff > W, "background noise should differ between views");
}

#[test]
fn side_light_leaves_the_far_side_in_shade_above_the_background() {
    let mut s = RenderSettings::new(pinhole(0.0, 0.0));
    s.light = Light::side(1.0);
    s.noise_sigma = 3.0;
    let solid = Solid::Cylinder(Cylinder::new(50.0, 250.0));
    let g = render_view(&solid, &s, 0);
    let pose = s.pose(0);
    let j = cam_row(&s.camera, &pose, 120.0);
    let ul = s.camera.project([-40.0, 120.0, 30.0], &pose).u as usize;
    let ur = s.camera.project([40.0, 120.0, 30.0], &pose).u as usize;
    let mean = |i0: usize, i1: usize, j: usize| -> f64 {
        (i0..i1).map(|i| g.get(i, j) as f64).sum::<f64>() / (i1 - i0) as f64
    };
    let shade = mean(ul, ul + 2, j);
    let lit = mean(ur - 1, ur + 1, j);
    let bg = mean(0, 40, 5);
    assert!((10.0..14.0).contains(&bg), "background {bg}");
    assert!((25.0..40.0).contains(&shade), "shaded side {shade}");
    assert!(lit > 120.0, "lit side {lit}");
}

fn cam_row(c: &Camera, pose: &ViewPose, y: f64) -> usize {
    c.project([0.0, y, 0.0], pose).v as usize
}

#[test]
fn sensor_noise_has_the_requested_sigma_and_no_bias() {
    let mut s = RenderSettings::new(pinhole(0.0, 0.0));
    s.noise_sigma = 3.0;
    s.background = 40.0;
    // Nothing in view: the photo is background plus noise.
    let solid = Solid::Cylinder(Cylinder { radius: 1.0, height: 1.0, centre_xz: [5000.0, 0.0] });
    let g = render_view(&solid, &s, 0);
    let n = g.data.len() as f64;
    let mean = g.data.iter().map(|&v| v as f64).sum::<f64>() / n;
    let var = g.data.iter().map(|&v| (v as f64 - mean).powi(2)).sum::<f64>() / n;
    // Rounding to integers adds 1/12 to the variance.
    assert!((mean - 40.0).abs() < 0.05, "mean {mean}");
    assert!((var - 9.0 - 1.0 / 12.0).abs() < 0.3, "variance {var}");
    assert!((testkit::inverse_normal_cdf(0.975) - 1.959_963_985).abs() < 1e-8);
}

#[test]
fn the_visibility_rasteriser_gives_the_same_photo_as_one_ray_per_pixel() {
    // A non-convex closed mesh (two frustums side by side, one in front of
    // the other in some views) under perspective with offset and tilt, and
    // orthographic too.
    let mut a = fixtures::frustum_mesh(40.0, 25.0, 180.0, 96, 0.0, 0.0);
    let b = fixtures::frustum_mesh(30.0, 30.0, 120.0, 64, 0.0, 0.0);
    let off = a.positions.len() as u32;
    a.positions.extend(b.positions.iter().map(|p| [p[0] + 45.0, p[1], p[2] + 30.0]));
    a.triangles.extend(b.triangles.iter().map(|t| [t[0] + off, t[1] + off, t[2] + off]));
    let solid = Solid::Mesh(MeshSolid::new(a));
    let ortho = Camera { projection: Projection::Orthographic { mm_per_px: 1.1 }, ..pinhole(4.0, 0.6) };
    for cam in [pinhole(4.0, 0.6), ortho] {
        let mut s = RenderSettings::new(cam);
        s.light = Light::side(-1.0);
        for view in [0, 2, 5] {
            s.raster = true;
            let fast = render_view_f32(&solid, &s, view);
            s.raster = false;
            let slow = render_view_f32(&solid, &s, view);
            let differ = fast.iter().zip(&slow).filter(|(x, y)| (*x - *y).abs() > 1e-3).count();
            let on: usize = slow.iter().filter(|&&v| v > 13.0).count();
            assert!(on > 2000, "view {view}: the solid is in the photo");
            assert!(differ <= on / 2000, "view {view}: {differ} of {on} pixels differ");
        }
    }
}

#[test]
fn clockwise_view_k_is_counter_clockwise_view_n_minus_k() {
    let mut s = flat(pinhole(3.0, 0.4), 2);
    let solid = Solid::Ellipsoid(Ellipsoid { rx: 40.0, ry: 100.0, rz: 25.0, centre_xz: [20.0, 12.0] });
    s.direction = Direction::Cw;
    let cw = render_view_f32(&solid, &s, 3);
    s.direction = Direction::Ccw;
    let ccw = render_view_f32(&solid, &s, s.views - 3);
    let worst = cw.iter().zip(&ccw).map(|(a, b)| (a - b).abs()).fold(0.0f32, f32::max);
    assert!(worst < 1e-3, "{worst}");
    let other = render_view_f32(&solid, &s, 3);
    assert!(other.iter().zip(&cw).any(|(a, b)| (a - b).abs() > 10.0), "the direction matters");
}

#[test]
fn blurring_only_around_the_solid_equals_blurring_the_whole_photo() {
    let mut s = RenderSettings::new(pinhole(0.0, 0.0));
    s.blur_sigma_px = 1.3;
    let solid = Solid::Frustum(Frustum::new(50.0, 30.0, 220.0));
    let fast = render_view_f32(&solid, &s, 0);
    s.blur_sigma_px = 0.0;
    let mut full = render_view_f32(&solid, &s, 0);
    testkit::gaussian_blur(&mut full, W, H, 1.3);
    let worst = fast.iter().zip(&full).map(|(a, b)| (a - b).abs()).fold(0.0f32, f32::max);
    assert!(worst < 1e-3, "{worst}");
}
