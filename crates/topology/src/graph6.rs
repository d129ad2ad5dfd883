//! The graph6 exchange format of nauty and networkx, for graphs of at most 64 vertices.
//!
//! graph6 is the de-facto interchange format for simple undirected graphs: the atlas can
//! be checked against `geng` output, and any graph can be pasted into networkx or SageMath.
//! Format (B. McKay, <https://users.cecs.anu.edu.au/~bdm/data/formats.txt>), every byte
//! being a 6-bit value plus 63, so in `'?'..='~'`:
//!
//! * N(n): one byte n + 63 for n ≤ 62; for 63 ≤ n ≤ 258047, `'~'` then n in three bytes
//!   (18 bits, big-endian); for larger n, `"~~"` then six bytes (36 bits).
//! * The upper triangle of the adjacency matrix column by column — for j in 1..n, for i in
//!   0..j, one bit for the edge i–j — packed six bits per byte, most significant first, the
//!   last byte padded with zero bits.
//!
//! An optional header `>>graph6<<` may precede the string. This module writes the short
//! form of N(n) always used by nauty; it reads either form but only n ≤ 64, the limit of
//! bitset rows ([`crate::bits::MAX_VERTICES`]).

use crate::bits::{MAX_VERTICES, bit};

/// The optional header of a graph6 file or string.
pub const HEADER: &str = ">>graph6<<";

/// Why a string is not the graph6 code of a graph this crate can hold.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Graph6Error {
    /// Nothing to decode (the header alone counts as empty).
    #[error("empty graph6 string")]
    Empty,
    /// A byte outside `'?'..='~'` (63..=126).
    #[error(
        "byte {byte:#04x} at position {pos} is not a graph6 character (allowed: '?' to '~', bytes 63 to 126)"
    )]
    BadCharacter {
        /// Byte offset in the input, header included.
        pos: usize,
        /// The offending byte.
        byte: u8,
    },
    /// The string ends inside the vertex count N(n).
    #[error("graph6 string ends inside its vertex count")]
    TruncatedCount,
    /// The string is sparse6 or digraph6, recognised by its first byte.
    #[error("this is {0}, not graph6")]
    OtherFormat(&'static str),
    /// More vertices than bitset rows hold.
    #[error("graph has {n} vertices; at most {MAX_VERTICES} are supported")]
    TooManyVertices {
        /// The vertex count read from N(n).
        n: u64,
    },
    /// The edge part has the wrong number of bytes for n vertices.
    #[error(
        "a graph6 graph on {n} vertices has {expected} bytes after the vertex count, found {found}"
    )]
    LengthMismatch {
        /// Number of vertices.
        n: usize,
        /// ⌈n(n−1)/12⌉.
        expected: usize,
        /// Bytes present.
        found: usize,
    },
    /// The padding bits after the last edge bit are not zero.
    #[error("the padding bits of the last byte are not zero")]
    NonZeroPadding,
}

/// The graph6 string of the graph with bitset rows `rows` (no header, no newline).
///
/// Only the upper triangle is read (bit i of `rows[j]` for i < j); rows are expected to be
/// symmetric, as everywhere in this crate.
///
/// # Panics
/// If `rows.len()` exceeds [`MAX_VERTICES`].
///
/// # Complexity
/// O(n²).
pub fn encode(rows: &[u64]) -> String {
    let n = rows.len();
    assert!(
        n <= MAX_VERTICES,
        "graph6 encoding supports at most {MAX_VERTICES} vertices"
    );
    let mut out = Vec::with_capacity(4 + (n * n.saturating_sub(1) / 2).div_ceil(6));
    if n <= 62 {
        out.push(n as u8 + 63);
    } else {
        out.extend([b'~', 63, 63 + (n >> 6) as u8, 63 + (n & 63) as u8]);
    }
    let mut acc = 0u8;
    let mut filled = 0;
    for (j, &row) in rows.iter().enumerate().skip(1) {
        for i in 0..j {
            acc = (acc << 1) | ((row >> i) & 1) as u8;
            filled += 1;
            if filled == 6 {
                out.push(acc + 63);
                acc = 0;
                filled = 0;
            }
        }
    }
    if filled > 0 {
        out.push((acc << (6 - filled)) + 63);
    }
    String::from_utf8(out).expect("graph6 bytes are ASCII")
}

/// The bitset rows of the graph with graph6 string `s`.
///
/// Accepts an optional leading [`HEADER`] and ignores a trailing line terminator (`\n` or
/// `\r\n`), so lines of a `.g6` file can be passed as they are.
///
/// # Errors
/// A [`Graph6Error`] saying what is wrong: empty input, a byte outside `'?'..='~'`, a
/// sparse6/digraph6 string, a truncated vertex count, more than 64 vertices, a wrong
/// number of edge bytes, or non-zero padding bits.
///
/// # Complexity
/// O(n²).
pub fn decode(s: &str) -> Result<Vec<u64>, Graph6Error> {
    let s = s
        .strip_suffix('\n')
        .map_or(s, |t| t.strip_suffix('\r').unwrap_or(t));
    let (offset, body) = match s.strip_prefix(HEADER) {
        Some(rest) => (HEADER.len(), rest.as_bytes()),
        None => (0, s.as_bytes()),
    };
    match body.first() {
        None => return Err(Graph6Error::Empty),
        Some(b':') => return Err(Graph6Error::OtherFormat("sparse6")),
        Some(b';') => return Err(Graph6Error::OtherFormat("incremental sparse6")),
        Some(b'&') => return Err(Graph6Error::OtherFormat("digraph6")),
        Some(_) => {}
    }
    let mut values = Vec::with_capacity(body.len());
    for (k, &byte) in body.iter().enumerate() {
        if !(63..=126).contains(&byte) {
            return Err(Graph6Error::BadCharacter {
                pos: offset + k,
                byte,
            });
        }
        values.push(byte - 63);
    }

    let (n, data) = if values[0] < 63 {
        (u64::from(values[0]), &values[1..])
    } else if values.get(1) != Some(&63) {
        let Some(v) = values.get(1..4) else {
            return Err(Graph6Error::TruncatedCount);
        };
        (
            v.iter().fold(0u64, |acc, &x| (acc << 6) | u64::from(x)),
            &values[4..],
        )
    } else {
        let Some(v) = values.get(2..8) else {
            return Err(Graph6Error::TruncatedCount);
        };
        (
            v.iter().fold(0u64, |acc, &x| (acc << 6) | u64::from(x)),
            &values[8..],
        )
    };
    if n > MAX_VERTICES as u64 {
        return Err(Graph6Error::TooManyVertices { n });
    }
    let n = n as usize;
    let nbits = n * n.saturating_sub(1) / 2;
    let expected = nbits.div_ceil(6);
    if data.len() != expected {
        return Err(Graph6Error::LengthMismatch {
            n,
            expected,
            found: data.len(),
        });
    }
    let pad = expected * 6 - nbits;
    if pad > 0 && data[expected - 1] & ((1 << pad) - 1) != 0 {
        return Err(Graph6Error::NonZeroPadding);
    }

    let mut rows = vec![0u64; n];
    let mut k = 0;
    for j in 1..n {
        for i in 0..j {
            if (data[k / 6] >> (5 - k % 6)) & 1 == 1 {
                rows[i] |= bit(j);
                rows[j] |= bit(i);
            }
            k += 1;
        }
    }
    Ok(rows)
}
