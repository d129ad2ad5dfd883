//! Motion through precision positions: continuation of the input from the reference through
//! the synthesized positions in order, defects (branch/circuit, order, dead points), and
//! transmission angles along the motion.
//!
//! ## Defects
//!
//! * [`Defect::Order`]: the input does not travel monotonically through the positions. The
//!   direction of travel is the sign of the first target angle; target angles are taken as
//!   given (not wrapped), so a crank passing a full turn is written with angles beyond `2π`.
//!   Positions out of order are still visited (the input reverses) and checked.
//! * [`Defect::DeadPoint`]: the continuation stopped at a singular configuration (see
//!   [`super::solver`]) — the input cannot be driven further in that direction. Also reported
//!   with `at_input = 0` when the reference itself is singular; the continuation cannot start
//!   from an exactly singular reference (Newton needs a regular Jacobian), in either
//!   direction.
//! * [`Defect::Branch`]: position `j` cannot be reached from the reference by continuous
//!   motion on the same assembly mode: either a dead point lies between position `i` (the last
//!   one reached in the synthesized configuration) and `j` ([`BranchReason::DeadPoint`]), or
//!   the configuration reached at the input angle of `j` differs from the synthesized one
//!   ([`BranchReason::ModeChange`], only when the target carries expected node positions).
//!   Because the continuation never crosses a turning point (`det J` keeps its sign) nor
//!   changes a dyad's assembly sign, reaching the synthesized configuration at the right
//!   input proves it lies on the reference's branch.
//! * [`Defect::NotAssembled`]: the expected node positions of a target are not a rigid
//!   placement of the bodies (a distance between two nodes of a body differs from the
//!   reference by more than the matching tolerance).
//! * [`Defect::Stalled`]: the continuation could not advance at a regular configuration
//!   (a solver failure, not a property of the linkage; reported for completeness).
//!
//! ## Transmission angles
//!
//! For every revolute joint `n` between two moving bodies `b1`, `b2`, other than the input
//! joint, and every pair of other joints `j1` of `b1` and `j2` of `b2` (nodes carried by two
//! or more bodies; points carried by one body are not joints), the transmission angle is the
//! angle at `n` between the lines `n → j1` and `n → j2` (the paper's Fig. 8: for a four-bar,
//! at the coupler–rocker joint `B`, the angle between `B → A` and `B → O4`). Its unsigned
//! value `μ ∈ [0, π]` is the classical transmission angle (best at 90°); the signed value
//! `arg((j2 − n)/(j1 − n)) ∈ (−π, π]` changes sign only when the two lines become collinear.
//! A binary link has one other joint; a ternary or higher link has several, and *every pair*
//! is reported (no loop structure is assumed here, so "the adjacent joint in the loop" is not
//! chosen for the caller; filter [`MotionReport::transmission`] by `through` if needed).

use super::model::{Configuration, Linkage};
use super::solver::{PositionSolver, SolverOptions, StopKind};
use crate::complex::{Complex, is_finite};
use crate::error::ModuleError;

/// A precision position to reach: the input angle (radians, from the reference) and,
/// optionally, the expected positions of some nodes `(node, position)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Target {
    /// Input angle at this position.
    pub input: f64,
    /// Expected node positions (empty: only the input angle is prescribed).
    pub expected: Vec<(usize, Complex)>,
}

impl Target {
    /// A target with its input angle only.
    pub fn angle(input: f64) -> Self {
        Self {
            input,
            expected: Vec::new(),
        }
    }
}

/// Options of [`simulate`].
#[derive(Debug, Clone, PartialEq)]
pub struct SimOptions {
    /// Largest input increment between samples (default 1° = π/180). Each interval between
    /// consecutive positions is cut into `ceil(|Δθ| / step)` equal steps, so precision
    /// positions are samples.
    pub step: f64,
    /// Nodes whose positions are recorded at every sample (trajectories).
    pub trace: Vec<usize>,
    /// A configuration matches the expected one when every expected node is within
    /// `match_tol · L` (default `1e-6`).
    pub match_tol: f64,
    /// Position-solver options.
    pub solver: SolverOptions,
}

impl Default for SimOptions {
    fn default() -> Self {
        Self {
            step: 1f64.to_radians(),
            trace: Vec::new(),
            match_tol: 1e-6,
            solver: SolverOptions::default(),
        }
    }
}

/// Why a position is not reached on the reference's branch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BranchReason {
    /// A dead point at this input lies before the position.
    DeadPoint {
        /// Input angle of the dead point (radians).
        at_input: f64,
    },
    /// The input angle was reached, in a configuration other than the synthesized one.
    ModeChange {
        /// Largest distance between an expected node and where it is.
        error: f64,
    },
}

/// A defect of the motion through the precision positions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Defect {
    /// Position `between.1` is not reached from `between.0` on the same branch.
    Branch {
        /// (last position reached as synthesized, the position not reached).
        between: (usize, usize),
        /// Why.
        reason: BranchReason,
    },
    /// The motion stopped at a dead point (singular Jacobian).
    DeadPoint {
        /// Input angle of the dead point.
        at_input: f64,
        /// `σ_min/σ_max` of the scaled Jacobian there.
        conditioning: f64,
    },
    /// The input does not travel monotonically from `between.0` to `between.1`.
    Order {
        /// Consecutive positions travelled against the direction of motion.
        between: (usize, usize),
    },
    /// The expected node positions of `position` are not a placement of the rigid bodies.
    NotAssembled {
        /// Precision position.
        position: usize,
        /// Largest distance error between two nodes of one body.
        error: f64,
    },
    /// The continuation stopped at a regular configuration.
    Stalled {
        /// Input angle where it stopped.
        at_input: f64,
    },
}

/// A transmission angle: at `node`, between `bodies.0` (line to `through.0`) and `bodies.1`
/// (line to `through.1`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TransmissionJoint {
    /// The joint.
    pub node: usize,
    /// The two moving bodies it joins.
    pub bodies: (usize, usize),
    /// The other joint of each body defining its line.
    pub through: (usize, usize),
    /// One of the two bodies is an input body (driven by the actuator, e.g. the crank): the
    /// angle is reported but left out of [`MotionReport::min_transmission`], since the input
    /// link's motion is imposed and its collinearity with the next link is no dead point
    /// (it is one only when the linkage is driven from the other side).
    pub on_input: bool,
}

impl TransmissionJoint {
    /// Signed angle `arg((P[through.1] − P[node]) / (P[through.0] − P[node]))` in `(−π, π]`
    /// (0 when a line is degenerate).
    pub fn signed_angle(&self, positions: &[Complex]) -> f64 {
        let o = positions[self.node];
        let u = positions[self.through.0] - o;
        let v = positions[self.through.1] - o;
        if u.norm() == 0.0 || v.norm() == 0.0 || !is_finite(u) || !is_finite(v) {
            return 0.0;
        }
        (v / u).arg()
    }
}

/// Every transmission angle of a linkage (see the module documentation).
pub fn transmission_joints(linkage: &Linkage) -> Vec<TransmissionJoint> {
    let nb = linkage.node_bodies();
    let is_joint = |n: usize| nb[n].len() >= 2;
    let mut out = Vec::new();
    for (n, bodies) in nb.iter().enumerate() {
        let inp = linkage.input;
        for (i, &b1) in bodies.iter().enumerate() {
            for &b2 in &bodies[i + 1..] {
                if b1 == linkage.ground || b2 == linkage.ground {
                    continue;
                }
                if n == inp.node
                    && ((b1, b2) == (inp.body_a, inp.body_b)
                        || (b2, b1) == (inp.body_a, inp.body_b))
                {
                    continue;
                }
                let others = |b: usize| -> Vec<usize> {
                    linkage.bodies[b]
                        .nodes
                        .iter()
                        .copied()
                        .filter(|&m| m != n && is_joint(m))
                        .collect()
                };
                for &j1 in &others(b1) {
                    for &j2 in &others(b2) {
                        out.push(TransmissionJoint {
                            node: n,
                            bodies: (b1, b2),
                            through: (j1, j2),
                            on_input: [b1, b2].iter().any(|&b| b == inp.body_a || b == inp.body_b),
                        });
                    }
                }
            }
        }
    }
    out
}

/// One sample of the motion.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// Input angle.
    pub input: f64,
    /// The precision position this sample is, if any.
    pub position: Option<usize>,
    /// Positions of [`SimOptions::trace`] nodes, in that order.
    pub nodes: Vec<Complex>,
    /// Signed transmission angles, one per [`MotionReport::transmission`] entry (radians).
    pub transmission: Vec<f64>,
    /// `σ_min/σ_max` of the scaled Jacobian.
    pub conditioning: f64,
}

/// Range of one transmission angle over the samples (unsigned values `μ ∈ [0, π]`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TransmissionSummary {
    /// Which angle.
    pub joint: TransmissionJoint,
    /// Smallest `μ` and the sample where it occurs.
    pub min: f64,
    /// Index into [`MotionReport::samples`].
    pub min_at: usize,
    /// Largest `μ` and the sample where it occurs.
    pub max: f64,
    /// Index into [`MotionReport::samples`].
    pub max_at: usize,
    /// Smallest deviation quality `min(μ, π − μ)` (0 = collinear, π/2 = perfect), and where.
    pub worst: f64,
    /// Index into [`MotionReport::samples`].
    pub worst_at: usize,
    /// `true` when the signed angle changes sign along the motion.
    pub sign_change: bool,
}

/// The outcome at one precision position.
#[derive(Debug, Clone, PartialEq)]
pub struct PositionReport {
    /// Input angle of the position.
    pub input: f64,
    /// The continuation reached the input angle.
    pub reached: bool,
    /// The configuration reached matches the expected node positions (`None` when none were
    /// given or the position was not reached).
    pub matches: Option<bool>,
    /// Largest distance between an expected node and where it is (when compared).
    pub error: Option<f64>,
    /// Index of the sample, when reached.
    pub sample: Option<usize>,
    /// The configuration reached.
    pub configuration: Option<Configuration>,
    /// All node positions of the configuration reached.
    pub nodes: Option<Vec<Complex>>,
    /// Signed transmission angles of the *expected* configuration (one per transmission
    /// joint; `None` where the expected positions do not cover its three nodes). Position 0
    /// uses the reference.
    pub expected_transmission: Vec<Option<f64>>,
}

/// Everything [`simulate`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionReport {
    /// Direction of travel of the input (+1 or −1).
    pub direction: f64,
    /// The solver used.
    pub method: super::solver::Method,
    /// One entry per precision position (0 = the reference).
    pub positions: Vec<PositionReport>,
    /// Defects found, in the order they occur.
    pub defects: Vec<Defect>,
    /// Every sample, in order of motion.
    pub samples: Vec<Sample>,
    /// The transmission angles and their ranges over the samples.
    pub transmission: Vec<TransmissionSummary>,
    /// The smallest `worst` over the transmission angles not `on_input`: (index into
    /// `transmission`, value). `None` when there is none.
    pub min_transmission: Option<(usize, f64)>,
}

impl MotionReport {
    /// `true` when no defect was found.
    pub fn defect_free(&self) -> bool {
        self.defects.is_empty()
    }
}

/// Drives the linkage from the reference (position 0, input 0) through `targets`
/// (positions `1..n-1`) in order and reports what happens (see the module documentation).
///
/// Errors only for invalid input (linkage, reference, non-finite targets, non-positive
/// step, trace nodes out of range); every property of the motion is in the report.
pub fn simulate(
    linkage: &Linkage,
    reference: &[Complex],
    targets: &[Target],
    options: &SimOptions,
) -> Result<MotionReport, ModuleError> {
    let solver = PositionSolver::new(linkage, reference, options.solver)?;
    if !(options.step.is_finite() && options.step > 0.0) {
        return Err(ModuleError::InvalidInput("step must be positive".into()));
    }
    if options.trace.iter().any(|&n| n >= linkage.nodes) {
        return Err(ModuleError::InvalidInput("trace node out of range".into()));
    }
    for t in targets {
        if !t.input.is_finite()
            || t.expected
                .iter()
                .any(|&(n, z)| n >= linkage.nodes || !is_finite(z))
        {
            return Err(ModuleError::InvalidInput(
                "target angle or expected node invalid".into(),
            ));
        }
    }
    let scale = solver.scale();
    let tol = options.match_tol * scale;
    let joints = transmission_joints(linkage);
    let mut defects = Vec::new();

    // Expected configurations: rigidity and their transmission angles.
    let mut expected_tr: Vec<Vec<Option<f64>>> = Vec::with_capacity(targets.len() + 1);
    expected_tr.push(
        joints
            .iter()
            .map(|j| Some(j.signed_angle(reference)))
            .collect(),
    );
    for (k, t) in targets.iter().enumerate() {
        let pos = k + 1;
        // Ground nodes are where the reference has them.
        let lookup = |n: usize| {
            t.expected
                .iter()
                .find(|e| e.0 == n)
                .map(|e| e.1)
                .or_else(|| {
                    linkage.bodies[linkage.ground]
                        .nodes
                        .contains(&n)
                        .then(|| reference[n])
                })
        };
        let mut err: f64 = 0.0;
        for body in &linkage.bodies {
            for (i, &a) in body.nodes.iter().enumerate() {
                for &b in &body.nodes[i + 1..] {
                    if let (Some(pa), Some(pb)) = (lookup(a), lookup(b)) {
                        let d0 = (reference[a] - reference[b]).norm();
                        err = err.max(((pa - pb).norm() - d0).abs());
                    }
                }
            }
        }
        if err > tol {
            defects.push(Defect::NotAssembled {
                position: pos,
                error: err,
            });
        }
        expected_tr.push(
            joints
                .iter()
                .map(|j| {
                    let (a, b, c) = (lookup(j.node)?, lookup(j.through.0)?, lookup(j.through.1)?);
                    let (u, v) = (b - a, c - a);
                    (u.norm() > 0.0 && v.norm() > 0.0).then(|| (v / u).arg())
                })
                .collect(),
        );
    }

    // Order.
    let angles: Vec<f64> = std::iter::once(0.0)
        .chain(targets.iter().map(|t| t.input))
        .collect();
    let direction = match targets.first() {
        Some(t) if t.input < 0.0 => -1.0,
        _ => 1.0,
    };
    for j in 1..angles.len() {
        if direction * (angles[j] - angles[j - 1]) <= 0.0 {
            defects.push(Defect::Order {
                between: (j - 1, j),
            });
        }
    }

    // Motion.
    let mut samples = Vec::new();
    let mut positions: Vec<PositionReport> = angles
        .iter()
        .enumerate()
        .map(|(j, &input)| PositionReport {
            input,
            reached: false,
            matches: None,
            error: None,
            sample: None,
            configuration: None,
            nodes: None,
            expected_transmission: expected_tr[j].clone(),
        })
        .collect();
    let record = |cfg: &Configuration, position: Option<usize>, samples: &mut Vec<Sample>| {
        let p = solver.node_positions(cfg);
        samples.push(Sample {
            input: cfg.input,
            position,
            nodes: options.trace.iter().map(|&n| p[n]).collect(),
            transmission: joints.iter().map(|j| j.signed_angle(&p)).collect(),
            conditioning: solver.conditioning(cfg),
        });
        p
    };
    let mut cur = solver.reference_configuration();
    let p0 = record(&cur, Some(0), &mut samples);
    if samples[0].conditioning < options.solver.dead_point {
        defects.push(Defect::DeadPoint {
            at_input: 0.0,
            conditioning: samples[0].conditioning,
        });
    }
    positions[0].reached = true;
    positions[0].sample = Some(0);
    positions[0].configuration = Some(cur.clone());
    positions[0].nodes = Some(p0);
    let mut last_good = 0;
    'segments: for j in 1..angles.len() {
        let (a, b) = (angles[j - 1], angles[j]);
        // (The 1e-9 keeps an exact multiple of the step from gaining a sample by rounding.)
        let n = ((b - a).abs() / options.step - 1e-9).ceil().max(1.0) as usize;
        for k in 1..=n {
            let to = if k == n {
                b
            } else {
                a + (b - a) * k as f64 / n as f64
            };
            match solver.drive(&cur, to) {
                Ok(next) => {
                    cur = next;
                    let p = record(&cur, (k == n).then_some(j), &mut samples);
                    if k == n {
                        let pr = &mut positions[j];
                        pr.reached = true;
                        pr.sample = Some(samples.len() - 1);
                        pr.configuration = Some(cur.clone());
                        let expected = &targets[j - 1].expected;
                        if !expected.is_empty() {
                            let err = expected
                                .iter()
                                .fold(0.0, |m: f64, &(n, z)| m.max((p[n] - z).norm()));
                            pr.error = Some(err);
                            pr.matches = Some(err <= tol);
                            if err <= tol {
                                last_good = j;
                            } else {
                                defects.push(Defect::Branch {
                                    between: (last_good, j),
                                    reason: BranchReason::ModeChange { error: err },
                                });
                            }
                        } else {
                            last_good = j;
                        }
                        pr.nodes = Some(p);
                    }
                }
                Err(stop) => {
                    cur = stop.last;
                    record(&cur, None, &mut samples);
                    let at_input = cur.input;
                    match stop.kind {
                        StopKind::DeadPoint => {
                            // (Already reported when the reference itself is the dead point.)
                            if !(at_input == 0.0
                                && matches!(defects.first(), Some(Defect::DeadPoint { .. })))
                            {
                                defects.push(Defect::DeadPoint {
                                    at_input,
                                    conditioning: stop.conditioning,
                                });
                            }
                            defects.push(Defect::Branch {
                                between: (last_good, j),
                                reason: BranchReason::DeadPoint { at_input },
                            });
                        }
                        StopKind::Stalled => defects.push(Defect::Stalled { at_input }),
                    }
                    break 'segments;
                }
            }
        }
    }

    // Transmission summaries.
    let transmission: Vec<TransmissionSummary> = joints
        .iter()
        .enumerate()
        .map(|(i, &joint)| {
            let mut s = TransmissionSummary {
                joint,
                min: f64::INFINITY,
                min_at: 0,
                max: f64::NEG_INFINITY,
                max_at: 0,
                worst: f64::INFINITY,
                worst_at: 0,
                sign_change: false,
            };
            let first = samples.first().map_or(0.0, |x| x.transmission[i]);
            for (k, smp) in samples.iter().enumerate() {
                let t = smp.transmission[i];
                let mu = t.abs();
                if mu < s.min {
                    (s.min, s.min_at) = (mu, k);
                }
                if mu > s.max {
                    (s.max, s.max_at) = (mu, k);
                }
                let w = mu.min(std::f64::consts::PI - mu);
                if w < s.worst {
                    (s.worst, s.worst_at) = (w, k);
                }
                if t != 0.0 && first != 0.0 && t.signum() != first.signum() {
                    s.sign_change = true;
                }
            }
            s
        })
        .collect();
    let min_transmission = transmission
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.joint.on_input)
        .map(|(i, s)| (i, s.worst))
        .min_by(|a, b| a.1.total_cmp(&b.1));
    Ok(MotionReport {
        direction,
        method: solver.method(),
        positions,
        defects,
        samples,
        transmission,
        min_transmission,
    })
}
