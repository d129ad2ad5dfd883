//! Sliders as drawn (docs/prismatic.md): the block, a rectangle centred on the slider's
//! node, as long as `block_length` along the guide and half as high, turned with the guide;
//! the guide, a line along the guide's direction through the node, over the node's travel
//! (every precision position and every sampled trajectory point) plus half a block at each
//! end. Everything from `results.json` alone (the joint's `direction` and `block_length`).
//! Only ground guides are sized, so the block keeps the direction it has at position 0.

use linksyn_synthesis::results::{JointKind, Solution};

/// One slider's drawing data.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct SliderShape {
    /// The slider's node (index into `Solution::nodes`).
    pub k: usize,
    /// The block's body id.
    pub block: u32,
    /// The guide's body id.
    pub guide: u32,
    /// The guide's unit direction.
    pub u: [f64; 2],
    /// The block's length along the guide.
    pub length: f64,
    /// The guide line's two ends (world coordinates).
    pub ends: [[f64; 2]; 2],
}

impl SliderShape {
    /// The block's corners with its centre at `c` (world coordinates, counter-clockwise).
    pub fn corners(&self, c: [f64; 2]) -> [[f64; 2]; 4] {
        let (a, h) = (self.length / 2.0, self.length / 4.0);
        let [ux, uy] = self.u;
        let at = |s: f64, t: f64| [c[0] + s * ux - t * uy, c[1] + s * uy + t * ux];
        [at(-a, -h), at(a, -h), at(a, h), at(-a, h)]
    }
}

/// The sliders of a solution (prismatic joints with their direction and block length).
pub(crate) fn sliders(solution: &Solution) -> Vec<SliderShape> {
    solution
        .joints
        .iter()
        .filter(|j| j.kind == JointKind::Prismatic)
        .filter_map(|j| {
            let k = solution.nodes.iter().position(|n| n.name == j.node)?;
            let (u, length) = (j.direction?, j.block_length?);
            let p0 = *solution.nodes[k].positions.first()?;
            let sampled = solution
                .trajectories
                .as_ref()
                .and_then(|t| t.positions.get(k))
                .map_or(&[][..], Vec::as_slice);
            let along = solution.nodes[k]
                .positions
                .iter()
                .chain(sampled)
                .map(|p| (p[0] - p0[0]) * u[0] + (p[1] - p0[1]) * u[1]);
            let (lo, hi) = along.fold((0.0f64, 0.0f64), |(lo, hi), s| (lo.min(s), hi.max(s)));
            let end = |s: f64| [p0[0] + s * u[0], p0[1] + s * u[1]];
            Some(SliderShape {
                k,
                block: j.block?,
                guide: j.guide?,
                u,
                length,
                ends: [end(lo - length / 2.0), end(hi + length / 2.0)],
            })
        })
        .collect()
}
