//! Measuring the kept model again with other measuring settings: a
//! reference set by clicking the model, the other end distal. Only the
//! measurements, the outlines and the level warnings change; the rest of
//! the report is the build's.

use super::Output;
use crate::aop::{self, ExportOptions};
use crate::error::Result;
use crate::measure::clinic;
use crate::messages::Message;
use crate::settings::{DistalEnd, Measuring};

/// What measuring the kept model again needs besides the mesh.
pub struct Remeasure {
    unseen_above: Option<f64>,
    volume_mm3: f64,
    /// The warnings the last measurement added to the report's.
    level_warnings: Vec<Message>,
}

impl Remeasure {
    pub(super) fn new(unseen_above: Option<f64>, volume_mm3: f64, level_warnings: Vec<Message>) -> Self {
        Remeasure { unseen_above, volume_mm3, level_warnings }
    }
}

/// Measure the model again with other measuring settings (a reference set
/// by clicking the model, the other end distal), replacing the report's
/// measurements, the outlines and the level warnings, in place.
pub fn remeasure(out: &mut Output, measuring: &Measuring) -> Result<()> {
    let height = out.report.height_mm;
    let m = clinic::measure(&out.mesh, height, out.again.volume_mm3, out.again.unseen_above, measuring)?;
    let w = &mut out.report.messages;
    let at = w.iter().position(|x| out.again.level_warnings.contains(x)).unwrap_or(w.len());
    w.retain(|x| !out.again.level_warnings.contains(x));
    let at = at.min(w.len());
    w.splice(at..at, m.warnings.iter().cloned());
    out.report.warnings = w.iter().map(ToString::to_string).collect();
    out.report.measurements = m.measurements;
    out.outlines = m.outlines;
    out.again.level_warnings = m.warnings;
    Ok(())
}

/// The model as an AOP file, as `measuring` asks (spokes, slice spacing,
/// side), with the distal end the report's measurements found or were
/// given, and the reference level said in its comments.
pub fn aop_file(out: &Output, measuring: &Measuring) -> Result<String> {
    let m = &out.report.measurements;
    let distal = if m.distal_end == DistalEnd::Bottom.name() { DistalEnd::Bottom } else { DistalEnd::Top };
    let opts = ExportOptions {
        spokes: measuring.aop_spokes,
        slice_mm: measuring.aop_slice_mm,
        side: measuring.side,
        distal,
        reference: m
            .reference_mm
            .map(|r| (m.reference_name.clone().unwrap_or_else(|| measuring.reference_name.clone()), r)),
    };
    Ok(aop::write(&aop::from_mesh(&out.mesh, &opts)?.aop))
}
