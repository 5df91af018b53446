//! The clinic scene: the turntable disc (where the camera projects its
//! rims, what hides what, marks turning with the table), the model's soft
//! shadow on it, the backdrop, a light fixed in the room. Oracles are the
//! camera model and ray casts written out here, not the renderer's output.

use recon::camera::{Camera, Projection, Turn};
use testkit::disc::{self, Disc};
use testkit::{render_scene, render_view_f32, Backdrop, Cylinder, Ellipsoid, Light, RenderSettings, Solid};

fn camera(w: usize, h: usize, focal: f64, height: f64, pitch_deg: f64) -> Camera {
    Camera {
        pitch_rad: pitch_deg.to_radians(),
        ..Camera::new(w, h, Projection::Pinhole { focal_px: focal, distance_mm: 750.0 }, height)
    }
}

/// Flat colours: ambient only, so every face of a surface has one value.
fn flat(camera: Camera, disc: Disc) -> RenderSettings {
    let mut s = RenderSettings::new(camera);
    s.ambient = 1.0;
    s.disc = Some(disc);
    s
}

/// A grey disc (marks off) of radius 150 mm, 15 mm thick.
fn grey_disc() -> Disc {
    Disc { colour: [0.5; 3], ..Disc::new(150.0) }
}

/// The image rows where column u (continuous) crosses the outline of the
/// disc: the top of the far half of its top rim and the bottom of the near
/// half of its bottom rim, from the camera's projection of the rims.
fn rim_rows(cam: &Camera, d: &Disc, u: f64) -> (f64, f64) {
    let pose = recon::camera::ViewPose::from_angle(0.0);
    let rim = |y: f64| -> Vec<(f64, f64)> {
        (0..=20_000)
            .map(|k| {
                let a = k as f64 * std::f64::consts::TAU / 20_000.0;
                let p = cam.project([d.radius_mm * a.sin(), y, d.radius_mm * a.cos()], &pose);
                (p.u, p.v)
            })
            .collect()
    };
    let crossing = |pts: &[(f64, f64)], pick_min: bool| -> f64 {
        let mut best = if pick_min { f64::INFINITY } else { f64::NEG_INFINITY };
        for w in pts.windows(2) {
            let ((u0, v0), (u1, v1)) = (w[0], w[1]);
            if (u0 - u).signum() != (u1 - u).signum() {
                let v = v0 + (u - u0) / (u1 - u0) * (v1 - v0);
                best = if pick_min { best.min(v) } else { best.max(v) };
            }
        }
        best
    };
    (crossing(&rim(0.0), true), crossing(&rim(-d.thickness_mm), false))
}

#[test]
fn the_discs_outline_is_the_ellipse_the_camera_projects() {
    // The disc sits on the turntable axis, which is off the optical axis
    // and leaning: it goes with it.
    let cam =
        Camera { axis_offset_mm: 8.0, axis_tilt_rad: 0.7f64.to_radians(), ..camera(400, 300, 380.0, 330.0, 16.0) };
    let d = grey_disc();
    let s = flat(cam, d);
    // A thin model on the axis; columns clear of it show disc and wall only.
    let solid = Solid::Cylinder(Cylinder::new(12.0, 60.0));
    let img = render_view_f32(&solid, &s, 0);
    let (w, h) = (cam.width, cam.height);
    let (bg, fg) = (s.background, 255.0 * 0.5);
    let centre = cam.project([0.0, -7.5, 0.0], &s.pose(0));
    let left = cam.project([-d.radius_mm, 0.0, 0.0], &s.pose(0)).u;
    let right = cam.project([d.radius_mm, 0.0, 0.0], &s.pose(0)).u;
    let (mut worst, mut cols) = (0.0f64, 0);
    for i in 0..w {
        let u = i as f64 + 0.5;
        let t = (u - left) / (right - left);
        // The middle of each half (the rim is steep near its ends), away from the model.
        if !((0.15..0.4).contains(&t) || (0.6..0.85).contains(&t)) {
            continue;
        }
        let (top, bottom) = rim_rows(&cam, &d, u);
        let mid = centre.v as usize;
        let cov = |j: usize| (img[j * w + i] as f64 - bg) / (fg - bg);
        let got_top = mid as f64 - (0..mid).map(cov).sum::<f64>();
        let got_bottom = mid as f64 + (mid..h).map(cov).sum::<f64>();
        worst = worst.max((got_top - top).abs()).max((got_bottom - bottom).abs());
        cols += 1;
    }
    assert!(cols > 50, "{cols} columns");
    assert!(worst < 0.3, "disc outline off the projected rims by {worst} px");
}

/// What a ray meets first, cast here from scratch: 0 nothing, 1 the
/// cylinder (model), 2 the disc.
fn first_hit(o: [f64; 3], d: [f64; 3], c: &Cylinder, disc: &Disc) -> u8 {
    // Vertical cylinder x^2 + z^2 = r^2 between y0 and y1, with its caps.
    let cyl = |r: f64, y0: f64, y1: f64| -> f64 {
        let mut best = f64::INFINITY;
        let (a, b, cc) =
            (d[0] * d[0] + d[2] * d[2], 2.0 * (o[0] * d[0] + o[2] * d[2]), o[0] * o[0] + o[2] * o[2] - r * r);
        let disc_ = b * b - 4.0 * a * cc;
        if a > 0.0 && disc_ >= 0.0 {
            for t in [(-b - disc_.sqrt()) / (2.0 * a), (-b + disc_.sqrt()) / (2.0 * a)] {
                let y = o[1] + t * d[1];
                if t > 0.0 && y >= y0 && y <= y1 {
                    best = best.min(t);
                }
            }
        }
        for y in [y0, y1] {
            let t = (y - o[1]) / d[1];
            let (x, z) = (o[0] + t * d[0], o[2] + t * d[2]);
            if t > 0.0 && x * x + z * z <= r * r {
                best = best.min(t);
            }
        }
        best
    };
    let tm = cyl(c.radius, 0.0, c.height);
    let td = cyl(disc.radius_mm, -disc.thickness_mm, 0.0);
    match (tm.is_finite(), td.is_finite()) {
        (false, false) => 0,
        (true, false) => 1,
        (false, true) => 2,
        (true, true) => {
            if tm < td {
                1
            } else {
                2
            }
        }
    }
}

#[test]
fn model_and_disc_hide_each_other_where_the_rays_say() {
    let d = grey_disc();
    let c = Cylinder::new(45.0, 160.0);
    let solid = Solid::Cylinder(c);
    // From above (the model hides the far half of the disc top) and from
    // just below the table plane (the disc hides the model's base).
    for (height, pitch, hidden_by_model, hidden_by_disc) in [(300.0, 14.0, true, false), (-40.0, -6.0, false, true)] {
        let cam = camera(320, 240, 300.0, height, pitch);
        let s = flat(cam, d);
        let img = render_view_f32(&solid, &s, 0);
        let value = [s.background, 255.0 * s.albedo, 255.0 * 0.5];
        let pose = s.pose(0);
        let class: Vec<u8> = (0..320 * 240)
            .map(|k| {
                let (o, dir) = cam.ray((k % 320) as f64 + 0.5, (k / 320) as f64 + 0.5, &pose);
                first_hit(o, dir, &c, &d)
            })
            .collect();
        let (mut checked, mut model_over_disc, mut disc_over_model) = (0, 0, 0);
        for j in 1..239usize {
            for i in 1..319usize {
                let k = j * 320 + i;
                // Pixels whose neighbours all see the same surface are not supersampled.
                let same = (-1..=1).all(|dj: isize| {
                    (-1..=1).all(|di: isize| {
                        class[(j as isize + dj) as usize * 320 + (i as isize + di) as usize] == class[k]
                    })
                });
                if !same {
                    continue;
                }
                checked += 1;
                let want = value[class[k] as usize];
                assert!(
                    (img[k] as f64 - want).abs() < 1e-3,
                    "camera at {height} mm, pixel ({i}, {j}): {} but the ray meets surface {}",
                    img[k],
                    class[k]
                );
                // Does the ray also meet the other surface, farther on?
                let (o, dir) = cam.ray(i as f64 + 0.5, j as f64 + 0.5, &pose);
                let only_disc = first_hit(o, dir, &Cylinder { height: 1e-9, ..c }, &d);
                let only_model = first_hit(o, dir, &c, &Disc { radius_mm: 1e-9, ..d });
                if class[k] == 1 && only_disc == 2 {
                    model_over_disc += 1;
                }
                if class[k] == 2 && only_model == 1 {
                    disc_over_model += 1;
                }
            }
        }
        assert!(checked > 50_000);
        assert_eq!(model_over_disc > 100, hidden_by_model, "camera at {height} mm: {model_over_disc} px");
        assert_eq!(disc_over_model > 100, hidden_by_disc, "camera at {height} mm: {disc_over_model} px");
    }
}

#[test]
fn the_zero_mark_turns_with_the_table() {
    // A camera level with the middle of the side band sees only the band:
    // the red 0 mark's centroid is where the camera projects the mark's
    // centre after the table turned.
    let d = Disc { marks_deg: 10.0, ..Disc::new(150.0) };
    let cam = camera(480, 200, 500.0, -d.thickness_mm / 2.0, 0.0);
    let mut s = RenderSettings::new(cam);
    s.disc = Some(d);
    s.ambient = 1.0;
    s.views = 3;
    s.turn = Some(Turn { angles_rad: vec![0.0, 37f64.to_radians(), -52f64.to_radians()] });
    let solid = Solid::Cylinder(Cylinder::new(10.0, 30.0));
    for view in 0..3 {
        let lin = render_scene(&solid, &s, view);
        assert_eq!(lin.planes.len(), 3, "the red mark makes a colour scene");
        let (r, g) = (&lin.planes[0], &lin.planes[1]);
        let (mut n, mut su, mut sv) = (0.0, 0.0, 0.0);
        for k in 0..r.len() {
            // Redness: 0 on the grey disc and the black ticks, 1 on the mark.
            let red = ((r[k] - g[k]) as f64 / (255.0 * (disc::ZERO_COLOUR[0] - disc::ZERO_COLOUR[1]))).clamp(0.0, 1.0);
            n += red;
            su += red * ((k % cam.width) as f64 + 0.5);
            sv += red * ((k / cam.width) as f64 + 0.5);
        }
        let theta = s.turn.as_ref().unwrap().angles_rad[view];
        let p = cam.project([0.0, -d.thickness_mm / 2.0, d.radius_mm], &s.pose(view));
        assert!(n > 10.0, "view {view}: the mark is in view ({n} px)");
        let (u, v) = (su / n, sv / n);
        assert!(
            (u - p.u).abs() < 0.3 && (v - p.v).abs() < 0.3,
            "view {view} ({theta}): mark at ({u}, {v}), camera says ({}, {})",
            p.u,
            p.v
        );
    }
}

/// (visibility of the light, lateral position z mm) along the line x = -100
/// mm of the disc top, from a render with the light at the side.
fn shadow_profile(size_deg: f64) -> Vec<(f64, f64)> {
    // A long lens aimed at the line (about 0.35 mm per pixel there).
    let cam = camera(300, 560, 2400.0, 420.0, 28.0);
    let aim = cam.project([-100.0, 0.0, 0.0], &recon::camera::ViewPose::from_angle(0.0));
    let cam = Camera { principal: [cam.principal[0] + 150.0 - aim.u, cam.principal[1] + 280.0 - aim.v], ..cam };
    let d = Disc { colour: [0.8; 3], ..Disc::new(200.0) };
    let mut s = RenderSettings::new(cam);
    s.disc = Some(d);
    s.shadows = true;
    s.ambient = 0.25;
    s.light = Light { size_rad: size_deg.to_radians(), ..Light::room(90.0, 35.0) };
    let solid = Solid::Cylinder(Cylinder::new(30.0, 150.0));
    let img = render_view_f32(&solid, &s, 0);
    let pose = s.pose(0);
    let lam = s.light.towards[1];
    let unlit = 255.0 * 0.8 * s.ambient;
    let lit = 255.0 * 0.8 * (s.ambient + (1.0 - s.ambient) * lam);
    let mut out = Vec::new();
    for j in 0..cam.height {
        for i in 0..cam.width {
            let (o, dir) = cam.ray(i as f64 + 0.5, j as f64 + 0.5, &pose);
            let t = -o[1] / dir[1];
            let (x, z) = (o[0] + t * dir[0], o[2] + t * dir[2]);
            if t > 0.0 && (x + 100.0).abs() < 0.5 && z.abs() < 90.0 {
                out.push((((img[j * cam.width + i] as f64) - unlit) / (lit - unlit), z));
            }
        }
    }
    out
}

/// Where a profile crosses a visibility level on the side z > 0, mm
/// (profile averaged in 1 mm bins, interpolated between them).
fn crossing(profile: &[(f64, f64)], level: f64) -> f64 {
    let mut bins = vec![(0.0, 0usize); 90];
    for &(vis, z) in profile {
        if z > 0.0 {
            let b = &mut bins[(z as usize).min(89)];
            b.0 += vis;
            b.1 += 1;
        }
    }
    let pts: Vec<(f64, f64)> =
        bins.iter().enumerate().filter(|(_, b)| b.1 > 0).map(|(k, b)| (k as f64 + 0.5, b.0 / b.1 as f64)).collect();
    pts.windows(2)
        .find(|w| w[0].1 < level && w[1].1 >= level)
        .map_or(f64::NAN, |w| w[0].0 + (level - w[0].1) / (w[1].1 - w[0].1) * (w[1].0 - w[0].0))
}

#[test]
fn the_shadow_on_the_disc_is_dark_and_its_edge_softer_under_a_larger_light() {
    let (small, large) = (shadow_profile(4.0), shadow_profile(16.0));
    for (name, p) in [("4 deg", &small), ("16 deg", &large)] {
        assert!(p.len() > 100, "{name}: {} samples", p.len());
        // A light from +x throws the cylinder's shadow along -x: |z| < 30 mm.
        let umbra: Vec<f64> = p.iter().filter(|(_, z)| z.abs() < 8.0).map(|(v, _)| *v).collect();
        let open: Vec<f64> = p.iter().filter(|(_, z)| z.abs() > 60.0).map(|(v, _)| *v).collect();
        assert!(umbra.len() > 20 && open.len() > 20, "{name}: {} and {} samples", umbra.len(), open.len());
        assert!(umbra.iter().all(|v| v.abs() < 0.01), "{name}: the umbra is ambient only");
        assert!(open.iter().all(|v| (v - 1.0).abs() < 0.01), "{name}: outside the shadow the disc is fully lit");
        let half = crossing(p, 0.5);
        assert!((half - 30.0).abs() <= 1.0, "{name}: shadow edge at {half} mm, not at the cylinder's radius");
    }
    let width = |p: &[(f64, f64)]| crossing(p, 0.9) - crossing(p, 0.1);
    let (ws, wl) = (width(&small), width(&large));
    eprintln!("penumbra (10 to 90 % of the light) {ws:.1} mm under a 4 degree light, {wl:.1} mm under 16 degrees");
    // The penumbra grows with the light's angular size (about 4x here).
    assert!(ws >= 1.0 && wl > 2.5 * ws, "penumbra {ws} mm under 4 deg, {wl} mm under 16 deg");
}

#[test]
fn a_room_light_stays_put_while_the_table_turns() {
    // An off-axis ellipsoid lit from the right: in every view its bright
    // side faces right, though the table has turned it half a turn.
    let cam = camera(320, 240, 300.0, 110.0, 0.0);
    let mut s = RenderSettings::new(cam);
    s.light = Light::room(90.0, 10.0);
    s.views = 4;
    let solid = Solid::Ellipsoid(Ellipsoid { rx: 40.0, ry: 100.0, rz: 25.0, centre_xz: [30.0, 10.0] });
    for view in [0, 2] {
        let img = render_view_f32(&solid, &s, view);
        let row = cam.project([0.0, 100.0, 0.0], &s.pose(view)).v as usize;
        let line = &img[row * 320..(row + 1) * 320];
        let on: Vec<usize> = (0..320).filter(|&i| line[i] > 13.0).collect();
        let (a, b) = (on[0], on[on.len() - 1]);
        let brightest = (a..=b).max_by(|&x, &y| line[x].total_cmp(&line[y])).unwrap();
        assert!(brightest > a + 3 * (b - a) / 4, "view {view}: brightest at {brightest} in [{a}, {b}]");
    }
}

#[test]
fn the_backdrop_gradient_cloth_and_colour() {
    let cam = camera(320, 240, 300.0, 110.0, 0.0);
    let mut s = RenderSettings::new(cam);
    s.views = 4;
    // Nothing in view: the photo is the backdrop.
    let solid = Solid::Cylinder(Cylinder { radius: 1.0, height: 1.0, centre_xz: [5000.0, 0.0] });
    s.backdrop = Some(Backdrop { colour: [60.0, 120.0, 180.0], gradient: 0.4, cloth: 0.0, clutter: 0.0 });
    let lin = render_scene(&solid, &s, 0);
    for (c, want) in [60.0, 120.0, 180.0].into_iter().enumerate() {
        for j in [0usize, 60, 119, 239] {
            let expect = want * (1.0 + 0.4 * (0.5 - (j as f64 + 0.5) / 240.0));
            let row = &lin.planes[c][j * 320..(j + 1) * 320];
            assert!(
                row.iter().all(|&v| (v as f64 - expect).abs() < 1e-3),
                "channel {c} row {j}: {} vs {expect}",
                row[0]
            );
        }
    }
    // Cloth: the same in every photo (nothing moved), a fine weave (pixel
    // to pixel) and soft folds (tens of pixels), around the colour.
    s.backdrop = Some(Backdrop { colour: [150.0; 3], gradient: 0.0, cloth: 1.0, clutter: 0.0 });
    let a = render_view_f32(&solid, &s, 0);
    let b = render_view_f32(&solid, &s, 3);
    assert_eq!(a, b, "the backdrop does not move between views");
    let mean = a.iter().map(|&v| v as f64).sum::<f64>() / a.len() as f64;
    assert!((mean / 150.0 - 1.0).abs() < 0.06, "mean {mean}");
    let fine =
        (0..240 * 319).map(|k| (a[k / 319 * 320 + k % 319 + 1] - a[k / 319 * 320 + k % 319]).abs() as f64).sum::<f64>()
            / (240.0 * 319.0);
    // Column means 40 px apart differ through the folds (the weave averages out).
    let col = |i: usize| (0..240).map(|j| a[j * 320 + i] as f64).sum::<f64>() / 240.0;
    let coarse = (0..280).map(|i| (col(i + 40) - col(i)).abs()).sum::<f64>() / 280.0;
    assert!(fine > 1.0, "weave: mean neighbour difference {fine}");
    assert!(coarse > 2.0, "folds: mean difference of columns 40 px apart {coarse}");
    // A neutral backdrop keeps a grey scene one plane; a coloured one is RGB.
    assert_eq!(render_scene(&solid, &s, 0).planes.len(), 1);
}

#[test]
fn ticks_every_ten_degrees_show_on_light_and_dark_discs() {
    for colour in [disc::colour::WHITE, disc::colour::BLACK, disc::colour::WOOD] {
        let d = Disc { marks_deg: 10.0, colour, ..Disc::new(150.0) };
        let cam = camera(480, 200, 500.0, -d.thickness_mm / 2.0, 0.0);
        let mut s = RenderSettings::new(cam);
        s.disc = Some(d);
        s.ambient = 1.0;
        let solid = Solid::Cylinder(Cylinder::new(10.0, 30.0));
        let grey = render_view_f32(&solid, &s, 0);
        let pose = s.pose(0);
        let row = cam.project([0.0, -d.thickness_mm / 2.0, d.radius_mm], &pose).v as usize;
        let plain = 255.0 * (0.299 * colour[0] + 0.587 * colour[1] + 0.114 * colour[2]);
        // Runs of the band's middle row that stand out from the disc.
        let line = &grey[row * 480..(row + 1) * 480];
        let marked: Vec<bool> = line.iter().map(|&v| (v as f64 - plain).abs() > 30.0).collect();
        let runs = marked.windows(2).filter(|w| !w[0] && w[1]).count();
        // The ticks within about +-45 degrees of the front are over a pixel wide.
        assert!(runs >= 9, "{colour:?}: {runs} marks seen");
    }
}
