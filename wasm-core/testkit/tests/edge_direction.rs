//! Silhouette edges of every direction, on a rendered sphere whose outline
//! is known exactly (the cone of half-angle asin(R/L) from the camera).
//! A bright edge blurred over a pixel or more is grown 2-3 px into the
//! blur's tail by the hysteresis; its sub-pixel edge must still land on the
//! 50 % point. (Before the slope-peak estimator, the lit side of a
//! side-lit sphere came out 1.2-1.8 px too far out at 1 px blur, and near
//! a limb's tip that is a 2-3 % circumference error.)

use recon::camera::{Camera, Projection};
use recon::segment::ThresholdMode;
use recon::silhouette;
use testkit::{self as render, Ellipsoid, Light, RenderSettings, Solid};

/// Mean signed edge error (px, + = silhouette too big) in 12 bins of the
/// outward normal's direction (0 = right, 90 = up).
fn bias_by_direction(light: Light, blur: f64, noise: f64) -> [f64; 12] {
    let (w, h) = (900usize, 900usize);
    let (f, d, ch, r) = (1500.0f64, 750.0f64, 20.0f64, 60.0f64);
    let cam = Camera::new(w, h, Projection::Pinhole { focal_px: f, distance_mm: d }, ch);
    let c = [0.0, r - ch, -d];
    let l = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
    let beta = (r / l).asin();
    let gamma = |u: f64, v: f64| -> f64 {
        let dir = [u - w as f64 / 2.0, -(v - h as f64 / 2.0), -f];
        let n = (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]).sqrt();
        ((dir[0] * c[0] + dir[1] * c[1] + dir[2] * c[2]) / (n * l)).clamp(-1.0, 1.0).acos()
    };
    let mut rs = RenderSettings::new(cam);
    rs.light = light;
    rs.blur_sigma_px = blur;
    rs.noise_sigma = noise;
    let g = render::render_view(&Solid::Ellipsoid(Ellipsoid::new(r, r, r)), &rs, 0);
    let s = silhouette::from_grey(&g, ThresholdMode::Auto, "sphere.png").expect("silhouette");
    let (mut sum, mut cnt) = ([0.0f64; 12], [0.0f64; 12]);
    for j in 0..h {
        for i in 0..w {
            let (u, v) = (i as f64 + 0.5, j as f64 + 0.5);
            let e = 1e-3;
            let gu = (gamma(u + e, v) - gamma(u - e, v)) / (2.0 * e);
            let gv = (gamma(u, v + e) - gamma(u, v - e)) / (2.0 * e);
            let truth = (beta - gamma(u, v)) / (gu * gu + gv * gv).sqrt();
            if truth.abs() > 1.0 {
                continue;
            }
            let ang = (-gv).atan2(gu).to_degrees();
            let b = (((ang + 360.0 + 15.0) % 360.0) / 30.0) as usize % 12;
            sum[b] += s.sample(u, v) - truth;
            cnt[b] += 1.0;
        }
    }
    std::array::from_fn(|b| sum[b] / cnt[b].max(1.0))
}

fn show(name: &str, b: &[f64; 12]) {
    let row: Vec<String> = b.iter().map(|v| format!("{v:+.2}")).collect();
    eprintln!("{name}: {}", row.join(" "));
}

#[test]
fn bright_blurred_edges_land_on_the_half_point() {
    for (blur, noise) in [(0.0, 0.0), (1.0, 0.0), (1.0, 3.0)] {
        // Lit from +x: the right half (normals -60..+60 deg) is the bright side.
        let b = bias_by_direction(Light::side(1.0), blur, noise);
        show(&format!("side light, blur {blur}, noise {noise}"), &b);
        for (k, v) in b.iter().enumerate() {
            let lit = k <= 2 || k >= 10;
            let tol = if lit { 0.25 } else { 0.35 };
            assert!(v.abs() < tol, "side light blur {blur}: {:+.2} px at {} deg", v, k * 30);
        }
    }
}

#[test]
fn front_lit_edges_within_a_fraction_of_a_pixel() {
    // Under frontal light the rim is dark (ambient only) and brightens
    // inwards, so the steepest rise is a little inside the edge: the known
    // remaining bias, inwards, up to about 0.8 px at 1 px blur on rims that
    // face away from the light.
    for (blur, noise) in [(0.0, 0.0), (0.5, 0.0), (1.0, 2.0)] {
        let b = bias_by_direction(Light::front(), blur, noise);
        show(&format!("front light, blur {blur}, noise {noise}"), &b);
        for (k, v) in b.iter().enumerate() {
            assert!(*v < 0.25 && *v > -0.9, "front light blur {blur}: {:+.2} px at {} deg", v, k * 30);
        }
    }
}
