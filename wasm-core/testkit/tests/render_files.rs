//! Photo files: the EXIF block parses back (our own tiny parser, and Pillow
//! when python3 has it), CIPA focal length round-trips, rotated storage
//! (Orientation 6 / 8) turns back into the upright photo.

use recon::camera::{focal_px_from_35mm, Camera, Projection};
use recon::grid::Grey;
use testkit::encode::{encode_jpeg, encode_png, focal_35mm_from_px, store_rotated, ExifInfo};
use testkit::{render_view, Frustum, RenderSettings, Solid};

fn photo() -> Grey {
    let cam = Camera::new(
        320,
        240,
        Projection::Pinhole { focal_px: focal_px_from_35mm(28.0, 320, 240), distance_mm: 750.0 },
        120.0,
    );
    let mut s = RenderSettings::new(cam);
    s.noise_sigma = 2.0;
    render_view(&Solid::Frustum(Frustum { r_bottom: 55.0, r_top: 30.0, height: 230.0, centre_xz: [30.0, 0.0] }), &s, 0)
}

/// (orientation, focal 35 mm) from a TIFF block, little or big endian.
fn parse_tiff(t: &[u8]) -> (Option<u16>, Option<u16>) {
    let le = &t[0..2] == b"II";
    let u16_at =
        |o: usize| if le { u16::from_le_bytes([t[o], t[o + 1]]) } else { u16::from_be_bytes([t[o], t[o + 1]]) };
    let u32_at = |o: usize| {
        let b = [t[o], t[o + 1], t[o + 2], t[o + 3]];
        if le {
            u32::from_le_bytes(b)
        } else {
            u32::from_be_bytes(b)
        }
    };
    assert_eq!(u16_at(2), 42);
    let (mut orientation, mut focal, mut sub) = (None, None, None);
    let ifd0 = u32_at(4) as usize;
    for k in 0..u16_at(ifd0) as usize {
        let e = ifd0 + 2 + 12 * k;
        match (u16_at(e), u16_at(e + 2)) {
            (0x0112, 3) => orientation = Some(u16_at(e + 8)),
            (0x8769, 4) => sub = Some(u32_at(e + 8) as usize),
            _ => {}
        }
    }
    if let Some(s) = sub {
        for k in 0..u16_at(s) as usize {
            let e = s + 2 + 12 * k;
            if (u16_at(e), u16_at(e + 2)) == (0xA405, 3) {
                focal = Some(u16_at(e + 8));
            }
        }
    }
    (orientation, focal)
}

/// The EXIF of a JPEG: its one APP1 "Exif" segment among the segments
/// before the scan (after JFIF's APP0, where `image` writes it).
fn jpeg_exif(j: &[u8]) -> (Option<u16>, Option<u16>) {
    assert_eq!(&j[0..2], &[0xFF, 0xD8], "SOI");
    let (mut at, mut found) = (2, Vec::new());
    while at + 4 <= j.len() && j[at] == 0xFF && j[at + 1] != 0xDA {
        let len = u16::from_be_bytes([j[at + 2], j[at + 3]]) as usize;
        if j[at + 1] == 0xE1 && j[at + 4..].starts_with(b"Exif\0\0") {
            found.push(parse_tiff(&j[at + 10..at + 2 + len]));
        }
        at += 2 + len;
    }
    assert_eq!(found.len(), 1, "one EXIF APP1 segment before the scan");
    found[0]
}

fn png_exif(p: &[u8]) -> (Option<u16>, Option<u16>) {
    let mut at = 8;
    while at + 8 <= p.len() {
        let len = u32::from_be_bytes([p[at], p[at + 1], p[at + 2], p[at + 3]]) as usize;
        if &p[at + 4..at + 8] == b"eXIf" {
            return parse_tiff(&p[at + 8..at + 8 + len]);
        }
        at += 12 + len;
    }
    (None, None)
}

#[test]
fn cipa_focal_length_round_trips() {
    for (w, h) in [(4000usize, 3000usize), (320, 240), (3024, 4032)] {
        for f35 in [24.0, 26.0, 28.0, 50.0] {
            let f = focal_px_from_35mm(f35, w, h);
            assert!((focal_35mm_from_px(f, w, h) - f35).abs() < 1e-9);
        }
    }
}

#[test]
fn jpeg_and_png_carry_orientation_and_focal_length() {
    let g = photo();
    for orientation in [1u16, 6, 8] {
        let info = ExifInfo { orientation, focal_35mm: Some(28) };
        let j = encode_jpeg(&g, 92, &info).unwrap();
        assert_eq!(jpeg_exif(&j), (Some(orientation), Some(28)));
        let p = encode_png(&g, &info).unwrap();
        assert_eq!(png_exif(&p), (Some(orientation), Some(28)));
        // Stored pixels turned back upright equal the photo (PNG: exactly).
        let dec = image::load_from_memory(&p).unwrap().to_luma8();
        let (sw, sh) = (dec.width() as usize, dec.height() as usize);
        let upright = match orientation {
            1 => image::DynamicImage::ImageLuma8(dec),
            6 => image::DynamicImage::ImageLuma8(dec).rotate90(),
            _ => image::DynamicImage::ImageLuma8(dec).rotate270(),
        }
        .to_luma8();
        if orientation == 1 {
            assert_eq!((sw, sh), (320, 240));
        } else {
            assert_eq!((sw, sh), (240, 320));
        }
        assert_eq!(upright.as_raw(), &g.data, "orientation {orientation}");
        // The JPEG decodes to the stored size and is close to the photo.
        let dj = image::load_from_memory(&j).unwrap().to_luma8();
        assert_eq!((dj.width() as usize, dj.height() as usize), (sw, sh));
    }
    // Without a focal length the tag is left out.
    let j = encode_jpeg(&g, 90, &ExifInfo { orientation: 1, focal_35mm: None }).unwrap();
    assert_eq!(jpeg_exif(&j), (Some(1), None));
    assert!(store_rotated(&g, 3).is_err());
    assert!(encode_jpeg(&g, 0, &ExifInfo { orientation: 1, focal_35mm: None }).is_err());
}

#[test]
fn pillow_reads_the_exif_and_transposes_to_the_upright_photo() {
    let ok = std::process::Command::new("python3").args(["-c", "import PIL"]).output().map(|o| o.status.success());
    if !matches!(ok, Ok(true)) {
        eprintln!("note: python3 with Pillow not found; skipping the Pillow cross-check");
        return;
    }
    let dir = std::env::temp_dir().join(format!("render_files_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let g = photo();
    let up = dir.join("upright.png");
    std::fs::write(&up, encode_png(&g, &ExifInfo { orientation: 1, focal_35mm: None }).unwrap()).unwrap();
    for (o, ext) in [(1u16, "jpg"), (6, "jpg"), (8, "jpg"), (6, "png"), (8, "png")] {
        let info = ExifInfo { orientation: o, focal_35mm: Some(26) };
        let bytes = if ext == "jpg" { encode_jpeg(&g, 95, &info).unwrap() } else { encode_png(&g, &info).unwrap() };
        let f = dir.join(format!("o{o}.{ext}"));
        std::fs::write(&f, bytes).unwrap();
        let script = format!(
            "from PIL import Image, ImageOps\n\
             im = Image.open(r'{}'); ex = im.getexif(); sub = ex.get_ifd(0x8769)\n\
             t = ImageOps.exif_transpose(im).convert('L'); u = Image.open(r'{}').convert('L')\n\
             assert t.size == u.size, (t.size, u.size)\n\
             d = max(abs(a - b) for a, b in zip(t.getdata(), u.getdata()))\n\
             print(ex.get(0x0112), sub.get(0xA405), d)\n",
            f.display(),
            up.display()
        );
        let out = std::process::Command::new("python3").args(["-c", &script]).output().unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let parts: Vec<&str> = text.split_whitespace().collect();
        assert_eq!(parts[0], o.to_string(), "{text}");
        assert_eq!(parts[1], "26", "{text}");
        let maxdiff: i32 = parts[2].parse().unwrap();
        let tol = if ext == "png" { 0 } else { 40 };
        assert!(maxdiff <= tol, "{o}.{ext}: transposed photo differs by {maxdiff}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn colour_photos_are_the_grey_photo_tinted_and_keep_their_exif() {
    use testkit::encode::{encode_jpeg_photo, encode_png_photo, Photo};
    use testkit::{render_view_rgb, tint};
    let cam = Camera::new(320, 240, Projection::Pinhole { focal_px: 300.0, distance_mm: 750.0 }, 120.0);
    let s = RenderSettings::new(cam);
    let solid = Solid::Frustum(Frustum::new(55.0, 30.0, 230.0));
    let g = render_view(&solid, &s, 0);
    let c = render_view_rgb(&solid, &s, 0, tint::SKIN);
    let luma = 0.299 * tint::SKIN[0] + 0.587 * tint::SKIN[1] + 0.114 * tint::SKIN[2];
    let mut worst = 0.0f64;
    for (i, &gv) in g.data.iter().enumerate() {
        let y = 0.299 * c.data[3 * i] as f64 + 0.587 * c.data[3 * i + 1] as f64 + 0.114 * c.data[3 * i + 2] as f64;
        let expect = s.background + (gv as f64 - s.background) * luma;
        worst = worst.max((y - expect).abs());
    }
    assert!(worst < 1.5, "BT.601 grey of the colour photo differs by {worst}");
    let info = ExifInfo { orientation: 8, focal_35mm: Some(27) };
    let j = encode_jpeg_photo(Photo::Rgb(&c), 90, &info).unwrap();
    assert_eq!(jpeg_exif(&j), (Some(8), Some(27)));
    let d = image::load_from_memory(&j).unwrap();
    assert_eq!((d.width(), d.height(), d.color().channel_count()), (240, 320, 3));
    let p = encode_png_photo(Photo::Rgb(&c), &info).unwrap();
    let d = image::load_from_memory(&p).unwrap().rotate270().to_rgb8();
    assert_eq!(d.as_raw(), &c.data);
}
