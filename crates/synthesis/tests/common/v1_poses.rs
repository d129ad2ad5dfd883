//! V1's coupler poses and the tests built on them (the prescribed-pivot tests): a problem
//! with the crank pivot prescribed, and an independent linear test of centre points.

/// V1's coupler poses at crank angles 30, 60, 100, 140, 180°: P and the coupler angle.
pub const POSES: [([f64; 2], f64); 5] = [
    ([0.17480159501426373, 3.728731894442345], 44.08915720897984),
    ([0.2686747124351033, 4.1598056956881075], 36.0227233301183),
    ([-0.09245930462598895, 4.285702838726739], 30.59641929525538),
    ([-0.6925769819082355, 3.9438635755109024], 30.73044112133776),
    ([-1.240497277674709, 3.2931232985466936], 36.182287221152606),
];

/// The problem text: the coupler guided through V1's first `n` poses, the crank (an
/// actuator, timing free) on its pivot O2 at `pivot` (floating within `float`, when
/// given), mechanisms of up to `max_links` links, with a small sizing budget.
pub fn problem_text(n: usize, pivot: [f64; 2], float: Option<f64>, max_links: usize) -> String {
    let d: Vec<String> = POSES[..n]
        .iter()
        .map(|(p, _)| format!("[{}, {}]", p[0] - POSES[0].0[0], p[1] - POSES[0].0[1]))
        .collect();
    let r: Vec<String> = POSES[..n]
        .iter()
        .map(|(_, a)| format!("{}", a - POSES[0].1))
        .collect();
    let float = float.map_or(String::new(), |r| format!("float_radius = {r}"));
    format!(
        r#"
[problem]
name = "pivot"
precision_positions = {n}
[[bodies]]
id = 0
name = "ground"
role = "ground"
[[bodies]]
id = 1
name = "coupler"
role = "guided"
node = "P"
reference = [{}, {}]
displacements = [{}]
rotations_deg = [{}]
[[bodies]]
id = 2
name = "crank"
role = "actuator"
[[joints]]
id = 3
name = "O2"
kind = "revolute"
bodies = [0, 2]
location = [{}, {}]
input = true
{float}
[atlas]
name = "RigidOneDofR"
max_links = {max_links}
[sizing]
individuals_per_variable = 10
generations = 40
"#,
        POSES[0].0[0],
        POSES[0].0[1],
        d.join(", "),
        r.join(", "),
        pivot[0],
        pivot[1],
    )
}

/// Independent test of a centre point g over the poses `poses` (at least three): a
/// moving-frame point c whose positions R_j c + P_j keep one distance to g exists iff the
/// linear conditions |R_j c + P_j − g|² = |c + P_0 − g|² (differences to the first pose)
/// are consistent. The first two fix c; returns, for each further condition, its signed
/// residual and its scale (|u| + |k| of the condition u·c = k).
pub fn centre_point_conditions(poses: &[usize], g: [f64; 2]) -> Vec<(f64, f64)> {
    // Body frame: the coupler's node P and angle; a point with local coordinates c is at
    // P_j + R(θ_j) c, and |P_j + R c − g|² = |c|² + 2 c·Rᵀ(P_j − g) + |P_j − g|².
    let rows: Vec<([f64; 2], f64)> = poses
        .iter()
        .map(|&j| {
            let (p, a) = POSES[j];
            let (s, co) = a.to_radians().sin_cos();
            let q = [p[0] - g[0], p[1] - g[1]];
            let rt = [co * q[0] + s * q[1], -s * q[0] + co * q[1]];
            (rt, q[0] * q[0] + q[1] * q[1])
        })
        .collect();
    // Differences to the first pose: 2 c·(u_j − u_0) = −(k_j − k_0), linear in c.
    let eq: Vec<([f64; 2], f64)> = rows[1..]
        .iter()
        .map(|row| {
            let u = [
                2.0 * (row.0[0] - rows[0].0[0]),
                2.0 * (row.0[1] - rows[0].0[1]),
            ];
            (u, rows[0].1 - row.1)
        })
        .collect();
    let det = eq[0].0[0] * eq[1].0[1] - eq[0].0[1] * eq[1].0[0];
    let c = [
        (eq[0].1 * eq[1].0[1] - eq[0].0[1] * eq[1].1) / det,
        (eq[0].0[0] * eq[1].1 - eq[0].1 * eq[1].0[0]) / det,
    ];
    eq[2..]
        .iter()
        .map(|(u, k)| (u[0] * c[0] + u[1] * c[1] - k, u[0].hypot(u[1]) + k.abs()))
        .collect()
}
