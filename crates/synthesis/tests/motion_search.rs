//! The motion inside the sizing: tasks built by forward kinematics from a crank-rocker and
//! from a Stephenson six-bar, both with good transmission, are sized again into defect-free
//! mechanisms whose smallest transmission angle along the motion is at least δ; a mechanism
//! whose positions lie on both sides of a dead point is never reported defect-free, by the
//! coarse search check or by the fine analysis.

use linksyn_kinematics::Complex;
use linksyn_kinematics::position::{BodyDef, InputJoint, Linkage};
use linksyn_synthesis::motion::{MotionInput, analyse_input, watched_of};
use linksyn_synthesis::number_synthesis::SearchSettings;
use linksyn_synthesis::pipeline::{occurrences, process};
use linksyn_synthesis::results::Defect;
use linksyn_synthesis::sizing::MotionCheck;

fn c(re: f64, im: f64) -> Complex {
    Complex::new(re, im)
}

/// B of a four-bar (ground pivots O2 = 0 and O4 = (d, 0)) for crank angle θ, on the left of
/// A → O4 when `side > 0`.
fn four_bar_b(
    a: f64,
    b: f64,
    cc: f64,
    d: f64,
    theta: f64,
    side: f64,
) -> Option<(Complex, Complex)> {
    let pa = Complex::from_polar(a, theta);
    let o4 = c(d, 0.0);
    let e = (o4 - pa).norm();
    let x = (b * b - cc * cc + e * e) / (2.0 * e);
    let h2 = b * b - x * x;
    (h2 >= 0.0).then(|| (pa, pa + (o4 - pa) / e * c(x, side * h2.sqrt())))
}

/// A guidance task for one body `body` (its node `node` at `poses[j].0`, the body turned by
/// `poses[j].1` radians at position `j`), driven by a crank on the ground pivot O2 at the
/// origin, in the square allowed space `[lo, hi]²`, over the 1-DOF revolute atlas of up to
/// `max_links` links.
fn crank_driven_task(
    body: &str,
    node: &str,
    poses: &[(Complex, f64)],
    (lo, hi): (f64, f64),
    max_links: usize,
) -> linksyn_synthesis::problem::Problem {
    let (p0, r0) = poses[0];
    let displacements: Vec<String> = poses
        .iter()
        .map(|(p, _)| format!("[{}, {}]", p.re - p0.re, p.im - p0.im))
        .collect();
    let rotations: Vec<String> = poses
        .iter()
        .map(|(_, r)| format!("{}", (r - r0).to_degrees()))
        .collect();
    let toml = format!(
        r#"
[problem]
name = "{body}"
precision_positions = 3
[[bodies]]
id = 0
name = "ground"
role = "ground"
[[bodies]]
id = 1
name = "{body}"
role = "guided"
node = "{node}"
reference = [{}, {}]
displacements = [{}]
rotations_deg = [{}]
d_min = 2
d_max = 2
[[bodies]]
id = 2
name = "crank"
role = "actuator"
[[joints]]
id = 3
name = "O2"
kind = "revolute"
bodies = [0, 2]
location = [0.0, 0.0]
input = true
[allowed_space]
polygon = [[{lo}, {lo}], [{hi}, {lo}], [{hi}, {hi}], [{lo}, {hi}]]
[atlas]
name = "RigidOneDofR"
max_links = {max_links}
"#,
        p0.re,
        p0.im,
        displacements.join(", "),
        rotations.join(", ")
    );
    linksyn_synthesis::parse(&toml, &format!("{body}.toml"))
        .unwrap()
        .0
}

#[test]
fn a_crank_rocker_task_is_sized_again_defect_free_with_good_transmission() {
    // Grashof crank-rocker a = 1, b = 3.2, c = 2.8, d = 3.6; coupler point P = A + (0.5 +
    // 0.6i)(B − A); crank at 40°, 80°, 120°. Along that motion the transmission angle at B,
    // cos μ = (b² + c² − (a² + d² − 2ad cos θ))/(2bc), stays in [57.5°, 88.4°], well inside
    // δ = 15°: a defect-free optimum with q_T = 0 exists.
    let (a, b, cc, d) = (1.0, 3.2, 2.8, 3.6);
    let poses: Vec<(Complex, f64)> = [40.0f64, 80.0, 120.0]
        .iter()
        .map(|t| {
            let (pa, pb) = four_bar_b(a, b, cc, d, t.to_radians(), 1.0).unwrap();
            (pa + c(0.5, 0.6) * (pb - pa), (pb - pa).arg())
        })
        .collect();
    for t in [40.0f64, 120.0] {
        let th = t.to_radians();
        let mu = ((b * b + cc * cc - (a * a + d * d - 2.0 * a * d * th.cos())) / (2.0 * b * cc))
            .acos()
            .to_degrees();
        assert!(mu > 50.0 && mu < 90.0, "{mu}");
    }
    let problem = crank_driven_task("coupler", "P", &poses, (-1.5, 5.5), 4);
    let occ = occurrences(&problem, &SearchSettings::from_problem(&problem)).unwrap();
    assert_eq!(occ.len(), 1);
    let alt = process(&problem, &occ[0], 1);
    let best = &alt.solutions[0];
    assert!(best.defects.is_empty(), "{:?}", best.defects);
    assert_eq!(best.violations.transmission, 0.0);
    let t = best.min_transmission_deg.unwrap();
    assert!(t >= 15.0, "smallest transmission angle {t}");
    // The watched angle is the coupler–rocker one (the crank's is not counted).
    assert_eq!(
        best.transmission_joints
            .iter()
            .filter(|w| w.counted)
            .count(),
        1
    );
}

/// The other end of a dyad from `p1` (length `r1`) and `p2` (length `r2`), on the side
/// `side` of `p1 → p2`.
fn dyad(p1: Complex, r1: f64, p2: Complex, r2: f64, side: f64) -> Complex {
    let e = (p2 - p1).norm();
    let x = (r1 * r1 - r2 * r2 + e * e) / (2.0 * e);
    p1 + (p2 - p1) / e * c(x, side * (r1 * r1 - x * x).sqrt())
}

/// The folded angle in degrees between `u` and `v`, in [0°, 90°].
fn folded_deg(u: Complex, v: Complex) -> f64 {
    let a = (v / u).arg().abs().to_degrees();
    a.min(180.0 - a)
}

#[test]
fn a_stephenson_six_bar_task_is_sized_again_defect_free_with_good_transmission() {
    // Built by forward kinematics: the crank-rocker above (O2 = 0, A, B, O4 = (3.6, 0))
    // with a ternary coupler carrying C = A + (0.7 − 0.4i)(B − A), and a dyad C–D–O6 with
    // |CD| = 1.5, |D O6| = 3, O6 = (0, 3), D on the right of C → O6: a Stephenson six-bar
    // (ternary ground O2, O4, O6). Guided: the follower CD (its point Q = C + (0.5 + 0.3i)(D
    // − C)), crank at 40°, 80°, 120°. Along that motion every transmission angle of the
    // mechanism (at B between B→A and B→O4, at C between C→A and C→D, at D between D→C and
    // D→O6; sampled every degree below) stays above 55°: the alternative of this topology
    // has a defect-free optimum with q_T = 0, and the search must find a defect-free
    // solution of it reaching δ.
    let (a, b, cc, d) = (1.0, 3.2, 2.8, 3.6);
    let o4 = c(d, 0.0);
    let o6 = c(0.0, 3.0);
    let at = |t: f64| {
        let (pa, pb) = four_bar_b(a, b, cc, d, t.to_radians(), 1.0).unwrap();
        let pc = pa + c(0.7, -0.4) * (pb - pa);
        let pd = dyad(pc, 1.5, o6, 3.0, -1.0);
        (pa, pb, pc, pd)
    };
    for t in 40..=120 {
        let (pa, pb, pc, pd) = at(f64::from(t));
        let smallest = folded_deg(pa - pb, o4 - pb)
            .min(folded_deg(pa - pc, pd - pc))
            .min(folded_deg(pc - pd, o6 - pd));
        assert!(smallest > 55.0, "{t}°: {smallest}");
    }
    let follower: Vec<(Complex, f64)> = [40.0, 80.0, 120.0]
        .iter()
        .map(|&t| {
            let (_, _, pc, pd) = at(t);
            (pc + c(0.5, 0.3) * (pd - pc), (pd - pc).arg())
        })
        .collect();
    let problem = crank_driven_task("follower", "Q", &follower, (-2.5, 6.5), 6);
    // The occurrence of the built topology: the ground–crank joint O2 and three new links,
    // the ternary coupler (crank, rocker, follower), the rocker (coupler, ground) and the
    // follower's link to the ground.
    let built = |o: &linksyn_synthesis::number_synthesis::Occurrence| {
        let e = o.edges();
        let neighbours = |u: u32| -> Vec<u32> {
            let mut n: Vec<u32> = e
                .iter()
                .filter_map(|&(a, b)| (a == u).then_some(b).or((b == u).then_some(a)))
                .collect();
            n.sort_unstable();
            n
        };
        let new = &o.link_ids[o.prescribed..];
        e.len() == 7
            && e.contains(&(0, 2))
            && new.len() == 3
            && new.iter().any(|&x| {
                let nx = neighbours(x);
                nx.len() == 3
                    && nx.contains(&1)
                    && nx.contains(&2)
                    && nx
                        .iter()
                        .any(|&r| r != 1 && r != 2 && neighbours(r) == [0, x])
            })
            && new.iter().any(|&l| neighbours(l) == [0, 1])
    };
    let occ = occurrences(&problem, &SearchSettings::from_problem(&problem)).unwrap();
    let mine: Vec<_> = occ.iter().filter(|o| built(o)).collect();
    assert_eq!(mine.len(), 1, "the built topology is one occurrence");
    let alt = process(&problem, mine[0], 1);
    let best = &alt.solutions[0];
    assert!(best.defects.is_empty(), "{:?}", best.defects);
    assert_eq!(best.violations.transmission, 0.0);
    let t = best.min_transmission_deg.unwrap();
    assert!(t >= 15.0, "smallest transmission angle {t}");
}

#[test]
fn positions_on_both_sides_of_a_dead_point_are_never_defect_free() {
    // A triple rocker (a = 2, b = 3, c = 2.5, d = 4): the crank swings up to
    // θ_max = acos((a² + d² − (b + c)²)/(2ad)), where coupler and rocker fold. Position 0 at
    // θ = 0 with B above A → O4, position 1 at 0.8 θ_max with B below: reaching it from
    // position 0 needs the motion through the dead point at θ_max and back.
    let (a, b, cc, d): (f64, f64, f64, f64) = (2.0, 3.0, 2.5, 4.0);
    let hi = ((a * a + d * d - (b + cc) * (b + cc)) / (2.0 * a * d)).acos();
    let (a0, b0) = four_bar_b(a, b, cc, d, 0.0, 1.0).unwrap();
    let (a1, b1) = four_bar_b(a, b, cc, d, 0.8 * hi, -1.0).unwrap();
    let (a2, b2) = four_bar_b(a, b, cc, d, 0.9 * hi, -1.0).unwrap();
    let o4 = c(d, 0.0);
    let origin = c(0.0, 0.0);
    // Nodes O2 = 0, A = 1, B = 2, O4 = 3; bodies ground, crank, coupler, rocker.
    let linkage = Linkage {
        bodies: vec![
            BodyDef::new(&[0, 3]),
            BodyDef::new(&[0, 1]),
            BodyDef::new(&[1, 2]),
            BodyDef::new(&[2, 3]),
        ],
        nodes: 4,
        ground: 0,
        input: InputJoint {
            node: 0,
            body_a: 0,
            body_b: 1,
        },
        coupled: Vec::new(),
        sliders: Vec::new(),
    };
    let positions = vec![
        vec![origin; 3],
        vec![a0, a1, a2],
        vec![b0, b1, b2],
        vec![o4; 3],
    ];
    let rotations = [0.0, 0.8 * hi, 0.9 * hi];
    let input = MotionInput {
        watched: watched_of(&linkage),
        linkage: linkage.clone(),
        positions: positions.clone(),
        input_rotation: rotations.to_vec(),
        coupled_rotation: Vec::new(),
        delta: 15f64.to_radians(),
        joints: vec![0, 1, 2, 3],
        polygon: None,
        floats: Vec::new(),
    };
    let fine = analyse_input(&input).unwrap();
    assert!(!fine.defects.is_empty());
    assert!(
        fine.defects.iter().any(|d| matches!(
            d,
            Defect::BranchModeChange { .. } | Defect::BranchDeadPoint { .. }
        )),
        "{:?}",
        fine.defects
    );
    // The search's coarse check: a branch defect at once.
    let coupler_rot = |j: usize| ((positions[2][j] - positions[1][j]) / (b0 - a0)).arg();
    let rocker_rot = |j: usize| ((positions[2][j] - o4) / (b0 - o4)).arg();
    let body_rotations = vec![
        vec![0.0; 3],
        rotations.to_vec(),
        (0..3).map(coupler_rot).collect(),
        (0..3).map(rocker_rot).collect(),
    ];
    let m = linksyn_synthesis::chain_solver::SizedMechanism {
        positions,
        rotations: body_rotations,
    };
    let verdict = MotionCheck::new(linkage, 15f64.to_radians()).check(&m);
    assert!(!verdict.defect_free);
    assert!(verdict.progress < 1.0);
}
