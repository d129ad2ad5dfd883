//! Precision-position modules with a prismatic (P) joint: the slider point and its inverse,
//! the guide pivot.
//!
//! A P joint keeps the relative rotation of its two links constant and lets a point of one
//! (the block) move along a line fixed in the other (the guide). Synthesising a slider for a
//! moving body with positions `B_j`, rotations `α_j` (`j = 0..n-1`, `α_0 = 0`) therefore asks
//! for a point of the body whose positions are **collinear in the guide's frame**: the
//! analogue of the circle point whose centre point has gone to infinity (Hartenberg &
//! Denavit, *Kinematic Synthesis of Linkages*, McGraw-Hill 1964, ch. 15–16, the slider as the
//! limit of the crank; Sandor & Erdman, *Advanced Mechanism Design: Analysis and Synthesis*
//! vol. 2, Prentice-Hall 1984, ch. 2, the slider dyad in the standard form).
//!
//! In the standard form, with `x = C_0 − B_0` the slider point relative to the end node (a
//! vector of the body at position 0) and `a_j = e^{iα_j} − 1`,
//!
//! ```text
//! C_j − C_0 = δ_j + a_j x = s_j u,     δ_j = B_j − B_0,   u = e^{iγ}, s_j real,     (S)
//! ```
//!
//! `u` the guide's direction and `s_j` the strokes. Two real unknowns `x` plus `γ` against
//! one real condition `Im(ū (δ_j + a_j x)) = 0` per position `j ≥ 1`:
//!
//! | positions | slider points | here |
//! |---|---|---|
//! | 3 | a circle of them, through the poles P01, P02 and the image pole of P12 ([`slider_circle3`]) | [`slider3`]: `γ` chosen, then (S) is linear in `x`: unique |
//! | 4 | one (the two circles of positions (0, p, k) meet at the pole P_0p and at it) | [`slider_point`] |
//! | 5 | none in general; one when the data come from a slider | [`slider_point`] (least squares, then checked) |
//!
//! **Four and five positions by inversion.** Put the origin at the pole of positions 0 and
//! `p` (`x_p = −δ_p / a_p`, where `C_p = C_0`), `x = x_p + t`. Then `C_p − C_0 = a_p t` and
//! `C_k − C_0 = f_k + a_k t` with `f_k = δ_k + a_k x_p`, and collinearity of `C_0, C_p, C_k`,
//! `Im((a_p t) conj(f_k + a_k t)) = 0`, divided by `|t|²` becomes *linear* in
//! `w = 1 / conj(t)`:
//!
//! ```text
//! Im(a_p conj(f_k) w) = −Im(a_p conj(a_k)),      k ≠ 0, p,
//! ```
//!
//! (inversion about the pole maps the circles through it to lines): two lines for four
//! positions meet in one point, three for five positions meet only when the data admit a
//! slider. `w = 0` is a slider point at infinity (no finite solution).
//!
//! **The guide pivot** is the same problem for the inverse motion (the ground seen from the
//! body): a ground point `G` whose positions in the body's frame are collinear, i.e. a block
//! pinned to the ground at `G` sliding in a guide fixed on the body (the inverted slider
//! crank). [`guide_pivot3`] and [`guide_pivot`] invert the motion and call the slider point.

use crate::complex::{Complex, cis, cis_m1, cross, is_finite, wrap};
use crate::dyad::Motion;
use crate::error::{ModuleError, Tolerance};
use crate::finite::{AllFinite, representable};

/// A synthesised slider: a point of the moving body sliding along a line fixed in the guide.
#[derive(Debug, Clone, PartialEq)]
pub struct Slider {
    /// The slider point `C_0` at position 0 (absolute coordinates).
    pub point: Complex,
    /// Unit direction `u` of the guide at position 0, with its angle in `(−π/2, π/2]` unless
    /// chosen by the caller ([`slider3`] keeps the given direction).
    pub direction: Complex,
    /// Strokes `s_j`, `j = 1..n-1`: `C_j = C_0 + s_j u` (in the guide's frame).
    pub strokes: Vec<f64>,
}

impl Slider {
    /// The slider point at position `j` (`j = 0` the reference), in the guide's frame.
    pub fn at(&self, j: usize) -> Complex {
        if j == 0 {
            self.point
        } else {
            self.point + self.direction * self.strokes[j - 1]
        }
    }
}

impl AllFinite for Slider {
    fn all_finite(&self) -> bool {
        [self.point, self.direction].all_finite() && self.strokes.all_finite()
    }
}

/// The circle of slider points of three positions: every point of the body whose three
/// positions are collinear lies on it, and so do the poles P01, P02 and the image pole of P12
/// (the body point whose positions 1 and 2 coincide: two of its three positions coincide).
/// Returns `(centre, radius)` at position 0.
///
/// From (S), `F(x) = Im((δ_1 + a_1 x) conj(δ_2 + a_2 x)) = K |x|² + Im(x b) + c = 0` with
/// `K = Im(a_1 conj a_2)`, `b = a_1 conj δ_2 − a_2 conj δ_1`, `c = Im(δ_1 conj δ_2)`: a circle
/// when `K ≠ 0`. `Err(Degenerate)` when `K = 0` (equal rotations, or no rotation: the locus
/// is a line or the whole plane).
pub fn slider_circle3(motion: &Motion, tol: &Tolerance) -> Result<(Complex, f64), ModuleError> {
    motion.check(3)?;
    let (a1, a2) = (cis_m1(motion.alpha[0]), cis_m1(motion.alpha[1]));
    let (d1, d2) = (motion.delta[0], motion.delta[1]);
    let k = (a1 * a2.conj()).im;
    if k.abs() <= tol.singular * a1.norm() * a2.norm() {
        return Err(ModuleError::Degenerate(
            "rotations give no circle of slider points",
        ));
    }
    let b = a1 * d2.conj() - a2 * d1.conj();
    let c = (d1 * d2.conj()).im;
    // Im(x b) = Re(x conj(q)) with q = i conj(b): |x + q/2K|² = |q|²/4K² − c/K.
    let q = Complex::i() * b.conj();
    let centre = -q / (2.0 * k);
    let r2 = centre.norm_sqr() - c / k;
    let radius = r2.max(0.0).sqrt();
    let centre = representable(motion.p0 + centre)?;
    Ok((centre, representable(radius)?))
}

/// Slider point, three positions, guide direction `γ` chosen (radians): (S) is then two real
/// linear equations `Im(ū a_j x) = −Im(ū δ_j)` in `x`, whose determinant `−Im(conj(a_1) a_2)`
/// does not depend on `γ`.
///
/// # Returns
/// The slider (direction `e^{iγ}` as given), or `Err(Singular)` when the rotations give no
/// circle of slider points (see [`slider_circle3`]), `Err(Degenerate)` when the point found
/// does not move (its strokes vanish), `Err(InvalidInput)` for bad data.
///
/// # Examples
/// ```
/// use linksyn_kinematics::{Complex, Motion, Tolerance, cis, slider3};
/// // A body whose point C = (1, 0) slides along the x axis while the body turns.
/// let (c0, z) = (Complex::new(1.0, 0.0), Complex::new(0.5, 1.0));
/// let (s, alpha) = ([0.4, 1.1], [0.3, 0.7]);
/// let b = |j: usize| if j == 0 { c0 + z } else { c0 + s[j - 1] + z * cis(alpha[j - 1]) };
/// let motion = Motion { p0: b(0), delta: vec![b(1) - b(0), b(2) - b(0)], alpha: alpha.to_vec() };
/// let found = slider3(&motion, 0.0, &Tolerance::default()).unwrap();
/// assert!((found.point - c0).norm() < 1e-12 && (found.strokes[1] - 1.1).abs() < 1e-12);
/// ```
pub fn slider3(motion: &Motion, gamma: f64, tol: &Tolerance) -> Result<Slider, ModuleError> {
    motion.check(3)?;
    if !gamma.is_finite() {
        return Err(ModuleError::InvalidInput(
            "non-finite guide direction".into(),
        ));
    }
    let u = cis(gamma);
    let rows: Vec<([f64; 2], f64)> = (0..2)
        .map(|j| {
            let c = u.conj() * cis_m1(motion.alpha[j]);
            ([c.im, c.re], -(u.conj() * motion.delta[j]).im)
        })
        .collect();
    let x = solve_real2(&rows, tol).map_err(|_| {
        ModuleError::Singular("rotations give no circle of slider points (equal or none)")
    })?;
    finish(motion, x, Some(u), tol)
}

/// Slider point, four or five positions: the unique point of the body whose positions are
/// collinear (by inversion about a pole, see the module docs).
///
/// # Returns
/// The slider, or `Err(NoRealSolution)` when no finite point has collinear positions (the
/// slider point is at infinity, or five positions admit none), `Err(Singular)` for a motion
/// without rotation (every point moves alike), `Err(InvalidInput)` for bad data or three
/// positions (use [`slider3`]).
pub fn slider_point(motion: &Motion, tol: &Tolerance) -> Result<Slider, ModuleError> {
    let n = motion.positions();
    if !(4..=5).contains(&n) {
        return Err(ModuleError::InvalidInput(format!(
            "the slider point needs 4 or 5 positions, got {n} (3: choose the guide direction)"
        )));
    }
    motion.check(n)?;
    let a: Vec<Complex> = motion.alpha.iter().map(|&t| cis_m1(t)).collect();
    // The pole of positions 0 and p, with the largest rotation for accuracy.
    let p = (0..n - 1)
        .max_by(|&i, &j| a[i].norm().total_cmp(&a[j].norm()))
        .expect("positions");
    if a[p].norm() <= tol.singular {
        return Err(ModuleError::Singular(
            "the body does not turn: every point moves alike",
        ));
    }
    let xp = -motion.delta[p] / a[p];
    let rows: Vec<([f64; 2], f64)> = (0..n - 1)
        .filter(|&k| k != p)
        .map(|k| {
            let g = a[p] * (motion.delta[k] + a[k] * xp).conj();
            ([g.im, g.re], -(a[p] * a[k].conj()).im)
        })
        .collect();
    let w = solve_real2(&rows, tol).map_err(|_| ModuleError::NoRealSolution)?;
    let scale = rows
        .iter()
        .map(|(r, _)| r[0].hypot(r[1]))
        .fold(0.0, f64::max);
    if w.norm() <= tol.geometric * scale.max(f64::MIN_POSITIVE) / (xp.norm() + 1.0) {
        return Err(ModuleError::NoRealSolution);
    }
    finish(motion, xp + 1.0 / w.conj(), None, tol)
}

/// The inverse motion: the ground as seen from the body frozen at position 0. Its node is
/// the ground point at `B_0`; a ground point `X` is at `B_0 + e^{−iα_j}(X − B_j)`.
pub fn inverse_motion(motion: &Motion) -> Motion {
    Motion {
        p0: motion.p0,
        delta: motion
            .delta
            .iter()
            .zip(&motion.alpha)
            .map(|(d, &t)| -cis(-t) * d)
            .collect(),
        alpha: motion.alpha.iter().map(|t| -t).collect(),
    }
}

/// A body's motion seen from a moving guide frozen at position 0: the body's node at
/// `O_0 + e^{−iβ_j}(A_j − O_j)`, its rotations `α_j − β_j` (`A`, `α` the body's node and
/// rotations, `O`, `β` the guide's). A point of the body slides on a line fixed in the guide
/// exactly when its positions in this motion are collinear, so the slider point of this
/// motion is a block's pin on a moving guide (the ground guide: the motion itself).
pub fn relative_motion(body: &Motion, guide: &Motion) -> Motion {
    Motion {
        p0: body.p0,
        delta: body
            .delta
            .iter()
            .zip(&guide.delta)
            .zip(&guide.alpha)
            .map(|((a, o), &b)| guide.p0 + cis(-b) * (body.p0 + a - guide.p0 - o) - body.p0)
            .collect(),
        alpha: body
            .alpha
            .iter()
            .zip(&guide.alpha)
            .map(|(a, b)| a - b)
            .collect(),
    }
}

/// Guide pivot, three positions: a ground pivot `G` sliding in a guide fixed on the body,
/// of direction `γ` in the body at position 0. The returned [`Slider`] is in the body's
/// frame at position 0: `point` is `G`, `strokes` its travel along the guide.
pub fn guide_pivot3(motion: &Motion, gamma: f64, tol: &Tolerance) -> Result<Slider, ModuleError> {
    slider3(&inverse_motion(motion), gamma, tol)
}

/// Guide pivot, four or five positions (see [`guide_pivot3`] and [`slider_point`]).
pub fn guide_pivot(motion: &Motion, tol: &Tolerance) -> Result<Slider, ModuleError> {
    slider_point(&inverse_motion(motion), tol)
}

/// The slider of the point `C_0 = B_0 + x`: its direction (given, or the largest of its
/// displacements), strokes, and the check that every position lies on the guide.
fn finish(
    motion: &Motion,
    x: Complex,
    direction: Option<Complex>,
    tol: &Tolerance,
) -> Result<Slider, ModuleError> {
    if !is_finite(x) {
        return Err(ModuleError::InvalidInput(
            "input magnitudes too large: the result is not representable in f64 (overflow)".into(),
        ));
    }
    let moves: Vec<Complex> = motion
        .delta
        .iter()
        .zip(&motion.alpha)
        .map(|(d, &t)| d + cis_m1(t) * x)
        .collect();
    let longest = moves.iter().copied().fold(Complex::new(0.0, 0.0), |m, e| {
        if e.norm() > m.norm() { e } else { m }
    });
    let size = motion.delta.iter().map(|d| d.norm()).fold(0.0, f64::max) + x.norm();
    if longest.norm() <= tol.geometric * size.max(f64::MIN_POSITIVE) {
        return Err(ModuleError::Degenerate("the slider point does not move"));
    }
    let u = direction.unwrap_or_else(|| {
        let t = wrap(2.0 * longest.arg()) / 2.0;
        cis(t)
    });
    for e in &moves {
        if cross(u, *e).abs() > tol.residual * size {
            return Err(ModuleError::NoRealSolution);
        }
    }
    representable(Slider {
        point: motion.p0 + x,
        direction: u,
        strokes: moves.iter().map(|e| (u.conj() * e).re).collect(),
    })
}

/// Least-squares solution `(x, y)` of real rows `r[0] x + r[1] y = rhs` (two or three rows),
/// as a complex number; `Err` when the rows are rank deficient relative to their size.
fn solve_real2(rows: &[([f64; 2], f64)], tol: &Tolerance) -> Result<Complex, ModuleError> {
    let (mut m00, mut m01, mut m11, mut v0, mut v1) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for ([p, q], r) in rows {
        m00 += p * p;
        m01 += p * q;
        m11 += q * q;
        v0 += p * r;
        v1 += q * r;
    }
    let det = m00 * m11 - m01 * m01;
    // Gram determinant: relative test on the squared scale, so √singular on the rows.
    let well_posed = det > tol.singular * (m00 + m11) * (m00 + m11);
    if !well_posed || !det.is_finite() {
        return Err(ModuleError::Singular("rank deficient 2-unknown system"));
    }
    Ok(Complex::new(
        (m11 * v0 - m01 * v1) / det,
        (m00 * v1 - m01 * v0) / det,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_of_inverse_is_the_motion() {
        let m = Motion {
            p0: Complex::new(1.0, 2.0),
            delta: vec![Complex::new(0.3, -0.2), Complex::new(-0.5, 0.4)],
            alpha: vec![0.4, -0.9],
        };
        let back = inverse_motion(&inverse_motion(&m));
        for (a, b) in back.delta.iter().zip(&m.delta) {
            assert!((a - b).norm() < 1e-15);
        }
        assert_eq!(back.alpha, m.alpha);
    }

    #[test]
    fn rank_deficient_rows_are_refused() {
        let tol = Tolerance::default();
        assert!(solve_real2(&[([1.0, 2.0], 1.0), ([2.0, 4.0], 2.0)], &tol).is_err());
        let x = solve_real2(&[([1.0, 0.0], 1.0), ([0.0, 2.0], 4.0)], &tol).unwrap();
        assert_eq!(x, Complex::new(1.0, 2.0));
    }
}
