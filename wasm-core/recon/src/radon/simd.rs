//! The back-projection's hot loop (`plan::accumulate`: a pass of groups
//! along a row span and the outputs that share its positions) in WebAssembly
//! SIMD: four f32 pixels or two f64 pixels at a time. Each lane does the
//! scalar loop's operations in the same order (the same position, the same
//! table entry, the same sum), so the SIMD build and the plain build give
//! the same bits; only the table reads are one lane at a time (WebAssembly
//! has no gather). Compiled only with `-C target-feature=+simd128`; the
//! plain build runs the scalar loop.

use super::plan::{Pass, Real};
use core::arch::wasm32::*;

/// The loop for one width, from that width's vector operations: `$iota(j)`
/// is pixels j, j + 1, ... as floats, `$indices(u, last)` the lanes' table
/// indices (the low bits of u, at most `last`), `$gather` the (b, s) pairs
/// at those indices as a vector of b and one of s, `$reverse` the lanes in
/// reverse order (the odd outputs walk backwards).
macro_rules! lanes {
    ($name:ident, $t:ty, $lanes:literal, $splat:ident, $add:ident, $mul:ident, $iota:ident, $indices:ident, $gather:ident, $reverse:ident) => {
        /// Pixels `0..k` of each output, k the whole vectors in the span; returns k.
        #[inline(always)]
        pub(super) fn $name<const N: usize, const W: usize>(
            outs: &mut [&mut [$t]; W],
            pass: &Pass<'_, $t, [$t; 2], N, W>,
        ) -> usize {
            let len = outs[0].len();
            if outs.iter().any(|o| o.len() != len) || pass.tables.iter().any(|l| l.is_empty()) {
                return 0;
            }
            let done = len - len % $lanes;
            let magic = $splat(<$t as Real>::MAGIC);
            let below = $splat(pass.below);
            let t0: [v128; N] = core::array::from_fn(|n| $splat(pass.t0[n]));
            let cos: [v128; N] = core::array::from_fn(|n| $splat(pass.cos[n]));
            let last: [usize; N] = core::array::from_fn(|n| pass.tables[n].len() - 1);
            let mut j = 0;
            while j < done {
                let jf = $iota(j);
                let mut sums = [$splat(0.0); W];
                for n in 0..N {
                    let t = $add(t0[n], $mul(jf, cos[n]));
                    let ks = $indices($add($add(t, below), magic), last[n]);
                    for (w, sum) in sums.iter_mut().enumerate() {
                        let (b, s) = $gather(pass.tables[n], ks, w);
                        *sum = $add(*sum, $add(b, $mul(t, s)));
                    }
                }
                for (w, (out, sum)) in outs.iter_mut().zip(sums).enumerate() {
                    let (at, v) = if w % 2 == 0 { (j, sum) } else { (len - j - $lanes, $reverse(sum)) };
                    // SAFETY: j + lanes <= done <= len, so at..at + lanes is in bounds.
                    unsafe {
                        let p = out.as_mut_ptr().add(at) as *mut v128;
                        v128_store(p, $add(v128_load(p), v));
                    }
                }
                j += $lanes;
            }
            done
        }
    };
}

lanes!(lanes_f32, f32, 4, f32x4_splat, f32x4_add, f32x4_mul, iota_f32, indices_f32, gather_f32, reverse_f32);
lanes!(lanes_f64, f64, 2, f64x2_splat, f64x2_add, f64x2_mul, iota_f64, indices_f64, gather_f64, reverse_f64);

#[inline(always)]
fn iota_f32(j: usize) -> v128 {
    f32x4_add(f32x4_splat(j as f32), f32x4(0.0, 1.0, 2.0, 3.0))
}

#[inline(always)]
fn iota_f64(j: usize) -> v128 {
    f64x2(j as f64, (j + 1) as f64)
}

#[inline(always)]
fn indices_f32(u: v128, last: usize) -> [usize; 4] {
    let k = u32x4_min(v128_and(u, u32x4_splat(0x3f_ffff)), u32x4_splat(last as u32));
    [
        u32x4_extract_lane::<0>(k) as usize,
        u32x4_extract_lane::<1>(k) as usize,
        u32x4_extract_lane::<2>(k) as usize,
        u32x4_extract_lane::<3>(k) as usize,
    ]
}

#[inline(always)]
fn indices_f64(u: v128, last: usize) -> [usize; 2] {
    // The low 22 bits of each f64 lane are the low half of its two u32
    // lanes, the high half zero after the mask: mask and clamp in one go.
    let k = u32x4_min(v128_and(u, i64x2_splat(0x3f_ffff)), u32x4_splat(last as u32));
    [u32x4_extract_lane::<0>(k) as usize, u32x4_extract_lane::<2>(k) as usize]
}

/// Output w's (b, s) pairs at four indices (each at most the table's
/// last), as a vector of b and a vector of s.
#[inline(always)]
fn gather_f32<const W: usize>(table: &[[[f32; 2]; W]], ks: [usize; 4], w: usize) -> (v128, v128) {
    debug_assert!(ks.iter().all(|&k| k < table.len()) && w < W);
    let base = table.as_ptr();
    // SAFETY: the caller clamped each index to the table's last entry, w is
    // one of its W pairs, and each pair is 8 bytes.
    unsafe {
        let at = |k: usize| (base.add(k) as *const [f32; 2]).add(w) as *const u64;
        let lo = v128_load64_lane::<1>(v128_load64_zero(at(ks[0])), at(ks[1]));
        let hi = v128_load64_lane::<1>(v128_load64_zero(at(ks[2])), at(ks[3]));
        (i32x4_shuffle::<0, 2, 4, 6>(lo, hi), i32x4_shuffle::<1, 3, 5, 7>(lo, hi))
    }
}

/// Output w's (b, s) pairs at two indices (each at most the table's last).
#[inline(always)]
fn gather_f64<const W: usize>(table: &[[[f64; 2]; W]], [k0, k1]: [usize; 2], w: usize) -> (v128, v128) {
    debug_assert!(k0 < table.len() && k1 < table.len() && w < W);
    let base = table.as_ptr();
    // SAFETY: the caller clamped both indices to the table's last entry, w
    // is one of its W pairs, and each pair is 16 bytes.
    let (a, b) = unsafe {
        let at = |k: usize| (base.add(k) as *const [f64; 2]).add(w) as *const v128;
        (v128_load(at(k0)), v128_load(at(k1)))
    };
    (i64x2_shuffle::<0, 2>(a, b), i64x2_shuffle::<1, 3>(a, b))
}

#[inline(always)]
fn reverse_f32(v: v128) -> v128 {
    i32x4_shuffle::<3, 2, 1, 0>(v, v)
}

#[inline(always)]
fn reverse_f64(v: v128) -> v128 {
    i64x2_shuffle::<1, 0>(v, v)
}

/// b + t s for four slices at once (`plan::BATCH`): the same multiply and
/// add per lane as the scalar loop.
#[inline(always)]
pub(super) fn batch_at_f32([b, s]: [[f32; 4]; 2], t: f32) -> [f32; 4] {
    // SAFETY: [f32; 4] and v128 have the same size; v128_load/store take any alignment.
    unsafe {
        let bv = v128_load(b.as_ptr() as *const v128);
        let sv = v128_load(s.as_ptr() as *const v128);
        core::mem::transmute::<v128, [f32; 4]>(f32x4_add(bv, f32x4_mul(f32x4_splat(t), sv)))
    }
}

#[inline(always)]
pub(super) fn batch_add_f32(a: &mut [f32; 4], v: [f32; 4]) {
    // SAFETY: as in batch_at_f32.
    unsafe {
        let p = a.as_mut_ptr() as *mut v128;
        v128_store(p, f32x4_add(v128_load(p), v128_load(v.as_ptr() as *const v128)));
    }
}
