//! The photo stage and the set: defaults are the renderer of before issue 8
//! (a plain re-implementation of it here, and the same photos whichever way
//! the neutral settings are spelled), exposure and white-balance gains and
//! vignetting scale the photo as given, hand-turned tables turn the model
//! by exactly the recorded angles, and everything is deterministic.

use recon::camera::{Camera, Direction, Projection, Turn};
use testkit::fixtures;
use testkit::{
    render_photo, render_scene, render_view, render_view_f32, render_view_rgb, tint, turn, Backdrop, Cylinder, Disc,
    Exposure, Frustum, Image, Light, MeshSolid, RenderSettings, Solid,
};

const W: usize = 320;
const H: usize = 240;

fn camera() -> Camera {
    Camera {
        axis_offset_mm: 4.0,
        axis_tilt_rad: 0.6f64.to_radians(),
        ..Camera::new(W, H, Projection::Pinhole { focal_px: 280.0, distance_mm: 750.0 }, 120.0)
    }
}

/// The renderer of before issue 8, written out plainly for analytic
/// solids: a ray per pixel centre, the light fixed to the camera, Lambert
/// plus ambient over a flat grey background, every pixel with a hit/miss
/// change among its 8 neighbours averaged over ss x ss rays.
fn renderer_of_before(solid: &Solid, s: &RenderSettings, view: usize) -> Vec<f32> {
    let cam = &s.camera;
    let pose = recon::camera::ViewPose::new(view, s.views, s.direction);
    let l = {
        let d = s.light.towards;
        let (sn, cs) = cam.axis_tilt_rad.sin_cos();
        pose.unrotate([d[0] * cs + d[1] * sn, -d[0] * sn + d[1] * cs, d[2]])
    };
    let shade = |u: f64, v: f64| -> Option<f32> {
        let (o, d) = cam.ray(u, v, &pose);
        solid.intersect(o, d).map(|hit| {
            let mut n = hit.normal;
            if n[0] * d[0] + n[1] * d[1] + n[2] * d[2] > 0.0 {
                n = [-n[0], -n[1], -n[2]];
            }
            let lam = (n[0] * l[0] + n[1] * l[1] + n[2] * l[2]).max(0.0);
            (255.0 * s.albedo * (s.ambient + (1.0 - s.ambient) * lam)) as f32
        })
    };
    let bg = s.background as f32;
    let centre: Vec<Option<f32>> = (0..W * H).map(|k| shade((k % W) as f64 + 0.5, (k / W) as f64 + 0.5)).collect();
    let hit = |i: isize, j: isize| {
        i >= 0 && j >= 0 && i < W as isize && j < H as isize && centre[j as usize * W + i as usize].is_some()
    };
    let ss = s.supersample;
    (0..W * H)
        .map(|k| {
            let (i, j) = ((k % W) as isize, (k / W) as isize);
            let edge = ss > 1 && (-1..=1).any(|dj| (-1..=1).any(|di| hit(i + di, j + dj) != centre[k].is_some()));
            if !edge {
                return centre[k].unwrap_or(bg);
            }
            let mut sum = 0.0f64;
            for b in 0..ss {
                for a in 0..ss {
                    let u = i as f64 + (a as f64 + 0.5) / ss as f64;
                    let v = j as f64 + (b as f64 + 0.5) / ss as f64;
                    sum += shade(u, v).unwrap_or(bg) as f64;
                }
            }
            (sum / (ss * ss) as f64) as f32
        })
        .collect()
}

#[test]
fn the_default_scene_is_the_renderer_of_before_bit_for_bit() {
    let solid = Solid::Frustum(Frustum { r_bottom: 50.0, r_top: 30.0, height: 220.0, centre_xz: [20.0, -10.0] });
    let mut s = RenderSettings::new(camera());
    for (light, direction, view) in [(Light::front(), Direction::Ccw, 0), (Light::side(-1.0), Direction::Cw, 5)] {
        s.light = light;
        s.direction = direction;
        let new = render_view_f32(&solid, &s, view);
        let old = renderer_of_before(&solid, &s, view);
        assert_eq!(new, old, "view {view}: the default scene changed");
    }
}

#[test]
fn neutral_clinic_settings_give_the_default_photos_byte_for_byte() {
    // The same photo whether the neutral settings are left out (the way
    // settings were made before) or spelled out: an explicit even turn, a
    // plain backdrop at the background level, no gains, no vignette.
    let solid = Solid::Cylinder(Cylinder { radius: 45.0, height: 230.0, centre_xz: [15.0, 0.0] });
    let mut old = RenderSettings::new(camera());
    old.noise_sigma = 3.0;
    old.blur_sigma_px = 0.8;
    old.light = Light::side(1.0);
    old.views = 12;
    let mut spelled = old.clone();
    spelled.turn = Some(Turn { angles_rad: old.angles_rad() });
    spelled.backdrop = Some(Backdrop::flat(old.background));
    spelled.exposure = Exposure::NONE;
    spelled.vignette = 0.0;
    for view in [0, 7] {
        assert_eq!(render_view(&solid, &old, view), render_view(&solid, &spelled, view), "view {view}");
        assert_eq!(render_photo(&solid, &old, view), Image::Grey(render_view(&solid, &old, view)));
    }
    // --colour plaster keeps its tint above the background level.
    let rgb = render_view_rgb(&solid, &old, 3, tint::PLASTER);
    let photo = render_photo(&solid, &RenderSettings { model_colour: tint::PLASTER, ..old.clone() }, 3);
    assert_eq!(photo, Image::Rgb(rgb));
}

#[test]
fn exposure_and_white_balance_gains_scale_the_photo_as_recorded() {
    let mut s = RenderSettings::new(camera());
    s.views = 6;
    s.backdrop = Some(Backdrop { colour: [60.0, 120.0, 180.0], gradient: 0.0, cloth: 0.0, clutter: 0.0 });
    s.exposure = Exposure { gain: 0.1, white_balance: 0.03, level: 1.0 };
    let solid = Solid::Frustum(Frustum::new(50.0, 30.0, 220.0));
    let mut exposures = Vec::new();
    for view in 0..6 {
        let g = s.photo_gains(view);
        assert!((g.exposure - 1.0).abs() <= 0.1 && g.white_balance[1] == 1.0);
        assert!((g.white_balance[0] - 1.0).abs() <= 0.03 && (g.white_balance[2] - 1.0).abs() <= 0.03);
        exposures.push(g.exposure);
        let Image::Rgb(photo) = render_photo(&solid, &s, view) else { panic!("a coloured backdrop gives RGB") };
        let lin = render_scene(&solid, &s, view);
        let chan = g.channels();
        // Every pixel, model included: the linear value times its gain.
        for k in 0..W * H {
            for c in 0..3 {
                let want = (lin.planes[c][k] * chan[c] as f32).round().clamp(0.0, 255.0) as u8;
                assert_eq!(photo.data[3 * k + c], want, "view {view}, pixel {k}, channel {c}");
            }
        }
        // The background corner is the colour times the gains.
        for (c, base) in [60.0, 120.0, 180.0].into_iter().enumerate() {
            assert_eq!(photo.data[c] as f64, (base * chan[c]).round(), "view {view}, channel {c}");
        }
    }
    let spread = exposures.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
        - exposures.iter().cloned().fold(f64::INFINITY, f64::min);
    assert!(spread > 0.05, "gains differ between photos: {exposures:?}");
    // A grey photo of a grey scene takes the overall gain.
    let mut grey = RenderSettings::new(camera());
    grey.background = 100.0;
    grey.exposure = Exposure { gain: 0.1, white_balance: 0.0, level: 1.0 };
    let g = render_view(&solid, &grey, 2);
    assert_eq!(g.get(0, 0) as f64, (100.0 * grey.photo_gains(2).exposure).round());
}

#[test]
fn vignetting_darkens_the_whole_photo_by_the_cos4_profile() {
    let mut s = RenderSettings::new(camera());
    s.background = 200.0;
    s.vignette = 0.3;
    let solid = Solid::Frustum(Frustum::new(50.0, 30.0, 220.0));
    let plain = render_view_f32(&solid, &s, 0);
    let photo = render_view(&solid, &s, 0);
    let a = 1.0 / (1.0f64 - 0.3).sqrt() - 1.0;
    let r2 = ((W * W + H * H) as f64) / 4.0;
    let mut model_pixels = 0;
    for j in 0..H {
        for i in 0..W {
            let rho2 = ((i as f64 + 0.5 - W as f64 / 2.0).powi(2) + (j as f64 + 0.5 - H as f64 / 2.0).powi(2)) / r2;
            let f = 1.0 / (1.0 + a * rho2).powi(2);
            let want = plain[j * W + i] as f64 * f;
            assert!((photo.get(i, j) as f64 - want).abs() <= 0.5 + 1e-3, "({i}, {j}): {} vs {want}", photo.get(i, j));
            model_pixels += usize::from(plain[j * W + i] > 100.0 && f < 0.95);
        }
    }
    // The corner loses 30 %, the model away from the centre is darkened too.
    assert!((photo.get(0, 0) as f64 - 140.0).abs() <= 1.0, "corner {}", photo.get(0, 0));
    assert!(model_pixels > 100);
}

#[test]
fn a_hand_turned_table_turns_the_model_by_exactly_its_recorded_angles() {
    let t = turn::hand_turned(8, 45.0, Direction::Ccw, 2.0, 11);
    assert_eq!(t.angles_rad[0], 0.0, "view 0 defines the frame");
    let nominal = Turn::uniform(8, Direction::Ccw);
    let errors: Vec<f64> = t.degrees().iter().zip(nominal.degrees()).map(|(a, b)| a - b).collect();
    // Not cumulative: every view within 2 degrees of its mark, the last too.
    assert!(errors.iter().all(|e| e.abs() <= 2.0 + 1e-9), "{errors:?}");
    assert!(errors.iter().filter(|e| e.abs() > 0.2).count() >= 4, "errors are there: {errors:?}");
    let solid = Solid::Frustum(Frustum { r_bottom: 45.0, r_top: 25.0, height: 220.0, centre_xz: [30.0, 10.0] });
    let mut s = RenderSettings::new(camera());
    s.views = 8;
    s.turn = Some(t.clone());
    let mut exact = s.clone();
    for view in [1, 6] {
        // A set with only that view's angle renders the same photo.
        exact.views = 1;
        exact.turn = Some(Turn { angles_rad: vec![t.angles_rad[view]] });
        assert_eq!(render_view_f32(&solid, &s, view), render_view_f32(&solid, &exact, 0), "view {view}");
        // And it differs from the perfect table's photo.
        let mut perfect = s.clone();
        perfect.turn = None;
        let diff = render_view_f32(&solid, &perfect, view)
            .iter()
            .zip(render_view_f32(&solid, &s, view))
            .filter(|(a, b)| (**a - b).abs() > 1.0)
            .count();
        assert!(diff > 20, "view {view}: the turn error shows ({diff} px)");
    }
    // 16 views 23.5 degrees apart: 376 degrees in all.
    let long = Turn::with_step(16, 23.5f64.to_radians(), Direction::Cw);
    assert!((long.degrees()[15] + 352.5).abs() < 1e-9);
}

/// Everything on: pitch, roll, distortion, a disc with marks and soft
/// shadows, a cloth backdrop, vignetting, gains, a hand-turned table.
fn clinic(camera: Camera) -> RenderSettings {
    let mut s = RenderSettings::new(Camera {
        pitch_rad: 6f64.to_radians(),
        roll_rad: 1f64.to_radians(),
        k1: -0.05,
        camera_height_mm: 260.0,
        ..camera
    });
    s.views = 6;
    s.turn = Some(turn::hand_turned(6, 60.0, Direction::Ccw, 2.0, 5));
    s.disc = Some(Disc { marks_deg: 10.0, ..Disc::new(150.0) });
    s.shadows = true;
    s.light = Light::room(40.0, 50.0);
    s.ambient = 0.3;
    s.backdrop = Some(Backdrop { colour: [90.0, 110.0, 150.0], gradient: 0.3, cloth: 1.0, clutter: 0.0 });
    s.vignette = 0.2;
    s.exposure = Exposure { gain: 0.1, white_balance: 0.03, level: 1.0 };
    s.model_colour = tint::SKIN;
    s.noise_sigma = 2.0;
    s.blur_sigma_px = 0.6;
    s.seed = 9;
    s
}

#[test]
fn a_clinic_photo_is_the_same_whatever_the_thread_count_and_the_seed_changes_it() {
    let solid = Solid::Mesh(MeshSolid::new(fixtures::frustum_mesh(45.0, 28.0, 200.0, 128, 20.0, 0.0)));
    let mut s = clinic(camera());
    s.threads = 1;
    let a = render_photo(&solid, &s, 4);
    s.threads = 2;
    let b = render_photo(&solid, &s, 4);
    s.threads = 3;
    let c = render_photo(&solid, &s, 4);
    assert!(a == b && b == c, "thread count changed the photo");
    let Image::Rgb(rgb) = &a else { panic!("a clinic photo is RGB") };
    assert_eq!((rgb.width, rgb.height), (W, H));
    s.seed = 10;
    assert_ne!(render_photo(&solid, &s, 4), a);
    // The rasteriser and one ray per pixel agree on the clinic scene too.
    s.noise_sigma = 0.0;
    let fast = render_view_f32(&solid, &s, 2);
    s.raster = false;
    let slow = render_view_f32(&solid, &s, 2);
    let differ = fast.iter().zip(&slow).filter(|(x, y)| (**x - **y).abs() > 1e-3).count();
    assert!(differ <= W * H / 2000, "{differ} pixels differ");
}
