// Scratch: zune-jpeg luma vs YCbCr: same Y?
use zune_core::bytestream::ZCursor;
use zune_core::colorspace::ColorSpace;
use zune_core::options::DecoderOptions;
use zune_jpeg::JpegDecoder;
fn main() {
    let p = std::env::args().nth(1).unwrap();
    let bytes = std::fs::read(p).unwrap();
    let dec = |cs| {
        let mut d = JpegDecoder::new_with_options(
            ZCursor::new(&bytes[..]),
            DecoderOptions::default().jpeg_set_out_colorspace(cs),
        );
        d.decode().unwrap()
    };
    let y = dec(ColorSpace::Luma);
    let ycc = dec(ColorSpace::YCbCr);
    let diff = y.iter().zip(ycc.chunks(3)).filter(|(a, b)| **a != b[0]).count();
    println!("luma {} ycc {} differing {}", y.len(), ycc.len(), diff);
}
