//! One test per error kind: the kind, the field path, the line and column, and the message.
//!
//! Every test edits one line of `BASE` (a valid three-position four-bar problem); line
//! numbers in the assertions refer to `BASE`'s lines, listed in its comment.

use linksyn_synthesis::problem::{ErrorKind, ProblemError, parse};

/// Lines: 1 [problem], 2 name, 3 precision_positions, 5 [[bodies]] (ground), 6 id, 7 name,
/// 8 role, 10 [[bodies]] (coupler), 11 id, 12 name, 13 role, 14 node, 15 reference,
/// 16 displacements, 17 rotations_deg, 19 [[bodies]] (crank), 20 id, 21 name, 22 role,
/// 24 [[joints]], 25 id, 26 kind, 27 bodies, 28 location, 29 input, 31 [allowed_space],
/// 32 polygon, 34 [atlas], 35 name, 36 max_links.
const BASE: &str = r#"[problem]
name = "t"
precision_positions = 3

[[bodies]]
id = 0
name = "ground"
role = "ground"

[[bodies]]
id = 1
name = "coupler"
role = "guided"
node = "P"
reference = [0.0, 0.0]
displacements = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.5]]
rotations_deg = [0.0, 10.0, 20.0]

[[bodies]]
id = 2
name = "crank"
role = "actuator"

[[joints]]
id = 3
kind = "revolute"
bodies = [0, 2]
location = [0.0, -1.0]
input = true

[allowed_space]
polygon = [[-5.0, -5.0], [5.0, -5.0], [5.0, 5.0], [-5.0, 5.0]]

[atlas]
name = "RigidOneDofR"
max_links = 4
"#;

/// BASE with line `line` (1-based) replaced by `text` (which may hold several lines or none).
fn edit(line: usize, text: &str) -> String {
    let mut lines: Vec<&str> = BASE.lines().collect();
    assert!(line >= 1 && line <= lines.len());
    lines[line - 1] = text;
    let mut s = lines.join("\n");
    s.push('\n');
    s
}

fn err(src: &str) -> ProblemError {
    match parse(src, "t.toml") {
        Ok((p, _)) => panic!("expected an error, parsed {p:#?}"),
        Err(e) => e,
    }
}

/// Checks kind, field, line, column; returns the error for message checks.
fn check(src: &str, kind: ErrorKind, field: &str, line: usize, column: usize) -> ProblemError {
    let e = err(src);
    assert_eq!(e.kind, kind, "{e}");
    assert_eq!(e.field, field, "{e}");
    assert_eq!((e.line(), e.column()), (line, column), "{e}");
    let prefix = if field.is_empty() {
        format!("t.toml:{line}:{column}: ")
    } else {
        format!("t.toml:{line}:{column}: {field}: ")
    };
    assert!(e.to_string().starts_with(&prefix), "{e}");
    e
}

#[test]
fn base_is_valid() {
    let (p, w) = parse(BASE, "t.toml").unwrap_or_else(|e| panic!("{e}"));
    assert!(w.is_empty(), "{w:?}");
    assert_eq!(p.bodies.len(), 3);
}

#[test]
fn toml_syntax() {
    let e = check(&edit(2, "name = \"t"), ErrorKind::Syntax, "", 2, 10);
    assert!(e.message.starts_with("invalid TOML: "), "{e}");
    let e = check(&edit(27, "bodies = [0, 2"), ErrorKind::Syntax, "", 28, 1);
    assert!(e.message.contains("invalid"), "{e}");
}

#[test]
fn missing_field() {
    // The error points at the [[bodies]] header of the body that lacks it.
    let e = check(
        &edit(14, ""),
        ErrorKind::MissingField,
        "bodies[1].node",
        10,
        1,
    );
    assert_eq!(
        e.to_string(),
        "t.toml:10:1: bodies[1].node: missing field `node` in `bodies[1]`: expected the name of \
         the guided node, a string"
    );
    check(
        &edit(36, ""),
        ErrorKind::MissingField,
        "atlas.max_links",
        34,
        1,
    );
    check(
        &edit(3, ""),
        ErrorKind::MissingField,
        "problem.precision_positions",
        1,
        1,
    );
}

#[test]
fn unknown_field_with_suggestion() {
    let e = check(
        &edit(16, "displacement = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.5]]"),
        ErrorKind::UnknownField,
        "bodies[1].displacement",
        16,
        1,
    );
    assert_eq!(e.help.as_deref(), Some("did you mean `displacements`?"));
    assert!(
        e.message
            .starts_with("unknown field `displacement`; expected one of `id`, `name`")
    );
    assert!(
        e.to_string()
            .ends_with("\n  help: did you mean `displacements`?"),
        "{e}"
    );

    let e = check(
        &edit(34, "[atlass]"),
        ErrorKind::UnknownField,
        "atlass",
        34,
        2,
    );
    assert_eq!(e.help.as_deref(), Some("did you mean `atlas`?"));

    let e = check(
        &edit(29, "  inptu = true"),
        ErrorKind::UnknownField,
        "joints[0].inptu",
        29,
        3,
    );
    assert_eq!(e.help.as_deref(), Some("did you mean `input`?"));

    // No suggestion for something far from every name.
    let e = check(
        &edit(29, "colour = 1"),
        ErrorKind::UnknownField,
        "joints[0].colour",
        29,
        1,
    );
    assert_eq!(e.help, None);

    // A known field in the wrong kind of body.
    let e = check(
        &edit(22, "role = \"actuator\"\nd_min = 2"),
        ErrorKind::UnknownField,
        "bodies[2].d_min",
        23,
        9,
    );
    assert!(
        e.message
            .contains("not allowed for a body with role \"actuator\""),
        "{e}"
    );

    // An unknown value of a closed set gets a suggestion too.
    let e = check(
        &edit(13, "role = \"guidd\""),
        ErrorKind::InvalidValue,
        "bodies[1].role",
        13,
        8,
    );
    assert_eq!(e.help.as_deref(), Some("did you mean \"guided\"?"));
    let e = check(
        &edit(26, "kind = \"revolut\""),
        ErrorKind::InvalidValue,
        "joints[0].kind",
        26,
        8,
    );
    assert_eq!(e.help.as_deref(), Some("did you mean \"revolute\"?"));
    let e = check(
        &edit(35, "name = \"RigidOneDof\""),
        ErrorKind::InvalidValue,
        "atlas.name",
        35,
        8,
    );
    assert_eq!(e.help.as_deref(), Some("did you mean \"RigidOneDofR\"?"));
    let e = check(
        &edit(36, "max_links = 4\n[sizing]\nbranch_budget = \"rase\""),
        ErrorKind::InvalidValue,
        "sizing.branch_budget",
        38,
        17,
    );
    assert_eq!(e.help.as_deref(), Some("did you mean \"race\"?"));
}

#[test]
fn branch_budget_values() {
    use linksyn_synthesis::problem::BranchBudget;
    let with = |v: &str| {
        let src = edit(
            36,
            &format!("max_links = 4\n[sizing]\nbranch_budget = \"{v}\""),
        );
        parse(&src, "t.toml").unwrap().0.sizing.branch_budget
    };
    assert_eq!(with("each"), BranchBudget::Each);
    assert_eq!(with("split"), BranchBudget::Split);
    assert_eq!(with("race"), BranchBudget::Race);
    assert_eq!(
        parse(BASE, "t.toml").unwrap().0.sizing.branch_budget,
        BranchBudget::Race
    );
}

#[test]
fn wrong_type() {
    let e = check(
        &edit(15, "reference = [\"0\", 0.0]"),
        ErrorKind::WrongType,
        "bodies[1].reference[0]",
        15,
        14,
    );
    assert_eq!(e.message, "expected a number, found the string \"0\"");
    let e = check(
        &edit(3, "precision_positions = 3.0"),
        ErrorKind::WrongType,
        "problem.precision_positions",
        3,
        23,
    );
    assert_eq!(
        e.help.as_deref(),
        Some("write it without a decimal point: 3")
    );
    check(
        &edit(29, "input = \"yes\""),
        ErrorKind::WrongType,
        "joints[0].input",
        29,
        9,
    );
}

#[test]
fn positions_of_the_wrong_length() {
    let e = check(
        &edit(16, "displacements = [[0.0, 0.0], [1.0, 0.0]]"),
        ErrorKind::WrongLength,
        "bodies[1].displacements",
        16,
        17,
    );
    assert_eq!(
        e.to_string(),
        "t.toml:16:17: bodies[1].displacements: expected 3 positions (precision_positions = 3), \
         found 2"
    );
    let e = check(
        &edit(17, "rotations_deg = [0.0, 10.0, 20.0, 30.0]"),
        ErrorKind::WrongLength,
        "bodies[1].rotations_deg",
        17,
        17,
    );
    assert_eq!(
        e.message,
        "expected 3 positions (precision_positions = 3), found 4"
    );
    let e = check(
        &edit(
            16,
            "displacements = [[0.0, 0.0], [1.0, 0.0, 3.0], [2.0, 0.5]]",
        ),
        ErrorKind::WrongLength,
        "bodies[1].displacements[1]",
        16,
        30,
    );
    assert_eq!(
        e.message,
        "expected a point [x, y] (2 numbers), found 3 elements"
    );
    check(
        &edit(27, "bodies = [0]"),
        ErrorKind::WrongLength,
        "joints[0].bodies",
        27,
        10,
    );
}

#[test]
fn nan_and_infinity() {
    let e = check(
        &edit(15, "reference = [nan, 0.0]"),
        ErrorKind::NonFinite,
        "bodies[1].reference[0]",
        15,
        14,
    );
    assert_eq!(e.message, "expected a finite number, found NaN");
    let e = check(
        &edit(
            32,
            "polygon = [[-5.0, -5.0], [inf, -5.0], [5.0, 5.0], [-5.0, 5.0]]",
        ),
        ErrorKind::NonFinite,
        "allowed_space.polygon[1][0]",
        32,
        27,
    );
    assert_eq!(e.message, "expected a finite number, found inf");
    check(
        &edit(17, "rotations_deg = [0.0, -inf, 20.0]"),
        ErrorKind::NonFinite,
        "bodies[1].rotations_deg[1]",
        17,
        23,
    );
}

#[test]
fn bad_polygons() {
    let e = check(
        &edit(32, "polygon = [[-5.0, -5.0], [5.0, -5.0]]"),
        ErrorKind::BadPolygon,
        "allowed_space.polygon",
        32,
        11,
    );
    assert_eq!(
        e.message,
        "expected a polygon with at least 3 vertices, found 2"
    );

    let e = check(
        &edit(
            32,
            "polygon = [[-5.0, -5.0], [5.0, -5.0], [5.0, 5.0], [-5.0, 5.0], [-5.0, -5.0]]",
        ),
        ErrorKind::BadPolygon,
        "allowed_space.polygon[4]",
        32,
        64,
    );
    assert!(
        e.message
            .starts_with("vertex 4 [-5.0, -5.0] repeats vertex 0"),
        "{e}"
    );
    assert_eq!(
        e.help.as_deref(),
        Some("the polygon is closed implicitly: do not repeat the first vertex at the end")
    );

    // A bow-tie: edge 0-1 crosses edge 2-3.
    let e = check(
        &edit(
            32,
            "polygon = [[-5.0, -5.0], [5.0, 5.0], [5.0, -5.0], [-5.0, 5.0]]",
        ),
        ErrorKind::BadPolygon,
        "allowed_space.polygon[0]",
        32,
        12,
    );
    assert!(
        e.message
            .starts_with("the polygon intersects itself: edge 0-1"),
        "{e}"
    );
    assert!(e.message.contains("meets edge 2-3"), "{e}");
}

#[test]
fn joint_naming_an_unknown_body() {
    let e = check(
        &edit(27, "bodies = [0, 7]"),
        ErrorKind::UnknownBody,
        "joints[0].bodies[1]",
        27,
        14,
    );
    assert_eq!(
        e.message,
        "joint \"E3\" names body 7, but no body has that id (bodies: 0, 1, 2)"
    );
    let e = check(
        &edit(27, "bodies = [2, 2]"),
        ErrorKind::InvalidValue,
        "joints[0].bodies",
        27,
        10,
    );
    assert_eq!(
        e.message,
        "expected two different bodies, found body 2 twice"
    );
}

#[test]
fn no_ground_or_two_grounds() {
    let e = check(
        &edit(8, "role = \"part\""),
        ErrorKind::Ground,
        "bodies",
        5,
        1,
    );
    assert!(e.message.starts_with("no body has role \"ground\""), "{e}");
    let e = check(
        &edit(22, "role = \"ground\""),
        ErrorKind::Ground,
        "bodies[2].role",
        22,
        8,
    );
    assert_eq!(
        e.message,
        "a second ground: body \"ground\" (bodies[0], line 5) is already the ground; exactly one is \
         allowed"
    );
}

#[test]
fn duplicate_ids() {
    let e = check(
        &edit(20, "id = 1"),
        ErrorKind::DuplicateId,
        "bodies[2].id",
        20,
        6,
    );
    assert!(
        e.message
            .starts_with("duplicate id 1: already used by body \"coupler\" (bodies[1], line 11)"),
        "{e}"
    );
    // Joints share the id space of the bodies.
    let e = check(
        &edit(25, "id = 2"),
        ErrorKind::DuplicateId,
        "joints[0].id",
        25,
        6,
    );
    assert!(e.message.contains("body \"crank\""), "{e}");
}

#[test]
fn contradictory_constraints() {
    let e = check(
        &edit(
            17,
            "rotations_deg = [0.0, 10.0, 20.0]\nd_min = 3\nd_max = 2",
        ),
        ErrorKind::Contradiction,
        "bodies[1].d_min",
        18,
        9,
    );
    assert_eq!(e.message, "d_min = 3 is greater than d_max = 2");
    // The default d_max is max(d_min, n_pp - 1), so d_min alone never contradicts it.
    // (six links, so that distance 3 exists at all.)
    let (p, _) = parse(
        &edit(17, "rotations_deg = [0.0, 10.0, 20.0]\nd_min = 3")
            .replace("max_links = 4", "max_links = 6"),
        "t.toml",
    )
    .unwrap();
    assert_eq!(p.body(1).unwrap().task().unwrap().d_max, 3);

    let e = check(
        &edit(8, "role = \"ground\"\ndeg_min = 3\ndeg_max = 2"),
        ErrorKind::Contradiction,
        "bodies[0].deg_min",
        9,
        11,
    );
    assert_eq!(e.message, "deg_min = 3 is greater than deg_max = 2");
    let e = check(
        &edit(8, "role = \"ground\"\ndeg_max = 0"),
        ErrorKind::Contradiction,
        "bodies[0].deg_max",
        9,
        11,
    );
    assert_eq!(
        e.message,
        "deg_max = 0, but body \"ground\" already has 1 prescribed joints"
    );

    // A guided body joined to the ground is at distance 1 < d_min = 2.
    let joined = format!(
        "{}\n[[joints]]\nid = 9\nkind = \"revolute\"\nbodies = [0, 1]\nlocation = [0.0, 0.0]\n",
        BASE.trim_end()
    );
    let e = check(&joined, ErrorKind::Contradiction, "bodies[1].d_min", 10, 1);
    assert!(e.message.contains("distance 1 from the ground"), "{e}");

    // A forbidden pair that is a prescribed joint.
    let forbidden = format!("{BASE}\n[constraints]\nforbidden_joints = [[2, 0]]\n");
    let e = check(
        &forbidden,
        ErrorKind::Contradiction,
        "constraints.forbidden_joints[0]",
        39,
        21,
    );
    assert_eq!(
        e.message,
        "bodies 0 and 2 may not be joined, but joint \"E3\" joins them"
    );
    let unknown = format!("{BASE}\n[constraints]\nforbidden_joints = [[1, 5]]\n");
    check(
        &unknown,
        ErrorKind::UnknownBody,
        "constraints.forbidden_joints[0][1]",
        39,
        25,
    );

    // A prismatic joint in a revolute-only atlas.
    let e = check(
        &edit(26, "kind = \"prismatic\""),
        ErrorKind::Contradiction,
        "joints[0].kind",
        26,
        8,
    );
    assert!(
        e.message
            .starts_with("a prismatic joint cannot occur in the atlas"),
        "{e}"
    );
    // An explicit dof that disagrees with the named atlas.
    check(
        &edit(35, "name = \"RigidOneDofR\"\ndof = 2"),
        ErrorKind::Contradiction,
        "atlas.dof",
        36,
        7,
    );
}

#[test]
fn precision_positions_out_of_range() {
    for (n, col) in [("6", 23), ("1", 23), ("-3", 23)] {
        let e = check(
            &edit(3, &format!("precision_positions = {n}")),
            ErrorKind::OutOfRange,
            "problem.precision_positions",
            3,
            col,
        );
        assert_eq!(
            e.message,
            format!(
                "expected an integer in 2..=5 (the precision-position modules solve 2 to 5 \
                 positions), found {n}"
            )
        );
    }
}

#[test]
fn link_count_that_does_not_fit_the_dof() {
    let e = check(
        &edit(36, "max_links = 7"),
        ErrorKind::LinkCount,
        "atlas.max_links",
        36,
        13,
    );
    assert_eq!(
        e.message,
        "no 1-DOF chain has 7 links: the joint count J = (3(N-1)-F)/2 needs 3(N-1)-F even and \
         non-negative, and 3*6-1 = 17 is odd"
    );
    assert_eq!(
        e.help.as_deref(),
        Some("with 1 DOF, max_links must be one of 4, 6, 8, 10, 12")
    );
    let e = check(
        &edit(36, "max_links = 2"),
        ErrorKind::LinkCount,
        "atlas.max_links",
        36,
        13,
    );
    assert!(e.message.contains("N >= F + 3 = 4"), "{e}");
    // 2 DOF: 3(N-1)-2 even means N odd.
    let e = check(
        &edit(35, "dof = 2"),
        ErrorKind::LinkCount,
        "atlas.max_links",
        36,
        13,
    );
    assert_eq!(
        e.help.as_deref(),
        Some("with 2 DOF, max_links must be one of 5, 7, 9, 11")
    );
    // Fewer links than prescribed bodies.
    let four = format!(
        "{}\n[[bodies]]\nid = 8\nname = \"extra\"\nrole = \"part\"\n",
        BASE.trim_end()
    );
    let (_, _) = parse(&four, "t.toml").unwrap();
    let five = format!("{four}\n[[bodies]]\nid = 9\nname = \"extra2\"\nrole = \"part\"\n");
    let e = check(&five, ErrorKind::Contradiction, "atlas.max_links", 36, 13);
    assert!(e.message.contains("prescribes 5 bodies"), "{e}");
}

#[test]
fn request_too_large() {
    let e = check(
        &edit(36, "max_links = 14"),
        ErrorKind::TooLarge,
        "atlas.max_links",
        36,
        13,
    );
    assert!(
        e.message
            .starts_with("max_links = 14 is too large: at most 12 links are supported"),
        "{e}"
    );
    // 12 itself is accepted.
    parse(&edit(36, "max_links = 12"), "t.toml").unwrap();
}

#[test]
fn other_range_checks() {
    let sizing = format!("{BASE}\n[sizing]\ncrossover = 1.5\n");
    let e = check(&sizing, ErrorKind::OutOfRange, "sizing.crossover", 39, 13);
    assert_eq!(e.message, "expected a probability in [0, 1], found 1.5");
    check(
        &edit(20, "id = -1"),
        ErrorKind::OutOfRange,
        "bodies[2].id",
        20,
        6,
    );
    let occ = format!("{BASE}\n[constraints]\nmax_occurrences = 0\n");
    check(
        &occ,
        ErrorKind::OutOfRange,
        "constraints.max_occurrences",
        39,
        19,
    );
}

#[test]
fn too_many_inputs_and_idle_actuator() {
    let two = format!(
        "{}\n[[joints]]\nid = 9\nkind = \"revolute\"\nbodies = [1, 2]\nlocation = [0.0, 0.0]\ninput = true\n",
        BASE.trim_end()
    );
    let e = check(&two, ErrorKind::Contradiction, "joints[1].input", 42, 9);
    assert!(
        e.message
            .starts_with("2 input joints, but the atlas has 1 DOF"),
        "{e}"
    );
    let idle = edit(27, "bodies = [0, 1]");
    // Joined to the ground directly, the coupler violates d_min first; make it a part.
    let idle = idle.replace("role = \"guided\"\nnode = \"P\"\nreference = [0.0, 0.0]\ndisplacements = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.5]]\nrotations_deg = [0.0, 10.0, 20.0]", "role = \"part\"");
    let e = check(&idle, ErrorKind::InvalidValue, "bodies[2].role", 18, 8);
    assert!(
        e.message.starts_with("actuator \"crank\" carries no joint"),
        "{e}"
    );
}

#[test]
fn warnings_for_nodes_outside_the_allowed_space() {
    let src = edit(16, "displacements = [[0.0, 0.0], [6.0, 0.0], [2.0, 0.5]]");
    let (_, w) = parse(&src, "t.toml").unwrap();
    assert_eq!(w.len(), 1, "{w:?}");
    assert_eq!(w[0].field, "bodies[1].displacements[1]");
    assert_eq!((w[0].location.line, w[0].location.column), (16, 30));
    assert_eq!(
        w[0].to_string(),
        "t.toml:16:30: warning: bodies[1].displacements[1]: guided node P of \"coupler\" is outside \
         the allowed space at precision position 1: (6.0000, 0.0000) is 1.0000 m from it"
    );
    let src = edit(28, "location = [0.0, -7.0]");
    let (_, w) = parse(&src, "t.toml").unwrap();
    assert_eq!(w.len(), 1, "{w:?}");
    assert_eq!(
        (
            w[0].field.as_str(),
            w[0].location.line,
            w[0].location.column
        ),
        ("joints[0].location", 28, 12)
    );
}

#[test]
fn path_following_has_no_rotations() {
    let (p, _) = parse(&edit(17, ""), "t.toml").unwrap();
    let task = p.body(1).unwrap().task().unwrap();
    assert!(task.rotations.is_none());
    assert!(!task.is_rigid_body_guidance());
}

#[test]
fn io_error_names_the_file() {
    let e = linksyn_synthesis::load(std::path::Path::new("/nonexistent/p.toml")).unwrap_err();
    assert_eq!(e.kind, ErrorKind::Io);
    assert_eq!(e.location, None);
    assert!(
        e.to_string()
            .starts_with("/nonexistent/p.toml: cannot read the problem file: "),
        "{e}"
    );
}

/// Issue 14: meaningless tasks are refused, each with its field and line.
#[test]
fn coinciding_guided_poses_are_refused_also_modulo_a_turn() {
    let e = check(
        &edit(16, "displacements = [[0.0, 0.0], [1.0, 0.0], [0.0, 0.0]]").replace(
            "rotations_deg = [0.0, 10.0, 20.0]",
            "rotations_deg = [0.0, 10.0, 360.0]",
        ),
        ErrorKind::Contradiction,
        "bodies[1].displacements[2]",
        16,
        42,
    );
    assert!(e.message.contains("repeats position 0"), "{e}");
    // The same point with another rotation is a different pose: accepted.
    parse(
        &edit(16, "displacements = [[0.0, 0.0], [1.0, 0.0], [0.0, 0.0]]"),
        "t.toml",
    )
    .unwrap();
}

#[test]
fn coinciding_path_points_are_refused() {
    let src = edit(16, "displacements = [[0.0, 0.0], [1.0, 0.0], [1.0, 0.0]]")
        .replace("rotations_deg = [0.0, 10.0, 20.0]\n", "");
    let e = check(
        &src,
        ErrorKind::Contradiction,
        "bodies[1].displacements[2]",
        16,
        42,
    );
    assert!(e.message.contains("the same point"), "{e}");
}

#[test]
fn d_min_beyond_every_mechanism_of_the_atlas_is_refused() {
    let e = check(
        &edit(
            17,
            "rotations_deg = [0.0, 10.0, 20.0]\nd_min = 3\nd_max = 3",
        ),
        ErrorKind::Contradiction,
        "bodies[1].d_min",
        18,
        9,
    );
    assert!(e.message.contains("more than 2 joints apart"), "{e}");
}

#[test]
fn absurd_rotations_are_refused() {
    let e = check(
        &edit(17, "rotations_deg = [0.0, 1e300, 20.0]"),
        ErrorKind::OutOfRange,
        "bodies[1].rotations_deg[1]",
        17,
        23,
    );
    assert!(e.message.contains("720"), "{e}");
}

#[test]
fn bounds_of_variables_that_cannot_exist_are_refused() {
    // max id 3, four links at most, three bodies: the one new link is 4.
    for good in [
        "\"P4.x\" = [0.0, 1.0]",
        "\"theta4@2\" = [0.0, 1.0]",
        "\"theta1@1\" = [0.0, 1.0]",
    ] {
        parse(&format!("{BASE}\n[sizing.bounds]\n{good}\n"), "t.toml").unwrap();
    }
    for bad in [
        "\"P4.X\" = [0.0, 1.0]",
        "\"P5.x\" = [0.0, 1.0]",
        "\"P0.x\" = [0.0, 1.0]",
        "\"theta4@0\" = [0.0, 1.0]",
        "\"theta4@3\" = [0.0, 1.0]",
        "\"width\" = [0.0, 1.0]",
    ] {
        let e = err(&format!("{BASE}\n[sizing.bounds]\n{bad}\n"));
        assert_eq!(e.kind, ErrorKind::InvalidValue, "{bad}: {e}");
        assert!(e.field.starts_with("sizing.bounds"), "{bad}: {e}");
        assert_eq!(e.line(), 39, "{bad}: {e}");
    }
}

#[test]
fn optimiser_work_beyond_the_budget_is_refused() {
    for (text, field) in [
        (
            "individuals_per_variable = 1000000000000000",
            "sizing.individuals_per_variable",
        ),
        (
            "individuals_per_variable = 9223372036854775807",
            "sizing.individuals_per_variable",
        ),
        ("generations = 1000000000000", "sizing.generations"),
    ] {
        let e = err(&format!("{BASE}\n[sizing]\n{text}\n"));
        assert_eq!(e.kind, ErrorKind::TooLarge, "{text}: {e}");
        assert_eq!(e.field, field, "{text}: {e}");
        assert_eq!(e.line(), 39, "{text}: {e}");
    }
}

// Guards the 2-DOF problems with one input (issue 17): their mechanisms cannot be driven,
// so the loader says so before any sizing; the shipped two-input example loads clean.
#[test]
fn fewer_inputs_than_dof_is_a_warning() {
    let path = format!(
        "{}/../../examples/fivebar-two-inputs.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let src = std::fs::read_to_string(&path).unwrap();
    let (_, w) = parse(&src, &path).unwrap();
    assert!(w.is_empty(), "{w:?}");
    let at = src.rfind("input = true").unwrap();
    let one = format!("{}input = false{}", &src[..at], &src[at + 12..]);
    let (_, w) = parse(&one, &path).unwrap();
    assert_eq!(w.len(), 1, "{w:?}");
    assert_eq!(w[0].field, "joints");
    assert!(
        w[0].message.starts_with("1 input joint(s) for 2 DOF"),
        "{}",
        w[0]
    );
}

/// BASE with its input joint made a linear actuator (prismatic, on the RP atlas), plus
/// `extra` lines after `input = true` (line 29).
fn actuator(extra: &str) -> String {
    let src = edit(26, "kind = \"prismatic\"");
    let src = src.replace("name = \"RigidOneDofR\"", "name = \"RigidOneDofRP\"");
    src.replace("input = true\n", &format!("input = true\n{extra}"))
}

// Guards the linear actuator's fields (issue 16): the guide direction only on a prismatic
// joint of the ground, within a turn; no rotations for the block; stroke bounds by name.
#[test]
fn linear_actuator_fields() {
    let (p, w) = parse(&actuator("direction_deg = 30.0\n"), "t.toml").unwrap();
    assert!(w.is_empty(), "{w:?}");
    let j = p.linear_actuator().expect("a linear actuator");
    assert!((j.direction.unwrap() - 30f64.to_radians()).abs() < 1e-15);
    assert!(
        parse(&actuator(""), "t.toml").unwrap().0.joints[0]
            .direction
            .is_none()
    );

    let e = check(
        &actuator("direction_deg = 400.0\n"),
        ErrorKind::OutOfRange,
        "joints[0].direction_deg",
        30,
        17,
    );
    assert!(e.message.contains("[-360, 360]"), "{e}");
    let e = err(&edit(29, "input = true\ndirection_deg = 30.0"));
    assert_eq!(
        (e.kind, e.field.as_str(), e.line()),
        (ErrorKind::Contradiction, "joints[0].direction_deg", 30),
        "{e}"
    );
    assert!(e.message.contains("only a prismatic joint"), "{e}");
    let off_ground =
        actuator("direction_deg = 30.0\n").replace("bodies = [0, 2]", "bodies = [1, 2]");
    let e = err(&off_ground);
    assert_eq!(
        (e.kind, e.field.as_str()),
        (ErrorKind::Contradiction, "joints[0].direction_deg"),
        "{e}"
    );
    assert!(e.message.contains("does not join the ground"), "{e}");
    let turning = actuator("").replace(
        "role = \"actuator\"\n",
        "role = \"actuator\"\nrotations_deg = [0.0, 10.0, 20.0]\n",
    );
    let e = err(&turning);
    assert_eq!(
        (e.kind, e.field.as_str(), e.line()),
        (ErrorKind::Contradiction, "bodies[2].rotations_deg", 23),
        "{e}"
    );
    assert!(e.message.contains("slides without turning"), "{e}");

    for good in [
        "\"stroke2@1\" = [-1.0, 1.0]",
        "\"stroke2@2\" = [0.0, 1.0]",
        "\"gamma2\" = [0.0, 1.0]",
    ] {
        parse(
            &format!("{}\n[sizing.bounds]\n{good}\n", actuator("")),
            "t.toml",
        )
        .unwrap_or_else(|e| panic!("{good}: {e}"));
    }
    for bad in [
        "\"stroke2@0\" = [0.0, 1.0]",
        "\"stroke2@3\" = [0.0, 1.0]",
        "\"stroke1@1\" = [0.0, 1.0]",
        "\"stroke2\" = [0.0, 1.0]",
    ] {
        let e = err(&format!("{}\n[sizing.bounds]\n{bad}\n", actuator("")));
        assert_eq!(e.kind, ErrorKind::InvalidValue, "{bad}: {e}");
        assert!(e.field.starts_with("sizing.bounds"), "{bad}: {e}");
    }
    // Prescribed strokes: one per position, the first 0, only on the linear actuator; then
    // they are no variables, and neither are they at four and five positions, where the rod's
    // pin is.
    let (p, _) = parse(&actuator("strokes = [0.0, 0.1, 0.25]\n"), "t.toml").unwrap();
    assert_eq!(p.joints[0].strokes, Some(vec![0.0, 0.1, 0.25]));
    let e = err(&actuator("strokes = [0.0, 0.1]\n"));
    assert_eq!(
        (e.kind, e.field.as_str()),
        (ErrorKind::WrongLength, "joints[0].strokes"),
        "{e}"
    );
    let e = err(&actuator("strokes = [0.05, 0.1, 0.25]\n"));
    assert_eq!(
        (e.kind, e.field.as_str()),
        (ErrorKind::Contradiction, "joints[0].strokes[0]"),
        "{e}"
    );
    assert!(e.message.contains("not 0"), "{e}");
    let e = err(&actuator("strokes = [0.0, \"far\", 0.25]\n"));
    assert_eq!(e.field, "joints[0].strokes[1]", "{e}");
    let e = err(&edit(29, "input = true\nstrokes = [0.0, 0.1, 0.25]"));
    assert_eq!(
        (e.kind, e.field.as_str()),
        (ErrorKind::Contradiction, "joints[0].strokes"),
        "{e}"
    );
    assert!(e.message.contains("no linear actuator"), "{e}");
    let e = err(&format!(
        "{}\n[sizing.bounds]\n\"stroke2@1\" = [0.0, 1.0]\n",
        actuator("strokes = [0.0, 0.1, 0.25]\n")
    ));
    assert_eq!(e.kind, ErrorKind::InvalidValue, "{e}");
    let e = err(&format!(
        "{}\n[sizing.bounds]\n\"J1_5.x\" = [0.0, 1.0]\n",
        actuator("")
    ));
    assert_eq!(
        e.kind,
        ErrorKind::InvalidValue,
        "a pin is no variable at three positions: {e}"
    );
    // Without a linear actuator no stroke variable exists.
    let e = err(&format!(
        "{BASE}\n[sizing.bounds]\n\"stroke2@1\" = [0.0, 1.0]\n"
    ));
    assert_eq!(e.kind, ErrorKind::InvalidValue, "{e}");
}
