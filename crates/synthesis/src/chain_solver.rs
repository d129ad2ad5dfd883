//! Solving a decomposition (step D3, eq. 11): the SOCs in order, each by its
//! precision-position module, for given values of the design variables and a given choice
//! of solution branch per SOC. The result is every node's position at every precision
//! position and every link's rotations: a sized mechanism passing through the task.
//!
//! The solver is built once per decomposition ([`ChainSolver::new`]) and then evaluated
//! for many variable vectors (the genetic algorithm calls it for every individual), so the
//! set-up (initial motions, variable slots) is done once.

use linksyn_kinematics::{Complex, Tolerance, cis};
use linksyn_topology::JointType;

use crate::actuator::Actuator;
pub use crate::catalogue::SolveError;
use crate::catalogue::rigid::anchor_motion;
use crate::catalogue::{PrecisionModule, RigidInput, SocInput, SocSolution};
use crate::cylinder::Cylinder;
use crate::decomposition::{Decomposition, RigidPart, Variable, VariableKind};
use crate::initial_state::InitialState;
use crate::nodes::{NodeKind, NodeModel};
use crate::number_synthesis::Occurrence;

/// A sized mechanism: positions of every node at every precision position, rotations of
/// every link.
#[derive(Clone, Debug, PartialEq)]
pub struct SizedMechanism {
    /// `positions[node][j]`: absolute position of node `node` (index into the node model)
    /// at precision position `j`.
    pub positions: Vec<Vec<Complex>>,
    /// `rotations[v][j]`: rotation of the link at vertex `v` of the occurrence from position
    /// 0 to `j` (so `rotations[v][0] == 0`), radians.
    pub rotations: Vec<Vec<f64>>,
}

/// Where each SOC finds its chosen values in the variable vector.
#[derive(Clone, Debug, Default)]
struct Slots {
    /// Indices of the pivot's x and y.
    pivot: Option<(usize, usize)>,
    /// Indices of the chosen pin's x and y (the SOC's middle node at the reference).
    pin: Option<(usize, usize)>,
    /// Per link of the SOC (by position in the SOC), indices of its chosen rotations,
    /// one per precision position 1..n−1 (one only for the four-position dyad).
    rotations: Vec<Option<Vec<usize>>>,
}

/// Where a linear actuator finds its guide direction and strokes in the variable vector.
#[derive(Clone, Debug)]
struct ActuatorSlots {
    actuator: Actuator,
    /// Index of the guide direction, when it is a variable.
    gamma: Option<usize>,
    /// Indices of the strokes at positions 1 … n − 1, when they are variables.
    strokes: Vec<usize>,
    /// Whether the strokes are known before any SOC (chosen or prescribed: three positions),
    /// so that the node and pin are placed first.
    placed_first: bool,
}

impl ActuatorSlots {
    /// The guide direction for the variable `values`.
    fn gamma(&self, values: &[f64]) -> f64 {
        self.gamma.map_or_else(
            || self.actuator.direction.expect("a prescribed direction"),
            |i| values[i],
        )
    }

    /// The actuator's node and pin placed for the variable `values`, when its strokes are
    /// known first (among them, or prescribed: three positions; at four and five the SOC
    /// ending at the pin finds them).
    fn place(&self, values: &[f64], pos: &mut [Option<Vec<Complex>>]) {
        if !self.placed_first {
            return;
        }
        let a = &self.actuator;
        let strokes: Vec<f64> = match &a.strokes {
            Some(prescribed) => prescribed[1..].to_vec(),
            None => self.strokes.iter().map(|&i| values[i]).collect(),
        };
        let p = a.positions(self.gamma(values), &strokes);
        pos[a.slider] = Some(p.clone());
        pos[a.pin] = Some(p);
    }
}

/// A decomposition ready to be solved many times.
#[derive(Clone, Debug)]
pub struct ChainSolver {
    decomposition: Decomposition,
    /// Vertex (in the occurrence) of each SOC link.
    soc_vertices: Vec<Vec<usize>>,
    slots: Vec<Slots>,
    /// Known motion before any SOC: `Some(positions)` per node.
    initial_positions: Vec<Option<Vec<Complex>>>,
    /// Nodes whose displacements are known (zero) although their position is not: new
    /// ground pivots.
    fixed_unplaced: Vec<bool>,
    initial_rotations: Vec<Option<Vec<f64>>>,
    positions: usize,
    tol: Tolerance,
    /// Joint nodes with their names, for the coincidence check.
    joints: Vec<(usize, String)>,
    /// The linear actuator's variables, when there is one.
    actuator: Option<ActuatorSlots>,
    /// The pivoted cylinder, when there is one: placed after its rod end
    /// ([`follow_cylinder`]).
    cylinder: Option<(Cylinder, usize, usize)>,
    /// Per SOC ending at a slider on a moving guide: the guide's vertex and its nodes that
    /// are points of it (the guide's motion handed to the module, [`SocInput::guide`]).
    guides: Vec<Option<(usize, Vec<usize>)>>,
}

impl ChainSolver {
    /// Prepares the decomposition of `occurrence` for solving: `variables` are the
    /// decomposition's (in the order of [`variables_of`](crate::decomposition::variables_of)),
    /// `initial` what the problem fixes, `positions` the number of precision positions.
    pub fn new(
        occurrence: &Occurrence,
        model: &NodeModel,
        decomposition: &Decomposition,
        variables: &[Variable],
        initial: &InitialState,
        positions: usize,
    ) -> Self {
        let n = positions;
        let vars = variables;
        let mut slots: Vec<Slots> = decomposition
            .socs
            .iter()
            .map(|s| Slots {
                pivot: None,
                pin: None,
                rotations: vec![None; s.links.len()],
            })
            .collect();
        let mut actuator = initial.actuator.clone().map(|actuator| ActuatorSlots {
            placed_first: actuator.strokes_first(positions),
            actuator,
            gamma: None,
            strokes: Vec::new(),
        });
        for (idx, var) in vars.iter().enumerate() {
            let s = &decomposition.socs[var.soc];
            match &var.kind {
                VariableKind::PivotX(_) => slots[var.soc].pivot = Some((idx, idx + 1)),
                VariableKind::PinX(_) => slots[var.soc].pin = Some((idx, idx + 1)),
                VariableKind::PivotY(_) | VariableKind::PinY(_) => {}
                VariableKind::Stroke { .. } => actuator
                    .as_mut()
                    .expect("strokes belong to a linear actuator")
                    .strokes
                    .push(idx),
                VariableKind::Guide(block)
                    if actuator
                        .as_ref()
                        .is_some_and(|a| a.actuator.block == *block) =>
                {
                    actuator.as_mut().expect("checked").gamma = Some(idx);
                }
                VariableKind::Rotation { link, .. } | VariableKind::Guide(link) => {
                    let k = s
                        .links
                        .iter()
                        .position(|l| l == link)
                        .expect("link of the SOC");
                    slots[var.soc].rotations[k]
                        .get_or_insert_with(Vec::new)
                        .push(idx);
                }
            }
        }
        let soc_vertices = decomposition
            .socs
            .iter()
            .map(|s| {
                s.links
                    .iter()
                    .map(|&l| occurrence.vertex(l).expect("link"))
                    .collect()
            })
            .collect();
        let guides = decomposition
            .socs
            .iter()
            .map(|s| moving_guide(occurrence, model, s))
            .collect();
        ChainSolver {
            guides,
            decomposition: decomposition.clone(),
            soc_vertices,
            slots,
            initial_positions: initial.positions.clone(),
            fixed_unplaced: initial.fixed_unplaced.clone(),
            initial_rotations: initial.rotations.clone(),
            positions: n,
            tol: Tolerance::default(),
            joints: model
                .nodes
                .iter()
                .enumerate()
                // A slider's node sits at its block's pin by construction.
                .filter(|(_, nd)| {
                    matches!(nd.kind, NodeKind::Joint { kind, .. } if kind != JointType::Prismatic)
                })
                .map(|(i, nd)| (i, nd.name.clone()))
                .collect(),
            actuator,
            cylinder: initial.cylinder.clone().map(|c| {
                let vertex = |id: u32| occurrence.vertex(id).expect("a cylinder body is a link");
                let (barrel, rod) = (vertex(c.barrel), vertex(c.rod));
                (c, barrel, rod)
            }),
        }
    }

    /// The decomposition being solved.
    pub fn decomposition(&self) -> &Decomposition {
        &self.decomposition
    }

    /// The nodes whose positions no variable can move: prescribed nodes, and nodes of SOCs
    /// without variables whose inputs (end nodes, known rotations) are themselves forced.
    /// With three positions, a joint between a guided body and a link turning about a
    /// prescribed pivot is one (the guided body's circle point for that centre). Their
    /// positions depend only on the branch choice.
    pub fn forced_nodes(&self) -> Vec<bool> {
        self.forced().0
    }

    /// Per SOC, whether it has no variable and only forced inputs, so that it places only
    /// forced nodes (see [`Self::forced_nodes`]).
    pub fn forced_socs(&self) -> Vec<bool> {
        self.forced().1
    }

    /// `(forced nodes, forced SOCs)`.
    fn forced(&self) -> (Vec<bool>, Vec<bool>) {
        let mut node: Vec<bool> = self.initial_positions.iter().map(Option::is_some).collect();
        let mut rot: Vec<bool> = self.initial_rotations.iter().map(Option::is_some).collect();
        let mut rot_known = rot.clone();
        let mut socs = Vec::with_capacity(self.decomposition.socs.len());
        // A pivoted cylinder's node follows its rod end.
        let follow = |node: &mut Vec<bool>| {
            if let Some((c, _, _)) = &self.cylinder {
                node[c.slider] = node[c.slider] || node[c.rod_end];
            }
        };
        follow(&mut node);
        for (si, soc) in self.decomposition.socs.iter().enumerate() {
            let slots = &self.slots[si];
            let m = soc.links.len();
            let verts = &self.soc_vertices[si];
            let free = slots.pivot.is_none()
                && slots.pin.is_none()
                && slots.rotations.iter().all(Option::is_none);
            let b_ok = node[soc.nodes[m]]
                || self.fixed_unplaced[soc.nodes[m]]
                || soc.shape.ends_at_slider
                || soc.shape.ends_at_actuator;
            let rotations_ok = verts.iter().all(|&v| !rot_known[v] || rot[v]);
            let forced = free && node[soc.nodes[0]] && b_ok && rotations_ok;
            socs.push(forced);
            for &x in &soc.nodes {
                node[x] = node[x] || forced;
            }
            follow(&mut node);
            for &v in verts {
                if !rot_known[v] {
                    rot[v] = forced;
                    rot_known[v] = true;
                }
            }
        }
        (node, socs)
    }

    /// The positions of the forced nodes alone (`None` for the others), solving only the
    /// forced SOCs with the solution `branches`: what the analysis of a bound needs, without
    /// values for the variables (the forced SOCs have none).
    pub fn solve_forced(
        &self,
        branches: &[usize],
    ) -> Result<Vec<Option<Vec<Complex>>>, SolveError> {
        let mut pos: Vec<Option<Vec<Complex>>> = self.initial_positions.clone();
        let mut rot: Vec<Option<Vec<f64>>> = self.initial_rotations.clone();
        for (si, forced) in self.forced_socs().into_iter().enumerate() {
            if !forced {
                continue;
            }
            let soc = &self.decomposition.socs[si];
            let module = soc.choice.module.implementation();
            let solved = module.solve(&self.soc_input(si, &pos, &rot, &[], branches, module))?;
            if let Some(pivot) = solved.pivot {
                pos[soc.nodes[soc.links.len()]] = Some(vec![pivot; self.positions]);
            }
            let pa = pos[soc.nodes[0]]
                .clone()
                .expect("a forced SOC starts at a forced node");
            self.place(si, &pa, &solved, &mut pos, &mut rot)?;
        }
        self.follow_cylinder(&mut pos, &mut rot);
        Ok(pos)
    }

    /// Usable solution branches per SOC, for enumerating combinations.
    pub fn branch_counts(&self) -> Vec<usize> {
        self.decomposition
            .socs
            .iter()
            .map(|s| s.choice.usable)
            .collect()
    }

    /// Solves every SOC in order with the variable `values` (in the order of
    /// [`variables_of`](crate::decomposition::variables_of)) and the solution `branches`
    /// (one index per SOC), each by its module of the catalogue.
    pub fn solve(&self, values: &[f64], branches: &[usize]) -> Result<SizedMechanism, SolveError> {
        let mut pos: Vec<Option<Vec<Complex>>> = self.initial_positions.clone();
        let mut rot: Vec<Option<Vec<f64>>> = self.initial_rotations.clone();
        if let Some(a) = &self.actuator {
            a.place(values, &mut pos);
        }
        self.follow_cylinder(&mut pos, &mut rot);
        for (si, soc) in self.decomposition.socs.iter().enumerate() {
            let m = soc.links.len();
            let (a, b) = (soc.nodes[0], soc.nodes[m]);
            // A new pivot at B: chosen or found by the module; displacements zero.
            if let Some((ix, iy)) = self.slots[si].pivot {
                pos[b] = Some(vec![Complex::new(values[ix], values[iy]); self.positions]);
            }
            let module = soc.choice.module.implementation();
            let solved = {
                let input = self.soc_input(si, &pos, &rot, values, branches, module);
                module.solve(&input)?
            };
            if let Some(pivot) = solved.pivot {
                pos[b] = Some(vec![pivot; self.positions]);
            }
            let pa = pos[a].clone().expect("a SOC starts at a known node");
            self.place(si, &pa, &solved, &mut pos, &mut rot)?;
            // The actuator's node S sits at its pin C, found by this SOC.
            if let Some(act) = self
                .actuator
                .as_ref()
                .filter(|_| soc.shape.ends_at_actuator)
            {
                pos[act.actuator.slider] = pos[b].clone();
            }
            self.follow_cylinder(&mut pos, &mut rot);
        }
        let positions: Vec<Vec<Complex>> = pos
            .into_iter()
            .map(|p| p.expect("a feasible decomposition determines every node"))
            .collect();
        self.check_coincidence(&positions)?;
        Ok(SizedMechanism {
            positions,
            rotations: rot
                .into_iter()
                .map(|r| r.expect("a feasible decomposition determines every rotation"))
                .collect(),
        })
    }

    /// Places a pivoted cylinder once its rod end is placed (`crate::cylinder`): S at C,
    /// the barrel and rod turning with C about the trunnion. Nothing before that, or without
    /// a cylinder.
    fn follow_cylinder(&self, pos: &mut [Option<Vec<Complex>>], rot: &mut [Option<Vec<f64>>]) {
        let Some((c, barrel, rod)) = &self.cylinder else {
            return;
        };
        if pos[c.slider].is_some() {
            return;
        }
        let (Some(rod_end), Some(g)) = (&pos[c.rod_end], &pos[c.trunnion]) else {
            return;
        };
        let motion = Cylinder::follow(g[0], rod_end);
        pos[c.slider] = Some(motion.slider);
        rot[*barrel] = Some(motion.rotations.clone());
        rot[*rod] = Some(motion.rotations);
    }

    /// What SOC `si`'s module needs: its ends' motion, the known or chosen rotations of
    /// its links, its chosen values and branch.
    fn soc_input<'s>(
        &'s self,
        si: usize,
        pos: &'s [Option<Vec<Complex>>],
        rot: &[Option<Vec<f64>>],
        values: &[f64],
        branches: &[usize],
        module: &dyn PrecisionModule,
    ) -> SocInput<'s> {
        let n = self.positions;
        let soc = &self.decomposition.socs[si];
        let m = soc.links.len();
        let (a, b) = (soc.nodes[0], soc.nodes[m]);
        let pa = pos[a].as_deref().expect("a SOC starts at a known node");
        let disp = |p: &[Complex]| -> Vec<Complex> { p[1..].iter().map(|x| x - p[0]).collect() };
        let delta_a = disp(pa);
        let delta_b: Vec<Complex> = match &pos[b] {
            Some(pb) => disp(pb),
            None => {
                // A new pivot does not move; a slider's motion is what its module finds
                // (its right-hand side is not used).
                debug_assert!(
                    self.fixed_unplaced[b]
                        || soc.shape.ends_at_slider
                        || soc.shape.ends_at_actuator
                );
                vec![Complex::new(0.0, 0.0); n - 1]
            }
        };
        let rhs: Vec<Complex> = (0..n - 1).map(|j| delta_b[j] - delta_a[j]).collect();
        let chosen: Vec<Option<Vec<f64>>> = self.slots[si]
            .rotations
            .iter()
            .map(|s| {
                s.as_ref()
                    .map(|idx| idx.iter().map(|&i| values[i]).collect())
            })
            .collect();
        // Rotations known or chosen, per SOC link (positions 1..n−1).
        let rotations = self.soc_vertices[si]
            .iter()
            .zip(&chosen)
            .enumerate()
            .map(|(k, (&v, c))| match c {
                Some(c) if module.chosen_are_rotations_of(k) => Some(c.clone()),
                _ => rot[v].as_ref().map(|r| r[1..].to_vec()),
            })
            .collect();
        // The second SOC of a rigid link takes the first one's root.
        let branch_of = if soc.rigid.as_ref().is_some_and(|r| r.second) {
            si - 1
        } else {
            si
        };
        SocInput {
            soc: si,
            a: pa,
            b: pos[b].as_deref(),
            delta_a,
            rhs,
            rotations,
            chosen,
            branch: branches.get(branch_of).copied().unwrap_or(0),
            tol: &self.tol,
            rigid: soc.rigid.as_ref().map(|part| rigid_input(part, pos, rot)),
            guide: self.guides[si].as_ref().and_then(|(v, origins)| {
                let o = origins.iter().find_map(|&o| pos[o].as_deref())?;
                Some(linksyn_kinematics::Motion {
                    p0: o[0],
                    delta: disp(o),
                    alpha: rot[*v].as_ref()?[1..].to_vec(),
                })
            }),
            pin: self.slots[si]
                .pin
                .map(|(ix, iy)| Complex::new(values[ix], values[iy])),
            track: self
                .actuator
                .as_ref()
                .filter(|_| soc.shape.ends_at_actuator)
                .map(|a| a.actuator.track(a.gamma(values))),
        }
    }

    /// Places SOC `si`'s nodes, x_t^j = A^j + Σ_{s ≤ t} Z_s e^{iθ_s^j}, and records its
    /// links' rotations.
    fn place(
        &self,
        si: usize,
        pa: &[Complex],
        solved: &SocSolution,
        pos: &mut [Option<Vec<Complex>>],
        rot: &mut [Option<Vec<f64>>],
    ) -> Result<(), SolveError> {
        let n = self.positions;
        let soc = &self.decomposition.socs[si];
        let m = soc.links.len();
        let (z, rotations) = (&solved.links, &solved.rotations);
        for t in 1..=m {
            let node = soc.nodes[t];
            if t == m && pos[node].is_some() {
                continue;
            }
            let p: Vec<Complex> = (0..n)
                .map(|j| {
                    pa[j]
                        + (0..t)
                            .map(|s| {
                                z[s] * if j == 0 {
                                    Complex::new(1.0, 0.0)
                                } else {
                                    cis(rotations[s][j - 1])
                                }
                            })
                            .sum::<Complex>()
                })
                .collect();
            pos[node] = Some(p);
        }
        for (k, &v) in self.soc_vertices[si].iter().enumerate() {
            if rot[v].is_none() {
                let mut r = vec![0.0];
                r.extend_from_slice(&rotations[k]);
                rot[v] = Some(r);
            }
        }
        let finite = soc.nodes.iter().all(|&x| {
            pos[x]
                .as_ref()
                .is_some_and(|p| p.iter().all(|c| c.re.is_finite() && c.im.is_finite()))
        });
        if finite {
            Ok(())
        } else {
            Err(SolveError::NotFinite { soc: si })
        }
    }

    /// Two different joints at the same place at every position are no mechanism.
    fn check_coincidence(&self, positions: &[Vec<Complex>]) -> Result<(), SolveError> {
        let scale = positions
            .iter()
            .flatten()
            .map(|c| c.norm())
            .fold(1.0, f64::max);
        for (x, (a, na)) in self.joints.iter().enumerate() {
            for (b, nb) in &self.joints[x + 1..] {
                if (0..self.positions)
                    .all(|j| (positions[*a][j] - positions[*b][j]).norm() <= 1e-9 * scale)
                {
                    return Err(SolveError::CoincidentJoints(na.clone(), nb.clone()));
                }
            }
        }
        Ok(())
    }
}

/// For a SOC ending at a slider on a moving guide: the guide's vertex and its nodes other
/// than prismatic joints (points of it); `None` on the ground and for other SOCs.
fn moving_guide(
    occurrence: &Occurrence,
    model: &NodeModel,
    soc: &crate::decomposition::Soc,
) -> Option<(usize, Vec<usize>)> {
    if !soc.shape.ends_at_slider {
        return None;
    }
    let s = *soc.nodes.last()?;
    let block = *soc.links.last()?;
    let NodeKind::Joint { bodies, .. } = model.nodes[s].kind else {
        return None;
    };
    let guide = *bodies.iter().find(|&&b| b != block)?;
    let v = occurrence.vertex(guide)?;
    if occurrence.matrix.link(v) == linksyn_topology::LinkType::Ground {
        return None;
    }
    let points = model
        .nodes_of(guide)
        .iter()
        .copied()
        .filter(|&x| {
            !matches!(
                model.nodes[x].kind,
                NodeKind::Joint {
                    kind: JointType::Prismatic,
                    ..
                }
            )
        })
        .collect();
    Some((v, points))
}

/// A rigid link's anchors at solving time: each anchor's motion from its node's positions
/// and its rotations (the ground's when it has no node), and the SOC's path.
fn rigid_input(
    part: &RigidPart,
    pos: &[Option<Vec<Complex>>],
    rot: &[Option<Vec<f64>>],
) -> RigidInput {
    RigidInput {
        anchors: std::array::from_fn(|i| {
            let (b, y) = part.anchors[i];
            anchor_motion(
                y.and_then(|y| pos[y].as_deref()),
                rot[b].as_deref().expect("an anchor's rotation is known"),
            )
        }),
        path: part.path.clone(),
    }
}
