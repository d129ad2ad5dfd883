//! The data model: bodies made of nodes, the ground, the driven joint, poses and
//! configurations.

use crate::complex::{Complex, cis, is_finite};
use crate::error::ModuleError;

/// A rigid body: the nodes it carries.
///
/// A node listed by two or more bodies is a revolute joint between them; a node listed by
/// one body only is a point of that body (a coupler point, a guided point).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BodyDef {
    /// Node indices, each `< Linkage::nodes`, without repetition.
    pub nodes: Vec<usize>,
}

impl BodyDef {
    /// A body carrying `nodes`.
    pub fn new(nodes: &[usize]) -> Self {
        Self {
            nodes: nodes.to_vec(),
        }
    }
}

/// The driven revolute joint: the rotation of `body_b` relative to `body_a` about `node`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct InputJoint {
    /// The joint node, carried by both bodies.
    pub node: usize,
    /// The body the rotation is measured from (often the ground).
    pub body_a: usize,
    /// The driven body.
    pub body_b: usize,
}

/// A further driven revolute joint of a linkage with several inputs: its rotation follows
/// the first input's along a piecewise-linear `schedule` of `(first input angle, this
/// joint's angle)` knots, so that every input is interpolated jointly (in step) between
/// the knots. The first input's angle stays the one parameter of the motion; each further
/// input adds one degree of freedom, taken up by its schedule.
#[derive(Debug, Clone, PartialEq)]
pub struct CoupledInput {
    /// The joint.
    pub joint: InputJoint,
    /// Knots `(first input angle, this joint's angle)`, radians, the first coordinates
    /// strictly monotone. Empty: the joint holds its reference angle (0).
    pub schedule: Vec<(f64, f64)>,
}

impl CoupledInput {
    /// This joint's angle when the first input is at `input`: linear between the knots,
    /// extended linearly beyond the first and last segments (constant with one knot).
    pub fn angle_at(&self, input: f64) -> f64 {
        let k = &self.schedule;
        match k.len() {
            0 => 0.0,
            1 => k[0].1,
            n => {
                let increasing = k[n - 1].0 > k[0].0;
                // The segment holding `input` (the end ones extend outwards).
                let i = (1..n - 1)
                    .find(|&i| (input < k[i].0) == increasing)
                    .unwrap_or(n - 1);
                let ((x0, y0), (x1, y1)) = (k[i - 1], k[i]);
                y0 + (y1 - y0) * (input - x0) / (x1 - x0)
            }
        }
    }

    /// Checks the schedule: finite knots, first coordinates strictly monotone.
    fn validate(&self) -> Result<(), ModuleError> {
        let k = &self.schedule;
        if k.iter().any(|&(x, y)| !x.is_finite() || !y.is_finite()) {
            return Err(ModuleError::InvalidInput(
                "coupled input: non-finite schedule".into(),
            ));
        }
        let increasing = k.len() >= 2 && k[1].0 > k[0].0;
        if k.windows(2)
            .any(|w| (w[1].0 > w[0].0) != increasing || w[1].0 == w[0].0)
        {
            return Err(ModuleError::InvalidInput(
                "coupled input: the first input's angles of the schedule must be strictly monotone"
                    .into(),
            ));
        }
        Ok(())
    }
}

/// A prismatic joint: `node`, a point of `block` (listed by that body alone), slides along
/// the line of `guide` that passes through the node's reference position with direction
/// `direction` there; the block keeps the guide's rotation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SliderJoint {
    /// The slider's node, a point of the block.
    pub node: usize,
    /// The body that slides.
    pub block: usize,
    /// The body that carries the guide line.
    pub guide: usize,
    /// Direction of the guide line in the reference configuration (nonzero).
    pub direction: Complex,
}

/// A planar linkage of rigid bodies joined by revolute joints (shared nodes) and prismatic
/// joints ([`SliderJoint`]s).
///
/// The input is a revolute joint (its angle) or, when the input node is a slider's node and
/// its bodies are the slider's guide and block, that slider (its stroke: the node's travel
/// along the guide from the reference, in length units): a linear actuator.
#[derive(Debug, Clone, PartialEq)]
pub struct Linkage {
    /// The bodies; the ground is one of them.
    pub bodies: Vec<BodyDef>,
    /// Number of nodes; node indices are `0..nodes`.
    pub nodes: usize,
    /// Index of the ground body (fixed at its reference pose).
    pub ground: usize,
    /// The driven joint: the motion's parameter is its angle (or stroke).
    pub input: InputJoint,
    /// The further driven joints of a linkage with several inputs (empty for one input).
    pub coupled: Vec<CoupledInput>,
    /// The prismatic joints.
    pub sliders: Vec<SliderJoint>,
}

/// The rigid displacement of a body from its reference pose: a node with reference position
/// `r` is at `(x + iy) + e^{iφ} r`. The reference configuration is the identity for every
/// body; `phi` is not wrapped (it follows the motion continuously).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Translation, x.
    pub x: f64,
    /// Translation, y.
    pub y: f64,
    /// Rotation from the reference (radians).
    pub phi: f64,
}

impl Pose {
    /// The identity (reference) pose.
    pub const IDENTITY: Pose = Pose {
        x: 0.0,
        y: 0.0,
        phi: 0.0,
    };

    /// Where a point with reference position `r` of this body is.
    #[inline]
    pub fn apply(&self, r: Complex) -> Complex {
        Complex::new(self.x, self.y) + cis(self.phi) * r
    }

    /// The translation as a complex number.
    #[inline]
    pub fn translation(&self) -> Complex {
        Complex::new(self.x, self.y)
    }
}

/// A configuration of the linkage: the input angle and one pose per body (indexed like
/// [`Linkage::bodies`]; the ground's pose is the identity).
#[derive(Debug, Clone, PartialEq)]
pub struct Configuration {
    /// Relative rotation of the input joint from the reference (radians).
    pub input: f64,
    /// Pose of every body.
    pub poses: Vec<Pose>,
}

impl Linkage {
    /// For every node, the (sorted) bodies carrying it.
    pub fn node_bodies(&self) -> Vec<Vec<usize>> {
        let mut nb = vec![Vec::new(); self.nodes];
        for (b, body) in self.bodies.iter().enumerate() {
            for &n in &body.nodes {
                if n < self.nodes && !nb[n].contains(&b) {
                    nb[n].push(b);
                }
            }
        }
        nb
    }

    /// Number of degrees of freedom by the Grübler–Kutzbach count: `3(B − 1) − 2 Σ (k − 1)`
    /// over the nodes, `k` the number of bodies carrying the node (a node on `k` bodies is
    /// `k − 1` revolute joints).
    pub fn mobility(&self) -> i64 {
        let joints: usize = self
            .node_bodies()
            .iter()
            .map(|b| b.len().saturating_sub(1))
            .sum::<usize>()
            + self.sliders.len();
        3 * (self.bodies.len() as i64 - 1) - 2 * joints as i64
    }

    /// The largest turn of any input while the first goes from `a` to `b`: `|b − a|`, or
    /// more when a coupled input turns further on its schedule.
    pub fn travel(&self, a: f64, b: f64) -> f64 {
        self.coupled
            .iter()
            .map(|c| (c.angle_at(b) - c.angle_at(a)).abs())
            .fold((b - a).abs(), f64::max)
    }

    /// The slider driven by the input, when the input is a linear actuator.
    pub fn input_slider(&self) -> Option<&SliderJoint> {
        let inp = self.input;
        self.sliders
            .iter()
            .find(|s| s.node == inp.node && [s.guide, s.block] == [inp.body_a, inp.body_b])
    }

    /// Checks the sliders: bodies in range and different, the node carried by the block
    /// alone, a finite nonzero direction.
    fn validate_sliders(&self, nb: &[Vec<usize>]) -> Result<(), ModuleError> {
        for (k, s) in self.sliders.iter().enumerate() {
            let bad = |m: &str| Err(ModuleError::InvalidInput(format!("slider {k}: {m}")));
            if s.block >= self.bodies.len() || s.guide >= self.bodies.len() || s.block == s.guide {
                return bad("bodies out of range or equal");
            }
            if s.node >= self.nodes || nb[s.node] != [s.block] {
                return bad("its node must be carried by its block alone");
            }
            if !is_finite(s.direction) || s.direction.norm() == 0.0 {
                return bad("zero or non-finite direction");
            }
        }
        Ok(())
    }

    /// Checks the structure: indices in range, no repeated node in a body, every node on some
    /// body, the sliders ([`SliderJoint`]), the input node on both input bodies (or the
    /// input a slider), each coupled input a revolute joint of its bodies with a valid
    /// schedule, and as many degrees of freedom as inputs.
    pub fn validate(&self) -> Result<(), ModuleError> {
        let bad = |m: String| Err(ModuleError::InvalidInput(m));
        if self.bodies.len() < 2 {
            return bad("a linkage needs at least two bodies".into());
        }
        if self.ground >= self.bodies.len() {
            return bad(format!("ground body {} out of range", self.ground));
        }
        for (b, body) in self.bodies.iter().enumerate() {
            // The ground needs no node of its own when it carries a guide: it is fixed, and a
            // guide line is placed by its slider's node (a flap on ground tracks).
            let guide_only_ground =
                b == self.ground && self.sliders.iter().any(|s| s.guide == self.ground);
            if body.nodes.is_empty() && !guide_only_ground {
                return bad(format!("body {b} has no node"));
            }
            for (i, &n) in body.nodes.iter().enumerate() {
                if n >= self.nodes {
                    return bad(format!("body {b}: node {n} out of range"));
                }
                if body.nodes[..i].contains(&n) {
                    return bad(format!("body {b}: node {n} repeated"));
                }
            }
        }
        let nb = self.node_bodies();
        if let Some(n) = nb.iter().position(Vec::is_empty) {
            return bad(format!("node {n} belongs to no body"));
        }
        let InputJoint {
            node,
            body_a,
            body_b,
        } = self.input;
        if body_a >= self.bodies.len() || body_b >= self.bodies.len() || body_a == body_b {
            return bad("input bodies out of range or equal".into());
        }
        self.validate_sliders(&nb)?;
        let revolute =
            node < self.nodes && nb[node].contains(&body_a) && nb[node].contains(&body_b);
        if !revolute && self.input_slider().is_none() {
            return bad(format!(
                "input node {node} is not a joint of bodies {body_a} and {body_b}"
            ));
        }
        for (k, c) in self.coupled.iter().enumerate() {
            let j = c.joint;
            let on = |b: usize| b < self.bodies.len() && nb[j.node].contains(&b);
            if j.node >= self.nodes || j.body_a == j.body_b || !on(j.body_a) || !on(j.body_b) {
                return bad(format!(
                    "coupled input {k}: node {} is not a joint of bodies {} and {}",
                    j.node, j.body_a, j.body_b
                ));
            }
            c.validate()?;
        }
        let m = self.mobility();
        let inputs = 1 + self.coupled.len() as i64;
        if m != inputs {
            return bad(format!(
                "not a {inputs}-DOF linkage: mobility 3(B-1) - 2J = {m}"
            ));
        }
        Ok(())
    }

    /// Checks a reference configuration: one finite position per node, and every moving
    /// body with two nodes at distinct positions (otherwise its rotation is undetermined),
    /// but a slider's block or guide (they turn together).
    pub fn validate_reference(&self, reference: &[Complex]) -> Result<(), ModuleError> {
        if reference.len() != self.nodes {
            return Err(ModuleError::InvalidInput(format!(
                "reference has {} positions for {} nodes",
                reference.len(),
                self.nodes
            )));
        }
        if reference.iter().any(|z| !is_finite(*z)) {
            return Err(ModuleError::InvalidInput(
                "non-finite reference position".into(),
            ));
        }
        let size = reference_size(reference);
        for (b, body) in self.bodies.iter().enumerate() {
            // A slider's block keeps its guide's rotation: its nodes may coincide, and so
            // may a guide's (the two turn together).
            if b == self.ground || self.sliders.iter().any(|s| s.block == b || s.guide == b) {
                continue;
            }
            let spread = body
                .nodes
                .iter()
                .flat_map(|&i| body.nodes.iter().map(move |&j| (i, j)))
                .map(|(i, j)| (reference[i] - reference[j]).norm())
                .fold(0.0, f64::max);
            if spread <= 1e-12 * size.max(f64::MIN_POSITIVE) {
                return Err(ModuleError::Degenerate(
                    "a moving body needs two nodes at distinct positions",
                ));
            }
        }
        Ok(())
    }

    /// `true` when `node` is a joint (carried by two or more bodies).
    pub fn is_joint(&self, node: usize) -> bool {
        self.bodies
            .iter()
            .filter(|b| b.nodes.contains(&node))
            .count()
            >= 2
    }
}

/// Largest distance of a reference position from their centroid (0 for one point).
pub(crate) fn reference_size(reference: &[Complex]) -> f64 {
    if reference.is_empty() {
        return 0.0;
    }
    let c = reference.iter().sum::<Complex>() / reference.len() as f64;
    reference.iter().map(|z| (z - c).norm()).fold(0.0, f64::max)
}
