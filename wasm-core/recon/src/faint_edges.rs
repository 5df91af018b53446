//! Sides of an outline the photo cannot place, and the slack they get in
//! the hull.
//!
//! Against a learned background, a side of the model can be nearly the
//! colour of what lies behind it: a plaster model's shaded side against its
//! own shadow on the turntable, a skin-coloured model's shaded side on a
//! beige cloth. There the segmentation cuts the outline wherever the
//! difference happens to cross its threshold, often well inside the model,
//! and the hull, which keeps only what every photo calls the model, keeps
//! each such bite. The light is fixed while the model turns, so the faint
//! side is the same side of every photo, and the other side of every photo
//! is clear: a photo's faint side is left to the other photos, which see
//! that part of the model on their clear side.
//!
//! Such a bite has a sharp signature: a limb's outline moves a pixel or
//! two from one image row to the next, and at a bite it jumps inwards by
//! many in one row and stays there until it jumps back (or the base is
//! reached). The rows between get slack on that side, out to the edge
//! before the jump: the hull then takes that side from the other photos.

use crate::grid::Mask;
use crate::segment::signed_distance;

/// An outline's edge that moves inwards by this many px from one row to
/// the next opens a bite...
const JUMP_PX: f64 = 6.0;
/// ...when it was moving by less than this per row over the rows before.
const CALM_PX: f64 = 1.5;
const CALM_ROWS: usize = 3;
/// The bite closes where the edge is back within this of where it was.
const BACK_PX: f64 = 3.0;
/// Slack beyond the edge before the jump, px.
const MARGIN_PX: f64 = 3.0;
/// Rows narrower than this are not judged (the tip), px.
const MIN_WIDTH: usize = 12;

/// A bite runs at most this share of the outline's rows.
const MAX_RUN_SHARE: f64 = 0.4;

/// Slack per row for one side: `e[r]` is that side's edge on row r,
/// measured inwards (larger is further into the model), None where the row
/// is not judged. A bite opens with a jump inwards from a calm edge and
/// closes where the edge is back; `open_end` accepts one still open at the
/// last judged row (scanning down: a bite that runs into the base, where
/// the model's shaded side meets its shadow). The slack is the edge's
/// distance from where it was before the jump, never more than the jump.
fn bites(e: &[Option<f64>], open_end: bool) -> Vec<f64> {
    let n = e.len();
    let mut slack = vec![0f64; n];
    let last = e.iter().rposition(|x| x.is_some()).unwrap_or(0);
    let judged = e.iter().filter(|x| x.is_some()).count();
    let max_run = (MAX_RUN_SHARE * judged as f64).ceil() as usize;
    let calm = |r: usize| -> bool {
        r > CALM_ROWS
            && (r - CALM_ROWS..=r).all(|q| match (e[q - 1], e[q]) {
                (Some(a), Some(b)) => (b - a).abs() < CALM_PX,
                _ => false,
            })
    };
    let mut r = 1;
    while r < n {
        let (Some(before), Some(now)) = (e[r - 1], e[r]) else {
            r += 1;
            continue;
        };
        let jump = now - before;
        if jump < JUMP_PX || !calm(r - 1) {
            r += 1;
            continue;
        }
        let mut q = r;
        let mut closed = false;
        while q < n && q - r <= max_run {
            let Some(x) = e[q] else { break };
            if x <= before + BACK_PX {
                closed = true;
                break;
            }
            q += 1;
        }
        let ran_out = !closed && q > last && open_end;
        if closed || ran_out {
            for p in r..q.min(n) {
                if let Some(x) = e[p] {
                    slack[p] = slack[p].max((x - before).min(jump) + MARGIN_PX);
                }
            }
        }
        r += 1;
    }
    slack
}

/// Per crop row, the slack (px) of the outline's left and right sides,
/// interleaved (`[left0, right0, left1, ...]`), of the outline `mask`
/// (w x h). Empty when the outline has no bite.
pub fn find(mask: &[u8], w: usize, h: usize) -> Vec<u16> {
    if mask.len() != w * h || h < 2 {
        return Vec::new();
    }
    let mut left = Vec::with_capacity(h);
    let mut right = Vec::with_capacity(h);
    for r in 0..h {
        let row = &mask[r * w..(r + 1) * w];
        match (row.iter().position(|&m| m != 0), row.iter().rposition(|&m| m != 0)) {
            (Some(a), Some(b)) if b - a >= MIN_WIDTH => {
                left.push(Some(a as f64));
                right.push(Some(-(b as f64)));
            }
            _ => {
                left.push(None);
                right.push(None);
            }
        }
    }
    // Down the rows and up them: a bite may open either way.
    let both = |e: &[Option<f64>]| -> Vec<f64> {
        let down = bites(e, true);
        let rev: Vec<Option<f64>> = e.iter().rev().copied().collect();
        let mut up = bites(&rev, false);
        up.reverse();
        down.iter().zip(&up).map(|(a, b)| a.max(*b)).collect()
    };
    let (l, r) = (both(&left), both(&right));
    if l.iter().chain(&r).all(|&s| s == 0.0) {
        return Vec::new();
    }
    l.iter()
        .zip(&r)
        .flat_map(|(a, b)| [a.ceil().min(u16::MAX as f64) as u16, b.ceil().min(u16::MAX as f64) as u16])
        .collect()
}

/// The signed distance the hull carves with: `sdf` (w x h, px, positive
/// inside), each side of a row let out by its slack (`find`). The max of
/// two distance maps, so it is as smooth (1-Lipschitz) as either.
pub fn loosened(sdf: &[f32], mask: &[u8], w: usize, h: usize, slack: &[u16]) -> Option<Vec<f32>> {
    if slack.len() != 2 * h || !slack.iter().any(|&s| s != 0) || sdf.len() != w * h || mask.len() != w * h {
        return None;
    }
    let mut extra = Mask::new(w, h);
    for r in 0..h {
        let row = &mask[r * w..(r + 1) * w];
        let (Some(l), Some(rt)) = (row.iter().position(|&m| m != 0), row.iter().rposition(|&m| m != 0)) else {
            continue;
        };
        let (sl, sr) = (slack[2 * r] as usize, slack[2 * r + 1] as usize);
        for x in l.saturating_sub(sl)..l {
            extra.data[r * w + x] = 1;
        }
        for x in rt + 1..(rt + 1 + sr).min(w) {
            extra.data[r * w + x] = 1;
        }
    }
    let d = signed_distance(&extra);
    Some(sdf.iter().zip(&d).map(|(&a, &b)| a.max(b)).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A limb-like outline w x h: a body 60 px wide that tapers to a
    /// rounded top, with `left(r)` giving its left edge on row r.
    fn outline(w: usize, h: usize, left: &dyn Fn(usize) -> Option<usize>) -> Vec<u8> {
        let mut m = vec![0u8; w * h];
        for r in 0..h {
            // A dome over the first 30 rows, then straight sides.
            let half = if r < 30 { (30.0 * (1.0 - ((30 - r) as f64 / 30.0).powi(2)).sqrt()) as usize } else { 30 };
            let (a, b) = (50 - half, 50 + half);
            let a = left(r).unwrap_or(a).max(a);
            for x in a..=b {
                m[r * w + x] = 1;
            }
        }
        m
    }

    #[test]
    fn a_bite_gets_slack_out_to_the_edge_before_it() {
        let (w, h) = (100, 200);
        // The left edge jumps 18 px in at row 120 and stays there to the
        // base, as a shaded side does against its own shadow.
        let m = outline(w, h, &|r| (r >= 120).then_some(38));
        let s = find(&m, w, h);
        assert_eq!(s.len(), 2 * h);
        for r in 0..h {
            let (l, rt) = (s[2 * r], s[2 * r + 1]);
            assert_eq!(rt, 0, "row {r}: the clear side carves");
            if r >= 120 {
                assert_eq!(l as f64, 18.0 + MARGIN_PX, "row {r}");
            } else {
                assert_eq!(l, 0, "row {r}");
            }
        }
        // The carving map lets the bite out; the outline itself is kept.
        let sdf = signed_distance(&Mask { width: w, height: h, data: m.clone() });
        let carve = loosened(&sdf, &m, w, h, &s).expect("slack");
        assert!(carve[150 * w + 25] > 0.0 && sdf[150 * w + 25] < 0.0, "inside the bite");
        assert!(carve[150 * w + 15] < 0.0, "beyond the slack");
        assert_eq!(carve[80 * w + 15], sdf[80 * w + 15], "above the bite");
    }

    #[test]
    fn a_notch_closes_and_a_clean_outline_has_no_slack() {
        let (w, h) = (100, 200);
        let notch = outline(w, h, &|r| (100..112).contains(&r).then_some(42));
        let s = find(&notch, w, h);
        for r in 0..h {
            let want = if (100..112).contains(&r) { 22.0 + MARGIN_PX } else { 0.0 };
            assert_eq!(s[2 * r] as f64, want, "row {r}");
        }
        // A tapering top, straight sides, no bite: nothing.
        assert!(find(&outline(w, h, &|_| None), w, h).is_empty());
        // An outgrowth (a shadow taken for the model) is no bite, however
        // it is scanned.
        let (w, h) = (140, 200);
        let mut out = vec![0u8; w * h];
        for r in 30..h {
            let a = if r >= 150 { 20 } else { 60 };
            for x in a..=120 {
                out[r * w + x] = 1;
            }
        }
        assert!(find(&out, w, h).is_empty(), "{:?}", find(&out, w, h));
    }
}
