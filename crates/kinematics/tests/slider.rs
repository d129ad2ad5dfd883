//! The slider modules against mechanisms built by forward kinematics (independent of the
//! synthesis formulas): an offset slider-crank (the coupler's pin on the block is the slider
//! point) and an inverted slider-crank (a block pinned to the ground slides in a guide on the
//! coupler: the guide pivot), both placed in a general frame.

mod common;

use common::{c, deg, v1_motion};
use linksyn_kinematics::position::{
    BodyDef, InputJoint, Linkage, PositionSolver, SliderJoint, SolverOptions, StopKind,
    pin_on_guide, slider_transmission,
};
use linksyn_kinematics::{
    Complex, ModuleError, Motion, Tolerance, cis, guide_pivot, guide_pivot3, slider_circle3,
    slider_point, slider3,
};

/// The general frame the mechanisms are drawn in: rotated by 25°, shifted.
fn frame(z: Complex) -> Complex {
    c(1.7, -0.6) + cis(deg(25.0)) * z
}

const CRANK_DEG: [f64; 5] = [20.0, 55.0, 90.0, 130.0, 170.0];

/// Offset slider-crank in its own frame: crank 1 about the origin, coupler 3.2 from the crank
/// pin A to the block pin B on the line y = 0.4; coupler point P = A + (0.4 + 0.7i)(B − A).
/// Returns, per crank angle, (P, coupler angle, B) in the general frame.
fn slider_crank() -> Vec<(Complex, f64, Complex)> {
    let (e, l) = (0.4, 3.2);
    CRANK_DEG
        .iter()
        .map(|&t| {
            let a = cis(deg(t));
            let b = c(a.re + (l * l - (e - a.im).powi(2)).sqrt(), e);
            let p = a + c(0.4, 0.7) * (b - a);
            (frame(p), (b - a).arg() + deg(25.0), frame(b))
        })
        .collect()
}

fn motion_of(poses: &[(Complex, f64, Complex)]) -> Motion {
    let points: Vec<Complex> = poses.iter().map(|p| p.0).collect();
    let angles: Vec<f64> = poses.iter().map(|p| p.1).collect();
    Motion::from_poses(&points, &angles).unwrap()
}

/// The guide direction the mechanism was built with (the frame's x axis), up to sign.
fn parallel_to_guide(u: Complex) -> bool {
    (u.conj() * cis(deg(25.0))).im.abs() < 1e-9
}

/// The positions of a body point `c0` under a motion.
fn homologous(m: &Motion, c0: Complex) -> Vec<Complex> {
    let mut out = vec![c0];
    for (d, &a) in m.delta.iter().zip(&m.alpha) {
        out.push(m.p0 + d + cis(a) * (c0 - m.p0));
    }
    out
}

fn collinear(points: &[Complex]) -> bool {
    let u = points[1] - points[0];
    points[2..]
        .iter()
        .all(|p| (u.conj() * (p - points[0])).im.abs() < 1e-9 * u.norm() * (p - points[0]).norm())
}

#[test]
fn four_and_five_positions_recover_the_block_pin() {
    let poses = slider_crank();
    for n in [4, 5] {
        let found = slider_point(&motion_of(&poses[..n]), &Tolerance::default()).unwrap();
        assert!((found.point - poses[0].2).norm() < 1e-9, "n = {n}");
        assert!(parallel_to_guide(found.direction), "n = {n}");
        for (j, pose) in poses.iter().enumerate().take(n) {
            assert!((found.at(j) - pose.2).norm() < 1e-9, "n = {n}, j = {j}");
        }
    }
}

#[test]
fn three_positions_with_the_guide_direction_recover_the_block_pin() {
    let poses = slider_crank();
    let m = motion_of(&poses[..3]);
    let tol = Tolerance::default();
    let found = slider3(&m, deg(25.0), &tol).unwrap();
    assert!((found.point - poses[0].2).norm() < 1e-10);
    assert!((found.at(2) - poses[2].2).norm() < 1e-10);
    // Any other direction gives another slider point: on the circle, positions collinear
    // along that direction.
    let (centre, radius) = slider_circle3(&m, &tol).unwrap();
    assert!(((poses[0].2 - centre).norm() - radius).abs() < 1e-9);
    for gamma in [-80.0, -10.0, 40.0, 89.0] {
        let s = slider3(&m, deg(gamma), &tol).unwrap();
        assert!(
            ((s.point - centre).norm() - radius).abs() < 1e-9,
            "γ = {gamma}"
        );
        let path = homologous(&m, s.point);
        assert!(collinear(&path), "γ = {gamma}");
        let along = path[2] - path[0];
        assert!((cis(deg(gamma)).conj() * along).im.abs() < 1e-9);
        assert!((along - s.direction * s.strokes[1]).norm() < 1e-9);
    }
}

#[test]
fn the_circle_of_slider_points_passes_through_the_poles() {
    let m = v1_motion(3);
    let (centre, radius) = slider_circle3(&m, &Tolerance::default()).unwrap();
    // The pole of positions i, k: the fixed point of the displacement from i to k.
    let pts = [m.p0, m.p0 + m.delta[0], m.p0 + m.delta[1]];
    let ang = [0.0, m.alpha[0], m.alpha[1]];
    for (i, k) in [(0, 1), (0, 2), (1, 2)] {
        let r = cis(ang[k] - ang[i]);
        let pole = (pts[k] - r * pts[i]) / (1.0 - r);
        // The body point that is at the pole in positions i and k, back at position 0 (the
        // image pole for i ≠ 0).
        let pole = m.p0 + cis(-ang[i]) * (pole - pts[i]);
        assert!(
            ((pole - centre).norm() - radius).abs() < 1e-9,
            "pole {i}{k}"
        );
    }
}

#[test]
fn a_four_bar_coupler_has_one_slider_point_for_four_positions_and_none_for_five() {
    let tol = Tolerance::default();
    let m4 = v1_motion(4);
    let s = slider_point(&m4, &tol).unwrap();
    assert!(collinear(&homologous(&m4, s.point)));
    assert_eq!(
        slider_point(&v1_motion(5), &tol),
        Err(ModuleError::NoRealSolution)
    );
}

/// Inverted slider-crank in its own frame: crank 1 about the origin; the coupler is pinned to
/// the crank at A and carries a guide at distance 0.3 from A, in which a block pinned to the
/// ground at G = (2.5, 0.8) slides. Coupler point P = A + (0.9 + 0.5i) in the coupler's frame.
fn inverted_slider_crank() -> (Vec<(Complex, f64, Complex)>, Complex) {
    let (g, e) = (c(2.5, 0.8), 0.3);
    let poses = CRANK_DEG
        .iter()
        .map(|&t| {
            let a = cis(deg(t));
            // G − A = e^{iφ}(s + ie): the guide through A + ie along the coupler's x axis.
            let s = ((g - a).norm_sqr() - e * e).sqrt();
            let phi = (g - a).arg() - c(s, e).arg();
            let p = a + cis(phi) * c(0.9, 0.5);
            (frame(p), phi + deg(25.0), frame(g))
        })
        .collect();
    (poses, frame(g))
}

#[test]
fn the_guide_pivot_of_an_inverted_slider_crank_is_recovered() {
    let tol = Tolerance::default();
    let (poses, g) = inverted_slider_crank();
    for n in [4, 5] {
        let found = guide_pivot(&motion_of(&poses[..n]), &tol).unwrap();
        assert!((found.point - g).norm() < 1e-9, "n = {n}");
    }
    // Three positions: the guide's direction in the coupler at position 0 is the coupler's
    // x axis then, at angle φ_0.
    let m = motion_of(&poses[..3]);
    let found = guide_pivot3(&m, poses[0].1, &tol).unwrap();
    assert!((found.point - g).norm() < 1e-10);
}

#[test]
fn degenerate_requests_are_typed_errors() {
    let tol = Tolerance::default();
    let translation = Motion {
        p0: c(0.0, 0.0),
        delta: vec![c(1.0, 0.0), c(2.0, 1.0), c(0.5, 3.0)],
        alpha: vec![0.0; 3],
    };
    assert!(matches!(
        slider_point(&translation, &tol),
        Err(ModuleError::Singular(_))
    ));
    assert!(matches!(
        slider_point(&v1_motion(3), &tol),
        Err(ModuleError::InvalidInput(_))
    ));
    let still = Motion {
        delta: vec![c(1.0, 0.0), c(2.0, 1.0)],
        alpha: vec![0.0; 2],
        p0: c(0.0, 0.0),
    };
    assert!(slider3(&still, 0.3, &tol).is_err());
    assert!(slider3(&v1_motion(3), f64::NAN, &tol).is_err());
}

/// The offset slider-crank over a whole crank turn: the closed form puts the block pin where
/// the construction did (the branch right of the crank pin), and the transmission angle at
/// the block is the classical `cos μ = |e − r sin θ| / l`.
#[test]
fn the_slider_crank_assembles_in_closed_form_with_its_transmission_angle() {
    let (r, l, e) = (1.0, 3.2, 0.4);
    let tol = Tolerance::default();
    for step in 0..72 {
        let theta = deg(5.0 * f64::from(step));
        let a = cis(theta) * r;
        let built = c(a.re + (l * l - (e - a.im).powi(2)).sqrt(), e);
        let [left, right] = pin_on_guide(a, l, c(-2.0, e), c(3.0, 0.0), &tol).unwrap();
        assert!((right - built).norm() < 1e-12, "θ = {}", 5 * step);
        assert!(((left - a).norm() - l).abs() < 1e-12 && left.re <= right.re);
        let mu = slider_transmission(a - built, c(1.0, 0.0));
        assert!((mu.cos() - (e - r * theta.sin()).abs() / l).abs() < 1e-12);
    }
    // Out of reach: the guide farther than the coupler.
    assert_eq!(
        pin_on_guide(c(0.0, 0.0), 1.0, c(0.0, 2.0), c(1.0, 0.0), &tol),
        Err(ModuleError::NoRealSolution)
    );
    // Force line along the guide: best; normal to it: a dead point.
    assert!((slider_transmission(c(-2.0, 0.0), c(1.0, 0.0)) - deg(90.0)).abs() < 1e-15);
    assert_eq!(slider_transmission(c(0.0, 2.0), c(1.0, 0.0)), 0.0);
    assert_eq!(slider_transmission(c(0.0, 0.0), c(1.0, 0.0)), 0.0);
}

/// The offset slider-crank as a linkage: nodes O2, A, B (the coupler's pin on the block),
/// S (the slider's node, a point of the block at B), P; bodies ground [O2], crank [O2, A],
/// coupler [A, B, P], block [B, S]; S slides on the ground along x.
fn slider_crank_linkage(input_is_stroke: bool) -> (Linkage, Vec<Complex>) {
    let (r, l, e) = (1.0, 3.2, 0.4);
    let a = cis(deg(20.0)) * r;
    let b = c(a.re + (l * l - (e - a.im).powi(2)).sqrt(), e);
    let p = a + c(0.4, 0.7) * (b - a);
    let linkage = Linkage {
        bodies: vec![
            BodyDef::new(&[0]),
            BodyDef::new(&[0, 1]),
            BodyDef::new(&[1, 2, 4]),
            BodyDef::new(&[2, 3]),
        ],
        nodes: 5,
        ground: 0,
        input: if input_is_stroke {
            InputJoint {
                node: 3,
                body_a: 0,
                body_b: 3,
            }
        } else {
            InputJoint {
                node: 0,
                body_a: 0,
                body_b: 1,
            }
        },
        coupled: Vec::new(),
        sliders: vec![SliderJoint {
            node: 3,
            block: 3,
            guide: 0,
            direction: c(1.0, 0.0),
        }],
    };
    (linkage, vec![c(0.0, 0.0), a, b, b, p])
}

/// Driven by its crank through a whole turn, the slider-crank's Newton continuation keeps the
/// block pin where the closed form puts it, the block does not turn, and the slider's node
/// stays on the guide with the pin.
#[test]
fn the_slider_crank_linkage_follows_its_closed_form_over_a_turn() {
    let (linkage, reference) = slider_crank_linkage(false);
    assert_eq!(linkage.mobility(), 1);
    let solver = PositionSolver::new(&linkage, &reference, SolverOptions::default()).unwrap();
    let tol = Tolerance::default();
    let mut cfg = solver.reference_configuration();
    for step in 1..=72 {
        let input = deg(5.0 * f64::from(step));
        cfg = solver.drive(&cfg, input).unwrap();
        let at = solver.node_positions(&cfg);
        let [_, right] = pin_on_guide(at[1], 3.2, c(0.0, 0.4), c(1.0, 0.0), &tol).unwrap();
        assert!(
            (at[1] - cis(deg(20.0) + input)).norm() < 1e-9,
            "step {step}"
        );
        assert!((at[2] - right).norm() < 1e-9 && (at[3] - right).norm() < 1e-9);
        assert!(cfg.poses[3].phi.abs() < 1e-12);
    }
}

/// Driven by a linear actuator (the slider's stroke), the crank follows the circle
/// intersection, and pushing the block to its far limit (crank and coupler in line,
/// x = √((r + l)² − e²)) ends at a dead point.
#[test]
fn a_linear_actuator_drives_the_slider_crank_to_its_dead_point() {
    let (linkage, reference) = slider_crank_linkage(true);
    let solver = PositionSolver::new(&linkage, &reference, SolverOptions::default()).unwrap();
    let x0 = reference[2].re;
    let far = ((1.0f64 + 3.2).powi(2) - 0.16).sqrt();
    let mut cfg = solver.reference_configuration();
    for k in 1..=10 {
        let stroke = (far - x0) * f64::from(k) / 11.0;
        cfg = solver.drive(&cfg, stroke).unwrap();
        let at = solver.node_positions(&cfg);
        assert!((at[3] - c(x0 + stroke, 0.4)).norm() < 1e-9);
        assert!((at[1].norm() - 1.0).abs() < 1e-9 && ((at[2] - at[1]).norm() - 3.2).abs() < 1e-9);
    }
    let stop = solver.drive(&cfg, far - x0 + 0.1).unwrap_err();
    assert_eq!(stop.kind, StopKind::DeadPoint);
    let at = solver.node_positions(&stop.last);
    assert!((at[3].re - far).abs() < 1e-4, "{}", at[3].re);
}

/// The elliptic trammel: a bar whose ends ride two perpendicular ground tracks, driven by
/// the first block's stroke. Its ground carries the two guides and no node of its own, which
/// a linkage may have. The second block follows the closed form `y = √(L² − x²)` up to its
/// dead point at `x = L` (the bar along the first track).
#[test]
fn a_ground_of_guides_alone_drives_the_elliptic_trammel() {
    let len = 2.0f64;
    let a = c(1.2, 0.0);
    let b = c(0.0, (len * len - a.re * a.re).sqrt());
    // Nodes: S1, A (block 1 and bar), S2, B (block 2 and bar).
    let linkage = Linkage {
        bodies: vec![
            BodyDef::new(&[]),
            BodyDef::new(&[0, 1]),
            BodyDef::new(&[2, 3]),
            BodyDef::new(&[1, 3]),
        ],
        nodes: 4,
        ground: 0,
        input: InputJoint {
            node: 0,
            body_a: 0,
            body_b: 1,
        },
        coupled: Vec::new(),
        sliders: vec![
            SliderJoint {
                node: 0,
                block: 1,
                guide: 0,
                direction: c(1.0, 0.0),
            },
            SliderJoint {
                node: 2,
                block: 2,
                guide: 0,
                direction: c(0.0, 1.0),
            },
        ],
    };
    assert_eq!(linkage.mobility(), 1);
    let solver = PositionSolver::new(&linkage, &[a, a, b, b], SolverOptions::default()).unwrap();
    let mut cfg = solver.reference_configuration();
    for k in 1..=7 {
        let stroke = (len - a.re) * f64::from(k) / 8.0;
        cfg = solver.drive(&cfg, stroke).unwrap();
        let at = solver.node_positions(&cfg);
        let x = a.re + stroke;
        assert!(
            (at[1] - c(x, 0.0)).norm() < 1e-9,
            "A on its track at step {k}"
        );
        assert!(
            (at[3] - c(0.0, (len * len - x * x).sqrt())).norm() < 1e-9,
            "step {k}"
        );
        assert!(cfg.poses[1].phi.abs() < 1e-12 && cfg.poses[2].phi.abs() < 1e-12);
    }
    let stop = solver.drive(&cfg, len - a.re + 0.2).unwrap_err();
    assert_eq!(stop.kind, StopKind::DeadPoint);
    assert!((solver.node_positions(&stop.last)[1].re - len).abs() < 1e-4);
    // A moving body still needs a node.
    let mut nodeless = linkage.clone();
    nodeless.bodies[2] = BodyDef::new(&[]);
    assert!(nodeless.validate().is_err());
}

#[test]
fn sliders_are_validated() {
    let (mut linkage, reference) = slider_crank_linkage(false);
    linkage.bodies[0] = BodyDef::new(&[0, 3]);
    assert!(PositionSolver::new(&linkage, &reference, SolverOptions::default()).is_err());
    let (mut linkage, _) = slider_crank_linkage(false);
    linkage.sliders[0].direction = c(0.0, 0.0);
    assert!(linkage.validate().is_err());
}

/// The watched transmission angles of the slider-crank: the loop closes through the slider,
/// the angle at the block's pin B is taken against the guide's normal and is counted, and
/// over a whole crank turn its folded value is the closed form `cos μ = |e − r sin θ| / l`
/// (the angle at the crank pin is on the input link, reported only).
#[test]
fn the_transmission_angle_at_the_block_follows_the_closed_form() {
    use linksyn_kinematics::position::{loops, transmission_joints};
    let (linkage, reference) = slider_crank_linkage(false);
    let watched = transmission_joints(&linkage, &loops(&linkage));
    let at_b: Vec<_> = watched.iter().filter(|t| t.node == 2).collect();
    assert_eq!(at_b.len(), 1, "{watched:?}");
    let t = at_b[0];
    assert!(!t.on_input && t.through == (1, 3));
    let normal = t.across.expect("the block's line is the guide's normal");
    assert_eq!(normal.slider, 3);
    assert!((normal.normal - c(0.0, 1.0)).norm() < 1e-15);
    assert!(watched.iter().filter(|t| t.node != 2).all(|t| t.on_input));
    let solver = PositionSolver::new(&linkage, &reference, SolverOptions::default()).unwrap();
    let (r, l, e) = (1.0, 3.2, 0.4);
    let mut cfg = solver.reference_configuration();
    for step in 1..=72 {
        let input = deg(5.0 * f64::from(step));
        cfg = solver.drive(&cfg, input).unwrap();
        let theta = deg(20.0) + input;
        let mu = t.folded_angle(&solver.node_positions(&cfg));
        assert!(
            (mu.cos() - (e - r * theta.sin()).abs() / l).abs() < 1e-9,
            "step {step}"
        );
    }
}

/// The guide's direction from a slider node's positions: the largest displacement from
/// position 0; none when the node does not move.
#[test]
fn the_guide_direction_is_the_longest_travel() {
    use linksyn_kinematics::position::guide_direction;
    let u = guide_direction(&[c(1.0, 1.0), c(2.0, 1.5), c(-1.0, 0.0)]).unwrap();
    assert!((u - c(-2.0, -1.0)).norm() < 1e-15);
    assert_eq!(guide_direction(&[c(1.0, 1.0), c(1.0, 1.0)]), None);
}

/// The same angle whichever side of the loop the block lies on: with the bodies numbered so
/// that the loop meets the block before the coupler, the watched angle at B is still taken
/// against the guide's normal and is the same at every sample.
#[test]
fn the_angle_at_the_block_does_not_depend_on_the_body_order() {
    use linksyn_kinematics::position::{loops, transmission_joints};
    let (linkage, reference) = slider_crank_linkage(false);
    // Ground 0, block 1, coupler 2, crank 3.
    let mut swapped = linkage.clone();
    swapped.bodies = vec![
        linkage.bodies[0].clone(),
        linkage.bodies[3].clone(),
        linkage.bodies[2].clone(),
        linkage.bodies[1].clone(),
    ];
    swapped.input.body_b = 3;
    swapped.sliders[0].block = 1;
    let angle_at_b = |l: &Linkage| {
        let w = transmission_joints(l, &loops(l));
        let t = *w.iter().find(|t| t.node == 2).unwrap();
        assert!(t.across.is_some() && !t.on_input, "{w:?}");
        t
    };
    let (t, u) = (angle_at_b(&linkage), angle_at_b(&swapped));
    let solver = PositionSolver::new(&linkage, &reference, SolverOptions::default()).unwrap();
    let mut cfg = solver.reference_configuration();
    for step in 1..=36 {
        cfg = solver.drive(&cfg, deg(10.0 * f64::from(step))).unwrap();
        let p = solver.node_positions(&cfg);
        assert!((t.folded_angle(&p) - u.folded_angle(&p)).abs() < 1e-12);
    }
}

/// Two blocks pinned together, both lines at their pin guide normals: block 1 slides on a
/// horizontal ground guide (y = h), block 2 in a guide on a crank turning about the origin
/// (the line at distance d from the pivot, at angle θ), the two blocks pinned at C, where
/// both slider nodes sit. Each block carries the force across its guide, so the watched
/// angle at C is between the two guides' normals ([`TransmissionJoint::across_other`]): the
/// angle between the guides, folded `min(θ, π − θ)` (a line to a node at C would have no
/// length and give 0).
#[test]
fn a_pin_between_two_blocks_watches_the_angle_between_their_guides() {
    use linksyn_kinematics::position::{loops, transmission_joints};
    let (h, d, theta0) = (1.0, 0.3, deg(40.0));
    // C on both lines: Im(e^{iθ}(t + i d)) = h.
    let pin = |theta: f64| {
        let t = (h - d * theta.cos()) / theta.sin();
        cis(theta) * c(t, d)
    };
    let reference = |theta: f64| {
        let cp = pin(theta);
        vec![c(0.0, 0.0), cis(theta) * 1.5, cp, cp, cp]
    };
    // Nodes: 0 the crank's pivot, 1 a point of the crank, 2 the pin C, 3 and 4 the slider
    // nodes of blocks 1 (ground guide) and 2 (the crank's guide).
    let linkage = Linkage {
        bodies: vec![
            BodyDef::new(&[0]),
            BodyDef::new(&[2, 3]),
            BodyDef::new(&[2, 4]),
            BodyDef::new(&[0, 1]),
        ],
        nodes: 5,
        ground: 0,
        input: InputJoint {
            node: 0,
            body_a: 0,
            body_b: 3,
        },
        coupled: Vec::new(),
        sliders: vec![
            SliderJoint {
                node: 3,
                block: 1,
                guide: 0,
                direction: c(1.0, 0.0),
            },
            SliderJoint {
                node: 4,
                block: 2,
                guide: 3,
                direction: cis(theta0),
            },
        ],
    };
    assert_eq!(linkage.mobility(), 1);
    let watched = transmission_joints(&linkage, &loops(&linkage));
    assert_eq!(watched.len(), 1, "{watched:?}");
    // The normals at the precision positions' guides (as a sized mechanism has them).
    let positions: Vec<Vec<Complex>> = {
        let at: Vec<Vec<Complex>> = [40.0, 70.0, 110.0]
            .iter()
            .map(|&a| reference(deg(a)))
            .collect();
        (0..5).map(|n| at.iter().map(|p| p[n]).collect()).collect()
    };
    let t = watched[0].oriented(&positions);
    assert!(t.node == 2 && !t.on_input && t.through == (3, 4), "{t:?}");
    let [Some(n1), Some(n2)] = t.normals() else {
        panic!("both lines are guide normals: {t:?}");
    };
    assert!(n1.turn.is_none() && n2.turn.is_some());
    assert!(n1.normal.re.abs() < 1e-12 && (n2.normal / cis(theta0)).re.abs() < 1e-12);
    let solver =
        PositionSolver::new(&linkage, &reference(theta0), SolverOptions::default()).unwrap();
    let mut cfg = solver.reference_configuration();
    for step in 1..=40 {
        let input = deg(2.5 * f64::from(step));
        cfg = solver.drive(&cfg, input).unwrap();
        let at = solver.node_positions(&cfg);
        let theta = theta0 + input;
        assert!(
            (at[2] - pin(theta)).norm() < 1e-9,
            "C on both guides, step {step}"
        );
        let mu = t.folded_angle(&at);
        let expected = theta.min(std::f64::consts::PI - theta);
        assert!(
            (mu - expected).abs() < 1e-9,
            "step {step}: {mu} for {expected}"
        );
    }
}
