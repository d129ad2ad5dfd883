//! The numeric module for a rigid ternary link joined to three bodies of known motion:
//! mechanisms built by hand are recovered among its roots, and every root it returns is
//! checked independently (distances and angles on the link at every position).

use linksyn_kinematics::rigid::{RigidLink, ternary3};
use linksyn_kinematics::{Complex, Motion, Tolerance, cis};

/// A seeded stream of uniform numbers in [0, 1) (64-bit LCG).
fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Where a body with motion `m` carries its point `x` (reference position) at position j.
fn carried(m: &Motion, x: Complex, j: usize) -> Complex {
    m.p0 + m.delta[j] + cis(m.alpha[j]) * (x - m.p0)
}

/// Independent check of a root: the link's node-to-node vectors at positions 1 and 2 are
/// the reference ones turned by θ.
fn is_rigid(bodies: &[Motion; 3], r: &RigidLink) -> bool {
    (0..2).all(|j| {
        let at: Vec<Complex> = (0..3).map(|i| carried(&bodies[i], r.nodes[i], j)).collect();
        (1..3).all(|i| {
            let want = (r.nodes[i] - r.nodes[0]) * cis(r.theta[j]);
            let scale = 1.0 + (r.nodes[i] - r.nodes[0]).norm();
            (at[i] - at[0] - want).norm() < 1e-8 * scale
        })
    })
}

/// A ternary link (nodes `x`, rotations `theta`, its node 0 moving by `shift`) and three
/// bodies of random motion through its nodes; `grounded`: body 0 is the ground (the link
/// turns about node 0).
fn build(rnd: &mut impl FnMut() -> f64, grounded: bool) -> ([Motion; 3], RigidLink) {
    let mut c = || Complex::new(4.0 * rnd() - 2.0, 4.0 * rnd() - 2.0);
    let x = [c(), c(), c()];
    let shift = if grounded {
        [Complex::new(0.0, 0.0); 2]
    } else {
        [c(), c()]
    };
    let mut a = || 2.0 * rnd() - 1.0;
    let theta = [a(), a()];
    let bodies = std::array::from_fn(|i| {
        let p0 = Complex::new(rnd() * 3.0, rnd() * 3.0);
        let alpha: Vec<f64> = if grounded && i == 0 {
            vec![0.0, 0.0]
        } else {
            vec![2.0 * rnd() - 1.0, 2.0 * rnd() - 1.0]
        };
        let delta = (0..2)
            .map(|j| {
                let xj = x[0] + shift[j] + cis(theta[j]) * (x[i] - x[0]);
                xj + cis(alpha[j]) * (p0 - x[i]) - p0
            })
            .collect();
        Motion { p0, delta, alpha }
    });
    (bodies, RigidLink { nodes: x, theta })
}

#[test]
fn hand_built_ternary_links_are_among_the_roots() {
    let mut rnd = uniform(2026);
    let tol = Tolerance::default();
    for case in 0..20 {
        let grounded = case % 2 == 0;
        let (bodies, truth) = build(&mut rnd, grounded);
        let roots = ternary3(&bodies, &tol).unwrap();
        assert!(roots.iter().all(|r| is_rigid(&bodies, r)), "case {case}");
        let found = roots.iter().any(|r| {
            (0..3).all(|i| (r.nodes[i] - truth.nodes[i]).norm() < 1e-7)
                && (0..2).all(|j| (r.theta[j] - truth.theta[j]).abs() < 1e-8)
        });
        assert!(found, "case {case}: {truth:?} not among {roots:?}");
    }
}

/// The flap-tab's rigid link: joined to the ground, the flap and the tab (Table 1). Every
/// root is a real mechanism part; the count and the cost are printed (no timing asserted).
#[test]
fn the_flap_tab_link_joined_to_ground_flap_and_tab() {
    let pose = |p: [f64; 2], d: [[f64; 2]; 2], r: [f64; 2]| Motion {
        p0: Complex::new(p[0], p[1]),
        delta: d.iter().map(|q| Complex::new(q[0], q[1])).collect(),
        alpha: r.iter().map(|a: &f64| a.to_radians()).collect(),
    };
    let ground = pose([19.9, 2.47], [[0.0, 0.0]; 2], [0.0, 0.0]);
    let flap = pose(
        [20.0481, 2.5553],
        [[0.6527, -0.0173], [0.7986, -0.0230]],
        [-15.0, -35.0],
    );
    let tab = pose(
        [20.5950, 2.6066],
        [[0.7643, -0.2071], [0.8645, -0.4439]],
        [-23.53, -54.96],
    );
    let bodies = [ground, flap, tab];
    let start = std::time::Instant::now();
    let roots = ternary3(&bodies, &Tolerance::default()).unwrap();
    eprintln!(
        "{} real roots in {:.2} ms: {roots:?}",
        roots.len(),
        start.elapsed().as_secs_f64() * 1e3
    );
    assert!(roots.iter().all(|r| is_rigid(&bodies, r)));
}
