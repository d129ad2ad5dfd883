//! Reading the document into the model: field names, types, lengths, ranges and finiteness.
//! Checks that involve several fields (ids, references, contradictions, the polygon) are in
//! [`super::validate`].

use linksyn_topology::JointType;

use super::error::{ErrorKind, ProblemError, WithHelp};
use super::function;
use super::model::{
    AtlasSettings, Body, BodyRole, BranchBudget, Constraints, GuidedTask, Joint, NAMED_ATLASES,
    Optimizer, Problem, SizingSettings,
};
use super::reader::{Ctx, Field, TableView, suggest};
use super::{MAX_LINKS, MAX_PRECISION_POSITIONS, MIN_PRECISION_POSITIONS};

const ROOT_FIELDS: &[&str] = &[
    "problem",
    "bodies",
    "joints",
    "allowed_space",
    "atlas",
    "constraints",
    "sizing",
];
const PROBLEM_FIELDS: &[&str] = &["name", "units", "precision_positions", "description"];
const BODY_FIELDS: &[&str] = &[
    "id",
    "name",
    "role",
    "deg_min",
    "deg_max",
    "node",
    "reference",
    "displacements",
    "rotations_deg",
    "d_min",
    "d_max",
    "function",
    "x_range",
    "rotation_range_deg",
];
const GUIDED_ONLY: &[&str] = &["node", "reference", "displacements", "d_min", "d_max"];
const ROLES: &[&str] = &["ground", "guided", "actuator", "part", "output"];
const JOINT_FIELDS: &[&str] = &[
    "id",
    "name",
    "kind",
    "bodies",
    "location",
    "input",
    "float_radius",
    "direction_deg",
    "strokes",
];
const JOINT_KINDS: &[&str] = &["revolute", "prismatic", "flexible_hinge", "clamped"];
const SPACE_FIELDS: &[&str] = &["polygon"];
const ATLAS_FIELDS: &[&str] = &["name", "dof", "joint_types", "max_links"];
const CONSTRAINT_FIELDS: &[&str] = &["forbidden_joints", "pseudo_isomorphism", "max_occurrences"];
const SIZING_FIELDS: &[&str] = &[
    "seed",
    "individuals_per_variable",
    "generations",
    "crossover",
    "mutation",
    "lambda_max",
    "delta_deg",
    "optimizer",
    "pivot_box",
    "rotation_bounds_deg",
    "bounds",
    "max_combinations",
    "restarts",
    "branch_budget",
];
const OPTIMIZERS: &[&str] = &["ga", "de"];
const BRANCH_BUDGETS: &[&str] = &["each", "split", "race"];

/// Reads the whole document. `ctx.spans` records where every field was found.
pub(crate) fn read(ctx: &Ctx<'_>, doc: &toml_edit::Table) -> Result<Problem, ProblemError> {
    let root = TableView::root(ctx, doc);
    root.check_fields(ROOT_FIELDS)?;

    let header = root.require(
        "problem",
        "a [problem] table with name and precision_positions",
    )?;
    let header = header.table("a [problem] table")?;
    header.check_fields(PROBLEM_FIELDS)?;
    let name = header
        .require("name", "the problem's name, a string")?
        .name()?;
    let units = match header.get("units") {
        Some(f) => f.name()?,
        None => "m".to_string(),
    };
    if let Some(f) = header.get("description") {
        f.string()?;
    }
    let npp = header
        .require(
            "precision_positions",
            "the number of precision positions, an integer",
        )?
        .int_in(
            MIN_PRECISION_POSITIONS as i64,
            MAX_PRECISION_POSITIONS as i64,
            &format!(
                "an integer in {MIN_PRECISION_POSITIONS}..={MAX_PRECISION_POSITIONS} (the \
                 precision-position modules solve {MIN_PRECISION_POSITIONS} to \
                 {MAX_PRECISION_POSITIONS} positions)"
            ),
        )? as usize;

    let body_tables = root
        .require("bodies", "the prescribed bodies, as [[bodies]] entries")?
        .tables("an array of tables ([[bodies]] entries)")?;
    let sampling = input_sampling(&body_tables, npp)?;
    let bodies = body_tables
        .iter()
        .map(|t| read_body(t, npp, sampling.as_ref()))
        .collect::<Result<Vec<_>, _>>()?;

    let joints = match root.get("joints") {
        Some(f) => f
            .tables("an array of tables ([[joints]] entries)")?
            .iter()
            .map(read_joint)
            .collect::<Result<Vec<_>, _>>()?,
        None => Vec::new(),
    };

    let allowed_space = match root.get("allowed_space") {
        Some(f) => {
            let t = f.table("an [allowed_space] table")?;
            t.check_fields(SPACE_FIELDS)?;
            Some(
                t.require("polygon", "the polygon's vertices [[x, y], ...]")?
                    .points()?,
            )
        }
        None => None,
    };

    let atlas = read_atlas(
        &root
            .require("atlas", "an [atlas] table (name or dof, and max_links)")?
            .table("a table")?,
    )?;

    let constraints = match root.get("constraints") {
        Some(f) => read_constraints(&f.table("a [constraints] table")?)?,
        None => Constraints::default(),
    };

    let sizing = match root.get("sizing") {
        Some(f) => read_sizing(&f.table("a [sizing] table")?)?,
        None => SizingSettings::default(),
    };

    Ok(Problem {
        name,
        units,
        precision_positions: npp,
        bodies,
        joints,
        allowed_space,
        atlas,
        constraints,
        sizing,
    })
}

/// The sampling of x of function generation: from the one actuator with `x_range`.
fn input_sampling(
    tables: &[TableView<'_, '_>],
    npp: usize,
) -> Result<Option<function::InputSampling>, ProblemError> {
    let mut found = None;
    for t in tables {
        if t.get("role").and_then(|r| r.string().ok()).as_deref() != Some("actuator") {
            continue;
        }
        if let Some(s) = function::input_sampling(t, npp)? {
            if found.is_some() {
                let f = t.get("x_range").expect("read above");
                return Err(f.error(
                    ErrorKind::Contradiction,
                    "a second actuator with x_range: the functions of one problem share one input",
                ));
            }
            found = Some(s);
        }
    }
    Ok(found)
}

/// One of `choices`, with a suggestion when it is none of them.
fn choice<'k>(f: &Field<'_, '_>, choices: &[&'k str], what: &str) -> Result<&'k str, ProblemError> {
    let s = f.string()?;
    if let Some(c) = choices.iter().find(|c| **c == s) {
        return Ok(c);
    }
    let mut e = f.invalid(format!(
        "unknown {what} {s:?}; expected one of {}",
        choices
            .iter()
            .map(|c| format!("{c:?}"))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    if let Some(sug) = suggest(&s, choices) {
        e = e.with_help(format!("did you mean {sug:?}?"));
    }
    Err(e)
}

/// A list with one entry per precision position.
fn per_position<'a, 's, T>(
    f: &Field<'a, 's>,
    npp: usize,
    read: impl Fn(&Field<'a, 's>) -> Result<T, ProblemError>,
    what: &str,
) -> Result<Vec<T>, ProblemError> {
    let el = f.elements(&format!("an array of {what}, one per precision position"))?;
    if el.len() != npp {
        return Err(f.error(
            ErrorKind::WrongLength,
            format!(
                "expected {npp} positions (precision_positions = {npp}), found {}",
                el.len()
            ),
        ));
    }
    el.iter().map(read).collect()
}

fn read_body(
    t: &TableView<'_, '_>,
    npp: usize,
    sampling: Option<&function::InputSampling>,
) -> Result<Body, ProblemError> {
    t.check_fields(BODY_FIELDS)?;
    let id = t
        .require("id", "the body's id, a non-negative integer")?
        .id()?;
    let name = t.require("name", "the body's name, a string")?.name()?;
    let role_field = t.require(
        "role",
        "the body's role: \"ground\", \"guided\", \"actuator\" or \"part\"",
    )?;
    let role_name = choice(&role_field, ROLES, "role")?;

    // Fields that only make sense for some roles.
    for key in BODY_FIELDS {
        let owners = match *key {
            "rotations_deg" => "\"guided\", \"actuator\" or \"output\"",
            "rotation_range_deg" => "\"actuator\" or \"output\"",
            "x_range" => "\"actuator\"",
            "function" => "\"output\"",
            k if GUIDED_ONLY.contains(&k) => "\"guided\"",
            _ => continue,
        };
        if !owners.contains(&format!("{role_name:?}"))
            && let Some(f) = t.get(key)
        {
            return Err(f.error(
                ErrorKind::UnknownField,
                format!(
                    "field `{key}` is not allowed for a body with role {role_name:?} (it belongs \
                     to role {owners})"
                ),
            ));
        }
    }

    let rotations = |f: Field<'_, '_>| -> Result<Vec<f64>, ProblemError> {
        let deg = per_position(&f, npp, Field::number, "rotations in degrees")?;
        Ok(deg.into_iter().map(f64::to_radians).collect())
    };

    let role = match role_name {
        "ground" => BodyRole::Ground,
        "part" => BodyRole::Part,
        "actuator" => BodyRole::Actuator {
            rotations: match function::input_sampling(t, npp)? {
                Some(s) => Some(s.rotations()),
                None => t.get("rotations_deg").map(rotations).transpose()?,
            },
        },
        "output" => BodyRole::Output(function::output_task(t, npp, sampling, rotations)?),
        _ => {
            let node = t
                .require("node", "the name of the guided node, a string")?
                .name()?;
            let reference = t
                .require(
                    "reference",
                    "the guided node's coordinates in the reference position [x, y]",
                )?
                .point()?;
            let displacements = per_position(
                &t.require(
                    "displacements",
                    "the guided node's displacements [[dx, dy], ...]",
                )?,
                npp,
                Field::point,
                "displacements [dx, dy]",
            )?;
            let rotations = t.get("rotations_deg").map(rotations).transpose()?;
            let d_min = match t.get("d_min") {
                Some(f) => f.count(1)?,
                None => 2,
            };
            let d_max = match t.get("d_max") {
                Some(f) => f.count(1)?,
                None => d_min.max(npp - 1),
            };
            BodyRole::Guided(GuidedTask {
                node,
                reference,
                displacements,
                rotations,
                d_min,
                d_max,
            })
        }
    };
    let deg_min = t.get("deg_min").map(|f| f.count(0)).transpose()?;
    let deg_max = t.get("deg_max").map(|f| f.count(0)).transpose()?;
    Ok(Body {
        id,
        name,
        role,
        deg_min,
        deg_max,
    })
}

fn joint_kind(f: &Field<'_, '_>) -> Result<JointType, ProblemError> {
    Ok(match choice(f, JOINT_KINDS, "joint kind")? {
        "revolute" => JointType::Revolute,
        "prismatic" => JointType::Prismatic,
        "flexible_hinge" => JointType::FlexibleHinge,
        _ => JointType::Clamped,
    })
}

fn read_joint(t: &TableView<'_, '_>) -> Result<Joint, ProblemError> {
    t.check_fields(JOINT_FIELDS)?;
    let id = t
        .require("id", "the joint's id, a non-negative integer")?
        .id()?;
    let name = match t.get("name") {
        Some(f) => f.name()?,
        None => format!("E{id}"),
    };
    let kind = joint_kind(&t.require("kind", "the joint kind, e.g. \"revolute\"")?)?;
    let bf = t.require("bodies", "the ids of the two bodies it joins, [a, b]")?;
    let el = bf.elements("the ids of the two bodies it joins, [a, b]")?;
    if el.len() != 2 {
        return Err(bf.error(
            ErrorKind::WrongLength,
            format!(
                "expected the ids of exactly 2 bodies [a, b], found {} elements",
                el.len()
            ),
        ));
    }
    let bodies = [el[0].id()?, el[1].id()?];
    let location = t
        .require(
            "location",
            "the joint's coordinates in the reference position [x, y]",
        )?
        .point()?;
    let is_input = match t.get("input") {
        Some(f) => f.bool()?,
        None => false,
    };
    let float_radius = t
        .get("float_radius")
        .map(|f| {
            let r = f.number()?;
            if r <= 0.0 {
                return Err(f.error(
                    ErrorKind::OutOfRange,
                    format!(
                        "expected a positive radius (problem units) within which the joint \
                         may float, found {r}"
                    ),
                ));
            }
            Ok(r)
        })
        .transpose()?;
    let direction = t
        .get("direction_deg")
        .map(|f| {
            let d = f.number()?;
            if d.abs() > 360.0 {
                return Err(f.error(
                    ErrorKind::OutOfRange,
                    format!(
                        "expected the guide's direction in degrees within [-360, 360], found {d}"
                    ),
                ));
            }
            Ok(d.to_radians())
        })
        .transpose()?;
    // Their count and meaning are checked with the problem (`validate::prescribed_strokes`).
    let strokes = t
        .get("strokes")
        .map(|f| {
            f.elements("the block's strokes, one per precision position (problem units)")?
                .iter()
                .map(Field::number)
                .collect::<Result<Vec<f64>, _>>()
        })
        .transpose()?;
    Ok(Joint {
        id,
        name,
        kind,
        bodies,
        location,
        is_input,
        float_radius,
        direction,
        strokes,
    })
}

fn read_atlas(t: &TableView<'_, '_>) -> Result<AtlasSettings, ProblemError> {
    t.check_fields(ATLAS_FIELDS)?;
    let names: Vec<&str> = NAMED_ATLASES.iter().map(|a| a.0).collect();
    let named = match t.get("name") {
        Some(f) => {
            let n = choice(&f, &names, "atlas")?;
            NAMED_ATLASES.iter().find(|a| a.0 == n)
        }
        None => None,
    };
    let dof = match (t.get("dof"), named) {
        (Some(f), named) => {
            let d = f.int_in(1, 3, "a number of degrees of freedom in 1..=3")? as u32;
            if let Some(a) = named
                && a.1 != d
            {
                return Err(f.error(
                    ErrorKind::Contradiction,
                    format!(
                        "dof = {d} contradicts atlas {:?}, which has {} DOF",
                        a.0, a.1
                    ),
                ));
            }
            d
        }
        (None, Some(a)) => a.1,
        (None, None) => {
            return Err(t.ctx.err(
                t.span.clone(),
                "atlas.name",
                ErrorKind::MissingField,
                format!(
                    "missing field `name` or `dof` in `atlas`: expected a named atlas ({}) or an \
                     explicit dof",
                    names.join(", ")
                ),
            ));
        }
    };
    let joint_types = read_joint_types(t, named)?;
    let max_links = read_max_links(t, dof)?;
    Ok(AtlasSettings {
        name: named.map(|a| a.0.to_string()),
        dof,
        max_links,
        joint_types,
    })
}

/// `atlas.joint_types`: revolute among them, as the named atlas has them if one is named.
fn read_joint_types(
    t: &TableView<'_, '_>,
    named: Option<&(&str, u32, &[JointType])>,
) -> Result<Vec<JointType>, ProblemError> {
    let types = match (t.get("joint_types"), named) {
        (Some(f), named) => {
            let mut v = Vec::new();
            for e in f.elements("an array of joint kinds, e.g. [\"revolute\"]")? {
                let k = joint_kind(&e)?;
                if !v.contains(&k) {
                    v.push(k);
                }
            }
            if !v.contains(&JointType::Revolute) {
                return Err(f.invalid(
                    "expected the joint types to include \"revolute\" (every loop needs at least \
                     two revolute joints)",
                ));
            }
            if let Some(a) = named {
                let mut x = v.clone();
                let mut y = a.2.to_vec();
                x.sort();
                y.sort();
                if x != y {
                    return Err(f.error(
                        ErrorKind::Contradiction,
                        format!(
                            "joint_types contradicts atlas {:?}, whose joints are [{}]",
                            a.0,
                            a.2.iter()
                                .map(|j| format!("{:?}", j.name()))
                                .collect::<Vec<_>>()
                                .join(", ")
                        ),
                    ));
                }
            }
            v
        }
        (None, Some(a)) => a.2.to_vec(),
        (None, None) => vec![JointType::Revolute],
    };
    Ok(types)
}

/// `atlas.max_links`: within the supported size, and a link count some closed chain of
/// `dof` degrees of freedom has.
fn read_max_links(t: &TableView<'_, '_>, dof: u32) -> Result<usize, ProblemError> {
    let mf = t.require("max_links", "the largest number of links, an integer")?;
    let max_links = mf.count(2)?;
    if max_links > MAX_LINKS {
        return Err(mf.error(
            ErrorKind::TooLarge,
            format!(
                "max_links = {max_links} is too large: at most {MAX_LINKS} links are supported (the \
                 atlas of 1-DOF chains already has 6856 chains at 12 links, and the subgraph search \
                 grows with it)"
            ),
        ));
    }
    // A closed chain has at least as many joints as links: (3(N-1)-F)/2 >= N, N >= F + 3.
    let smallest = dof as usize + 3;
    let twice = 3 * (max_links as i64 - 1) - dof as i64;
    if twice < 0 || twice % 2 != 0 || max_links < smallest {
        let fits: Vec<String> = (smallest..=MAX_LINKS)
            .filter(|n| {
                let t = 3 * (*n as i64 - 1) - dof as i64;
                t >= 0 && t % 2 == 0
            })
            .map(|n| n.to_string())
            .collect();
        let msg = if twice >= 0 && twice % 2 == 0 {
            format!(
                "no closed {dof}-DOF chain has {max_links} links: a closed chain has at least as \
                 many joints as links, J = (3(N-1)-F)/2 >= N, so N >= F + 3 = {smallest}"
            )
        } else {
            let why = if twice < 0 { "is negative" } else { "is odd" };
            format!(
                "no {dof}-DOF chain has {max_links} links: the joint count J = (3(N-1)-F)/2 needs \
                 3(N-1)-F even and non-negative, and 3*{}-{dof} = {twice} {why}",
                max_links - 1
            )
        };
        return Err(mf.error(ErrorKind::LinkCount, msg).with_help(format!(
            "with {dof} DOF, max_links must be one of {}",
            fits.join(", ")
        )));
    }
    Ok(max_links)
}

fn read_constraints(t: &TableView<'_, '_>) -> Result<Constraints, ProblemError> {
    t.check_fields(CONSTRAINT_FIELDS)?;
    let mut c = Constraints::default();
    if let Some(f) = t.get("forbidden_joints") {
        for pair in f.elements("an array of body-id pairs [[a, b], ...]")? {
            let el = pair.elements("a pair of body ids [a, b]")?;
            if el.len() != 2 {
                return Err(pair.error(
                    ErrorKind::WrongLength,
                    format!(
                        "expected a pair of body ids [a, b], found {} elements",
                        el.len()
                    ),
                ));
            }
            c.forbidden_joints.push([el[0].id()?, el[1].id()?]);
        }
    }
    if let Some(f) = t.get("pseudo_isomorphism") {
        c.pseudo_isomorphism = f.bool()?;
    }
    if let Some(f) = t.get("max_occurrences") {
        c.max_occurrences = Some(f.count(1)?);
    }
    Ok(c)
}

fn probability(f: &Field<'_, '_>) -> Result<f64, ProblemError> {
    let p = f.number()?;
    if !(0.0..=1.0).contains(&p) {
        return Err(f.error(
            ErrorKind::OutOfRange,
            format!("expected a probability in [0, 1], found {p}"),
        ));
    }
    Ok(p)
}

fn read_sizing(t: &TableView<'_, '_>) -> Result<SizingSettings, ProblemError> {
    t.check_fields(SIZING_FIELDS)?;
    let mut s = SizingSettings::default();
    if let Some(f) = t.get("seed") {
        s.seed = f.int_in(0, i64::MAX, "a non-negative integer seed")? as u64;
    }
    if let Some(f) = t.get("individuals_per_variable") {
        s.individuals_per_variable = f.count(1)?;
    }
    if let Some(f) = t.get("generations") {
        s.generations = f.count(1)?;
    }
    if let Some(f) = t.get("crossover") {
        s.crossover = probability(&f)?;
    }
    if let Some(f) = t.get("mutation") {
        s.mutation = probability(&f)?;
    }
    if let Some(f) = t.get("lambda_max") {
        let l = f.number()?;
        if l <= 0.0 {
            return Err(f.error(
                ErrorKind::OutOfRange,
                format!("expected a positive penalty, found {l}"),
            ));
        }
        s.lambda_max = l;
    }
    if let Some(f) = t.get("delta_deg") {
        let d = f.number()?;
        if !(0.0..90.0).contains(&d) {
            return Err(f.error(
                ErrorKind::OutOfRange,
                format!("expected a margin in [0, 90) degrees, found {d}"),
            ));
        }
        s.delta = d.to_radians();
    }
    if let Some(f) = t.get("optimizer") {
        s.optimizer = match choice(&f, OPTIMIZERS, "optimizer")? {
            "de" => Optimizer::DifferentialEvolution,
            _ => Optimizer::Genetic,
        };
    }
    if let Some(f) = t.get("pivot_box") {
        let pts = f.points()?;
        if pts.len() != 2 || pts[0][0] >= pts[1][0] || pts[0][1] >= pts[1][1] {
            return Err(f.invalid(
                "expected [[xmin, ymin], [xmax, ymax]] with xmin < xmax and ymin < ymax",
            ));
        }
        s.pivot_box = Some([pts[0], pts[1]]);
    }
    if let Some(f) = t.get("rotation_bounds_deg") {
        let r = f.point()?;
        if r[0] >= r[1] {
            return Err(f.invalid(format!(
                "expected [low, high] with low < high, found [{}, {}]",
                r[0], r[1]
            )));
        }
        s.rotation_bounds = [r[0].to_radians(), r[1].to_radians()];
    }
    if let Some(f) = t.get("bounds") {
        let b = f.table("a table of variable bounds, e.g. \"P5.x\" = [20.0, 21.0]")?;
        for key in b.keys() {
            let v = b.get(&key).expect("listed key").point()?;
            if v[0] >= v[1] {
                return Err(b.get(&key).expect("listed key").invalid(format!(
                    "expected [low, high] with low < high, found [{}, {}]",
                    v[0], v[1]
                )));
            }
            s.variable_bounds.push((key, v));
        }
    }
    if let Some(f) = t.get("max_combinations") {
        s.max_combinations = Some(f.count(1)?);
    }
    if let Some(f) = t.get("restarts") {
        s.restarts = f.count(1)?;
    }
    if let Some(f) = t.get("branch_budget") {
        s.branch_budget = match choice(&f, BRANCH_BUDGETS, "branch budget")? {
            "each" => BranchBudget::Each,
            "split" => BranchBudget::Split,
            _ => BranchBudget::Race,
        };
    }
    Ok(s)
}
