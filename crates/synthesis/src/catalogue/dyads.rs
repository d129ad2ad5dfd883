//! The dyad modules (three, four and five positions) and the one-link circumcentre.

use linksyn_kinematics::{
    Dyad, ModuleError, Motion, dyad3_circle_point, dyad3_pivot, dyad4, dyad5,
};

use super::{Chosen, Module, PrecisionModule, SocInput, SocShape, SocSolution, SolveError};

/// Dyad, three positions, both end positions known, one rotation set unknown (the A side,
/// where the decomposition puts it): the circle-intersection equation; the other, if
/// unknown too, is chosen.
pub struct DyadKnownEnds;

/// Dyad, three positions, ending at a new ground pivot whose coordinates are chosen.
pub struct DyadChosenPivot;

/// One link from a known moving node to a new ground pivot, three positions: the
/// circumcentre of the node's positions.
pub struct Circumcentre;

/// Dyad, four positions, to a new ground pivot: one rotation chosen, the compatibility
/// linkage gives two branches.
pub struct Dyad4ChosenRotation;

/// Dyad, five positions, to a new ground pivot: Burmester point pairs, up to four.
pub struct Burmester5;

/// Dyad, four positions, from a path point to a new ground pivot, with the path body's
/// rotations chosen at every position and the pivot link's rotation β1 at the first: then
/// the compatibility linkage of [`Dyad4ChosenRotation`], two branches.
pub struct Dyad4ChosenCoupler;

/// Dyad, five positions, from a path point to a new ground pivot, with the path body's
/// rotations chosen (path following: the coupler's rotations are free choices, and with
/// them the dyad is a Burmester one): Burmester point pairs, up to four.
pub struct Burmester5ChosenCoupler;

/// A dyad to a new pivot of `positions` positions, turning only its pivot-side link.
fn pivot_dyad(s: &SocShape, positions: usize) -> bool {
    s.positions == positions && s.links == 2 && s.ends_at_new_pivot && s.pivot_side_only()
}

/// Solves a pivot dyad from the pivot B towards A (W on the pivot side, Z on A's link) by
/// `found`, then reverses it to A → B: Z_A = −Z (from A to the joint), Z_B = −W.
fn solve_from_pivot(
    input: &SocInput<'_>,
    found: impl FnOnce(&Motion) -> Result<linksyn_kinematics::Outcome<Dyad>, ModuleError>,
) -> Result<SocSolution, SolveError> {
    let motion = Motion {
        p0: input.a[0],
        delta: input.delta_a.clone(),
        alpha: input.rotations[0]
            .clone()
            .expect("moving side rotation known"),
    };
    let found = found(&motion).map_err(|e| input.module_error(e))?;
    let d = input.pick(found.solutions)?;
    Ok(SocSolution {
        links: vec![-d.z, -d.w],
        rotations: vec![d.alpha, d.beta],
        pivot: Some(d.pivot),
    })
}

impl PrecisionModule for DyadKnownEnds {
    fn id(&self) -> Module {
        Module::DyadKnownEnds
    }
    fn name(&self) -> &'static str {
        "dyad-known-ends"
    }
    fn solves(&self, s: &SocShape) -> bool {
        s.positions == 3 && s.links == 2 && s.closure && !s.unknown().is_empty()
    }
    fn chooses(&self, s: &SocShape) -> Chosen {
        Chosen {
            rotations: s.unknown()[1..].to_vec(),
            pivot: false,
            pin: false,
        }
    }
    fn multiplicity(&self) -> usize {
        2
    }
    fn trivial_roots(&self) -> usize {
        1
    }
    fn solve(&self, input: &SocInput<'_>) -> Result<SocSolution, SolveError> {
        // A-side link unknown (the decomposition orients it so), B-side known.
        let pb = input.b.expect("known ends");
        let motion = Motion {
            p0: pb[0],
            delta: input.rhs.clone(),
            alpha: input.rotations[1].clone().expect("B side known"),
        };
        let out = dyad3_pivot(input.a[0], &motion, input.tol).map_err(|e| input.module_error(e))?;
        let d = input.pick(out.solutions)?;
        Ok(SocSolution {
            links: vec![d.w, d.z],
            rotations: vec![d.beta, d.alpha],
            pivot: None,
        })
    }
}

impl PrecisionModule for DyadChosenPivot {
    fn id(&self) -> Module {
        Module::DyadChosenPivot
    }
    fn name(&self) -> &'static str {
        "dyad-chosen-pivot"
    }
    fn solves(&self, s: &SocShape) -> bool {
        pivot_dyad(s, 3)
    }
    fn chooses(&self, _: &SocShape) -> Chosen {
        Chosen {
            rotations: Vec::new(),
            pivot: true,
            pin: false,
        }
    }
    fn multiplicity(&self) -> usize {
        2
    }
    fn trivial_roots(&self) -> usize {
        1
    }
    fn solve(&self, input: &SocInput<'_>) -> Result<SocSolution, SolveError> {
        let pivot = input.b.expect("chosen pivot")[0];
        solve_from_pivot(input, |m| dyad3_pivot(pivot, m, input.tol))
    }
}

impl PrecisionModule for Circumcentre {
    fn id(&self) -> Module {
        Module::Circumcentre
    }
    fn name(&self) -> &'static str {
        "circumcentre"
    }
    fn solves(&self, s: &SocShape) -> bool {
        s.positions == 3 && s.links == 1 && s.ends_at_new_pivot && s.unknown().len() == 1
    }
    fn chooses(&self, _: &SocShape) -> Chosen {
        Chosen::default()
    }
    fn multiplicity(&self) -> usize {
        1
    }
    fn solve(&self, input: &SocInput<'_>) -> Result<SocSolution, SolveError> {
        let motion = Motion {
            p0: input.a[0],
            delta: input.delta_a.clone(),
            alpha: vec![0.0; input.positions() - 1],
        };
        let d = dyad3_circle_point(input.a[0], &motion, input.tol)
            .map_err(|e| input.module_error(e))?;
        input.single_branch()?;
        Ok(SocSolution {
            links: vec![-d.w],
            rotations: vec![d.beta],
            pivot: Some(d.pivot),
        })
    }
}

impl PrecisionModule for Dyad4ChosenRotation {
    fn id(&self) -> Module {
        Module::Dyad4ChosenRotation
    }
    fn name(&self) -> &'static str {
        "dyad4-chosen-rotation"
    }
    fn solves(&self, s: &SocShape) -> bool {
        pivot_dyad(s, 4)
    }
    fn chooses(&self, s: &SocShape) -> Chosen {
        Chosen {
            rotations: s.unknown(),
            pivot: false,
            pin: false,
        }
    }
    fn multiplicity(&self) -> usize {
        2
    }
    /// Its chosen variable is β1, the pivot link's rotation at position 1 only.
    fn chosen_rotations_are_rotations(&self) -> bool {
        false
    }
    fn solve(&self, input: &SocInput<'_>) -> Result<SocSolution, SolveError> {
        let beta1 = input.chosen[1].as_ref().expect("chosen β1")[0];
        solve_from_pivot(input, |m| dyad4(m, beta1, input.tol))
    }
}

impl PrecisionModule for Burmester5 {
    fn id(&self) -> Module {
        Module::Burmester5
    }
    fn name(&self) -> &'static str {
        "burmester5"
    }
    fn solves(&self, s: &SocShape) -> bool {
        pivot_dyad(s, 5)
    }
    fn chooses(&self, _: &SocShape) -> Chosen {
        Chosen::default()
    }
    fn multiplicity(&self) -> usize {
        4
    }
    fn solve(&self, input: &SocInput<'_>) -> Result<SocSolution, SolveError> {
        solve_from_pivot(input, |m| dyad5(m, input.tol))
    }
}

impl PrecisionModule for Burmester5ChosenCoupler {
    fn id(&self) -> Module {
        Module::Burmester5ChosenCoupler
    }
    fn name(&self) -> &'static str {
        "burmester5-chosen-coupler"
    }
    fn solves(&self, s: &SocShape) -> bool {
        s.positions == 5
            && s.links == 2
            && s.ends_at_new_pivot
            && s.unknown_rotation == [true, true]
    }
    fn chooses(&self, _: &SocShape) -> Chosen {
        Chosen {
            rotations: vec![0],
            pivot: false,
            pin: false,
        }
    }
    fn multiplicity(&self) -> usize {
        4
    }
    fn solve(&self, input: &SocInput<'_>) -> Result<SocSolution, SolveError> {
        solve_from_pivot(input, |m| dyad5(m, input.tol))
    }
}

impl PrecisionModule for Dyad4ChosenCoupler {
    fn id(&self) -> Module {
        Module::Dyad4ChosenCoupler
    }
    fn name(&self) -> &'static str {
        "dyad4-chosen-coupler"
    }
    fn solves(&self, s: &SocShape) -> bool {
        s.positions == 4
            && s.links == 2
            && s.ends_at_new_pivot
            && s.unknown_rotation == [true, true]
    }
    fn chooses(&self, _: &SocShape) -> Chosen {
        Chosen {
            rotations: vec![0, 1],
            pivot: false,
            pin: false,
        }
    }
    fn multiplicity(&self) -> usize {
        2
    }
    /// Link 0's chosen values are its rotations; link 1's is the parameter β1.
    fn chosen_are_rotations_of(&self, link: usize) -> bool {
        link == 0
    }
    fn solve(&self, input: &SocInput<'_>) -> Result<SocSolution, SolveError> {
        let beta1 = input.chosen[1].as_ref().expect("chosen β1")[0];
        solve_from_pivot(input, |m| dyad4(m, beta1, input.tol))
    }
}
