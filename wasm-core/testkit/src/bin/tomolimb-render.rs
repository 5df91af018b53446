//! tomolimb-render: render turntable photos of a known solid and write the
//! exact truth beside them. See `--help`.

use recon::camera::{focal_px_from_35mm, Camera, Direction, Projection};
use recon::error::ReconError;
use std::collections::HashMap;
use std::path::PathBuf;
use std::process::ExitCode;
use testkit::encode::{encode_jpeg_photo, encode_png_photo, focal_35mm_from_px, ExifInfo};
use testkit::solid::{prepare_limb, PrepareOptions};
use testkit::truth::truth;
use testkit::truth_file::{self, SetInfo};
use testkit::{
    disc, render_photo, tint, turn, Backdrop, Cylinder, Disc, Ellipsoid, Exposure, Frustum, Light, RenderSettings,
    Solid,
};

const USAGE: &str = "usage: tomolimb-render (--shape cylinder:r=50,h=300[,x=,z=] | frustum:r0=,r1=,h= | ellipsoid:rx=,ry=,rz= | --stl FILE --scale-mm 381 [--margin-mm 5] [--yaw-deg 0])
    [--views 36] [--distance-mm 750 | --orthographic] [--camera-height-mm H (default: half the solid's height)]
    [--focal-px F | --focal-35mm F35 (default 28) | --mm-per-px M (at the axis)] [--width 4000] [--height 3000]
    [--axis-offset-mm 0] [--tilt-deg 0] [--direction ccw|cw] [--light front|side|left|right|room] [--ambient 0.15] [--albedo 0.8]
    [--background 12] [--noise 0] [--blur 0] [--supersample 4] [--format jpg|png] [--quality 90] [--orientation 1|6|8]
    [--colour grey|plaster|skin|R,G,B] [--levels-mm 20,40,...] [--seed 1] [--threads 0] --out DIR

clinic photos (each off unless given; the defaults above give the photos of before):
  camera and lens   --pitch-deg P (looking down, e.g. 2 to 10)  --roll-deg R (e.g. within 2)
                    --k1 K1 --k2 K2 (radial distortion, barrel when negative, e.g. --k1 -0.03)
                    --vignette V (the corners lose V of their light, e.g. 0.25)
  turntable turns   --step-deg S (default 360/views; 16 views at 23.5 turn 376 degrees in all)
                    --turn-error-deg E (a hand-turned table: each view off by a seeded error within +-E, not cumulative)
                    --angles-deg A0,A1,... (the exact angle of every view, counter-clockwise from above)
  background        --background L | R,G,B (grey level or RGB levels 0-255 at the middle of the photo)
                    --background-gradient G (top G/2 brighter, bottom G/2 darker, e.g. 0.3)  --cloth S (woven cloth with folds, 1 typical)
                    --clutter C (not plain: a shelf of books and boxes over C of the backdrop, e.g. 0.6)
  turntable disc    --disc-radius-mm R (draws the disc; its top is the turntable plane)  --disc-thickness-mm 15
                    --disc-colour white|black|wood|grey|R,G,B (reflectance 0-1)  --disc-marks-deg 10 (ticks on the rim, red at 0)
  light             --light room --light-azimuth-deg 30 (from the camera's side towards the right) --light-elevation-deg 55
                    --light-size-deg 8 (angular size: soft shadows)  --shadows on|off (default on with a disc)
  phone processing  --exposure E (each photo's gain within +-E, e.g. 0.1)  --exposure-level L (every photo's gain: 0.2 too dark, 2.5 burnt out)  --white-balance W (red and blue gains within +-W, e.g. 0.03)

Photos are RGB when anything has colour (model, backdrop, disc, white balance), grey otherwise. truth.json has the exact truth,
the calibration (pitch_deg, roll_deg, k1, k2, step_deg, angles_deg, angles_rad, ...), the render settings (backdrop, disc, light,
vignette, exposure) and per photo its file, angle, turn error and gains. Errors: one line; exit 2 for usage, 3 for unusable input.";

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
    "pitch-deg",
    "roll-deg",
    "k1",
    "k2",
    "vignette",
    "step-deg",
    "turn-error-deg",
    "angles-deg",
    "background-gradient",
    "cloth",
    "clutter",
    "disc-radius-mm",
    "disc-thickness-mm",
    "disc-colour",
    "disc-marks-deg",
    "light-azimuth-deg",
    "light-elevation-deg",
    "light-size-deg",
    "shadows",
    "exposure",
    "white-balance",
    "exposure-level",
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

/// A comma list of numbers, or None when the flag is absent.
fn list(map: &HashMap<String, String>, name: &str) -> Result<Option<Vec<f64>>, Fail> {
    let Some(v) = map.get(name) else { return Ok(None) };
    v.split(',')
        .filter(|t| !t.trim().is_empty())
        .map(|t| t.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect::<Option<Vec<f64>>>()
        .map(Some)
        .ok_or_else(|| Fail::Usage(format!("--{name}: '{v}' is not a comma list of numbers")))
}

/// A number that must lie in [lo, hi], with the flag named when it does not.
fn within(map: &HashMap<String, String>, name: &str, lo: f64, hi: f64, what: &str) -> Result<Option<f64>, Fail> {
    match num(map, name)? {
        Some(v) if !(lo..=hi).contains(&v) => Err(Fail::Usage(format!("--{name} must be between {lo} and {hi}{what}"))),
        other => Ok(other),
    }
}

/// Three numbers in [0, hi] ("R,G,B"); `or` names what else the flag takes.
fn triple(name: &str, v: &str, hi: f64, or: &str) -> Result<[f64; 3], Fail> {
    let parts: Option<Vec<f64>> =
        v.split(',').map(|t| t.trim().parse::<f64>().ok().filter(|x| (0.0..=hi).contains(x))).collect();
    match parts.as_deref() {
        Some(&[r, g, b]) => Ok([r, g, b]),
        _ => Err(Fail::Usage(format!("--{name}: '{v}' is not {or} or three numbers R,G,B between 0 and {hi}"))),
    }
}

/// Names of RenderSettings::validate's parameters, as flags.
fn flag_error(e: ReconError) -> Fail {
    let ReconError::Parameter { key: name, problem } = &e else { return Fail::from(e) };
    let flag = match name.as_str() {
        "pitch" => "--pitch-deg",
        "roll" => "--roll-deg",
        "lens distortion" => "--k1/--k2",
        "turn angles" => "--angles-deg",
        "model colour" => "--colour",
        "light size" => "--light-size-deg",
        "background colour" => "--background",
        "background gradient" => "--background-gradient",
        "cloth" => "--cloth",
        "clutter" => "--clutter",
        "disc radius" => "--disc-radius-mm",
        "disc thickness" => "--disc-thickness-mm",
        "disc colour" => "--disc-colour",
        "disc marks" => "--disc-marks-deg",
        "vignette" => "--vignette",
        "exposure" => "--exposure",
        "white balance" => "--white-balance",
        "views" => "--views",
        "ambient" => "--ambient",
        "albedo" => "--albedo",
        "supersample" => "--supersample",
        "blur" => "--blur",
        "noise" => "--noise",
        _ => return Fail::from(e),
    };
    Fail::Usage(format!("{flag}: {problem}"))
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
        if m.contains_key("k1") || m.contains_key("k2") {
            return Err(Fail::Usage("--k1 and --k2 need a pinhole camera (not --orthographic)".into()));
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
        pitch_rad: within(&m, "pitch-deg", -30.0, 30.0, " degrees")?.unwrap_or(0.0).to_radians(),
        roll_rad: within(&m, "roll-deg", -10.0, 10.0, " degrees")?.unwrap_or(0.0).to_radians(),
        k1: within(&m, "k1", -0.5, 0.5, "")?.unwrap_or(0.0),
        k2: within(&m, "k2", -0.5, 0.5, "")?.unwrap_or(0.0),
        principal: [width as f64 / 2.0, height as f64 / 2.0],
    };
    let mut s = RenderSettings::new(camera);
    s.views = uint(&m, "views")?.unwrap_or(36);
    s.direction = match m.get("direction").map(String::as_str).unwrap_or("ccw") {
        "ccw" => Direction::Ccw,
        "cw" => Direction::Cw,
        other => return Err(Fail::Usage(format!("--direction: '{other}' is not ccw or cw"))),
    };
    s.seed = uint(&m, "seed")?.unwrap_or(1) as u64;
    // Turn.
    let step = num(&m, "step-deg")?;
    let turn_error = within(&m, "turn-error-deg", 0.0, 30.0, " degrees")?;
    let mut step_deg = None;
    let mut angles_deg: Option<Vec<f64>> = None;
    if let Some(angles) = list(&m, "angles-deg")? {
        if step.is_some() || turn_error.is_some() {
            return Err(Fail::Usage(
                "--angles-deg gives every angle: leave out --step-deg and --turn-error-deg".into(),
            ));
        }
        if angles.is_empty() {
            return Err(Fail::Usage("--angles-deg needs at least one angle".into()));
        }
        if m.contains_key("views") && s.views != angles.len() {
            return Err(Fail::Usage(format!(
                "--angles-deg has {} angles for --views {}: give one per view",
                angles.len(),
                s.views
            )));
        }
        s.views = angles.len();
        s.turn = Some(turn::from_degrees(&angles));
        angles_deg = Some(angles);
    } else if step.is_some() || turn_error.is_some() {
        if s.views == 0 {
            return Err(Fail::Usage("--views must be at least 1".into()));
        }
        let st = step.unwrap_or(360.0 / s.views as f64);
        if !(st > 0.0 && st <= 360.0) {
            return Err(Fail::Usage("--step-deg must be more than 0 and at most 360 degrees".into()));
        }
        step_deg = Some(st);
        let degrees = turn::hand_turned_deg(s.views, st, s.direction, turn_error.unwrap_or(0.0), s.seed);
        s.turn = Some(turn::from_degrees(&degrees));
        angles_deg = Some(degrees);
    }
    // Light.
    let light_name = m.get("light").cloned().unwrap_or_else(|| "front".into());
    s.light = match light_name.as_str() {
        "front" => Light::front(),
        "side" | "right" => Light::side(1.0),
        "left" => Light::side(-1.0),
        "room" => Light::room(
            num(&m, "light-azimuth-deg")?.unwrap_or(30.0),
            within(&m, "light-elevation-deg", -90.0, 90.0, " degrees")?.unwrap_or(55.0),
        ),
        other => return Err(Fail::Usage(format!("--light: '{other}' is not front, side, left, right or room"))),
    };
    if light_name != "room" {
        for f in ["light-azimuth-deg", "light-elevation-deg"] {
            if m.contains_key(f) {
                return Err(Fail::Usage(format!("--{f} places a --light room (not {light_name})")));
            }
        }
    }
    if let Some(size) = within(&m, "light-size-deg", 0.0, 60.0, " degrees")? {
        s.light.size_rad = size.to_radians();
    }
    if let Some(v) = num(&m, "ambient")? {
        s.ambient = v;
    }
    if let Some(v) = num(&m, "albedo")? {
        s.albedo = v;
    }
    // Background: a grey level alone is the flat background of before.
    let gradient = within(&m, "background-gradient", -1.0, 1.0, "")?;
    let cloth = within(&m, "cloth", 0.0, 3.0, "")?;
    let clutter = within(&m, "clutter", 0.0, 1.0, "")?;
    let background = m.get("background").map(String::as_str).unwrap_or("12");
    let rgb =
        if background.contains(',') { Some(triple("background", background, 255.0, "a grey level")?) } else { None };
    if rgb.is_none() {
        let v = within(&m, "background", 0.0, 255.0, "")?.unwrap_or(12.0);
        s.background = v;
    }
    if rgb.is_some() || gradient.is_some() || cloth.is_some() || clutter.is_some() {
        s.backdrop = Some(Backdrop {
            colour: rgb.unwrap_or([s.background; 3]),
            gradient: gradient.unwrap_or(0.0),
            cloth: cloth.unwrap_or(0.0),
            clutter: clutter.unwrap_or(0.0),
        });
    }
    s.vignette = within(&m, "vignette", 0.0, 0.9, "")?.unwrap_or(0.0);
    // Disc.
    if let Some(r) = within(&m, "disc-radius-mm", 1.0, 5000.0, " mm")? {
        let mut d = Disc::new(r);
        if let Some(t) = within(&m, "disc-thickness-mm", 0.1, 500.0, " mm")? {
            d.thickness_mm = t;
        }
        if let Some(c) = m.get("disc-colour") {
            d.colour = match c.as_str() {
                "white" => disc::colour::WHITE,
                "black" => disc::colour::BLACK,
                "wood" => disc::colour::WOOD,
                "grey" | "gray" => disc::colour::GREY,
                other => triple("disc-colour", other, 1.0, "white, black, wood, grey")?,
            };
        }
        if let Some(k) = num(&m, "disc-marks-deg")? {
            d.marks_deg = k;
        }
        s.disc = Some(d);
    } else if let Some(f) =
        ["disc-thickness-mm", "disc-colour", "disc-marks-deg"].into_iter().find(|f| m.contains_key(*f))
    {
        return Err(Fail::Usage(format!("--{f} needs --disc-radius-mm (the disc is drawn only with a radius)")));
    }
    s.shadows = match m.get("shadows").map(String::as_str) {
        None | Some("on") => s.disc.is_some(),
        Some("off") => false,
        Some(other) => return Err(Fail::Usage(format!("--shadows: '{other}' is not on or off"))),
    };
    s.exposure = Exposure {
        gain: within(&m, "exposure", 0.0, 0.5, " (a relative gain change)")?.unwrap_or(0.0),
        white_balance: within(&m, "white-balance", 0.0, 0.3, " (a relative gain change)")?.unwrap_or(0.0),
        level: within(&m, "exposure-level", 0.01, 10.0, " (a gain)")?.unwrap_or(1.0),
    };
    s.noise_sigma = num(&m, "noise")?.unwrap_or(0.0);
    s.blur_sigma_px = num(&m, "blur")?.unwrap_or(0.0);
    s.supersample = uint(&m, "supersample")?.unwrap_or(4);
    let threads = uint(&m, "threads")?.unwrap_or(0);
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
    s.model_colour = match colour_name.as_str() {
        "grey" | "gray" => [1.0; 3],
        "plaster" => tint::PLASTER,
        "skin" => tint::SKIN,
        other if other.contains(',') => triple("colour", other, 1.0, "grey, plaster, skin")?,
        other => return Err(Fail::Usage(format!("--colour: '{other}' is not grey, plaster, skin or R,G,B"))),
    };
    s.validate().map_err(flag_error)?;
    let levels: Vec<f64> = match list(&m, "levels-mm")? {
        // Every 20 mm up to the top.
        None => (1..).map(|k| 20.0 * k as f64).take_while(|&y| y < bmax[1]).collect(),
        Some(l) => l,
    };
    let focal_px = s.camera.focal_px();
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
    let mut one = s.clone();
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
                let img = render_photo(&solid, &one, k);
                let bytes = if format == "jpg" {
                    encode_jpeg_photo(img.as_photo(), quality as u8, &info)
                } else {
                    encode_png_photo(img.as_photo(), &info)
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

    let json = truth_file::json(&SetInfo {
        truth: &t,
        settings: &s,
        source: &source,
        tilt_deg,
        step_deg,
        angles_deg: angles_deg.as_deref(),
        turn_error_deg: turn_error.unwrap_or(0.0),
        exif_focal_35mm: exif_35,
        light: &light_name,
        colour: &colour_name,
        format: &format,
        quality,
        orientation,
        files: &names,
    });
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
