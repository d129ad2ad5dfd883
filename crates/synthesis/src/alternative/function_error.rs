//! The structural error of a function generator along its whole range, not only at the
//! precision points: the mechanism is driven by the position solver from position 0 (the
//! first precision point) down to the start of x's range and up to its end, and at every
//! sample the output link's rotation is compared with the one y = f(x) asks for.

use linksyn_kinematics::Complex;
use linksyn_kinematics::position::{Configuration, PositionSolver, SolverOptions};

use crate::chain_solver::SizedMechanism;
use crate::problem::{Body, BodyRole, FunctionTask};
use crate::results::FunctionError;

use super::Alternative;

/// Samples of x over the range (the precision points are added to them).
pub const FUNCTION_SAMPLES: usize = 61;

impl Alternative<'_> {
    /// The structural error of every function output of the problem, for one mechanism
    /// (empty when the problem has none or the mechanism cannot be driven).
    pub fn function_errors(&self, m: &SizedMechanism) -> Vec<FunctionError> {
        self.problem
            .output_bodies()
            .into_iter()
            .filter_map(|b| self.function_error(b, b.output()?.function.as_ref()?, m))
            .collect()
    }

    /// The structural error of one output: `None` when the input joint is not the
    /// actuator's joint to the ground, when the linkage has further inputs (f is a
    /// function of one input; what the others do over the range is not defined), or the
    /// position solver refuses the linkage.
    fn function_error(
        &self,
        body: &Body,
        task: &FunctionTask,
        m: &SizedMechanism,
    ) -> Option<FunctionError> {
        let linkage = self.linkage.as_ref().filter(|l| l.coupled.is_empty())?;
        let (a, b) = (linkage.input.body_a, linkage.input.body_b);
        let is_actuator = |v: usize| {
            let id = self.occurrence.link_ids[v];
            matches!(
                self.problem.body(id).map(|b| &b.role),
                Some(BodyRole::Actuator { .. })
            )
        };
        // The input angle is the driven body's rotation relative to the other.
        let sign = if a == linkage.ground && is_actuator(b) {
            1.0
        } else if b == linkage.ground && is_actuator(a) {
            -1.0
        } else {
            return None;
        };
        let output = self.occurrence.vertex(body.id)?;
        let reference: Vec<Complex> = m.positions.iter().map(|p| p[0]).collect();
        let solver = PositionSolver::new(linkage, &reference, SolverOptions::default()).ok()?;
        let mut xs: Vec<f64> = (0..FUNCTION_SAMPLES)
            .map(|k| {
                let [s, e] = task.x_range;
                s + (e - s) * k as f64 / (FUNCTION_SAMPLES - 1) as f64
            })
            .chain(task.x.iter().copied())
            .collect();
        xs.sort_by(f64::total_cmp);
        xs.dedup();
        let x0 = task.x[0];
        let below: Vec<f64> = xs.iter().rev().copied().filter(|&x| x < x0).collect();
        let above: Vec<f64> = xs.iter().copied().filter(|&x| x >= x0).collect();
        let start = solver.reference_configuration();
        let drive = |samples: &[f64]| -> (Vec<(f64, f64)>, bool) {
            let mut cur = start.clone();
            let mut out = Vec::new();
            for &x in samples {
                match solver.drive(&cur, sign * task.input_rotation(x)) {
                    Ok(c) => cur = c,
                    Err(_) => return (out, false),
                }
                out.push((x, output_rotation(&cur, output)));
            }
            (out, true)
        };
        let (mut down, down_complete) = drive(&below);
        let (up, up_complete) = drive(&above);
        down.reverse();
        down.extend(up);
        Some(FunctionError::new(
            body,
            task,
            &down,
            down_complete && up_complete,
        ))
    }
}

/// The output link's rotation from the reference, radians, unwrapped along the drive.
fn output_rotation(cfg: &Configuration, output: usize) -> f64 {
    cfg.poses[output].phi
}

impl FunctionError {
    /// The error report of `samples` (x, generated output rotation), in degrees.
    fn new(body: &Body, task: &FunctionTask, samples: &[(f64, f64)], complete: bool) -> Self {
        let desired: Vec<f64> = samples
            .iter()
            .map(|&(x, _)| task.output_rotation(x).to_degrees())
            .collect();
        let generated: Vec<f64> = samples.iter().map(|s| s.1.to_degrees()).collect();
        let max_deg = desired
            .iter()
            .zip(&generated)
            .map(|(d, g)| (g - d).abs())
            .fold(0.0, f64::max);
        FunctionError {
            body: body.id,
            name: body.name.clone(),
            expression: task.expression.clone(),
            x_range: task.x_range,
            precision_x: task.x.clone(),
            max_abs_error_deg: max_deg,
            max_abs_error_y: max_deg.to_radians() * task.y_per_radian().abs(),
            complete,
            x: samples.iter().map(|s| s.0).collect(),
            input_deg: samples
                .iter()
                .map(|&(x, _)| task.input_rotation(x).to_degrees())
                .collect(),
            desired_deg: desired,
            generated_deg: generated,
        }
    }
}
