//! The loop-closure form of the position equations, for linkages of revolute joints only.
//!
//! The full system has `3(B − 1)` unknowns (each moving body's centroid and rotation) and
//! two equations per revolute joint. Along a spanning tree of the body graph rooted at the
//! ground, the joint equations are linear in the positions: given every body's rotation,
//! the tree places each body from its parent, so those `2(B − 1)` equations and unknowns are
//! eliminated exactly. What remains is the loop closure: the two equations of each joint
//! off the tree (one per independent loop) and the input rows, in the `B − 1` rotations.
//!
//! Newton on this system follows the same solutions as on the full one and is far cheaper
//! (a 7 × 7 factorisation instead of 21 × 21 for an eight-bar). Its Jacobian is the Schur
//! complement of the full one's tree block, and that block's determinant is a constant
//! (±1: an incidence matrix of a tree), so `sign(det J)` changes exactly where the full
//! one's does and the continuation's fold guard is unchanged.
//!
//! Hand-written: the heart of the position analysis; no crate knows linkages.

use super::{Matrix, PositionSolver};
use crate::complex::Complex;

/// A spanning tree of the body graph rooted at the ground, and the joints off it.
#[derive(Debug, Clone)]
pub(super) struct TreeForm {
    /// Moving bodies in breadth-first order from the ground: every body comes after its
    /// parent, so one pass places them all.
    order: Vec<usize>,
    /// For each body, its parent body and the node joining them (`None` for the ground).
    parent: Vec<Option<(usize, usize)>>,
    /// Indices in the solver's `eqs` of the joint equations off the tree.
    cochords: Vec<usize>,
}

impl TreeForm {
    /// The tree of `solver`'s linkage, `None` when the loop-closure form does not apply
    /// (sliders, or a body graph that is not connected through revolute joints).
    pub(super) fn build(solver: &PositionSolver) -> Option<Self> {
        let linkage = &solver.linkage;
        if !linkage.sliders.is_empty() {
            return None;
        }
        let bodies = linkage.bodies.len();
        let mut parent = vec![None; bodies];
        let mut placed = vec![false; bodies];
        let mut on_tree = vec![false; solver.eqs.len()];
        let mut order = Vec::with_capacity(bodies);
        placed[linkage.ground] = true;
        let mut frontier = vec![linkage.ground];
        while !frontier.is_empty() {
            let mut next = Vec::new();
            for &body in &frontier {
                for (k, &(n, b0, bi)) in solver.eqs.iter().enumerate() {
                    let other = match body {
                        _ if b0 == body => bi,
                        _ if bi == body => b0,
                        _ => continue,
                    };
                    if !placed[other] {
                        placed[other] = true;
                        on_tree[k] = true;
                        parent[other] = Some((body, n));
                        order.push(other);
                        next.push(other);
                    }
                }
            }
            frontier = next;
        }
        let cochords: Vec<usize> = (0..solver.eqs.len()).filter(|&k| !on_tree[k]).collect();
        let square = 2 * cochords.len() + 1 + linkage.coupled.len() == bodies - 1;
        (order.len() == bodies - 1 && square).then_some(Self {
            order,
            parent,
            cochords,
        })
    }
}

/// A configuration placed along the tree: the full unknowns and the bodies' `e^{iφ}`.
pub(super) struct Placed {
    /// The full unknowns (centroid and rotation of every moving body).
    pub q: Vec<f64>,
    /// `e^{iφ}` of every body (1 for the ground).
    pub rot: Vec<Complex>,
}

impl PositionSolver {
    /// The configuration with the rotations `phi` (one per moving body), every body placed
    /// by its parent along the tree.
    pub(super) fn tree_unknowns(&self, tree: &TreeForm, phi: &[f64]) -> Placed {
        let mut q = vec![0.0; self.nvar()];
        for (j, &p) in phi.iter().enumerate() {
            q[3 * j + 2] = p;
        }
        let rot = self.rotations(&q);
        for &body in &tree.order {
            let (up, node) = tree.parent[body].expect("a placed moving body has a parent");
            let j = self.var[body].expect("a moving body has unknowns");
            let centre = self.point(&q, &rot, up, node)
                - rot[body] * (self.reference[node] - self.centroid[body]);
            q[3 * j] = centre.re;
            q[3 * j + 1] = centre.im;
        }
        Placed { q, rot }
    }

    /// The loop-closure residual at a configuration of [`Self::tree_unknowns`]: the rows of
    /// the joints off the tree, then the input rows (the tree's rows vanish).
    pub(super) fn tree_residual(&self, tree: &TreeForm, placed: &Placed, input: f64) -> Vec<f64> {
        let (q, rot) = (&placed.q, &placed.rot);
        let mut out = Vec::with_capacity(self.nvar() / 3);
        for &k in &tree.cochords {
            let (n, b0, bi) = self.eqs[k];
            let d = self.point(q, rot, b0, n) - self.point(q, rot, bi, n);
            out.extend([d.re, d.im]);
        }
        self.push_input_rows(q, rot, input, &mut out);
        out
    }

    /// The loop-closure Jacobian with respect to `L φ` of every moving body at a
    /// configuration of [`Self::tree_unknowns`].
    ///
    /// A point reached from the ground along the tree moves, as body `k` on its path turns
    /// (the other rotations held), by `i (X − E_k)`, `E_k` the joint to `k`'s parent and `X`
    /// where the path leaves `k`.
    pub(super) fn tree_jacobian(&self, tree: &TreeForm, placed: &Placed) -> Matrix {
        let mut m = Matrix::zeros(self.nvar() / 3);
        let (q, rot) = (&placed.q, &placed.rot);
        let i = Complex::new(0.0, 1.0);
        for (row, &k) in tree.cochords.iter().enumerate() {
            let (n, b0, bi) = self.eqs[k];
            for (start, sign) in [(b0, 1.0), (bi, -1.0)] {
                let mut body = start;
                let mut exit = self.point(q, rot, body, n);
                while let Some((up, node)) = tree.parent[body] {
                    let entry = self.point(q, rot, body, node);
                    let d: Complex = i * (exit - entry) / self.scale;
                    let j = self.var[body].expect("a moving body has unknowns");
                    *m.at(2 * row, j) += sign * d.re;
                    *m.at(2 * row + 1, j) += sign * d.im;
                    exit = entry;
                    body = up;
                }
            }
        }
        let first = 2 * tree.cochords.len();
        for (row, j, sign) in self.input_entries() {
            *m.at(first + row, j) += sign;
        }
        m
    }

    /// The rotations of the full unknowns `q`, one per moving body.
    pub(super) fn tree_rotations(&self, q: &[f64]) -> Vec<f64> {
        q.chunks(3).map(|c| c[2]).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::position::{BodyDef, InputJoint, Linkage, SolverOptions};

    /// A Stephenson six-bar (two loops) in a general reference configuration.
    fn six_bar() -> (Linkage, Vec<Complex>) {
        let body = |nodes: &[usize]| BodyDef {
            nodes: nodes.to_vec(),
        };
        let linkage = Linkage {
            bodies: vec![
                body(&[0, 1, 5]),
                body(&[0, 2]),
                body(&[2, 3, 4]),
                body(&[1, 3]),
                body(&[4, 6]),
                body(&[5, 6]),
            ],
            nodes: 7,
            ground: 0,
            input: InputJoint {
                node: 0,
                body_a: 0,
                body_b: 1,
            },
            coupled: vec![],
            sliders: vec![],
        };
        let reference = [
            (0.0, 0.0),
            (4.0, 0.0),
            (0.6, 1.5),
            (3.9, 2.4),
            (2.6, 3.6),
            (6.3, 1.1),
            (5.9, 4.2),
        ]
        .map(|(x, y)| Complex::new(x, y))
        .to_vec();
        (linkage, reference)
    }

    /// The loop-closure Jacobian is the derivative of the loop-closure residual (central
    /// differences), at a configuration away from the reference.
    #[test]
    fn jacobian_is_the_residuals_derivative() {
        let (linkage, reference) = six_bar();
        let s = PositionSolver::new(&linkage, &reference, SolverOptions::default()).unwrap();
        let tree = TreeForm::build(&s).expect("a revolute six-bar has a tree form");
        let phi = [0.3, -0.2, 0.15, 0.4, -0.1];
        let m = s.tree_jacobian(&tree, &s.tree_unknowns(&tree, &phi));
        let h = 1e-6;
        for col in 0..phi.len() {
            let at = |delta: f64| {
                let mut p = phi;
                p[col] += delta / s.scale;
                s.tree_residual(&tree, &s.tree_unknowns(&tree, &p), 0.25)
            };
            let (plus, minus) = (at(h), at(-h));
            for row in 0..phi.len() {
                let numeric = (plus[row] - minus[row]) / (2.0 * h);
                assert!(
                    (numeric - m.get(row, col)).abs() < 1e-6,
                    "row {row} col {col}: {numeric} vs {}",
                    m.get(row, col)
                );
            }
        }
    }

    /// The tree places every body so that the tree's joints hold exactly.
    #[test]
    fn tree_joints_hold() {
        let (linkage, reference) = six_bar();
        let s = PositionSolver::new(&linkage, &reference, SolverOptions::default()).unwrap();
        let tree = TreeForm::build(&s).unwrap();
        let q = s.tree_unknowns(&tree, &[0.7, -0.4, 0.2, 1.1, 0.3]);
        let full = s.f(&q.q, 0.0);
        for k in (0..s.eqs.len()).filter(|k| !tree.cochords.contains(k)) {
            assert!(full[2 * k].abs() < 1e-12 && full[2 * k + 1].abs() < 1e-12);
        }
        assert_eq!(
            tree.cochords.len(),
            2,
            "a six-bar has two independent loops"
        );
    }

    /// Along a driven motion, `det J` of the loop-closure form and of the full system keep
    /// one ratio's sign (the tree block's determinant is constant), so the fold guard sees
    /// the same branches in either form; and Newton in the loop-closure form reaches the
    /// configuration the full system's residual accepts.
    #[test]
    fn loop_closure_and_full_determinants_agree_along_a_motion() {
        let (linkage, reference) = six_bar();
        let options = SolverOptions {
            method: crate::position::Method::Newton,
            ..SolverOptions::default()
        };
        let s = PositionSolver::new(&linkage, &reference, options).unwrap();
        let tree = s
            .tree
            .as_ref()
            .expect("a revolute six-bar is solved in loop form");
        let mut cfg = s.reference_configuration();
        let mut ratio = None;
        for k in 1..=12 {
            cfg = s
                .drive(&cfg, 0.05 * k as f64)
                .expect("the crank turns 0.6 rad");
            assert!(s.residual(&cfg) < 1e-10 * s.scale);
            let q = s.to_q(&cfg);
            let placed = s.tree_unknowns(tree, &s.tree_rotations(&q));
            let reduced = crate::position::dense::lu(s.tree_jacobian(tree, &placed)).det_sign;
            let full = crate::position::dense::lu(s.jac(&q)).det_sign;
            assert!(reduced != 0.0 && full != 0.0);
            assert_eq!(
                *ratio.get_or_insert(reduced * full),
                reduced * full,
                "step {k}"
            );
        }
    }
}
