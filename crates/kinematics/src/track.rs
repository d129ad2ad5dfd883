//! A rod from a body of known motion to a point sliding on a straight ground track: the
//! RRP dyad of a slider-crank seen from its crank, as a linear actuator drives it.
//!
//! A body K has known motion (a point `P_j`, rotations `α_j`, `α_0 = 0`). A rod is pinned to
//! K at a chosen point `A` (`A_0` at the reference, so `A_j = P_j + e^{iα_j}(A_0 − P_0)`) and
//! at its other end to a block sliding on the track `S_0 + s u` (`u` a unit vector), the
//! rod end starting at `S_0` (stroke 0). The rod keeps its length `r = |S_0 − A_0|`, so at
//! every position the rod end is where the circle of radius `r` about `A_j` meets the track:
//!
//! ```text
//! |S_0 + s_j u − A_j| = r   ⇔   s_j² + 2 b_j s_j + c_j = 0,
//! b_j = Re(ū (S_0 − A_j)),   c_j = |S_0 − A_j|² − r²,
//! s_j = −b_j + σ √(b_j² − c_j).
//! ```
//!
//! Of the two roots (the rod end on either side of the foot of the perpendicular from `A_j`:
//! the RRP dyad's two closures, Sandor & Erdman, *Advanced Mechanism Design* vol. 2, 1984)
//! the one kept has the rod pointing along the track the same way as at the reference,
//! `σ = sign Re(ū (S_0 − A_0))`. The rod end crosses to the other side only with the rod
//! normal to the track, where K, driven by the stroke, stands still and turns back (its limit
//! position: `ṡ ū·(C − A) = ω (A − H)^⊥·(C − A)` forces `ω = 0` there). So the root kept is the
//! one reached from the reference while K turns one way between the positions, as a task
//! whose positions follow one another in one sense asks; the other root would have K turn
//! back in between, and a task that needs it is not sized by this module (one solution; the
//! motion check confirms every sized mechanism along its whole motion). A rod normal to the
//! track at the reference (K at its limit there) is refused as degenerate: `σ` is undefined.

use crate::complex::{Complex, is_finite};
use crate::dyad::Motion;
use crate::error::{ModuleError, Tolerance};

/// The rod found by [`rod_on_track`].
#[derive(Debug, Clone, PartialEq)]
pub struct TrackRod {
    /// The rod's vector from its pin on K to the rod end at the reference, `S_0 − A_0`.
    pub rod: Complex,
    /// The strokes `s_j` of the rod end at positions `1 … n − 1`, along `u` from `S_0`.
    pub strokes: Vec<f64>,
    /// The rod's rotations from the reference at positions `1 … n − 1`, radians.
    pub rotations: Vec<f64>,
}

/// The rod from the chosen pin `pin` (`A_0`) of the body of `motion` (its point `P` and
/// rotations) to the rod end starting at `origin` (`S_0`) on the track of unit direction
/// `direction`: the strokes and the rod's rotations at every position (module docs).
pub fn rod_on_track(
    motion: &Motion,
    pin: Complex,
    origin: Complex,
    direction: Complex,
    tol: &Tolerance,
) -> Result<TrackRod, ModuleError> {
    if motion.delta.len() != motion.alpha.len() {
        return Err(ModuleError::InvalidInput(
            "one rotation per displacement is needed".into(),
        ));
    }
    if ![pin, origin, direction, motion.p0]
        .into_iter()
        .all(is_finite)
    {
        return Err(ModuleError::InvalidInput("non-finite input".into()));
    }
    let u = direction / direction.norm();
    let rod = origin - pin;
    let r = rod.norm();
    let scale = [pin, origin, motion.p0]
        .iter()
        .map(|c| c.norm())
        .fold(r, f64::max)
        .max(f64::MIN_POSITIVE);
    if r <= tol.geometric * scale {
        return Err(ModuleError::Degenerate(
            "the rod's pin is at the rod end: the rod has no length",
        ));
    }
    let along = (u.conj() * rod).re;
    if along.abs() <= tol.geometric * r {
        return Err(ModuleError::Degenerate(
            "the rod stands normal to the track at the reference: the actuator's dead point",
        ));
    }
    let sense = along.signum();
    let arm = pin - motion.p0;
    let mut strokes = Vec::with_capacity(motion.delta.len());
    let mut rotations = Vec::with_capacity(motion.delta.len());
    for (d, &alpha) in motion.delta.iter().zip(&motion.alpha) {
        let a = motion.p0 + d + arm * Complex::from_polar(1.0, alpha);
        let w = origin - a;
        let b = (u.conj() * w).re;
        let c = w.norm_sqr() - r * r;
        let discriminant = b * b - c;
        if discriminant.is_nan() || discriminant < 0.0 {
            return Err(ModuleError::NoRealSolution);
        }
        let s = -b + sense * discriminant.sqrt();
        let end = origin + u * s;
        strokes.push(s);
        rotations.push(((end - a) / rod).arg());
    }
    if !strokes.iter().chain(&rotations).all(|x| x.is_finite()) {
        return Err(ModuleError::InvalidInput(
            "input magnitudes too large: the result is not representable in f64 (overflow)".into(),
        ));
    }
    Ok(TrackRod {
        rod,
        strokes,
        rotations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::complex::cis;

    /// A crank about O turning through four angles pushes a rod whose end runs on a track:
    /// the strokes and the rod's turns match the slider-crank's closed form
    /// (`x = r cos θ + √(l² − (r sin θ − e)²)` in the track's frame).
    #[test]
    fn a_crank_pushing_a_rod_matches_the_slider_crank_closed_form() {
        // Track frame: x along the track, the crank's pivot at (0, e) above it.
        let (r, l, e) = (0.4f64, 1.1, 0.15);
        let frame = cis(0.3);
        let shift = Complex::new(2.0, -1.0);
        let world = |p: Complex| shift + frame * p;
        let thetas = [0.4f64, 0.9, 1.5, 2.2];
        let crank = |t: f64| Complex::new(0.0, e) + cis(t) * r;
        let end = |t: f64| {
            let a = crank(t);
            Complex::new(a.re + (l * l - a.im * a.im).sqrt(), 0.0)
        };
        let o = world(Complex::new(0.0, e));
        let motion = Motion {
            p0: o,
            delta: vec![Complex::new(0.0, 0.0); 3],
            alpha: thetas[1..].iter().map(|t| t - thetas[0]).collect(),
        };
        let found = rod_on_track(
            &motion,
            world(crank(thetas[0])),
            world(end(thetas[0])),
            frame,
            &Tolerance::default(),
        )
        .unwrap();
        for (k, &t) in thetas[1..].iter().enumerate() {
            let stroke = end(t).re - end(thetas[0]).re;
            assert!((found.strokes[k] - stroke).abs() < 1e-12, "{k}");
            let turn = ((end(t) - crank(t)) / (end(thetas[0]) - crank(thetas[0]))).arg();
            assert!((found.rotations[k] - turn).abs() < 1e-12, "{k}");
        }
        assert!((found.rod.norm() - l).abs() < 1e-12);
    }

    #[test]
    fn a_track_out_of_reach_and_a_rod_normal_to_it_are_refused() {
        let tol = Tolerance::default();
        let still = |turn: f64| Motion {
            p0: Complex::new(0.0, 2.0),
            delta: vec![Complex::new(0.0, 0.0)],
            alpha: vec![turn],
        };
        // A rod from (0, 1) to the origin on the x-axis track stands normal.
        let normal = rod_on_track(
            &still(0.1),
            Complex::new(0.0, 1.0),
            Complex::new(0.0, 0.0),
            Complex::new(1.0, 0.0),
            &tol,
        );
        assert!(matches!(normal, Err(ModuleError::Degenerate(_))));
        // The pin (0.3, 1.2) turned half a turn about (0, 2) is 2.8 from the track, out of
        // reach of its rod of length 1.24: no closure.
        let far = rod_on_track(
            &still(std::f64::consts::PI),
            Complex::new(0.3, 1.2),
            Complex::new(0.0, 0.0),
            Complex::new(1.0, 0.0),
            &tol,
        );
        assert_eq!(far, Err(ModuleError::NoRealSolution));
    }
}
