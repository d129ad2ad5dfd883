//! Single open chains (SOCs) and the precision-position module that solves each one.
//!
//! A SOC runs from a known node A through unknown nodes to a known node B, one link per
//! segment. With n precision positions its loop equations are
//!
//! ```text
//! Σ_k Z_k (e^{iθ_k^j} − 1) = δ_B^j − δ_A^j,   j = 1 … n − 1,      (+ Σ_k Z_k = B_0 − A_0)
//! ```
//!
//! the closure in brackets being available when both end positions are known. Which
//! module solves a SOC is the catalogue's decision ([`crate::catalogue`], where the table
//! of modules is); [`choose_module`] asks it.

use std::fmt;

use serde::{Deserialize, Deserializer, Serialize, Serializer};

pub use super::rigid::RigidPart;
pub use crate::catalogue::{Module, ModuleChoice, SocShape};

/// The kind of a SOC by its number of links (the results contract's `socs[].type`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SocKind {
    /// One link.
    Single,
    /// Two links.
    Dyad,
    /// Three links.
    Triad,
    /// More links: `chain-m`.
    Chain(usize),
}

impl SocKind {
    /// The kind of a SOC of `links` links.
    pub fn of(links: usize) -> Self {
        match links {
            1 => SocKind::Single,
            2 => SocKind::Dyad,
            3 => SocKind::Triad,
            m => SocKind::Chain(m),
        }
    }
}

impl fmt::Display for SocKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SocKind::Single => f.pad("single"),
            SocKind::Dyad => f.pad("dyad"),
            SocKind::Triad => f.pad("triad"),
            SocKind::Chain(m) => f.pad(&format!("chain-{m}")),
        }
    }
}

impl Serialize for SocKind {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

impl<'de> Deserialize<'de> for SocKind {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = String::deserialize(d)?;
        let kind = match text.as_str() {
            "single" => Some(SocKind::Single),
            "dyad" => Some(SocKind::Dyad),
            "triad" => Some(SocKind::Triad),
            t => t
                .strip_prefix("chain-")
                .and_then(|m| m.parse().ok())
                .filter(|&m: &usize| m > 3)
                .map(SocKind::Chain),
        };
        kind.ok_or_else(|| serde::de::Error::custom(format!("unknown SOC type: {text:?}")))
    }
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

/// The module for a SOC shape, or `None` when no available module solves it (the first
/// of [`crate::catalogue::MODULES`] that does).
pub fn choose_module(s: &SocShape) -> Option<ModuleChoice> {
    crate::catalogue::choose(s)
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
    /// For one of the two SOCs of a rigid link solved numerically: the link, its nodes
    /// and their anchors ([`super::rigid`]); `None` for a SOC solved by its shape's module.
    pub rigid: Option<RigidPart>,
}

impl Soc {
    /// The precision positions at which the chosen rotation of SOC link `k` is a variable:
    /// only the first for the pivot link of the four-position dyads (β1) and for the
    /// three-position slider (one value: the guide's direction), all but the reference
    /// otherwise.
    pub fn chosen_positions_of(&self, k: usize) -> Vec<usize> {
        let pivot_link = k + 1 == self.links.len();
        match self.choice.module {
            Module::Dyad4ChosenRotation
            | Module::SliderChosenGuide
            | Module::GuidePivotChosenGuide => vec![1],
            Module::Dyad4ChosenCoupler if pivot_link => vec![1],
            _ => (1..self.shape.positions).collect(),
        }
    }

    /// Number of design variables this SOC adds (see [`crate::decomposition::variables_of`]).
    pub fn variable_count(&self) -> usize {
        2 * usize::from(self.choice.chosen_pivot)
            + 2 * usize::from(self.choice.chosen_pin)
            + self
                .choice
                .chosen_rotations
                .iter()
                .map(|&k| self.chosen_positions_of(k).len())
                .sum::<usize>()
    }

    /// Single, dyad, triad or longer chain, by its number of links.
    pub fn kind(&self) -> SocKind {
        SocKind::of(self.links.len())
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
            ends_at_slider: false,
            pivot_slides: false,
            ends_at_actuator: false,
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
