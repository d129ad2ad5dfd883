#!/usr/bin/env python3
"""Generate the graph fixtures of the linksyn-topology tests (planarity and graph6).

Rerun from the workspace root with

    python3 tools/make_graph_fixtures.py

which rewrites crates/topology/tests/fixtures/graphs.txt. The output is deterministic:
random graphs come from a seeded random.Random (SEED below) and the answers from
networkx (tested with networkx 3.6.1), so a rerun with the same networkx reproduces the
file byte for byte.

One graph per line, four space-separated fields:

    <graph6> <planar> <n> <edges>

* graph6: networkx.to_graph6_bytes(G, header=False), nodes in the order 0..n-1;
* planar: 1 or 0, networkx.check_planarity(G)[0];
* n: the number of vertices;
* edges: the edge list, each edge as two digits of 0-9, a-z, A-Z, @, # (values 0..63;
  base 36 for n <= 36), smaller end first ("-" when
  there is no edge), written independently of graph6 so that the Rust tests can check
  the encoder and the decoder against it.

Lines starting with '#' are comments. The graphs are:

* atlas: every graph of networkx.graph_atlas_g() (all 1253 graphs on 0..7 vertices);
* gnm: G(n, m) graphs, n in 8..14, m uniform between n - 2 and 3n - 3;
* threshold: edges of K_n added in random order; the graph just before and just after
  the first edge that makes it non-planar;
* maximal: the same process skipping every edge that breaks planarity, giving a
  maximal planar graph (3n - 6 edges), and that graph plus one more edge;
* subdivided: a random dense graph on 5..8 vertices with random edges subdivided up to
  8..14 vertices (like kinematic chains, many vertices of degree 2);
* sparse: G(n, m) with m between n/2 and n + 3 (forests, disconnected graphs);
* large: graphs on 62, 63 and 64 vertices (the long form of N(n) starts at 63): path,
  cycle, 8x8 grid, threshold and maximal-planar pairs, a dense G(64, 1000).
"""

import os
import random

import networkx as nx

SEED = 20240611
OUT = os.path.join(
    os.path.dirname(os.path.abspath(__file__)),
    "..", "crates", "topology", "tests", "fixtures", "graphs.txt",
)
DIGITS = "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ@#"


def normalised(n, edges):
    g = nx.Graph()
    g.add_nodes_from(range(n))
    g.add_edges_from(edges)
    return g


def line(g):
    n = g.number_of_nodes()
    assert list(g.nodes()) == list(range(n))
    g6 = nx.to_graph6_bytes(g, header=False).decode().strip()
    planar = 1 if nx.check_planarity(g)[0] else 0
    edges = sorted((min(a, b), max(a, b)) for a, b in g.edges())
    edge_text = "".join(DIGITS[a] + DIGITS[b] for a, b in edges) or "-"
    return f"{g6} {planar} {n} {edge_text}"


def all_pairs(n):
    return [(a, b) for a in range(n) for b in range(a + 1, n)]


def main():
    rng = random.Random(SEED)
    sections = []

    atlas = []
    for g in nx.graph_atlas_g():
        atlas.append(normalised(g.number_of_nodes(), g.edges()))
    sections.append(("atlas", atlas))

    gnm = []
    for _ in range(900):
        n = rng.randint(8, 14)
        m = rng.randint(n - 2, 3 * n - 3)
        gnm.append(normalised(n, rng.sample(all_pairs(n), m)))
    sections.append(("gnm", gnm))

    threshold = []
    for _ in range(450):
        n = rng.randint(8, 14)
        pairs = all_pairs(n)
        rng.shuffle(pairs)
        g = normalised(n, [])
        for e in pairs:
            g.add_edge(*e)
            if not nx.check_planarity(g)[0]:
                after = g.copy()
                g.remove_edge(*e)
                threshold.append(g)
                threshold.append(after)
                break
    sections.append(("threshold", threshold))

    maximal = []
    for _ in range(120):
        n = rng.randint(8, 14)
        pairs = all_pairs(n)
        rng.shuffle(pairs)
        g = normalised(n, [])
        rejected = []
        for e in pairs:
            g.add_edge(*e)
            if not nx.check_planarity(g)[0]:
                g.remove_edge(*e)
                rejected.append(e)
        assert g.number_of_edges() == 3 * n - 6
        plus = g.copy()
        plus.add_edge(*rng.choice(rejected))
        maximal.append(g)
        maximal.append(plus)
    sections.append(("maximal", maximal))

    subdivided = []
    for _ in range(400):
        k = rng.randint(5, 8)
        n = rng.randint(max(8, k), 14)
        m = rng.randint(k + 2, min(3 * k - 3, k * (k - 1) // 2))
        edges = rng.sample(all_pairs(k), m)
        nxt = k
        while nxt < n:
            i = rng.randrange(len(edges))
            a, b = edges[i]
            edges[i:i + 1] = [(a, nxt), (nxt, b)]
            nxt += 1
        # Relabel at random, so that subdivision vertices are not always the last ones.
        perm = list(range(n))
        rng.shuffle(perm)
        subdivided.append(normalised(n, [(perm[a], perm[b]) for a, b in edges]))
    sections.append(("subdivided", subdivided))

    sparse = []
    for _ in range(300):
        n = rng.randint(8, 14)
        m = rng.randint(n // 2, n + 3)
        sparse.append(normalised(n, rng.sample(all_pairs(n), m)))
    sections.append(("sparse", sparse))

    large = [nx.path_graph(64), nx.cycle_graph(63), nx.convert_node_labels_to_integers(nx.grid_2d_graph(8, 8))]
    for n in (62, 63, 64):
        pairs = all_pairs(n)
        rng.shuffle(pairs)
        g = normalised(n, [])
        first = True
        for e in pairs:
            g.add_edge(*e)
            if not nx.check_planarity(g)[0]:
                if first:
                    after = g.copy()
                    g.remove_edge(*e)
                    large.append(g.copy())
                    large.append(after)
                    first = False
                else:
                    g.remove_edge(*e)
        plus = g.copy()
        plus.add_edge(*rng.choice([e for e in all_pairs(n) if not g.has_edge(*e)]))
        large.append(g)
        large.append(plus)
    large.append(normalised(64, rng.sample(all_pairs(64), 1000)))
    large = [normalised(g.number_of_nodes(), g.edges()) for g in large]
    sections.append(("large", large))

    with open(OUT, "w", newline="\n") as f:
        f.write("# Generated by tools/make_graph_fixtures.py (seed %d, networkx %s); do not edit.\n"
                % (SEED, nx.__version__))
        f.write("# <graph6> <planar 1/0 by networkx.check_planarity> <n> <edges as digit pairs>\n")
        for name, graphs in sections:
            planar = sum(1 for g in graphs if nx.check_planarity(g)[0])
            f.write(f"# {name}: {len(graphs)} graphs, {planar} planar\n")
            for g in graphs:
                f.write(line(g) + "\n")


if __name__ == "__main__":
    main()
