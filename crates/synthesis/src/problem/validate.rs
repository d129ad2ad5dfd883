//! Checks across fields: unique ids, exactly one ground, joints and constraints naming known
//! bodies, contradictory bounds, the allowed-space polygon; and the warnings.

use std::collections::{HashMap, VecDeque};

use super::error::{ErrorKind, ProblemError, Warning, WithHelp};
use super::geometry::{self, PolygonDefect};
use super::model::{Body, BodyRole, Joint, Problem};
use super::reader::Ctx;

/// Checks `p` as read from the document of `ctx`; returns the warnings.
pub(crate) fn validate(ctx: &Ctx<'_>, p: &mut Problem) -> Result<Vec<Warning>, ProblemError> {
    ids(ctx, p)?;
    ground(ctx, p)?;
    joints(ctx, p)?;
    bodies(ctx, p)?;
    forbidden(ctx, p)?;
    if let Some(poly) = &p.allowed_space {
        polygon(ctx, poly)?;
    }
    super::semantics::check(ctx, p)?;
    Ok(warnings(ctx, p))
}

fn line_of(ctx: &Ctx<'_>, path: &str) -> usize {
    ctx.src.location(ctx.spans.get(path).start).line
}

fn ids(ctx: &Ctx<'_>, p: &Problem) -> Result<(), ProblemError> {
    let mut seen: HashMap<u32, (String, String)> = HashMap::new();
    let elements = p
        .bodies
        .iter()
        .enumerate()
        .map(|(i, b)| (b.id, format!("bodies[{i}]"), format!("body {:?}", b.name)))
        .chain(
            p.joints
                .iter()
                .enumerate()
                .map(|(i, j)| (j.id, format!("joints[{i}]"), format!("joint {:?}", j.name))),
        );
    for (id, path, what) in elements {
        if let Some((first_path, first_what)) = seen.get(&id) {
            return Err(ctx
                .err_at(
                    &format!("{path}.id"),
                    ErrorKind::DuplicateId,
                    format!(
                        "duplicate id {id}: already used by {first_what} ({first_path}, line {}); \
                         bodies and joints share one id space",
                        line_of(ctx, &format!("{first_path}.id"))
                    ),
                )
                .with_help(format!(
                    "give {what} an id not in use, e.g. {}",
                    unused_id(p)
                )));
        }
        seen.insert(id, (path, what));
    }
    for (id, path) in p
        .bodies
        .iter()
        .enumerate()
        .map(|(i, b)| (b.id, format!("bodies[{i}].id")))
        .chain(
            p.joints
                .iter()
                .enumerate()
                .map(|(i, j)| (j.id, format!("joints[{i}].id"))),
        )
    {
        if id > super::MAX_ID {
            return Err(ctx
                .err_at(
                    &path,
                    ErrorKind::OutOfRange,
                    format!(
                        "id too large: {id} (ids must be at most {}, so that the links a \
                         synthesis adds can be numbered after them)",
                        super::MAX_ID
                    ),
                )
                .with_help(format!("renumber it, e.g. {}", unused_id(p))));
        }
    }
    Ok(())
}

/// An id not in use and within [`super::MAX_ID`], for hints: the largest id + 1 when that
/// is allowed (checked arithmetic: ids may be as large as `u32::MAX` here), otherwise the
/// smallest free id.
fn unused_id(p: &Problem) -> u32 {
    let used = |id: u32| p.bodies.iter().any(|b| b.id == id) || p.joints.iter().any(|j| j.id == id);
    match p.max_id().checked_add(1) {
        Some(next) if next <= super::MAX_ID => next,
        _ => (0..=super::MAX_ID).find(|&i| !used(i)).unwrap_or(0),
    }
}

fn ground(ctx: &Ctx<'_>, p: &Problem) -> Result<(), ProblemError> {
    let grounds: Vec<usize> = (0..p.bodies.len())
        .filter(|&i| p.bodies[i].is_ground())
        .collect();
    match grounds.as_slice() {
        [] => Err(ctx.err_at(
            "bodies",
            ErrorKind::Ground,
            "no body has role \"ground\": exactly one ground (the frame) is required",
        )),
        [_] => Ok(()),
        [first, second, ..] => Err(ctx.err_at(
            &format!("bodies[{second}].role"),
            ErrorKind::Ground,
            format!(
                "a second ground: body {:?} (bodies[{first}], line {}) is already the ground; \
                 exactly one is allowed",
                p.bodies[*first].name,
                line_of(ctx, &format!("bodies[{first}]"))
            ),
        )),
    }
}

fn body_list(p: &Problem) -> String {
    let mut ids: Vec<u32> = p.bodies.iter().map(|b| b.id).collect();
    ids.sort();
    ids.iter()
        .map(u32::to_string)
        .collect::<Vec<_>>()
        .join(", ")
}

fn joints(ctx: &Ctx<'_>, p: &Problem) -> Result<(), ProblemError> {
    let mut pairs: HashMap<[u32; 2], usize> = HashMap::new();
    for (i, j) in p.joints.iter().enumerate() {
        for (k, b) in j.bodies.iter().enumerate() {
            if p.body(*b).is_none() {
                return Err(ctx.err_at(
                    &format!("joints[{i}].bodies[{k}]"),
                    ErrorKind::UnknownBody,
                    format!(
                        "joint {:?} names body {b}, but no body has that id (bodies: {})",
                        j.name,
                        body_list(p)
                    ),
                ));
            }
        }
        if j.bodies[0] == j.bodies[1] {
            return Err(ctx.err_at(
                &format!("joints[{i}].bodies"),
                ErrorKind::InvalidValue,
                format!(
                    "expected two different bodies, found body {} twice",
                    j.bodies[0]
                ),
            ));
        }
        let key = [j.bodies[0].min(j.bodies[1]), j.bodies[0].max(j.bodies[1])];
        if let Some(first) = pairs.insert(key, i) {
            return Err(ctx.err_at(
                &format!("joints[{i}].bodies"),
                ErrorKind::Contradiction,
                format!(
                    "bodies {} and {} are already joined by joint {:?} (line {}); two joints \
                     between the same bodies make them one rigid body",
                    key[0],
                    key[1],
                    p.joints[first].name,
                    line_of(ctx, &format!("joints[{first}]"))
                ),
            ));
        }
        if !p.atlas.joint_types.contains(&j.kind) {
            return Err(ctx.err_at(
                &format!("joints[{i}].kind"),
                ErrorKind::Contradiction,
                format!(
                    "a {} joint cannot occur in the atlas, whose joint types are [{}]",
                    j.kind.name(),
                    p.atlas
                        .joint_types
                        .iter()
                        .map(|t| t.name())
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            ));
        }
    }
    for (i, j) in p.joints.iter().enumerate() {
        floating(ctx, p, i, j)?;
        guide_direction(ctx, p, i, j)?;
        prescribed_strokes(ctx, p, i, j)?;
    }
    actuator_body(ctx, p)?;
    let inputs: Vec<usize> = (0..p.joints.len())
        .filter(|&i| p.joints[i].is_input)
        .collect();
    if inputs.len() > p.atlas.dof as usize {
        return Err(ctx.err_at(
            &format!("joints[{}].input", inputs[p.atlas.dof as usize]),
            ErrorKind::Contradiction,
            format!(
                "{} input joints, but the atlas has {} DOF: a mechanism has at most as many \
                 inputs as degrees of freedom",
                inputs.len(),
                p.atlas.dof
            ),
        ));
    }
    Ok(())
}

/// A floating joint (`float_radius`) becomes a new ground pivot: it must be a revolute joint
/// of the ground, and its other body must have no prescribed motion (a guided body's or an
/// output's motion is given about the joint's fixed location).
fn floating(ctx: &Ctx<'_>, p: &Problem, i: usize, j: &Joint) -> Result<(), ProblemError> {
    if j.float_radius.is_none() {
        return Ok(());
    }
    let at = format!("joints[{i}].float_radius");
    let ground = p.ground().id;
    let Some(&other) = j
        .bodies
        .iter()
        .find(|&&b| b != ground)
        .filter(|_| j.bodies.contains(&ground))
    else {
        return Err(ctx.err_at(
            &at,
            ErrorKind::Contradiction,
            format!(
                "joint {:?} does not join the ground: only a ground pivot can float",
                j.name
            ),
        ));
    };
    if j.kind != linksyn_topology::JointType::Revolute {
        return Err(ctx.err_at(
            &at,
            ErrorKind::Contradiction,
            format!(
                "joint {:?} is {}: only a revolute ground pivot can float",
                j.name,
                j.kind.name()
            ),
        ));
    }
    let body = p.body(other).expect("checked above");
    if matches!(body.role, BodyRole::Guided(_) | BodyRole::Output(_)) {
        return Err(ctx.err_at(
            &at,
            ErrorKind::Contradiction,
            format!(
                "joint {:?} carries {:?}, whose prescribed motion is given about the joint's \
                 location: only the pivot of an actuator or a part can float",
                j.name, body.name
            ),
        ));
    }
    Ok(())
}

/// A guide direction (`direction_deg`) belongs to a prismatic joint of the ground: the line
/// its block slides along (a guide on a moving body turns with it, and no module sizes
/// one with a prescribed line).
fn guide_direction(ctx: &Ctx<'_>, p: &Problem, i: usize, j: &Joint) -> Result<(), ProblemError> {
    if j.direction.is_none() {
        return Ok(());
    }
    let at = format!("joints[{i}].direction_deg");
    if j.kind != linksyn_topology::JointType::Prismatic {
        return Err(ctx.err_at(
            &at,
            ErrorKind::Contradiction,
            format!(
                "joint {:?} is {}: only a prismatic joint has a guide direction",
                j.name,
                j.kind.name()
            ),
        ));
    }
    if p.pivoted_cylinder().is_some_and(|c| c.joint.id == j.id) {
        return Err(ctx.err_at(
            &at,
            ErrorKind::Contradiction,
            format!(
                "joint {:?} is a pivoted cylinder: its axis runs from the trunnion to the rod \
                 end's location and turns with the barrel, so it has no prescribed direction",
                j.name
            ),
        ));
    }
    if !j.bodies.contains(&p.ground().id) {
        return Err(ctx.err_at(
            &at,
            ErrorKind::Contradiction,
            format!(
                "joint {:?} does not join the ground: only a guide on the ground has a fixed \
                 direction",
                j.name
            ),
        ));
    }
    Ok(())
}

/// Prescribed strokes (`strokes`) belong to a linear actuator (`Problem::linear_actuator`),
/// one per precision position, counted from the reference (where the block's pin is at
/// `location`), so the first is 0.
fn prescribed_strokes(ctx: &Ctx<'_>, p: &Problem, i: usize, j: &Joint) -> Result<(), ProblemError> {
    let Some(strokes) = &j.strokes else {
        return Ok(());
    };
    let at = format!("joints[{i}].strokes");
    if p.pivoted_cylinder().is_some_and(|c| c.joint.id == j.id) {
        return Err(ctx.err_at(
            &at,
            ErrorKind::Unsupported,
            format!(
                "joint {:?} is a pivoted cylinder: its strokes follow the rod end's motion \
                 and are not prescribed (leave `strokes` out)",
                j.name
            ),
        ));
    }
    if p.linear_actuator().map(|a| a.id) != Some(j.id) {
        return Err(ctx.err_at(
            &at,
            ErrorKind::Contradiction,
            format!(
                "joint {:?} is no linear actuator: only a prismatic input joining the ground to \
                 a body of role \"actuator\" has strokes",
                j.name
            ),
        ));
    }
    let n = p.precision_positions;
    if strokes.len() != n {
        return Err(ctx.err_at(
            &at,
            ErrorKind::WrongLength,
            format!(
                "expected {n} strokes (precision_positions = {n}), found {}",
                strokes.len()
            ),
        ));
    }
    if strokes[0] != 0.0 {
        return Err(ctx.err_at(
            &format!("{at}[0]"),
            ErrorKind::Contradiction,
            format!(
                "the first stroke is {}, not 0: strokes count from the reference position, \
                 where the block's pin is at the joint's location",
                strokes[0]
            ),
        ));
    }
    Ok(())
}

/// The body of a linear actuator (a prismatic input joint of the ground) slides on the
/// ground and does not turn: prescribed rotations (`rotations_deg`, or a function's
/// `x_range`) contradict it.
fn actuator_body(ctx: &Ctx<'_>, p: &Problem) -> Result<(), ProblemError> {
    cylinder_bodies(ctx, p)?;
    let Some(joint) = p.linear_actuator() else {
        return Ok(());
    };
    let ground = p.ground().id;
    for (i, b) in p.bodies.iter().enumerate() {
        if b.id == ground || !joint.bodies.contains(&b.id) {
            continue;
        }
        if let Some(field) = prescribed_rotations_field(ctx, i, b) {
            return Err(ctx.err_at(
                &format!("bodies[{i}].{field}"),
                ErrorKind::Contradiction,
                format!(
                    "body {:?} is the block of the linear actuator {:?} (a prismatic input \
                     joint of the ground): it slides without turning, so it has no rotations; \
                     its strokes are sized",
                    b.name, joint.name
                ),
            ));
        }
    }
    Ok(())
}

/// The field that prescribes actuator body `b`'s (the `i`-th) rotations, `x_range` or
/// `rotations_deg`, when it has them.
fn prescribed_rotations_field(ctx: &Ctx<'_>, i: usize, b: &Body) -> Option<&'static str> {
    let BodyRole::Actuator { rotations: Some(_) } = &b.role else {
        return None;
    };
    Some(if ctx.spans.contains(&format!("bodies[{i}].x_range")) {
        "x_range"
    } else {
        "rotations_deg"
    })
}

/// The barrel and rod of a pivoted cylinder turn with the rod end (`crate::cylinder`):
/// prescribed rotations (`rotations_deg`, or a function's `x_range`) contradict it.
fn cylinder_bodies(ctx: &Ctx<'_>, p: &Problem) -> Result<(), ProblemError> {
    let Some(c) = p.pivoted_cylinder() else {
        return Ok(());
    };
    let at = |joint: &Joint| p.joints.iter().position(|j| j.id == joint.id).unwrap_or(0);
    let [s, g] = [c.joint.location, c.trunnion.location];
    if (s[0] - g[0]).hypot(s[1] - g[1]) <= 1e-9 * (1.0 + s[0].hypot(s[1])) {
        return Err(ctx.err_at(
            &format!("joints[{}].location", at(c.joint)),
            ErrorKind::Contradiction,
            format!(
                "the pivoted cylinder {:?}'s rod end is at its trunnion {:?}: the axis runs \
                 from the trunnion to the rod end",
                c.joint.name, c.trunnion.name
            ),
        ));
    }
    // The rod end's pin sits at the slider's node (its location).
    if let Some(pin) = p
        .joints
        .iter()
        .find(|j| j.id != c.joint.id && j.bodies.contains(&c.rod) && !j.bodies.contains(&c.barrel))
        && (pin.location[0] - s[0]).hypot(pin.location[1] - s[1]) > 1e-9 * (1.0 + s[0].hypot(s[1]))
    {
        return Err(ctx.err_at(
            &format!("joints[{}].location", at(pin)),
            ErrorKind::Contradiction,
            format!(
                "joint {:?} is the rod end of the pivoted cylinder {:?}: it sits at the \
                 cylinder's location {:?} (the rod end's pin at the reference)",
                pin.name, c.joint.name, s
            ),
        ));
    }
    for (i, b) in p.bodies.iter().enumerate() {
        if b.id != c.barrel && b.id != c.rod {
            continue;
        }
        if let Some(field) = prescribed_rotations_field(ctx, i, b) {
            let what = if b.id == c.barrel { "barrel" } else { "rod" };
            return Err(ctx.err_at(
                &format!("bodies[{i}].{field}"),
                ErrorKind::Contradiction,
                format!(
                    "body {:?} is the {what} of the pivoted cylinder {:?}: it turns with the \
                     rod end about the trunnion, so it has no prescribed rotations; the \
                     cylinder's input is its stroke",
                    b.name, c.joint.name
                ),
            ));
        }
    }
    Ok(())
}

/// Degrees in G_ini, by body id.
fn degrees(p: &Problem) -> HashMap<u32, usize> {
    let mut d: HashMap<u32, usize> = p.bodies.iter().map(|b| (b.id, 0)).collect();
    for j in &p.joints {
        for b in j.bodies {
            *d.entry(b).or_default() += 1;
        }
    }
    d
}

/// Graph distances in G_ini from the ground, by body id (absent: not connected).
fn distances_from_ground(p: &Problem) -> HashMap<u32, usize> {
    let mut dist = HashMap::new();
    let g = p.ground().id;
    dist.insert(g, 0);
    let mut queue = VecDeque::from([g]);
    while let Some(u) = queue.pop_front() {
        let du = dist[&u];
        for j in &p.joints {
            let v = if j.bodies[0] == u {
                j.bodies[1]
            } else if j.bodies[1] == u {
                j.bodies[0]
            } else {
                continue;
            };
            if let std::collections::hash_map::Entry::Vacant(e) = dist.entry(v) {
                e.insert(du + 1);
                queue.push_back(v);
            }
        }
    }
    dist
}

fn bodies(ctx: &Ctx<'_>, p: &Problem) -> Result<(), ProblemError> {
    let deg = degrees(p);
    let dist = distances_from_ground(p);
    let n_max = p.atlas.max_links;
    if p.bodies.len() > n_max {
        return Err(ctx.err_at(
            "atlas.max_links",
            ErrorKind::Contradiction,
            format!(
                "max_links = {n_max}, but the problem prescribes {} bodies, each of which is a \
                 link of the mechanism",
                p.bodies.len()
            ),
        ));
    }
    for (i, b) in p.bodies.iter().enumerate() {
        let at = |f: &str| format!("bodies[{i}].{f}");
        let d_ini = deg[&b.id];
        if let (Some(lo), Some(hi)) = (b.deg_min, b.deg_max)
            && lo > hi
        {
            return Err(ctx.err_at(
                &at("deg_min"),
                ErrorKind::Contradiction,
                format!("deg_min = {lo} is greater than deg_max = {hi}"),
            ));
        }
        if let Some(hi) = b.deg_max
            && hi < d_ini
        {
            return Err(ctx.err_at(
                &at("deg_max"),
                ErrorKind::Contradiction,
                format!(
                    "deg_max = {hi}, but body {:?} already has {d_ini} prescribed joints",
                    b.name
                ),
            ));
        }
        if let Some(lo) = b.deg_min
            && lo > n_max - 1
        {
            return Err(ctx.err_at(
                &at("deg_min"),
                ErrorKind::Contradiction,
                format!(
                    "deg_min = {lo}, but with at most {n_max} links a link has at most {} joints",
                    n_max - 1
                ),
            ));
        }
        match &b.role {
            BodyRole::Guided(task) => {
                if task.d_min > task.d_max {
                    return Err(ctx.err_at(
                        &at("d_min"),
                        ErrorKind::Contradiction,
                        format!(
                            "d_min = {} is greater than d_max = {}{}",
                            task.d_min,
                            task.d_max,
                            if !ctx.spans.contains(&at("d_max")) {
                                " (the default, max(d_min, precision_positions - 1))"
                            } else {
                                ""
                            }
                        ),
                    ));
                }
                if let Some(&d) = dist.get(&b.id)
                    && d < task.d_min
                {
                    return Err(ctx.err_at(
                        &at("d_min"),
                        ErrorKind::Contradiction,
                        format!(
                            "d_min = {}, but the prescribed joints already put body {:?} at \
                             distance {d} from the ground",
                            task.d_min, b.name
                        ),
                    ));
                }
            }
            BodyRole::Actuator { .. } if d_ini == 0 => {
                return Err(ctx.err_at(
                    &at("role"),
                    ErrorKind::InvalidValue,
                    format!(
                        "actuator {:?} carries no joint: an actuator is a one-node body that \
                         carries an input joint (add a [[joints]] entry with input = true)",
                        b.name
                    ),
                ));
            }
            BodyRole::Output(_) => output_pivot(ctx, p, b, &at("role"))?,
            _ => {}
        }
    }
    Ok(())
}

/// An output link turns about a prescribed revolute joint to the ground that no motor
/// drives (the input is elsewhere: the output follows it).
fn output_pivot(ctx: &Ctx<'_>, p: &Problem, b: &Body, at: &str) -> Result<(), ProblemError> {
    let Some(j) = p.output_pivot(b.id) else {
        return Err(ctx.err_at(
            at,
            ErrorKind::Contradiction,
            format!(
                "output {:?} has no prescribed joint to the ground: a function-generation output \
                 turns about a fixed pivot (add a [[joints]] entry joining it to the ground)",
                b.name
            ),
        ));
    };
    if j.kind != linksyn_topology::JointType::Revolute || j.is_input {
        return Err(ctx.err_at(
            at,
            ErrorKind::Contradiction,
            format!(
                "output {:?} turns about joint {:?}, which must be a revolute joint that is not an \
                 input (the output follows the input)",
                b.name, j.name
            ),
        ));
    }
    Ok(())
}

fn forbidden(ctx: &Ctx<'_>, p: &mut Problem) -> Result<(), ProblemError> {
    let mut out: Vec<[u32; 2]> = Vec::new();
    for (i, pair) in p.constraints.forbidden_joints.iter().enumerate() {
        let at = format!("constraints.forbidden_joints[{i}]");
        for (k, b) in pair.iter().enumerate() {
            if p.body(*b).is_none() {
                return Err(ctx.err_at(
                    &format!("{at}[{k}]"),
                    ErrorKind::UnknownBody,
                    format!("no body has id {b} (bodies: {})", body_list(p)),
                ));
            }
        }
        if pair[0] == pair[1] {
            return Err(ctx.err_at(
                &at,
                ErrorKind::InvalidValue,
                format!(
                    "expected two different bodies, found body {} twice",
                    pair[0]
                ),
            ));
        }
        let key = [pair[0].min(pair[1]), pair[0].max(pair[1])];
        if let Some(j) = p
            .joints
            .iter()
            .find(|j| [j.bodies[0].min(j.bodies[1]), j.bodies[0].max(j.bodies[1])] == key)
        {
            return Err(ctx.err_at(
                &at,
                ErrorKind::Contradiction,
                format!(
                    "bodies {} and {} may not be joined, but joint {:?} joins them",
                    key[0], key[1], j.name
                ),
            ));
        }
        if !out.contains(&key) {
            out.push(key);
        }
    }
    p.constraints.forbidden_joints = out;
    Ok(())
}

fn polygon(ctx: &Ctx<'_>, poly: &[[f64; 2]]) -> Result<(), ProblemError> {
    let at = "allowed_space.polygon";
    match geometry::check_simple_polygon(poly) {
        Ok(()) => Ok(()),
        Err(PolygonDefect::TooFewVertices(n)) => Err(ctx.err_at(
            at,
            ErrorKind::BadPolygon,
            format!("expected a polygon with at least 3 vertices, found {n}"),
        )),
        Err(PolygonDefect::RepeatedVertex(i, j)) => Err(ctx
            .err_at(
                &format!("{at}[{j}]"),
                ErrorKind::BadPolygon,
                format!(
                    "vertex {j} {:?} repeats vertex {i}; the vertices of a polygon must be distinct",
                    poly[j]
                ),
            )
            .with_help(if i == 0 && j == poly.len() - 1 {
                "the polygon is closed implicitly: do not repeat the first vertex at the end"
            } else {
                "remove the repeated vertex"
            })),
        Err(PolygonDefect::Crossing(i, j)) => {
            let n = poly.len();
            Err(ctx.err_at(
                &format!("{at}[{i}]"),
                ErrorKind::BadPolygon,
                format!(
                    "the polygon intersects itself: edge {i}-{} ({:?} to {:?}) meets edge {j}-{} \
                     ({:?} to {:?}); expected a simple polygon",
                    (i + 1) % n,
                    poly[i],
                    poly[(i + 1) % n],
                    (j + 1) % n,
                    poly[j],
                    poly[(j + 1) % n]
                ),
            ))
        }
    }
}

fn warnings(ctx: &Ctx<'_>, p: &Problem) -> Vec<Warning> {
    let mut w = Vec::new();
    let warn = |path: &str, msg: String| ctx.src.warning(ctx.spans.get(path), path, msg);
    let tol = 1e-9 * p.characteristic_length().max(1.0);
    if p.guided_bodies().is_empty() && p.output_bodies().is_empty() {
        w.push(warn(
            "bodies",
            "no body has role \"guided\" or \"output\": the problem has no kinematic task".into(),
        ));
    }
    let inputs = p.input_joints().len();
    if inputs == 0 {
        w.push(warn(
            "joints",
            "no joint has input = true: the input joint will have to be chosen later".into(),
        ));
    } else if inputs < p.atlas.dof as usize {
        w.push(warn(
            "joints",
            format!(
                "{inputs} input joint(s) for {} DOF: the mechanisms cannot be driven through \
                 their positions, so the motion analysis will report every solution not \
                 analysed (make one input joint per degree of freedom)",
                p.atlas.dof
            ),
        ));
    }
    for (i, b) in p.bodies.iter().enumerate() {
        let Some(task) = b.task() else { continue };
        if task.displacements[0] != [0.0, 0.0] {
            w.push(warn(
                &format!("bodies[{i}].displacements[0]"),
                format!(
                    "the first displacement is {:?}, not [0, 0]: displacements are measured from \
                     the reference position",
                    task.displacements[0]
                ),
            ));
        }
        if let Some(r) = &task.rotations
            && r[0] != 0.0
        {
            w.push(warn(
                &format!("bodies[{i}].rotations_deg[0]"),
                format!(
                    "the first rotation is {}°, not 0: rotations are measured from the reference \
                     position",
                    r[0].to_degrees()
                ),
            ));
        }
        if let Some(poly) = &p.allowed_space {
            for (k, q) in task.positions().iter().enumerate() {
                if !geometry::contains(poly, *q, tol) {
                    w.push(warn(
                        &format!("bodies[{i}].displacements[{k}]"),
                        format!(
                            "guided node {} of {:?} is outside the allowed space at precision \
                             position {k}: ({:.4}, {:.4}) is {:.4} {} from it",
                            task.node,
                            b.name,
                            q[0],
                            q[1],
                            geometry::distance_to_boundary(*q, poly),
                            p.units
                        ),
                    ));
                }
            }
        }
    }
    if let Some(poly) = &p.allowed_space {
        for (i, j) in p.joints.iter().enumerate() {
            if !geometry::contains(poly, j.location, tol) {
                w.push(warn(
                    &format!("joints[{i}].location"),
                    format!(
                        "joint {:?} is outside the allowed space: ({:.4}, {:.4}) is {:.4} {} from it",
                        j.name,
                        j.location[0],
                        j.location[1],
                        geometry::distance_to_boundary(j.location, poly),
                        p.units
                    ),
                ));
            }
        }
    }
    w
}
