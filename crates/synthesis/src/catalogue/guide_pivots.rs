//! The guide-pivot modules: the inverted slider-crank, a link pinned to the ground at a new
//! pivot G whose guide carries a block fixed on a link L of known motion (L's rotation
//! known, one node A of L known). The SOC runs A → S → G over the links [L, guide]: S the
//! prismatic joint's node, a point of L (the block), G the guide link's ground pivot. The
//! guide link turns with L (a slider keeps its links' relative rotation) about G, so the
//! positions of the ground point G seen from L are collinear: G is L's guide pivot
//! (`linksyn_kinematics::guide_pivot3`, `guide_pivot`, the slider point of the inverse
//! motion). S is the point of L at G at position 0; it then slides along the line through G
//! fixed in the guide link (if G is at `G_0 + s_j u` in L's frame, S is at `G − s_j e^{iα_j}
//! u`), so the guide line at position 0 runs through S_0 = G along `u`, and it turns with L.
//!
//! Why S is taken on L, not on the guide link at G: the chain solver places a SOC's nodes
//! along its links from A (docs/prismatic.md, "sliders of other shapes"), and the two
//! readings are one mechanism (a prismatic joint is symmetric: both links keep their
//! rotation, and the line through G is fixed in both). The block is the body the chain
//! reaches S through, as for a block on a ground guide ([`crate::decomposition::Decomposition::slider_block`]).

use linksyn_kinematics::{
    Complex, ModuleError, Motion, Slider, Tolerance, guide_pivot, guide_pivot3,
};

use super::sliding::Sliding;
use super::{Module, SocInput, SocShape, SocSolution};

/// Guide pivot, three positions: the guide's direction in L at position 0 is chosen (one
/// variable, radians), then the pivot is the unique ground point along it.
pub struct GuidePivotChosenGuide;

/// Guide pivot, four or five positions: L's unique guide pivot (five: when one exists).
pub struct GuidePivot;

/// A guide-pivot SOC: two links, through a slider to a new ground pivot, every rotation
/// known.
fn pivot_soc(s: &SocShape) -> bool {
    s.links == 2 && s.pivot_slides && s.unknown().is_empty()
}

/// A → S along L to the pivot's place at position 0, S → G the zero vector there; both
/// links turn with L; the pivot is G.
fn solution(input: &SocInput<'_>, slider: Slider) -> SocSolution {
    let alpha = input.rotations[0].clone().expect("L's rotation known");
    SocSolution {
        links: vec![slider.point - input.a[0], Complex::new(0.0, 0.0)],
        rotations: vec![alpha.clone(), alpha],
        pivot: Some(slider.point),
    }
}

impl Sliding for GuidePivotChosenGuide {
    const ID: Module = Module::GuidePivotChosenGuide;
    const NAME: &'static str = "guide-pivot-chosen-guide";
    const CHOSEN_DIRECTION: bool = true;
    fn takes(s: &SocShape) -> bool {
        pivot_soc(s)
    }
    fn point(motion: &Motion, gamma: Option<f64>, tol: &Tolerance) -> Result<Slider, ModuleError> {
        guide_pivot3(
            motion,
            gamma.expect("three positions choose the direction"),
            tol,
        )
    }
    fn solution(input: &SocInput<'_>, slider: Slider) -> SocSolution {
        solution(input, slider)
    }
}

impl Sliding for GuidePivot {
    const ID: Module = Module::GuidePivot;
    const NAME: &'static str = "guide-pivot";
    const CHOSEN_DIRECTION: bool = false;
    fn takes(s: &SocShape) -> bool {
        pivot_soc(s)
    }
    fn point(motion: &Motion, _: Option<f64>, tol: &Tolerance) -> Result<Slider, ModuleError> {
        guide_pivot(motion, tol)
    }
    fn solution(input: &SocInput<'_>, slider: Slider) -> SocSolution {
        solution(input, slider)
    }
}
