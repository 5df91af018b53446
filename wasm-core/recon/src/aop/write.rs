//! Writing an AOP file as the samples are written: the format's name once
//! more as the first comment, the spokes by their spacing, the slice
//! heights listed, values one a line, CRLF (Windows CAD/CAM programs read
//! it; so do the others).

use super::Aop;

/// A number as the files write it: whole numbers bare, else to 3 decimals.
fn num(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() < 1e9 {
        format!("{v:.0}")
    } else {
        format!("{v:.3}")
    }
}

pub fn write(aop: &Aop) -> String {
    let mut out: Vec<String> = vec!["AAOP1".into()];
    // A comment that reads as END COMMENTS would end them early.
    out.extend(
        aop.comments
            .iter()
            .map(|c| c.replace(['\r', '\n'], " "))
            .filter(|c| !c.trim().eq_ignore_ascii_case("END COMMENTS")),
    );
    out.push("END COMMENTS".into());
    out.push("CYLINDRICAL".into());
    out.push(super::side_word(aop.side).into());
    out.push(aop.landmarks.len().to_string());
    for l in &aop.landmarks {
        out.push(l.name.clone());
        out.push(l.points.len().to_string());
        for p in &l.points {
            out.extend(p.iter().map(|&v| num(v)));
        }
    }
    out.push(aop.spokes().to_string());
    match aop.spoke_spacing_deg {
        Some(d) => out.push(num(d)),
        None => {
            out.push("0".into());
            out.extend(aop.spoke_angles_deg.iter().map(|&a| num(a)));
        }
    }
    out.push(aop.slices().to_string());
    out.push("0".into());
    out.extend(aop.slice_heights_mm.iter().map(|&h| format!("{h:.3}")));
    out.extend(aop.radii.iter().map(|&r| format!("{r:.3}")));
    let mut text = out.join("\r\n");
    text.push_str("\r\n");
    text
}
