//! The memo of FE results (docs/model.md §3.5): each distinct tooth problem is solved once while
//! it is in use, whichever experiment or output of a run asks first, and the memo holds at most
//! [`MEMO_CAPACITY`] results: the least recently used is dropped first. A result is a pure
//! function of its key, so what the memo holds changes the time of a run, never its numbers.
//! Concurrent requests for the same key wait for one solve; a solve must not itself wait on the
//! memo or on other parallel work (FE solves are single-threaded), so a waiting thread never
//! waits on itself.

use super::FeError;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

/// Results the process-wide memo of FE tooth solves holds at most (about 1 MB each with its
/// mesh): more than one experiment asks for (its distinct teeth and convergence levels), so the
/// outputs of an experiment and the two runs of `--stiffness-method` share their solves.
pub const MEMO_CAPACITY: usize = 64;

type Cell<T> = Arc<OnceLock<Result<Arc<T>, FeError>>>;

/// A bounded least-recently-used memo of results by key.
#[derive(Debug)]
pub struct Memo<T> {
    capacity: usize,
    inner: Mutex<Inner<T>>,
}

#[derive(Debug)]
struct Inner<T> {
    /// Key → (last use, the result or its solve under way).
    map: HashMap<String, (u64, Cell<T>)>,
    clock: u64,
}

impl<T> Memo<T> {
    /// An empty memo that holds at most `capacity` (≥ 1) results.
    pub fn new(capacity: usize) -> Self {
        Self {
            capacity: capacity.max(1),
            inner: Mutex::new(Inner {
                map: HashMap::new(),
                clock: 0,
            }),
        }
    }

    /// The result of `key`, solved by `solve` unless the memo holds it (or another thread is
    /// solving it: then this one waits for that result). Errors are kept like results.
    pub fn get_or_solve(
        &self,
        key: String,
        solve: impl FnOnce() -> Result<T, FeError>,
    ) -> Result<Arc<T>, FeError> {
        let cell = {
            let mut inner = self.inner.lock().unwrap_or_else(|e| e.into_inner());
            inner.clock += 1;
            let now = inner.clock;
            let cell = {
                let entry = inner
                    .map
                    .entry(key.clone())
                    .or_insert_with(|| (now, Arc::default()));
                entry.0 = now;
                entry.1.clone()
            };
            while inner.map.len() > self.capacity {
                let oldest = inner
                    .map
                    .iter()
                    .filter(|(k, _)| **k != key)
                    .min_by_key(|(_, v)| v.0)
                    .map(|(k, _)| k.clone());
                match oldest {
                    Some(k) => inner.map.remove(&k),
                    None => break,
                };
            }
            cell
        };
        cell.get_or_init(|| solve().map(Arc::new)).clone()
    }

    /// Number of results (or solves under way) held.
    pub fn len(&self) -> usize {
        self.inner
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .map
            .len()
    }

    /// Whether the memo holds nothing.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rayon::prelude::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    #[test]
    fn a_long_run_never_holds_more_than_the_capacity() {
        let memo = Memo::new(MEMO_CAPACITY);
        let solves = AtomicUsize::new(0);
        let get = |k: usize| {
            *memo
                .get_or_solve(format!("state {k}"), || {
                    solves.fetch_add(1, Ordering::Relaxed);
                    Ok(k)
                })
                .unwrap()
        };
        for k in 0..1000 {
            assert_eq!(get(k), k);
            assert!(memo.len() <= MEMO_CAPACITY, "{} at {k}", memo.len());
        }
        assert_eq!(memo.len(), MEMO_CAPACITY);
        assert_eq!(solves.load(Ordering::Relaxed), 1000);
        // The most recent results are held, the oldest were dropped and are solved again.
        assert_eq!(get(999), 999);
        assert_eq!(solves.load(Ordering::Relaxed), 1000);
        assert_eq!(get(0), 0);
        assert_eq!(solves.load(Ordering::Relaxed), 1001);
        assert_eq!(memo.len(), MEMO_CAPACITY);
    }

    #[test]
    fn the_least_recently_used_result_goes_first() {
        let memo = Memo::new(2);
        let solves = AtomicUsize::new(0);
        let get = |k: &str| {
            memo.get_or_solve(k.into(), || {
                solves.fetch_add(1, Ordering::Relaxed);
                Ok(k.len())
            })
            .unwrap()
        };
        get("a");
        get("bb");
        get("a"); // "a" is now more recent than "bb"
        get("ccc"); // drops "bb"
        assert_eq!(solves.load(Ordering::Relaxed), 3);
        get("a");
        assert_eq!(solves.load(Ordering::Relaxed), 3);
        get("bb");
        assert_eq!(solves.load(Ordering::Relaxed), 4);
        assert_eq!(memo.len(), 2);
    }

    #[test]
    fn concurrent_requests_for_one_key_solve_once() {
        let memo = Memo::new(4);
        let solves = AtomicUsize::new(0);
        let results: Vec<Result<Arc<u32>, FeError>> = (0..16)
            .into_par_iter()
            .map(|_| {
                memo.get_or_solve("one".into(), || {
                    solves.fetch_add(1, Ordering::Relaxed);
                    std::thread::sleep(std::time::Duration::from_millis(20));
                    Ok(7)
                })
            })
            .collect();
        assert!(results.iter().all(|r| r.as_deref() == Ok(&7)));
        assert_eq!(solves.load(Ordering::Relaxed), 1);
        // An error is a result of its key too.
        let e = memo.get_or_solve("bad".into(), || Err(FeError::Input("x".into())));
        assert!(e.is_err());
        assert!(memo.get_or_solve("bad".into(), || Ok(1)).is_err());
    }
}
