//! [`CallPlan`]: what the library's per-call `iradon` keeps for a geometry.
//! Linear interpolation inside the detector (the thesis geometry, and
//! scikit-image's defaults with `circle`) runs the fast loop of
//! [`super::FbpPlan`] in f64: opposite views share one column, a pixel and its
//! point mirror share one position, so a call costs about a sixth of the
//! reference's loop. Its sums run in another order than the reference's,
//! so it agrees with it to about 1e-15 of the image's range, not bit for bit
//! (`tests/fbp_plan.rs` holds it within 1e-12). Every other case is
//! [`IradonPlan`], bit for bit the reference.

use super::cache::PlanBytes;
use super::exact::IradonPlan;
use super::plan::{fast_geometry, FbpPlanOf};
use super::{Geometry, IradonOptions};
use crate::error::Result;

pub enum CallPlan {
    // Both boxed: a few hundred bytes of fields each, kept in a cache.
    Fast(Box<FbpPlanOf<f64>>),
    Exact(Box<IradonPlan>),
}

impl CallPlan {
    pub fn new(n_det: usize, thetas_deg: &[f64], opts: &IradonOptions) -> Result<CallPlan> {
        let g = Geometry::new(n_det, thetas_deg, opts)?;
        Ok(if fast_geometry(&g, opts) {
            CallPlan::Fast(Box::new(FbpPlanOf::new(n_det, thetas_deg, opts)?))
        } else {
            CallPlan::Exact(Box::new(IradonPlan::new(n_det, thetas_deg, opts)?))
        })
    }

    pub fn output_size(&self) -> usize {
        match self {
            CallPlan::Fast(p) => p.output_size(),
            CallPlan::Exact(p) => p.output_size(),
        }
    }

    /// Whether this is the fast loop (else bit for bit the reference).
    pub fn is_fast(&self) -> bool {
        matches!(self, CallPlan::Fast(_))
    }

    /// One `n_det x n_angles` row-major sinogram into `out` (`output_size^2`).
    pub fn reconstruct(&mut self, sinogram: &[f64], out: &mut [f64]) -> Result<()> {
        match self {
            CallPlan::Fast(p) => p.reconstruct(sinogram, out),
            CallPlan::Exact(p) => p.reconstruct(sinogram, out),
        }
    }
}

impl PlanBytes for CallPlan {
    fn bytes(&self) -> usize {
        match self {
            CallPlan::Fast(p) => p.bytes(),
            CallPlan::Exact(p) => p.bytes(),
        }
    }
}
