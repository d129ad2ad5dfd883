//! G_ini of the flap-tab problem is exactly the paper's eqs. (1), (2) and (6).

use std::path::Path;

use linksyn_synthesis::InitialGraph;
use linksyn_topology::{JointType, LinkType};

fn flap_tab_graph() -> InitialGraph {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/flap-tab.toml");
    let (p, _) = linksyn_synthesis::load(&path).unwrap_or_else(|e| panic!("{e}"));
    InitialGraph::new(&p)
}

#[test]
fn vertices_are_the_bodies_in_id_order() {
    let g = flap_tab_graph();
    assert_eq!(g.labels, [0, 1, 2, 3]);
    assert_eq!(g.names, ["ground", "flap", "tab", "actuator"]);
    assert_eq!(g.order(), 4);
    assert_eq!(g.vertex_of(3), Some(3));
    assert_eq!(g.vertex_of(4), None);
}

#[test]
fn adjacency_is_eq_1() {
    let g = flap_tab_graph();
    assert_eq!(
        g.adjacency(),
        vec![
            vec![0, 0, 0, 1],
            vec![0, 0, 0, 0],
            vec![0, 0, 0, 0],
            vec![1, 0, 0, 0]
        ]
    );
    assert_eq!(g.edges.len(), 1);
    let e = &g.edges[0];
    assert_eq!(
        (e.joint_id, e.u, e.v, e.kind, e.is_input),
        (4, 0, 3, JointType::Revolute, true)
    );
}

#[test]
fn type_matrix_is_eq_2() {
    let g = flap_tab_graph();
    assert_eq!(
        g.type_entries(),
        vec![
            vec![0, 0, 0, 1],
            vec![0, 1, 0, 0],
            vec![0, 0, 1, 0],
            vec![1, 0, 0, 1]
        ]
    );
    assert_eq!(
        g.type_matrix.to_string(),
        "0 0 0 1\n0 1 0 0\n0 0 1 0\n1 0 0 1\n"
    );
    assert_eq!(g.type_matrix.link(0), LinkType::Ground);
    assert_eq!(g.type_matrix.link(3), LinkType::Rigid);
}

#[test]
fn additional_data_is_eq_6_with_the_binary_ground_of_example_1() {
    let g = flap_tab_graph();
    assert_eq!(g.n_traj, [1, 2]);
    assert_eq!(g.n_traj_names, ["N1", "N2"]);
    assert_eq!(g.v_obj, [1, 2]);
    // Eq. (6): deg_min from G_ini = {1, 0, 0, 1}.
    assert_eq!(g.deg_ini, [1, 0, 0, 1]);
    // Example 1 imposes deg_min[0] = deg_max[0] = 2: the ground's bound is raised to 2.
    assert_eq!(g.deg_min, [2, 0, 0, 1]);
    assert_eq!(g.deg_max, [2, 7, 7, 7]);
    assert_eq!(g.deg_max_imposed, [true, false, false, false]);
    let d: Vec<(u32, usize, usize)> = g
        .distance
        .iter()
        .map(|d| (d.label, d.d_min, d.d_max))
        .collect();
    assert_eq!(d, [(1, 2, 2), (2, 2, 2)]);
    assert_eq!(g.forbidden, [[1, 2]]);
    assert_eq!(g.forbidden_vertices(), [(1, 2)]);
    assert_eq!((g.max_links, g.next_id), (8, 5));
}

#[test]
fn explain_prints_labelled_matrices() {
    let g = flap_tab_graph();
    let text = g.explain();
    let a_ini =
        "A_ini =\n    0 1 2 3\n0 [ 0 0 0 1 ]\n1 [ 0 0 0 0 ]\n2 [ 0 0 0 0 ]\n3 [ 1 0 0 0 ]\n";
    let t_ini =
        "T_ini =\n    0 1 2 3\n0 [ 0 0 0 1 ]\n1 [ 0 1 0 0 ]\n2 [ 0 0 1 0 ]\n3 [ 1 0 0 1 ]\n";
    assert!(text.contains(a_ini), "{text}");
    assert!(text.contains(t_ini), "{text}");
    assert!(
        text.contains("V = [v0, v1, v2, v3], labels V(V) = [0, 1, 2, 3]"),
        "{text}"
    );
    assert!(text.contains("N_traj  = [1 (N1), 2 (N2)]"), "{text}");
    assert!(text.contains("V_obj   = [1, 2]"), "{text}");
    assert!(text.contains("deg(G_ini) = {1, 0, 0, 1}"), "{text}");
    assert!(text.contains("deg_min = {2, 0, 0, 1}"), "{text}");
    assert!(text.contains("deg_max = {2, 7*, 7*, 7*}"), "{text}");
    assert!(text.contains("2 <= dist(0, 1) <= 2"), "{text}");
    assert!(text.contains("forbidden joints: 1-2"), "{text}");
    assert!(
        text.contains("joint 4 \"E4\": revolute between 0 and 3, input"),
        "{text}"
    );
}

#[test]
fn fourbar_graph() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/fourbar-v1.toml");
    let (p, _) = linksyn_synthesis::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let g = InitialGraph::from(&p);
    assert_eq!(g.labels, [0, 1, 2]);
    assert_eq!(
        g.type_entries(),
        vec![vec![0, 0, 1], vec![0, 1, 0], vec![1, 0, 1]]
    );
    assert_eq!(g.deg_min, [1, 0, 1]);
    assert_eq!(g.deg_max, [3, 3, 3]);
    assert_eq!(g.v_obj, [1]);
    assert_eq!(g.next_id, 4);
}
