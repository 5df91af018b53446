//! IradonPlan (cached, f64) against the reference iradon: the same bits,
//! for every filter, interpolation, circle and output size, on random
//! sinograms, and when a plan is reused for many sinograms.

mod fbp_common;
use fbp_common::*;
use recon::radon::{iradon, Filter, Interpolation, IradonOptions, IradonPlan, PlanCache, PlanKey};

/// A small deterministic generator (no dependency for one test).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn random_sinogram(n_det: usize, n_angles: usize, rng: &mut Lcg) -> Vec<f64> {
    (0..n_det * n_angles).map(|_| if rng.next() < 0.3 { 0.0 } else { rng.next() * 4.0 - 1.0 }).collect()
}

fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn plan_is_the_reference_bit_for_bit() {
    let turntable: Vec<f64> = (0..36).map(|k| k as f64 * 10.0).collect();
    let odd: Vec<f64> = (0..23).map(|k| k as f64 * 360.0 / 23.0 + 1.5).collect();
    let filters = [Filter::Ramp, Filter::SheppLogan, Filter::Cosine, Filter::Hamming, Filter::Hann, Filter::None];
    let interps = [Interpolation::Linear, Interpolation::Nearest, Interpolation::Cubic];
    let mut rng = Lcg(7);
    let mut cases = 0;
    for (k, n_det) in [4usize, 5, 17, 32, 41].into_iter().enumerate() {
        for (thetas, name) in [(&turntable, "turntable"), (&odd, "odd"), (&linspace180(7), "half turn")] {
            for circle in [true, false] {
                for output_size in [None, Some(3), Some(n_det + 9)] {
                    let filter = filters[(k + cases) % filters.len()];
                    let interpolation = interps[cases % interps.len()];
                    let o = opts(filter, interpolation, circle, output_size);
                    let mut plan = IradonPlan::new(n_det, thetas, &o).unwrap();
                    let size = plan.output_size();
                    let mut out = vec![f64::NAN; size * size];
                    // Twice each: no state carried from one sinogram to the next.
                    for _ in 0..2 {
                        let sino = random_sinogram(n_det, thetas.len(), &mut rng);
                        let (want, want_size) = iradon(&sino, n_det, thetas, &o).unwrap();
                        assert_eq!(size, want_size);
                        plan.reconstruct(&sino, &mut out).unwrap();
                        assert!(
                            same_bits(&out, &want),
                            "n_det {n_det}, {name} angles, {o:?}: differs from the reference"
                        );
                    }
                    cases += 1;
                }
            }
        }
    }
    assert!(cases >= 90);
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn thesis_geometry_is_the_reference_bit_for_bit() {
    // The geometry the library's per-slice loop uses (fast path).
    let thetas: Vec<f64> = (0..36).map(|k| k as f64 * 10.0).collect();
    let n_det = 309;
    let image = random_circle(n_det, 3);
    let (sino, _) = recon::radon::radon(&image, n_det, &thetas, true).unwrap();
    let o = IradonOptions::default();
    let (want, size) = iradon(&sino, n_det, &thetas, &o).unwrap();
    let mut plan = IradonPlan::new(n_det, &thetas, &o).unwrap();
    let mut out = vec![0.0; size * size];
    plan.reconstruct(&sino, &mut out).unwrap();
    assert!(same_bits(&out, &want));
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn plan_refuses_what_iradon_refuses() {
    let thetas = [0.0, 90.0];
    let o = IradonOptions::default();
    let mut plan = IradonPlan::new(8, &thetas, &o).unwrap();
    let mut out = vec![0.0; 64];
    assert!(plan.reconstruct(&[0.0; 15], &mut out).unwrap_err().is_usage());
    assert!(plan.reconstruct(&[0.0; 16], &mut [0.0; 3]).unwrap_err().is_usage());
    assert!(IradonPlan::new(0, &thetas, &o).is_err());
    assert!(IradonPlan::new(8, &[], &o).is_err());
    assert!(IradonPlan::new(8, &[f64::NAN], &o).is_err());
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn cache_keeps_recent_plans_and_makes_each_once() {
    let mut cache: PlanCache<IradonPlan> = PlanCache::new(2, usize::MAX);
    let made = std::cell::Cell::new(0);
    let o = IradonOptions::default();
    let get = |cache: &mut PlanCache<IradonPlan>, n: usize, thetas: &[f64]| {
        cache
            .get(PlanKey::new(n, thetas, &o), || {
                made.set(made.get() + 1);
                IradonPlan::new(n, thetas, &o)
            })
            .map(|p| p.output_size())
    };
    let t = [0.0, 45.0, 90.0];
    for _ in 0..5 {
        assert_eq!(get(&mut cache, 10, &t).unwrap(), 10);
    }
    assert_eq!(get(&mut cache, 12, &t).unwrap(), 12);
    assert_eq!(get(&mut cache, 10, &t).unwrap(), 10);
    // Angles differing in one bit are another plan.
    assert_eq!(get(&mut cache, 10, &[0.0, 45.0, f64::from_bits(90f64.to_bits() + 1)]).unwrap(), 10);
    assert_eq!(get(&mut cache, 10, &t).unwrap(), 10); // kept: the least recent (12) went
    assert!(get(&mut cache, 0, &t).is_err());
    assert_eq!(made.get(), 4); // three plans, and the attempt that failed
    assert!(cache.len() <= 2); // room is made before a plan, even one that fails
}

#[cfg_attr(not(target_arch = "wasm32"), test)]
#[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
fn cache_stays_within_its_budget() {
    let o = IradonOptions::default();
    let t: Vec<f64> = (0..36).map(|k| k as f64 * 10.0).collect();
    let one = {
        let p = IradonPlan::new(64, &t, &o).unwrap();
        recon::radon::PlanBytes::bytes(&p)
    };
    let mut cache: PlanCache<IradonPlan> = PlanCache::new(8, 2 * one + one / 2);
    for n in 64..70 {
        cache.get(PlanKey::new(n, &t, &o), || IradonPlan::new(n, &t, &o)).unwrap();
    }
    assert!(cache.len() <= 2, "{} plans kept", cache.len());
    assert!(!cache.is_empty());
}
