//! *Extension* of the contract (issue 15): what limits an alternative. For each bound above
//! zero, the forced part (which joint, at which position, by how much, fixed by which
//! prescribed data) and the smallest changes to the problem that would lift it, computed by
//! `crate::limits`. Problem units throughout; angles in radians as in `bounds`.

use serde::{Deserialize, Serialize};

/// What limits one alternative (`alternatives[].limits`); present only when a bound is
/// above zero.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Limits {
    /// Forced joints outside the allowed space or, for a floating joint, its disc (the
    /// space bound), worst first.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub outside: Vec<ForcedOutside>,
    /// Per prescribed ground pivot the outside joints depend on: where it could be instead
    /// so that no forced joint lies outside.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub pivot_regions: Vec<PivotRegion>,
    /// The smallest outward offset of the allowed polygon that contains every forced joint.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub polygon_offset: Option<PolygonOffset>,
    /// Pairs of forced nodes of one body closer than L_min (the min-length bound).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub short: Vec<ForcedShort>,
    /// The largest L_min the forced lengths allow: the shortest distance between two forced
    /// nodes of one body (given when the min-length bound is above zero).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub largest_l_min: Option<f64>,
    /// Watched angles whose three nodes are forced and which leave their interval (the
    /// transmission bound).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub inverted: Vec<ForcedAngle>,
}

/// A forced joint outside the allowed space.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ForcedOutside {
    /// The joint's node name.
    pub joint: String,
    /// The precision position (0-based) where it is farthest outside.
    pub position: usize,
    /// Its outer distance there.
    pub by: f64,
    /// Where it is then, `[x, y]`.
    pub at: [f64; 2],
    /// The prescribed nodes its position follows from (prescribed joints, guided points).
    pub prescribed_nodes: Vec<String>,
    /// The bodies whose prescribed rotations it follows from.
    pub prescribed_rotations: Vec<String>,
}

/// Where a prescribed ground pivot could be for the forced joints to fit in the allowed
/// space, sampled on a grid over the polygon's bounding box.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PivotRegion {
    /// The pivot's joint name.
    pub pivot: String,
    /// Where the problem puts it.
    pub from: [f64; 2],
    /// The grid.
    pub grid: RegionGrid,
    /// The sampled position in the region nearest `from` (none when the region is empty:
    /// moving this pivot alone does not lift the bound).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nearest: Option<[f64; 2]>,
    /// The distance from `from` to `nearest`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub distance: Option<f64>,
}

/// A grid of cells; each cell is judged at its centre.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RegionGrid {
    /// Centre of the first cell of the first row (smallest x and y).
    pub origin: [f64; 2],
    /// Distance between cell centres (the same along x and y).
    pub step: f64,
    /// Cells per row.
    pub columns: usize,
    /// One string per row, from the smallest y up; per cell `#` inside the region, `.` not.
    pub rows: Vec<String>,
}

impl RegionGrid {
    /// The centre of cell (`column`, `row`).
    pub fn centre(&self, column: usize, row: usize) -> [f64; 2] {
        [
            self.origin[0] + column as f64 * self.step,
            self.origin[1] + row as f64 * self.step,
        ]
    }

    /// The centres of the cells inside the region.
    pub fn inside(&self) -> Vec<[f64; 2]> {
        self.rows
            .iter()
            .enumerate()
            .flat_map(|(r, row)| {
                row.chars()
                    .enumerate()
                    .filter(|(_, c)| *c == '#')
                    .map(move |(c, _)| self.centre(c, r))
            })
            .collect()
    }
}

/// The allowed polygon moved outward, every edge by `distance` (vertices on the mitred
/// corners), which contains every forced joint.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PolygonOffset {
    /// The offset.
    pub distance: f64,
    /// The enlarged polygon, vertex by vertex as in the problem file.
    pub polygon: Vec<[f64; 2]>,
}

/// Two forced nodes of one body closer than L_min.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ForcedShort {
    /// The body's id.
    pub body: u32,
    /// The two nodes.
    pub nodes: [String; 2],
    /// Their distance.
    pub length: f64,
}

/// A watched angle fixed by the positions that leaves its interval.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ForcedAngle {
    /// The joint whose angle it is.
    pub joint: String,
    /// The largest distance outside the interval over the positions, radians.
    pub by: f64,
}
