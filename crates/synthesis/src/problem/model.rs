//! The validated problem: plain structs with named fields, angles in radians.
//!
//! A [`Problem`] is only ever built by [`super::parse`] / [`super::load`], which check every
//! invariant documented here; code downstream may rely on them without re-checking.

use linksyn_topology::{JointType, LinkType};

use super::geometry::{self, Point};

/// A designer's synthesis problem (the paper's steps T1 and T2): prescribed parts, their
/// kinematic tasks, the allowed space, the atlas and the topological constraints, and the
/// sizing settings.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// Short name of the problem (used in reports and file names).
    pub name: String,
    /// Length unit of every coordinate (informative only, e.g. `"m"`).
    pub units: String,
    /// Number of precision positions n_pp, in 2..=5.
    pub precision_positions: usize,
    /// Prescribed bodies, in file order. Exactly one has [`BodyRole::Ground`]; ids are unique
    /// among bodies and joints.
    pub bodies: Vec<Body>,
    /// Prescribed joints, in file order. Each joins two distinct known bodies; no two join the
    /// same pair.
    pub joints: Vec<Joint>,
    /// The allowed space A: a simple polygon (at least three distinct vertices, no crossing
    /// edges), in file order (either orientation). `None` when the file has no
    /// `[allowed_space]`: then there is no space constraint.
    pub allowed_space: Option<Vec<Point>>,
    /// The topological design space.
    pub atlas: AtlasSettings,
    /// Constraints of the number synthesis (section 3.2).
    pub constraints: Constraints,
    /// Genetic-algorithm settings of the initial sizing (section 4.2, defaults of 6.2).
    pub sizing: SizingSettings,
}

/// A prescribed part: a vertex of the initial graph G_ini.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    /// The paper's element id, also the vertex label in G_ini.
    pub id: u32,
    /// Human name ("flap").
    pub name: String,
    /// What the body is for.
    pub role: BodyRole,
    /// Lower bound on the body's degree (number of joints) in a solution, eq. (9). `None`:
    /// only the degree it already has in G_ini. Never above `deg_max`.
    pub deg_min: Option<usize>,
    /// Upper bound on the degree, eq. (9). `None`: no bound beyond the atlas. Never below the
    /// degree in G_ini or `deg_min`.
    pub deg_max: Option<usize>,
}

/// The role of a prescribed body.
#[derive(Clone, Debug, PartialEq)]
pub enum BodyRole {
    /// The frame (link type 0).
    Ground,
    /// A body with a path-following or rigid-body-guidance task.
    Guided(GuidedTask),
    /// A one-node body carrying an input joint (section 3.1.1), e.g. the actuator's crank.
    Actuator {
        /// Prescribed timing: rotations of the actuator (radians, relative to the reference
        /// position), one per precision position; `None` when the timing is free.
        rotations: Option<Vec<f64>>,
    },
    /// A prescribed rigid body without a task of its own.
    Part,
    /// The output of a function-generation task: a link turning about its prescribed
    /// revolute joint to the ground, whose rotation is prescribed against the input's.
    Output(OutputTask),
}

/// A function-generation task: the output link's rotations at the precision positions,
/// paired with the input's (the actuator's `rotations`), and, when the file gives the
/// function y = f(x), what is needed to measure the structural error along the whole range.
#[derive(Clone, Debug, PartialEq)]
pub struct OutputTask {
    /// Rotations of the output link from the reference position, radians, one per
    /// precision position (the first is normally 0).
    pub rotations: Vec<f64>,
    /// The generated function, when given as an expression (`None` for angle pairs).
    pub function: Option<FunctionTask>,
}

/// A function y = f(x) generated on a range: the input turns `input_range` radians as x
/// runs over `x_range`, the output `output_range` radians as y runs from f(x_0) to f(x_1);
/// the precision points `x` are at Chebyshev spacing.
#[derive(Clone, Debug, PartialEq)]
pub struct FunctionTask {
    /// The expression of f in the variable `x` (validated: finite on the whole range).
    pub expression: String,
    /// The range of x, `[start, end]` with start < end.
    pub x_range: [f64; 2],
    /// The input's rotation across the range, radians (non-zero).
    pub input_range: f64,
    /// The output's rotation across the range, radians (non-zero).
    pub output_range: f64,
    /// The precision points x_j, one per precision position, ascending.
    pub x: Vec<f64>,
}

impl FunctionTask {
    /// f(x) (the expression was checked finite on the range when the file was read).
    pub fn eval(&self, x: f64) -> f64 {
        super::function::evaluate(&self.expression, x).unwrap_or(f64::NAN)
    }

    /// The input rotation at x, radians, from the first precision point.
    pub fn input_rotation(&self, x: f64) -> f64 {
        let [a, b] = self.x_range;
        self.input_range * (x - self.x[0]) / (b - a)
    }

    /// The output rotation the function asks for at x, radians, from the first precision
    /// point.
    pub fn output_rotation(&self, x: f64) -> f64 {
        let [a, b] = self.x_range;
        let span = self.eval(b) - self.eval(a);
        self.output_range * (self.eval(x) - self.eval(self.x[0])) / span
    }

    /// The y error that an output rotation error `radians` stands for.
    pub fn y_per_radian(&self) -> f64 {
        let [a, b] = self.x_range;
        (self.eval(b) - self.eval(a)) / self.output_range
    }
}

/// The kinematic task of a guided body: its guided node passes through the prescribed
/// positions (path following) and, for rigid-body guidance, the body has the prescribed
/// rotations.
#[derive(Clone, Debug, PartialEq)]
pub struct GuidedTask {
    /// Name of the guided node ("N1").
    pub node: String,
    /// Absolute coordinates of the guided node in the reference position.
    pub reference: Point,
    /// Displacements of the guided node from the reference, one per precision position
    /// (exactly `precision_positions` of them; the first is normally zero).
    pub displacements: Vec<Point>,
    /// Rotations of the body relative to the reference position, radians, one per precision
    /// position: rigid-body guidance. `None`: path following.
    pub rotations: Option<Vec<f64>>,
    /// Lower bound of the graph distance from the ground, eq. (10); default 2.
    pub d_min: usize,
    /// Upper bound of the graph distance from the ground, eq. (10); default
    /// max(d_min, n_pp − 1).
    pub d_max: usize,
}

impl GuidedTask {
    /// Whether the task prescribes rotations (rigid-body guidance) or not (path following).
    pub fn is_rigid_body_guidance(&self) -> bool {
        self.rotations.is_some()
    }

    /// Absolute positions of the guided node: reference + displacement, per position.
    pub fn positions(&self) -> Vec<Point> {
        self.displacements
            .iter()
            .map(|d| [self.reference[0] + d[0], self.reference[1] + d[1]])
            .collect()
    }
}

impl Body {
    /// The link type of the body's vertex in T_ini.
    pub fn link_type(&self) -> LinkType {
        match self.role {
            BodyRole::Ground => LinkType::Ground,
            _ => LinkType::Rigid,
        }
    }

    /// The task, for a guided body.
    pub fn task(&self) -> Option<&GuidedTask> {
        match &self.role {
            BodyRole::Guided(t) => Some(t),
            _ => None,
        }
    }

    /// The function-generation task, for an output body.
    pub fn output(&self) -> Option<&OutputTask> {
        match &self.role {
            BodyRole::Output(t) => Some(t),
            _ => None,
        }
    }

    /// Whether this is the ground.
    pub fn is_ground(&self) -> bool {
        matches!(self.role, BodyRole::Ground)
    }
}

/// A prescribed joint: an edge of G_ini.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// The paper's element id (shares the id space of the bodies).
    pub id: u32,
    /// Human name ("E4").
    pub name: String,
    /// Joint type.
    pub kind: JointType,
    /// The ids of the two bodies it joins (distinct, both prescribed bodies).
    pub bodies: [u32; 2],
    /// Absolute coordinates of the joint in the reference position.
    pub location: Point,
    /// Whether the joint is an input (motorised).
    pub is_input: bool,
    /// A grounded revolute joint whose `location` may float: the radius of the disc about
    /// `location` within which it must end (problem units, positive). Such a joint is sized
    /// as a new ground pivot (its location is unknown to the decomposition), and its
    /// distance outside the disc counts in q_A (`crate::sizing::fitness`). `None`: the
    /// location is fixed. Checked: only on a revolute joint of the ground with a body of
    /// no prescribed motion (an actuator or a part).
    pub float_radius: Option<f64>,
    /// The guide's direction at the reference position, radians, of a prismatic joint on
    /// the ground (`direction_deg` in the file): the line the block slides along, a stroke
    /// counting positive along it. `None`: the direction is free (a linear actuator's is
    /// then the design variable `gamma<block>`). Checked: only on a prismatic joint of the
    /// ground.
    pub direction: Option<f64>,
    /// A linear actuator's prescribed strokes (`strokes` in the file): the block's travel
    /// along the guide from the reference at every precision position, problem units, the
    /// first 0 (its timing, as `rotations_deg` is a crank's). `None`: the strokes are
    /// sized. Checked: only on a linear actuator, one per position, the first 0.
    pub strokes: Option<Vec<f64>>,
}

impl Joint {
    /// The disc a floating joint must end in (`None`: the location is fixed).
    pub fn float_disc(&self) -> Option<FloatDisc> {
        self.float_radius.map(|radius| FloatDisc {
            centre: self.location,
            radius,
        })
    }
}

/// The allowed region of a floating joint (`Joint::float_radius`): the disc of `radius`
/// about its prescribed location `centre`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FloatDisc {
    /// The prescribed location.
    pub centre: Point,
    /// The radius, problem units (> 0).
    pub radius: f64,
}

impl FloatDisc {
    /// How far `p` lies outside the disc (0 inside it).
    pub fn excess(&self, p: Point) -> f64 {
        ((p[0] - self.centre[0]).hypot(p[1] - self.centre[1]) - self.radius).max(0.0)
    }
}

/// The atlas of mechanisms to search (step T2).
#[derive(Clone, Debug, PartialEq)]
pub struct AtlasSettings {
    /// The named atlas, if the file used one (`"RigidOneDofR"`).
    pub name: Option<String>,
    /// Degrees of freedom F of the mechanisms.
    pub dof: u32,
    /// Largest number of links N (3(N − 1) − F even and non-negative, N ≤ 12).
    pub max_links: usize,
    /// The admitted joint types (revolute always among them).
    pub joint_types: Vec<JointType>,
}

/// The named atlases the file may ask for (defined with the atlas, in the topology crate).
pub use linksyn_topology::atlas::NAMED_ATLASES;

/// Constraints of the number synthesis beyond the degree and distance bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct Constraints {
    /// Pairs of body ids that may not be joined directly (e.g. flap and tab, section 2.2).
    /// Each pair has two distinct known bodies, sorted (`[low, high]`), not already joined.
    pub forbidden_joints: Vec<[u32; 2]>,
    /// Drop an occurrence that contains an earlier kept one (section 3.2, constraint 5).
    pub pseudo_isomorphism: bool,
    /// Stop after this many feasible occurrences; `None`: no limit.
    pub max_occurrences: Option<usize>,
}

impl Default for Constraints {
    fn default() -> Self {
        Constraints {
            forbidden_joints: Vec::new(),
            pseudo_isomorphism: true,
            max_occurrences: None,
        }
    }
}

/// Genetic-algorithm settings of the initial sizing; defaults are those of section 6.2.
#[derive(Clone, Debug, PartialEq)]
pub struct SizingSettings {
    /// Seed of the random generator (runs are reproducible).
    pub seed: u64,
    /// Individuals per design variable (population = this × number of variables); 10.
    pub individuals_per_variable: usize,
    /// Generations; 120.
    pub generations: usize,
    /// Crossover probability, in [0, 1]; 0.5.
    pub crossover: f64,
    /// Mutation probability, in [0, 1]; 0.01.
    pub mutation: f64,
    /// Penalty λ_max for an individual without a solution (section 4.2); 1000.
    pub lambda_max: f64,
    /// Margin δ of the transmission-angle constraint (Fig. 8d), radians; 15°. The paper
    /// gives no value; 15° keeps every relative angle at least that far from the aligned
    /// (singular) configurations while leaving the search room for three-position tasks.
    pub delta: f64,
    /// The optimiser of the sizing: differential evolution (the default, stronger on the
    /// same budget, see `sizing::optimise`) or the paper's genetic algorithm (`"ga"`). Both
    /// get the GA's budget: individuals per variable × variables × (generations + 1).
    pub optimizer: Optimizer,
    /// Bounds of new pivots `[[xmin, ymin], [xmax, ymax]]`; `None`: the default (the
    /// allowed space's bounding box, see `decomposition::variables`).
    pub pivot_box: Option<[[f64; 2]; 2]>,
    /// Bounds of chosen rotations, radians; default [−π, π].
    pub rotation_bounds: [f64; 2],
    /// Bounds of named variables (`"P5.x" = [20.0, 21.0]`), overriding the defaults.
    pub variable_bounds: Vec<(String, [f64; 2])>,
    /// At most this many combinations of solution branches are sized per alternative
    /// (`None`: all).
    pub max_combinations: Option<usize>,
    /// Independent optimiser runs per branch combination, sharing its budget
    /// (`optimize::restarts`); 1.
    pub restarts: usize,
    /// How the evaluation budget is spent over an alternative's branch combinations; the
    /// race ([`BranchBudget::Race`]) by default.
    pub branch_budget: BranchBudget,
}

/// How the sizing spends its evaluation budget over the combinations of SOC solution
/// branches of one alternative (section 4.2: each combination is its own problem).
///
/// The default is the race: on the flap-tab's 18 alternatives with several combinations ×
/// 5 seeds (BENCHMARKS.md, "Branch combinations") it takes 0.37 of the time of `"each"`,
/// and its best defect-free fitness is 4% worse in the median (a geometric mean of 1.39),
/// where `"split"` takes 0.46 of the time and is worse still (1.58); the alternatives with
/// one combination, the whole top of the flap-tab's ranking, are not affected. `"each"`
/// is the choice when time does not matter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BranchBudget {
    /// Every combination gets the whole budget (`"each"`): the paper's "12 problems, 12
    /// executions". An alternative's time grows with its number of combinations.
    Each,
    /// The alternative's budget is divided equally among its combinations (`"split"`).
    Split,
    /// A race for the alternative's budget (`"race"`): every combination is scouted with
    /// an equal share of half of it, and the combination whose scout found the best value
    /// continues its search (the same population, for DE) with the other half; only
    /// that one is polished. With the paper's GA or several restarts, `"split"`.
    Race,
}

/// The optimiser of the sizing stage.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Optimizer {
    /// The genetic algorithm of section 4.2.
    Genetic,
    /// Differential evolution on the same budget.
    DifferentialEvolution,
}

impl Default for SizingSettings {
    fn default() -> Self {
        SizingSettings {
            seed: 1,
            individuals_per_variable: 10,
            generations: 120,
            crossover: 0.5,
            mutation: 0.01,
            lambda_max: 1000.0,
            delta: 15f64.to_radians(),
            optimizer: Optimizer::DifferentialEvolution,
            pivot_box: None,
            rotation_bounds: [-std::f64::consts::PI, std::f64::consts::PI],
            variable_bounds: Vec::new(),
            max_combinations: None,
            restarts: 1,
            branch_budget: BranchBudget::Race,
        }
    }
}

impl Problem {
    /// The body with the given id.
    pub fn body(&self, id: u32) -> Option<&Body> {
        self.bodies.iter().find(|b| b.id == id)
    }

    /// The joint with the given id.
    pub fn joint(&self, id: u32) -> Option<&Joint> {
        self.joints.iter().find(|j| j.id == id)
    }

    /// The ground body (there is exactly one).
    pub fn ground(&self) -> &Body {
        self.bodies
            .iter()
            .find(|b| b.is_ground())
            .expect("a validated problem has a ground")
    }

    /// The guided bodies, in order of their ids.
    pub fn guided_bodies(&self) -> Vec<&Body> {
        let mut g: Vec<&Body> = self.bodies.iter().filter(|b| b.task().is_some()).collect();
        g.sort_by_key(|b| b.id);
        g
    }

    /// Absolute coordinates of the guided node of `body` at every precision position
    /// (reference + displacement); empty if the body has no task.
    pub fn guided_positions(&self, body: &Body) -> Vec<Point> {
        body.task().map(GuidedTask::positions).unwrap_or_default()
    }

    /// Every node the problem defines: the guided nodes at every precision position, the
    /// prescribed joints' locations and the vertices of the allowed-space polygon.
    pub fn defined_nodes(&self) -> Vec<Point> {
        let mut nodes: Vec<Point> = Vec::new();
        for b in &self.bodies {
            nodes.extend(self.guided_positions(b));
        }
        nodes.extend(self.joints.iter().map(|j| j.location));
        if let Some(poly) = &self.allowed_space {
            nodes.extend(poly.iter().copied());
        }
        nodes
    }

    /// The characteristic length C_H of section 4.2: the diagonal of the bounding box of "all
    /// nodes defined in the initial problem". We read those as [`Problem::defined_nodes`]:
    /// the guided nodes at **every** precision position (not only the reference one, since the
    /// mechanism has to reach them all), the prescribed joints' locations, and the vertices of
    /// the allowed-space polygon (the region the mechanism may use). Never zero for a valid
    /// problem with an allowed space; 0 only if all nodes coincide.
    pub fn characteristic_length(&self) -> f64 {
        geometry::bounding_box_diagonal(&self.defined_nodes())
    }

    /// The minimal length of link dimensions L_min = C_H / 10 (section 4.2).
    pub fn l_min(&self) -> f64 {
        self.characteristic_length() / 10.0
    }

    /// The largest id in use by a body or a joint; new vertices of a synthesised mechanism
    /// are labelled from `max_id() + 1` on (the paper labels them 5, 6, 7, 8 because 4 is the
    /// joint E4).
    pub fn max_id(&self) -> u32 {
        self.bodies
            .iter()
            .map(|b| b.id)
            .chain(self.joints.iter().map(|j| j.id))
            .max()
            .unwrap_or(0)
    }

    /// The output bodies of function-generation tasks, in file order.
    pub fn output_bodies(&self) -> Vec<&Body> {
        self.bodies
            .iter()
            .filter(|b| b.output().is_some())
            .collect()
    }

    /// The prescribed motion of a body whose every point the problem fixes: a point of
    /// it at every precision position (the guided node, or an output's pivot) and its
    /// rotations. `None` for a body without prescribed rotations.
    pub fn prescribed_motion<'b>(&self, body: &'b Body) -> Option<(Vec<Point>, &'b [f64])> {
        match &body.role {
            BodyRole::Guided(t) => Some((t.positions(), t.rotations.as_deref()?)),
            BodyRole::Output(t) => {
                let pivot = self.output_pivot(body.id)?;
                Some((vec![pivot.location; t.rotations.len()], &t.rotations))
            }
            _ => None,
        }
    }

    /// The prescribed joint of an output body to the ground, about which it turns.
    pub fn output_pivot(&self, body: u32) -> Option<&Joint> {
        let ground = self.ground().id;
        self.joints
            .iter()
            .find(|j| j.bodies.contains(&body) && j.bodies.contains(&ground))
    }

    /// The input joints.
    pub fn input_joints(&self) -> Vec<&Joint> {
        self.joints.iter().filter(|j| j.is_input).collect()
    }

    /// The linear actuator's joint and its block (the actuator body's id), when the problem
    /// has one ([`Problem::linear_actuator`]).
    pub fn linear_actuator_block(&self) -> Option<(&Joint, u32)> {
        let joint = self.linear_actuator()?;
        let ground = self.ground().id;
        let block = *joint.bodies.iter().find(|&&b| b != ground)?;
        Some((joint, block))
    }

    /// The prismatic joint of the ground whose block the sizing takes as a linear actuator's
    /// (`crate::actuator`), with its block's id: the linear actuator's
    /// ([`Problem::linear_actuator`]), else the prescribed track's
    /// ([`Problem::prescribed_track`]).
    pub fn ground_track_block(&self) -> Option<(&Joint, u32)> {
        let joint = self.linear_actuator().or_else(|| self.prescribed_track())?;
        let ground = self.ground().id;
        let block = *joint.bodies.iter().find(|&&b| b != ground)?;
        Some((joint, block))
    }

    /// The prescribed track, when the problem has one: a prismatic joint that is no input,
    /// joining the ground to a body of role `part` (a carriage running on a fixed track,
    /// which the mechanism moves: its strokes are found, `crate::actuator`).
    pub fn prescribed_track(&self) -> Option<&Joint> {
        let ground = self.ground().id;
        self.joints.iter().find(|j| {
            !j.is_input
                && j.kind == JointType::Prismatic
                && j.bodies.contains(&ground)
                && j.bodies.iter().any(|&b| {
                    b != ground && matches!(self.body(b).map(|b| &b.role), Some(BodyRole::Part))
                })
        })
    }

    /// The linear actuator, when the problem has one: its input joint is prismatic and
    /// joins the ground to an actuator body (a grounded cylinder, the input its stroke).
    pub fn linear_actuator(&self) -> Option<&Joint> {
        let ground = self.ground().id;
        self.joints.iter().find(|j| {
            j.is_input
                && j.kind == JointType::Prismatic
                && j.bodies.contains(&ground)
                && j.bodies.iter().any(|&b| {
                    b != ground
                        && matches!(
                            self.body(b).map(|b| &b.role),
                            Some(BodyRole::Actuator { .. })
                        )
                })
        })
    }
}
