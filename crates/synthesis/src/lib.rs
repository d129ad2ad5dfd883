//! # linksyn-synthesis
//!
//! The designer's side of the synthesis: the problem file and its validated model
//! ([`problem`]), and the initial graph G_ini built from it ([`initial_graph`], the paper's
//! step T3, eqs. 1, 2 and 6). Number synthesis over the atlas, decomposition into single
//! open chains and sizing build on these.
//!
//! Pipeline position: atlas → **problem → initial graph** → number synthesis → decomposition
//! → sizing → motion → report.

pub mod actuator;
pub mod advice;
pub mod alternative;
pub mod build_data;
pub mod cancel;
pub mod catalogue;
pub mod chain_solver;
pub mod cylinder;
pub mod decomposition;
pub mod digest;
pub mod initial_graph;
pub mod initial_state;
pub mod limits;
pub mod motion;
pub mod nodes;
pub mod number_synthesis;
pub mod optimize;
pub mod pipeline;
pub mod pivot_curve;
pub mod problem;
pub mod readback;
pub mod results;
pub mod shard;
pub mod sizing;
pub mod summary;

pub use initial_graph::InitialGraph;
pub use problem::{Problem, ProblemError, Warning, load, parse};
