//! The linear actuator's rod at four and five positions (`crate::actuator`).
//!
//! At three positions the actuator's strokes are design variables and the rod is a dyad with
//! a moving end (`DyadKnownEnds`). At four and five that dyad is over-determined, so the
//! roles swap: the rod's pin A on the link K it pushes (K of known motion) is chosen (two
//! variables, its position at the reference), and the strokes follow, one per position,
//! where the rod's circle about A meets the track (`linksyn_kinematics::rod_on_track`). The
//! SOC runs P → A → C over [K, rod]: P a determined node of K, C the actuator's pin at its
//! prescribed location S_0. The same freedom (two real numbers) at any number of positions.

use linksyn_kinematics::{Motion, rod_on_track};

use super::{Chosen, Module, PrecisionModule, SocInput, SocShape, SocSolution, SolveError};

/// A linear actuator's rod, four or five positions: the pin on the known link chosen, the
/// strokes found; one solution (the assembly mode of the reference).
pub struct ActuatorRod;

impl PrecisionModule for ActuatorRod {
    fn id(&self) -> Module {
        Module::ActuatorRod
    }
    fn name(&self) -> &'static str {
        "actuator-rod"
    }
    fn solves(&self, s: &SocShape) -> bool {
        (3..=5).contains(&s.positions)
            && s.links == 2
            && s.ends_at_actuator
            && s.unknown_rotation == [false, true]
    }
    fn chooses(&self, _: &SocShape) -> Chosen {
        Chosen {
            rotations: Vec::new(),
            pivot: false,
            pin: true,
        }
    }
    fn multiplicity(&self) -> usize {
        1
    }
    fn ends_at_actuator(&self) -> bool {
        true
    }
    fn solve(&self, input: &SocInput<'_>) -> Result<SocSolution, SolveError> {
        input.single_branch()?;
        let pin = input.pin.expect("the rod's pin is chosen");
        let track = input.track.expect("the actuator's track");
        let alpha = input.rotations[0].clone().expect("K's rotation known");
        let motion = Motion {
            p0: input.a[0],
            delta: input.delta_a.clone(),
            alpha: alpha.clone(),
        };
        let rod = rod_on_track(&motion, pin, track.origin, track.direction, input.tol)
            .map_err(|e| input.module_error(e))?;
        Ok(SocSolution {
            links: vec![pin - input.a[0], rod.rod],
            rotations: vec![alpha, rod.rotations],
            pivot: None,
        })
    }
}
