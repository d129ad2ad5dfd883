//! The paper's type adjacency matrix T (section 3.1.3): link types on the diagonal, joint
//! types off it, with bitset adjacency for the graph algorithms.

use std::fmt;

use crate::bits::{MAX_VERTICES, bit, bits};
use crate::canon::{CanonicalCode, CanonicalForm, ColouredGraph};

/// Link (vertex) types, with the paper's codes as discriminants.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(u8)]
pub enum LinkType {
    /// The frame; code 0.
    Ground = 0,
    /// A rigid link; code 1.
    Rigid = 1,
    /// A flexible link; code 2.
    Flexible = 2,
}

/// Joint (edge) types, with the paper's codes as discriminants (0 means no joint).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(u8)]
pub enum JointType {
    /// Revolute pair (pin); code 1.
    Revolute = 1,
    /// Prismatic pair (slider); code 2.
    Prismatic = 2,
    /// Flexible hinge; code 3.
    FlexibleHinge = 3,
    /// Clamped (fixed) connection; code 4.
    Clamped = 4,
}

impl LinkType {
    /// The paper's integer code.
    pub fn code(self) -> u8 {
        self as u8
    }
    /// The type with the given code.
    pub fn from_code(code: u8) -> Option<LinkType> {
        match code {
            0 => Some(LinkType::Ground),
            1 => Some(LinkType::Rigid),
            2 => Some(LinkType::Flexible),
            _ => None,
        }
    }
}

impl JointType {
    /// The paper's integer code.
    pub fn code(self) -> u8 {
        self as u8
    }
    /// The type with the given code (0 is no joint, hence `None`).
    pub fn from_code(code: u8) -> Option<JointType> {
        match code {
            1 => Some(JointType::Revolute),
            2 => Some(JointType::Prismatic),
            3 => Some(JointType::FlexibleHinge),
            4 => Some(JointType::Clamped),
            _ => None,
        }
    }
    /// Lower-case name, as used in problem files and JSON.
    pub fn name(self) -> &'static str {
        match self {
            JointType::Revolute => "revolute",
            JointType::Prismatic => "prismatic",
            JointType::FlexibleHinge => "flexible_hinge",
            JointType::Clamped => "clamped",
        }
    }
}

/// A typed graph: the type adjacency matrix T of a chain, mechanism or set of parts.
///
/// Vertices are links `0..n`, edges are joints. At most [`MAX_VERTICES`] links; there is
/// at most one joint between two links (two joints between the same two links make a rigid
/// pair, which no kinematic chain of the atlas has).
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct TypeMatrix {
    links: Vec<LinkType>,
    /// Row-major n×n joint codes, 0 where there is no joint.
    joints: Vec<u8>,
    adj: Vec<u64>,
}

impl TypeMatrix {
    /// `n` rigid links and no joints.
    ///
    /// # Panics
    /// If `n` exceeds [`MAX_VERTICES`].
    pub fn new(n: usize) -> Self {
        assert!(n <= MAX_VERTICES, "at most {MAX_VERTICES} links");
        TypeMatrix {
            links: vec![LinkType::Rigid; n],
            joints: vec![0; n * n],
            adj: vec![0; n],
        }
    }

    /// A chain: rigid links, revolute joints, from bitset rows.
    pub fn from_rows(rows: &[u64]) -> Self {
        let mut t = TypeMatrix::new(rows.len());
        for (u, &r) in rows.iter().enumerate() {
            for v in bits(r) {
                if u < v {
                    t.add_joint(u, v, JointType::Revolute);
                }
            }
        }
        t
    }

    /// Number of links.
    pub fn order(&self) -> usize {
        self.links.len()
    }

    /// Number of joints.
    pub fn size(&self) -> usize {
        self.adj
            .iter()
            .map(|r| r.count_ones() as usize)
            .sum::<usize>()
            / 2
    }

    /// Type of link `v`.
    pub fn link(&self, v: usize) -> LinkType {
        self.links[v]
    }

    /// Sets the type of link `v`.
    pub fn set_link(&mut self, v: usize, t: LinkType) {
        self.links[v] = t;
    }

    /// Adds (or retypes) the joint between `u` and `v`.
    ///
    /// # Panics
    /// On `u == v` or a link out of range.
    pub fn add_joint(&mut self, u: usize, v: usize, t: JointType) {
        let n = self.order();
        assert!(
            u < n && v < n && u != v,
            "joint {u}-{v} invalid for {n} links"
        );
        self.joints[u * n + v] = t.code();
        self.joints[v * n + u] = t.code();
        self.adj[u] |= bit(v);
        self.adj[v] |= bit(u);
    }

    /// Removes the joint between `u` and `v`, if any.
    pub fn remove_joint(&mut self, u: usize, v: usize) {
        let n = self.order();
        self.joints[u * n + v] = 0;
        self.joints[v * n + u] = 0;
        self.adj[u] &= !bit(v);
        self.adj[v] &= !bit(u);
    }

    /// The joint between `u` and `v`.
    pub fn joint(&self, u: usize, v: usize) -> Option<JointType> {
        JointType::from_code(self.joints[u * self.order() + v])
    }

    /// Bitset of the links joined to `v`.
    pub fn neighbours(&self, v: usize) -> u64 {
        self.adj[v]
    }

    /// Bitset adjacency rows.
    pub fn rows(&self) -> &[u64] {
        &self.adj
    }

    /// Number of joints on link `v` (its degree: binary, ternary, …).
    pub fn degree(&self, v: usize) -> usize {
        self.adj[v].count_ones() as usize
    }

    /// Joints as `(u, v, type)` with `u < v`, in row order.
    pub fn edges(&self) -> Vec<(usize, usize, JointType)> {
        let n = self.order();
        let mut e = Vec::new();
        for u in 0..n {
            for v in bits(self.adj[u] & !crate::bits::low_mask(u + 1)) {
                e.push((
                    u,
                    v,
                    self.joint(u, v).expect("adjacent links have a joint type"),
                ));
            }
        }
        e
    }

    /// The entry `T[i][j]`: link code on the diagonal, joint code (0 for none) off it.
    pub fn entry(&self, i: usize, j: usize) -> u8 {
        if i == j {
            self.links[i].code()
        } else {
            self.joints[i * self.order() + j]
        }
    }

    /// The matrix relabelled so that link `v` becomes `perm[v]`.
    pub fn permuted(&self, perm: &[usize]) -> TypeMatrix {
        let mut t = TypeMatrix::new(self.order());
        for (v, &l) in self.links.iter().enumerate() {
            t.links[perm[v]] = l;
        }
        for (u, v, j) in self.edges() {
            t.add_joint(perm[u], perm[v], j);
        }
        t
    }

    /// The coloured graph for canonical labelling: vertex colour = link code, edge colour =
    /// joint code. `vertex_colour` overrides the link codes (used for the S matrix).
    pub fn coloured(&self, vertex_colour: Option<&[u32]>) -> ColouredGraph {
        let mut g = ColouredGraph::new(self.order());
        for v in 0..self.order() {
            let c = vertex_colour.map_or(self.links[v].code() as u32, |c| c[v]);
            g.set_vertex_colour(v, c);
        }
        for (u, v, j) in self.edges() {
            g.add_edge(u, v, j.code() as u32);
        }
        g
    }

    /// Canonical form of T (links and joints typed).
    pub fn canonical_form(&self) -> CanonicalForm {
        self.coloured(None).canonical_form()
    }

    /// Canonical code of T: equal exactly for isomorphic typed graphs.
    pub fn canonical_code(&self) -> CanonicalCode {
        self.canonical_form().code
    }

    /// Whether the graph is connected (the empty graph is).
    pub fn is_connected(&self) -> bool {
        crate::properties::is_connected(&self.adj)
    }
}

impl fmt::Debug for TypeMatrix {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "TypeMatrix {{ links: {}, edges: {:?} }}",
            self.order(),
            self.edges()
        )
    }
}

impl fmt::Display for TypeMatrix {
    /// The matrix as the paper prints it, one row per line.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let n = self.order();
        for i in 0..n {
            let row: Vec<String> = (0..n).map(|j| self.entry(i, j).to_string()).collect();
            writeln!(f, "{}", row.join(" "))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries_follow_the_paper() {
        let mut t = TypeMatrix::new(3);
        t.set_link(0, LinkType::Ground);
        t.add_joint(0, 1, JointType::Revolute);
        t.add_joint(1, 2, JointType::Prismatic);
        assert_eq!(t.entry(0, 0), 0);
        assert_eq!(t.entry(1, 1), 1);
        assert_eq!(t.entry(1, 2), 2);
        assert_eq!(t.entry(2, 1), 2);
        assert_eq!(t.entry(0, 2), 0);
        assert_eq!(t.size(), 2);
        assert_eq!(t.degree(1), 2);
        assert_eq!(t.to_string(), "0 1 0\n1 1 2\n0 2 1\n");
        t.remove_joint(1, 2);
        assert_eq!(t.size(), 1);
        assert_eq!(t.joint(1, 2), None);
    }

    #[test]
    fn typed_codes_distinguish_joint_types_and_ground() {
        let mut a = TypeMatrix::from_rows(&[0b0110, 0b1001, 0b1001, 0b0110]);
        let b = a.clone();
        assert_eq!(a.canonical_code(), b.canonical_code());
        a.set_link(2, LinkType::Ground);
        let mut c = b.clone();
        c.set_link(1, LinkType::Ground);
        assert_eq!(a.canonical_code(), c.canonical_code());
        c.add_joint(0, 1, JointType::Prismatic);
        assert_ne!(a.canonical_code(), c.canonical_code());
    }
}
