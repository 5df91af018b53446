//! Scan-to-scan comparison: an earlier model `a` and a later one `b`, both
//! standing on the turntable plane (y up), aligned by the rotation about
//! the vertical axis and the horizontal shift that fit best, then compared
//! level by level (tape circumference, area), in volume, and along spokes
//! from `a`'s axis (the radial difference). Every change is `b` minus `a`:
//! positive means the limb grew.

use crate::error::{ReconError, Result};
use crate::grid::Mesh;
use crate::measure::{self, polygon};
use crate::messages::{self, Text};
use serde::Serialize;
use ts_rs::TS;

/// Spokes round each level for the alignment and the radial difference.
const SPOKES: usize = 360;

#[derive(Clone, Debug, Serialize, PartialEq, TS)]
pub struct LevelChange {
    pub height_mm: f64,
    pub tape_circumference_a_mm: f64,
    pub tape_circumference_b_mm: f64,
    pub tape_circumference_change_mm: f64,
    pub area_a_mm2: f64,
    pub area_b_mm2: f64,
    pub area_change_mm2: f64,
    /// The mean radial difference round the level, mm.
    pub radial_mean_mm: f64,
}

#[derive(Clone, Debug, Serialize, PartialEq, TS)]
pub struct Radial {
    pub mean_mm: f64,
    pub min_mm: f64,
    pub max_mm: f64,
    /// The heights they were sampled at: from a tenth to nine tenths of the
    /// shorter model's height (the ends are where scans differ by trimming).
    #[serde(rename = "radial_from_mm")]
    pub from_mm: f64,
    #[serde(rename = "radial_to_mm")]
    pub to_mm: f64,
}

#[derive(Clone, Debug, Serialize, PartialEq, TS)]
pub struct Comparison {
    pub volume_a_ml: f64,
    pub volume_b_ml: f64,
    pub volume_change_ml: f64,
    pub volume_change_pct: f64,
    pub height_a_mm: f64,
    pub height_b_mm: f64,
    /// How `b` was turned about the vertical axis (counter-clockwise seen
    /// from above positive) and shifted (x, z) to fit `a`.
    pub rotation_deg: f64,
    pub shift_mm: [f64; 2],
    /// At the top level of compare.json, as DESIGN.md names them: `mean_mm`,
    /// `min_mm`, `max_mm`, `radial_from_mm`, `radial_to_mm`.
    #[serde(flatten)]
    pub radial: Radial,
    pub levels: Vec<LevelChange>,
}

/// The mesh standing on y = 0.
fn standing(m: &Mesh) -> Mesh {
    let ymin = m.positions.iter().map(|p| p[1]).fold(f32::INFINITY, f32::min);
    Mesh { positions: m.positions.iter().map(|p| [p[0], p[1] - ymin, p[2]]).collect(), triangles: m.triangles.clone() }
}

/// The outer loop of the section at y, if any.
fn outer(m: &Mesh, y: f64) -> Option<Vec<[f64; 2]>> {
    measure::section_loops(m, y)
        .into_iter()
        .max_by(|p, q| polygon::signed_area(p).abs().total_cmp(&polygon::signed_area(q).abs()))
        .filter(|l| l.len() >= 3)
}

fn dir(k: usize) -> [f64; 2] {
    let t = std::f64::consts::TAU * k as f64 / SPOKES as f64;
    [t.cos(), t.sin()]
}

/// Radii on SPOKES spokes from `o` (None where a spoke misses).
fn profile(l: &[[f64; 2]], o: [f64; 2]) -> Vec<Option<f64>> {
    (0..SPOKES).map(|k| polygon::ray_exit(l, o, dir(k))).collect()
}

/// Turn (x, z) by `t` radians about `c` (counter-clockwise seen from above:
/// x towards -z), then add `to - c`.
fn place(p: [f64; 2], c: [f64; 2], t: f64, to: [f64; 2]) -> [f64; 2] {
    // Seen from above (y up, right-handed), counter-clockwise takes +x to -z.
    let (s, co) = t.sin_cos();
    let (dx, dz) = (p[0] - c[0], p[1] - c[1]);
    [to[0] + co * dx + s * dz, to[1] - s * dx + co * dz]
}

/// How `b` was put on `a`: lifted onto the turntable plane, then turned
/// about its mean axis and moved onto `a`'s.
#[derive(Clone, Copy, Debug)]
struct Placement {
    /// `b`'s lowest y, taken off every point (`standing`).
    b_base: f64,
    b_axis: [f64; 2],
    /// Seen from above, counter-clockwise positive (radians).
    turn: f64,
    a_axis: [f64; 2],
}

impl Placement {
    /// A point of `b` (as given) in `a`'s standing frame.
    fn apply(&self, p: [f32; 3]) -> [f64; 3] {
        let q = place([p[0] as f64, p[2] as f64], self.b_axis, self.turn, self.a_axis);
        [q[0], p[1] as f64 - self.b_base, q[1]]
    }
}

/// Compare `a` (earlier) with `b` (later). `levels_mm`: where to compare the
/// sections (default every 20 mm from 20 mm up to 10 mm below the shorter
/// model's top).
pub fn compare(a: &Mesh, b: &Mesh, levels_mm: Option<&[f64]>) -> Result<Comparison> {
    compare_placed(a, b, levels_mm).map(|(c, _, _)| c)
}

/// `compare`, and at each of `points` (in `b`'s frame as given: the vertices
/// of the model the app draws, say) the signed radial difference to `a` in
/// mm, b minus a, positive where `b` grew: the point placed on `a` as
/// `compare` aligned them, measured along the horizontal spoke from `a`'s
/// axis (its section's centroid) at the point's height. NaN where `a` has no
/// section at that height (above its top) or the spoke misses it.
pub fn compare_mapped(
    a: &Mesh,
    b: &Mesh,
    levels_mm: Option<&[f64]>,
    points: &[[f32; 3]],
) -> Result<(Comparison, Vec<f32>)> {
    let (c, a, placement) = compare_placed(a, b, levels_mm)?;
    let profiles = Profiles::of(&a);
    Ok((c, points.iter().map(|&p| profiles.difference(placement.apply(p)) as f32).collect()))
}

/// Spokes round each of `a`'s profiles for the map.
const MAP_SPOKES: usize = 720;
/// Height between `a`'s profiles for the map, mm: the radius between two is
/// interpolated linearly, so the error is the surface's curvature along the
/// height times a step squared over 8 (about 0.01 mm for a 20 mm radius of
/// curvature).
const MAP_STEP_MM: f64 = 1.0;

/// `a`'s outer section every MAP_STEP_MM from its base: its centroid and the
/// radii on MAP_SPOKES spokes from it.
struct Profiles {
    rows: Vec<Option<Profile>>,
}

/// One of `a`'s sections for the map: its centroid, and the radius on each
/// spoke from it (None where the spoke misses).
type Profile = ([f64; 2], Vec<Option<f64>>);

impl Profiles {
    fn of(a: &Mesh) -> Self {
        let n = (measure::height_mm(a, 0.0) / MAP_STEP_MM).ceil() as usize;
        let rows = (0..=n)
            .map(|j| {
                let l = outer(a, j as f64 * MAP_STEP_MM)?;
                let c = polygon::centroid(&l);
                let radii = (0..MAP_SPOKES)
                    .map(|k| {
                        let t = std::f64::consts::TAU * k as f64 / MAP_SPOKES as f64;
                        polygon::ray_exit(&l, c, [t.cos(), t.sin()])
                    })
                    .collect();
                Some((c, radii))
            })
            .collect();
        Profiles { rows }
    }

    /// The point's distance from row j's centroid minus row j's radius in
    /// the point's direction (between the two nearest spokes, linearly).
    fn row_difference(&self, j: usize, p: [f64; 3]) -> Option<f64> {
        let (c, radii) = self.rows.get(j)?.as_ref()?;
        let (dx, dz) = (p[0] - c[0], p[2] - c[1]);
        let k = dz.atan2(dx).rem_euclid(std::f64::consts::TAU) / std::f64::consts::TAU * MAP_SPOKES as f64;
        let k0 = (k.floor() as usize) % MAP_SPOKES;
        let w = k - k.floor();
        let (r0, r1) = (radii[k0]?, radii[(k0 + 1) % MAP_SPOKES]?);
        Some(dx.hypot(dz) - (r0 + w * (r1 - r0)))
    }

    /// Row by row, then between the two rows about the point's height.
    fn difference(&self, p: [f64; 3]) -> f64 {
        let at = p[1] / MAP_STEP_MM;
        if at.is_nan() || at < 0.0 {
            return f64::NAN;
        }
        let j = at.floor() as usize;
        let w = at - at.floor();
        match (self.row_difference(j, p), self.row_difference(j + 1, p)) {
            (Some(d0), Some(d1)) => d0 + w * (d1 - d0),
            _ => f64::NAN,
        }
    }
}

/// `compare`, with `a` standing on the turntable plane and how `b` was put on it.
fn compare_placed(a: &Mesh, b: &Mesh, levels_mm: Option<&[f64]>) -> Result<(Comparison, Mesh, Placement)> {
    let fail = |why: Text| ReconError::reconstruction(why.plain());
    let b_base = b.positions.iter().map(|p| p[1]).fold(f32::INFINITY, f32::min) as f64;
    let (a, b) = (standing(a), standing(b));
    let (ha, hb) = (measure::height_mm(&a, 0.0), measure::height_mm(&b, 0.0));
    let h = ha.min(hb);
    let (from, to) = (0.1 * h, 0.9 * h);
    // Sampled levels with both sections: their centroids and profiles.
    let mut rows = Vec::new();
    let n = 60;
    for i in 0..=n {
        let y = from + (to - from) * i as f64 / n as f64;
        if let (Some(la), Some(lb)) = (outer(&a, y), outer(&b, y)) {
            let (ca, cb) = (polygon::centroid(&la), polygon::centroid(&lb));
            let (pa, pb) = (profile(&la, ca), profile(&lb, cb));
            rows.push((y, la, ca, cb, pb, pa));
        }
    }
    if rows.len() < 3 {
        return Err(fail(messages::MODELS_DO_NOT_OVERLAP));
    }
    // The turn that fits the profiles best, to the spoke, then refined by
    // a parabola through its neighbours.
    let cost = |shift: usize| -> f64 {
        let mut s = 0.0;
        for (_, _, _, _, pb, pa) in &rows {
            for k in 0..SPOKES {
                if let (Some(ra), Some(rb)) = (pa[k], pb[(k + SPOKES - shift) % SPOKES]) {
                    s += (rb - ra).powi(2);
                }
            }
        }
        s
    };
    let costs: Vec<f64> = (0..SPOKES).map(cost).collect();
    let best = (0..SPOKES).min_by(|&i, &j| costs[i].total_cmp(&costs[j])).unwrap_or(0);
    let (cm, c0, cp) = (costs[(best + SPOKES - 1) % SPOKES], costs[best], costs[(best + 1) % SPOKES]);
    let den = cm - 2.0 * c0 + cp;
    let frac = if den > 0.0 { (0.5 * (cm - cp) / den).clamp(-0.5, 0.5) } else { 0.0 };
    // Profile angles run counter-clockwise in (x, z), which seen from above
    // (y up) is clockwise: a shift of +k spokes is a turn of -k steps.
    let step = std::f64::consts::TAU / SPOKES as f64;
    let turn_xz = (best as f64 + frac) * step;
    let mean =
        |i: usize, of_b: bool| rows.iter().map(|r| if of_b { r.3[i] } else { r.2[i] }).sum::<f64>() / rows.len() as f64;
    let ca = [mean(0, false), mean(1, false)];
    let cb = [mean(0, true), mean(1, true)];
    // b placed on a: turned about its mean axis by the fitted turn, onto a's.
    let t_above = -turn_xz;
    let placed = Mesh {
        positions: b
            .positions
            .iter()
            .map(|p| {
                let q = place([p[0] as f64, p[2] as f64], cb, t_above, ca);
                [q[0] as f32, p[1], q[1] as f32]
            })
            .collect(),
        triangles: b.triangles.clone(),
    };

    // The radial difference along spokes from a's axis at each level.
    let (mut sum, mut count, mut lo, mut hi) = (0.0, 0usize, f64::INFINITY, f64::NEG_INFINITY);
    for (y, la, c, _, _, _) in &rows {
        let Some(lb) = outer(&placed, *y) else { continue };
        for k in 0..SPOKES {
            if let (Some(ra), Some(rb)) = (polygon::ray_exit(la, *c, dir(k)), polygon::ray_exit(&lb, *c, dir(k))) {
                let d = rb - ra;
                sum += d;
                count += 1;
                lo = lo.min(d);
                hi = hi.max(d);
            }
        }
    }
    if count == 0 {
        return Err(fail(messages::MODELS_NO_SPOKE));
    }

    let levels_at: Vec<f64> = match levels_mm {
        Some(l) => l.to_vec(),
        None => (1..).map(|k| 20.0 * k as f64).take_while(|&y| y <= h - 10.0).collect(),
    };
    let mut levels = Vec::new();
    for y in levels_at {
        let (Some(sa), Some(sb)) = (measure::section(&a, y), measure::section(&placed, y)) else { continue };
        let c = polygon::centroid(&sa.outline);
        let diffs: Vec<f64> = (0..SPOKES)
            .filter_map(|k| {
                Some(polygon::ray_exit(&sb.outline, c, dir(k))? - polygon::ray_exit(&sa.outline, c, dir(k))?)
            })
            .collect();
        levels.push(LevelChange {
            height_mm: y,
            tape_circumference_a_mm: sa.tape_circumference_mm,
            tape_circumference_b_mm: sb.tape_circumference_mm,
            tape_circumference_change_mm: sb.tape_circumference_mm - sa.tape_circumference_mm,
            area_a_mm2: sa.area_mm2,
            area_b_mm2: sb.area_mm2,
            area_change_mm2: sb.area_mm2 - sa.area_mm2,
            radial_mean_mm: if diffs.is_empty() { f64::NAN } else { diffs.iter().sum::<f64>() / diffs.len() as f64 },
        });
    }
    let (va, vb) = (measure::volume_mm3(&a), measure::volume_mm3(&b));
    if !(va > 0.0 && vb > 0.0) {
        return Err(fail(messages::MODELS_NO_VOLUME));
    }
    let deg = t_above.to_degrees();
    let placement = Placement { b_base, b_axis: cb, turn: t_above, a_axis: ca };
    let c = Comparison {
        volume_a_ml: va / 1000.0,
        volume_b_ml: vb / 1000.0,
        volume_change_ml: (vb - va) / 1000.0,
        volume_change_pct: 100.0 * (vb - va) / va,
        height_a_mm: ha,
        height_b_mm: hb,
        rotation_deg: (deg + 180.0).rem_euclid(360.0) - 180.0,
        shift_mm: [ca[0] - cb[0], ca[1] - cb[1]],
        radial: Radial { mean_mm: sum / count as f64, min_mm: lo, max_mm: hi, from_mm: from, to_mm: to },
        levels,
    };
    Ok((c, a, placement))
}

/// A model file to compare: an STL (as tomolimb writes it, standing on the
/// turntable plane), or an AOP, stood on its proximal end with the distal
/// end up, as a model on the turntable usually stands. `name` says which
/// (by its extension) and names it in errors. It must be closed: the volume
/// of an open surface means nothing.
pub fn read_model(bytes: &[u8], name: &str) -> Result<Mesh> {
    let m = read_any(bytes, name)?;
    crate::mesh::check_closed(&m).map_err(|_| ReconError::input(name, messages::MODEL_NOT_CLOSED.plain()))?;
    Ok(m)
}

fn read_any(bytes: &[u8], name: &str) -> Result<Mesh> {
    if name.to_ascii_lowercase().ends_with(".aop") {
        let m = crate::aop::to_mesh(&crate::aop::read(bytes, name)?);
        // Upside down: a turn about x, (x, y, z) -> (x, top - y, -z).
        let top = m.positions.iter().map(|p| p[1]).fold(f32::NEG_INFINITY, f32::max);
        return Ok(Mesh {
            positions: m.positions.iter().map(|p| [p[0], top - p[1], -p[2]]).collect(),
            triangles: m.triangles,
        });
    }
    crate::stl::read(bytes, name)
}

/// `compare` as report JSON (compare.json).
pub fn compare_json(a: &Mesh, b: &Mesh, levels_mm: Option<&[f64]>) -> Result<String> {
    let c = compare(a, b, levels_mm)?;
    serde_json::to_string_pretty(&c)
        .map_err(|e| ReconError::reconstruction(format!("the comparison cannot be written ({e})")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_shapes::tube;
    use std::f64::consts::{PI, TAU};
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    const H: f64 = 200.0;

    /// An elliptic limb-like tube (semi-axes 45 x 55 mm, rounded towards
    /// the top), its radii along spokes from its axis grown by `grow` mm,
    /// turned by `turn` radians in (x, z) and centred at `c`.
    fn limb(grow: f64, turn: f64, c: [f64; 2]) -> Mesh {
        tube(400, 720, H, &|y, k| {
            let t = TAU * k as f64 / 720.0;
            let r = radius(y, t) + grow;
            let (s, co) = (t + turn).sin_cos();
            [c[0] + r * co, c[1] + r * s]
        })
    }

    fn scale(y: f64) -> f64 {
        (1.0 - (y / (H + 5.0)).powi(4)).sqrt()
    }

    /// The ellipse's radius along the spoke at angle t.
    fn radius(y: f64, t: f64) -> f64 {
        let (a, b) = (45.0 * scale(y), 55.0 * scale(y));
        a * b / ((b * t.cos()).powi(2) + (a * t.sin()).powi(2)).sqrt()
    }

    /// The exact volume of `limb(grow, ..)`: half the integral of r^2 over
    /// the angle and the height (midpoint rule, far finer than the mesh).
    fn exact_volume(grow: f64) -> f64 {
        let (ny, nt) = (4000, 2000);
        let mut v = 0.0;
        for i in 0..ny {
            let y = (i as f64 + 0.5) * H / ny as f64;
            for j in 0..nt {
                let t = (j as f64 + 0.5) * TAU / nt as f64;
                v += 0.5 * (radius(y, t) + grow).powi(2);
            }
        }
        v * (H / ny as f64) * (TAU / nt as f64)
    }

    #[test]
    fn a_copy_grown_by_2_mm_reads_2_mm_and_its_volume_change() {
        let a = limb(0.0, 0.0, [0.0, 0.0]);
        // Grown by 2 mm (a sock ply), and put back on the turntable turned
        // by 30 degrees and 6 mm off.
        let b = limb(2.0, 30f64.to_radians(), [6.0, -4.0]);
        let c = compare(&a, &b, None).unwrap();
        let exact_pct = 100.0 * (exact_volume(2.0) / exact_volume(0.0) - 1.0);
        eprintln!(
            "grown by 2 mm: radial mean {:.3} mm (min {:.3}, max {:.3}), volume {:+.2}% (exact {exact_pct:+.2}%), turn {:.2} deg, shift {:?}",
            c.radial.mean_mm, c.radial.min_mm, c.radial.max_mm, c.volume_change_pct, c.rotation_deg, c.shift_mm
        );
        assert!((c.radial.mean_mm - 2.0).abs() < 0.02, "{:?}", c.radial);
        assert!(c.radial.min_mm > 1.9 && c.radial.max_mm < 2.1, "{:?}", c.radial);
        assert!((c.volume_change_pct - exact_pct).abs() < 0.5, "{} vs {exact_pct}", c.volume_change_pct);
        // Turned back by 30 degrees (an ellipse fits itself turned half round too).
        let t = c.rotation_deg.rem_euclid(180.0);
        assert!((t - 30.0).abs() < 0.5, "turn {}", c.rotation_deg);
        for l in &c.levels {
            assert!((l.radial_mean_mm - 2.0).abs() < 0.05, "{l:?}");
            // A 2 mm larger ellipse is about 2 pi 2 mm longer round.
            assert!((l.tape_circumference_change_mm - 4.0 * PI).abs() < 0.2, "{l:?}");
            assert!(l.area_change_mm2 > 0.0);
        }
        // Compared with itself, nothing changed.
        let same = compare(&a, &a, None).unwrap();
        assert!(same.radial.mean_mm.abs() < 1e-6 && same.volume_change_ml.abs() < 1e-9, "{same:?}");
    }

    #[test]
    fn the_map_of_a_copy_grown_by_2_mm_reads_2_mm_at_every_vertex() {
        let a = limb(0.0, 0.0, [0.0, 0.0]);
        let b = limb(2.0, 30f64.to_radians(), [6.0, -4.0]);
        // Lifted 3 mm off the plane as given: the map works in b's frame.
        let lifted: Vec<[f32; 3]> = b.positions.iter().map(|p| [p[0], p[1] + 3.0, p[2]]).collect();
        let b = Mesh { positions: lifted, triangles: b.triangles };
        let (c, map) = compare_mapped(&a, &b, None, &b.positions).unwrap();
        assert_eq!(c, compare(&a, &b, None).unwrap());
        assert_eq!(map.len(), b.positions.len());
        // Away from the ends (a tenth of the height each), every vertex.
        let (mut lo, mut hi, mut n) = (f32::INFINITY, f32::NEG_INFINITY, 0);
        for (p, &d) in b.positions.iter().zip(&map) {
            let y = (p[1] - 3.0) as f64;
            if y > 0.1 * H && y < 0.9 * H {
                lo = lo.min(d);
                hi = hi.max(d);
                n += 1;
            }
        }
        eprintln!("map of the 2 mm copy: {n} vertices from {lo:.4} to {hi:.4} mm");
        // The tolerance: the alignment's turn is good to about 0.05 degrees
        // (the fit to the spoke refined by a parabola), which on this ellipse
        // (its radius changes by up to 10 mm per radian) is 0.01 mm; the
        // mesh's chords (720 round) sag 0.001 mm; the interpolation between
        // spokes (half a degree) and between profiles (1 mm) adds under
        // 0.01 mm where the shape is this smooth. 0.05 mm leaves room for all.
        assert!(n > 100_000 && lo > 1.95 && hi < 2.05, "{lo} to {hi}");
        // Every vertex has a number except the ones above a's top.
        let top = measure::height_mm(&a, 0.0) as f32;
        assert!(b.positions.iter().zip(&map).all(|(p, d)| d.is_finite() || p[1] - 3.0 > top - 2.0));
        // Compared with itself: nothing anywhere on the side wall (the base
        // cap's centre, at y = 0, lies 45 mm inside the rim along its spoke:
        // the app greys out the caps, whose normals are vertical).
        let (_, same) = compare_mapped(&a, &a, None, &a.positions).unwrap();
        let worst = a
            .positions
            .iter()
            .zip(&same)
            .filter(|(p, _)| p[1] > 0.0 && (p[1] as f64) < 0.9 * H)
            .map(|(_, d)| d.abs())
            .fold(0f32, f32::max);
        // Only the interpolation between profiles 1 mm apart is left: the
        // radius's second derivative along the height times 1 mm squared over
        // 8, largest where the shape narrows fastest (0.0023 mm measured at
        // nine tenths of the height).
        eprintln!("map of the model against itself: worst {worst:.4} mm on the side wall");
        assert!(worst < 0.005, "{worst}");
    }

    #[test]
    fn an_aop_stands_on_its_proximal_end() {
        let text =
            "AAOP1\nEND COMMENTS\nCYLINDRICAL\nNONE\n0\n4\n90\n3\n0\n0\n10\n20\n1\n1\n1\n1\n5\n5\n5\n5\n5\n5\n5\n5\n";
        let m = read_model(text.as_bytes(), "scan.AOP").unwrap();
        crate::mesh::check_closed(&m).unwrap();
        assert!(measure::volume_mm3(&m) > 0.0);
        // The narrow (distal) slice is now at the top.
        let narrow: Vec<f32> =
            m.positions.iter().filter(|p| p[0].abs() == 1.0 || p[2].abs() == 1.0).map(|p| p[1]).collect();
        assert!(!narrow.is_empty() && narrow.iter().all(|&y| y == 20.0), "{narrow:?}");
        assert!(read_model(b"solid x", "a.stl").is_err());
    }

    #[test]
    fn an_open_model_is_an_error_naming_it() {
        let mut m = limb(0.0, 0.0, [0.0, 0.0]);
        m.triangles.pop();
        let stl = crate::stl::write_binary(&m, "open");
        let e = read_model(&stl, "open.stl").unwrap_err().to_string();
        assert_eq!(
            e,
            "open.stl: is not a closed surface (it has holes or loose edges), so its volume cannot be compared"
        );
    }

    #[test]
    fn a_model_with_nothing_to_compare_is_an_error() {
        let a = limb(0.0, 0.0, [0.0, 0.0]);
        let e = compare(&a, &Mesh::default(), None).unwrap_err().to_string();
        assert_eq!(e, "the models cannot be compared: they do not overlap in height");
    }
}
