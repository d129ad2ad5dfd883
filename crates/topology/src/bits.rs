//! Bitset rows for adjacency: one `u64` per vertex, so graphs have at most 64 vertices.
//!
//! Hand-written rather than taken from a crate because the hot loops of the canonical
//! labelling and the atlas generator want plain `u64` arithmetic (popcount, masks) with no
//! indirection; a general bitset crate would add a layer and gain nothing at this size.

/// Largest number of vertices (links) a graph may have.
pub const MAX_VERTICES: usize = 64;

/// Iterator over the indices of the set bits of a word, lowest first.
#[derive(Clone, Copy, Debug)]
pub struct BitIter(pub u64);

impl Iterator for BitIter {
    type Item = usize;
    #[inline]
    fn next(&mut self) -> Option<usize> {
        if self.0 == 0 {
            None
        } else {
            let i = self.0.trailing_zeros() as usize;
            self.0 &= self.0 - 1;
            Some(i)
        }
    }
}

/// The set bits of `word`, lowest first.
#[inline]
pub fn bits(word: u64) -> BitIter {
    BitIter(word)
}

/// The word with bit `i` set.
#[inline]
pub fn bit(i: usize) -> u64 {
    1u64 << i
}

/// The word with bits `0..n` set.
#[inline]
pub fn low_mask(n: usize) -> u64 {
    if n >= 64 { u64::MAX } else { (1u64 << n) - 1 }
}

/// Bitset adjacency rows of a graph on `n` vertices from its edge list.
///
/// # Panics
/// If an edge names a vertex `>= n`.
pub fn rows_from_edges(n: usize, edges: &[(usize, usize)]) -> Vec<u64> {
    let mut rows = vec![0u64; n];
    for &(a, b) in edges {
        rows[a] |= bit(b);
        rows[b] |= bit(a);
    }
    rows
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn iterates_set_bits_in_order() {
        assert_eq!(bits(0b1010_0110).collect::<Vec<_>>(), vec![1, 2, 5, 7]);
        assert_eq!(bits(0).count(), 0);
        assert_eq!(bits(u64::MAX).count(), 64);
        assert_eq!(low_mask(0), 0);
        assert_eq!(low_mask(64), u64::MAX);
        assert_eq!(low_mask(3), 0b111);
    }
}
