//! Section 6: the bounds the paper states for its numerical comparison.

/// (a, bound, left margin, right margin) of section 6.3 (sec-dni): at Mason
/// number a the relative error of (periodlowa) is below `bound` for
/// ψ ∈ [0, π/2 − ι − left) ∪ (π/2 + ι + right, π].
pub const PAPER_BOUNDS: [(f64, f64, f64, f64); 3] =
    [(1e-3, 7.6922e-5, 0.1988, 0.2235), (0.0159, 0.0198, 0.2267, 0.1002), (0.0208, 0.0291, 0.2126, 0.1297)];
