//! wasm-bindgen layer over `recon`: typed arrays and JSON strings in, typed
//! arrays and JSON strings out, errors as `JsError` carrying recon's
//! one-sentence messages. No algorithm lives here.
//!
//! The error message starts with "usage: " when the cause is a parameter
//! (the command line exits 2), so JavaScript can tell the two apart.

use recon::decode::{self, DecodePlan, PhotoInfo};
use recon::grid::Grey;
use recon::pipeline;
use recon::radon::{self, Filter, Interpolation, IradonOptions};
use recon::segment::{self, ThresholdMode};
use recon::settings::Settings;
use recon::silhouette::{self, Silhouette, SilhouetteMeta};
use recon::ReconError;
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = Date)]
    fn now() -> f64;
}

fn js_err(e: ReconError) -> JsError {
    if e.is_usage() {
        JsError::new(&format!("usage: {e}"))
    } else {
        JsError::new(&e.to_string())
    }
}

fn json_err(what: &str, e: serde_json::Error) -> JsError {
    JsError::new(&format!("internal error: {what} is not valid JSON ({e})"))
}

/// Headers only: size after orientation, orientation, 35 mm focal length.
#[wasm_bindgen(js_name = probePhoto)]
pub fn probe_photo(bytes: &[u8], name: &str) -> Result<String, JsError> {
    let info = decode::probe(bytes, name).map_err(js_err)?;
    serde_json::to_string(&info).map_err(|e| json_err("photo info", e))
}

/// The working resolution for a set whose first photo has `info_json`.
#[wasm_bindgen(js_name = planDecode)]
pub fn plan_decode(info_json: &str, settings_json: &str) -> Result<String, JsError> {
    let info: PhotoInfo = serde_json::from_str(info_json).map_err(|e| json_err("photo info", e))?;
    let settings = Settings::from_json(settings_json).map_err(js_err)?;
    let plan = decode::plan_decode(&info, &settings).map_err(js_err)?;
    serde_json::to_string(&plan).map_err(|e| json_err("decode plan", e))
}

/// One photo, decoded, reduced, segmented: its silhouette (and optionally
/// the working grey image for the app's preview).
#[wasm_bindgen]
pub struct PreparedPhoto {
    info: PhotoInfo,
    sil: Silhouette,
    grey: Option<Grey>,
}

#[wasm_bindgen]
impl PreparedPhoto {
    /// JSON: { info, silhouette } (silhouette without its pixels).
    #[wasm_bindgen(js_name = metaJson)]
    pub fn meta_json(&self) -> Result<String, JsError> {
        #[derive(serde::Serialize)]
        struct Meta<'a> {
            info: &'a PhotoInfo,
            silhouette: SilhouetteMeta,
        }
        serde_json::to_string(&Meta { info: &self.info, silhouette: self.sil.meta() }).map_err(|e| json_err("meta", e))
    }
    /// Cropped mask, w x h, 0/1.
    pub fn mask(&self) -> Vec<u8> {
        self.sil.mask.clone()
    }
    /// Cropped signed distance, w x h, pixels, positive inside.
    pub fn sdf(&self) -> Vec<f32> {
        self.sil.sdf.clone()
    }
    /// Working grey image (width x height of the silhouette), if asked for.
    pub fn grey(&self) -> Option<Vec<u8>> {
        self.grey.as_ref().map(|g| g.data.clone())
    }
}

#[wasm_bindgen(js_name = preparePhoto)]
pub fn prepare_photo(
    bytes: &[u8],
    name: &str,
    plan_json: &str,
    threshold: &str,
    keep_grey: bool,
) -> Result<PreparedPhoto, JsError> {
    let plan: DecodePlan = serde_json::from_str(plan_json).map_err(|e| json_err("decode plan", e))?;
    let mode = ThresholdMode::parse(threshold).map_err(js_err)?;
    let (info, grey) = decode::decode_planned(bytes, name, &plan).map_err(js_err)?;
    let sil = silhouette::from_grey(&grey, mode, name).map_err(js_err)?;
    Ok(PreparedPhoto { info, sil, grey: keep_grey.then_some(grey) })
}

/// Re-segment a working grey image (the app's live threshold preview).
#[wasm_bindgen(js_name = segmentGrey)]
pub fn segment_grey(
    grey: &[u8],
    width: usize,
    height: usize,
    name: &str,
    threshold: &str,
) -> Result<PreparedPhotoSilhouette, JsError> {
    if width.checked_mul(height) != Some(grey.len()) {
        return Err(JsError::new(&format!("{name}: grey image size does not match {width} x {height}")));
    }
    let g = Grey { width, height, data: grey.to_vec() };
    let mode = ThresholdMode::parse(threshold).map_err(js_err)?;
    let sil = silhouette::from_grey(&g, mode, name).map_err(js_err)?;
    Ok(PreparedPhotoSilhouette { sil })
}

#[wasm_bindgen]
pub struct PreparedPhotoSilhouette {
    sil: Silhouette,
}

#[wasm_bindgen]
impl PreparedPhotoSilhouette {
    #[wasm_bindgen(js_name = metaJson)]
    pub fn meta_json(&self) -> Result<String, JsError> {
        serde_json::to_string(&self.sil.meta()).map_err(|e| json_err("meta", e))
    }
    pub fn mask(&self) -> Vec<u8> {
        self.sil.mask.clone()
    }
    pub fn sdf(&self) -> Vec<f32> {
        self.sil.sdf.clone()
    }
}

/// The silhouettes of one reconstruction, added one by one as the photo
/// workers finish, then reconstructed.
#[wasm_bindgen]
pub struct Job {
    sils: Vec<Silhouette>,
}

#[wasm_bindgen]
impl Job {
    #[wasm_bindgen(constructor)]
    pub fn new() -> Job {
        Job { sils: Vec::new() }
    }

    /// Add the silhouette of the next photo (in photo order).
    #[wasm_bindgen(js_name = addSilhouette)]
    pub fn add_silhouette(&mut self, meta_json: &str, mask: Vec<u8>, sdf: Vec<f32>) -> Result<(), JsError> {
        let meta: SilhouetteMeta = serde_json::from_str(meta_json).map_err(|e| json_err("silhouette", e))?;
        self.sils.push(Silhouette::from_parts(meta, mask, sdf).map_err(js_err)?);
        Ok(())
    }

    pub fn reconstruct(
        &self,
        info_json: &str,
        plan_json: &str,
        settings_json: &str,
    ) -> Result<Reconstruction, JsError> {
        let info: PhotoInfo = serde_json::from_str(info_json).map_err(|e| json_err("photo info", e))?;
        let plan: DecodePlan = serde_json::from_str(plan_json).map_err(|e| json_err("decode plan", e))?;
        let settings = Settings::from_json(settings_json).map_err(js_err)?;
        let out = pipeline::reconstruct(&self.sils, &info, &plan, &settings, &now).map_err(js_err)?;
        Ok(Reconstruction { out })
    }
}

impl Default for Job {
    fn default() -> Self {
        Job::new()
    }
}

/// A finished reconstruction: mesh, report, outlines, slices.
#[wasm_bindgen]
pub struct Reconstruction {
    out: pipeline::Output,
}

#[wasm_bindgen]
impl Reconstruction {
    /// Vertex positions, x y z per vertex, mm.
    pub fn positions(&self) -> Vec<f32> {
        self.out.mesh.positions.iter().flatten().copied().collect()
    }
    /// Triangle vertex indices, counter-clockwise seen from outside.
    pub fn indices(&self) -> Vec<u32> {
        self.out.mesh.triangles.iter().flatten().copied().collect()
    }
    #[wasm_bindgen(js_name = reportJson)]
    pub fn report_json(&self) -> Result<String, JsError> {
        serde_json::to_string(&self.out.report).map_err(|e| json_err("report", e))
    }
    /// Binary STL in millimetres.
    pub fn stl(&self) -> Vec<u8> {
        recon::stl::write_binary(&self.out.mesh, "tomolimb model, millimetres")
    }
    /// Section outlines at the report's levels: JSON [[[x, z], ...], ...].
    #[wasm_bindgen(js_name = outlinesJson)]
    pub fn outlines_json(&self) -> Result<String, JsError> {
        serde_json::to_string(&self.out.outlines).map_err(|e| json_err("outlines", e))
    }
    /// Number of horizontal slices of the reconstructed field.
    #[wasm_bindgen(js_name = sliceCount)]
    pub fn slice_count(&self) -> usize {
        self.out.field.ny
    }
    /// JSON { nx, nz, spacing, origin } of the slice grid.
    #[wasm_bindgen(js_name = sliceGridJson)]
    pub fn slice_grid_json(&self) -> String {
        let f = &self.out.field;
        format!(
            "{{\"nx\":{},\"ny\":{},\"nz\":{},\"spacing\":{},\"origin\":[{},{},{}]}}",
            f.nx, f.ny, f.nz, f.spacing, f.origin[0], f.origin[1], f.origin[2]
        )
    }
    /// Slice iy of the field (nx x nz, row = z index), mm, positive inside.
    pub fn slice(&self, iy: usize) -> Vec<f32> {
        let f = &self.out.field;
        if iy >= f.ny {
            return Vec::new();
        }
        let mut out = Vec::with_capacity(f.nx * f.nz);
        for k in 0..f.nz {
            let i = f.index(0, iy, k);
            out.extend_from_slice(&f.data[i..i + f.nx]);
        }
        out
    }
}

fn thetas_ok(thetas: &[f64]) -> Result<(), JsError> {
    if thetas.iter().any(|t| !t.is_finite()) {
        return Err(JsError::new("usage: thetas: every angle must be a finite number of degrees"));
    }
    Ok(())
}

/// scikit-image's radon: image size x size (row-major) to a sinogram of
/// n_det x n_angles (one row per detector).
#[wasm_bindgen]
pub fn radon(image: &[f64], size: usize, thetas_deg: &[f64], circle: bool) -> Result<Vec<f64>, JsError> {
    thetas_ok(thetas_deg)?;
    radon::radon(image, size, thetas_deg, circle).map(|(s, _)| s).map_err(js_err)
}

/// scikit-image's iradon. `output_size` 0 means scikit-image's default.
#[wasm_bindgen]
pub fn iradon(
    sinogram: &[f64],
    n_det: usize,
    thetas_deg: &[f64],
    filter: &str,
    interpolation: &str,
    circle: bool,
    output_size: usize,
) -> Result<Vec<f64>, JsError> {
    thetas_ok(thetas_deg)?;
    let opts = IradonOptions {
        filter: Filter::parse(filter).map_err(js_err)?,
        interpolation: Interpolation::parse(interpolation).map_err(js_err)?,
        circle,
        output_size: (output_size > 0).then_some(output_size),
    };
    radon::iradon(sinogram, n_det, thetas_deg, &opts).map(|(img, _)| img).map_err(js_err)
}

/// A stack of slices with one geometry (the thesis's 232 rows): sinograms
/// n_slices x n_det x n_angles in, slices n_slices x size x size out, one
/// filter and FFT plan for all. f32, like the reconstruction itself.
#[wasm_bindgen(js_name = iradonStack)]
pub fn iradon_stack(
    sinograms: &[f32],
    n_slices: usize,
    n_det: usize,
    thetas_deg: &[f64],
    filter: &str,
) -> Result<Vec<f32>, JsError> {
    thetas_ok(thetas_deg)?;
    let per = n_det.saturating_mul(thetas_deg.len());
    if n_slices.checked_mul(per) != Some(sinograms.len()) {
        return Err(JsError::new(&format!(
            "usage: sinograms: {} values do not make {n_slices} sinograms of {n_det} x {}",
            sinograms.len(),
            thetas_deg.len()
        )));
    }
    let opts = IradonOptions { filter: Filter::parse(filter).map_err(js_err)?, ..IradonOptions::default() };
    let mut plan = radon::FbpPlan::new(n_det, thetas_deg, &opts).map_err(js_err)?;
    let o = plan.output_size();
    let mut out = vec![0f32; n_slices * o * o];
    for (sino, slice) in sinograms.chunks_exact(per).zip(out.chunks_exact_mut(o * o)) {
        plan.reconstruct(sino, slice).map_err(js_err)?;
    }
    Ok(out)
}

/// scikit-image's threshold_otsu on 8-bit grey values.
#[wasm_bindgen(js_name = otsuThreshold)]
pub fn otsu_threshold(grey: &[u8]) -> f64 {
    segment::otsu_threshold(grey)
}

/// Read an STL (binary or ASCII) into positions + indices, for the app's
/// viewer of the bundled sample's truth and for tests.
#[wasm_bindgen(js_name = readStl)]
pub fn read_stl(bytes: &[u8], name: &str) -> Result<StlMesh, JsError> {
    let mesh = recon::stl::read(bytes, name).map_err(js_err)?;
    let closed = recon::mesh::check_closed(&mesh).is_ok();
    let volume_ml = recon::measure::volume_mm3(&mesh) / 1000.0;
    Ok(StlMesh { mesh, closed, volume_ml })
}

#[wasm_bindgen]
pub struct StlMesh {
    mesh: recon::grid::Mesh,
    closed: bool,
    volume_ml: f64,
}

#[wasm_bindgen]
impl StlMesh {
    pub fn positions(&self) -> Vec<f32> {
        self.mesh.positions.iter().flatten().copied().collect()
    }
    pub fn indices(&self) -> Vec<u32> {
        self.mesh.triangles.iter().flatten().copied().collect()
    }
    #[wasm_bindgen(getter)]
    pub fn closed(&self) -> bool {
        self.closed
    }
    #[wasm_bindgen(getter, js_name = volumeMl)]
    pub fn volume_ml(&self) -> f64 {
        self.volume_ml
    }
}
