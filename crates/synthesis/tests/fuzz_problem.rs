//! Robustness fuzzing of the problem parser (property-based, with proptest).
//!
//! cargo-fuzz (libFuzzer) would need a nightly toolchain, which the build machine does not
//! have, so the fuzzing is done with bounded proptest runs that fit in the ordinary
//! `cargo test`. The seed is fixed (deterministic runs); failure persistence is off. For a
//! longer random run: `PROPTEST_CASES=20000 PROPTEST_RNG_SEED=<n> cargo test --test
//! fuzz_problem`.
//!
//! Inputs: (a) arbitrary strings; (b) the shipped examples with random line and byte
//! mutations (delete, duplicate, swap lines, numbers replaced by tokens such as `nan`,
//! `inf`, `-0`, `1e308`, huge integers, negative ids, strings); (c) structurally valid
//! files generated from a strategy (random bodies, joints, ids, roles, position lists,
//! polygons with repeated and crossing vertices). Properties: `parse` never panics; every
//! error's `Display` names the file and a `line:column` that lies in the source; when parse
//! succeeds, `InitialGraph::new` does not panic and `characteristic_length()` is finite.

use linksyn_synthesis::{InitialGraph, Problem, parse};
use proptest::prelude::*;
use proptest::test_runner::{Config as ProptestConfig, RngSeed};
use std::path::Path;

const FILE: &str = "fuzz/input.toml";

fn config(cases: u32) -> ProptestConfig {
    let env = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<u64>().ok());
    ProptestConfig {
        cases: env("PROPTEST_CASES").map_or(cases, |c| c as u32),
        rng_seed: RngSeed::Fixed(env("PROPTEST_RNG_SEED").unwrap_or(0x70_b1)),
        failure_persistence: None,
        max_shrink_iters: 3000,
        ..ProptestConfig::default()
    }
}

fn example(name: &str) -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(name);
    std::fs::read_to_string(p).unwrap()
}

fn examples() -> Vec<String> {
    vec![example("flap-tab.toml"), example("fourbar-v1.toml")]
}

/// Everything the properties require of one parse.
fn check(src: &str) -> Result<Option<Problem>, TestCaseError> {
    match parse(src, FILE) {
        Ok((problem, warnings)) => {
            for w in &warnings {
                let s = w.to_string();
                prop_assert!(s.starts_with(FILE), "warning without file: {}", s);
                prop_assert!(w.location.line >= 1 && w.location.column >= 1, "{}", s);
            }
            let g = InitialGraph::new(&problem);
            prop_assert_eq!(g.order(), problem.bodies.len());
            let _ = g.explain();
            let _ = g.adjacency();
            let _ = g.forbidden_vertices();
            let ch = problem.characteristic_length();
            prop_assert!(ch.is_finite() && ch >= 0.0, "characteristic length {}", ch);
            prop_assert!(problem.l_min().is_finite());
            Ok(Some(problem))
        }
        Err(e) => {
            let s = e.to_string();
            let line = e.line();
            let col = e.column();
            prop_assert!(line >= 1 && col >= 1, "no location: {}", s);
            let prefix = format!("{FILE}:{line}:{col}: ");
            prop_assert!(
                s.starts_with(&prefix),
                "{:?} does not start with {:?}",
                s,
                prefix
            );
            let lines: Vec<&str> = src.split('\n').collect();
            prop_assert!(
                line <= lines.len(),
                "line {} beyond the {} lines: {}",
                line,
                lines.len(),
                s
            );
            let chars = lines[line - 1].chars().count();
            prop_assert!(
                col <= chars + 1,
                "column {} beyond line {} ({} chars): {}",
                col,
                line,
                chars,
                s
            );
            prop_assert!(e.span.start <= src.len());
            Ok(None)
        }
    }
}

// ---------------------------------------------------------------------------------------
// (a) arbitrary strings
// ---------------------------------------------------------------------------------------

/// TOML-ish text: fragments of the format glued together at random.
fn tomlish() -> impl Strategy<Value = String> {
    let frag = prop::sample::select(vec![
        "[problem]\n",
        "[[bodies]]\n",
        "[[joints]]\n",
        "[atlas]\n",
        "[allowed_space]\n",
        "[constraints]\n",
        "[sizing]\n",
        "name = \"x\"\n",
        "precision_positions = 3\n",
        "id = 0\n",
        "id = -1\n",
        "role = \"ground\"\n",
        "role = \"guided\"\n",
        "role = \"actuator\"\n",
        "kind = \"revolute\"\n",
        "bodies = [0, 1]\n",
        "location = [0.0, 0.0]\n",
        "reference = [1, 2]\n",
        "displacements = [[0, 0], [1, 1], [2, 2]]\n",
        "polygon = [[0, 0], [1, 0], [0, 1]]\n",
        "max_links = 4\n",
        "name = \"RigidOneDofR\"\n",
        "input = true\n",
        "= \n",
        "\"é\" = 1\n",
        "x = nan\n",
        "x = 1e400\n",
        "[",
        "]]",
        "{",
        "\"",
        "'''",
        "\u{0}",
        "\r\n",
        "#",
        "é",
        "\u{1F600}",
    ]);
    prop::collection::vec(frag, 0..40).prop_map(|v| v.concat())
}

proptest! {
    #![proptest_config(config(600))]

    #[test]
    fn arbitrary_strings(s in any::<String>()) {
        check(&s)?;
    }

    #[test]
    fn toml_like_fragments(s in tomlish()) {
        check(&s)?;
    }
}

// ---------------------------------------------------------------------------------------
// (b) mutated examples
// ---------------------------------------------------------------------------------------

fn token() -> impl Strategy<Value = String> {
    prop_oneof![
        prop::sample::select(vec![
            "nan",
            "-nan",
            "+nan",
            "inf",
            "-inf",
            "+inf",
            "-0",
            "-0.0",
            "0",
            "1e308",
            "-1e308",
            "1e309",
            "1e-320",
            "",
            "\"\"",
            "\"3\"",
            "true",
            "[]",
            "[[]]",
            "{}",
            "9223372036854775807",
            "9223372036854775808",
            "-9223372036854775808",
            "18446744073709551616",
            "4294967295",
            "4294967296",
            "-1",
            "-4",
            "0x10",
            "0o7",
            "1_000",
            "1979-05-27",
            "\"ground\"",
            "[0, 0]",
            "[1, 2, 3]",
            "[[0,0],[1,0],[1,1],[0,1]]",
            "[[0,0],[1,1],[1,0],[0,1]]",
            "[[0,0],[0,0],[1,1]]",
            "12",
            "13",
            "5",
            "6",
            "1",
            "2",
            "3",
        ])
        .prop_map(str::to_string),
        any::<i64>().prop_map(|i| i.to_string()),
        any::<f64>().prop_map(|f| format!("{f:?}")),
    ]
}

#[derive(Clone, Debug)]
enum Mutation {
    DeleteLine(prop::sample::Index),
    DuplicateLine(prop::sample::Index),
    SwapLines(prop::sample::Index, prop::sample::Index),
    ReplaceNumber(prop::sample::Index, String),
    ReplaceValue(prop::sample::Index, String),
    DeleteByte(prop::sample::Index),
    InsertChar(prop::sample::Index, char),
    Truncate(prop::sample::Index),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    use prop::sample::Index;
    prop_oneof![
        1 => any::<Index>().prop_map(Mutation::DeleteLine),
        1 => any::<Index>().prop_map(Mutation::DuplicateLine),
        1 => (any::<Index>(), any::<Index>()).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
        4 => (any::<Index>(), token()).prop_map(|(i, t)| Mutation::ReplaceNumber(i, t)),
        2 => (any::<Index>(), token()).prop_map(|(i, t)| Mutation::ReplaceValue(i, t)),
        1 => any::<Index>().prop_map(Mutation::DeleteByte),
        1 => (any::<Index>(), prop::sample::select(vec!['[', ']', '"', '=', ',', '\n', '#', '.', '-', 'é', '\t']))
            .prop_map(|(i, c)| Mutation::InsertChar(i, c)),
        1 => any::<Index>().prop_map(Mutation::Truncate),
    ]
}

/// Byte ranges of the numbers in `s` (a digit run with sign, point, exponent).
fn numbers(s: &str) -> Vec<std::ops::Range<usize>> {
    let b = s.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit() {
            let mut start = i;
            if start > 0 && (b[start - 1] == b'-' || b[start - 1] == b'+') {
                start -= 1;
            }
            while i < b.len()
                && (b[i].is_ascii_digit() || matches!(b[i], b'.' | b'e' | b'E' | b'_'))
            {
                i += 1;
            }
            out.push(start..i);
        } else {
            i += 1;
        }
    }
    out
}

fn apply(src: &str, m: &Mutation) -> String {
    let mut lines: Vec<String> = src.lines().map(str::to_string).collect();
    match m {
        Mutation::DeleteLine(i) if !lines.is_empty() => {
            lines.remove(i.index(lines.len()));
        }
        Mutation::DuplicateLine(i) if !lines.is_empty() => {
            let k = i.index(lines.len());
            let l = lines[k].clone();
            lines.insert(k, l);
        }
        Mutation::SwapLines(a, b) if !lines.is_empty() => {
            let (a, b) = (a.index(lines.len()), b.index(lines.len()));
            lines.swap(a, b);
        }
        Mutation::ReplaceNumber(i, t) => {
            let nums = numbers(src);
            if nums.is_empty() {
                return src.to_string();
            }
            let r = nums[i.index(nums.len())].clone();
            return format!("{}{}{}", &src[..r.start], t, &src[r.end..]);
        }
        Mutation::ReplaceValue(i, t) => {
            let with_value: Vec<usize> = (0..lines.len())
                .filter(|&k| lines[k].contains('='))
                .collect();
            if with_value.is_empty() {
                return src.to_string();
            }
            let k = with_value[i.index(with_value.len())];
            let key = lines[k].split('=').next().unwrap().to_string();
            lines[k] = format!("{key}= {t}");
        }
        Mutation::DeleteByte(i) if !src.is_empty() => {
            let mut k = i.index(src.len());
            while !src.is_char_boundary(k) {
                k -= 1;
            }
            let mut s = src.to_string();
            s.remove(k);
            return s;
        }
        Mutation::InsertChar(i, c) => {
            let mut k = i.index(src.len() + 1);
            while !src.is_char_boundary(k) {
                k -= 1;
            }
            let mut s = src.to_string();
            s.insert(k, *c);
            return s;
        }
        Mutation::Truncate(i) => {
            let mut k = i.index(src.len() + 1);
            while !src.is_char_boundary(k) {
                k -= 1;
            }
            return src[..k].to_string();
        }
        _ => {}
    }
    lines.join("\n")
}

proptest! {
    #![proptest_config(config(1000))]

    #[test]
    fn mutated_examples(which in 0usize..2, muts in prop::collection::vec(mutation(), 1..5)) {
        let mut src = examples()[which].clone();
        for m in &muts {
            src = apply(&src, m);
        }
        check(&src)?;
    }
}

#[test]
fn examples_parse() {
    for src in examples() {
        let (p, _) = parse(&src, FILE).unwrap();
        let _ = InitialGraph::new(&p);
        assert!(p.characteristic_length().is_finite());
    }
}

// ---------------------------------------------------------------------------------------
// (c) structurally valid files from a strategy
// ---------------------------------------------------------------------------------------

/// A number as written in the file, up to 1e200: beyond the coordinate limit
/// `MAX_COORDINATE` (1e9), so arbitrary files also exercise that error.
fn num() -> impl Strategy<Value = String> {
    prop_oneof![
        8 => (-50.0..50.0f64).prop_map(|x| format!("{x:?}")),
        2 => (-20i64..20).prop_map(|x| x.to_string()),
        1 => prop::sample::select(vec![
            "0.0", "-0.0", "1e-320", "5e-324", "1e154", "-1e154", "1e200", "-1e200",
        ])
        .prop_map(str::to_string),
    ]
}

fn point() -> impl Strategy<Value = String> {
    (num(), num()).prop_map(|(x, y)| format!("[{x}, {y}]"))
}

/// A number valid in any field: like [`num`], with the large magnitudes at the documented
/// coordinate limit `MAX_COORDINATE` = 1e9 (inclusive) instead of 1e154 and 1e200, which
/// are rejected since the coordinate-overflow fix (`bug_characteristic_length_overflows*`).
fn valid_num() -> impl Strategy<Value = String> {
    prop_oneof![
        8 => (-50.0..50.0f64).prop_map(|x| format!("{x:?}")),
        2 => (-20i64..20).prop_map(|x| x.to_string()),
        1 => prop::sample::select(vec![
            "0.0", "-0.0", "1e-320", "5e-324", "1e9", "-1e9", "999999999.5", "-1e8",
        ])
        .prop_map(str::to_string),
    ]
}

fn valid_point() -> impl Strategy<Value = String> {
    (valid_num(), valid_num()).prop_map(|(x, y)| format!("[{x}, {y}]"))
}

/// `n` valid points pairwise far apart (a task whose positions coincide is refused since
/// issue 14: `coinciding_path_points_are_refused`).
fn distinct_points(n: usize) -> impl Strategy<Value = Vec<String>> {
    prop::collection::vec((valid_num(), valid_num()), n).prop_filter_map(
        "distinct positions",
        |pts| {
            let v: Vec<(f64, f64)> = pts
                .iter()
                .map(|(x, y)| (x.parse::<f64>().unwrap(), y.parse::<f64>().unwrap()))
                .collect();
            let apart = (0..v.len())
                .all(|k| (0..k).all(|j| (v[k].0 - v[j].0).hypot(v[k].1 - v[j].1) > 5.0));
            apart.then(|| pts.iter().map(|(x, y)| format!("[{x}, {y}]")).collect())
        },
    )
}

/// A rotation within the accepted ±`MAX_ROTATION_DEG` (720°).
fn valid_angle() -> impl Strategy<Value = String> {
    prop_oneof![
        8 => (-720.0..720.0f64).prop_map(|x| format!("{x:?}")),
        2 => (-20i64..20).prop_map(|x| x.to_string()),
        1 => prop::sample::select(vec!["0.0", "-0.0", "720", "-720", "1e-320"])
            .prop_map(str::to_string),
    ]
}

/// An id: mostly small (collisions are frequent), sometimes invalid: beyond `u32`, negative,
/// `u32::MAX` and the first id above `MAX_ID` (see `bug_max_id_overflows_*`).
fn id() -> impl Strategy<Value = i64> {
    prop_oneof![
        8 => 0i64..10,
        1 => Just(4294967296i64),
        1 => Just(-1i64),
        1 => Just(4294967295i64),
        1 => Just(linksyn_synthesis::problem::MAX_ID as i64 + 1),
    ]
}

#[derive(Clone, Debug)]
struct BodySpec {
    id: i64,
    role: &'static str,
    extra: String,
}

fn body(npp: usize) -> impl Strategy<Value = BodySpec> {
    let len = prop_oneof![8 => Just(npp), 1 => 0..7usize];
    (
        id(),
        prop::sample::select(vec!["ground", "guided", "guided", "actuator", "part"]),
        point(),
        len.clone()
            .prop_flat_map(|n| prop::collection::vec(point(), n)),
        prop::option::of(len.prop_flat_map(|n| prop::collection::vec(num(), n))),
        prop::option::of(0i64..5),
        prop::option::of(0i64..5),
        prop::option::of(0i64..6),
        prop::option::of(0i64..6),
    )
        .prop_map(
            move |(id, role, reference, disp, rot, dmin, dmax, degmin, degmax)| {
                let mut extra = String::new();
                if role == "guided" {
                    extra += &format!(
                        "node = \"N{id}\"\nreference = {reference}\ndisplacements = [{}]\n",
                        disp.join(", ")
                    );
                    if let Some(d) = dmin {
                        extra += &format!("d_min = {d}\n");
                    }
                    if let Some(d) = dmax {
                        extra += &format!("d_max = {d}\n");
                    }
                }
                if matches!(role, "guided" | "actuator")
                    && let Some(r) = rot
                {
                    extra += &format!("rotations_deg = [{}]\n", r.join(", "));
                }
                if let Some(d) = degmin {
                    extra += &format!("deg_min = {d}\n");
                }
                if let Some(d) = degmax {
                    extra += &format!("deg_max = {d}\n");
                }
                BodySpec { id, role, extra }
            },
        )
}

fn joint() -> impl Strategy<Value = String> {
    (
        id(),
        prop::sample::select(vec!["revolute", "revolute", "prismatic", "flexible_hinge", "clamped"]),
        id(),
        id(),
        point(),
        any::<bool>(),
    )
        .prop_map(|(id, kind, a, b, loc, input)| {
            format!(
                "[[joints]]\nid = {id}\nkind = \"{kind}\"\nbodies = [{a}, {b}]\nlocation = {loc}\ninput = {input}\n"
            )
        })
}

fn polygon() -> impl Strategy<Value = String> {
    prop_oneof![
        // Random vertices (often self-intersecting), sometimes with a repeat.
        (prop::collection::vec(point(), 0..8), any::<bool>()).prop_map(|(mut v, rep)| {
            if rep && !v.is_empty() {
                v.push(v[0].clone());
            }
            format!("[allowed_space]\npolygon = [{}]\n", v.join(", "))
        }),
        // A big rectangle (valid, most nodes inside).
        Just(
            "[allowed_space]\npolygon = [[-100, -100], [100, -100], [100, 100], [-100, 100]]\n"
                .to_string()
        ),
        // A bow tie and a polygon with a repeated vertex.
        Just("[allowed_space]\npolygon = [[0, 0], [1, 1], [1, 0], [0, 1]]\n".to_string()),
        Just("[allowed_space]\npolygon = [[0, 0], [1, 0], [0, 0], [0, 1]]\n".to_string()),
        // Collinear vertices.
        Just("[allowed_space]\npolygon = [[0, 0], [1, 0], [2, 0]]\n".to_string()),
        Just(String::new()),
    ]
}

fn atlas() -> impl Strategy<Value = String> {
    (
        prop::sample::select(vec![
            "name = \"RigidOneDofR\"",
            "name = \"RigidTwoDofR\"",
            "name = \"RigidOneDofRP\"",
            "dof = 1",
            "dof = 3",
            "dof = 2\njoint_types = [\"revolute\", \"prismatic\", \"clamped\"]",
        ]),
        prop_oneof![4 => prop::sample::select(vec![4i64, 6, 8]), 1 => -2i64..16],
    )
        .prop_map(|(a, n)| format!("[atlas]\n{a}\nmax_links = {n}\n"))
}

fn constraints() -> impl Strategy<Value = String> {
    (
        prop::collection::vec((id(), id()), 0..4),
        any::<bool>(),
        prop::option::of(0i64..200),
    )
        .prop_map(|(pairs, pi, occ)| {
            let pairs: Vec<String> = pairs.iter().map(|(a, b)| format!("[{a}, {b}]")).collect();
            let mut s = format!(
                "[constraints]\nforbidden_joints = [{}]\npseudo_isomorphism = {pi}\n",
                pairs.join(", ")
            );
            if let Some(o) = occ {
                s += &format!("max_occurrences = {o}\n");
            }
            s
        })
}

fn sizing() -> impl Strategy<Value = String> {
    (0i64..1000, 0i64..30, 0i64..300, num(), num(), num()).prop_map(|(seed, ipv, gens, c, m, l)| {
        format!(
            "[sizing]\nseed = {seed}\nindividuals_per_variable = {ipv}\ngenerations = {gens}\ncrossover = {c}\nmutation = {m}\nlambda_max = {l}\n"
        )
    })
}

fn problem_file() -> impl Strategy<Value = String> {
    (2usize..=5, prop_oneof![9 => Just(0i64), 1 => -2i64..8]).prop_flat_map(|(npp, npp_off)| {
        (
            prop::collection::vec(body(npp), 0..6),
            prop::collection::vec(joint(), 0..5),
            polygon(),
            atlas(),
            prop::option::of(constraints()),
            prop::option::of(sizing()),
        )
            .prop_map(move |(bodies, joints, poly, atlas, cons, siz)| {
                let mut s = format!(
                    "[problem]\nname = \"fuzz\"\nprecision_positions = {}\n\n",
                    npp as i64 + npp_off
                );
                for b in &bodies {
                    s += &format!(
                        "[[bodies]]\nid = {}\nname = \"b{}\"\nrole = \"{}\"\n{}\n",
                        b.id, b.id, b.role, b.extra
                    );
                }
                for j in &joints {
                    s += j;
                    s += "\n";
                }
                s += &poly;
                s += &atlas;
                if let Some(c) = cons {
                    s += &c;
                }
                if let Some(z) = siz {
                    s += &z;
                }
                s
            })
    })
}

/// A file that is valid by construction: a ground, an actuator on an input joint, and
/// guided bodies with random (moderate) tasks; so that the success path is exercised too.
fn valid_problem_file() -> impl Strategy<Value = String> {
    (
        2usize..=5,
        prop::collection::vec(
            (valid_point(), any::<bool>()),
            0..3,
        ),
        valid_point(),
        prop::option::of(Just(())),
    )
        .prop_flat_map(|(npp, guided, loc, space)| {
            let k = guided.len();
            (
                Just((npp, guided, loc, space)),
                prop::collection::vec(distinct_points(npp), k),
                prop::collection::vec(prop::collection::vec(valid_angle(), npp), k),
            )
        })
        .prop_map(|((npp, guided, loc, space), disps, rots)| {
            let mut s = format!("[problem]\nname = \"fuzz\"\nprecision_positions = {npp}\n\n");
            s += "[[bodies]]\nid = 0\nname = \"ground\"\nrole = \"ground\"\n\n";
            s += "[[bodies]]\nid = 1\nname = \"crank\"\nrole = \"actuator\"\n\n";
            for (i, ((reference, rigid), (d, r))) in guided.iter().zip(disps.iter().zip(&rots)).enumerate() {
                s += &format!(
                    "[[bodies]]\nid = {}\nname = \"g{i}\"\nrole = \"guided\"\nnode = \"N{i}\"\nreference = {reference}\ndisplacements = [{}]\n",
                    i + 2,
                    d.join(", ")
                );
                if *rigid {
                    s += &format!("rotations_deg = [{}]\n", r.join(", "));
                }
                s += "\n";
            }
            s += &format!("[[joints]]\nid = 9\nkind = \"revolute\"\nbodies = [0, 1]\nlocation = {loc}\ninput = true\n\n");
            if space.is_some() {
                s += "[allowed_space]\npolygon = [[-100, -100], [100, -100], [100, 100], [-100, 100]]\n\n";
            }
            s += "[atlas]\nname = \"RigidOneDofR\"\nmax_links = 8\n";
            s
        })
}

proptest! {
    #![proptest_config(config(1000))]

    #[test]
    fn generated_files(src in problem_file()) {
        check(&src)?;
    }
}

proptest! {
    #![proptest_config(config(500))]

    #[test]
    fn generated_valid_files(src in valid_problem_file()) {
        let p = check(&src)?;
        // Valid by construction: every number is within the documented limits.
        if p.is_none() {
            let e = parse(&src, FILE).unwrap_err();
            prop_assert!(false, "valid file rejected: {}\n{}", e, src);
        }
    }
}

// ---------------------------------------------------------------------------------------
// Bugs found by the fuzzing (fixed in the library; kept as regression tests)
// ---------------------------------------------------------------------------------------

/// The id u32::MAX = 4294967295 is accepted, but `Problem::max_id() + 1` overflows: in
/// `validate::ids` (the "give it an id not in use, e.g. …" hint for a duplicate id) it
/// panics with "attempt to add with overflow" in debug builds (and suggests id 0 in
/// release builds).
#[test]
fn bug_max_id_overflows_in_duplicate_id_hint() {
    let src = "[problem]\nname = \"x\"\nprecision_positions = 2\n\n\
               [[bodies]]\nid = 4294967295\nname = \"a\"\nrole = \"ground\"\n\n\
               [[bodies]]\nid = 4294967295\nname = \"b\"\nrole = \"part\"\n\n\
               [atlas]\nname = \"RigidOneDofR\"\nmax_links = 4\n";
    let e = parse(src, FILE).unwrap_err();
    assert!(e.to_string().contains("duplicate id"), "{e}");
}

/// The same overflow in `InitialGraph::new` (`next_id: problem.max_id() + 1`) for a
/// problem whose ground has id 4294967295: panicked in debug builds, `next_id = 0` in
/// release builds. Such an id leaves no room for the synthesised links (`next_id` is a
/// `u32`, so `next_id > max_id()` cannot hold for it), so the parser now rejects ids above
/// `MAX_ID` with a located error, and for every accepted id `next_id > max_id()` holds.
#[test]
fn bug_max_id_overflows_in_initial_graph() {
    let src = |id: u64| {
        format!(
            "[problem]\nname = \"x\"\nprecision_positions = 2\n\n\
             [[bodies]]\nid = {id}\nname = \"a\"\nrole = \"ground\"\n\n\
             [atlas]\nname = \"RigidOneDofR\"\nmax_links = 4\n"
        )
    };
    let max = linksyn_synthesis::problem::MAX_ID as u64;
    for id in [0, max] {
        let (p, _) = parse(&src(id), FILE).unwrap();
        let g = InitialGraph::new(&p);
        assert!(g.next_id > p.max_id());
    }
    for id in [max + 1, 4294967295] {
        let e = parse(&src(id), FILE).unwrap_err();
        let s = e.to_string();
        assert!(s.starts_with(&format!("{FILE}:6:6: ")), "{s}");
        assert!(s.contains("id too large"), "{s}");
    }
}

/// Every number is finite, but the guided node's position `reference + displacement`
/// (and the bounding box of the nodes) overflows: `characteristic_length()` and `l_min()`
/// are infinite, `guided_positions` holds infinities.
#[test]
fn bug_characteristic_length_overflows() {
    let src = "[problem]\nname = \"x\"\nprecision_positions = 2\n\n\
               [[bodies]]\nid = 0\nname = \"ground\"\nrole = \"ground\"\n\n\
               [[bodies]]\nid = 1\nname = \"g\"\nrole = \"guided\"\nnode = \"N\"\n\
               reference = [1e308, 0]\ndisplacements = [[0, 0], [1e308, 0]]\n\n\
               [atlas]\nname = \"RigidOneDofR\"\nmax_links = 4\n";
    match parse(src, FILE) {
        Ok((p, _)) => {
            let ch = p.characteristic_length();
            assert!(ch.is_finite(), "characteristic length {ch}");
            let pos = p.guided_positions(p.body(1).unwrap());
            assert!(pos.iter().flatten().all(|x| x.is_finite()), "{pos:?}");
        }
        Err(e) => assert!(e.line() >= 1, "{e}"),
    }
}

/// The same through a polygon and a joint at ±1e308: the bounding-box diagonal overflows.
#[test]
fn bug_characteristic_length_overflows_polygon() {
    let src = "[problem]\nname = \"x\"\nprecision_positions = 2\n\n\
               [[bodies]]\nid = 0\nname = \"ground\"\nrole = \"ground\"\n\n\
               [allowed_space]\npolygon = [[-1e308, -1e308], [1e308, -1e308], [1e308, 1e308]]\n\n\
               [atlas]\nname = \"RigidOneDofR\"\nmax_links = 4\n";
    match parse(src, FILE) {
        Ok((p, _)) => {
            let ch = p.characteristic_length();
            assert!(ch.is_finite(), "characteristic length {ch}");
        }
        Err(e) => assert!(e.line() >= 1, "{e}"),
    }
}

#[test]
fn regression_ids_leave_room_for_synthesised_links() {
    // Guards bug 5 (add overflow on `max_id() + 1` in the duplicate-id hint and in
    // `InitialGraph::new`): ids above `MAX_ID` are a located "id too large" error naming the
    // field, a duplicate of u32::MAX is still reported as a duplicate (with a usable hint),
    // and `MAX_ID` itself is accepted with room after it.
    use linksyn_synthesis::problem::MAX_ID;
    let body = |id: u64, name: &str, role: &str| {
        format!("[[bodies]]\nid = {id}\nname = \"{name}\"\nrole = \"{role}\"\n\n")
    };
    let head = "[problem]\nname = \"x\"\nprecision_positions = 2\n\n";
    let atlas = "[atlas]\nname = \"RigidOneDofR\"\nmax_links = 4\n";
    let src = format!(
        "{head}{}{}{atlas}",
        body(0, "a", "ground"),
        body(MAX_ID as u64 + 1, "b", "part")
    );
    let e = parse(&src, FILE).unwrap_err();
    let s = e.to_string();
    assert!(s.starts_with(&format!("{FILE}:11:6: ")), "{s}");
    assert!(
        s.contains("bodies[1].id") && s.contains("id too large"),
        "{s}"
    );
    let src = format!(
        "{head}{}{}{atlas}",
        body(u32::MAX as u64, "a", "ground"),
        body(u32::MAX as u64, "b", "part")
    );
    let e = parse(&src, FILE).unwrap_err();
    let s = format!("{e:#}");
    assert!(s.contains("duplicate id"), "{s}");
    let src = format!("{head}{}{atlas}", body(MAX_ID as u64, "a", "ground"));
    let (p, _) = parse(&src, FILE).unwrap();
    let g = InitialGraph::new(&p);
    assert_eq!(g.next_id, MAX_ID + 1);
}

#[test]
fn regression_coordinates_are_bounded() {
    // Guards bug 6 (characteristic_length()/l_min() infinite for finite but huge
    // coordinates): a coordinate beyond `MAX_COORDINATE` in any point field is a located
    // error naming the field; at the limit every derived length is finite.
    use linksyn_synthesis::problem::MAX_COORDINATE;
    let file = |reference: &str, disp: &str, poly: &str| {
        format!(
            "[problem]\nname = \"x\"\nprecision_positions = 2\n\n\
             [[bodies]]\nid = 0\nname = \"ground\"\nrole = \"ground\"\n\n\
             [[bodies]]\nid = 1\nname = \"g\"\nrole = \"guided\"\nnode = \"N\"\n\
             reference = {reference}\ndisplacements = [[0, 0], {disp}]\n\n\
             [allowed_space]\npolygon = {poly}\n\n\
             [atlas]\nname = \"RigidOneDofR\"\nmax_links = 4\n"
        )
    };
    let m = MAX_COORDINATE;
    let square = format!(
        "[[{}, {}], [{m}, {}], [{m}, {m}], [{}, {m}]]",
        -m, -m, -m, -m
    );
    let (p, _) = parse(
        &file(
            &format!("[{m}, {}]", -m),
            &format!("[{}, {m}]", -m),
            &square,
        ),
        FILE,
    )
    .unwrap();
    assert!(p.characteristic_length().is_finite() && p.characteristic_length() > 0.0);
    assert!(p.l_min().is_finite());
    for (src, field) in [
        (
            file("[1e308, 0]", "[0, 0]", &square),
            "bodies[1].reference[0]",
        ),
        (
            file("[0, 0]", "[0, -1.5e9]", &square),
            "bodies[1].displacements[1][1]",
        ),
        (
            file("[0, 0]", "[0, 0]", "[[0, 0], [1e10, 0], [0, 1]]"),
            "allowed_space.polygon[1][0]",
        ),
    ] {
        let e = parse(&src, FILE).unwrap_err();
        let s = e.to_string();
        assert!(
            e.line() >= 1 && s.starts_with(&format!("{FILE}:{}:", e.line())),
            "{s}"
        );
        assert!(
            s.contains(field) && s.contains("coordinate too large"),
            "{s}"
        );
    }
}
