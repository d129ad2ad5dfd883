//! The pivoted cylinder of a problem: a linear actuator whose barrel pivots on the ground.
//!
//! The most common real actuator (a hydraulic cylinder, a ball screw) is no block on a
//! fixed track: its barrel B pivots on the structure at a trunnion G and its rod R slides
//! in it, the rod end pinned to the link it pushes. In the file it is a prismatic joint with
//! `input = true` joining two bodies that are not the ground (`Problem::pivoted_cylinder`),
//! the barrel the one with a prescribed revolute joint to the ground (its trunnion), the
//! rod the other; both of role `actuator` or `part`. The joint's `location` is the rod
//! end's pin at the reference (S_0). The axis runs from G to S_0, so no `direction_deg`;
//! strokes are not prescribed (they follow the rod end, `crate::cylinder`).

use linksyn_topology::JointType;

use super::model::{BodyRole, Joint, Problem};

/// The prescribed joints and bodies of a pivoted cylinder.
#[derive(Clone, Copy, Debug)]
pub struct PivotedCylinder<'a> {
    /// The prismatic input joint between barrel and rod (its location S_0, the rod end).
    pub joint: &'a Joint,
    /// The trunnion G: the barrel's prescribed revolute joint to the ground.
    pub trunnion: &'a Joint,
    /// The barrel's body id (the guide).
    pub barrel: u32,
    /// The rod's body id (the block).
    pub rod: u32,
}

impl Problem {
    /// The prismatic input joints joining two bodies neither of which is the ground (a
    /// cylinder's, pivoted or not): candidates for [`Problem::pivoted_cylinder`].
    fn moving_prismatic_inputs(&self) -> impl Iterator<Item = &Joint> {
        let ground = self.ground().id;
        self.joints.iter().filter(move |j| {
            j.is_input && j.kind == JointType::Prismatic && !j.bodies.contains(&ground)
        })
    }

    /// The pivoted cylinder, when the problem has one: a prismatic input joint between two
    /// bodies of role `actuator` or `part` of which exactly one (the barrel) has a prescribed
    /// revolute joint to the ground (the trunnion). `None` otherwise (then
    /// [`Problem::cylinder_shape_refusal`] says why a prismatic input between moving bodies is
    /// not one).
    pub fn pivoted_cylinder(&self) -> Option<PivotedCylinder<'_>> {
        let joint = self.moving_prismatic_inputs().next()?;
        self.cylinder_of(joint).ok()
    }

    /// Why the prismatic input `joint` between two moving bodies is no pivoted cylinder, or
    /// `None` when it is.
    pub fn cylinder_shape_refusal(&self, joint: &Joint) -> Option<String> {
        self.cylinder_of(joint).err()
    }

    fn cylinder_of<'a>(&'a self, joint: &'a Joint) -> Result<PivotedCylinder<'a>, String> {
        let ground = self.ground().id;
        for &b in &joint.bodies {
            let role = self.body(b).map(|b| &b.role);
            if !matches!(role, Some(BodyRole::Actuator { .. } | BodyRole::Part)) {
                return Err(format!(
                    "body {b} is neither of role \"actuator\" nor \"part\" (a cylinder's barrel and rod have no task)"
                ));
            }
        }
        let trunnion = |b: u32| {
            self.joints.iter().find(|t| {
                t.kind == JointType::Revolute && t.bodies.contains(&b) && t.bodies.contains(&ground)
            })
        };
        match joint.bodies.map(trunnion) {
            [Some(t), None] => Ok(PivotedCylinder {
                joint,
                trunnion: t,
                barrel: joint.bodies[0],
                rod: joint.bodies[1],
            }),
            [None, Some(t)] => Ok(PivotedCylinder {
                joint,
                trunnion: t,
                barrel: joint.bodies[1],
                rod: joint.bodies[0],
            }),
            [None, None] => Err(
                "neither of its bodies has a prescribed revolute joint to the ground (the barrel's trunnion)"
                    .to_string(),
            ),
            [Some(_), Some(_)] => Err(
                "both of its bodies have a prescribed revolute joint to the ground: only the barrel pivots there"
                    .to_string(),
            ),
        }
    }
}
