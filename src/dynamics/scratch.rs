//! Reused excitation tables: each worker thread keeps the tables of its last simulations and
//! hands them to the next, so that a sweep does not map, fault in and unmap megabytes of fresh
//! memory for every simulation (the allocator returns large freed blocks to the system, and the
//! page faults that follow cost as much as a third of a batch).

use super::kernel::{DynamicForcing, LANES, Lanes, StaticForcing};
use super::model::Excitation;
use std::cell::RefCell;
use std::thread::LocalKey;

/// Tables of one element type a thread keeps for reuse: one per case of a batch, and one more.
const KEPT: usize = LANES + 1;

/// An element type of a reusable table, with its thread's pool.
pub(crate) trait Pooled: Sized + 'static {
    fn pool() -> &'static LocalKey<RefCell<Vec<Vec<Self>>>>;
}

macro_rules! pooled {
    ($($t:ty),*) => {
        $(impl Pooled for $t {
            fn pool() -> &'static LocalKey<RefCell<Vec<Vec<Self>>>> {
                thread_local! {
                    static POOL: RefCell<Vec<Vec<$t>>> = const { RefCell::new(Vec::new()) };
                }
                &POOL
            }
        })*
    };
}
pooled!(
    Excitation,
    StaticForcing<f64>,
    DynamicForcing<f64>,
    StaticForcing<Lanes<LANES>>,
    DynamicForcing<Lanes<LANES>>
);

/// An empty table with room for `capacity` entries, reused from this thread's pool where one
/// is kept.
pub(crate) fn take<T: Pooled>(capacity: usize) -> Vec<T> {
    let kept = T::pool().with(|p| p.borrow_mut().pop());
    let mut v = kept.unwrap_or_default();
    v.clear();
    v.reserve(capacity);
    v
}

/// Gives a table back to this thread's pool (dropped when the pool is full).
pub(crate) fn give<T: Pooled>(v: Vec<T>) {
    T::pool().with(|p| {
        let mut p = p.borrow_mut();
        if p.len() < KEPT {
            p.push(v);
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_given_table_is_taken_again_empty_with_its_memory() {
        let mut v: Vec<Excitation> = take(10);
        v.push(Excitation::default());
        let ptr = v.as_ptr();
        give(v);
        let again: Vec<Excitation> = take(5);
        assert!(again.is_empty() && again.capacity() >= 10);
        assert_eq!(again.as_ptr(), ptr);
        // the pool keeps at most KEPT tables
        for _ in 0..KEPT + 3 {
            give(Vec::<Excitation>::with_capacity(1));
        }
        assert_eq!(Excitation::pool().with(|p| p.borrow().len()), KEPT);
    }
}
