//! Atlas enumeration speed: 1-DOF chains and mechanisms for 8, 10 and 12 links, and the
//! canonical labelling alone. Run with `cargo bench -p linksyn-topology --bench atlas`.

use linksyn_topology::{ChainSpec, ColouredGraph, JointTyping, chains, mechanisms};

fn main() {
    divan::main();
}

#[divan::bench(args = [8, 10, 12], sample_count = 10)]
fn chains_and_mechanisms(links: usize) -> usize {
    let c = chains(ChainSpec::new(1, links)).unwrap();
    mechanisms(&c, JointTyping::RevoluteOnly).len()
}

#[divan::bench(args = [8, 10, 12], sample_count = 10)]
fn chains_only(links: usize) -> usize {
    chains(ChainSpec::new(1, links)).unwrap().len()
}

/// Canonical form of every 10-link chain, relabelled (the per-graph cost).
#[divan::bench(sample_count = 20)]
fn canonical_form_of_230_ten_link_chains(bencher: divan::Bencher) {
    let graphs: Vec<ColouredGraph> = chains(ChainSpec::new(1, 10))
        .unwrap()
        .iter()
        .map(|c| {
            let n = c.rows.len();
            let perm: Vec<usize> = (0..n).map(|i| (i * 7 + 3) % n).collect();
            ColouredGraph::from_rows(&c.rows).permuted(&perm)
        })
        .collect();
    bencher.bench(|| {
        graphs
            .iter()
            .map(|g| g.canonical_form().group_order)
            .sum::<f64>()
    });
}
