//! Number synthesis (section 3.2, step T4): every functionally different mechanism of the
//! atlas that contains the prescribed parts.
//!
//! For each mechanism of the atlas, fewest links first, every embedding of the initial
//! graph G_ini is enumerated ([`linksyn_topology::subgraph::for_each_embedding`]) under
//! the constraints:
//! 1. equality of types, eq. (8): ground onto ground, rigid onto rigid, each prescribed
//!    joint onto a joint of the same type;
//! 2. degree bounds, eq. (9);
//! 3. distance bounds from the ground to each guided body, eq. (10);
//! 4. forbidden joints between prescribed bodies (e.g. flap and tab, section 2.2). The
//!    embedding is otherwise not induced: prescribed bodies that G_ini does not join may be
//!    joined (the paper's mechanism 20 joins the actuator and the flap);
//! 5. functional distinctness: the canonical code of the synthesis matrix S (section
//!    3.1.4), where each prescribed part keeps a colour of its own and the synthesized
//!    links share one, must be new;
//! 6. pseudo-isomorphism (optional): an occurrence is dropped when an earlier kept one is a
//!    submechanism of it, i.e. obtained from it by deleting links together with their
//!    joints with the prescribed labels preserved (an induced, colour-preserving
//!    embedding);
//! 7. the occurrence limit.
//!
//! Colours of S follow eq. (5): ground 0, synthesized links 1, the other prescribed bodies
//! 2, 3, … in increasing order of their ids (flap 2, tab 3, actuator 4). Synthesized links
//! get ids after the largest id in use (eqs. 4 and 5), nearest to the ground first and then
//! in the canonical order of S, so two runs, or two functionally equal occurrences, always
//! number them alike (for the paper's eq. (5) eight-bar this gives its very numbering).

use std::collections::HashSet;

use linksyn_topology::atlas::{AtlasError, ChainSpec, JointTyping, chains, mechanisms};
use linksyn_topology::subgraph::{Pattern, for_each_embedding, has_induced_embedding};
use linksyn_topology::{CanonicalCode, JointType, TypeMatrix};

use crate::initial_graph::InitialGraph;

/// Colour of the ground in S.
const GROUND_COLOUR: u32 = 0;
/// Colour shared by all synthesized links in S.
const SYNTHESIZED_COLOUR: u32 = 1;

/// A functionally different mechanism containing the prescribed parts: a subgraph
/// occurrence of G_ini in a mechanism of the atlas.
#[derive(Clone, Debug)]
pub struct Occurrence {
    /// Sequence number among the kept occurrences, from 0, in search order.
    pub id: usize,
    /// Link ids of the vertices: the prescribed bodies first (problem ids, increasing), then
    /// the synthesized links (new ids, increasing).
    pub link_ids: Vec<u32>,
    /// Number of prescribed bodies (the first vertices).
    pub prescribed: usize,
    /// The type adjacency matrix T of the mechanism, vertices as in `link_ids`.
    pub matrix: TypeMatrix,
    /// S colours of the vertices (see the module docs).
    pub colours: Vec<u32>,
    /// Canonical code of S.
    pub synthesis_code: CanonicalCode,
    /// Index of the atlas mechanism (within its link count) it was found in.
    pub atlas_mechanism: usize,
}

impl Occurrence {
    /// Number of links, the ground included.
    pub fn links(&self) -> usize {
        self.matrix.order()
    }

    /// Number of joints.
    pub fn joints(&self) -> usize {
        self.matrix.size()
    }

    /// Joints as pairs of link ids (smaller first), sorted.
    pub fn edges(&self) -> Vec<(u32, u32)> {
        let mut e: Vec<(u32, u32)> = self
            .matrix
            .edges()
            .into_iter()
            .map(|(u, v, _)| {
                let (a, b) = (self.link_ids[u], self.link_ids[v]);
                (a.min(b), a.max(b))
            })
            .collect();
        e.sort_unstable();
        e
    }

    /// Joints with their types, as link ids.
    pub fn typed_edges(&self) -> Vec<(u32, u32, JointType)> {
        let mut e: Vec<(u32, u32, JointType)> = self
            .matrix
            .edges()
            .into_iter()
            .map(|(u, v, t)| {
                let (a, b) = (self.link_ids[u], self.link_ids[v]);
                (a.min(b), a.max(b), t)
            })
            .collect();
        e.sort_unstable();
        e
    }

    /// The vertex of link `id`.
    pub fn vertex(&self, id: u32) -> Option<usize> {
        self.link_ids.iter().position(|&l| l == id)
    }

    /// Ids of the links joined to link `id`, increasing.
    pub fn neighbours(&self, id: u32) -> Vec<u32> {
        let Some(v) = self.vertex(id) else {
            return Vec::new();
        };
        let mut n: Vec<u32> = linksyn_topology::bits::bits(self.matrix.neighbours(v))
            .map(|u| self.link_ids[u])
            .collect();
        n.sort_unstable();
        n
    }

    /// Degree of link `id`.
    pub fn degree(&self, id: u32) -> usize {
        self.vertex(id).map_or(0, |v| self.matrix.degree(v))
    }
}

/// What the search did, for reports and benchmarks.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct SearchStats {
    /// Atlas mechanisms searched.
    pub mechanisms_searched: usize,
    /// Embeddings satisfying constraints 1–4.
    pub embeddings: usize,
    /// Embeddings rejected as functionally equal to an earlier one.
    pub duplicates: usize,
    /// Occurrences dropped by the pseudo-isomorphism constraint.
    pub pseudo_isomorphic: usize,
    /// Whether the search stopped at the occurrence limit.
    pub truncated: bool,
}

/// The result of the number synthesis.
#[derive(Clone, Debug)]
pub struct NumberSynthesis {
    /// The occurrences, in search order (fewest links first).
    pub occurrences: Vec<Occurrence>,
    /// Counters.
    pub stats: SearchStats,
}

/// Settings of a search, from the problem's atlas and constraints.
#[derive(Clone, Debug)]
pub struct SearchSettings {
    /// Degrees of freedom of the atlas.
    pub dof: u32,
    /// Largest link count.
    pub max_links: usize,
    /// Whether prismatic joints may be assigned (and how many at most).
    pub max_prismatic: usize,
    /// Drop pseudo-isomorphic occurrences.
    pub pseudo_isomorphism: bool,
    /// Stop after this many occurrences (`None`: no limit).
    pub max_occurrences: Option<usize>,
}

impl SearchSettings {
    /// The settings a problem asks for.
    pub fn from_problem(problem: &crate::problem::Problem) -> Self {
        let prismatic = problem.atlas.joint_types.contains(&JointType::Prismatic);
        SearchSettings {
            dof: problem.atlas.dof,
            max_links: problem.atlas.max_links,
            max_prismatic: if prismatic {
                problem.atlas.max_links
            } else {
                0
            },
            pseudo_isomorphism: problem.constraints.pseudo_isomorphism,
            max_occurrences: problem.constraints.max_occurrences,
        }
    }
}

/// Largest number of occurrences the search is allowed to aim at: the pseudo-isomorphism
/// test compares every new occurrence with the kept ones, so the work grows with the square
/// of this number (7468 occurrences of the 10-link flap-tab take about a second; a 12-link
/// search limited to 50 000 took 330 s). At 20 000 a 12-link search takes about a minute,
/// and the whole 10-link flap-tab (estimated 19 110) still passes.
pub const MAX_ESTIMATED_OCCURRENCES: usize = 20_000;

/// Candidate occurrences per atlas mechanism used by the estimate: measured on the flap-tab
/// (17 516 embeddings in the 1911 mechanisms of up to 10 links, about 9).
const OCCURRENCES_PER_MECHANISM: usize = 10;

/// A search refused before it starts, with the estimate that made it too large.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "the search is too large to finish in useful time: {mechanisms} atlas mechanisms of up to {max_links} links give an estimated {estimate} occurrences to compare{limit}; set [constraints] max_occurrences (or --limit N) to at most {max}, or lower [atlas] max_links"
)]
pub struct TooLarge {
    /// Mechanisms in the atlas.
    pub mechanisms: usize,
    /// Largest link count.
    pub max_links: usize,
    /// Estimated occurrences to keep.
    pub estimate: usize,
    /// The limit asked for, in words.
    pub limit: String,
    /// The largest accepted estimate.
    pub max: usize,
}

/// Refuses searches that would not finish: estimates the occurrences from the size of
/// the atlas (enumerated, which takes under a second even for 12 links) and the limit.
pub fn check_size(settings: &SearchSettings, min_links: usize) -> Result<(), TooLarge> {
    let typing = if settings.max_prismatic > 0 {
        JointTyping::RevolutePrismatic {
            max_prismatic: settings.max_prismatic,
        }
    } else {
        JointTyping::RevoluteOnly
    };
    let mechanisms: usize = link_counts(settings.dof, settings.max_links, min_links)
        .into_iter()
        .filter_map(|n| chains(ChainSpec::new(settings.dof, n)).ok())
        .map(|c| mechanisms(&c, typing).len())
        .sum();
    let estimate = mechanisms.saturating_mul(OCCURRENCES_PER_MECHANISM);
    let aimed = settings
        .max_occurrences
        .map_or(estimate, |m| m.min(estimate));
    if aimed <= MAX_ESTIMATED_OCCURRENCES {
        return Ok(());
    }
    Err(TooLarge {
        mechanisms,
        max_links: settings.max_links,
        estimate,
        limit: settings
            .max_occurrences
            .map_or(" with no occurrence limit".into(), |m| {
                format!(" (limit {m})")
            }),
        max: MAX_ESTIMATED_OCCURRENCES,
    })
}

/// The pattern of G_ini with its constraints, for the subgraph search.
pub fn pattern(ini: &InitialGraph) -> Pattern {
    let n = ini.order();
    let ground = (0..n)
        .find(|&v| ini.type_matrix.link(v) == linksyn_topology::LinkType::Ground)
        .expect("a validated problem has a ground");
    let mut distance = vec![None; n];
    for d in &ini.distance {
        if let Some(v) = ini.vertex_of(d.label) {
            distance[v] = Some((d.d_min, d.d_max));
        }
    }
    Pattern {
        matrix: ini.type_matrix.clone(),
        degree: (0..n).map(|v| (ini.deg_min[v], ini.deg_max[v])).collect(),
        distance,
        root: ground,
        forbidden: ini.forbidden_vertices(),
    }
}

/// S colours of the prescribed vertices of G_ini (see the module docs).
pub fn prescribed_colours(ini: &InitialGraph) -> Vec<u32> {
    let mut next = 2;
    (0..ini.order())
        .map(|v| {
            if ini.type_matrix.link(v) == linksyn_topology::LinkType::Ground {
                GROUND_COLOUR
            } else {
                next += 1;
                next - 1
            }
        })
        .collect()
}

/// Link counts of the atlas to search: every N from the smallest chain up to `max_links`
/// for which J = (3(N − 1) − F)/2 is whole, and N ≥ the number of prescribed bodies.
pub fn link_counts(dof: u32, max_links: usize, min_links: usize) -> Vec<usize> {
    (2..=max_links)
        .filter(|&n| n >= min_links && ChainSpec::new(dof, n).joints().is_ok())
        .collect()
}

/// Runs the number synthesis.
///
/// # Errors
/// When the atlas cannot be built (a link count the atlas does not support).
pub fn search(
    ini: &InitialGraph,
    settings: &SearchSettings,
) -> Result<NumberSynthesis, AtlasError> {
    let pattern = pattern(ini);
    let colours_ini = prescribed_colours(ini);
    let k = ini.order();
    let typing = if settings.max_prismatic > 0 {
        JointTyping::RevolutePrismatic {
            max_prismatic: settings.max_prismatic,
        }
    } else {
        JointTyping::RevoluteOnly
    };
    let mut seen: HashSet<CanonicalCode> = HashSet::new();
    let mut occurrences: Vec<Occurrence> = Vec::new();
    let mut stats = SearchStats::default();
    'links: for n in link_counts(settings.dof, settings.max_links, k) {
        let chain_list = chains(ChainSpec::new(settings.dof, n))?;
        let atlas = mechanisms(&chain_list, typing);
        for (mi, mechanism) in atlas.iter().enumerate() {
            stats.mechanisms_searched += 1;
            let mut candidates: Vec<Occurrence> = Vec::new();
            for_each_embedding(&pattern, &mechanism.matrix, |map| {
                stats.embeddings += 1;
                let occurrence = occurrence_of(ini, &colours_ini, &mechanism.matrix, map, mi);
                if seen.insert(occurrence.synthesis_code.clone()) {
                    candidates.push(occurrence);
                } else {
                    stats.duplicates += 1;
                }
            });
            for mut occurrence in candidates {
                if settings.pseudo_isomorphism
                    && occurrences
                        .iter()
                        .any(|kept| is_submechanism(kept, &occurrence))
                {
                    stats.pseudo_isomorphic += 1;
                    continue;
                }
                if settings
                    .max_occurrences
                    .is_some_and(|m| occurrences.len() >= m)
                {
                    stats.truncated = true;
                    break 'links;
                }
                occurrence.id = occurrences.len();
                occurrences.push(occurrence);
            }
        }
    }
    Ok(NumberSynthesis { occurrences, stats })
}

/// Whether `small` is a submechanism of `big`: obtained from it by deleting links with
/// their joints, prescribed labels preserved. Only a proper submechanism counts (equal
/// occurrences are already rejected as functionally equal).
pub fn is_submechanism(small: &Occurrence, big: &Occurrence) -> bool {
    small.links() < big.links()
        && has_induced_embedding(&small.matrix, &small.colours, &big.matrix, &big.colours)
}

/// The occurrence for an embedding `map` (pattern vertex → host vertex).
fn occurrence_of(
    ini: &InitialGraph,
    colours_ini: &[u32],
    host: &TypeMatrix,
    map: &[usize],
    atlas_mechanism: usize,
) -> Occurrence {
    let n = host.order();
    let k = map.len();
    let mut host_colour = vec![SYNTHESIZED_COLOUR; n];
    for (i, &v) in map.iter().enumerate() {
        host_colour[v] = colours_ini[i];
    }
    let form = host.coloured(Some(&host_colour)).canonical_form();
    // New order: prescribed vertices in label order, then synthesized ones in canonical order.
    let positions = form.positions();
    let ground = map[(0..k)
        .find(|&i| ini.type_matrix.link(i) == linksyn_topology::LinkType::Ground)
        .expect("ground")];
    let dist = linksyn_topology::subgraph::distances(host.rows(), ground);
    let mut synthesized: Vec<usize> = (0..n).filter(|v| !map.contains(v)).collect();
    synthesized.sort_by_key(|&v| (dist[v], positions[v]));
    let mut perm = vec![0; n];
    let mut link_ids = Vec::with_capacity(n);
    for (i, &v) in map.iter().enumerate() {
        perm[v] = i;
        link_ids.push(ini.labels[i]);
    }
    for (s, &v) in synthesized.iter().enumerate() {
        perm[v] = k + s;
        link_ids.push(ini.next_id + s as u32);
    }
    let matrix = host.permuted(&perm);
    let mut colours = vec![0; n];
    for v in 0..n {
        colours[perm[v]] = host_colour[v];
    }
    Occurrence {
        id: 0,
        link_ids,
        prescribed: k,
        matrix,
        colours,
        synthesis_code: form.code,
        atlas_mechanism,
    }
}

/// The synthesis matrix S of an occurrence as rows of integers (eq. 5): colours on the
/// diagonal, joint codes off it, vertices in the order of `link_ids`.
pub fn synthesis_matrix(o: &Occurrence) -> Vec<Vec<u32>> {
    let n = o.links();
    (0..n)
        .map(|i| {
            (0..n)
                .map(|j| {
                    if i == j {
                        o.colours[i]
                    } else {
                        o.matrix.entry(i, j) as u32
                    }
                })
                .collect()
        })
        .collect()
}
