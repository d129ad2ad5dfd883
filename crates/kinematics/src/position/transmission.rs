//! Transmission angles: the one definition used everywhere (motion analysis, the sizing's
//! q_T, `min_transmission_deg`, the report).
//!
//! ## Which angle
//!
//! Force passes joint to joint. At a revolute joint `n` between two *moving* links `b1` and
//! `b2`, link `b1` carries the loop's force along the line from `n` to the joint where the
//! loop enters `b1`, and `b2` along the line from `n` to the joint where the loop leaves
//! `b2`. For a binary link that is its other joint; for a ternary (or higher) link it is the
//! joint of the same loop. The transmission angle is the angle at `n` between those two
//! lines:
//!
//! ```text
//!          j1 (the joint where the loop enters b1)
//!           \
//!        b1  \   ψ
//!             n ─────────── j2 (the joint where the loop leaves b2)
//!                   b2
//! ```
//!
//! Its signed value `ψ = arg((P[j2] − P[n]) / (P[j1] − P[n])) ∈ (−π, π]` changes sign only
//! when the two lines become collinear; its *folded* value `min(|ψ|, π − |ψ|) ∈ [0, π/2]`
//! is the distance from that alignment (π/2 best, 0 a dead point of the joint). For a
//! four-bar this is the classical angle at the coupler–rocker joint `B`, between `B → A`
//! and `B → O4` (law of cosines: `cos μ = (b² + c² − (a² + d² − 2ad cos θ)) / (2bc)`).
//!
//! ## Which joints are watched
//!
//! * Every joint between two moving links, once per loop of the mechanism it lies in
//!   (a joint in two loops through a ternary link has two angles; equal ones are merged).
//!   The loops are a minimum cycle basis of the link graph ([`loops`]), the independent
//!   loops the paper's decomposition also uses.
//! * Not the joints on the ground: a ground pivot joins a moving link to the frame, which
//!   takes any force.
//! * Reported but *not* counted ([`TransmissionJoint::on_input`]): the input joint and the
//!   other joints of the input link (of every input link, when there are several). The actuator imposes that link's motion; its
//!   alignment with the next link (a crank-rocker's crank and coupler in line) is a limit of
//!   the *output*, not a dead point of the input, as in the classical transmission angle,
//!   which is taken on the driven side.
//!
//! ## At a slider
//!
//! A prismatic joint is an edge of the link graph like a pin (its node joins the block to
//! the guide), so a slider closes loops. At the pin `n` of a link and a block on a **ground**
//! guide, the block carries the force across its guide: its line is the guide's normal
//! ([`GuideNormal`]), not the line to the slider's node (which is the block's pin itself in
//! linksyn's sliders). The angle between the link's line and that normal is `90° − φ`, `φ`
//! the pressure angle between the force line and the guide ([`super::slider_transmission`]):
//! 0 when the link stands normal to the guide (the block's dead point), 90° when it pushes
//! along it. On a **moving** guide the normal turns with the guide ([`GuideTurn`]); the
//! slider's own node between two moving links is not watched (its block's line has no
//! length, and in the inverted slider-crank its guide's line runs along the guide). At a
//! pin where **both** lines run to sliders' nodes (a link that is the block of one slider
//! pinned to the block of another), both are guide normals
//! ([`TransmissionJoint::across_other`]): the angle between the two guides' normals.
//!
//! ## At a pivoted cylinder's rod end
//!
//! When the input is a slider on a moving guide with one node of its own (a cylinder's
//! barrel pivoted on its trunnion G) and its block has one joint besides the slider (the
//! rod, pinned at C to the link it pushes), barrel and rod together are a two-force member
//! along G–C (the cylinder pushes along its axis). At C the rod's line is C → G (not the
//! guide's normal), and the angle **is counted**, although the rod is an input body: it is
//! what the cylinder delivers to the link it pushes (0 when the axis is along that link's
//! force line, the cylinder's dead point). The slider's own node is not watched.

use super::model::Linkage;
use crate::complex::{Complex, is_finite};

/// A watched transmission angle: at `node`, between the line to `through.0` on
/// `bodies.0` and the line to `through.1` on `bodies.1` (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub struct TransmissionJoint {
    /// The joint.
    pub node: usize,
    /// The two moving bodies it joins (`bodies.0 < bodies.1`).
    pub bodies: (usize, usize),
    /// The joint of each body that carries the loop's force to `node`.
    pub through: (usize, usize),
    /// The angle involves the input link (driven by the actuator): reported, but left out
    /// of the smallest transmission angle and of q_T.
    pub on_input: bool,
    /// At the pin of a block on a ground guide: the line on the block's side (whose
    /// `through` is the slider's node) is the guide's normal (module documentation).
    pub across: Option<GuideNormal>,
    /// When the lines on **both** sides run to sliders' nodes (a block pinned to another
    /// block, as a coupler that is the block of one slider pinned to the block of another):
    /// the other side's guide normal, `across` being the first (module documentation).
    /// Without it that line would run to a node at the pin and have no length.
    pub across_other: Option<GuideNormal>,
}

/// The guide's normal standing in for a block's force line (see the module
/// documentation): the slider's node and the unit normal of its guide at the reference
/// (fixed for a ground guide; turned with a moving guide, [`GuideTurn`]).
#[derive(Debug, Clone, Copy)]
pub struct GuideNormal {
    /// The slider's node (the `through` it replaces).
    pub slider: usize,
    /// The guide direction turned by +90°, unit length, at the reference (position 0).
    pub normal: Complex,
    /// On a moving guide: how the normal turns with it; `None` on the ground.
    pub turn: Option<GuideTurn>,
}

/// How a moving guide's normal turns: the guide's rotation is that of the line between two
/// nodes of its block or of itself (a slider keeps the two bodies' relative rotation), and
/// a node of the guide is the origin of its frame (for its direction from the slider node's
/// positions, [`TransmissionJoint::oriented`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GuideTurn {
    /// A node of the guide body (not the slider's node).
    pub origin: usize,
    /// Two nodes of the block or of the guide, rigid with it.
    pub pair: (usize, usize),
    /// `P[pair.1] − P[pair.0]` at the reference (set per mechanism by `oriented`).
    pub reference: Complex,
}

impl GuideTurn {
    /// The guide's rotation `e^{iθ}` (unit) where the nodes are at `at`; `1` when a line
    /// is degenerate.
    pub fn rotation(&self, at: impl Fn(usize) -> Option<Complex>) -> Option<Complex> {
        let v = at(self.pair.1)? - at(self.pair.0)?;
        let r = v / self.reference;
        Some(if r.norm() > 0.0 && is_finite(r) {
            r / r.norm()
        } else {
            Complex::new(1.0, 0.0)
        })
    }
}

impl GuideNormal {
    /// The normal of a guide with direction `direction` (nonzero) at the slider `slider`.
    pub fn of(slider: usize, direction: Complex) -> Self {
        let n = Complex::new(0.0, 1.0) * direction;
        GuideNormal {
            slider,
            normal: n / n.norm(),
            turn: None,
        }
    }

    /// The normal where the nodes are at `at`: turned with a moving guide.
    pub fn normal_at(&self, at: impl Fn(usize) -> Option<Complex>) -> Option<Complex> {
        match &self.turn {
            None => Some(self.normal),
            Some(t) => Some(self.normal * t.rotation(at)?),
        }
    }

    fn key(&self) -> (usize, u64, u64) {
        (
            self.slider,
            self.normal.re.to_bits(),
            self.normal.im.to_bits(),
        )
    }
}

impl PartialEq for GuideNormal {
    fn eq(&self, other: &Self) -> bool {
        self.key() == other.key()
    }
}
impl Eq for GuideNormal {}
impl PartialOrd for GuideNormal {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for GuideNormal {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.key().cmp(&other.key())
    }
}

impl TransmissionJoint {
    /// Signed angle `arg((P[through.1] − P[node]) / (P[through.0] − P[node]))` in `(−π, π]`
    /// (0 when a line is degenerate).
    pub fn signed_angle(&self, positions: &[Complex]) -> f64 {
        self.signed_angle_of(|n| Some(positions[n])).unwrap_or(0.0)
    }

    /// The signed angle with the nodes' positions given by `at` (`None` when a node has no
    /// position); at a slider the block's line is the guide's normal ([`GuideNormal`]).
    pub fn signed_angle_of(&self, at: impl Fn(usize) -> Option<Complex>) -> Option<f64> {
        let (o, a, b) = self.lines(at)?;
        Some(signed_angle(o, a, b))
    }

    /// The joint and the far ends of its two lines, `(P[node], end 0, end 1)`: the joints
    /// `through`, or at a slider the point one unit along the guide's normal.
    pub fn lines(
        &self,
        at: impl Fn(usize) -> Option<Complex>,
    ) -> Option<(Complex, Complex, Complex)> {
        let o = at(self.node)?;
        let end = |k: usize| match self.normal_of(k) {
            Some(g) => Some(o + g.normal_at(&at)?),
            None => at(k),
        };
        Some((o, end(self.through.0)?, end(self.through.1)?))
    }

    /// The guide normal standing in for the line to `through` node `k`, if any.
    pub fn normal_of(&self, k: usize) -> Option<&GuideNormal> {
        [&self.across, &self.across_other]
            .into_iter()
            .flatten()
            .find(|g| g.slider == k)
    }

    /// The normals in the order of `through` (`None` on a side whose line is not a normal).
    pub fn normals(&self) -> [Option<&GuideNormal>; 2] {
        [
            self.normal_of(self.through.0),
            self.normal_of(self.through.1),
        ]
    }

    /// This angle in a mechanism whose nodes are at `positions[node][j]` (precision
    /// positions): at a slider, the normal of that mechanism's guide, whose direction is
    /// [`super::guide_direction`] of the slider node's positions (unchanged when the node
    /// does not move).
    pub fn oriented(&self, positions: &[Vec<Complex>]) -> Self {
        let mut t = *self;
        for g in [&mut t.across, &mut t.across_other].into_iter().flatten() {
            if let Some(u) = guide_travel(g, positions).and_then(|p| super::guide_direction(&p)) {
                let turn = g.turn.map(|mut turn| {
                    turn.reference = positions[turn.pair.1][0] - positions[turn.pair.0][0];
                    turn
                });
                *g = GuideNormal {
                    turn,
                    ..GuideNormal::of(g.slider, u)
                };
            }
        }
        t
    }

    /// The folded angle `min(|ψ|, π − |ψ|) ∈ [0, π/2]`.
    pub fn folded_angle(&self, positions: &[Complex]) -> f64 {
        fold(self.signed_angle(positions))
    }
}

/// The slider node's positions in its guide's frame at the reference: its positions on a
/// ground guide, seen from the guide's origin turned back by the guide's rotation on a
/// moving one (`super::in_body_frame`).
fn guide_travel(g: &GuideNormal, positions: &[Vec<Complex>]) -> Option<Vec<Complex>> {
    let node = positions.get(g.slider)?;
    let Some(turn) = g.turn else {
        return Some(node.clone());
    };
    let (p, q) = (positions.get(turn.pair.0)?, positions.get(turn.pair.1)?);
    let reference = q[0] - p[0];
    let rotation: Vec<f64> = p
        .iter()
        .zip(q)
        .map(|(a, b)| ((b - a) / reference).arg())
        .collect();
    if !rotation.iter().all(|r| r.is_finite()) {
        return None;
    }
    let origin = positions.get(turn.origin)?;
    Some(super::in_body_frame(node, Some((origin, &rotation))))
}

/// `arg((b − o) / (a − o))`, the signed angle at `o` from `o → a` to `o → b`; 0 when a line
/// is degenerate or not finite.
pub fn signed_angle(o: Complex, a: Complex, b: Complex) -> f64 {
    let (u, v) = (a - o, b - o);
    // (`== ZERO` is `norm() == 0` without the square root: this runs for every watched
    // angle at every sample of every sweep.)
    if u == Complex::ZERO || v == Complex::ZERO || !is_finite(u) || !is_finite(v) {
        return 0.0;
    }
    (v / u).arg()
}

/// The distance of a signed angle from alignment: `min(|ψ|, π − |ψ|) ∈ [0, π/2]`.
pub fn fold(psi: f64) -> f64 {
    let m = psi.abs();
    m.min(std::f64::consts::PI - m)
}

/// How far a signed angle lies outside the admissible interval of the sizing's q_T
/// (Fig. 8): `[δ, π − δ]` when the angle is positive at the reference (`reference_sign >
/// 0`), `[−π + δ, −δ]` otherwise. Zero inside; a passage through alignment (a change of
/// sign) is always outside by more than δ.
pub fn outside_interval(psi: f64, reference_sign: f64, delta: f64) -> f64 {
    let s = if reference_sign >= 0.0 { psi } else { -psi };
    (delta - s).max(0.0) + (s - (std::f64::consts::PI - delta)).max(0.0)
}

/// The joints as edges of the link graph, like the position solver's equations: a node
/// carried by bodies `b0 < b1 < …` joins `b0` to each other one, `(node, b0, bi)`; then
/// each slider, `(node, block, guide)`.
fn joint_edges(linkage: &Linkage) -> Vec<(usize, usize, usize)> {
    let mut out = Vec::new();
    for (n, bodies) in linkage.node_bodies().iter().enumerate() {
        for &b in bodies.iter().skip(1) {
            out.push((n, bodies[0], b));
        }
    }
    out.extend(linkage.sliders.iter().map(|s| (s.node, s.block, s.guide)));
    out
}

/// The guide normal replacing the line from a joint of `block` to the slider node `node`
/// between `block` and `next`, when that is a slider of `block` on a ground guide
/// (`on_ground`) or on a moving one, whose normal turns with it ([`GuideNormal::on`]).
fn guide_normal(
    linkage: &Linkage,
    block: usize,
    next: usize,
    node: usize,
    on_ground: bool,
) -> Option<GuideNormal> {
    linkage
        .sliders
        .iter()
        .find(|s| {
            s.node == node
                && s.block == block
                && s.guide == next
                && (next == linkage.ground) == on_ground
        })
        .and_then(|s| GuideNormal::on(linkage, s))
}

impl GuideNormal {
    /// The normal of slider `s` of `linkage` at its reference direction: fixed on a ground
    /// guide; on a moving guide turning with the line between the first two nodes of the
    /// block other than the slider's (else of the guide), about a frame whose origin is the
    /// guide's first node. `None` when a moving guide has no node or no such pair.
    pub fn on(linkage: &Linkage, s: &super::SliderJoint) -> Option<GuideNormal> {
        let mut g = GuideNormal::of(s.node, s.direction);
        if s.guide == linkage.ground {
            return Some(g);
        }
        let own = |b: usize| own_nodes(linkage, b, s.node);
        let (block, guide) = (own(s.block), own(s.guide));
        let pair = [&block, &guide].into_iter().find(|n| n.len() >= 2)?;
        g.turn = Some(GuideTurn {
            origin: *guide.first()?,
            pair: (pair[0], pair[1]),
            reference: Complex::new(1.0, 0.0),
        });
        Some(g)
    }
}

/// The nodes of body `b` other than the slider's node `slider`.
fn own_nodes(linkage: &Linkage, b: usize, slider: usize) -> Vec<usize> {
    linkage.bodies[b]
        .nodes
        .iter()
        .copied()
        .filter(|&x| x != slider)
        .collect()
}

/// Whether `node` is a slider between two moving links (a guide on a moving link): no
/// angle is watched there.
fn moving_slider(linkage: &Linkage, node: usize) -> bool {
    linkage
        .sliders
        .iter()
        .any(|s| s.node == node && s.guide != linkage.ground && s.block != linkage.ground)
}

/// The joint node between two bodies (the first in node order), if any.
fn joint_between(edges: &[(usize, usize, usize)], a: usize, b: usize) -> Option<usize> {
    edges
        .iter()
        .find(|&&(_, x, y)| (x, y) == (a, b) || (x, y) == (b, a))
        .map(|e| e.0)
}

/// The independent loops of the linkage: a minimum cycle basis of its link graph (links as
/// vertices, joints as edges), each loop as its links in order around it, starting from its
/// smallest link and continuing to the smaller of its two neighbours. Horton's candidates
/// (a shortest path from a link to each end of a joint) sorted by length, then by their edge
/// set, then kept greedily when independent over GF(2), so ties are broken the same way
/// every time. Empty for a tree or for more than 64 joints.
pub fn loops(linkage: &Linkage) -> Vec<Vec<usize>> {
    let edges = joint_edges(linkage);
    let nb = linkage.bodies.len();
    if edges.len() > 64 || nb == 0 {
        return Vec::new();
    }
    let mut adjacency = vec![Vec::new(); nb];
    for (e, &(_, a, b)) in edges.iter().enumerate() {
        adjacency[a].push((b, e));
        adjacency[b].push((a, e));
    }
    let mut candidates: Vec<u64> = Vec::new();
    for root in 0..nb {
        // Breadth-first tree: the edge set of the path from `root` to every link.
        let mut path: Vec<Option<u64>> = vec![None; nb];
        path[root] = Some(0);
        let mut queue = std::collections::VecDeque::from([root]);
        while let Some(v) = queue.pop_front() {
            for &(w, e) in &adjacency[v] {
                if path[w].is_none() {
                    path[w] = Some(path[v].unwrap_or(0) | 1 << e);
                    queue.push_back(w);
                }
            }
        }
        for (e, &(_, a, b)) in edges.iter().enumerate() {
            if let (Some(pa), Some(pb)) = (path[a], path[b])
                && pa & pb == 0
                && (pa | pb) & (1 << e) == 0
            {
                candidates.push(pa | pb | 1 << e);
            }
        }
    }
    candidates.sort_by_key(|&m| (m.count_ones(), m));
    candidates.dedup();
    let components = linkage.bodies.len() - spanning_edges(nb, &edges);
    let wanted = edges.len() + components - nb;
    let mut basis: Vec<u64> = Vec::new();
    let mut reduced: Vec<u64> = Vec::new();
    for m in candidates {
        if basis.len() == wanted {
            break;
        }
        let mut r = m;
        for &p in &reduced {
            r = r.min(r ^ p);
        }
        if r != 0 {
            reduced.push(r);
            reduced.sort_unstable_by(|a, b| b.cmp(a));
            basis.push(m);
        }
    }
    basis.iter().map(|&m| cycle_order(&edges, m)).collect()
}

/// Number of edges of a spanning forest (union–find).
fn spanning_edges(n: usize, edges: &[(usize, usize, usize)]) -> usize {
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(p: &mut [usize], x: usize) -> usize {
        let mut r = x;
        while p[r] != r {
            r = p[r];
        }
        p[x] = r;
        r
    }
    let mut count = 0;
    for &(_, a, b) in edges {
        let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
        if ra != rb {
            parent[ra] = rb;
            count += 1;
        }
    }
    count
}

/// The links of a simple cycle (edge set `mask`) in order around it.
fn cycle_order(edges: &[(usize, usize, usize)], mask: u64) -> Vec<usize> {
    let used: Vec<(usize, usize)> = (0..edges.len())
        .filter(|e| mask & (1 << e) != 0)
        .map(|e| (edges[e].1, edges[e].2))
        .collect();
    let neighbours = |v: usize| -> Vec<usize> {
        let mut n: Vec<usize> = used
            .iter()
            .filter_map(|&(a, b)| (a == v).then_some(b).or((b == v).then_some(a)))
            .collect();
        n.sort_unstable();
        n
    };
    let start = used.iter().map(|&(a, b)| a.min(b)).min().unwrap_or(0);
    let mut order = vec![start];
    let mut prev = start;
    let mut cur = neighbours(start).first().copied().unwrap_or(start);
    while cur != start && order.len() <= used.len() {
        order.push(cur);
        let next = neighbours(cur).into_iter().find(|&w| w != prev);
        prev = cur;
        cur = next.unwrap_or(start);
    }
    order
}

/// Every watched transmission angle of a linkage, given its loops (each loop its links in
/// order around it, as [`loops`] gives them); see the module documentation. Sorted by joint,
/// then by the two force joints; no duplicates.
pub fn transmission_joints(linkage: &Linkage, loops: &[Vec<usize>]) -> Vec<TransmissionJoint> {
    let edges = joint_edges(linkage);
    let inputs: Vec<_> = std::iter::once(linkage.input)
        .chain(linkage.coupled.iter().map(|c| c.joint))
        .collect();
    let on_input_link = |b: usize| {
        inputs
            .iter()
            .any(|i| b == i.body_b || (b == i.body_a && b != linkage.ground))
    };
    let cylinder = Cylinder::of(linkage);
    let mut out = Vec::new();
    for cycle in loops {
        let k = cycle.len();
        if k < 3 {
            continue;
        }
        for i in 0..k {
            let (prev, b1, b2, next) = (
                cycle[(i + k - 1) % k],
                cycle[i],
                cycle[(i + 1) % k],
                cycle[(i + 2) % k],
            );
            if b1 == linkage.ground || b2 == linkage.ground {
                continue;
            }
            let (Some(n), Some(j1), Some(j2)) = (
                joint_between(&edges, b1, b2),
                joint_between(&edges, prev, b1),
                joint_between(&edges, b2, next),
            ) else {
                continue;
            };
            // A pivoted cylinder's rod carries its force along the line to the trunnion.
            let (j1, rod1) = cylinder.map_or((j1, false), |c| c.through(b1, prev, j1));
            let (j2, rod2) = cylinder.map_or((j2, false), |c| c.through(b2, next, j2));
            if moving_slider(linkage, n) {
                continue;
            }
            // A ground guide's normal first: its block's line to the slider's node has no
            // length (the node is at the block's pin); a moving guide's where none is.
            let across = [true, false].into_iter().find_map(|ground| {
                guide_normal(linkage, b2, next, j2, ground)
                    .or(guide_normal(linkage, b1, prev, j1, ground))
            });
            // The other side's normal when its line runs to a slider's node too.
            let across_other = across.and_then(|g| {
                let (block, guide, node) = if g.slider == j2 {
                    (b1, prev, j1)
                } else {
                    (b2, next, j2)
                };
                (node != g.slider)
                    .then(|| {
                        [true, false]
                            .into_iter()
                            .find_map(|ground| guide_normal(linkage, block, guide, node, ground))
                    })
                    .flatten()
            });
            let (bodies, through) = if b1 < b2 {
                ((b1, b2), (j1, j2))
            } else {
                ((b2, b1), (j2, j1))
            };
            out.push(TransmissionJoint {
                node: n,
                bodies,
                through,
                on_input: inputs.iter().any(|i| i.node == n)
                    || (on_input_link(b1) && !rod1)
                    || (on_input_link(b2) && !rod2),
                across,
                across_other,
            });
        }
    }
    out.sort();
    out.dedup();
    out
}

/// A pivoted cylinder (module documentation): the input slider on a moving guide (the
/// barrel) whose guide has one node of its own (the trunnion) and whose block (the rod) one
/// besides the slider's (the rod end). Barrel and rod together are a two-force member along
/// trunnion–rod end, the cylinder's force.
#[derive(Debug, Clone, Copy)]
struct Cylinder {
    slider: usize,
    rod: usize,
    barrel: usize,
    trunnion: usize,
}

impl Cylinder {
    fn of(linkage: &Linkage) -> Option<Cylinder> {
        let s = linkage.input_slider()?;
        if s.guide == linkage.ground {
            return None;
        }
        let own = |b: usize| own_nodes(linkage, b, s.node);
        let (&[trunnion], 1) = (own(s.guide).as_slice(), own(s.block).len()) else {
            return None;
        };
        Some(Cylinder {
            slider: s.node,
            rod: s.block,
            barrel: s.guide,
            trunnion,
        })
    }

    /// The joint `through` which body `b` carries the loop's force, entered from `prev` at
    /// `j`: the trunnion for the rod entered from the barrel at the slider (with `true`),
    /// else `j` unchanged.
    fn through(&self, b: usize, prev: usize, j: usize) -> (usize, bool) {
        if b == self.rod && prev == self.barrel && j == self.slider {
            (self.trunnion, true)
        } else {
            (j, false)
        }
    }
}

/// The range of one watched angle along a motion, accumulated sample by sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TransmissionRange {
    /// Which angle.
    pub joint: TransmissionJoint,
    /// Sign of the angle at the first sample (+1 or −1): the side q_T keeps it on.
    pub reference_sign: f64,
    /// Smallest and largest `reference_sign · ψ` over the samples.
    pub oriented: (f64, f64),
    /// Smallest folded angle and the input angle where it occurs.
    pub worst: f64,
    /// Input angle of `worst` (radians from the reference).
    pub worst_at: f64,
    /// `true` when the signed angle changed sign along the motion.
    pub sign_change: bool,
}

impl TransmissionRange {
    /// An empty range (no sample yet).
    pub fn new(joint: TransmissionJoint) -> Self {
        Self {
            joint,
            reference_sign: 0.0,
            oriented: (f64::INFINITY, f64::NEG_INFINITY),
            worst: f64::INFINITY,
            worst_at: 0.0,
            sign_change: false,
        }
    }

    /// Takes one sample of the motion into account.
    pub fn observe(&mut self, positions: &[Complex], input: f64) {
        self.observe_angle(self.joint.signed_angle(positions), input);
    }

    /// Takes one sample's signed angle `psi` at input angle `input` into account.
    pub fn observe_angle(&mut self, psi: f64, input: f64) {
        if self.reference_sign == 0.0 {
            self.reference_sign = if psi < 0.0 { -1.0 } else { 1.0 };
        }
        let s = self.reference_sign * psi;
        if s < 0.0 {
            self.sign_change = true;
        }
        self.oriented = (self.oriented.0.min(s), self.oriented.1.max(s));
        let f = fold(psi);
        if f < self.worst {
            (self.worst, self.worst_at) = (f, input);
        }
    }

    /// The largest distance of the angle outside the admissible interval `[δ, π − δ]` (on
    /// the reference's side) over the samples: this angle's term of q_T.
    pub fn outside(&self, delta: f64) -> f64 {
        if self.oriented.0 > self.oriented.1 {
            return 0.0;
        }
        outside_interval(self.oriented.0, 1.0, delta).max(outside_interval(
            self.oriented.1,
            1.0,
            delta,
        ))
    }
}

/// The smallest folded angle over the ranges not on the input link: (index, angle, input).
pub fn smallest(ranges: &[TransmissionRange]) -> Option<(usize, f64, f64)> {
    ranges
        .iter()
        .enumerate()
        .filter(|(_, r)| !r.joint.on_input && r.worst.is_finite())
        .map(|(i, r)| (i, r.worst, r.worst_at))
        .min_by(|a, b| a.1.total_cmp(&b.1))
}
