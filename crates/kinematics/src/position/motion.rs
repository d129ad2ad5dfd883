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
//!   (a solver failure, not a property of the linkage; reported for completeness), or,
//!   in the coarse sweep, which does not classify its stops, could not advance at all.
//!
//! ## Transmission angles
//!
//! The watched angles and their definition are those of [`super::transmission`]: at every
//! joint between two moving links, once per loop, the angle between the lines to the joints
//! carrying the loop's force on each link. [`MotionReport::transmission`] has the range of
//! each over the samples, [`MotionReport::min_transmission`] the smallest folded angle of
//! those not on the input link.
//!
//! ## Coarse and fine
//!
//! [`simulate`] records every sample (fine, for reports and trajectories); [`super::sweep()`]
//! walks the same way with a coarser step and stops at the first defect (for a search that
//! checks many candidates). Both share one walk, so they find the same defects.

use super::model::{Configuration, Linkage};
use super::solver::{PositionSolver, SolverOptions, StopKind};
use super::transmission::{TransmissionJoint, TransmissionRange, loops, transmission_joints};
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
    /// The loops whose transmission angles are watched (links in order around each, see
    /// [`super::transmission::transmission_joints`]); `None`: the minimum cycle basis of
    /// [`super::transmission::loops`].
    pub loops: Option<Vec<Vec<usize>>>,
    /// Record `σ_min/σ_max` of the scaled Jacobian at every sample (default `true`). The
    /// reference's is always computed (it decides a dead point there) and every stop is
    /// classified by its own; a caller that reads neither per sample, as the synthesis's
    /// motion analysis, turns this off: the singular values cost a dozen Newton steps each.
    pub sample_conditioning: bool,
}

impl Default for SimOptions {
    fn default() -> Self {
        Self {
            step: 1f64.to_radians(),
            trace: Vec::new(),
            match_tol: 1e-6,
            solver: SolverOptions::default(),
            loops: None,
            sample_conditioning: true,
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
    /// The expected configurations of the two positions lie on opposite sides of a
    /// singularity: `det J` has opposite signs there, and the continuation never changes
    /// it (found by [`super::sweep()`] without driving).
    Fold,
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
    /// The continuation stopped at a regular configuration (or, in the coarse sweep, at a
    /// configuration not classified).
    Stalled {
        /// Input angle where it stopped.
        at_input: f64,
    },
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
    /// `σ_min/σ_max` of the scaled Jacobian (`None` at a sample other than the reference
    /// when [`SimOptions::sample_conditioning`] is off).
    pub conditioning: Option<f64>,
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
    /// The range on the reference's side (q_T's view of the same samples).
    pub range: TransmissionRange,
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

    /// q_T along this motion: the sum, over the angles not on the input link, of the
    /// largest distance outside the admissible interval of δ (see
    /// [`TransmissionRange::outside`]).
    pub fn transmission_outside(&self, delta: f64) -> f64 {
        self.transmission
            .iter()
            .filter(|t| !t.joint.on_input)
            .map(|t| t.range.outside(delta))
            .sum()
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
    check_request(linkage, targets, options.step)?;
    if options.trace.iter().any(|&n| n >= linkage.nodes) {
        return Err(ModuleError::InvalidInput("trace node out of range".into()));
    }
    let tol = options.match_tol * solver.scale();
    let joints = watched(linkage, options.loops.as_deref());
    let mut defects = Vec::new();
    let expected_tr = expected_transmissions(&solver, targets, &joints, tol, &mut defects);
    let (direction, angles) = input_angles(targets, &mut defects);

    let mut samples: Vec<Sample> = Vec::new();
    let reference_defects = defects.len();
    let mut record = |cfg: &Configuration, position: Option<usize>| -> Vec<Complex> {
        let p = solver.node_positions(cfg);
        samples.push(Sample {
            input: cfg.input,
            position,
            nodes: options.trace.iter().map(|&n| p[n]).collect(),
            transmission: joints.iter().map(|j| j.signed_angle(&p)).collect(),
            conditioning: (options.sample_conditioning || samples.is_empty())
                .then(|| solver.conditioning(cfg)),
        });
        p
    };
    record(&solver.reference_configuration(), Some(0));
    let walked = walk(
        &solver,
        targets,
        &angles,
        options.step,
        tol,
        false,
        &mut |cfg, position| record(cfg, position),
    );
    let c0 = samples[0]
        .conditioning
        .expect("the reference's conditioning is always recorded");
    if c0 < options.solver.dead_point {
        defects.push(Defect::DeadPoint {
            at_input: 0.0,
            conditioning: c0,
        });
    }
    let reference_is_dead = defects.len() > reference_defects;
    for d in walked.defects {
        // (Already reported when the reference itself is the dead point.)
        let repeated =
            reference_is_dead && matches!(d, Defect::DeadPoint { at_input, .. } if at_input == 0.0);
        if !repeated {
            defects.push(d);
        }
    }
    let positions = position_reports(&angles, expected_tr, walked.reached, &samples);
    let transmission = summaries(&joints, &samples);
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

/// The watched transmission angles: of the given loops, or of the minimum cycle basis.
pub(crate) fn watched(linkage: &Linkage, given: Option<&[Vec<usize>]>) -> Vec<TransmissionJoint> {
    match given {
        Some(l) => transmission_joints(linkage, l),
        None => transmission_joints(linkage, &loops(linkage)),
    }
}

/// Invalid requests: a non-positive step, non-finite targets, expected nodes out of range.
pub(crate) fn check_request(
    linkage: &Linkage,
    targets: &[Target],
    step: f64,
) -> Result<(), ModuleError> {
    if !(step.is_finite() && step > 0.0) {
        return Err(ModuleError::InvalidInput("step must be positive".into()));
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
    Ok(())
}

/// Checks that every target's expected nodes are a rigid placement of the bodies (a
/// [`Defect::NotAssembled`] otherwise) and returns the signed transmission angles of every
/// expected configuration (position 0: the reference).
fn expected_transmissions(
    solver: &PositionSolver,
    targets: &[Target],
    joints: &[TransmissionJoint],
    tol: f64,
    defects: &mut Vec<Defect>,
) -> Vec<Vec<Option<f64>>> {
    let linkage = solver.linkage();
    let reference = solver.reference();
    let mut out: Vec<Vec<Option<f64>>> = Vec::with_capacity(targets.len() + 1);
    out.push(
        joints
            .iter()
            .map(|j| Some(j.signed_angle(reference)))
            .collect(),
    );
    for (k, t) in targets.iter().enumerate() {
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
                position: k + 1,
                error: err,
            });
        }
        out.push(
            joints
                .iter()
                .map(|j| {
                    let (a, b, c) = j.lines(lookup)?;
                    let (u, v) = (b - a, c - a);
                    (u.norm() > 0.0 && v.norm() > 0.0).then(|| (v / u).arg())
                })
                .collect(),
        );
    }
    out
}

/// The input angle of every position (0 first) and the direction of travel (the sign of
/// the first target); a [`Defect::Order`] for every step against it.
pub(crate) fn input_angles(targets: &[Target], defects: &mut Vec<Defect>) -> (f64, Vec<f64>) {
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
    (direction, angles)
}

/// A precision position reached by [`walk`].
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Reached {
    /// The configuration at the position's input angle.
    pub configuration: Configuration,
    /// All node positions there.
    pub nodes: Vec<Complex>,
    /// Largest distance between an expected node and where it is (when expected nodes were
    /// given).
    pub error: Option<f64>,
    /// Whether that error is within the matching tolerance (`None` without expected nodes).
    pub matches: Option<bool>,
}

/// What [`walk`] found.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Walked {
    /// Dead points, branch defects and stalls, in the order met.
    pub defects: Vec<Defect>,
    /// Per position (0 = the reference), the configuration reached, if reached.
    pub reached: Vec<Option<Reached>>,
    /// Fraction of the whole input travel covered before the walk stopped or met its first
    /// branch defect (1 when it reached the last position on the reference's branch).
    pub progress: f64,
}

/// Drives the input from the reference through `angles[1..]` in steps of at most `step`,
/// calling `record(configuration, position)` at every sample after the reference (which
/// returns the node positions), matching each position's expected nodes within `tol`.
/// Stops at a dead point or stall; with `first_only` also at the first branch defect.
pub(crate) fn walk(
    solver: &PositionSolver,
    targets: &[Target],
    angles: &[f64],
    step: f64,
    tol: f64,
    first_only: bool,
    record: &mut dyn FnMut(&Configuration, Option<usize>) -> Vec<Complex>,
) -> Walked {
    let total: f64 = angles.windows(2).map(|w| (w[1] - w[0]).abs()).sum();
    let mut travelled = 0.0;
    let mut defects = Vec::new();
    let mut reached: Vec<Option<Reached>> = vec![None; angles.len()];
    let mut cur = solver.reference_configuration();
    reached[0] = Some(Reached {
        nodes: solver.node_positions(&cur),
        configuration: cur.clone(),
        error: None,
        matches: None,
    });
    let mut previous: Option<Configuration> = None;
    let mut sign = None;
    let mut last_good = 0;
    let mut progress = None;
    'segments: for j in 1..angles.len() {
        let (a, b) = (angles[j - 1], angles[j]);
        // (The 1e-9 keeps an exact multiple of the step from gaining a sample by rounding.)
        // With several inputs, the one that turns most sets the number of steps.
        let travel = solver.linkage().travel(a, b);
        let n = (travel / step - 1e-9).ceil().max(1.0) as usize;
        for k in 1..=n {
            let to = if k == n {
                b
            } else {
                a + (b - a) * k as f64 / n as f64
            };
            match solver.drive_from(&cur, previous.as_ref(), sign, to) {
                Ok((next, next_sign)) => {
                    sign = Some(next_sign);
                    travelled += (next.input - cur.input).abs();
                    previous = Some(std::mem::replace(&mut cur, next));
                    let p = record(&cur, (k == n).then_some(j));
                    if k < n {
                        continue;
                    }
                    let expected = &targets[j - 1].expected;
                    let error = (!expected.is_empty()).then(|| {
                        expected
                            .iter()
                            .fold(0.0, |m: f64, &(n, z)| m.max((p[n] - z).norm()))
                    });
                    match error {
                        Some(err) if err > tol => {
                            defects.push(Defect::Branch {
                                between: (last_good, j),
                                reason: BranchReason::ModeChange { error: err },
                            });
                            progress.get_or_insert(travelled / total.max(f64::MIN_POSITIVE));
                        }
                        _ => last_good = j,
                    }
                    reached[j] = Some(Reached {
                        configuration: cur.clone(),
                        nodes: p,
                        error,
                        matches: error.map(|e| e <= tol),
                    });
                    if first_only && !defects.is_empty() {
                        break 'segments;
                    }
                }
                Err(stop) => {
                    travelled += (stop.last.input - cur.input).abs();
                    cur = stop.last;
                    record(&cur, None);
                    let at_input = cur.input;
                    progress.get_or_insert(travelled / total.max(f64::MIN_POSITIVE));
                    match stop.kind {
                        StopKind::DeadPoint => {
                            defects.push(Defect::DeadPoint {
                                at_input,
                                conditioning: stop.conditioning,
                            });
                            defects.push(Defect::Branch {
                                between: (last_good, j),
                                reason: BranchReason::DeadPoint { at_input },
                            });
                        }
                        StopKind::Stalled | StopKind::Unclassified => {
                            defects.push(Defect::Stalled { at_input })
                        }
                    }
                    break 'segments;
                }
            }
        }
    }
    Walked {
        defects,
        reached,
        progress: progress.unwrap_or(1.0).min(1.0),
    }
}

/// The per-position reports from what the walk reached and the samples recorded.
fn position_reports(
    angles: &[f64],
    expected_tr: Vec<Vec<Option<f64>>>,
    reached: Vec<Option<Reached>>,
    samples: &[Sample],
) -> Vec<PositionReport> {
    angles
        .iter()
        .zip(expected_tr)
        .zip(reached)
        .enumerate()
        .map(|(j, ((&input, expected_transmission), r))| {
            let sample = samples.iter().rposition(|s| s.position == Some(j));
            let (reached, configuration, nodes, error, matches) = match r {
                Some(r) => (
                    true,
                    Some(r.configuration),
                    Some(r.nodes),
                    r.error,
                    r.matches,
                ),
                None => (false, None, None, None, None),
            };
            PositionReport {
                input,
                reached,
                matches,
                error,
                sample: sample.filter(|_| reached),
                configuration,
                nodes,
                expected_transmission,
            }
        })
        .collect()
}

/// The range of every transmission angle over the samples.
fn summaries(joints: &[TransmissionJoint], samples: &[Sample]) -> Vec<TransmissionSummary> {
    joints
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
                range: TransmissionRange::new(joint),
            };
            for (k, smp) in samples.iter().enumerate() {
                let t = smp.transmission[i];
                s.range.observe_angle(t, smp.input);
                let mu = t.abs();
                if mu < s.min {
                    (s.min, s.min_at) = (mu, k);
                }
                if mu > s.max {
                    (s.max, s.max_at) = (mu, k);
                }
                let w = super::transmission::fold(t);
                if w < s.worst {
                    (s.worst, s.worst_at) = (w, k);
                }
            }
            s.sign_change = s.range.sign_change;
            s
        })
        .collect()
}
