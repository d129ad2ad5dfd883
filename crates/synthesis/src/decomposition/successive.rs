//! The successive synthesis strategy of section 5, as an analysis of a topology: could a
//! designer working task by task reach it?
//!
//! Working successively, the designer first synthesises a one-DOF mechanism that contains
//! the ground and the input and guides one body, then completes it with a zero-DOF group
//! that guides the next body, and so on (Fig. 10a; "solutions obtained from successive
//! synthesis are limited to mechanisms formed by a single-DOF submechanism containing the
//! ground and the input and used to guide one output body, followed by a zero-DOF
//! submechanism including another output"). A topology is *successive* when its links admit
//! a nested sequence S₁ ⊂ S₂ ⊂ … ⊂ S_k = all links, k the number of guided bodies, each
//! S_i a one-DOF mechanism of its own (connected, every link in at least two of its joints,
//! 3(|S_i| − 1) − 2 j(S_i) = 1 for revolute joints) containing the ground, the input's
//! bodies and exactly i guided bodies; the order of the guided bodies is free. Sub-chains of
//! an atlas mechanism have no rigid sub-part, so the count decides mobility.

use crate::alternative::linkage::input_node;
use crate::nodes::NodeModel;
use crate::number_synthesis::Occurrence;
use crate::problem::Problem;

/// Topologies above this many links are not analysed (2^n subsets).
pub const MAX_SUCCESSIVE_LINKS: usize = 16;

/// The order of the guided bodies (ids) in which successive synthesis reaches this
/// topology, or `None` when no order does (or it has more than [`MAX_SUCCESSIVE_LINKS`]
/// links).
pub fn successive_order(problem: &Problem, occurrence: &Occurrence) -> Option<Vec<u32>> {
    let n = occurrence.links();
    if n > MAX_SUCCESSIVE_LINKS {
        return None;
    }
    let bit = |id: u32| occurrence.vertex(id).map(|v| 1u32 << v);
    let mut required = bit(problem.ground().id)?;
    if let Some((_, a, b)) = input_node(problem, &NodeModel::new(problem, occurrence)) {
        required |= bit(a)? | bit(b)?;
    }
    let guided: Vec<(u32, u32)> = problem
        .guided_bodies()
        .iter()
        .map(|b| Some((b.id, bit(b.id)?)))
        .collect::<Option<_>>()?;
    let guided_mask: u32 = guided.iter().map(|(_, m)| m).fold(0, |a, m| a | m);
    let edges: Vec<(usize, usize)> = occurrence
        .edges()
        .iter()
        .map(|&(a, b)| Some((occurrence.vertex(a)?, occurrence.vertex(b)?)))
        .collect::<Option<_>>()?;
    let full = (1u32 << n) - 1;
    let valid = |s: u32| s & required == required && one_dof(s, &edges);
    // reached[s]: the previous set of a nested sequence ending at s (s itself for S₁).
    let mut reached: Vec<Option<u32>> = vec![None; 1 << n];
    let mut sets: Vec<u32> = (1..=full).filter(|&s| valid(s)).collect();
    sets.sort_by_key(|s| s.count_ones());
    for &s in &sets {
        let g = (s & guided_mask).count_ones();
        // S₁: one guided body (the whole mechanism when there is only one).
        if g == 1 && (guided.len() > 1 || s == full) {
            reached[s as usize] = Some(s);
            continue;
        }
        // A reached proper subset with one guided body fewer.
        reached[s as usize] = sets
            .iter()
            .take_while(|t| t.count_ones() < s.count_ones())
            .find(|&&t| {
                t & s == t
                    && (t & guided_mask).count_ones() + 1 == g
                    && reached[t as usize].is_some()
            })
            .copied();
    }
    reached[full as usize]?;
    // The guided bodies in the order the nested sets take them in.
    let mut order = Vec::new();
    let mut s = full;
    loop {
        let prev = reached[s as usize].expect("reached");
        let new = if prev == s { s } else { s & !prev };
        order.extend(
            guided
                .iter()
                .filter(|(_, m)| new & m != 0)
                .map(|(id, _)| *id),
        );
        if prev == s {
            break;
        }
        s = prev;
    }
    order.reverse();
    Some(order)
}

/// Whether the links in `s` form a one-DOF mechanism of their own: connected, every link
/// in at least two joints within `s`, and Grübler's count 3(n − 1) − 2j = 1.
fn one_dof(s: u32, edges: &[(usize, usize)]) -> bool {
    let inside: Vec<(usize, usize)> = edges
        .iter()
        .copied()
        .filter(|&(a, b)| s & (1 << a) != 0 && s & (1 << b) != 0)
        .collect();
    let n = s.count_ones() as i64;
    if 3 * (n - 1) - 2 * inside.len() as i64 != 1 {
        return false;
    }
    let degree = |v: usize| inside.iter().filter(|&&(a, b)| a == v || b == v).count();
    if (0..32)
        .filter(|&v| s & (1 << v) != 0)
        .any(|v| degree(v) < 2)
    {
        return false;
    }
    // Connected: grow from the lowest link.
    let mut seen = 1u32 << s.trailing_zeros();
    loop {
        let grown = inside.iter().fold(seen, |acc, &(a, b)| {
            if acc & (1 << a) != 0 || acc & (1 << b) != 0 {
                acc | (1 << a) | (1 << b)
            } else {
                acc
            }
        });
        if grown == seen {
            return seen == s;
        }
        seen = grown;
    }
}
