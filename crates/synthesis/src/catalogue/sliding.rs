//! What the slider modules ([`super::sliders`]) and the guide-pivot modules
//! ([`super::guide_pivots`]) share: each finds one point of a link L of known motion whose
//! positions are collinear in a frame (the ground's or L's), at three positions with the
//! line's direction chosen (one variable, held as the second link's chosen "rotation") or at
//! four and five with no choice; one real branch; a SOC of two links through the slider.
//! A module says only which SOCs it takes, how the point is found and how the SOC's links
//! follow from it ([`Sliding`]); the [`PrecisionModule`] is written once, here.

use linksyn_kinematics::{ModuleError, Motion, Slider, Tolerance, relative_motion};

use super::{Chosen, Module, PrecisionModule, SocInput, SocShape, SocSolution, SolveError};

/// A module of the sliding family (see the module documentation).
pub(super) trait Sliding: Sync {
    /// The module's identity.
    const ID: Module;
    /// Its name in `results.json`.
    const NAME: &'static str;
    /// Three positions with the line's direction chosen (else four or five positions).
    const CHOSEN_DIRECTION: bool;
    /// Whether the SOC is of this family's shape (the position count is checked apart).
    fn takes(shape: &SocShape) -> bool;
    /// The point for L's motion, with the chosen direction `gamma` at three positions.
    fn point(motion: &Motion, gamma: Option<f64>, tol: &Tolerance) -> Result<Slider, ModuleError>;
    /// The SOC's links, rotations and pivot from the point.
    fn solution(input: &SocInput<'_>, slider: Slider) -> SocSolution;
}

/// L's motion: the SOC's first node's positions and L's rotations, seen from the guide
/// frozen at position 0 when a slider's guide moves ([`SocInput::guide`],
/// `linksyn_kinematics::relative_motion`): a point of L slides on a line fixed in the guide
/// exactly when its positions in that motion are collinear.
fn motion_of(input: &SocInput<'_>) -> Motion {
    let motion = Motion {
        p0: input.a[0],
        delta: input.delta_a.clone(),
        alpha: input.rotations[0].clone().expect("L's rotation known"),
    };
    match &input.guide {
        None => motion,
        Some(guide) => relative_motion(&motion, guide),
    }
}

impl<T: Sliding> PrecisionModule for T {
    fn id(&self) -> Module {
        T::ID
    }
    fn name(&self) -> &'static str {
        T::NAME
    }
    fn solves(&self, s: &SocShape) -> bool {
        let positions = if T::CHOSEN_DIRECTION {
            s.positions == 3
        } else {
            (4..=5).contains(&s.positions)
        };
        positions && T::takes(s)
    }
    /// At three positions the line's direction, held as the second link's chosen
    /// "rotation" variable (one value).
    fn chooses(&self, _: &SocShape) -> Chosen {
        if T::CHOSEN_DIRECTION {
            Chosen {
                rotations: vec![1],
                pivot: false,
                pin: false,
            }
        } else {
            Chosen::default()
        }
    }
    fn multiplicity(&self) -> usize {
        1
    }
    fn chosen_rotations_are_rotations(&self) -> bool {
        !T::CHOSEN_DIRECTION
    }
    fn slides(&self) -> bool {
        true
    }
    fn solve(&self, input: &SocInput<'_>) -> Result<SocSolution, SolveError> {
        input.single_branch()?;
        let gamma = T::CHOSEN_DIRECTION
            .then(|| input.chosen[1].as_ref().expect("chosen guide direction")[0]);
        let slider =
            T::point(&motion_of(input), gamma, input.tol).map_err(|e| input.module_error(e))?;
        Ok(T::solution(input, slider))
    }
}
