//! Shared writes into one slice from parallel tasks that each own different elements.
//!
//! A parallel pass often writes per-robot results at indices that are disjoint but not
//! contiguous per task (a cell-ordered walk of a grid, the robots of one region interleaved
//! with another's in slot order), which `split_at_mut` and `par_chunks_mut` cannot express.
//! [`DisjointSlice`] hands out `&mut` to elements or ranges through a shared reference, and
//! leaves the one rule that makes that sound to its callers.

use std::marker::PhantomData;

/// A mutable slice that parallel tasks write through at indices they own.
///
/// # Safety contract
///
/// Every `&mut` obtained through [`Self::range_mut`] or [`Self::at_mut`] must be the only live
/// reference to its elements: no two live results, on one thread or on two, may overlap. The
/// usual way to keep it is a partition fixed for the whole parallel section (each robot is
/// visited once, each slot belongs to one region's task) with each task taking only its own
/// elements, one borrow at a time. Bounds are checked; aliasing is not.
pub struct DisjointSlice<'a, T> {
    ptr: *mut T,
    len: usize,
    _borrow: PhantomData<&'a mut [T]>,
}

// SAFETY: under the type's contract the threads hold `&mut` to disjoint elements only, which is
// what sending `&mut [T]`'s parts to other threads allows (`T: Send`).
unsafe impl<T: Send> Send for DisjointSlice<'_, T> {}
// SAFETY: as above.
unsafe impl<T: Send> Sync for DisjointSlice<'_, T> {}

impl<'a, T> DisjointSlice<'a, T> {
    /// Borrows `s` for disjoint writes.
    pub fn new(s: &'a mut [T]) -> Self {
        Self {
            ptr: s.as_mut_ptr(),
            len: s.len(),
            _borrow: PhantomData,
        }
    }

    /// Number of elements.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there are no elements.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The elements `start..start + len` (bounds-checked).
    ///
    /// # Safety
    /// The range must not overlap any other live reference obtained from this slice (see the
    /// type's contract).
    #[allow(clippy::mut_from_ref)] // the point of the type
    #[inline]
    pub unsafe fn range_mut(&self, start: usize, len: usize) -> &mut [T] {
        assert!(
            start <= self.len && len <= self.len - start,
            "range out of bounds"
        );
        // SAFETY: in bounds (checked) and not aliased (the caller's contract).
        unsafe { std::slice::from_raw_parts_mut(self.ptr.add(start), len) }
    }

    /// Element `i` (bounds-checked).
    ///
    /// # Safety
    /// No other live reference obtained from this slice may reach element `i` (see the type's
    /// contract).
    #[allow(clippy::mut_from_ref)] // the point of the type
    #[inline]
    pub unsafe fn at_mut(&self, i: usize) -> &mut T {
        assert!(i < self.len, "index {i} of {}", self.len);
        // SAFETY: in bounds (checked) and not aliased (the caller's contract).
        unsafe { &mut *self.ptr.add(i) }
    }
}

#[cfg(test)]
mod tests {
    use super::DisjointSlice;
    use rayon::prelude::*;

    #[test]
    fn interleaved_owners_write_their_own_elements_in_parallel() {
        // Two owners interleaved by a fixed pattern, as two regions' robots are in slot order,
        // and ranges of a second slice written by chunk.
        let n = 10_000;
        let owner: Vec<usize> = (0..n).map(|i| (i * 7 + i / 3) % 2).collect();
        let mut a = vec![0usize; n];
        let mut b = vec![0u32; n];
        {
            let (sa, sb) = (DisjointSlice::new(&mut a), DisjointSlice::new(&mut b));
            assert_eq!((sa.len(), sa.is_empty()), (n, false));
            rayon::join(
                || {
                    for i in (0..n).filter(|&i| owner[i] == 0) {
                        // SAFETY: owner 0's elements, each taken once.
                        unsafe { *sa.at_mut(i) = i + 1 };
                    }
                },
                || {
                    for i in (0..n).filter(|&i| owner[i] == 1) {
                        // SAFETY: owner 1's elements, each taken once.
                        unsafe { *sa.at_mut(i) = i + 1 };
                    }
                },
            );
            (0..n.div_ceil(64)).into_par_iter().for_each(|c| {
                let len = 64.min(n - c * 64);
                // SAFETY: the chunks are disjoint.
                let r = unsafe { sb.range_mut(c * 64, len) };
                for (k, v) in r.iter_mut().enumerate() {
                    *v = (c * 64 + k) as u32 * 2;
                }
            });
        }
        assert!(a.iter().enumerate().all(|(i, &v)| v == i + 1));
        assert!(b.iter().enumerate().all(|(i, &v)| v == i as u32 * 2));
    }

    #[test]
    #[should_panic(expected = "index 3 of 3")]
    fn an_index_past_the_end_panics() {
        let mut v = [0; 3];
        let s = DisjointSlice::new(&mut v);
        // SAFETY: no other reference is live (and the bounds check fires first).
        unsafe { *s.at_mut(3) = 1 };
    }

    #[test]
    #[should_panic(expected = "range out of bounds")]
    fn a_range_past_the_end_panics() {
        let mut v = [0; 3];
        let s = DisjointSlice::new(&mut v);
        // SAFETY: as above.
        let _ = unsafe { s.range_mut(2, 2) };
    }
}
