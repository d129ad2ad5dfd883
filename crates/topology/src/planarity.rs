//! Planarity test (being written).

/// Whether the graph is planar.
pub fn is_planar(_rows: &[u64]) -> bool {
    todo!("planarity test is being written")
}
