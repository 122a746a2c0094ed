//! A process-wide memo of the newest results of a computation whose inputs
//! are a key (bit for bit): the f64 averaging that starts Newton's method
//! on the orbit at large a ([`crate::multiscale`]) and the classifications
//! of section 3 ([`crate::claims::low_a`]). A result depends only on its
//! key, so taking it from the memo gives what computing it again would.

use std::sync::Mutex;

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
