//! A few prepared plans kept by their parameters, so that the hundredth call
//! with the same sizes costs only the work itself (the library's `iradon`
//! is called once per slice, with one geometry for the whole stack).

use super::{Filter, Interpolation, IradonOptions};
use crate::error::Result;

/// What a plan depends on: the detector count, the angles (bit for bit) and
/// the options.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanKey {
    n_det: usize,
    thetas: Vec<u64>,
    filter: Filter,
    interpolation: Interpolation,
    circle: bool,
    output_size: Option<usize>,
}

impl PlanKey {
    pub fn new(n_det: usize, thetas_deg: &[f64], opts: &IradonOptions) -> PlanKey {
        PlanKey {
            n_det,
            thetas: thetas_deg.iter().map(|t| t.to_bits()).collect(),
            filter: opts.filter,
            interpolation: opts.interpolation,
            circle: opts.circle,
            output_size: opts.output_size,
        }
    }
}

/// The memory a plan holds, so a cache of big ones stays bounded.
pub trait PlanBytes {
    fn bytes(&self) -> usize;
}

/// Least recently used plans: at most `capacity` of them and `budget`
/// bytes together (the newest is always kept, whatever its size, until the
/// next one comes).
pub struct PlanCache<P> {
    capacity: usize,
    budget: usize,
    /// Most recently used last.
    entries: Vec<(PlanKey, P)>,
}

impl<P: PlanBytes> PlanCache<P> {
    pub const fn new(capacity: usize, budget: usize) -> PlanCache<P> {
        PlanCache { capacity, budget, entries: Vec::new() }
    }

    /// The plan for `key`, made by `make` when it is not kept (an error
    /// from `make` is returned and nothing is kept).
    pub fn get(&mut self, key: PlanKey, make: impl FnOnce() -> Result<P>) -> Result<&mut P> {
        match self.entries.iter().position(|(k, _)| *k == key) {
            Some(i) => {
                let e = self.entries.remove(i);
                self.entries.push(e);
            }
            None => {
                // Room first: the old plans go before the new one is made.
                while self.entries.len() >= self.capacity.max(1) {
                    self.entries.remove(0);
                }
                let plan = make()?;
                self.entries.push((key, plan));
                while self.entries.len() > 1 && self.entries.iter().map(|(_, p)| p.bytes()).sum::<usize>() > self.budget
                {
                    self.entries.remove(0);
                }
            }
        }
        let last = self.entries.len() - 1;
        Ok(&mut self.entries[last].1)
    }

    pub fn len(&self) -> usize {
        self.entries.len()
    }

    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    pub fn clear(&mut self) {
        self.entries.clear();
    }
}
