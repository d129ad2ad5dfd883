//! # linksyn-topology
//!
//! The topological half of linksyn, with no geometry in it: typed graphs (the paper's type
//! adjacency matrix T), canonical codes and automorphism orbits, the atlas of kinematic
//! chains and mechanisms, and graph exchange formats.
//!
//! Pipeline position: **atlas** → number synthesis → decomposition → sizing → motion → report.

pub mod atlas;
pub mod bits;
pub mod canon;
pub mod cycles;
pub mod graph;
pub mod graph6;
pub mod planarity;
pub mod properties;
pub mod subgraph;

pub use atlas::{Chain, ChainSpec, JointTyping, Mechanism, chains, mechanisms};
pub use canon::{CanonicalCode, CanonicalForm, ColouredGraph};
pub use graph::{JointType, LinkType, TypeMatrix};
