//! The initial graph G_ini of the prescribed parts (step T3, section 3.1): its adjacency
//! matrix A_ini (eq. 1), its type adjacency matrix T_ini (eq. 2) and the additional data of
//! eq. (6) — N_traj, V_obj, deg_min — together with the degree, distance and forbidden-joint
//! constraints of section 3.2 expressed on its vertices.
//!
//! Vertices are the prescribed bodies in increasing order of their ids, so for the flap-tab
//! V = [v0, v1, v2, v3] with labels 𝒱(V) = [0, 1, 2, 3] as in the paper. Edges are the
//! prescribed joints.

use std::fmt::Write as _;

use linksyn_topology::{JointType, TypeMatrix};

use crate::problem::Problem;

/// A prescribed joint as an edge of G_ini.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InitialEdge {
    /// The joint's problem id (E4 → 4).
    pub joint_id: u32,
    /// The joint's name.
    pub name: String,
    /// Vertex indices (not labels) of the two bodies, `u < v`.
    pub u: usize,
    /// See `u`.
    pub v: usize,
    /// Joint type.
    pub kind: JointType,
    /// Whether the joint is an input.
    pub is_input: bool,
}

/// Bounds of eq. (10) on the graph distance from the ground to a guided vertex.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DistanceBounds {
    /// The guided body's label.
    pub label: u32,
    /// d_min.
    pub d_min: usize,
    /// d_max.
    pub d_max: usize,
}

/// The initial graph and its additional data. Vertex `i` is the body with id `labels[i]`.
#[derive(Clone, Debug, PartialEq)]
pub struct InitialGraph {
    /// Problem ids of the vertices, increasing: 𝒱(V).
    pub labels: Vec<u32>,
    /// Body names, per vertex.
    pub names: Vec<String>,
    /// T_ini: link types on the diagonal (0 ground, 1 rigid), joint codes off it.
    pub type_matrix: TypeMatrix,
    /// The prescribed joints, in row order of T_ini.
    pub edges: Vec<InitialEdge>,
    /// N_traj: ids of the nodes with imposed trajectories. Like the paper (eq. 6, N_traj =
    /// [1, 2]) we identify a guided node by the id of the body that carries it, since the
    /// file gives each guided body exactly one guided node; the node names are in
    /// [`InitialGraph::n_traj_names`]. In increasing order of body id.
    pub n_traj: Vec<u32>,
    /// Names of the nodes of `n_traj` ("N1", "N2").
    pub n_traj_names: Vec<String>,
    /// V_obj: labels of the guided vertices, index-aligned with `n_traj`.
    pub v_obj: Vec<u32>,
    /// Degree of each vertex in G_ini (eq. 6: deg_min as "automatically identified").
    pub deg_ini: Vec<usize>,
    /// Effective lower degree bound of eq. (9) per vertex: the degree in G_ini, raised to the
    /// problem's `deg_min` when that is larger (a solution contains G_ini, so the degree in
    /// G_ini is always a lower bound).
    pub deg_min: Vec<usize>,
    /// Upper degree bound of eq. (9) per vertex: the problem's `deg_max`, or
    /// `max_links - 1` (a link cannot have more joints than there are other links) when
    /// none is imposed.
    pub deg_max: Vec<usize>,
    /// Whether `deg_max[i]` was imposed by the problem (not the default).
    pub deg_max_imposed: Vec<bool>,
    /// Eq. (10) bounds, one per guided vertex, index-aligned with `v_obj`.
    pub distance: Vec<DistanceBounds>,
    /// Pairs of labels that may not be joined directly, `[low, high]`.
    pub forbidden: Vec<[u32; 2]>,
    /// Largest number of links of a solution.
    pub max_links: usize,
    /// First id free for synthesised links (the largest id in use + 1: 5 for the flap-tab).
    pub next_id: u32,
}

impl InitialGraph {
    /// Builds G_ini from a validated problem.
    pub fn new(problem: &Problem) -> Self {
        let mut bodies: Vec<_> = problem.bodies.iter().collect();
        bodies.sort_by_key(|b| b.id);
        let labels: Vec<u32> = bodies.iter().map(|b| b.id).collect();
        let index = |id: u32| {
            labels
                .binary_search(&id)
                .expect("validated: joints name bodies")
        };
        let n = labels.len();
        let mut t = TypeMatrix::new(n);
        for (i, b) in bodies.iter().enumerate() {
            t.set_link(i, b.link_type());
        }
        let mut edges = Vec::new();
        for j in &problem.joints {
            let (a, b) = (index(j.bodies[0]), index(j.bodies[1]));
            t.add_joint(a, b, j.kind);
            edges.push(InitialEdge {
                joint_id: j.id,
                name: j.name.clone(),
                u: a.min(b),
                v: a.max(b),
                kind: j.kind,
                is_input: j.is_input,
            });
        }
        edges.sort_by_key(|e| (e.u, e.v));
        let deg_ini: Vec<usize> = (0..n).map(|v| t.degree(v)).collect();
        let max_links = problem.atlas.max_links;
        let deg_min = bodies
            .iter()
            .zip(&deg_ini)
            .map(|(b, &d)| b.deg_min.map_or(d, |m| m.max(d)))
            .collect();
        let deg_max = bodies
            .iter()
            .map(|b| b.deg_max.unwrap_or(max_links - 1))
            .collect();
        let deg_max_imposed = bodies.iter().map(|b| b.deg_max.is_some()).collect();
        let guided: Vec<_> = bodies
            .iter()
            .filter_map(|b| b.task().map(|t| (b.id, t)))
            .collect();
        InitialGraph {
            names: bodies.iter().map(|b| b.name.clone()).collect(),
            type_matrix: t,
            edges,
            n_traj: guided.iter().map(|g| g.0).collect(),
            n_traj_names: guided.iter().map(|g| g.1.node.clone()).collect(),
            v_obj: guided.iter().map(|g| g.0).collect(),
            deg_ini,
            deg_min,
            deg_max,
            deg_max_imposed,
            distance: guided
                .iter()
                .map(|g| DistanceBounds {
                    label: g.0,
                    d_min: g.1.d_min,
                    d_max: g.1.d_max,
                })
                .collect(),
            forbidden: problem.constraints.forbidden_joints.clone(),
            max_links,
            // A parsed problem has ids ≤ MAX_ID, so this cannot saturate; saturating keeps a
            // hand-built `Problem` from panicking.
            next_id: problem.max_id().saturating_add(1),
            labels,
        }
    }

    /// Number of vertices n_ini = |V_ini|.
    pub fn order(&self) -> usize {
        self.labels.len()
    }

    /// The vertex carrying problem id `label`.
    pub fn vertex_of(&self, label: u32) -> Option<usize> {
        self.labels.iter().position(|&l| l == label)
    }

    /// A_ini (eq. 1): entry ij is 1 when bodies v_i and v_j are joined, else 0.
    pub fn adjacency(&self) -> Vec<Vec<u8>> {
        let n = self.order();
        (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| u8::from(i != j && self.type_matrix.joint(i, j).is_some()))
                    .collect()
            })
            .collect()
    }

    /// T_ini (eq. 2) as rows of integer entries.
    pub fn type_entries(&self) -> Vec<Vec<u8>> {
        let n = self.order();
        (0..n)
            .map(|i| (0..n).map(|j| self.type_matrix.entry(i, j)).collect())
            .collect()
    }

    /// The forbidden pairs as vertex indices.
    pub fn forbidden_vertices(&self) -> Vec<(usize, usize)> {
        self.forbidden
            .iter()
            .filter_map(|p| Some((self.vertex_of(p[0])?, self.vertex_of(p[1])?)))
            .collect()
    }

    /// A readable account of G_ini and its data, with A_ini and T_ini printed with row and
    /// column labels as in eqs. (1) and (2).
    pub fn explain(&self) -> String {
        let mut s = String::new();
        let list = |v: &[String]| v.join(", ");
        let nums = |v: &[usize]| v.iter().map(usize::to_string).collect::<Vec<_>>();
        let labels: Vec<String> = self.labels.iter().map(u32::to_string).collect();
        let _ = writeln!(
            s,
            "Initial graph G_ini: {} vertices, {} edge(s)",
            self.order(),
            self.edges.len()
        );
        let vs: Vec<String> = (0..self.order()).map(|i| format!("v{i}")).collect();
        let _ = writeln!(s, "V = [{}], labels V(V) = [{}]", list(&vs), list(&labels));
        for (i, name) in self.names.iter().enumerate() {
            let _ = writeln!(
                s,
                "  v{i} = body {} {:?} (link type {})",
                self.labels[i],
                name,
                self.type_matrix.link(i).code()
            );
        }
        if self.edges.is_empty() {
            let _ = writeln!(s, "E = [] (no prescribed joints)");
        } else {
            let _ = writeln!(s, "E:");
            for e in &self.edges {
                let _ = writeln!(
                    s,
                    "  joint {} {:?}: {} between {} and {}{}",
                    e.joint_id,
                    e.name,
                    e.kind.name(),
                    self.labels[e.u],
                    self.labels[e.v],
                    if e.is_input { ", input" } else { "" }
                );
            }
        }
        let _ = writeln!(s, "\nA_ini =");
        s.push_str(&labelled_matrix(&self.labels, &self.adjacency()));
        let _ = writeln!(s, "\nT_ini =");
        s.push_str(&labelled_matrix(&self.labels, &self.type_entries()));
        let _ = writeln!(s);
        let n_traj: Vec<String> = self
            .n_traj
            .iter()
            .zip(&self.n_traj_names)
            .map(|(id, name)| format!("{id} ({name})"))
            .collect();
        let _ = writeln!(
            s,
            "N_traj  = [{}]   (guided nodes, by the id of their body)",
            list(&n_traj)
        );
        let v_obj: Vec<String> = self.v_obj.iter().map(u32::to_string).collect();
        let _ = writeln!(s, "V_obj   = [{}]", list(&v_obj));
        let _ = writeln!(s, "deg(G_ini) = {{{}}}", list(&nums(&self.deg_ini)));
        let _ = writeln!(
            s,
            "deg_min = {{{}}}   (degree in G_ini, raised by the problem's deg_min)",
            list(&nums(&self.deg_min))
        );
        let deg_max: Vec<String> = self
            .deg_max
            .iter()
            .zip(&self.deg_max_imposed)
            .map(|(d, &imp)| if imp { d.to_string() } else { format!("{d}*") })
            .collect();
        let _ = writeln!(
            s,
            "deg_max = {{{}}}   (* not imposed: max_links - 1 = {})",
            list(&deg_max),
            self.max_links - 1
        );
        for d in &self.distance {
            let _ = writeln!(s, "{} <= dist(0, {}) <= {}", d.d_min, d.label, d.d_max);
        }
        if self.forbidden.is_empty() {
            let _ = writeln!(s, "forbidden joints: none");
        } else {
            let f: Vec<String> = self
                .forbidden
                .iter()
                .map(|p| format!("{}-{}", p[0], p[1]))
                .collect();
            let _ = writeln!(s, "forbidden joints: {}", list(&f));
        }
        let _ = writeln!(
            s,
            "at most {} links; new links are labelled from {}",
            self.max_links, self.next_id
        );
        s
    }
}

/// A square matrix with its labels above the columns and left of the rows:
///
/// ```text
///       0 1 2 3
///   0 [ 0 0 0 1 ]
///   1 [ 0 0 0 0 ]
/// ```
fn labelled_matrix(labels: &[u32], rows: &[Vec<u8>]) -> String {
    let w = labels
        .iter()
        .map(|l| l.to_string().len())
        .chain(rows.iter().flatten().map(|e| e.to_string().len()))
        .max()
        .unwrap_or(1);
    let lw = labels
        .iter()
        .map(|l| l.to_string().len())
        .max()
        .unwrap_or(1);
    let mut s = String::new();
    let head: Vec<String> = labels.iter().map(|l| format!("{l:>w$}")).collect();
    let _ = writeln!(s, "{:lw$}   {}", "", head.join(" "));
    for (l, row) in labels.iter().zip(rows) {
        let cells: Vec<String> = row.iter().map(|e| format!("{e:>w$}")).collect();
        let _ = writeln!(s, "{l:>lw$} [ {} ]", cells.join(" "));
    }
    s
}

impl From<&Problem> for InitialGraph {
    fn from(p: &Problem) -> Self {
        InitialGraph::new(p)
    }
}
