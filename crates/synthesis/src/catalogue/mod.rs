//! The catalogue of precision-position modules, as data: every module is one
//! implementation of [`PrecisionModule`] registered in [`MODULES`]. The decomposition asks
//! the catalogue which module solves a SOC ([`choose`]); the chain solver asks the chosen
//! module to solve it ([`PrecisionModule::solve`]). Adding a module is one implementation,
//! one [`Module`] name and one line in [`MODULES`]; nothing else changes.
//!
//! A SOC runs from a known node A through unknown nodes to a known node B, one link per
//! segment. With n precision positions its loop equations are
//!
//! ```text
//! Σ_k Z_k (e^{iθ_k^j} − 1) = δ_B^j − δ_A^j,   j = 1 … n − 1,      (+ Σ_k Z_k = B_0 − A_0)
//! ```
//!
//! the closure in brackets being available when both end positions are known. Counting
//! complex equations E = (n − 1) + closure ([`equations`]) against link vectors m and
//! unknown rotation sets u decides which module applies:
//!
//! | module | n | m | closure | unknown rotations | chosen (GA variables) | solutions |
//! |---|---|---|---|---|---|---|
//! | `Linear` | any | n − 1 + closure | – | any | the unknown rotations | 1 |
//! | `DyadKnownEnds` (circle intersection) | 3 | 2 | yes | 1 | – | 2, one trivial |
//! | `DyadKnownEnds` with one rotation chosen | 3 | 2 | yes | 2 | one link's rotations | 2, one trivial |
//! | `DyadChosenPivot` | 3 | 2 | no (new pivot) | the pivot side | the pivot's coordinates | 2, one trivial |
//! | `Circumcentre` | 3 | 1 | no (new pivot) | 1 | – | 1 |
//! | `TriadChosenPivot` | 3 | 3 | no (new pivot) | any | pivot + unknown rotations | 1 |
//! | `Dyad4ChosenRotation` (compatibility linkage) | 4 | 2 | no (new pivot) | the pivot side | one rotation | 2 |
//! | `Burmester5` | 5 | 2 | no (new pivot) | the pivot side | – | up to 4 |
//! | `Dyad4ChosenCoupler` (path following) | 4 | 2 | no (new pivot) | both | the A-side rotations and β1 | 2 |
//! | `Burmester5ChosenCoupler` (path following) | 5 | 2 | no (new pivot) | both | the A-side (path body's) rotations | up to 4 |
//! | `RigidTernary` (numeric, [`rigid`]) | 3 | a ternary link and its anchors | – | the link's | – | the real roots found, up to 8 |
//! | `SliderChosenGuide` | 3 | 2 | no (ends at a slider on a guide of known motion) | none | the guide's direction | 1 |
//! | `SliderPoint` | 4, 5 | 2 | no (ends at a slider on a guide of known motion) | none | – | 1 |
//! | `GuidePivotChosenGuide` | 3 | 2 | no (through a slider to a new pivot) | none | the guide's direction | 1 |
//! | `GuidePivot` | 4, 5 | 2 | no (through a slider to a new pivot) | none | – | 1 |
//! | `ActuatorRod` | 3 (a prescribed track), 4, 5 | 2 | yes (ends at a prescribed ground track's pin) | the rod's | the pin on the known link | 1 |
//!
//! A SOC ending at a slider (a block on a ground guide, or on a moving link of known motion:
//! the same problem in the guide's frame, [`SocInput::guide`]; `SocShape::ends_at_slider`)
//! is taken only by the slider modules (`sliders.rs`), and they take nothing else; so is a SOC
//! through a slider to the new ground pivot of its guide link (the inverted slider-crank,
//! `SocShape::pivot_slides`, `guide_pivots.rs`).
//!
//! The dyads with a new pivot choose the pivot (as the paper does: "the coordinates of a
//! new pivot" are variables of the flap-tab) rather than the rotations, because a pivot has
//! natural bounds (the allowed space) and the same number of variables. A SOC matching no
//! row is not solvable by the available modules. `RigidTernary` is chosen by no shape: the
//! order search proposes it for a rigid link joined to three bodies of prescribed motion.
//!
//! What a module makes known is the same for all of them: every node of its SOC (position
//! and motion, the new pivot included) and the rotations of every link of it
//! ([`PrecisionModule::makes_known`]).

mod actuators;
mod dyads;
mod guide_pivots;
mod linear;
pub mod rigid;
mod sliders;
mod sliding;

use std::fmt;

use linksyn_kinematics::{Complex, Dyad, ModuleError, Tolerance};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

pub use actuators::ActuatorRod;
pub use dyads::{
    Burmester5, Burmester5ChosenCoupler, Circumcentre, Dyad4ChosenCoupler, Dyad4ChosenRotation,
    DyadChosenPivot, DyadKnownEnds,
};
pub use guide_pivots::{GuidePivot, GuidePivotChosenGuide};
pub use linear::{Linear, TriadChosenPivot};
pub use rigid::{RigidInput, RigidTernary};
pub use sliders::{SliderChosenGuide, SliderPoint};

/// The name of a module (its identity in tables, tests and `results.json`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Module {
    /// All rotations known or chosen: a square linear system in the link vectors.
    Linear,
    /// Dyad, three positions, both end positions known, one rotation set unknown: the
    /// circle-intersection (compatibility) equation, two roots with the trivial one flagged.
    DyadKnownEnds,
    /// Dyad, three positions, ending at a new ground pivot whose coordinates are chosen;
    /// then as [`Module::DyadKnownEnds`].
    DyadChosenPivot,
    /// One link from a known moving node to a new ground pivot, three positions: the pivot
    /// is the circumcentre of the node's three positions.
    Circumcentre,
    /// Triad, three positions, ending at a new ground pivot whose coordinates are chosen;
    /// then linear with the unknown rotations chosen.
    TriadChosenPivot,
    /// Dyad, four positions, to a new ground pivot: one rotation chosen, the compatibility
    /// linkage gives two branches.
    Dyad4ChosenRotation,
    /// Dyad, five positions, to a new ground pivot: Burmester point pairs, up to four.
    Burmester5,
    /// Dyad, four positions, from a path point to a new ground pivot, both rotations
    /// unknown: the path body's rotations and the pivot link's β1 chosen, then as
    /// [`Module::Dyad4ChosenRotation`].
    Dyad4ChosenCoupler,
    /// Dyad, five positions, from a path point to a new ground pivot, both rotations
    /// unknown: the path body's rotations chosen, then as [`Module::Burmester5`].
    Burmester5ChosenCoupler,
    /// A ternary link joined to three bodies of prescribed motion, three positions: the
    /// real roots of its square polynomial system, found numerically ([`rigid`]). Written
    /// `rigid-ternary` in `results.json` (`socs[].module`, an extension field whose values
    /// the contract does not enumerate, so a new name is an addition).
    RigidTernary,
    /// Slider on a ground guide pinned to a link of known motion, three positions: the
    /// guide's direction chosen, the pin the slider point along it.
    SliderChosenGuide,
    /// Slider on a ground guide pinned to a link of known motion, four or five positions:
    /// the pin is the link's unique slider point.
    SliderPoint,
    /// The inverted slider-crank, three positions: a link pinned to the ground at a new
    /// pivot guides a block fixed on a link of known motion; the guide's direction chosen,
    /// the pivot the link's guide pivot along it (`catalogue::guide_pivots`).
    GuidePivotChosenGuide,
    /// The inverted slider-crank, four or five positions: the pivot is the link's unique
    /// guide pivot.
    GuidePivot,
    /// A linear actuator's rod, four or five positions: from a link of known motion through
    /// a chosen pin to the actuator's pin on its track, the strokes found
    /// (`catalogue::actuators`).
    ActuatorRod,
}

/// Every module, in the order [`choose`] tries them: the specialised ones first, the
/// linear system last.
pub static MODULES: &[&dyn PrecisionModule] = &[
    &DyadKnownEnds,
    &DyadChosenPivot,
    &Circumcentre,
    &TriadChosenPivot,
    &Dyad4ChosenRotation,
    &Burmester5,
    &Dyad4ChosenCoupler,
    &Burmester5ChosenCoupler,
    &Linear,
    &RigidTernary,
    &SliderChosenGuide,
    &SliderPoint,
    &GuidePivotChosenGuide,
    &GuidePivot,
    &ActuatorRod,
];

impl Module {
    /// The module's implementation in [`MODULES`].
    pub fn implementation(self) -> &'static dyn PrecisionModule {
        *MODULES
            .iter()
            .find(|m| m.id() == self)
            .expect("every module is registered")
    }

    /// Stable lower-case name, for tables and JSON.
    pub fn name(self) -> &'static str {
        self.implementation().name()
    }

    /// The module of a name.
    pub fn from_name(name: &str) -> Option<Self> {
        MODULES.iter().map(|m| m.id()).find(|m| m.name() == name)
    }
}

impl fmt::Display for Module {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Written by its [`Module::name`] (the results contract's `socs[].module`).
impl Serialize for Module {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

impl<'de> Deserialize<'de> for Module {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = String::deserialize(d)?;
        Module::from_name(&text)
            .ok_or_else(|| serde::de::Error::custom(format!("unknown module: {text:?}")))
    }
}

/// The shape of a SOC as far as module selection is concerned: what is known.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SocShape {
    /// Number of precision positions n.
    pub positions: usize,
    /// Number of links (segments) m.
    pub links: usize,
    /// Whether both end positions are known (the closure equation is available).
    pub closure: bool,
    /// Whether one end is a new ground pivot (position unknown, displacement zero).
    pub ends_at_new_pivot: bool,
    /// Per link: is its rotation unknown?
    pub unknown_rotation: Vec<bool>,
    /// Whether the B end is a prismatic joint of a block on a guide of known motion (the
    /// ground, or a link whose rotation and one node are known; its position and motion
    /// unknown: it slides).
    pub ends_at_slider: bool,
    /// Whether the middle node of a dyad is a prismatic joint and its B end the new ground
    /// pivot of the guide link (the inverted slider-crank: the A-side link carries the
    /// block, the B-side link the guide).
    pub pivot_slides: bool,
    /// Whether the B end is a linear actuator's pin whose strokes are solved, not chosen
    /// (four and five positions, `crate::actuator`): its position at the reference is the
    /// actuator's prescribed location, its motion a slide along the actuator's track.
    pub ends_at_actuator: bool,
}

impl SocShape {
    /// Indices of the links with unknown rotations.
    pub fn unknown(&self) -> Vec<usize> {
        (0..self.links)
            .filter(|&k| self.unknown_rotation[k])
            .collect()
    }

    /// Only the pivot-side (B) link of a dyad turns unknown: the pivot dyads turn it about
    /// the new pivot and move with the known A-side link.
    pub fn pivot_side_only(&self) -> bool {
        self.unknown_rotation == [false, true]
    }
}

/// The complex equations of a SOC of this shape: n − 1 displacement equations and the
/// closure when both ends are known.
pub fn equations(shape: &SocShape) -> usize {
    (shape.positions - 1) + usize::from(shape.closure)
}

/// How a module applies to a SOC: what is chosen and how many solutions it gives.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModuleChoice {
    /// The module.
    pub module: Module,
    /// Indices (within the SOC's links) of links whose rotations become GA variables.
    pub chosen_rotations: Vec<usize>,
    /// Whether the new ground pivot's coordinates become GA variables.
    pub chosen_pivot: bool,
    /// Whether the coordinates of the SOC's middle node at the reference position become GA
    /// variables (`actuator-rod`).
    pub chosen_pin: bool,
    /// Solution branches, tabulated in advance (trivial roots included).
    pub multiplicity: usize,
    /// Branches that can give a mechanism: the multiplicity less the trivial root, which
    /// never does (β = α makes the dyad's two links one rigid body).
    pub usable: usize,
}

/// What a module's variables are for one SOC.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Chosen {
    /// Links (by position in the SOC) whose rotations are design variables.
    pub rotations: Vec<usize>,
    /// Whether the new pivot's coordinates are design variables.
    pub pivot: bool,
    /// Whether the coordinates at the reference position of the SOC's middle node (a
    /// moving pin) are design variables.
    pub pin: bool,
}

/// What solving a SOC makes known.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MadeKnown {
    /// Position and motion of every node of the SOC.
    pub nodes: bool,
    /// Rotation of every link of the SOC.
    pub rotations: bool,
}

/// Why an individual has no solution.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SolveError {
    /// A module reported no (usable) solution.
    #[error("SOC {soc}: {error}")]
    Module {
        /// SOC index in solving order.
        soc: usize,
        /// The module's report.
        error: ModuleError,
    },
    /// The chosen branch does not exist for these values (e.g. the second root of a dyad
    /// whose other root is the trivial one).
    #[error("SOC {soc}: branch {branch} asked for, {available} available")]
    MissingBranch {
        /// SOC index.
        soc: usize,
        /// Branch asked for.
        branch: usize,
        /// Branches found.
        available: usize,
    },
    /// A computed coordinate is not finite.
    #[error("SOC {soc}: non-finite result")]
    NotFinite {
        /// SOC index.
        soc: usize,
    },
    /// Two different joints coincide at every precision position: their links overlap
    /// (e.g. the same Burmester dyad chosen twice), so this is no mechanism of the topology.
    #[error("joints {0} and {1} coincide at every position")]
    CoincidentJoints(String, String),
}

/// A SOC ready for its module: the known motion of its ends and links, and the values
/// chosen for its variables.
#[derive(Clone, Debug)]
pub struct SocInput<'a> {
    /// SOC index in solving order (for errors).
    pub soc: usize,
    /// Positions of A at every precision position.
    pub a: &'a [Complex],
    /// Positions of B at every precision position, when known (a chosen pivot included).
    pub b: Option<&'a [Complex]>,
    /// Displacements of A from position 0, positions 1 … n − 1.
    pub delta_a: Vec<Complex>,
    /// δ_B − δ_A, positions 1 … n − 1 (the right-hand side of the loop equations).
    pub rhs: Vec<Complex>,
    /// Per link, its rotations at positions 1 … n − 1 when known or chosen (see
    /// [`PrecisionModule::chosen_rotations_are_rotations`]).
    pub rotations: Vec<Option<Vec<f64>>>,
    /// Per link, the values of its chosen rotation variables, if it has any.
    pub chosen: Vec<Option<Vec<f64>>>,
    /// The solution branch asked for.
    pub branch: usize,
    /// Numerical thresholds.
    pub tol: &'a Tolerance,
    /// For a part of a rigid link ([`RigidTernary`]): its anchors; `None` for other SOCs.
    pub rigid: Option<RigidInput>,
    /// For a SOC ending at a slider on a moving guide: the guide's motion (one of its nodes
    /// and its rotations); `None` on the ground and for other SOCs.
    pub guide: Option<linksyn_kinematics::Motion>,
    /// The chosen position at the reference of the SOC's middle node, when its module
    /// chooses it ([`Chosen::pin`]).
    pub pin: Option<Complex>,
    /// For the SOC ending at a linear actuator's pin whose strokes are solved
    /// ([`SocShape::ends_at_actuator`]): the track, through the pin's reference position.
    pub track: Option<Track>,
}

/// A straight ground track: the line `origin + s · direction`, `direction` a unit vector.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Track {
    /// The point of stroke 0 (a linear actuator's pin at the reference position).
    pub origin: Complex,
    /// The unit direction, along which strokes count positive.
    pub direction: Complex,
}

impl SocInput<'_> {
    /// Number of precision positions.
    pub fn positions(&self) -> usize {
        self.a.len()
    }

    /// The error of a module's report.
    pub fn module_error(&self, error: ModuleError) -> SolveError {
        SolveError::Module {
            soc: self.soc,
            error,
        }
    }

    /// The branch asked for among a module's solutions.
    pub fn pick(&self, found: Vec<Dyad>) -> Result<Dyad, SolveError> {
        let available = found.len();
        found
            .into_iter()
            .nth(self.branch)
            .ok_or(SolveError::MissingBranch {
                soc: self.soc,
                branch: self.branch,
                available,
            })
    }

    /// Only branch 0 exists (a module with one solution).
    pub fn single_branch(&self) -> Result<(), SolveError> {
        if self.branch == 0 {
            Ok(())
        } else {
            Err(SolveError::MissingBranch {
                soc: self.soc,
                branch: self.branch,
                available: 1,
            })
        }
    }
}

/// A solved SOC.
#[derive(Clone, Debug, PartialEq)]
pub struct SocSolution {
    /// Link vectors Z_k from A towards B at the reference position.
    pub links: Vec<Complex>,
    /// Rotations of every link of the SOC, positions 1 … n − 1.
    pub rotations: Vec<Vec<f64>>,
    /// The new pivot B, when the module found it.
    pub pivot: Option<Complex>,
}

/// A precision-position module: which SOCs it solves and how.
pub trait PrecisionModule: Sync {
    /// Its name.
    fn id(&self) -> Module;

    /// Stable lower-case name, for tables and JSON.
    fn name(&self) -> &'static str;

    /// Whether it solves a SOC of this shape: the positions, links, ends and rotations it
    /// needs known.
    fn solves(&self, shape: &SocShape) -> bool;

    /// Its design variables for a SOC of this shape (one it [`solves`](Self::solves)).
    fn chooses(&self, shape: &SocShape) -> Chosen;

    /// Solution branches, tabulated in advance (trivial roots included).
    fn multiplicity(&self) -> usize;

    /// Of which trivial roots that never give a mechanism.
    fn trivial_roots(&self) -> usize {
        0
    }

    /// Whether the chosen rotation variables are the links' rotations at every position
    /// (the default) rather than a parameter of the module.
    fn chosen_rotations_are_rotations(&self) -> bool {
        true
    }

    /// The same for the chosen variables of SOC link `link` (a module may choose the
    /// rotations of one link and a parameter of another).
    fn chosen_are_rotations_of(&self, link: usize) -> bool {
        let _ = link;
        self.chosen_rotations_are_rotations()
    }

    /// The complex equations it solves for a SOC of this shape.
    fn equations(&self, shape: &SocShape) -> usize {
        equations(shape)
    }

    /// Whether it takes SOCs with a slider (ending at a grounded one, or through one to its
    /// guide's new pivot), and only those.
    fn slides(&self) -> bool {
        false
    }

    /// Whether it takes SOCs ending at a linear actuator's pin whose strokes are solved
    /// ([`SocShape::ends_at_actuator`]), and only those.
    fn ends_at_actuator(&self) -> bool {
        false
    }

    /// What solving a SOC makes known: every node and link rotation of it.
    fn makes_known(&self) -> MadeKnown {
        MadeKnown {
            nodes: true,
            rotations: true,
        }
    }

    /// Solves one SOC.
    fn solve(&self, input: &SocInput<'_>) -> Result<SocSolution, SolveError>;
}

/// The module for a SOC shape, or `None` when no available module solves it: the first
/// of [`MODULES`] that does.
pub fn choose(shape: &SocShape) -> Option<ModuleChoice> {
    let module = MODULES
        .iter()
        .filter(|m| m.slides() == (shape.ends_at_slider || shape.pivot_slides))
        .filter(|m| m.ends_at_actuator() == shape.ends_at_actuator)
        .find(|m| m.solves(shape))?;
    let chosen = module.chooses(shape);
    let multiplicity = module.multiplicity();
    Some(ModuleChoice {
        module: module.id(),
        chosen_rotations: chosen.rotations,
        chosen_pivot: chosen.pivot,
        chosen_pin: chosen.pin,
        multiplicity,
        usable: multiplicity - module.trivial_roots(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_module_is_registered_once_under_its_own_name() {
        let mut names: Vec<&str> = MODULES.iter().map(|m| m.name()).collect();
        for m in MODULES {
            assert_eq!(Module::from_name(m.name()), Some(m.id()));
            assert_eq!(m.id().implementation().name(), m.name());
        }
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), MODULES.len(), "names are unique");
    }

    #[test]
    fn the_linear_system_is_square() {
        // Three positions: two displacement equations, three with the closure; the link
        // vectors must match them.
        let shape = |links: usize, closure: bool| SocShape {
            positions: 3,
            links,
            closure,
            ends_at_new_pivot: false,
            unknown_rotation: vec![false; links],
            ends_at_slider: false,
            pivot_slides: false,
            ends_at_actuator: false,
        };
        assert!(Linear.solves(&shape(2, false)));
        assert!(Linear.solves(&shape(3, true)));
        assert!(!Linear.solves(&shape(3, false)));
        assert_eq!(Linear.equations(&shape(3, true)), 3);
    }
}
