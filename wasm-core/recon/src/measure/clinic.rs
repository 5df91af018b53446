//! The levels a prosthetist measures: from a reference landmark (the
//! mid-patellar tendon, MPT, or another) towards the distal end every 20, 30
//! or 40 mm and at every tenth of the length between them, as uFit and the
//! tape do; the residual limb length, the volume below the reference and
//! that of each band between levels. Without a reference, every 20 mm from
//! the turntable up, as before. Which end is distal is given or found from
//! the shape, so "below the reference" runs towards the distal end however
//! the model stood.

use super::levels::{self, Planned, TIP_MM};
use crate::error::{ReconError, Result};
use crate::grid::Mesh;
use crate::messages::{self, Message};
use crate::msg;
use crate::report::{Band, Measurements};
use crate::settings::{DistalEnd, Measuring};

/// The levels' step from a reference when none is chosen (uFit's).
pub const REFERENCE_STEP_MM: f64 = 30.0;
/// The default levels' step from the turntable up.
pub const BASE_STEP_MM: f64 = 20.0;

/// What was measured, with the outline of each level for display, and the
/// warnings about the levels (kept apart so measuring again replaces them).
pub struct Measured {
    pub measurements: Measurements,
    pub outlines: Vec<Vec<[f64; 2]>>,
    pub warnings: Vec<Message>,
}

/// The narrower end is distal: a residual limb tapers to its end, and its
/// proximal cut is its widest part. Compared a sixth of the height in from
/// each end, clear of the tip's rounding and of the base's cap.
pub fn distal_from_shape(mesh: &Mesh, height: f64) -> DistalEnd {
    let area = |y: f64| super::section(mesh, y).map_or(0.0, |s| s.area_mm2);
    if area(height * 5.0 / 6.0) <= area(height / 6.0) {
        DistalEnd::Top
    } else {
        DistalEnd::Bottom
    }
}

/// The levels from a reference at `reference` (mm above the turntable),
/// towards the distal end: every `step` mm from the reference itself down to
/// TIP_MM short of the end, and at each tenth of the length, merged where
/// they coincide. Returns them by distance below the reference.
pub fn reference_levels(reference: f64, length: f64, distal: DistalEnd, step: f64) -> Vec<Planned> {
    let at = |d: f64| match distal {
        DistalEnd::Top => reference + d,
        DistalEnd::Bottom => reference - d,
    };
    let mut out: Vec<Planned> = Vec::new();
    let mut k = 0.0;
    while k * step <= length - TIP_MM {
        let d = k * step;
        out.push(Planned { height_mm: at(d), below_reference_mm: Some(d), percent_of_length: None });
        k += 1.0;
    }
    for tenth in 1..10 {
        let d = length * tenth as f64 / 10.0;
        let pct = Some(10.0 * tenth as f64);
        match out.iter_mut().find(|p| p.below_reference_mm.is_some_and(|b| (b - d).abs() < 1e-6)) {
            Some(p) => p.percent_of_length = pct,
            None => out.push(Planned { height_mm: at(d), below_reference_mm: Some(d), percent_of_length: pct }),
        }
    }
    out.sort_by(|a, b| a.below_reference_mm.unwrap_or(0.0).total_cmp(&b.below_reference_mm.unwrap_or(0.0)));
    out
}

/// Measure `mesh` (closed, standing on y = 0, `height` high, `volume_mm3`
/// inside) as `m` asks. `unseen_above` is the height above which no photo
/// saw the model (`levels::flat_top`).
pub fn measure(
    mesh: &Mesh,
    height: f64,
    volume_mm3: f64,
    unseen_above: Option<f64>,
    m: &Measuring,
) -> Result<Measured> {
    let (distal, distal_source) = match m.distal_end {
        Some(d) => (d, "given"),
        None => (distal_from_shape(mesh, height), "from the shape"),
    };
    let length = match m.reference_mm {
        Some(r) if r >= height => {
            return Err(ReconError::parameter(
                "reference_mm",
                msg!(messages::REFERENCE_ABOVE_MODEL, reference_mm = r, height_mm = height),
            ))
        }
        Some(r) => Some(match distal {
            DistalEnd::Top => height - r,
            DistalEnd::Bottom => r,
        }),
        None => None,
    };
    let below = |y: f64| {
        m.reference_mm.map(|r| match distal {
            DistalEnd::Top => y - r,
            DistalEnd::Bottom => r - y,
        })
    };
    let planned: Vec<Planned> = match (&m.levels_mm, m.reference_mm, length) {
        // Levels typed by hand stay where they were typed.
        (Some(ys), _, _) => ys.iter().map(|&y| Planned { below_reference_mm: below(y), ..Planned::at(y) }).collect(),
        (None, Some(r), Some(len)) => reference_levels(r, len, distal, m.level_step_mm.unwrap_or(REFERENCE_STEP_MM)),
        _ => levels::default_levels(height, m.level_step_mm.unwrap_or(BASE_STEP_MM))
            .into_iter()
            .map(Planned::at)
            .collect(),
    };
    let mut warnings = Vec::new();
    let measured = levels::measure_levels(mesh, height, &planned, unseen_above, &mut warnings);

    let (mut volume_below_reference, mut bands) = (None, Vec::new());
    if let (Some(r), Some(len)) = (m.reference_mm, length) {
        // Volume on the distal side of a plane at height y.
        let distal_of = |y: f64| match distal {
            DistalEnd::Top => volume_mm3 - super::volume_below(mesh, y),
            DistalEnd::Bottom => super::volume_below(mesh, y),
        };
        volume_below_reference = Some(distal_of(r) / 1000.0);
        let mut cuts: Vec<(f64, f64)> = measured
            .levels
            .iter()
            .filter_map(|l| l.below_reference_mm.filter(|&d| d >= 0.0).map(|d| (d, l.height_mm)))
            .collect();
        cuts.sort_by(|a, b| a.0.total_cmp(&b.0));
        cuts.dedup_by(|a, b| (a.0 - b.0).abs() < 1e-9);
        for (i, &(d, y)) in cuts.iter().enumerate() {
            let (d_next, v_next) = cuts.get(i + 1).map_or((len, 0.0), |&(d2, y2)| (d2, distal_of(y2)));
            bands.push(Band {
                from_below_reference_mm: d,
                to_below_reference_mm: d_next,
                volume_ml: (distal_of(y) - v_next) / 1000.0,
            });
        }
        if len <= TIP_MM {
            warnings.push(msg!(messages::REFERENCE_NEAR_END, length_mm = len));
        }
    }
    Ok(Measured {
        measurements: Measurements {
            levels: measured.levels,
            distal_end: distal.name(),
            distal_end_source: distal_source,
            reference_name: m.reference_mm.map(|_| m.reference_name.clone()),
            reference_mm: m.reference_mm,
            level_step_mm: m.reference_mm.map(|_| m.level_step_mm.unwrap_or(REFERENCE_STEP_MM)).or(m.level_step_mm),
            length_mm: length,
            volume_below_reference_ml: volume_below_reference,
            bands,
            side: m.side.name(),
        },
        outlines: measured.outlines,
        warnings,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::settings::Side;
    use crate::test_shapes::revolution;
    use std::f64::consts::PI;
    #[cfg(target_arch = "wasm32")]
    use wasm_bindgen_test::wasm_bindgen_test as test;

    const R: f64 = 50.0;
    const H: f64 = 200.0;

    /// Half an ellipsoid of revolution standing on its flat face: a limb
    /// on its proximal cut, the distal end rounded at the top.
    fn limb() -> Mesh {
        revolution(800, 720, H, &|y| R * (1.0 - (y / H).powi(2)).max(0.0).sqrt())
    }

    /// The same upside down: standing on its distal end... cut flat.
    fn upside_down() -> Mesh {
        revolution(800, 720, H, &|y| R * (1.0 - ((H - y) / H).powi(2)).max(0.0).sqrt())
    }

    /// Exact volume of the half ellipsoid between heights a and b.
    fn exact(a: f64, b: f64) -> f64 {
        let f = |y: f64| PI * R * R * (y - y.powi(3) / (3.0 * H * H));
        f(b) - f(a)
    }

    fn measuring() -> Measuring {
        Measuring {
            levels_mm: None,
            reference_mm: None,
            reference_name: "MPT".into(),
            level_step_mm: None,
            distal_end: None,
            side: Side::None,
            aop_spokes: 72,
            aop_slice_mm: 3.0,
        }
    }

    fn run(mesh: &Mesh, m: &Measuring) -> Result<Measured> {
        let h = crate::measure::height_mm(mesh, 0.0);
        measure(mesh, h, crate::measure::volume_mm3(mesh), None, m)
    }

    #[test]
    fn the_narrower_end_is_distal() {
        assert_eq!(distal_from_shape(&limb(), H), DistalEnd::Top);
        assert_eq!(distal_from_shape(&upside_down(), H), DistalEnd::Bottom);
    }

    #[test]
    fn reference_levels_every_step_and_every_tenth() {
        let p = reference_levels(30.0, 170.0, DistalEnd::Top, 30.0);
        let steps: Vec<f64> =
            p.iter().filter(|l| l.percent_of_length.is_none()).map(|l| l.below_reference_mm.unwrap()).collect();
        assert_eq!(steps, [0.0, 30.0, 60.0, 90.0, 120.0, 150.0]);
        let tenths: Vec<f64> = p.iter().filter_map(|l| l.percent_of_length).collect();
        assert_eq!(tenths, [10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0]);
        for l in &p {
            assert!((l.height_mm - 30.0 - l.below_reference_mm.unwrap()).abs() < 1e-12);
        }
        assert!(p.windows(2).all(|w| w[0].below_reference_mm < w[1].below_reference_mm));
        // A length of 150: the tenths at 30, 60, 90 and 120 mm are step levels too.
        let p = reference_levels(170.0, 150.0, DistalEnd::Bottom, 30.0);
        assert_eq!(p.len(), 5 + 9 - 4);
        let at60 = p.iter().find(|l| l.below_reference_mm == Some(60.0)).unwrap();
        assert_eq!((at60.height_mm, at60.percent_of_length), (110.0, Some(40.0)));
    }

    #[test]
    fn from_the_mpt_towards_a_distal_end_at_the_top() {
        let mesh = limb();
        let m = Measuring { reference_mm: Some(40.0), ..measuring() };
        let got = run(&mesh, &m).unwrap().measurements;
        assert_eq!((got.distal_end, got.distal_end_source), ("top", "from the shape"));
        assert_eq!((got.reference_name.as_deref(), got.level_step_mm), (Some("MPT"), Some(30.0)));
        assert!((got.length_mm.unwrap() - 160.0).abs() < 1e-3, "length {:?}", got.length_mm);
        let v = got.volume_below_reference_ml.unwrap() * 1000.0;
        assert!((v / exact(40.0, H) - 1.0).abs() < 2e-4, "volume below the reference {v} vs {}", exact(40.0, H));
        // Every 30 mm from the reference to 10 mm short of the end, and the tenths.
        let d: Vec<f64> = got.levels.iter().map(|l| l.below_reference_mm.unwrap()).collect();
        assert_eq!(d.iter().filter(|&&x| x % 30.0 == 0.0 && x <= 150.0).count(), 6);
        assert_eq!(got.levels.iter().filter(|l| l.percent_of_length.is_some()).count(), 9);
        for l in &got.levels {
            let y = l.height_mm;
            let r = R * (1.0 - (y / H).powi(2)).sqrt();
            assert!((y - 40.0 - l.below_reference_mm.unwrap()).abs() < 1e-9);
            assert!((l.circumference_mm / (2.0 * PI * r) - 1.0).abs() < 1e-3, "{l:?}");
            // A convex section: the tape reads the outline.
            assert!((l.tape_circumference_mm - l.circumference_mm).abs() < 1e-6 * l.circumference_mm, "{l:?}");
        }
        // The bands tile the length below the reference, each its exact volume.
        assert_eq!(got.bands.len(), got.levels.len());
        let mut sum = 0.0;
        for b in &got.bands {
            let want = exact(40.0 + b.from_below_reference_mm, 40.0 + b.to_below_reference_mm);
            assert!((b.volume_ml * 1000.0 - want).abs() < 2e-4 * exact(0.0, H), "{b:?} vs {want}");
            sum += b.volume_ml * 1000.0;
        }
        assert!((sum - v).abs() < 1e-6 * v);
        assert_eq!(got.bands.last().unwrap().to_below_reference_mm, got.length_mm.unwrap());
    }

    #[test]
    fn from_the_mpt_towards_a_distal_end_at_the_bottom() {
        let mesh = upside_down();
        for m in [
            Measuring { reference_mm: Some(160.0), ..measuring() },
            Measuring { reference_mm: Some(160.0), distal_end: Some(DistalEnd::Bottom), ..measuring() },
        ] {
            let got = run(&mesh, &m).unwrap().measurements;
            assert_eq!(got.distal_end, "bottom");
            assert_eq!(got.length_mm, Some(160.0));
            // The volume below the reference is under it, towards the turntable.
            let v = got.volume_below_reference_ml.unwrap() * 1000.0;
            assert!((v / exact(H - 160.0, H) - 1.0).abs() < 2e-4, "{v}");
            for l in &got.levels {
                assert!((l.height_mm - (160.0 - l.below_reference_mm.unwrap())).abs() < 1e-9, "{l:?}");
            }
            assert_eq!(got.levels.first().map(|l| l.height_mm), Some(160.0));
        }
        let given =
            run(&mesh, &Measuring { reference_mm: Some(160.0), distal_end: Some(DistalEnd::Bottom), ..measuring() });
        assert_eq!(given.unwrap().measurements.distal_end_source, "given");
    }

    #[test]
    fn without_a_reference_the_levels_of_before() {
        let got = run(&limb(), &measuring()).unwrap().measurements;
        let heights: Vec<f64> = got.levels.iter().map(|l| l.height_mm).collect();
        assert_eq!(heights, (1..=9).map(|k| 20.0 * k as f64).collect::<Vec<_>>());
        assert!(got.levels.iter().all(|l| l.below_reference_mm.is_none() && l.percent_of_length.is_none()));
        assert_eq!((got.reference_mm, got.length_mm, got.volume_below_reference_ml), (None, None, None));
        assert!(got.bands.is_empty());
        let got = run(&limb(), &Measuring { level_step_mm: Some(40.0), ..measuring() }).unwrap().measurements;
        assert_eq!(got.levels.iter().map(|l| l.height_mm).collect::<Vec<_>>(), [40.0, 80.0, 120.0, 160.0]);
    }

    #[test]
    fn typed_levels_stay_and_say_where_they_are_below_the_reference() {
        let m = Measuring { levels_mm: Some(vec![100.0, 50.0]), reference_mm: Some(40.0), ..measuring() };
        let got = run(&limb(), &m).unwrap().measurements;
        let d: Vec<_> = got.levels.iter().map(|l| (l.height_mm, l.below_reference_mm)).collect();
        assert_eq!(d, [(100.0, Some(60.0)), (50.0, Some(10.0))]);
        // Bands from the nearest typed level on, to the end.
        assert_eq!(got.bands.iter().map(|b| b.from_below_reference_mm).collect::<Vec<_>>(), [10.0, 60.0]);
    }

    #[test]
    fn a_reference_above_the_model_is_an_error_naming_it() {
        let e = run(&limb(), &Measuring { reference_mm: Some(250.0), ..measuring() }).err().unwrap();
        assert!(e.is_usage());
        assert_eq!(e.to_string(), "reference_mm: is 250 mm above the turntable, but the model is only 200.0 mm high");
    }
}
