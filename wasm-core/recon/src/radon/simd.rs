//! The back-projection's hot loop (a row and its point mirror, see
//! `plan::accumulate_pair`) in WebAssembly SIMD: four f32 pixels or two f64
//! pixels at a time. Each lane does the scalar loop's operations in the same
//! order (the same position, the same table entry, the same sum), so the
//! SIMD build and the plain build give the same bits; only the table reads
//! are one lane at a time (WebAssembly has no gather). Compiled only with
//! `-C target-feature=+simd128`; the plain build runs the scalar loop.

use core::arch::wasm32::*;

/// f32: pixels `0..4k` of `row` (and their mirrors, `mirror` walked
/// backwards); returns `4k`, the pixels done.
#[inline(always)]
pub(super) fn pair_f32<const N: usize>(
    row: &mut [f32],
    mirror: &mut [f32],
    t0: [f32; N],
    cos: [f32; N],
    lines: [&[[f32; 2]]; N],
    mirror_lines: [&[[f32; 2]]; N],
    below: f32,
) -> usize {
    if row.len() != mirror.len() || lines.iter().chain(&mirror_lines).any(|l| l.is_empty()) {
        return 0;
    }
    let len = row.len();
    let done = len - len % 4;
    let magic = f32x4_splat(12_582_912.0);
    let belowv = f32x4_splat(below);
    let mask = u32x4_splat(0x3f_ffff);
    let t0v: [v128; N] = core::array::from_fn(|n| f32x4_splat(t0[n]));
    let cosv: [v128; N] = core::array::from_fn(|n| f32x4_splat(cos[n]));
    let last: [v128; N] = core::array::from_fn(|n| u32x4_splat((lines[n].len().min(mirror_lines[n].len()) - 1) as u32));
    let mut j = 0;
    while j < done {
        let jf = f32x4_add(f32x4_splat(j as f32), f32x4(0.0, 1.0, 2.0, 3.0));
        let mut sum = f32x4_splat(0.0);
        let mut msum = f32x4_splat(0.0);
        for n in 0..N {
            let t = f32x4_add(t0v[n], f32x4_mul(jf, cosv[n]));
            let k = u32x4_min(v128_and(f32x4_add(f32x4_add(t, belowv), magic), mask), last[n]);
            let ks = [
                u32x4_extract_lane::<0>(k) as usize,
                u32x4_extract_lane::<1>(k) as usize,
                u32x4_extract_lane::<2>(k) as usize,
                u32x4_extract_lane::<3>(k) as usize,
            ];
            let (b, s) = gather_f32(lines[n], ks);
            let (mb, ms) = gather_f32(mirror_lines[n], ks);
            sum = f32x4_add(sum, f32x4_add(b, f32x4_mul(t, s)));
            msum = f32x4_add(msum, f32x4_add(mb, f32x4_mul(t, ms)));
        }
        // SAFETY: j + 4 <= done <= len, and len - j - 4 >= 0: both in bounds.
        unsafe {
            let p = row.as_mut_ptr().add(j) as *mut v128;
            v128_store(p, f32x4_add(v128_load(p), sum));
            let q = mirror.as_mut_ptr().add(len - j - 4) as *mut v128;
            let rev = i32x4_shuffle::<3, 2, 1, 0>(msum, msum);
            v128_store(q, f32x4_add(v128_load(q), rev));
        }
        j += 4;
    }
    done
}

/// The (b, s) pairs at four indices (each at most the table's last), as a
/// vector of b and a vector of s.
#[inline(always)]
fn gather_f32(table: &[[f32; 2]], ks: [usize; 4]) -> (v128, v128) {
    debug_assert!(ks.iter().all(|&k| k < table.len()));
    let base = table.as_ptr();
    // SAFETY: the caller clamped each index to the table's last entry, and
    // each entry is 8 bytes.
    unsafe {
        let at = |k: usize| base.add(k) as *const u64;
        let lo = v128_load64_lane::<1>(v128_load64_zero(at(ks[0])), at(ks[1]));
        let hi = v128_load64_lane::<1>(v128_load64_zero(at(ks[2])), at(ks[3]));
        (i32x4_shuffle::<0, 2, 4, 6>(lo, hi), i32x4_shuffle::<1, 3, 5, 7>(lo, hi))
    }
}

/// f64: pixels `0..2k`, as [`pair_f32`].
#[inline(always)]
pub(super) fn pair_f64<const N: usize>(
    row: &mut [f64],
    mirror: &mut [f64],
    t0: [f64; N],
    cos: [f64; N],
    lines: [&[[f64; 2]]; N],
    mirror_lines: [&[[f64; 2]]; N],
    below: f64,
) -> usize {
    if row.len() != mirror.len() || lines.iter().chain(&mirror_lines).any(|l| l.is_empty()) {
        return 0;
    }
    let len = row.len();
    let done = len - len % 2;
    let magic = f64x2_splat(6_755_399_441_055_744.0);
    let belowv = f64x2_splat(below);
    let t0v: [v128; N] = core::array::from_fn(|n| f64x2_splat(t0[n]));
    let cosv: [v128; N] = core::array::from_fn(|n| f64x2_splat(cos[n]));
    let last: [usize; N] = core::array::from_fn(|n| lines[n].len().min(mirror_lines[n].len()) - 1);
    let mut j = 0;
    while j < done {
        let jf = f64x2(j as f64, (j + 1) as f64);
        let mut sum = f64x2_splat(0.0);
        let mut msum = f64x2_splat(0.0);
        for n in 0..N {
            let t = f64x2_add(t0v[n], f64x2_mul(jf, cosv[n]));
            let u = f64x2_add(f64x2_add(t, belowv), magic);
            let k0 = ((i64x2_extract_lane::<0>(u) as u64 & 0x3f_ffff) as usize).min(last[n]);
            let k1 = ((i64x2_extract_lane::<1>(u) as u64 & 0x3f_ffff) as usize).min(last[n]);
            let (b, s) = gather_f64(lines[n], k0, k1);
            let (mb, ms) = gather_f64(mirror_lines[n], k0, k1);
            sum = f64x2_add(sum, f64x2_add(b, f64x2_mul(t, s)));
            msum = f64x2_add(msum, f64x2_add(mb, f64x2_mul(t, ms)));
        }
        // SAFETY: j + 2 <= done <= len, and len - j - 2 >= 0: both in bounds.
        unsafe {
            let p = row.as_mut_ptr().add(j) as *mut v128;
            v128_store(p, f64x2_add(v128_load(p), sum));
            let q = mirror.as_mut_ptr().add(len - j - 2) as *mut v128;
            let rev = i64x2_shuffle::<1, 0>(msum, msum);
            v128_store(q, f64x2_add(v128_load(q), rev));
        }
        j += 2;
    }
    done
}

/// The (b, s) pairs at two indices (each at most the table's last).
#[inline(always)]
fn gather_f64(table: &[[f64; 2]], k0: usize, k1: usize) -> (v128, v128) {
    debug_assert!(k0 < table.len() && k1 < table.len());
    let base = table.as_ptr();
    // SAFETY: the caller clamped both indices to the table's last entry, and
    // each entry is 16 bytes.
    let (a, b) = unsafe { (v128_load(base.add(k0) as *const v128), v128_load(base.add(k1) as *const v128)) };
    (i64x2_shuffle::<0, 2>(a, b), i64x2_shuffle::<1, 3>(a, b))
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
