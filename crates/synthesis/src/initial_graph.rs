//! placeholder
pub struct InitialGraph;
