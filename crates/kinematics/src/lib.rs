//! # linksyn-kinematics
//!
//! Precision-position modules for single open chains (SOCs) in complex numbers, after
//! Pucheta & Cardona, *Topological and dimensional synthesis of planar linkages for multiple
//! kinematic tasks*, §4.2 (Eq. 11), and the standard form of Erdman & Sandor.
//!
//! Positions are numbered `j = 0..n-1`; position 0 is the reference and every rotation and
//! displacement is measured from it, so rotation/displacement arrays have `n − 1` entries,
//! entry `j − 1` belonging to position `j`. A SOC of links `Z_1..Z_k` from node A to node B
//! satisfies `Σ_k Z_k (e^{iθ_k^j} − 1) = δ_B^j − δ_A^j` (`j = 1..n-1`), plus the closure
//! `Σ_k Z_k = B_0 − A_0` when both end positions are known.
//!
//! * [`solve_soc`] — all rotations known: the linear system, any number of links (square).
//! * [`dyad3_chosen`], [`dyad3_pivot`], [`dyad3_circle_point`], [`dyad4`], [`dyad5`] — dyads.
//! * [`slider3`], [`slider_point`], [`guide_pivot3`], [`guide_pivot`] — a prismatic joint:
//!   the slider point (positions collinear in the guide) and the guide pivot (its inverse).
//! * [`triad3`] — triad, three positions, both ends known, one link's rotations chosen.
//! * [`function_generation3`], [`path_with_timing3`] — the same modules with other columns
//!   known.
//!
//! Nonlinear modules return an [`Outcome`] with every real solution and the rejected
//! (trivial) roots; failures are typed [`ModuleError`]s, never NaN. Thresholds follow
//! [`Tolerance`].
//!
//! [`position`] is the other half: position analysis of a whole linkage (closed forms for
//! a crank followed by RRR dyads, Newton continuation otherwise), the motion through the
//! precision positions, branch, order and dead-point defects, and transmission angles.

mod compat;
pub mod complex;
pub mod dyad;
pub mod error;
mod finite;
mod linalg;
pub mod linear;
pub mod position;
pub mod rigid;
pub mod slider;
pub mod tasks;
pub mod track;
pub mod triad;

pub use complex::{Complex, cis, cis_m1, wrap};
pub use dyad::{Dyad, Motion, dyad3_chosen, dyad3_circle_point, dyad3_pivot, dyad4, dyad5};
pub use error::{ModuleError, Outcome, RejectedRoot, Rejection, Tolerance};
pub use linear::{soc_residual, solve_soc};
pub use slider::{
    Slider, guide_pivot, guide_pivot3, inverse_motion, relative_motion, slider_circle3,
    slider_point, slider3,
};
pub use tasks::{FunctionGenerator, function_generation3, path_with_timing3};
pub use track::{TrackRod, rod_on_track};
pub use triad::{Triad, triad3};
