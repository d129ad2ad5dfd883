"""Path generation through 4 and 5 points: pylinkage against linksyn on the same points
(BENCHMARKS.md, issue 17). Both tools' four-bars are measured the same way, by this
script's own closed form: the coupler curve on the first point's assembly mode (the crank
swept through a full turn at 0.01 degrees, each nearest approach refined by Brent's
method), and per solution the largest distance from a prescribed point to that curve.

Usage: path_bench.py pylinkage EXAMPLE.toml        (needs pylinkage, numpy, scipy)
       path_bench.py linksyn EXAMPLE.toml RESULTS.json
Prints one JSON line: solutions found, the exactness of each, and (pylinkage) the time of
path_generation."""

import cmath
import json
import math
import sys
import time
import tomllib


def points_of(problem_path):
    """The guided point's prescribed positions (reference + displacements)."""
    with open(problem_path, "rb") as f:
        t = tomllib.load(f)
    body = next(b for b in t["bodies"] if b["role"] == "guided")
    rx, ry = body["reference"]
    return [complex(rx + dx, ry + dy) for dx, dy in body["displacements"]]


def coupler_point(a, d, b0, c0, p0, theta, flip=False):
    """The coupler point with the crank A-B turned by theta from B0, on the assembly mode
    of (B0, C0) (the side of C from the line B-D; the other one with `flip`), or None
    where the loop does not close."""
    r2, r3 = abs(c0 - b0), abs(c0 - d)
    b = a + (b0 - a) * cmath.exp(1j * theta)
    side = ((d - b0).conjugate() * (c0 - b0)).imag * (-1 if flip else 1)
    l = abs(d - b)
    if l == 0.0:
        return None
    x = (r2 * r2 - r3 * r3 + l * l) / (2 * l)
    h2 = r2 * r2 - x * x
    if h2 < 0.0:
        return None
    u = (d - b) / l
    c = b + u * complex(x, math.copysign(math.sqrt(h2), side))
    return b + (c - b) / (c0 - b0) * (p0 - b0)


def exactness(a, d, b0, c0, p0, targets, both_modes=False):
    """The largest, over the targets, distance to the coupler curve (see the module doc);
    with `both_modes`, to the curve of either assembly mode."""
    from scipy.optimize import minimize_scalar

    steps = 36000
    samples = []
    for flip in [False, True] if both_modes else [False]:
        for k in range(steps):
            theta = 2 * math.pi * k / steps
            p = coupler_point(a, d, b0, c0, p0, theta, flip)
            if p is not None:
                samples.append((theta, flip, p))
    worst = 0.0
    for q in targets:
        theta, flip, p = min(samples, key=lambda s: abs(s[2] - q))
        h = 2 * math.pi / steps

        def dist(t):
            z = coupler_point(a, d, b0, c0, p0, t, flip)
            return abs(z - q) if z is not None else math.inf

        r = minimize_scalar(dist, bounds=(theta - h, theta + h), method="bounded",
                            options={"xatol": 1e-14})
        worst = max(worst, min(r.fun, abs(p - q)))
    return worst


def pylinkage_run(problem_path):
    import pylinkage
    from pylinkage.synthesis import path_generation

    targets = points_of(problem_path)
    pts = [(z.real, z.imag) for z in targets]
    start = time.perf_counter()
    result = path_generation(pts, max_solutions=None)
    seconds = time.perf_counter() - start
    errors, either = [], []
    for s in result.raw_solutions:
        a, d = complex(*s.ground_pivot_a), complex(*s.ground_pivot_d)
        b0, c0 = complex(*s.crank_pivot_b), complex(*s.coupler_pivot_c)
        p0 = complex(*s.coupler_point)
        errors.append(exactness(a, d, b0, c0, p0, targets))
        either.append(exactness(a, d, b0, c0, p0, targets, both_modes=True))
    return {"tool": "pylinkage", "version": pylinkage.__version__, "points": len(targets),
            "solutions": len(errors), "linkages": len(result.solutions), "seconds": seconds,
            "max_errors": errors, "max_errors_either_mode": either}


def linksyn_run(problem_path, results_path):
    targets = points_of(problem_path)
    with open(results_path) as f:
        r = json.load(f)
    errors = []
    for alt in r["alternatives"]:
        for s in alt.get("solutions", []):
            node = {n["name"]: complex(*n["positions"][0]) for n in s["nodes"]}
            ground = next(b for b in s["bodies"] if b["role"] == "ground")["nodes"]
            cranks = [b["nodes"] for b in s["bodies"]
                      if b["role"] == "synthesized" and len(b["nodes"]) == 2]
            (pa, ba), (pd, cd) = [
                (next(n for n in c if n in ground), next(n for n in c if n not in ground))
                for c in cranks]
            errors.append(exactness(node[pa], node[pd], node[ba], node[cd], node["P"], targets))
    return {"tool": "linksyn", "points": len(targets), "solutions": len(errors),
            "max_errors": errors}


def main():
    if sys.argv[1] == "pylinkage":
        out = pylinkage_run(sys.argv[2])
    else:
        out = linksyn_run(sys.argv[2], sys.argv[3])
    print(json.dumps(out))


if __name__ == "__main__":
    main()
