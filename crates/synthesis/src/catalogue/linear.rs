//! The modules whose rotations are all known or chosen: a square linear system in the
//! link vectors ([`linksyn_kinematics::solve_soc`]).

use linksyn_kinematics::solve_soc;

use super::{
    Chosen, Module, PrecisionModule, SocInput, SocShape, SocSolution, SolveError, equations,
};

/// All rotations known or chosen, any number of positions: as many link vectors as
/// equations.
pub struct Linear;

/// Triad, three positions, ending at a new ground pivot whose coordinates are chosen;
/// then linear with the unknown rotations chosen.
pub struct TriadChosenPivot;

/// The linear system with every rotation known or chosen.
fn solve_linear(input: &SocInput<'_>) -> Result<SocSolution, SolveError> {
    let r: Vec<Vec<f64>> = input
        .rotations
        .iter()
        .map(|r| r.clone().expect("linear: rotations known or chosen"))
        .collect();
    let closure = input.b.map(|pb| pb[0] - input.a[0]);
    let z = solve_soc(&r, &input.rhs, closure, input.tol).map_err(|e| input.module_error(e))?;
    input.single_branch()?;
    Ok(SocSolution {
        links: z,
        rotations: r,
        pivot: None,
    })
}

impl PrecisionModule for Linear {
    fn id(&self) -> Module {
        Module::Linear
    }
    fn name(&self) -> &'static str {
        "linear"
    }
    fn solves(&self, s: &SocShape) -> bool {
        s.links == equations(s)
    }
    fn chooses(&self, s: &SocShape) -> Chosen {
        Chosen {
            rotations: s.unknown(),
            pivot: false,
            pin: false,
        }
    }
    fn multiplicity(&self) -> usize {
        1
    }
    fn solve(&self, input: &SocInput<'_>) -> Result<SocSolution, SolveError> {
        solve_linear(input)
    }
}

impl PrecisionModule for TriadChosenPivot {
    fn id(&self) -> Module {
        Module::TriadChosenPivot
    }
    fn name(&self) -> &'static str {
        "triad-chosen-pivot"
    }
    fn solves(&self, s: &SocShape) -> bool {
        s.positions == 3 && s.links == 3 && s.ends_at_new_pivot
    }
    fn chooses(&self, s: &SocShape) -> Chosen {
        Chosen {
            rotations: s.unknown(),
            pivot: true,
            pin: false,
        }
    }
    fn multiplicity(&self) -> usize {
        1
    }
    fn solve(&self, input: &SocInput<'_>) -> Result<SocSolution, SolveError> {
        solve_linear(input)
    }
}
