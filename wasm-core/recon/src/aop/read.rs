//! Reading an AOP file (see mod.rs for the format). A malformed file is one
//! sentence naming the file, the line and what was expected there.

use super::{Aop, Landmark};
use crate::error::{ReconError, Result};
use crate::settings::Side;

/// The file's lines, numbered from 1; CR, LF and CRLF all end a line.
fn lines(text: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let b = text.as_bytes();
    let (mut start, mut i, mut n) = (0, 0, 1);
    while i < b.len() {
        if b[i] == b'\r' || b[i] == b'\n' {
            out.push((n, &text[start..i]));
            n += 1;
            if b[i] == b'\r' && b.get(i + 1) == Some(&b'\n') {
                i += 1;
            }
            start = i + 1;
        }
        i += 1;
    }
    if start < b.len() {
        out.push((n, &text[start..]));
    }
    out
}

struct Cursor<'a> {
    name: &'a str,
    lines: Vec<(usize, &'a str)>,
    at: usize,
}

impl<'a> Cursor<'a> {
    fn bad(&self, line: usize, what: &str, found: &str) -> ReconError {
        ReconError::input(
            self.name,
            format!("is not a valid AOP file: line {line} should be {what}, but it is {found}"),
        )
    }

    /// The next line, trimmed, or an error saying what was expected.
    fn next(&mut self, what: &str) -> Result<(usize, &'a str)> {
        match self.lines.get(self.at) {
            Some(&(n, l)) => {
                self.at += 1;
                Ok((n, l.trim()))
            }
            None => {
                let n = self.lines.last().map_or(1, |l| l.0 + 1);
                Err(self.bad(n, what, "past the end of the file"))
            }
        }
    }

    fn number(&mut self, what: &str) -> Result<(usize, f64)> {
        let (n, l) = self.next(what)?;
        match l.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok((n, v)),
            _ => Err(self.bad(n, what, &found(l))),
        }
    }

    fn count(&mut self, what: &str, max: usize) -> Result<(usize, usize)> {
        let (n, l) = self.next(what)?;
        match l.parse::<f64>() {
            Ok(v) if v.fract() == 0.0 && (0.0..=max as f64).contains(&v) => Ok((n, v as usize)),
            _ => Err(self.bad(n, what, &found(l))),
        }
    }
}

fn found(l: &str) -> String {
    if l.is_empty() {
        "empty".to_string()
    } else {
        let short: String = l.chars().take(40).collect();
        format!("'{short}'")
    }
}

/// Read an AOP file. `name` names it in errors.
pub fn read(bytes: &[u8], name: &str) -> Result<Aop> {
    let text = String::from_utf8_lossy(bytes);
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    let mut c = Cursor { name, lines: lines(text), at: 0 };
    let (n, first) = c.next("AAOP1, the first line of an AOP file")?;
    if first != "AAOP1" {
        return Err(c.bad(n, "AAOP1, the first line of an AOP file", &found(first)));
    }
    let mut comments = Vec::new();
    loop {
        let (_, l) = c.next("END COMMENTS after the comment lines")?;
        if l.eq_ignore_ascii_case("END COMMENTS") {
            break;
        }
        comments.push(l.to_string());
    }
    let (n, kind) = c.next("CYLINDRICAL")?;
    if !kind.eq_ignore_ascii_case("CYLINDRICAL") {
        return Err(c.bad(n, "CYLINDRICAL (only cylindrical AOP files can be read)", &found(kind)));
    }
    let (n, side) = c.next("the side: LEFT, RIGHT or NONE")?;
    let side = Side::parse(side).ok_or_else(|| c.bad(n, "the side: LEFT, RIGHT or NONE", &found(side)))?;

    let (_, n_land) = c.count("the number of landmarks (a whole number)", 10_000)?;
    let mut landmarks = Vec::with_capacity(n_land.min(100));
    for _ in 0..n_land {
        let (_, lname) = c.next("a landmark's name")?;
        let (_, n_pts) = c.count("the number of points of the landmark (a whole number)", 100_000)?;
        let mut points = Vec::with_capacity(n_pts.min(1000));
        for _ in 0..n_pts {
            let mut p = [0.0; 3];
            for v in p.iter_mut() {
                *v = c.number("a landmark point's coordinate (a number)")?.1;
            }
            points.push(p);
        }
        landmarks.push(Landmark { name: lname.to_string(), points });
    }

    let (n, spokes) = c.count("the number of spokes (a whole number)", 36_000)?;
    if spokes < 3 {
        return Err(c.bad(n, "the number of spokes (at least 3)", &found(&spokes.to_string())));
    }
    let (n, spacing) = c.number("the spokes' spacing in degrees (a number)")?;
    let (spoke_angles_deg, spoke_spacing_deg) = if spacing == 0.0 {
        let mut a = Vec::with_capacity(spokes);
        for _ in 0..spokes {
            a.push(c.number("a spoke's angle in degrees (a number)")?.1);
        }
        (a, None)
    } else {
        if !(spacing > 0.0) || (spokes as f64 * spacing - 360.0).abs() > 0.01 {
            return Err(c.bad(
                n,
                &format!("the spokes' spacing: {spokes} spokes go once round every {} degrees", 360.0 / spokes as f64),
                &found(&spacing.to_string()),
            ));
        }
        ((0..spokes).map(|j| (j + 1) as f64 * spacing).collect(), Some(spacing))
    };
    let mut turns: Vec<f64> = spoke_angles_deg.iter().map(|a| a.rem_euclid(360.0)).collect();
    turns.sort_by(f64::total_cmp);
    if turns.windows(2).any(|w| w[1] - w[0] < 1e-6) || turns[0] + 360.0 - turns[spokes - 1] < 1e-6 {
        return Err(ReconError::input(name, "is not a valid AOP file: two of its spokes have the same angle"));
    }

    let (n, slices) = c.count("the number of slices (a whole number)", 100_000)?;
    if slices < 2 {
        return Err(c.bad(n, "the number of slices (at least 2)", &found(&slices.to_string())));
    }
    let (n, spacing) = c.number("the slices' spacing in mm (a number)")?;
    let slice_heights_mm: Vec<f64> = if spacing == 0.0 {
        let mut h: Vec<f64> = Vec::with_capacity(slices);
        for _ in 0..slices {
            let (n, v) = c.number("a slice's height in mm (a number)")?;
            if h.last().is_some_and(|&p| v <= p) {
                return Err(c.bad(n, "a slice's height, above the one before", &found(&v.to_string())));
            }
            h.push(v);
        }
        h
    } else if spacing > 0.0 {
        (0..slices).map(|k| k as f64 * spacing).collect()
    } else {
        return Err(c.bad(n, "the slices' spacing in mm (0 or more)", &found(&spacing.to_string())));
    };

    let mut radii = Vec::with_capacity(slices * spokes);
    for k in 0..slices {
        for j in 0..spokes {
            let what = format!("the radius of spoke {} of slice {} in mm (a number, 0 or more)", j + 1, k + 1);
            let (n, r) = c.number(&what)?;
            if r < 0.0 {
                return Err(c.bad(n, &what, &found(&r.to_string())));
            }
            radii.push(r);
        }
    }
    while let Some(&(n, l)) = c.lines.get(c.at) {
        if !l.trim().is_empty() {
            return Err(c.bad(n, &format!("the end of the file after its {} radii", radii.len()), &found(l.trim())));
        }
        c.at += 1;
    }
    Ok(Aop { comments, side, landmarks, spoke_angles_deg, spoke_spacing_deg, slice_heights_mm, radii })
}
