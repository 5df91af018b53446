//! wasm-bindgen layer over `recon`: typed arrays and plain JavaScript
//! objects in and out, errors as `CoreError` objects (kind, the setting or
//! photo, one sentence). No algorithm lives here.
//!
//! The objects' TypeScript types are generated from the Rust definitions
//! into web/core/generated/ (tests/generated_types.rs checks them), and the
//! `unchecked_*_type` attributes name them in the .d.ts wasm-bindgen writes,
//! so every call across the boundary is typed end to end.

use recon::calibrate::turntable::DiscEdges;
use recon::decode::{self, DecodePlan, PhotoInfo};
use recon::error::CoreError;
use recon::grid::Grey;
use recon::pipeline;
use recon::radon::{self, Filter, Interpolation, IradonOptions, PlanBytes, PlanCache, PlanKey};
use recon::segment::background::{BackgroundMeta, BackgroundModel};
use recon::segment::{self, ThresholdMode};
use recon::settings::{RawSettings, Settings};
use recon::silhouette::{self, Silhouette, SilhouetteMeta};
use recon::ReconError;
use serde::de::DeserializeOwned;
use serde::Serialize;
use std::cell::{OnceCell, RefCell};
use std::thread::LocalKey;
use ts_rs::TS;
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const TS_TYPES: &'static str = r#"import type { BackgroundMeta, Comparison, CoreError, DecodePlan, DiscEdges, Outlines, Overlays, PhotoInfo, RawSettings, Report, SilhouetteMeta, SliceGrid } from "../../web/core/generated/index.js";"#;

#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(js_namespace = Date)]
    fn now() -> f64;
}

/// Null for None and plain objects for maps, as JSON would give.
const JSON_LIKE: serde_wasm_bindgen::Serializer = serde_wasm_bindgen::Serializer::json_compatible();

/// The error value JavaScript receives (thrown by the generated glue).
fn thrown(e: &CoreError) -> JsValue {
    e.serialize(&JSON_LIKE).unwrap_or_else(|_| JsValue::from_str(&e.message))
}

fn fail(e: ReconError) -> JsValue {
    thrown(&CoreError::from(&e))
}

fn to_js<T: Serialize>(v: &T, what: &str) -> Result<JsValue, JsValue> {
    v.serialize(&JSON_LIKE)
        .map_err(|e| thrown(&CoreError::internal(format!("the {what} could not be passed to JavaScript ({e})"))))
}

/// Values the TypeScript side made itself: a bad one is a bug, not user input.
fn from_js<T: DeserializeOwned>(v: JsValue, what: &str) -> Result<T, JsValue> {
    serde_wasm_bindgen::from_value(v)
        .map_err(|e| thrown(&CoreError::internal(format!("the {what} is not valid ({e})"))))
}

/// Settings come from the user (or a library caller): a bad one is a usage error.
/// Through serde_json's value, since serde-wasm-bindgen reads only a struct's
/// own fields and would let a misspelt setting pass unnoticed.
fn settings_from_js(v: JsValue) -> Result<Settings, JsValue> {
    let invalid = |e: &dyn std::fmt::Display| {
        let m = recon::msg!(recon::messages::SETTINGS_NOT_VALID, detail = e.to_string());
        thrown(&CoreError {
            kind: recon::error::ErrorKind::Usage,
            setting: None,
            photo: None,
            message: m.to_string(),
            key: m.key,
            values: m.values,
        })
    };
    let value: serde_json::Value = serde_wasm_bindgen::from_value(v).map_err(|e| invalid(&e))?;
    let raw: RawSettings = serde_json::from_value(value).map_err(|e| invalid(&e))?;
    Settings::from_raw(raw).map_err(fail)
}

/// The settings alone, before any photo is read.
#[wasm_bindgen(js_name = checkSettings)]
pub fn check_settings(#[wasm_bindgen(unchecked_param_type = "RawSettings")] settings: JsValue) -> Result<(), JsValue> {
    settings_from_js(settings).map(|_| ())
}

/// Enough photos for a reconstruction (the core's own minimum).
#[wasm_bindgen(js_name = checkPhotoCount)]
pub fn check_photo_count(n: usize) -> Result<(), JsValue> {
    pipeline::check_photo_count(n).map_err(fail)
}

/// A photo has the size of the set's first photo (from their headers).
#[wasm_bindgen(js_name = checkSameSize)]
pub fn check_same_size(
    first_name: &str,
    #[wasm_bindgen(unchecked_param_type = "PhotoInfo")] first: JsValue,
    name: &str,
    #[wasm_bindgen(unchecked_param_type = "PhotoInfo")] info: JsValue,
) -> Result<(), JsValue> {
    let first: PhotoInfo = from_js(first, "photo info")?;
    let info: PhotoInfo = from_js(info, "photo info")?;
    pipeline::check_same_size(first_name, &first, name, &info).map_err(fail)
}

/// Headers only: size after orientation, orientation, 35 mm focal length.
#[wasm_bindgen(js_name = probePhoto, unchecked_return_type = "PhotoInfo")]
pub fn probe_photo(bytes: &[u8], name: &str) -> Result<JsValue, JsValue> {
    let info = decode::probe(bytes, name).map_err(fail)?;
    to_js(&info, "photo info")
}

/// Focal length in the photo's pixels from its EXIF 35 mm equivalent, if any.
#[wasm_bindgen(js_name = exifFocalPx)]
pub fn exif_focal_px(
    #[wasm_bindgen(unchecked_param_type = "PhotoInfo")] info: JsValue,
) -> Result<Option<f64>, JsValue> {
    let info: PhotoInfo = from_js(info, "photo info")?;
    Ok(info.focal_35mm.map(|f| recon::camera::focal_px_from_35mm(f, info.width, info.height)))
}

/// The working resolution for a set whose first photo has `info`.
#[wasm_bindgen(js_name = planDecode, unchecked_return_type = "DecodePlan")]
pub fn plan_decode(
    #[wasm_bindgen(unchecked_param_type = "PhotoInfo")] info: JsValue,
    #[wasm_bindgen(unchecked_param_type = "RawSettings")] settings: JsValue,
) -> Result<JsValue, JsValue> {
    let info: PhotoInfo = from_js(info, "photo info")?;
    let settings = settings_from_js(settings)?;
    let plan = decode::plan_decode(&info, &settings).map_err(fail)?;
    to_js(&plan, "decode plan")
}

/// One photo, decoded, reduced, segmented: its silhouette (or why the
/// segmentation failed: on a coloured background the first pass is
/// expected to fail, and the second, against the learned background, is
/// what counts), the working grey image if asked for, and in the first pass
/// a colour thumbnail for learning the background.
#[wasm_bindgen]
pub struct PreparedPhoto {
    p: recon::prepare::Prepared,
    keep_grey: bool,
}

#[wasm_bindgen]
impl PreparedPhoto {
    #[wasm_bindgen(unchecked_return_type = "PhotoInfo")]
    pub fn info(&self) -> Result<JsValue, JsValue> {
        to_js(&self.p.info, "photo info")
    }
    /// The segmentation's error, or null when it worked.
    #[wasm_bindgen(unchecked_return_type = "CoreError | null")]
    pub fn error(&self) -> JsValue {
        match &self.p.silhouette {
            Ok(_) => JsValue::NULL,
            Err(e) => thrown(&CoreError::from(e)),
        }
    }
    fn sil(&self) -> Result<&Silhouette, JsValue> {
        self.p.silhouette.as_ref().map_err(|e| fail(e.clone()))
    }
    /// The silhouette without its pixels (throws the segmentation's error).
    #[wasm_bindgen(unchecked_return_type = "SilhouetteMeta")]
    pub fn silhouette(&self) -> Result<JsValue, JsValue> {
        to_js(&self.sil()?.meta(), "silhouette")
    }
    /// Cropped mask, w x h, 0/1.
    pub fn mask(&self) -> Result<Vec<u8>, JsValue> {
        Ok(self.sil()?.mask.clone())
    }
    /// Cropped signed distance, w x h, pixels, positive inside.
    pub fn sdf(&self) -> Result<Vec<f32>, JsValue> {
        Ok(self.sil()?.sdf.clone())
    }
    /// The image that was segmented (working size), if asked for.
    pub fn grey(&self) -> Option<Vec<u8>> {
        self.keep_grey.then(|| self.p.grey.data.clone())
    }
    /// Colour thumbnail (RGB, interleaved), first pass only.
    pub fn thumbnail(&self) -> Option<Vec<u8>> {
        self.p.thumbnail.as_ref().map(|t| t.data.clone())
    }
    #[wasm_bindgen(js_name = thumbnailWidth)]
    pub fn thumbnail_width(&self) -> usize {
        self.p.thumbnail.as_ref().map_or(0, |t| t.width)
    }
    /// Working pixels per thumbnail pixel.
    #[wasm_bindgen(js_name = thumbnailFactor)]
    pub fn thumbnail_factor(&self) -> usize {
        recon::segment::background::thumb_factor(self.p.grey.width)
    }
    #[wasm_bindgen(js_name = thumbnailHeight)]
    pub fn thumbnail_height(&self) -> usize {
        self.p.thumbnail.as_ref().map_or(0, |t| t.height)
    }
    /// What the photo check measured in this photo (null when the model
    /// was not found in it).
    #[wasm_bindgen(unchecked_return_type = "PhotoMeasures | null")]
    pub fn measures(&self) -> Result<JsValue, JsValue> {
        match &self.p.measures {
            Some(m) => to_js(m, "photo measures"),
            None => Ok(JsValue::NULL),
        }
    }
    /// The turntable's edge points in this photo (u, v per point, NaN where
    /// the photo does not show it), second pass only.
    #[wasm_bindgen(js_name = discPoints)]
    pub fn disc_points(&self) -> Option<Vec<f64>> {
        self.p.disc_points.as_ref().map(|v| v.iter().flat_map(|p| p.unwrap_or([f64::NAN, f64::NAN])).collect())
    }
}

/// The photo check over a set: each photo's measures in photo order (null
/// for a photo the model was not found in), the flags of those with a
/// problem.
#[wasm_bindgen(js_name = checkPhotos, unchecked_return_type = "PhotoFlag[]")]
pub fn check_photos(
    #[wasm_bindgen(unchecked_param_type = "(PhotoMeasures | null)[]")] measures: JsValue,
) -> Result<JsValue, JsValue> {
    let measures: Vec<Option<recon::photo_check::PhotoMeasures>> = from_js(measures, "photo measures")?;
    to_js(&recon::photo_check::check(&measures), "photo check")
}

#[wasm_bindgen(js_name = preparePhoto)]
pub fn prepare_photo(
    bytes: &[u8],
    name: &str,
    #[wasm_bindgen(unchecked_param_type = "DecodePlan")] plan: JsValue,
    threshold: &str,
    keep_grey: bool,
) -> Result<PreparedPhoto, JsValue> {
    let plan: DecodePlan = from_js(plan, "decode plan")?;
    let mode = ThresholdMode::parse(threshold).map_err(fail)?;
    let p = recon::prepare::prepare(bytes, name, &plan, mode).map_err(fail)?;
    Ok(PreparedPhoto { p, keep_grey })
}

/// The background learned from every photo's thumbnail, and the turntable's
/// edges in it when it is in view.
#[wasm_bindgen]
pub struct Background {
    model: BackgroundModel,
    edges: Option<DiscEdges>,
}

#[wasm_bindgen]
impl Background {
    /// Rebuild one from its parts (a worker receives them).
    #[wasm_bindgen(js_name = fromParts)]
    pub fn from_parts(
        #[wasm_bindgen(unchecked_param_type = "BackgroundMeta")] meta: JsValue,
        rgb: Vec<f32>,
        model: Vec<u8>,
        #[wasm_bindgen(unchecked_param_type = "DiscEdges | null")] edges: JsValue,
    ) -> Result<Background, JsValue> {
        let meta: BackgroundMeta = from_js(meta, "background")?;
        let edges: Option<DiscEdges> =
            if edges.is_null() || edges.is_undefined() { None } else { Some(from_js(edges, "turntable edges")?) };
        if rgb.len() != meta.width * meta.height * 3 || model.len() != meta.width * meta.height {
            return Err(thrown(&CoreError::internal("the background's parts do not fit together".to_string())));
        }
        Ok(Background { model: BackgroundModel { meta, rgb, model }, edges })
    }
    #[wasm_bindgen(unchecked_return_type = "BackgroundMeta")]
    pub fn meta(&self) -> Result<JsValue, JsValue> {
        to_js(&self.model.meta, "background")
    }
    pub fn rgb(&self) -> Vec<f32> {
        self.model.rgb.clone()
    }
    pub fn model(&self) -> Vec<u8> {
        self.model.model.clone()
    }
    #[wasm_bindgen(unchecked_return_type = "DiscEdges | null")]
    pub fn edges(&self) -> Result<JsValue, JsValue> {
        match &self.edges {
            Some(e) => to_js(e, "turntable edges"),
            None => Ok(JsValue::NULL),
        }
    }
}

/// Learn the background from the first pass's thumbnails (all one size,
/// concatenated in photo order).
#[wasm_bindgen(js_name = learnBackground)]
pub fn learn_background(
    thumbs: &[u8],
    width: usize,
    height: usize,
    factor: usize,
    names: Vec<String>,
) -> Result<Background, JsValue> {
    let per = width.checked_mul(height).and_then(|n| n.checked_mul(3)).unwrap_or(0);
    if per == 0 || thumbs.len() != per * names.len() {
        return Err(thrown(&CoreError::internal("the thumbnails do not fit their size".to_string())));
    }
    let images: Vec<recon::grid::Rgb> =
        thumbs.chunks_exact(per).map(|d| recon::grid::Rgb { width, height, data: d.to_vec() }).collect();
    let model = recon::segment::background::learn(&images, factor, &names).map_err(fail)?;
    let edges = if model.meta.dark { None } else { recon::calibrate::turntable::find_edges(&model) };
    Ok(Background { model, edges })
}

/// The second pass: a photo segmented against the learned background, and
/// the turntable's edges located in it.
#[wasm_bindgen(js_name = preparePhotoOn)]
pub fn prepare_photo_on(
    bytes: &[u8],
    name: &str,
    #[wasm_bindgen(unchecked_param_type = "DecodePlan")] plan: JsValue,
    keep_grey: bool,
    background: &Background,
    view: usize,
) -> Result<PreparedPhoto, JsValue> {
    let plan: DecodePlan = from_js(plan, "decode plan")?;
    let p = recon::prepare::prepare_on(bytes, name, &plan, &background.model, view, background.edges.as_ref())
        .map_err(fail)?;
    Ok(PreparedPhoto { p, keep_grey })
}

/// Re-segment a working grey image (the app's live threshold preview).
#[wasm_bindgen(js_name = segmentGrey)]
pub fn segment_grey(
    grey: &[u8],
    width: usize,
    height: usize,
    name: &str,
    threshold: &str,
) -> Result<PreparedPhotoSilhouette, JsValue> {
    if width.checked_mul(height) != Some(grey.len()) {
        return Err(fail(ReconError::input(name, format!("grey image size does not match {width} x {height}"))));
    }
    let g = Grey { width, height, data: grey.to_vec() };
    let mode = ThresholdMode::parse(threshold).map_err(fail)?;
    let sil = silhouette::from_grey(&g, mode, name).map_err(fail)?;
    Ok(PreparedPhotoSilhouette { sil })
}

#[wasm_bindgen]
pub struct PreparedPhotoSilhouette {
    sil: Silhouette,
}

#[wasm_bindgen]
impl PreparedPhotoSilhouette {
    #[wasm_bindgen(unchecked_return_type = "SilhouetteMeta")]
    pub fn silhouette(&self) -> Result<JsValue, JsValue> {
        to_js(&self.sil.meta(), "silhouette")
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
/// Per photo, where it placed each of the turntable's edge points.
type PhotoPoints = Vec<Vec<Option<[f64; 2]>>>;

#[wasm_bindgen]
pub struct Job {
    sils: Vec<Silhouette>,
    turntable: Option<(DiscEdges, PhotoPoints)>,
    photo_check: Vec<recon::photo_check::PhotoFlag>,
}

#[wasm_bindgen]
impl Job {
    #[wasm_bindgen(constructor)]
    pub fn new() -> Job {
        Job { sils: Vec::new(), turntable: None, photo_check: Vec::new() }
    }

    /// Add the silhouette of the next photo (in photo order).
    #[wasm_bindgen(js_name = addSilhouette)]
    pub fn add_silhouette(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "SilhouetteMeta")] meta: JsValue,
        mask: Vec<u8>,
        sdf: Vec<f32>,
    ) -> Result<(), JsValue> {
        let meta: SilhouetteMeta = from_js(meta, "silhouette")?;
        self.sils.push(Silhouette::from_parts(meta, mask, sdf).map_err(fail)?);
        Ok(())
    }

    /// The turntable's edges in the learned background, and where each
    /// photo placed them (per photo, u and v per point, NaN where not).
    #[wasm_bindgen(js_name = setTurntable)]
    pub fn set_turntable(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "DiscEdges")] edges: JsValue,
        per_photo: Vec<f64>,
        photos: usize,
    ) -> Result<(), JsValue> {
        let edges: DiscEdges = from_js(edges, "turntable edges")?;
        let n = edges.points().count();
        if photos == 0 || per_photo.len() != photos * n * 2 {
            return Err(thrown(&CoreError::internal("the turntable's points do not fit their count".to_string())));
        }
        let per: Vec<Vec<Option<[f64; 2]>>> = per_photo
            .chunks_exact(n * 2)
            .map(|c| {
                c.chunks_exact(2).map(|q| (q[0].is_finite() && q[1].is_finite()).then_some([q[0], q[1]])).collect()
            })
            .collect();
        self.turntable = Some((edges, per));
        Ok(())
    }

    /// The photo check's flags (from `checkPhotos`), for the report.
    #[wasm_bindgen(js_name = setPhotoCheck)]
    pub fn set_photo_check(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "PhotoFlag[]")] flags: JsValue,
    ) -> Result<(), JsValue> {
        self.photo_check = from_js(flags, "photo check")?;
        Ok(())
    }

    pub fn reconstruct(
        &self,
        #[wasm_bindgen(unchecked_param_type = "PhotoInfo")] info: JsValue,
        #[wasm_bindgen(unchecked_param_type = "DecodePlan")] plan: JsValue,
        #[wasm_bindgen(unchecked_param_type = "RawSettings")] settings: JsValue,
    ) -> Result<Reconstruction, JsValue> {
        let info: PhotoInfo = from_js(info, "photo info")?;
        let plan: DecodePlan = from_js(plan, "decode plan")?;
        let settings = settings_from_js(settings)?;
        let scene = pipeline::Scene {
            turntable: self.turntable.as_ref().map(|(e, per)| recon::calibrate::turntable::combine(e, per)),
            photo_check: self.photo_check.clone(),
        };
        let out = pipeline::reconstruct_with(&self.sils, &info, &plan, &settings, &scene, &now).map_err(fail)?;
        Ok(Reconstruction { out, view: OnceCell::new() })
    }
}

impl Default for Job {
    fn default() -> Self {
        Job::new()
    }
}

/// Section outlines at the report's levels: per level, (x, z) points in mm.
/// Declared for TypeScript only; the value is `pipeline::Output::outlines`.
#[derive(TS)]
pub struct Outlines(pub Vec<Vec<[f64; 2]>>);

/// The reconstructed field's grid, for drawing its horizontal slices.
#[derive(Serialize, TS)]
pub struct SliceGrid {
    pub nx: usize,
    pub ny: usize,
    pub nz: usize,
    /// Node spacing, mm.
    pub spacing: f64,
    /// Position of node (0, 0, 0), mm.
    pub origin: [f64; 3],
}

/// A finished reconstruction: mesh, report, outlines, slices.
#[wasm_bindgen]
pub struct Reconstruction {
    out: pipeline::Output,
    /// The lighter copy drawn instead of a mesh above VIEW_TRIANGLES (made once).
    view: OnceCell<Option<recon::grid::Mesh>>,
}

/// Triangles the 3D view is given at most (the thesis method's field meshes
/// to millions); the STL and the measurements keep the full model.
const VIEW_TRIANGLES: usize = 500_000;

impl Reconstruction {
    fn view(&self) -> &recon::grid::Mesh {
        self.view
            .get_or_init(|| match recon::mesh::for_view(&self.out.mesh, VIEW_TRIANGLES) {
                std::borrow::Cow::Borrowed(_) => None,
                std::borrow::Cow::Owned(m) => Some(m),
            })
            .as_ref()
            .unwrap_or(&self.out.mesh)
    }
}

#[wasm_bindgen]
impl Reconstruction {
    /// Vertex positions of the mesh to draw, x y z per vertex, mm: the model,
    /// or above 500,000 triangles a lighter copy of it (the STL is the full model).
    pub fn positions(&self) -> Vec<f32> {
        self.view().positions.iter().flatten().copied().collect()
    }
    /// Triangle vertex indices of the mesh to draw, counter-clockwise seen from outside.
    pub fn indices(&self) -> Vec<u32> {
        self.view().triangles.iter().flatten().copied().collect()
    }
    #[wasm_bindgen(unchecked_return_type = "Report")]
    pub fn report(&self) -> Result<JsValue, JsValue> {
        to_js(&self.out.report, "report")
    }
    /// Binary STL in millimetres.
    pub fn stl(&self) -> Vec<u8> {
        recon::stl::write_binary(&self.out.mesh, "tomolimb model, millimetres")
    }
    #[wasm_bindgen(unchecked_return_type = "Outlines")]
    pub fn outlines(&self) -> Result<JsValue, JsValue> {
        to_js(&self.out.outlines, "outlines")
    }
    /// Measure the model again with other measuring settings (a reference
    /// level clicked on the model, the other end distal, another step):
    /// `report()` and `outlines()` give the new measurements after it.
    pub fn remeasure(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "RawSettings")] settings: JsValue,
    ) -> Result<(), JsValue> {
        let settings = settings_from_js(settings)?;
        pipeline::remeasure(&mut self.out, &settings.measuring).map_err(fail)
    }
    /// The model as an AOP file (AAOP1, cylindrical) for CAD/CAM, with the
    /// settings' side, spokes and slice spacing and the measurements'
    /// distal end.
    pub fn aop(
        &self,
        #[wasm_bindgen(unchecked_param_type = "RawSettings")] settings: JsValue,
    ) -> Result<String, JsValue> {
        let settings = settings_from_js(settings)?;
        pipeline::aop_file(&self.out, &settings.measuring).map_err(fail)
    }
    /// Lines to draw on the photos: the base line and the turntable's rim,
    /// in photo pixels.
    #[wasm_bindgen(unchecked_return_type = "Overlays")]
    pub fn overlays(&self) -> Result<JsValue, JsValue> {
        to_js(&self.out.overlays, "overlays")
    }
    #[wasm_bindgen(js_name = sliceGrid, unchecked_return_type = "SliceGrid")]
    pub fn slice_grid(&self) -> Result<JsValue, JsValue> {
        let f = &self.out.field;
        to_js(&SliceGrid { nx: f.nx, ny: f.ny, nz: f.nz, spacing: f.spacing, origin: f.origin }, "slice grid")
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

fn thetas_ok(thetas: &[f64]) -> Result<(), JsValue> {
    if thetas.iter().any(|t| !t.is_finite()) {
        return Err(fail(ReconError::parameter("thetas", "every angle must be a finite number of degrees")));
    }
    Ok(())
}

/// scikit-image's radon: image size x size (row-major) to a sinogram of
/// n_det x n_angles (one row per detector).
#[wasm_bindgen]
pub fn radon(image: &[f64], size: usize, thetas_deg: &[f64], circle: bool) -> Result<Vec<f64>, JsValue> {
    thetas_ok(thetas_deg)?;
    radon::radon(image, size, thetas_deg, circle).map(|(s, _)| s).map_err(fail)
}

fn iradon_options(
    filter: &str,
    interpolation: &str,
    circle: bool,
    output_size: usize,
) -> Result<IradonOptions, JsValue> {
    Ok(IradonOptions {
        filter: Filter::parse(filter).map_err(fail)?,
        interpolation: Interpolation::parse(interpolation).map_err(fail)?,
        circle,
        output_size: (output_size > 0).then_some(output_size),
    })
}

// Plans prepared by their parameters and kept between calls: a library
// caller's loop over slices pays for the filter, the FFT plans and the
// tables once. A few of each, within a memory budget.
thread_local! {
    static IRADON_PLANS: RefCell<PlanCache<radon::CallPlan>> = const { RefCell::new(PlanCache::new(4, 64 << 20)) };
    static STACK_PLANS: RefCell<PlanCache<radon::FbpPlan>> = const { RefCell::new(PlanCache::new(4, 64 << 20)) };
}

/// The plan `cache` keeps for these parameters (made by `make` when it has
/// none), given to `run`: the one lookup of `iradon` and `iradonStack`.
fn with_plan<P: PlanBytes, R>(
    cache: &'static LocalKey<RefCell<PlanCache<P>>>,
    make: fn(usize, &[f64], &IradonOptions) -> recon::Result<P>,
    n_det: usize,
    thetas_deg: &[f64],
    (filter, interpolation, circle, output_size): (&str, &str, bool, usize),
    run: impl FnOnce(&mut P) -> Result<R, JsValue>,
) -> Result<R, JsValue> {
    thetas_ok(thetas_deg)?;
    let opts = iradon_options(filter, interpolation, circle, output_size)?;
    cache.with_borrow_mut(|cache| {
        // The plan first: it refuses an empty detector or no angles.
        run(cache.get(PlanKey::new(n_det, thetas_deg, &opts), || make(n_det, thetas_deg, &opts)).map_err(fail)?)
    })
}

/// scikit-image's iradon. `output_size` 0 means scikit-image's default.
/// The reference (recon::radon::iradon) to f64 precision: linear inside the
/// detector runs the fast loop (within 1e-12), anything else is bit for bit.
#[wasm_bindgen]
pub fn iradon(
    sinogram: &[f64],
    n_det: usize,
    thetas_deg: &[f64],
    filter: &str,
    interpolation: &str,
    circle: bool,
    output_size: usize,
) -> Result<Vec<f64>, JsValue> {
    let options = (filter, interpolation, circle, output_size);
    with_plan(&IRADON_PLANS, radon::CallPlan::new, n_det, thetas_deg, options, |plan| {
        let o = plan.output_size();
        let mut out = vec![0.0; o * o];
        plan.reconstruct(sinogram, &mut out).map_err(fail)?;
        Ok(out)
    })
}

/// A stack of slices with one geometry (the thesis's 232 rows): sinograms
/// n_slices x n_det x n_angles in, slices n_slices x size x size out, one
/// filter and FFT plan for all (kept for the next call). f32, like the
/// reconstruction itself: equal to `iradon` to f32 precision.
#[wasm_bindgen(js_name = iradonStack)]
#[allow(clippy::too_many_arguments)]
pub fn iradon_stack(
    sinograms: &[f32],
    n_slices: usize,
    n_det: usize,
    thetas_deg: &[f64],
    filter: &str,
    interpolation: &str,
    circle: bool,
    output_size: usize,
) -> Result<Vec<f32>, JsValue> {
    let options = (filter, interpolation, circle, output_size);
    with_plan(&STACK_PLANS, radon::FbpPlan::new, n_det, thetas_deg, options, |plan| {
        let per = n_det * thetas_deg.len();
        if n_slices.checked_mul(per) != Some(sinograms.len()) {
            return Err(fail(ReconError::parameter(
                "sinograms",
                format!(
                    "{} values do not make {n_slices} sinograms of {n_det} x {}",
                    sinograms.len(),
                    thetas_deg.len()
                ),
            )));
        }
        let o = plan.output_size();
        let total = n_slices.checked_mul(o * o).filter(|&t| t <= MAX_STACK_VALUES).ok_or_else(|| {
            fail(ReconError::parameter(
                "sinograms",
                format!(
                    "{n_slices} slices of {o} x {o} are more than the {} million values one call may return",
                    MAX_STACK_VALUES / 1_000_000
                ),
            ))
        })?;
        let mut out = vec![0f32; total];
        // Several slices at a time share the positions (the same bits as one by one).
        plan.reconstruct_stack(sinograms, &mut out).map_err(fail)?;
        Ok(out)
    })
}

/// Values one iradonStack call may return (256 MB of f32): more is split
/// into several calls (the library's iradonStack does, over its workers).
const MAX_STACK_VALUES: usize = 64_000_000;

/// scikit-image's threshold_otsu on 8-bit grey values.
#[wasm_bindgen(js_name = otsuThreshold)]
pub fn otsu_threshold(grey: &[u8]) -> f64 {
    segment::otsu_threshold(grey)
}

/// Read an STL (binary or ASCII) into positions + indices, for the app's
/// viewer of the bundled sample's truth and for tests.
#[wasm_bindgen(js_name = readStl)]
pub fn read_stl(bytes: &[u8], name: &str) -> Result<StlMesh, JsValue> {
    let mesh = recon::stl::read(bytes, name).map_err(fail)?;
    let closed = recon::mesh::check_closed(&mesh).is_ok();
    let volume_ml = recon::measure::volume_mm3(&mesh) / 1000.0;
    Ok(StlMesh { mesh, closed, volume_ml })
}

/// Compare an earlier model `a` with a later one `b` (each an STL or AOP
/// file's bytes, named by its file name): compare.json's text.
#[wasm_bindgen(js_name = compareModels)]
pub fn compare_models(
    a: &[u8],
    a_name: &str,
    b: &[u8],
    b_name: &str,
    levels_mm: Option<Vec<f64>>,
) -> Result<String, JsValue> {
    let ma = recon::compare::read_model(a, a_name).map_err(fail)?;
    let mb = recon::compare::read_model(b, b_name).map_err(fail)?;
    recon::compare::compare_json(&ma, &mb, levels_mm.as_deref()).map_err(fail)
}

/// `compareModels` for the app: the comparison, and the colour map's
/// numbers: at each point of `points` (x y z per point, in `b`'s frame: the
/// vertices of the model the app draws) the signed radial difference to `a`
/// in mm, positive where `b` grew (NaN where `a` has no section there).
#[wasm_bindgen(js_name = compareMapped)]
pub fn compare_mapped(
    a: &[u8],
    a_name: &str,
    b: &[u8],
    b_name: &str,
    points: &[f32],
    levels_mm: Option<Vec<f64>>,
) -> Result<Compared, JsValue> {
    let ma = recon::compare::read_model(a, a_name).map_err(fail)?;
    let mb = recon::compare::read_model(b, b_name).map_err(fail)?;
    let pts: Vec<[f32; 3]> = points.chunks_exact(3).map(|p| [p[0], p[1], p[2]]).collect();
    let (comparison, radial) = recon::compare::compare_mapped(&ma, &mb, levels_mm.as_deref(), &pts).map_err(fail)?;
    Ok(Compared { comparison, radial })
}

#[wasm_bindgen]
pub struct Compared {
    comparison: recon::compare::Comparison,
    radial: Vec<f32>,
}

#[wasm_bindgen]
impl Compared {
    /// compare.json's object.
    #[wasm_bindgen(unchecked_return_type = "Comparison")]
    pub fn comparison(&self) -> Result<JsValue, JsValue> {
        to_js(&self.comparison, "comparison")
    }
    /// Per point, b minus a along a's spoke, mm.
    pub fn radial(&self) -> Vec<f32> {
        self.radial.clone()
    }
}

/// An AOP file (from a CAD/CAM system or a scanner) as a closed mesh in
/// tomolimb's frame: y up, the distal end at y = 0.
#[wasm_bindgen(js_name = readAop)]
pub fn read_aop(bytes: &[u8], name: &str) -> Result<StlMesh, JsValue> {
    let a = recon::aop::read(bytes, name).map_err(fail)?;
    let mesh = recon::aop::to_mesh(&a);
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
