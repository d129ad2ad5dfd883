//! Shared helpers for the integration tests.
#![allow(dead_code)]

use linksyn_kinematics::{Complex, Dyad, Motion};

pub fn c(re: f64, im: f64) -> Complex {
    Complex::new(re, im)
}

pub fn deg(d: f64) -> f64 {
    d.to_radians()
}

/// Difference of two angles in degrees, wrapped to (−180, 180].
pub fn ddeg(a_rad: f64, b_deg: f64) -> f64 {
    linksyn_kinematics::wrap(a_rad - b_deg.to_radians()).to_degrees()
}

/// V1: the crank-rocker of the vectors file. Returns (P, coupler angle arg(B − A)) for a crank
/// angle, B on the left of the line from A to O4.
pub fn v1_pose(crank_deg: f64) -> (Complex, f64, Complex, Complex) {
    let a = Complex::from_polar(1.0, deg(crank_deg));
    let o4 = c(4.0, 0.0);
    let (r3, r4) = (3.5, 3.0);
    let d = (o4 - a).norm();
    let l = (r3 * r3 - r4 * r4 + d * d) / (2.0 * d);
    let h = (r3 * r3 - l * l).sqrt();
    let u = (o4 - a) / d;
    let b = a + u * c(l, h); // +h: left of A → O4
    let p = a + c(0.5, 0.8) * (b - a);
    (p, (b - a).arg(), a, b)
}

pub fn v1_table() -> Vec<(Complex, f64)> {
    vec![
        (c(0.174801595, 3.728731894), 44.089157209),
        (c(0.268674712, 4.159805696), 36.022723330),
        (c(-0.092459305, 4.285702839), 30.596419295),
        (c(-0.692576982, 3.943863576), 30.730441121),
        (c(-1.348198154, 3.108187805), 38.323878423),
    ]
}

/// Motion of V1's coupler over the first `n` poses (from the table).
pub fn v1_motion(n: usize) -> Motion {
    let t = v1_table();
    let pts: Vec<Complex> = t[..n].iter().map(|x| x.0).collect();
    let ang: Vec<f64> = t[..n].iter().map(|x| deg(x.1)).collect();
    Motion::from_poses(&pts, &ang).unwrap()
}

pub fn all_finite(d: &Dyad) -> bool {
    [d.w, d.z, d.pivot, d.circle_point]
        .iter()
        .all(|z| z.re.is_finite() && z.im.is_finite())
        && d.beta.iter().all(|b| b.is_finite())
}

/// SplitMix64: a tiny deterministic generator for seeded round-trip loops.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn complex(&mut self, r: f64) -> Complex {
        Complex::from_polar(
            self.range(0.3 * r, r),
            self.range(-std::f64::consts::PI, std::f64::consts::PI),
        )
    }
}

/// A random dyad G, W, Z with rotations β, α over `n` positions, and its motion
/// `P_j = G + W e^{iβ_j} + Z e^{iα_j}` (forward kinematics).
pub struct RandomDyad {
    pub g: Complex,
    pub w: Complex,
    pub z: Complex,
    pub beta: Vec<f64>,
    pub motion: Motion,
}

pub fn random_dyad(rng: &mut Rng, n: usize) -> RandomDyad {
    let g = rng.complex(3.0);
    let w = rng.complex(2.0);
    let z = rng.complex(3.0);
    // Crank-like W (large steps), coupler-like Z (small, oscillating).
    let mut beta = Vec::new();
    let mut b = 0.0;
    let step = rng.range(0.3, 1.2);
    for _ in 1..n {
        b += step * rng.range(0.6, 1.4);
        beta.push(b);
    }
    let alpha: Vec<f64> = (1..n).map(|_| rng.range(-0.8, 0.8)).collect();
    let p0 = g + w + z;
    let delta = (0..n - 1)
        .map(|j| {
            g + w * linksyn_kinematics::cis(beta[j]) + z * linksyn_kinematics::cis(alpha[j]) - p0
        })
        .collect();
    RandomDyad {
        g,
        w,
        z,
        beta,
        motion: Motion { p0, delta, alpha },
    }
}

/// Relative match of a returned dyad with the generating one.
pub fn matches(d: &Dyad, r: &RandomDyad, tol: f64) -> bool {
    let s = r.w.norm() + r.z.norm();
    (d.w - r.w).norm() <= tol * s
        && (d.z - r.z).norm() <= tol * s
        && (d.pivot - r.g).norm() <= tol * s
}

/// Every returned dyad reproduces the motion: its circle point stays on its circle.
pub fn reproduces(d: &Dyad, m: &Motion, tol: f64) -> bool {
    let r = d.w.norm();
    let s = d.w.norm() + d.z.norm() + m.p0.norm();
    (0..m.delta.len()).all(|j| {
        let cj = m.p0 + m.delta[j] - d.z * linksyn_kinematics::cis(m.alpha[j]);
        let via_w = d.pivot + d.w * linksyn_kinematics::cis(d.beta[j]);
        ((cj - d.pivot).norm() - r).abs() <= tol * s && (cj - via_w).norm() <= tol * s
    })
}
