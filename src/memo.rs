//! A process-wide memo of the newest results of a computation whose inputs
//! are a key (bit for bit): the f64 averaging that starts Newton's method
//! on the orbit at large a ([`crate::multiscale`]), and the classifications
//! of section 3 and the samples its claims on the cone share
//! ([`crate::claims::low_a`]). A result depends only on its key ([`Key`],
//! its inputs bit for bit), so taking it from the memo gives what computing
//! it again would.

use std::sync::Mutex;

/// The inputs of a kept computation, bit for bit: the f64 values (matrix
/// entries, a, ψ, times, tolerances) and the integer settings (counts, step
/// limits) it depends on, in the order the caller adds them.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Key(Vec<u64>);

impl Key {
    /// The bits of `values`.
    pub fn of(values: impl IntoIterator<Item = f64>) -> Self {
        Key(values.into_iter().map(f64::to_bits).collect())
    }
    /// With more f64 inputs.
    pub fn and(mut self, values: impl IntoIterator<Item = f64>) -> Self {
        self.0.extend(values.into_iter().map(f64::to_bits));
        self
    }
    /// With integer inputs (counts, step limits, an integrator's code).
    pub fn and_int(mut self, values: impl IntoIterator<Item = u64>) -> Self {
        self.0.extend(values);
        self
    }
}

/// The newest `kept` (key, result) pairs; the oldest is dropped when a new
/// one comes in at the limit. A poisoned lock reads as empty and keeps
/// nothing (the computation runs again).
pub struct Kept<K, V> {
    kept: usize,
    entries: Mutex<Vec<(K, V)>>,
}

impl<K: PartialEq, V: Clone> Kept<K, V> {
    /// An empty memo of at most `kept` results.
    pub const fn new(kept: usize) -> Self {
        Kept { kept, entries: Mutex::new(Vec::new()) }
    }
    /// The result kept for `key`, if any.
    pub fn get(&self, key: &K) -> Option<V> {
        self.entries.lock().ok()?.iter().find(|(k, _)| k == key).map(|(_, v)| v.clone())
    }
    /// Keeps `value` for `key`.
    pub fn put(&self, key: K, value: V) {
        if let Ok(mut e) = self.entries.lock() {
            if e.len() >= self.kept {
                e.remove(0);
            }
            e.push((key, value));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_are_their_inputs_bit_for_bit_in_order() {
        assert_eq!(Key::of([1.0, 2.0]).and_int([3]), Key::of([1.0, 2.0]).and_int([3]));
        assert_ne!(Key::of([1.0, 2.0]), Key::of([2.0, 1.0]));
        assert_ne!(Key::of([0.0]), Key::of([-0.0]));
        assert_ne!(Key::of([0.1 + 0.2]), Key::of([0.3]));
        assert_ne!(Key::of([1.0]).and_int([5]), Key::of([1.0]).and_int([6]));
    }

    #[test]
    fn keeps_the_newest_results() {
        let m: Kept<u32, &str> = Kept::new(2);
        assert_eq!(m.get(&1), None);
        m.put(1, "one");
        m.put(2, "two");
        assert_eq!((m.get(&1), m.get(&2)), (Some("one"), Some("two")));
        m.put(3, "three");
        assert_eq!((m.get(&1), m.get(&2), m.get(&3)), (None, Some("two"), Some("three")));
    }
}
