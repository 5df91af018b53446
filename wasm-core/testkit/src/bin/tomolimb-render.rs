//! tomolimb-render: render turntable photos of a known solid and write the
//! exact truth beside them. See `--help`.

use recon::camera::{focal_px_from_35mm, Camera, Direction, Projection};
use recon::error::ReconError;
use std::collections::HashMap;
use std::path::PathBuf;
use std::process::ExitCode;
use testkit::encode::{
    encode_jpeg, encode_jpeg_photo, encode_png, encode_png_photo, focal_35mm_from_px, ExifInfo, Photo,
};
use testkit::solid::{prepare_limb, PrepareOptions};
use testkit::truth::{truth, Truth};
use testkit::{render_view, render_view_rgb, tint, Cylinder, Ellipsoid, Frustum, Light, RenderSettings, Solid};

const USAGE: &str = "usage: tomolimb-render (--shape cylinder:r=50,h=300[,x=,z=] | frustum:r0=,r1=,h= | ellipsoid:rx=,ry=,rz= | --stl FILE --scale-mm 381 [--margin-mm 5] [--yaw-deg 0])
    [--views 36] [--distance-mm 750 | --orthographic] [--camera-height-mm H (default: half the solid's height)]
    [--focal-px F | --focal-35mm F35 (default 28) | --mm-per-px M (at the axis)] [--width 4000] [--height 3000]
    [--axis-offset-mm 0] [--tilt-deg 0] [--direction ccw|cw] [--light front|side|left|right] [--ambient 0.15] [--albedo 0.8]
    [--background 12] [--noise 0] [--blur 0] [--supersample 4] [--format jpg|png] [--quality 90] [--orientation 1|6|8]
    [--colour grey|plaster|skin] [--levels-mm 20,40,...] [--seed 1] [--threads 0] --out DIR";

enum Fail {
    Usage(String),
    Input(String),
}

impl From<ReconError> for Fail {
    fn from(e: ReconError) -> Self {
        if e.is_usage() {
            Fail::Usage(e.to_string())
        } else {
            Fail::Input(e.to_string())
        }
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "--help" || a == "-h") {
        println!("{USAGE}");
        return ExitCode::SUCCESS;
    }
    match run(&args) {
        Ok(line) => {
            println!("{line}");
            ExitCode::SUCCESS
        }
        Err(Fail::Usage(m)) => {
            eprintln!("tomolimb-render: {m}");
            ExitCode::from(2)
        }
        Err(Fail::Input(m)) => {
            eprintln!("tomolimb-render: {m}");
            ExitCode::from(3)
        }
    }
}

const FLAGS: &[&str] = &[
    "shape",
    "stl",
    "scale-mm",
    "margin-mm",
    "yaw-deg",
    "views",
    "distance-mm",
    "camera-height-mm",
    "focal-px",
    "focal-35mm",
    "mm-per-px",
    "width",
    "height",
    "axis-offset-mm",
    "tilt-deg",
    "direction",
    "light",
    "ambient",
    "albedo",
    "background",
    "noise",
    "blur",
    "supersample",
    "format",
    "quality",
    "orientation",
    "levels-mm",
    "seed",
    "threads",
    "out",
    "colour",
];

fn parse_args(args: &[String]) -> Result<(HashMap<String, String>, bool), Fail> {
    let mut map = HashMap::new();
    let mut ortho = false;
    let mut i = 0;
    while i < args.len() {
        let a = &args[i];
        let Some(name) = a.strip_prefix("--") else {
            return Err(Fail::Usage(format!("unexpected argument '{a}' (see --help)")));
        };
        if name == "orthographic" {
            ortho = true;
            i += 1;
            continue;
        }
        let (name, value) = match name.split_once('=') {
            Some((n, v)) => (n.to_string(), v.to_string()),
            None => {
                let v = args.get(i + 1).ok_or_else(|| Fail::Usage(format!("--{name} needs a value")))?;
                i += 1;
                (name.to_string(), v.clone())
            }
        };
        if !FLAGS.contains(&name.as_str()) {
            return Err(Fail::Usage(format!("unknown option --{name} (see --help)")));
        }
        map.insert(name, value);
        i += 1;
    }
    Ok((map, ortho))
}

fn num(map: &HashMap<String, String>, name: &str) -> Result<Option<f64>, Fail> {
    match map.get(name) {
        None => Ok(None),
        Some(v) => v
            .trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .map(Some)
            .ok_or_else(|| Fail::Usage(format!("--{name}: '{v}' is not a number"))),
    }
}

fn uint(map: &HashMap<String, String>, name: &str) -> Result<Option<usize>, Fail> {
    match map.get(name) {
        None => Ok(None),
        Some(v) => v
            .trim()
            .parse::<usize>()
            .map(Some)
            .map_err(|_| Fail::Usage(format!("--{name}: '{v}' is not a whole number"))),
    }
}

fn parse_shape(spec: &str) -> Result<Solid, Fail> {
    let bad = |why: String| Fail::Usage(format!("--shape: {why}"));
    let (kind, params) = spec.split_once(':').unwrap_or((spec, ""));
    let mut p: HashMap<&str, f64> = HashMap::new();
    for kv in params.split(',').filter(|s| !s.trim().is_empty()) {
        let (k, v) = kv.split_once('=').ok_or_else(|| bad(format!("'{kv}' should be name=value")))?;
        let x: f64 = v.trim().parse().map_err(|_| bad(format!("'{v}' is not a number")))?;
        p.insert(k.trim(), x);
    }
    let get = |k: &str| p.get(k).copied().ok_or_else(|| bad(format!("{kind} needs {k}=")));
    let centre = [p.get("x").copied().unwrap_or(0.0), p.get("z").copied().unwrap_or(0.0)];
    let allowed: &[&str] = match kind {
        "cylinder" => &["r", "h", "x", "z"],
        "frustum" => &["r0", "r1", "h", "x", "z"],
        "ellipsoid" => &["rx", "ry", "rz", "x", "z"],
        _ => return Err(bad(format!("unknown shape '{kind}' (cylinder, frustum or ellipsoid)"))),
    };
    if let Some(k) = p.keys().find(|k| !allowed.contains(k)) {
        return Err(bad(format!("{kind} has no parameter '{k}'")));
    }
    let solid = match kind {
        "cylinder" => Solid::Cylinder(Cylinder { radius: get("r")?, height: get("h")?, centre_xz: centre }),
        "frustum" => {
            Solid::Frustum(Frustum { r_bottom: get("r0")?, r_top: get("r1")?, height: get("h")?, centre_xz: centre })
        }
        _ => Solid::Ellipsoid(Ellipsoid { rx: get("rx")?, ry: get("ry")?, rz: get("rz")?, centre_xz: centre }),
    };
    solid.validate()?;
    Ok(solid)
}

fn run(args: &[String]) -> Result<String, Fail> {
    let (m, ortho) = parse_args(args)?;
    let out: PathBuf = m.get("out").map(PathBuf::from).ok_or_else(|| Fail::Usage("--out DIR is required".into()))?;
    // Solid.
    let (solid, source) = match (m.get("shape"), m.get("stl")) {
        (Some(_), Some(_)) => return Err(Fail::Usage("give --shape or --stl, not both".into())),
        (None, None) => return Err(Fail::Usage("give --shape or --stl (see --help)".into())),
        (Some(spec), None) => (parse_shape(spec)?, format!("shape {spec}")),
        (None, Some(file)) => {
            let scale = num(&m, "scale-mm")?
                .ok_or_else(|| Fail::Usage("--stl needs --scale-mm (1 for files already in mm)".into()))?;
            let bytes = std::fs::read(file).map_err(|e| Fail::Input(format!("{file}: cannot be read ({e})")))?;
            let mesh = recon::stl::read(&bytes, file)?;
            let opts = PrepareOptions {
                margin_mm: num(&m, "margin-mm")?.unwrap_or(5.0),
                yaw_deg: num(&m, "yaw-deg")?.unwrap_or(0.0),
            };
            let solid = prepare_limb(&mesh, scale, &opts).map_err(|e| match e {
                ReconError::Input { problem, .. } => Fail::Input(format!("{file}: {problem}")),
                other => Fail::from(other),
            })?;
            (solid, format!("stl {file} scale {scale}"))
        }
    };
    let (_, bmax) = solid.bounds();
    // Camera.
    let width = uint(&m, "width")?.unwrap_or(4000);
    let height = uint(&m, "height")?.unwrap_or(3000);
    if width == 0 || height == 0 {
        return Err(Fail::Usage("--width and --height must be at least 1".into()));
    }
    let distance = num(&m, "distance-mm")?;
    let focal_given = [m.contains_key("focal-px"), m.contains_key("focal-35mm"), m.contains_key("mm-per-px")]
        .iter()
        .filter(|&&b| b)
        .count();
    if focal_given > 1 {
        return Err(Fail::Usage("give only one of --focal-px, --focal-35mm, --mm-per-px".into()));
    }
    let projection = if ortho {
        if distance.is_some() {
            return Err(Fail::Usage("--orthographic takes no --distance-mm".into()));
        }
        let mpp = num(&m, "mm-per-px")?.ok_or_else(|| Fail::Usage("--orthographic needs --mm-per-px".into()))?;
        Projection::Orthographic { mm_per_px: mpp }
    } else {
        let d = distance.unwrap_or(750.0);
        let f = if let Some(f) = num(&m, "focal-px")? {
            f
        } else if let Some(mpp) = num(&m, "mm-per-px")? {
            if !(mpp > 0.0) {
                return Err(Fail::Usage("--mm-per-px must be greater than zero".into()));
            }
            d / mpp
        } else {
            focal_px_from_35mm(num(&m, "focal-35mm")?.unwrap_or(28.0), width, height)
        };
        Projection::Pinhole { focal_px: f, distance_mm: d }
    };
    let tilt_deg = num(&m, "tilt-deg")?.unwrap_or(0.0);
    let camera = Camera {
        width,
        height,
        projection,
        camera_height_mm: num(&m, "camera-height-mm")?.unwrap_or(bmax[1] / 2.0),
        axis_offset_mm: num(&m, "axis-offset-mm")?.unwrap_or(0.0),
        axis_tilt_rad: tilt_deg.to_radians(),
        pitch_rad: 0.0,
        roll_rad: 0.0,
        k1: 0.0,
        k2: 0.0,
        principal: [width as f64 / 2.0, height as f64 / 2.0],
    };
    let mut s = RenderSettings::new(camera);
    s.views = uint(&m, "views")?.unwrap_or(36);
    s.direction = match m.get("direction").map(String::as_str).unwrap_or("ccw") {
        "ccw" => Direction::Ccw,
        "cw" => Direction::Cw,
        other => return Err(Fail::Usage(format!("--direction: '{other}' is not ccw or cw"))),
    };
    let light_name = m.get("light").cloned().unwrap_or_else(|| "front".into());
    s.light = match light_name.as_str() {
        "front" => Light::front(),
        "side" | "right" => Light::side(1.0),
        "left" => Light::side(-1.0),
        other => return Err(Fail::Usage(format!("--light: '{other}' is not front, side, left or right"))),
    };
    if let Some(v) = num(&m, "ambient")? {
        s.ambient = v;
    }
    if let Some(v) = num(&m, "albedo")? {
        s.albedo = v;
    }
    if let Some(v) = num(&m, "background")? {
        if !(0.0..=255.0).contains(&v) {
            return Err(Fail::Usage("--background must be between 0 and 255".into()));
        }
        s.background = v;
    }
    s.noise_sigma = num(&m, "noise")?.unwrap_or(0.0);
    s.blur_sigma_px = num(&m, "blur")?.unwrap_or(0.0);
    s.supersample = uint(&m, "supersample")?.unwrap_or(4);
    s.seed = uint(&m, "seed")?.unwrap_or(1) as u64;
    let threads = uint(&m, "threads")?.unwrap_or(0);
    s.validate()?;
    let format = m.get("format").cloned().unwrap_or_else(|| "jpg".into());
    if format != "jpg" && format != "png" {
        return Err(Fail::Usage(format!("--format: '{format}' is not jpg or png")));
    }
    let quality = uint(&m, "quality")?.unwrap_or(90);
    if !(1..=100).contains(&quality) {
        return Err(Fail::Usage("--quality must be between 1 and 100".into()));
    }
    let orientation = uint(&m, "orientation")?.unwrap_or(1);
    if ![1, 6, 8].contains(&orientation) {
        return Err(Fail::Usage("--orientation must be 1, 6 or 8".into()));
    }
    let colour_name = m.get("colour").cloned().unwrap_or_else(|| "grey".into());
    let colour = match colour_name.as_str() {
        "grey" | "gray" => None,
        "plaster" => Some(tint::PLASTER),
        "skin" => Some(tint::SKIN),
        other => return Err(Fail::Usage(format!("--colour: '{other}' is not grey, plaster or skin"))),
    };
    let levels: Vec<f64> = match m.get("levels-mm") {
        None => {
            // Every 20 mm up to the top.
            (1..).map(|k| 20.0 * k as f64).take_while(|&y| y < bmax[1]).collect()
        }
        Some(list) => list
            .split(',')
            .filter(|t| !t.trim().is_empty())
            .map(|t| t.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
            .collect::<Option<Vec<f64>>>()
            .ok_or_else(|| Fail::Usage(format!("--levels-mm: '{list}' is not a comma list of numbers")))?,
    };
    let focal_px = match projection {
        Projection::Pinhole { focal_px, .. } => Some(focal_px),
        _ => None,
    };
    let focal_35 = focal_px.map(|f| focal_35mm_from_px(f, width, height));
    let exif_35 = focal_35.map(|f| f.round().clamp(1.0, 65535.0) as u16);
    let info = ExifInfo { orientation: orientation as u16, focal_35mm: exif_35 };
    if let (Some(f), Some(e)) = (focal_px, exif_35) {
        let back = focal_px_from_35mm(e as f64, width, height);
        if (back / f - 1.0).abs() > 1e-3 {
            eprintln!(
                "tomolimb-render: note: EXIF holds whole millimetres, so the photos say {e} mm (focal {back:.1} px) for the {f:.1} px rendered; truth.json has both (use --focal-35mm for an exact EXIF focal length)"
            );
        }
    }

    let t = truth(&solid, &levels)?;
    std::fs::create_dir_all(&out).map_err(|e| Fail::Input(format!("{}: cannot be created ({e})", out.display())))?;

    // Render: whole views per worker thread (encoding runs in parallel too).
    let workers = if threads == 0 { std::thread::available_parallelism().map_or(1, |n| n.get()) } else { threads }
        .clamp(1, 64)
        .min(s.views);
    let mut one = s;
    one.threads = 1;
    let start = std::time::Instant::now();
    let next = std::sync::atomic::AtomicUsize::new(0);
    let digits = (s.views.saturating_sub(1)).to_string().len().max(3);
    let names: Vec<String> = (0..s.views).map(|k| format!("view_{k:0digits$}.{format}")).collect();
    let failure: std::sync::Mutex<Option<Fail>> = std::sync::Mutex::new(None);
    std::thread::scope(|sc| {
        for _ in 0..workers {
            sc.spawn(|| loop {
                let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                if k >= one.views {
                    break;
                }
                let bytes = match colour {
                    None => {
                        let img = render_view(&solid, &one, k);
                        if format == "jpg" {
                            encode_jpeg(&img, quality as u8, &info)
                        } else {
                            encode_png(&img, &info)
                        }
                    }
                    Some(t) => {
                        let img = render_view_rgb(&solid, &one, k, t);
                        if format == "jpg" {
                            encode_jpeg_photo(Photo::Rgb(&img), quality as u8, &info)
                        } else {
                            encode_png_photo(Photo::Rgb(&img), &info)
                        }
                    }
                };
                let path = out.join(&names[k]);
                let res = bytes.map_err(Fail::from).and_then(|b| {
                    std::fs::write(&path, b)
                        .map_err(|e| Fail::Input(format!("{}: cannot be written ({e})", path.display())))
                });
                if let Err(e) = res {
                    if let Ok(mut f) = failure.lock() {
                        f.get_or_insert(e);
                    }
                    break;
                }
            });
        }
    });
    if let Ok(mut f) = failure.lock() {
        if let Some(e) = f.take() {
            return Err(e);
        }
    }
    let secs = start.elapsed().as_secs_f64();

    let json = truth_json(
        &t,
        &s,
        &source,
        focal_px,
        focal_35,
        exif_35,
        tilt_deg,
        &light_name,
        &colour_name,
        &format,
        quality,
        orientation,
        &names,
    );
    let tp = out.join("truth.json");
    std::fs::write(&tp, json).map_err(|e| Fail::Input(format!("{}: cannot be written ({e})", tp.display())))?;
    Ok(format!(
        "wrote {} views to {} in {:.2} s: height {:.2} mm, volume {:.2} ml, {} levels",
        s.views,
        out.display(),
        secs,
        t.height_mm,
        t.volume_ml,
        t.levels.len()
    ))
}

fn jnum(x: f64) -> String {
    if x.is_finite() {
        let s = format!("{x:.6}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        if s == "-0" {
            "0".into()
        } else {
            s.to_string()
        }
    } else {
        "null".into()
    }
}

fn jstr(s: &str) -> String {
    let mut o = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            c if (c as u32) < 0x20 => o.push_str(&format!("\\u{:04x}", c as u32)),
            c => o.push(c),
        }
    }
    o.push('"');
    o
}

#[allow(clippy::too_many_arguments)]
fn truth_json(
    t: &Truth,
    s: &RenderSettings,
    source: &str,
    focal_px: Option<f64>,
    focal_35: Option<f64>,
    exif_35: Option<u16>,
    tilt_deg: f64,
    light: &str,
    colour: &str,
    format: &str,
    quality: usize,
    orientation: usize,
    names: &[String],
) -> String {
    let c = &s.camera;
    let opt = |v: Option<f64>| v.map_or("null".to_string(), jnum);
    let levels: Vec<String> = t
        .levels
        .iter()
        .map(|l| {
            format!(
                "    {{\"height_mm\": {}, \"circumference_mm\": {}, \"area_mm2\": {}, \"width_a_mm\": {}, \"width_b_mm\": {}}}",
                jnum(l.height_mm),
                jnum(l.circumference_mm),
                jnum(l.area_mm2),
                jnum(l.width_a_mm),
                jnum(l.width_b_mm)
            )
        })
        .collect();
    let files: Vec<String> = names.iter().map(|n| jstr(n)).collect();
    let focal_exif = exif_35.map(|f| focal_px_from_35mm(f as f64, c.width, c.height));
    format!(
        "{{\n  \"source\": {},\n  \"height_mm\": {},\n  \"volume_mm3\": {},\n  \"volume_ml\": {},\n  \"levels\": [\n{}\n  ],\n  \
\"calibration\": {{\n    \"projection\": {},\n    \"distance_mm\": {},\n    \"camera_height_mm\": {},\n    \"focal_px\": {},\n    \
\"focal_35mm\": {},\n    \"exif_focal_35mm\": {},\n    \"focal_px_from_exif\": {},\n    \"views\": {},\n    \"direction\": {},\n    \
\"axis_offset_mm\": {},\n    \"tilt_deg\": {},\n    \"width\": {},\n    \"height\": {},\n    \"mm_per_px\": {}\n  }},\n  \
\"render\": {{\"light\": {}, \"colour\": {}, \"ambient\": {}, \"albedo\": {}, \"background\": {}, \"noise\": {}, \"blur_px\": {}, \"supersample\": {}, \
\"seed\": {}, \"format\": {}, \"quality\": {}, \"orientation\": {}}},\n  \"files\": [{}]\n}}\n",
        jstr(source),
        jnum(t.height_mm),
        jnum(t.volume_mm3),
        jnum(t.volume_ml),
        levels.join(",\n"),
        jstr(if focal_px.is_some() { "pinhole" } else { "orthographic" }),
        opt(c.distance_mm()),
        jnum(c.camera_height_mm),
        opt(focal_px),
        opt(focal_35),
        exif_35.map_or("null".into(), |v| v.to_string()),
        opt(focal_exif),
        s.views,
        jstr(s.direction.name()),
        jnum(c.axis_offset_mm),
        jnum(tilt_deg),
        c.width,
        c.height,
        jnum(c.mm_per_px_at_axis()),
        jstr(light),
        jstr(colour),
        jnum(s.ambient),
        jnum(s.albedo),
        jnum(s.background),
        jnum(s.noise_sigma),
        jnum(s.blur_sigma_px),
        s.supersample,
        s.seed,
        jstr(format),
        quality,
        orientation,
        files.join(", ")
    )
}
