//! Hostile and random bytes against the photo decoders, the EXIF reader and
//! the settings: never a panic or a hang, always an error sentence naming the
//! photo (or the setting). A seeded generator, so a failure is reproduced by
//! its case number. `TOMOLIMB_FUZZ_CASES` sets how many random mutations of
//! each photo run (default 150; `npm run fuzz` runs many more and prints the
//! count); the targeted cases (truncation at every JPEG segment and every
//! PNG chunk, absurd sizes, broken Huffman tables, EXIF offsets, orientations
//! and focal lengths) always run.

use recon::decode::{self, DecodePlan};
use recon::grid::Grey;
use recon::segment::ThresholdMode;
use recon::settings::{RawSettings, Settings};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::{Duration, Instant};
use testkit::encode::{encode_jpeg, encode_png, ExifInfo};

/// A small deterministic generator (SplitMix64).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E3779B97F4A7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// A photo-like grey image: a bright disc on a dark ground.
fn picture(w: usize, h: usize) -> Grey {
    let mut g = Grey { width: w, height: h, data: vec![0; w * h] };
    for y in 0..h {
        for x in 0..w {
            let (dx, dy) = (x as f64 - w as f64 / 2.0, y as f64 - h as f64 / 2.0);
            g.data[y * w + x] = if dx * dx + dy * dy < (h as f64 / 3.0).powi(2) { 200 } else { 12 + (x % 7) as u8 };
        }
    }
    g
}

const NAME: &str = "view_007.jpg";

/// One entry point, by name.
type Call<'a> = (&'static str, &'a dyn Fn() -> Result<(), recon::ReconError>);
/// Sets one numeric setting.
type SetNumber = (&'static str, fn(&mut RawSettings, f64));
/// Longest one call may take on hostile bytes (generous: a shared machine, debug builds).
const SLOW: Duration = Duration::from_secs(20);

/// Every entry point a photo's bytes reach: headers, the decoders (grey,
/// colour), the first pass. No panic, no hang; an error names the photo.
fn survive(bytes: &[u8], what: &str) {
    let plan = DecodePlan { factor: 2, exact_width: None };
    let calls: [Call; 4] = [
        ("probe", &|| decode::probe(bytes, NAME).map(|_| ())),
        ("decode_planned", &|| decode::decode_planned(bytes, NAME, &plan).map(|_| ())),
        ("decode_planned_ycc", &|| decode::decode_planned_ycc(bytes, NAME, &plan).map(|_| ())),
        ("prepare", &|| recon::prepare::prepare(bytes, NAME, &plan, ThresholdMode::Auto).map(|_| ())),
    ];
    for (call, f) in calls {
        let t = Instant::now();
        let r = catch_unwind(AssertUnwindSafe(f));
        let took = t.elapsed();
        assert!(took < SLOW, "{what}: {call} took {took:?}");
        match r {
            Err(_) => panic!("{what}: {call} panicked"),
            Ok(Err(e)) => {
                let s = e.to_string();
                assert!(s.starts_with(&format!("{NAME}: ")), "{what}: {call}: the error does not name the photo: {s}");
                assert!(s.len() > NAME.len() + 8, "{what}: {call}: no sentence: {s}");
            }
            Ok(Ok(())) => {}
        }
    }
}

/// Offsets of JPEG markers (0xFF followed by a marker byte) up to the scan.
fn jpeg_markers(b: &[u8]) -> Vec<(usize, u8)> {
    let mut out = Vec::new();
    let mut i = 2;
    while i + 4 <= b.len() {
        if b[i] != 0xFF {
            break;
        }
        let m = b[i + 1];
        out.push((i, m));
        if m == 0xDA {
            break;
        }
        let len = u16::from_be_bytes([b[i + 2], b[i + 3]]) as usize;
        i += 2 + len;
    }
    out
}

fn base_photos() -> Vec<(String, Vec<u8>)> {
    let g = picture(96, 64);
    let mut out = Vec::new();
    for (o, f) in [(1u16, Some(26u16)), (6, Some(50)), (8, None)] {
        let info = ExifInfo { orientation: o, focal_35mm: f };
        out.push((format!("jpeg orientation {o}"), encode_jpeg(&g, 90, &info).unwrap()));
        out.push((format!("png orientation {o}"), encode_png(&g, &info).unwrap()));
    }
    out
}

#[test]
fn good_photos_decode() {
    for (what, b) in base_photos() {
        assert!(decode::probe(&b, NAME).is_ok(), "{what}");
        assert!(
            recon::prepare::prepare(&b, NAME, &DecodePlan { factor: 2, exact_width: None }, ThresholdMode::Auto)
                .is_ok(),
            "{what}"
        );
    }
}

#[test]
fn truncation_at_every_segment_and_chunk() {
    for (what, b) in base_photos() {
        let mut cuts: Vec<usize> = vec![0, 1, 2, 3, 7, 8, 9, b.len() - 1, b.len() - 2, b.len() / 2];
        if what.starts_with("jpeg") {
            for (at, _) in jpeg_markers(&b) {
                cuts.extend([at, at + 1, at + 2, at + 3, at + 5]);
            }
        } else {
            // PNG chunks: length (4), type (4), data, CRC (4).
            let mut i = 8;
            while i + 8 <= b.len() {
                cuts.extend([i, i + 4, i + 8]);
                let len = u32::from_be_bytes([b[i], b[i + 1], b[i + 2], b[i + 3]]) as usize;
                i += 12 + len;
            }
        }
        for cut in cuts.into_iter().filter(|&c| c < b.len()) {
            survive(&b[..cut], &format!("{what} cut at {cut}"));
        }
    }
}

#[test]
fn absurd_headers() {
    let (_, jpeg) = base_photos().into_iter().next().unwrap();
    let markers = jpeg_markers(&jpeg);
    let sof = markers.iter().find(|(_, m)| *m == 0xC0).map(|(at, _)| *at).expect("a baseline SOF");
    // SOF0: FF C0, length (2), precision (1), height (2), width (2), components (1).
    for (h, w) in [(0u16, 96u16), (64, 0), (0xFFFF, 0xFFFF), (1, 0xFFFF), (0xFFFF, 1), (65000, 65000), (1, 1)] {
        let mut b = jpeg.clone();
        b[sof + 5..sof + 7].copy_from_slice(&h.to_be_bytes());
        b[sof + 7..sof + 9].copy_from_slice(&w.to_be_bytes());
        survive(&b, &format!("jpeg {w} x {h} in its header"));
    }
    for comps in [0u8, 2, 4, 255] {
        let mut b = jpeg.clone();
        b[sof + 9] = comps;
        survive(&b, &format!("jpeg with {comps} components"));
    }
    // Huffman tables: every byte of each DHT zeroed, set to 0xFF, or scrambled.
    let mut rng = Rng(11);
    for (at, _) in markers.iter().filter(|(_, m)| *m == 0xC4) {
        let len = u16::from_be_bytes([jpeg[at + 2], jpeg[at + 3]]) as usize;
        for fill in [Some(0u8), Some(0xFF), None] {
            let mut b = jpeg.clone();
            for v in &mut b[at + 4..at + 2 + len] {
                *v = fill.unwrap_or_else(|| rng.next() as u8);
            }
            survive(&b, &format!("jpeg with the DHT at {at} filled with {fill:?}"));
        }
    }
    // PNG: IHDR's width and height (bytes 16..24).
    let (_, png) = base_photos().into_iter().nth(1).unwrap();
    for (w, h) in [(0u32, 64u32), (96, 0), (u32::MAX, u32::MAX), (1 << 31, 1), (100_000, 100_000)] {
        let mut b = png.clone();
        b[16..20].copy_from_slice(&w.to_be_bytes());
        b[20..24].copy_from_slice(&h.to_be_bytes());
        survive(&b, &format!("png {w} x {h} in its header"));
    }
}

/// Where the EXIF block's fields sit in a JPEG: the APP1 marker, the TIFF
/// header, IFD0, the values of Orientation and of the Exif SubIFD pointer,
/// the SubIFD, and the value of FocalLengthIn35mmFilm.
struct ExifLayout {
    app1: usize,
    tiff: usize,
    le: bool,
    ifd0: usize,
    orientation: usize,
    sub_pointer: usize,
    focal: usize,
}

fn exif_layout(b: &[u8]) -> ExifLayout {
    let app1 = jpeg_markers(b).iter().find(|(_, m)| *m == 0xE1).map(|(at, _)| *at).expect("an APP1");
    let tiff = app1 + 4 + b[app1 + 4..].windows(6).position(|w| w == b"Exif\0\0").expect("Exif") + 6;
    let le = &b[tiff..tiff + 2] == b"II";
    let u16_at =
        |at: usize| if le { u16::from_le_bytes([b[at], b[at + 1]]) } else { u16::from_be_bytes([b[at], b[at + 1]]) };
    let u32_at = |at: usize| {
        let v = [b[at], b[at + 1], b[at + 2], b[at + 3]];
        (if le { u32::from_le_bytes(v) } else { u32::from_be_bytes(v) }) as usize
    };
    let entry = |ifd: usize, tag: u16| {
        (0..u16_at(ifd) as usize).map(|i| ifd + 2 + 12 * i).find(|&e| u16_at(e) == tag).map(|e| e + 8).expect("the tag")
    };
    let ifd0 = tiff + u32_at(tiff + 4);
    let sub_pointer = entry(ifd0, 0x8769);
    let sub = tiff + u32_at(sub_pointer);
    ExifLayout { app1, tiff, le, ifd0, orientation: entry(ifd0, 0x0112), sub_pointer, focal: entry(sub, 0xA405) }
}

#[test]
fn hostile_exif() {
    let g = picture(96, 64);
    // Orientation and focal length values out of range, zero focal length,
    // written over the encoder's (which stores only 1, 6 and 8).
    let good = encode_jpeg(&g, 90, &ExifInfo { orientation: 1, focal_35mm: Some(26) }).unwrap();
    let x = exif_layout(&good);
    let put16 = |b: &mut Vec<u8>, at: usize, v: u16| {
        b[at..at + 2].copy_from_slice(&if x.le { v.to_le_bytes() } else { v.to_be_bytes() })
    };
    let put32 = |b: &mut Vec<u8>, at: usize, v: u32| {
        b[at..at + 4].copy_from_slice(&if x.le { v.to_le_bytes() } else { v.to_be_bytes() })
    };
    assert_eq!(decode::probe(&good, NAME).unwrap().orientation, 1);
    for o in [0u16, 2, 5, 7, 9, 255, 0xFFFF] {
        for f in [0u16, 1, 26, 0xFFFF] {
            let mut b = good.clone();
            put16(&mut b, x.orientation, o);
            put16(&mut b, x.focal, f);
            survive(&b, &format!("jpeg orientation {o}, focal {f}"));
            if let Ok(i) = decode::probe(&b, NAME) {
                assert!((1..=8).contains(&i.orientation), "orientation {o} kept as {}", i.orientation);
                assert!(i.focal_35mm.is_none_or(|v| v.is_finite() && v > 0.0), "focal {f} read as {:?}", i.focal_35mm);
            }
        }
    }
    // The TIFF block's offsets pointing anywhere: IFD0's and the SubIFD's.
    for off in [0u32, 1, 7, 9, 0xFFFF, 0xFFFF_FFF0, u32::MAX] {
        for place in [x.tiff + 4, x.sub_pointer] {
            let mut m = good.clone();
            put32(&mut m, place, off);
            survive(&m, &format!("EXIF offset {off:#x} at {place}"));
        }
    }
    // IFD0 entry counts of 0 and 0xFFFF, a byte order that is neither, and
    // an APP1 length running past the file or too short.
    for v in [0u16, 0xFFFF] {
        let mut m = good.clone();
        put16(&mut m, x.ifd0, v);
        survive(&m, &format!("IFD0 count {v:#x}"));
    }
    let mut m = good.clone();
    m[x.tiff..x.tiff + 2].copy_from_slice(b"XX");
    survive(&m, "EXIF byte order XX");
    for v in [0xFFFFu16, 0, 1, 2] {
        let mut m = good.clone();
        m[x.app1 + 2..x.app1 + 4].copy_from_slice(&v.to_be_bytes());
        survive(&m, &format!("APP1 length {v:#x}"));
    }
}

#[test]
fn random_mutations() {
    let cases: usize = std::env::var("TOMOLIMB_FUZZ_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(150);
    let photos = base_photos();
    let mut rng = Rng(2026);
    let started = Instant::now();
    for case in 0..cases {
        let (what, base) = &photos[case % photos.len()];
        let mut b = base.clone();
        // One to four mutations: flipped bits, overwritten bytes (mostly in
        // the headers, where they matter), a cut, a duplicated or removed run.
        for _ in 0..1 + rng.below(4) {
            let head = b.len().min(700);
            match rng.below(6) {
                0 | 1 => {
                    let at = rng.below(head);
                    b[at] ^= 1 << rng.below(8);
                }
                2 => {
                    let at = rng.below(head);
                    b[at] = [0, 0xFF, 0x7F, 0x80, rng.next() as u8][rng.below(5)];
                }
                3 => {
                    let at = rng.below(b.len());
                    b[at] ^= rng.next() as u8;
                }
                4 => {
                    let cut = 1 + rng.below(b.len() - 1);
                    b.truncate(cut);
                }
                _ => {
                    let at = rng.below(b.len());
                    let n = rng.below(32).min(b.len() - at);
                    if rng.below(2) == 0 {
                        let run = b[at..at + n].to_vec();
                        b.splice(at..at, run);
                    } else {
                        b.drain(at..at + n);
                    }
                }
            }
            if b.len() < 2 {
                break;
            }
        }
        survive(&b, &format!("case {case} ({what}, seed 2026)"));
    }
    // Pure noise, with and without a JPEG or PNG signature in front.
    for case in 0..cases / 10 + 1 {
        let n = rng.below(4096);
        let mut b: Vec<u8> = (0..n).map(|_| rng.next() as u8).collect();
        let head: &[u8] = match case % 3 {
            0 => &[0xFF, 0xD8, 0xFF],
            1 => b"\x89PNG\r\n\x1a\n",
            _ => &[],
        };
        b.splice(0..0, head.iter().copied());
        survive(&b, &format!("noise {case}"));
    }
    println!(
        "fuzz: {cases} mutated photos and {} noise files, no panic or hang ({:.1} s)",
        cases / 10 + 1,
        started.elapsed().as_secs_f64()
    );
}

#[test]
fn hostile_settings() {
    let bad = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -1.0, 0.0, 1e300, -1e300, f64::MIN_POSITIVE];
    let numeric: [SetNumber; 13] = [
        ("distance_mm", |r, v| r.distance_mm = Some(v)),
        ("camera_height_mm", |r, v| r.camera_height_mm = Some(v)),
        ("focal_px", |r, v| r.focal_px = Some(v)),
        ("reference_height_mm", |r, v| r.reference_height_mm = Some(v)),
        ("views", |r, v| r.views = Some(v)),
        ("voxel_mm", |r, v| r.voxel_mm = Some(v)),
        ("levels_mm", |r, v| r.levels_mm = Some(vec![20.0, v])),
        ("working_width", |r, v| r.working_width = Some(v)),
        ("working_mm_per_px", |r, v| r.working_mm_per_px = Some(v)),
        ("smoothing", |r, v| r.smoothing = Some(v)),
        ("pitch_deg", |r, v| r.pitch_deg = Some(v)),
        ("step_deg", |r, v| r.step_deg = Some(v)),
        ("turntable_diameter_mm", |r, v| r.turntable_diameter_mm = Some(v)),
    ];
    for (key, set) in numeric {
        for v in bad {
            let mut raw = RawSettings { distance_mm: Some(750.0), ..RawSettings::default() };
            set(&mut raw, v);
            match catch_unwind(AssertUnwindSafe(|| Settings::from_raw(raw))) {
                Err(_) => panic!("{key} = {v}: panicked"),
                Ok(Err(e)) => assert!(e.to_string().starts_with(&format!("{key}: ")), "{key} = {v}: {e}"),
                // Some values are allowed (a pitch of 0, a huge smoothing is refused elsewhere): they must not panic later either.
                Ok(Ok(s)) => {
                    let info = decode::probe(&base_photos()[0].1, NAME).unwrap();
                    let r = catch_unwind(AssertUnwindSafe(|| decode::plan_decode(&info, &s)));
                    assert!(r.is_ok(), "{key} = {v}: plan_decode panicked");
                }
            }
        }
    }
    for text in ["", " ", "\0", "ccw ", "HULL", "🙂", &"x".repeat(10_000)] {
        for (key, set) in [
            ("direction", (|r: &mut RawSettings, t: &str| r.direction = Some(t.into())) as fn(&mut RawSettings, &str)),
            ("method", |r, t| r.method = Some(t.into())),
            ("threshold", |r, t| r.threshold = Some(t.into())),
            ("filter", |r, t| r.filter = Some(t.into())),
        ] {
            let mut raw = RawSettings::default();
            set(&mut raw, text);
            match catch_unwind(AssertUnwindSafe(|| Settings::from_raw(raw))) {
                Err(_) => panic!("{key} = {text:?}: panicked"),
                Ok(Err(e)) => assert!(e.to_string().starts_with(&format!("{key}: ")), "{key} = {text:?}: {e}"),
                Ok(Ok(_)) => {}
            }
        }
    }
    for json in [
        "",
        "{",
        "[]",
        "null",
        "{\"distance_mm\": \"far\"}",
        "{\"levels_mm\": [1e999]}",
        "{\"views\": -0}",
        &"[".repeat(100_000),
    ] {
        let r = catch_unwind(|| Settings::from_json(json));
        assert!(r.is_ok(), "settings JSON {:?}: panicked", &json[..json.len().min(20)]);
    }
}
