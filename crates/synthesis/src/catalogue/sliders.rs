//! The slider modules: a block sliding on a ground guide, pinned to a link of known motion
//! (the RRP dyad of a slider-crank), or on the guide of a moving link of known motion (the
//! same problem for L's motion seen from the guide frozen at position 0,
//! `linksyn_kinematics::relative_motion`). The SOC runs A → C → S over the links [L, block]: A a
//! node of L (known motion, L's rotation known), C the pin of L and the block, S the
//! prismatic joint's node. The pin C is a point of L whose positions are collinear (the
//! slider point, `linksyn_kinematics::slider`); the block does not turn (a slider on the
//! ground keeps the ground's rotation), and its node S is taken at the pin, C, so S slides
//! along the guide line through the pin's positions. The guide line at position 0 is the
//! line through S_0 along the positions of C; a checker finds it from the node's positions.

use linksyn_kinematics::{Complex, ModuleError, Motion, Slider, Tolerance, slider_point, slider3};

use super::sliding::Sliding;
use super::{Module, SocInput, SocShape, SocSolution};

/// Slider, three positions: the guide's direction is chosen (one variable, radians, the
/// direction at position 0), then the pin is the unique slider point along it.
pub struct SliderChosenGuide;

/// Slider, four or five positions: the unique slider point of L (five: when one exists).
pub struct SliderPoint;

/// A slider SOC: two links, ending at a slider on a guide of known motion, every rotation
/// known (L's from earlier SOCs or the task, the block's its guide's).
fn slider_soc(s: &SocShape) -> bool {
    s.links == 2 && s.ends_at_slider && s.unknown().is_empty()
}

/// A → C along L, C → S the zero vector: S is the pin, the block turns with its guide (not
/// at all on the ground). The pin found in the guide's frame at position 0 (the module's
/// motion is L's seen from the guide, [`super::sliding`]) is there in the absolute frame too.
fn solution(input: &SocInput<'_>, slider: Slider) -> SocSolution {
    let n = input.positions();
    SocSolution {
        links: vec![slider.point - input.a[0], Complex::new(0.0, 0.0)],
        rotations: vec![
            input.rotations[0].clone().expect("L's rotation known"),
            input
                .guide
                .as_ref()
                .map_or(vec![0.0; n - 1], |g| g.alpha.clone()),
        ],
        pivot: None,
    }
}

impl Sliding for SliderChosenGuide {
    const ID: Module = Module::SliderChosenGuide;
    const NAME: &'static str = "slider-chosen-guide";
    const CHOSEN_DIRECTION: bool = true;
    fn takes(s: &SocShape) -> bool {
        slider_soc(s)
    }
    fn point(motion: &Motion, gamma: Option<f64>, tol: &Tolerance) -> Result<Slider, ModuleError> {
        slider3(
            motion,
            gamma.expect("three positions choose the direction"),
            tol,
        )
    }
    fn solution(input: &SocInput<'_>, slider: Slider) -> SocSolution {
        solution(input, slider)
    }
}

impl Sliding for SliderPoint {
    const ID: Module = Module::SliderPoint;
    const NAME: &'static str = "slider-point";
    const CHOSEN_DIRECTION: bool = false;
    fn takes(s: &SocShape) -> bool {
        slider_soc(s)
    }
    fn point(motion: &Motion, _: Option<f64>, tol: &Tolerance) -> Result<Slider, ModuleError> {
        slider_point(motion, tol)
    }
    fn solution(input: &SocInput<'_>, slider: Slider) -> SocSolution {
        solution(input, slider)
    }
}
