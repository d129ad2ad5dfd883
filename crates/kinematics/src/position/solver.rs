//! The position solver: poses of every body for a given input angle, by closed-form RRR
//! dyads when the linkage is a crank followed by a sequence of dyads, by Newton–Raphson
//! otherwise, with continuation, step halving and dead-point detection.
//!
//! ## Formulation
//!
//! Unknowns: for every moving body `b` the position `c_b` of its reference centroid `c̄_b`
//! and its rotation `φ_b`; a node with reference position `r` sits at
//! `c_b + e^{iφ_b}(r − c̄_b)`. Equations: for every node carried by bodies `b_0 < b_1 < …`,
//! `P_{b_0}(node) − P_{b_i}(node) = 0` (two real equations per revolute joint), and the input
//! equation `φ_{b} − φ_{a} − θ = 0`. For a 1-DOF linkage (`3(B − 1) = 2J + 1`) the system is
//! square. A linkage with several inputs adds one equation per further input,
//! `φ_{b_k} − φ_{a_k} − θ_k(θ) = 0` with `θ_k` its schedule ([`super::model::CoupledInput`]),
//! so the first input's angle `θ` remains the one parameter of the continuation and the
//! system stays square (`3(B − 1) = 2J + 1 + k`); such a linkage is solved by Newton. The rotation unknowns are scaled by the characteristic length `L` (the mean body
//! radius of the reference) so that every column of the Jacobian is dimensionless and its
//! singular values are comparable.
//!
//! Newton solves a linkage without sliders in its loop-closure form (module
//! `solver/tree.rs`): the joint equations along a spanning tree of the body graph are linear
//! in the positions and are eliminated exactly, leaving the loop closures in the rotations (7 unknowns instead of 21
//! for an eight-bar), with the same solutions and the same sign changes of `det J`. The
//! singular values of the dead-point test stay those of the full scaled Jacobian.
//!
//! ## Dead points
//!
//! A configuration is *singular* when `σ_min / σ_max` of the scaled Jacobian is below
//! [`SolverOptions::dead_point`] (default `1e-4`). The continuation ([`PositionSolver::drive`])
//! halves its step when Newton does not converge, when the dyad triangle does not close,
//! when the configuration jumps (a body turns more than `max_body_rotation` or a node moves
//! more than `max_node_move · L` in one step), or when the sign of `det J` changes (a turning
//! point of the input, i.e. the other assembly mode, was crossed). When the step falls below
//! `min_step` (default `1e-10` rad) the motion stops: at a dead point if the last configuration
//! is singular, otherwise it is reported as stalled. Near a simple turning point `σ_min`
//! grows like `√ε` with the distance `ε` to it, so a stop `1e-10` rad from a dead point
//! measures about `1e-5`, well below the threshold, while regular configurations of
//! reasonable linkages measure `1e-3 … 1`.

mod tree;

use super::dense::{Matrix, lu, singular_values};
use super::model::{Configuration, InputJoint, Linkage, Pose, SliderJoint};
use crate::complex::{Complex, cis, cross, wrap};
use crate::error::ModuleError;
use tree::TreeForm;

/// Below this residual (relative to `L`), when the last Newton step contracted the residual
/// at least [`CHORD_CONTRACTION`]-fold, Newton reuses the last factorisation (a chord
/// step): the iterate it was taken at is then so close to the solution that the chord step
/// converges as fast as a fresh one, at the cost of a solve instead of a factorisation.
pub const CHORD_RESIDUAL: f64 = 1e-6;
/// See [`CHORD_RESIDUAL`].
pub const CHORD_CONTRACTION: f64 = 1e-2;

/// Which solver computes a configuration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Closed form when the linkage is a crank followed by RRR dyads, Newton otherwise.
    #[default]
    Auto,
    /// Closed-form dyads only (an error at construction when not applicable).
    ClosedForm,
    /// Newton–Raphson on the whole system.
    Newton,
}

/// Thresholds of the position solver (lengths relative to the characteristic length `L`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverOptions {
    /// Which solver.
    pub method: Method,
    /// Newton converges when every residual is below `residual · L` (default `1e-12`).
    pub residual: f64,
    /// Newton iteration limit per step (default 50).
    pub max_iterations: usize,
    /// Relative smallest singular value `σ_min/σ_max` of the scaled Jacobian below which a
    /// configuration is singular, a dead point (default `1e-4`).
    pub dead_point: f64,
    /// Smallest input step of the continuation before it gives up (default `1e-10` rad).
    pub min_step: f64,
    /// Largest rotation of any body in one accepted step (default 0.35 rad, 20°).
    pub max_body_rotation: f64,
    /// Largest displacement of any node in one accepted step, relative to `L` (default 0.35).
    pub max_node_move: f64,
    /// Classify a stop of the continuation as a dead point or a stall (default `true`). The
    /// coarse sweep turns it off: it needs to know that the motion stops, and the singular
    /// values cost as much as a dozen Newton steps.
    pub classify_stops: bool,
    /// Quick Newton (default `false`): finish with chord steps (reuse the last
    /// factorisation once the residual is below [`CHORD_RESIDUAL`]` · L`, see there) and
    /// give up as soon as the residual stops decreasing after the second iteration (beyond
    /// a dead point there is no solution to converge to, and the continuation halves its
    /// step at once instead of spending the iteration limit). The coarse sweep turns it on:
    /// a residual just under the tolerance is all it needs, at about 40% fewer
    /// factorisations.
    pub quick_newton: bool,
}

impl Default for SolverOptions {
    fn default() -> Self {
        Self {
            method: Method::Auto,
            residual: 1e-12,
            max_iterations: 50,
            dead_point: 1e-4,
            min_step: 1e-10,
            max_body_rotation: 0.35,
            max_node_move: 0.35,
            classify_stops: true,
            quick_newton: false,
        }
    }
}

/// Why a single step failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepFailure {
    /// A dyad's triangle does not close (the input is beyond a dead point).
    NotAssemblable,
    /// Newton did not converge.
    NoConvergence,
    /// The Jacobian is singular (a pivot vanished).
    Singular,
    /// `det J` changed sign: the step crossed a turning point into the other assembly mode.
    FoldCrossed,
    /// The configuration changed more than the step allows.
    Jump,
}

/// How a continuation ended before its target.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopKind {
    /// The last configuration is singular: a dead point of the input.
    DeadPoint,
    /// The step vanished at a regular configuration (should not happen).
    Stalled,
    /// The step vanished; dead point or stall was not asked
    /// ([`SolverOptions::classify_stops`] off).
    Unclassified,
}

/// A continuation that could not reach its target.
#[derive(Debug, Clone, PartialEq)]
pub struct DriveStop {
    /// The last configuration reached.
    pub last: Configuration,
    /// Dead point or stall.
    pub kind: StopKind,
    /// `σ_min/σ_max` of the scaled Jacobian at `last` (0 when the stop is unclassified).
    pub conditioning: f64,
    /// The failure of the last attempted step.
    pub failure: StepFailure,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum PlanStep {
    /// `body` turns about `node` of `base`: `φ_body = φ_base + sign · θ`.
    Crank {
        body: usize,
        base: usize,
        node: usize,
        sign: f64,
    },
    /// Bodies `b1`, `b2` joined at `n`; `b1` carries `m1` (placed by known body `k1`), `b2`
    /// carries `m2` (placed by `k2`); `sign` = side of `n` from the line `m1 → m2`.
    Dyad {
        b1: usize,
        b2: usize,
        n: usize,
        m1: usize,
        k1: usize,
        m2: usize,
        k2: usize,
        sign: f64,
    },
}

/// Position solver of one linkage about one reference configuration.
#[derive(Debug, Clone)]
pub struct PositionSolver {
    linkage: Linkage,
    reference: Vec<Complex>,
    node_bodies: Vec<Vec<usize>>,
    /// Unknown block of each body (`None` for the ground).
    var: Vec<Option<usize>>,
    centroid: Vec<Complex>,
    scale: f64,
    /// (node, b0, bi): node on b0 and on bi coincide.
    eqs: Vec<(usize, usize, usize)>,
    plan: Option<Vec<PlanStep>>,
    /// The loop-closure form Newton and the fold guard use (revolute linkages; `None`: the
    /// full system).
    tree: Option<TreeForm>,
    method: Method,
    options: SolverOptions,
}

impl PositionSolver {
    /// Validates the linkage and the reference, builds the equations and, when the linkage is
    /// a crank followed by RRR dyads, the closed-form plan.
    pub fn new(
        linkage: &Linkage,
        reference: &[Complex],
        options: SolverOptions,
    ) -> Result<Self, ModuleError> {
        linkage.validate()?;
        linkage.validate_reference(reference)?;
        let node_bodies = linkage.node_bodies();
        let mut var = vec![None; linkage.bodies.len()];
        let mut k = 0;
        for (b, v) in var.iter_mut().enumerate() {
            if b != linkage.ground {
                *v = Some(k);
                k += 1;
            }
        }
        let centroid: Vec<Complex> = linkage
            .bodies
            .iter()
            .map(|b| b.nodes.iter().map(|&n| reference[n]).sum::<Complex>() / b.nodes.len() as f64)
            .collect();
        let radii: Vec<f64> = linkage
            .bodies
            .iter()
            .enumerate()
            .filter(|(b, _)| *b != linkage.ground)
            .map(|(b, body)| {
                body.nodes
                    .iter()
                    .map(|&n| (reference[n] - centroid[b]).norm())
                    .fold(0.0, f64::max)
            })
            .collect();
        let scale = radii.iter().sum::<f64>() / radii.len() as f64;
        let mut eqs = Vec::new();
        for (n, bodies) in node_bodies.iter().enumerate() {
            for &bi in &bodies[1..] {
                eqs.push((n, bodies[0], bi));
            }
        }
        let mut s = Self {
            linkage: linkage.clone(),
            reference: reference.to_vec(),
            node_bodies,
            var,
            centroid,
            scale,
            eqs,
            plan: None,
            tree: None,
            method: Method::Newton,
            options,
        };
        s.tree = TreeForm::build(&s);
        // The closed forms are for 1-DOF revolute linkages; with sliders or several inputs,
        // Newton.
        s.plan = if linkage.sliders.is_empty() && linkage.coupled.is_empty() {
            s.build_plan()
        } else {
            None
        };
        s.method = match (options.method, s.plan.is_some()) {
            (Method::Newton, _) | (Method::Auto, false) => Method::Newton,
            (_, true) => Method::ClosedForm,
            (Method::ClosedForm, false) => {
                return Err(ModuleError::InvalidInput(
                    "no closed form: the linkage is not a crank followed by RRR dyads".into(),
                ));
            }
        };
        Ok(s)
    }

    /// The linkage.
    pub fn linkage(&self) -> &Linkage {
        &self.linkage
    }

    /// The reference node positions.
    pub fn reference(&self) -> &[Complex] {
        &self.reference
    }

    /// The characteristic length `L` (mean body radius of the reference).
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// The solver in use ([`Method::ClosedForm`] or [`Method::Newton`]).
    pub fn method(&self) -> Method {
        self.method
    }

    /// `true` when the linkage is a crank followed by RRR dyads.
    pub fn has_closed_form(&self) -> bool {
        self.plan.is_some()
    }

    /// The solver's options.
    pub fn options(&self) -> &SolverOptions {
        &self.options
    }

    /// The reference configuration (input 0, identity poses).
    pub fn reference_configuration(&self) -> Configuration {
        Configuration {
            input: 0.0,
            poses: vec![Pose::IDENTITY; self.linkage.bodies.len()],
        }
    }

    /// Node positions of a configuration (each node placed by the first body carrying it).
    pub fn node_positions(&self, cfg: &Configuration) -> Vec<Complex> {
        let rot: Vec<Complex> = cfg.poses.iter().map(|p| cis(p.phi)).collect();
        (0..self.linkage.nodes)
            .map(|n| {
                let b = self.node_bodies[n][0];
                cfg.poses[b].translation() + rot[b] * self.reference[n]
            })
            .collect()
    }

    /// Largest constraint violation (joint separation, input error times `L`).
    pub fn residual(&self, cfg: &Configuration) -> f64 {
        let q = self.to_q(cfg);
        self.f(&q, cfg.input)
            .iter()
            .fold(0.0, |m: f64, x| m.max(x.abs()))
    }

    /// `σ_min/σ_max` of the scaled Jacobian at `cfg` (0 = singular, 1 = perfect).
    pub fn conditioning(&self, cfg: &Configuration) -> f64 {
        let sv = singular_values(&self.jac(&self.to_q(cfg)));
        match (sv.first(), sv.last()) {
            (Some(&a), Some(&b)) if a > 0.0 && a.is_finite() && b.is_finite() => b / a,
            _ => 0.0,
        }
    }

    /// Solves at input `input` starting from `from` (no step control): closed form or Newton.
    pub fn solve_at(&self, from: &Configuration, input: f64) -> Result<Configuration, StepFailure> {
        match self.method {
            Method::ClosedForm => self.closed_form(from, input),
            _ => self.newton(from, input),
        }
    }

    /// Continuation from `from` to input `to`: steps of at most `to − from.input`, halved on
    /// failure (see the module documentation), so the assembly mode of `from` is followed.
    pub fn drive(&self, from: &Configuration, to: f64) -> Result<Configuration, DriveStop> {
        self.drive_from(from, None, None, to).map(|(c, _)| c)
    }

    /// As [`Self::drive`], with the configuration reached before `from` (if any): Newton
    /// then starts each step from the secant extrapolation through the last two
    /// configurations rather than from the last one, which saves iterations (the guards
    /// against jumps and fold crossings are the same, so the branch followed is too); and
    /// with the sign of `det J` at `from` when the drive that reached it knows it (else it is
    /// computed). Returns the configuration reached with its sign of `det J`, to pass on.
    pub fn drive_from(
        &self,
        from: &Configuration,
        previous: Option<&Configuration>,
        from_sign: Option<f64>,
        to: f64,
    ) -> Result<(Configuration, f64), DriveStop> {
        let mut cur = from.clone();
        let mut cur_nodes = self.node_positions(&cur);
        let mut prev = previous.cloned();
        let mut cur_sign = from_sign.unwrap_or_else(|| self.det_sign(&cur));
        let mut h = to - cur.input;
        while cur.input != to {
            let remaining = to - cur.input;
            if h.abs() >= remaining.abs() {
                h = remaining;
            }
            let trial = if h == remaining { to } else { cur.input + h };
            let guess = prev.as_ref().and_then(|p| self.secant(p, &cur, trial));
            match self.guarded_step(&cur, &cur_nodes, cur_sign, trial, guess) {
                Ok((next, next_nodes, sign)) => {
                    prev = Some(std::mem::replace(&mut cur, next));
                    cur_nodes = next_nodes;
                    if sign != 0.0 {
                        cur_sign = sign;
                    }
                    h *= 2.0;
                }
                Err(failure) => {
                    h *= 0.5;
                    if h.abs() < self.options.min_step {
                        if !self.options.classify_stops {
                            return Err(DriveStop {
                                last: cur,
                                kind: StopKind::Unclassified,
                                conditioning: 0.0,
                                failure,
                            });
                        }
                        let conditioning = self.conditioning(&cur);
                        let kind = if conditioning < self.options.dead_point {
                            StopKind::DeadPoint
                        } else {
                            StopKind::Stalled
                        };
                        return Err(DriveStop {
                            last: cur,
                            kind,
                            conditioning,
                            failure,
                        });
                    }
                }
            }
        }
        Ok((cur, cur_sign))
    }

    /// The unknowns extrapolated linearly through `prev` and `cur` to input `to` (`None`
    /// when the two share their input).
    fn secant(&self, prev: &Configuration, cur: &Configuration, to: f64) -> Option<Vec<f64>> {
        let span = cur.input - prev.input;
        if span == 0.0 || !span.is_finite() {
            return None;
        }
        let t = (to - cur.input) / span;
        let (a, b) = (self.to_q(prev), self.to_q(cur));
        Some(b.iter().zip(&a).map(|(y, x)| y + t * (y - x)).collect())
    }

    /// One step of the continuation from `cur` (its node positions `cur_nodes`, its sign
    /// of `det J`) to `input`; the configuration reached with its node positions and sign.
    fn guarded_step(
        &self,
        cur: &Configuration,
        cur_nodes: &[Complex],
        cur_sign: f64,
        input: f64,
        guess: Option<Vec<f64>>,
    ) -> Result<(Configuration, Vec<Complex>, f64), StepFailure> {
        let (next, newton_sign) = match self.method {
            Method::ClosedForm => (self.closed_form(cur, input)?, 0.0),
            _ => self.newton_from(guess.unwrap_or_else(|| self.to_q(cur)), input)?,
        };
        if next
            .poses
            .iter()
            .zip(&cur.poses)
            .any(|(a, b)| (a.phi - b.phi).abs() > self.options.max_body_rotation)
        {
            return Err(StepFailure::Jump);
        }
        let pb = self.node_positions(&next);
        let moved = cur_nodes
            .iter()
            .zip(&pb)
            .fold(0.0, |m: f64, (a, b)| m.max((a - b).norm()));
        if moved > self.options.max_node_move * self.scale {
            return Err(StepFailure::Jump);
        }
        let sign = if newton_sign != 0.0 {
            newton_sign
        } else {
            self.det_sign(&next)
        };
        if sign != 0.0 && cur_sign != 0.0 && sign != cur_sign {
            return Err(StepFailure::FoldCrossed);
        }
        Ok((next, pb, sign))
    }

    /// The configuration that places every node at `positions` (one per node; each moving
    /// body's pose from its first two nodes at distinct reference positions, a slider's
    /// block without such a pair turning with its guide and a guide without one with its
    /// block), `None` when a body has no such pair.
    pub fn configuration_of(&self, positions: &[Complex], input: f64) -> Option<Configuration> {
        let bodies = self.linkage.bodies.len();
        let spans: Vec<Option<f64>> = (0..bodies)
            .map(|b| self.rotation_of(positions, b))
            .collect();
        let poses = (0..bodies)
            .map(|b| {
                if b == self.linkage.ground {
                    return Some(Pose::IDENTITY);
                }
                // A block whose nodes coincide turns with its guide; a guide with one node
                // (the inverted slider-crank's, pinned to the ground) with its block.
                let phi = spans[b]
                    .or_else(|| {
                        let s = self.linkage.sliders.iter().find(|s| s.block == b)?;
                        spans[s.guide]
                    })
                    .or_else(|| {
                        let s = self.linkage.sliders.iter().find(|s| s.guide == b)?;
                        spans[s.block]
                    })?;
                let n0 = self.linkage.bodies[b].nodes[0];
                let t = positions[n0] - cis(phi) * self.reference[n0];
                Some(Pose {
                    x: t.re,
                    y: t.im,
                    phi,
                })
            })
            .collect::<Option<Vec<Pose>>>()?;
        Some(Configuration { input, poses })
    }

    /// Body `b`'s rotation from its first two nodes at distinct reference positions (0 for
    /// the ground), `None` without such a pair.
    fn rotation_of(&self, positions: &[Complex], b: usize) -> Option<f64> {
        if b == self.linkage.ground {
            return Some(0.0);
        }
        let nodes = &self.linkage.bodies[b].nodes;
        let n0 = nodes[0];
        let n1 = *nodes
            .iter()
            .find(|&&n| (self.reference[n] - self.reference[n0]).norm() > 0.0)?;
        Some(((positions[n1] - positions[n0]) / (self.reference[n1] - self.reference[n0])).arg())
    }

    /// The sign of `det J` at a configuration (0 when a pivot vanishes): the continuation
    /// keeps it, so configurations with opposite signs are on different branches.
    pub fn det_sign_at(&self, cfg: &Configuration) -> f64 {
        self.det_sign(cfg)
    }

    fn det_sign(&self, cfg: &Configuration) -> f64 {
        let q = self.to_q(cfg);
        match &self.tree {
            Some(tree) => {
                let placed = self.tree_unknowns(tree, &self.tree_rotations(&q));
                lu(self.tree_jacobian(tree, &placed)).det_sign
            }
            None => lu(self.jac(&q)).det_sign,
        }
    }

    // ----- internal state -----

    fn nvar(&self) -> usize {
        3 * (self.linkage.bodies.len() - 1)
    }

    fn to_q(&self, cfg: &Configuration) -> Vec<f64> {
        let mut q = vec![0.0; self.nvar()];
        for (b, v) in self.var.iter().enumerate() {
            if let Some(j) = v {
                let p = cfg.poses[b];
                let c = p.apply(self.centroid[b]);
                q[3 * j] = c.re;
                q[3 * j + 1] = c.im;
                q[3 * j + 2] = p.phi;
            }
        }
        q
    }

    fn config_of(&self, q: &[f64], input: f64) -> Configuration {
        let poses = self
            .var
            .iter()
            .enumerate()
            .map(|(b, v)| match v {
                None => Pose::IDENTITY,
                Some(j) => {
                    let phi = q[3 * j + 2];
                    let t = Complex::new(q[3 * j], q[3 * j + 1]) - cis(phi) * self.centroid[b];
                    Pose {
                        x: t.re,
                        y: t.im,
                        phi,
                    }
                }
            })
            .collect();
        Configuration { input, poses }
    }

    /// `e^{iφ_b}` of every body (1 for the ground): each is used by every equation of the
    /// body, so it is computed once per evaluation.
    fn rotations(&self, q: &[f64]) -> Vec<Complex> {
        self.var
            .iter()
            .map(|v| v.map_or(Complex::new(1.0, 0.0), |j| cis(q[3 * j + 2])))
            .collect()
    }

    fn point(&self, q: &[f64], rot: &[Complex], b: usize, n: usize) -> Complex {
        match self.var[b] {
            None => self.reference[n],
            Some(j) => {
                Complex::new(q[3 * j], q[3 * j + 1])
                    + rot[b] * (self.reference[n] - self.centroid[b])
            }
        }
    }

    fn phi(&self, q: &[f64], b: usize) -> f64 {
        self.var[b].map_or(0.0, |j| q[3 * j + 2])
    }

    fn f(&self, q: &[f64], input: f64) -> Vec<f64> {
        self.f_turned(q, &self.rotations(q), input)
    }

    /// [`Self::f`] with the bodies' `e^{iφ}` already computed (`rot`, of `q`).
    fn f_turned(&self, q: &[f64], rot: &[Complex], input: f64) -> Vec<f64> {
        let mut out = Vec::with_capacity(self.nvar());
        for &(n, b0, bi) in &self.eqs {
            let d = self.point(q, rot, b0, n) - self.point(q, rot, bi, n);
            out.push(d.re);
            out.push(d.im);
        }
        for s in &self.linkage.sliders {
            let (w, d) = self.slide(q, rot, s);
            out.push(cross(w, d));
            out.push(self.scale * (self.phi(q, s.block) - self.phi(q, s.guide)));
        }
        self.push_input_rows(q, rot, input, &mut out);
        out
    }

    /// Appends the input rows to `out`: the first input's (its stroke or its angle), then the
    /// further inputs' schedules.
    fn push_input_rows(&self, q: &[f64], rot: &[Complex], input: f64, out: &mut Vec<f64>) {
        let inp = self.linkage.input;
        out.push(match self.linkage.input_slider() {
            Some(s) => {
                let (w, d) = self.slide(q, rot, s);
                (w.conj() * d).re - input
            }
            None => self.scale * (self.phi(q, inp.body_b) - self.phi(q, inp.body_a) - input),
        });
        for c in &self.linkage.coupled {
            let j = c.joint;
            let turned = self.phi(q, j.body_b) - self.phi(q, j.body_a);
            out.push(self.scale * (turned - c.angle_at(input)));
        }
    }

    /// The row of the (first) input's equation: after the joints' and the sliders' rows,
    /// before the coupled inputs' ones.
    fn input_row(&self) -> usize {
        2 * self.eqs.len() + 2 * self.linkage.sliders.len()
    }

    /// A slider's guide direction `w` (unit) and the node's offset `d` from the guide's
    /// point at the node's reference position: the node is on the guide when `d ∥ w`, and
    /// `w · d` is the stroke.
    fn slide(&self, q: &[f64], rot: &[Complex], s: &SliderJoint) -> (Complex, Complex) {
        let w = rot[s.guide] * s.direction / s.direction.norm();
        (
            w,
            self.point(q, rot, s.block, s.node) - self.point(q, rot, s.guide, s.node),
        )
    }

    /// `∂P/∂(Lφ)` of body `b`'s point at node `n` (zero for the ground).
    fn turn(&self, q: &[f64], b: usize, n: usize) -> Complex {
        match self.var[b] {
            None => Complex::new(0.0, 0.0),
            Some(j) => {
                Complex::new(0.0, 1.0) * cis(q[3 * j + 2]) * (self.reference[n] - self.centroid[b])
                    / self.scale
            }
        }
    }

    /// The Jacobian row of `g(w, d)` for a slider, `g` linear in `d` and in `w`: `lin(v)` is
    /// `g`'s derivative along a change `v` of `d`, `dw` its derivative as `w` turns.
    fn slider_row(
        &self,
        m: &mut Matrix,
        row: usize,
        q: &[f64],
        s: &SliderJoint,
        lin: impl Fn(Complex) -> f64,
        dw: f64,
    ) {
        let one = Complex::new(1.0, 0.0);
        let i = Complex::new(0.0, 1.0);
        for (b, sign) in [(s.block, 1.0), (s.guide, -1.0)] {
            if let Some(j) = self.var[b] {
                *m.at(row, 3 * j) += sign * lin(one);
                *m.at(row, 3 * j + 1) += sign * lin(i);
                *m.at(row, 3 * j + 2) += sign * lin(self.turn(q, b, s.node));
            }
        }
        if let Some(j) = self.var[s.guide] {
            *m.at(row, 3 * j + 2) += dw / self.scale;
        }
    }

    /// The sliders' rows (on the guide; the block keeps the guide's rotation) and, for a
    /// linear actuator, the input row.
    fn slider_rows(&self, m: &mut Matrix, q: &[f64], rot: &[Complex]) {
        let first = 2 * self.eqs.len();
        let i = Complex::new(0.0, 1.0);
        for (k, s) in self.linkage.sliders.iter().enumerate() {
            let (w, d) = self.slide(q, rot, s);
            let row = first + 2 * k;
            self.slider_row(m, row, q, s, |v| cross(w, v), cross(i * w, d));
            if let Some(j) = self.var[s.block] {
                *m.at(row + 1, 3 * j + 2) += 1.0;
            }
            if let Some(j) = self.var[s.guide] {
                *m.at(row + 1, 3 * j + 2) -= 1.0;
            }
        }
        if let Some(s) = self.linkage.input_slider() {
            let (w, d) = self.slide(q, rot, s);
            let last = self.input_row();
            self.slider_row(
                m,
                last,
                q,
                s,
                |v| (w.conj() * v).re,
                ((i * w).conj() * d).re,
            );
        }
    }

    /// The Jacobian entries of the revolute input rows, `(row, body's unknown block, ±1)`
    /// with rows counted from [`Self::input_row`]: the first input unless it is a linear
    /// actuator (row 0), then the further inputs; each row is `φ_b − φ_a`.
    fn input_entries(&self) -> impl Iterator<Item = (usize, usize, f64)> + '_ {
        let first = self.linkage.input_slider().is_none();
        first
            .then_some((0, self.linkage.input))
            .into_iter()
            .chain(
                self.linkage
                    .coupled
                    .iter()
                    .enumerate()
                    .map(|(k, c)| (1 + k, c.joint)),
            )
            .flat_map(move |(row, joint): (usize, InputJoint)| {
                [(joint.body_b, 1.0), (joint.body_a, -1.0)]
                    .into_iter()
                    .filter_map(move |(b, sign)| Some((row, self.var[b]?, sign)))
            })
    }

    /// Jacobian with respect to `(c_x, c_y, L φ)` of every moving body.
    fn jac(&self, q: &[f64]) -> Matrix {
        let nv = self.nvar();
        let mut m = Matrix::zeros(nv);
        let rot = self.rotations(q);
        for (row, &(n, b0, bi)) in self.eqs.iter().enumerate() {
            for (b, s) in [(b0, 1.0), (bi, -1.0)] {
                if let Some(j) = self.var[b] {
                    let d =
                        Complex::new(0.0, 1.0) * rot[b] * (self.reference[n] - self.centroid[b])
                            / self.scale;
                    *m.at(2 * row, 3 * j) += s;
                    *m.at(2 * row + 1, 3 * j + 1) += s;
                    *m.at(2 * row, 3 * j + 2) += s * d.re;
                    *m.at(2 * row + 1, 3 * j + 2) += s * d.im;
                }
            }
        }
        let last = self.input_row();
        for (row, j, sign) in self.input_entries() {
            *m.at(last + row, 3 * j + 2) += sign;
        }
        self.slider_rows(&mut m, q, &rot);
        m
    }

    fn newton(&self, from: &Configuration, input: f64) -> Result<Configuration, StepFailure> {
        self.newton_from(self.to_q(from), input).map(|(c, _)| c)
    }

    /// Newton from the unknowns `q`; with the configuration, the sign of `det J` of the last
    /// factorisation (taken at an iterate a residual of at most about [`CHORD_RESIDUAL`]` · L`
    /// from the solution when chord steps finished it, of the tolerance's order otherwise,
    /// so its sign is the solution's unless the Jacobian there is singular to that order),
    /// 0 when none was needed. See [`SolverOptions::quick_newton`]. A revolute linkage is
    /// solved in its loop-closure form (`tree`), in the rotations alone.
    fn newton_from(&self, q: Vec<f64>, input: f64) -> Result<(Configuration, f64), StepFailure> {
        match &self.tree {
            Some(tree) => {
                let mut phi = self.tree_rotations(&q);
                let (sign, placed) = self.newton_iterate(
                    &mut phi,
                    |phi| {
                        let placed = self.tree_unknowns(tree, phi);
                        (self.tree_residual(tree, &placed, input), placed)
                    },
                    |_, placed| self.tree_jacobian(tree, placed),
                    |phi, dx| {
                        phi.iter_mut()
                            .zip(dx)
                            .for_each(|(p, d)| *p += d / self.scale)
                    },
                )?;
                Ok((self.config_of(&placed.q, input), sign))
            }
            None => {
                let mut q = q;
                let (sign, ()) = self.newton_iterate(
                    &mut q,
                    |q| (self.f(q, input), ()),
                    |q, _| self.jac(q),
                    |q, dx| {
                        for (j, chunk) in q.chunks_mut(3).enumerate() {
                            chunk[0] += dx[3 * j];
                            chunk[1] += dx[3 * j + 1];
                            chunk[2] += dx[3 * j + 2] / self.scale;
                        }
                    },
                )?;
                Ok((self.config_of(&q, input), sign))
            }
        }
    }

    /// The Newton iteration on `x` for the equations `residual(x) = 0` (scaled so that a
    /// residual of `L` is a length `L`; with what it computed on the way, which the
    /// Jacobian `jacobian` reuses), and the update `apply(x, dx)`; returns the sign of
    /// `det J` as [`Self::newton_from`] describes, and what `residual` computed at the
    /// solution.
    fn newton_iterate<S>(
        &self,
        x: &mut [f64],
        residual: impl Fn(&[f64]) -> (Vec<f64>, S),
        jacobian: impl Fn(&[f64], &S) -> Matrix,
        apply: impl Fn(&mut [f64], &[f64]),
    ) -> Result<(f64, S), StepFailure> {
        let tol = self.options.residual * self.scale;
        let mut sign = 0.0;
        let mut factor = None;
        let mut last_fmax = f64::INFINITY;
        for iteration in 0..=self.options.max_iterations {
            let (f, state) = residual(x);
            let fmax = f.iter().fold(0.0, |m: f64, x| m.max(x.abs()));
            let stagnates = self.options.quick_newton && iteration >= 2 && fmax >= last_fmax;
            if !fmax.is_finite() || stagnates {
                return Err(StepFailure::NoConvergence);
            }
            if fmax <= tol {
                return Ok((sign, state));
            }
            let reuse = self.options.quick_newton
                && fmax <= CHORD_RESIDUAL * self.scale
                && fmax <= CHORD_CONTRACTION * last_fmax;
            last_fmax = fmax;
            if !reuse || factor.is_none() {
                let fresh = lu(jacobian(x, &state));
                sign = fresh.det_sign;
                factor = Some(fresh);
            }
            let mut rhs = f;
            rhs.iter_mut().for_each(|x| *x = -*x);
            let Some(mut dx) = factor.as_ref().and_then(|lu| lu.solve(&rhs, 1e-14)) else {
                return Err(StepFailure::Singular);
            };
            // Trust region: no update larger than L (lengths) or 1 rad (scaled rotations).
            let big = dx.iter().fold(0.0, |m: f64, x| m.max(x.abs())) / self.scale;
            if big > 1.0 {
                dx.iter_mut().for_each(|x| *x /= big);
            }
            apply(x, &dx);
        }
        Err(StepFailure::NoConvergence)
    }

    // ----- closed form -----

    fn build_plan(&self) -> Option<Vec<PlanStep>> {
        let l = &self.linkage;
        let nb = &self.node_bodies;
        let r = &self.reference;
        let mut known = vec![false; l.bodies.len()];
        known[l.ground] = true;
        let inp = l.input;
        let (body, base, sign) = if inp.body_a == l.ground {
            (inp.body_b, inp.body_a, 1.0)
        } else if inp.body_b == l.ground {
            (inp.body_a, inp.body_b, -1.0)
        } else {
            return None;
        };
        // The crank is held by the input joint only.
        let held = |b: usize, known: &[bool]| -> Vec<usize> {
            l.bodies[b]
                .nodes
                .iter()
                .copied()
                .filter(|&n| nb[n].iter().any(|&o| o != b && known[o]))
                .collect()
        };
        if held(body, &known) != vec![inp.node] {
            return None;
        }
        let mut plan = vec![PlanStep::Crank {
            body,
            base,
            node: inp.node,
            sign,
        }];
        known[body] = true;
        loop {
            if known.iter().all(|&k| k) {
                return Some(plan);
            }
            let mut found = None;
            'search: for b1 in 0..l.bodies.len() {
                if known[b1] {
                    continue;
                }
                for b2 in b1 + 1..l.bodies.len() {
                    if known[b2] {
                        continue;
                    }
                    let shared: Vec<usize> = l.bodies[b1]
                        .nodes
                        .iter()
                        .copied()
                        .filter(|n| l.bodies[b2].nodes.contains(n))
                        .collect();
                    if shared.len() != 1 || nb[shared[0]].len() != 2 {
                        continue;
                    }
                    let n = shared[0];
                    let (h1, h2) = (held(b1, &known), held(b2, &known));
                    if h1.len() != 1 || h2.len() != 1 {
                        continue;
                    }
                    let (m1, m2) = (h1[0], h2[0]);
                    let only_known = |m: usize, b: usize| nb[m].iter().all(|&o| o == b || known[o]);
                    if m1 == m2 || !only_known(m1, b1) || !only_known(m2, b2) {
                        continue;
                    }
                    let r1 = (r[n] - r[m1]).norm();
                    let r2 = (r[n] - r[m2]).norm();
                    let d = (r[m2] - r[m1]).norm();
                    let side = cross(r[m2] - r[m1], r[n] - r[m1]);
                    let size = r1.max(r2).max(d);
                    if r1 <= 1e-12 * size || r2 <= 1e-12 * size || side.abs() <= 1e-12 * size * size
                    {
                        continue;
                    }
                    let k1 = *nb[m1].iter().find(|&&o| known[o])?;
                    let k2 = *nb[m2].iter().find(|&&o| known[o])?;
                    found = Some(PlanStep::Dyad {
                        b1,
                        b2,
                        n,
                        m1,
                        k1,
                        m2,
                        k2,
                        sign: side.signum(),
                    });
                    break 'search;
                }
            }
            let step = found?;
            if let PlanStep::Dyad { b1, b2, .. } = step {
                known[b1] = true;
                known[b2] = true;
            }
            plan.push(step);
        }
    }

    fn closed_form(&self, from: &Configuration, input: f64) -> Result<Configuration, StepFailure> {
        let r = &self.reference;
        let plan = self.plan.as_ref().ok_or(StepFailure::NoConvergence)?;
        let mut poses = vec![Pose::IDENTITY; self.linkage.bodies.len()];
        // Rotation taking reference vector `u` to `v`, unwrapped near `prev`.
        let rot = |u: Complex, v: Complex, prev: f64| prev + wrap((v / u).arg() - prev);
        for step in plan {
            match *step {
                PlanStep::Crank {
                    body,
                    base,
                    node,
                    sign,
                } => {
                    let p = poses[base].apply(r[node]);
                    let phi = poses[base].phi + sign * input;
                    let t = p - cis(phi) * r[node];
                    poses[body] = Pose {
                        x: t.re,
                        y: t.im,
                        phi,
                    };
                }
                PlanStep::Dyad {
                    b1,
                    b2,
                    n,
                    m1,
                    k1,
                    m2,
                    k2,
                    sign,
                } => {
                    let p1 = poses[k1].apply(r[m1]);
                    let p2 = poses[k2].apply(r[m2]);
                    let r1 = (r[n] - r[m1]).norm();
                    let r2 = (r[n] - r[m2]).norm();
                    let d = (p2 - p1).norm();
                    if d <= 1e-14 * (r1 + r2) {
                        return Err(StepFailure::NotAssemblable);
                    }
                    let cb = (r1 * r1 + d * d - r2 * r2) / (2.0 * r1 * d);
                    if !cb.is_finite() || cb.abs() > 1.0 + 1e-12 {
                        return Err(StepFailure::NotAssemblable);
                    }
                    let beta = cb.clamp(-1.0, 1.0).acos();
                    let pn = p1 + (p2 - p1) / d * cis(sign * beta) * r1;
                    let phi1 = rot(r[n] - r[m1], pn - p1, from.poses[b1].phi);
                    let phi2 = rot(r[n] - r[m2], pn - p2, from.poses[b2].phi);
                    let t1 = p1 - cis(phi1) * r[m1];
                    let t2 = p2 - cis(phi2) * r[m2];
                    poses[b1] = Pose {
                        x: t1.re,
                        y: t1.im,
                        phi: phi1,
                    };
                    poses[b2] = Pose {
                        x: t2.re,
                        y: t2.im,
                        phi: phi2,
                    };
                }
            }
        }
        let cfg = Configuration { input, poses };
        if cfg
            .poses
            .iter()
            .any(|p| !(p.x.is_finite() && p.y.is_finite() && p.phi.is_finite()))
        {
            return Err(StepFailure::NotAssemblable);
        }
        Ok(cfg)
    }
}
