//! A small process-wide memo: values computed once per distinct key and shared after.
//!
//! A receding horizon builds its model afresh for every horizon, 576 a day, and some of what a
//! build computes depends only on options that never change between horizons: a sun table, a
//! colouring of a sparsity pattern, the default propeller's tables. [`Memo`] keeps such results
//! in a `static`, so the first build pays and the others look them up.
//!
//! Why written here, and not `quick_cache` or `moka`: those key by `Hash + Eq`, and the keys
//! here are option structs full of `f64`, which have neither. The stores are tiny (a few to a
//! few hundred entries, each costing far more to compute than a scan of the list costs), so a
//! bounded list compared by `PartialEq` is all that is needed. It is a mutex around a deque:
//! the lock is held for lookups and insertions only, never while computing, so a slow
//! computation does not block others, and two threads that miss the same key at once both
//! compute it but keep one result.

use std::collections::VecDeque;
use std::convert::Infallible;
use std::sync::{Mutex, MutexGuard};

/// A bounded store of computed values, meant to be a `static`.
///
/// ```
/// use solstice_engine::memo::Memo;
/// static SQUARES: Memo<u64, u64> = Memo::new(4);
/// let nine: Result<u64, String> = SQUARES.get_or_try_insert_with(3, |k| Ok(k * k));
/// assert_eq!(nine, Ok(9));
/// assert_eq!(SQUARES.get(&3), Some(9));
/// ```
pub struct Memo<K, V> {
    capacity: usize,
    kept: Mutex<VecDeque<(K, V)>>,
}

impl<K: PartialEq, V: Clone> Memo<K, V> {
    /// An empty store that keeps at most `capacity` values (at least one), dropping the oldest
    /// when full.
    pub const fn new(capacity: usize) -> Self {
        Self {
            capacity: if capacity == 0 { 1 } else { capacity },
            kept: Mutex::new(VecDeque::new()),
        }
    }

    /// The value kept for `key`, if any.
    pub fn get(&self, key: &K) -> Option<V> {
        self.lock()
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.clone())
    }

    /// The value kept for `key`, or `compute(&key)` kept and returned.
    pub fn get_or_insert_with(&self, key: K, compute: impl FnOnce(&K) -> V) -> V {
        match self.get_or_try_insert_with(key, |k| Ok::<V, Infallible>(compute(k))) {
            Ok(v) => v,
            Err(never) => match never {},
        }
    }

    /// The value kept for `key`, or `compute(&key)` kept and returned. An error is returned and
    /// nothing is kept, so a later call tries again.
    pub fn get_or_try_insert_with<E>(
        &self,
        key: K,
        compute: impl FnOnce(&K) -> Result<V, E>,
    ) -> Result<V, E> {
        if let Some(v) = self.get(&key) {
            return Ok(v);
        }
        let value = compute(&key)?;
        let mut kept = self.lock();
        // another thread may have computed the same key meanwhile: every caller gets one value
        if let Some((_, v)) = kept.iter().find(|(k, _)| *k == key) {
            return Ok(v.clone());
        }
        if kept.len() >= self.capacity {
            kept.pop_front();
        }
        kept.push_back((key, value.clone()));
        Ok(value)
    }

    /// The number of values kept.
    pub fn len(&self) -> usize {
        self.lock().len()
    }

    /// Whether nothing is kept.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The list, even after a panic elsewhere while it was locked: its entries are whole
    /// values pushed or popped in one step, so a poisoned lock still guards a sound list.
    fn lock(&self) -> MutexGuard<'_, VecDeque<(K, V)>> {
        self.kept
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};
    use std::sync::Arc;

    #[test]
    fn a_key_is_computed_once_and_shared() {
        static M: Memo<(usize, Vec<f64>), Arc<Vec<f64>>> = Memo::new(8);
        let calls = AtomicUsize::new(0);
        let square = |k: &(usize, Vec<f64>)| -> Result<_, ()> {
            calls.fetch_add(1, Ordering::Relaxed);
            Ok(Arc::new(k.1.iter().map(|x| x * x).collect::<Vec<_>>()))
        };
        let a = M
            .get_or_try_insert_with((1, vec![2.0, 3.0]), square)
            .unwrap();
        let b = M
            .get_or_try_insert_with((1, vec![2.0, 3.0]), square)
            .unwrap();
        assert_eq!(*a, vec![4.0, 9.0]);
        assert!(
            Arc::ptr_eq(&a, &b),
            "the second call must return the kept value"
        );
        assert_eq!(calls.load(Ordering::Relaxed), 1);
        // a key that differs in one float is another key
        let c = M
            .get_or_try_insert_with((1, vec![2.0, 3.5]), square)
            .unwrap();
        assert_eq!(*c, vec![4.0, 12.25]);
        assert_eq!(calls.load(Ordering::Relaxed), 2);
        assert_eq!(M.len(), 2);
    }

    #[test]
    fn an_error_is_returned_and_not_kept() {
        static M: Memo<u32, u32> = Memo::new(4);
        let failed: Result<u32, String> = M.get_or_try_insert_with(7, |_| Err("no".into()));
        assert_eq!(failed, Err("no".to_string()));
        assert!(M.is_empty());
        assert_eq!(
            M.get_or_try_insert_with(7, |k| Ok::<_, String>(k + 1)),
            Ok(8)
        );
        assert_eq!(M.get(&7), Some(8));
    }

    #[test]
    fn a_full_store_drops_its_oldest_value() {
        static M: Memo<u32, u32> = Memo::new(2);
        for k in 0..3 {
            M.get_or_try_insert_with(k, |k| Ok::<_, ()>(10 * k))
                .unwrap();
        }
        assert_eq!(M.len(), 2);
        assert_eq!(M.get(&0), None, "the oldest goes first");
        assert_eq!(M.get(&1), Some(10));
        assert_eq!(M.get(&2), Some(20));
    }

    #[test]
    fn threads_that_miss_together_keep_one_value() {
        static M: Memo<u8, Arc<u8>> = Memo::new(4);
        let values: Vec<Arc<u8>> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..4)
                .map(|_| {
                    s.spawn(|| {
                        M.get_or_try_insert_with(5, |k| {
                            std::thread::sleep(std::time::Duration::from_millis(20));
                            Ok::<_, ()>(Arc::new(*k))
                        })
                        .unwrap()
                    })
                })
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        assert_eq!(M.len(), 1);
        let kept = M.get(&5).unwrap();
        // the first to insert wins, and every thread that computed too gets its value
        assert!(values.iter().all(|v| Arc::ptr_eq(v, &kept)));
    }
}
