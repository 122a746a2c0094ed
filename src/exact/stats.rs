//! Size statistics of one exact computation (the largest polynomial
//! produced), kept per thread. The polynomials ([`super::poly`]) record every
//! product here; the proofs read the statistics after a step.

use std::cell::Cell;

/// Size statistics of one computation: the largest polynomial produced.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Sizes {
    /// Most terms of any product.
    pub max_terms: usize,
    /// Highest total degree of any product.
    pub max_degree: u32,
}

thread_local! {
    static SIZES: Cell<Sizes> = const { Cell::new(Sizes { max_terms: 0, max_degree: 0 }) };
}

/// Records a product of `terms` terms and total degree `degree`.
pub fn note(terms: usize, degree: u32) {
    SIZES.with(|s| {
        let mut v = s.get();
        v.max_terms = v.max_terms.max(terms);
        if terms > 0 {
            v.max_degree = v.max_degree.max(degree);
        }
        s.set(v);
    });
}

/// The statistics since the last [`reset`].
pub fn sizes() -> Sizes {
    SIZES.with(Cell::get)
}

/// Puts back statistics saved by [`sizes`] (for side computations that
/// should not count, such as building counterexample points).
pub fn restore_sizes(s: Sizes) {
    SIZES.with(|c| c.set(s));
}

/// Zeroes the statistics on this thread.
pub fn reset() {
    restore_sizes(Sizes::default());
}
