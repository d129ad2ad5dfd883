//! The designer's problem file (TOML): format, model, parsing and validation.
//!
//! A problem file states the paper's steps T1 and T2 (section 3): the prescribed parts and
//! their kinematic tasks, discretised into precision positions; the allowed space; the atlas
//! of mechanisms to search; the topological constraints (eqs. 9 and 10, section 3.2); and the
//! settings of the initial sizing (section 4.2). [`parse`] / [`load`] turn it into a
//! validated [`Problem`] plus [`Warning`]s, or fail with a [`ProblemError`] that names the
//! file, line, column and field.
//!
//! # The format
//!
//! Ids are the paper's element ids: bodies and joints share one id space (the flap-tab
//! problem has bodies 0–3 and the joint E4 = 4, so synthesised links are numbered from 5).
//! Coordinates are absolute, in `units`; angles are in degrees in the file and radians in
//! the model. Unknown fields are errors (with a "did you mean" hint), so typos never pass
//! silently. Tables may also be written inline (`atlas = { name = "RigidOneDofR", … }`).
//!
//! ```toml
//! [problem]
//! name = "flap-tab"          # required, non-empty
//! units = "m"                # optional, default "m" (informative)
//! precision_positions = 3    # required, 2..=5: n_pp
//! description = "…"          # optional
//!
//! [[bodies]]                 # one entry per prescribed body: the vertices of G_ini
//! id = 0                     # required, non-negative, unique among bodies and joints
//! name = "ground"            # required
//! role = "ground"            # required: "ground" | "guided" | "actuator" | "part"
//! deg_min = 2                # optional (eq. 9): at least this many joints in a solution;
//!                            #   the degree in G_ini is always a lower bound too
//! deg_max = 2                # optional (eq. 9): at most this many joints
//!
//! [[bodies]]
//! id = 1
//! name = "flap"
//! role = "guided"            # a body with a path-following or rigid-body-guidance task
//! node = "N1"                # required for guided: the guided node's name
//! reference = [20.0481, 2.5553]          # required: the node in the reference position
//! displacements = [[0.0, 0.0], [0.6527, -0.0173], [0.7986, -0.0230]]
//!                            # required: one [dx, dy] per precision position; the node's
//!                            #   prescribed positions are reference + displacement
//! rotations_deg = [0.0, -15.0, -35.0]
//!                            # optional: body rotation per position, from the reference.
//!                            #   Present: rigid-body guidance. Absent: path following.
//! d_min = 2                  # optional (eq. 10), >= 1, default 2: graph distance to ground
//! d_max = 2                  # optional (eq. 10), default max(d_min, precision_positions - 1)
//!
//! [[bodies]]
//! id = 3
//! name = "actuator"
//! role = "actuator"          # a one-node body carrying an input joint (section 3.1.1)
//! # rotations_deg = [...]    # optional: prescribed timing of the actuator
//!
//! # role = "part": a prescribed rigid body without a task (joints may attach to it).
//!
//! # role = "output": a function generator's output link on a prescribed ground pivot, with
//! #   rotations_deg = [...] (angle pairs with the actuator's rotations_deg), or
//! #   function = "log10(x)" and rotation_range_deg = 90.0, the actuator then having
//! #   x_range = [1.0, 2.0] and rotation_range_deg = 60.0 (Chebyshev precision points).
//!
//! [[joints]]                 # optional; one entry per prescribed joint: the edges of G_ini
//! id = 4                     # required, unique among bodies and joints
//! name = "E4"                # optional, default "E<id>"
//! kind = "revolute"          # required: "revolute" | "prismatic" | "flexible_hinge" | "clamped"
//! bodies = [0, 3]            # required: the two (different, existing) bodies it joins
//! location = [19.9000, 2.4700]           # required: the joint in the reference position
//! input = true               # optional, default false: the joint is motorised
//! # direction_deg = 30.0     # optional, a prismatic joint of the ground only: its guide's
//!                            #   direction (absent: sized); a prismatic input of the ground
//!                            #   on an actuator body is a linear actuator (stroke input)
//!
//! [allowed_space]            # optional; absent: no space constraint
//! polygon = [[19.8, 2.47], [20.0481, 2.5553], [20.6410, 2.6221],
//!            [21.2657, 2.5879], [21.0, 1.8], [19.8, 1.8]]
//!                            # a simple polygon, >= 3 distinct vertices, implicitly closed
//!                            #   (do not repeat the first vertex), either orientation
//!
//! [atlas]                    # required
//! name = "RigidOneDofR"      # a named atlas (see NAMED_ATLASES) ...
//! # dof = 1                  # ... or explicitly: DOF in 1..=3
//! # joint_types = ["revolute"]            # default ["revolute"]; must include revolute
//! max_links = 8              # required: 3(N-1)-F even and >= 0 (1 DOF: 4, 6, 8, ...), <= 12
//!
//! [constraints]              # optional
//! forbidden_joints = [[1, 2]]             # body pairs that may not be joined directly
//! pseudo_isomorphism = true  # default true: drop occurrences containing an earlier one
//! max_occurrences = 100      # default: no limit
//!
//! [sizing]                   # optional; the defaults are section 6.2's
//! seed = 1                   # default 1
//! individuals_per_variable = 10          # default 10
//! generations = 120          # default 120
//! crossover = 0.5            # default 0.5, in [0, 1]
//! mutation = 0.01            # default 0.01, in [0, 1]
//! lambda_max = 1000.0        # default 1000: penalty for an individual without solution
//! ```
//!
//! # What is checked
//!
//! Errors ([`ErrorKind`]): TOML syntax; missing and unknown fields (with a suggestion);
//! wrong types; values outside their set (roles, joint kinds, atlas names); lists of the
//! wrong length (positions ≠ `precision_positions`, points ≠ `[x, y]`); NaN and infinities;
//! polygons with fewer than three vertices, repeated vertices or crossing edges; joints and
//! constraints naming unknown bodies; no ground or two grounds; duplicate ids; contradictions
//! (`d_min > d_max`, `deg_min > deg_max`, `deg_max` below the prescribed joints, a guided body
//! already closer to the ground than `d_min`, a forbidden pair that is a prescribed joint, a
//! joint type outside the atlas, more inputs than DOF, more bodies than `max_links`);
//! `precision_positions` outside 2..=5; a `max_links` no chain of that DOF has; `max_links`
//! above [`MAX_LINKS`].
//!
//! Warnings ([`Warning`]): a guided node (at any precision position) or a prescribed joint
//! outside the allowed space; a first displacement or rotation that is not zero; no guided
//! body; no input joint.

mod cylinder;
mod error;
mod function;
mod geometry;
mod model;
mod parse;
mod reader;
mod semantics;
mod support;
mod validate;

use std::path::Path;

pub use cylinder::PivotedCylinder;
pub use error::{ErrorDetails, ErrorKind, Location, ProblemError, Warning};
pub use function::chebyshev_points;
pub use geometry::{
    Point, PolygonDefect, bounding_box_diagonal, check_simple_polygon, contains, outer_distance,
};
pub use model::{
    AtlasSettings, Body, BodyRole, BranchBudget, Constraints, FloatDisc, FunctionTask, GuidedTask,
    Joint, NAMED_ATLASES, Optimizer, OutputTask, Problem, SizingSettings,
};
pub use semantics::{MAX_EVALUATIONS_PER_VARIABLE, MAX_INDIVIDUALS_PER_VARIABLE, MAX_ROTATION_DEG};
pub use support::{check_sizable, unsized_joint};

/// Largest `max_links` accepted.
pub const MAX_LINKS: usize = 12;
/// Fewest precision positions.
pub const MIN_PRECISION_POSITIONS: usize = 2;
/// Most precision positions (the dyad and triad modules solve up to five).
pub const MAX_PRECISION_POSITIONS: usize = 5;

/// Largest element id accepted (bodies and joints). Synthesised links are numbered from
/// `max_id() + 1` on (at most [`MAX_LINKS`] of them), so ids above this are rejected with a
/// located "id too large" error: the numbering can never overflow `u32`.
pub const MAX_ID: u32 = 1_000_000;
/// Largest coordinate magnitude accepted, in problem units, for every point of the file
/// (references, displacements, joint locations, the allowed-space polygon, the sizing
/// boxes and bounds). A number beyond it is rejected with a located error naming the field,
/// so every derived length (positions `reference + displacement`, the bounding-box diagonal
/// `characteristic_length()`, `l_min()`) is finite.
pub const MAX_COORDINATE: f64 = 1e9;

/// Parses and validates a problem given as text; `file_name` is used in messages only.
pub fn parse(source: &str, file_name: &str) -> Result<(Problem, Vec<Warning>), ProblemError> {
    let ctx = reader::Ctx {
        src: error::Source::new(source, file_name),
        spans: Default::default(),
    };
    let doc = toml_edit::ImDocument::parse(source).map_err(|e| {
        let span = e.span().unwrap_or(0..0);
        let msg = e.message().trim().replace('\n', "; ");
        ctx.err(span, "", ErrorKind::Syntax, format!("invalid TOML: {msg}"))
    })?;
    let mut problem = parse::read(&ctx, doc.as_table())?;
    let warnings = validate::validate(&ctx, &mut problem)?;
    Ok((problem, warnings))
}

/// Reads, parses and validates a problem file. The path, as given, names the file in
/// messages.
pub fn load(path: &Path) -> Result<(Problem, Vec<Warning>), ProblemError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| -> ProblemError {
        ErrorDetails {
            file: name.clone(),
            location: None,
            span: 0..0,
            field: String::new(),
            kind: ErrorKind::Io,
            message: format!("cannot read the problem file: {e}"),
            help: None,
        }
        .into()
    })?;
    parse(&text, &name)
}
