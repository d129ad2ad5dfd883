//! Position analysis of planar linkages made of rigid bodies and revolute joints: the
//! position solver (closed-form RRR dyads or Newton–Raphson, with continuation), motion
//! through precision positions, defects (branch/circuit, order, dead points) and
//! transmission angles.
//!
//! * [`model`]: [`Linkage`], [`BodyDef`], [`InputJoint`], [`CoupledInput`], [`Pose`],
//!   [`Configuration`]. A linkage is generic: bodies are sets of nodes, a node on two or more
//!   bodies is a revolute joint; no topology types are needed. A linkage with several inputs
//!   drives its further ones on schedules of the first's angle ([`CoupledInput`]).
//!   Body-local coordinates are the reference node positions, so a pose is the rigid
//!   displacement of a body from the reference.
//! * [`solver`]: [`PositionSolver`] — `solve_at`, `drive` (continuation), dead points.
//! * [`transmission`]: the one transmission angle — which joints are watched, through which
//!   joints, folded to `[0, π/2]`, and q_T's admissible interval.
//! * [`motion`]: [`simulate`] → [`MotionReport`] with [`Defect`]s and transmission angles.
//! * [`slider`](mod@slider): a pin on a guide line (the RRP dyad's closed form) and the
//!   transmission angle at a slider; not yet used by the solver (revolute linkages only).
//! * [`sweep`](mod@sweep): [`sweep()`] → [`SweepReport`], the coarse check with early exit.
//!
//! Angles are radians; the input angle is the rotation of the input joint from the reference.
//! Nothing here returns NaN: failures are typed ([`StepFailure`], [`DriveStop`], [`Defect`])
//! and invalid input is a [`crate::ModuleError`].

mod dense;
pub mod model;
pub mod motion;
pub mod slider;
pub mod solver;
pub mod sweep;
pub mod transmission;

pub use model::{BodyDef, Configuration, CoupledInput, InputJoint, Linkage, Pose, SliderJoint};
pub use motion::{
    BranchReason, Defect, MotionReport, PositionReport, Sample, SimOptions, Target,
    TransmissionSummary, simulate,
};
pub use slider::{guide_direction, in_body_frame, pin_on_guide, slider_transmission};
pub use solver::{DriveStop, Method, PositionSolver, SolverOptions, StepFailure, StopKind};
pub use sweep::{SweepOptions, SweepReport, sweep};
pub use transmission::{
    GuideNormal, GuideTurn, TransmissionJoint, TransmissionRange, fold, loops, outside_interval,
    signed_angle, transmission_joints,
};
