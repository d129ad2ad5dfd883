//! # linksyn-report
//!
//! What people look at: SVG drawings of atlases, topologies and mechanisms.
//!
//! Pipeline position: atlas → number synthesis → decomposition → sizing → motion → **report**.

pub mod atlas_sheet;
pub mod layout;
pub mod sketch;
pub mod svg;
pub mod topology_graph;
