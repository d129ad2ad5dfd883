//! Single open chains (SOCs) and the precision-position module that solves each one.
//!
//! A SOC runs from a known node A through unknown nodes to a known node B, one link per
//! segment. With n precision positions its loop equations are
//!
//! ```text
//! Σ_k Z_k (e^{iθ_k^j} − 1) = δ_B^j − δ_A^j,   j = 1 … n − 1,      (+ Σ_k Z_k = B_0 − A_0)
//! ```
//!
//! the closure in brackets being available when both end positions are known. Counting
//! complex equations E = (n − 1) + closure against link vectors m and unknown rotation
//! sets u decides which module applies; the catalogue ([`choose_module`]) is:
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
//!
//! The dyads with a new pivot choose the pivot (as the paper does: "the coordinates of a
//! new pivot" are variables of the flap-tab) rather than the rotations, because a pivot has
//! natural bounds (the allowed space) and the same number of variables. A SOC matching no
//! row is not solvable by the available modules.

use std::fmt;

/// The module that solves a SOC (see the module docs for the catalogue).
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
}

impl Module {
    /// Stable lower-case name, for tables and JSON.
    pub fn name(self) -> &'static str {
        match self {
            Module::Linear => "linear",
            Module::DyadKnownEnds => "dyad-known-ends",
            Module::DyadChosenPivot => "dyad-chosen-pivot",
            Module::Circumcentre => "circumcentre",
            Module::TriadChosenPivot => "triad-chosen-pivot",
            Module::Dyad4ChosenRotation => "dyad4-chosen-rotation",
            Module::Burmester5 => "burmester5",
        }
    }
}

impl fmt::Display for Module {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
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
    /// Solution branches, tabulated in advance (trivial roots included).
    pub multiplicity: usize,
    /// Branches that can give a mechanism: the multiplicity less the trivial root, which
    /// never does (β = α makes the dyad's two links one rigid body).
    pub usable: usize,
}

/// The shape of a SOC as far as module selection is concerned.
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
}

impl SocShape {
    /// Real equations and real unknowns of the SOC's loop equations: two per complex
    /// equation ((n − 1) displacement equations, plus the closure), against two per link
    /// vector, n − 1 per unknown rotation set and two for a new pivot's coordinates.
    pub fn balance(&self) -> (usize, usize) {
        let np = self.positions - 1;
        let equations = 2 * (np + usize::from(self.closure));
        let rotations = self.unknown_rotation.iter().filter(|&&u| u).count();
        let unknowns = 2 * self.links + np * rotations + 2 * usize::from(self.ends_at_new_pivot);
        (equations, unknowns)
    }
}

/// The longest chain any module of the catalogue takes at `n` positions: `Linear` takes
/// n − 1 + closure links, the triad three, the others fewer. The order search does not
/// grow chains beyond it.
pub fn max_chain_links(n: usize) -> usize {
    n.max(3)
}

/// The module for a SOC shape, or `None` when no available module solves it. Rows are tried
/// in the order of the table in the module docs, after the specialised ones.
pub fn choose_module(s: &SocShape) -> Option<ModuleChoice> {
    let n = s.positions;
    let m = s.links;
    let unknown: Vec<usize> = (0..m).filter(|&k| s.unknown_rotation[k]).collect();
    let u = unknown.len();
    // The pivot dyads turn the pivot-side link (unknown) about the new pivot and move with
    // the A-side link (known).
    let pivot_side_only = s.unknown_rotation == [false, true];
    let choice = |module, chosen_rotations: Vec<usize>, chosen_pivot, multiplicity| {
        let trivial = usize::from(matches!(
            module,
            Module::DyadKnownEnds | Module::DyadChosenPivot
        ));
        Some(ModuleChoice {
            module,
            chosen_rotations,
            chosen_pivot,
            multiplicity,
            usable: multiplicity - trivial,
        })
    };
    if n == 3 {
        if m == 2 && s.closure && u >= 1 {
            // Circle intersection in the first unknown rotation set (the A side, where the
            // decomposition puts it); the other, if unknown too, is chosen.
            return choice(Module::DyadKnownEnds, unknown[1..].to_vec(), false, 2);
        }
        if m == 2 && s.ends_at_new_pivot && pivot_side_only {
            return choice(Module::DyadChosenPivot, Vec::new(), true, 2);
        }
        if m == 1 && s.ends_at_new_pivot && u == 1 {
            return choice(Module::Circumcentre, Vec::new(), false, 1);
        }
        if m == 3 && s.ends_at_new_pivot {
            return choice(Module::TriadChosenPivot, unknown, true, 1);
        }
    }
    if n == 4 && m == 2 && s.ends_at_new_pivot && pivot_side_only {
        return choice(Module::Dyad4ChosenRotation, unknown, false, 2);
    }
    if n == 5 && m == 2 && s.ends_at_new_pivot && pivot_side_only {
        return choice(Module::Burmester5, Vec::new(), false, 4);
    }
    if m == (n - 1) + usize::from(s.closure) {
        return choice(Module::Linear, unknown, false, 1);
    }
    None
}

/// A SOC of a decomposition, in solving order.
#[derive(Clone, Debug, PartialEq)]
pub struct Soc {
    /// Link ids, one per segment, from A to B.
    pub links: Vec<u32>,
    /// Node indices (into the node model) from A to B: `links.len() + 1` of them.
    pub nodes: Vec<usize>,
    /// Node names from A to B.
    pub node_names: Vec<String>,
    /// Shape used for module selection.
    pub shape: SocShape,
    /// The module and what it chooses.
    pub choice: ModuleChoice,
    /// Prescribed motion data this SOC takes as known: n − 1 displacements per end with a
    /// prescribed trajectory, n − 1 rotations per link with prescribed rotations.
    pub motion_constraints: usize,
}

impl Soc {
    /// The precision positions (1-based) at which each chosen rotation is a variable: all
    /// but the reference, or only the first for the four-position dyad.
    pub fn chosen_positions(&self) -> Vec<usize> {
        if self.choice.module == Module::Dyad4ChosenRotation {
            vec![1]
        } else {
            (1..self.shape.positions).collect()
        }
    }

    /// Number of design variables this SOC adds (see [`crate::decomposition::variables_of`]).
    pub fn variable_count(&self) -> usize {
        2 * usize::from(self.choice.chosen_pivot)
            + self.choice.chosen_rotations.len() * self.chosen_positions().len()
    }

    /// "single", "dyad", "triad", or "chain-m".
    pub fn kind(&self) -> String {
        match self.links.len() {
            1 => "single".into(),
            2 => "dyad".into(),
            3 => "triad".into(),
            m => format!("chain-{m}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shape(n: usize, m: usize, closure: bool, pivot: bool, unknown: &[bool]) -> SocShape {
        SocShape {
            positions: n,
            links: m,
            closure,
            ends_at_new_pivot: pivot,
            unknown_rotation: unknown.to_vec(),
        }
    }

    #[test]
    fn the_flap_tab_socs_of_the_paper() {
        // E4 → J3_2 → N2: actuator unknown, tab known, both ends known.
        let c = choose_module(&shape(3, 2, true, false, &[true, false])).unwrap();
        assert_eq!((c.module, c.multiplicity), (Module::DyadKnownEnds, 2));
        // N1 → J1_5 → P5: new pivot.
        let c = choose_module(&shape(3, 2, false, true, &[false, true])).unwrap();
        assert_eq!((c.module, c.chosen_pivot), (Module::DyadChosenPivot, true));
        // N2 → J2_7 → J1_7 → N1: one unknown rotation chosen, linear with closure.
        let c = choose_module(&shape(3, 3, true, false, &[false, true, false])).unwrap();
        assert_eq!(
            (c.module, c.chosen_rotations.clone(), c.multiplicity),
            (Module::Linear, vec![1], 1)
        );
    }

    #[test]
    fn equation_counts_reject_overdetermined_chains() {
        // A closed dyad at four positions is over-determined.
        assert!(choose_module(&shape(4, 2, true, false, &[true, false])).is_none());
        // A closed four-link chain at three positions is under-determined beyond the table.
        assert!(choose_module(&shape(3, 4, true, false, &[true, true, true, true])).is_none());
        // A single link between two known nodes is no SOC for any module.
        assert!(choose_module(&shape(3, 1, true, false, &[true])).is_none());
        // Open triad at four positions: linear.
        assert_eq!(
            choose_module(&shape(4, 3, false, true, &[false, true, true]))
                .unwrap()
                .module,
            Module::Linear
        );
        assert_eq!(
            choose_module(&shape(5, 2, false, true, &[false, true]))
                .unwrap()
                .multiplicity,
            4
        );
    }
}
