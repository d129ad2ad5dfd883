//! Sliders as drawn (docs/prismatic.md): the block, a rectangle centred on the slider's
//! node, as long as `block_length` along the guide and half as high, turned with the guide;
//! the guide, a line along the guide's direction through the node, over the node's travel
//! (every precision position and every sampled trajectory point) plus half a block at each
//! end ([`linksyn_synthesis::build_data::guides`], from `results.json` alone). On a ground
//! guide the block keeps the direction it has at position 0; on a moving guide (the inverted
//! slider-crank's sleeve) line and block move and turn with the guide
//! ([`SliderShape::now`]).

use linksyn_synthesis::build_data::{Guide, GuideFrame, guides, position0_of};
use linksyn_synthesis::results::Solution;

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
    /// The guide line's two ends (world coordinates, at position 0).
    pub ends: [[f64; 2]; 2],
    /// On a moving guide, how it moves; `None` on the ground.
    pub frame: Option<GuideFrame>,
}

impl SliderShape {
    /// The block's corners with its centre at `c` (world coordinates, counter-clockwise).
    pub fn corners(&self, c: [f64; 2]) -> [[f64; 2]; 4] {
        let (a, h) = (self.length / 2.0, self.length / 4.0);
        let [ux, uy] = self.u;
        let at = |s: f64, t: f64| [c[0] + s * ux - t * uy, c[1] + s * uy + t * ux];
        [at(-a, -h), at(a, -h), at(a, h), at(-a, h)]
    }

    /// The slider where the nodes are at `at`: on a moving guide its line's ends and its
    /// direction carried by the guide's motion from position 0 (itself on the ground, or
    /// when the guide's nodes are not all placed).
    pub fn now(&self, solution: &Solution, at: &dyn Fn(usize) -> Option<[f64; 2]>) -> SliderShape {
        let motion = self
            .frame
            .and_then(|f| f.motion(|k| position0_of(solution, k), at));
        match motion {
            None => self.clone(),
            Some(m) => SliderShape {
                u: m.turn(self.u),
                ends: [m.map(self.ends[0]), m.map(self.ends[1])],
                ..self.clone()
            },
        }
    }
}

/// The sliders of a solution.
pub(crate) fn sliders(solution: &Solution) -> Vec<SliderShape> {
    guides(solution)
        .into_iter()
        .map(|g: Guide| SliderShape {
            k: g.index,
            block: g.block,
            guide: g.guide,
            u: g.direction,
            length: g.block_length,
            ends: g.ends(),
            frame: g.frame,
        })
        .collect()
}
