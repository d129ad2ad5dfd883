//! The shipped examples parse, and their numbers are the paper's (section 2.2, Table 1,
//! section 6.1) and vector set V1's.

use std::path::{Path, PathBuf};

use linksyn_synthesis::problem::{BodyRole, Problem};
use linksyn_topology::JointType;

fn example(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .join(name)
}

fn flap_tab() -> (Problem, Vec<linksyn_synthesis::Warning>) {
    linksyn_synthesis::load(&example("flap-tab.toml")).unwrap_or_else(|e| panic!("{e}"))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

#[test]
fn flap_tab_header_and_bodies_are_the_papers() {
    let (p, _) = flap_tab();
    assert_eq!(p.name, "flap-tab");
    assert_eq!(p.units, "m");
    assert_eq!(p.precision_positions, 3);
    let ids: Vec<u32> = p.bodies.iter().map(|b| b.id).collect();
    assert_eq!(ids, [0, 1, 2, 3]);
    let names: Vec<&str> = p.bodies.iter().map(|b| b.name.as_str()).collect();
    assert_eq!(names, ["ground", "flap", "tab", "actuator"]);
    assert!(p.bodies[0].is_ground());
    assert_eq!(
        (p.bodies[0].deg_min, p.bodies[0].deg_max),
        (Some(2), Some(2))
    );
    assert!(matches!(
        p.bodies[3].role,
        BodyRole::Actuator { rotations: None }
    ));
    assert_eq!(p.max_id(), 4);
}

#[test]
fn flap_tab_tasks_are_table_1() {
    let (p, _) = flap_tab();
    let flap = p.body(1).unwrap().task().unwrap();
    assert_eq!(flap.node, "N1");
    assert_eq!(flap.reference, [20.0481, 2.5553]);
    assert_eq!(
        flap.displacements,
        vec![[0.0, 0.0], [0.6527, -0.0173], [0.7986, -0.0230]]
    );
    let rot: Vec<f64> = flap
        .rotations
        .as_ref()
        .unwrap()
        .iter()
        .map(|r| r.to_degrees())
        .collect();
    for (r, want) in rot.iter().zip([0.0, -15.0, -35.0]) {
        assert!(close(*r, want), "{r} vs {want}");
    }
    assert!(close(
        flap.rotations.as_ref().unwrap()[1],
        -15f64.to_radians()
    ));
    assert_eq!((flap.d_min, flap.d_max), (2, 2));

    let tab = p.body(2).unwrap().task().unwrap();
    assert_eq!(tab.node, "N2");
    assert_eq!(tab.reference, [20.5950, 2.6066]);
    assert_eq!(
        tab.displacements,
        vec![[0.0, 0.0], [0.7643, -0.2071], [0.8645, -0.4439]]
    );
    let rot: Vec<f64> = tab
        .rotations
        .as_ref()
        .unwrap()
        .iter()
        .map(|r| r.to_degrees())
        .collect();
    for (r, want) in rot.iter().zip([0.0, -23.53, -54.96]) {
        assert!(close(*r, want), "{r} vs {want}");
    }
    assert!(tab.is_rigid_body_guidance());

    // Prescribed positions = reference + displacement.
    let pos = p.guided_positions(p.body(2).unwrap());
    assert!(close(pos[1][0], 20.5950 + 0.7643) && close(pos[1][1], 2.6066 - 0.2071));
    assert!(close(pos[2][0], 21.4595) && close(pos[2][1], 2.1627));
}

#[test]
fn flap_tab_joint_space_atlas_constraints_sizing() {
    let (p, _) = flap_tab();
    assert_eq!(p.joints.len(), 1);
    let e4 = p.joint(4).unwrap();
    assert_eq!(e4.name, "E4");
    assert_eq!(e4.kind, JointType::Revolute);
    assert_eq!(e4.bodies, [0, 3]);
    assert_eq!(e4.location, [19.9000, 2.4700]);
    assert!(e4.is_input);
    assert_eq!(
        p.allowed_space.as_deref().unwrap(),
        [
            [19.8000, 2.4700],
            [20.0481, 2.5553],
            [20.6410, 2.6221],
            [21.2657, 2.5879],
            [21.0000, 1.8000],
            [19.8000, 1.8000]
        ]
    );
    assert_eq!(p.atlas.name.as_deref(), Some("RigidOneDofR"));
    assert_eq!((p.atlas.dof, p.atlas.max_links), (1, 8));
    assert_eq!(p.atlas.joint_types, [JointType::Revolute]);
    assert_eq!(p.constraints.forbidden_joints, [[1, 2]]);
    assert!(p.constraints.pseudo_isomorphism);
    assert_eq!(p.constraints.max_occurrences, Some(100));
    let s = &p.sizing;
    assert_eq!(
        (s.seed, s.individuals_per_variable, s.generations),
        (1, 10, 120)
    );
    assert_eq!((s.crossover, s.mutation, s.lambda_max), (0.5, 0.01, 1000.0));
}

#[test]
fn flap_tab_warns_that_the_tab_leaves_the_allowed_space() {
    // N2 at positions 1 and 2 is (21.3593, 2.3995) and (21.4595, 2.1627): right of the edge
    // (21.2657, 2.5879)-(21.0, 1.8). Everything else (N1 is a polygon vertex at position 0)
    // is inside or on the boundary.
    let (_, w) = flap_tab();
    assert_eq!(w.len(), 2, "{w:#?}");
    assert_eq!(w[0].field, "bodies[2].displacements[1]");
    assert_eq!(w[1].field, "bodies[2].displacements[2]");
    assert!(
        w[0].message
            .contains("outside the allowed space at precision position 1")
    );
    assert_eq!((w[0].location.line, w[0].location.column), (40, 36));
    assert!(w[0].to_string().ends_with(
        "flap-tab.toml:40:36: warning: bodies[2].displacements[1]: guided node N2 of \"tab\" is \
         outside the allowed space at precision position 1: (21.3593, 2.3995) is 0.1489 m from it"
    ));
}

#[test]
fn flap_tab_characteristic_length_by_hand() {
    // C_H = diagonal of the bounding box of every node the problem defines:
    //   guided N1 at the 3 positions: (20.0481, 2.5553), (20.7008, 2.5380), (20.8467, 2.5323)
    //   guided N2 at the 3 positions: (20.5950, 2.6066), (21.3593, 2.3995), (21.4595, 2.1627)
    //   joint E4: (19.9000, 2.4700)
    //   polygon: x in [19.8000, 21.2657], y in [1.8000, 2.6221]
    // x_min = 19.8 (polygon), x_max = 21.4595 (N2, landing), y_min = 1.8 (polygon),
    // y_max = 2.6221 (polygon vertex 2).
    // dx = 1.6595, dy = 0.8221; dx² = 2.75394025, dy² = 0.67584841, sum = 3.42978866,
    // C_H = sqrt(3.42978866) = 1.8519688604..., L_min = C_H / 10 = 0.18519688604...
    let (p, _) = flap_tab();
    let ch = p.characteristic_length();
    assert!((ch - 1.85196886).abs() < 1e-8, "{ch}");
    assert!((ch - 3.42978866f64.sqrt()).abs() < 1e-12);
    assert!((p.l_min() - 0.185196886).abs() < 1e-9);
    assert_eq!(p.defined_nodes().len(), 6 + 1 + 6);
}

#[test]
fn fourbar_v1_is_the_vector_set() {
    let (p, w) =
        linksyn_synthesis::load(&example("fourbar-v1.toml")).unwrap_or_else(|e| panic!("{e}"));
    assert!(w.is_empty(), "{w:#?}");
    assert_eq!(p.precision_positions, 3);
    let coupler = p.body(1).unwrap();
    let pos = p.guided_positions(coupler);
    let want = [
        [0.174801595, 3.728731894],
        [0.268674712, 4.159805696],
        [-0.092459305, 4.285702839],
    ];
    for (a, b) in pos.iter().zip(want) {
        assert!(
            (a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12,
            "{a:?} vs {b:?}"
        );
    }
    let rot = coupler.task().unwrap().rotations.clone().unwrap();
    let abs = [44.089157209, 36.022723330, 30.596419295];
    for (r, a) in rot.iter().zip(abs) {
        assert!((r.to_degrees() - (a - abs[0])).abs() < 1e-9);
    }
    assert_eq!(p.atlas.max_links, 4);
    assert_eq!(p.joint(3).unwrap().location, [0.0, 0.0]);
    assert!(p.joint(3).unwrap().is_input);
    // The rocker pivot O4 = (4, 0) lies inside the allowed rectangle.
    let poly = p.allowed_space.as_deref().unwrap();
    assert!(linksyn_synthesis::problem::contains(poly, [4.0, 0.0], 0.0));
}
